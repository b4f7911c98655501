"""Tests of robolib.force: the facts of Chapter 11 checked against independent references.

The references are sympy (the closed loops derived here from the plant and
the law), scipy's ``solve_ivp`` (an adaptive integrator we did not write) on
plants and laws written out again in this file, numpy's polynomial roots,
finite differences, and rest states solved here by hand.  Every comparison
states its absolute tolerance (rtol = 0).
"""

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from robolib import dynamics
from robolib import force as fo
from robolib.control import quintic_trajectory
from robolib.kinematics import fk
from robolib.models import planar_2link, planar_3link, puma560
from robolib.velocity import jacobian

G = (0.0, -9.81, 0.0)
ARM = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
TABLE = fo.Wall((0.0, -0.5), (0.0, -1.0), 1e4)


# ----------------------------------------------------------------------------
# natural and artificial constraints, the selection matrix
# ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "name, position_axes",
    [
        # the crank's handle moves only along its circle (y) and spins on its own axis (rz)
        ("crank", ["y", "rz"]),
        # a peg on a surface slides in the surface's plane (x, y) and turns about the normal (rz)
        ("peg-sliding", ["x", "y", "rz"]),
        # a peg in a round hole slides along the hole (z) and turns about it (rz)
        ("peg-insertion", ["z", "rz"]),
        ("wall", ["x"]),
    ],
)
def test_craig_tasks_select_position_where_the_hand_is_free_to_move(name, position_axes):
    task = fo.task_constraints(name)
    S = task.selection_matrix()
    expected = np.diag([1.0 if a in position_axes else 0.0 for a in task.axes])
    assert np.array_equal(S, expected)
    assert list(task.position_axes) == position_axes
    assert sorted(task.force_axes + task.position_axes) == sorted(task.axes)


@pytest.mark.parametrize("name", list(fo.TASKS))
def test_every_axis_has_one_natural_and_one_artificial_constraint_on_complementary_quantities(name):
    task = fo.TASKS[name]
    for axis, natural, artificial, controlled in task.rows():
        lhs_n, lhs_a = natural.split(" = ")[0], artificial.split(" = ")[0]
        motion = {"v", "ω"}
        assert (lhs_n[0] in motion) != (lhs_a[0] in motion), (axis, natural, artificial)
        assert natural.endswith("= 0")
        # the controlled quantity is the artificial one
        assert controlled == ("position" if lhs_a[0] in motion else "force")
    text, page = str(task), task._repr_html_()
    assert task.name in text and "<table" in page and page.count("<tr>") == len(task.axes) + 1


kinds = st.lists(st.sampled_from(["velocity", "force"]), min_size=1, max_size=6)


@settings(deadline=None)
@given(kinds)
def test_the_selection_matrix_is_a_diagonal_projector_and_i_minus_s_its_complement(natural):
    S = fo.selection_matrix(natural)
    Sp = np.eye(len(natural)) - S
    assert np.array_equal(S, np.diag(np.diagonal(S))) and set(np.diagonal(S)) <= {0.0, 1.0}
    assert np.array_equal(S @ S, S) and np.array_equal(Sp @ Sp, Sp) and np.array_equal(S @ Sp, np.zeros_like(S))
    assert np.trace(S) == natural.count("force")
    task = fo.TaskConstraints("t", fo.AXES[: len(natural)], natural, [0] * len(natural))
    assert np.array_equal(task.selection_matrix(), S)


@settings(deadline=None)
@given(st.lists(st.sampled_from(["velocity", "force"]), min_size=2, max_size=2), st.floats(-math.pi, math.pi))
def test_the_selection_matrix_in_the_base_frame_is_a_symmetric_projector_of_the_same_rank(natural, angle):
    S = fo.selection_matrix(natural)
    c, s = math.cos(angle), math.sin(angle)
    R = np.array([[c, -s], [s, c]])
    S0 = fo.selection_in_base(S, R)
    assert np.allclose(S0, S0.T, rtol=0, atol=1e-15)
    assert np.allclose(S0 @ S0, S0, rtol=0, atol=1e-14)
    assert abs(np.trace(S0) - np.trace(S)) < 1e-14
    # it passes the position-controlled axis of {C}, written in {0}, and stops the other
    for i in range(2):
        assert np.allclose(S0 @ R[:, i], S[i, i] * R[:, i], rtol=0, atol=1e-14)


def test_selection_in_base_rotates_both_halves_of_a_six_axis_selection():
    from robolib.transforms import rotz

    S = fo.task_constraints("peg-sliding").selection_matrix()
    R = rotz(0.7)
    S0 = fo.selection_in_base(S, R)
    twist = np.concatenate([R @ [1.0, 0.0, 0.0], R @ [0.0, 0.0, 1.0]])  # slide along X_C, turn about Z_C
    assert np.allclose(S0 @ twist, twist, rtol=0, atol=1e-14)
    push = np.concatenate([R @ [0.0, 0.0, 1.0], R @ [1.0, 0.0, 0.0]])  # along Z_C, about X_C: force-controlled
    assert np.allclose(S0 @ push, 0.0, rtol=0, atol=1e-14)


@pytest.mark.parametrize(
    "args, error, match",
    [
        (("t", ("x", "y"), ("force",), (0, 0)), ValueError, "one entry per axis"),
        (("t", ("x", "x"), ("force", "force"), (0, 0)), ValueError, "must not repeat"),
        (("t", ("x", "w"), ("force", "force"), (0, 0)), ValueError, "axes must be taken from"),
        (("t", ("x",), ("position",), (0,)), ValueError, "natural constraint on axis 'x'"),
        (("t", (), (), ()), ValueError, "at least one"),
        (("t", "xy", ("force", "force"), (0, 0)), TypeError, "axes must be a sequence"),
        ((3, ("x",), ("force",), (0,)), TypeError, "name must be a string"),
        (("t", ("x",), ("force",), (float("nan"),)), ValueError, "finite"),
    ],
)
def test_task_constraints_reject_bad_input(args, error, match):
    with pytest.raises(error, match=match):
        fo.TaskConstraints(*args)


