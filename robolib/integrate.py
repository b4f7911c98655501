"""Fixed-step integrators, one definition each, shared by the whole library.

* :func:`euler_step`: the notes' scheme for a second-order system (Craig eq. 6.117),
  q(t+h) = q + q' h + q'' h^2 / 2,  q'(t+h) = q' + q'' h.
* :func:`rk4_step`: the classical fourth-order Runge-Kutta step, local error O(h^5).
* :func:`integrate`: either step repeated over a fixed grid.

The right-hand side is called as ``deriv(i, stage, y)``: step ``i`` of the
grid, ``stage`` 0 at its start (t = i h), 1 at its middle and 2 at its end
(t = (i + 1) h).  Telling the start of a step from the end of the previous one
lets a caller take one-sided limits of a reference whose acceleration jumps at
a grid point (a cubic at its ends), which keeps RK4 fourth-order there.

States are any sequence of floats and are combined with plain Python
arithmetic: for the two to a dozen states of the book's systems that is
several times faster than numpy's per-call overhead (``bench/bench_control.py``).
``deriv`` may return a list or a 1-D array.  :func:`robolib.dynamics.simulate`,
the servos of :mod:`robolib.control` and its computed-torque simulation all use
these, and ``tests/test_integrate.py`` checks them against
``scipy.integrate.solve_ivp`` and an analytic solution.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["euler_step", "rk4_step", "integrate"]


def _shifted(y, s, k):
    return [a + s * b for a, b in zip(y, k)]


def rk4_step(
    deriv: Callable[[int, int, Sequence[float]], Sequence[float]], i: int, y: Sequence[float], h: float
) -> list[float]:
    """One classical Runge-Kutta step of y' = deriv(i, stage, y) from the start of step ``i``.

    k1 = f(y), k2 = f(y + h k1 / 2), k3 = f(y + h k2 / 2), k4 = f(y + h k3),
    y(t+h) = y + h (k1 + 2 k2 + 2 k3 + k4) / 6, with k2 and k3 at stage 1 and
    k4 at stage 2.  The step validates nothing and raises only what
    ``deriv`` raises: its callers have checked the state, and
    :func:`integrate` the step length.

    Parameters
    ----------
    deriv : callable
        ``deriv(i, stage, y)``, the derivative of the state at stage 0 (start),
        1 (middle) or 2 (end) of step ``i``.
    i : int
        The step's index on the grid.
    y : sequence of float
        The state at the start of the step.
    h : float
        The step length, s.

    Returns
    -------
    list of float
        The state at the end of the step.

    Examples
    --------
    One step of y' = y from y = 1 agrees with e^h to O(h^5):

    >>> y = rk4_step(lambda i, stage, y: y, 0, [1.0], 0.1)
    >>> f"{y[0]:.8f}", f"{np.exp(0.1):.8f}"
    ('1.10517083', '1.10517092')
    """
    k1 = deriv(i, 0, y)
    k2 = deriv(i, 1, _shifted(y, 0.5 * h, k1))
    k3 = deriv(i, 1, _shifted(y, 0.5 * h, k2))
    k4 = deriv(i, 2, _shifted(y, h, k3))
    return [c + h / 6.0 * (a + 2.0 * b + 2.0 * e + d) for c, a, b, e, d in zip(y, k1, k2, k3, k4)]


def euler_step(
    deriv: Callable[[int, int, Sequence[float]], Sequence[float]], i: int, y: Sequence[float], h: float
) -> list[float]:
    """One step of the notes' Euler scheme for a second-order system (Craig eq. 6.117).

    The state is ``y = (q_1 .. q_n, q'_1 .. q'_n)``, positions first, and
    ``deriv`` returns ``(q', q'')`` in the same order; only its accelerations
    are used, evaluated once at the start of the step:
    q(t+h) = q + q' h + q'' h^2 / 2 and q'(t+h) = q' + q'' h.
    Like :func:`rk4_step` it validates nothing (not even that ``y`` has an
    even length) and raises only what ``deriv`` raises.

    Parameters
    ----------
    deriv : callable
        ``deriv(i, stage, y)``, called once, with stage 0.
    i : int
        The step's index on the grid.
    y : sequence of float
        The state (q, q') at the start of the step; its length is even.
    h : float
        The step length, s.

    Returns
    -------
    list of float
        The state at the end of the step.

    Examples
    --------
    Under a constant acceleration the scheme is exact:

    >>> euler_step(lambda i, stage, y: [y[1], 2.0], 0, [0.0, 1.0], 0.5)
    [0.75, 2.0]
    """
    n = len(y) // 2
    a = deriv(i, 0, y)[n:]
    q, qd = y[:n], y[n:]
    return [q[c] + qd[c] * h + 0.5 * a[c] * h * h for c in range(n)] + [qd[c] + a[c] * h for c in range(n)]


_STEPS = {"euler": euler_step, "rk4": rk4_step}


def integrate(
    deriv: Callable[[int, int, Sequence[float]], Sequence[float]],
    y0: ArrayLike,
    steps: int,
    h: float,
    method: Literal["rk4", "euler"] = "rk4",
    after_step: Callable[[int], object] | None = None,
) -> np.ndarray:
    """The states on the grid 0, h, ..., steps h from ``y0``, with Euler (6.117) or RK4.

    Parameters
    ----------
    deriv : callable
        ``deriv(i, stage, y)``, as for :func:`rk4_step`.
    y0 : sequence of float
        The state at t = 0.
    steps : int
        The number of steps, >= 0.
    h : float
        The step length, s, > 0.
    method : {"rk4", "euler"}
        The step; ``"euler"`` needs a state (q, q') of even length.
    after_step : callable, optional
        Called as ``after_step(i)`` after step ``i`` (a progress bar).

    Returns
    -------
    numpy.ndarray
        Shape (steps + 1, len(y0)).

    Raises
    ------
    ValueError
        For an unknown method, a step that is not positive, or a negative count
        (and, from ``float()``, for an entry of ``y0`` that is not a number).
    TypeError
        For a ``y0`` that is not a sequence of numbers, or an ``h`` or ``steps``
        that cannot be compared with 0.

    Examples
    --------
    A falling mass, q'' = -9.81 from rest, after 1 s (both schemes are exact here):

    >>> fall = lambda i, stage, y: [y[1], -9.81]
    >>> integrate(fall, [0.0, 0.0], 10, 0.1, method="rk4")[-1].round(6).tolist()
    [-4.905, -9.81]
    >>> integrate(fall, [0.0, 0.0], 10, 0.1, method="euler")[-1].round(6).tolist()
    [-4.905, -9.81]
    """
    if method not in _STEPS:
        raise ValueError(f'method must be "euler" or "rk4", got {method!r}')
    if not h > 0:
        raise ValueError(f"h must be > 0, got {h!r}")
    if steps < 0:
        raise ValueError(f"steps must be >= 0, got {steps!r}")
    step = _STEPS[method]
    y = [float(c) for c in y0]
    ys = [y]
    for i in range(steps):
        y = step(deriv, i, y, h)
        ys.append(y)
        if after_step is not None:
            after_step(i)
    return np.array(ys)  # every state is a list of Python floats
