"""Tests of robolib.control: the analytic facts of Chapter 9 checked against simulation.

The independent references are numpy's polynomial roots, scipy's
``solve_ivp`` (an adaptive Runge-Kutta integrator we did not write), finite
differences, and the closed-form results of Craig Sec. 9.2-9.7 derived by hand.
"""

import math
import re

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from message_table import assert_named_first, bad_arguments, valid_calls_params

from robolib import control as ctl
from robolib.models import planar_2link

pos = st.floats(0.2, 20.0, allow_nan=False)
nonneg = st.floats(0.0, 20.0, allow_nan=False)


def reference_free_response(m, b, k, x0, xd0, t):
    sol = solve_ivp(lambda _, y: [y[1], -(b * y[1] + k * y[0]) / m], (0, t[-1]), [x0, xd0], t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853")
    return sol.y[0], sol.y[1]


# ----------------------------------------------------------------------------
# second-order systems
# ----------------------------------------------------------------------------


@settings(deadline=None)
@given(pos, st.floats(-5, 20), st.floats(-5, 20))
def test_roots_solve_the_characteristic_equation(m, b, k):
    ours = ctl.characteristic_roots(m, b, k)
    ref = np.roots([m, b, k]).astype(complex)
    assert np.allclose(sorted(ours, key=lambda z: (z.real, z.imag)), sorted(ref, key=lambda z: (z.real, z.imag)), atol=1e-6 * (1 + abs(b) + abs(k)), rtol=0)


def test_classification_of_the_three_damping_cases():
    assert ctl.classify(1, 8, 16) == "critically damped"
    assert ctl.classify(1, 2, 16) == "underdamped"
    assert ctl.classify(1, 10, 16) == "overdamped"
    assert ctl.classify(1, 0, 16) == "undamped"
    assert ctl.classify(1, -1, 16) == "unstable"
    assert ctl.classify(1, 1, -1) == "unstable"
    assert ctl.classify(1, 1, 0) == "marginally stable"


@settings(deadline=None)
@given(pos, pos, pos)
def test_damping_ratio_agrees_with_the_roots(m, b, k):
    zeta, wn = ctl.damping_ratio(m, b, k), ctl.natural_frequency(m, k)
    s = ctl.characteristic_roots(m, b, k)
    # the product of the roots is wn^2 and their sum -2 zeta wn
    assert np.isclose((s[0] * s[1]).real, wn * wn, rtol=1e-9)
    assert np.isclose((s[0] + s[1]).real, -2 * zeta * wn, rtol=1e-9)
    expected = "underdamped" if zeta < 1 - 1e-6 else "overdamped" if zeta > 1 + 1e-6 else None
    if expected:
        assert ctl.classify(m, b, k) == expected


@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")  # solve_ivp on x = 0
@settings(max_examples=40, deadline=None)
@given(pos, nonneg, pos, st.floats(-2, 2), st.floats(-2, 2))
def test_free_response_matches_solve_ivp(m, b, k, x0, xd0):
    t = np.linspace(0, 3, 61)
    x, xd = ctl.free_response(m, b, k, x0, xd0, t)
    xr, xdr = reference_free_response(m, b, k, x0, xd0, t)
    scale = 1 + abs(x0) + abs(xd0)
    assert np.allclose(x, xr, atol=1e-7 * scale, rtol=0)
    assert np.allclose(xd, xdr, atol=1e-6 * scale * (1 + math.sqrt(k / m)), rtol=0)


@pytest.mark.parametrize("b", [8.0, 8.0 * (1 + 1e-12), 2.0, 20.0])
def test_free_response_at_the_start_is_the_initial_condition(b):
    x, xd = ctl.free_response(1.0, b, 16.0, 0.7, -0.3, [0.0])
    assert np.allclose([x[0], xd[0]], [0.7, -0.3], rtol=0)


# ----------------------------------------------------------------------------
# gains (9.35-9.38)
# ----------------------------------------------------------------------------


def test_closed_loop_coefficients():
    assert ctl.closed_loop(2.0, 1.0, 3.0, 10.0, 4.0) == (5.0, 13.0)


@pytest.mark.parametrize("kp, kv, word", [(1.0, -2.0, "b'"), (-2.0, 1.0, "k'")])
def test_gains_that_make_the_loop_unstable_are_rejected_with_the_reason(kp, kv, word):
    with pytest.raises(ValueError, match=f"{word}.*negative.*unstable"):
        ctl.closed_loop(1.0, 1.0, 1.0, kp, kv)
    with pytest.raises(ValueError, match="negative"):
        ctl.pd_control(1.0, 1.0, 1.0, kp, kv, x0=1.0)


def test_negative_gains_are_fine_when_the_closed_loop_stays_positive():
    assert ctl.closed_loop(1.0, 5.0, 10.0, -4.0, -1.0) == (4.0, 6.0)


@settings(deadline=None)
@given(pos, nonneg, nonneg, pos)
def test_critical_gains_give_critical_damping_and_the_stiffness(m, b, k, stiffness):
    kp, kv = ctl.critical_gains(m, b, k, stiffness)
    bp, kpr = b + kv, k + kp
    assert np.isclose(kpr, stiffness, rtol=0)
    assert ctl.classify(m, bp, kpr) == "critically damped"


@settings(deadline=None)
@given(pos, nonneg, nonneg, st.floats(0.5, 30), st.floats(0.05, 3))
def test_gains_for_place_the_natural_frequency_and_damping(m, b, k, wn, zeta):
    kp, kv = ctl.gains_for(m, b, k, wn, zeta)
    assert np.isclose(ctl.natural_frequency(m, k + kp), wn, rtol=0)
    assert np.isclose(ctl.damping_ratio(m, b + kv, k + kp), zeta, rtol=0)


# ----------------------------------------------------------------------------
# PD regulation: overshoot and decay
# ----------------------------------------------------------------------------


@settings(max_examples=25, deadline=None)
@given(pos, nonneg, st.floats(1.0, 50.0), st.floats(0.1, 2.0))
def test_critically_damped_means_no_overshoot(m, b, stiffness, x0):
    kp, kv = ctl.critical_gains(m, b, 0.0, stiffness)
    if kv < -b:  # the plant alone is more than critically damped
        return
    r = ctl.pd_control(m, b, 0.0, kp, kv, x0=x0, duration=12 * math.sqrt(m / stiffness), dt=1e-3 * math.sqrt(m / stiffness))
    assert r.x.min() >= -1e-9 * x0  # never crosses the set point
    assert np.all(np.diff(r.x) <= 1e-12)  # and approaches it monotonically
    assert r.x[-1] < 1e-3 * x0


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.5, 0.8])
def test_underdamped_overshoot_is_the_predicted_one(zeta):
    m, wn = 2.0, 5.0
    kp, kv = ctl.gains_for(m, 0.0, 0.0, wn, zeta)
    r = ctl.pd_control(m, 0.0, 0.0, kp, kv, x0=1.0, duration=3.0, dt=2e-4)
    assert np.isclose(-r.x.min(), ctl.peak_overshoot(zeta), rtol=1e-4)


def test_underdamped_peaks_decay_at_rate_zeta_wn():
    m, zeta, wn = 1.0, 0.2, 6.0
    kp, kv = ctl.gains_for(m, 0.0, 0.0, wn, zeta)
    r = ctl.pd_control(m, 0.0, 0.0, kp, kv, x0=1.0, duration=4.0, dt=1e-4)
    i = np.nonzero((r.x[1:-1] > r.x[:-2]) & (r.x[1:-1] > r.x[2:]))[0] + 1  # local maxima
    assert len(i) >= 3
    period = 2 * math.pi / (wn * math.sqrt(1 - zeta**2))
    assert np.allclose(np.diff(r.t[i]), period, rtol=1e-3)
    ratios = r.x[i[1:]] / r.x[i[:-1]]
    assert np.allclose(ratios, math.exp(-zeta * wn * period), rtol=1e-3)