def test_selection_functions_reject_bad_input():
    with pytest.raises(ValueError, match="crank, peg-sliding"):
        fo.task_constraints("screw")
    with pytest.raises(ValueError, match=r"natural\[1\]"):
        fo.selection_matrix(["force", "position"])
    with pytest.raises(TypeError, match="natural must be"):
        fo.selection_matrix("force")
    with pytest.raises(ValueError, match="diagonal with ones and zeros"):
        fo.selection_in_base([[1.0, 0.5], [0.0, 0.0]], np.eye(2))
    with pytest.raises(ValueError, match="orthonormal"):
        fo.selection_in_base(np.eye(2), [[1.0, 0.1], [0.0, 1.0]])
    with pytest.raises(ValueError, match=r"R_0_C must have shape \(3, 3\)"):
        fo.selection_in_base(np.eye(6), np.eye(6))


# ----------------------------------------------------------------------------
# force control of a mass-spring system
# ----------------------------------------------------------------------------


def sympy_error_equation(feedforward):
    """The force error's equation, derived from m x'' + k_e x = f - f_dist and the law, as (b', k', rhs)."""
    t = sp.Symbol("t")
    m, ke, kpf, kvf, fd, fdist = sp.symbols("m k_e k_pf k_vf f_d f_dist", positive=True)
    e = sp.Function("e")(t)
    x = (fd - e) / ke  # f_e = k_e x = f_d - e, with f_d constant
    fe = ke * x
    beta = {"desired": fd, "measured": fe, "none": 0}[feedforward]
    f = m / ke * (kvf * (0 - ke * x.diff(t)) + kpf * (fd - fe)) + beta
    plant = sp.expand((m * x.diff(t, 2) + ke * x - f + fdist) * (-ke / m))  # = e'' + b' e' + k' e - rhs
    b_closed = sp.simplify(plant.coeff(e.diff(t, 2)) ** -1 * plant.coeff(e.diff(t)))
    k_closed = sp.simplify(plant.subs({e.diff(t, 2): 0, e.diff(t): 0}).coeff(e))
    rhs = sp.simplify(-plant.subs({e.diff(t, 2): 0, e.diff(t): 0, e: 0}))
    assert sp.simplify(plant.coeff(e.diff(t, 2)) - 1) == 0
    return (m, ke, kpf, kvf, fd, fdist), b_closed, k_closed, rhs


@pytest.mark.parametrize("feedforward", fo.FEEDFORWARD)
def test_closed_loop_and_steady_state_error_match_a_sympy_derivation(feedforward):
    symbols, b_closed, k_closed, rhs = sympy_error_equation(feedforward)
    rng = np.random.default_rng(11)
    for _ in range(5):
        m, ke, kpf, kvf, fd, fdist = rng.uniform([0.5, 100, 1, 1, 1, -5], [5, 1e5, 1e3, 200, 50, 5])
        values = dict(zip(symbols, (m, ke, kpf, kvf, fd, fdist)))
        ours = fo.force_closed_loop(m, ke, kpf, kvf, feedforward)
        assert np.allclose(ours, [float(b_closed.subs(values)), float(k_closed.subs(values))], rtol=0, atol=1e-9)
        e_ss = float((rhs / k_closed).subs(values))
        assert abs(fo.force_steady_state_error(m, ke, kpf, fd, fdist, feedforward) - e_ss) < 1e-12 * max(1, abs(e_ss))


def test_steady_state_errors_are_craigs_fractions_of_the_disturbance():
    m, ke, kpf = 2.0, 5000.0, 400.0
    alpha = m * kpf / ke
    assert abs(fo.force_steady_state_error(m, ke, kpf, f_dist=3.0, feedforward="measured") - 3.0 / alpha) < 1e-12
    assert abs(fo.force_steady_state_error(m, ke, kpf, f_dist=3.0) - 3.0 / (1 + alpha)) < 1e-12
    assert abs(fo.force_steady_state_error(m, ke, kpf, f_d=10.0, feedforward="none") - 10.0 / (1 + alpha)) < 1e-12
    assert fo.force_steady_state_error(m, ke, kpf, f_d=10.0) == 0.0


def ivp_mass_spring(m, ke, kpf, kvf, fd, feedforward, t, x0=0.0, xd0=0.0, fdist=0.0, model=None):
    """The plant and Craig's practical law written out again, integrated by solve_ivp."""
    m_hat, ke_hat = (m, ke) if model is None else model

    def rhs(_, y):
        x, v = y
        fe = ke * x
        beta = {"desired": fd, "measured": fe, "none": 0.0}[feedforward]
        f = m_hat * (kpf * (fd - fe) / ke_hat - kvf * v) + beta
        return [v, (f - fdist - ke * x) / m]

    sol = solve_ivp(rhs, (0, t[-1]), [x0, xd0], t_eval=t, rtol=1e-11, atol=1e-13, method="DOP853")
    return ke * sol.y[0]


@pytest.mark.parametrize("feedforward", fo.FEEDFORWARD)
@pytest.mark.parametrize("kvf", [30.0, 200.0])
def test_force_control_follows_solve_ivp_and_the_closed_form(feedforward, kvf):
    m, ke, kpf, fd, fdist = 2.0, 5000.0, 400.0, 10.0, 1.5
    r = fo.force_control(m, ke, kpf, kvf, fd, duration=1.0, dt=5e-4, f_dist=fdist, feedforward=feedforward)
    reference = ivp_mass_spring(m, ke, kpf, kvf, fd, feedforward, r.t, fdist=fdist)
    assert np.max(np.abs(r.f_e - reference)) < 1e-6  # N
    exact = fo.force_step_response(m, ke, kpf, kvf, fd, r.t, f_dist=fdist, feedforward=feedforward)
    assert np.max(np.abs(exact - reference)) < 1e-7
    # the law's output is the actuator force the plant felt
    beta = {"desired": fd, "measured": r.f_e, "none": 0}[feedforward]
    assert np.allclose(r.f, m * (kpf * (fd - r.f_e) / ke - kvf * r.xd) + beta, rtol=0, atol=1e-9)


