"""Sympy twins of forward kinematics (Craig, Chapter 3).

* :func:`screw_x`, :func:`screw_z` and :func:`sym_link_transform`: the link
  transform of eq. 3.6 as the product of two screws (four elementary motions).
* :func:`sym_fk`: the product of link transforms along a DH table.
* :func:`puma560_closed_form`: ^0_6 T of the PUMA 560 in the form of eq. 3.14,
  cached, since it is the slow part.

Angles given as multiples of pi (``-sp.pi / 2``) stay exact, so that
cos(-pi/2) is 0 and not 6e-17.
"""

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


def rot_x(alpha):
    """R_X(alpha) as a 4 x 4 homogeneous transform."""
    c, s = sp.cos(_sym(alpha)), sp.sin(_sym(alpha))
    return sp.Matrix([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]])


def rot_z(theta):
    """R_Z(theta) as a 4 x 4 homogeneous transform."""
    c, s = sp.cos(_sym(theta)), sp.sin(_sym(theta))
    return sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans_x(a):
    """D_X(a): a translation by ``a`` along X."""
    return sp.Matrix([[1, 0, 0, _sym(a)], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])


def trans_z(d):
    """D_Z(d): a translation by ``d`` along Z."""
    return sp.Matrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, _sym(d)], [0, 0, 0, 1]])


def screw_x(a, alpha):
    """Screw_X(a, alpha) = R_X(alpha) D_X(a): turn by alpha about X and slide by a along it (they commute)."""
    return rot_x(alpha) * trans_x(a)


def screw_z(d, theta):
    """Screw_Z(d, theta) = R_Z(theta) D_Z(d)."""
    return rot_z(theta) * trans_z(d)


def sym_link_transform(alpha, a, d, theta):
    """^{i-1}_i T = R_X(alpha_{i-1}) D_X(a_{i-1}) R_Z(theta_i) D_Z(d_i) (Craig eq. 3.6), multiplied out.

    >>> th = sp.Symbol("theta")
    >>> sym_link_transform(0, sp.Symbol("L1"), 0, th)
    Matrix([
    [cos(theta), -sin(theta), 0, L1],
    [sin(theta),  cos(theta), 0,  0],
    [         0,           0, 1,  0],
    [         0,           0, 0,  1]])
    """
    return screw_x(a, alpha) * screw_z(d, theta)


def sym_fk(rows, simplify=True):
    """^0_N T: the product of :func:`sym_link_transform` over DH rows (alpha_{i-1}, a_{i-1}, d_i, theta_i) (eq. 3.13).

    ``rows`` holds 4-tuples of numbers or sympy expressions (joint variables
    as symbols).  With ``simplify=True`` each entry is expanded and its sums
    of products folded into sums of angles (c1 c2 - s1 s2 = c12, sympy's
    ``TR10i``), which is what planar chains need and is much faster than
    ``trigsimp``; for long spatial chains prefer a structured product such
    as :func:`puma560_closed_form`.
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


def puma560_symbols():
    """The symbols (theta1, ..., theta6) and (a2, a3, d3, d4), all real."""
    thetas = sp.symbols("theta1:7", real=True)
    lengths = sp.symbols("a2 a3 d3 d4", real=True)
    return thetas, lengths


def puma560_table():
    """The PUMA 560 DH rows of Fig. 3.21 in the symbols of :func:`puma560_symbols`."""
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
def puma560_closed_form():
    """^0_6 T of the PUMA 560 in closed form, entry for entry as Craig eq. 3.14 (cached).

    Multiplied in Craig's order (Section 3.7): ^4_6 T = ^4_5 T ^5_6 T, then
    ^3_6 T = ^3_4 T ^4_6 T; ^1_3 T = ^1_2 T ^2_3 T with its sums of angles
    folded into c23 = cos(theta2 + theta3) and s23; then
    ^1_6 T = ^1_3 T ^3_6 T and ^0_6 T = ^0_1 T ^1_6 T.  Only the 1-2-3 block is
    simplified, which keeps the whole computation near 0.1 s where a
    ``simplify`` of the full matrix takes seconds.  Returns an
    ``ImmutableMatrix`` in theta1..theta6, a2, a3, d3, d4.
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


def abbreviate(expr):
    """Replace cos(theta_i), sin(theta_i) and cos/sin(theta2 + theta3) by Craig's c_i, s_i, c_23, s_23 (for display).

    >>> (t1, *_), _ = puma560_symbols()
    >>> abbreviate(sp.cos(t1) * sp.sin(t1))
    c_1*s_1
    """
    thetas, _ = puma560_symbols()
    t2, t3 = thetas[1], thetas[2]
    reps = {sp.cos(t2 + t3): sp.Symbol("c_23"), sp.sin(t2 + t3): sp.Symbol("s_23")}
    for i, t in enumerate(thetas, start=1):
        reps[sp.cos(t)] = sp.Symbol(f"c_{i}")
        reps[sp.sin(t)] = sp.Symbol(f"s_{i}")
    return expr.xreplace(reps)


def is_trig_identity(expr):
    """True when ``expr`` is identically zero as a polynomial in sines and cosines of its angles.

    Sums of angles are expanded (``expand_trig``); then each sin(x) and cos(x)
    becomes a symbol S, C and the result is reduced modulo S^2 + C^2 - 1, one
    relation per angle.  Those relations form a Groebner basis, so the
    remainder is zero exactly when the identity holds.  For the identities of
    kinematics this is much faster than ``sympy.simplify(expr) == 0``.

    >>> t = sp.Symbol("t", real=True)
    >>> is_trig_identity(sp.sin(2 * t) - 2 * sp.sin(t) * sp.cos(t)), is_trig_identity(sp.sin(t) - sp.cos(t))
    (True, False)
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
