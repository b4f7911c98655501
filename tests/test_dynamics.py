"""Tests of robolib.dynamics (Chapter 6)."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp
from arm_strategies import angle, dh_links
from message_table import assert_named_first, bad_arguments, valid_calls_params

from robolib.dynamics import (
    FloatDynamics,
    box_inertia,
    check_inertia,
    configuration_space,
    cylinder_inertia,
    cylinder_mass,
    forward_dynamics,
    gravity_terms,
    inward_step,
    kinetic_energy,
    link_forces,
    mass_matrix,
    newton_euler,
    outward_step,
    parallel_axis,
    point_mass_inertia,
    potential_energy,
    rotate_inertia,
    simulate,
    total_energy,
    velocity_products,
    velocity_terms,
)
from robolib.kinematics import Link, SerialArm
from robolib.models import planar_2link, planar_3link
from robolib.transforms import rotx, roty, rotz, transform
from robolib.velocity import jacobian, static_torques



@st.composite
def massive_arms(draw, max_links=5):
    """Random arms with random mass properties: box-shaped links in random orientations."""
    links = draw(dh_links(max_links, massive=True))
    tool = None
    if draw(st.booleans()):
        # a rotation about all three axes, so that every entry of the tool's R enters the tip load
        R = rotz(draw(angle)) @ roty(draw(angle)) @ rotx(draw(angle))
        tool = transform(R, draw(st.lists(st.floats(-0.2, 0.2), min_size=3, max_size=3)))
    return SerialArm(links, tool=tool)


def _vec(data, n, lo=-2.0, hi=2.0):
    return np.array(data.draw(st.lists(st.floats(lo, hi), min_size=n, max_size=n)))


# ----------------------------------------------------------------------------- mass distribution


def _grid_inertia(points, mass):
    """Inertia about the centroid of equal point masses: an independent, brute-force reference."""
    p = points - points.mean(axis=0)
    mi = mass / len(p)
    return mi * (np.sum(p * p) * np.eye(3) - p.T @ p)


def test_cylinder_and_box_against_a_point_cloud():
    g = (np.arange(80) + 0.5) / 80
    X, Y, Z = np.meshgrid(g * 0.3 - 0.15, g * 0.04 - 0.02, g * 0.04 - 0.02, indexing="ij")
    pts = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
    inside = pts[pts[:, 1] ** 2 + pts[:, 2] ** 2 <= 0.02**2]
    np.testing.assert_allclose(cylinder_inertia(2.0, 0.02, 0.3, "x"), _grid_inertia(inside, 2.0), rtol=2e-3, atol=1e-7)
    np.testing.assert_allclose(box_inertia(2.0, 0.3, 0.04, 0.04), _grid_inertia(pts, 2.0), rtol=1e-3, atol=1e-8)
    I = cylinder_inertia(1.0, 0.1, 0.5, "z")
    assert I[2, 2] == pytest.approx(0.005) and I[0, 0] == pytest.approx((3 * 0.01 + 0.25) / 12)


def test_the_notes_cylinder_masses():
    """1% Cr steel, radius 0.02 m: the notes' masses 2.965, 2.4708, 1.9767 kg."""
    for L, m in ((0.3, 2.965), (0.25, 2.4708), (0.2, 1.9767)):
        assert cylinder_mass(0.02, L, 7865) == pytest.approx(m, abs=1e-4)


def test_parallel_axis_against_a_point_cloud():
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(500, 3)) * [0.1, 0.2, 0.05]
    pts -= pts.mean(axis=0)
    Ic = _grid_inertia(pts, 3.0)
    shift = np.array([0.3, -0.1, 0.2])
    p = pts + shift
    mi = 3.0 / len(p)
    I_origin = mi * (np.sum(p * p) * np.eye(3) - p.T @ p)
    np.testing.assert_allclose(parallel_axis(Ic, 3.0, shift), I_origin, atol=1e-12, rtol=0)
    assert np.all(point_mass_inertia() == 0)


