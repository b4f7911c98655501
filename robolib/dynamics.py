"""Manipulator dynamics (Craig, Chapter 6).

* Mass distribution: inertia tensors of a cylinder, a box and a point mass,
  the parallel-axis shift (6.25-6.26) and a rotation of the frame.
* :func:`newton_euler`: the iterative Newton-Euler formulation (6.45-6.53),
  with gravity entering as an acceleration of the base (Craig's trick).
* The structure of the equations: ``tau = M(q) qdd + V(q, qd) + G(q)`` (6.59)
  with :func:`mass_matrix`, :func:`velocity_terms`, :func:`gravity_terms`,
  and the configuration-space form with B and C (6.63).
* Simulation: :func:`forward_dynamics` (6.115) and :func:`simulate` with the
  notes' Euler scheme (6.117) or RK4.

Conventions (GUIDE section 3): gravity is a vector in the base frame that
points down, e.g. ``(0, 0, -9.81)`` or, for the notes' planar arms,
``(0, -9.81, 0)``; the recursion starts from ^0 vdot_0 = -gravity.
``f_tip`` and ``n_tip`` are what the hand exerts on the environment, applied
at the tool frame's origin and expressed in the tool frame ({N} without a
tool), Craig's f_{N+1} and n_{N+1}.  A link's ``com`` and ``inertia`` are
about its centre of mass, in the link's own frame.

Two implementations of the recursion give the same numbers: a pure-Python
one on floats for a single state (numpy's per-call overhead dominates
3-vector arithmetic, see ``bench/bench_dynamics.py``), and a numpy one that
is vectorised over a batch of states ``(m, n)``.
"""

from __future__ import annotations

import html
import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np
from numpy.typing import ArrayLike

from ._validate import (
    as_float_array,
    as_float_list,
    as_joint_array,
    as_matrix,
    as_nonnegative,
    as_positive,
    as_rotation,
    as_scalar,
    as_vector,
    check_arm,
    check_finite,
    whole_steps,
)
from .integrate import integrate
from .kinematics import link_frames
from .chain import cross, link_rotations_origins, outward_velocities, rotate, rotate_transposed

if TYPE_CHECKING:
    from .kinematics import SerialArm

__all__ = [
    "GRAVITY",
    "cylinder_mass",
    "cylinder_inertia",
    "box_inertia",
    "point_mass_inertia",
    "parallel_axis",
    "rotate_inertia",
    "check_inertia",
    "newton_euler",
    "NewtonEulerTrace",
    "outward_step",
    "link_forces",
    "inward_step",
    "mass_matrix",
    "velocity_terms",
    "gravity_terms",
    "ConfigurationSpace",
    "configuration_space",
    "velocity_products",
    "forward_dynamics",
    "FloatDynamics",
    "Simulation",
    "simulate",
    "kinetic_energy",
    "potential_energy",
    "total_energy",
]

#: Standard gravity pointing down the base z axis, m/s^2.
GRAVITY = (0.0, 0.0, -9.81)

_AXES = {"x": 0, "y": 1, "z": 2}


# ----------------------------------------------------------------------------
# Mass distribution (Craig section 6.3)
# ----------------------------------------------------------------------------


def check_inertia(inertia: ArrayLike, name: str = "inertia") -> np.ndarray:
    """Check that a matrix is a physically possible inertia tensor (Craig Sec. 6.3).

    It must be 3 x 3, finite, symmetric and positive semi-definite, and its
    principal moments I1 <= I2 <= I3 must satisfy the triangle inequality
    I1 + I2 >= I3 (equivalently Ixx + Iyy >= Izz and its permutations, about
    principal axes): each moment is a sum of m (y^2 + z^2)-type terms, so no
    moment can exceed the sum of the other two.  A flat plate meets it with
    equality (the perpendicular-axis theorem), so equality passes.

    Parameters
    ----------
    inertia : array_like, shape (3, 3)
        The inertia tensor, kg m^2, about any point and in any frame.
    name : str, optional
        The argument's name, used in error messages.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ``inertia`` as a float array, kg m^2, unchanged.

    Raises
    ------
    TypeError
        If ``inertia`` is not numeric.
    ValueError
        If it is not of shape (3, 3), not finite, not symmetric, has a negative
        principal moment, or breaks the triangle inequality.

    Notes
    -----
    Physically inconsistent inertias are treated in two ways.  This check,
    and with it :func:`parallel_axis`, :func:`rotate_inertia` and
    :func:`link_forces`, rejects a tensor that breaks the triangle inequality.
    A :class:`robolib.kinematics.Link`, on the other hand, accepts any
    symmetric positive semi-definite inertia, and the whole-arm functions
    (:func:`newton_euler`, :func:`mass_matrix`, :func:`forward_dynamics`,
    :func:`simulate`, ...) use it as given.  The reason is the published PUMA
    560 data (:func:`robolib.models.puma560`): they give link 1 no mass and
    only its moment about the joint axis, 0.35 kg m^2, so its tensor is
    diag(0, 0, 0.35), which no body has but which is all the dynamics of
    joint 1 need.  Passing that link's inertia to this function raises.

    The tolerances are multiples of ``scale = max(1, max |I_jk|)``, so they
    are absolute (kg m^2) for the tensors of the book's arms, whose entries
    are below 1 kg m^2, and relative for larger ones.  1e-9 on the asymmetry
    and on the triangle inequality absorbs the rounding of a tensor computed
    in floating point (R I R^T, a parallel-axis shift: about 1e-16 of its
    entries, a plate's exact equality included), while a typing error or a
    wrong formula is off by far more; -1e-12 on the smallest principal moment
    lets through the noise (about -1e-17) that ``eigvalsh`` returns for an
    exactly singular tensor, such as a point mass or a thin rod.

    Examples
    --------
    A box passes, and the triangle inequality holds (Izz = 2.5 <= 6.5 + 5):

    >>> check_inertia(box_inertia(6.0, 1.0, 2.0, 3.0)).diagonal().tolist()
    [6.5, 5.0, 2.5]

    Principal moments (1, 1, 3) belong to no body:

    >>> check_inertia(np.diag([1.0, 1.0, 3.0]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: inertia is not the inertia of any body: its principal moments ... break the triangle inequality ...

    yet a link accepts such a tensor, as the PUMA 560's link 1 shows:

    >>> from robolib.models import puma560
    >>> puma560().links[0].inertia.diagonal().tolist()
    [0.0, 0.0, 0.35]
    >>> check_inertia(puma560().links[0].inertia)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: inertia is not the inertia of any body: ...
    """
    I = as_matrix(inertia, (3, 3), name)
    # Tolerances relative to the largest entry (at least 1 kg m^2); why 1e-9 and 1e-12: see Notes above.
    scale = max(1.0, float(np.max(np.abs(I))))
    if np.max(np.abs(I - I.T)) > 1e-9 * scale:
        raise ValueError(f"{name} must be symmetric, got {I.tolist()}")
    ev = np.linalg.eigvalsh(I)
    if ev[0] < -1e-12 * scale:
        raise ValueError(f"{name} must be positive semi-definite, got principal moments {ev.tolist()}")
    if ev[0] + ev[1] < ev[2] - 1e-9 * scale:
        raise ValueError(
            f"{name} is not the inertia of any body: its principal moments {ev.tolist()} "
            "break the triangle inequality I1 + I2 >= I3"
        )
    return I


def cylinder_mass(radius: float, length: float, density: float) -> float:
    """Mass of a solid cylinder, m = pi r^2 L rho (Craig Sec. 6.3).

    Parameters
    ----------
    radius : float
        Radius r, m, > 0.
    length : float
        Length L, m, > 0.
    density : float
        Density rho, kg/m^3, > 0.

    Returns
    -------
    float
        The mass, kg.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is not > 0 or not finite.

    Examples
    --------
    >>> round(cylinder_mass(0.02, 0.3, 7865), 4)   # the notes' link 1, 1% Cr steel
    2.965
    """
    return (
        math.pi
        * as_positive(radius, "radius") ** 2
        * as_positive(length, "length")
        * as_positive(density, "density")
    )


def cylinder_inertia(mass: float, radius: float, length: float, axis: Literal["x", "y", "z"] = "x") -> np.ndarray:
    """Inertia tensor of a solid cylinder about its centre of mass, in a frame aligned with it (Craig Sec. 6.3).

    About its own axis m r^2 / 2; about any perpendicular axis through the
    centre m (3 r^2 + L^2) / 12.  ``axis`` names the frame axis along which
    the cylinder lies ("x" for a link along x_i, as in the notes).

    Parameters
    ----------
    mass : float
        Mass m, kg, >= 0 (:func:`cylinder_mass` gives it from the density).
    radius : float
        Radius r, m, > 0.
    length : float
        Length L, m, > 0.
    axis : {"x", "y", "z"}, optional
        The frame axis along the cylinder.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The diagonal inertia tensor about the centre of mass, kg m^2.

    Raises
    ------
    TypeError
        If ``mass``, ``radius`` or ``length`` is not a real number.
    ValueError
        If ``mass`` is negative, ``radius`` or ``length`` not > 0, a value not
        finite, or ``axis`` not one of "x", "y", "z".

    Examples
    --------
    >>> cylinder_inertia(2.965, 0.02, 0.3).diagonal().round(6).tolist()
    [0.000593, 0.022534, 0.022534]
    >>> cylinder_inertia(2.965, 0.02, 0.3, axis="z").diagonal().round(6).tolist()
    [0.022534, 0.022534, 0.000593]
    """
    mass, radius, length = (
        as_nonnegative(mass, "mass"),
        as_positive(radius, "radius"),
        as_positive(length, "length"),
    )
    if axis not in _AXES:
        raise ValueError(f'axis must be "x", "y" or "z", got {axis!r}')
    d = np.full(3, mass * (3 * radius**2 + length**2) / 12.0)
    d[_AXES[axis]] = mass * radius**2 / 2.0
    return np.diag(d)


def box_inertia(mass: float, x: float, y: float, z: float) -> np.ndarray:
    """Inertia tensor of a solid box with sides x, y, z (along the frame's axes) about its centre.

    Ixx = m (y^2 + z^2) / 12 and so on (Craig Example 6.1 gives it about a corner).

    Parameters
    ----------
    mass : float
        Mass m, kg, >= 0.
    x, y, z : float
        Side lengths along the frame's x, y and z axes, m, each > 0.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The diagonal inertia tensor about the centre of mass, kg m^2.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If ``mass`` is negative, a side not > 0, or a value not finite.

    Examples
    --------
    Ixx = 6 (2^2 + 3^2) / 12 = 6.5; moved to a corner with :func:`parallel_axis`,
    Izz becomes m (x^2 + y^2) / 3 = 10 as in Craig Example 6.1:

    >>> I = box_inertia(6.0, 1.0, 2.0, 3.0)
    >>> I.diagonal().tolist()
    [6.5, 5.0, 2.5]
    >>> float(parallel_axis(I, 6.0, [0.5, 1.0, 1.5])[2, 2])
    10.0
    """
    mass = as_nonnegative(mass, "mass")
    x, y, z = as_positive(x, "x"), as_positive(y, "y"), as_positive(z, "z")
    return np.diag([mass * (y * y + z * z), mass * (x * x + z * z), mass * (x * x + y * y)]) / 12.0


