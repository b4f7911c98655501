"""Tests of robolib.transforms (Craig Chapter 2), against scipy's Rotation where it computes the same thing."""

import math
import warnings

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from robolib import transforms as tf

angles = st.floats(-np.pi, np.pi, allow_nan=False)
unit_axes = (
    st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3)
    .map(np.array)
    .filter(lambda v: np.linalg.norm(v) > 1e-3)
    .map(lambda v: v / np.linalg.norm(v))
)


@st.composite
def rotations(draw):
    k = draw(unit_axes)
    return tf.rot_axis(k, draw(st.floats(0, np.pi)))


@st.composite
def transforms(draw):
    p = draw(st.tuples(*[st.floats(-10, 10, allow_nan=False)] * 3))
    return tf.transform(draw(rotations()), p)


# --- elementary rotations and the notes' in-text examples -------------------------------


@pytest.mark.parametrize("fn, axis", [(tf.rotx, "x"), (tf.roty, "y"), (tf.rotz, "z")])
@given(theta=angles)
def test_elementary_rotations_match_scipy(fn, axis, theta):
    np.testing.assert_allclose(fn(theta), Rotation.from_euler(axis, theta).as_matrix(), atol=1e-12, rtol=0)


@pytest.mark.parametrize("fn", [tf.rotx, tf.roty, tf.rotz])
@pytest.mark.parametrize("theta", ["30", None, [1.0, 2.0]])
def test_each_elementary_rotation_names_theta_when_it_is_not_a_number(fn, theta):
    with pytest.raises(TypeError, match=r"^theta must be a real number"):
        fn(theta)


def test_rotation_operator_example():
    # Rotating (0, 2, 0) about Z by 30 degrees gives (-1, 1.732, 0).
    np.testing.assert_allclose(tf.rotz(np.radians(30)) @ [0, 2, 0], [-1.0, np.sqrt(3), 0.0], atol=1e-12, rtol=0)


def test_general_mapping_example():
    # ^A P = ^A_B R ^B P + ^A P_BORG with R = Rz(30 deg), P_BORG = (1, 3, 4), ^B P = (1, 2, 3).
    T = tf.transform(tf.rotz(np.radians(30)), [1, 3, 4])
    P = tf.transform_point(T, [1, 2, 3])
    expected = [np.cos(np.pi / 6) - 2 * np.sin(np.pi / 6) + 1, np.sin(np.pi / 6) + 2 * np.cos(np.pi / 6) + 3, 7]
    np.testing.assert_allclose(P, expected, atol=1e-12, rtol=0)
    assert abs(P[1] - 5.23) < 5e-3 and abs(P[2] - 7.0) < 1e-12


def test_rotations_do_not_commute():
    A, B = tf.rotz(np.radians(30)), tf.rotx(np.radians(30))
    assert np.max(np.abs(A @ B - B @ A)) > 0.1


# --- angle-axis -----------------------------------------------------------------------------


@given(k=unit_axes, theta=st.floats(-2 * np.pi, 2 * np.pi))
def test_rot_axis_matches_scipy_rotvec(k, theta):
    np.testing.assert_allclose(tf.rot_axis(k, theta), Rotation.from_rotvec(k * theta).as_matrix(), atol=1e-12, rtol=0)


def test_rot_axis_normalises_and_rejects_a_zero_axis():
    np.testing.assert_allclose(tf.rot_axis([0, 0, 5], 0.3), tf.rotz(0.3), atol=1e-15, rtol=0)
    with pytest.raises(ValueError, match="k must be a non-zero axis"):
        tf.rot_axis([0, 0, 0], 1.0)


def test_rot_axis_names_k_and_theta_in_its_errors():
    with pytest.raises(ValueError, match=r"^k must have shape \(3,\)"):
        tf.rot_axis([1.0, 0.0], 0.3)
    with pytest.raises(TypeError, match=r"^theta must be a real number"):
        tf.rot_axis([0.0, 0.0, 1.0], "0.3")