def test_inertia_checks():
    with pytest.raises(ValueError, match="symmetric"):
        check_inertia([[1, 0.1, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError, match="positive semi-definite"):
        check_inertia(np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="triangle inequality"):
        check_inertia(np.diag([1.0, 1.0, 3.0]))
    with pytest.raises(ValueError, match="shape"):
        check_inertia(np.eye(2))
    with pytest.raises(ValueError, match="finite"):
        check_inertia(np.diag([1.0, np.nan, 1.0]))
    with pytest.raises(ValueError, match="mass must be >= 0"):
        cylinder_inertia(-1.0, 0.1, 1.0)
    with pytest.raises(ValueError, match="radius must be > 0"):
        cylinder_inertia(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="axis"):
        cylinder_inertia(1.0, 0.1, 1.0, axis="w")
    with pytest.raises(ValueError, match="mass must be >= 0"):
        Link(0, 0, 0, mass=-2.0)
    with pytest.raises(ValueError, match="symmetric"):
        Link(0, 0, 0, mass=1.0, inertia=[[1, 2, 0], [0, 1, 0], [0, 0, 1]])
    with pytest.raises(ValueError):
        Link(0, 0, 0, mass=1.0, inertia=-np.eye(3))


# ----------------------------------------------------------------------------- Newton-Euler


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_tau_is_M_qdd_plus_V_plus_G(data):
    arm = data.draw(massive_arms())
    q, qd, qdd = (_vec(data, arm.n) for _ in range(3))
    g = np.array([0.3, -1.0, -9.81])
    tau = newton_euler(arm, q, qd, qdd, gravity=g)
    M = mass_matrix(arm, q)
    np.testing.assert_allclose(M, M.T, atol=1e-10, rtol=0)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    np.testing.assert_allclose(tau, M @ qdd + velocity_terms(arm, q, qd) + gravity_terms(arm, q, g), atol=1e-9, rtol=0)
    cs = configuration_space(arm, q, g)
    np.testing.assert_allclose(cs.torque(qd, qdd), tau, atol=1e-9, rtol=0)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_newton_euler_equals_lagrange_by_finite_differences(data):
    """tau = d/dt dL/dqd - dL/dq, with L = K - U from the link velocities and positions alone (no M, no recursion)."""
    arm = data.draw(massive_arms(max_links=4))
    q, qd, qdd = (_vec(data, arm.n, -1.0, 1.0) for _ in range(3))
    g = np.array([0.0, -3.0, -9.81])
    n, h = arm.n, 1e-5
    E = np.eye(n)

    def dK_dqd(q_, qd_):
        return np.array([(kinetic_energy(arm, q_, qd_ + h * E[i]) - kinetic_energy(arm, q_, qd_ - h * E[i])) / (2 * h) for i in range(n)])

    def L(q_, qd_):
        return kinetic_energy(arm, q_, qd_) - potential_energy(arm, q_, g)

    ddt = (dK_dqd(q + h * qd + 0.5 * h * h * qdd, qd + h * qdd) - dK_dqd(q - h * qd + 0.5 * h * h * qdd, qd - h * qdd)) / (2 * h)
    dL_dq = np.array([(L(q + h * E[i], qd) - L(q - h * E[i], qd)) / (2 * h) for i in range(n)])
    np.testing.assert_allclose(newton_euler(arm, q, qd, qdd, gravity=g), ddt - dL_dq, atol=2e-4, rtol=1e-4)


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_kinetic_energy_is_half_qd_M_qd(data):
    arm = data.draw(massive_arms())
    q, qd = _vec(data, arm.n), _vec(data, arm.n)
    assert kinetic_energy(arm, q, qd) == pytest.approx(0.5 * qd @ mass_matrix(arm, q) @ qd, rel=1e-9, abs=1e-12)


@given(st.data())
def test_float_dynamics_equals_the_checked_batch_functions(data):
    """FloatDynamics (the scalar code, unchecked) against newton_euler and forward_dynamics on a batch (numpy code)."""
    arm = data.draw(massive_arms())
    q, qd, qdd, tau = (_vec(data, arm.n) for _ in range(4))
    g = np.array([0.3, -1.0, -9.81])
    dyn = FloatDynamics(arm)
    # A batch of two states takes the vectorised recursion, a code path apart from the scalar one.
    batch = lambda f, *xs: f(arm, *(np.stack([x, x]) for x in xs), gravity=g)[0]
    np.testing.assert_allclose(dyn.torques(q.tolist(), qd.tolist(), qdd.tolist(), tuple(g)),
                               batch(newton_euler, q, qd, qdd), atol=1e-9, rtol=0)
    expected = batch(forward_dynamics, q, qd, tau)
    # M^-1 amplifies rounding where a random arm's M is nearly singular: the bound follows the largest acceleration.
    np.testing.assert_allclose(dyn.accelerations(q.tolist(), qd.tolist(), tau.tolist(), tuple(g)),
                               expected, atol=1e-9 * max(1.0, np.abs(expected).max()), rtol=0)


def test_float_dynamics_checks_its_arm_once():
    with pytest.raises(TypeError, match="arm must be a SerialArm"):
        FloatDynamics("arm")


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_batch_equals_single_and_trace_equals_steps(data):
    arm = data.draw(massive_arms())
    m = 4
    Q, QD, QDD = (np.array([_vec(data, arm.n) for _ in range(m)]) for _ in range(3))
    ft, nt = _vec(data, 3), _vec(data, 3)
    tau_b = newton_euler(arm, Q, QD, QDD, f_tip=ft, n_tip=nt)
    assert tau_b.shape == (m, arm.n)
    for k in range(m):
        np.testing.assert_allclose(tau_b[k], newton_euler(arm, Q[k], QD[k], QDD[k], f_tip=ft, n_tip=nt), atol=1e-10, rtol=0)
    np.testing.assert_allclose(mass_matrix(arm, Q)[1], mass_matrix(arm, Q[1]), atol=1e-10, rtol=0)
    np.testing.assert_allclose(forward_dynamics(arm, Q, QD, tau_b, f_tip=ft, n_tip=nt), QDD, atol=1e-7, rtol=0)
    # the trace of state 0, against one step at a time
    tau, tr = newton_euler(arm, Q[0], QD[0], QDD[0], f_tip=ft, n_tip=nt, trace=True)
    np.testing.assert_allclose(tau, tau_b[0], atol=1e-10, rtol=0)
    from robolib.chain import link_rotations_origins as _link_rp

    Rs = [(R[0], P[0]) for R, P in _link_rp(arm, Q[:1])]
    w, e, a = np.zeros(3), np.zeros(3), np.array([0.0, 0.0, 9.81])
    for i, link in enumerate(arm.links):
        w, e, a = outward_step(Rs[i][0], w, e, a, Rs[i][1], QD[0, i], QDD[0, i], link.joint)
        ac, F, N = link_forces(w, e, a, link.com, link.mass, link.inertia)
        for name, val in (("omega", w), ("omegadot", e), ("vdot", a), ("vdot_c", ac), ("F", F), ("N", N)):
            np.testing.assert_allclose(getattr(tr, name)[i], val, atol=1e-10, rtol=0)
    if arm.tool is None:
        f, nn = ft, nt
        R_next, P_next = np.eye(3), np.zeros(3)
    else:
        f, nn = ft, nt
        R_next, P_next = arm.tool[:3, :3], arm.tool[:3, 3]
    for i in range(arm.n - 1, -1, -1):
        f, nn = inward_step(R_next, f, nn, tr.F[i], tr.N[i], P_next, arm.links[i].com)
        np.testing.assert_allclose(tr.f[i], f, atol=1e-9, rtol=0)
        np.testing.assert_allclose(tr.n[i], nn, atol=1e-9, rtol=0)
        R_next, P_next = Rs[i]


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_tip_load_enters_as_J_transpose_F(data):
    arm = data.draw(massive_arms())
    q, qd, qdd = (_vec(data, arm.n) for _ in range(3))
    F = _vec(data, 6, -5, 5)
    diff = newton_euler(arm, q, qd, qdd, f_tip=F[:3], n_tip=F[3:]) - newton_euler(arm, q, qd, qdd)
    np.testing.assert_allclose(diff, jacobian(arm, q, "tool").T @ F, atol=1e-9, rtol=0)
    np.testing.assert_allclose(diff, static_torques(arm, q, F[:3], F[3:]), atol=1e-9, rtol=0)


def test_planar_2link_against_the_closed_form_M_V_G():
    """Craig eq. 6.60-6.62, typed in from the closed forms."""
    l1, l2, m1, m2, g = 0.8, 0.5, 2.0, 1.5, 9.81
    arm = planar_2link(l1, l2, m1, m2)
    rng = np.random.default_rng(2)
    for _ in range(5):
        (t1, t2), (d1, d2), qdd = rng.normal(size=(3, 2))
        c2, s2 = np.cos(t2), np.sin(t2)
        M = np.array([[l2**2 * m2 + 2 * l1 * l2 * m2 * c2 + l1**2 * (m1 + m2), l2**2 * m2 + l1 * l2 * m2 * c2], [l2**2 * m2 + l1 * l2 * m2 * c2, l2**2 * m2]])
        V = np.array([-m2 * l1 * l2 * s2 * d2**2 - 2 * m2 * l1 * l2 * s2 * d1 * d2, m2 * l1 * l2 * s2 * d1**2])
        G = np.array([m2 * l2 * g * np.cos(t1 + t2) + (m1 + m2) * l1 * g * np.cos(t1), m2 * l2 * g * np.cos(t1 + t2)])
        np.testing.assert_allclose(newton_euler(arm, [t1, t2], [d1, d2], qdd, gravity=(0, -g, 0)), M @ qdd + V + G, atol=1e-10, rtol=0)
        cs = configuration_space(arm, [t1, t2], (0, -g, 0))
        np.testing.assert_allclose(cs.B, [[-2 * m2 * l1 * l2 * s2], [0.0]], atol=1e-12, rtol=0)
        np.testing.assert_allclose(cs.C, [[0.0, -m2 * l1 * l2 * s2], [m2 * l1 * l2 * s2, 0.0]], atol=1e-12, rtol=0)


def _level_two_link_trace():
    """The two-link arm with unit lengths and point masses held level, at rest, under g = 9.81 down -Y."""
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    return newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0), trace=True)[1]


