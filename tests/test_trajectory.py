"""Tests of robolib.trajectory (Craig Chapter 7) against independent references.

The references: Craig's Example 7.1 and closed forms derived by hand; scipy's
``CubicSpline`` (the clamped spline) for the continuous-acceleration via
cubics; scipy's ``solve_ivp`` integrating the blends' piecewise-constant
acceleration for LSPB; scipy's ``Rotation`` for the orientation of Cartesian
lines; plain geometry for the PUMA 560's unreachable cylinder and its joint-1
limit; and the Jacobian (Chapter 5), not the inverse kinematics, for the joint
rates along a Cartesian path; a turn about one wrist axis at the wrist centre,
which moves that joint alone, for joint_path's limits and rate messages.
Every comparison states its absolute tolerance, with rtol = 0.
"""

import re

import numpy as np
import pytest
from arm_strategies import JOINT_LIMITS, on_limit
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline
from scipy.spatial.transform import Rotation

from robolib import control as ctl
from robolib import trajectory as tr
from robolib.kinematics import fk, wrap_to_limits
from robolib.models import puma560
from robolib.transforms import rotx, roty, rotz, transform
from robolib.velocity import jacobian

ARM = puma560()
D3 = 0.15005  # the PUMA 560's shoulder offset d3, m (Craig's 5.9 in)

value = st.floats(-3.0, 3.0, allow_nan=False)
duration = st.floats(0.2, 5.0, allow_nan=False)


def close(a, b, atol):
    return np.allclose(a, b, rtol=0, atol=atol)


# ----------------------------------------------------------------------------
# single polynomials (7.3-7.11; the quintic of Craig Sec. 7.3, "Higher-order polynomials")
# ----------------------------------------------------------------------------


def test_craig_example_7_1():
    """15 to 75 degrees in 3 s: a0 = 15, a1 = 0, a2 = 20, a3 = -4.44 as printed (deg units)."""
    path = tr.cubic(15.0, 75.0, 3.0)
    a = path.coeffs[:, 0]
    assert close(a, [15.0, 0.0, 20.0, -4.44], atol=5e-3)  # half a unit of the printed 2nd decimal
    assert close(a, [15.0, 0.0, 20.0, -40.0 / 9.0], atol=1e-12)  # by hand: a2 = 3 * 60 / 9, a3 = -2 * 60 / 27
    t = np.linspace(0.0, 3.0, 13)
    q, qd, qdd = path(t)
    assert close(q, 15 + 20 * t**2 - 40 / 9 * t**3, atol=1e-12)
    assert close(qd, 40 * t - 40 / 3 * t**2, atol=1e-12)
    assert close(qdd, 40 - 80 / 3 * t, atol=1e-12)


@settings(deadline=None)
@given(value, value, duration, value, value)
def test_cubic_meets_its_four_conditions(q0, qf, tf, v0, vf):
    q, qd, _ = tr.cubic(q0, qf, tf, qd0=v0, qdf=vf)(np.array([0.0, tf]))
    assert close(q, [q0, qf], atol=1e-9) and close(qd, [v0, vf], atol=1e-9)


@settings(deadline=None)
@given(value, value, duration, value, value, value, value)
def test_quintic_meets_its_six_conditions(q0, qf, tf, v0, vf, a0, af):
    q, qd, qdd = tr.quintic(q0, qf, tf, v0, vf, a0, af)(np.array([0.0, tf]))
    assert close(q, [q0, qf], atol=1e-9) and close(qd, [v0, vf], atol=1e-9) and close(qdd, [a0, af], atol=1e-8)


@pytest.mark.parametrize("make", [tr.cubic, tr.quintic])
def test_velocity_and_acceleration_are_the_derivatives_of_position(make):
    q0, qf, tf = np.array([0.2, -1.0]), np.array([1.5, 0.5]), 1.7
    traj = make(q0, qf, tf, qd0=[0.3, 0.0], qdf=[-0.2, 0.1])
    t, h = np.linspace(0.1, tf - 0.1, 9), 1e-5
    q, qd, qdd = traj(t)
    (qp, qdp, _), (qm, qdm, _) = traj(t + h), traj(t - h)
    assert close(qd, (qp - qm) / (2 * h), atol=1e-6)  # central differences: error ~ h^2 q''' ~ 1e-9
    assert close(qdd, (qdp - qdm) / (2 * h), atol=1e-5)


def test_trajectories_hold_their_end_state_outside_their_interval():
    traj = tr.quintic([0.0, 1.0], [2.0, -1.0], 2.0)
    q, qd, qdd = traj(np.array([-1.0, 0.0, 2.0, 3.0]))
    assert close(q[0], [0.0, 1.0], atol=0) and close(q[3], [2.0, -1.0], atol=1e-12)
    assert close(qd[[0, 3]], 0, atol=1e-12) and close(qdd[[0, 3]], 0, atol=0)
    q, qd, _ = tr.cubic(0.0, 1.0, 1.0, qdf=2.0)(3.0)  # carries on at its final velocity
    assert close([q, qd], [5.0, 2.0], atol=1e-12)


def test_a_single_joint_gives_one_value_per_time():
    q, qd, qdd = tr.cubic(0.0, 1.0, 1.0)(np.linspace(0, 1, 5))
    assert q.shape == qd.shape == qdd.shape == (5,)
    q, _, _ = tr.cubic([0.0], [1.0], 1.0)(np.linspace(0, 1, 5))
    assert q.shape == (5, 1)


def test_robolib_control_keeps_the_old_names_for_the_same_functions():
    assert ctl.cubic_trajectory is tr.cubic and ctl.quintic_trajectory is tr.quintic
    assert ctl.Trajectory is tr.Trajectory and tr.cubic_trajectory is tr.cubic


def test_the_quintic_peaks_are_the_known_fractions_of_the_mean_speed():
    """Rest to rest in T over h: cubic peak speed 1.5 h / T and acceleration 6 h / T^2; quintic 1.875 and 10 / sqrt(3)."""
    t = np.linspace(0.0, 2.0, 400_001)
    _, vc, ac = tr.cubic(1.0, 4.0, 2.0)(t)
    _, vq, aq = tr.quintic(1.0, 4.0, 2.0)(t)
    assert close([vc.max(), np.abs(ac).max()], [1.5 * 3 / 2, 6 * 3 / 4], atol=1e-9)
    assert close([vq.max(), np.abs(aq).max()], [1.875 * 3 / 2, 10 / np.sqrt(3) * 3 / 4], atol=1e-8)


# ----------------------------------------------------------------------------
# cubics through via points
# ----------------------------------------------------------------------------


@st.composite
def via_paths(draw, k_min=2, k_max=7):
    k = draw(st.integers(k_min, k_max))
    n = draw(st.integers(1, 3))
    gaps = draw(st.lists(st.floats(0.2, 2.0), min_size=k - 1, max_size=k - 1))
    t0 = draw(st.floats(-1.0, 1.0))
    times = t0 + np.concatenate([[0.0], np.cumsum(gaps)])
    points = np.array(draw(st.lists(st.lists(value, min_size=n, max_size=n), min_size=k, max_size=k)))
    return points, times


@settings(deadline=None, max_examples=60)
@given(via_paths())
def test_continuous_via_cubics_are_scipys_clamped_spline(path):
    points, times = path
    ours = tr.cubic_via(points, times, "continuous")
    ref = CubicSpline(times, points, bc_type="clamped")  # zero end velocities
    t = np.linspace(times[0], times[-1], 157)
    q, qd, qdd = ours(t)
    scale = 1 + np.abs(points).max() / np.diff(times).min() ** 2
    assert close(q, ref(t), atol=1e-9 * scale)
    assert close(qd, ref(t, 1), atol=1e-8 * scale)
    assert close(qdd, ref(t, 2), atol=1e-7 * scale)