def test_overdamped_decays_at_the_slow_root():
    m, b, k = 1.0, 10.0, 9.0  # roots -1 and -9
    r = ctl.pd_control(m, b, k, 0.0, 0.0, x0=1.0, duration=6.0, dt=1e-3)
    late = r.t > 3
    slope = np.polyfit(r.t[late], np.log(r.x[late]), 1)[0]
    assert np.isclose(slope, -1.0, rtol=1e-5)


def _fastest_root(m, b, k):
    """|s| of the fastest root of m s^2 + b s + k, 1/s."""
    return float(np.max(np.abs(np.roots([m, b, k]))))


@settings(max_examples=20, deadline=None)
@given(pos, nonneg, nonneg, st.floats(0.0, 40.0), st.floats(0.0, 15.0), st.floats(-1, 1), st.floats(-1, 1))
def test_pd_simulation_matches_the_closed_form(m, b, k, kp, kv, x0, xd0):
    # RK4's error grows as (dt |s|)^4: at dt |s| = 0.17 (m = 0.2, b + kv = 35) the velocity is 9e-6 off the
    # closed form.  Below 0.05 the tolerances hold; the step itself is checked exactly in the next test.
    assume(1e-3 * _fastest_root(m, b + kv, k + kp) <= 0.05)
    r = ctl.pd_control(m, b, k, kp, kv, x0=x0, xd0=xd0, duration=2.0, dt=1e-3)
    x, xd = ctl.free_response(m, b + kv, k + kp, x0, xd0, r.t)
    assert np.allclose(r.x, x, atol=1e-7, rtol=0)
    assert np.allclose(r.xd, xd, atol=1e-6, rtol=0)


@settings(max_examples=20, deadline=None)
@given(pos, nonneg, nonneg, st.floats(0.0, 40.0), st.floats(0.0, 15.0), st.floats(-1, 1), st.floats(-1, 1))
def test_pd_simulation_is_rk4_of_the_linear_loop_step_for_step(m, b, k, kp, kv, x0, xd0):
    """On y' = A y one RK4 step is y <- P(h A) y, P(z) = 1 + z + z^2/2 + z^3/6 + z^4/24: exact for any dt |s|."""
    dt = 1e-3
    r = ctl.pd_control(m, b, k, kp, kv, x0=x0, xd0=xd0, duration=0.5, dt=dt)
    A = np.array([[0.0, 1.0], [-(k + kp) / m, -(b + kv) / m]])
    Z = dt * A
    P = np.eye(2) + Z + Z @ Z / 2 + Z @ Z @ Z / 6 + Z @ Z @ Z @ Z / 24
    y = np.array([x0, xd0])
    want = [y]
    for _ in range(len(r.t) - 1):
        y = P @ y
        want.append(y)
    want = np.array(want)
    assert np.allclose(np.column_stack([r.x, r.xd]), want, rtol=0, atol=1e-12)


# ----------------------------------------------------------------------------
# the integrator
# ----------------------------------------------------------------------------


def test_rk4_matches_solve_ivp_on_a_pendulum():
    def f(t, y):
        return np.array([y[1], -9.81 * np.sin(y[0]) - 0.3 * y[1] + 0.5 * np.cos(2 * t)])

    t = np.linspace(0, 5, 2001)
    ours = ctl.rk4(f, [1.0, 0.0], t)
    ref = solve_ivp(f, (0, 5), [1.0, 0.0], t_eval=t, rtol=1e-11, atol=1e-12, method="DOP853").y.T
    assert np.max(np.abs(ours - ref)) < 1e-8


def test_rk4_is_fourth_order():
    f = lambda t, y: -y  # noqa: E731
    errs = [abs(ctl.rk4(f, [1.0], np.linspace(0, 1, n + 1))[-1, 0] - math.exp(-1)) for n in (10, 20)]
    assert 14 < errs[0] / errs[1] < 18


# The reference trajectories (cubic_trajectory, quintic_trajectory) are Chapter 7's: their tests are in
# tests/test_trajectory.py.


# ----------------------------------------------------------------------------
# trajectory following, disturbances, PID (9.50-9.59)
# ----------------------------------------------------------------------------


def test_trajectory_following_with_an_exact_model_has_no_error():
    traj = ctl.quintic_trajectory(0.0, 1.0, 1.5)
    r = ctl.servo(2.0, 3.0, 5.0, 100.0, 20.0, reference=traj, duration=2.0)
    assert np.max(np.abs(r.e)) < 1e-9
    assert np.allclose(r.x[-1], 1.0, rtol=0)


@settings(max_examples=15, deadline=None)
@given(pos, nonneg, nonneg, st.floats(4.0, 200.0), st.floats(0.5, 3.0), st.floats(-0.5, 0.5), st.floats(-1, 1))
def test_the_error_obeys_the_unit_mass_error_equation(m, b, k, kp, zeta, e0, ed0):
    """e'' + kv e' + kp e = 0 (9.52): the error decays at the rate the gains predict, whatever m, b, k."""
    kv = 2 * zeta * math.sqrt(kp)
    traj = ctl.quintic_trajectory(0.0, 1.0, 1.0)
    r = ctl.servo(m, b, k, kp, kv, reference=traj, x0=-e0, xd0=-ed0, duration=2.0, dt=5e-4)
    e, ed = ctl.free_response(1.0, kv, kp, e0, ed0, r.t)
    assert np.allclose(r.e, e, atol=1e-7, rtol=0)
    assert np.allclose(r.ed, ed, atol=1e-6 * (1 + kp), rtol=0)


@pytest.mark.parametrize("m", [1.0, 2.5])
@pytest.mark.parametrize("kp, f_dist", [(25.0, 1.0), (100.0, 2.0), (400.0, -3.0)])
def test_pd_steady_state_error_is_f_dist_over_kp(m, kp, f_dist):
    kv = 2 * math.sqrt(kp)
    r = ctl.servo(m, 0.5, 2.0, kp, kv, reference=0.3, f_dist=f_dist, duration=4.0)
    assert np.isclose(r.e[-1], f_dist / (m * kp), rtol=1e-6)  # (9.56), with the 1/m of a non-unit mass
    assert np.isclose(ctl.steady_state_error(kp, f_dist, m), f_dist / (m * kp), rtol=0)


@pytest.mark.parametrize("ki", [50.0, 200.0, 800.0])
def test_the_integral_term_removes_the_steady_state_error(ki):
    kp, kv, f_dist = 100.0, 20.0, 2.0
    assert ctl.pid_is_stable(kp, kv, ki)
    duration = 15.0 / abs(ctl.pid_roots(kp, kv, ki).real.max())  # 15 time constants of the slowest root
    pd = ctl.servo(1.0, 0.0, 0.0, kp, kv, reference=0.0, f_dist=f_dist, duration=duration, dt=2e-3)
    pid = ctl.servo(1.0, 0.0, 0.0, kp, kv, ki=ki, reference=0.0, f_dist=f_dist, duration=duration, dt=2e-3)
    assert np.isclose(pd.e[-1], f_dist / kp, rtol=1e-6)
    assert abs(pid.e[-1]) < 1e-4 * f_dist / kp
    # at rest the integral carries the whole load: ki int e = f_dist
    assert np.isclose(ki * pid.integral[-1], f_dist, rtol=1e-3)


