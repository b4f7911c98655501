"""Linear control of manipulators (Craig, Chapter 9), and computed-torque control of an arm.

The module follows the notes' order:

* a second-order system ``m x'' + b x' + k x = f`` (Craig eq. 9.34): its
  characteristic roots, natural frequency and damping ratio, the three
  damping cases and the closed-form response to initial conditions
  (Craig Sec. 9.2-9.3);
* position control with a PD law ``f = -kp x - kv x'`` (Craig eq. 9.35-9.38),
  and the gains that give a critically damped loop or a chosen natural
  frequency;
* control-law partitioning, ``f = alpha f' + beta`` (Craig Sec. 9.5), and with
  it trajectory following (eq. 9.50-9.52), disturbance rejection and the
  steady-state error ``f_dist / kp`` (eq. 9.53-9.56), and PID control
  (eq. 9.57-9.59);
* computed-torque (model-based) control of a serial arm, whose feedforward
  part is the notes' eq. 9.1, built on :mod:`robolib.dynamics`.

The reference trajectories the servos follow, :class:`Trajectory`,
:func:`cubic_trajectory` and :func:`quintic_trajectory`, are Chapter 7's and
live in :mod:`robolib.trajectory`; they are imported here under the names
this module has always had.

Every simulation returns a :class:`Response` holding time histories.  They
are integrated with the classic fourth-order Runge-Kutta scheme on a fixed
grid, with the steps of :mod:`robolib.integrate`; the tests check them
against ``scipy.integrate.solve_ivp``.  The arm's control laws are functions
of one instant (:func:`computed_torque_law`, :func:`feedforward_law`), apart
from the loop that simulates them (:func:`computed_torque`).

Sign conventions.  The error is ``e = x_d - x`` (eq. 9.2).  A disturbance
``f_dist`` is a constant load that pushes the block back, towards -x (like
the weight of a vertical axis): the plant is ``m x'' + b x' + k x = f - f_dist``.
With that sign the error equation of the partitioned servo on a unit mass
is exactly the notes' ``e'' + kv e' + kp e = f_dist`` (eq. 9.53); for a mass
``m`` the right-hand side is ``f_dist / m``.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_float_array, as_nonnegative, as_positive, as_scalar, as_vector, check_arm, check_finite
from .integrate import integrate, rk4_step
from .trajectory import Trajectory, cubic_trajectory, quintic_trajectory  # Chapter 7's; kept here under their old names

if TYPE_CHECKING:
    from .kinematics import SerialArm

__all__ = [
    "DAMPING_TOL",
    "characteristic_roots",
    "natural_frequency",
    "damping_ratio",
    "classify",
    "free_response",
    "peak_overshoot",
    "closed_loop",
    "critical_gains",
    "gains_for",
    "steady_state_error",
    "pid_roots",
    "pid_is_stable",
    "Trajectory",
    "cubic_trajectory",
    "quintic_trajectory",
    "Response",
    "rk4",
    "time_grid",
    "pd_control",
    "servo",
    "computed_torque_law",
    "feedforward_law",
    "computed_torque",
]

#: Relative tolerance on the discriminant b^2 - 4 m k below which a system
#: counts as critically damped: |b^2 - 4mk| <= DAMPING_TOL * (b^2 + 4mk).
#: Why 1e-9: gains computed to be critical, kv = 2 sqrt(m kp) (as
#: :func:`critical_gains` and :func:`gains_for` do), leave a discriminant of
#: rounding noise, about 1e-16 of b^2 + 4mk, which must count as critical so
#: that the repeated-root formula is used and the two roots print as equal.
#: The relative discriminant is (zeta^2 - 1) / (zeta^2 + 1), about zeta - 1,
#: so the bound means |zeta - 1| <= ~1e-9: treating such a system as exactly
#: critical changes its free response by about 1e-9 of x0 (checked against a
#: 40-digit evaluation of the two-root formula), far below anything printed.
DAMPING_TOL = 1e-9


# --------------------------------------------------------------------------
# input checks
# --------------------------------------------------------------------------


def _mbk(m, b, k):
    return as_positive(m, "m"), as_scalar(b, "b"), as_scalar(k, "k")


# --------------------------------------------------------------------------
# second-order systems (Craig Sec. 9.2-9.3, eq. 9.34)
# --------------------------------------------------------------------------


def characteristic_roots(m: float, b: float, k: float) -> np.ndarray:
    """The two roots of m s^2 + b s + k = 0, the characteristic equation of eq. 9.34 (Craig Sec. 9.2).

    s = -b / 2m +- sqrt(b^2 - 4 m k) / 2m.  Returned as a complex array of
    shape (2,), the root with the larger real part (or positive imaginary
    part) first.  A discriminant within ``DAMPING_TOL`` of zero (relative to
    b^2 + 4 m |k|) is taken as zero, so a critically damped system has two
    exactly equal roots.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        Damping, N s/m (any sign).
    k : float
        Stiffness, N/m (any sign).

    Returns
    -------
    numpy.ndarray of complex, shape (2,)
        The roots, 1/s.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` is not > 0, or a value is not finite.

    Examples
    --------
    Overdamped, underdamped and critically damped (a repeated root):

    >>> characteristic_roots(1, 5, 6)
    array([-2.+0.j, -3.+0.j])
    >>> characteristic_roots(1, 2, 5)
    array([-1.+2.j, -1.-2.j])
    >>> characteristic_roots(1, 8, 16)
    array([-4.+0.j, -4.+0.j])
    """
    m, b, k = _mbk(m, b, k)
    disc = b * b - 4.0 * m * k
    if abs(disc) <= DAMPING_TOL * (b * b + 4.0 * m * abs(k)):
        disc = 0.0
    if disc >= 0:
        r = math.sqrt(disc)
        return np.array([(-b + r) / (2 * m), (-b - r) / (2 * m)], dtype=complex)
    r = math.sqrt(-disc)
    return np.array([complex(-b / (2 * m), r / (2 * m)), complex(-b / (2 * m), -r / (2 * m))])


def natural_frequency(m: float, k: float) -> float:
    """omega_n = sqrt(k / m), in rad/s (Craig Sec. 9.2).  Needs k >= 0.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    k : float
        Stiffness, N/m, >= 0.

    Returns
    -------
    float
        The natural frequency, rad/s.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` is not > 0, ``k`` is negative, or a value is not finite.

    Examples
    --------
    >>> natural_frequency(1, 16)
    4.0
    """
    m, k = as_positive(m, "m"), as_scalar(k, "k")
    if k < 0:
        raise ValueError(
            f"k must be >= 0 for a natural frequency, got {k}: a negative stiffness has no oscillation, only divergence"
        )
    return math.sqrt(k / m)


def damping_ratio(m: float, b: float, k: float) -> float:
    """zeta = b / (2 sqrt(m k)) (Craig Sec. 9.2).  Needs k > 0.

    zeta < 1 underdamped, zeta = 1 critically damped, zeta > 1 overdamped.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        Damping, N s/m.
    k : float
        Stiffness, N/m, > 0.

    Returns
    -------
    float
        The damping ratio, dimensionless.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``k`` is not > 0, or a value is not finite.

    Examples
    --------
    >>> damping_ratio(1, 8, 16)
    1.0
    >>> damping_ratio(1, 2, 16)
    0.25
    """
    m, b, k = _mbk(m, b, k)
    if k <= 0:
        raise ValueError(f"k must be > 0 for a damping ratio, got {k}")
    return b / (2.0 * math.sqrt(m * k))


def classify(m: float, b: float, k: float) -> str:
    """Name the behaviour of m x'' + b x' + k x = 0 (Craig Sec. 9.2).

    Returns "underdamped" (complex roots), "critically damped" (a repeated
    real root), "overdamped" (two distinct real roots), "undamped" (b = 0:
    roots on the imaginary axis, oscillation that never dies), "marginally
    stable" (k = 0: a root at the origin, so the block does not return), or
    "unstable" (b < 0 or k < 0: a root in the right half-plane).  The
    critical case allows the relative slack ``DAMPING_TOL`` on b^2 - 4 m k.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        Damping, N s/m.
    k : float
        Stiffness, N/m.

    Returns
    -------
    str
        One of the six names above.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` is not > 0, or a value is not finite.

    Examples
    --------
    >>> classify(1, 8, 16), classify(1, 2, 16), classify(1, 10, 16)
    ('critically damped', 'underdamped', 'overdamped')
    >>> classify(1, 0, 16), classify(1, 1, 0), classify(1, -1, 16)
    ('undamped', 'marginally stable', 'unstable')
    """
    m, b, k = _mbk(m, b, k)
    if b < 0 or k < 0:
        return "unstable"
    if k == 0:
        return "marginally stable"
    if b == 0:
        return "undamped"
    disc = b * b - 4.0 * m * k
    if abs(disc) <= DAMPING_TOL * (b * b + 4.0 * m * k):
        return "critically damped"
    return "overdamped" if disc > 0 else "underdamped"


def free_response(
    m: float, b: float, k: float, x0: float, xd0: float, t: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Closed-form response of m x'' + b x' + k x = 0 to x(0) = x0, x'(0) = xd0 (Craig Sec. 9.2).

    * distinct real roots s1, s2 (overdamped): x = c1 e^{s1 t} + c2 e^{s2 t};
    * complex roots lambda +- i mu (underdamped): x = e^{lambda t} (c1 cos mu t + c2 sin mu t);
    * a repeated root s (critically damped): x = (c1 + c2 t) e^{s t},

    with c1 and c2 fitted to the initial conditions.  Valid for any real b
    and k (the unstable cases grow instead of decaying).  Returns ``(x, xd)``,
    arrays of the shape of ``t``.  Which formula is used follows
    :func:`characteristic_roots`, so the critical one is used within ``DAMPING_TOL``.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        Damping, N s/m.
    k : float
        Stiffness, N/m.
    x0 : float
        Initial position, m.
    xd0 : float
        Initial velocity, m/s.
    t : array_like
        Times, s, any shape.

    Returns
    -------
    x : numpy.ndarray, shape of ``t``
        Position, m.
    xd : numpy.ndarray, shape of ``t``
        Velocity, m/s.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``m`` is not > 0, or a value is not finite.

    Examples
    --------
    Critically damped:

    >>> x, xd = free_response(1, 8, 16, 1.0, 0.0, [0.0, 0.5])
    >>> x.round(4).tolist()             # (1 + 4 t) e^{-4 t}
    [1.0, 0.406]

    Underdamped (zeta = 0.25): at t = pi / omega_d the block has swung to the
    other side by the overshoot :func:`peak_overshoot` predicts:

    >>> x, _ = free_response(1, 2, 16, 1.0, 0.0, [np.pi / np.sqrt(15)])
    >>> round(float(x[0]), 6), round(-peak_overshoot(0.25), 6)
    (-0.444344, -0.444344)
    """
    m, b, k = _mbk(m, b, k)
    x0, xd0 = as_scalar(x0, "x0"), as_scalar(xd0, "xd0")
    t = check_finite(as_float_array(t, "t"), "t")
    s1, s2 = characteristic_roots(m, b, k)
    if s1 == s2:  # critically damped (or b = k = 0, a free mass)
        s = s1.real
        c1, c2 = x0, xd0 - s * x0
        e = np.exp(s * t)
        return (c1 + c2 * t) * e, (c2 + s * (c1 + c2 * t)) * e
    if s1.imag == 0:  # overdamped: two distinct real roots
        s1, s2 = s1.real, s2.real
        c1 = (xd0 - s2 * x0) / (s1 - s2)
        c2 = (s1 * x0 - xd0) / (s1 - s2)
        e1, e2 = np.exp(s1 * t), np.exp(s2 * t)
        return c1 * e1 + c2 * e2, c1 * s1 * e1 + c2 * s2 * e2
    lam, mu = s1.real, s1.imag  # underdamped
    c1, c2 = x0, (xd0 - lam * x0) / mu
    e, c, s = np.exp(lam * t), np.cos(mu * t), np.sin(mu * t)
    x = e * (c1 * c + c2 * s)
    xd = e * ((lam * c1 + mu * c2) * c + (lam * c2 - mu * c1) * s)
    return x, xd


def peak_overshoot(zeta: float) -> float:
    """The fractional overshoot exp(-pi zeta / sqrt(1 - zeta^2)) of an underdamped system, 0 for zeta >= 1.

    It is how far the response to x(0) = x0, x'(0) = 0 swings past the rest
    position, as a fraction of x0, at its first extreme t = pi / omega_d
    (equally, the overshoot of a step response) (Craig Sec. 9.2).

    Parameters
    ----------
    zeta : float
        Damping ratio, >= 0.

    Returns
    -------
    float
        The overshoot as a fraction of the initial offset, in [0, 1].

    Raises
    ------
    TypeError
        If ``zeta`` is not a real number.
    ValueError
        If ``zeta`` is negative or not finite.

    Examples
    --------
    >>> round(peak_overshoot(0.5), 4)
    0.163
    >>> peak_overshoot(0.0), peak_overshoot(1.0)   # undamped: a full swing; critical: none
    (1.0, 0.0)
    """
    zeta = as_nonnegative(zeta, "zeta")
    if zeta >= 1:
        return 0.0
    return math.exp(-math.pi * zeta / math.sqrt(1.0 - zeta * zeta))


# --------------------------------------------------------------------------
# gains (Craig eq. 9.35-9.38)
# --------------------------------------------------------------------------


def closed_loop(m: float, b: float, k: float, kp: float, kv: float) -> tuple[float, float]:
    """The closed loop of the PD law f = -kp x - kv x' on m x'' + b x' + k x = f.

    m x'' + (b + kv) x' + (k + kp) x = 0, that is b' = b + kv and
    k' = k + kp (Craig eq. 9.36-9.38).  Returns ``(b', k')``.  Gains that make
    b' or k' negative are rejected: the closed loop would then have a root in
    the right half-plane and the error would grow without bound.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        The plant's damping, N s/m.
    k : float
        The plant's stiffness, N/m.
    kp : float
        Position gain, N/m (may be negative if k + kp stays >= 0).
    kv : float
        Velocity gain, N s/m (may be negative if b + kv stays >= 0).

    Returns
    -------
    b_closed : float
        b' = b + kv, N s/m.
    k_closed : float
        k' = k + kp, N/m.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` is not > 0, a value is not finite, or b' or k' is negative.

    Examples
    --------
    >>> closed_loop(1, 1, 1, 15, 7)
    (8.0, 16.0)
    >>> closed_loop(1, 1, 1, 15, -2)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: kv = -2 makes b' = b + kv = 1 - 2 = -1 negative (Craig eq. 9.38): ...
    """
    m, b, k = _mbk(m, b, k)
    kp, kv = as_scalar(kp, "kp"), as_scalar(kv, "kv")
    bp, kpr = b + kv, k + kp
    if bp < 0:
        raise ValueError(
            f"kv = {kv:g} makes b' = b + kv = {b:g} {'+' if kv >= 0 else '-'} {abs(kv):g} = {bp:g} negative "
            "(Craig eq. 9.38): "
            "the closed loop would be unstable, its error growing instead of dying out"
        )
    if kpr < 0:
        raise ValueError(
            f"kp = {kp:g} makes k' = k + kp = {k:g} {'+' if kp >= 0 else '-'} {abs(kp):g} = {kpr:g} negative "
            "(Craig eq. 9.38): "
            "the closed loop would be unstable, pushed away from its set point"
        )
    return bp, kpr


def critical_gains(m: float, b: float, k: float, stiffness: float) -> tuple[float, float]:
    """PD gains that give the closed loop the stiffness k' = ``stiffness`` and critical damping.

    k' = k + kp and b' = b + kv = 2 sqrt(m k') (Craig eq. 9.37-9.38 with
    zeta = 1), so kp = k' - k and kv = 2 sqrt(m k') - b.  A gain may come out
    negative when the plant alone is already stiffer or more damped than
    asked; the closed loop is still the one requested.  Returns ``(kp, kv)``.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        The plant's damping, N s/m.
    k : float
        The plant's stiffness, N/m.
    stiffness : float
        The closed loop's stiffness k', N/m, > 0.

    Returns
    -------
    kp : float
        Position gain, N/m.
    kv : float
        Velocity gain, N s/m.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``stiffness`` is not > 0, or a value is not finite.

    Examples
    --------
    The notes' example, m = b = k = 1 and a closed-loop stiffness of 16:

    >>> critical_gains(1, 1, 1, 16)
    (15.0, 7.0)
    >>> classify(1, 1 + 7.0, 1 + 15.0)
    'critically damped'
    """
    m, b, k = _mbk(m, b, k)
    stiffness = as_positive(stiffness, "stiffness")
    return stiffness - k, 2.0 * math.sqrt(m * stiffness) - b


def gains_for(m: float, b: float, k: float, wn: float, zeta: float = 1.0) -> tuple[float, float]:
    """PD gains that place the closed loop at natural frequency ``wn`` (rad/s) and damping ratio ``zeta``.

    k' = m wn^2 and b' = 2 zeta m wn, so kp = m wn^2 - k and kv = 2 zeta m wn - b
    (Craig eq. 9.37-9.38).  Returns ``(kp, kv)``.  For the partitioned unit-mass
    servo (m = 1, b = k = 0) these are kp = wn^2 and kv = 2 zeta wn.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        The plant's damping, N s/m.
    k : float
        The plant's stiffness, N/m.
    wn : float
        The closed loop's natural frequency, rad/s, > 0.
    zeta : float, optional
        The closed loop's damping ratio, >= 0 (1: critical).

    Returns
    -------
    kp : float
        Position gain, N/m (1/s^2 for the unit-mass servo).
    kv : float
        Velocity gain, N s/m (1/s for the unit-mass servo).

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``wn`` is not > 0, ``zeta`` is negative, or a value is not finite.

    Examples
    --------
    >>> gains_for(1, 0, 0, 10)
    (100.0, 20.0)
    >>> kp, kv = gains_for(2, 1, 0, 5, zeta=0.5)
    >>> (kp, kv), damping_ratio(2, 1 + kv, kp)
    ((50.0, 9.0), 0.5)
    """
    m, b, k = _mbk(m, b, k)
    wn, zeta = as_positive(wn, "wn"), as_nonnegative(zeta, "zeta")
    return m * wn * wn - k, 2.0 * zeta * m * wn - b


def steady_state_error(kp: float, f_dist: float, m: float = 1.0, ki: float = 0.0) -> float:
    """The steady-state error of the partitioned servo under a constant disturbance (Craig eq. 9.55-9.56).

    With PD control, e'' + kv e' + kp e = f_dist / m settles where kp e = f_dist / m,
    so e = f_dist / (m kp): the notes' f_dist / kp for the unit mass.  With an
    integral term (ki > 0, eq. 9.57-9.59) it is 0.

    Parameters
    ----------
    kp : float
        The unit-mass servo's position gain, 1/s^2, > 0.
    f_dist : float
        The constant disturbance force, N, positive when it pushes towards -x
        (the module's sign convention).
    m : float, optional
        Mass, kg, > 0 (the model's mass alpha = m, assumed exact).
    ki : float, optional
        Integral gain, 1/s^3, >= 0.

    Returns
    -------
    float
        The error e = x_d - x at rest, m.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``kp`` or ``m`` is not > 0, ``ki`` is negative, or a value is not finite.

    Notes
    -----
    For a unit mass this is Craig's f_dist / kp.  robolib's gains are those
    of the unit-mass error equation (the servo part f' of Craig Sec. 9.5),
    so a mass m divides the disturbance: e = f_dist / (m kp).

    Examples
    --------
    >>> steady_state_error(10, 2.0)
    0.2
    >>> steady_state_error(10, 2.0, m=2.0), steady_state_error(10, 2.0, ki=5.0)
    (0.1, 0.0)
    """
    kp, f_dist, m = as_positive(kp, "kp"), as_scalar(f_dist, "f_dist"), as_positive(m, "m")
    if as_nonnegative(ki, "ki") > 0:
        return 0.0
    return f_dist / (m * kp)


def pid_roots(kp: float, kv: float, ki: float) -> np.ndarray:
    """Roots of s^3 + kv s^2 + kp s + ki = 0, the characteristic equation of the PID error (Craig eq. 9.59).

    Differentiating eq. 9.58 once removes the integral and the constant
    disturbance: e''' + kv e'' + kp e' + ki e = 0.  Returned sorted by real
    part, largest first.

    Parameters
    ----------
    kp : float
        Position gain, 1/s^2.
    kv : float
        Velocity gain, 1/s.
    ki : float
        Integral gain, 1/s^3.

    Returns
    -------
    numpy.ndarray of complex, shape (3,)
        The roots, 1/s, by decreasing real part (of a complex pair, the one
        with the positive imaginary part first).

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If a value is not finite.

    Examples
    --------
    (s + 1)(s + 2)(s + 3) = s^3 + 6 s^2 + 11 s + 6, and (s + 2)(s^2 + 2 s + 5)
    = s^3 + 4 s^2 + 9 s + 10:

    >>> (pid_roots(11, 6, 6).real.round(9) + 0.0).tolist()
    [-1.0, -2.0, -3.0]
    >>> [complex(round(r.real, 9), round(r.imag, 9) + 0.0) for r in pid_roots(9, 4, 10)]
    [(-1+2j), (-1-2j), (-2+0j)]
    """
    kp, kv, ki = as_scalar(kp, "kp"), as_scalar(kv, "kv"), as_scalar(ki, "ki")
    r = np.roots([1.0, kv, kp, ki]).astype(complex)
    return r[np.lexsort((-r.imag, -r.real))]


def pid_is_stable(kp: float, kv: float, ki: float) -> bool:
    """Whether every root of s^3 + kv s^2 + kp s + ki lies in the left half-plane (Craig eq. 9.59).

    The Routh-Hurwitz conditions for a cubic: kv > 0, kp > 0, ki > 0 and
    kv kp > ki.  With ki = 0 the cubic has a root at the origin: PD control
    seen through the differentiated equation, stable but keeping its offset.

    Parameters
    ----------
    kp : float
        Position gain, 1/s^2.
    kv : float
        Velocity gain, 1/s.
    ki : float
        Integral gain, 1/s^3.

    Returns
    -------
    bool
        True if all three roots have negative real parts.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If a value is not finite.

    Examples
    --------
    >>> pid_is_stable(11, 6, 6), pid_is_stable(1, 1, 2), pid_is_stable(11, 6, 0)
    (True, False, False)
    """
    kp, kv, ki = as_scalar(kp, "kp"), as_scalar(kv, "kv"), as_scalar(ki, "ki")
    return kv > 0 and kp > 0 and ki > 0 and kv * kp > ki


# --------------------------------------------------------------------------
# simulation
# --------------------------------------------------------------------------


@dataclass(frozen=True)
class Response:
    """Time histories of a servo simulation.

    ``x``, ``xd`` are the actual position and velocity, ``x_des``, ``xd_des``,
    ``xdd_des`` the reference, ``f`` the actuator force (or joint torques) and
    ``integral`` the running integral of the error (zeros without an
    integral term).  For an arm each is an array (N, n) and ``q``, ``qd`` are
    aliases of ``x``, ``xd``.  ``e`` and ``ed`` are the errors of eq. 9.2.

    Made by :func:`pd_control`, :func:`servo` and :func:`computed_torque`.

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Times, s.
    x, xd : numpy.ndarray, shape (N,) or (N, n)
        Position (m, or rad for a joint) and velocity (m/s or rad/s).
    x_des, xd_des, xdd_des : numpy.ndarray, shape of ``x``
        The reference: position, velocity and acceleration.
    f : numpy.ndarray, shape of ``x``
        The actuator force, N (joint torques, N m, for an arm).
    integral : numpy.ndarray, shape of ``x``
        The running integral of e, m s (rad s).
    label : str
        What was simulated, e.g. "PD servo".
    e, ed : numpy.ndarray, shape of ``x``
        The errors x_d - x and x_d' - x' (properties).

    Examples
    --------
    >>> r = servo(1.0, 0.0, 0.0, kp=100, kv=20, reference=1.0, x0=0.0, duration=1.0, dt=0.01)
    >>> r
    Response(PD servo, 101 samples over 1 s, x 101)
    >>> float(r.e[0]), bool(abs(r.e[-1]) < 1e-3)
    (1.0, True)
    """

    t: np.ndarray
    x: np.ndarray
    xd: np.ndarray
    x_des: np.ndarray
    xd_des: np.ndarray
    xdd_des: np.ndarray
    f: np.ndarray
    integral: np.ndarray
    label: str = ""

    @property
    def e(self) -> np.ndarray:
        """Position error e = x_d - x (Craig eq. 9.2)."""
        return self.x_des - self.x

    @property
    def ed(self) -> np.ndarray:
        """Velocity error e' = x_d' - x' (Craig eq. 9.2)."""
        return self.xd_des - self.xd

    @property
    def q(self) -> np.ndarray:
        """Alias of ``x``, the joint positions of an arm."""
        return self.x

    @property
    def qd(self) -> np.ndarray:
        """Alias of ``xd``, the joint rates of an arm."""
        return self.xd

    def __repr__(self):
        shape = "x".join(str(s) for s in np.shape(self.x))
        return f"Response({self.label or 'servo'}, {len(self.t)} samples over {self.t[-1]:g} s, x {shape})"


def time_grid(duration: float, dt: float) -> np.ndarray:
    """The fixed grid 0, dt, 2 dt, ..., N dt with N = round(duration / dt).

    Parameters
    ----------
    duration : float
        The time span, s, > 0.
    dt : float
        The step, s, > 0 and <= ``duration``.

    Returns
    -------
    numpy.ndarray, shape (N + 1,)
        The times, s.  When ``duration`` is not a whole number of steps the
        grid ends at N dt, the nearest multiple, not at ``duration``
        (unlike :func:`robolib.dynamics.simulate`, which refuses such a duration).

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is not > 0 or not finite, or ``dt`` > ``duration``.

    Examples
    --------
    >>> time_grid(1.0, 0.25).tolist()
    [0.0, 0.25, 0.5, 0.75, 1.0]
    >>> time_grid(1.0, 0.3).round(12).tolist()   # N = round(3.33) = 3
    [0.0, 0.3, 0.6, 0.9]
    """
    duration, dt = as_positive(duration, "duration"), as_positive(dt, "dt")
    if dt > duration:
        raise ValueError(f"dt must be <= duration, got dt = {dt:g} and duration = {duration:g}")
    n = int(round(duration / dt))
    return np.arange(n + 1) * dt


def rk4(fun: Callable[[float, np.ndarray], ArrayLike], y0: ArrayLike, t: ArrayLike) -> np.ndarray:
    """Integrate y' = fun(t, y) with the classic fourth-order Runge-Kutta scheme on the grid ``t``.

    ``y0`` is the state at t[0]; returns an array (len(t),) + y0.shape.  The
    local error is O(h^5), the global error O(h^4).  Each step is
    :func:`robolib.integrate.rk4_step`; the grid may be uneven.

    Parameters
    ----------
    fun : callable
        ``fun(t, y)``: the derivative at time t (s) of a state y of
        ``y0``'s shape, returned with that shape (or as many values).
    y0 : array_like
        The state at ``t[0]``, any shape, in its own units.
    t : array_like, shape (N,)
        Increasing times, s, at least 2.

    Returns
    -------
    numpy.ndarray, shape (N,) + y0.shape
        The state at each time.

    Raises
    ------
    TypeError
        If ``y0`` or ``t`` is not numeric.
    ValueError
        If ``y0`` or ``t`` is not finite, or ``t`` is not an increasing 1-D
        grid of at least 2 times.

    Examples
    --------
    y' = -y from 1 over 1 s in ten steps, against e^-1:

    >>> y = rk4(lambda t, y: -y, [1.0], np.linspace(0.0, 1.0, 11))
    >>> f"{y[-1, 0]:.6f} vs exp(-1) = {np.exp(-1.0):.6f}"
    '0.367880 vs exp(-1) = 0.367879'
    """
    y0 = check_finite(np.array(as_float_array(y0, "y0"), dtype=float), "y0")
    t = check_finite(as_float_array(t, "t"), "t")
    if t.ndim != 1 or len(t) < 2 or np.any(np.diff(t) <= 0):
        raise ValueError(f"t must be an increasing 1-D grid of at least 2 times, got shape {t.shape}")
    shape = y0.shape
    y = np.empty((len(t),) + shape)
    y[0] = y0
    for i in range(len(t) - 1):
        h, ti = t[i + 1] - t[i], t[i]

        def deriv(i, stage, yi):
            return np.ravel(fun(ti + 0.5 * h * stage, np.reshape(np.asarray(yi), shape)))

        y[i + 1] = np.reshape(rk4_step(deriv, i, y[i].ravel(), h), shape)
    return y


def _staged_reference(reference, t):
    """The reference at every RK4 stage of the grid t: arrays (N-1, 3) of x_d, x_d', x_d''.

    Stage 0 is the right limit at t_i, stage 1 the midpoint, stage 2 the left
    limit at t_{i+1}; the limits are taken a hair (1e-9 of a step) inside the step.
    """
    h = t[1] - t[0]
    # Why 1e-9 of a step: far enough inside that a reference defined piecewise (a cubic's
    # acceleration jumps at 0 and tf) takes the step's own piece, since 1e-9 h exceeds the spacing
    # of floats near t while t / h < 4e6 (over an hour at h = 1 ms); near enough that the value
    # there differs from the one-sided limit by about 1e-9 h times its rate, far below RK4's error.
    ts = t[:-1, None] + h * np.array([1e-9, 0.5, 1.0 - 1e-9])
    return tuple(a.reshape(ts.shape + a.shape[1:]) for a in _reference(reference, ts.ravel()))


def _reference(reference, t):
    """(x_d, x_d', x_d'') on the grid t from None, a constant set point or a callable."""
    if reference is None:
        z = np.zeros_like(t)
        return z, z.copy(), z.copy()
    if callable(reference):
        out = reference(t)
        if not (isinstance(out, tuple) and len(out) == 3):
            raise TypeError("reference(t) must return a tuple (x_d, xd_d, xdd_d)")
        arrs = []
        for name, a in zip(("x_d", "xd_d", "xdd_d"), out):
            a = check_finite(as_float_array(a, f"reference(t)'s {name}"), f"reference(t)'s {name}")
            if a.shape[: t.ndim] != t.shape:
                raise ValueError(f"reference(t)'s {name} must start with the shape of t, {t.shape}, got {a.shape}")
            arrs.append(a)
        return tuple(arrs)
    x = as_scalar(reference, "reference")
    return np.full_like(t, x), np.zeros_like(t), np.zeros_like(t)


def pd_control(
    m: float,
    b: float,
    k: float,
    kp: float,
    kv: float,
    x0: float,
    xd0: float = 0.0,
    f_dist: float = 0.0,
    duration: float = 3.0,
    dt: float = 1e-3,
) -> Response:
    """Simulate position regulation with the PD law f = -kp x - kv x' (Craig eq. 9.35-9.38).

    The plant is m x'' + b x' + k x = f - f_dist; the set point is x = 0, so
    the error is e = -x.  The closed loop is m x'' + b' x' + k' x = -f_dist
    with b' = b + kv, k' = k + kp, and gains that make either negative are
    rejected (:func:`closed_loop`).  Returns a :class:`Response`.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    b : float
        The plant's damping, N s/m.
    k : float
        The plant's stiffness, N/m.
    kp : float
        Position gain, N/m.
    kv : float
        Velocity gain, N s/m.
    x0 : float
        Initial position, m.
    xd0 : float, optional
        Initial velocity, m/s.
    f_dist : float, optional
        A constant disturbance force, N, pushing towards -x.
    duration : float, optional
        Simulated time, s, > 0 (rounded to a whole number of steps, :func:`time_grid`).
    dt : float, optional
        RK4 step, s, > 0.

    Returns
    -------
    Response
        With ``x_des`` = 0 and ``f`` = -kp x - kv x'.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m``, ``duration`` or ``dt`` is not > 0, ``dt`` > ``duration``,
        b' or k' is negative, or a value is not finite.

    Notes
    -----
    ``f_dist`` is subtracted in the plant (it pushes towards -x, like the
    weight of a vertical axis); a disturbance along +x is a negative ``f_dist``.

    Examples
    --------
    The notes' gains kp = 15, kv = 7 on m = b = k = 1 make the loop critically
    damped with k' = 16: the simulation follows the closed form (1 + 4t) e^{-4t}.

    >>> r = pd_control(1, 1, 1, 15, 7, x0=1.0, duration=1.0)
    >>> x_cf, _ = free_response(1, 8, 16, 1.0, 0.0, [1.0])
    >>> bool(abs(r.x[-1] - x_cf[0]) < 1e-9)
    True

    A constant disturbance leaves the block at x = -f_dist / k':

    >>> r = pd_control(1, 1, 1, 15, 7, x0=0.0, f_dist=4.0, duration=5.0, dt=0.01)
    >>> round(float(r.x[-1]), 6)
    -0.25
    """
    m, b, k = _mbk(m, b, k)
    kp, kv = as_scalar(kp, "kp"), as_scalar(kv, "kv")
    closed_loop(m, b, k, kp, kv)
    x0, xd0, f_dist = as_scalar(x0, "x0"), as_scalar(xd0, "xd0"), as_scalar(f_dist, "f_dist")
    t = time_grid(duration, dt)
    h = t[1] - t[0]

    def rhs(i, stage, y):
        x, v = y
        f = -kp * x - kv * v
        return [v, (f - f_dist - b * v - k * x) / m]

    y = integrate(rhs, [x0, xd0], len(t) - 1, h)
    x, v = y[:, 0], y[:, 1]
    z = np.zeros_like(t)
    return Response(t, x, v, z, z.copy(), z.copy(), -kp * x - kv * v, z.copy(), label="PD regulation")


def servo(
    m: float,
    b: float,
    k: float,
    kp: float,
    kv: float,
    ki: float = 0.0,
    reference: float | Callable[[np.ndarray], tuple[ArrayLike, ArrayLike, ArrayLike]] | None = None,
    x0: float | None = None,
    xd0: float | None = None,
    f_dist: float = 0.0,
    model: tuple[float, float, float] | None = None,
    duration: float = 3.0,
    dt: float = 1e-3,
) -> Response:
    """Simulate the partitioned servo f = alpha f' + beta on m x'' + b x' + k x = f - f_dist.

    The model-based part uses the model (m^, b^, k^) = ``model`` (default:
    the true m, b, k): alpha = m^, beta = b^ x' + k^ x (Craig Sec. 9.5).  The
    servo part is the trajectory-following law (Craig eq. 9.50, with
    eq. 9.57's integral term when ki > 0):

        f' = x_d'' + kv e' + kp e + ki * integral of e dt,

    so that with an exact model the error obeys e'' + kv e' + kp e + ki int e = f_dist / m
    (eq. 9.52-9.53 and 9.58).  Under a constant f_dist, PD settles at
    e = f_dist / (m kp) (eq. 9.56) and PID at e = 0.

    ``reference`` is None (hold x = 0), a number (a set point) or a callable
    t -> (x_d, x_d', x_d''), such as a :class:`Trajectory`.  The initial state
    defaults to the reference's, so that the error starts at zero.  Gains are
    those of the unit-mass system, whose b' = kv and k' = kp must not be
    negative (Craig eq. 9.38); ki must be >= 0.  Returns a :class:`Response`
    whose ``integral`` is the running integral of e.

    Parameters
    ----------
    m : float
        The true mass, kg, > 0.
    b : float
        The true damping, N s/m.
    k : float
        The true stiffness, N/m.
    kp : float
        Position gain of the unit-mass error equation, 1/s^2, >= 0.
    kv : float
        Velocity gain, 1/s, >= 0.
    ki : float, optional
        Integral gain, 1/s^3, >= 0.
    reference : None, float or callable, optional
        Hold x = 0, a set point (m), or ``reference(t)`` returning
        ``(x_d, x_d', x_d'')`` for an array of times t (s), each of t's shape.
    x0 : float, optional
        Initial position, m; default the reference's.
    xd0 : float, optional
        Initial velocity, m/s; default the reference's.
    f_dist : float, optional
        A constant disturbance force, N, pushing towards -x.
    model : tuple of 3 float, optional
        The controller's model (m^ kg > 0, b^ N s/m, k^ N/m); default exact.
    duration : float, optional
        Simulated time, s, > 0 (rounded to a whole number of steps, :func:`time_grid`).
    dt : float, optional
        RK4 step, s, > 0.

    Returns
    -------
    Response
        Label "PD servo" or "PID servo"; ``f`` the actuator force, N.

    Raises
    ------
    TypeError
        If an argument is not a real number, or ``reference(t)`` does not
        return a tuple of three arrays.
    ValueError
        If ``m`` or a model mass is not > 0, ``kp``, ``kv`` or ``ki`` is
        negative, ``model`` does not hold three values, ``duration`` or ``dt``
        is not > 0, ``dt`` > ``duration``, the reference's arrays do not have
        t's shape, or a value is not finite.

    Notes
    -----
    ``f_dist`` is subtracted in the plant (it pushes towards -x), so that the
    error equation is Craig's e'' + kv e' + kp e = f_dist (eq. 9.53) for a
    unit mass; a disturbance along +x is a negative ``f_dist``.  The gains are
    the unit-mass ones of the servo part f', as in Craig Sec. 9.5, not
    N/m and N s/m as in :func:`pd_control`.

    Examples
    --------
    With an exact model the error equation is homogeneous and starts at
    zero, so tracking a quintic leaves only the integrator's rounding
    (critically damped gains for wn = 10 rad/s):

    >>> kp, kv = gains_for(1, 0, 0, 10)
    >>> r = servo(2.0, 0.5, 3.0, kp, kv, reference=quintic_trajectory(0.0, 1.0, 1.0), duration=1.5)
    >>> r.label, bool(np.max(np.abs(r.e)) < 1e-9)
    ('PD servo', True)

    Under a constant disturbance PD settles at e = f_dist / (m kp) (Craig eq. 9.56),
    here 4 / (2 * 100) = 0.02:

    >>> r = servo(2.0, 0.5, 3.0, kp, kv, reference=1.0, f_dist=4.0, duration=3.0, dt=0.01)
    >>> round(float(r.e[-1]), 9), steady_state_error(kp, 4.0, m=2.0)
    (0.02, 0.02)

    An integral term removes it (eq. 9.57-9.59); its integral settles at
    f_dist / (m ki):

    >>> r = servo(2.0, 0.5, 3.0, kp, kv, ki=300.0, reference=1.0, f_dist=4.0, duration=6.0, dt=0.01)
    >>> r.label, bool(abs(r.e[-1]) < 1e-6), round(float(r.integral[-1]), 6)
    ('PID servo', True, 0.006667)
    """
    m, b, k = _mbk(m, b, k)
    kp, kv, ki = as_scalar(kp, "kp"), as_scalar(kv, "kv"), as_nonnegative(ki, "ki")
    closed_loop(1.0, 0.0, 0.0, kp, kv)
    f_dist = as_scalar(f_dist, "f_dist")
    if model is None:
        mh, bh, kh = m, b, k
    else:
        if len(model) != 3:
            raise ValueError(f"model must be (m, b, k), got {model!r}")
        mh, bh, kh = _mbk(*model)
    t = time_grid(duration, dt)
    n = len(t) - 1
    h = t[1] - t[0]
    xs, vs, as_ = (a.tolist() for a in _staged_reference(reference, t))
    xr, vr, ar = _reference(reference, t)
    x0 = float(xr[0]) if x0 is None else as_scalar(x0, "x0")
    xd0 = float(vr[0]) if xd0 is None else as_scalar(xd0, "xd0")

    def force(xd_, vd_, ad_, x, v, z):
        fprime = ad_ + kv * (vd_ - v) + kp * (xd_ - x) + ki * z
        return mh * fprime + bh * v + kh * x

    def rhs(i, stage, y):
        x, v, z = y
        xd_ = xs[i][stage]
        f = force(xd_, vs[i][stage], as_[i][stage], x, v, z)
        return [v, (f - f_dist - b * v - k * x) / m, xd_ - x]

    y = integrate(rhs, [x0, xd0, 0.0], n, h)
    x, v, z = y[:, 0], y[:, 1], y[:, 2]
    f = force(xr, vr, ar, x, v, z)
    label = "PID servo" if ki > 0 else "PD servo"
    return Response(t, x, v, xr, vr, ar, f, z, label=label)


# --------------------------------------------------------------------------
# computed-torque control of an arm
# --------------------------------------------------------------------------


def _joint_gains(g, n, name):
    """A gain per joint, as a list of floats: a number for every joint, or a vector of n, each >= 0."""
    g = as_float_array(g, name)
    if g.ndim == 0:
        g = np.full(n, float(g))
    if g.shape == (n,):
        check_finite(g, name)
        if np.any(g < 0):
            raise ValueError(
                f"{name} must be >= 0 on every joint (a negative gain makes b' or k' negative, Craig eq. 9.38), "
                f"got {g.tolist()}"
            )
        return g.tolist()
    raise ValueError(f"{name} must be a number or a vector of {n} joint gains, got shape {g.shape}")


def _computed_torque(dyn, q, qd, q_d, qd_d, qdd_d, kp, kv, g):
    """The computed-torque law on floats: M^(q) (q_d'' + Kv e' + Kp e) + V^(q, q') + G^(q).

    M^ a + V^ + G^ is the model's Newton-Euler torque for the acceleration a
    (Craig eq. 6.59), so one pass gives it without forming M^.
    """
    a = [c + v * (b1 - b0) + p * (a1 - a0) for c, v, b1, b0, p, a1, a0 in zip(qdd_d, kv, qd_d, qd, kp, q_d, q)]
    return dyn.torques(q, qd, a, g)


def _feedforward(dyn, q, qd, q_d, qd_d, qdd_d, kp, kv, g):
    """The feedforward law on floats: M^(q_d) q_d'' + V^(q_d, q_d') + G^(q_d) + Kp e + Kv e'."""
    tau = dyn.torques(q_d, qd_d, qdd_d, g)
    return [t + p * (a1 - a0) + v * (b1 - b0) for t, p, a1, a0, v, b1, b0 in zip(tau, kp, q_d, q, kv, qd_d, qd)]


def _gravity(gravity):
    """The gravity vector, shape (3,) and finite, as a tuple of floats."""
    g = as_float_array(gravity, "gravity")
    if g.shape != (3,):
        raise ValueError(f"gravity must have shape (3,), got shape {g.shape}")
    return tuple(check_finite(g, "gravity").tolist())


def _law_inputs(model, q, qd, q_d, qd_d, qdd_d, kp, kv, gravity):

    check_arm(model, "model")
    n = model.n
    vecs = []
    for name, v in (("q", q), ("qd", qd), ("q_d", q_d), ("qd_d", qd_d), ("qdd_d", qdd_d)):
        v = as_float_array(v, name)
        if v.shape != (n,):
            raise ValueError(f"{name} must have shape ({n},) for the model's {n} joints, got shape {v.shape}")
        vecs.append(check_finite(v, name))
    from .dynamics import FloatDynamics

    gains = _joint_gains(kp, n, "kp"), _joint_gains(kv, n, "kv")
    return (FloatDynamics(model), *(v.tolist() for v in vecs), *gains, _gravity(gravity))


def computed_torque_law(
    model: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    q_d: ArrayLike,
    qd_d: ArrayLike,
    qdd_d: ArrayLike,
    kp: ArrayLike,
    kv: ArrayLike,
    gravity: ArrayLike = (0.0, -9.81, 0.0),
) -> np.ndarray:
    """The computed-torque law at one instant: the joint torques it commands (Craig Sec. 9.5, for an arm).

    tau = M^(q) (q_d'' + Kv e' + Kp e) + V^(q, q') + G^(q), with e = q_d - q,

    the partitioned law f = alpha f' + beta with alpha = M^ and beta = V^ + G^
    computed from ``model``.  With an exact model each joint's error obeys
    e'' + kv e' + kp e = 0, decoupled from the others.

    Parameters
    ----------
    model : SerialArm
        The controller's model of the arm (its masses may be wrong).
    q, qd : array_like, shape (n,)
        The measured joint positions (rad or m) and rates (rad/s or m/s).
    q_d, qd_d, qdd_d : array_like, shape (n,)
        The desired positions, rates and accelerations (rad, rad/s, rad/s^2).
    kp, kv : float or array_like, shape (n,)
        The servo gains of the unit-mass error equation, >= 0 (Craig eq. 9.38):
        kp in 1/s^2, kv in 1/s; a number is used for every joint.
    gravity : array_like, shape (3,)
        Gravity in the base frame, m/s^2, pointing down.  The default is the
        notes' planar arms' (0, -9.81, 0), not :data:`robolib.dynamics.GRAVITY`.

    Returns
    -------
    numpy.ndarray, shape (n,)
        The joint torques (N m, or N for a prismatic joint).

    Raises
    ------
    TypeError
        If ``model`` is not a SerialArm.
    ValueError
        For a vector of the wrong shape, a non-finite value or a negative gain.

    Examples
    --------
    On the desired path at rest the law holds the arm against gravity only:

    >>> from robolib.models import planar_2link
    >>> from robolib.dynamics import gravity_terms
    >>> arm = planar_2link(1.0, 0.5, m1=2.0, m2=1.0)
    >>> q = [0.3, 0.2]
    >>> tau = computed_torque_law(arm, q, [0, 0], q, [0, 0], [0, 0], kp=100, kv=20)
    >>> bool(np.allclose(tau, gravity_terms(arm, q, (0, -9.81, 0)), rtol=0, atol=1e-12))
    True
    """
    return np.array(_computed_torque(*_law_inputs(model, q, qd, q_d, qd_d, qdd_d, kp, kv, gravity)))


def feedforward_law(
    model: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    q_d: ArrayLike,
    qd_d: ArrayLike,
    qdd_d: ArrayLike,
    kp: ArrayLike,
    kv: ArrayLike,
    gravity: ArrayLike = (0.0, -9.81, 0.0),
) -> np.ndarray:
    """The feedforward law at one instant: the model's torque along the desired path plus PD feedback.

    tau = M^(q_d) q_d'' + V^(q_d, q_d') + G^(q_d) + Kp e + Kv e',  e = q_d - q,

    the notes' eq. 9.1 evaluated on the desired path; with kp = kv = 0 it is
    the open-loop control of the notes' Step 2.  Its arguments, result and
    errors are those of :func:`computed_torque_law`, except that the gains
    are not multiplied by M^ (see ``kp, kv`` below).

    Parameters
    ----------
    model : SerialArm
        The controller's model of the arm.
    q, qd : array_like, shape (n,)
        The measured joint positions (rad or m) and rates (rad/s or m/s).
    q_d, qd_d, qdd_d : array_like, shape (n,)
        The desired positions, rates and accelerations.
    kp, kv : float or array_like, shape (n,)
        PD gains, >= 0.  Unlike in :func:`computed_torque_law` they are not
        multiplied by M: kp in N m/rad, kv in N m s/rad.
    gravity : array_like, shape (3,)
        Gravity in the base frame, m/s^2, pointing down.

    Returns
    -------
    numpy.ndarray, shape (n,)
        The joint torques (N m, or N for a prismatic joint).

    Raises
    ------
    TypeError
        If ``model`` is not a SerialArm.
    ValueError
        For a vector of the wrong shape, a non-finite value or a negative gain.

    Examples
    --------
    Off the path the feedback adds Kp e + Kv e' to the model's torque, whatever the arm's state:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.5)
    >>> on = feedforward_law(arm, [0.1, 0.2], [0, 0], [0.1, 0.2], [1, 0], [0, 2], kp=10, kv=4)
    >>> off = feedforward_law(arm, [0.0, 0.2], [0, 1], [0.1, 0.2], [1, 0], [0, 2], kp=10, kv=4)
    >>> (off - on).round(12).tolist()
    [1.0, -4.0]
    """
    return np.array(_feedforward(*_law_inputs(model, q, qd, q_d, qd_d, qdd_d, kp, kv, gravity)))


def computed_torque(
    arm: SerialArm,
    reference: Callable[[np.ndarray], tuple[ArrayLike, ArrayLike, ArrayLike]],
    kp: ArrayLike,
    kv: ArrayLike,
    q0: ArrayLike | None = None,
    qd0: ArrayLike | None = None,
    model: SerialArm | None = None,
    law: Literal["computed-torque", "feedforward"] = "computed-torque",
    gravity: ArrayLike = (0.0, -9.81, 0.0),
    duration: float | None = None,
    dt: float = 0.005,
) -> Response:
    """Simulate model-based control of ``arm`` following ``reference`` (the notes' eq. 9.1; Craig Ch. 10).

    The controller computes torques from ``model`` (an arm with the same
    joints whose masses may be wrong; by default ``arm`` itself), while the
    plant moves according to ``arm`` through :func:`robolib.dynamics.forward_dynamics`.

    * ``law="computed-torque"``: tau = M^(q) (q_d'' + Kv e' + Kp e) + V^(q, q') + G^(q),
      the partitioned law of Craig Sec. 9.5 for an arm.  With an exact model
      every joint's error obeys e'' + kv e' + kp e = 0, decoupled.
    * ``law="feedforward"``: tau = M^(q_d) q_d'' + V^(q_d, q_d') + G^(q_d) + Kp e + Kv e',
      the notes' eq. 9.1 evaluated along the desired path plus PD feedback;
      with Kp = Kv = 0 it is the open-loop control of the notes' Step 2.

    ``reference`` is a callable t -> (q_d, q_d', q_d''), such as a
    :class:`Trajectory`; ``kp`` and ``kv`` are numbers or per-joint vectors.
    The initial state defaults to the reference's.  ``duration`` defaults to
    the trajectory's ``tf`` plus half of it.  Integration is RK4 with step
    ``dt``.  Returns a :class:`Response` with arrays (N, n).

    Parameters
    ----------
    arm : SerialArm
        The plant, with its true mass properties.
    reference : callable
        ``reference(t)`` returning ``(q_d, q_d', q_d'')`` (rad, rad/s, rad/s^2)
        of shape (len(t), n) for an array of times t (s), such as a :class:`Trajectory`.
    kp, kv : float or array_like, shape (n,)
        Gains, >= 0: for "computed-torque" those of the unit-mass error
        equation (1/s^2, 1/s); for "feedforward" the PD gains (N m/rad, N m s/rad).
    q0, qd0 : array_like, shape (n,), optional
        Initial joint positions and rates; default the reference's at t = 0.
    model : SerialArm, optional
        The controller's model, with ``arm``'s number of joints; default ``arm``.
    law : {"computed-torque", "feedforward"}, optional
        The control law.
    gravity : array_like, shape (3,), optional
        Gravity in the base frame, m/s^2, pointing down (the notes' planar
        default (0, -9.81, 0)), for both the plant and the model.
    duration : float, optional
        Simulated time, s; default 1.5 ``reference.tf`` (1.5 s without a ``tf``).
    dt : float, optional
        RK4 step, s, > 0 and <= ``duration``.

    Returns
    -------
    Response
        Arrays (N, n): ``x`` (= ``q``), ``xd``, the reference, ``f`` the
        commanded joint torques (N m) and ``integral`` the trapezoidal running
        integral of e; ``label`` is the law.

    Raises
    ------
    TypeError
        If ``arm`` or ``model`` is not a SerialArm, ``reference`` is not
        callable or does not return a tuple of three arrays, or an argument is
        not numeric.
    ValueError
        If ``model`` has a different number of joints, ``law`` is unknown, a
        gain is negative or of the wrong shape, ``gravity`` is not of shape
        (3,), ``duration`` or ``dt`` is not > 0, ``dt`` > ``duration``, or a
        value is not finite.

    Examples
    --------
    With an exact model the two-link arm tracks a quintic to the
    integrator's accuracy; with a payload the model does not know about, it
    lags behind:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.5, m1=2.0, m2=1.0)
    >>> path = quintic_trajectory([0.0, 0.0], [1.0, -0.5], 1.0)
    >>> r = computed_torque(arm, path, kp=100, kv=20, duration=1.0, dt=0.01)
    >>> r.q.shape, bool(np.max(np.abs(r.e)) < 1e-6)
    ((101, 2), True)
    >>> heavy = planar_2link(1.0, 0.5, m1=2.0, m2=1.5)
    >>> r = computed_torque(heavy, path, kp=100, kv=20, model=arm, duration=1.0, dt=0.01)
    >>> bool(np.max(np.abs(r.e)) > 0.1)
    True
    """
    from .dynamics import FloatDynamics

    check_arm(arm)
    model = arm if model is None else model
    check_arm(model, "model")
    if model.n != arm.n:
        raise ValueError(f"model must have the arm's {arm.n} joints, got {model.n}")
    if law not in ("computed-torque", "feedforward"):
        raise ValueError(f"law must be 'computed-torque' or 'feedforward', got {law!r}")
    if not callable(reference):
        raise TypeError("reference must be a callable t -> (q_d, qd_d, qdd_d), such as a Trajectory")
    n = arm.n
    kp_list, kv_list = _joint_gains(kp, n, "kp"), _joint_gains(kv, n, "kv")
    g_list = _gravity(gravity)
    if duration is None:
        duration = 1.5 * getattr(reference, "tf", 1.0)
    t = time_grid(duration, dt)
    steps = len(t) - 1
    h = t[1] - t[0]
    staged = [np.asarray(a, dtype=float).reshape(steps, 3, n) for a in _staged_reference(reference, t)]
    qr, vr, ar = (np.asarray(a, dtype=float).reshape(len(t), n) for a in _reference(reference, t))
    q0 = qr[0].copy() if q0 is None else as_vector(q0, n, "q0")
    qd0 = vr[0].copy() if qd0 is None else as_vector(qd0, n, "qd0")

    law_fn = _computed_torque if law == "computed-torque" else _feedforward
    plant, controller = FloatDynamics(arm), FloatDynamics(model)
    staged = [a.tolist() for a in staged]

    def torque(q_d, qd_d, qdd_d, q, qd):
        return law_fn(controller, q, qd, q_d, qd_d, qdd_d, kp_list, kv_list, g_list)

    def rhs(i, stage, y):
        q, qd = y[:n], y[n:]
        tau = torque(staged[0][i][stage], staged[1][i][stage], staged[2][i][stage], q, qd)
        return qd + plant.accelerations(q, qd, tau, g_list)

    y = integrate(rhs, np.concatenate([q0, qd0]), steps, h)
    q, qd = y[:, :n], y[:, n:]
    lists = [a.tolist() for a in (qr, vr, ar, q, qd)]
    tau = np.array([torque(*(a[i] for a in lists)) for i in range(steps + 1)])
    e = qr - q
    z = np.concatenate([np.zeros((1, n)), np.cumsum(0.5 * h * (e[1:] + e[:-1]), axis=0)])
    return Response(t, q, qd, qr, vr, ar, tau, z, label=law)
