"""Sympy derivations for Chapters 5 and 6: the planar 2-link Jacobians and its M, V, G.

The arm is Craig's Fig. 5.8 / Fig. 6.6: two revolute joints about z, link
lengths l1 and l2, and (for the dynamics) point masses m1 and m2 at the
distal end of each link, with gravity g pointing along -y of the base.

Everything is derived, not typed in: the Jacobians by differentiating the
forward kinematics, M, V and G by Lagrange's equations and, independently,
by a symbolic run of the Newton-Euler recursion.  The notes' printed
expressions are here too (``notes_*``), so that a test and the notebook can
show that the derivations reproduce them.  The derivations are cached: each
runs once per session.

Units, where the symbols stand for numbers: angles in rad, rates in rad/s,
accelerations in rad/s^2, lengths in m, masses in kg, g in m/s^2; torques
(M thetaddot, V, G) in N m.
"""

from __future__ import annotations

from collections import namedtuple
from collections.abc import Sequence
from functools import lru_cache

import sympy as sp

__all__ = [
    "planar2_symbols",
    "planar2_fk",
    "planar2_jacobians",
    "notes_planar2_jacobians",
    "planar2_jacobian_dot",
    "notes_planar2_jacobian_dot",
    "planar2_mvg",
    "planar2_newton_euler",
    "notes_planar2_mvg",
    "planar2_mvg_numeric",
    "time_derivative",
    "pythagoras",
]

Planar2Symbols = namedtuple("Planar2Symbols", "th1 th2 thd1 thd2 thdd1 thdd2 l1 l2 m1 m2 g")
MVG = namedtuple("MVG", "M V G")


@lru_cache(maxsize=None)
def planar2_symbols() -> Planar2Symbols:
    """The symbols: joint angles, rates and accelerations, lengths, masses and g.

    All are real; lengths, masses and g are positive.  The rates and
    accelerations are named in LaTeX (``\\dot{\\theta}_1``), so that they
    display as in the notes in a notebook.  Cached: every call returns the
    same symbols.

    Returns
    -------
    Planar2Symbols
        A named tuple ``(th1, th2, thd1, thd2, thdd1, thdd2, l1, l2, m1, m2,
        g)``: theta_i (rad), thetadot_i (rad/s), thetaddot_i (rad/s^2), link
        lengths l_i (m), point masses m_i (kg) and gravity g (m/s^2).

    Examples
    --------
    >>> s = planar2_symbols()
    >>> s.th1, s.l1, s.th1.is_real, s.l1.is_positive
    (theta_1, l_1, True, True)
    """
    th1, th2, thd1, thd2, thdd1, thdd2 = sp.symbols(
        r"theta_1 theta_2 \dot{\theta}_1 \dot{\theta}_2 \ddot{\theta}_1 \ddot{\theta}_2", real=True
    )
    l1, l2, m1, m2, g = sp.symbols("l_1 l_2 m_1 m_2 g", positive=True)
    return Planar2Symbols(th1, th2, thd1, thd2, thdd1, thdd2, l1, l2, m1, m2, g)


def time_derivative(
    expr: sp.Expr,
    coords: Sequence[sp.Symbol] | None = None,
    rates: Sequence[sp.Symbol] | None = None,
    accels: Sequence[sp.Symbol] | None = None,
) -> sp.Expr:
    """d/dt of an expression in the joint angles and rates, by the chain rule.

    d expr / dt = sum_k (d expr / d theta_k) thetadot_k + (d expr / d thetadot_k) thetaddot_k.

    Parameters
    ----------
    expr : sympy expression
        A function of the joint angles and rates (and of constants).
    coords, rates, accels : sequence of sympy.Symbol, optional
        The coordinates, their rates and their accelerations, paired in
        order; default (theta1, theta2), (thetadot1, thetadot2) and
        (thetaddot1, thetaddot2) of :func:`planar2_symbols`.

    Returns
    -------
    sympy expression
        The time derivative, not simplified (units of ``expr`` per second).

    Examples
    --------
    >>> s = planar2_symbols()
    >>> time_derivative(sp.cos(s.th1)) == -sp.sin(s.th1) * s.thd1
    True
    >>> time_derivative(s.thd2**2) == 2 * s.thd2 * s.thdd2
    True
    """
    s = planar2_symbols()
    coords = coords or (s.th1, s.th2)
    rates = rates or (s.thd1, s.thd2)
    accels = accels or (s.thdd1, s.thdd2)
    return sum(sp.diff(expr, q) * qd for q, qd in zip(coords, rates)) + sum(
        sp.diff(expr, qd) * qdd for qd, qdd in zip(rates, accels)
    )