def point_mass_inertia() -> np.ndarray:
    """The inertia tensor of a point mass about its own centre: zero (Craig Fig. 6.6).

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        Zeros, kg m^2.

    Examples
    --------
    About a frame 2 m away along y, a 1 kg point mass has the moment
    m r^2 = 4 kg m^2 about x and z, and none about y (:func:`parallel_axis`):

    >>> parallel_axis(point_mass_inertia(), 1.0, [0.0, 2.0, 0.0]).diagonal().tolist()
    [4.0, 0.0, 4.0]
    """
    return np.zeros((3, 3))


def parallel_axis(inertia_c: ArrayLike, mass: float, p: ArrayLike) -> np.ndarray:
    """Move an inertia tensor from the centre of mass to a parallel frame {A} (Craig eq. 6.25-6.26).

    ``p`` is the centre of mass in {A}:  ^A I = ^C I + m (p^T p I_3 - p p^T).

    Parameters
    ----------
    inertia_c : array_like, shape (3, 3)
        ^C I, the inertia tensor about the centre of mass, kg m^2, in a frame
        {C} parallel to {A}; it must pass :func:`check_inertia`.
    mass : float
        Mass m, kg, >= 0.
    p : array_like, shape (3,)
        ^A P_C, the centre of mass in {A}, m.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ^A I, the inertia tensor about the origin of {A}, kg m^2.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``inertia_c`` fails :func:`check_inertia`, ``mass`` is negative,
        ``p`` is not of shape (3,), or a value is not finite.

    Examples
    --------
    A 2 kg point mass 1 m along x: m d^2 = 2 about y and z, nothing about x:

    >>> parallel_axis(np.zeros((3, 3)), 2.0, [1.0, 0.0, 0.0]).diagonal().tolist()
    [0.0, 2.0, 2.0]
    """
    I = check_inertia(inertia_c, "inertia_c")
    mass = as_nonnegative(mass, "mass")
    p = as_vector(p, 3, "p")
    return I + mass * (np.dot(p, p) * np.eye(3) - np.outer(p, p))


def rotate_inertia(inertia: ArrayLike, R_A_C: ArrayLike) -> np.ndarray:
    """The same inertia tensor described in a rotated frame {A}: ^A I = ^A_C R ^C I ^A_C R^T (Craig Sec. 6.3).

    Parameters
    ----------
    inertia : array_like, shape (3, 3)
        ^C I, kg m^2; it must pass :func:`check_inertia`.
    R_A_C : array_like, shape (3, 3)
        ^A_C R, the orientation of {C} in {A}, orthonormal within
        ``ROTATION_TOL`` (1e-6) with det = +1.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        ^A I, kg m^2, about the same point.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If ``inertia`` fails :func:`check_inertia`, or ``R_A_C`` is not a
        3 x 3 finite proper rotation matrix.

    Examples
    --------
    A cylinder along x, described in a frame turned 90 degrees about z, lies
    along y: the small moment moves from Ixx to Iyy.

    >>> from robolib.transforms import rotz
    >>> I = cylinder_inertia(2.965, 0.02, 0.3)
    >>> (rotate_inertia(I, rotz(np.pi / 2)).diagonal().round(6) + 0.0).tolist()
    [0.022534, 0.000593, 0.022534]
    """
    I = check_inertia(inertia, "inertia")
    R = as_rotation(R_A_C, "R_A_C")
    return R @ I @ R.T


# ----------------------------------------------------------------------------
# Per-arm constants for the scalar recursion
# ----------------------------------------------------------------------------


class _ArmData:
    """The numbers the scalar recursion needs, as Python floats and tuples."""

    __slots__ = ("links", "tool", "n", "ca", "sa", "a", "d", "th", "rev", "m", "pc", "I", "tR", "tP")

    def __init__(self, arm):
        self.links, self.tool, self.n = arm.links, arm.tool, arm.n
        L = arm.links
        self.ca = tuple(math.cos(l.alpha) for l in L)
        self.sa = tuple(math.sin(l.alpha) for l in L)
        self.a = tuple(l.a for l in L)
        self.d = tuple(l.d for l in L)
        self.th = tuple(l.theta for l in L)
        self.rev = tuple(l.is_revolute for l in L)
        self.m = tuple(l.mass for l in L)
        self.pc = tuple(tuple(float(c) for c in l.com) for l in L)
        self.I = tuple(tuple(float(c) for c in l.inertia.ravel()) for l in L)
        if arm.tool is None:
            self.tR, self.tP = None, (0.0, 0.0, 0.0)
        else:
            self.tR = tuple(float(c) for c in arm.tool[:3, :3].ravel())
            self.tP = tuple(float(c) for c in arm.tool[:3, 3])


_CACHE = weakref.WeakKeyDictionary()


def _data(arm):
    d = _CACHE.get(arm)
    if d is None or d.links is not arm.links or d.tool is not arm.tool:
        d = _ArmData(arm)
        _CACHE[arm] = d
    return d


def _link_terms(c, q):
    """Each link's rotation as (ct, st, ca, sa) and ^{i-1}P_i, for one configuration on floats (eq. 3.6).

    The scalar twin of :func:`robolib.chain.link_rotations_origins` (equal on random arms,
    ``tests/test_chain.py``), kept because the single-state Newton-Euler runs several
    times faster on floats (``bench/bench_dynamics.py``).
    """
    rot, pos = [], []
    for i in range(c.n):
        ca, sa = c.ca[i], c.sa[i]
        if c.rev[i]:
            th, d = c.th[i] + q[i], c.d[i]
        else:
            th, d = c.th[i], c.d[i] + q[i]
        rot.append((math.cos(th), math.sin(th), ca, sa))
        pos.append((c.a[i], -sa * d, ca * d))
    return rot, pos


def _rnea_scalar(c, q, qd, qdd, g, ft, nt, kin=None):
    """Newton-Euler for one state on Python floats (Craig eq. 6.45-6.53); returns a list of torques.

    ``c`` is an :class:`_ArmData`; q, qd, qdd sequences of floats; g the
    gravity vector; ft, nt the tip force and moment in the tool frame;
    ``kin`` the result of :func:`_link_terms` if already known.
    The link rotation ^i_{i+1}R is [[ct, -st, 0], [st ca, ct ca, -sa],
    [st sa, ct sa, ca]] and ^i P_{i+1} = (a, -sa d, ca d) (eq. 3.6).
    """
    rot, pos = _link_terms(c, q) if kin is None else kin
    n = c.n
    # State of link i in frame i: angular velocity, angular acceleration, linear acceleration.
    wx = wy = wz = 0.0
    ex = ey = ez = 0.0
    ax, ay, az = -g[0], -g[1], -g[2]
    Fs = [None] * n
    Ns = [None] * n
    for i in range(n):
        ct, st, ca, sa = rot[i]
        px, py, pz = pos[i]
        # u = e x P + w x (w x P) + a, in the parent frame (6.47 before rotating)
        cx, cy, cz = wy * pz - wz * py, wz * px - wx * pz, wx * py - wy * px
        ux = ey * pz - ez * py + wy * cz - wz * cy + ax
        uy = ez * px - ex * pz + wz * cx - wx * cz + ay
        uz = ex * py - ey * px + wx * cy - wy * cx + az
        # rotate w, e, u into the child frame: R^T v
        s = ca * wy + sa * wz
        wx, wy, wz = ct * wx + st * s, -st * wx + ct * s, ca * wz - sa * wy
        s = ca * ey + sa * ez
        ex, ey, ez = ct * ex + st * s, -st * ex + ct * s, ca * ez - sa * ey
        s = ca * uy + sa * uz
        ax, ay, az = ct * ux + st * s, -st * ux + ct * s, ca * uz - sa * uy
        if c.rev[i]:
            # (6.45) w' = R^T w + qd Z ; (6.46) e' = R^T e + (R^T w) x qd Z + qdd Z
            ex, ey = ex + wy * qd[i], ey - wx * qd[i]
            ez += qdd[i]
            wz += qd[i]
        else:
            # (6.35): a' = R^T u + 2 w' x d' Z + d'' Z, with w' = R^T w
            ax, ay = ax + 2.0 * wy * qd[i], ay - 2.0 * wx * qd[i]
            az += qdd[i]
        # (6.48) acceleration of the centre of mass, (6.49) F = m vdot_c, (6.50) N = I e + w x I w
        qx, qy, qz = c.pc[i]
        cx, cy, cz = wy * qz - wz * qy, wz * qx - wx * qz, wx * qy - wy * qx
        mi = c.m[i]
        Fs[i] = (
            mi * (ey * qz - ez * qy + wy * cz - wz * cy + ax),
            mi * (ez * qx - ex * qz + wz * cx - wx * cz + ay),
            mi * (ex * qy - ey * qx + wx * cy - wy * cx + az),
        )
        I0, I1, I2, I3, I4, I5, I6, I7, I8 = c.I[i]
        hx, hy, hz = I0 * wx + I1 * wy + I2 * wz, I3 * wx + I4 * wy + I5 * wz, I6 * wx + I7 * wy + I8 * wz
        Ns[i] = (
            I0 * ex + I1 * ey + I2 * ez + wy * hz - wz * hy,
            I3 * ex + I4 * ey + I5 * ez + wz * hx - wx * hz,
            I6 * ex + I7 * ey + I8 * ez + wx * hy - wy * hx,
        )
    # Inward: start with the tip load moved to frame {N}.
    fx, fy, fz = ft
    mx, my, mz = nt
    px, py, pz = c.tP
    if c.tR is not None:
        r0, r1, r2, r3, r4, r5, r6, r7, r8 = c.tR
        fx, fy, fz = r0 * fx + r1 * fy + r2 * fz, r3 * fx + r4 * fy + r5 * fz, r6 * fx + r7 * fy + r8 * fz
        mx, my, mz = r0 * mx + r1 * my + r2 * mz, r3 * mx + r4 * my + r5 * mz, r6 * mx + r7 * my + r8 * mz
    return _inward_scalar(c, rot, pos, Fs, Ns, (fx, fy, fz), (mx, my, mz), c.tP)