def _craigs_rule(points, times):
    """Craig's heuristic written out point by point: 0 where the slope changes sign, else the mean slope."""
    k, n = points.shape
    v = np.zeros((k, n))
    for i in range(1, k - 1):
        for j in range(n):
            before = (points[i, j] - points[i - 1, j]) / (times[i] - times[i - 1])
            after = (points[i + 1, j] - points[i, j]) / (times[i + 1] - times[i])
            v[i, j] = (before + after) / 2 if before * after > 0 else 0.0
    return v


@settings(deadline=None, max_examples=60)
@given(via_paths(k_min=3))
def test_heuristic_velocities_follow_craigs_rule(path):
    points, times = path
    ours = tr.cubic_via(points, times)
    expected = _craigs_rule(points, times)
    assert close(ours.info["velocities"], expected, atol=1e-12)
    _, qd, _ = ours(times)
    assert close(qd, expected, atol=1e-9)


@settings(deadline=None, max_examples=60)
@given(via_paths(k_min=3), st.sampled_from(["heuristic", "continuous", "given"]))
def test_via_cubics_pass_through_every_point_with_continuous_velocity(path, how):
    points, times = path
    velocities = np.linspace(-1, 1, points.size).reshape(points.shape) if how == "given" else how
    traj = tr.cubic_via(points, times, velocities)
    q, qd, qdd = traj(times)
    assert close(q, points, atol=1e-9)
    if how == "given":
        assert close(qd, velocities, atol=1e-9)
    eps = 1e-9
    left, right = traj(times[1:-1] - eps), traj(times[1:-1] + eps)
    assert close(left[0], right[0], atol=1e-6) and close(left[1], right[1], atol=1e-5)
    if how == "continuous":  # the acceleration, too, is continuous: q''' is at most ~1e4 here
        assert close(left[2], right[2], atol=1e-3)


def test_heuristic_via_cubics_jump_in_acceleration_and_continuous_ones_do_not():
    points, times = [0.0, 40.0, 20.0, 60.0], [0.0, 1.0, 2.0, 3.0]
    jumps = {}
    for how in ("heuristic", "continuous"):
        traj = tr.cubic_via(points, times, how)
        _, _, before = traj(np.array([1.0 - 1e-9]))
        _, _, after = traj(np.array([1.0]))
        jumps[how] = abs(after[0] - before[0])
    # heuristic: v = 0 at both via points; segment 0 ends with -6 * 40 = -240, segment 1 starts with 6 * (-20) = -120
    assert close(jumps["heuristic"], 120.0, atol=1e-5) and jumps["continuous"] < 1e-5


def test_one_via_point_with_continuous_acceleration_by_hand():
    """Two segments of durations 1 and 2 s: 2 (1 + 1/2) v = 3 (40 / 1 + (-30) / 4) gives v = 32.5."""
    traj = tr.cubic_via([0.0, 40.0, 10.0], [0.0, 1.0, 3.0], "continuous")
    assert close(traj.info["velocities"][:, 0], [0.0, 32.5, 0.0], atol=1e-12)


# ----------------------------------------------------------------------------
# linear segments with parabolic blends
# ----------------------------------------------------------------------------


def _integrate_blends(q0, h, tf, acc, t_eval):
    """solve_ivp over the three pieces of the acceleration profile +a, 0, -a, chained; tb from numpy's roots."""
    s = np.sign(h)
    roots = np.roots([acc, -acc * tf, abs(h)]).real  # acc tb^2 - acc tf tb + |h| = 0 (7.21)
    tb = roots.min()
    pieces = [(0.0, tb, s * acc), (tb, tf - tb, 0.0), (tf - tb, tf, -s * acc)]
    y, out = np.array([q0, 0.0]), []
    for i, (a, b, accel) in enumerate(pieces):
        last = i == len(pieces) - 1
        inside = t_eval[(t_eval >= a) & ((t_eval <= b) if last else (t_eval < b))]
        if b > a:
            sol = solve_ivp(lambda _, z, c=accel: [z[1], c], (a, b), y, t_eval=np.unique(np.r_[inside, b]),
                            rtol=1e-12, atol=1e-12)
            out.append(sol.y[:, : len(inside)])
            y = sol.y[:, -1]
    return tb, np.concatenate(out, axis=1)


@settings(deadline=None, max_examples=40)
@given(value, value, duration, st.floats(1.05, 20.0))  # at factor 1 the root is double and np.roots loses half its digits
def test_lspb_is_the_double_integral_of_its_blend_accelerations(q0, qf, tf, factor):
    assume(abs(qf - q0) > 1e-3)
    acc = factor * 4 * abs(qf - q0) / tf**2
    path = tr.lspb(q0, qf, tf, acc)
    t = np.linspace(0.0, tf, 101)
    tb, (q_ref, qd_ref) = _integrate_blends(q0, qf - q0, tf, acc, t)
    assert close(path.info["tb"], tb, atol=1e-9)
    q, qd, _ = path(t[: q_ref.size])
    assert close(q, q_ref, atol=1e-8) and close(qd, qd_ref, atol=1e-8)
    q_end, qd_end, _ = path(tf)
    assert close([q_end, qd_end], [qf, 0.0], atol=1e-9)


@settings(deadline=None, max_examples=40)
@given(value, value, duration, st.floats(1.0, 20.0))
def test_lspb_position_and_velocity_are_continuous_at_the_blend_times(q0, qf, tf, factor):
    acc = factor * max(4 * abs(qf - q0) / tf**2, 1e-3)
    path = tr.lspb(q0, qf, tf, acc)
    tb = float(path.info["tb"][0])
    eps = 1e-9
    for tk in (tb, tf - tb):
        (ql, vl, _), (qr, vr, _) = path(tk - eps), path(tk + eps)
        assert abs(ql - qr) < 1e-6 and abs(vl - vr) < acc * 3 * eps + 1e-9


def test_lspb_at_its_least_acceleration_is_a_triangle_of_velocity():
    path = tr.lspb(15.0, 75.0, 3.0, 4 * 60 / 9)  # eq. 7.23 with equality: the blends meet at tf / 2
    assert close(path.info["tb"], 1.5, atol=1e-6)
    _, qd, _ = path(1.5)
    assert close(qd, 2 * 60 / 3.0, atol=1e-5)  # twice the mean speed


@pytest.mark.parametrize("acc, least", [(20.0, "26.6667"), (26.6, "26.6667")])
def test_lspb_names_the_least_acceptable_acceleration(acc, least):
    with pytest.raises(ValueError, match=rf"acc >= 4 \|qf - q0\| / tf\^2 = {least}"):
        tr.lspb(15.0, 75.0, 3.0, acc)


def test_lspb_of_several_joints_is_each_joints_own_lspb():
    q0, qf, acc = np.array([0.0, 1.0, -0.5]), np.array([1.0, 1.0, 2.0]), np.array([5.0, 3.0, 12.0])
    both = tr.lspb(q0, qf, 1.5, acc)
    t = np.linspace(-0.2, 1.7, 77)
    q, qd, qdd = both(t)
    for j in range(3):
        qj, qdj, qddj = tr.lspb(q0[j], qf[j], 1.5, acc[j])(t)
        assert close(q[:, j], qj, atol=0) and close(qd[:, j], qdj, atol=0) and close(qdd[:, j], qddj, atol=0)


@st.composite
def lspb_via_paths(draw):
    k = draw(st.integers(3, 6))
    gaps = draw(st.lists(st.floats(0.5, 2.0), min_size=k - 1, max_size=k - 1))
    times = np.concatenate([[0.0], np.cumsum(gaps)])
    points = np.array(draw(st.lists(value, min_size=k, max_size=k)))
    return points, times