#: The level arm's trace worked by hand: every frame is parallel to the base and accelerates up at g; each mass
#: feels F = m g up; link 2 carries its own weight (f2 = 9.81 N, n2 = 1 m x 9.81 N), link 1 both
#: (f1 = 19.62 N, n1 = n2 + 1 m x 9.81 N + 1 m x 9.81 N = 29.43 N m); tau_i is the Z of n_i.
LEVEL_BY_HAND = {
    1: {"omega": [0, 0, 0], "omegadot": [0, 0, 0], "vdot": [0, 9.81, 0], "vdot_c": [0, 9.81, 0],
        "F": [0, 9.81, 0], "N": [0, 0, 0], "f": [0, 19.62, 0], "n": [0, 0, 29.43], "tau": 29.43},
    2: {"omega": [0, 0, 0], "omegadot": [0, 0, 0], "vdot": [0, 9.81, 0], "vdot_c": [0, 9.81, 0],
        "F": [0, 9.81, 0], "N": [0, 0, 0], "f": [0, 9.81, 0], "n": [0, 0, 9.81], "tau": 9.81},
}


def test_trace_link_rows_are_the_hand_worked_vectors():
    tr = _level_two_link_trace()
    for i, row in LEVEL_BY_HAND.items():
        got = tr.link(i)
        assert tr.tau[i - 1] == pytest.approx(row["tau"], abs=1e-12)
        assert list(got) == ["omega", "omegadot", "vdot", "vdot_c", "F", "N", "f", "n"]
        for key, value in got.items():
            assert value.shape == (3,)
            np.testing.assert_allclose(value, row[key], atol=1e-12, rtol=0, err_msg=f"link {i} {key}")
    for i in (0, 3, -1):
        with pytest.raises(ValueError, match=rf"^i must be a link number 1\.\.2, got {i}$"):
            tr.link(i)
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    _, batch = newton_euler(arm, np.zeros((3, 2)), np.zeros((3, 2)), np.zeros((3, 2)), trace=True)
    with pytest.raises(ValueError, match=r"^link\(i\) needs the trace of one state, not of a batch$"):
        batch.link(1)


def test_trace_repr_is_the_table_of_the_hand_worked_vectors():
    def link_rows(f, n, tau):
        """The rows of one link: at rest, both frames accelerating up at g, so all but f, n and tau are shared."""
        return [
            "  omega    [0.0000, 0.0000, 0.0000]  rad/s",
            "  omegadot [0.0000, 0.0000, 0.0000]  rad/s\u00b2",
            "  vdot     [0.0000, 9.8100, 0.0000]  m/s\u00b2",
            "  vdot_c   [0.0000, 9.8100, 0.0000]  m/s\u00b2",
            "  F        [0.0000, 9.8100, 0.0000]  N",
            "  N        [0.0000, 0.0000, 0.0000]  N m",
            f"  f        {f}  N",
            f"  n        {n}  N m",
            f"  tau      {tau}",
        ]

    expected = "\n".join([
        "base: vdot_0 = [0.0000, 9.8100, 0.0000]",
        "link 1:",
        *link_rows("[0.0000, 19.6200, 0.0000]", "[0.0000, 0.0000, 29.4300]", "29.4300"),
        "link 2:",
        *link_rows("[0.0000, 9.8100, 0.0000]", "[0.0000, 0.0000, 9.8100]", "9.8100"),
    ])
    assert repr(_level_two_link_trace()) == expected
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    _, batch = newton_euler(arm, np.zeros((3, 2)), np.zeros((3, 2)), np.zeros((3, 2)), trace=True)
    assert repr(batch) == "NewtonEulerTrace(batch of 3 states, 2 links)"
    assert batch._repr_html_() == "NewtonEulerTrace(batch of 3 states, 2 links)"


def test_trace_html_is_the_notes_table_of_the_hand_worked_vectors():
    from html.parser import HTMLParser

    class Table(HTMLParser):
        """The table's class, its header cells and its body rows, as text (entities decoded)."""

        def __init__(self):
            super().__init__(convert_charrefs=True)
            self.classes, self.head, self.rows, self.cell, self.codes, self.in_body = [], [], [], None, 0, False
            self.stray = []

        def handle_starttag(self, tag, attrs):
            if tag == "table":
                self.classes.append(dict(attrs).get("class"))
            elif tag == "tbody":
                self.in_body = True
            elif tag == "tr" and self.in_body:
                self.rows.append([])
            elif tag in ("th", "td"):
                self.cell = ""
            elif tag == "br":
                self.cell += " "
            elif tag == "code":
                self.codes += 1

        def handle_endtag(self, tag):
            if tag == "th":
                self.head.append(self.cell)
            elif tag == "td":
                self.rows[-1].append(self.cell)
            if tag in ("th", "td"):
                self.cell = None

        def handle_data(self, data):
            if self.cell is not None:
                self.cell += data
            else:
                self.stray.append(data)  # text between the cells

    parsed = Table()
    parsed.feed(_level_two_link_trace()._repr_html_())
    assert parsed.classes == ["robolib-trace"]
    assert parsed.head == ["i", "\u03c9i (rad/s)", "\u03c9\u0307i (rad/s\u00b2)", "v\u0307i (m/s\u00b2)",
                           "v\u0307Ci (m/s\u00b2)", "Fi (N)", "Ni (N m)", "fi (N)", "ni (N m)", "\u03c4i"]
    zero, up = "[0.0000, 0.0000, 0.0000]", "[0.0000, 9.8100, 0.0000]"
    assert parsed.rows == [
        ["0", "[0, 0, 0]", "[0, 0, 0]", up, "", "", "", "", "", ""],
        ["1", zero, zero, up, up, up, zero, "[0.0000, 19.6200, 0.0000]", "[0.0000, 0.0000, 29.4300]", "29.4300"],
        ["2", zero, zero, up, up, up, zero, up, "[0.0000, 0.0000, 9.8100]", "9.8100"],
    ]
    assert parsed.codes == 3 + 2 * 9  # every value in <code>, the base's three and each link's nine
    assert parsed.stray == []


@pytest.mark.parametrize("scale", [1.0, 10.0])
def test_inertia_check_tolerances_at_their_edges(scale):
    """Each tolerance of check_inertia just inside and just outside, for a tensor whose largest entry is below
    1 kg m^2 (absolute tolerances) and one whose largest entry is 10 (tolerances times 10)."""
    k = 0.5 if scale == 1.0 else 10.0  # the largest entry, so scale = max(1, k) is 1, or 10

    def asymmetric(by):
        I = np.diag([k, k, k])
        I[0, 1], I[1, 0] = 0.1 * k, 0.1 * k + by * scale
        return I

    check_inertia(asymmetric(0.9e-9))
    with pytest.raises(ValueError, match="must be symmetric"):
        check_inertia(asymmetric(1.1e-9))
    # a thin rod (one moment zero) and eigvalsh's noise below zero pass; a moment 1.1e-12 below zero does not
    for low in (0.0, -0.9e-12):
        check_inertia(np.diag([low * scale, k, k]))
    with pytest.raises(ValueError, match="positive semi-definite"):
        check_inertia(np.diag([-1.1e-12 * scale, k, k]))
    # a flat plate (I1 + I2 = I3 exactly) and rounding just past it pass; more does not, with I1 < I2
    for past in (0.0, 0.9e-9):
        check_inertia(np.diag([0.25 * k, 0.75 * k, k + past * scale]))
    with pytest.raises(ValueError, match="triangle inequality"):
        check_inertia(np.diag([0.25 * k, 0.75 * k, k + 1.1e-9 * scale]))