@pytest.mark.parametrize("feedforward, f_dist", [("desired", 2.0), ("measured", 2.0), ("none", 0.0), ("none", -1.0)])
def test_simulated_force_settles_at_the_analytic_steady_state_error(feedforward, f_dist):
    m, ke, kpf, fd = 1.5, 8000.0, 900.0, 12.0
    alpha = m * kpf / ke
    expected = {"desired": f_dist / (1 + alpha), "measured": f_dist / alpha,
                "none": (fd + f_dist) / (1 + alpha)}[feedforward]
    kvf = fo.critical_force_gains(m, ke, kpf, feedforward)[1]
    r = fo.force_control(m, ke, kpf, kvf, fd, duration=1.5, dt=1e-3, f_dist=f_dist, feedforward=feedforward)
    assert abs(r.e_f[-1] - expected) < 1e-6
    assert abs(ivp_mass_spring(m, ke, kpf, kvf, fd, feedforward, r.t, fdist=f_dist)[-1] - (fd - expected)) < 1e-6


def test_critical_gains_give_a_double_root_and_no_overshoot():
    m, ke, kpf = 2.0, 5000.0, 400.0
    for feedforward in fo.FEEDFORWARD:
        _, kvf = fo.critical_force_gains(m, ke, kpf, feedforward)
        b, k = fo.force_closed_loop(m, ke, kpf, kvf, feedforward)
        roots = np.roots([1.0, b, k])
        assert abs(roots[0] - roots[1]) < 1e-5 * abs(roots[0]) and np.all(roots.real < 0)
    kvf = fo.critical_force_gains(m, ke, kpf)[1]
    r = fo.force_control(m, ke, kpf, kvf, 10.0, duration=0.5, dt=2e-4)
    assert r.f_e.max() <= 10.0 + 1e-9
    # the error (1 + w t) e^(-w t) of a double root at -w falls below 2 % at the root of (1 + u) e^-u = 0.02
    w = kvf / 2
    u = 5.8335  # (1 + u) e^-u = 0.02 at u = 5.8335..., solved below
    assert abs((1 + u) * math.exp(-u) - 0.02) < 1e-5
    t_settle = r.t[np.argmax(np.abs(r.e_f) < 0.2)]
    assert abs(t_settle - u / w) <= 2e-4 + 1e-9


@pytest.mark.parametrize("kvf", [20.0, 60.0])
def test_overshoot_and_period_are_those_the_roots_predict(kvf):
    m, ke, kpf, fd = 2.0, 5000.0, 400.0, 10.0
    s1 = max(np.roots([1.0, kvf, kpf + ke / m]), key=lambda r: r.imag)  # the loop with beta = f_d
    zeta = -s1.real / abs(s1)
    r = fo.force_control(m, ke, kpf, kvf, fd, duration=1.0, dt=1e-4)
    overshoot = (r.f_e.max() - fd) / fd
    assert abs(overshoot - math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2))) < 1e-4
    assert abs(r.t[np.argmax(r.f_e)] - math.pi / s1.imag) <= 1e-4 + 1e-12


def test_a_wrong_stiffness_estimate_scales_the_force_gain():
    # the law with k_e^ in place of k_e: e'' + kvf e' + (kpf k_e / k_e^ + k_e / m) e = 0, derived by hand
    m, ke, ke_hat, kpf, kvf, fd = 2.0, 5000.0, 2500.0, 400.0, 30.0, 10.0
    r = fo.force_control(m, ke, kpf, kvf, fd, duration=0.5, dt=5e-4, model=(m, ke_hat))
    reference = ivp_mass_spring(m, ke, kpf, kvf, fd, "desired", r.t, model=(m, ke_hat))
    assert np.max(np.abs(r.f_e - reference)) < 1e-6
    k_closed = kpf * ke / ke_hat + ke / m
    s1 = max(np.roots([1.0, kvf, k_closed]), key=lambda z: z.imag)
    assert abs(r.t[np.argmax(r.f_e)] - math.pi / s1.imag) <= 5e-4


def test_force_law_values_by_hand():
    # f = m (kpf e_f / k_e - kvf x') + beta
    law = lambda f_e, xd, f_d, **kw: fo.force_law(f_e, xd, f_d, 2.0, 5000.0, 400.0, 40.0, **kw)  # noqa: E731
    assert law(8.0, 0.01, 10.0) == pytest.approx(2 * (400 * 2 / 5000 - 0.4) + 10, abs=1e-12)
    assert law(8.0, 0.0, 10.0, feedforward="measured") == pytest.approx(0.32 + 8.0, abs=1e-12)
    assert law(8.0, 0.0, 10.0, feedforward="none") == pytest.approx(0.32, abs=1e-12)
    # a desired force ramping at 100 N/s with no motion: the damping term sees e_f' = 100 N/s
    assert law(10.0, 0.0, 10.0, fd_dot=100.0) == pytest.approx(2 / 5000 * 40 * 100 + 10, abs=1e-12)
    assert law(10.0, 0.0, 10.0, fd_ddot=500.0) == pytest.approx(2 / 5000 * 500 + 10, abs=1e-12)


@pytest.mark.parametrize("k_servo, k_e, error", [(1e5, 1e6, 1e-3), (2e4, 1e4, 5e-4), (1e3, 1e7, 2e-3)])
def test_a_position_servo_presses_with_the_series_spring_force(k_servo, k_e, error):
    law = lambda t, x, xd, f_e: k_servo * (error - x) - 2 * math.sqrt(k_servo + k_e) * xd  # noqa: E731 (critically damped)
    r = fo.simulate_mass_spring(1.0, k_e, law, duration=0.4, dt=2e-5 if k_e > 1e6 else 1e-4, contact="unilateral")
    predicted = k_servo * k_e / (k_servo + k_e) * error
    assert abs(r.f_e[-1] - predicted) < 1e-6 * predicted
    assert abs(fo.position_servo_contact_force(k_servo, k_e, error) - predicted) < 1e-9 * predicted
    assert fo.position_servo_contact_force(k_servo, k_e, -error) == 0.0