def pythagoras(expr: sp.Expr) -> sp.Expr:
    """Simplify a trigonometric polynomial in theta1, theta2 cheaply.

    Expand the angle sums, replace sin^2 by 1 - cos^2, and expand again (much
    faster than ``sympy.simplify``).  Two expressions that are equal as
    functions of theta1 and theta2 then usually become equal term by term, so
    ``pythagoras(a - b) == 0`` is a quick test of an identity.

    Parameters
    ----------
    expr : sympy expression
        A polynomial in sin and cos of theta1, theta2 and their sums (the
        symbols of :func:`planar2_symbols`).

    Returns
    -------
    sympy expression
        The expanded result, with sums of angles expanded into products.

    See Also
    --------
    robolib.symbolic.kinematics.is_trig_identity : a complete test for any angles.

    Examples
    --------
    >>> s = planar2_symbols()
    >>> pythagoras(sp.sin(s.th2)**2 + sp.cos(s.th2)**2)
    1
    >>> pythagoras(sp.sin(s.th1 + s.th2))
    sin(theta_1)*cos(theta_2) + sin(theta_2)*cos(theta_1)
    """
    s = planar2_symbols()
    e = sp.expand(sp.expand_trig(expr))
    return sp.expand(e.subs({sp.sin(s.th1) ** 2: 1 - sp.cos(s.th1) ** 2, sp.sin(s.th2) ** 2: 1 - sp.cos(s.th2) ** 2}))


@lru_cache(maxsize=None)
def planar2_fk() -> tuple[sp.Matrix, sp.Expr]:
    """The tip position (x, y) in {0} and the orientation phi = theta1 + theta2.

    Returns
    -------
    p : sympy.Matrix, shape (2, 1)
        (l1 c1 + l2 c12, l1 s1 + l2 s12), m.
    phi : sympy expression
        theta1 + theta2, rad: the angle of the last link from x0.

    Examples
    --------
    >>> p, phi = planar2_fk()
    >>> p[0], phi
    (l_1*cos(theta_1) + l_2*cos(theta_1 + theta_2), theta_1 + theta_2)
    """
    s = planar2_symbols()
    x = s.l1 * sp.cos(s.th1) + s.l2 * sp.cos(s.th1 + s.th2)
    y = s.l1 * sp.sin(s.th1) + s.l2 * sp.sin(s.th1 + s.th2)
    return sp.Matrix([x, y]), s.th1 + s.th2


@lru_cache(maxsize=None)
def planar2_jacobians() -> tuple[sp.Matrix, sp.Matrix]:
    """(^0J, ^3J): the 2 x 2 Jacobians of the tip's x-y velocity in {0} and in {3} (Craig eq. 5.67, 5.66).

    ^0J is the derivative of the forward kinematics with respect to the joint
    angles (the Jacobian as a multidimensional derivative, eq. 5.61); ^3J is
    the same velocity described in the tip frame, ^3_0R ^0J (eq. 5.71).

    Returns
    -------
    J0 : sympy.Matrix, shape (2, 2)
        ^0J, m/rad: the tip velocity (m/s) in {0} is ^0J thetadot.
    J3 : sympy.Matrix, shape (2, 2)
        ^3J, m/rad, the same velocity in the tip frame {3}.

    Examples
    --------
    ^3J comes out exactly as the notes print eq. 5.66:

    >>> J0, J3 = planar2_jacobians()
    >>> J3.tolist()
    [[l_1*sin(theta_2), 0], [l_1*cos(theta_2) + l_2, l_2]]
    >>> J0 == notes_planar2_jacobians()[0]
    True
    """
    s = planar2_symbols()
    p, phi = planar2_fk()
    J0 = p.jacobian([s.th1, s.th2])
    R_3_0 = sp.Matrix([[sp.cos(phi), sp.sin(phi)], [-sp.sin(phi), sp.cos(phi)]])
    return J0, (R_3_0 * J0).applyfunc(pythagoras)


