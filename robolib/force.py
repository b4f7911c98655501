"""Force control of manipulators (Craig, Chapter 11).

The module follows the chapter's order:

* **Natural and artificial constraints** (Craig Section 11.3) of a task, written in the
  compliance frame {C}: along each degree of freedom the task's geometry fixes
  either the velocity or the force (the natural constraint), and the
  controller is given the other (the artificial constraint).  A
  :class:`TaskConstraints` holds both, and :meth:`TaskConstraints.selection_matrix`
  gives the selection matrix S of the hybrid controller (1 on the axes under
  position control, 0 on those under force control) and I - S, which records
  the hybrid position/force control problem of Section 11.4.  Craig's
  examples are in :data:`TASKS` (:func:`task_constraints`).
* **Force control of a mass-spring system** (Section 11.5): a mass m pressing on an
  environment of stiffness k_e, m x'' + k_e x = f - f_dist, with the measured
  force f_e = k_e x.  :func:`force_law` is Craig's partitioned law at one
  instant; :func:`force_closed_loop`, :func:`force_steady_state_error`,
  :func:`critical_force_gains` and :func:`force_step_response` are its
  closed-loop facts; :func:`simulate_mass_spring` and :func:`force_control`
  step it with :mod:`robolib.integrate`.
* **The hybrid position/force control scheme** (Section 11.6, Raibert and Craig 1981) of a planar arm in
  contact with a stiff, frictionless :class:`Wall`: :func:`hybrid_law` at one
  instant, :func:`contact_torque` for the wall's push through J^T, and
  :func:`wall_task`, which simulates both with :func:`robolib.dynamics.simulate`.
* **Stiffness (impedance) control**, as industrial controllers do it (Section 11.7):
  :func:`impedance_law`, on the same wall task.

Sign conventions.  As everywhere in robolib (GUIDE section 3), a force at the
hand is the force the hand exerts *on the environment*.  The measured force
f_e is therefore positive when the hand presses into the wall, and the
environment pushes back on the hand with -f_e.  A force error is
e_f = f_d - f_e (like Craig's position error e = x_d - x), so a positive error
means the hand presses too lightly.  A disturbance f_dist is a force the
actuator must overcome, m x'' + k_e x = f - f_dist (Craig writes the plant as
f = m x'' + k_e x + f_dist).

The chapter's equations are cited by Craig's section (third edition:
11.1 introduction, 11.2 industrial robots in assembly tasks, 11.3 a framework
for control in partially constrained tasks, 11.4 the hybrid position/force
control problem, 11.5 force control of a mass-spring system, 11.6 the hybrid
position/force control scheme, 11.7 current industrial-robot control
schemes), since the notes, which number every other chapter's equations
after Craig, do not cover this one.
"""

from __future__ import annotations

import html
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_float_array, as_matrix, as_nonnegative, as_positive, as_scalar, as_vector, check_arm
from .integrate import integrate

if TYPE_CHECKING:
    from .kinematics import SerialArm

__all__ = [
    "AXES",
    "TaskConstraints",
    "TASKS",
    "task_constraints",
    "selection_matrix",
    "selection_in_base",
    "FEEDFORWARD",
    "force_law",
    "force_closed_loop",
    "force_steady_state_error",
    "critical_force_gains",
    "force_step_response",
    "position_servo_contact_force",
    "ForceResponse",
    "simulate_mass_spring",
    "force_control",
    "PLANAR_GRAVITY",
    "Wall",
    "TipState",
    "tip_kinematics",
    "planar2_ik",
    "contact_torque",
    "hybrid_law",
    "impedance_law",
    "impedance_setpoint",
    "WallRun",
    "wall_task",
]

# --------------------------------------------------------------------------
# natural and artificial constraints (Craig Section 11.3, a framework for control in partially constrained tasks)
# --------------------------------------------------------------------------

#: The six degrees of freedom of a task in its compliance frame {C}: translation
#: along, then rotation about, X_C, Y_C and Z_C.
AXES = ("x", "y", "z", "rx", "ry", "rz")

_KINDS = ("velocity", "force")


def _symbols(axis):
    """(velocity symbol, force symbol) of an axis, as text and as HTML."""
    if axis.startswith("r"):
        a = axis[1]
        return (f"ω_{a}", f"n_{a}"), (f"ω<sub>{a}</sub>", f"n<sub>{a}</sub>")
    return (f"v_{axis}", f"f_{axis}"), (f"v<sub>{axis}</sub>", f"f<sub>{axis}</sub>")


def _subscripts(text):
    """Names such as v_slide and X_C with their subscripts, in HTML."""
    return re.sub(r"\b([A-Za-z])_([A-Za-z0-9]+)\b", r"\1<sub>\2</sub>", text)


def _value_text(v):
    if isinstance(v, str):
        return v
    return f"{float(v):g}"


@dataclass(frozen=True)
class TaskConstraints:
    """The natural and artificial constraints of a task in its compliance frame {C}.

    Along each degree of freedom of {C} the contact fixes one of two things
    (Craig Section 11.3, natural and artificial constraints): either the hand
    cannot move, a **natural constraint on velocity** (v = 0 or omega = 0),
    or it cannot push, a **natural constraint on force** (f = 0 or n = 0,
    contact without friction).  The controller then prescribes the other
    quantity, the **artificial constraint**: a force (or moment) along an axis
    whose velocity is fixed, a velocity (a position trajectory) along an axis
    whose force is fixed.  So every axis carries exactly one natural and one
    artificial constraint, on complementary quantities.

    Parameters
    ----------
    name : str
        What the task is, e.g. "turning a crank".
    axes : sequence of str
        The degrees of freedom, a subset of :data:`AXES` without repeats, in
        order: ``"x"``, ``"y"``, ``"z"`` for translation along X_C, Y_C, Z_C
        and ``"rx"``, ``"ry"``, ``"rz"`` for rotation about them.
    natural : sequence of str
        For each axis, ``"velocity"`` when the environment fixes the velocity
        along it (to zero), ``"force"`` when it fixes the force (to zero).
    artificial : sequence of str or float
        For each axis, the value the controller gives the complementary
        quantity: a force (N) or moment (N m) on a ``"velocity"`` axis, a
        velocity (m/s or rad/s) on a ``"force"`` axis; a string such as
        ``"f_contact"`` names a symbol.
    frame : str, optional
        Where {C} is and how its axes point, in words.

    Raises
    ------
    TypeError
        If ``name`` or ``frame`` is not a string.
    ValueError
        If the three sequences differ in length or are empty, an axis is not
        one of :data:`AXES` or is repeated, or a kind is not "velocity" or "force".

    Examples
    --------
    A hand sliding along a frictionless wall, Y_C into the wall:

    >>> wall = TaskConstraints("sliding on a wall", ("x", "y"), ("force", "velocity"), ("v_slide", "f_d"))
    >>> print(wall)
    sliding on a wall
      axis  natural  artificial     control
      x     f_x = 0  v_x = v_slide  position
      y     v_y = 0  f_y = f_d      force
    >>> wall.selection_matrix().tolist()
    [[1.0, 0.0], [0.0, 0.0]]
    """

    name: str
    axes: tuple[str, ...]
    natural: tuple[str, ...]
    artificial: tuple[str | float, ...]
    frame: str = ""

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")
        if not isinstance(self.frame, str):
            raise TypeError(f"frame must be a string, got {type(self.frame).__name__}")
        for attr in ("axes", "natural", "artificial"):
            value = getattr(self, attr)
            if isinstance(value, (str, bytes)) or not isinstance(value, Sequence):
                raise TypeError(f"{attr} must be a sequence, one entry per axis, got {type(value).__name__}")
            object.__setattr__(self, attr, tuple(value))
        n = len(self.axes)
        if n == 0:
            raise ValueError("axes must name at least one degree of freedom, got none")
        if len(self.natural) != n or len(self.artificial) != n:
            raise ValueError(
                f"axes, natural and artificial must have one entry per axis, got {n}, {len(self.natural)} "
                f"and {len(self.artificial)}"
            )
        for a in self.axes:
            if a not in AXES:
                raise ValueError(f"axes must be taken from {AXES}, got {a!r}")
        if len(set(self.axes)) != n:
            raise ValueError(f"axes must not repeat, got {self.axes}")
        for a, kind in zip(self.axes, self.natural):
            if kind not in _KINDS:
                raise ValueError(f'natural constraint on axis {a!r} must be "velocity" or "force", got {kind!r}')
        for a, v in zip(self.axes, self.artificial):
            if not isinstance(v, str):
                as_scalar(v, f"artificial constraint on axis {a!r}")

    @property
    def position_axes(self) -> tuple[str, ...]:
        """The axes under position (velocity) control: those whose natural constraint is on force."""
        return tuple(a for a, k in zip(self.axes, self.natural) if k == "force")

    @property
    def force_axes(self) -> tuple[str, ...]:
        """The axes under force control: those whose natural constraint is on velocity."""
        return tuple(a for a, k in zip(self.axes, self.natural) if k == "velocity")

    def selection_matrix(self) -> np.ndarray:
        """S: diagonal, 1 on each axis under position control and 0 on each under force control.

        The hybrid controller (Raibert and Craig) applies S to the position
        servo's output and S' = I - S to the force servo's, so that each axis
        is servoed in exactly the quantity its artificial constraint names.

        Returns
        -------
        numpy.ndarray, shape (n, n)
            S, for the n axes in the order of ``axes``.

        Examples
        --------
        >>> task_constraints("peg-insertion").selection_matrix().diagonal().tolist()
        [0.0, 0.0, 1.0, 0.0, 0.0, 1.0]
        """
        return selection_matrix(self.natural)

    def rows(self) -> list[tuple[str, str, str, str]]:
        """One row per axis: (axis, natural constraint, artificial constraint, controlled quantity).

        Returns
        -------
        list of tuple of str
            E.g. ``("x", "f_x = 0", "v_x = v_slide", "position")``.

        Examples
        --------
        >>> TaskConstraints("pressing", ("y",), ("velocity",), (10.0,)).rows()
        [('y', 'v_y = 0', 'f_y = 10', 'force')]
        """
        out = []
        for a, kind, value in zip(self.axes, self.natural, self.artificial):
            (v_sym, f_sym), _ = _symbols(a)
            if kind == "velocity":
                out.append((a, f"{v_sym} = 0", f"{f_sym} = {_value_text(value)}", "force"))
            else:
                out.append((a, f"{f_sym} = 0", f"{v_sym} = {_value_text(value)}", "position"))
        return out

    def __str__(self) -> str:
        rows = self.rows()
        w = [max(len(r[i]) for r in rows) for i in range(3)]
        w = [max(4, w[0]), max(7, w[1]), max(10, w[2])]
        lines = [self.name, f"  {'axis':<{w[0]}}  {'natural':<{w[1]}}  {'artificial':<{w[2]}}  control"]
        for r in rows:
            lines.append(f"  {r[0]:<{w[0]}}  {r[1]:<{w[1]}}  {r[2]:<{w[2]}}  {r[3]}")
        return "\n".join(line.rstrip() for line in lines)

    def __repr__(self) -> str:
        return self.__str__()

    def _repr_html_(self) -> str:
        names = ("axis of {C}", "natural constraint", "artificial constraint", "controlled")
        head = "".join(f"<th>{h}</th>" for h in names)
        body = []
        for a, kind, value in zip(self.axes, self.natural, self.artificial):
            _, (v_sym, f_sym) = _symbols(a)
            text = _subscripts(html.escape(_value_text(value)))
            nat, art = (v_sym, f_sym) if kind == "velocity" else (f_sym, v_sym)
            ctrl = "force" if kind == "velocity" else "position"
            body.append(f"<tr><td>{a}</td><td>{nat} = 0</td><td>{art} = {text}</td><td>{ctrl}</td></tr>")
        caption = html.escape(self.name) + (f": {_subscripts(html.escape(self.frame))}" if self.frame else "")
        return (
            f'<table class="robolib-comparison robolib-constraints"><caption>{caption}</caption>'
            f"<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"
        )


