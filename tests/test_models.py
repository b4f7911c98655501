"""Tests of robolib.models: the planar arms and the PUMA 560 with its published mass properties."""

import numpy as np
import pytest

from robolib.kinematics import Link, SerialArm, fk, link_frames
from robolib.models import PUMA560_LIMITS_DEG, planar_2link, planar_3link, puma560

H = np.pi / 2


# --- planar arms --------------------------------------------------------------------------


def test_planar_3link_table_is_fig_3_8():
    arm = planar_3link(0.3, 0.2, 0.1)
    np.testing.assert_allclose(arm.dh_table(), [[0, 0, 0, 0], [0, 0.3, 0, 0], [0, 0.2, 0, 0]], rtol=0, atol=1e-12)
    np.testing.assert_allclose(arm.tool[:3, 3], [0.1, 0, 0], rtol=0, atol=1e-12)
    # Stretched out along x: the tool tip is at L1 + L2 + L3.
    np.testing.assert_allclose(fk(arm, [0, 0, 0])[:3, 3], [0.6, 0, 0], atol=1e-15, rtol=0)


def test_planar_2link_point_masses():
    arm = planar_2link(1.0, 0.5, m1=2.0, m2=3.0)
    assert [link.mass for link in arm.links] == [2.0, 3.0]
    np.testing.assert_allclose(arm.links[0].com, [1.0, 0, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(arm.links[1].com, [0.5, 0, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(fk(arm, [np.pi / 2, 0])[:3, 3], [0, 1.5, 0], atol=1e-15, rtol=0)


@pytest.mark.parametrize("factory, args", [(planar_3link, (0.1, -0.1, 0.1)), (planar_2link, (0.0, 1.0)), (puma560, (-0.4318,))])
def test_models_reject_non_positive_lengths(factory, args):
    with pytest.raises(ValueError, match="> 0"):
        factory(*args)


# --- PUMA 560: kinematics ------------------------------------------------------------------


def test_puma_table_is_fig_3_21():
    arm = puma560(a2=0.4, a3=0.02, d3=0.15, d4=0.43)
    expected = [[0, 0, 0, 0], [-H, 0, 0, 0], [0, 0.4, 0.15, 0], [-H, 0.02, 0.43, 0], [H, 0, 0, 0], [-H, 0, 0, 0]]
    np.testing.assert_allclose(arm.dh_table(), expected, rtol=0, atol=1e-12)
    assert arm.joint_types == "RRRRRR" and arm.tool is None


def test_puma_zero_pose():
    # All angles zero: upper arm along x0, forearm hanging down, offset d3 along y0 (Fig. 3.18).
    T = fk(puma560(), np.zeros(6))
    np.testing.assert_allclose(T[:3, 3], [0.4318 + 0.0203, 0.15005, -0.4318], atol=1e-15, rtol=0)
    np.testing.assert_allclose(T[:3, :3], np.diag([1.0, -1.0, -1.0]), atol=1e-15, rtol=0)


def test_puma_wrist_axes_meet_at_one_point():
    # Pieper's condition: frames {4}, {5}, {6} share their origin.
    frames = link_frames(puma560(), np.random.default_rng(0).uniform(-3, 3, 6))
    np.testing.assert_allclose(frames[3][:3, 3], frames[4][:3, 3], atol=1e-15, rtol=0)
    np.testing.assert_allclose(frames[3][:3, 3], frames[5][:3, 3], atol=1e-15, rtol=0)


def test_puma_joint_limits():
    arm = puma560()
    np.testing.assert_allclose(np.degrees(arm.qlim), PUMA560_LIMITS_DEG, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.degrees(arm.qlim[:, 1] - arm.qlim[:, 0]), [320, 270, 270, 280, 200, 532], rtol=0, atol=1e-12)
    assert np.all(np.isinf(puma560(limits=False).qlim))


def corke_standard_fk(q):
    """Corke's standard-DH PUMA 560 (Rz(theta) Dz(d) Dx(a) Rx(alpha) per link), the model the limits are tabulated for."""
    rows = [(0, 0, H), (0, 0.4318, 0), (0.15005, 0.0203, -H), (0.4318, 0, H), (0, 0, -H), (0, 0, 0)]
    T = np.eye(4)
    for qi, (d, a, alpha) in zip(q, rows):
        ct, st, ca, sa = np.cos(qi), np.sin(qi), np.cos(alpha), np.sin(alpha)
        T = T @ np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st], [0, sa, ca, d], [0, 0, 0, 1]])
    return T


def test_limits_mapping_from_corke_standard_angles():
    # theta(Craig) = theta(Corke) except theta2 + 180 deg, with Craig's {0} turned by 180 deg about z:
    # then every link frame agrees up to a constant rotation, so the same limits apply joint by joint.
    Rz_pi = np.diag([-1.0, -1.0, 1.0, 1.0])
    arm = puma560()
    for q in np.random.default_rng(5).uniform(-3, 3, (10, 6)):
        qc = q + np.array([0, np.pi, 0, 0, 0, 0])
        np.testing.assert_allclose(fk(arm, qc), Rz_pi @ corke_standard_fk(q), atol=1e-12, rtol=0)
    corke_limits = np.array([[-160, 160], [-45, 225], [-225, 45], [-110, 170], [-100, 100], [-266, 266]], float)
    mapped = corke_limits + np.array([[0, 0], [180, 180], [0, 0], [0, 0], [0, 0], [0, 0]])
    mapped[1] -= 360  # the same interval, written around zero
    np.testing.assert_allclose(mapped, PUMA560_LIMITS_DEG, rtol=0, atol=1e-12)


# --- PUMA 560: mass properties -------------------------------------------------------------

# Armstrong, Khatib & Burdick (1986) as tabulated by Corke (mdl_puma560akb), in AKB's own
# modified-DH frames: rows (alpha_{i-1}, a_{i-1}, d_i), masses, centres of mass, central inertias.
AKB_ROWS = [(0, 0, 0), (-H, 0, 0.2435), (0, 0.4318, -0.0934), (H, -0.0203, 0.4331), (-H, 0, 0), (H, 0, 0)]
AKB_MASS = [0, 17.4, 4.8, 0.82, 0.34, 0.09]
AKB_COM = [[0, 0, 0], [0.068, 0.006, -0.016], [0, -0.070, 0.014], [0, 0, -0.019], [0, 0, 0], [0, 0, 0.032]]
AKB_I = [[0, 0, 0.35], [0.13, 0.524, 0.539], [0.066, 0.0125, 0.066], [1.8e-3, 1.8e-3, 1.3e-3], [0.3e-3, 0.3e-3, 0.4e-3], [0.15e-3, 0.15e-3, 0.04e-3]]


def test_mass_properties_match_akb_in_the_world():
    # The same physical robot in both frame conventions: with AKB's lengths in Craig's table
    # (d3 = 0.2435 - 0.0934, d4 = 0.4331) and the joint-angle map derived in the docstring,
    # every link's centre of mass and inertia must land at the same place in the base frame.
    akb = SerialArm([Link(al, a, d) for al, a, d in AKB_ROWS])
    craig = puma560(a2=0.4318, a3=0.0203, d3=0.2435 - 0.0934, d4=0.4331)
    for q in np.random.default_rng(11).uniform(-np.pi, np.pi, (10, 6)):
        q_akb = np.array([q[0], q[1], q[2] - np.pi, q[3] - np.pi, -q[4], q[5]])
        F_akb, F_craig = link_frames(akb, q_akb), link_frames(craig, q)
        for i, link in enumerate(craig.links):
            R_a, R_c = F_akb[i][:3, :3], F_craig[i][:3, :3]
            com_a = R_a @ AKB_COM[i] + F_akb[i][:3, 3]
            com_c = R_c @ link.com + F_craig[i][:3, 3]
            np.testing.assert_allclose(com_c, com_a, atol=1e-12, rtol=0)
            np.testing.assert_allclose(R_c @ link.inertia @ R_c.T, R_a @ np.diag(AKB_I[i]) @ R_a.T, atol=1e-15, rtol=0)
            assert link.mass == AKB_MASS[i]


def test_mass_properties_are_physical():
    arm = puma560()
    assert sum(link.mass for link in arm.links) == pytest.approx(23.45)
    for link in arm.links:
        eig = np.linalg.eigvalsh(link.inertia)
        assert np.all(eig >= 0)
    # Links 2 to 6 satisfy the triangle inequality of principal moments (Ixx + Iyy >= Izz ...).
    for link in arm.links[1:]:
        a, b, c = np.linalg.eigvalsh(link.inertia)
        assert a + b >= c - 1e-12
    # Craig's frame {2}: the centre of mass of the upper arm sits 6.8 cm along it and 22.75 cm along z2.
    np.testing.assert_allclose(arm.links[1].com, [0.068, 0.006, 0.2275], atol=1e-15, rtol=0)
    np.testing.assert_allclose(arm.links[2].com, [0.0, 0.070, 0.014], atol=1e-15, rtol=0)


def test_akb_to_craig_refuses_a_matrix_that_is_not_a_rotation():
    import pytest

    from robolib.models import akb_to_craig

    with pytest.raises(ValueError, match="R_C_A must be orthonormal"):
        akb_to_craig([0, 0, 0], np.eye(3), 2 * np.eye(3), [0, 0, 0])
