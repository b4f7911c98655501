"""Tests of robolib.kinematics (Craig Chapter 3): the link transform, forward kinematics, standard frames."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from robolib import transforms as tf
from robolib.kinematics import (
    Link,
    SerialArm,
    fk,
    in_limits,
    shift_to_middle,
    limit_values,
    link_frames,
    link_transform,
    random_configurations,
    tool_in_station,
    within_limits,
    wrap_to_limits,
    wrap_to_limits_values,
    wrist_for_goal,
)
from robolib.models import planar_3link, puma560
from craig_eq_3_14 import eq_3_14

angles = st.floats(-np.pi, np.pi, allow_nan=False)
lengths = st.floats(-2.0, 2.0, allow_nan=False)


def screw_product(alpha, a, d, theta):
    """Eq. 3.6 built from its four factors with robolib.transforms, independently of link_transform."""
    Rx = tf.transform(tf.rotx(alpha), [0, 0, 0])
    Dx = tf.transform(np.eye(3), [a, 0, 0])
    Rz = tf.transform(tf.rotz(theta), [0, 0, 0])
    Dz = tf.transform(np.eye(3), [0, 0, d])
    return Rx @ Dx @ Rz @ Dz


# --- the link transform -------------------------------------------------------------------


@given(alpha=angles, a=lengths, d=lengths, theta=angles)
def test_link_transform_is_the_product_of_four_screw_matrices(alpha, a, d, theta):
    np.testing.assert_allclose(link_transform(alpha, a, d, theta), screw_product(alpha, a, d, theta), atol=1e-12, rtol=0)


@given(alpha=angles, a=lengths, d=lengths, theta=angles)
def test_screws_commute_within_each_pair(alpha, a, d, theta):
    # Rx Dx = Dx Rx and Rz Dz = Dz Rz: each pair is one screw motion.
    Rx, Dx = tf.transform(tf.rotx(alpha), [0, 0, 0]), tf.transform(np.eye(3), [a, 0, 0])
    Rz, Dz = tf.transform(tf.rotz(theta), [0, 0, 0]), tf.transform(np.eye(3), [0, 0, d])
    np.testing.assert_allclose(Rx @ Dx, Dx @ Rx, atol=1e-12, rtol=0)
    np.testing.assert_allclose(Rz @ Dz, Dz @ Rz, atol=1e-12, rtol=0)


def test_link_transform_entries_eq_3_6():
    alpha, a, d, theta = 0.3, 0.2, 0.5, -1.1
    ca, sa, ct, st_ = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    expected = [
        [ct, -st_, 0, a],
        [st_ * ca, ct * ca, -sa, -sa * d],
        [st_ * sa, ct * sa, ca, ca * d],
        [0, 0, 0, 1],
    ]
    np.testing.assert_allclose(link_transform(alpha, a, d, theta), expected, atol=1e-15, rtol=0)


@pytest.mark.parametrize(
    "args, exc",
    [((None, 0, 0, 0), TypeError), (("x", 0, 0, 0), TypeError), ((0, np.nan, 0, 0), ValueError), (([1, 2], 0, 0, 0), TypeError)],
)
def test_link_transform_rejects_bad_input(args, exc):
    with pytest.raises(exc):
        link_transform(*args)



@pytest.mark.parametrize("k, name", [(0, "alpha"), (1, "a"), (2, "d"), (3, "theta")])
def test_link_transform_names_the_argument_that_is_not_a_number(k, name):
    args = [0.1, 0.2, 0.3, 0.4]
    args[k] = "0.5"
    with pytest.raises(TypeError, match=rf"^{name} must be a real number"):
        link_transform(*args)


# --- the planar arm of Fig. 3.7 and 3.8 --------------------------------------------------


def test_planar_example_against_polar_sum():
    # The notes' example: theta = (30, 40, 30) deg, L1 = L2 = 10 cm, L3 = 5 cm.
    arm = planar_3link(0.10, 0.10, 0.05)
    q = np.radians([30, 40, 30])
    T03 = link_frames(arm, q)[2]
    angles_ = np.radians([30, 70, 100])
    # Frame {3} at L1 e(30) + L2 e(70), turned by 100 deg: computed from the geometry, not from fk.
    np.testing.assert_allclose(T03[:2, 3], 0.1 * np.array([np.cos(angles_[:2]).sum(), np.sin(angles_[:2]).sum()]), atol=1e-15, rtol=0)
    np.testing.assert_allclose(T03[:3, :3], tf.rotz(np.radians(100)), atol=1e-15, rtol=0)
    tip = fk(arm, q)[:3, 3]
    lens = np.array([0.10, 0.10, 0.05])
    np.testing.assert_allclose(tip[:2], [lens @ np.cos(angles_), lens @ np.sin(angles_)], atol=1e-15, rtol=0)
    # The notes' rounded values: 0.112 i + 0.193 j m, 22.339 cm at 59.873 deg.
    assert abs(tip[0] - 0.112) < 5e-4 and abs(tip[1] - 0.193) < 5e-4
    assert abs(np.hypot(*tip[:2]) * 100 - 22.339) < 5e-3
    assert abs(np.degrees(np.arctan2(tip[1], tip[0])) - 59.873) < 5e-3


def test_planar_printed_matrix_has_a_misprint():
    # The notes print r12 = -0.0984; the rotation block must be orthonormal, so r12 = -r21 = -0.9848.
    T03 = link_frames(planar_3link(0.1, 0.1, 0.05), np.radians([30, 40, 30]))[2]
    assert abs(T03[0, 1] - (-0.9848)) < 5e-5
    assert abs(T03[0, 1] - (-0.0984)) > 0.8


# --- forward kinematics: batches, tools, prismatic joints ---------------------------------


def naive_fk(arm, q):
    """fk by multiplying the link transforms one after another, for one configuration."""
    T = np.eye(4)
    for link, qi in zip(arm.links, q):
        if link.is_revolute:
            T = T @ screw_product(link.alpha, link.a, link.d, link.theta + qi)
        else:
            T = T @ screw_product(link.alpha, link.a, link.d + qi, link.theta)
    return T @ arm.tool if arm.tool is not None else T


def mixed_arm():
    tool = tf.transform(tf.rot_axis([1, 2, 3], 0.7), [0.01, -0.02, 0.1])
    links = [
        Link(0.0, 0.0, 0.3, theta=0.2),
        Link(-np.pi / 2, 0.1, 0.0, joint="prismatic", qlim=(0.0, 0.5)),
        Link(0.4, 0.25, -0.05, theta=-0.3),
        Link(np.pi / 2, 0.0, 0.2),
    ]
    return SerialArm(links, tool=tool, name="mixed")


ARMS = {"puma": puma560(), "planar": planar_3link(0.1, 0.1, 0.05), "mixed": mixed_arm()}


@pytest.mark.parametrize("name", sorted(ARMS))
@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_batch_fk_equals_per_call_and_naive_product(name, data):
    arm = ARMS[name]
    Q = data.draw(arrays(float, (5, arm.n), elements=st.floats(-3.2, 3.2, allow_nan=False)))
    batch = fk(arm, Q)
    assert batch.shape == (5, 4, 4)
    for k in range(5):
        np.testing.assert_allclose(batch[k], fk(arm, Q[k]), atol=1e-12, rtol=0)
        np.testing.assert_allclose(batch[k], naive_fk(arm, Q[k]), atol=1e-12, rtol=0)


@pytest.mark.parametrize("name", sorted(ARMS))
def test_link_frames_batch_and_chain(name):
    arm = ARMS[name]
    Q = np.random.default_rng(3).uniform(-3, 3, (4, arm.n))
    frames = link_frames(arm, Q)
    n_frames = arm.n + (arm.tool is not None)
    assert frames.shape == (4, n_frames, 4, 4)
    for k in range(4):
        single = link_frames(arm, Q[k])
        np.testing.assert_allclose(frames[k], single, atol=1e-12, rtol=0)
        np.testing.assert_allclose(single[-1], fk(arm, Q[k]), atol=1e-12, rtol=0)
        # Consecutive frames differ by exactly the link transform of eq. 3.6.
        for i in range(1, arm.n):
            link, qi = arm.links[i], Q[k, i]
            d, th = (link.d, link.theta + qi) if link.is_revolute else (link.d + qi, link.theta)
            np.testing.assert_allclose(tf.inverse(single[i - 1]) @ single[i], link_transform(link.alpha, link.a, d, th), atol=1e-12, rtol=0)


@settings(max_examples=30, deadline=None)
@given(q=arrays(float, (6,), elements=angles))
def test_fk_rotation_is_orthonormal(q):
    T = fk(ARMS["puma"], q)
    np.testing.assert_allclose(T[:3, :3] @ T[:3, :3].T, np.eye(3), atol=1e-12, rtol=0)
    np.testing.assert_allclose(T[3], [0, 0, 0, 1], rtol=0, atol=1e-12)


def test_prismatic_joint_slides_along_its_axis():
    arm = SerialArm([Link(0.0, 0.0, 0.0), Link(np.pi / 2, 0.2, 0.1, joint="prismatic")])
    T0, T1 = fk(arm, [0.4, 0.0]), fk(arm, [0.4, 0.3])
    np.testing.assert_allclose(T1[:3, 3] - T0[:3, 3], 0.3 * T0[:3, 2], atol=1e-15, rtol=0)
    np.testing.assert_allclose(T1[:3, :3], T0[:3, :3], atol=1e-15, rtol=0)


def test_puma_fk_matches_eq_3_14_numerically():
    # Eq. 3.14 typed from the notes, evaluated with numpy, against fk.
    arm = puma560()
    a2, a3, d3, d4 = 0.4318, 0.0203, 0.15005, 0.4318
    for q in np.random.default_rng(0).uniform(-np.pi, np.pi, (20, 6)):
        expected = np.array(eq_3_14(q, a2, a3, d3, d4, np.cos, np.sin), dtype=float)
        np.testing.assert_allclose(fk(arm, q), expected, atol=1e-12, rtol=0)


def test_fk_rejects_bad_input():
    arm = ARMS["planar"]
    with pytest.raises(ValueError, match="shape"):
        fk(arm, [0.0, 0.0])
    with pytest.raises(ValueError, match="shape"):
        fk(arm, np.zeros((2, 2, 3)))
    with pytest.raises(ValueError, match="finite"):
        fk(arm, [0.0, np.inf, 0.0])
    with pytest.raises(TypeError, match="numeric"):
        fk(arm, "abc")
    with pytest.raises(TypeError, match="SerialArm"):
        fk("arm", [0.0, 0.0, 0.0])



def test_twists_and_offsets_that_are_round_numbers_are_not_skipped():
    # A half-turn twist (sin = 0 exactly once snapped, cos = -1), a twist so small that its cosine rounds
    # to 1 while its sine is 1e-9, and an offset theta or d of exactly 1: each must still act.
    arm = SerialArm([Link(np.pi, 0.3, 1.0, theta=1.0), Link(1e-9, 1.0, 1.0), Link(-np.pi, 0.2, 0.5, theta=1.0)])
    q = np.array([0.4, -0.7, 1.2])
    for Q in (q, np.stack([q, -q])):  # the single-configuration path and the batch path
        for k, T in enumerate(np.reshape(fk(arm, Q), (-1, 4, 4))):
            np.testing.assert_allclose(T, naive_fk(arm, np.reshape(Q, (-1, 3))[k]), atol=1e-14, rtol=0)
    # After the half-turn twist Z_1 points along -Z_0, and frame {1} sits 1 m (d_1) down from X_0's line.
    T1 = link_frames(arm, q)[0]
    np.testing.assert_allclose(T1[:3, 2], [0, 0, -1], atol=1e-15, rtol=0)
    np.testing.assert_allclose(T1[:3, 3], [0.3, 0.0, -1.0], atol=1e-15, rtol=0)
    # The 1e-9 twist moves Z_2 off Z_1 by 1e-9 rad: Z_2 . Y_1 = -sin(1e-9) (eq. 3.6's third column).
    T2 = link_frames(arm, q)[1]
    assert abs(T1[:3, 1] @ T2[:3, 2] + 1e-9) < 1e-17


@pytest.mark.parametrize("quarters", [-4, -3, -2, -1, 1, 2, 3, 4, 5])
def test_twists_at_multiples_of_90_degrees_give_exact_zeros(quarters):
    # np.cos(pi / 2) is 6e-17; the frames of a twist of k 90-degree turns must hold exact 0s and +-1s.
    alpha = quarters * np.pi / 2
    exact = {0: (1.0, 0.0), 1: (0.0, 1.0), 2: (-1.0, 0.0), 3: (0.0, -1.0)}[quarters % 4]
    ca, sa = exact
    expected = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, ca, -sa, 0.0], [0.0, sa, ca, 0.0], [0.0, 0.0, 0.0, 1.0]])
    arm = SerialArm([Link(alpha, 0.0, 0.0)])
    assert np.array_equal(link_frames(arm, [0.0])[0], expected)
    assert np.array_equal(fk(arm, [[0.0], [0.0]])[1], expected)


def test_a_twist_just_off_90_degrees_is_not_rounded_to_it():
    alpha = np.pi / 2 + 1e-9
    T = fk(SerialArm([Link(alpha, 0.0, 0.0)]), [0.0])
    np.testing.assert_allclose(T[:3, :3], tf.rotx(alpha), atol=1e-16, rtol=0)
    assert abs(T[1, 1] - np.cos(alpha)) < 1e-20 and T[1, 1] < -9e-10


def test_joint_values_add_each_joint_to_its_own_offset():
    arm = SerialArm([Link(0.1, 0.2, 0.3, theta=0.5), Link(0.0, 0.1, 0.25, theta=-0.2, joint="prismatic"),
                     Link(np.pi / 2, 0.0, -0.4, theta=1.5)])
    theta, d = arm.joint_values([1.0, 0.125, -0.75])
    np.testing.assert_allclose(theta, [0.5 + 1.0, -0.2, 1.5 - 0.75], atol=1e-15, rtol=0)
    np.testing.assert_allclose(d, [0.3, 0.25 + 0.125, -0.4], atol=1e-15, rtol=0)
    # They are the rows of eq. 3.6: the product of the link transforms is fk.
    T = np.eye(4)
    for link, th, di in zip(arm.links, theta, d):
        T = T @ screw_product(link.alpha, link.a, di, th)
    np.testing.assert_allclose(T, fk(arm, [1.0, 0.125, -0.75]), atol=1e-14, rtol=0)
    with pytest.raises(ValueError, match=r"^q must have shape \(3,\)"):
        arm.joint_values([1.0, 0.0])
    with pytest.raises(ValueError, match=r"^q must be finite"):
        arm.joint_values([1.0, np.nan, 0.0])


def test_link_frames_validates_unless_told_not_to():
    arm = ARMS["planar"]
    with pytest.raises(TypeError, match="SerialArm"):
        link_frames("arm", [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="^q must be finite"):
        link_frames(arm, [0.0, np.inf, 0.0])
    with pytest.raises(TypeError, match="^q must be numeric"):
        link_frames(arm, "abc")
    q = np.array([0.3, -0.2, 0.9])
    np.testing.assert_allclose(link_frames(arm, q, check=False), link_frames(arm, q), atol=0, rtol=0)


def test_link_and_arm_validation():
    with pytest.raises(ValueError, match="joint"):
        Link(0, 0, 0, joint="spherical")
    with pytest.raises(ValueError, match="mass"):
        Link(0, 0, 0, mass=-1)
    with pytest.raises(ValueError, match="symmetric"):
        Link(0, 0, 0, inertia=[[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="lower < upper"):
        Link(0, 0, 0, qlim=(1.0, -1.0))
    with pytest.raises(ValueError, match="at least one"):
        SerialArm([])
    with pytest.raises(TypeError, match="Link"):
        SerialArm([(0, 0, 0, 0)])
    with pytest.raises(ValueError, match="orthonormal"):
        SerialArm([Link(0, 0, 0)], tool=np.diag([2.0, 1.0, 1.0, 1.0]))


@pytest.mark.parametrize("field", ["alpha", "a", "d", "theta", "mass"])
def test_each_link_error_names_its_field(field):
    with pytest.raises(TypeError, match=rf"^{field} must be a real number"):
        Link(**{"alpha": 0.0, "a": 0.0, "d": 0.0, field: "1"})
    with pytest.raises(ValueError, match=rf"^{field} must be finite"):
        Link(**{"alpha": 0.0, "a": 0.0, "d": 0.0, field: np.inf})


def test_link_errors_say_what_was_expected():
    with pytest.raises(ValueError, match=r"^joint must be one of \('revolute', 'prismatic'\), got 'screw'"):
        Link(0, 0, 0, joint="screw")
    with pytest.raises(ValueError, match=r"^mass must be >= 0, got -1.0"):
        Link(0, 0, 0, mass=-1)
    with pytest.raises(ValueError, match=r"^com must have shape \(3,\)"):
        Link(0, 0, 0, com=[0.0, 0.0])
    with pytest.raises(ValueError, match=r"^inertia must have shape \(3, 3\)"):
        Link(0, 0, 0, inertia=np.eye(2))
    with pytest.raises(ValueError, match=r"^inertia must be symmetric, got \[\[1.0, 2.0"):
        Link(0, 0, 0, inertia=[[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match=r"^inertia must be positive semi-definite, got eigenvalues \[-1.0"):
        Link(0, 0, 0, inertia=np.diag([-1.0, 1.0, 1.0]))
    with pytest.raises(ValueError, match=r"^qlim must be \(lower, upper\), got \(0, 1, 2\)"):
        Link(0, 0, 0, qlim=(0, 1, 2))
    with pytest.raises(ValueError, match=r"^qlim must be \(lower, upper\), got 0.5"):
        Link(0, 0, 0, qlim=0.5)
    with pytest.raises(TypeError, match=r"^qlim must be a real number"):
        Link(0, 0, 0, qlim=("low", 1.0))
    with pytest.raises(ValueError, match=r"^qlim must be \(lower, upper\) with lower < upper, got \(1.0, 1.0\)"):
        Link(0, 0, 0, qlim=(1.0, 1.0))


def test_link_inertia_tolerances_are_relative_to_its_size():
    # symmetric within 1e-9 of max(1, max |I|); eigenvalues down to -1e-12 of it count as zero
    big = np.diag([1e3, 2e3, 3e3])
    for inertia in (np.eye(3) + np.triu(np.ones((3, 3)), 1) * 5e-10, big + np.triu(np.ones((3, 3)), 1) * 2e-6,
                    np.diag([-5e-13, 1.0, 1.0]), np.diag([-1e-9, 1e3, 1e3])):
        np.testing.assert_array_equal(Link(0, 0, 0, inertia=inertia).inertia, inertia)
    for inertia in (np.eye(3) + np.triu(np.ones((3, 3)), 1) * 2e-9, big + np.triu(np.ones((3, 3)), 1) * 6e-6):
        with pytest.raises(ValueError, match="symmetric"):
            Link(0, 0, 0, inertia=inertia)
    for inertia in (np.diag([-2e-12, 1.0, 1.0]), np.diag([-1e-8, 1e3, 1e3])):
        with pytest.raises(ValueError, match="positive semi-definite"):
            Link(0, 0, 0, inertia=inertia)


def test_link_stores_python_floats_and_read_only_arrays():
    link = Link(1, np.float32(0.5), 2, theta=np.int64(3), mass=4, com=[1, 2, 3], inertia=np.eye(3).tolist(),
                qlim=(np.float32(-1), 2))
    for name, value in [("alpha", 1.0), ("a", 0.5), ("d", 2.0), ("theta", 3.0), ("mass", 4.0)]:
        assert type(getattr(link, name)) is float and getattr(link, name) == value
    assert link.qlim == (-1.0, 2.0) and all(type(v) is float for v in link.qlim)
    assert Link(0, 0, 0).qlim is None and Link(0, 0, 0).mass == 0.0
    np.testing.assert_array_equal(link.com, [1.0, 2.0, 3.0])
    for array in (link.com, link.inertia):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 9.0


def test_serial_arm_errors_name_what_is_wrong():
    with pytest.raises(ValueError, match=r"^links must hold at least one Link, got none"):
        SerialArm(iter([]))
    with pytest.raises(TypeError, match=r"^links\[1\] must be a Link, got tuple"):
        SerialArm([Link(0, 0, 0), (0, 0, 0, 0)])
    with pytest.raises(ValueError, match=r"^tool must be homogeneous"):
        SerialArm([Link(0, 0, 0)], tool=np.vstack([np.eye(4)[:3], [0.0, 0.0, 1.0, 1.0]]))
    with pytest.raises(ValueError, match=r"^the rotation block of tool must be orthonormal"):
        SerialArm([Link(0, 0, 0)], tool=np.diag([2.0, 1.0, 1.0, 1.0]))


def test_serial_arm_keeps_its_links_tool_and_name():
    links = [Link(0, 0, 0.3), Link(np.pi / 2, 0.1, 0.0, joint="prismatic", qlim=(0.0, 0.5)), Link(0, 0.2, 0)]
    tool = tf.transform(tf.rotz(0.3), [0.0, 0.0, 0.1])
    arm = SerialArm(iter(links), tool=tool.tolist(), name=7)
    assert arm.links == tuple(links) and arm.n == 3 and arm.name == "7" and arm.joint_types == "RPR"
    np.testing.assert_array_equal(arm.tool, tool)
    assert SerialArm(links).tool is None
    np.testing.assert_array_equal(arm.qlim, [[-np.inf, np.inf], [0.0, 0.5], [-np.inf, np.inf]])
    np.testing.assert_array_equal(arm.dh_table(), [[0, 0, 0.3, 0], [np.pi / 2, 0.1, 0, 0], [0, 0.2, 0, 0]])
    assert repr(arm) == "SerialArm(name='7', joints='RPR')"


def test_memo_computes_once_per_key():
    arm = SerialArm([Link(0, 1, 0)])
    calls = []
    assert arm.memo("a", lambda: calls.append(1) or 1.5) == 1.5
    assert arm.memo("a", lambda: calls.append(2) or 0.0) == 1.5
    assert arm.memo("b", lambda: calls.append(3) or 2.5) == 2.5
    assert calls == [1, 3]
    assert SerialArm([Link(0, 1, 0)]).memo("a", lambda: 0.0) == 0.0  # per arm, not shared


# --- standard frames: where is the tool? ---------------------------------------------------


def test_tool_in_station_closes_the_loop():
    rng = np.random.default_rng(7)

    def random_T():
        return tf.transform(tf.rot_axis(rng.normal(size=3), rng.uniform(0, np.pi)), rng.normal(size=3))

    T_B_S, T_B_W, T_W_T = random_T(), random_T(), random_T()
    T_S_T = tool_in_station(T_B_S, T_B_W, T_W_T)
    # Going round the loop B -> S -> T must equal B -> W -> T (Fig. 3.27).
    np.testing.assert_allclose(T_B_S @ T_S_T, T_B_W @ T_W_T, atol=1e-12, rtol=0)
    # The goal-to-wrist form inverts it: setting {G} = {T} gives back the wrist.
    np.testing.assert_allclose(wrist_for_goal(T_B_S, T_S_T, T_W_T), T_B_W, atol=1e-12, rtol=0)


def test_tool_in_station_worked_numbers():
    # Station 1 m along x_B and turned 90 deg about z; wrist at (1, 1, 0.5) aligned with {B};
    # tool 0.2 m along z_W.  The tool tip is then at (1, 0, 0.7) - (1, 0, 0) rotated back by -90 deg.
    T_B_S = tf.transform(tf.rotz(np.pi / 2), [1.0, 0.0, 0.0])
    T_B_W = tf.transform(np.eye(3), [1.0, 1.0, 0.5])
    T_W_T = tf.transform(np.eye(3), [0.0, 0.0, 0.2])
    T_S_T = tool_in_station(T_B_S, T_B_W, T_W_T)
    np.testing.assert_allclose(T_S_T[:3, 3], [1.0, 0.0, 0.7], atol=1e-15, rtol=0)
    np.testing.assert_allclose(T_S_T[:3, :3], tf.rotz(-np.pi / 2), atol=1e-15, rtol=0)


def test_tool_in_station_rejects_non_transforms():
    with pytest.raises(ValueError):
        tool_in_station(np.eye(4), np.eye(3), np.eye(4))
    with pytest.raises(ValueError, match="orthonormal"):
        tool_in_station(np.eye(4), np.diag([1.0, 2.0, 1.0, 1.0]), np.eye(4))


def test_tool_in_station_and_wrist_for_goal_name_the_bad_argument():
    bad_row = np.vstack([np.eye(4)[:3], [0.0, 0.0, 1.0, 1.0]])
    I = np.eye(4)
    for call, name in [(lambda: tool_in_station(I, bad_row, I), "T_B_W"), (lambda: tool_in_station(I, I, bad_row), "T_W_T"),
                       (lambda: wrist_for_goal(bad_row, I, I), "T_B_S"), (lambda: wrist_for_goal(I, bad_row, I), "T_S_G")]:
        with pytest.raises(ValueError, match=rf"^{name} must be homogeneous"):
            call()


# --- joint limits ------------------------------------------------------------------------


def test_wrap_to_limits_and_within_limits():
    arm = puma560()
    lim = arm.qlim
    q = np.array([0.0, np.radians(-200.0) + 2 * np.pi, 0.0, 0.0, 0.0, 0.0])  # theta2 = 160 deg, outside [-225, 45]
    assert not within_limits(arm, q)
    wrapped, ok = wrap_to_limits(arm, q)
    assert ok and within_limits(arm, wrapped)
    np.testing.assert_allclose(wrapped[1], np.radians(-200.0), rtol=0, atol=1e-12)
    np.testing.assert_allclose(fk(arm, wrapped), fk(arm, q), atol=1e-12, rtol=0)
    # theta5 = 120 deg cannot be brought within [-100, 100] deg.
    _, ok = wrap_to_limits(arm, [0, 0, 0, 0, np.radians(120), 0])
    assert not ok
    Q = random_configurations(arm, 1000, seed=1)
    assert Q.shape == (1000, 6) and within_limits(arm, Q).all()
    assert np.all(Q.min(axis=0) >= lim[:, 0]) and np.all(Q.max(axis=0) <= lim[:, 1])


def test_wrap_to_limits_of_a_joint_without_limits_keeps_it_and_warns_nothing():
    import warnings

    # the middle of an unbounded range was 0.5 (-inf + inf): NaN, with a RuntimeWarning, though never used
    arm = SerialArm([Link(0, 1, 0), Link(0, 1, 0, qlim=(-1.0, 1.0)), Link(0, 0, 0, joint="prismatic")])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        wrapped, ok = wrap_to_limits(arm, [0.5, 1.0 + 2 * np.pi, 3.0])
        batch, oks = wrap_to_limits(arm, [[0.5, 1.0 + 2 * np.pi, 3.0], [0.5, 2.0, 3.0]])
    assert ok and wrapped[0] == 0.5 and wrapped[1] == pytest.approx(1.0, abs=1e-15) and wrapped[2] == 3.0
    assert oks.tolist() == [True, False] and np.array_equal(batch[0], wrapped) and batch[1, 1] == 2.0


def test_the_float_limits_are_those_wrap_to_limits_reads():
    from robolib.kinematics import limit_values, wrap_to_limits_values

    arm = SerialArm([Link(0, 1, 0), Link(0, 1, 0, qlim=(-1.0, 3.0)), Link(0, 0, 0, joint="prismatic", qlim=(0, 1))])
    assert limit_values(arm) == ((-np.inf, np.inf, 0.0, True), (-1.0, 3.0, 1.0, True), (0.0, 1.0, 0.5, False))
    Q = [[9.0, 1.0 + 2 * np.pi, 0.5], [9.0, 3.5, 0.5], [0.0, 0.0, 1.5]]
    wrapped, ok = wrap_to_limits(arm, Q)
    assert ok.tolist() == [True, False, False]
    assert wrap_to_limits_values(Q, limit_values(arm)) == wrapped[ok].tolist()


def test_limits_are_closed_intervals():
    # a joint exactly at a limit is within it, and is not moved
    arm = SerialArm([Link(0, 1, 0, qlim=(-4.0, 4.0)), Link(0, 0, 0, joint="prismatic", qlim=(0.1, 0.3))])
    for q in ([-4.0, 0.1], [4.0, 0.3], [-4.0, 0.3]):
        ok = within_limits(arm, q)
        assert type(ok) is bool and ok
        wrapped, ok = wrap_to_limits(arm, q)
        assert ok is True and wrapped.tolist() == q
        assert within_limits(arm, [q, q]).tolist() == [True, True]
    assert wrap_to_limits_values([[-4.0, 0.1], [4.0, 0.3]], limit_values(arm)) == [[-4.0, 0.1], [4.0, 0.3]]


def test_shift_to_middle_moves_by_whole_turns_to_within_half_a_turn_of_the_middle():
    rng = np.random.default_rng(3)
    q = rng.uniform(-20.0, 20.0, (200, 3))
    lo = np.array([-2.0, 0.5, -np.inf])
    hi = np.array([1.0, 6.0, np.inf])
    shifted = shift_to_middle(q, lo, hi)
    turns = (q - shifted) / (2 * np.pi)
    np.testing.assert_allclose(turns, np.round(turns), atol=1e-12, rtol=0)
    middle = np.array([-0.5, 3.25, 0.0])  # the middle of each range, 0 for the joint with no limits
    assert np.all(np.abs(shifted - middle) <= np.pi + 1e-12)


@pytest.mark.parametrize("past, inside", [(0.5, True), (1.0, True), (2.0, False), (1e3, False)])
def test_a_value_past_a_limit_by_at_most_limit_tol_is_within_it(past, inside):
    """Each limit is widened by LIMIT_TOL (1e-9): a value past it by half that counts as on it, by twice not."""
    from robolib.kinematics import LIMIT_TOL

    assert LIMIT_TOL == 1e-9
    # revolute limits closer than 2 pi, so that no shift brings a value that is out back in
    arm = SerialArm([Link(0, 1, 0, qlim=(-2.0, 2.0)), Link(0, 0, 0, joint="prismatic", qlim=(0.1, 0.3))])
    d = past * LIMIT_TOL
    for q in ([-2.0 - d, 0.2], [2.0 + d, 0.2], [0.0, 0.1 - d], [0.0, 0.3 + d]):
        assert within_limits(arm, q) is inside
        assert in_limits(np.array(q), arm.qlim[:, 0], arm.qlim[:, 1]).all() == inside
        wrapped, ok = wrap_to_limits(arm, q)
        assert ok is inside and wrapped.tolist() == q  # kept as it is, not clamped
        assert wrap_to_limits_values([q], limit_values(arm)) == ([q] if inside else [])
    # a shift of 2 pi that lands within LIMIT_TOL past a limit is taken too
    wide = SerialArm([Link(0, 1, 0, qlim=(0.0, 1.0))])
    q = [1.0 + d + 2 * np.pi]
    wrapped, ok = wrap_to_limits(wide, q)
    assert ok is inside and (wrapped[0] == pytest.approx(1.0 + d, abs=1e-14) if inside else wrapped.tolist() == q)
    assert len(wrap_to_limits_values([q], limit_values(wide))) == int(inside)


@pytest.mark.parametrize("qlim, q", [((0.0, 1.0), 2 * np.pi), ((-1.0, 0.0), -2 * np.pi)])
def test_an_angle_that_the_shift_brings_onto_a_limit_is_within_it(qlim, q):
    # 2 pi is the angle 0, the limit itself (and 2 pi - 2 pi is exactly 0.0 in floating point)
    arm = SerialArm([Link(0, 1, 0, qlim=qlim)])
    wrapped, ok = wrap_to_limits(arm, [q])
    assert ok and wrapped[0] == 0.0
    assert wrap_to_limits_values([[q]], limit_values(arm)) == [[0.0]]


def test_common_normal():
    from robolib.kinematics import common_normal

    # Skew axes built from known a and alpha (Craig's link frame) give them back.
    for a_true, alpha_true in [(0.6, 0.9), (0.2, -1.2), (1.0, np.pi / 2)]:
        z2 = tf.rotx(alpha_true) @ [0, 0, 1]
        a, alpha, f1, f2, x = common_normal([0, 0, 0.3], [0, 0, 2], np.array([a_true, 0, 0]) - 0.7 * z2, z2)
        assert a == pytest.approx(a_true) and alpha == pytest.approx(alpha_true)
        np.testing.assert_allclose(f1, [0, 0, 0], atol=1e-12, rtol=0)
        np.testing.assert_allclose(f2, [a_true, 0, 0], atol=1e-12, rtol=0)
        np.testing.assert_allclose(x, [1, 0, 0], atol=1e-12, rtol=0)
    # Parallel axes: distance between the lines, zero twist.
    a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 1], [0.3, 0.4, 5.0], [0, 0, -1])
    assert a == pytest.approx(0.5) and abs(abs(alpha) - np.pi) < 1e-12
    # Intersecting axes: a = 0.
    a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 1], [0, 0, 0], [1, 0, 0])
    assert a == 0 and alpha == pytest.approx(np.pi / 2)
    with pytest.raises(ValueError, match="coincide"):
        common_normal([0, 0, 0], [0, 0, 1], [0, 0, 1], [0, 0, 1])
    with pytest.raises(ValueError, match="non-zero"):
        common_normal([0, 0, 0], [0, 0, 0], [0, 0, 1], [0, 0, 1])


@pytest.mark.parametrize(
    "args, message",
    [
        (([0, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0]), r"^p1 must have shape \(3,\)"),
        (([0, 0, 0], [0, 0], [1, 0, 0], [0, 1, 0]), r"^z1 must have shape \(3,\)"),
        (([0, 0, 0], [0, 0, 1], [1, 0], [0, 1, 0]), r"^p2 must have shape \(3,\)"),
        (([0, 0, 0], [0, 0, 1], [1, 0, 0], [0, 1]), r"^z2 must have shape \(3,\)"),
        (([0, 0, 0], [0, 0, 0], [1, 0, 0], [0, 1, 0]), r"^z1 must be a non-zero direction"),
        (([0, 0, 0], [0, 0, 1], [1, 0, 0], [0, 0, 0]), r"^z2 must be a non-zero direction"),
        (([0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 0, -3]), r"^the axes coincide: their common normal is not defined$"),
    ],
)
def test_common_normal_errors_name_the_argument(args, message):
    from robolib.kinematics import common_normal

    with pytest.raises(ValueError, match=message):
        common_normal(*args)


def test_common_normal_does_not_depend_on_the_lengths_of_the_directions_or_where_the_axes_are():
    from robolib.kinematics import common_normal

    rng = np.random.default_rng(11)
    for _ in range(20):
        a_true, alpha_true = rng.uniform(0.1, 1.0), rng.uniform(-3.0, 3.0)
        # Craig's link frame: axis 1 is Z, axis 2 passes through (a, 0, 0) along Rx(alpha) Z; then move it all.
        R = tf.rot_axis(rng.normal(size=3), rng.uniform(0, np.pi))
        shift = rng.normal(size=3)
        z2 = tf.rotx(alpha_true) @ [0, 0, 1]
        s1, s2 = rng.uniform(-1, 1, 2)
        for scale1, scale2 in [(1e-7, 1.0), (1.0, 1e-7), (1e6, 3.0)]:
            a, alpha, f1, f2, x = common_normal(shift + R @ [0, 0, s1], scale1 * R[:, 2], shift + R @ ([a_true, 0, 0] + s2 * z2),
                                                scale2 * (R @ z2))
            assert abs(a - a_true) < 1e-9 and abs(alpha - alpha_true) < 1e-9
            np.testing.assert_allclose(f1, shift, atol=1e-9, rtol=0)
            np.testing.assert_allclose(f2, shift + R @ [a_true, 0, 0], atol=1e-9, rtol=0)
            np.testing.assert_allclose(x, R[:, 0], atol=1e-9, rtol=0)
    # parallel axes away from the origin: the normal runs from p1 to the second axis
    a, alpha, f1, f2, x = common_normal([1, 2, 3], [0, 0, 1], [1.3, 2.4, -5.0], [0, 0, -1])
    assert abs(a - 0.5) < 1e-15 and abs(abs(alpha) - np.pi) < 1e-15
    np.testing.assert_allclose(f1, [1, 2, 3], atol=1e-15, rtol=0)
    np.testing.assert_allclose(f2, [1.3, 2.4, 3.0], atol=1e-15, rtol=0)
    np.testing.assert_allclose(x, [0.6, 0.8, 0.0], atol=1e-15, rtol=0)


def test_common_normal_of_intersecting_axes_at_any_angle_is_a_unit_normal():
    from robolib.kinematics import common_normal

    for angle in (0.3, np.pi / 3, 2.5):
        z2 = [np.cos(angle), np.sin(angle), 0.0]
        a, alpha, f1, f2, x = common_normal([1, 1, 1], [1, 0, 0], [2, 2, 1], [3 * v for v in z2])
        assert a < 1e-15 and abs(alpha - angle) < 1e-12
        np.testing.assert_allclose(x, [0, 0, 1], atol=1e-15, rtol=0)
        np.testing.assert_allclose(f1, [2 - 1 / np.tan(angle), 1, 1], atol=1e-12, rtol=0)  # where axis 2 crosses y = 1


def test_common_normal_counts_as_zero_only_what_is_below_tol():
    from robolib.kinematics import common_normal

    # a direction of length exactly tol is a direction
    a, alpha, *_ = common_normal([0, 0, 0], [0, 0, 0.5], [0, 2, 0], [1, 0, 0], tol=0.5)
    assert a == 2.0 and abs(alpha - np.pi / 2) < 1e-15
    # |z1 x z2| = 1 = tol is not below tol: right-angled axes are skew, not parallel ...
    a, alpha, f1, f2, x = common_normal([0, 0, 5], [0, 0, 1], [2, 0, 0], [0, 1, 0], tol=1.0)
    assert a == 2.0 and abs(alpha + np.pi / 2) < 1e-15 and f1.tolist() == [0, 0, 0] and x.tolist() == [1, 0, 0]
    # ... and, meeting, their normal is z1 x z2 rather than undefined
    a, alpha, f1, f2, x = common_normal([0, 0, 5], [0, 0, 1], [0, 0, 0], [0, 1, 0], tol=1.0)
    assert a == 0.0 and x.tolist() == [-1, 0, 0]
    # a distance of exactly tol is a distance: x is the normal itself, not z1 x z2 = (-1, 0, 0)
    a, alpha, f1, f2, x = common_normal([0, 0, 5], [0, 0, 1], [1, 0, 0], [0, 1, 0], tol=1.0)
    assert a == 1.0 and x.tolist() == [1, 0, 0]


def test_an_arm_without_a_name_says_so_in_its_repr():
    links = [Link(alpha=0.0, a=0.0, d=0.0), Link(alpha=0.0, a=1.0, d=0.0, joint="prismatic"), Link(alpha=0.0, a=1.0, d=0.0)]
    assert repr(SerialArm(links)) == "SerialArm(name='', joints='RPR')"


def test_draw_arm_and_drawing_smoke():
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from robolib.plotting import ArmDrawing, arm_skeleton, draw_arm

    arm = puma560()
    q = np.radians([10, -20, -30, 40, 50, 60])
    pts = arm_skeleton(arm, q)
    # base, the elbow's common-normal foot, {3}, the forearm's foot, and the coinciding {4}, {5}, {6}
    np.testing.assert_allclose(pts[-1], fk(arm, q)[:3, 3], atol=1e-15, rtol=0)
    ax = Figure().add_subplot(projection="3d")
    Ts = draw_arm(ax, arm, q, frames=True)
    assert Ts.shape == (6, 4, 4)
    drawing = ArmDrawing(ax, arm, q, frames="all", trace=5)
    for k in range(7):
        drawing.update(q + 0.1 * k)
    assert len(drawing.trace_pts) == 5


def test_the_views_and_the_live_explorers_smoke():
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets.kinematics import (
        ArmView,
        PlanarIKView,
        PumaIKView,
        fk_explorer,
        ik_explorer,
        is_planar,
        puma_ik_explorer,
    )

    planar, puma = planar_3link(0.1, 0.1, 0.05), puma560()
    assert is_planar(planar) and not is_planar(puma)
    for widget in (fk_explorer(planar), fk_explorer(puma), ik_explorer(planar), puma_ik_explorer(puma)):
        assert widget.children  # an HBox with the picture and the sliders
    # Moving a live slider redraws the picture.
    box = fk_explorer(planar)
    image, sliders = box.children[0], box.children[1].children[:3]
    before = image.value
    sliders[1].value = 10.0
    assert image.value != before
    view = ArmView(planar, np.radians([30, 40, 30])).enable_blit()
    assert view.png()[:4] == b"\x89PNG"
    T = view.update(np.radians([0, 0, 0]))
    np.testing.assert_allclose(T[:3, 3], [0.25, 0, 0], atol=1e-15, rtol=0)
    ik = PlanarIKView(planar)
    assert len(ik.update(0.1, 0.1, 0.0)) == 2 and ik.update(0.3, 0.0, 0.0) == [] and "out of reach" in ik.status.get_text()
    pv = PumaIKView(puma)
    assert pv.update(tf.transform(np.eye(3), [2.0, 0, 0])) == [] and "out of reach" in pv.status.get_text()
    with pytest.raises(ValueError, match="three-link planar"):
        PlanarIKView(puma)
    with pytest.raises(ValueError, match="PUMA"):
        PumaIKView(planar)


def test_random_configurations_refuses_a_fractional_count():
    from robolib.kinematics import random_configurations
    from robolib.models import planar_2link

    with pytest.raises(ValueError, match="whole number"):
        random_configurations(planar_2link(1, 1), 2.5)


def test_random_configurations_fill_each_range_and_default_to_minus_pi_to_pi():
    arm = SerialArm([Link(0, 1, 0, qlim=(0.5, 1.0)), Link(0, 1, 0), Link(0, 0, 0, joint="prismatic", qlim=(-0.2, 0.1))])
    Q = random_configurations(arm, 2000, seed=3)
    assert Q.shape == (2000, 3)
    for j, (lo, hi) in enumerate([(0.5, 1.0), (-np.pi, np.pi), (-0.2, 0.1)]):
        assert lo <= Q[:, j].min() < lo + 0.01 * (hi - lo) and hi - 0.01 * (hi - lo) < Q[:, j].max() < hi
        assert abs(Q[:, j].mean() - (lo + hi) / 2) < 0.05 * (hi - lo)  # uniform: the mean is the middle


def test_random_configurations_seed_and_count():
    arm = puma560()
    assert np.array_equal(random_configurations(arm, 4, seed=5), random_configurations(arm, 4, seed=5))
    assert not np.array_equal(random_configurations(arm, 4, seed=5), random_configurations(arm, 4, seed=6))
    assert np.array_equal(random_configurations(arm, 4), random_configurations(arm, 4, seed=0))  # the default seed
    assert random_configurations(arm, 1).shape == (1, 6) and random_configurations(arm, 2.0).shape == (2, 6)
    with pytest.raises(ValueError, match=r"^m must be >= 1, got 0"):
        random_configurations(arm, 0)
    with pytest.raises(ValueError, match=r"^m must be a whole number of configurations, got 2.5"):
        random_configurations(arm, 2.5)
    with pytest.raises(TypeError, match=r"^m must be a real number"):
        random_configurations(arm, "3")
    with pytest.raises(ValueError, match=r"^a prismatic joint without limits cannot be sampled uniformly; give it qlim$"):
        random_configurations(SerialArm([Link(0, 1, 0), Link(0, 0, 0, joint="prismatic")]), 3)


@settings(max_examples=50, deadline=None)
@given(angles, angles, angles)
def test_the_frame_assignment_example_table_places_the_tool_where_the_sketch_does(t1, t2, t3):
    """Chapter 3's worked frame assignment: the table read off common normals against the arm's geometry."""
    from robolib.figures.dh import offset_arm_geometry
    from robolib.kinematics import common_normal

    a2, L3, e = 0.35, 0.30, 0.10
    up, side = np.array([0.0, 0.0, 1.0]), np.array([0.0, -1.0, 0.0])
    a1, alpha1, *_ = common_normal([0, 0, 0], up, [0, 0, 0], side)            # axes 1 and 2 meet
    a2m, alpha2, foot2, foot3, _ = common_normal([0, 0, 0], side, [a2, -e, 0], side)  # parallel: through {1}
    assert (a1, a2m) == (0.0, pytest.approx(a2)) and np.isclose(alpha1, np.pi / 2, rtol=0) and alpha2 == 0.0
    arm = SerialArm([Link(0, 0, 0), Link(alpha1, a1, 0), Link(alpha2, a2m, 0)],
                    tool=tf.transform(np.eye(3), [L3, 0, e]))
    tip = offset_arm_geometry([t1, t2, t3], a2, L3, e)["tip"]
    assert np.allclose(fk(arm, [t1, t2, t3])[:3, 3], tip, atol=1e-12, rtol=0)