@settings(max_examples=300)
@given(k=unit_axes, theta=st.floats(1e-6, np.pi - 1e-6))
def test_angle_axis_round_trip(k, theta):
    k2, theta2 = tf.to_angle_axis(tf.rot_axis(k, theta))
    assert abs(theta2 - theta) < 1e-9
    np.testing.assert_allclose(k2, k, atol=1e-8, rtol=0)


@given(R=rotations())
def test_angle_axis_agrees_with_scipy(R):
    k, theta = tf.to_angle_axis(R)
    rotvec = Rotation.from_matrix(R).as_rotvec()
    assert abs(theta - np.linalg.norm(rotvec)) < 1e-9
    np.testing.assert_allclose(tf.rot_axis(k, theta), R, atol=1e-9, rtol=0)


@pytest.mark.parametrize("theta", [0.0, 1e-12, 1e-7, np.pi - 1e-7, np.pi - 1e-12, np.pi])
@pytest.mark.parametrize("k", [[0, 0, 1], [1, 0, 0], [1 / np.sqrt(3)] * 3, [0.6, -0.8, 0.0]])
def test_angle_axis_exact_at_the_ends(theta, k):
    R = tf.rot_axis(k, theta)
    k2, theta2 = tf.to_angle_axis(R)
    assert abs(theta2 - theta) < 1e-12
    # the axis is determined (up to sign at exactly pi) except at theta = 0
    if theta > 1e-9:
        sign = 1.0 if theta < np.pi else np.sign(np.dot(k2, k))
        np.testing.assert_allclose(sign * k2, k, atol=1e-9, rtol=0)
    np.testing.assert_allclose(tf.rot_axis(k2, theta2), R, atol=1e-12, rtol=0)


@pytest.mark.parametrize("R", [np.eye(3), tf.rotz(1e-13), tf.rotx(1e-13) @ tf.roty(-1e-13)])
def test_angle_axis_of_no_turn_is_angle_zero_about_a_unit_axis(R):
    # the axis is arbitrary at theta = 0, but it is still a unit vector, as the docstring promises
    k, theta = tf.to_angle_axis(R)
    assert abs(theta) < 1e-12
    assert abs(np.linalg.norm(k) - 1.0) < 1e-15


def test_textbook_formula_fails_where_the_robust_one_does_not():
    k = np.array([0.6, -0.8, 0.0])
    # At a half turn eq. 2.82 divides 0 by 0.
    k_book, _ = tf.to_angle_axis_textbook(tf.rot_axis(k, np.pi))
    assert not np.all(np.isfinite(k_book)) or np.linalg.norm(k_book - k) > 1e-3
    # Just short of a half turn the textbook axis loses about half its digits.
    R = tf.rot_axis(k, np.pi - 1e-7)
    k_book, th_book = tf.to_angle_axis_textbook(R)
    k_good, th_good = tf.to_angle_axis(R)
    assert np.linalg.norm(k_good - k) < 1e-12
    assert np.linalg.norm(k_book - k) > 1e3 * np.linalg.norm(k_good - k)


# --- transforms -------------------------------------------------------------------------------


@given(T=transforms())
def test_inverse_undoes_the_transform(T):
    np.testing.assert_allclose(tf.inverse(T) @ T, np.eye(4), atol=1e-12, rtol=0)
    np.testing.assert_allclose(T @ tf.inverse(T), np.eye(4), atol=1e-12, rtol=0)
    np.testing.assert_allclose(tf.inverse(T), np.linalg.inv(T), atol=1e-10, rtol=0)


@given(T=transforms(), v=st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3))
def test_free_vectors_ignore_the_translation(T, v):
    np.testing.assert_allclose(tf.rotate_vector(T, v), T[:3, :3] @ v, atol=1e-12, rtol=0)
    np.testing.assert_allclose(tf.transform_point(T, v) - T[:3, 3], tf.rotate_vector(T, v), atol=1e-9, rtol=0)