def test_unilateral_contact_lets_go():
    # pulled away with 5 N, the mass leaves the surface: the unilateral sensor reads 0, the bilateral spring pulls back
    law = lambda t, x, xd, f_e: -5.0  # noqa: E731
    one = fo.simulate_mass_spring(1.0, 1e3, law, duration=0.2, dt=1e-3, contact="unilateral")
    two = fo.simulate_mass_spring(1.0, 1e3, law, duration=0.2, dt=1e-3)
    assert np.all(one.f_e == 0.0) and abs(one.x[-1] + 2.5 * 0.2**2) < 1e-12   # free flight, x = -a t^2 / 2
    assert two.f_e.min() < -9.0                                                # the spring pulled it back


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: fo.force_law(1.0, 0.0, 1.0, 0.0, 1e3, 1.0, 1.0), ValueError, "m must be > 0"),
        (lambda: fo.force_law(1.0, 0.0, 1.0, 1.0, -1e3, 1.0, 1.0), ValueError, "k_e must be > 0"),
        (lambda: fo.force_law("1", 0.0, 1.0, 1.0, 1e3, 1.0, 1.0), TypeError, "f_e"),
        (lambda: fo.force_law(1.0, 0.0, 1.0, 1.0, 1e3, 1.0, 1.0, "f_d"), ValueError, "feedforward"),
        (lambda: fo.force_closed_loop(1.0, 1e3, 1.0, -1.0), ValueError, "kvf"),
        (lambda: fo.force_closed_loop(1.0, 1e3, -2e3, 1.0), ValueError, "k' = -1000 negative"),
        (lambda: fo.force_steady_state_error(1.0, 1e3, 0.0, f_dist=1.0, feedforward="measured"), ValueError, "k' = 0"),
        (lambda: fo.critical_force_gains(1.0, 1e3, -1e3), ValueError, "k' = 0"),
        (lambda: fo.force_step_response(1.0, 1e3, 1.0, 1.0, 1.0, [0.0, float("nan")]), ValueError, "finite"),
        (lambda: fo.position_servo_contact_force(0.0, 1e3, 1e-3), ValueError, "k_servo"),
        (lambda: fo.simulate_mass_spring(1.0, 1e3, 5.0, 1.0), TypeError, "force must be a callable"),
        (lambda: fo.simulate_mass_spring(1.0, 1e3, lambda *a: float("inf"), 1.0), ValueError, "returned inf"),
        (lambda: fo.simulate_mass_spring(1.0, 1e3, lambda *a: 0.0, 1.0, contact="sticky"), ValueError, "contact"),
        (lambda: fo.force_control(1.0, 1e3, 1.0, 1.0, 1.0, model=(1.0,)), ValueError, "model must be"),
        (lambda: fo.force_control(1.0, 1e3, 1.0, 1.0, 1.0, dt=2.0), ValueError, "dt must be <= duration"),
    ],
)
def test_force_control_rejects_bad_input(call, error, match):
    with pytest.raises(error, match=match):
        call()


# ----------------------------------------------------------------------------
# the planar arm's tip, and the wall
# ----------------------------------------------------------------------------

angles = st.floats(-math.pi, math.pi)
rates = st.floats(-3.0, 3.0)


@settings(max_examples=30, deadline=None)
@given(angles, angles, rates, rates)
def test_tip_kinematics_against_fk_the_jacobian_and_a_finite_difference(q1, q2, r1, r2):
    q, qd = np.array([q1, q2]), np.array([r1, r2])
    state = fo.tip_kinematics(ARM, q, qd)
    assert np.allclose(state.p, fk(ARM, q)[:2, 3], rtol=0, atol=1e-12)
    assert np.allclose(state.J, jacobian(ARM, q)[:2], rtol=0, atol=1e-12)
    assert np.allclose(state.v, state.J @ qd, rtol=0, atol=1e-12)
    h = 1e-5  # J' q' = d/dt (J) q' along the motion, by central differences
    Jdot = (jacobian(ARM, q + h * qd)[:2] - jacobian(ARM, q - h * qd)[:2]) / (2 * h)
    assert np.allclose(state.bias, Jdot @ qd, rtol=0, atol=1e-7)


def test_tip_bias_against_the_symbolic_jacobian_derivative():
    from robolib.symbolic.dynamics import planar2_jacobian_dot, planar2_symbols

    sym = planar2_symbols()
    q, qd = np.array([0.4, -1.1]), np.array([0.7, -0.3])
    values = {sym.l1: 1.0, sym.l2: 0.8, sym.th1: q[0], sym.th2: q[1], sym.thd1: qd[0], sym.thd2: qd[1]}
    Jd = np.array(planar2_jacobian_dot().subs(values).evalf(), dtype=float)
    assert np.allclose(fo.tip_kinematics(ARM, q, qd).bias, Jd @ qd, rtol=0, atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.floats(0.25, 1.75), st.floats(-math.pi, math.pi), st.sampled_from([1, -1]))
def test_planar2_ik_reaches_the_point_with_the_elbow_asked_for(r, phi, elbow):
    p = r * np.array([math.cos(phi), math.sin(phi)])
    q = fo.planar2_ik(ARM, p, elbow)
    assert np.allclose(fk(ARM, q)[:2, 3], p, rtol=0, atol=1e-10)
    assert np.sign(math.sin(q[1])) == elbow or abs(math.sin(q[1])) < 1e-9