@settings(deadline=None, max_examples=60)
@given(lspb_via_paths(), st.floats(20.0, 200.0))
def test_lspb_via_starts_and_ends_at_rest_on_its_lines_with_continuous_velocity(path, acc):
    points, times = path
    try:
        traj = tr.lspb_via(points, times, acc)
    except ValueError:
        assume(False)
    q, qd, _ = traj(times[[0, -1]])
    assert close(q, points[[0, -1]], atol=1e-9) and close(qd, 0.0, atol=1e-9)
    breaks = traj.breaks[1:-1, 0]
    eps = 1e-9
    (ql, vl, _), (qr, vr, _) = traj(breaks - eps), traj(breaks + eps)
    assert close(ql, qr, atol=1e-6) and close(vl, vr, atol=acc * 3 * eps + 1e-9)
    mids = (traj.breaks[:-1, 0] + traj.breaks[1:, 0]) / 2
    longer = np.diff(traj.breaks[:, 0]) > 1e-6
    _, _, a_mid = traj(mids[longer])
    blend_or_line = np.isclose(np.abs(a_mid), 0.0, rtol=0, atol=1e-9) | np.isclose(np.abs(a_mid), acc, rtol=0, atol=1e-9)
    assert blend_or_line.all()  # every piece coasts or accelerates at the blend acceleration, nothing else
    # the interior lines are the straight lines through the via points (Craig's v_jk = (q_k - q_j) / t_djk)
    k = len(times)
    for seg in range(1, k - 2):
        tm = (traj.breaks[2 * seg + 1, 0] + traj.breaks[2 * seg + 2, 0]) / 2
        qm, vm, _ = traj(tm)
        slope = (points[seg + 1] - points[seg]) / (times[seg + 1] - times[seg])
        assert close([qm, vm], [points[seg] + slope * (tm - times[seg]), slope], atol=1e-9)


def test_lspb_via_is_the_double_integral_of_its_acceleration():
    traj = tr.lspb_via([0.0, 1.0, 0.2, 0.9, 0.5], [0.0, 1.0, 2.5, 3.0, 4.0], 30.0)
    t = np.linspace(0.0, 4.0, 400_001)
    q, qd, qdd = traj(t)
    dt = t[1] - t[0]
    v = np.concatenate([[0.0], np.cumsum((qdd[1:] + qdd[:-1]) / 2) * dt])
    x = np.concatenate([[0.0], np.cumsum((v[1:] + v[:-1]) / 2) * dt])
    assert close(v, qd, atol=5e-4) and close(x, q, atol=5e-4)  # trapezoids across the jumps: error ~ acc dt


def test_lspb_via_through_two_points_is_lspb():
    a, b = tr.lspb_via([0.2, 1.4], [1.0, 3.0], 4.0), tr.lspb(0.2, 1.4, 2.0, 4.0)
    t = np.linspace(0, 2, 21)
    assert all(close(x, y, atol=1e-12) for x, y in zip(a(t + 1.0), b(t)))


def test_lspb_via_names_a_segment_whose_blends_overlap():
    with pytest.raises(ValueError, match="segment 1 -> 2"):
        tr.lspb_via([0.0, 1.0, -1.0, 0.0], [0.0, 1.0, 1.2, 3.0], 20.0)
    with pytest.raises(ValueError, match="first point is too small"):
        tr.lspb_via([0.0, 10.0, 0.0], [0.0, 1.0, 2.0], 5.0)


def test_lspb_via_names_the_points_of_an_end_blend_that_cannot_reach_its_line():
    # Craig numbers the points 1 ... n: the first blend needs 2 |q_2 - q_1| / t_d12^2, the last 2 |q_n - q_{n-1}| / ...
    with pytest.raises(ValueError, match=r"first point is too small.* 2 \|q_2 - q_1\| / t_d12\^2 = 20$"):
        tr.lspb_via([0.0, 10.0, 10.5], [0.0, 1.0, 3.0], 5.0)
    with pytest.raises(ValueError, match=r"last point is too small.* 2 \|q_4 - q_3\| / t_d34\^2 = 16$"):
        tr.lspb_via([0.0, 1.0, 0.5, 8.5], [0.0, 2.0, 3.0, 4.0], [5.0, 5.0, 5.0, 8.0])


# ----------------------------------------------------------------------------
# Cartesian straight lines
# ----------------------------------------------------------------------------


@settings(deadline=None, max_examples=60)
@given(st.integers(0, 10_000), st.integers(2, 30))
def test_cartesian_line_is_straight_and_turns_about_one_axis(seed, n):
    rng = np.random.default_rng(seed)
    r0, r1 = Rotation.random(2, random_state=seed)
    rel = (r0.inv() * r1).as_rotvec()
    assume(np.linalg.norm(rel) < np.pi - 1e-6)  # at a half turn either direction is the shorter one
    p0, p1 = rng.uniform(-1, 1, 3), rng.uniform(-1, 1, 3)
    Ts = tr.cartesian_line(transform(r0.as_matrix(), p0), transform(r1.as_matrix(), p1), n)
    s = np.linspace(0, 1, n)
    assert close(Ts[:, :3, 3], p0 + s[:, None] * (p1 - p0), atol=1e-12)  # on the segment, evenly spaced
    turned = (r0.inv() * Rotation.from_matrix(Ts[:, :3, :3])).as_rotvec()  # R0^T R(s) as a rotation vector
    assert close(turned, s[:, None] * rel, atol=1e-9)  # one fixed axis, the angle growing evenly
    assert close(Ts[:, 3], [0, 0, 0, 1], atol=0)
    assert close(Ts[-1], transform(r1.as_matrix(), p1), atol=1e-12)


def test_cartesian_interpolate_follows_any_timing():
    s = tr.lspb(0.0, 1.0, 2.0, 2.0)(np.linspace(0, 2, 9))[0]
    Ts = tr.cartesian_interpolate(np.eye(4), transform(rotx(1.0), [0.0, 0.0, 2.0]), s)
    assert close(Ts[:, 2, 3], 2 * s, atol=1e-12)
    assert close(np.arctan2(Ts[:, 2, 1], Ts[:, 1, 1]), s, atol=1e-12)


# ----------------------------------------------------------------------------
# the geometric problems of Cartesian paths (Craig Sec. 7.5) on the PUMA 560
# ----------------------------------------------------------------------------


def _line(p0, p1, R, m):
    return tr.cartesian_line(transform(R, p0), transform(R, p1), m)


def test_type_1_the_points_out_of_reach_are_those_inside_the_shoulder_cylinder():
    """The wrist centre cannot come closer than d3 to z0 (eq. 4.64 needs px^2 + py^2 >= d3^2)."""
    Ts = _line([0.5, 0.05, 0.3], [-0.5, 0.05, 0.3], rotx(np.pi), 201)
    path = tr.joint_path(ARM, Ts)
    r2 = Ts[:, 0, 3] ** 2 + Ts[:, 1, 3] ** 2
    clear = np.abs(r2 - D3**2) > 1e-9
    assert np.array_equal(path.reachable[clear], r2[clear] >= D3**2)
    assert (~path.reachable).sum() > 20 and "unreachable" in path.kinds()
    first = path.problems[[p.kind for p in path.problems].index("unreachable")]
    assert first.index <= int(np.argmin(path.reachable))
    assert not np.isnan(path.q[: path.followed]).any() and np.isnan(path.q[path.followed:]).all()


def _near_singular(offset, m=301, duration=1.5):
    """A 0.3 m line at 0.2 m/s passing ``offset`` above the wrist singularity at theta = (0, -90, 0, 0, 0, 0) deg."""
    T_s = fk(ARM, np.radians([0, -90, 0, 0, 0, 0]))
    mid = T_s[:3, 3] + [0.0, 0.0, offset]
    Ts = _line(mid - [0, 0.15, 0], mid + [0, 0.15, 0], T_s[:3, :3], m)
    return Ts, np.linspace(0.0, duration, m)