def test_batch_with_a_load_per_row_and_its_trace_are_the_rows_one_at_a_time():
    L, masses = (0.4, 0.3, 0.2), (1.0, 0.8, 0.5)
    arm = planar_3link(*L, m=masses, com=[(x / 2, 0.01, 0) for x in L],
                       inertia=[cylinder_inertia(mi, 0.02, x) for mi, x in zip(masses, L)])
    rng = np.random.default_rng(11)
    m = 3
    Q, QD, QDD = rng.uniform(-2, 2, (3, m, 3))
    g, ft, nt = rng.normal(0, 5, (3, m, 3))
    tau, tr = newton_euler(arm, Q, QD, QDD, gravity=g, f_tip=ft, n_tip=nt, trace=True)
    np.testing.assert_array_equal(tau, newton_euler(arm, Q, QD, QDD, gravity=g, f_tip=ft, n_tip=nt))
    np.testing.assert_array_equal(tr.tau, tau)
    np.testing.assert_array_equal(tr.vdot_0, -g)
    assert tau.shape == (m, 3) and tr.omega.shape == (m, 3, 3)
    for k in range(m):
        tau_k, tr_k = newton_euler(arm, Q[k], QD[k], QDD[k], gravity=g[k], f_tip=ft[k], n_tip=nt[k], trace=True)
        np.testing.assert_allclose(tau[k], tau_k, atol=1e-12, rtol=0)
        for name in ("omega", "omegadot", "vdot", "vdot_c", "F", "N", "f", "n"):
            np.testing.assert_allclose(getattr(tr, name)[k], getattr(tr_k, name), atol=1e-12, rtol=0, err_msg=name)
        np.testing.assert_array_equal(tr_k.vdot_0, -g[k])


def test_the_notes_three_link_arm():
    """The notes' dynamics example, with their inputs (and the tip force in their program's log).

    The reference is not robolib: it is the closed-form sum of the links' own
    accelerations, done here with complex numbers in the plane.
    """
    L = np.array([0.3, 0.25, 0.2])
    m = np.array([cylinder_mass(0.02, x, 7865) for x in L])
    Izz = m * (3 * 0.02**2 + L**2) / 12
    arm = planar_3link(*L, m=m, com=[(x / 2, 0, 0) for x in L], inertia=[cylinder_inertia(mi, 0.02, x) for mi, x in zip(m, L)])
    th, thd, thdd = np.radians([30, 80, 0]), np.array([3.0, 2, 4]), np.array([4.0, 5, 7])
    tau = newton_euler(arm, th, thd, thdd, gravity=(0, -9.81, 0), f_tip=(8.6602, 5.0, 0))
    # planar reference: positions as complex numbers; acceleration of a point = sum over the links behind it
    phi, w, wd = np.cumsum(th), np.cumsum(thd), np.cumsum(thdd)
    joints = np.concatenate([[0], np.cumsum(L * np.exp(1j * phi))])
    comz = joints[:3] + 0.5 * L * np.exp(1j * phi)

    def acc(point, k):  # acceleration of a point carried by link k (0-based)
        a = 0
        for j in range(k + 1):
            r = (joints[j + 1] if j < k else point) - joints[j]
            a += (1j * wd[j] - w[j] ** 2) * r
        return a

    F = [m[k] * (acc(comz[k], k) + 9.81j) for k in range(3)]
    f_tip = (8.6602 + 5.0j) * np.exp(1j * phi[2])
    cross = lambda r, f: (np.conj(r) * f).imag  # noqa: E731
    ref = []
    for i in range(3):  # tau_i = moment about joint i of everything beyond it
        t = cross(joints[3] - joints[i], f_tip)
        for k in range(i, 3):
            t += cross(comz[k] - joints[i], F[k]) + Izz[k] * wd[k]
        ref.append(t)
    np.testing.assert_allclose(tau, ref, atol=1e-10, rtol=0)
    assert tau[0] == pytest.approx(14.7552, abs=0.03)  # the notes' program; their table prints 4.7552


def test_the_notes_static_table():
    """With the arm at rest, the torques are G + J^T F; the notes' table has n2 = -1.4502 and n1 = 17.929."""
    L = np.array([0.3, 0.25, 0.2])
    m = [cylinder_mass(0.02, x, 7865) for x in L]
    arm = planar_3link(*L, m=m, com=[(x / 2, 0, 0) for x in L], inertia=[cylinder_inertia(mi, 0.02, x) for mi, x in zip(m, L)])
    q = np.radians([30, 80, 0])
    tau = newton_euler(arm, q, np.zeros(3), np.zeros(3), gravity=(0, -9.81, 0), f_tip=(8.6602, 5.0, 0))
    ref = gravity_terms(arm, q, (0, -9.81, 0)) + jacobian(arm, q, "tool")[[0, 1, 5]].T @ [8.6602, 5.0, 0.0]
    np.testing.assert_allclose(tau, ref, atol=1e-10, rtol=0)
    assert tau[2] == pytest.approx(0.3353, abs=2e-3)
    assert tau[1] == pytest.approx(-1.1151, abs=1e-2) and abs(tau[1] - -1.4502) > 0.3
    assert tau[0] == pytest.approx(16.8157, abs=2e-2) and abs(tau[0] - 17.929) > 1.0