def test_pid_error_decays_at_the_slowest_root_of_9_59():
    kp, kv, ki = 100.0, 20.0, 100.0  # three real roots, the slowest near -1.33
    r = ctl.servo(1.0, 0.0, 0.0, kp, kv, ki=ki, reference=0.0, f_dist=1.0, duration=8.0)
    slow = ctl.pid_roots(kp, kv, ki)[0]
    assert abs(slow.imag) < 1e-9
    late = (r.t > 4) & (r.t < 8)
    slope = np.polyfit(r.t[late], np.log(np.abs(r.e[late])), 1)[0]
    assert np.isclose(slope, slow.real, rtol=1e-3)


@settings(deadline=None)
@given(st.floats(0.1, 100), st.floats(0.1, 30), st.floats(0.0, 500))
def test_pid_stability_agrees_with_its_roots(kp, kv, ki):
    stable = ctl.pid_is_stable(kp, kv, ki)
    re = ctl.pid_roots(kp, kv, ki).real.max()
    if abs(kv * kp - ki) > 1e-6 * ki and ki > 1e-9:
        assert stable == (re < 0)


def test_a_model_error_leaves_the_predicted_offset():
    """With k^ != k the servo settles where (m^ kp + k - k^) e = (k - k^) x_d."""
    m, b, k, kp, kv, xd = 1.0, 1.0, 10.0, 50.0, 14.0, 0.8
    r = ctl.servo(m, b, k, kp, kv, reference=xd, x0=0.0, xd0=0.0, model=(1.2, 0.5, 6.0), duration=10.0)
    expected = (k - 6.0) * xd / (1.2 * kp + k - 6.0)
    assert np.isclose(r.e[-1], expected, rtol=1e-6)


def test_servo_matches_solve_ivp_with_a_model_error_and_a_trajectory():
    m, b, k, kp, kv, ki = 1.5, 0.4, 3.0, 64.0, 16.0, 30.0
    mh, bh, kh = 1.2, 0.0, 2.0
    traj = ctl.cubic_trajectory(0.0, 1.0, 1.0)
    r = ctl.servo(m, b, k, kp, kv, ki=ki, reference=traj, model=(mh, bh, kh), f_dist=0.5, duration=2.0, dt=1e-3)

    def f(t, y):
        x, v, z = y
        xr, vr, ar = traj(np.array(t))
        fp = ar + kv * (vr - v) + kp * (xr - x) + ki * z
        force = mh * fp + bh * v + kh * x
        return [v, (force - 0.5 - b * v - k * x) / m, xr - x]

    ref = solve_ivp(f, (0, 2), [0.0, 0.0, 0.0], t_eval=r.t, rtol=1e-10, atol=1e-12, method="DOP853", max_step=0.01)
    # the cubic's acceleration jumps at t = 1; one-sided limits keep RK4 accurate across it
    assert np.max(np.abs(r.x - ref.y[0])) < 1e-8


# ----------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call, exc",
    [
        (lambda: ctl.characteristic_roots(0, 1, 1), ValueError),
        (lambda: ctl.characteristic_roots(-1, 1, 1), ValueError),
        (lambda: ctl.characteristic_roots(1, float("nan"), 1), ValueError),
        (lambda: ctl.characteristic_roots("1", 1, 1), TypeError),
        (lambda: ctl.natural_frequency(1, -4), ValueError),
        (lambda: ctl.damping_ratio(1, 1, 0), ValueError),
        (lambda: ctl.critical_gains(1, 1, 1, 0), ValueError),
        (lambda: ctl.gains_for(1, 0, 0, -2), ValueError),
        (lambda: ctl.servo(1, 0, 0, 10, 5, ki=-1), ValueError),
        (lambda: ctl.servo(1, 0, 0, 10, -5), ValueError),
        (lambda: ctl.servo(1, 0, 0, 10, 5, duration=0.1, dt=1.0), ValueError),
        (lambda: ctl.servo(1, 0, 0, 10, 5, reference=lambda t: t), TypeError),
        (lambda: ctl.servo(1, 0, 0, 10, 5, model=(1, 2)), ValueError),
        (lambda: ctl.rk4(lambda t, y: y, [1.0], [0.0]), ValueError),
        (lambda: ctl.peak_overshoot(-0.1), ValueError),
    ],
)
def test_bad_input_is_rejected(call, exc):
    with pytest.raises(exc):
        call()


# ----------------------------------------------------------------------------
# computed-torque control of the two-link arm (built on robolib.dynamics)
# ----------------------------------------------------------------------------

G = (0.0, -9.81, 0.0)


@pytest.fixture(scope="module")
def arm():
    return planar_2link(1.0, 0.8, 2.0, 1.5)


@pytest.fixture(scope="module")
def path():
    return ctl.quintic_trajectory([0.0, 0.0], [np.pi / 2, -np.pi / 3], 1.0)


def test_computed_torque_with_an_exact_model_tracks_exactly(arm, path):
    r = ctl.computed_torque(arm, path, kp=100.0, kv=20.0, duration=1.5, dt=0.005)
    assert r.q.shape == (301, 2)
    assert np.max(np.abs(r.e)) < 1e-7
    assert np.allclose(r.q[-1], [np.pi / 2, -np.pi / 3], atol=1e-8, rtol=0)


def test_computed_torque_decouples_the_joints_into_the_unit_mass_error_equation(arm, path):
    """Each joint's error obeys e'' + kv e' + kp e = 0 (9.52), whatever the arm's coupling."""
    kp, kv = np.array([100.0, 225.0]), np.array([20.0, 12.0])  # joint 1 critically damped, joint 2 underdamped
    e0 = np.array([0.2, -0.15])
    r = ctl.computed_torque(arm, path, kp=kp, kv=kv, q0=-e0, duration=1.5, dt=0.002)
    for j in range(2):
        e, _ = ctl.free_response(1.0, kv[j], kp[j], e0[j], 0.0, r.t)
        assert np.allclose(r.e[:, j], e, atol=1e-7, rtol=0)


def test_computed_torque_steady_state_error_from_a_wrong_payload(arm, path):
    """At rest M^(q) Kp e = G(q) - G^(q): the model's missing weight is held by a position error."""
    from robolib import dynamics
    model = planar_2link(1.0, 0.8, 2.0, 1.5 * 0.7)
    kp = 100.0
    r = ctl.computed_torque(arm, path, kp=kp, kv=20.0, model=model, duration=4.0, dt=0.005)
    qf = np.array([np.pi / 2, -np.pi / 3])
    e = np.zeros(2)
    for _ in range(50):  # fixed point of e = (Kp M^(q))^-1 (G(q) - G^(q)), q = qf - e
        q = qf - e
        e = np.linalg.solve(kp * dynamics.mass_matrix(model, q), dynamics.gravity_terms(arm, q, G) - dynamics.gravity_terms(model, q, G))
    assert np.linalg.norm(e) > 1e-3
    assert np.allclose(r.e[-1], e, atol=1e-6, rtol=0)


def test_open_loop_feedforward_tracks_only_with_a_perfect_model(arm, path):
    exact = ctl.computed_torque(arm, path, kp=0.0, kv=0.0, law="feedforward", duration=1.0, dt=0.0025)
    assert np.max(np.abs(exact.e)) < 1e-6
    model = planar_2link(1.0, 0.8, 2.0, 1.5 * 0.9)
    wrong = ctl.computed_torque(arm, path, kp=0.0, kv=0.0, law="feedforward", model=model, duration=1.0, dt=0.0025)
    assert np.max(np.abs(wrong.e)) > 0.05
    fed_back = ctl.computed_torque(arm, path, kp=400.0, kv=40.0, law="feedforward", model=model, duration=1.0, dt=0.0025)
    assert np.max(np.abs(fed_back.e)) < 0.2 * np.max(np.abs(wrong.e))