#: Craig's example tasks (Section 11.3) and the wall of this chapter's simulation, in their compliance frames.
TASKS: dict[str, TaskConstraints] = {
    "crank": TaskConstraints(
        "turning a crank",
        AXES,
        ("velocity", "force", "velocity", "velocity", "velocity", "force"),
        (0, "r α", 0, 0, 0, "α"),
        frame="{C} at the handle, Z_C along the handle's axis (parallel to the crank's), "
        "X_C along the lever, away from the crank's axis, Y_C tangent to the handle's circle",
    ),
    "peg-sliding": TaskConstraints(
        "sliding a peg on a surface",
        AXES,
        ("force", "force", "velocity", "velocity", "velocity", "force"),
        (0, "v_slide", "f_contact", 0, 0, 0),
        frame="{C} at the centre of the peg's end face, Z_C along the peg's axis, into the surface; "
        "the peg slides along Y_C, towards the hole",
    ),
    "peg-insertion": TaskConstraints(
        "inserting a peg in a hole",
        AXES,
        ("velocity", "velocity", "force", "velocity", "velocity", "force"),
        (0, 0, "v_insert", 0, 0, 0),
        frame="{C} at the centre of the peg's end face, Z_C along the hole's axis, into the hole",
    ),
    "wall": TaskConstraints(
        "sliding along a wall while pressing on it (planar)",
        ("x", "y"),
        ("force", "velocity"),
        ("v_slide", "f_d"),
        frame="{C} at the contact, X_C along the wall, Y_C into the wall",
    ),
}


def task_constraints(name: str) -> TaskConstraints:
    """One of :data:`TASKS`: ``"crank"``, ``"peg-sliding"``, ``"peg-insertion"`` or ``"wall"``.

    Parameters
    ----------
    name : str
        The task's key.

    Returns
    -------
    TaskConstraints

    Raises
    ------
    ValueError
        If there is no task of that name (the message lists them).

    Examples
    --------
    Turning a crank: the handle can move only along the tangent of its circle
    and spin about its own axis, so those two axes are servoed in position:

    >>> crank = task_constraints("crank")
    >>> crank.position_axes, crank.force_axes
    (('y', 'rz'), ('x', 'z', 'rx', 'ry'))
    """
    if name not in TASKS:
        raise ValueError(f"name must be one of {', '.join(TASKS)}, got {name!r}")
    return TASKS[name]


def selection_matrix(natural: TaskConstraints | Sequence[str]) -> np.ndarray:
    """The selection matrix S of a task: diagonal, 1 where position is controlled, 0 where force is.

    An axis whose natural constraint is on force (the hand is free to move
    along it) is servoed in position, S_ii = 1; an axis whose natural
    constraint is on velocity is servoed in force, S_ii = 0.  The force part
    of the hybrid controller uses S' = I - S.  S is a projector: S S = S,
    S (I - S) = 0.

    Parameters
    ----------
    natural : TaskConstraints or sequence of str
        A task, or the kind of each axis' natural constraint, "velocity" or "force".

    Returns
    -------
    numpy.ndarray, shape (n, n)
        S, float, with ones and zeros on its diagonal.

    Raises
    ------
    TypeError
        If ``natural`` is not a task or a sequence of strings.
    ValueError
        If it is empty or a kind is not "velocity" or "force".

    Examples
    --------
    >>> S = selection_matrix(["force", "velocity", "force"])
    >>> S.diagonal().tolist(), (np.eye(3) - S).diagonal().tolist()
    ([1.0, 0.0, 1.0], [0.0, 1.0, 0.0])
    """
    if isinstance(natural, TaskConstraints):
        natural = natural.natural
    if isinstance(natural, (str, bytes)) or not isinstance(natural, Sequence):
        raise TypeError(f"natural must be a TaskConstraints or a sequence of kinds, got {type(natural).__name__}")
    if len(natural) == 0:
        raise ValueError("natural must name the constraint of at least one axis, got none")
    for i, kind in enumerate(natural):
        if kind not in _KINDS:
            raise ValueError(f'natural[{i}] must be "velocity" or "force", got {kind!r}')
    return np.diag([1.0 if kind == "force" else 0.0 for kind in natural])


def _check_selection(S, n=None, name="selection"):
    S = as_float_array(S, name)
    if S.ndim != 2 or S.shape[0] != S.shape[1] or (n is not None and S.shape != (n, n)):
        want = f"({n}, {n})" if n is not None else "(n, n)"
        raise ValueError(f"{name} must have shape {want}, got shape {S.shape}")
    off = S - np.diag(np.diagonal(S))
    d = np.diagonal(S)
    if np.any(off != 0) or np.any((d != 0) & (d != 1)):
        raise ValueError(f"{name} must be diagonal with ones and zeros on its diagonal, got {S.tolist()}")
    return S


def selection_in_base(S: ArrayLike, R_0_C: ArrayLike) -> np.ndarray:
    """The selection matrix written in the base frame: R S R^T, the projector onto the position-controlled axes.

    For a 6 x 6 S (linear axes first) the rotation acts on both halves,
    diag(R, R) S diag(R, R)^T.  In the base frame S is no longer diagonal
    unless {C} is aligned with {0}, but it is still symmetric and a projector.

    Parameters
    ----------
    S : array_like, shape (n, n)
        The selection matrix in {C}: diagonal, ones and zeros.
    R_0_C : array_like, shape (n, n), or (3, 3) for n = 6
        The orientation of {C} in {0}: orthonormal (a rotation, or for a
        planar task the 2 x 2 block of one, which may have determinant -1).

    Returns
    -------
    numpy.ndarray, shape (n, n)

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If S is not a square 0/1 diagonal matrix, or ``R_0_C`` has the wrong
        shape or is not orthonormal (within 1e-9).

    Examples
    --------
    A wall tilted 30 degrees: position control along its tangent only.

    >>> c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    >>> S0 = selection_in_base(np.diag([1.0, 0.0]), [[c, -s], [s, c]])
    >>> S0.round(4).tolist(), bool(np.allclose(S0 @ S0, S0, rtol=0, atol=1e-12))
    ([[0.75, 0.433], [0.433, 0.25]], True)
    """
    S = _check_selection(S, name="S")
    n = S.shape[0]
    R = as_float_array(R_0_C, "R_0_C")
    m = 3 if n == 6 else n
    if R.shape != (m, m):
        raise ValueError(f"R_0_C must have shape ({m}, {m}) for a {n} x {n} S, got shape {R.shape}")
    R = as_matrix(R, (m, m), "R_0_C")
    if np.max(np.abs(R @ R.T - np.eye(m))) > 1e-9:
        raise ValueError(f"R_0_C must be orthonormal (max |R R^T - I| <= 1e-9), got {R.tolist()}")
    if n == 6:
        R = np.block([[R, np.zeros((3, 3))], [np.zeros((3, 3)), R]])
    return R @ S @ R.T


# --------------------------------------------------------------------------
# force control of a mass-spring system (Craig Section 11.5)
# --------------------------------------------------------------------------

#: The three choices of the feedforward term beta in the force law:
#: ``"desired"`` beta = f_d (Craig's choice), ``"measured"`` beta = f_e, ``"none"`` beta = 0.
FEEDFORWARD = ("desired", "measured", "none")


def _feedforward(feedforward):
    if feedforward not in FEEDFORWARD:
        raise ValueError(f"feedforward must be one of {FEEDFORWARD}, got {feedforward!r}")
    return feedforward


def force_law(
    f_e: float,
    xd: float,
    f_d: float,
    m: float,
    k_e: float,
    kpf: float,
    kvf: float,
    feedforward: Literal["desired", "measured", "none"] = "desired",
    fd_dot: float = 0.0,
    fd_ddot: float = 0.0,
) -> float:
    """Craig's force-control law for a mass on an environment spring, at one instant.

    The plant is m x'' + k_e x = f - f_dist with the measured force
    f_e = k_e x, so f = (m / k_e) f_e'' + f_e + f_dist.  Partitioning it
    (alpha = m / k_e) and servoing the force error e_f = f_d - f_e gives

        f = (m / k_e) [f_d'' + kvf e_f' + kpf e_f] + beta,

    with beta = f_d (``"desired"``, Craig's choice, which leaves the
    smaller steady-state error once the unknown f_dist is left out),
    beta = f_e (``"measured"``) or beta = 0 (``"none"``).  The rate of the
    measured force is noisy, so e_f' is formed as f_d' - k_e x' from the
    velocity, as Craig does: with a constant f_d the law is
    f = m (kpf e_f / k_e - kvf x') + f_d (Craig Section 11.5, force control of a
    mass-spring system).

    Parameters
    ----------
    f_e : float
        The measured force, N: what the mass exerts on the environment.
    xd : float
        The mass's velocity, m/s.
    f_d : float
        The desired force, N.
    m : float
        The controller's value of the mass, kg, > 0.
    k_e : float
        The controller's value of the environment's stiffness, N/m, > 0.
    kpf : float
        Force-error gain of the unit error equation, 1/s^2.
    kvf : float
        Force-rate gain, 1/s.
    feedforward : {"desired", "measured", "none"}, optional
        The term beta.
    fd_dot, fd_ddot : float, optional
        The desired force's rate (N/s) and second derivative (N/s^2); zero for a constant f_d.

    Returns
    -------
    float
        The actuator force f, N.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``k_e`` is not > 0, a value is not finite, or
        ``feedforward`` is unknown.

    Examples
    --------
    At rest with the force already right, the law supplies just f_d:

    >>> force_law(f_e=10.0, xd=0.0, f_d=10.0, m=2.0, k_e=5000.0, kpf=400.0, kvf=40.0)
    10.0

    Short of force by 1 N it pushes harder by (m / k_e) kpf = 0.16 N, plus the missing newton of beta = f_e:

    >>> round(force_law(9.0, 0.0, 10.0, 2.0, 5000.0, 400.0, 40.0, feedforward="measured"), 12)
    9.16
    """
    f_e, xd, f_d = as_scalar(f_e, "f_e"), as_scalar(xd, "xd"), as_scalar(f_d, "f_d")
    m, k_e = as_positive(m, "m"), as_positive(k_e, "k_e")
    kpf, kvf = as_scalar(kpf, "kpf"), as_scalar(kvf, "kvf")
    fd_dot, fd_ddot = as_scalar(fd_dot, "fd_dot"), as_scalar(fd_ddot, "fd_ddot")
    return _force_law(f_e, xd, f_d, m, k_e, kpf, kvf, _feedforward(feedforward), fd_dot, fd_ddot)