# ----------------------------------------------------------------------------
# The vectorised recursion, with the per-link table
# ----------------------------------------------------------------------------


def _inward_scalar(c, rot, pos, Fs, Ns, f, m, p_tip, stop=0):
    """The inward iteration on Python floats (Craig eq. 6.51-6.53), from link N down to ``stop``.

    ``f`` and ``m`` are the force and moment applied to the last link, at the
    point ``p_tip`` of its frame.  Returns the joint torques (forces for a
    prismatic joint) as a list of length N, zero below ``stop``.
    """
    n = c.n
    fx, fy, fz = f
    mx, my, mz = m
    px, py, pz = p_tip
    out = [0.0] * n
    for i in range(n - 1, stop - 1, -1):
        if i < n - 1:
            # rotate f_{i+1}, n_{i+1} into frame i with ^i_{i+1}R, and P = ^i P_{i+1}
            ct, st, ca, sa = rot[i + 1]
            px, py, pz = pos[i + 1]
            t = st * fx + ct * fy
            fx, fy, fz = ct * fx - st * fy, ca * t - sa * fz, sa * t + ca * fz
            t = st * mx + ct * my
            mx, my, mz = ct * mx - st * my, ca * t - sa * mz, sa * t + ca * mz
        # (6.52) n_i = N_i + R n_{i+1} + Pc x F_i + P_{i+1} x R f_{i+1}
        Fx, Fy, Fz = Fs[i]
        qx, qy, qz = c.pc[i]
        Nx, Ny, Nz = Ns[i]
        mx, my, mz = (
            Nx + mx + qy * Fz - qz * Fy + py * fz - pz * fy,
            Ny + my + qz * Fx - qx * Fz + pz * fx - px * fz,
            Nz + mz + qx * Fy - qy * Fx + px * fy - py * fx,
        )
        # (6.51) f_i = R f_{i+1} + F_i
        fx, fy, fz = fx + Fx, fy + Fy, fz + Fz
        out[i] = mz if c.rev[i] else fz  # (6.53)
    return out



def _rnea_batch(arm, q, qd, qdd, g, ft, nt, keep=False):
    """Newton-Euler over a batch: q, qd, qdd of shape (m, n); g, ft, nt of shape (m, 3) or (3,)."""
    m, n = q.shape
    Ts = link_rotations_origins(arm, q)
    w = np.zeros((m, 3))
    e = np.zeros((m, 3))
    a = np.broadcast_to(-g, (m, 3)).astype(float)
    rec = {k: [] for k in ("omega", "omegadot", "vdot", "vdot_c", "F", "N")}
    Fs, Ns = [], []
    for i, link in enumerate(arm.links):
        R, P = Ts[i]
        u = cross(e, P) + cross(w, cross(w, P)) + a
        w_r = rotate_transposed(R, w)
        e = rotate_transposed(R, e)
        a = rotate_transposed(R, u)
        if link.is_revolute:
            zqd = np.zeros((m, 3))
            zqd[:, 2] = qd[:, i]
            w = w_r + zqd  # (6.45)
            e = e + cross(w_r, zqd)  # (6.46)
            e[:, 2] += qdd[:, i]
        else:
            w = w_r  # (6.33)
            a = a.copy()
            a[:, 0] += 2.0 * w[:, 1] * qd[:, i]  # (6.35): 2 w x d' Z
            a[:, 1] -= 2.0 * w[:, 0] * qd[:, i]
            a[:, 2] += qdd[:, i]
        pc = link.com
        ac = cross(e, pc) + cross(w, cross(w, pc)) + a  # (6.48)
        F = link.mass * ac  # (6.49)
        Iw = w @ link.inertia.T
        N = e @ link.inertia.T + cross(w, Iw)  # (6.50)
        Fs.append(F)
        Ns.append(N)
        if keep:
            for k, v in zip(rec, (w, e, a, ac, F, N)):
                rec[k].append(v)
    f = np.broadcast_to(ft, (m, 3)).astype(float)
    nn = np.broadcast_to(nt, (m, 3)).astype(float)
    if arm.tool is not None:
        Rt, Pt = arm.tool[:3, :3], arm.tool[:3, 3]
        f = f @ Rt.T
        nn = nn @ Rt.T
    else:
        Pt = np.zeros(3)
    fs, ns = [None] * n, [None] * n
    tau = np.zeros((m, n))
    for i in range(n - 1, -1, -1):
        if i < n - 1:
            R, P = Ts[i + 1]
            f = rotate(R, f)
            nn = rotate(R, nn)
        else:
            P = Pt
        nn = Ns[i] + nn + cross(arm.links[i].com, Fs[i]) + cross(P, f)  # (6.52)
        f = f + Fs[i]  # (6.51)
        fs[i], ns[i] = f, nn
        tau[:, i] = nn[:, 2] if arm.links[i].is_revolute else f[:, 2]  # (6.53)
    if not keep:
        return tau, None
    table = {k: np.stack(v, axis=1) for k, v in rec.items()}
    table["f"] = np.stack(fs, axis=1)
    table["n"] = np.stack(ns, axis=1)
    return tau, table


_COLUMNS = (
    ("omega", "&omega;<sub>i</sub>", "rad/s"),
    ("omegadot", "&omega;&#775;<sub>i</sub>", "rad/s&sup2;"),
    ("vdot", "v&#775;<sub>i</sub>", "m/s&sup2;"),
    ("vdot_c", "v&#775;<sub>Ci</sub>", "m/s&sup2;"),
    ("F", "F<sub>i</sub>", "N"),
    ("N", "N<sub>i</sub>", "N m"),
    ("f", "f<sub>i</sub>", "N"),
    ("n", "n<sub>i</sub>", "N m"),
)


@dataclass
class NewtonEulerTrace:
    """Every intermediate vector of :func:`newton_euler`, each in its link's own frame.

    Arrays have a row per link i = 1..n (index i - 1), shape (n, 3), or
    (m, n, 3) for a batch: ``omega``, ``omegadot``, ``vdot`` (of the frame's
    origin), ``vdot_c`` (of the centre of mass), ``F`` and ``N`` (the inertial
    force and moment, 6.49-6.50), ``f`` and ``n`` (exerted on link i by link
    i-1, 6.51-6.52); ``tau`` the joint torques.  ``vdot_0`` is the base's
    fictitious acceleration, -gravity.  ``link(i)`` gives one row; the HTML
    form is the notes' table.

    Attributes
    ----------
    omega, omegadot : numpy.ndarray, shape (n, 3) or (m, n, 3)
        Angular velocity (rad/s) and acceleration (rad/s^2), eq. 6.45-6.46.
    vdot, vdot_c : numpy.ndarray, shape (n, 3) or (m, n, 3)
        Linear acceleration of the frame's origin and of the centre of mass,
        m/s^2, eq. 6.47-6.48, the fictitious upward acceleration of gravity included.
    F, N : numpy.ndarray, shape (n, 3) or (m, n, 3)
        Inertial force (N) and moment (N m) of each link, eq. 6.49-6.50.
    f, n : numpy.ndarray, shape (n, 3) or (m, n, 3)
        Force (N) and moment (N m) exerted on link i by link i-1, eq. 6.51-6.52.
    tau : numpy.ndarray, shape (n,) or (m, n)
        Joint torques, N m (forces, N, for a prismatic joint), eq. 6.53.
    vdot_0 : numpy.ndarray, shape (3,) or (m, 3)
        The base's acceleration, -gravity, m/s^2.

    Examples
    --------
    The two-link arm held level: the base accelerates up at g, and link 1
    carries the weight of both links, 2 x 9.81 N:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> tau, tr = newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0), trace=True)
    >>> (tr.vdot_0 + 0.0).tolist(), (tr.link(1)["f"].round(2) + 0.0).tolist()
    ([0.0, 9.81, 0.0], [0.0, 19.62, 0.0])
    """

    omega: np.ndarray
    omegadot: np.ndarray
    vdot: np.ndarray
    vdot_c: np.ndarray
    F: np.ndarray
    N: np.ndarray
    f: np.ndarray
    n: np.ndarray
    tau: np.ndarray
    vdot_0: np.ndarray

    def link(self, i: int) -> dict[str, np.ndarray]:
        """The row of link i (1-based), as a dict of the eight vectors.

        Parameters
        ----------
        i : int
            The link number, 1..n.

        Returns
        -------
        dict of str to numpy.ndarray
            ``omega``, ``omegadot``, ``vdot``, ``vdot_c``, ``F``, ``N``, ``f``
            and ``n`` of link i, each of shape (3,), in frame {i}.

        Raises
        ------
        ValueError
            For the trace of a batch, or an ``i`` outside 1..n.

        Examples
        --------
        >>> from robolib.models import planar_2link
        >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
        >>> _, tr = newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0), trace=True)
        >>> row = tr.link(2)
        >>> list(row), (row["n"].round(2) + 0.0).tolist()
        (['omega', 'omegadot', 'vdot', 'vdot_c', 'F', 'N', 'f', 'n'], [0.0, 0.0, 9.81])
        """
        if self.omega.ndim != 2:
            raise ValueError("link(i) needs the trace of one state, not of a batch")
        if not 1 <= i <= len(self.tau):
            raise ValueError(f"i must be a link number 1..{len(self.tau)}, got {i}")
        return {k: getattr(self, k)[i - 1] for k, _, _ in _COLUMNS}

    def __repr__(self):
        if self.omega.ndim != 2:
            return f"NewtonEulerTrace(batch of {self.omega.shape[0]} states, {self.omega.shape[1]} links)"
        from .checks import fmt

        lines = [f"base: vdot_0 = {fmt(self.vdot_0)}"]
        for i in range(len(self.tau)):
            lines.append(f"link {i + 1}:")
            for k, _, unit in _COLUMNS:
                lines.append(f"  {k:<9}{fmt(getattr(self, k)[i])}  {html.unescape(unit)}")
            lines.append(f"  tau      {self.tau[i]:.4f}")
        return "\n".join(lines)

    def _repr_html_(self):
        if self.omega.ndim != 2:
            return html.escape(repr(self))
        from .checks import fmt

        head = "".join(f"<th>{label}<br>({unit})</th>" for _, label, unit in _COLUMNS) + "<th>&tau;<sub>i</sub></th>"
        cells = lambda v: "".join(f"<td><code>{html.escape(fmt(x))}</code></td>" for x in v)  # noqa: E731
        body = "<tr><td>0</td><td><code>[0, 0, 0]</code></td><td><code>[0, 0, 0]</code></td>" + (
            f"<td><code>{html.escape(fmt(self.vdot_0))}</code></td>" + "<td></td>" * 6 + "</tr>"
        )
        for i in range(len(self.tau)):
            body += f"<tr><td>{i + 1}</td>" + cells(getattr(self, k)[i] for k, _, _ in _COLUMNS)
            body += f"<td><code>{self.tau[i]:.4f}</code></td></tr>"
        return f'<table class="robolib-trace"><thead><tr><th>i</th>{head}</tr></thead><tbody>{body}</tbody></table>'


