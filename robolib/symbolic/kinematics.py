"""Sympy twins of forward kinematics (Craig, Chapter 3).

* :func:`screw_x`, :func:`screw_z` and :func:`sym_link_transform`: the link
  transform of eq. 3.6 as the product of two screws (four elementary motions).
* :func:`sym_fk`: the product of link transforms along a DH table.
* :func:`puma560_closed_form`: ^0_6 T of the PUMA 560 in the form of eq. 3.14,
  cached, since it is the slow part.

Angles given as multiples of pi (``-sp.pi / 2``) stay exact, so that
cos(-pi/2) is 0 and not 6e-17.  A Python float within 1e-12 (in units of
pi/12) of a multiple of pi/12 is made exact too, so ``-math.pi / 2`` works as
well; other floats become sympy ``Float``.  Angles are in rad, lengths in m
(or whatever unit the symbols stand for).

These are Craig's modified (proximal) DH transforms, rows
``(alpha_{i-1}, a_{i-1}, d_i, theta_i)``; the standard (distal) DH of other
texts multiplies the same four motions in another order, with a_i and
alpha_i of the same row, and gives different matrices.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import sympy as sp

__all__ = [
    "rot_x",
    "rot_z",
    "trans_x",
    "trans_z",
    "screw_x",
    "screw_z",
    "sym_link_transform",
    "sym_fk",
    "puma560_symbols",
    "puma560_closed_form",
    "puma560_table",
    "abbreviate",
    "is_trig_identity",
]


def _sym(x):
    """A sympy number or expression; floats that are multiples of pi/12 become exact."""
    if isinstance(x, sp.Basic):
        return x
    if isinstance(x, (int,)):
        return sp.Integer(x)
    value = float(x)
    twelfths = value / (sp.pi.evalf() / 12)
    if abs(twelfths - round(twelfths)) < 1e-12:
        return sp.pi * sp.Rational(int(round(twelfths)), 12)
    return sp.Float(value)


def rot_x(alpha: sp.Expr | float) -> sp.Matrix:
    """R_X(alpha) as a 4 x 4 homogeneous transform (Craig eq. 2.77).

    Parameters
    ----------
    alpha : sympy expression or float
        Rotation angle, rad; a symbol, an exact multiple of ``sp.pi`` or a
        number.

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]].

    Raises
    ------
    TypeError
        If ``alpha`` is neither a sympy object nor a real number (e.g. None,
        a list), or is NaN or infinite.
    ValueError
        If ``alpha`` is a string that is not a number.

    Examples
    --------
    A float that is a multiple of pi/12 gives the exact matrix, with no 6e-17:

    >>> import math
    >>> rot_x(-math.pi / 2).tolist()
    [[1, 0, 0, 0], [0, 0, 1, 0], [0, -1, 0, 0], [0, 0, 0, 1]]
    >>> rot_x(-math.pi / 2) == rot_x(-sp.pi / 2)
    True
    """
    c, s = sp.cos(_sym(alpha)), sp.sin(_sym(alpha))
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_z(theta: sp.Expr | float) -> sp.Matrix:
    """R_Z(theta) as a 4 x 4 homogeneous transform (Craig eq. 2.77).

    Parameters
    ----------
    theta : sympy expression or float
        Rotation angle, rad.

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]].

    Raises
    ------
    TypeError
        If ``theta`` is neither a sympy object nor a real number (e.g. None,
        a list), or is NaN or infinite.
    ValueError
        If ``theta`` is a string that is not a number.

    Examples
    --------
    >>> rot_z(sp.Symbol("theta"))[:2, :2].tolist()
    [[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]
    """
    c, s = sp.cos(_sym(theta)), sp.sin(_sym(theta))
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans_x(a: sp.Expr | float) -> sp.Matrix:
    """D_X(a): a translation by ``a`` along X (Craig eq. 2.25 with q = (a, 0, 0)).

    Parameters
    ----------
    a : sympy expression or float
        Distance, m.

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        The identity with ``a`` in row 0, column 3.

    Raises
    ------
    TypeError
        If ``a`` is neither a sympy object nor a real number (e.g. None,
        a list), or is NaN or infinite.
    ValueError
        If ``a`` is a string that is not a number.

    Examples
    --------
    >>> trans_x(2) * trans_x(3) == trans_x(5)
    True
    """
    return sp.Matrix([[1, 0, 0, _sym(a)], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans_z(d: sp.Expr | float) -> sp.Matrix:
    """D_Z(d): a translation by ``d`` along Z (Craig eq. 2.25 with q = (0, 0, d)).

    Parameters
    ----------
    d : sympy expression or float
        Distance, m.

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        The identity with ``d`` in row 2, column 3.

    Raises
    ------
    TypeError
        If ``d`` is neither a sympy object nor a real number (e.g. None,
        a list), or is NaN or infinite.
    ValueError
        If ``d`` is a string that is not a number.

    Examples
    --------
    >>> trans_z(sp.Symbol("d"))[:3, 3].T
    Matrix([[0, 0, d]])
    """
    return sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, _sym(d)], [0, 0, 0, 1]])


def screw_x(a: sp.Expr | float, alpha: sp.Expr | float) -> sp.Matrix:
    """Screw_X(a, alpha) = R_X(alpha) D_X(a): turn by alpha about X and slide by a along it (they commute).

    The first factor of the link transform,
    ^{i-1}_i T = Screw_X(a_{i-1}, alpha_{i-1}) Screw_Z(d_i, theta_i) (Craig eq. 3.6).

    Parameters
    ----------
    a : sympy expression or float
        Slide along X, m (the link length a_{i-1}).
    alpha : sympy expression or float
        Turn about X, rad (the link twist alpha_{i-1}).

    Returns
    -------
    sympy.Matrix, shape (4, 4)

    Raises
    ------
    TypeError
        If ``a`` or ``alpha`` is neither a sympy object nor a real number, or
        is NaN or infinite.
    ValueError
        If ``a`` or ``alpha`` is a string that is not a number.

    Examples
    --------
    >>> a, alpha = sp.symbols("a alpha")
    >>> screw_x(a, alpha) == trans_x(a) * rot_x(alpha)
    True
    >>> screw_x(a, alpha)[:3, 3].T
    Matrix([[a, 0, 0]])
    """
    return rot_x(alpha) * trans_x(a)


def screw_z(d: sp.Expr | float, theta: sp.Expr | float) -> sp.Matrix:
    """Screw_Z(d, theta) = R_Z(theta) D_Z(d): turn by theta about Z and slide by d along it (they commute).

    The second factor of the link transform (Craig eq. 3.6); see :func:`screw_x`.

    Parameters
    ----------
    d : sympy expression or float
        Slide along Z, m (the link offset d_i).
    theta : sympy expression or float
        Turn about Z, rad (the joint angle theta_i).

    Returns
    -------
    sympy.Matrix, shape (4, 4)

    Raises
    ------
    TypeError
        If ``d`` or ``theta`` is neither a sympy object nor a real number, or
        is NaN or infinite.
    ValueError
        If ``d`` or ``theta`` is a string that is not a number.

    Examples
    --------
    >>> d, theta = sp.symbols("d theta")
    >>> screw_z(d, theta) == trans_z(d) * rot_z(theta)
    True
    """
    return rot_z(theta) * trans_z(d)


def sym_link_transform(
    alpha: sp.Expr | float, a: sp.Expr | float, d: sp.Expr | float, theta: sp.Expr | float
) -> sp.Matrix:
    """^{i-1}_i T = R_X(alpha_{i-1}) D_X(a_{i-1}) R_Z(theta_i) D_Z(d_i) (Craig eq. 3.6), multiplied out.

    The sympy twin of :func:`robolib.kinematics.link_transform`.

    Parameters
    ----------
    alpha : sympy expression or float
        Link twist alpha_{i-1}, rad.
    a : sympy expression or float
        Link length a_{i-1}, m.
    d : sympy expression or float
        Link offset d_i, m.
    theta : sympy expression or float
        Joint angle theta_i, rad.

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        ^{i-1}_i T, not simplified (it needs none).

    Raises
    ------
    TypeError
        If a parameter is neither a sympy object nor a real number, or is NaN
        or infinite.
    ValueError
        If a parameter is a string that is not a number.

    Warnings
    --------
    Modified (proximal) DH, Craig's: the row is (alpha_{i-1}, a_{i-1}, d_i,
    theta_i).  Standard (distal) DH, used by many other texts, is
    R_Z(theta_i) D_Z(d_i) D_X(a_i) R_X(alpha_i) and gives another matrix.

    Examples
    --------
    >>> th = sp.Symbol("theta")
    >>> sym_link_transform(0, sp.Symbol("L1"), 0, th)
    Matrix([
    [cos(theta), -sin(theta), 0, L1],
    [sin(theta),  cos(theta), 0,  0],
    [         0,           0, 1,  0],
    [         0,           0, 0,  1]])

    With numbers it agrees with the numeric twin:

    >>> import numpy as np
    >>> from robolib.kinematics import link_transform
    >>> T = sym_link_transform(-sp.pi / 2, 0.1, 0.2, 0.3)
    >>> bool(np.allclose(np.array(T, dtype=float), link_transform(-np.pi / 2, 0.1, 0.2, 0.3), rtol=0))
    True
    """
    return screw_x(a, alpha) * screw_z(d, theta)


def sym_fk(rows: Sequence[Sequence[sp.Expr | float]], simplify: bool = True) -> sp.Matrix:
    """^0_N T: the product of :func:`sym_link_transform` over DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i) (eq. 3.13).

    ``rows`` holds 4-tuples of numbers or sympy expressions (joint variables
    as symbols).  With ``simplify=True`` each entry is expanded and its sums
    of products folded into sums of angles (c1 c2 - s1 s2 = c12, sympy's
    ``TR10i``), which is what planar chains need and is much faster than
    ``trigsimp``; for long spatial chains prefer a structured product such
    as :func:`puma560_closed_form`.

    Parameters
    ----------
    rows : sequence of 4-sequences
        DH rows (alpha_{i-1} in rad, a_{i-1} in m, d_i in m, theta_i in rad),
        numbers or sympy expressions.  A constant last row can serve as the
        tool frame, e.g. ``(0, L2, 0, 0)``.
    simplify : bool, optional
        Fold sums of products into sums of angles (default True).

    Returns
    -------
    sympy.Matrix, shape (4, 4)
        ^0_N T.

    Raises
    ------
    ValueError
        If a row does not hold exactly 4 entries, or an entry is a string that
        is not a number.
    TypeError
        If a row has no length, or an entry is neither a sympy object nor a
        real number (or is NaN or infinite).

    Examples
    --------
    The planar 2-link arm with its tool at distance L2 along x2: the tip is
    at (L1 c1 + L2 c12, L1 s1 + L2 s12), and its distance from the base
    depends on theta2 only (the law of cosines):

    >>> t1, t2, L1, L2 = sp.symbols("theta1 theta2 L1 L2", real=True)
    >>> T = sym_fk([(0, 0, 0, t1), (0, L1, 0, t2), (0, L2, 0, 0)])
    >>> T[:2, 3].T
    Matrix([[L1*cos(theta1) + L2*cos(theta1 + theta2), L1*sin(theta1) + L2*sin(theta1 + theta2)]])
    >>> is_trig_identity(T[0, 3]**2 + T[1, 3]**2 - (L1**2 + L2**2 + 2 * L1 * L2 * sp.cos(t2)))
    True
    """
    T = sp.eye(4)
    for row in rows:
        if len(row) != 4:
            raise ValueError(f"each row must be (alpha, a, d, theta), got {row!r}")
        T = T * sym_link_transform(*row)
    if simplify:
        from sympy.simplify.fu import TR10i

        T = T.applyfunc(lambda e: TR10i(sp.expand(e)))
    return T


def puma560_symbols() -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    """The symbols (theta1, ..., theta6) and (a2, a3, d3, d4), all real.

    Returns
    -------
    thetas : tuple of 6 sympy.Symbol
        theta1 ... theta6, the joint angles, rad.
    lengths : tuple of 4 sympy.Symbol
        a2, a3, d3, d4, the link lengths and offsets of Fig. 3.21, m.

    Examples
    --------
    >>> thetas, lengths = puma560_symbols()
    >>> thetas[0], lengths, thetas[0].is_real
    (theta1, (a2, a3, d3, d4), True)
    """
    thetas = sp.symbols("theta1:7", real=True)
    lengths = sp.symbols("a2 a3 d3 d4", real=True)
    return thetas, lengths


def puma560_table() -> list[tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]]:
    """The PUMA 560 DH rows of Fig. 3.21 in the symbols of :func:`puma560_symbols`.

    Returns
    -------
    list of 6 tuples
        Rows (alpha_{i-1}, a_{i-1}, d_i, theta_i), twists as exact multiples
        of pi (rad), lengths as symbols (m), joint angles as symbols (rad).

    See Also
    --------
    robolib.models.puma560 : the numeric arm with the same table.

    Examples
    --------
    >>> puma560_table()[3]
    (-pi/2, a3, d4, theta4)
    """
    (t1, t2, t3, t4, t5, t6), (a2, a3, d3, d4) = puma560_symbols()
    h = sp.pi / 2
    return [(0, 0, 0, t1), (-h, 0, 0, t2), (0, a2, d3, t3), (-h, a3, d4, t4), (h, 0, 0, t5), (-h, 0, 0, t6)]


def _fold_sum_of_angles(expr, t2, t3):
    """Fold c2 c3 - s2 s3 into c23 and c2 s3 + s2 c3 into s23 (the only simplification the 1-2-3 block needs)."""
    c2, s2, c3, s3 = sp.cos(t2), sp.sin(t2), sp.cos(t3), sp.sin(t3)
    c23, s23 = sp.cos(t2 + t3), sp.sin(t2 + t3)
    expr = sp.expand(expr)
    expr = expr.subs(c2 * c3, c23 + s2 * s3)  # c2 c3 = c23 + s2 s3
    expr = expr.subs(c2 * s3, s23 - s2 * c3)  # c2 s3 = s23 - s2 c3
    return sp.expand(expr)


@lru_cache(maxsize=None)
def puma560_closed_form() -> sp.ImmutableMatrix:
    """^0_6 T of the PUMA 560 in closed form, entry for entry as Craig eq. 3.14 (cached).

    Multiplied in Craig's order (Section 3.7): ^4_6 T = ^4_5 T ^5_6 T, then
    ^3_6 T = ^3_4 T ^4_6 T; ^1_3 T = ^1_2 T ^2_3 T with its sums of angles
    folded into c23 = cos(theta2 + theta3) and s23; then
    ^1_6 T = ^1_3 T ^3_6 T and ^0_6 T = ^0_1 T ^1_6 T.  Only the 1-2-3 block is
    simplified, which keeps the whole computation near 0.1 s where a
    ``simplify`` of the full matrix takes seconds.  Returns an
    ``ImmutableMatrix`` in theta1..theta6, a2, a3, d3, d4.

    Returns
    -------
    sympy.ImmutableMatrix, shape (4, 4)
        ^0_6 T in the symbols of :func:`puma560_symbols` (angles in rad,
        lengths in m).  Immutable because it is cached: every call returns
        the same object.

    Examples
    --------
    The position column is Craig's p_x, p_y, p_z of eq. 3.14:

    >>> T = puma560_closed_form()
    >>> abbreviate(T[0, 3])
    c_1*(a2*c_2 + a3*c_23 - d4*s_23) - d3*s_1
    >>> abbreviate(T[2, 3])
    -a2*s_2 - a3*s_23 - c_23*d4

    At all joint angles zero the wrist centre is at (a2 + a3, d3, -d4):

    >>> thetas, _ = puma560_symbols()
    >>> T[:3, 3].subs({t: 0 for t in thetas}).T
    Matrix([[a2 + a3, d3, -d4]])
    """
    rows = puma560_table()
    A = [sym_link_transform(*row) for row in rows]
    (_, t2, t3, _, _, _), _ = puma560_symbols()
    T46 = A[4] * A[5]
    T36 = A[3] * T46
    T13 = (A[1] * A[2]).applyfunc(lambda e: _fold_sum_of_angles(e, t2, t3))
    T16 = T13 * T36
    T06 = A[0] * T16
    return sp.ImmutableMatrix(T06)


def abbreviate(expr: sp.Basic) -> sp.Basic:
    """Replace cos(theta_i), sin(theta_i) and cos/sin(theta2 + theta3) by Craig's c_i, s_i, c_23, s_23 (for display).

    Parameters
    ----------
    expr : sympy expression or matrix
        An expression in the symbols of :func:`puma560_symbols`.

    Returns
    -------
    sympy expression or matrix
        The same, with new symbols ``c_1``, ``s_1``, ..., ``c_23``, ``s_23``
        (an exact replacement: other angles such as theta1 + theta2 are left
        alone).

    Raises
    ------
    AttributeError
        If ``expr`` is not a sympy object (it has no ``xreplace``).

    Examples
    --------
    >>> (t1, t2, t3, *_), _ = puma560_symbols()
    >>> abbreviate(sp.cos(t1) * sp.sin(t1))
    c_1*s_1
    >>> abbreviate(sp.sin(t2 + t3) + sp.cos(t1 + t2))
    s_23 + cos(theta1 + theta2)
    """
    thetas, _ = puma560_symbols()
    t2, t3 = thetas[1], thetas[2]
    reps = {sp.cos(t2 + t3): sp.Symbol("c_23"), sp.sin(t2 + t3): sp.Symbol("s_23")}
    for i, t in enumerate(thetas, start=1):
        reps[sp.cos(t)] = sp.Symbol(f"c_{i}")
        reps[sp.sin(t)] = sp.Symbol(f"s_{i}")
    return expr.xreplace(reps)


def is_trig_identity(expr: sp.Expr | str) -> bool:
    """True when ``expr`` is identically zero as a polynomial in sines and cosines of its angles.

    Sums of angles are expanded (``expand_trig``); then each sin(x) and cos(x)
    becomes a symbol S, C and the result is reduced modulo S^2 + C^2 - 1, one
    relation per angle.  Those relations form a Groebner basis, so the
    remainder is zero exactly when the identity holds.  For the identities of
    kinematics this is much faster than ``sympy.simplify(expr) == 0``.

    Parameters
    ----------
    expr : sympy expression (or anything ``sympify`` accepts)
        The difference of the two sides of the identity to test.  Other
        symbols (lengths, masses) may appear polynomially.  When an angle is
        not a plain symbol (theta/2, a constant), the test falls back to
        ``sympy.simplify(expr) == 0``.

    Returns
    -------
    bool
        True if ``expr`` is identically zero.

    Raises
    ------
    sympy.SympifyError
        If ``expr`` is a string that sympy cannot parse.
    sympy.PolynomialError
        If ``expr`` is not a polynomial in the sines and cosines, e.g. it
        holds tan(t) or 1/cos(t).

    Examples
    --------
    >>> t = sp.Symbol("t", real=True)
    >>> is_trig_identity(sp.sin(2 * t) - 2 * sp.sin(t) * sp.cos(t)), is_trig_identity(sp.sin(t) - sp.cos(t))
    (True, False)

    The sum-of-angles formula that :func:`sym_fk` uses to fold c1 c2 - s1 s2:

    >>> t1, t2 = sp.symbols("theta1 theta2", real=True)
    >>> is_trig_identity(sp.cos(t1 + t2) - (sp.cos(t1) * sp.cos(t2) - sp.sin(t1) * sp.sin(t2)))
    True
    """
    expr = sp.expand(sp.expand_trig(sp.sympify(expr)))
    angles = sorted({f.args[0] for f in expr.atoms(sp.sin, sp.cos)}, key=sp.default_sort_key)
    if any(not a.is_Symbol for a in angles):
        return sp.simplify(expr) == 0
    S = sp.symbols(f"S0:{len(angles)}")
    C = sp.symbols(f"C0:{len(angles)}")
    reps = {}
    for a, s, c in zip(angles, S, C):
        reps[sp.sin(a)] = s
        reps[sp.cos(a)] = c
    poly = sp.expand(expr.xreplace(reps))
    if poly == 0:
        return True
    gens = [g for pair in zip(S, C) for g in pair]
    others = sorted(poly.free_symbols - set(gens), key=sp.default_sort_key)
    relations = [s**2 + c**2 - 1 for s, c in zip(S, C)]
    _, remainder = sp.reduced(poly, relations, *gens, *others, order="lex")
    return sp.expand(remainder) == 0
