"""Tests of robolib.force's wall laws, hybrid_law and impedance_law, and what they share.

The two laws check their common arguments (the model, the wall, the joint
state and the set point) in one place, so they must refuse the same bad input
with the same message; the other facts are checked against values computed
here by hand.  (tests/test_force.py holds the chapter's closed-loop tests.)
"""

import numpy as np
import pytest

from robolib import force as fo
from robolib.models import planar_2link, planar_3link, puma560

ARM = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
TABLE = fo.Wall((0.0, -0.5), (0.0, -1.0), 1e4)
Q = [0.3, 1.1]


def hybrid(model=ARM, wall=TABLE, q=Q, qd=(0, 0), p_d=(1, 0), v_d=(0, 0)):
    return fo.hybrid_law(model, q, qd, 0.0, p_d, v_d, [0, 0], 1.0, wall, 1, 1, 1, 1)


def impedance(model=ARM, wall=TABLE, q=Q, qd=(0, 0), p_d=(1, 0), v_d=(0, 0)):
    return fo.impedance_law(model, q, qd, p_d, v_d, wall, 100.0, 10.0)


@pytest.mark.parametrize("law", [hybrid, impedance], ids=["hybrid", "impedance"])
@pytest.mark.parametrize(
    "bad, error, match",
    [
        ({"model": "arm"}, TypeError, "SerialArm"),
        ({"model": puma560()}, ValueError, "model must have only revolute joints|model must be planar"),
        ({"model": planar_3link(1, 1, 1), "q": [0, 1, 2], "qd": [0, 0, 0]}, ValueError, "model must have 2 joints"),
        ({"wall": (0.0, 1.0)}, TypeError, "wall must be a Wall, got tuple"),
        ({"q": [0, 1, 2]}, ValueError, r"q must have shape \(2,\)"),
        ({"qd": [np.nan, 0]}, ValueError, "qd must be finite"),
        ({"p_d": [1]}, ValueError, r"p_d must have shape \(2,\)"),
        ({"v_d": "fast"}, TypeError, "v_d must be numeric"),
    ],
)
def test_both_laws_refuse_the_same_bad_common_input_with_the_same_message(law, bad, error, match):
    with pytest.raises(error, match=match):
        law(**bad)


def test_impedance_reads_the_error_in_the_wall_frame():
    """At rest, tau = J^T R K R^T (p_d - p) + G: the set-up's error e = R^T (p_d - p), written out here,
    on a slanted wall, where R mixes the axes and unequal stiffnesses tell X_C from Y_C."""
    wall = fo.Wall((1.0, 0.2), (0.6, 0.8), 1e4)
    state = fo.tip_kinematics(ARM, Q, [0, 0])
    p_d = state.p + np.array([0.003, -0.001])
    e_C = wall.axes.T @ (p_d - state.p)  # the error in {C}
    K = np.array([200.0, 50.0])
    tau = fo.impedance_law(ARM, Q, [0, 0], p_d, [0, 0], wall, K, 0.0)
    from robolib.dynamics import gravity_terms

    expected = state.J.T @ (wall.axes @ (K * e_C)) + gravity_terms(ARM, Q, fo.PLANAR_GRAVITY)
    assert np.allclose(tau, expected, rtol=0, atol=1e-12)
    # a spring along Y_C alone: only the normal part of the error acts
    tau_n = fo.impedance_law(ARM, Q, [0, 0], p_d, [0, 0], wall, [0.0, 50.0], 0.0)
    expected_n = state.J.T @ (wall.normal * 50.0 * e_C[1]) + gravity_terms(ARM, Q, fo.PLANAR_GRAVITY)
    assert np.allclose(tau_n, expected_n, rtol=0, atol=1e-12)


def test_tip_state_is_a_tuple_with_named_parts():
    state = fo.tip_kinematics(ARM, Q, [0.5, -0.2])
    p, v, J, bias = state
    assert isinstance(state, tuple) and len(state) == 4
    assert p is state.p and v is state.v and J is state.J and bias is state.bias
    assert np.allclose(state.v, state.J @ [0.5, -0.2], rtol=0, atol=1e-15)
    assert "m/s^2" in type(state).bias.__doc__


def test_a_walls_coordinates_and_point_at_are_inverse():
    wall = fo.Wall((1.0, 0.2), (0.6, 0.8), 1e4)
    p = wall.point_at(0.35, -0.02)
    s, d = wall.coordinates(p)
    assert s == pytest.approx(0.35, abs=1e-15) and d == pytest.approx(-0.02, abs=1e-15)
    assert wall.force(p) == 0.0 and wall.force(wall.point_at(0.35, 0.002)) == pytest.approx(20.0, abs=1e-9)