def test_wall_frame_is_right_handed_and_its_force_only_pushes():
    from robolib._validate import as_rotation

    for normal in [(0.0, -1.0), (1.0, 0.0), (0.6, 0.8), (-3.0, 4.0)]:
        wall = fo.Wall((0.3, -0.2), normal, 5e3)
        as_rotation(wall.R_0_C)  # proper: orthonormal with det +1
        assert np.allclose(wall.R_0_C[:2, 1], np.array(normal) / np.hypot(*normal), rtol=0, atol=1e-15)
        inside = wall.point_at(0.4, 0.002)
        assert wall.coordinates(inside) == pytest.approx((0.4, 0.002), abs=1e-15)
        assert wall.force(inside) == pytest.approx(10.0, abs=1e-9)
        assert wall.force(wall.point_at(0.4, -0.002)) == 0.0


def test_contact_torque_is_minus_j_transpose_times_the_walls_push():
    wall = fo.Wall((1.2, 0.0), (0.8, -0.6), 2e4)
    q = fo.planar2_ik(ARM, wall.point_at(0.1, 0.0015), -1)
    J = jacobian(ARM, q)[:2]
    push_on_hand = -2e4 * 0.0015 * np.array([0.8, -0.6])
    assert np.allclose(fo.contact_torque(ARM, q, wall), J.T @ push_on_hand, rtol=0, atol=1e-9)
    # the same through Newton-Euler: a tip force f_tip (what the hand exerts, in the tool frame) adds J^T F
    R_0_T = fk(ARM, q)[:3, :3]
    f_tip = R_0_T.T @ np.append(-push_on_hand, 0.0)
    tau_ne = dynamics.newton_euler(ARM, q, [0, 0], [0, 0], (0, 0, 0), f_tip=f_tip)
    assert np.allclose(-fo.contact_torque(ARM, q, wall), tau_ne, rtol=0, atol=1e-9)


# ----------------------------------------------------------------------------
# the hybrid law at one instant
# ----------------------------------------------------------------------------

WALLS = [TABLE, fo.Wall((1.1, 0.2), (0.9, 0.3), 2e4)]


def tip_acceleration(arm, q, qd, tau, wall):
    """What the arm does under tau and the wall's push, from forward dynamics: J q'' + J' q'."""
    total = tau + fo.contact_torque(arm, q, wall)
    qdd = dynamics.forward_dynamics(arm, q, qd, total, G)
    state = fo.tip_kinematics(arm, q, qd)
    return state.J @ qdd + state.bias


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(WALLS), st.floats(0.0, 0.003), st.floats(-0.3, 0.3), rates, rates, st.floats(0.0, 30.0))
def test_with_the_measured_force_fed_forward_the_hand_accelerates_exactly_as_the_servos_ask(wall, depth, s, r1, r2, fd):
    q = fo.planar2_ik(ARM, wall.point_at(0.25 + s, depth), -1)
    qd = np.array([r1, r2])
    state = fo.tip_kinematics(ARM, q, qd)
    fe = wall.force(state.p)
    p_d, v_d, a_d = state.p + [0.01, -0.02], [0.1, 0.2], [1.0, -2.0]
    kp, kv, kpf, kvf = 400.0, 40.0, 900.0, 60.0
    tau = fo.hybrid_law(ARM, q, qd, fe, p_d, v_d, a_d, fd, wall, kp, kv, kpf, kvf, feedforward="measured")
    acc = tip_acceleration(ARM, q, qd, tau, wall)
    t, n = wall.tangent, wall.normal
    along = t @ a_d + kv * (t @ (np.array(v_d) - state.v)) + kp * (t @ (p_d - state.p))
    into = kpf / wall.stiffness * (fd - fe) - kvf * (n @ state.v)
    assert np.allclose(acc, along * t + into * n, rtol=0, atol=1e-8)


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(WALLS), st.floats(0.0, 0.003), rates, rates, st.floats(0.0, 30.0))
def test_with_the_desired_force_fed_forward_the_force_error_acts_through_the_inverse_cartesian_mass(wall, depth, r1, r2, fd):
    q = fo.planar2_ik(ARM, wall.point_at(0.2, depth), -1)
    qd = np.array([r1, r2])
    state = fo.tip_kinematics(ARM, q, qd)
    fe = wall.force(state.p)
    kpf, kvf = 100.0, 80.0
    tau = fo.hybrid_law(ARM, q, qd, fe, state.p, state.v, [0, 0], fd, wall, 400.0, 40.0, kpf, kvf)
    acc = tip_acceleration(ARM, q, qd, tau, wall)
    n = wall.normal
    Lambda_inv = state.J @ np.linalg.solve(dynamics.mass_matrix(ARM, q), state.J.T)
    servo = (kpf / wall.stiffness * (fd - fe) - kvf * (n @ state.v)) * n
    assert np.allclose(acc, servo + Lambda_inv @ n * (fd - fe), rtol=0, atol=1e-8)


def test_hybrid_law_with_the_identity_selection_is_cartesian_computed_torque():
    q, qd = np.array([0.3, -1.2]), np.array([0.4, 0.1])
    state = fo.tip_kinematics(ARM, q, qd)
    p_d, v_d, a_d = state.p + [0.02, 0.01], [0.3, -0.1], [0.5, 0.2]
    tau = fo.hybrid_law(ARM, q, qd, 7.0, p_d, v_d, a_d, 10.0, TABLE, 100.0, 20.0, 50.0, 10.0, selection=np.eye(2))
    a_star = np.array(a_d) + 20.0 * (np.array(v_d) - state.v) + 100.0 * (p_d - state.p)
    M = dynamics.mass_matrix(ARM, q)
    expected = M @ np.linalg.solve(state.J, a_star - state.bias) + dynamics.newton_euler(ARM, q, qd, [0, 0], G)
    assert np.allclose(tau, expected, rtol=0, atol=1e-9)