def _states(arm, *pairs):
    """Validate joint arrays of one shape: all (n,) or all (m, n) with the same m."""
    out, batched, shape = [], None, None
    for name, x in pairs:
        x2, b = as_joint_array(x, arm.n, name)
        if shape is not None and (x2.shape != shape or b != batched):
            raise ValueError(
                f"{pairs[0][0]} and {name} must have the same shape, got {np.shape(pairs[0][1])} and {np.shape(x)}"
            )
        shape, batched = x2.shape, b
        out.append(x2)
    return out, batched


def _load(x, name, m):
    """A 3-vector, or (m, 3) for a batch."""
    arr = as_float_array(x, name)
    if arr.shape == (3,) or (m > 1 and arr.shape == (m, 3)):
        return check_finite(arr, name)
    raise ValueError(f"{name} must have shape (3,){f' or ({m}, 3)' if m > 1 else ''}, got shape {arr.shape}")


def newton_euler(
    arm: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    qdd: ArrayLike,
    gravity: ArrayLike = GRAVITY,
    f_tip: ArrayLike = (0.0, 0.0, 0.0),
    n_tip: ArrayLike = (0.0, 0.0, 0.0),
    trace: bool = False,
) -> np.ndarray | tuple[np.ndarray, NewtonEulerTrace]:
    """Joint torques for a given motion: the iterative Newton-Euler formulation (Craig eq. 6.45-6.53).

    Outward, i = 0..N-1 (revolute joint i+1; prismatic in 6.33-6.35):

        w_{i+1}    = R^T w_i + qd Z                                      (6.45)
        wd_{i+1}   = R^T wd_i + R^T w_i x qd Z + qdd Z                   (6.46)
        vd_{i+1}   = R^T (wd_i x P_{i+1} + w_i x (w_i x P_{i+1}) + vd_i)  (6.47)
        vd_C{i+1}  = wd x P_C + w x (w x P_C) + vd                       (6.48)
        F = m vd_C,   N = I_C wd + w x I_C w                             (6.49-6.50)

    with R = ^i_{i+1}R; inward, i = N..1:

        f_i = ^i_{i+1}R f_{i+1} + F_i                                    (6.51)
        n_i = N_i + ^i_{i+1}R n_{i+1} + P_Ci x F_i + P_{i+1} x ^i_{i+1}R f_{i+1}   (6.52)
        tau_i = n_i . Z  (revolute),  f_i . Z  (prismatic)               (6.53)

    Gravity enters as the base acceleration vd_0 = -gravity; ``f_tip`` and
    ``n_tip`` are the load the hand exerts (f_{N+1}, n_{N+1}), in the tool frame.

    ``q``, ``qd``, ``qdd`` have shape (n,), giving tau of shape (n,), or (m, n)
    for a batch, giving (m, n), computed without a Python loop over the batch.
    With ``trace=True`` the result is ``(tau, NewtonEulerTrace)``.

    Parameters
    ----------
    arm : SerialArm
        The arm, with each link's ``mass`` (kg), ``com`` (m) and ``inertia``
        (kg m^2 about the centre of mass), both in the link's own frame.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad (revolute) or m (prismatic); a 2-D array is a
        batch of m states.
    qd : array_like, shape of ``q``
        Joint rates, rad/s or m/s.
    qdd : array_like, shape of ``q``
        Joint accelerations, rad/s^2 or m/s^2.
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down; for a batch
        of m > 1 states also (m, 3), one per state.  Zero leaves it out.
    f_tip : array_like, shape (3,), optional
        The force the hand exerts on the environment, N, in the tool frame
        (frame {N} when the arm has no tool); (m, 3) is allowed as for ``gravity``.
    n_tip : array_like, shape (3,), optional
        The moment the hand exerts on the environment, N m, in the same frame.
    trace : bool, optional
        Also return every intermediate vector as a :class:`NewtonEulerTrace`.

    Returns
    -------
    tau : numpy.ndarray, shape (n,) or (m, n)
        Joint torques, N m (revolute), or forces, N (prismatic).
    trace : NewtonEulerTrace
        Only with ``trace=True``, as the second item of a tuple ``(tau, trace)``.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q``, ``qd`` and ``qdd`` do not all have shape (n,) or all the same
        shape (m, n), ``gravity``, ``f_tip`` or ``n_tip`` has the wrong shape,
        or a value is not finite.

    Notes
    -----
    Gravity is not a force added to each link: it enters as a base
    acceleration ^0 vdot_0 = -gravity (Craig's trick), so with
    ``gravity=(0, -9.81, 0)`` the base accelerates upward at 9.81 m/s^2 and
    every link's inertial force F_i includes its weight.  The trace's
    ``vdot`` and ``vdot_c`` therefore include that fictitious acceleration.

    ``f_tip`` and ``n_tip`` are what the hand exerts ON the environment
    (Craig's f_{N+1}, n_{N+1}), expressed in the tool frame and applied at
    its origin, as in Craig eq. 5.80-5.83 and :func:`robolib.velocity.static_torques`.
    A force that the environment exerts on the hand (a contact force, a
    payload's weight) enters with the opposite sign.

    Examples
    --------
    The notes' two-link arm (point masses of 1 kg, links of 1 m) held level
    against gravity: joint 2 carries one weight at 1 m, joint 1 two weights,
    at 1 m and 2 m.

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0)).round(2).tolist()  # holding it level
    [29.43, 9.81]

    To press down on the environment with 10 N (``f_tip`` along -y), weightless,
    the joints turn clockwise, with the static torques J^T F (Craig eq. 5.96):

    >>> (newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, 0, 0), f_tip=(0, -10, 0)) + 0.0).tolist()
    [-20.0, -10.0]

    A batch of two states at once, the second with the forearm pointing up:

    >>> (newton_euler(arm, [[0, 0], [0, np.pi / 2]], np.zeros((2, 2)), np.zeros((2, 2)),
    ...               gravity=(0, -9.81, 0)).round(2) + 0.0).tolist()
    [[29.43, 9.81], [19.62, 0.0]]
    """
    check_arm(arm)
    if not trace and as_float_array(q, "q").ndim == 1:
        # One state: validate straight into Python floats and use the scalar recursion.
        n = arm.n
        args = [
            as_float_list(x, k, name)
            for x, k, name in (
                (q, n, "q"),
                (qd, n, "qd"),
                (qdd, n, "qdd"),
                (gravity, 3, "gravity"),
                (f_tip, 3, "f_tip"),
                (n_tip, 3, "n_tip"),
            )
        ]
        return np.array(_rnea_scalar(_data(arm), *args))
    (q2, qd2, qdd2), batched = _states(arm, ("q", q), ("qd", qd), ("qdd", qdd))
    m = q2.shape[0]
    g = _load(gravity, "gravity", m)
    ft = _load(f_tip, "f_tip", m)
    nt = _load(n_tip, "n_tip", m)
    tau, table = _rnea_batch(arm, q2, qd2, qdd2, g, ft, nt, keep=trace)
    if not trace:
        return tau
    tr = NewtonEulerTrace(
        tau=tau if batched else tau[0],
        vdot_0=-g,
        **{k: v if batched else v[0] for k, v in table.items()},
    )
    return (tau if batched else tau[0]), tr


# ----------------------------------------------------------------------------
# One step at a time, as a hand calculation (or the notes' program) does it
# ----------------------------------------------------------------------------


def _step_rotation(R):
    # Matrices typed from a printout with four decimals are off by ~1e-4.
    # 1e-3, ten times that, accepts them; a wrong sign or a swapped entry usually shows as far more.
    return as_rotation(R, "R", tol=1e-3)