def test_translation_operator_moves_a_point():
    np.testing.assert_allclose(tf.transform_point(tf.translation([1, 2, 3]), [1, 1, 1]), [2, 3, 4], rtol=0, atol=1e-12)


# --- three-angle sets -------------------------------------------------------------------------


@given(g=angles, b=angles, a=angles)
def test_fixed_xyz_matches_scipy_extrinsic_xyz(g, b, a):
    np.testing.assert_allclose(tf.fixed_xyz(g, b, a), Rotation.from_euler("xyz", [g, b, a]).as_matrix(), atol=1e-12, rtol=0)


@given(a=angles, b=angles, g=angles)
def test_euler_zyx_matches_scipy_intrinsic_ZYX(a, b, g):
    np.testing.assert_allclose(tf.euler_zyx(a, b, g), Rotation.from_euler("ZYX", [a, b, g]).as_matrix(), atol=1e-12, rtol=0)


@given(a=angles, b=angles, g=angles)
def test_euler_zyz_matches_scipy_intrinsic_ZYZ(a, b, g):
    np.testing.assert_allclose(tf.euler_zyz(a, b, g), Rotation.from_euler("ZYZ", [a, b, g]).as_matrix(), atol=1e-12, rtol=0)


@given(g=angles, b=st.floats(-np.pi / 2 + 1e-3, np.pi / 2 - 1e-3), a=angles)
def test_fixed_xyz_round_trip_off_the_singularity(g, b, a):
    g2, b2, a2 = tf.to_fixed_xyz(tf.fixed_xyz(g, b, a))
    # angles compared on the circle: gamma = -pi (or one ulp above it) comes back as +pi, the same angle
    differences = [math.remainder(x2 - x, 2 * math.pi) for x2, x in ((g2, g), (b2, b), (a2, a))]
    np.testing.assert_allclose(differences, 0.0, atol=1e-9, rtol=0)


@given(R=rotations())
def test_every_extraction_reproduces_the_matrix(R):
    np.testing.assert_allclose(tf.fixed_xyz(*tf.to_fixed_xyz(R)), R, atol=1e-9, rtol=0)
    np.testing.assert_allclose(tf.euler_zyx(*tf.to_euler_zyx(R)), R, atol=1e-9, rtol=0)
    np.testing.assert_allclose(tf.euler_zyz(*tf.to_euler_zyz(R)), R, atol=1e-9, rtol=0)
    a, b, g = tf.to_euler_zyz(R)
    assert 0.0 <= b <= np.pi


@pytest.mark.parametrize("angle", [4.5e-9, 1e-7, 1e-4])
def test_extraction_just_off_the_lock_reproduces_the_matrix_to_rounding(angle):
    # A small turn about a random axis is just off the lock: the entries that
    # give one angle are of size ``angle`` and carry rounding noise of 1e-16.
    # The other angle must come from the well-scaled block, or R comes back
    # wrong by about ``angle`` itself (a Hypothesis draw found 4.5e-9).
    rng = np.random.default_rng(7)
    for axis in rng.normal(size=(50, 3)):
        near = tf.rot_axis(axis / np.linalg.norm(axis), angle)
        for R in (near, tf.rotx(np.pi) @ near):  # beta near 0 and near pi
            np.testing.assert_allclose(tf.euler_zyz(*tf.to_euler_zyz(R)), R, atol=1e-14, rtol=0)
        for R in (near @ tf.roty(np.pi / 2), near @ tf.roty(-np.pi / 2)):  # beta near +-90 degrees
            np.testing.assert_allclose(tf.fixed_xyz(*tf.to_fixed_xyz(R)), R, atol=1e-14, rtol=0)
            np.testing.assert_allclose(tf.euler_zyx(*tf.to_euler_zyx(R)), R, atol=1e-14, rtol=0)