def test_impedance_law_is_a_spring_and_damper_at_the_hand_plus_gravity():
    wall = WALLS[1]
    q, qd = np.array([0.2, -1.0]), np.array([0.3, -0.2])
    state = fo.tip_kinematics(ARM, q, qd)
    p_d, v_d = state.p + [0.004, -0.003], [0.05, 0.0]
    K, B = np.array([3000.0, 1500.0]), np.array([80.0, 50.0])
    tau = fo.impedance_law(ARM, q, qd, p_d, v_d, wall, K, B)
    R = wall.axes
    F = R @ (K * (R.T @ (p_d - state.p)) + B * (R.T @ (np.array(v_d) - state.v)))
    assert np.allclose(tau, state.J.T @ F + dynamics.gravity_terms(ARM, q, G), rtol=0, atol=1e-9)


# ----------------------------------------------------------------------------
# the wall task, simulated
# ----------------------------------------------------------------------------

MOVE = quintic_trajectory(0.6, 1.1, 1.0)


def delayed(t):
    return MOVE(np.asarray(t) - 0.3)


def lam_nn(arm, q, wall):
    Jn = fo.tip_kinematics(arm, q, [0, 0]).J.T @ wall.normal
    return float(Jn @ np.linalg.solve(dynamics.mass_matrix(arm, q), Jn))


def test_hybrid_with_measured_feedforward_follows_both_error_equations_exactly():
    kpf = 2500.0  # the force error obeys e'' + 100 e' + 2500 e = 0: a double root at -50, from e(0) = f_d
    run = fo.wall_task(ARM, TABLE, delayed, f_d=10.0, kpf=kpf, kvf=100.0, feedforward="measured", duration=1.5, dt=0.001)
    predicted = 10.0 * (1 + 50 * run.t) * np.exp(-50 * run.t)
    assert np.max(np.abs(run.e_f - predicted)) < 1e-3      # N, the RK4 steps' error at 1 ms
    assert np.max(np.abs(run.e_s)) < 1e-8                  # m: started on the path, and decoupled
    assert run.s[-1] == pytest.approx(1.1, abs=1e-8) and np.all(run.d >= 0)


def test_hybrid_with_desired_feedforward_settles_as_its_roots_predict():
    run = fo.wall_task(ARM, TABLE, delayed, f_d=10.0, kpf=100.0, duration=1.5, dt=0.001)
    q0 = fo.planar2_ik(ARM, TABLE.point_at(0.6), -1)
    k_closed = 100.0 + TABLE.stiffness * lam_nn(ARM, q0, TABLE)        # kpf + k_e lambda
    w = math.sqrt(k_closed)                                             # kvf = 2 w: critically damped
    early = run.t < 0.25                                                # the arm barely moves before the slide
    predicted = 10.0 * (1 + w * run.t) * np.exp(-w * run.t)
    assert np.max(np.abs(run.e_f[early] - predicted[early])) < 0.02    # N; lambda changes as the tip sinks 1 mm
    assert np.max(np.abs(run.e_f[run.t > 0.3])) < 1e-3                 # and the slide does not disturb it
    assert np.max(np.abs(run.e_s)) < 2e-3                               # the force's rise leaks into the slide


def test_hybrid_simulation_agrees_with_solve_ivp():
    wall = WALLS[1]
    kw = dict(f_d=8.0, kpf=200.0, kvf=120.0, kp=400.0, kv=40.0)
    move = quintic_trajectory(0.1, 0.3, 0.5)
    run = fo.wall_task(ARM, wall, move, duration=0.6, dt=0.001, elbow=-1, **kw)
    q0 = fo.planar2_ik(ARM, wall.point_at(0.1), -1)

    def rhs(t, y):
        q, qd = y[:2], y[2:]
        s, sd, sdd = (float(a) for a in move(t))
        state = fo.tip_kinematics(ARM, q, qd)
        fe = wall.force(state.p)
        tau = fo.hybrid_law(ARM, q, qd, fe, wall.point_at(s), sd * wall.tangent, sdd * wall.tangent, kw["f_d"], wall,
                            kw["kp"], kw["kv"], kw["kpf"], kw["kvf"])
        return np.concatenate([qd, dynamics.forward_dynamics(ARM, q, qd, tau + fo.contact_torque(ARM, q, wall), G)])

    # the wall's force has a kink at first contact, so the adaptive integrator is told the step size that suits it
    sol = solve_ivp(rhs, (0, 0.6), np.concatenate([q0, [0, 0]]), t_eval=run.t[::50], rtol=1e-10, atol=1e-12, max_step=1e-3)
    assert np.max(np.abs(sol.y[:2].T - run.q[::50])) < 1e-7


def test_hybrid_holds_the_force_on_an_arm_heavier_than_its_model():
    heavy = planar_2link(1.0, 0.8, m1=2.0, m2=1.65)  # 10 % more at the tip than the model knows
    run = fo.wall_task(heavy, TABLE, delayed, f_d=10.0, model=ARM, duration=1.8, dt=0.002)
    sliding = run.t > 0.3
    assert np.max(np.abs(run.e_f[sliding])) < 2.0          # N: within 2 N of 10 N while it slides
    assert np.max(np.abs(run.e_s)) < 3e-3                  # m: within 3 mm of the path
    # at rest at the end: the model's missing gravity, Delta F = J^-T (G - G^), is carried by the two servos,
    # Delta F = Lambda^ R a* + Y_C e_f with a* = (kp e_s, kpf e_f / k_e) in {C}: solve for (e_s, e_f)
    q = run.q[-1]
    J = fo.tip_kinematics(heavy, q, [0, 0]).J
    dF = np.linalg.solve(J.T, dynamics.gravity_terms(heavy, q, G) - dynamics.gravity_terms(ARM, q, G))
    Lam = np.linalg.solve(J.T, dynamics.mass_matrix(ARM, q)) @ np.linalg.inv(J)
    R = TABLE.axes
    A = np.column_stack([Lam @ R @ [400.0, 0.0], Lam @ R @ [0.0, 100.0 / TABLE.stiffness] + R @ [0.0, 1.0]])
    e_s, e_f = np.linalg.solve(A, dF)
    assert abs(run.e_f[-1] - e_f) < 1e-4 and abs(run.e_s[-1] - e_s) < 1e-7
    assert abs(run.qd[-1]).max() < 1e-4