def test_type_2_the_followed_joint_path_reproduces_the_poses_at_the_jacobians_rates():
    Ts, t = _near_singular(0.04)
    path = tr.joint_path(ARM, Ts, t=t)
    assert path.followed == len(t)
    assert close(fk(ARM, path.q), Ts, atol=1e-9)
    nu = np.array([0.0, 0.2, 0.0, 0.0, 0.0, 0.0])  # the wrist moves along y0 at 0.2 m/s, without turning
    exact = np.array([np.linalg.solve(jacobian(ARM, q), nu) for q in path.q[1:-1]])
    # central differences in a 1 mm grid; joint 4's rate changes fastest (its third derivative ~ 1e5 rad/s^3)
    assert close(path.qd[1:-1], exact, atol=0.02 * np.abs(exact).max())


@pytest.mark.parametrize("offset", [0.04, 0.02, 0.01])
def test_type_2_the_wrist_rates_grow_as_speed_over_distance(offset):
    Ts, t = _near_singular(offset)
    path = tr.joint_path(ARM, Ts, t=t)
    peak = np.abs(path.qd).max(axis=0)
    assert int(np.argmax(peak)) in (3, 5)  # joint 4 or 6, which line up at theta5 = 0
    assert abs(peak[3] - 0.2 / offset) < 0.1 * (0.2 / offset)
    assert path.kinds() == ["joint rate"]


def test_type_2_far_enough_from_the_singularity_there_is_no_problem():
    Ts, t = _near_singular(0.1)
    path = tr.joint_path(ARM, Ts, t=t)
    assert path.feasible and np.abs(path.qd).max() < np.pi


def test_type_3_start_and_goal_reachable_only_in_different_solutions():
    """Behind the arm with the tool along x0: the start only with the shoulder of theta1 = base - atan2(d3, rho)."""
    Ts = _line([-0.35, 0.45, 0.2], [-0.35, -0.3, 0.2], roty(np.pi / 2), 101)
    path = tr.joint_path(ARM, Ts)
    assert path.admissible.all() and path.kinds() == ["solution"]
    for i, shoulder in ((0, 0), (-1, 1)):  # candidate k = 4 * shoulder + 2 * elbow + flip
        _, fits = wrap_to_limits(ARM, path.candidates[i])
        assert set(np.flatnonzero(fits & path.ok[i]) // 4) == {shoulder}
    px, py = Ts[:, 0, 3], Ts[:, 1, 3]
    base = np.unwrap(np.arctan2(py, px))
    theta1 = base - np.arctan2(D3, np.sqrt(px**2 + py**2 - D3**2))  # the start's shoulder, followed continuously
    first_out = int(np.argmax(np.degrees(theta1) > 160.0))  # joint 1's limit is 160 deg
    assert 0 < first_out < len(px) - 1
    assert path.problems[0].index == first_out and "joint 1" in path.problems[0].message
    assert close(path.q[: path.followed, 0], theta1[: path.followed], atol=1e-9)


def test_joint_path_with_a_start_configuration_that_is_not_the_start_pose_is_refused():
    Ts, t = _near_singular(0.1)
    with pytest.raises(ValueError, match="q_start must reproduce Ts"):
        tr.joint_path(ARM, Ts, q_start=np.zeros(6))


# ----------------------------------------------------------------------------
# the answers of the chapter's exercises
# ----------------------------------------------------------------------------


def test_chapter_7_answers_are_registered_and_right(capsys):
    import robolib.answers.ch07  # noqa: F401  (registers the chapter with robolib.answers)
    from robolib.answers import expected, labels
    from robolib.checks import self_check

    assert labels("ch07") == list(robolib.answers.ch07.ANSWERS)
    by_hand = {
        "ex-ch07-cubic-peaks": [1.5 * 60 / 2, 6 * 60 / 4],
        "ex-ch07-lspb-blend": [2 / 2 - np.sqrt(80**2 * 4 - 4 * 80 * 60) / (2 * 80), 80 * 0.5],
        "ex-ch07-via-velocity": 32.5,
        "ex-ch07-quintic-ratios": [1.875 / 1.5, 10 / np.sqrt(3) / 6],
        "ex-ch07-singular-distance": 0.2 / 3.0,
    }
    for label, value in by_hand.items():
        assert close(expected(label)[0], value, atol=1e-9), label
        assert self_check(label, value)


# ----------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call, exc, says",
    [
        (lambda: tr.cubic([0, 1], [1, 2, 3], 1), ValueError, "qf must have the shape of q0"),
        (lambda: tr.cubic(0, 1, 0), ValueError, "tf must be > 0"),
        (lambda: tr.quintic("0", 1, 1), TypeError, "q0 must be numeric"),
        (lambda: tr.quintic(0, 1, 1, qdd0=float("nan")), ValueError, "qdd0 must be finite"),
        (lambda: tr.cubic([[0, 1]], [1, 2], 1), ValueError, "q0 must be a number or a vector"),
        (lambda: tr.cubic_via([0.0], [0.0]), ValueError, "at least 2 points"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1]), ValueError, r"times must have shape \(3,\)"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 1]), ValueError, "times must increase strictly"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 2], "smooth"), ValueError, "velocities must be 'heuristic'"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 2], [0, 1]), ValueError, "velocities must have the shape of points"),
        (lambda: tr.cubic_via(np.zeros((2, 2, 2)), [0, 1]), ValueError, "points must have shape"),
        (lambda: tr.lspb(0, 1, 1, 0), ValueError, "acc must be > 0"),
        (lambda: tr.lspb(0, 1, 1, -5), ValueError, "acc must be > 0"),
        (lambda: tr.lspb([0, 0], [1, 1], 1, [5, 5, 5]), ValueError, "acc must be a number or broadcast"),
        (lambda: tr.lspb([0, 0], [1, 3], 1, [5, 5]), ValueError, r"for joint 2 \(acc\[1\]\)"),
        (lambda: tr.lspb_via([0, 1], [0, 1], [5, 6]), ValueError, "the same at both ends"),
        (lambda: tr.cartesian_line(np.eye(4), np.eye(4), 1), ValueError, "n must be >= 2"),
        (lambda: tr.cartesian_line(np.eye(4), np.eye(4), 2.0), TypeError, "n must be an integer"),
        (lambda: tr.cartesian_line(np.eye(3), np.eye(4), 5), ValueError, r"T0 must have shape \(4, 4\)"),
        (lambda: tr.cartesian_interpolate(np.eye(4), np.eye(4), [0.5, 1.5]), ValueError, r"s must lie in \[0, 1\]"),
        (lambda: tr.joint_path(ARM, np.eye(4)[None]), ValueError, "at least 2 poses"),
        (lambda: tr.joint_path("puma", np.stack([np.eye(4)] * 2)), TypeError, "arm must be a SerialArm"),
        (lambda: tr.joint_path(ARM, _near_singular(0.1)[0], t=[0.0, 1.0]), ValueError, r"t must have shape \(301,\)"),
        (lambda: tr.joint_path(ARM, _near_singular(0.1)[0], max_rate=0), ValueError, "max_rate must be > 0"),
    ],
)
def test_bad_input_is_rejected_with_a_message_naming_the_argument(call, exc, says):
    with pytest.raises(exc, match=says):
        call()


def test_a_path_whose_start_is_out_of_reach_is_refused():
    Ts = _line([0.0, 0.0, 0.3], [0.5, 0.0, 0.3], rotx(np.pi), 11)
    with pytest.raises(ValueError, match="no solution within the joint limits"):
        tr.joint_path(ARM, Ts)


# ----------------------------------------------------------------------------
# the Trajectory object: what it keeps, names and returns
# ----------------------------------------------------------------------------