@pytest.mark.parametrize("beta", [np.pi / 2, -np.pi / 2])
def test_fixed_xyz_gimbal_lock_uses_craigs_convention(beta):
    R = tf.fixed_xyz(0.4, beta, 0.3)
    g, b, a = tf.to_fixed_xyz(R)
    assert a == 0.0 and abs(b - beta) < 1e-12
    np.testing.assert_allclose(tf.fixed_xyz(g, b, a), R, atol=1e-12, rtol=0)
    # only alpha - gamma (beta = +90) or alpha + gamma (beta = -90) is determined
    expected = 0.4 - 0.3 if beta > 0 else 0.4 + 0.3
    assert abs(g - expected) < 1e-12


@pytest.mark.parametrize("beta", [0.0, np.pi])
def test_euler_zyz_gimbal_lock_uses_craigs_convention(beta):
    R = tf.euler_zyz(0.3, beta, 0.5)
    a, b, g = tf.to_euler_zyz(R)
    assert a == 0.0 and abs(b - beta) < 1e-12
    np.testing.assert_allclose(tf.euler_zyz(a, b, g), R, atol=1e-12, rtol=0)


def test_euler_zyx_is_fixed_xyz_reversed():
    np.testing.assert_allclose(tf.euler_zyx(0.1, 0.2, 0.3), tf.fixed_xyz(0.3, 0.2, 0.1), atol=1e-15, rtol=0)


@pytest.mark.parametrize("angle", [math.pi, -math.pi, math.nextafter(math.pi, 4.0), 3 * math.pi, -3 * math.pi,
                                   math.nextafter(3 * math.pi, 10.0), math.nextafter(-math.pi, -4.0), 0.0, -0.0])
def test_wrap_angle_gives_angles_in_minus_pi_exclusive_to_pi_inclusive(angle):
    # just above an odd multiple of pi, pi - (pi - angle) mod 2 pi rounded to -pi, outside the range
    for wrapped in (tf.wrap_angle(angle), tf.wrap_angle(np.array([angle, angle]))[1]):
        assert -math.pi < wrapped <= math.pi, (angle, wrapped)
        assert abs(math.remainder(float(wrapped) - angle, 2 * math.pi)) <= 4 * math.ulp(angle or 1.0)


@settings(max_examples=300, deadline=None)
@given(k=st.integers(-6, 6), ulps=st.integers(-8, 8))
def test_wrap_angle_near_odd_multiples_of_pi_stays_in_range_on_floats_and_arrays_alike(k, ulps):
    angle = (2 * k + 1) * math.pi
    angle += ulps * math.ulp(angle)  # a few units in the last place either side
    wrapped = tf.wrap_angle(angle)
    assert -math.pi < wrapped <= math.pi
    assert tf.wrap_angle(np.array([angle]))[0] == wrapped  # the array path is the float path, bit for bit


def test_wrap_angle_refuses_what_is_not_an_angle():
    with pytest.raises(TypeError, match="angle must be numeric, got str"):
        tf.wrap_angle("pi")
    with pytest.raises(ValueError, match="angle must be finite"):
        tf.wrap_angle([0.0, np.inf])
    assert np.isnan(tf.wrap_angle(np.array([np.nan]), check=False)[0])  # unchecked: NaN passes through


# --- Cayley and skew ----------------------------------------------------------------------------


@given(s=st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3).map(np.array))
def test_cayley_gives_a_rotation_of_angle_two_atan_norm(s):
    R = tf.cayley(s)
    assert tf.is_rotation(R, 1e-9)
    k, theta = tf.to_angle_axis(R)
    assert abs(theta - 2 * np.arctan(np.linalg.norm(s))) < 1e-8
    np.testing.assert_allclose(tf.to_cayley(R), s, atol=1e-6 * (1 + np.linalg.norm(s) ** 2), rtol=0)