def test_computed_torque_matches_solve_ivp(arm, path):
    from robolib import dynamics
    model = planar_2link(1.1, 0.8, 2.0, 1.2)  # joints the same, masses wrong
    kp, kv = 64.0, 16.0
    r = ctl.computed_torque(arm, path, kp=kp, kv=kv, model=model, q0=[0.1, 0.0], duration=1.5, dt=0.005)

    def f(t, y):
        q, qd = y[:2], y[2:]
        qr, vr, ar = path(np.array(t))
        tau = dynamics.mass_matrix(model, q) @ (ar + kv * (vr - qd) + kp * (qr - q))
        tau = tau + dynamics.velocity_terms(model, q, qd) + dynamics.gravity_terms(model, q, G)
        return np.concatenate([qd, dynamics.forward_dynamics(arm, q, qd, tau, G)])

    ref = solve_ivp(f, (0, 1.5), [0.1, 0.0, 0.0, 0.0], t_eval=r.t, rtol=1e-10, atol=1e-12, method="DOP853")
    assert np.max(np.abs(r.q - ref.y[:2].T)) < 1e-7


@pytest.mark.parametrize(
    "kw, exc",
    [
        (dict(kp=-1.0, kv=1.0), ValueError),
        (dict(kp=[1.0, 2.0, 3.0], kv=1.0), ValueError),
        (dict(kp=1.0, kv=1.0, law="pid"), ValueError),
        (dict(kp=1.0, kv=1.0, model="the arm"), TypeError),
    ],
)
def test_computed_torque_bad_input(arm, path, kw, exc):
    with pytest.raises(exc):
        ctl.computed_torque(arm, path, duration=0.1, dt=0.05, **kw)


# ----------------------------------------------------------------------------
# the PD explorer (robolib.widgets.control)
# ----------------------------------------------------------------------------


def test_pd_explorer_draws_the_roots_and_the_response():
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets.control import PDExplorer

    ex = PDExplorer(1.0, 1.0, 1.0)
    assert ex.draw(15.0, 7.0) == "critically damped"
    assert np.allclose(ex.roots.get_xdata(), -4.0, rtol=0)
    assert np.allclose(ex.line.get_ydata(), ctl.free_response(1, 8, 16, 1.0, 0.0, ex.t)[0], rtol=0)
    assert ex.draw(60.0, 3.0) == "underdamped"
    first, second = ex.render(15.0, 7.0), ex.render(60.0, 3.0)
    assert first[:8] == b"\x89PNG\r\n\x1a\n" and first != second
    assert ex.draw(1.0, -5.0) == "unstable"  # rejected gains are reported, not drawn


def test_the_live_pd_explorer_redraws_when_a_slider_moves():
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets.control import pd_explorer

    box = pd_explorer()
    kp_slider, image = box.children[0].children[0], box.children[1]
    before = image.value
    kp_slider.value = 50.0
    assert image.value != before


@pytest.mark.parametrize("m, b, k", [(1.0, 8.0, 16.0), (2.0, 3.0, 40.0), (1.0, 10.0, 9.0)])
def test_free_response_velocity_is_the_derivative_of_its_position(m, b, k):
    """All three damping cases, away from t = 0: xd equals a central difference of x."""
    t = np.linspace(0.1, 2.0, 40)
    h = 1e-6
    x, xd = ctl.free_response(m, b, k, 0.7, -1.3, t)
    difference = (ctl.free_response(m, b, k, 0.7, -1.3, t + h)[0] - ctl.free_response(m, b, k, 0.7, -1.3, t - h)[0]) / (2 * h)
    np.testing.assert_allclose(xd, difference, rtol=0, atol=1e-7)


def test_computed_torque_law_is_newton_euler_at_the_servoed_acceleration():
    """With q'' = q_d'' + Kv e' + Kp e, the law's torque is what Newton-Euler needs for that acceleration."""
    from robolib.dynamics import newton_euler
    arm = planar_2link(1.0, 0.6, 2.0, 1.5)
    q, qd = np.array([0.3, -0.5]), np.array([1.0, 0.4])
    q_d, qd_d, qdd_d = np.array([0.5, -0.2]), np.array([0.2, 0.9]), np.array([-1.0, 2.0])
    kp, kv = np.array([100.0, 64.0]), np.array([20.0, 16.0])
    qdd = qdd_d + kv * (qd_d - qd) + kp * (q_d - q)
    expected = newton_euler(arm, q, qd, qdd, gravity=(0, -9.81, 0))
    tau = ctl.computed_torque_law(arm, q, qd, q_d, qd_d, qdd_d, kp, kv, gravity=(0, -9.81, 0))
    np.testing.assert_allclose(tau, expected, rtol=0, atol=1e-10)
    ff = ctl.feedforward_law(arm, q, qd, q_d, qd_d, qdd_d, kp, kv, gravity=(0, -9.81, 0))
    ff_expected = newton_euler(arm, q_d, qd_d, qdd_d, gravity=(0, -9.81, 0)) + kp * (q_d - q) + kv * (qd_d - qd)
    np.testing.assert_allclose(ff, ff_expected, rtol=0, atol=1e-10)


@pytest.mark.parametrize(
    "kw, exc, word",
    [
        ({"q": [0.0]}, ValueError, "q must have shape"),
        ({"qdd_d": [0.0, np.nan]}, ValueError, "qdd_d"),
        ({"kv": -1.0}, ValueError, "kv must be >= 0"),
        ({"model": "arm"}, TypeError, "model must be a SerialArm"),
    ],
)
def test_control_laws_reject_bad_input(kw, exc, word):
    args = {"model": planar_2link(1, 1), "q": [0, 0], "qd": [0, 0], "q_d": [0, 0], "qd_d": [0, 0], "qdd_d": [0, 0],
            "kp": 10.0, "kv": 2.0, **kw}
    for law in (ctl.computed_torque_law, ctl.feedforward_law):
        with pytest.raises(exc, match=word):
            law(**args)



# ----------------------------------------------------------------------------
# boundaries documented in the docstrings
# ----------------------------------------------------------------------------


def _relative_disc(m, b, k):
    """|b^2 - 4 m k| / (b^2 + 4 m |k|), the quantity DAMPING_TOL bounds (its comment in control.py)."""
    return abs(b * b - 4.0 * m * k) / (b * b + 4.0 * m * abs(k))


# (m, b, k) with |b^2 - 4mk| == DAMPING_TOL * (b^2 + 4mk) exactly in floating point, found by a search over
# b^2 = X, 4k = Y with X - Y a multiple of ulp(X) and 1e-9 (X + Y) rounding onto it: one with b^2 > 4mk, one below.
_AT_THE_TOLERANCE = [(1.0, 8.390469866404386, 17.599996109560017), (1.0, 9.12140338409455, 20.79999996544288)]


