"""Tests of robolib.symbolic.inverse: the PUMA 560 wrist equations (Craig eq. 4.75-4.82) derived in sympy."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robolib.inverse import ik_puma560
from robolib.kinematics import fk, link_frames
from robolib.models import puma560
from robolib.symbolic.inverse import R_0_3, goal_rotation_symbols, notes_wrist_equations, wrist_equations
from robolib.symbolic.kinematics import puma560_symbols

(T1, T2, T3, T4, T5, T6), _ = puma560_symbols()
PUMA = puma560(limits=False)
KEYS = ["-c4 s5", "s4 s5", "-s5", "c5", "-s6", "c6"]


def numeric(expr, q, R):
    """Evaluate an expression in r_ij and theta1..theta5 at a joint vector and a goal rotation."""
    subs = dict(zip(goal_rotation_symbols(), np.asarray(R).ravel()))
    subs.update({t: v for t, v in zip((T1, T2, T3, T4, T5, T6), q)})
    return float(expr.subs(subs))


def test_the_notes_printed_forms_are_the_derived_ones():
    derived, printed = wrist_equations(), notes_wrist_equations()
    assert sorted(derived) == sorted(printed) == sorted(KEYS)
    for key in KEYS:
        assert sp.expand(derived[key] - printed[key]) == 0, key


def test_a_changed_sign_is_caught():
    # the test above can fail: flip one term of eq. 4.79 and it is no longer the derived c5
    r13 = goal_rotation_symbols()[0, 2]
    wrong = notes_wrist_equations()["c5"] + 2 * r13 * sp.cos(T1) * sp.sin(T2 + T3)
    assert sp.expand(wrist_equations()["c5"] - wrong) != 0


def test_R_0_3_is_the_numeric_one():
    q = np.radians([30, -40, -50, 0, 0, 0])
    R = np.array(R_0_3().subs({T1: q[0], T2: q[1], T3: q[2]}).evalf(), dtype=float)
    assert np.allclose(R, link_frames(PUMA, q)[2][:3, :3], atol=1e-12, rtol=0)


@settings(max_examples=15, deadline=None)
@given(q=arrays(float, (6,), elements=st.floats(-3.0, 3.0)))
def test_each_side_equals_the_sine_or_cosine_it_names(q):
    R = fk(PUMA, q)[:3, :3]
    c4, s4, c5, s5, c6, s6 = np.cos(q[3]), np.sin(q[3]), np.cos(q[4]), np.sin(q[4]), np.cos(q[5]), np.sin(q[5])
    expected = {"-c4 s5": -c4 * s5, "s4 s5": s4 * s5, "-s5": -s5, "c5": c5, "-s6": -s6, "c6": c6}
    eqs = wrist_equations()
    for key in KEYS:
        assert numeric(eqs[key], q, R) == pytest.approx(expected[key], abs=1e-9), key


def test_the_equations_give_ik_puma560_s_wrist():
    q = np.radians([30, -40, -50, 40, 50, 20])
    R = fk(PUMA, q)[:3, :3]
    eqs = wrist_equations()
    t4 = np.arctan2(numeric(eqs["s4 s5"], q, R), -numeric(eqs["-c4 s5"], q, R))
    q4 = np.r_[q[:3], t4, 0.0, 0.0]
    t5 = np.arctan2(-numeric(eqs["-s5"], q4, R), numeric(eqs["c5"], q4, R))
    q5 = np.r_[q[:3], t4, t5, 0.0]
    t6 = np.arctan2(-numeric(eqs["-s6"], q5, R), numeric(eqs["c6"], q5, R))
    sols = ik_puma560(PUMA, fk(PUMA, q), within_limits=False)
    assert any(np.allclose(s[3:], [t4, t5, t6], atol=1e-9, rtol=0) and np.allclose(s[:3], q[:3], atol=1e-9, rtol=0) for s in sols)