def _force_law(f_e, xd, f_d, m, k_e, kpf, kvf, feedforward, fd_dot=0.0, fd_ddot=0.0):
    beta = f_d if feedforward == "desired" else (f_e if feedforward == "measured" else 0.0)
    return m / k_e * (fd_ddot + kvf * (fd_dot - k_e * xd) + kpf * (f_d - f_e)) + beta


def force_closed_loop(
    m: float, k_e: float, kpf: float, kvf: float, feedforward: Literal["desired", "measured", "none"] = "desired"
) -> tuple[float, float]:
    """The closed loop of :func:`force_law` on its own plant: e_f'' + b' e_f' + k' e_f = (k_e / m) r.

    With the controller's m and k_e equal to the plant's and a constant f_d:

    * ``"measured"`` (beta = f_e): b' = kvf, k' = kpf, r = f_dist;
    * ``"desired"`` (beta = f_d): b' = kvf, k' = kpf + k_e / m, r = f_dist;
    * ``"none"`` (beta = 0): b' = kvf, k' = kpf + k_e / m, r = f_d + f_dist.

    The characteristic equation is s^2 + b' s + k' = 0.  With beta = f_d the
    environment's own stiffness adds k_e / m to the loop's (Craig Section 11.5,
    force control of a mass-spring system).

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    k_e : float
        Environment stiffness, N/m, > 0.
    kpf, kvf : float
        The law's gains, 1/s^2 and 1/s.
    feedforward : {"desired", "measured", "none"}, optional
        The law's term beta.

    Returns
    -------
    b_closed : float
        b', 1/s.
    k_closed : float
        k', 1/s^2.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``k_e`` is not > 0, ``feedforward`` is unknown, or b' or
        k' is negative (a root in the right half-plane: unstable).

    Examples
    --------
    >>> force_closed_loop(2.0, 5000.0, 400.0, 40.0)
    (40.0, 2900.0)
    >>> force_closed_loop(2.0, 5000.0, 400.0, 40.0, feedforward="measured")
    (40.0, 400.0)
    """
    m, k_e = as_positive(m, "m"), as_positive(k_e, "k_e")
    kpf, kvf = as_scalar(kpf, "kpf"), as_scalar(kvf, "kvf")
    feedforward = _feedforward(feedforward)
    b_closed = kvf
    k_closed = kpf if feedforward == "measured" else kpf + k_e / m
    if b_closed < 0:
        raise ValueError(f"kvf = {kvf:g} makes b' = kvf negative: the force loop would be unstable")
    if k_closed < 0:
        raise ValueError(
            f"kpf = {kpf:g} makes k' = {k_closed:g} negative: the force loop would be unstable, "
            "the error growing instead of dying out"
        )
    return b_closed, k_closed


def force_steady_state_error(
    m: float,
    k_e: float,
    kpf: float,
    f_d: float = 0.0,
    f_dist: float = 0.0,
    feedforward: Literal["desired", "measured", "none"] = "desired",
) -> float:
    """The force error e_f = f_d - f_e at rest under a constant f_d and f_dist (Craig Section 11.5).

    With alpha = m kpf / k_e:

    * ``"measured"``: e_f = f_dist / alpha;
    * ``"desired"``: e_f = f_dist / (1 + alpha), smaller, which is why Craig feeds f_d forward;
    * ``"none"``: e_f = (f_d + f_dist) / (1 + alpha): even without a disturbance
      the force falls short.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    k_e : float
        Environment stiffness, N/m, > 0.
    kpf : float
        Force-error gain, 1/s^2; > 0 for ``"measured"`` (else >= -k_e / m).
    f_d : float, optional
        Desired force, N.
    f_dist : float, optional
        Disturbance, N, a load the actuator must overcome.
    feedforward : {"desired", "measured", "none"}, optional

    Returns
    -------
    float
        e_f at rest, N.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``k_e`` is not > 0, ``feedforward`` is unknown, or the
        loop's stiffness k' is not > 0 (no rest state).

    Examples
    --------
    m = 2 kg, k_e = 5000 N/m, kpf = 400 / s^2: alpha = 0.16.  A 1 N disturbance:

    >>> round(force_steady_state_error(2.0, 5000.0, 400.0, f_dist=1.0, feedforward="measured"), 12)
    6.25
    >>> round(force_steady_state_error(2.0, 5000.0, 400.0, f_dist=1.0), 12)
    0.862068965517
    >>> round(force_steady_state_error(2.0, 5000.0, 400.0, f_d=10.0, feedforward="none"), 12)
    8.620689655172
    """
    m, k_e, kpf = as_positive(m, "m"), as_positive(k_e, "k_e"), as_scalar(kpf, "kpf")
    f_d, f_dist = as_scalar(f_d, "f_d"), as_scalar(f_dist, "f_dist")
    feedforward = _feedforward(feedforward)
    k_closed = kpf if feedforward == "measured" else kpf + k_e / m
    if not k_closed > 0:
        raise ValueError(
            f"the loop's stiffness k' = {k_closed:g} must be > 0 for a rest state "
            f"(kpf = {kpf:g} with feedforward {feedforward!r})"
        )
    forcing = f_dist + (f_d if feedforward == "none" else 0.0)
    return k_e / m * forcing / k_closed


def critical_force_gains(
    m: float, k_e: float, kpf: float, feedforward: Literal["desired", "measured", "none"] = "desired"
) -> tuple[float, float]:
    """The force gains (kpf, kvf) that make the force loop critically damped in an environment of stiffness k_e.

    kvf = 2 sqrt(k'), with k' = kpf + k_e / m (beta = f_d or 0) or k' = kpf
    (beta = f_e), from s^2 + kvf s + k' = 0 with a repeated root.  With
    beta = f_d the damping that is critical depends on the environment: the
    same gains ring on a stiffer surface.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    k_e : float
        Environment stiffness, N/m, > 0.
    kpf : float
        The chosen force-error gain, 1/s^2.
    feedforward : {"desired", "measured", "none"}, optional

    Returns
    -------
    kpf : float
        As given, 1/s^2.
    kvf : float
        1/s.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``m`` or ``k_e`` is not > 0, ``feedforward`` is unknown, or k' is not > 0.

    Examples
    --------
    >>> critical_force_gains(2.0, 5000.0, 400.0, feedforward="measured")
    (400.0, 40.0)
    >>> kpf, kvf = critical_force_gains(2.0, 5000.0, 400.0)      # 2 sqrt(400 + 2500)
    >>> round(kvf, 6)
    107.703296
    """
    m, k_e, kpf = as_positive(m, "m"), as_positive(k_e, "k_e"), as_scalar(kpf, "kpf")
    feedforward = _feedforward(feedforward)
    k_closed = kpf if feedforward == "measured" else kpf + k_e / m
    if not k_closed > 0:
        raise ValueError(f"the loop's stiffness k' = {k_closed:g} must be > 0 for a critically damped loop")
    return kpf, 2.0 * math.sqrt(k_closed)


def force_step_response(
    m: float,
    k_e: float,
    kpf: float,
    kvf: float,
    f_d: float,
    t: ArrayLike,
    x0: float = 0.0,
    xd0: float = 0.0,
    f_dist: float = 0.0,
    feedforward: Literal["desired", "measured", "none"] = "desired",
) -> np.ndarray:
    """The measured force f_e(t) under :func:`force_law` with a constant f_d, in closed form.

    The error obeys e'' + b' e' + k' e = (k_e / m) r (:func:`force_closed_loop`),
    so e(t) = e_ss + (the free response of s^2 + b' s + k' from
    e(0) - e_ss, e'(0)), with e(0) = f_d - k_e x0, e'(0) = -k_e xd0 and
    e_ss from :func:`force_steady_state_error`; f_e = f_d - e.  The free
    response is :func:`robolib.control.free_response`.  The controller's m
    and k_e are the plant's, and the environment is a linear spring that
    also pulls (Craig's model).

    Parameters
    ----------
    m, k_e, kpf, kvf : float
        As :func:`force_closed_loop`.
    f_d : float
        Desired force, N, constant from t = 0.
    t : array_like
        Times, s, any shape.
    x0, xd0 : float, optional
        Initial position (m) and velocity (m/s) of the mass.
    f_dist : float, optional
        Constant disturbance, N.
    feedforward : {"desired", "measured", "none"}, optional

    Returns
    -------
    numpy.ndarray, shape of ``t``
        f_e(t), N.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        As :func:`force_closed_loop` and :func:`force_steady_state_error`.

    Examples
    --------
    Critically damped with beta = f_e (k' = 400, b' = 40): from rest in
    light contact, f_e = f_d (1 - (1 + 20 t) e^(-20 t)):

    >>> f = force_step_response(2.0, 5000.0, 400.0, 40.0, 10.0, [0.0, 0.1], feedforward="measured")
    >>> f.round(6).tolist(), round(10 * (1 - 3 * float(np.exp(-2.0))), 6)
    ([0.0, 5.939942], 5.939942)
    """
    from .control import free_response

    b_closed, k_closed = force_closed_loop(m, k_e, kpf, kvf, feedforward)
    f_d, x0, xd0 = as_scalar(f_d, "f_d"), as_scalar(x0, "x0"), as_scalar(xd0, "xd0")
    e_ss = force_steady_state_error(m, k_e, kpf, f_d, f_dist, feedforward)
    e0, ed0 = f_d - k_e * x0, -k_e * xd0
    e, _ = free_response(1.0, b_closed, k_closed, e0 - e_ss, ed0, t)
    return f_d - (e_ss + e)


def position_servo_contact_force(k_servo: float, k_e: float, error: ArrayLike) -> float | np.ndarray:
    """The force a position servo presses with when its set point lies ``error`` inside a surface.

    The servo's stiffness k_servo and the environment's k_e act in series: at
    rest k_servo (error - x) = k_e x, so the force is
    f = k_servo k_e / (k_servo + k_e) * error.  A set point outside the
    surface (error <= 0) does not reach it: f = 0.  This is why position
    control alone fails in contact: a stiff servo on a stiff surface turns a
    small position error into a large force.

    Parameters
    ----------
    k_servo : float
        The position servo's stiffness at the hand, N/m, > 0.
    k_e : float
        The environment's stiffness, N/m, > 0.
    error : float or array_like
        How far the set point lies inside the surface, m.

    Returns
    -------
    float or numpy.ndarray
        The contact force, N (the shape of ``error``).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If a stiffness is not > 0 or a value is not finite.

    Examples
    --------
    A servo of 1e5 N/m, a steel fixture of 1e6 N/m and a 1 mm error:

    >>> round(position_servo_contact_force(1e5, 1e6, 1e-3), 4)
    90.9091
    """
    k_servo, k_e = as_positive(k_servo, "k_servo"), as_positive(k_e, "k_e")
    err = as_float_array(error, "error")
    if not np.all(np.isfinite(err)):
        raise ValueError(f"error must be finite, got {err!r}")
    f = k_servo * k_e / (k_servo + k_e) * np.maximum(err, 0.0)
    return float(f) if f.ndim == 0 else f