def notes_planar2_jacobians() -> tuple[sp.Matrix, sp.Matrix]:
    """The notes' printed (^0J, ^3J), eq. 5.67 and 5.66.

    Typed in from the notes, for comparison with :func:`planar2_jacobians`.

    Returns
    -------
    J0, J3 : sympy.Matrix, shape (2, 2)
        ^0J and ^3J, m/rad.

    Examples
    --------
    >>> J0, J3 = notes_planar2_jacobians()
    >>> J0.row(1).tolist()
    [[l_1*cos(theta_1) + l_2*cos(theta_1 + theta_2), l_2*cos(theta_1 + theta_2)]]
    """
    s = planar2_symbols()
    s1, c1 = sp.sin(s.th1), sp.cos(s.th1)
    s2, c2 = sp.sin(s.th2), sp.cos(s.th2)
    s12, c12 = sp.sin(s.th1 + s.th2), sp.cos(s.th1 + s.th2)
    J0 = sp.Matrix([[-s.l1 * s1 - s.l2 * s12, -s.l2 * s12], [s.l1 * c1 + s.l2 * c12, s.l2 * c12]])
    J3 = sp.Matrix([[s.l1 * s2, 0], [s.l1 * c2 + s.l2, s.l2]])
    return J0, J3


@lru_cache(maxsize=None)
def planar2_jacobian_dot() -> sp.Matrix:
    """d(^0J)/dt, so that the tip acceleration is ^0J thetaddot + d(^0J)/dt thetadot.

    Each entry of ^0J differentiated by :func:`time_derivative`.

    Returns
    -------
    sympy.Matrix, shape (2, 2)
        d(^0J)/dt in theta_i and thetadot_i, m/(rad s).

    Examples
    --------
    It agrees with the notes' expression once the notes' typo is corrected
    (see :func:`notes_planar2_jacobian_dot`):

    >>> Jd = planar2_jacobian_dot()
    >>> (Jd - notes_planar2_jacobian_dot(as_printed=False)).applyfunc(sp.expand) == sp.zeros(2, 2)
    True
    >>> (Jd - notes_planar2_jacobian_dot()).applyfunc(sp.expand) == sp.zeros(2, 2)
    False
    """
    J0, _ = planar2_jacobians()
    return J0.applyfunc(time_derivative)


def notes_planar2_jacobian_dot(as_printed: bool = True) -> sp.Matrix:
    """The notes' d(^0J)/dt.  As printed, its bottom-right entry has theta1 + theta2 where the rates belong.

    Parameters
    ----------
    as_printed : bool, optional
        True (default): the entry as the notes print it, with the typo;
        False: corrected to thetadot1 + thetadot2.

    Returns
    -------
    sympy.Matrix, shape (2, 2)
        d(^0J)/dt, m/(rad s) (the typo makes the printed entry dimensionally
        wrong).

    Examples
    --------
    >>> notes_planar2_jacobian_dot()[1, 1]
    -l_2*(theta_1 + theta_2)*sin(theta_1 + theta_2)
    """
    s = planar2_symbols()
    c1, s1 = sp.cos(s.th1), sp.sin(s.th1)
    c12, s12 = sp.cos(s.th1 + s.th2), sp.sin(s.th1 + s.th2)
    w12 = s.thd1 + s.thd2
    last = -s.l2 * s12 * ((s.th1 + s.th2) if as_printed else w12)
    return sp.Matrix(
        [[-s.l1 * c1 * s.thd1 - s.l2 * c12 * w12, -s.l2 * c12 * w12], [-s.l1 * s1 * s.thd1 - s.l2 * s12 * w12, last]]
    )