def outward_step(
    R: ArrayLike,
    omega: ArrayLike,
    omegadot: ArrayLike,
    vdot: ArrayLike,
    P: ArrayLike,
    qd: float,
    qdd: float,
    joint: Literal["revolute", "prismatic"] = "revolute",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One outward step of Newton-Euler, from link i to link i+1 (Craig eq. 6.45-6.47; prismatic 6.33-6.35).

    ``R`` is ^i_{i+1}R (not its transpose), ``P`` is ^iP_{i+1}; ``omega``,
    ``omegadot``, ``vdot`` are link i's, in frame {i}; ``qd``, ``qdd`` joint
    i+1's rate and acceleration.  Returns link i+1's (omega, omegadot, vdot)
    in frame {i+1}.  :func:`newton_euler` is this, link after link.
    Rotation matrices typed with four decimals are accepted (tolerance 1e-3).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        ^i_{i+1}R, orthonormal within 1e-3, det = +1.
    omega : array_like, shape (3,)
        ^i omega_i, rad/s.
    omegadot : array_like, shape (3,)
        ^i omegadot_i, rad/s^2.
    vdot : array_like, shape (3,)
        ^i vdot_i, the acceleration of frame {i}'s origin, m/s^2 (for the base,
        -gravity).
    P : array_like, shape (3,)
        ^i P_{i+1}, the origin of frame {i+1} in {i}, m.
    qd : float
        Joint i+1's rate, rad/s (revolute) or m/s (prismatic).
    qdd : float
        Joint i+1's acceleration, rad/s^2 or m/s^2.
    joint : {"revolute", "prismatic"}, optional
        Joint i+1's type.

    Returns
    -------
    omega, omegadot, vdot : numpy.ndarray, shape (3,)
        Link i+1's, in frame {i+1}: rad/s, rad/s^2, m/s^2.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If a vector is not of shape (3,), ``R`` is not a proper rotation within
        1e-3, a value is not finite, or ``joint`` is not "revolute" or "prismatic".

    Examples
    --------
    The two-link arm's first step from the base, which accelerates up at g,
    with joint 1 turning at 2 rad/s; then the step to link 2, 1 m out, whose
    origin also has the centripetal acceleration omega^2 r = 4 m/s^2 towards
    joint 1:

    >>> w1, e1, a1 = outward_step(np.eye(3), [0, 0, 0], [0, 0, 0], [0, 9.81, 0], [0, 0, 0], 2.0, 0.0)
    >>> (w1 + 0.0).tolist(), (a1 + 0.0).tolist()
    ([0.0, 0.0, 2.0], [0.0, 9.81, 0.0])
    >>> w2, e2, a2 = outward_step(np.eye(3), w1, e1, a1, [1, 0, 0], 0.0, 0.0)
    >>> (a2 + 0.0).tolist()
    [-4.0, 9.81, 0.0]

    A prismatic joint adds the Coriolis term 2 omega x d' Z (Craig eq. 6.35):

    >>> (outward_step(np.eye(3), [1, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], 0.5, 0.0,
    ...               joint="prismatic")[2] + 0.0).tolist()
    [0.0, -1.0, 0.0]
    """
    R = _step_rotation(R)
    w, e, a = (as_vector(x, 3, name) for x, name in ((omega, "omega"), (omegadot, "omegadot"), (vdot, "vdot")))
    P = as_vector(P, 3, "P")
    qd, qdd = as_scalar(qd, "qd"), as_scalar(qdd, "qdd")
    Z = np.array([0.0, 0.0, 1.0])
    a_next = R.T @ (np.cross(e, P) + np.cross(w, np.cross(w, P)) + a)
    if joint == "revolute":
        w_next = R.T @ w + qd * Z
        e_next = R.T @ e + np.cross(R.T @ w, qd * Z) + qdd * Z
    elif joint == "prismatic":
        w_next = R.T @ w
        e_next = R.T @ e
        a_next = a_next + 2.0 * np.cross(w_next, qd * Z) + qdd * Z
    else:
        raise ValueError(f'joint must be "revolute" or "prismatic", got {joint!r}')
    return w_next, e_next, a_next


def link_forces(
    omega: ArrayLike, omegadot: ArrayLike, vdot: ArrayLike, com: ArrayLike, mass: float, inertia: ArrayLike
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The centre-of-mass acceleration and the inertial force and moment of one link (Craig eq. 6.48-6.50).

    All in the link's frame {i}; ``com`` is ^iP_Ci and ``inertia`` ^{Ci}I.
    Returns (vdot_c, F, N).

    Parameters
    ----------
    omega, omegadot : array_like, shape (3,)
        The link's angular velocity (rad/s) and acceleration (rad/s^2).
    vdot : array_like, shape (3,)
        The acceleration of the origin of {i}, m/s^2.
    com : array_like, shape (3,)
        ^iP_Ci, the centre of mass, m.
    mass : float
        The link's mass, kg, >= 0.
    inertia : array_like, shape (3, 3)
        ^{Ci}I, the inertia about the centre of mass, kg m^2; it must pass
        :func:`check_inertia` (unlike a :class:`robolib.kinematics.Link`'s).

    Returns
    -------
    vdot_c : numpy.ndarray, shape (3,)
        The acceleration of the centre of mass, m/s^2 (eq. 6.48).
    F : numpy.ndarray, shape (3,)
        The inertial force m vdot_c, N (eq. 6.49).
    N : numpy.ndarray, shape (3,)
        The inertial moment I omegadot + omega x I omega, N m (eq. 6.50).

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If a vector is not of shape (3,), ``mass`` is negative, ``inertia``
        fails :func:`check_inertia`, or a value is not finite.

    Examples
    --------
    Link 1 of the two-link arm (1 kg at 1 m) turning at 2 rad/s, its base
    accelerating up at g: F is the weight plus the centripetal m omega^2 r:

    >>> ac, F, N = link_forces([0, 0, 2], [0, 0, 0], [0, 9.81, 0], [1, 0, 0], 1.0, np.zeros((3, 3)))
    >>> (F + 0.0).tolist(), (N + 0.0).tolist()
    ([-4.0, 9.81, 0.0], [0.0, 0.0, 0.0])
    """
    w, e, a = (as_vector(x, 3, name) for x, name in ((omega, "omega"), (omegadot, "omegadot"), (vdot, "vdot")))
    pc = as_vector(com, 3, "com")
    mass = as_nonnegative(mass, "mass")
    I = check_inertia(inertia)
    ac = np.cross(e, pc) + np.cross(w, np.cross(w, pc)) + a
    return ac, mass * ac, I @ e + np.cross(w, I @ w)