@pytest.mark.parametrize("m, b, k", _AT_THE_TOLERANCE)
def test_a_discriminant_exactly_at_the_tolerance_counts_as_critical(m, b, k):
    """The DAMPING_TOL comment: |b^2 - 4mk| <= DAMPING_TOL (b^2 + 4mk) is critical, the bound itself included."""
    assert abs(b * b - 4.0 * m * k) == ctl.DAMPING_TOL * (b * b + 4.0 * m * k)  # the case really is the bound
    assert ctl.classify(m, b, k) == "critically damped"
    s1, s2 = ctl.characteristic_roots(m, b, k)
    assert s1 == s2 == -b / (2 * m)  # the repeated root of the docstring, exactly
    # one float further from critical (|disc| grows, the bound does not) it is a distinct pair
    k_out = math.nextafter(k, 0.0) if b * b > 4 * m * k else math.nextafter(k, math.inf)
    assert abs(b * b - 4.0 * m * k_out) > ctl.DAMPING_TOL * (b * b + 4.0 * m * k_out)
    assert ctl.classify(m, b, k_out) == ("overdamped" if b * b > 4 * m * k else "underdamped")
    s1, s2 = ctl.characteristic_roots(m, b, k_out)
    assert s1 != s2


@pytest.mark.parametrize("side", [+1, -1])  # k above critical (underdamped side) and below (overdamped side)
def test_near_critical_systems_are_critical_just_inside_the_tolerance_and_not_just_outside(side):
    """m = 2, b = 8, k = 8 (1 + eps) is critical at eps = 0; its relative discriminant is |eps| / (2 + eps)."""
    m, b = 2.0, 8.0
    for rho, critical in [(1e-3, True), (0.9, True), (1.1, False)]:
        k = 8.0 * (1 + side * 2 * rho * ctl.DAMPING_TOL)
        assert math.isclose(_relative_disc(m, b, k), rho * ctl.DAMPING_TOL, rel_tol=1e-3)
        expected = "critically damped" if critical else "underdamped" if side > 0 else "overdamped"
        assert ctl.classify(m, b, k) == expected, (rho, side)
        s1, s2 = ctl.characteristic_roots(m, b, k)
        assert (s1 == s2) == critical
        # the roots are those of np.roots either way, taken as the repeated -b / 2m inside the tolerance
        ref = np.sort_complex(np.roots([m, b, k]).astype(complex))
        np.testing.assert_allclose(np.sort_complex(np.array([s1, s2])), ref, rtol=0, atol=1e-3)
        if critical:
            assert s1 == -b / (2 * m)


def test_overdamped_with_a_small_discriminant_is_overdamped():
    """m = 1, b = 2.1, k = 1: b^2 - 4mk = 0.41, real roots (-2.1 +- 0.64) / 2, far outside the tolerance."""
    assert ctl.classify(1.0, 2.1, 1.0) == "overdamped"
    r = ctl.characteristic_roots(1.0, 2.1, 1.0)
    np.testing.assert_allclose(r, [(-2.1 + math.sqrt(0.41)) / 2, (-2.1 - math.sqrt(0.41)) / 2], rtol=0, atol=1e-15)


@pytest.mark.parametrize("m, b, k", [(1.0, 5.0, 6.0), (1.0, 8.0, 16.0), (1.0, 2.0, 5.0)])
def test_characteristic_roots_are_complex_in_every_case(m, b, k):
    """The docstring: 'numpy.ndarray of complex, shape (2,)', for real roots too."""
    r = ctl.characteristic_roots(m, b, k)
    assert r.dtype == np.complex128 and r.shape == (2,)


def test_natural_frequency_of_a_zero_stiffness_is_zero():
    """k >= 0 is allowed (docstring), and sqrt(0 / m) = 0; a negative k is refused with the reason."""
    assert ctl.natural_frequency(2.0, 0.0) == 0.0
    with pytest.raises(ValueError, match=r"^k must be >= 0 for a natural frequency, got -1\.0"):
        ctl.natural_frequency(1.0, -1.0)
    with pytest.raises(ValueError, match=r"^k must be > 0 for a damping ratio, got 0\.0"):
        ctl.damping_ratio(1.0, 1.0, 0.0)


def test_peak_overshoot_at_and_around_critical_damping():
    """0 for zeta >= 1, zeta = 1 included (docstring); just below 1 a small positive overshoot; 1 when undamped."""
    assert ctl.peak_overshoot(1.0) == 0.0
    assert ctl.peak_overshoot(1.5) == 0.0
    assert ctl.peak_overshoot(3.0) == 0.0
    z = 0.99  # the docstring's exp(-pi zeta / sqrt(1 - zeta^2)) = exp(-22.0475) = 2.66e-10: small, but not 0
    assert math.isclose(ctl.peak_overshoot(z), math.exp(-math.pi * z / math.sqrt(1 - z * z)), rel_tol=1e-12)
    assert ctl.peak_overshoot(z) > 2e-10
    assert ctl.peak_overshoot(0.0) == 1.0


def test_steady_state_error_defaults_to_a_unit_mass_and_any_integral_gain_removes_it():
    """The docstring's examples: f_dist / kp = 2 / 10 for the default m = 1; 0 for every ki > 0."""
    assert ctl.steady_state_error(10, 2.0) == pytest.approx(0.2, abs=1e-15)
    for ki in (1e-6, 0.5, 1.0, 5.0):
        assert ctl.steady_state_error(10, 2.0, ki=ki) == 0.0
    assert ctl.steady_state_error(10, 2.0, ki=0.0) == pytest.approx(0.2, abs=1e-15)


def test_pid_stability_at_the_routh_hurwitz_boundaries():
    """kv kp = ki is marginal: s^3 + 3 s^2 + 2 s + 6 = (s + 3)(s^2 + 2) has roots +-i sqrt(2) on the axis."""
    assert not ctl.pid_is_stable(2.0, 3.0, 6.0)
    assert abs(np.roots([1.0, 3.0, 2.0, 6.0]).real.max()) < 1e-12
    assert ctl.pid_is_stable(2.0, 3.0, 6.0 * (1 - 1e-9))
    # ki = 0: s (s^2 + 6 s + 11), a root at the origin (the docstring's example): not stable
    assert not ctl.pid_is_stable(11.0, 6.0, 0.0)
    assert ctl.pid_is_stable(11.0, 6.0, 6.0)


def test_closed_loop_accepts_zero_and_small_coefficients():
    """Only a negative b' or k' is refused (docstring): b' = k' = 0 and b' = k' = 0.5 are returned."""
    assert ctl.closed_loop(1.0, 1.0, 1.0, -1.0, -1.0) == (0.0, 0.0)
    assert ctl.closed_loop(1.0, 1.0, 1.0, -0.5, -0.5) == (0.5, 0.5)


_B = "the closed loop would be unstable, its error growing instead of dying out"
_K = "the closed loop would be unstable, pushed away from its set point"


@pytest.mark.parametrize(
    "b, k, kp, kv, message",
    [
        (1.0, 1.0, 15.0, -2.0, f"kv = -2 makes b' = b + kv = 1 - 2 = -1 negative (Craig eq. 9.38): {_B}"),
        (-1.0, 1.0, 15.0, 0.0, f"kv = 0 makes b' = b + kv = -1 + 0 = -1 negative (Craig eq. 9.38): {_B}"),
        (-1.0, 1.0, 15.0, 0.5, f"kv = 0.5 makes b' = b + kv = -1 + 0.5 = -0.5 negative (Craig eq. 9.38): {_B}"),
        (1.0, 1.0, -2.0, 7.0, f"kp = -2 makes k' = k + kp = 1 - 2 = -1 negative (Craig eq. 9.38): {_K}"),
        (1.0, -1.0, 0.0, 7.0, f"kp = 0 makes k' = k + kp = -1 + 0 = -1 negative (Craig eq. 9.38): {_K}"),
        (1.0, -1.0, 0.5, 7.0, f"kp = 0.5 makes k' = k + kp = -1 + 0.5 = -0.5 negative (Craig eq. 9.38): {_K}"),
    ],
)
def test_closed_loop_explains_a_rejected_gain_in_the_documented_words(b, k, kp, kv, message):
    """The docstring's example message 'kv = -2 makes b' = b + kv = 1 - 2 = -1 negative (Craig eq. 9.38): ...'."""
    with pytest.raises(ValueError) as err:
        ctl.closed_loop(1.0, b, k, kp, kv)
    assert str(err.value) == message