def test_cayley_matches_the_formula_with_a_skew_matrix():
    s = np.array([0.1, -0.2, 0.3])
    S, I = tf.skew(s), np.eye(3)
    np.testing.assert_allclose(tf.cayley(s), np.linalg.inv(I - S) @ (I + S), atol=1e-14, rtol=0)


def test_to_cayley_rejects_a_half_turn():
    with pytest.raises(ValueError, match="half turn"):
        tf.to_cayley(tf.rotx(np.pi))


@given(v=st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3), w=st.tuples(*[st.floats(-5, 5, allow_nan=False)] * 3))
def test_skew_is_the_cross_product(v, w):
    np.testing.assert_allclose(tf.skew(v) @ w, np.cross(v, w), atol=1e-9, rtol=0)
    np.testing.assert_allclose(tf.unskew(tf.skew(v)), v, rtol=0, atol=1e-12)


@given(R=rotations())
def test_rotations_are_proper_orthonormal(R):
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12, rtol=0)
    assert abs(np.linalg.det(R) - 1) < 1e-12
    assert tf.is_rotation(R)


# --- bad input ----------------------------------------------------------------------------------


def test_non_orthonormal_matrix_is_rejected_with_the_tolerance_named():
    R = tf.rotz(0.3)
    R[0, 0] += 1e-3
    with pytest.raises(ValueError, match=r"orthonormal .*<= 1e-06"):
        tf.to_angle_axis(R)
    assert not tf.is_rotation(R)
    assert tf.is_rotation(R, tol=1e-2)


def test_reflection_is_rejected():
    with pytest.raises(ValueError, match="reflection"):
        tf.to_fixed_xyz(np.diag([1.0, 1.0, -1.0]))


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda: tf.to_euler_zyz(np.eye(4)), ValueError, r"shape \(3, 3\)"),
        (lambda: tf.transform(np.eye(3), [1, 2]), ValueError, r"p must have shape \(3,\)"),
        (lambda: tf.rotx(float("nan")), ValueError, "finite"),
        (lambda: tf.rotz(np.inf), ValueError, "finite"),
        (lambda: tf.rotz("30"), TypeError, "theta must be a real number"),
        (lambda: tf.rotz([1, 2]), TypeError, "theta must be a real number"),
        (lambda: tf.skew([1, 2, np.nan]), ValueError, "finite"),
        (lambda: tf.inverse(np.ones((4, 4))), ValueError, "last row"),
        (lambda: tf.inverse(np.eye(3)), ValueError, r"shape \(4, 4\)"),
        (lambda: tf.transform_point(np.eye(4), None), TypeError, "P must be numeric"),
        (lambda: tf.unskew(np.eye(3)), ValueError, "skew-symmetric"),
    ],
)
def test_bad_input_raises_a_clear_error(call, error, message):
    with pytest.raises(error, match=message):
        call()


def test_inverse_keeps_working_as_the_old_name_of_inverse_transform():
    from robolib import transforms

    assert transforms.inverse is transforms.inverse_transform
    T = transforms.transform(transforms.rotx(0.3) @ transforms.rotz(1.1), [0.2, -1.0, 0.5])
    np.testing.assert_allclose(transforms.inverse_transform(T) @ T, np.eye(4), rtol=0, atol=1e-15)


@pytest.mark.parametrize("R", ["not a matrix", None])
def test_rotate_vector_names_a_non_numeric_rotation(R):
    from robolib.transforms import rotate_vector

    with pytest.raises(TypeError, match="R must be numeric"):
        rotate_vector(R, [1, 0, 0])