def test_velocity_products():
    pairs, squares = velocity_products([1.0, 2.0, 3.0])
    np.testing.assert_allclose(pairs, [2.0, 3.0, 6.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(squares, [1.0, 4.0, 9.0], rtol=0, atol=1e-12)


# ----------------------------------------------------------------------------- forward dynamics and simulation


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_forward_dynamics_inverts_newton_euler(data):
    arm = data.draw(massive_arms())
    q, qd, qdd = (_vec(data, arm.n) for _ in range(3))
    tau = newton_euler(arm, q, qd, qdd)
    np.testing.assert_allclose(forward_dynamics(arm, q, qd, tau), qdd, atol=1e-7, rtol=0)


def test_forward_dynamics_with_friction():
    arm = planar_2link(1, 1, 1, 1)
    q, qd, qdd = [0.2, 0.3], [1.0, -1.0], [0.5, 0.1]
    tau = newton_euler(arm, q, qd, qdd) + 0.4 * np.array(qd)
    np.testing.assert_allclose(forward_dynamics(arm, q, qd, tau, friction=lambda q, qd: 0.4 * np.asarray(qd)), qdd, atol=1e-10, rtol=0)


def _drift(arm, method, dt, duration=1.0):
    sim = simulate(arm, None, [0.4, 1.2], [2.0, -1.0], dt, duration, method=method, gravity=(0, 0, 0), progress=False)
    E = total_energy(arm, sim.q, sim.qd, gravity=(0, 0, 0))
    return np.max(np.abs(E - E[0]))


def test_rk4_conserves_energy_to_fourth_order_and_euler_to_first():
    """No torque, no gravity: the energy is constant, and the integrators' drift shrinks as dt^4 and dt."""
    arm = planar_2link(1.0, 0.7, 1.0, 0.6)
    r4 = _drift(arm, "rk4", 0.02) / _drift(arm, "rk4", 0.01)
    r1 = _drift(arm, "euler", 0.002) / _drift(arm, "euler", 0.001)
    assert 10 < r4 < 24, r4  # 2^4 = 16
    assert 1.6 < r1 < 2.5, r1  # 2^1 = 2
    assert _drift(arm, "rk4", 0.001) < 1e-9


def test_simulate_holds_a_gravity_compensated_arm_still_and_follows_a_torque_function():
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    q0 = [0.3, 0.4]
    sim = simulate(arm, gravity_terms(arm, q0, (0, -9.81, 0)), q0, [0, 0], 0.01, 1.0, gravity=(0, -9.81, 0))
    np.testing.assert_allclose(sim.q[-1], q0, atol=1e-9, rtol=0)
    assert sim.t.shape == (101,) and sim.q.shape == (101, 2)
    # a torque function of time: tau = M qdd_ref + V + G with constant qdd_ref gives q = q0 + qdd_ref t^2 / 2
    qdd_ref = np.array([0.5, -0.2])

    def tau(t, q, qd):
        return newton_euler(arm, q, qd, qdd_ref, gravity=(0, -9.81, 0))

    sim = simulate(arm, tau, q0, [0, 0], 0.01, 1.0, gravity=(0, -9.81, 0), method="rk4")
    np.testing.assert_allclose(sim.q[-1], np.array(q0) + 0.5 * qdd_ref, atol=1e-9, rtol=0)
    np.testing.assert_allclose(sim.qdd[50], qdd_ref, atol=1e-9, rtol=0)
    # the notes' Euler scheme is exact for constant acceleration too
    sim = simulate(arm, tau, q0, [0, 0], 0.01, 1.0, gravity=(0, -9.81, 0), method="euler")
    np.testing.assert_allclose(sim.q[-1], np.array(q0) + 0.5 * qdd_ref, atol=1e-9, rtol=0)


def test_potential_energy_of_the_2link_arm():
    arm = planar_2link(1.0, 0.5, 2.0, 3.0)
    q = [0.3, 0.5]
    y1, y2 = np.sin(0.3), np.sin(0.3) + 0.5 * np.sin(0.8)
    assert potential_energy(arm, q, (0, -9.81, 0)) == pytest.approx(9.81 * (2.0 * y1 + 3.0 * y2))


# ----------------------------------------------------------------------------- bad input


def test_bad_input():
    arm = planar_2link(1, 1)
    with pytest.raises(ValueError, match="qd must have shape"):
        newton_euler(arm, [0, 0], [0, 0, 0], [0, 0])
    with pytest.raises(ValueError, match="same shape"):
        newton_euler(arm, [[0, 0], [1, 1]], [[0, 0]], [[0, 0]])
    with pytest.raises(ValueError, match="finite"):
        newton_euler(arm, [0, np.nan], [0, 0], [0, 0])
    with pytest.raises(ValueError, match="finite"):
        newton_euler(arm, [[0, np.nan]], [[0, 0]], [[0, 0]])
    with pytest.raises(ValueError, match="gravity must have shape"):
        newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81))
    with pytest.raises(TypeError, match="numeric"):
        newton_euler(arm, "0, 0", [0, 0], [0, 0])
    with pytest.raises(TypeError, match="arm must be a SerialArm"):
        mass_matrix(None, [0, 0])
    with pytest.raises(ValueError, match='method must be "euler" or "rk4"'):
        simulate(arm, None, [0, 0], [0, 0], 0.01, 1.0, method="leapfrog")
    with pytest.raises(ValueError, match="dt must be > 0"):
        simulate(arm, None, [0, 0], [0, 0], 0.0, 1.0)
    with pytest.raises(ValueError, match=r"torque\(t, q, qd\) must return shape"):
        simulate(arm, lambda t, q, qd: [1.0], [0, 0], [0, 0], 0.01, 0.1)
    massless = SerialArm([Link(0, 0, 0), Link(0, 1, 0)])
    with pytest.raises(ValueError, match="mass matrix is singular"):
        forward_dynamics(massless, [0, 0], [0, 0], [1, 1])
    with pytest.raises(ValueError, match="orthonormal"):
        outward_step(2 * np.eye(3), [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], 1.0, 0.0)
    with pytest.raises(ValueError, match="joint must be"):
        outward_step(np.eye(3), [0, 0, 0], [0, 0, 0], [0, 0, 0], [0, 0, 0], 1.0, 0.0, joint="spherical")


def test_puma560_gravity_torques_in_a_batch():
    models = pytest.importorskip("robolib.models")
    if not hasattr(models, "puma560"):
        pytest.skip("robolib.models.puma560 is not there yet")
    arm = models.puma560()
    rng = np.random.default_rng(3)
    Q = rng.uniform(-np.pi, np.pi, size=(20, 6))
    G = gravity_terms(arm, Q)
    assert G.shape == (20, 6)
    for k in (0, 7, 19):
        np.testing.assert_allclose(G[k], gravity_terms(arm, Q[k]), atol=1e-10, rtol=0)
    # joint 1's axis is vertical: gravity does no work on it
    np.testing.assert_allclose(G[:, 0], 0.0, atol=1e-10, rtol=0)
    # the potential energy's gradient is G
    h, q = 1e-6, Q[0]
    grad = [(potential_energy(arm, q + h * e) - potential_energy(arm, q - h * e)) / (2 * h) for e in np.eye(6)]
    np.testing.assert_allclose(G[0], grad, atol=1e-5, rtol=0)


# ----------------------------------------------------------------------------- the explorers


def test_the_views_and_the_live_explorers():
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets.dynamics import EllipseView, TorqueView, ellipse_explorer, torque_explorer

    arm = planar_2link(0.6, 0.3, 1.0, 1.0)
    view = EllipseView(arm, [0.2, 1.0])
    assert view.update([0.2, 0.7]) == pytest.approx(0.6 * 0.3 * np.sin(0.7))
    assert view.update([0.2, 0.0]) == pytest.approx(0.0, abs=1e-12)
    assert "singular" in view.title.get_text()
    sim = TorqueView(arm, [0.0, 0.0], duration=0.2).update(gravity_terms(arm, [0.0, 0.0], (0, -9.81, 0)))
    np.testing.assert_allclose(sim.q[-1], [0.0, 0.0], atol=1e-9, rtol=0)  # the holding torques hold it
    # live explorers: moving a slider changes the picture
    for box in (ellipse_explorer(arm, [0.2, 1.0]), torque_explorer(arm, [0.0, 0.0], duration=0.2)):
        image = box.children[0]
        sliders = box.children[1].children
        before = image.value
        sliders[1].value = sliders[1].value + 10.0
        assert image.value != before
    with pytest.raises(ValueError, match="planar"):
        EllipseView(SerialArm([Link(np.pi / 2, 0, 0), Link(0, 1, 0)]))