@dataclass
class ForceResponse:
    """Time histories of a mass pressing on an environment spring.

    Made by :func:`simulate_mass_spring` and :func:`force_control`.

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Times, s.
    x, xd : numpy.ndarray, shape (N,)
        The mass's position (m; > 0 presses into the environment) and velocity (m/s).
    f : numpy.ndarray, shape (N,)
        The actuator force, N.
    f_e : numpy.ndarray, shape (N,)
        The measured force k_e x, N.
    f_d : numpy.ndarray or None
        The desired force, N, when there is one.
    label : str
        What was simulated.

    Examples
    --------
    >>> r = force_control(2.0, 5000.0, 400.0, 110.0, f_d=10.0, duration=0.5, dt=0.001)
    >>> r
    ForceResponse(force control (beta = f_d), 501 samples over 0.5 s)
    >>> bool(abs(r.e_f[-1]) < 1e-6)
    True
    """

    t: np.ndarray
    x: np.ndarray
    xd: np.ndarray
    f: np.ndarray
    f_e: np.ndarray
    f_d: np.ndarray | None = None
    label: str = ""

    @property
    def e_f(self) -> np.ndarray:
        """The force error f_d - f_e, N."""
        if self.f_d is None:
            raise ValueError("this response has no desired force, so no force error")
        return self.f_d - self.f_e

    def __repr__(self):
        return f"ForceResponse({self.label or 'mass-spring'}, {len(self.t)} samples over {self.t[-1]:g} s)"


def simulate_mass_spring(
    m: float,
    k_e: float,
    force: Callable[[float, float, float, float], float],
    duration: float,
    dt: float = 0.001,
    x0: float = 0.0,
    xd0: float = 0.0,
    f_dist: float = 0.0,
    contact: Literal["bilateral", "unilateral"] = "bilateral",
    label: str = "",
) -> ForceResponse:
    """Step a mass on an environment spring, m x'' + k_e x = f - f_dist, under a law f = force(t, x, x', f_e).

    The law is a function of one instant, given the time, the state and the
    measured force f_e = k_e x; the loop integrates with the RK4 step of
    :mod:`robolib.integrate` on a fixed grid.  ``contact="bilateral"`` is
    Craig's linear spring, which also pulls; ``"unilateral"`` only pushes
    (f_e = k_e max(x, 0)), as a real surface does.

    Parameters
    ----------
    m : float
        Mass, kg, > 0.
    k_e : float
        Environment stiffness, N/m, > 0.
    force : callable
        ``force(t, x, xd, f_e)`` returning the actuator force, N.
    duration : float
        Simulated time, s, > 0.
    dt : float, optional
        Step, s, > 0 and <= ``duration``.
    x0, xd0 : float, optional
        Initial position (m) and velocity (m/s).
    f_dist : float, optional
        Constant disturbance, N.
    contact : {"bilateral", "unilateral"}, optional
    label : str, optional
        A name for the response.

    Returns
    -------
    ForceResponse
        Without a desired force (``f_d`` None).

    Raises
    ------
    TypeError
        If ``force`` is not callable or an argument is not a real number.
    ValueError
        If a parameter is out of range, ``contact`` is unknown, or the law
        returns a value that is not finite.

    Examples
    --------
    A PD position servo (kp = 1e5 N/m) whose set point lies 1 mm inside a
    1e6 N/m surface settles at the series-spring force:

    >>> law = lambda t, x, xd, f_e: 1e5 * (1e-3 - x) - 600.0 * xd
    >>> r = simulate_mass_spring(1.0, 1e6, law, duration=0.2, dt=1e-4)
    >>> round(float(r.f_e[-1]), 3), round(position_servo_contact_force(1e5, 1e6, 1e-3), 3)
    (90.909, 90.909)
    """
    from .control import time_grid

    m, k_e = as_positive(m, "m"), as_positive(k_e, "k_e")
    x0, xd0, f_dist = as_scalar(x0, "x0"), as_scalar(xd0, "xd0"), as_scalar(f_dist, "f_dist")
    if not callable(force):
        raise TypeError(f"force must be a callable force(t, x, xd, f_e), got {type(force).__name__}")
    if contact not in ("bilateral", "unilateral"):
        raise ValueError(f'contact must be "bilateral" or "unilateral", got {contact!r}')
    t = time_grid(duration, dt)
    h = float(t[1] - t[0])
    pushes_only = contact == "unilateral"

    def sensed(x):
        return k_e * (max(x, 0.0) if pushes_only else x)

    def law(tt, x, v):
        f = force(tt, x, v, sensed(x))
        try:
            f = float(f)
        except (TypeError, ValueError):
            raise TypeError(f"force(t, x, xd, f_e) must return a number, got {type(f).__name__}") from None
        if not math.isfinite(f):
            raise ValueError(f"force(t, x, xd, f_e) returned {f} at t = {tt:g} s")
        return f

    def rhs(i, stage, y):
        x, v = y
        f = law((i + 0.5 * stage) * h, x, v)
        return [v, (f - f_dist - sensed(x)) / m]

    y = integrate(rhs, [x0, xd0], len(t) - 1, h)
    x, xd = y[:, 0], y[:, 1]
    f_e = np.array([sensed(v) for v in x])
    f = np.array([law(tt, a, b) for tt, a, b in zip(t, x, xd)])
    return ForceResponse(t, x, xd, f, f_e, None, label)


def force_control(
    m: float,
    k_e: float,
    kpf: float,
    kvf: float,
    f_d: float,
    duration: float = 1.0,
    dt: float = 0.001,
    x0: float = 0.0,
    xd0: float = 0.0,
    f_dist: float = 0.0,
    feedforward: Literal["desired", "measured", "none"] = "desired",
    model: tuple[float, float] | None = None,
    contact: Literal["bilateral", "unilateral"] = "bilateral",
) -> ForceResponse:
    """Simulate :func:`force_law` pressing a mass on an environment spring with a constant f_d.

    The plant is m x'' + k_e x = f - f_dist (Craig Section 11.5, force control of
    a mass-spring system); the law uses the controller's ``model`` = (m^, k_e^),
    by default the plant's own values, and the measured force f_e = k_e x.

    Parameters
    ----------
    m, k_e : float
        The plant: mass (kg) and environment stiffness (N/m), both > 0.
    kpf, kvf : float
        The law's gains, 1/s^2 and 1/s.
    f_d : float
        Desired force, N.
    duration, dt : float, optional
        Simulated time and RK4 step, s.
    x0, xd0 : float, optional
        Initial state: 0, 0 is light contact at rest, f_e = 0.
    f_dist : float, optional
        Constant disturbance, N.
    feedforward : {"desired", "measured", "none"}, optional
        The law's beta.
    model : (float, float), optional
        The controller's (m, k_e); default the plant's.
    contact : {"bilateral", "unilateral"}, optional
        As :func:`simulate_mass_spring`.

    Returns
    -------
    ForceResponse
        With ``f_d`` and the error ``e_f``.

    Raises
    ------
    TypeError, ValueError
        For a bad argument, as :func:`force_law` and :func:`simulate_mass_spring`.

    Examples
    --------
    The simulation matches the closed form of :func:`force_step_response`:

    >>> r = force_control(2.0, 5000.0, 400.0, 100.0, f_d=10.0, duration=0.3, dt=0.001)
    >>> exact = force_step_response(2.0, 5000.0, 400.0, 100.0, 10.0, r.t)
    >>> bool(np.max(np.abs(r.f_e - exact)) < 1e-6)
    True
    """
    m, k_e = as_positive(m, "m"), as_positive(k_e, "k_e")
    kpf, kvf, f_d = as_scalar(kpf, "kpf"), as_scalar(kvf, "kvf"), as_scalar(f_d, "f_d")
    feedforward = _feedforward(feedforward)
    if model is None:
        m_hat, k_hat = m, k_e
    else:
        if isinstance(model, (str, bytes)) or len(model) != 2:
            raise ValueError(f"model must be (m, k_e), got {model!r}")
        m_hat, k_hat = as_positive(model[0], "model m"), as_positive(model[1], "model k_e")

    def law(t, x, xd, f_e):
        return _force_law(f_e, xd, f_d, m_hat, k_hat, kpf, kvf, feedforward)

    beta = {"desired": "f_d", "measured": "f_e", "none": "0"}[feedforward]
    r = simulate_mass_spring(
        m, k_e, law, duration, dt, x0, xd0, f_dist, contact, label=f"force control (beta = {beta})"
    )
    r.f_d = np.full_like(r.t, f_d)
    return r


# --------------------------------------------------------------------------
# a planar arm in contact with a wall: hybrid and impedance control
# --------------------------------------------------------------------------

#: Gravity of the notes' planar arms, along -y of the base frame, m/s^2.
PLANAR_GRAVITY = (0.0, -9.81, 0.0)