def inward_step(
    R: ArrayLike, f_next: ArrayLike, n_next: ArrayLike, F: ArrayLike, N: ArrayLike, P: ArrayLike, com: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """One inward step, from link i+1 to link i (Craig eq. 6.51-6.52).

    ``R`` is ^i_{i+1}R, ``P`` is ^iP_{i+1}, ``f_next``, ``n_next`` the force and
    moment on link i+1 in frame {i+1} (for the last link, the load the hand
    exerts), ``F``, ``N`` link i's inertial force and moment and ``com``
    ^iP_Ci.  Returns (f_i, n_i) in frame {i}; the joint torque is n_i[2].

    Parameters
    ----------
    R : array_like, shape (3, 3)
        ^i_{i+1}R, orthonormal within 1e-3, det = +1 (for the last link, the
        tool's rotation).
    f_next, n_next : array_like, shape (3,)
        f_{i+1} (N) and n_{i+1} (N m), in frame {i+1}.
    F, N : array_like, shape (3,)
        Link i's inertial force (N) and moment (N m), from :func:`link_forces`.
    P : array_like, shape (3,)
        ^iP_{i+1}, m (for the last link, the tool frame's origin).
    com : array_like, shape (3,)
        ^iP_Ci, m.

    Returns
    -------
    f, n : numpy.ndarray, shape (3,)
        f_i (N) and n_i (N m), exerted on link i by link i-1, in frame {i}.
        The joint torque is n[2] (revolute) or the force f[2] (prismatic), eq. 6.53.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        If a vector is not of shape (3,), ``R`` is not a proper rotation within
        1e-3, or a value is not finite.

    Examples
    --------
    The two-link arm held level, from the unloaded tip inwards: each link's
    inertial force is its weight, 9.81 N up (gravity as a base acceleration).

    >>> F = [0, 9.81, 0]
    >>> f2, n2 = inward_step(np.eye(3), [0, 0, 0], [0, 0, 0], F, [0, 0, 0], [1, 0, 0], [1, 0, 0])
    >>> f1, n1 = inward_step(np.eye(3), f2, n2, F, [0, 0, 0], [1, 0, 0], [1, 0, 0])
    >>> round(float(n2[2]), 2), round(float(n1[2]), 2)   # as newton_euler gives
    (9.81, 29.43)
    """
    R = _step_rotation(R)
    fn, nn = as_vector(f_next, 3, "f_next"), as_vector(n_next, 3, "n_next")
    F, N = as_vector(F, 3, "F"), as_vector(N, 3, "N")
    P, pc = as_vector(P, 3, "P"), as_vector(com, 3, "com")
    Rf = R @ fn
    return Rf + F, N + R @ nn + np.cross(pc, F) + np.cross(P, Rf)


# ----------------------------------------------------------------------------
# The structure of the equations (Craig section 6.8)
# ----------------------------------------------------------------------------

_ZERO3 = (0.0, 0.0, 0.0)


def _mass_matrix_scalar(c, q, kin=None):
    """M(q) on floats, column by column: the torques for qdd = e_j with the arm at rest and no gravity.

    This is Walker and Orin's unit-vector method, with what rest implies
    written out: every omega is zero, links before j do not move, and M is
    symmetric, so column j needs the recursion over links j..N only.
    """
    rot, pos = _link_terms(c, q) if kin is None else kin
    n = c.n
    M = [[0.0] * n for _ in range(n)]
    for j in range(n):
        # Forward from link j: e = angular, a = linear acceleration, in each link's frame.
        if c.rev[j]:
            ex, ey, ez, ax, ay, az = 0.0, 0.0, 1.0, 0.0, 0.0, 0.0
        else:
            ex, ey, ez, ax, ay, az = 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
        Fs, Ns = [None] * n, [None] * n
        for i in range(j, n):
            if i > j:
                ct, st, ca, sa = rot[i]
                px, py, pz = pos[i]
                ux, uy, uz = ey * pz - ez * py + ax, ez * px - ex * pz + ay, ex * py - ey * px + az
                s = ca * ey + sa * ez
                ex, ey, ez = ct * ex + st * s, -st * ex + ct * s, ca * ez - sa * ey
                s = ca * uy + sa * uz
                ax, ay, az = ct * ux + st * s, -st * ux + ct * s, ca * uz - sa * uy
            qx, qy, qz = c.pc[i]
            mi = c.m[i]
            Fs[i] = (mi * (ey * qz - ez * qy + ax), mi * (ez * qx - ex * qz + ay), mi * (ex * qy - ey * qx + az))
            I0, I1, I2, I3, I4, I5, I6, I7, I8 = c.I[i]
            Ns[i] = (I0 * ex + I1 * ey + I2 * ez, I3 * ex + I4 * ey + I5 * ez, I6 * ex + I7 * ey + I8 * ez)
        column = _inward_scalar(c, rot, pos, Fs, Ns, _ZERO3, _ZERO3, _ZERO3, stop=j)  # no load at the tip
        for i in range(j, n):
            M[i][j] = M[j][i] = column[i]
    return M


def mass_matrix(arm: SerialArm, q: ArrayLike) -> np.ndarray:
    """The n x n mass matrix M(q) of tau = M qdd + V + G (Craig eq. 6.59).

    Column j is the torque that a unit acceleration of joint j alone needs,
    with the arm at rest and no gravity.  ``q`` of shape (m, n) gives (m, n, n).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad (revolute) or m (prismatic), or a batch of them.

    Returns
    -------
    numpy.ndarray, shape (n, n) or (m, n, n)
        M(q), symmetric: kg m^2 between revolute joints, kg between prismatic
        ones, kg m where they mix.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or ``q`` is not numeric.
    ValueError
        If ``q`` is not of shape (n,) or (m, n), or not finite.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> mass_matrix(planar_2link(1.0, 1.0, 1.0, 1.0), [0.0, 0.0]).tolist()   # eq. 6.60 at theta2 = 0
    [[5.0, 2.0], [2.0, 1.0]]

    A batch, the second state with theta2 = 90 degrees, where the coupling
    m2 l1 l2 c2 of eq. 6.60 vanishes:

    >>> mass_matrix(planar_2link(1.0, 1.0, 1.0, 1.0), [[0.0, 0.0], [0.0, np.pi / 2]]).round(12).tolist()
    [[[5.0, 2.0], [2.0, 1.0]], [[3.0, 1.0], [1.0, 1.0]]]
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    if not batched:
        return np.array(_mass_matrix_scalar(_data(arm), q2[0].tolist()))
    m, n = q2.shape
    qs = np.repeat(q2, n, axis=0)
    qdd = np.tile(np.eye(n), (m, 1))
    tau, _ = _rnea_batch(arm, qs, np.zeros_like(qs), qdd, np.zeros(3), np.zeros(3), np.zeros(3))
    return np.swapaxes(tau.reshape(m, n, n), 1, 2)


def velocity_terms(arm: SerialArm, q: ArrayLike, qd: ArrayLike) -> np.ndarray:
    """V(q, qd), the Coriolis and centrifugal torques of eq. 6.59: tau with qdd = 0 and no gravity.

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad or m.
    qd : array_like, shape of ``q``
        Joint rates, rad/s or m/s.

    Returns
    -------
    numpy.ndarray, shape (n,) or (m, n)
        V, N m (revolute) or N (prismatic), quadratic in ``qd``.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q`` and ``qd`` are not both (n,) or both the same (m, n), or a
        value is not finite.

    Examples
    --------
    Craig eq. 6.61 for the two-link arm at theta2 = 90 degrees with both rates
    1 rad/s: V = (-m2 l1 l2 s2 qd2^2 - 2 m2 l1 l2 s2 qd1 qd2, m2 l1 l2 s2 qd1^2) = (-3, 1):

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> velocity_terms(arm, [0.0, np.pi / 2], [1.0, 1.0]).round(12).tolist()
    [-3.0, 1.0]
    """
    check_arm(arm)
    (q2, qd2), batched = _states(arm, ("q", q), ("qd", qd))
    return newton_euler(
        arm,
        q2 if batched else q2[0],
        qd2 if batched else qd2[0],
        np.zeros_like(q2) if batched else np.zeros(arm.n),
        gravity=np.zeros(3),
    )


def gravity_terms(arm: SerialArm, q: ArrayLike, gravity: ArrayLike = GRAVITY) -> np.ndarray:
    """G(q), the torques that hold the arm still against gravity (eq. 6.59): tau with qd = qdd = 0.

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad or m.
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down (for a
        batch of m > 1 states also (m, 3)); it enters Newton-Euler as a base
        acceleration of -gravity.

    Returns
    -------
    numpy.ndarray, shape (n,) or (m, n)
        G, N m (revolute) or N (prismatic).

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q`` is not of shape (n,) or (m, n), ``gravity`` has the wrong
        shape, or a value is not finite.

    Examples
    --------
    Craig eq. 6.62 for the two-link arm with the forearm pointing up:
    G = ((m1 + m2) l1 g c1 + m2 l2 g c12, m2 l2 g c12) = (2 g, 0):

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> (gravity_terms(arm, [0.0, np.pi / 2], gravity=(0, -9.81, 0)).round(12) + 0.0).tolist()
    [19.62, 0.0]
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    z = np.zeros_like(q2) if batched else np.zeros(arm.n)
    return newton_euler(arm, q2 if batched else q2[0], z, z, gravity=gravity)


def velocity_products(qd: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """The vectors of eq. 6.64 and 6.65: ([qd1 qd2, qd1 qd3, ..., qd_{n-1} qd_n], [qd1^2, ..., qdn^2]).

    Parameters
    ----------
    qd : array_like, shape (n,)
        Joint rates, rad/s or m/s.

    Returns
    -------
    pairs : numpy.ndarray, shape (n (n - 1) / 2,)
        [qd qd], the products qd_j qd_k for j < k, in the order (1, 2), (1, 3),
        ..., (n-1, n) (eq. 6.64), (rad/s)^2.
    squares : numpy.ndarray, shape (n,)
        [qd^2], the squares qd_j^2 (eq. 6.65), (rad/s)^2.

    Raises
    ------
    TypeError
        If ``qd`` is not numeric.
    ValueError
        If ``qd`` is not 1-D, or not finite.

    Examples
    --------
    >>> pairs, squares = velocity_products([1.0, 2.0, 3.0])
    >>> pairs.tolist(), squares.tolist()
    ([2.0, 3.0, 6.0], [1.0, 4.0, 9.0])
    """
    qd = as_float_array(qd, "qd")
    if qd.ndim != 1:
        raise ValueError(f"qd must have shape (n,), got shape {qd.shape}")
    check_finite(qd, "qd")
    n = len(qd)
    pairs = np.array([qd[j] * qd[k] for j in range(n) for k in range(j + 1, n)])
    return pairs, qd**2


@dataclass
class ConfigurationSpace:
    """tau = M qdd + B [qd qd] + C [qd^2] + G (Craig eq. 6.63): each a function of q only.

    Made by :func:`configuration_space` at one configuration q.

    Attributes
    ----------
    M : numpy.ndarray, shape (n, n)
        The mass matrix M(q) (eq. 6.59), kg m^2 for revolute joints.
    B : numpy.ndarray, shape (n, n (n - 1) / 2)
        The Coriolis matrix B(q), multiplying the products of :func:`velocity_products`, kg m^2.
    C : numpy.ndarray, shape (n, n)
        The centrifugal matrix C(q), multiplying the squared rates, kg m^2.
    G : numpy.ndarray, shape (n,)
        The gravity torques G(q), N m.

    Examples
    --------
    For a three-joint arm B has one column per pair of joints, (1, 2), (1, 3)
    and (2, 3) (more in :func:`configuration_space`):

    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.3, 0.2, 0.1, m=(1.0, 1.0, 1.0), com=[(0.15, 0, 0), (0.1, 0, 0), (0.05, 0, 0)])
    >>> cs = configuration_space(arm, [0.1, 0.2, 0.3])
    >>> cs.M.shape, cs.B.shape, cs.C.shape, cs.G.shape
    ((3, 3), (3, 3), (3, 3), (3,))
    """

    M: np.ndarray
    B: np.ndarray
    C: np.ndarray
    G: np.ndarray

    def torque(self, qd: ArrayLike, qdd: ArrayLike) -> np.ndarray:
        """tau from the configuration-space form, for comparison with :func:`newton_euler`.

        Parameters
        ----------
        qd : array_like, shape (n,)
            Joint rates, rad/s or m/s.
        qdd : array_like, shape (n,)
            Joint accelerations, rad/s^2 or m/s^2 (not validated beyond numpy's
            conversion and the matrix product's shape check).

        Returns
        -------
        numpy.ndarray, shape (n,)
            M qdd + B [qd qd] + C [qd^2] + G, N m (revolute) or N (prismatic).

        Raises
        ------
        TypeError
            If ``qd`` is not numeric.
        ValueError
            If ``qd`` is not 1-D or not finite, or a shape does not match n.

        Examples
        --------
        At any state it gives Newton-Euler's torques:

        >>> from robolib.models import planar_2link
        >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
        >>> cs = configuration_space(arm, [0.3, 0.7], gravity=(0, -9.81, 0))
        >>> tau = newton_euler(arm, [0.3, 0.7], [0.5, -1.0], [2.0, 1.0], gravity=(0, -9.81, 0))
        >>> bool(np.allclose(cs.torque([0.5, -1.0], [2.0, 1.0]), tau, rtol=0, atol=1e-12))
        True
        """
        pairs, squares = velocity_products(qd)
        return self.M @ np.asarray(qdd, float) + self.B @ pairs + self.C @ squares + self.G


def configuration_space(arm: SerialArm, q: ArrayLike, gravity: ArrayLike = GRAVITY) -> ConfigurationSpace:
    """M(q), the Coriolis matrix B(q) (n x n(n-1)/2), the centrifugal matrix C(q) (n x n) and G(q) (eq. 6.63).

    V is quadratic in qd, so its coefficients are read off from V at unit rates:
    C[:, j] = V(q, e_j) and B[:, (j, k)] = V(q, e_j + e_k) - V(q, e_j) - V(q, e_k),
    with the pairs (j, k), j < k, in the order of eq. 6.64.

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,)
        One configuration, rad or m (no batch).
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down.

    Returns
    -------
    ConfigurationSpace
        M (n, n), B (n, n (n - 1) / 2), C (n, n) and G (n,) at ``q``, with
        ``torque(qd, qdd)`` to evaluate eq. 6.63.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q`` is not of shape (n,), ``gravity`` not of shape (3,), or a
        value is not finite.

    Examples
    --------
    The two-link arm of Craig Fig. 6.6 (l1 = l2 = m1 = m2 = 1) at theta2 = 90
    degrees, where Craig gives B = (-2 m2 l1 l2 s2, 0)^T and
    C = [[0, -m2 l1 l2 s2], [m2 l1 l2 s2, 0]]:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> q = [0.0, np.pi / 2]
    >>> cs = configuration_space(arm, q, gravity=(0, -9.81, 0))
    >>> (cs.B.round(12) + 0.0).tolist(), (cs.C.round(12) + 0.0).tolist()
    ([[-2.0], [0.0]], [[0.0, -1.0], [1.0, 0.0]])

    B [qd qd] + C [qd^2] reproduces V(q, qd) of :func:`velocity_terms` (eq. 6.63):

    >>> qd = [0.5, -1.5]
    >>> pairs, squares = velocity_products(qd)
    >>> (cs.B @ pairs + cs.C @ squares).round(12).tolist(), velocity_terms(arm, q, qd).round(12).tolist()
    ([-0.75, 0.25], [-0.75, 0.25])
    """
    check_arm(arm)
    q = as_vector(q, arm.n, "q")
    n = arm.n
    E = np.eye(n)
    C = np.column_stack([velocity_terms(arm, q, E[j]) for j in range(n)])
    B = np.zeros((n, n * (n - 1) // 2))
    col = 0
    for j in range(n):
        for k in range(j + 1, n):
            B[:, col] = velocity_terms(arm, q, E[j] + E[k]) - C[:, j] - C[:, k]
            col += 1
    return ConfigurationSpace(mass_matrix(arm, q), B, C, gravity_terms(arm, q, gravity))


# ----------------------------------------------------------------------------
# Forward dynamics and simulation (Craig section 6.12)
# ----------------------------------------------------------------------------


def _solve_spd(M, b):
    """Solve M x = b for a small symmetric positive-definite M (lists), by Cholesky; None if not PD."""
    n = len(b)
    if n == 1:
        return [b[0] / M[0][0]] if M[0][0] > 0.0 else None
    if n == 2:
        a, o, d = M[0][0], M[0][1], M[1][1]
        det = a * d - o * o
        if a <= 0.0 or det <= 0.0:
            return None
        return [(d * b[0] - o * b[1]) / det, (a * b[1] - o * b[0]) / det]
    L = [[0.0] * n for _ in range(n)]
    for i in range(n):
        for j in range(i + 1):
            s = M[i][j]
            for k in range(j):
                s -= L[i][k] * L[j][k]
            if i == j:
                if s <= 0.0:
                    return None
                L[i][i] = math.sqrt(s)
            else:
                L[i][j] = s / L[j][j]
    y = [0.0] * n
    for i in range(n):
        s = b[i]
        for k in range(i):
            s -= L[i][k] * y[k]
        y[i] = s / L[i][i]
    x = [0.0] * n
    for i in range(n - 1, -1, -1):
        s = y[i]
        for k in range(i + 1, n):
            s -= L[k][i] * x[k]
        x[i] = s / L[i][i]
    return x


def _fd_scalar(c, q, qd, tau, g, ft=_ZERO3, nt=_ZERO3):
    """qdd = M^-1 (tau - V - G) on floats (6.115)."""
    kin = _link_terms(c, q)
    bias = _rnea_scalar(c, q, qd, [0.0] * c.n, g, ft, nt, kin)
    M = _mass_matrix_scalar(c, q, kin)
    rhs = [t - b for t, b in zip(tau, bias)]
    x = _solve_spd(M, rhs)
    if x is None:
        raise ValueError(f"the mass matrix is singular at q = {list(q)}: give every moving link some mass or inertia")
    return x


class FloatDynamics:
    """One arm's inverse and forward dynamics on Python floats, for a loop that has checked its inputs.

    :func:`newton_euler` and :func:`forward_dynamics` check every argument on
    every call, which is most of their cost for a small arm.  A simulation or
    a controller that calls them thousands of times checks the arm once, when
    it makes a ``FloatDynamics``, and its own inputs once, before its loop;
    the methods then check nothing.  They compute what the checked functions
    compute, with the same code (tests/test_dynamics.py compares them).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.  It is read when the object
        is made (and kept, so that making another for the same arm costs little):
        change the arm, make a new one.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm.

    Examples
    --------
    The notes' two-link arm held level (as in :func:`newton_euler`), and
    released from there (as in :func:`forward_dynamics`):

    >>> from robolib.models import planar_2link
    >>> dyn = FloatDynamics(planar_2link(1.0, 1.0, 1.0, 1.0))
    >>> [round(t, 2) for t in dyn.torques([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], (0.0, -9.81, 0.0))]
    [29.43, 9.81]
    >>> [round(a, 9) for a in dyn.accelerations([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], (0.0, -9.81, 0.0))]
    [-9.81, 9.81]
    """

    __slots__ = ("arm", "n", "_c")

    def __init__(self, arm: SerialArm):
        check_arm(arm)
        self.arm, self.n, self._c = arm, arm.n, _data(arm)

    def torques(self, q: list[float], qd: list[float], qdd: list[float], gravity: tuple[float, ...]) -> list[float]:
        """tau = M(q) qdd + V(q, qd) + G(q), by Newton-Euler (Craig eq. 6.45-6.53), no load at the hand.

        Parameters
        ----------
        q, qd, qdd : list of float, length n
            Joint positions (rad or m), rates and accelerations.
        gravity : sequence of 3 floats
            Gravity in the base frame, m/s^2.

        Returns
        -------
        list of float
            The joint torques, N m (N for a prismatic joint).

        Examples
        --------
        The notes' two-link arm (point masses at the link ends) held level: with
        l = m = 1 the shoulder carries both weights, at 1 m and 2 m, so 3 g, and
        the elbow the outer one at 1 m, g:

        >>> from robolib.models import planar_2link
        >>> dyn = FloatDynamics(planar_2link(1.0, 1.0, 1.0, 1.0))
        >>> [round(t / 9.81, 12) for t in dyn.torques([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], (0.0, -9.81, 0.0))]
        [3.0, 1.0]
        """
        return _rnea_scalar(self._c, q, qd, qdd, gravity, _ZERO3, _ZERO3)

    def accelerations(self, q: list[float], qd: list[float], tau: list[float],
                      gravity: tuple[float, ...]) -> list[float]:
        """qdd = M(q)^-1 (tau - V(q, qd) - G(q)) (Craig eq. 6.115), no load at the hand.

        Parameters
        ----------
        q, qd, tau : list of float, length n
            Joint positions (rad or m), rates and torques (N m or N).
        gravity : sequence of 3 floats
            Gravity in the base frame, m/s^2.

        Returns
        -------
        list of float
            The joint accelerations, rad/s^2 (m/s^2 for a prismatic joint).

        Raises
        ------
        ValueError
            If the mass matrix is singular (a moving link without mass or inertia).

        Examples
        --------
        The torques that hold the arm level give it no acceleration:

        >>> from robolib.models import planar_2link
        >>> dyn, g = FloatDynamics(planar_2link(1.0, 1.0, 1.0, 1.0)), (0.0, -9.81, 0.0)
        >>> hold = dyn.torques([0.0, 0.0], [0.0, 0.0], [0.0, 0.0], g)
        >>> [abs(round(a, 12)) for a in dyn.accelerations([0.0, 0.0], [0.0, 0.0], hold, g)]
        [0.0, 0.0]
        """
        return _fd_scalar(self._c, q, qd, tau, gravity)


def forward_dynamics(
    arm: SerialArm,
    q: ArrayLike,
    qd: ArrayLike,
    tau: ArrayLike,
    gravity: ArrayLike = GRAVITY,
    f_tip: ArrayLike = (0.0, 0.0, 0.0),
    n_tip: ArrayLike = (0.0, 0.0, 0.0),
    friction: Callable[[np.ndarray, np.ndarray], ArrayLike] | None = None,
) -> np.ndarray:
    """Joint accelerations caused by joint torques: qdd = M^-1 (tau - V - G - F) (Craig eq. 6.115).

    V + G (and the load at the hand, if any) come from one Newton-Euler pass
    with qdd = 0; M from :func:`mass_matrix`.  ``friction(q, qd)``, if given,
    returns the friction torques F.  Shapes (n,) or a batch (m, n).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad (revolute) or m (prismatic).
    qd : array_like, shape of ``q``
        Joint rates, rad/s or m/s.
    tau : array_like, shape of ``q``
        Joint torques, N m (forces, N, for prismatic joints).
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down (for a batch
        of m > 1 states also (m, 3)).
    f_tip, n_tip : array_like, shape (3,), optional
        The force (N) and moment (N m) the hand exerts on the environment, in
        the tool frame, as for :func:`newton_euler`.
    friction : callable, optional
        ``friction(q, qd)`` returning the friction torques F, N m, of ``q``'s
        shape (it is called with the arrays as given, (n,) or (m, n)).

    Returns
    -------
    numpy.ndarray, shape of ``q``
        Joint accelerations, rad/s^2 (m/s^2 for prismatic joints).

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If the shapes do not match, a value is not finite, ``friction``
        returns the wrong number of values, or (for one state) the mass matrix
        is singular because a moving link has neither mass nor inertia.
    numpy.linalg.LinAlgError
        For a batch whose mass matrix is singular.

    Examples
    --------
    The torques that hold the two-link arm level (:func:`newton_euler`) give no
    acceleration:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> (forward_dynamics(arm, [0, 0], [0, 0], [29.43, 9.81], gravity=(0, -9.81, 0)).round(9) + 0.0).tolist()
    [0.0, 0.0]

    Released without torque it falls: M^-1 (-G) = [[1, -2], [-2, 5]] (-29.43, -9.81)
    = (-9.81, 9.81) rad/s^2.  A friction torque equal to the holding torque
    cancels it, with the same result:

    >>> forward_dynamics(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0)).round(9).tolist()
    [-9.81, 9.81]
    >>> hold = np.array([29.43, 9.81])
    >>> forward_dynamics(arm, [0, 0], [0, 0], hold, gravity=(0, -9.81, 0),
    ...                  friction=lambda q, qd: hold).round(9).tolist()
    [-9.81, 9.81]
    """
    check_arm(arm)
    if friction is None and as_float_array(q, "q").ndim == 1:
        n = arm.n
        args = [
            as_float_list(x, k, name)
            for x, k, name in (
                (q, n, "q"),
                (qd, n, "qd"),
                (tau, n, "tau"),
                (gravity, 3, "gravity"),
                (f_tip, 3, "f_tip"),
                (n_tip, 3, "n_tip"),
            )
        ]
        return np.array(_fd_scalar(_data(arm), *args))
    (q2, qd2, tau2), batched = _states(arm, ("q", q), ("qd", qd), ("tau", tau))
    m = q2.shape[0]
    g = _load(gravity, "gravity", m)
    ft, nt = _load(f_tip, "f_tip", m), _load(n_tip, "n_tip", m)
    if friction is not None:
        tau2 = tau2 - np.asarray(
            friction(q2 if batched else q2[0], qd2 if batched else qd2[0]), dtype=float
        ).reshape(m, arm.n)
    if not batched:
        c = _data(arm)
        return np.array(
            _fd_scalar(c, q2[0].tolist(), qd2[0].tolist(), tau2[0].tolist(), g.tolist(), ft.tolist(), nt.tolist())
        )
    bias, _ = _rnea_batch(arm, q2, qd2, np.zeros_like(q2), g, ft, nt)
    M = mass_matrix(arm, q2)
    return np.linalg.solve(M, (tau2 - bias)[..., None])[..., 0]


@dataclass
class Simulation:
    """A simulated motion: times ``t`` (k+1,), joint positions ``q``, rates ``qd``,
    accelerations ``qdd`` and torques ``tau``, each (k+1, n).

    Made by :func:`simulate`; row i is the state at t[i] = i dt.

    Attributes
    ----------
    t : numpy.ndarray, shape (k + 1,)
        Times, s.
    q, qd, qdd : numpy.ndarray, shape (k + 1, n)
        Joint positions (rad or m), rates (rad/s or m/s) and the accelerations
        acting at each time (rad/s^2 or m/s^2).
    tau : numpy.ndarray, shape (k + 1, n)
        The commanded joint torques at each time, N m (N for prismatic joints),
        friction not subtracted.
    method : str
        "euler" or "rk4".
    dt : float
        The step, s.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> sim = simulate(planar_2link(1.0, 1.0), None, [0, 0], [0, 0], dt=0.01, duration=0.1)
    >>> sim.method, sim.t.shape, sim.q.shape, sim.tau.shape
    ('rk4', (11,), (11, 2), (11, 2))
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    tau: np.ndarray
    method: str
    dt: float


def _torque_function(torque, n):
    """The torque as a function (t, q, qd) -> list of n floats: None is zero, an array is held constant."""
    if torque is None:
        zero = [0.0] * n
        return lambda t, q, qd: zero
    if callable(torque):

        def f(t, q, qd):
            out = as_float_array(torque(t, np.array(q), np.array(qd)), "torque(t, q, qd)")
            if out.shape != (n,):
                raise ValueError(f"torque(t, q, qd) must return shape ({n},), got shape {out.shape}")
            return check_finite(out, "torque(t, q, qd)").tolist()

        return f
    const = as_vector(torque, n, "torque").tolist()
    return lambda t, q, qd: const


#: Runs with at least this many steps may show a progress bar (if they also take over 2 s).
_LONG_RUN = 20_000


def simulate(
    arm: SerialArm,
    torque: ArrayLike | Callable[[float, np.ndarray, np.ndarray], ArrayLike] | None,
    q0: ArrayLike,
    qd0: ArrayLike,
    dt: float,
    duration: float,
    method: Literal["euler", "rk4"] = "rk4",
    gravity: ArrayLike = GRAVITY,
    friction: Callable[[np.ndarray, np.ndarray], ArrayLike] | None = None,
    progress: bool | None = None,
) -> Simulation:
    """Integrate the arm's motion under a joint torque (Craig section 6.12).

    ``torque`` is None (no torque), a constant vector, or ``torque(t, q, qd)``
    returning the n torques.  From ``q0``, ``qd0`` the motion is stepped with
    ``dt`` for ``duration`` seconds:

    * ``method="euler"``, the notes' scheme (6.117):
      qd(t+dt) = qd + qdd dt,  q(t+dt) = q + qd dt + qdd dt^2 / 2;
    * ``method="rk4"``, the classical fourth-order Runge-Kutta scheme on the
      state (q, qd), whose error per unit time falls as dt^4 instead of dt.

    ``progress``: None shows a tqdm bar for runs of 20 000 steps or more that
    take longer than 2 s, True always, False never.  ``friction(q, qd)`` adds a friction torque.
    Both steps come from :mod:`robolib.integrate`.  Returns a :class:`Simulation`
    whose ``qdd`` and ``tau`` are those acting at each grid time.

    Raises ``ValueError`` when ``duration`` is not a whole number of steps
    ``dt`` (a dt longer than a non-zero duration included), rather than
    stopping short of it.

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    torque : None, array_like of shape (n,), or callable
        The joint torques, N m (N for prismatic joints): none, constant, or
        ``torque(t, q, qd)`` with t in s and q, qd arrays of shape (n,),
        returning shape (n,).  RK4 calls it at the start, middle and end of
        each step.
    q0 : array_like, shape (n,)
        Initial joint positions, rad or m.
    qd0 : array_like, shape (n,)
        Initial joint rates, rad/s or m/s.
    dt : float
        The step, s, > 0.
    duration : float
        The simulated time, s, >= 0, a whole number of steps ``dt``.
    method : {"rk4", "euler"}, optional
        The integration scheme.
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down.
    friction : callable, optional
        ``friction(q, qd)`` returning the friction torques F (n,), N m, which
        are subtracted from the torque, as in :func:`forward_dynamics`.
    progress : bool or None, optional
        Whether to show a tqdm progress bar (None: only on long runs).

    Returns
    -------
    Simulation
        Times (k+1,) with k = duration / dt, and q, qd, qdd, tau, each (k+1, n).

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument (or what ``torque`` or
        ``friction`` returns) is not numeric.
    ValueError
        If ``q0``, ``qd0``, ``gravity`` or the torques have the wrong shape or
        are not finite, ``dt`` is not > 0, ``duration`` negative or not a
        whole number of steps, ``method`` unknown, or the mass matrix singular.

    Examples
    --------
    The two-link arm released from level: the notes' Euler scheme's first
    step gives qd = qdd dt and q = qdd dt^2 / 2, with qdd = (-9.81, 9.81) rad/s^2
    (:func:`forward_dynamics`):

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> sim = simulate(arm, None, [0, 0], [0, 0], dt=0.01, duration=0.02, method="euler", gravity=(0, -9.81, 0))
    >>> sim.t.tolist(), sim.q[1].round(9).tolist(), sim.qd[1].round(9).tolist()
    ([0.0, 0.01, 0.02], [-0.0004905, 0.0004905], [-0.0981, 0.0981])

    A duration that is not a whole number of steps is refused:

    >>> simulate(arm, None, [0, 0], [0, 0], dt=0.3, duration=1.0)
    Traceback (most recent call last):
        ...
    ValueError: duration must be a whole number of steps dt, got duration = 1 s and dt = 0.3 s (3.33333 steps)
    """
    check_arm(arm)
    n = arm.n
    q = as_vector(q0, n, "q0").tolist()
    qd = as_vector(qd0, n, "qd0").tolist()
    dt, duration = as_positive(dt, "dt"), as_nonnegative(duration, "duration")
    if method not in ("euler", "rk4"):
        raise ValueError(f'method must be "euler" or "rk4", got {method!r}')
    g = as_vector(gravity, 3, "gravity").tolist()
    c = _data(arm)
    tau_fn = _torque_function(torque, n)
    steps = whole_steps(duration, dt)
    if friction is None:

        def acc(t, q, qd):
            tau = tau_fn(t, q, qd)
            return _fd_scalar(c, q, qd, tau, g), tau

    else:

        def acc(t, q, qd):
            tau = tau_fn(t, q, qd)
            fr = as_vector(friction(np.array(q), np.array(qd)), n, "friction(q, qd)").tolist()
            return _fd_scalar(c, q, qd, [a - b for a, b in zip(tau, fr)], g), tau

    QDD = np.empty((steps + 1, n))
    TAU = np.empty((steps + 1, n))

    def deriv(i, stage, y):
        q, qd = y[:n], y[n:]
        a, tau = acc(i * dt + 0.5 * stage * dt, q, qd)
        if stage == 0:  # the start of step i is grid point i: record what acts there
            QDD[i], TAU[i] = a, tau
        return qd + a

    bar = None
    if progress or (progress is None and steps >= _LONG_RUN):
        from tqdm.auto import tqdm

        bar = tqdm(total=steps, delay=0 if progress else 2.0, desc=f"simulate ({method})", unit="step", leave=False)

    def after_step(k):
        if (k + 1) % 500 == 0 or k + 1 == steps:
            bar.update(k + 1 - bar.n)

    y = integrate(deriv, q + qd, steps, dt, method=method, after_step=None if bar is None else after_step)
    if bar is not None:
        bar.close()
    Q, QD = y[:, :n], y[:, n:]
    QDD[steps], TAU[steps] = acc(steps * dt, Q[steps].tolist(), QD[steps].tolist())
    return Simulation(np.arange(steps + 1) * dt, Q, QD, QDD, TAU, method, dt)


# ----------------------------------------------------------------------------
# Energy
# ----------------------------------------------------------------------------


def kinetic_energy(arm: SerialArm, q: ArrayLike, qd: ArrayLike) -> float | np.ndarray:
    """Kinetic energy, the sum over links of m v_C.v_C / 2 + w.I_C w / 2 (Craig eq. 6.69-6.70).

    Computed from the propagated link velocities (not from M), so that
    ``qd @ M @ qd / 2`` can be checked against it.  Shapes (n,) or (m, n).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad or m.
    qd : array_like, shape of ``q``
        Joint rates, rad/s or m/s.

    Returns
    -------
    float or numpy.ndarray of shape (m,)
        The kinetic energy, J; an array for a batch.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q`` and ``qd`` are not both (n,) or both the same (m, n), or a
        value is not finite.

    Examples
    --------
    The two-link arm stretched out with joint 1 turning at 1 rad/s: masses of
    1 kg moving at 1 and 2 m/s, so 0.5 + 2 = 2.5 J, which is qd^T M qd / 2:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> kinetic_energy(arm, [0.0, 0.0], [1.0, 0.0])
    2.5
    >>> float(np.array([1.0, 0.0]) @ mass_matrix(arm, [0.0, 0.0]) @ [1.0, 0.0] / 2)
    2.5
    """
    check_arm(arm)
    (q2, qd2), batched = _states(arm, ("q", q), ("qd", qd))
    W, V, _ = outward_velocities(arm, q2, qd2)
    k = np.zeros(q2.shape[0])
    for i, link in enumerate(arm.links):
        w, v = W[:, i], V[:, i]
        vc = v + cross(w, np.broadcast_to(link.com, w.shape))
        k += 0.5 * link.mass * np.sum(vc * vc, axis=1) + 0.5 * np.sum(w * (w @ link.inertia.T), axis=1)
    return k if batched else float(k[0])


def potential_energy(arm: SerialArm, q: ArrayLike, gravity: ArrayLike = GRAVITY) -> float | np.ndarray:
    """Potential energy -sum m_i g . ^0P_Ci, zero with every centre of mass at the base origin (Craig eq. 6.71).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad or m.
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down.

    Returns
    -------
    float or numpy.ndarray of shape (m,)
        The potential energy, J; an array for a batch.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        If ``q`` is not of shape (n,) or (m, n), ``gravity`` not of shape (3,),
        or a value is not finite.

    Examples
    --------
    The two-link arm pointing straight up lifts its 1 kg masses by 1 m and
    2 m: 9.81 (1 + 2) = 29.43 J; level, it has none:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> (potential_energy(arm, [[np.pi / 2, 0.0], [0.0, 0.0]], gravity=(0, -9.81, 0)).round(12) + 0.0).tolist()
    [29.43, 0.0]
    """
    check_arm(arm)
    q2, batched = as_joint_array(q, arm.n)
    g = as_vector(gravity, 3, "gravity")
    Ts = link_frames(arm, q2)
    u = np.zeros(q2.shape[0])
    for i, link in enumerate(arm.links):
        pc = Ts[:, i, :3, :3] @ link.com + Ts[:, i, :3, 3]
        u -= link.mass * (pc @ g)
    return u if batched else float(u[0])


def total_energy(arm: SerialArm, q: ArrayLike, qd: ArrayLike, gravity: ArrayLike = GRAVITY) -> float | np.ndarray:
    """Kinetic plus potential energy; constant along an unforced, frictionless motion (Craig eq. 6.69-6.71).

    Parameters
    ----------
    arm : SerialArm
        The arm, with its links' mass properties.
    q : array_like, shape (n,) or (m, n)
        Joint positions, rad or m.
    qd : array_like, shape of ``q``
        Joint rates, rad/s or m/s.
    gravity : array_like, shape (3,), optional
        The gravity vector in the base frame, m/s^2, pointing down.

    Returns
    -------
    float or numpy.ndarray of shape (m,)
        The total energy, J; an array for a batch.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm, or an argument is not numeric.
    ValueError
        As for :func:`kinetic_energy` and :func:`potential_energy`.

    Examples
    --------
    Half a second of the two-link arm falling from level, simulated with RK4,
    keeps its energy to within 1e-8 J:

    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> sim = simulate(arm, None, [0, 0], [0, 0], dt=0.001, duration=0.5, gravity=(0, -9.81, 0))
    >>> E = total_energy(arm, sim.q, sim.qd, gravity=(0, -9.81, 0))
    >>> E.shape, bool(np.ptp(E) < 1e-8)
    ((501,), True)
    """
    return kinetic_energy(arm, q, qd) + potential_energy(arm, q, gravity)