def test_a_trajectory_keeps_float_coefficients_and_breaks_its_kind_and_its_info():
    ramp = tr.Trajectory([[0], [1]], 2, False, "ramp", info={"made by": "hand"})
    assert ramp.coeffs.dtype == np.float64 and ramp.kind == "ramp" and ramp.info == {"made by": "hand"}
    tri = tr.Trajectory.piecewise([0, 1, 2], [[[0], [1]], [[1], [-1]]], False, "triangle", info={"peak": 1})
    assert tri.coeffs.dtype == np.float64 and tri.breaks.dtype == np.float64
    assert tri.kind == "triangle" and tri.info == {"peak": 1}
    assert repr(tri) == "Trajectory(triangle, tf=2, joints=1, pieces=2)"
    q, qd, _ = tri(np.array([0.5, 1.5]))
    assert close(q[:, 0], [0.5, 0.5], atol=1e-15) and close(qd[:, 0], [1.0, -1.0], atol=0)


def test_each_maker_names_its_kind():
    kinds = {
        "cubic": tr.cubic(0.0, 1.0, 1.0),
        "quintic": tr.quintic(0.0, 1.0, 1.0),
        "cubic via points (heuristic)": tr.cubic_via([0.0, 1.0, 0.5], [0.0, 1.0, 2.0]),
        "cubic via points (continuous)": tr.cubic_via([0.0, 1.0, 0.5], [0.0, 1.0, 2.0], "continuous"),
        "cubic via points (given velocities)": tr.cubic_via([0.0, 1.0, 0.5], [0.0, 1.0, 2.0], [0.0, 0.5, 0.0]),
        "lspb": tr.lspb(0.0, 1.0, 1.0, 10.0),
        "lspb via points": tr.lspb_via([0.0, 1.0, 0.0], [0.0, 1.0, 2.0], 20.0),
    }
    for kind, traj in kinds.items():
        assert traj.kind == kind and repr(traj).startswith(f"Trajectory({kind}, ")
    assert tr.lspb_via([0.2, 1.4], [1.0, 3.0], 4.0).kind == "lspb"  # two points: one lspb, shifted in time
    assert repr(tr.cubic(15.0, 75.0, 3.0)) == "Trajectory(cubic, tf=3, joints=1)"  # one piece: no count
    assert repr(tr.lspb([0.0, 1.0], 2.0, 3.0, 10.0)) == "Trajectory(lspb, tf=3, joints=2, pieces=3)"


def test_outside_its_interval_the_acceleration_is_zero_even_where_the_ends_accelerate():
    """The rest-to-rest cubic 0 -> 1 in 2 s accelerates with 6 h / T^2 = 1.5 at 0 and -1.5 at 2 (eq. 7.6)."""
    _, _, qdd = tr.cubic(0.0, 1.0, 2.0)(np.array([-1.0, 0.0, 2.0, 3.0]))
    assert close(qdd, [0.0, 1.5, -1.5, 0.0], atol=1e-12)


def test_at_a_break_of_its_own_each_joint_uses_the_later_piece():
    """Two joints with different blend times: at t = tb exactly the joint coasts, at tf - tb it slows down."""
    q0, qf, tf, acc = np.array([0.0, 1.0]), np.array([1.0, -1.0]), 2.0, np.array([4.0, 10.0])
    path = tr.lspb(q0, qf, tf, acc)
    tb = tf / 2 - np.sqrt(acc**2 * tf**2 - 4 * acc * np.abs(qf - q0)) / (2 * acc)  # eq. 7.22
    assert tb[0] != tb[1]
    for j in range(2):
        _, qd, qdd = path(np.array([path.breaks[1, j], path.breaks[2, j]]))
        sign = np.sign(qf[j] - q0[j])
        assert qdd[0, j] == 0.0 and qdd[1, j] == -sign * acc[j]
        assert close(qd[:, j], sign * acc[j] * tb[j], atol=1e-12)


# ----------------------------------------------------------------------------
# more of the via points and blends, by hand
# ----------------------------------------------------------------------------


def test_a_single_joint_through_via_points_with_given_velocities():
    points, times, vel = [0.0, 1.0, 0.5, 2.0], [0.0, 1.0, 3.0, 4.0], [0.5, -1.0, 2.0, 0.0]
    traj = tr.cubic_via(points, times, vel)
    q, qd, _ = traj(np.array(times))
    assert q.shape == qd.shape == (4,)
    assert close(q, points, atol=1e-12) and close(qd, vel, atol=1e-12)
    assert close(traj.info["velocities"][:, 0], vel, atol=0) and traj.info["velocities"].shape == (4, 1)
    assert close(traj.info["points"][:, 0], points, atol=0) and close(traj.info["times"], times, atol=0)
    q, _, _ = tr.cubic_via(points, times)(np.linspace(0.0, 4.0, 7))
    assert q.shape == (7,)


def test_lspb_reports_its_line_velocity_signed_acceleration_and_least_acceleration():
    q0, qf, tf, acc = np.array([0.0, 1.0]), np.array([1.0, -1.0]), 2.0, np.array([4.0, 10.0])
    path = tr.lspb(q0, qf, tf, acc)
    h = qf - q0
    tb = tf / 2 - np.sqrt(acc**2 * tf**2 - 4 * acc * np.abs(h)) / (2 * acc)  # eq. 7.22
    assert close(path.info["tb"], tb, atol=1e-12)
    assert close(path.info["velocity"], np.sign(h) * acc * tb, atol=1e-12)  # the blend's final velocity
    assert close(path.info["acc"], [4.0, -10.0], atol=0)
    assert close(path.info["min_acc"], 4 * np.abs(h) / tf**2, atol=1e-12)  # eq. 7.23: [1, 2]


def test_lspb_accepts_the_least_acceleration_within_its_documented_slack():
    least = 4.0 * 60.0 / 3.0**2  # eq. 7.23 for Example 7.1's move
    path = tr.lspb(15.0, 75.0, 3.0, (1.0 - tr.ACC_TOL) * least)
    assert close(path.info["tb"], 1.5, atol=1e-5)  # the blends meet in the middle
    q, qd, _ = path(np.array([0.0, 3.0]))
    assert close(q, [15.0, 75.0], atol=1e-9) and close(qd, 0.0, atol=1e-9)


def test_lspb_via_by_craigs_formulas():
    """Four points, eq. 7.24-7.26 worked out: the end blends inside their segments, the interior ones centred."""
    q, T, a = np.array([0.0, 2.0, 3.0, 1.0]), np.array([0.0, 2.0, 3.0, 5.0]), 10.0
    path = tr.lspb_via(q, T, a)
    t1 = 2.0 - np.sqrt(2.0**2 - 2 * 2.0 / a)  # first blend: t_d12 - sqrt(t_d12^2 - 2 (q_2 - q_1) / acc_1)
    t4 = 2.0 - np.sqrt(2.0**2 - 2 * 2.0 / a)  # last blend, mirrored: |q_4 - q_3| = 2 in t_d34 = 2 s
    v12, v23, v34 = 2.0 / (2.0 - t1 / 2), 1.0, -2.0 / (2.0 - t4 / 2)
    t2, t3 = abs(v23 - v12) / a, abs(v34 - v23) / a
    lines = [2.0 - t1 - t2 / 2, 1.0 - t2 / 2 - t3 / 2, 2.0 - t4 - t3 / 2]
    assert close(path.info["blend_times"][:, 0], [t1, t2, t3, t4], atol=1e-12)
    assert close(path.info["velocities"][:, 0], [v12, v23, v34], atol=1e-12)
    assert close(path.info["linear_times"][:, 0], lines, atol=1e-12)
    assert close(path.info["acc"][:, 0], [a, -a, -a, a], atol=0)  # SGN(v_kl - v_jk); the last against the motion
    assert close(sum(lines) + t1 + t2 + t3 + t4, T[-1] - T[0], atol=1e-12)
    assert close(path.info["points"][:, 0], q, atol=0) and close(path.info["times"], T, atol=0)
    _, _, qdd = path(np.array([1.0, 2.5, 3.5]))  # on lines 1, 2 and 3, where nothing accelerates
    assert close(qdd, 0.0, atol=0)