@dataclass(frozen=True)
class Wall:
    """A flat, frictionless, stiff wall in the plane of a planar arm, and its compliance frame {C}.

    The wall is the line through ``point`` normal to ``normal``; ``normal``
    points *into* the wall, the direction in which the hand presses, and free
    space lies on the other side.  The wall is a spring of stiffness
    ``stiffness`` normal to itself that only pushes: when the hand's tip is
    a depth d > 0 inside, the hand exerts f_e = k_e d on the wall along
    ``normal`` and the wall pushes it back with -f_e.  Along the wall there
    is no friction.

    The compliance frame {C} sits at ``point``: X_C = ``tangent``, the normal
    turned by +90 degrees, along which the hand slides, and Y_C = ``normal``.
    Z_C = X_C x Y_C is then -z_0, so that {C} is right-handed:
    :attr:`R_0_C` is a proper rotation, and its 2 x 2 block :attr:`axes`
    maps {C}'s in-plane coordinates to {0}'s.

    Parameters
    ----------
    point : array_like, shape (2,)
        A point of the wall's surface in {0}, m.
    normal : array_like, shape (2,)
        Into the wall, in {0}; any length > 0 (it is normalised).
    stiffness : float
        k_e, N/m, > 0.

    Attributes
    ----------
    tangent : numpy.ndarray, shape (2,)
        X_C in {0}.
    axes : numpy.ndarray, shape (2, 2)
        Columns X_C, Y_C: the in-plane block of ^0_C R.
    R_0_C : numpy.ndarray, shape (3, 3)
        ^0_C R.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If a vector has the wrong shape, ``normal`` is zero, the stiffness is
        not > 0, or a value is not finite.

    Examples
    --------
    A table whose top is the line y = -0.5 m, below the arm: the hand presses down.

    >>> table = Wall(point=(0.0, -0.5), normal=(0.0, -1.0), stiffness=1e4)
    >>> s, d = table.coordinates([0.8, -0.501])
    >>> table.tangent.tolist(), round(s, 12), round(d, 12)
    ([1.0, 0.0], 0.8, 0.001)
    >>> round(table.force([0.8, -0.501]), 9), table.force([0.8, -0.4])
    (10.0, 0.0)
    """

    point: np.ndarray
    normal: np.ndarray
    stiffness: float
    tangent: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        p = as_vector(self.point, 2, "point")
        n = as_vector(self.normal, 2, "normal")
        norm = float(np.hypot(*n))
        if norm == 0.0:
            raise ValueError("normal must not be zero")
        n = n / norm
        object.__setattr__(self, "point", p)
        object.__setattr__(self, "normal", n)
        object.__setattr__(self, "stiffness", as_positive(self.stiffness, "stiffness"))
        object.__setattr__(self, "tangent", np.array([-n[1], n[0]]))

    @property
    def axes(self) -> np.ndarray:
        """The 2 x 2 matrix whose columns are X_C and Y_C in {0}."""
        return np.column_stack([self.tangent, self.normal])

    @property
    def R_0_C(self) -> np.ndarray:
        """^0_C R: X_C along the wall, Y_C into it, Z_C = -z_0."""
        R = np.zeros((3, 3))
        R[:2, :2] = self.axes
        R[2, 2] = self.tangent[0] * self.normal[1] - self.tangent[1] * self.normal[0]
        return R

    def coordinates(self, p: ArrayLike) -> tuple[float, float]:
        """(s, d): how far along X_C and how deep along Y_C the point ``p`` lies.

        s = X_C . (p - point) and d = Y_C . (p - point), the inverse of :meth:`point_at`.

        Parameters
        ----------
        p : array_like, shape (2,)
            A point in {0}, m.

        Returns
        -------
        s, d : float
            Along the wall and into it, m (d > 0 inside the wall).

        Examples
        --------
        A wall along the line x = 1 m, pressed in the +x direction: X_C is +y.

        >>> s, d = Wall((1.0, 0.0), (1.0, 0.0), 1e4).coordinates([1.002, 0.3])
        >>> round(s, 12), round(d, 12)
        (0.3, 0.002)
        """
        p = as_vector(p, 2, "p")
        r = p - self.point
        return float(r @ self.tangent), float(r @ self.normal)

    def point_at(self, s: float, d: float = 0.0) -> np.ndarray:
        """The point at s along the wall and depth d (m), in {0}: point + s X_C + d Y_C.

        Parameters
        ----------
        s : float
            Distance along X_C from the wall's point, m.
        d : float, optional
            Depth along Y_C, m (> 0 inside the wall).

        Returns
        -------
        numpy.ndarray, shape (2,)
            The point in {0}, m.

        Examples
        --------
        >>> Wall((1.0, 0.0), (1.0, 0.0), 1e4).point_at(0.3, 0.002).tolist()
        [1.002, 0.3]
        """
        return self.point + as_scalar(s, "s") * self.tangent + as_scalar(d, "d") * self.normal

    def force(self, p: ArrayLike) -> float:
        """f_e = k_e max(d, 0): the force, N, the hand at ``p`` (shape (2,), m) exerts on the wall along Y_C.

        The wall only pushes: outside it (d <= 0) the force is 0.

        Parameters
        ----------
        p : array_like, shape (2,)
            The hand's position in {0}, m.

        Returns
        -------
        float
            The force along Y_C, N, >= 0.

        Examples
        --------
        >>> wall = Wall((1.0, 0.0), (1.0, 0.0), 1e4)
        >>> round(wall.force([1.002, 0.3]), 9), wall.force([0.9, 0.3])
        (20.0, 0.0)
        """
        return self._force(as_vector(p, 2, "p"))

    def _force(self, p):
        """:meth:`force` without validating ``p``."""
        d = (p[0] - self.point[0]) * self.normal[0] + (p[1] - self.point[1]) * self.normal[1]
        return float(self.stiffness * d) if d > 0.0 else 0.0


class TipState(tuple):
    """(p, v, J, bias) of a planar arm's tip, as :func:`tip_kinematics` returns it.

    A tuple, so it unpacks as ``p, v, J, bias = state``, with each part also
    an attribute.  The tip's acceleration is J q'' + J' q' (Craig eq. 5.64
    differentiated), and ``bias`` is its second term.

    Parameters
    ----------
    p : numpy.ndarray, shape (2,)
        The tip's position in {0}, m.
    v : numpy.ndarray, shape (2,)
        Its velocity in {0}, v = J q', m/s.
    J : numpy.ndarray, shape (2, n)
        The Jacobian of the position (the x and y rows of Craig's eq. 5.64 form), m/rad.
    bias : numpy.ndarray, shape (2,)
        J' q', the tip's acceleration when q'' = 0, m/s^2.

    Examples
    --------
    >>> import numpy as np
    >>> state = TipState(np.array([1.8, 0.0]), np.array([0.0, 2.6]), np.array([[0.0, 0.0], [1.8, 0.8]]),
    ...                  np.array([-4.2, 0.0]))
    >>> p, v, J, bias = state
    >>> state.J.shape, state.bias.tolist(), p is state.p
    ((2, 2), [-4.2, 0.0], True)
    """

    __slots__ = ()

    def __new__(cls, p, v, J, bias):
        return super().__new__(cls, (p, v, J, bias))

    p = property(lambda self: self[0], doc="The tip's position in {0}, m, shape (2,).")
    v = property(lambda self: self[1], doc="The tip's velocity J q' in {0}, m/s, shape (2,).")
    J = property(lambda self: self[2], doc="The Jacobian of the tip's position, shape (2, n).")
    bias = property(lambda self: self[3], doc="J' q', the tip's acceleration when q'' = 0, m/s^2, shape (2,).")


def _check_planar(arm, name="model"):
    check_arm(arm, name)
    from .kinematics import link_frames

    if not all(link.is_revolute for link in arm.links):
        raise ValueError(f"{name} must have only revolute joints for the planar wall task")
    z = link_frames(arm, np.zeros(arm.n))[: arm.n, :3, 2]
    if np.max(np.abs(np.abs(z[:, 2]) - 1.0)) > 1e-9:
        raise ValueError(f"{name} must be planar: every joint axis along z_0, got axes {z.round(6).tolist()}")
    return arm


def _tip(arm, q, qd):
    """The planar tip kinematics from one call of link_frames (no validation), on Python floats."""
    from .kinematics import link_frames

    n = arm.n
    Ts = link_frames(arm, q, check=False)
    P = Ts[:, :2, 3].tolist()  # the joints' origins, then the tip
    sign = Ts[:n, 2, 2].tolist()  # each joint axis is +z_0 or -z_0
    qd = [float(v) for v in qd]
    tx, ty = P[-1]
    J = [[0.0] * n, [0.0] * n]
    bx = by = w = 0.0
    for j in range(n):
        J[0][j] = -(ty - P[j][1]) * sign[j]  # z_j x (tip - p_j), its x and y components
        J[1][j] = (tx - P[j][0]) * sign[j]
        w += sign[j] * qd[j]  # link j's angular velocity about z_0
        rx, ry = P[j + 1][0] - P[j][0], P[j + 1][1] - P[j][1]  # link j's extent, to the next joint or the tip
        bx -= w * w * rx  # w x (w x r) with q'' = 0
        by -= w * w * ry
    v = [sum(J[0][j] * qd[j] for j in range(n)), sum(J[1][j] * qd[j] for j in range(n))]
    return TipState(np.array([tx, ty]), np.array(v), np.array(J), np.array([bx, by]))


def tip_kinematics(arm: SerialArm, q: ArrayLike, qd: ArrayLike) -> TipState:
    """The tip's position, velocity, Jacobian and J' q' for a planar arm whose joint axes are all along z_0.

    Column j of J is z_j x (p_tip - p_j), restricted to x and y (the top rows
    of Craig's Jacobian, eq. 5.64 form); v = J q'.  With every axis
    parallel, link i turns at omega_i = q'_1 + ... + q'_i about z_0, so the
    tip's acceleration is J q'' + J' q' with J' q' = -sum_i omega_i^2 r_i,
    r_i the in-plane vector along link i.  The hybrid controller needs it to
    turn a Cartesian acceleration into joint accelerations.

    Parameters
    ----------
    arm : SerialArm
        A planar arm: revolute joints, every axis along +-z_0.
    q : array_like, shape (n,)
        Joint angles, rad.
    qd : array_like, shape (n,)
        Joint rates, rad/s.

    Returns
    -------
    TipState
        ``(p, v, J, bias)``: shapes (2,), (2,), (2, n), (2,).

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm or an argument is not numeric.
    ValueError
        If the arm is not planar, or ``q`` or ``qd`` has the wrong shape or is not finite.

    Examples
    --------
    The two-link arm stretched along x, both joints turning at 1 rad/s: the
    tip (at 1.8 m) is pulled towards the base by 1^2 * 1.0 + 2^2 * 0.8 = 4.2 m/s^2:

    >>> from robolib.models import planar_2link
    >>> state = tip_kinematics(planar_2link(1.0, 0.8), [0.0, 0.0], [1.0, 1.0])
    >>> state.p.tolist(), state.v.tolist(), (state.bias.round(12) + 0.0).tolist()
    ([1.8, 0.0], [0.0, 2.6], [-4.2, 0.0])
    """
    _check_planar(arm, "arm")
    q = as_vector(q, arm.n, "q")
    qd = as_vector(qd, arm.n, "qd")
    return _tip(arm, q, qd)


