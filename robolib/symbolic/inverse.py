"""Sympy twins of the PUMA 560 wrist equations (Craig eq. 4.75-4.82), derived in the notes' order.

With theta1, theta2 and theta3 known, ^0_3 R is known, and each of the three
equations ^0_i T^{-1} ^0_6 T = ^i_6 T, for i = 3, 4, 5, has on its left only
known numbers (the goal's r_ij and the joints found so far) and on its right
the remaining wrist joints.  Craig equates two entries of each:

* i = 3, entries (1,3) and (3,3): -c4 s5 and s4 s5, hence theta4 (4.75-4.76);
* i = 4, entries (1,3) and (3,3): -s5 and c5, hence theta5 (4.78-4.80);
* i = 5, entries (3,1) and (1,1): -s6 and c6, hence theta6 (4.81-4.82).

Only the rotation blocks take part, since ^0_i T^{-1} ^0_6 T has the rotation
^0_i R^T ^0_6 R.  :func:`wrist_equations` derives the six right-hand sides;
:func:`notes_wrist_equations` types them as the notes print them, so that a
test can tell whether the printed forms are identities.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp
from sympy.simplify.fu import TR10i

from .kinematics import puma560_symbols, puma560_table, sym_link_transform

__all__ = ["goal_rotation_symbols", "R_0_3", "wrist_equations", "notes_wrist_equations"]


def goal_rotation_symbols() -> sp.Matrix:
    """The rotation block of the goal ^0_6 T as a matrix of real symbols r11 ... r33.

    Returns
    -------
    sympy.Matrix, shape (3, 3)

    Examples
    --------
    >>> goal_rotation_symbols()[0, 2]
    r13
    """
    return sp.Matrix(3, 3, sp.symbols("r11 r12 r13 r21 r22 r23 r31 r32 r33", real=True))


def _R(i):
    return sym_link_transform(*puma560_table()[i])[:3, :3]


def R_0_3() -> sp.Matrix:
    """^0_3 R of the PUMA 560, in theta1 and theta2 + theta3 (it depends on no other joint).

    Returns
    -------
    sympy.Matrix, shape (3, 3)
        In the symbols of :func:`robolib.symbolic.kinematics.puma560_symbols`.

    Examples
    --------
    >>> from robolib.symbolic.kinematics import abbreviate
    >>> abbreviate(R_0_3()[:, 2].T)
    Matrix([[-s_1, c_1, 0]])
    """
    (_, _, t3, *_), _ = puma560_symbols()
    R = _R(0) * _R(1) * sym_link_transform(0, 0, 0, t3)[:3, :3]
    return R.applyfunc(lambda e: TR10i(sp.expand(e)))  # c2 c3 - s2 s3 into c23 and so on


@lru_cache(maxsize=None)
def wrist_equations() -> dict[str, sp.Expr]:
    """The right-hand sides of eq. 4.75, 4.78 and 4.81, derived from ^0_i R^T ^0_6 R = ^i_6 R (cached).

    Returns
    -------
    dict of str to sympy expression
        ``"-c4 s5"`` and ``"s4 s5"``: entries (1,3) and (3,3) of ^0_3 R^T R (eq. 4.75);
        ``"-s5"`` and ``"c5"``: entries (1,3) and (3,3) of ^0_4 R^T R (eq. 4.78-4.79);
        ``"-s6"`` and ``"c6"``: entries (3,1) and (1,1) of ^0_5 R^T R (eq. 4.81-4.82).
        Each is expanded, in the goal's r_ij (:func:`goal_rotation_symbols`) and
        the joint angles theta1 ... theta5 (theta2 and theta3 only as their sum).

    Examples
    --------
    >>> from robolib.symbolic.kinematics import abbreviate
    >>> abbreviate(wrist_equations()["s4 s5"])
    c_1*r23 - r13*s_1
    """
    R = goal_rotation_symbols()
    R03 = R_0_3()
    R04 = R03 * _R(3)
    R05 = R04 * _R(4)
    L3, L4, L5 = ((Ri.T * R).applyfunc(sp.expand) for Ri in (R03, R04, R05))
    return {
        "-c4 s5": L3[0, 2], "s4 s5": L3[2, 2],
        "-s5": L4[0, 2], "c5": L4[2, 2],
        "-s6": L5[2, 0], "c6": L5[0, 0],
    }


def notes_wrist_equations() -> dict[str, sp.Expr]:
    """Eq. 4.76, 4.79 and 4.82 as the notes print them, keyed as :func:`wrist_equations`.

    The notes print theta4 = Atan2(-r13 s1 + r23 c1, -r13 c1 c23 - r23 s1 c23
    + r33 s23), whose two arguments are s4 s5 and c4 s5; ``"-c4 s5"`` here is
    minus the second.

    Returns
    -------
    dict of str to sympy expression

    Examples
    --------
    >>> eqs, printed = wrist_equations(), notes_wrist_equations()
    >>> all(sp.expand(eqs[k] - printed[k]) == 0 for k in eqs)
    True
    """
    (t1, t2, t3, t4, t5, _), _ = puma560_symbols()
    r11, _, r13, r21, _, r23, r31, _, r33 = goal_rotation_symbols()
    c1, s1, c4, s4, c5, s5 = sp.cos(t1), sp.sin(t1), sp.cos(t4), sp.sin(t4), sp.cos(t5), sp.sin(t5)
    c23, s23 = sp.cos(t2 + t3), sp.sin(t2 + t3)
    printed = {
        "s4 s5": -r13 * s1 + r23 * c1,
        "-c4 s5": -(-r13 * c1 * c23 - r23 * s1 * c23 + r33 * s23),
        "-s5": r13 * (c1 * c23 * c4 + s1 * s4) + r23 * (s1 * c23 * c4 - c1 * s4) - r33 * (s23 * c4),
        "c5": r13 * (-c1 * s23) + r23 * (-s1 * s23) + r33 * (-c23),
        "-s6": -(-r11 * (c1 * c23 * s4 - s1 * c4) - r21 * (s1 * c23 * s4 + c1 * c4) + r31 * (s23 * s4)),
        "c6": r11 * ((c1 * c23 * c4 + s1 * s4) * c5 - c1 * s23 * s5)
        + r21 * ((s1 * c23 * c4 - c1 * s4) * c5 - s1 * s23 * s5)
        - r31 * (s23 * c4 * c5 + c23 * s5),
    }
    return {k: sp.expand(v) for k, v in printed.items()}