def test_lspb_via_with_no_time_on_its_lines_is_bang_bang():
    """acc = 20 from rest: 10 rad in the first second exactly (t_1 = t_d12), then back to rest at 20 rad."""
    path = tr.lspb_via([0.0, 10.0, 20.0], [0.0, 1.0, 2.0], 20.0)
    assert close(path.info["blend_times"][:, 0], [1.0, 0.0, 1.0], atol=0)
    assert close(path.info["linear_times"], 0.0, atol=0)
    q, qd, _ = path(np.array([0.0, 0.5, 1.0, 2.0]))
    assert close(q, [0.0, 2.5, 10.0, 20.0], atol=1e-12) and close(qd, [0.0, 10.0, 20.0, 0.0], atol=1e-12)


def test_lspb_via_through_two_points_reports_lspbs_blend_time():
    path = tr.lspb_via([0.2, 1.4], [1.0, 3.0], 4.0)
    assert close(path.info["tb"], 1.0 - np.sqrt(16.0 * 4 - 4 * 4.0 * 1.2) / 8.0, atol=1e-12)  # eq. 7.22


# ----------------------------------------------------------------------------
# the messages that name an argument, a joint, a point or a segment
# ----------------------------------------------------------------------------


_NEAR = _near_singular(0.1, m=5)[0]


@pytest.mark.parametrize(
    "call, exc, says",
    [
        (lambda: tr.cubic(0, 1, 1)("now"), TypeError, "^t must be numeric"),
        (lambda: tr.cubic(0, 1, 1)(np.nan), ValueError, "^t must be finite"),
        (lambda: tr.cubic(np.nan, 1, 1), ValueError, "^q0 must be finite"),
        (lambda: tr.cubic(0, "one", 1), TypeError, "^qf must be numeric"),
        (lambda: tr.cubic([0, 0], ["a", "b"], 1), TypeError, "^qf must be numeric"),
        (lambda: tr.cubic([[0, 1]], [1, 2], 1), ValueError, r"q0 must be a number or a vector .* got shape \(1, 2\)"),
        (lambda: tr.cubic(0, 1, 1, qd0=np.nan), ValueError, "^qd0 must be finite"),
        (lambda: tr.cubic(0, 1, 1, qdf=np.nan), ValueError, "^qdf must be finite"),
        (lambda: tr.quintic(0, 1, 1, qd0=np.nan), ValueError, "^qd0 must be finite"),
        (lambda: tr.quintic(0, 1, 1, qdf=np.nan), ValueError, "^qdf must be finite"),
        (lambda: tr.quintic(0, 1, 1, qddf=np.nan), ValueError, "^qddf must be finite"),
        (lambda: tr.cubic_via("ab", [0, 1]), TypeError, "^points must be numeric"),
        (lambda: tr.cubic_via([0, np.nan], [0, 1]), ValueError, "^points must be finite"),
        (lambda: tr.cubic_via([0.0], [0.0]), ValueError, r"at least 2 points \(a start and a goal\), got shape \(1,\)"),
        (lambda: tr.cubic_via([0, 1], "ab"), TypeError, "^times must be numeric"),
        (lambda: tr.cubic_via([0, 1], [0, np.nan]), ValueError, "^times must be finite"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 0.5, 0.5]), ValueError,
         r"^times must increase strictly, got times\[1\] = 0.5 and times\[2\] = 0.5$"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 2], [0, "a", 0]), TypeError, "^velocities must be numeric"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 2], [0, np.nan, 0]), ValueError, "^velocities must be finite"),
        (lambda: tr.cubic_via([0, 1, 2], [0, 1, 2], [0, 1]), ValueError,
         r"velocities must have the shape of points, \(3,\), one per point, got shape \(2,\)"),
        (lambda: tr.lspb(0, 1, 1, np.nan), ValueError, "^acc must be finite"),
        (lambda: tr.lspb(0, 1, 1, "fast"), TypeError, "^acc must be numeric"),
        (lambda: tr.lspb(0, 1, 1, -5), ValueError, r"^acc must be > 0 .*, got \[-5.0\]$"),
        (lambda: tr.lspb(15.0, 75.0, 3.0, 20.0), ValueError,
         r"^acc = 20 is too small to move from q0 = 15 to qf = 75 in tf = 3 s: the blends could not reach the line "
         r"through the midpoint.  A linear segment with parabolic blends needs acc >= "),
        (lambda: tr.lspb_via([0, 1, 2], [0, 1, 2], "fast"), TypeError, "^acc must be numeric"),
        (lambda: tr.lspb_via([0, 1], [0, 1], [5, 6]), ValueError, "^acc must be the same at both ends"),
        (lambda: tr.lspb_via([[0, 0], [10, 15], [20, 30]], [0, 2, 4], 5.0), ValueError,
         r"^acc = 5 at the first point of joint 2 is too small: its blend cannot reach the line to the next point in "
         r"2 s; it needs at least 2 \|q_2 - q_1\| / t_d12\^2 = 7.5$"),
        (lambda: tr.lspb_via([0.0, 1.0, 0.5, 8.5], [0.0, 2.0, 3.0, 4.0], 5.0), ValueError,
         r"^acc = 5 at the last point is too small: its blend cannot reach the line to the previous point in 1 s"),
        (lambda: tr.lspb_via([0.0, 1.0, -1.0, 0.0], [0.0, 1.0, 1.2, 3.0], 20.0), ValueError,
         r"^acc is too small for segment 1 -> 2: the blends"),
        (lambda: tr.lspb_via([[0, 0], [1, 1], [2, -1], [3, 0]], [0.0, 1.0, 1.2, 3.0], 20.0), ValueError,
         r"^acc is too small for segment 1 -> 2 of joint 2: the blends"),
        (lambda: tr.cartesian_interpolate(np.eye(4), np.eye(3), [0.5]), ValueError, r"^T1 must have shape \(4, 4\)"),
        (lambda: tr.cartesian_interpolate(np.eye(4), np.eye(4), "half"), TypeError, "^s must be numeric"),
        (lambda: tr.cartesian_interpolate(np.eye(4), np.eye(4), [np.nan]), ValueError, "^s must be finite"),
        (lambda: tr.cartesian_interpolate(np.eye(4), np.eye(4), [[0.5]]), ValueError, "^s must be a vector"),
        (lambda: tr.cartesian_line(np.eye(4), np.eye(4), 2.0), TypeError, "^n must be an integer .*, got float 2.0$"),
        (lambda: tr.joint_path(ARM, np.zeros((2, 3, 3))), ValueError, "^Ts must have shape"),
        (lambda: tr.joint_path(ARM, _NEAR, t=["a"] * 5), TypeError, "^t must be numeric"),
        (lambda: tr.joint_path(ARM, _NEAR, t=[0, 1, np.nan, 3, 4]), ValueError, "^t must be finite"),
        (lambda: tr.joint_path(ARM, _NEAR, t=[0, 1, 2, 2, 3]), ValueError, "^t must increase strictly$"),
        (lambda: tr.joint_path(ARM, _NEAR, t=[0, 1, 3, 2, 4]), ValueError, "^t must increase strictly$"),
        (lambda: tr.joint_path(ARM, _NEAR, jump_tol=0), ValueError, "^jump_tol must be > 0"),
        (lambda: tr.joint_path(ARM, _NEAR, q_start=np.zeros(5)), ValueError, r"^q_start must have shape \(6,\)"),
    ],
)
def test_messages_name_the_argument_the_joint_and_the_point(call, exc, says):
    with pytest.raises(exc, match=says):
        call()


# ----------------------------------------------------------------------------
# joint_path: its fields and its problems, on paths whose answer is known geometrically
# ----------------------------------------------------------------------------

Q_FRONT = np.radians([0, -30, 30, 0, 45, 0])  # the configuration of joint_path's examples