@lru_cache(maxsize=None)
def planar2_mvg() -> MVG:
    """M, V and G of the 2-link arm with point masses at the distal ends, by Lagrange's equations (Craig eq. 6.60-6.62).

    The kinetic energy of the two point masses, k = m1 |v1|^2 / 2 + m2 |v2|^2 / 2,
    and their potential energy, u = g (m1 y1 + m2 y2), give the Lagrangian
    L = k - u and tau_i = d/dt (dk/dthetadot_i) - dk/dtheta_i + du/dtheta_i
    (Craig eq. 6.76).  G is the part from u; the rest is linear in the
    accelerations (M) plus what remains (V).  k is simplified with
    sin^2 = 1 - cos^2 (:func:`pythagoras`), after which it depends on theta2
    only; no general-purpose simplifier is needed.

    Returns
    -------
    MVG
        A named tuple ``(M, V, G)`` with tau = M thetaddot + V + G (Craig eq.
        6.59): M, sympy.Matrix of shape (2, 2), kg m^2; V and G,
        sympy.Matrix of shape (2, 1), N m.

    See Also
    --------
    planar2_newton_euler : the same tau by Newton-Euler.
    notes_planar2_mvg : the notes' printed M, V, G.
    robolib.models.planar_2link : the numeric arm.

    Examples
    --------
    >>> M, V, G = planar2_mvg()
    >>> M[1, 1], G[1]
    (l_2**2*m_2, g*l_2*m_2*cos(theta_1 + theta_2))
    >>> all((a - b).applyfunc(sp.expand) == sp.zeros(*a.shape) for a, b in zip(planar2_mvg(), notes_planar2_mvg()))
    True
    """
    s = planar2_symbols()
    c1, s1 = sp.cos(s.th1), sp.sin(s.th1)
    c12, s12 = sp.cos(s.th1 + s.th2), sp.sin(s.th1 + s.th2)
    p1 = sp.Matrix([s.l1 * c1, s.l1 * s1])
    p2 = p1 + sp.Matrix([s.l2 * c12, s.l2 * s12])
    v1, v2 = p1.applyfunc(time_derivative), p2.applyfunc(time_derivative)
    k = pythagoras(sp.Rational(1, 2) * s.m1 * (v1.T * v1)[0] + sp.Rational(1, 2) * s.m2 * (v2.T * v2)[0])
    u = s.g * (s.m1 * p1[1] + s.m2 * p2[1])
    pairs = ((s.th1, s.thd1), (s.th2, s.thd2))
    tau_k = sp.Matrix([sp.expand(time_derivative(sp.diff(k, qd)) - sp.diff(k, q)) for q, qd in pairs])
    acc = [s.thdd1, s.thdd2]
    M = tau_k.jacobian(acc)
    V = (tau_k - M * sp.Matrix(acc)).applyfunc(sp.expand)
    G = sp.Matrix([sp.diff(u, q) for q, _ in pairs])
    return MVG(M.applyfunc(sp.factor_terms), V.applyfunc(sp.factor_terms), G.applyfunc(sp.factor_terms))


@lru_cache(maxsize=None)
def planar2_newton_euler() -> sp.Matrix:
    """tau of the same arm by a symbolic run of the iterative Newton-Euler equations (Craig eq. 6.45-6.53).

    Gravity enters as an upward acceleration g of the base (along +y).
    Returns tau as a 2 x 1 matrix, expanded.

    Returns
    -------
    sympy.Matrix, shape (2, 1)
        The joint torques tau_1, tau_2, N m, in theta_i, thetadot_i,
        thetaddot_i, l_i, m_i and g; expanded (sums of angles multiplied out).

    Examples
    --------
    The two derivations agree, tau = M thetaddot + V + G (Craig eq. 6.59):

    >>> s = planar2_symbols()
    >>> M, V, G = planar2_mvg()
    >>> tau = M * sp.Matrix([s.thdd1, s.thdd2]) + V + G
    >>> (planar2_newton_euler() - tau).applyfunc(pythagoras) == sp.zeros(2, 1)
    True
    """
    s = planar2_symbols()
    Z = sp.Matrix([0, 0, 1])

    def rotz(t):
        return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])

    Rs = [rotz(s.th1), rotz(s.th2), sp.eye(3)]  # ^0_1R, ^1_2R, ^2_3R (tip frame)
    Ps = [sp.zeros(3, 1), sp.Matrix([s.l1, 0, 0]), sp.Matrix([s.l2, 0, 0])]
    Pc = [sp.Matrix([s.l1, 0, 0]), sp.Matrix([s.l2, 0, 0])]
    m = [s.m1, s.m2]
    qd, qdd = [s.thd1, s.thd2], [s.thdd1, s.thdd2]
    w, e, a = sp.zeros(3, 1), sp.zeros(3, 1), sp.Matrix([0, s.g, 0])
    F = []
    for i in range(2):
        R = Rs[i]
        a = R.T * (e.cross(Ps[i]) + w.cross(w.cross(Ps[i])) + a)
        e = R.T * e + (R.T * w).cross(qd[i] * Z) + qdd[i] * Z
        w = R.T * w + qd[i] * Z
        ac = e.cross(Pc[i]) + w.cross(w.cross(Pc[i])) + a
        F.append((m[i] * ac).applyfunc(sp.expand))  # point masses: N = 0
    f, n = sp.zeros(3, 1), sp.zeros(3, 1)
    tau = [None, None]
    for i in (1, 0):
        R, P = Rs[i + 1], Ps[i + 1]
        Rf = R * f
        n = R * n + Pc[i].cross(F[i]) + P.cross(Rf)
        f = Rf + F[i]
        tau[i] = pythagoras(n[2])
    return sp.Matrix(tau)