def test_time_grid_allows_a_single_step_of_the_whole_duration():
    """dt <= duration (docstring): dt = duration is the grid [0, dt]; a longer dt is refused, naming both."""
    assert ctl.time_grid(1.0, 1.0).tolist() == [0.0, 1.0]
    with pytest.raises(ValueError, match=r"^dt must be <= duration, got dt = 2 and duration = 1$"):
        ctl.time_grid(1.0, 2.0)


def test_rk4_takes_a_grid_of_two_times_and_refuses_a_grid_that_does_not_increase():
    """One step h = 1 of y' = -y is P(-1) = 1 - 1 + 1/2 - 1/6 + 1/24 = 0.375 (RK4's stability polynomial)."""
    y = ctl.rk4(lambda t, y: -y, [1.0], [0.0, 1.0])
    np.testing.assert_allclose(y[:, 0], [1.0, 0.375], rtol=0, atol=1e-15)
    for t in ([0.0, 1.0, 1.0], [0.0, 1.0, 0.5], [0.0]):
        with pytest.raises(ValueError, match=r"^t must be an increasing 1-D grid of at least 2 times"):
            ctl.rk4(lambda t, y: -y, [1.0], t)


def test_rk4_keeps_the_shape_of_a_matrix_state():
    """Y' = A Y for a 2 x 2 state Y: fun is called with Y's shape, and Y(t) = expm(A t) Y0."""
    from scipy.linalg import expm

    A = np.array([[0.0, 1.0], [-4.0, -0.5]])
    Y0 = np.array([[1.0, 0.0], [0.5, 2.0]])
    t = np.linspace(0.0, 2.0, 201)
    Y = ctl.rk4(lambda t, Y: A @ Y, Y0, t)  # A @ Y fails unless Y arrives as a 2 x 2 matrix
    assert Y.shape == (201, 2, 2)
    np.testing.assert_allclose(Y[-1], expm(2.0 * A) @ Y0, rtol=0, atol=1e-8)


# ----------------------------------------------------------------------------
# every message names its argument
# ----------------------------------------------------------------------------


_ARM2 = planar_2link(1.0, 0.6, 2.0, 1.0)
_PATH2 = ctl.quintic_trajectory([0.0, 0.0], [0.5, -0.5], 0.1)
_LAW_CALL = dict(model=_ARM2, q=[0.1, 0.2], qd=[0.1, 0.2], q_d=[0.2, 0.1], qd_d=[0.1, 0.2], qdd_d=[0.1, 0.2],
                 kp=10.0, kv=[1.0, 2.0], gravity=[0.0, -9.81, 0.0])
#: A valid call of each public function, by keyword; each numeric argument in turn is then made bad.
_VALID_CALLS = [
    (ctl.characteristic_roots, dict(m=1.0, b=2.0, k=5.0)),
    (ctl.natural_frequency, dict(m=1.0, k=16.0)),
    (ctl.damping_ratio, dict(m=1.0, b=2.0, k=16.0)),
    (ctl.classify, dict(m=1.0, b=2.0, k=16.0)),
    (ctl.free_response, dict(m=1.0, b=2.0, k=16.0, x0=1.0, xd0=0.0, t=[0.0, 0.5])),
    (ctl.peak_overshoot, dict(zeta=0.5)),
    (ctl.closed_loop, dict(m=1.0, b=1.0, k=1.0, kp=15.0, kv=7.0)),
    (ctl.critical_gains, dict(m=1.0, b=1.0, k=1.0, stiffness=16.0)),
    (ctl.gains_for, dict(m=1.0, b=0.0, k=0.0, wn=10.0, zeta=0.5)),
    (ctl.steady_state_error, dict(kp=10.0, f_dist=2.0, m=2.0, ki=0.0)),
    (ctl.pid_roots, dict(kp=11.0, kv=6.0, ki=6.0)),
    (ctl.pid_is_stable, dict(kp=11.0, kv=6.0, ki=6.0)),
    (ctl.time_grid, dict(duration=1.0, dt=0.25)),
    (ctl.rk4, dict(fun=lambda t, y: -y, y0=[1.0], t=[0.0, 0.5, 1.0])),
    (ctl.pd_control, dict(m=1.0, b=1.0, k=1.0, kp=15.0, kv=7.0, x0=1.0, xd0=0.0, f_dist=0.0, duration=0.1, dt=0.05)),
    (ctl.servo, dict(m=1.0, b=0.0, k=0.0, kp=100.0, kv=20.0, ki=1.0, reference=1.0, x0=0.0, xd0=0.0, f_dist=0.0,
                     model=(1.0, 0.0, 0.0), duration=0.1, dt=0.05)),
    (ctl.computed_torque_law, _LAW_CALL),
    (ctl.feedforward_law, _LAW_CALL),
    (ctl.computed_torque, dict(arm=_ARM2, reference=_PATH2, kp=10.0, kv=[1.0, 2.0], q0=[0.1, 0.2], qd0=[0.1, 0.2],
                               model=_ARM2, law="feedforward", gravity=[0.0, -9.81, 0.0], duration=0.1, dt=0.05)),
]
_NOT_NUMBERS = {"fun", "model", "arm", "law"}
#: Arguments that take any shape: free_response's t and rk4's y0.
_ANY_SHAPE = {("free_response", "t"), ("rk4", "y0")}


@pytest.mark.parametrize("f, kwargs", valid_calls_params(_VALID_CALLS))
def test_each_valid_call_of_the_message_table_runs(f, kwargs):
    f(**kwargs)


@pytest.mark.parametrize("f, kwargs, name, bad", bad_arguments(_VALID_CALLS, _NOT_NUMBERS, _ANY_SHAPE))
def test_every_bad_argument_is_named_first_in_its_message(f, kwargs, name, bad):
    assert_named_first(f, kwargs, name, bad)


def test_the_arm_model_law_and_reference_of_computed_torque_are_named_in_their_messages():
    from robolib.models import planar_3link

    kw = dict(_VALID_CALLS[-1][1])
    with pytest.raises(TypeError, match=r"^arm must be a SerialArm, got str$"):
        ctl.computed_torque(**{**kw, "arm": "the arm"})
    with pytest.raises(TypeError, match=r"^model must be a SerialArm, got str$"):
        ctl.computed_torque(**{**kw, "model": "the arm"})
    with pytest.raises(ValueError, match=r"^model must have the arm's 2 joints, got 3$"):
        ctl.computed_torque(**{**kw, "model": planar_3link(1.0, 1.0, 1.0)})
    with pytest.raises(ValueError, match=r"^law must be 'computed-torque' or 'feedforward', got 'pid'$"):
        ctl.computed_torque(**{**kw, "law": "pid"})
    with pytest.raises(TypeError) as err:
        ctl.computed_torque(**{**kw, "reference": 1.0})
    assert str(err.value) == "reference must be a callable t -> (q_d, qd_d, qdd_d), such as a Trajectory"
    for law in (ctl.computed_torque_law, ctl.feedforward_law):
        with pytest.raises(TypeError, match=r"^model must be a SerialArm, got str$"):
            law(**{**_LAW_CALL, "model": "arm"})