# Tests that name the argument in each error, and check the textbook extraction against an
# independent construction (found by `make mutants MODULES=transforms`).
_NOT_ROTATION = np.diag([1.0, 1.0, 2.0])
_BAD_ROW = np.vstack([np.eye(4)[:3], [0.0, 0.0, 1.0, 1.0]])


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: tf.skew([1.0, 2.0]), "v"),
        (lambda: tf.unskew(np.eye(2)), "S"),
        (lambda: tf.unskew(np.eye(3)), "S"),
        (lambda: tf.rotate_vector(_NOT_ROTATION, [1, 0, 0]), "R"),
        (lambda: tf.rotate_vector(_BAD_ROW, [1, 0, 0]), "T"),
        (lambda: tf.rotate_vector(np.eye(3), [1, 0]), "v"),
        (lambda: tf.transform_point(_BAD_ROW, [1, 0, 0]), "T"),
        (lambda: tf.transform_point(np.eye(4), [1, 0]), "P"),
        (lambda: tf.inverse_transform(_BAD_ROW), "T"),
        (lambda: tf.to_angle_axis(_NOT_ROTATION), "R"),
        (lambda: tf.to_angle_axis_textbook(_NOT_ROTATION), "R"),
        (lambda: tf.to_cayley(_NOT_ROTATION), "R"),
        (lambda: tf.translation([1.0, 2.0]), "q"),
        (lambda: tf.translation([1.0, np.nan, 0.0]), "q"),
        (lambda: tf.transform(_NOT_ROTATION, [0, 0, 0]), "R"),
        (lambda: tf.to_fixed_xyz(_NOT_ROTATION), "R"),
        (lambda: tf.to_euler_zyx(_NOT_ROTATION), "R"),
        (lambda: tf.to_euler_zyz(_NOT_ROTATION), "R"),
        (lambda: tf.to_fixed_xyz(np.diag([1.0, 1.0, -1.0])), "R"),
        (lambda: tf.to_euler_zyz(np.diag([1.0, 1.0, -1.0])), "R"),
    ],
)
def test_each_error_names_the_argument_it_is_about(call, name):
    with pytest.raises(ValueError, match=rf"^{name} must"):
        call()


def test_unskew_accepts_skew_symmetry_within_its_tolerance_and_rejects_beyond():
    S = tf.skew([1.0, 2.0, 3.0])
    S[0, 1] += 1e-10
    assert np.allclose(tf.unskew(S), [1.0, 2.0, 3.0], rtol=0, atol=1e-9)
    with pytest.raises(ValueError, match=r"max \|S \+ S\^T\| = 0.5"):
        tf.unskew(S + np.array([[0, 0.5, 0], [0, 0, 0], [0, 0, 0]]))
    at_tol = tf.skew([1.0, 2.0, 3.0]) + np.array([[0, 0.5, 0], [0, 0, 0], [0, 0, 0]])
    assert tf.unskew(at_tol, tol=0.5)[2] == 3.0   # max |S + S^T| exactly at tol still passes


def test_the_textbook_extraction_recovers_axis_and_angle_away_from_0_and_pi():
    rng = np.random.default_rng(7)
    for _ in range(50):
        k = rng.normal(size=3)
        k /= np.linalg.norm(k)
        theta = rng.uniform(0.1, np.pi - 0.1)
        k_tb, theta_tb = tf.to_angle_axis_textbook(tf.rot_axis(k, theta))
        assert np.allclose(k_tb, k, rtol=0, atol=1e-9) and abs(theta_tb - theta) < 1e-9
    # trace slightly outside [-1, 3] from rounding is clipped: a half turn gives pi, not NaN
    _, theta = tf.to_angle_axis_textbook(np.diag([1.0, -1.0, -1.0]))
    assert theta == np.pi


