"""Tests of robolib.symbolic.dynamics: the derivations reproduce the notes' expressions and the numeric code."""

import numpy as np
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from robolib.dynamics import gravity_terms, mass_matrix, newton_euler, velocity_terms
from robolib.models import planar_2link
from robolib.symbolic.dynamics import (
    notes_planar2_jacobian_dot,
    notes_planar2_jacobians,
    notes_planar2_mvg,
    planar2_jacobian_dot,
    planar2_jacobians,
    planar2_mvg,
    planar2_mvg_numeric,
    planar2_newton_euler,
    planar2_symbols,
)
from robolib.velocity import jacobian

s = planar2_symbols()


def _zero(M):
    return all(sp.simplify(sp.expand_trig(e)) == 0 for e in M)


def test_jacobians_from_differentiating_fk_are_the_notes_eq_5_66_5_67():
    J0, J3 = planar2_jacobians()
    N0, N3 = notes_planar2_jacobians()
    assert _zero(J0 - N0) and _zero(J3 - N3)


def test_the_notes_jacobian_dot_has_a_typo():
    assert _zero(planar2_jacobian_dot() - notes_planar2_jacobian_dot(as_printed=False))
    assert not _zero(planar2_jacobian_dot() - notes_planar2_jacobian_dot(as_printed=True))


def test_lagrange_and_newton_euler_give_the_notes_M_V_G():
    mvg = planar2_mvg()
    notes = notes_planar2_mvg()
    for ours, theirs in zip(mvg, notes):
        assert _zero(ours - theirs)
    tau = mvg.M * sp.Matrix([s.thdd1, s.thdd2]) + mvg.V + mvg.G
    assert _zero(planar2_newton_euler() - tau)


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.floats(-3, 3), min_size=6, max_size=6),
    st.lists(st.floats(0.1, 2.0), min_size=4, max_size=4),
)
def test_symbolic_equals_numeric(x, par):
    q, qd, qdd = np.array(x[:2]), np.array(x[2:4]), np.array(x[4:])
    l1, l2, m1, m2 = par
    f = planar2_mvg_numeric()
    arm = planar_2link(l1, l2, m1, m2)
    M = np.array(f.M(q, l1, l2, m1, m2), dtype=float)
    V = np.array(f.V(q, qd, l1, l2, m1, m2), dtype=float).ravel()
    G = np.array(f.G(q, l1, l2, m1, m2, 9.81), dtype=float).ravel()
    np.testing.assert_allclose(mass_matrix(arm, q), M, atol=1e-10, rtol=0)
    np.testing.assert_allclose(velocity_terms(arm, q, qd), V, atol=1e-10, rtol=0)
    np.testing.assert_allclose(gravity_terms(arm, q, (0, -9.81, 0)), G, atol=1e-10, rtol=0)
    np.testing.assert_allclose(newton_euler(arm, q, qd, qdd, gravity=(0, -9.81, 0)), M @ qdd + V + G, atol=1e-10, rtol=0)
    J0, J3 = planar2_jacobians()
    subs = {s.th1: q[0], s.th2: q[1], s.l1: l1, s.l2: l2}
    np.testing.assert_allclose(np.array(J0.subs(subs), dtype=float), jacobian(arm, q)[:2], atol=1e-10, rtol=0)
    np.testing.assert_allclose(np.array(J3.subs(subs), dtype=float), jacobian(arm, q, "tool")[:2], atol=1e-10, rtol=0)


def test_acceleration_relation_numerically():
    """Tip acceleration = J qdd + Jdot qd, against a second difference of the tip position."""
    l1, l2 = 0.9, 0.6
    q, qd, qdd = np.array([0.4, 0.9]), np.array([1.2, -0.7]), np.array([0.3, 2.0])
    J0, _ = planar2_jacobians()
    Jd = planar2_jacobian_dot()
    subs = {s.th1: q[0], s.th2: q[1], s.thd1: qd[0], s.thd2: qd[1], s.l1: l1, s.l2: l2}
    acc = np.array(J0.subs(subs), dtype=float) @ qdd + np.array(Jd.subs(subs), dtype=float) @ qd

    def tip(t):
        th = q + qd * t + 0.5 * qdd * t * t
        return np.array([l1 * np.cos(th[0]) + l2 * np.cos(th.sum()), l1 * np.sin(th[0]) + l2 * np.sin(th.sum())])

    h = 1e-4
    np.testing.assert_allclose(acc, (tip(h) - 2 * tip(0) + tip(-h)) / h**2, atol=1e-5, rtol=0)