def _through_the_axis(m=11):
    """joint_path's example: from in front of the arm straight through the z0 axis to the mirror point."""
    T0 = fk(ARM, Q_FRONT)
    T1 = T0.copy()
    T1[:2, 3] *= -1
    return tr.cartesian_line(T0, T1, m)


def test_the_arm_follows_a_line_to_the_first_point_inside_the_shoulder_cylinder():
    """x = 0.5 - 0.05 i at y = 0.1: px^2 + py^2 < d3^2 for |x| < 0.112, the points 8 to 12 of 21."""
    Ts = _line([0.5, 0.1, 0.3], [-0.5, 0.1, 0.3], rotx(np.pi), 21)
    path = tr.joint_path(ARM, Ts)
    inside = Ts[:, 0, 3] ** 2 + Ts[:, 1, 3] ** 2 < D3**2
    first = int(np.argmax(inside))
    assert first == 8 and inside.sum() == 5 and np.array_equal(path.reachable, ~inside)
    assert path.followed == first and close(path.t, np.linspace(0.0, 1.0, 21), atol=0) and path.max_rate == np.pi
    assert close(fk(ARM, path.q[:first]), Ts[:first], atol=1e-9) and np.isnan(path.q[first:]).all()
    assert np.isnan(path.qd[first:]).all() and not np.isnan(path.qd[:first]).any()
    problem = path.problems[-1]
    assert (problem.kind, problem.index, problem.t) == ("unreachable", first, path.t[first])
    assert problem.message == "5 of the 21 points are outside the workspace: no joint values reach them"
    assert repr(path) == "JointPath(21 points, followed 8):\n" + "\n".join(f"  {p}" for p in path.problems)


def test_the_line_through_the_z0_axis_meets_joint_3s_limit_before_the_cylinder():
    """joint_path's example: the wrist centre comes within d3 of z0 at the points 4 to 6 of 11; already at
    point 2 no solution is within the limits, and the arm's runs into joint 3's."""
    Ts = _through_the_axis()
    path = tr.joint_path(ARM, Ts)
    inside = Ts[:, 0, 3] ** 2 + Ts[:, 1, 3] ** 2 < D3**2
    assert np.array_equal(np.flatnonzero(inside), [4, 5, 6]) and np.array_equal(path.reachable, ~inside)
    assert not (wrap_to_limits(ARM, path.candidates[2])[1] & path.ok[2]).any() and not path.admissible[2]
    limit, workspace = path.problems
    assert (limit.kind, limit.index, limit.t) == ("unreachable", 2, path.t[2])
    assert limit.message == (
        "the arm's solution runs into the limit of joint 3 and no solution within the limits reaches this point"
    )
    assert (workspace.kind, workspace.index, workspace.t) == ("unreachable", 4, path.t[4])
    assert workspace.message == "3 of the 11 points are outside the workspace: no joint values reach them"
    # two points followed: the rates are their difference quotient, NaN after
    assert path.followed == 2 and close(fk(ARM, path.q[:2]), Ts[:2], atol=1e-9) and np.isnan(path.q[2:]).all()
    assert close(path.qd[:2], (path.q[1] - path.q[0]) / (path.t[1] - path.t[0]), atol=1e-12)
    assert np.isnan(path.qd[2:]).all()


def test_the_points_not_followed_count_for_no_joint_rate():
    """10 s a step: no joint can exceed its jump_tol (pi / 2) per step, so no rate reaches 0.5 rad/s."""
    path = tr.joint_path(ARM, _through_the_axis(), t=np.linspace(0.0, 100.0, 11), max_rate=0.5)
    assert path.kinds() == ["unreachable"] and path.max_rate == 0.5
    assert np.nanmax(np.abs(path.qd)) <= (np.pi / 2) / 10.0


def test_a_path_followed_from_a_given_start_begins_there():
    T0 = fk(ARM, Q_FRONT)
    T1 = T0.copy()
    T1[:3, 3] += [0.0, 0.1, 0.05]
    Ts = tr.cartesian_line(T0, T1, 50)
    path = tr.joint_path(ARM, Ts, q_start=Q_FRONT)
    assert path.feasible and path.followed == 50 and np.array_equal(path.q[0], Q_FRONT)
    assert repr(path) == "JointPath(50 points, followed 50, no problems)"
    assert close(fk(ARM, path.q), Ts, atol=1e-9)
    two = tr.joint_path(ARM, Ts[[0, -1]], q_start=Q_FRONT)  # the least path: two poses
    assert two.followed == 2 and close(two.q[1], path.q[-1], atol=1e-9)
    off = Q_FRONT + [1e-9, 0, 0, 0, 0, 0]  # reproduces Ts[0] within the 1e-6 accepted: the arm is there
    assert np.array_equal(tr.joint_path(ARM, Ts, q_start=off).q[0], off)


def test_a_start_on_its_joint_limits_is_within_them_and_one_beyond_is_refused():
    lo, hi = ARM.qlim[:, 0], ARM.qlim[:, 1]
    q = np.radians([20.12345, -30, 30, 0, 45, 0])
    q[0], q[5] = lo[0], hi[5]  # joint 1 at -160 deg, joint 6 at +266 deg: on the limits
    assert wrap_to_limits(ARM, q)[1]
    Ts = tr.cartesian_line(fk(ARM, q), fk(ARM, q), 3)
    assert np.array_equal(tr.joint_path(ARM, Ts, q_start=q).q[0], q)
    q = np.radians([20.12345, -30, 30, 0, 45, 0])
    beyond = q + [0, 0, 0, 0, 0, 2 * np.pi]  # the same pose, joint 6 at 360 deg
    with pytest.raises(ValueError, match=r"^q_start must be within the joint limits, got \[20\.123, -30\.0, 30\.0, "
                                         r"0\.0, 45\.0, 360\.0\] deg$"):
        tr.joint_path(ARM, tr.cartesian_line(fk(ARM, q), fk(ARM, q), 3), q_start=beyond)


@pytest.mark.parametrize("joint, side", JOINT_LIMITS)
def test_a_path_that_holds_a_start_on_a_joint_limit_is_followed_to_its_end(joint, side):
    """The pose's solutions come back a few ulps either side of the limit, and still count as on it."""
    q = on_limit(ARM, joint, side, (10.0, -40.0, 20.0, 15.0, 30.0, 25.0))
    T = fk(ARM, q)
    path = tr.joint_path(ARM, np.array([T, T, T]), q_start=q)
    assert path.feasible and path.followed == 3 and path.problems == ()
    assert np.allclose(path.q, q, rtol=0, atol=1e-9) and path.admissible.all()


def test_the_start_pose_itself_must_have_a_solution_within_the_limits():
    Ts = _line([0.0, 0.0, 0.3], [0.5, 0.0, 0.3], rotx(np.pi), 2)  # on the z0 axis, then well clear of it
    with pytest.raises(ValueError, match=r"^Ts\[0\] has no solution within the joint limits"):
        tr.joint_path(ARM, Ts)


def test_the_default_start_is_a_solution_of_the_start_within_the_limits():
    Ts = _line([-0.35, 0.45, 0.2], [-0.35, -0.3, 0.2], roty(np.pi / 2), 101)[[0, -1]]  # type 3's ends
    path = tr.joint_path(ARM, Ts)
    assert close(fk(ARM, path.q[0]), Ts[0], atol=1e-9)
    assert np.all((path.q[0] >= ARM.qlim[:, 0]) & (path.q[0] <= ARM.qlim[:, 1]))


@pytest.mark.filterwarnings("error::RuntimeWarning")  # an unlimited joint: no inf - inf in the middle of its range
def test_without_joint_limits_the_start_solution_is_taken_in_minus_pi_to_pi():
    arm = puma560(limits=False)
    q = np.radians([10, -30, 30, 20, 45, -170])
    Ts = tr.cartesian_line(fk(arm, q), fk(arm, q), 2)
    path = tr.joint_path(arm, Ts)
    assert np.all(np.abs(path.q[0]) <= np.pi) and close(fk(arm, path.q[0]), Ts[0], atol=1e-9)