def notes_planar2_mvg() -> MVG:
    """The notes' printed M, V, G (eq. 6.60-6.62).

    Typed in from the notes, for comparison with :func:`planar2_mvg`.

    Returns
    -------
    MVG
        ``(M, V, G)``: M of shape (2, 2), kg m^2; V and G of shape (2, 1), N m.

    Examples
    --------
    >>> notes_planar2_mvg().M[0, 1]
    l_1*l_2*m_2*cos(theta_2) + l_2**2*m_2
    """
    s = planar2_symbols()
    c1, c2, s2 = sp.cos(s.th1), sp.cos(s.th2), sp.sin(s.th2)
    c12 = sp.cos(s.th1 + s.th2)
    M = sp.Matrix(
        [
            [
                s.l2**2 * s.m2 + 2 * s.l1 * s.l2 * s.m2 * c2 + s.l1**2 * (s.m1 + s.m2),
                s.l2**2 * s.m2 + s.l1 * s.l2 * s.m2 * c2,
            ],
            [s.l2**2 * s.m2 + s.l1 * s.l2 * s.m2 * c2, s.l2**2 * s.m2],
        ]
    )
    V = sp.Matrix(
        [
            -s.m2 * s.l1 * s.l2 * s2 * s.thd2**2 - 2 * s.m2 * s.l1 * s.l2 * s2 * s.thd1 * s.thd2,
            s.m2 * s.l1 * s.l2 * s2 * s.thd1**2,
        ]
    )
    G = sp.Matrix([s.m2 * s.l2 * s.g * c12 + (s.m1 + s.m2) * s.l1 * s.g * c1, s.m2 * s.l2 * s.g * c12])
    return MVG(M, V, G)


@lru_cache(maxsize=None)
def planar2_mvg_numeric() -> MVG:
    """Numeric functions M, V and G of the 2-link arm, lambdified from :func:`planar2_mvg` (cached).

    The signatures are M(q, l1, l2, m1, m2), V(q, qd, l1, l2, m1, m2) and
    G(q, l1, l2, m1, m2, g).

    Returns
    -------
    MVG
        A named tuple of three numpy functions.  ``q`` = (theta1, theta2) in
        rad and ``qd`` in rad/s are 2-sequences; l1, l2 in m, m1, m2 in kg,
        g in m/s^2.  M returns an ndarray of shape (2, 2), kg m^2; V and G
        ndarrays of shape (2, 1), N m.  They do not validate their input.

    Examples
    --------
    Stretched out along x0 (q = 0) with l1 = 1 m, l2 = 0.5 m, m1 = 2 kg,
    m2 = 3 kg: M11 = l1^2 (m1 + m2) + 2 l1 l2 m2 + l2^2 m2 = 8.75 and
    G1 = g (l1 (m1 + m2) + l2 m2) = 6.5 g:

    >>> M, V, G = planar2_mvg_numeric()
    >>> M((0.0, 0.0), 1.0, 0.5, 2.0, 3.0).round(12).tolist()
    [[8.75, 2.25], [2.25, 0.75]]
    >>> G((0.0, 0.0), 1.0, 0.5, 2.0, 3.0, 9.81).round(12).tolist()
    [[63.765], [14.715]]
    """
    s = planar2_symbols()
    mvg = planar2_mvg()
    q, qd = (s.th1, s.th2), (s.thd1, s.thd2)
    par = (s.l1, s.l2, s.m1, s.m2)
    M = sp.lambdify((q, *par), mvg.M, "numpy")
    V = sp.lambdify((q, qd, *par), mvg.V, "numpy")
    G = sp.lambdify((q, *par, s.g), mvg.G, "numpy")
    return MVG(M, V, G)