def planar2_ik(arm: SerialArm, p: ArrayLike, elbow: int = 1) -> np.ndarray:
    """Joint angles that put a planar two-joint arm's tip at ``p``, with the elbow on the side ``elbow``.

    A start from the law of cosines for the link lengths measured at q = 0
    (exact for :func:`robolib.models.planar_2link`), polished by Newton
    steps on the tip position, so arms with offsets work too.

    Parameters
    ----------
    arm : SerialArm
        A planar arm with two revolute joints.
    p : array_like, shape (2,)
        The tip's position in {0}, m.
    elbow : {1, -1}, optional
        The sign of the elbow angle q_2 for planar_2link (1: q_2 > 0).

    Returns
    -------
    numpy.ndarray, shape (2,)
        q, rad, with |fk(q) - p| < 1e-10 m.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm or ``p`` is not numeric.
    ValueError
        If the arm is not a planar two-joint arm, ``elbow`` is not +-1, or
        ``p`` is out of reach.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.8)
    >>> q = planar2_ik(arm, [1.0, 0.8])
    >>> bool(np.allclose(tip_kinematics(arm, q, [0, 0]).p, [1.0, 0.8], rtol=0, atol=1e-12)), bool(q[1] > 0)
    (True, True)
    """
    _check_planar(arm, "arm")
    if arm.n != 2:
        raise ValueError(f"arm must have 2 joints, got {arm.n}")
    p = as_vector(p, 2, "p")
    if elbow not in (1, -1):
        raise ValueError(f"elbow must be 1 or -1, got {elbow!r}")
    zero = np.zeros(2)
    P0 = _tip(arm, zero, zero)
    from .kinematics import link_frames

    joints = link_frames(arm, zero)[:, :2, 3]
    l1 = float(np.hypot(*(joints[1] - joints[0])))
    l2 = float(np.hypot(*(P0.p - joints[1])))
    r = p - joints[0]
    dist = float(np.hypot(*r))
    if dist > l1 + l2 + 1e-12 or dist < abs(l1 - l2) - 1e-12:
        raise ValueError(
            f"p = {p.tolist()} is out of reach: its distance {dist:.6g} m is outside "
            f"[{abs(l1 - l2):.6g}, {l1 + l2:.6g}] m"
        )
    c2 = np.clip((dist**2 - l1**2 - l2**2) / (2 * l1 * l2), -1.0, 1.0)
    q2 = elbow * math.acos(c2)
    q1 = math.atan2(r[1], r[0]) - math.atan2(l2 * math.sin(q2), l1 + l2 * math.cos(q2))
    q = np.array([q1, q2])
    for _ in range(30):  # Newton on the tip position: exact for planar_2link after the first step
        state = _tip(arm, q, zero)
        err = p - state.p
        if np.max(np.abs(err)) < 1e-13:
            break
        q = q + np.linalg.lstsq(state.J, err, rcond=None)[0]
    if np.max(np.abs(p - _tip(arm, q, zero).p)) > 1e-10:
        raise ValueError(f"p = {p.tolist()} could not be reached to 1e-10 m")
    return q


def _check_wall(wall):
    if not isinstance(wall, Wall):
        raise TypeError(f"wall must be a Wall, got {type(wall).__name__}")
    return wall


def contact_torque(arm: SerialArm, q: ArrayLike, wall: Wall) -> np.ndarray:
    """The joint torques with which the wall pushes on the arm: -J^T (f_e Y_C).

    The hand exerts f_e Y_C on the wall (:meth:`Wall.force`), the wall
    exerts the opposite on the hand, and a force at the tip acts on the
    joints through the transpose of the Jacobian (Craig eq. 5.96).  Add it to
    the controller's torque to simulate the contact.

    Parameters
    ----------
    arm : SerialArm
        A planar arm.
    q : array_like, shape (n,)
        Joint angles, rad.
    wall : Wall

    Returns
    -------
    numpy.ndarray, shape (n,)
        N m; zero when the tip is not inside the wall.

    Raises
    ------
    TypeError
        If ``arm`` or ``wall`` has the wrong type or ``q`` is not numeric.
    ValueError
        If the arm is not planar or ``q`` has the wrong shape.

    Examples
    --------
    The two-link arm stretched along x, its tip 1 mm inside a wall at
    x = 1.799 m that pushes it back with 10 N: the force points along both
    links, at both joints, so neither feels a torque.  A slanted wall through
    the same point meets the tip 0.6 mm deep and pushes with 6 N along
    -(0.6, 0.8), whose y part turns both joints: -1.8 * 4.8 and -0.8 * 4.8 N m.

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.8)
    >>> wall = Wall((1.799, 0.0), (1.0, 0.0), 1e4)
    >>> contact_torque(arm, [0.0, 0.0], wall).round(9).tolist()
    [0.0, 0.0]
    >>> contact_torque(arm, [0.0, 0.0], Wall((1.799, 0.0), (0.6, 0.8), 1e4)).round(6).tolist()
    [-8.64, -3.84]
    """
    _check_planar(arm, "arm")
    _check_wall(wall)
    q = as_vector(q, arm.n, "q")
    return _contact_torque(arm, q, wall)


def _contact_torque(arm, q, wall, state=None):
    if state is None:
        state = _tip(arm, q, np.zeros(arm.n))
    f_e = wall._force(state.p)
    return -state.J.T @ (f_e * wall.normal)


def _gain(x, name):
    return as_nonnegative(x, name)


def _in_frame(x, name):
    """A scalar (the Y_C component) or a 2-vector in {C}."""
    arr = as_float_array(x, name)
    if arr.ndim == 0:
        return np.array([0.0, as_scalar(float(arr), name)])
    return as_vector(arr, 2, name)


def _model_torques(model, q, qd, qdd, g):
    """M^(q) qdd + V^(q, qd) + G^(q) on floats: the model's Newton-Euler torque for qdd (Craig eq. 6.59),
    one pass with nothing checked and no M formed."""
    from .dynamics import FloatDynamics

    floats = [v.tolist() if isinstance(v, np.ndarray) else [float(c) for c in v] for v in (q, qd, qdd, g)]
    return FloatDynamics(model).torques(*floats)


def _check_wall_law(model, wall, q, qd, p_d, v_d):
    """The checks :func:`hybrid_law` and :func:`impedance_law` share: a planar two-joint model, a
    :class:`Wall`, the measured joint state and the desired tip position and velocity in {0}."""
    _check_planar(model, "model")
    if model.n != 2:
        raise ValueError(f"model must have 2 joints for the planar wall task, got {model.n}")
    _check_wall(wall)
    q, qd = as_vector(q, 2, "q"), as_vector(qd, 2, "qd")
    return q, qd, as_vector(p_d, 2, "p_d"), as_vector(v_d, 2, "v_d")


def _wall_frame_errors(model, q, qd, p_d, v_d, R, state=None):
    """The set-up both wall laws share, on Python floats (no validation).

    Returns the tip's :class:`TipState` (``state`` when given, else computed
    from ``q`` and ``qd``), R = [X_C Y_C] as nested lists, and the position
    and velocity errors in {C}, e = R^T (p_d - p) and e' = R^T (v_d - v), as
    (along X_C, along Y_C) pairs.
    """
    if state is None:
        state = _tip(model, q, qd)
    (tx, nx), (ty, ny) = R_list = R.tolist()  # the columns of R are X_C and Y_C in {0}
    (px, py), (vx, vy) = state.p.tolist(), state.v.tolist()
    ex, ey = p_d[0] - px, p_d[1] - py
    wx, wy = v_d[0] - vx, v_d[1] - vy
    return state, R_list, (tx * ex + ty * ey, nx * ex + ny * ey), (tx * wx + ty * wy, nx * wx + ny * wy)


def hybrid_law(
    model: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    f_e: float,
    p_d: ArrayLike,
    v_d: ArrayLike,
    a_d: ArrayLike,
    f_d: float,
    wall: Wall,
    kp: float,
    kv: float,
    kpf: float,
    kvf: float,
    k_e: float | None = None,
    selection: ArrayLike | None = None,
    feedforward: Literal["desired", "measured", "none"] = "desired",
    gravity: ArrayLike = PLANAR_GRAVITY,
) -> np.ndarray:
    """The hybrid position/force controller (Raibert and Craig 1981; Craig Section 11.6) of a planar two-joint arm.

    The law at one instant, from the measured state, the force reading and the set points: in the
    compliance frame {C} of ``wall`` the position servo and the force servo each compute a Cartesian
    acceleration,

        a_pos   = R^T x_d'' + kv e' + kp e,               e = R^T (p_d - p),
        a_force = (kpf / k_e) (f_d - f_e) - kvf R^T v,      (the mass-spring law per unit mass)

    and the selection matrix S (1 where position is controlled) keeps each
    on its own axes, a* = S a_pos + (I - S) a_force.  The arm's model turns
    the Cartesian acceleration into torques (Cartesian decoupling, Craig's
    hybrid controller for a general manipulator, Section 11.6), with the desired force fed
    forward on the force axes:

        tau = M J^-1 (R a* - J' q') + V + G + J^T R (I - S) beta,

    beta = f_d (``"desired"``), the measured f_e (``"measured"``) or 0.  R
    is :attr:`Wall.axes`.  With a perfect model and beta = f_e the force
    error obeys e_f'' + kvf e_f' + kpf e_f = 0 exactly and the position
    error along the wall e'' + kv e' + kp e = 0; with beta = f_d the force
    loop's stiffness becomes kpf + k_e (Y_C^T J M^-1 J^T Y_C), as the
    mass-spring system's became kpf + k_e / m.  With S = I the law is
    Cartesian computed-torque position control.

    Parameters
    ----------
    model : SerialArm
        The controller's model of the arm: planar, two revolute joints.
    q, qd : array_like, shape (2,)
        Measured joint angles (rad) and rates (rad/s).
    f_e : float
        The force sensor's reading, N: what the hand exerts on the wall along Y_C.
    p_d, v_d, a_d : array_like, shape (2,)
        The desired tip position (m), velocity (m/s) and acceleration
        (m/s^2) in {0}; only their position-controlled components act.
    f_d : float
        The desired force along Y_C, N (> 0 presses into the wall).
    wall : Wall
        Gives the compliance frame's axes and, unless ``k_e`` is given, the
        stiffness the controller assumes.
    kp, kv : float
        Position gains of the unit-mass error equation, 1/s^2 and 1/s, >= 0.
    kpf, kvf : float
        Force gains, 1/s^2 and 1/s, >= 0.
    k_e : float, optional
        The controller's estimate of the wall's stiffness, N/m, > 0.
    selection : array_like, shape (2, 2), optional
        S in {C}; default diag(1, 0), the wall task's (:data:`TASKS` ``"wall"``).
    feedforward : {"desired", "measured", "none"}, optional
        The force feedforward beta.
    gravity : array_like, shape (3,), optional
        Gravity in {0}, m/s^2.

    Returns
    -------
    numpy.ndarray, shape (2,)
        Joint torques, N m.

    Raises
    ------
    TypeError
        If ``model`` is not a SerialArm, ``wall`` not a Wall, or an argument not numeric.
    ValueError
        If the model is not a planar two-joint arm, a vector has the wrong
        shape, a gain is negative, ``selection`` is not a 0/1 diagonal
        matrix, ``feedforward`` is unknown, or the Jacobian is singular.

    Examples
    --------
    Resting on a table with exactly the desired force, the law holds the arm
    against gravity and presses with f_d through J^T:

    >>> from robolib.models import planar_2link
    >>> from robolib.dynamics import gravity_terms
    >>> arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    >>> table = Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    >>> q = planar2_ik(arm, [1.0, -0.5])
    >>> state = tip_kinematics(arm, q, [0, 0])
    >>> tau = hybrid_law(arm, q, [0, 0], 10.0, state.p, [0, 0], [0, 0], 10.0, table, 400, 40, 100, 50)
    >>> expected = gravity_terms(arm, q, (0, -9.81, 0)) + state.J.T @ (10.0 * table.normal)
    >>> bool(np.allclose(tau, expected, rtol=0, atol=1e-9))
    True
    """
    q, qd, p_d, v_d = _check_wall_law(model, wall, q, qd, p_d, v_d)
    f_e, f_d = as_scalar(f_e, "f_e"), as_scalar(f_d, "f_d")
    a_d = as_vector(a_d, 2, "a_d")
    gains = tuple(_gain(g, name) for g, name in ((kp, "kp"), (kv, "kv"), (kpf, "kpf"), (kvf, "kvf")))
    k_hat = wall.stiffness if k_e is None else as_positive(k_e, "k_e")
    S = np.diag([1.0, 0.0]) if selection is None else _check_selection(selection, 2)
    g = as_vector(gravity, 3, "gravity")
    return _hybrid(model, q, qd, f_e, p_d, v_d, a_d, f_d, wall.axes, *gains, k_hat, S, _feedforward(feedforward), g)