def test_turning_past_joint_5s_limit_is_out_of_reach_within_the_limits():
    """A turn about z5 at the wrist centre moves joint 5 alone, 45 + 80 s deg: it passes 100 deg after s = 0.6875."""
    J = jacobian(ARM, Q_FRONT)
    z5 = J[3:, 4]  # joint 5's axis in the base frame; the wrist centre is on it
    T0 = fk(ARM, Q_FRONT)
    T1 = T0.copy()
    T1[:3, :3] = Rotation.from_rotvec(np.radians(80) * z5).as_matrix() @ T0[:3, :3]
    Ts = tr.cartesian_line(T0, T1, 41)
    path = tr.joint_path(ARM, Ts, q_start=Q_FRONT)
    s = np.linspace(0.0, 1.0, 41)
    first = int(np.argmax(45 + 80 * s > 100))
    assert first == 28 and path.followed == first
    assert close(np.degrees(path.q[:first, 4]), 45 + 80 * s[:first], atol=1e-9)
    assert path.reachable.all() and not path.admissible[first:].any()
    for i in (first, 40):  # no candidate fits the limits, checked with kinematics.wrap_to_limits
        assert not (wrap_to_limits(ARM, path.candidates[i])[1] & path.ok[i]).any()
    (problem,) = path.problems
    assert (problem.kind, problem.index, problem.t) == ("unreachable", first, path.t[first])
    assert problem.message == (
        "the arm's solution runs into the limit of joint 5 and no solution within the limits reaches this point"
    )


def test_type_3_turning_past_joint_5s_limit_where_the_other_shoulder_would_do():
    """From the solution of the other shoulder, a turn of -120 deg about its z5 moves its joint 5 alone,
    theta5 - 120 s deg, past -100 deg; there the solution the arm started from in the other examples fits."""
    T0 = fk(ARM, Q_FRONT)
    probe = tr.joint_path(ARM, tr.cartesian_line(T0, T0, 2), q_start=Q_FRONT)
    wrapped, fits = wrap_to_limits(ARM, probe.candidates[0])
    (other,) = [q for q, f in zip(wrapped, fits & probe.ok[0]) if f and abs(q[0]) > 1.0]  # theta1 = -138 deg
    z5 = jacobian(ARM, other)[3:, 4]
    T1 = T0.copy()
    T1[:3, :3] = Rotation.from_rotvec(np.radians(-120) * z5).as_matrix() @ T0[:3, :3]
    path = tr.joint_path(ARM, tr.cartesian_line(T0, T1, 41), q_start=other)
    s = np.linspace(0.0, 1.0, 41)
    theta5 = np.degrees(other[4]) - 120 * s
    first = int(np.argmax(theta5 < -100))
    assert 0 < first < 40 and path.followed == first
    assert close(np.degrees(path.q[:first, 4]), theta5[:first], atol=1e-9)
    assert (wrap_to_limits(ARM, path.candidates[first])[1] & path.ok[first]).any() and path.admissible[first]
    (problem,) = path.problems
    assert (problem.kind, problem.index, problem.t) == ("solution", first, path.t[first])
    assert problem.message == (
        "the arm's solution runs into the limit of joint 5 here; this point is reachable within the limits only in "
        "another solution"
    )


def test_type_3_the_problem_says_when_and_that_another_solution_would_do():
    Ts = _line([-0.35, 0.45, 0.2], [-0.35, -0.3, 0.2], roty(np.pi / 2), 101)
    path = tr.joint_path(ARM, Ts, t=np.linspace(0.0, 2.0, 101))
    (problem,) = path.problems
    assert problem.kind == "solution" and problem.t == path.t[problem.index]
    assert problem.message == (
        "the arm's solution runs into the limit of joint 1 here; this point is reachable within the limits only in "
        "another solution"
    )


def test_type_2_a_jump_at_the_point_above_the_wrist_singularity():
    """21 points, the middle one 1 mm above the singularity: the wrist joints 4 and 6 swing there."""
    T_s = fk(ARM, np.radians([0, -90, 0, 0, 0, 0]))
    mid = T_s[:3, 3] + [0.0, 0.0, 0.001]
    Ts = _line(mid - [0, 0.15, 0], mid + [0, 0.15, 0], T_s[:3, :3], 21)
    first = tr.joint_path(ARM, Ts)  # the start: the solution of Ts[0] with the arm near (0, -90, 0) deg
    c = first.candidates[0][first.ok[0]]
    start = c[np.argmin(np.abs(c[:, :3] - np.radians([0, -90, 0])).max(axis=1))]
    path = tr.joint_path(ARM, Ts, q_start=start, jump_tol=1.0, max_rate=1e3)
    assert path.followed == 10 and np.isnan(path.q[10:]).all()
    (problem,) = path.problems
    assert (problem.kind, problem.index, problem.t) == ("joint rate", 10, path.t[10])
    assert re.fullmatch(
        "joint [46] would have to jump by more than 1 rad between two points: the path passes too close to a "
        "singularity",
        problem.message,
    )


def test_type_2_the_rate_problem_names_the_first_fast_point_and_the_joints_at_the_peak():
    Ts, t = _near_singular(0.04)
    path = tr.joint_path(ARM, Ts, t=t)
    nu = np.array([0.0, 0.2, 0.0, 0.0, 0.0, 0.0])
    exact = np.array([np.abs(np.linalg.solve(jacobian(ARM, q), nu)).max() for q in path.q])  # the Jacobian's rates
    first_fast = int(np.argmax(exact > np.pi))
    (problem,) = path.problems
    assert problem.kind == "joint rate" and problem.t == path.t[problem.index]
    assert first_fast > 0 and abs(problem.index - first_fast) <= 1
    # at the wrist singularity joints 4 and 6 line up and counter-rotate: they share the peak
    assert re.fullmatch(r"the joint rates exceed 3.142 rad/s from here; joints 4 and 6 peak at \S+ rad/s",
                        problem.message)


def test_type_2_turning_about_z6_turns_joint_6_alone():
    T0 = fk(ARM, Q_FRONT)
    path = tr.joint_path(ARM, tr.cartesian_line(T0, T0 @ transform(rotz(1.0), [0, 0, 0]), 21),
                         q_start=Q_FRONT, max_rate=0.5)
    assert close(path.qd[:, 5], 1.0, atol=1e-9) and close(path.qd[:, :5], 0.0, atol=1e-9)  # 1 rad in 1 s
    (problem,) = path.problems
    assert (problem.kind, problem.index) == ("joint rate", 0)
    assert problem.message == "the joint rates exceed 0.5 rad/s from here; joint 6 peaks at 1 rad/s"


def test_type_2_turning_about_z4_plus_z5_plus_z6_turns_the_three_wrist_joints_alike():
    """omega = w k with k along z4 + z5 + z6 (the Jacobian's angular columns): qd4 = qd5 = qd6 = w / |z4 + z5 + z6|."""
    J = jacobian(ARM, Q_FRONT)
    k = J[3:, 3:].sum(axis=1)
    T0 = fk(ARM, Q_FRONT)
    T1 = T0.copy()
    T1[:3, :3] = Rotation.from_rotvec(0.01 * k / np.linalg.norm(k)).as_matrix() @ T0[:3, :3]
    rate = 0.01 / np.linalg.norm(k)
    path = tr.joint_path(ARM, tr.cartesian_line(T0, T1, 11), q_start=Q_FRONT, max_rate=rate / 2)
    assert close(path.qd[:, 3:], rate, atol=0.005 * rate) and close(path.qd[:, :3], 0.0, atol=1e-12)
    (problem,) = path.problems
    assert re.fullmatch(r"the joint rates exceed \S+ rad/s from here; joints 4, 5 and 6 peak at \S+ rad/s",
                        problem.message)
