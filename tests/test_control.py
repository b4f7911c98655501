"""Tests of robolib.control: the analytic facts of Chapter 9 checked against simulation.

The independent references are numpy's polynomial roots, scipy's
``solve_ivp`` (an adaptive Runge-Kutta integrator we did not write), finite
differences, and the closed-form results of Craig Sec. 9.2-9.7 derived by hand.
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from robolib import control as ctl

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
    from robolib.models import planar_2link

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
    from robolib.models import planar_2link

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
    from robolib.models import planar_2link

    exact = ctl.computed_torque(arm, path, kp=0.0, kv=0.0, law="feedforward", duration=1.0, dt=0.0025)
    assert np.max(np.abs(exact.e)) < 1e-6
    model = planar_2link(1.0, 0.8, 2.0, 1.5 * 0.9)
    wrong = ctl.computed_torque(arm, path, kp=0.0, kv=0.0, law="feedforward", model=model, duration=1.0, dt=0.0025)
    assert np.max(np.abs(wrong.e)) > 0.05
    fed_back = ctl.computed_torque(arm, path, kp=400.0, kv=40.0, law="feedforward", model=model, duration=1.0, dt=0.0025)
    assert np.max(np.abs(fed_back.e)) < 0.2 * np.max(np.abs(wrong.e))


def test_computed_torque_matches_solve_ivp(arm, path):
    from robolib import dynamics
    from robolib.models import planar_2link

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
    from robolib.models import planar_2link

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
    from robolib.models import planar_2link

    args = {"model": planar_2link(1, 1), "q": [0, 0], "qd": [0, 0], "q_d": [0, 0], "qd_d": [0, 0], "qdd_d": [0, 0],
            "kp": 10.0, "kv": 2.0, **kw}
    for law in (ctl.computed_torque_law, ctl.feedforward_law):
        with pytest.raises(exc, match=word):
            law(**args)