def _hybrid(model, q, qd, f_e, p_d, v_d, a_d, f_d, R, kp, kv, kpf, kvf, k_hat, S, feedforward, g, state=None):
    """:func:`hybrid_law` without validation, on Python floats (it runs at every RK4 stage)."""
    state, ((tx, nx), (ty, ny)), (e_t, e_n), (w_t, w_n) = _wall_frame_errors(model, q, qd, p_d, v_d, R, state)
    s_t, s_n = float(S[0, 0]), float(S[1, 1])
    (vx, vy), (bx, by) = state.v.tolist(), state.bias.tolist()
    # the position servo in {C}: a_pos = R^T x_d'' + kv e' + kp e
    a_pos_t = tx * a_d[0] + ty * a_d[1] + kv * w_t + kp * e_t
    a_pos_n = nx * a_d[0] + ny * a_d[1] + kv * w_n + kp * e_n
    # the force servo in {C}, per unit mass: (kpf / k_e) e_f - kvf v (the desired force along X_C is 0)
    a_f_t = -kvf * (tx * vx + ty * vy)
    a_f_n = kpf / k_hat * (f_d - f_e) - kvf * (nx * vx + ny * vy)
    a_t = s_t * a_pos_t + (1.0 - s_t) * a_f_t  # a* = S a_pos + (I - S) a_force
    a_n = s_n * a_pos_n + (1.0 - s_n) * a_f_n
    beta = f_d if feedforward == "desired" else (f_e if feedforward == "measured" else 0.0)
    F_n = (1.0 - s_n) * beta  # (I - S) beta: the fed-forward force, along Y_C only
    ax, ay = tx * a_t + nx * a_n - bx, ty * a_t + ny * a_n - by  # R a* - J' q'
    (j00, j01), (j10, j11) = state.J.tolist()
    det = j00 * j11 - j01 * j10
    if abs(det) <= 1e-12 * (j00 * j00 + j01 * j01 + j10 * j10 + j11 * j11):
        raise ValueError(f"the Jacobian is singular at q = {list(q)}: the hand cannot move in every direction")
    qdd0, qdd1 = (j11 * ax - j01 * ay) / det, (j00 * ay - j10 * ax) / det  # J^-1 (R a* - J' q')
    tau = _model_torques(model, q, qd, (qdd0, qdd1), g)  # M^ qdd + V^ + G^
    Fx, Fy = nx * F_n, ny * F_n
    return np.array([tau[0] + j00 * Fx + j10 * Fy, tau[1] + j01 * Fx + j11 * Fy])


def impedance_law(
    model: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    p_d: ArrayLike,
    v_d: ArrayLike,
    wall: Wall,
    stiffness: ArrayLike,
    damping: ArrayLike,
    gravity: ArrayLike = PLANAR_GRAVITY,
) -> np.ndarray:
    """Stiffness (impedance) control of a planar arm at one instant: the hand behaves as a spring and damper.

    tau = J^T R (K e + B e') + G(q),  e = R^T (p_d - p),  e' = R^T (v_d - v),

    with K and B diagonal in the compliance frame (R = :attr:`Wall.axes`).
    This is the compliance by softened position gains of Craig's Section 11.7
    (current industrial-robot control schemes), tau = J^T K_px J d(theta) = J^T K_px dx, which makes
    the hand a Cartesian spring of stiffness K_px about p_d (stiffness
    control, Salisbury 1980), with a damper and gravity compensation added.  It servoes no
    force: the hand presses on a wall with the force its spring is
    compressed by, so a force f_d needs a set point inside the wall
    (:func:`impedance_setpoint`), and the force depends on where the wall
    really is.

    Parameters
    ----------
    model, q, qd, gravity
        As in :func:`hybrid_law`: the planar two-joint model, joint angles and
        rates, shape (2,) (rad, rad/s), and gravity in {0}, shape (3,) (m/s^2).
    p_d, v_d : array_like, shape (2,)
        The spring's rest point (m) and its velocity (m/s), in {0}.
    wall : Wall
        Gives the frame {C} in which K and B are diagonal.
    stiffness : float or array_like, shape (2,)
        K along X_C and Y_C, N/m, >= 0 (a number for both).
    damping : float or array_like, shape (2,)
        B along X_C and Y_C, N s/m, >= 0.

    Returns
    -------
    numpy.ndarray, shape (2,)
        Joint torques, N m.

    Raises
    ------
    TypeError, ValueError
        As :func:`hybrid_law` does for the model, the wall and the vectors; ValueError
        also if a stiffness or damping is negative or not finite.

    Examples
    --------
    On :func:`hybrid_law`'s table, at rest 1 mm short of its set point along Y_C,
    the spring of 2000 N/m pushes with 2 N:

    >>> from robolib.models import planar_2link
    >>> from robolib.dynamics import gravity_terms
    >>> arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    >>> table = Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    >>> q = planar2_ik(arm, [1.0, -0.5])
    >>> tau = impedance_law(arm, q, [0, 0], [1.0, -0.501], [0, 0], table, 2000.0, 90.0)
    >>> J = tip_kinematics(arm, q, [0, 0]).J
    >>> bool(np.allclose(tau - gravity_terms(arm, q, (0, -9.81, 0)), J.T @ [0.0, -2.0], rtol=0, atol=1e-9))
    True
    """
    q, qd, p_d, v_d = _check_wall_law(model, wall, q, qd, p_d, v_d)
    K, B = _diag2(stiffness, "stiffness"), _diag2(damping, "damping")
    g = as_vector(gravity, 3, "gravity")
    return _impedance(model, q, qd, p_d, v_d, wall.axes, K, B, g)


def _diag2(x, name):
    arr = as_float_array(x, name)
    arr = np.full(2, float(arr)) if arr.ndim == 0 else as_vector(arr, 2, name)
    if not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise ValueError(f"{name} must be finite and >= 0 along both axes, got {arr.tolist()}")
    return arr


def _impedance(model, q, qd, p_d, v_d, R, K, B, g, state=None):
    """:func:`impedance_law` without validation, on Python floats."""
    state, ((tx, nx), (ty, ny)), (e_t, e_n), (w_t, w_n) = _wall_frame_errors(model, q, qd, p_d, v_d, R, state)
    F_t = K[0] * e_t + B[0] * w_t  # the spring and damper in {C}
    F_n = K[1] * e_n + B[1] * w_n
    Fx, Fy = tx * F_t + nx * F_n, ty * F_t + ny * F_n  # R (F_t, F_n), in {0}
    (j00, j01), (j10, j11) = state.J.tolist()
    G = _model_torques(model, q, (0.0, 0.0), (0.0, 0.0), g)
    return np.array([j00 * Fx + j10 * Fy + G[0], j01 * Fx + j11 * Fy + G[1]])


def impedance_setpoint(f_d: float, stiffness: float, k_e: float) -> float:
    """How deep inside the wall to put the impedance controller's set point so that it presses with f_d.

    The hand's spring K and the wall's k_e act in series
    (:func:`position_servo_contact_force`): a set point at depth d_v gives
    f = K k_e / (K + k_e) d_v, so d_v = f_d (1 / K + 1 / k_e).  It needs the
    wall's stiffness and position; an error in either changes the force.

    Parameters
    ----------
    f_d : float
        The desired force, N, >= 0.
    stiffness : float
        The controller's stiffness K along Y_C, N/m, > 0.
    k_e : float
        The (believed) stiffness of the wall, N/m, > 0.

    Returns
    -------
    float
        d_v, m.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``f_d`` is negative or a stiffness is not > 0.

    Examples
    --------
    >>> round(impedance_setpoint(10.0, 2000.0, 1e4), 9)      # 5 mm for the spring, 1 mm for the wall
    0.006
    """
    f_d = as_nonnegative(f_d, "f_d")
    K, k_e = as_positive(stiffness, "stiffness"), as_positive(k_e, "k_e")
    return f_d * (1.0 / K + 1.0 / k_e)