def test_simulate_applies_a_time_varying_torque_at_its_own_time():
    """A torque that depends on t: the motion matches solve_ivp, and tau[k] is the torque at t_k."""
    arm = planar_2link(1.0, 0.8, 1.5, 1.0)
    g = (0, -9.81, 0)

    def tau(t, q, qd):
        return np.array([8.0 * np.sin(4.0 * t), 3.0 * np.cos(6.0 * t)]) - 0.5 * np.asarray(qd)

    q0, qd0 = [0.2, -0.4], [0.0, 0.5]
    sim = simulate(arm, tau, q0, qd0, 0.005, 1.0, gravity=g, progress=False)

    def rhs(t, y):
        return np.concatenate([y[2:], forward_dynamics(arm, y[:2], y[2:], tau(t, y[:2], y[2:]), g)])

    ref = solve_ivp(rhs, (0.0, 1.0), q0 + qd0, t_eval=sim.t, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(sim.q, ref.y[:2].T, rtol=0, atol=1e-7)
    np.testing.assert_allclose(sim.qd, ref.y[2:].T, rtol=0, atol=1e-6)
    expected_tau = np.array([tau(t, q, qd) for t, q, qd in zip(sim.t, sim.q, sim.qd)])
    np.testing.assert_allclose(sim.tau, expected_tau, rtol=0, atol=1e-12)
    expected_qdd = np.array([forward_dynamics(arm, q, qd, u, g) for q, qd, u in zip(sim.q, sim.qd, expected_tau)])
    np.testing.assert_allclose(sim.qdd, expected_qdd, rtol=0, atol=1e-9)


@pytest.mark.parametrize("dt, duration", [(0.3, 1.0), (2.0, 1.0), (0.015, 0.1)])
def test_simulate_refuses_a_duration_that_is_not_a_whole_number_of_steps(dt, duration):
    with pytest.raises(ValueError, match="whole number of steps"):
        simulate(planar_2link(1, 1), None, [0, 0], [0, 0], dt, duration)


# ----------------------------------------------------------------------------- every message names its argument

_Z3, _I3 = [0.0, 0.0, 0.0], np.eye(3)
_A2 = planar_2link(1.0, 0.6, 2.0, 1.0)
#: A valid call of each public function, by keyword; each argument in turn is then made bad.
_VALID_CALLS = [
    (cylinder_mass, dict(radius=0.1, length=1.0, density=7800.0)),
    (cylinder_inertia, dict(mass=2.0, radius=0.1, length=1.0)),
    (box_inertia, dict(mass=2.0, x=0.1, y=0.2, z=0.3)),
    (parallel_axis, dict(inertia_c=_I3, mass=2.0, p=[0.1, 0.0, 0.0])),
    (rotate_inertia, dict(inertia=_I3, R_A_C=_I3)),
    (outward_step, dict(R=_I3, omega=_Z3, omegadot=_Z3, vdot=_Z3, P=_Z3, qd=0.5, qdd=0.5)),
    (link_forces, dict(omega=_Z3, omegadot=_Z3, vdot=_Z3, com=_Z3, mass=2.0, inertia=_I3)),
    (inward_step, dict(R=_I3, f_next=_Z3, n_next=_Z3, F=_Z3, N=_Z3, P=_Z3, com=_Z3)),
    (newton_euler, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2], qdd=[0.1, 0.2], gravity=_Z3, f_tip=_Z3, n_tip=_Z3)),
    (mass_matrix, dict(arm=_A2, q=[0.1, 0.2])),
    (velocity_terms, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2])),
    (gravity_terms, dict(arm=_A2, q=[0.1, 0.2], gravity=_Z3)),
    (configuration_space, dict(arm=_A2, q=[0.1, 0.2], gravity=_Z3)),
    (velocity_products, dict(qd=[0.1, 0.2])),
    (forward_dynamics, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2], tau=[0.1, 0.2], gravity=_Z3, f_tip=_Z3, n_tip=_Z3)),
    # the batch path (and the one with friction), which validates apart from the float path of one pose
    (forward_dynamics, dict(arm=_A2, q=[[0.1, 0.2]] * 2, qd=[[0.1, 0.2]] * 2, tau=[[0.1, 0.2]] * 2, gravity=_Z3,
                            f_tip=_Z3, n_tip=_Z3)),
    (forward_dynamics, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2], tau=[0.1, 0.2], gravity=_Z3, f_tip=_Z3, n_tip=_Z3,
                            friction=lambda q, qd: np.zeros(2))),
    (simulate, dict(arm=_A2, torque=[0.1, 0.2], q0=[0.1, 0.2], qd0=[0.1, 0.2], dt=0.01, duration=0.05,
                    gravity=_Z3, progress=False)),
    (kinetic_energy, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2])),
    (potential_energy, dict(arm=_A2, q=[0.1, 0.2], gravity=_Z3)),
    (total_energy, dict(arm=_A2, q=[0.1, 0.2], qd=[0.1, 0.2], gravity=_Z3)),
]
_NOT_NUMBERS = {"arm", "progress", "friction"}


@pytest.mark.parametrize("f, kwargs", valid_calls_params(_VALID_CALLS))
def test_each_valid_call_of_the_message_table_runs(f, kwargs):
    f(**kwargs)


@pytest.mark.parametrize("f, kwargs, name, bad", bad_arguments(_VALID_CALLS, _NOT_NUMBERS))
def test_every_bad_argument_is_named_first_in_its_message(f, kwargs, name, bad):
    assert_named_first(f, kwargs, name, bad)


def test_check_inertia_names_the_argument_it_is_given():
    with pytest.raises(ValueError, match=r"^I_c1 must be symmetric"):
        check_inertia([[1, 2, 0], [0, 1, 0], [0, 0, 1]], "I_c1")
    with pytest.raises(TypeError, match=r"^I_c1 must be numeric"):
        check_inertia("x", "I_c1")


def test_the_energies_of_the_two_link_arm_worked_by_hand():
    """Point masses 2 kg at (1, 0) and 1 kg at (1, 0.6) (q = (0, 90 deg)), turning about the base at 1 rad/s."""
    arm, q, qd, g = _A2, [0.0, np.pi / 2], [1.0, 0.0], (0.0, -9.81, 0.0)
    ke = 0.5 * 2.0 * 1.0**2 + 0.5 * 1.0 * (1.0**2 + 0.6**2)  # each speed is its distance from the base
    pe = 1.0 * 9.81 * 0.6  # only the outer mass is above the base
    assert kinetic_energy(arm, q, qd) == pytest.approx(ke, abs=1e-12)
    assert potential_energy(arm, q, g) == pytest.approx(pe, abs=1e-12)
    assert total_energy(arm, q, qd, g) == pytest.approx(ke + pe, abs=1e-12)
    # the default gravity points along -z, in which the planar arm's masses do not move
    assert total_energy(arm, q, qd) == pytest.approx(ke, abs=1e-12)
    assert total_energy(arm, q, qd, (0.0, 9.81, 0.0)) == pytest.approx(ke - pe, abs=1e-12)


def test_a_point_mass_has_a_three_by_three_zero_inertia():
    I = point_mass_inertia()
    assert I.shape == (3, 3) and I.dtype == float and not I.any()


@pytest.mark.parametrize("step", ["outward", "inward"])
def test_a_step_takes_a_rotation_typed_to_four_decimals_and_refuses_one_further_off(step):
    """The documented 1e-3 slack on R R^T - I: four printed decimals pass (about 1e-4 off), 1% scaling does not."""
    R = np.round(rotx(0.7), 4)
    assert 1e-5 < np.max(np.abs(R @ R.T - np.eye(3))) < 1e-3  # really off, within the slack
    args = dict(omega=_Z3, omegadot=_Z3, vdot=_Z3, P=[1.0, 0.0, 0.0])
    call = (lambda R: outward_step(R, qd=0.5, qdd=0.5, **args)) if step == "outward" else (
        lambda R: inward_step(R, f_next=[1.0, 0.0, 0.0], n_next=_Z3, F=_Z3, N=_Z3, P=[1.0, 0.0, 0.0], com=_Z3))
    call(R)
    with pytest.raises(ValueError, match=r"^R must be orthonormal \(max \|R R\^T - I\| <= 0\.001\), got max "
                                         r"\|R R\^T - I\| = 0\.0201$"):
        call(1.01 * rotx(0.7))