@pytest.mark.parametrize("surface_error", [-0.002, 0.0, 0.0015])
def test_impedance_presses_with_the_series_spring_force_and_hybrid_does_not_care_where_the_wall_is(surface_error):
    hold = lambda t: (np.full(np.shape(t), 0.8), np.zeros(np.shape(t)), np.zeros(np.shape(t)))  # noqa: E731
    K = 2000.0
    imp = fo.wall_task(ARM, TABLE, hold, f_d=10.0, law="impedance", stiffness=(4000.0, K), surface_error=surface_error,
                       duration=0.8)
    d_v = 10.0 * (1 / K + 1 / TABLE.stiffness) + surface_error     # the spring's rest point, depth into the true wall
    assert abs(imp.f_e[-1] - K * TABLE.stiffness / (K + TABLE.stiffness) * d_v) < 1e-4
    hyb = fo.wall_task(ARM, TABLE, hold, f_d=10.0, surface_error=surface_error, duration=0.8)
    assert abs(hyb.f_e[-1] - 10.0) < 1e-6
    pos = fo.wall_task(ARM, TABLE, hold, f_d=10.0, law="position", kp=2500.0, kv=100.0, surface_error=surface_error,
                       duration=0.8)
    k_servo = 2500.0 / lam_nn(ARM, pos.q[-1], TABLE)                # the position servo's stiffness along Y_C
    assert abs(pos.f_e[-1] - fo.position_servo_contact_force(k_servo, TABLE.stiffness, surface_error)) < 1e-3


def test_wall_run_records_the_controllers_torque_without_the_walls_push():
    run = fo.wall_task(ARM, TABLE, delayed, f_d=10.0, duration=0.1, dt=0.005)
    i = 7
    s, sd, sdd = (float(a) for a in delayed(run.t[i]))
    state = fo.tip_kinematics(ARM, run.q[i], run.qd[i])
    kvf = 2 * math.sqrt(100.0 + TABLE.stiffness * lam_nn(ARM, run.q[0], TABLE))
    tau = fo.hybrid_law(ARM, run.q[i], run.qd[i], TABLE.force(state.p), TABLE.point_at(s), sd * TABLE.tangent,
                        sdd * TABLE.tangent, 10.0, TABLE, 400.0, 40.0, 100.0, kvf)
    assert np.allclose(run.tau[i], tau, rtol=0, atol=1e-9)
    assert np.allclose(run.p[i], state.p, rtol=0, atol=1e-12) and run.f_e[i] == pytest.approx(TABLE.force(state.p), abs=1e-12)


def hybrid(model=ARM, q=(0, 1), kp=1, **kw):
    """hybrid_law with harmless values except those given."""
    return fo.hybrid_law(model, q, [0, 0], 0, [1, 0], [0, 0], [0, 0], 1, TABLE, kp, 1, 1, 1, **kw)


@pytest.mark.parametrize(
    "call, error, match",
    [
        (lambda: fo.Wall((0, 0), (0, 0), 1e3), ValueError, "normal must not be zero"),
        (lambda: fo.Wall((0, 0), (0, 1), -1e3), ValueError, "stiffness must be > 0"),
        (lambda: fo.Wall((0, 0, 0), (0, 1), 1e3), ValueError, r"point must have shape \(2,\)"),
        (lambda: fo.tip_kinematics(puma560(), np.zeros(6), np.zeros(6)), ValueError, "planar"),
        (lambda: fo.tip_kinematics(ARM, [0, 0, 0], [0, 0]), ValueError, r"q must have shape \(2,\)"),
        (lambda: fo.planar2_ik(ARM, [3.0, 0.0]), ValueError, "out of reach"),
        (lambda: fo.planar2_ik(ARM, [1.0, 0.0], elbow=0), ValueError, "elbow"),
        (lambda: fo.planar2_ik(planar_3link(1, 1, 1), [1.0, 0.0]), ValueError, "2 joints"),
        (lambda: fo.contact_torque(ARM, [0, 0], "wall"), TypeError, "wall must be a Wall"),
        (lambda: hybrid(model="arm"), TypeError, "SerialArm"),
        (lambda: hybrid(kp=-1), ValueError, "kp must be >= 0"),
        (lambda: hybrid(selection=[[1, 0], [0, 0.5]]), ValueError, "diagonal"),
        (lambda: hybrid(feedforward="x"), ValueError, "feedforward"),
        (lambda: hybrid(q=[0, 0]), ValueError, "singular"),                           # stretched out
        (lambda: fo.impedance_law(ARM, [0, 1], [0, 0], [1, 0], [0, 0], TABLE, [1.0, -1.0], 1.0), ValueError,
         "stiffness must be"),
        (lambda: fo.impedance_setpoint(-1.0, 1e3, 1e4), ValueError, "f_d must be >= 0"),
        (lambda: fo.wall_task(ARM, TABLE, delayed, 10.0, law="force"), ValueError, "law must be one of"),
        (lambda: fo.wall_task(ARM, TABLE, 0.8, 10.0), TypeError, "path must be a callable"),
        (lambda: fo.wall_task(ARM, TABLE, lambda t: (t, t), 10.0), ValueError, "not enough values|path"),
        (lambda: fo.wall_task(ARM, TABLE, delayed, 10.0, model=planar_3link(1, 1, 1)), ValueError, "2 joints"),
        (lambda: fo.wall_task(ARM, TABLE, delayed, 10.0, duration=0.1, dt=0.03), ValueError, "whole number of steps"),
    ],
)
def test_the_wall_task_rejects_bad_input(call, error, match):
    with pytest.raises(error, match=match):
        call()


# ----------------------------------------------------------------------------
# the live explorer
# ----------------------------------------------------------------------------