@dataclass
class WallRun:
    """A planar arm's simulated run along a wall (made by :func:`wall_task`).

    Attributes
    ----------
    t : numpy.ndarray, shape (N,)
        Times, s.
    q, qd : numpy.ndarray, shape (N, 2)
        Joint angles (rad) and rates (rad/s).
    tau : numpy.ndarray, shape (N, 2)
        The controller's joint torques, N m (the wall's push not included).
    p : numpy.ndarray, shape (N, 2)
        The tip in {0}, m.
    s, d : numpy.ndarray, shape (N,)
        The tip's coordinates in {C}: along the wall and depth into it, m.
    s_d : numpy.ndarray, shape (N,)
        The desired position along the wall, m.
    f_e : numpy.ndarray, shape (N,)
        The force the hand exerts on the wall, N.
    f_d : float
        The desired force, N.
    label : str
        The law.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> from robolib.control import quintic_trajectory
    >>> arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    >>> table = Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    >>> run = wall_task(arm, table, quintic_trajectory(0.6, 0.62, 0.1), f_d=10.0, duration=0.1, dt=0.005)
    >>> run
    WallRun(hybrid, 21 samples over 0.1 s)
    >>> run.e_f.shape, run.e_s.shape
    ((21,), (21,))
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    p: np.ndarray
    s: np.ndarray
    d: np.ndarray
    s_d: np.ndarray
    f_e: np.ndarray
    f_d: float
    label: str = ""

    @property
    def e_f(self) -> np.ndarray:
        """The force error f_d - f_e, N."""
        return self.f_d - self.f_e

    @property
    def e_s(self) -> np.ndarray:
        """The position error along the wall, s_d - s, m."""
        return self.s_d - self.s

    def __repr__(self):
        return f"WallRun({self.label}, {len(self.t)} samples over {self.t[-1]:g} s)"


_LAWS = ("hybrid", "position", "impedance")


def wall_task(
    arm: SerialArm,
    wall: Wall,
    path: Callable[[np.ndarray], tuple[ArrayLike, ArrayLike, ArrayLike]],
    f_d: float,
    law: Literal["hybrid", "position", "impedance"] = "hybrid",
    kp: float = 400.0,
    kv: float = 40.0,
    kpf: float = 100.0,
    kvf: float | None = None,
    stiffness: ArrayLike = (2000.0, 2000.0),
    damping: ArrayLike | None = None,
    feedforward: Literal["desired", "measured", "none"] = "desired",
    model: SerialArm | None = None,
    k_e: float | None = None,
    surface_error: float = 0.0,
    q0: ArrayLike | None = None,
    qd0: ArrayLike | None = None,
    elbow: int | None = None,
    gravity: ArrayLike = PLANAR_GRAVITY,
    duration: float = 2.0,
    dt: float = 0.002,
) -> WallRun:
    """Simulate a planar two-joint arm sliding along ``wall`` while pressing on it.

    The hand should follow ``path`` along the wall, s_d(t), and press on it
    with the force ``f_d``.  The plant is ``arm`` under the controller's
    torque plus the wall's :func:`contact_torque`, stepped by
    :func:`robolib.dynamics.simulate` (RK4).  The controller uses ``model``
    (default ``arm``) and believes the wall's stiffness is ``k_e`` (default
    the wall's) and its surface ``surface_error`` deeper than it really is
    (a positive error: the wall is nearer than the controller thinks).

    * ``law="hybrid"``: :func:`hybrid_law` with S = diag(1, 0) (position
      along the wall, force into it).  ``kvf`` defaults to the critically
      damped 2 sqrt(k'), with k' = kpf + k_e lambda at the start
      (lambda = Y_C^T J M^-1 J^T Y_C) for beta = f_d or 0, and k' = kpf for
      beta = f_e.
    * ``law="position"``: the same law with S = I, following the believed
      surface: computed-torque position control, with no use for a force
      sensor.
    * ``law="impedance"``: :func:`impedance_law` about the believed surface
      plus :func:`impedance_setpoint`; ``damping`` defaults to the critical
      2 sqrt(K / lambda) on each axis at the start.

    Parameters
    ----------
    arm : SerialArm
        The plant: a planar arm with two revolute joints and its masses.
    wall : Wall
        The true wall.
    path : callable
        ``path(t)`` returning (s_d, s_d', s_d'') (m, m/s, m/s^2) along the
        wall for an array of times, such as
        :func:`robolib.control.quintic_trajectory` (s0, s1, tf).
    f_d : float
        The desired force, N, >= 0.
    law : {"hybrid", "position", "impedance"}, optional
    kp, kv : float, optional
        Position gains (1/s^2, 1/s) of the hybrid and position laws.
    kpf, kvf : float, optional
        Force gains (1/s^2, 1/s) of the hybrid law.
    stiffness, damping : float or array_like (2,), optional
        K (N/m) and B (N s/m) along X_C, Y_C of the impedance law.
    feedforward : {"desired", "measured", "none"}, optional
        The hybrid law's force feedforward.
    model : SerialArm, optional
        The controller's model; default ``arm``.
    k_e : float, optional
        The controller's value of the wall's stiffness, N/m; default the wall's.
    surface_error : float, optional
        How much deeper (along Y_C) the controller believes the surface to
        be than it is, m.  Moves the position and impedance laws' set points;
        the hybrid law does not use the surface's position.
    q0, qd0 : array_like, shape (2,), optional
        Initial state; default at rest with the tip on the true surface at
        s_d(0) (touching, f_e = 0), the elbow on the side ``elbow``.
    elbow : {1, -1}, optional
        For the default q0 (:func:`planar2_ik`); by default the side that
        keeps the elbow further out of the wall.
    gravity : array_like, shape (3,), optional
        Gravity in {0}, m/s^2, for the plant and the model.
    duration, dt : float, optional
        Simulated time and step, s (``duration`` a whole number of steps).

    Returns
    -------
    WallRun

    Raises
    ------
    TypeError
        If ``arm`` or ``model`` is not a SerialArm, ``wall`` not a Wall,
        ``path`` not callable, or an argument not numeric.
    ValueError
        If an arm is not a planar two-joint arm, ``law`` or ``feedforward`` is
        unknown, a gain is negative, or the start is out of reach.

    Examples
    --------
    Sliding 0.4 m along a table in 1 s while pressing with 10 N: the force
    settles within a few hundredths of a second and stays there while the
    hand moves.  With beta = f_d the force's rise nudges the hand along the
    table by about a millimetre; with beta = f_e the two loops are decoupled
    and the error along the table stays at the integrator's level:

    >>> from robolib.models import planar_2link
    >>> from robolib.control import quintic_trajectory
    >>> arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    >>> table = Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    >>> path = quintic_trajectory(0.6, 1.0, 1.0)
    >>> run = wall_task(arm, table, path, f_d=10.0, duration=1.2)
    >>> late = run.t > 0.3
    >>> bool(np.max(np.abs(run.e_f[late])) < 1e-3), bool(1e-4 < np.max(np.abs(run.e_s)) < 2e-3)
    (True, True)
    >>> run = wall_task(arm, table, path, f_d=10.0, kpf=2500.0, feedforward="measured", duration=1.2)
    >>> bool(np.max(np.abs(run.e_f[late])) < 1e-3), bool(np.max(np.abs(run.e_s)) < 1e-8)
    (True, True)
    """
    from . import dynamics

    _check_planar(arm, "arm")
    if arm.n != 2:
        raise ValueError(f"arm must have 2 joints for the planar wall task, got {arm.n}")
    model = arm if model is None else model
    _check_planar(model, "model")
    if model.n != 2:
        raise ValueError(f"model must have 2 joints, got {model.n}")
    _check_wall(wall)
    if not callable(path):
        raise TypeError("path must be a callable t -> (s_d, s_d', s_d''), such as a quintic_trajectory")
    if law not in _LAWS:
        raise ValueError(f"law must be one of {_LAWS}, got {law!r}")
    feedforward = _feedforward(feedforward)
    f_d = as_nonnegative(f_d, "f_d")
    kp, kv, kpf = _gain(kp, "kp"), _gain(kv, "kv"), _gain(kpf, "kpf")
    k_hat = wall.stiffness if k_e is None else as_positive(k_e, "k_e")
    surface_error = as_scalar(surface_error, "surface_error")
    g = as_vector(gravity, 3, "gravity")
    R, t_hat, n_hat = wall.axes, wall.tangent, wall.normal
    (ox, oy), (tx, ty), (nx, ny) = wall.point.tolist(), t_hat.tolist(), n_hat.tolist()

    dt, duration = as_positive(dt, "dt"), as_nonnegative(duration, "duration")
    steps = int(round(duration / dt))
    # The reference at every time RK4 asks for (the start, middle and end of each step), computed
    # at once: a polynomial called once per stage would cost more than the arm's dynamics.
    half = np.arange(2 * steps + 1) * (0.5 * dt)
    ref = []
    for name, a in zip(("s_d", "s_d'", "s_d''"), path(half)):
        a = as_float_array(a, f"path(t)'s {name}")
        if a.size != half.size or not np.all(np.isfinite(a)):
            raise ValueError(f"path(t)'s {name} must be finite with one value per time, got shape {a.shape}")
        ref.append(a.reshape(-1).tolist())
    ref = list(zip(*ref))

    def reference(t):
        return ref[int(round(2.0 * t / dt))]

    s0 = ref[0][0]
    if q0 is None:
        start = wall.point_at(s0, 0.0)
        if elbow is None:  # the elbow that stays further on the free side of the wall
            from .kinematics import link_frames

            depth = {e: float((link_frames(arm, planar2_ik(arm, start, e))[1, :2, 3] - wall.point) @ wall.normal)
                     for e in (1, -1)}
            elbow = min(depth, key=depth.get)
        q0 = planar2_ik(arm, start, elbow)
    q0 = as_vector(q0, 2, "q0")
    qd0 = np.zeros(2) if qd0 is None else as_vector(qd0, 2, "qd0")

    def lam(q):  # Y_C^T J M^-1 J^T Y_C: how the force along Y_C accelerates the hand along Y_C
        state = _tip(model, q, np.zeros(2))
        from .dynamics import mass_matrix

        Jn = state.J.T @ n_hat
        return float(Jn @ np.linalg.solve(mass_matrix(model, q), Jn))

    if law == "impedance":
        K, B = _diag2(stiffness, "stiffness"), None if damping is None else _diag2(damping, "damping")
        if B is None:
            lam0 = lam(q0)
            Jt = _tip(model, q0, np.zeros(2)).J.T @ t_hat
            lam_t = float(Jt @ np.linalg.solve(dynamics.mass_matrix(model, q0), Jt))
            B = 2.0 * np.sqrt(K / np.array([lam_t, lam0]))
        if K[1] > 0:
            depth = surface_error + impedance_setpoint(f_d, K[1], k_hat)
        else:
            depth = surface_error
        label = "impedance"

        def controller(t, q, qd, state):
            s, sd, _ = reference(t)
            p_d = (ox + s * tx + depth * nx, oy + s * ty + depth * ny)
            return _impedance(model, q, qd, p_d, (sd * tx, sd * ty), R, K, B, g, state)

    else:
        S = np.eye(2) if law == "position" else np.diag([1.0, 0.0])
        if kvf is None:
            k_closed = kpf if feedforward == "measured" else kpf + k_hat * lam(q0)
            kvf_ = 2.0 * math.sqrt(k_closed) if k_closed > 0 else 0.0
        else:
            kvf_ = _gain(kvf, "kvf")
        depth = surface_error  # only the position law follows it
        label = law

        def controller(t, q, qd, state):
            s, sd, sdd = reference(t)
            p_d = (ox + s * tx + depth * nx, oy + s * ty + depth * ny)
            f_e = wall._force(state.p)  # the force sensor's reading
            return _hybrid(
                model, q, qd, f_e, p_d, (sd * tx, sd * ty), (sdd * tx, sdd * ty), f_d, R, kp, kv, kpf, kvf_, k_hat,
                S, feedforward, g, state,
            )

    def torque(t, q, qd):
        state = _tip(arm, q, qd)  # the plant's and (for the same joints) the model's kinematics agree
        cstate = state if model is arm else _tip(model, q, qd)
        return controller(t, q, qd, cstate) + _contact_torque(arm, q, wall, state)

    sim = dynamics.simulate(arm, torque, q0, qd0, dt=dt, duration=duration, gravity=g, progress=False)
    zeros = np.zeros(2)
    states = [_tip(arm, q, zeros) for q in sim.q]
    P = np.array([state.p for state in states])
    rel = P - wall.point
    s, d = rel @ t_hat, rel @ n_hat
    f_e = wall.stiffness * np.maximum(d, 0.0)
    contact = np.array([_contact_torque(arm, q, wall, state) for q, state in zip(sim.q, states)])
    s_d = np.array([r[0] for r in ref[::2]])
    return WallRun(sim.t, sim.q, sim.qd, sim.tau - contact, P, s, d, s_d, f_e, f_d, label)