def test_simulate_with_friction_is_the_dynamics_with_the_friction_torque_taken_off():
    """Against solve_ivp of qdd = forward_dynamics(q, qd, tau - F(q, qd)); F depends on both q and qd."""
    arm, g = planar_2link(1.0, 0.8, 1.5, 1.0), (0.0, -9.81, 0.0)

    def friction(q, qd):
        assert isinstance(q, np.ndarray) and isinstance(qd, np.ndarray) and q.shape == qd.shape == (2,)
        return np.array([0.6, 0.3]) * qd + 0.2 * np.sin(q) * qd

    def tau(t, q, qd):
        return np.array([4.0 * np.cos(3.0 * t), 1.0 + q[0] - 0.5 * qd[1]])

    q0, qd0 = [0.3, -0.2], [0.5, -1.0]
    sim = simulate(arm, tau, q0, qd0, 0.005, 1.0, gravity=g, friction=friction, progress=False)

    def rhs(t, y):
        q, qd = y[:2], y[2:]
        return np.concatenate([qd, forward_dynamics(arm, q, qd, tau(t, q, qd) - friction(q, qd), g)])

    ref = solve_ivp(rhs, (0.0, 1.0), q0 + qd0, t_eval=sim.t, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(sim.q, ref.y[:2].T, rtol=0, atol=1e-7)
    np.testing.assert_allclose(sim.qd, ref.y[2:].T, rtol=0, atol=1e-6)
    # tau is what the motors give, before friction; qdd is what the arm does with tau - F
    np.testing.assert_allclose(sim.tau, [tau(t, q, qd) for t, q, qd in zip(sim.t, sim.q, sim.qd)], rtol=0, atol=1e-12)
    np.testing.assert_allclose(sim.qdd[-1], rhs(1.0, np.concatenate([sim.q[-1], sim.qd[-1]]))[2:], rtol=0, atol=1e-9)


def test_simulate_refuses_a_friction_of_the_wrong_shape_by_name():
    with pytest.raises(ValueError, match=r"^friction\(q, qd\) must have shape \(2,\)"):
        simulate(_A2, None, [0, 0], [0, 0], 0.01, 0.05, friction=lambda q, qd: np.zeros(3), progress=False)


def test_a_batch_of_velocity_terms_is_craigs_closed_form_row_by_row():
    """Craig eq. 6.61 (point masses at the link ends): V1 = -m2 l1 l2 s2 (qd2^2 + 2 qd1 qd2), V2 = m2 l1 l2 s2 qd1^2."""
    l1, l2, m2 = 1.0, 0.6, 1.0
    rng = np.random.default_rng(7)
    q, qd = rng.uniform(-3, 3, (5, 2)), rng.uniform(-2, 2, (5, 2))
    s2 = np.sin(q[:, 1])
    want = np.column_stack([-m2 * l1 * l2 * s2 * (qd[:, 1] ** 2 + 2 * qd[:, 0] * qd[:, 1]),
                            m2 * l1 * l2 * s2 * qd[:, 0] ** 2])
    got = velocity_terms(_A2, q, qd)
    assert got.shape == (5, 2)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)


@pytest.mark.parametrize("value, error, message", [
    ("x", TypeError, r"^torque\(t, q, qd\) must be numeric"),
    ([0.0, np.nan], ValueError, r"^torque\(t, q, qd\) must be finite"),
    ([0.0, 0.0, 0.0], ValueError, r"^torque\(t, q, qd\) must return shape \(2,\), got shape \(3,\)$"),
])
def test_simulate_names_a_torque_function_that_returns_nonsense(value, error, message):
    with pytest.raises(error, match=message):
        simulate(_A2, lambda t, q, qd: value, [0, 0], [0, 0], 0.01, 0.05, progress=False)


_A3 = planar_3link(1.0, 0.8, 0.5)


def _spatial_3link():
    """Three revolute links with twists and offsets, mass properties off every axis: nothing cancels."""
    return SerialArm([
        Link(0.0, 0.0, 0.1, mass=2.0, com=(0.2, 0.05, -0.03), inertia=box_inertia(2.0, 0.4, 0.1, 0.12)),
        Link(np.pi / 2, 0.1, 0.0, mass=1.5, com=(0.3, -0.02, 0.04), inertia=box_inertia(1.5, 0.5, 0.08, 0.1)),
        Link(-np.pi / 3, 0.5, 0.05, mass=0.8, com=(0.1, 0.03, 0.02), inertia=box_inertia(0.8, 0.25, 0.06, 0.07)),
    ], tool=transform(rotx(0.3), [0.1, 0.02, 0.0]))


def test_forward_dynamics_inverts_newton_euler_with_gravity_and_a_load_at_the_hand():
    """tau = RNEA(q, qd, FD(q, qd, tau)) with every argument non-zero: one pose, a batch, and with friction."""
    arm = _spatial_3link()
    rng = np.random.default_rng(11)
    q, qd, tau = rng.uniform(-2, 2, (3, 4, 3))
    g, f_tip, n_tip = [0.5, -9.0, 1.5], [3.0, -1.0, 2.0], [0.4, 0.7, -0.2]
    for i in range(4):  # one pose at a time: the float path
        qdd = forward_dynamics(arm, q[i], qd[i], tau[i], g, f_tip, n_tip)
        np.testing.assert_allclose(newton_euler(arm, q[i], qd[i], qdd, g, f_tip, n_tip), tau[i], rtol=0, atol=1e-9)
    qdd = forward_dynamics(arm, q, qd, tau, g, f_tip, n_tip)  # the batch path
    assert qdd.shape == (4, 3)
    np.testing.assert_allclose(newton_euler(arm, q, qd, qdd, g, f_tip, n_tip), tau, rtol=0, atol=1e-9)
    # per-row gravity and loads, shape (m, 3)
    G, Ft, Nt = rng.uniform(-5, 5, (3, 4, 3))
    qdd = forward_dynamics(arm, q, qd, tau, G, Ft, Nt)
    for i in range(4):
        np.testing.assert_allclose(newton_euler(arm, q[i], qd[i], qdd[i], G[i], Ft[i], Nt[i]), tau[i], rtol=0, atol=1e-9)


def test_forward_dynamics_with_friction_on_a_batch_calls_it_with_the_batch():
    arm = _spatial_3link()
    rng = np.random.default_rng(12)
    q, qd, tau = rng.uniform(-2, 2, (3, 4, 3))
    seen = []

    def friction(q, qd):
        seen.append((np.shape(q), np.shape(qd)))
        return 0.3 * np.asarray(qd) + 0.1 * np.sin(q)

    qdd = forward_dynamics(arm, q, qd, tau, friction=friction)
    assert seen == [((4, 3), (4, 3))] and qdd.shape == (4, 3)
    np.testing.assert_allclose(newton_euler(arm, q, qd, qdd) + friction(q, qd), tau, rtol=0, atol=1e-9)
    one = forward_dynamics(arm, q[1], qd[1], tau[1], friction=friction)
    assert seen[-1] == ((3,), (3,)) and one.shape == (3,)
    np.testing.assert_allclose(newton_euler(arm, q[1], qd[1], one) + friction(q[1], qd[1]), tau[1], rtol=0, atol=1e-9)