def test_servo_names_a_model_that_is_not_three_numbers():
    with pytest.raises(ValueError, match=r"^model must be \(m, b, k\), got \(1, 2\)$"):
        ctl.servo(1.0, 0.0, 0.0, 10.0, 5.0, model=(1, 2))


def _bad_output(j, value):
    """A reference for t -> (x_d, x_d', x_d'') = (t, 1, 0) whose output j is replaced by value(t)."""

    def reference(t):
        out = [np.asarray(t, dtype=float), np.ones_like(t), np.zeros_like(t)]
        out[j] = value(t)
        return tuple(out)

    return reference


@pytest.mark.parametrize("j, name", [(0, "x_d"), (1, "xd_d"), (2, "xdd_d")])
def test_a_bad_reference_output_is_named_in_the_message(j, name):
    cases = [
        (lambda t: "x", TypeError, "must be numeric"),
        (lambda t: np.full(np.shape(t), np.nan), ValueError, "must be finite"),
        (lambda t: np.zeros(3), ValueError, r"must start with the shape of t"),
    ]
    for value, exc, words in cases:
        with pytest.raises(exc, match=rf"^reference\(t\)'s {name} {words}"):
            ctl.servo(1.0, 0.0, 0.0, 100.0, 20.0, reference=_bad_output(j, value), duration=0.01, dt=0.005)


def test_a_reference_must_return_a_tuple_of_three():
    """The docstring: TypeError if reference(t) 'does not return a tuple of three arrays' (a list does not do)."""
    for ref in (lambda t: [t, np.ones_like(t), np.zeros_like(t)], lambda t: (t, np.ones_like(t))):
        with pytest.raises(TypeError, match=r"^reference\(t\) must return a tuple \(x_d, xd_d, xdd_d\)$"):
            ctl.servo(1.0, 0.0, 0.0, 100.0, 20.0, reference=ref, duration=0.01, dt=0.005)


@pytest.mark.parametrize("name", ["q0", "qd0"])
@pytest.mark.parametrize("value", [[0.1, 0.2, 0.3], [[0.1, 0.2]]])
def test_computed_torque_names_an_initial_state_of_the_wrong_shape(name, value):
    """Found by the message table: numpy's reshape used to refuse a wrong size without naming the argument."""
    kw = dict(_VALID_CALLS[-1][1])
    with pytest.raises(ValueError, match=rf"^{name} must have shape \(2,\), got shape {re.escape(str(np.shape(value)))}$"):
        ctl.computed_torque(**{**kw, name: value})


# ----------------------------------------------------------------------------
# simulations: defaults and every field of the Response
# ----------------------------------------------------------------------------


def _assert_default_grid(r, duration, dt):
    """The grid 0, dt, ..., duration (time_grid's docstring)."""
    n = int(round(duration / dt))
    assert len(r.t) == n + 1
    np.testing.assert_allclose(r.t, np.arange(n + 1) * dt, rtol=0, atol=1e-12)


def test_pd_control_defaults_and_its_response():
    """Defaults xd0 = 0, f_dist = 0, duration = 3 s, dt = 1 ms: the notes' loop (1 + 4t) e^{-4t} (k' = 16, b' = 8)."""
    r = ctl.pd_control(1.0, 1.0, 1.0, 15.0, 7.0, x0=1.0)
    _assert_default_grid(r, 3.0, 1e-3)
    x = (1 + 4 * r.t) * np.exp(-4 * r.t)  # critically damped, x(0) = 1, x'(0) = 0, worked by hand
    xd = -16 * r.t * np.exp(-4 * r.t)
    np.testing.assert_allclose(r.x, x, rtol=0, atol=1e-9)
    np.testing.assert_allclose(r.xd, xd, rtol=0, atol=1e-8)
    np.testing.assert_allclose(r.f, -15.0 * x - 7.0 * xd, rtol=0, atol=1e-7)  # f = -kp x - kv x' (docstring)
    for a in (r.x_des, r.xd_des, r.xdd_des, r.integral):
        assert a.shape == r.t.shape and not np.any(a)
    assert r.label == "PD regulation"
    assert repr(r) == "Response(PD regulation, 3001 samples over 3 s, x 3001)"


def test_servo_defaults_hold_x_at_zero():
    """Defaults ki = 0, reference None (hold x = 0), f_dist = 0, duration 3 s, dt 1 ms.

    From x0 = 0.5 the error e = -x obeys e'' + 20 e' + 100 e = 0: e = -0.5 (1 + 10 t) e^{-10 t} by hand.
    """
    r = ctl.servo(2.0, 0.5, 3.0, 100.0, 20.0, x0=0.5)
    _assert_default_grid(r, 3.0, 1e-3)
    assert r.label == "PD servo"
    for a in (r.x_des, r.xd_des, r.xdd_des):
        assert a.shape == r.t.shape and not np.any(a)
    np.testing.assert_allclose(r.e, -0.5 * (1 + 10 * r.t) * np.exp(-10 * r.t), rtol=0, atol=1e-9)
    # integral of e from 0 to t, by hand: -0.5 [ (1 - e^{-10t}) / 10 + (1 - (1 + 10 t) e^{-10 t}) / 10 ]
    ez = np.exp(-10 * r.t)
    np.testing.assert_allclose(r.integral, -0.05 * ((1 - ez) + (1 - (1 + 10 * r.t) * ez)), rtol=0, atol=1e-9)
    assert repr(ctl.servo(1.0, 0.0, 0.0, 100.0, 20.0, reference=1.0, x0=0.0, duration=1.0, dt=0.01)) == (
        "Response(PD servo, 101 samples over 1 s, x 101)")  # the Response docstring's example


def _sine(t, amplitude=0.3, w=5.0):
    """x_d = A sin(w t) and its derivatives, by hand."""
    t = np.asarray(t, dtype=float)
    return amplitude * np.sin(w * t), amplitude * w * np.cos(w * t), -amplitude * w * w * np.sin(w * t)


def test_servo_starts_on_the_reference_by_default():
    """x(0) = x_d(0) = 0 and x'(0) = x_d'(0) = A w = 1.5 by default, so with an exact model e stays 0."""
    r = ctl.servo(1.5, 0.4, 3.0, 64.0, 16.0, reference=_sine, duration=1.0, dt=0.01)
    assert r.x[0] == 0.0 and r.xd[0] == 1.5
    assert np.max(np.abs(r.e)) < 1e-6 and np.max(np.abs(r.ed)) < 1e-5  # RK4's truncation error only