def test_the_textbook_angle_is_clipped_where_rounding_puts_the_trace_outside_minus_1_to_3():
    # Rounding does this (a half turn about (1, 1, 0) from rot_axis has trace -1 - 4e-16), and so does any
    # matrix accepted within ROTATION_TOL; acos of (trace - 1) / 2 would then be NaN.
    half_turn = np.diag([1.0, -1.0, -1.0]) * (1.0 + 1e-9)
    no_turn = np.eye(3) * (1.0 + 1e-9)
    assert np.trace(half_turn) < -1.0 and np.trace(no_turn) > 3.0 and tf.is_rotation(half_turn)
    assert tf.to_angle_axis_textbook(half_turn)[1] == np.pi
    assert tf.to_angle_axis_textbook(no_turn)[1] == 0.0


@pytest.mark.parametrize("R", [np.eye(3), tf.rotz(1e-9)])
def test_the_textbook_extraction_divides_by_zero_without_a_warning(R):
    # eye: 0 / 0; rotz(1e-9): cos(1e-9) rounds to 1, so theta = 0 while R - R^T is not zero
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        k, theta = tf.to_angle_axis_textbook(R)
    assert theta == 0.0 and not np.all(np.isfinite(k))


# A matrix typed in with four decimals, as printed in the notes, is off by about 1e-4: each function
# that takes ``tol`` must accept it with tol=1e-3 and give (to about 1e-3) the answer of the exact matrix.
_R_EXACT = Rotation.from_euler("xyz", [0.3, 0.2, 0.1]).as_matrix()
_R4 = _R_EXACT.round(4)
_P = np.array([1.0, -2.0, 0.5])
_T4 = np.block([[_R4, _P[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]])
_ROTVEC = Rotation.from_matrix(_R_EXACT).as_rotvec()


def _axis_times_angle(result):
    k, theta = result
    return k * theta


@pytest.mark.parametrize(
    "fn, args, check, expected",
    [
        (tf.to_angle_axis, (_R4,), _axis_times_angle, _ROTVEC),
        (tf.to_angle_axis_textbook, (_R4,), _axis_times_angle, _ROTVEC),
        (tf.to_cayley, (_R4,), np.asarray,
         np.tan(np.linalg.norm(_ROTVEC) / 2) * _ROTVEC / np.linalg.norm(_ROTVEC)),
        (tf.to_fixed_xyz, (_R4,), np.asarray, [0.3, 0.2, 0.1]),
        (tf.to_euler_zyx, (_R4,), np.asarray, [0.1, 0.2, 0.3]),
        (tf.to_euler_zyz, (_R4,), np.asarray, Rotation.from_matrix(_R_EXACT).as_euler("ZYZ")),
        (tf.rotate_vector, (_R4, [0.0, 1.0, 2.0]), np.asarray, _R_EXACT @ [0.0, 1.0, 2.0]),
        (tf.rotate_vector, (_T4, [0.0, 1.0, 2.0]), np.asarray, _R_EXACT @ [0.0, 1.0, 2.0]),
        (tf.transform_point, (_T4, [0.0, 1.0, 2.0]), np.asarray, _R_EXACT @ [0.0, 1.0, 2.0] + _P),
        (tf.inverse_transform, (_T4,), np.asarray,
         np.linalg.inv(np.block([[_R_EXACT, _P[:, None]], [np.zeros((1, 3)), np.ones((1, 1))]]))),
    ],
)
def test_every_tol_argument_reaches_the_check_it_loosens(fn, args, check, expected):
    with pytest.raises(ValueError, match="orthonormal"):
        fn(*args)  # the default tolerance, 1e-6, rejects four decimals
    np.testing.assert_allclose(check(fn(*args, tol=1e-3)), expected, atol=1e-3, rtol=0)


def test_cayley_of_single_precision_parameters_is_computed_in_double():
    s32 = np.array([0.1, -0.2, 0.3], dtype=np.float32)
    s = s32.astype(float)  # the same numbers
    rotvec = 2 * np.arctan(np.linalg.norm(s)) * s / np.linalg.norm(s)
    np.testing.assert_allclose(tf.cayley(s32), Rotation.from_rotvec(rotvec).as_matrix(), atol=1e-15, rtol=0)