def test_the_explorer_draws_the_closed_form_and_the_roots_of_its_loop():
    from robolib.widgets.force import ForceExplorer

    ex = ForceExplorer(m=2.0, f_d=10.0, figsize=(3.0, 2.0))
    assert ex.draw(5000.0, 400.0, 40.0, "measured") == "critically damped"        # s^2 + 40 s + 400
    xs, ys = ex.roots.get_data()
    assert np.allclose(xs, -20.0, rtol=0, atol=1e-9) and np.allclose(ys, 0.0, rtol=0, atol=1e-9)
    assert ex.draw(20000.0, 400.0, 107.7) == "underdamped"                        # the tuned gains, a stiffer surface
    t, f = ex.line.get_data()
    assert np.allclose(f, fo.force_step_response(2.0, 20000.0, 400.0, 107.7, 10.0, t), rtol=0, atol=1e-12)
    kvf = 2 * math.sqrt(400.0 + 5000.0 / 2.0)
    assert ex.draw(5000.0, 400.0, kvf, "none") == "critically damped"
    assert ex.rest.get_ydata()[0] == pytest.approx(10.0 - 10.0 / (1 + 2.0 * 400.0 / 5000.0), abs=1e-12)
    assert ex.draw(5000.0, 0.0, 40.0, "measured") == "no rest state"
    png = ex.render(5000.0, 400.0, 40.0)
    assert png[1:4] == b"PNG" and ex.render(5000.0, 400.0, 80.0) != png


def test_the_live_explorer_redraws_and_updates_its_hint_when_a_slider_moves():
    from robolib.widgets.force import force_explorer

    box = force_explorer(k_e=5000.0, kpf=400.0, kvf=40.0, feedforward="measured")
    s_ke, s_kpf, s_kvf = box.children[0].children
    menu, hint = box.children[1].children
    image = box.children[2]
    assert hint.value.endswith("kvf = 40")
    before = image.value
    s_kpf.value = 900.0
    assert image.value != before and hint.value.endswith("kvf = 60")
    menu.value = "desired"                                                        # 2 sqrt(900 + 2500)
    assert hint.value.endswith(f"kvf = {2 * math.sqrt(3400.0):.4g}")
    s_kpf.value = 0.0
    menu.value = "measured"
    assert hint.value == "no critical damping: k' = 0"


def test_the_live_explorer_slides_over_exact_stops_so_tuned_gains_stay_critical():
    # A log slider over log10(k_e) in steps of 0.05 would put 5000 N/m at 10^3.7 = 5012 once moved, and
    # a kvf grid of 0.1 misses the tuned 107.70...: the loop read "underdamped, zeta = 1.00".
    from robolib import force as fo
    from robolib.widgets import web
    from robolib.widgets.force import force_explorer

    kvf = fo.critical_force_gains(2.0, 5000.0, 400.0, "desired")[1]
    box = force_explorer(m=2.0, k_e=5000.0, kpf=400.0, kvf=kvf)
    s_ke, s_kpf, s_kvf = box.children[0].children
    assert [v for _, v in s_ke.options] == web.renard_series(100.0, 1e5, per_decade=20)
    assert (s_ke.value, s_kpf.value, s_kvf.value) == (5000.0, 400.0, kvf)
    assert box.explorer.draw(s_ke.value, s_kpf.value, s_kvf.value, "desired") == "critically damped"
    s_ke.index += 1                                   # one arrow-key step: the next round stiffness
    s_ke.index -= 1
    assert s_ke.value == 5000.0 and s_ke.label == "5000"
    s_kvf.index += 1
    assert s_kvf.value == 108.0


def test_the_kernel_free_explorer_starts_critically_damped_on_its_sliders():
    """force_web: the page gets the plant and sliders on which the tuned gains and round stiffnesses lie exactly."""
    import matplotlib

    matplotlib.use("Agg")
    from robolib import control as ctl
    from robolib.widgets import web
    from robolib.widgets.force import force_web

    e = force_web(m=2.0, f_d=10.0, k_e=5000.0, kpf=400.0)
    assert isinstance(e, web.WebExplorer) and e.kind == "force" and e.still[1:4] == b"PNG"
    d = e.data
    ke, kpf, kvf = d["sliders"]
    assert (ke["label"], kpf["label"], kvf["label"]) == ("k_e (N/m)", "kpf (1/s²)", "kvf (1/s)")
    # k_e on preferred numbers, 20 per decade from 100 to 100 000 N/m: equal ratios, and the chapter's surfaces on it
    values = np.array(ke["values"])
    assert values[0] == 100.0 and values[-1] == 1e5 and len(values) == 61
    assert np.all(np.abs(np.diff(np.log10(values)) - 0.05) < 0.012)
    assert {5000.0, 20000.0, 80000.0} <= set(ke["values"]) and ke["values"][ke["value"]] == 5000.0
    # kvf starts at 2 sqrt(400 + 5000 / 2), exactly: critically damped, as robolib classifies it
    start = kvf["values"][kvf["value"]]
    assert start == 2 * math.sqrt(400.0 + 5000.0 / 2.0) and kpf["value"] == 400.0
    assert ctl.classify(1.0, *fo.force_closed_loop(2.0, 5000.0, 400.0, start)) == "critically damped"
    assert np.array_equal(np.diff(kvf["values"][:100]), np.ones(99))  # and otherwise steps of 1 / s
    assert d["feedforward"] == "desired" and [o[0] for o in d["options"]] == list(fo.FEEDFORWARD)
    assert (d["m"], d["fd"]) == (2.0, 10.0)
    assert "k_e (newtons per metre, on a logarithmic scale)" in e.caption
    e = force_web(kvf=40.0, feedforward="measured", k_e=20000.0)
    assert e.data["sliders"][2]["values"][e.data["sliders"][2]["value"]] == 40.0 and e.data["feedforward"] == "measured"
    with pytest.raises(ValueError, match="must start on their sliders"):
        force_web(kvf=400.0)
    with pytest.raises(ValueError, match="feedforward"):
        force_web(feedforward="both")
    with pytest.raises(ValueError, match="k_e"):
        force_web(k_e=-1.0)