def test_servo_matches_solve_ivp_in_every_field():
    """A model error in all of m, b, k, an integral term, a disturbance and an off-reference start, against
    solve_ivp of the plant m x'' + b x' + k x = f - f_dist under f = m^ f' + b^ x' + k^ x (the docstring)."""
    m, b, k, kp, kv, ki, f_dist = 1.5, 0.4, 3.0, 64.0, 16.0, 0.5, 0.7
    mh, bh, kh = 1.2, 0.9, 2.0

    def force(t, x, v, z):
        xr, vr, ar = _sine(t)
        return mh * (ar + kv * (vr - v) + kp * (xr - x) + ki * z) + bh * v + kh * x

    def f(t, y):
        x, v, z = y
        return [v, (force(t, x, v, z) - f_dist - b * v - k * x) / m, _sine(t)[0] - x]

    r = ctl.servo(m, b, k, kp, kv, ki=ki, reference=_sine, x0=0.1, xd0=-0.2, f_dist=f_dist, model=(mh, bh, kh),
                  duration=2.0, dt=2e-3)
    ref = solve_ivp(f, (0, 2), [0.1, -0.2, 0.0], t_eval=r.t, rtol=1e-11, atol=1e-12, method="DOP853").y
    np.testing.assert_allclose(r.x, ref[0], rtol=0, atol=1e-8)
    np.testing.assert_allclose(r.xd, ref[1], rtol=0, atol=1e-7)
    np.testing.assert_allclose(r.integral, ref[2], rtol=0, atol=1e-9)
    for got, want in zip((r.x_des, r.xd_des, r.xdd_des), _sine(r.t)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    np.testing.assert_allclose(r.f, force(r.t, *ref), rtol=0, atol=1e-5)
    assert r.label == "PID servo"  # any ki > 0, here 0.5


def test_servo_gains_are_checked_as_the_unit_mass_loop():
    """b' = kv and k' = kp must not be negative whatever the plant's b, k (docstring); zero is allowed."""
    for kp, kv, word in [(10.0, -0.5, "kv"), (-0.5, 10.0, "kp")]:
        with pytest.raises(ValueError, match=rf"^{word} = -0.5 makes"):
            ctl.servo(1.0, 5.0, 5.0, kp, kv, duration=0.01, dt=0.005)
    r = ctl.servo(1.0, 0.0, 0.0, 0.0, 0.0, reference=None, x0=0.2, xd0=0.0, duration=0.01, dt=0.005)
    np.testing.assert_allclose(r.x, 0.2, rtol=0, atol=1e-15)  # no gain, no force: the block stays put


def test_response_repr_names_the_servo_its_samples_span_and_shape():
    t = np.array([0.0, 0.25, 0.5])
    z = np.zeros((3, 2))
    r = ctl.Response(t, z, z, z, z, z, z, z)
    assert repr(r) == "Response(servo, 3 samples over 0.5 s, x 3x2)"  # an unlabelled Response is a "servo"
    r = ctl.Response(t, z, z, z, z, z, z, z, label="PD servo")
    assert repr(r) == "Response(PD servo, 3 samples over 0.5 s, x 3x2)"


def test_computed_torque_duration_defaults_to_one_and_a_half_tf_and_dt_to_5_ms(arm):
    """Docstring: duration 1.5 reference.tf (1.5 s without a tf), dt 0.005 s, law computed-torque."""
    path = ctl.quintic_trajectory([0.0, 0.0], [0.5, -0.5], 0.4)
    r = ctl.computed_torque(arm, path, kp=100.0, kv=20.0)
    _assert_default_grid(r, 0.6, 0.005)
    assert r.label == "computed-torque"
    no_tf = ctl.computed_torque(arm, lambda t: path(t), kp=100.0, kv=20.0)
    _assert_default_grid(no_tf, 1.5, 0.005)


def test_feedforward_simulation_matches_solve_ivp_in_every_field(arm):
    """law="feedforward" with a wrong model, per-joint gains and an off-path start (q0 and qd0), against solve_ivp
    of tau = M^(q_d) q_d'' + V^ + G^ (Newton-Euler on the model) + Kp e + Kv e' driving the true arm."""
    from scipy.integrate import cumulative_trapezoid

    from robolib import dynamics
    model = planar_2link(1.0, 0.8, 2.0, 1.2)
    path = ctl.quintic_trajectory([0.0, 0.0], [1.0, -0.5], 0.5)
    kp, kv = np.array([100.0, 64.0]), np.array([20.0, 16.0])
    q0, qd0 = np.array([0.1, -0.05]), np.array([0.3, -0.2])

    def tau(t, q, qd):
        qr, vr, ar = (np.reshape(a, 2) for a in path(np.array([t])))
        return dynamics.newton_euler(model, qr, vr, ar, gravity=G) + kp * (qr - q) + kv * (vr - qd)

    def f(t, y):
        q, qd = y[:2], y[2:]
        return np.concatenate([qd, dynamics.forward_dynamics(arm, q, qd, tau(t, q, qd), G)])

    r = ctl.computed_torque(arm, path, kp=kp, kv=kv, q0=q0, qd0=qd0, model=model, law="feedforward",
                            duration=0.5, dt=0.0025)
    ref = solve_ivp(f, (0, 0.5), np.concatenate([q0, qd0]), t_eval=r.t, rtol=1e-10, atol=1e-12, method="DOP853").y
    np.testing.assert_allclose(r.q, ref[:2].T, rtol=0, atol=1e-7)
    np.testing.assert_allclose(r.qd, ref[2:].T, rtol=0, atol=5e-6)  # RK4: 2.9e-5 at dt = 5 ms, 1.6e-6 at 2.5 ms
    for got, want in zip((r.x_des, r.xd_des, r.xdd_des), path(r.t)):
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
    assert r.f.shape == (201, 2)
    want = np.array([tau(t, q, qd) for t, q, qd in zip(r.t, r.q, r.qd)])
    np.testing.assert_allclose(r.f, want, rtol=0, atol=1e-9)
    # the running integral of e = q_d - q, trapezoidal (scipy's), from 0
    np.testing.assert_allclose(r.integral, cumulative_trapezoid(path(r.t)[0] - ref[:2].T, r.t, axis=0, initial=0),
                               rtol=0, atol=1e-8)
    assert r.label == "feedforward"
    assert repr(r) == "Response(feedforward, 201 samples over 0.5 s, x 201x2)"


def test_gains_for_defaults_to_critical_damping():
    """zeta = 1 by default: kp = wn^2 = 100 and kv = 2 wn = 20 for the unit mass (the docstring's example)."""
    assert ctl.gains_for(1, 0, 0, 10) == (100.0, 20.0)
    assert ctl.gains_for(2, 1, 3, 5) == (2 * 25 - 3, 2 * 2 * 5 - 1)  # m wn^2 - k, 2 zeta m wn - b, by hand


def test_pid_roots_are_complex_and_ordered_as_documented():
    """(s + 1)(s + 2)(s + 3) and (s + 2)(s^2 + 2 s + 5), the docstring's factorizations: a complex array even
    for real roots, by decreasing real part, and of a pair the positive imaginary part first."""
    r = ctl.pid_roots(11, 6, 6)
    assert r.dtype == np.complex128
    np.testing.assert_allclose(r, [-1.0, -2.0, -3.0], rtol=0, atol=1e-9)
    r = ctl.pid_roots(9, 4, 10)
    np.testing.assert_allclose(r, [-1 + 2j, -1 - 2j, -2.0], rtol=0, atol=1e-9)


def test_characteristic_roots_print_as_in_their_docstring():
    """The docstring's three examples, printed: the repeated root as two equal roots with +0 imaginary parts."""
    assert repr(ctl.characteristic_roots(1, 5, 6)) == "array([-2.+0.j, -3.+0.j])"
    assert repr(ctl.characteristic_roots(1, 2, 5)) == "array([-1.+2.j, -1.-2.j])"
    assert repr(ctl.characteristic_roots(1, 8, 16)) == "array([-4.+0.j, -4.+0.j])"


def test_pd_control_disturbance_pushes_towards_minus_x():
    """f_dist is subtracted in the plant (docstring): with k' = 16, b' = 8, y = x + f_dist / k' obeys
    y'' + 8 y' + 16 y = 0 from y(0) = 0.25, y'(0) = 0, so x = -0.25 + 0.25 (1 + 4t) e^{-4t} (by hand)."""
    r = ctl.pd_control(1.0, 1.0, 1.0, 15.0, 7.0, x0=0.0, f_dist=4.0, duration=2.0, dt=1e-3)
    np.testing.assert_allclose(r.x, -0.25 + 0.25 * (1 + 4 * r.t) * np.exp(-4 * r.t), rtol=0, atol=1e-9)