def test_forward_dynamics_takes_gravity_and_loads_per_row_only_for_a_batch():
    """(3,) always; (m, 3) for a batch of m > 1; anything else is refused with the shapes it would take."""
    arm = _spatial_3link()
    rng = np.random.default_rng(13)
    q, qd, tau = rng.uniform(-2, 2, (3, 2, 3))
    G, Ft, Nt = rng.uniform(-5, 5, (3, 2, 3))
    qdd = forward_dynamics(arm, q, qd, tau, G, Ft, Nt)  # m = 2: one gravity and one load per row
    for i in range(2):
        np.testing.assert_allclose(newton_euler(arm, q[i], qd[i], qdd[i], G[i], Ft[i], Nt[i]), tau[i], rtol=0, atol=1e-9)
    with pytest.raises(ValueError, match=r"^gravity must have shape \(3,\) or \(2, 3\), got shape \(3, 3\)$"):
        forward_dynamics(arm, q, qd, tau, np.zeros((3, 3)))
    # one pose, with friction (the path that validates the loads as arrays): only (3,)
    friction = lambda q, qd: 0.2 * qd  # noqa: E731
    for name in ("gravity", "f_tip", "n_tip"):
        with pytest.raises(ValueError, match=rf"^{name} must have shape \(3,\), got shape \(1, 3\)$"):
            forward_dynamics(arm, q[0], qd[0], tau[0], friction=friction, **{name: np.zeros((1, 3))})
    qdd = forward_dynamics(arm, q[0], qd[0], tau[0], G[0], Ft[0], Nt[0], friction=friction)
    np.testing.assert_allclose(newton_euler(arm, q[0], qd[0], qdd, G[0], Ft[0], Nt[0]) + 0.2 * qd[0], tau[0],
                               rtol=0, atol=1e-9)


def test_a_batch_of_mass_matrices_is_craigs_closed_form_row_by_row():
    """Craig eq. 6.60 (point masses at the link ends), for each q of a batch."""
    l1, l2, m1, m2 = 1.0, 0.6, 2.0, 1.0
    q = np.random.default_rng(8).uniform(-3, 3, (6, 2))
    c2 = np.cos(q[:, 1])
    M11 = l2**2 * m2 + 2 * l1 * l2 * m2 * c2 + l1**2 * (m1 + m2)
    M12 = l2**2 * m2 + l1 * l2 * m2 * c2
    want = np.stack([np.column_stack([M11, M12]), np.column_stack([M12, np.full(6, l2**2 * m2)])], axis=1)
    got = mass_matrix(_A2, q)
    assert got.shape == (6, 2, 2)
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)


@pytest.mark.parametrize("links", [
    [Link(0, 0, 0)],  # one massless link: M = [[0]]
    [Link(0, 0, 0, mass=1.0, com=(0.5, 0, 0)), Link(0, 1, 0)],  # the outer link massless: det M = 0 exactly
    [Link(0, 0, 0, mass=1.0, com=(0.5, 0, 0)), Link(0, 1, 0, mass=1.0, com=(0.5, 0, 0)), Link(0, 1, 0)],
], ids=["one link", "two links", "three links"])
def test_forward_dynamics_refuses_a_singular_mass_matrix_by_name(links):
    """A link that nothing moves is massless: no acceleration follows from the torques (Craig eq. 6.115)."""
    arm = SerialArm(links)
    n = arm.n
    with pytest.raises(ValueError, match=r"^the mass matrix is singular at q = \[0\.0(, 0\.0)*\]: give every moving "
                                         r"link some mass or inertia$"):
        forward_dynamics(arm, np.zeros(n), np.zeros(n), np.ones(n))


class _RecordingBar:
    """Stands in for tqdm: records how it was made, each update, and whether it was closed."""

    made = []

    def __init__(self, **kwargs):
        self.kwargs, self.n, self.updates, self.closed = kwargs, 0, [], False
        _RecordingBar.made.append(self)

    def update(self, k):
        self.updates.append(k)
        self.n += k

    def close(self):
        self.closed = True


@pytest.mark.parametrize("progress, steps, shown, delay", [
    (True, 1234, True, 0), (False, 20_000, False, None), (None, 19_999, False, None), (None, 20_000, True, 2.0),
])
def test_simulate_shows_a_progress_bar_when_asked_or_on_a_long_run(monkeypatch, progress, steps, shown, delay):
    """The docstring: progress=True shows a bar, False never, None only from 20000 steps (and after 2 s)."""
    import tqdm.auto

    _RecordingBar.made = []
    monkeypatch.setattr(tqdm.auto, "tqdm", _RecordingBar)
    arm = SerialArm([Link(0, 0, 0, mass=1.0, com=(0.5, 0, 0))])  # one link: a fast step
    sim = simulate(arm, [1.0], [0.0], [0.0], 1e-4, steps * 1e-4, gravity=_Z3, progress=progress)
    assert len(sim.t) == steps + 1
    if not shown:
        assert _RecordingBar.made == []
        return
    (bar,) = _RecordingBar.made
    assert bar.kwargs == dict(total=steps, delay=delay, desc="simulate (rk4)", unit="step", leave=False)
    # brought up to date every 500 steps and at the last one, and closed
    assert np.cumsum(bar.updates).tolist() == list(range(500, steps, 500)) + [steps] and bar.closed


def test_simulate_takes_a_duration_within_its_relative_slack_of_the_grid():
    """1e-9 of the duration: 1000 steps of 0.1 s + 1e-12 end 1e-9 s past 100 s, well inside 1e-7 s."""
    arm = SerialArm([Link(0, 0, 0, mass=1.0, com=(0.5, 0, 0))])
    sim = simulate(arm, None, [0.0], [0.0], 0.1 + 1e-12, 100.0, gravity=_Z3, progress=False)
    assert len(sim.t) == 1001
    with pytest.raises(ValueError, match=r"^duration must be a whole number of steps dt, got duration = 1 s and "
                                         r"dt = 0\.3 s \(3\.33333 steps\)$"):
        simulate(arm, None, [0.0], [0.0], 0.3, 1.0, progress=False)


def test_the_energies_of_a_batch_are_those_of_a_turning_rod_row_by_row():
    """One link, mass 2 kg at r = 0.5 m with Izz = 0.1 about its centre: KE = (Izz + m r^2) w^2 / 2, PE = m g r sin q."""
    m, r, izz = 2.0, 0.5, 0.1
    arm = SerialArm([Link(0, 0, 0, mass=m, com=(r, 0, 0), inertia=np.diag([0.05, 0.08, izz]))])
    q, w = np.array([[0.0], [0.4], [-1.1]]), np.array([[1.0], [-2.0], [3.0]])
    ke = 0.5 * (izz + m * r**2) * w[:, 0] ** 2
    pe = m * 9.81 * r * np.sin(q[:, 0])
    np.testing.assert_allclose(kinetic_energy(arm, q, w), ke, rtol=0, atol=1e-12)
    np.testing.assert_allclose(potential_energy(arm, q, (0.0, -9.81, 0.0)), pe, rtol=0, atol=1e-12)
    assert kinetic_energy(arm, q, w).shape == potential_energy(arm, q, (0.0, -9.81, 0.0)).shape == (3,)


@pytest.mark.parametrize("method", ["euler", "rk4"])
def test_a_simulation_records_its_method_and_step(method):
    sim = simulate(_A2, None, [0.1, 0.2], [0.0, 0.0], 0.02, 0.1, method=method, progress=False)
    assert sim.method == method and sim.dt == 0.02
