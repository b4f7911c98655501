"""Velocities and dynamics (Chapters 5 and 6): Jacobians, Newton-Euler, simulation, the symbolic M V G.

For a single state the Newton-Euler recursion is 3-vector arithmetic, where
numpy's per-call overhead (about a microsecond per operation) costs more than
the arithmetic.  The alternatives are measured side by side: robolib's
pure-Python float recursion (what ``newton_euler`` uses for one state), the
vectorised numpy recursion run on a batch of one, and a plain per-link numpy
implementation with ``np.cross`` and 3 x 3 matrix products.
"""

import numpy as np
from harness import Row, best_time, once

from robolib.dynamics import _data, _rnea_batch, _rnea_scalar, newton_euler, simulate
from robolib.models import planar_2link
from robolib.chain import link_rotations_origins
from robolib.velocity import jacobian

TOPIC = "dynamics"


def _puma():
    try:
        from robolib.models import puma560

        return puma560(), "PUMA 560"
    except ImportError:  # the model is not there yet: a stand-in with the same DH table
        from robolib.kinematics import Link, SerialArm

        h = np.pi / 2
        rows = [(0, 0, 0), (-h, 0, 0), (0, 0.4318, 0.15005), (-h, 0.0203, 0.4318), (h, 0, 0), (-h, 0, 0)]
        links = [Link(a, b, d, mass=1.0, com=(0.01, 0.02, 0.03), inertia=np.diag([0.01, 0.02, 0.02])) for a, b, d in rows]
        return SerialArm(links), "PUMA-like stand-in"


def _naive_numpy(arm, q, qd, qdd, g):
    """The textbook transcription: one numpy call per vector operation, per link (for comparison only)."""
    Rs = [(R[0], P[0]) for R, P in link_rotations_origins(arm, q[None, :])]
    z = np.array([0.0, 0.0, 1.0])
    w, e, a = np.zeros(3), np.zeros(3), -np.asarray(g, float)
    F, N = [], []
    for i, link in enumerate(arm.links):
        R, P = Rs[i]
        a = R.T @ (np.cross(e, P) + np.cross(w, np.cross(w, P)) + a)
        e = R.T @ e + np.cross(R.T @ w, qd[i] * z) + qdd[i] * z
        w = R.T @ w + qd[i] * z
        ac = np.cross(e, link.com) + np.cross(w, np.cross(w, link.com)) + a
        F.append(link.mass * ac)
        N.append(link.inertia @ e + np.cross(w, link.inertia @ w))
    f, n = np.zeros(3), np.zeros(3)
    tau = np.zeros(arm.n)
    for i in range(arm.n - 1, -1, -1):
        R, P = Rs[i + 1] if i < arm.n - 1 else (np.eye(3), np.zeros(3))
        Rf = R @ f
        n = N[i] + R @ n + np.cross(arm.links[i].com, F[i]) + np.cross(P, Rf)
        f = Rf + F[i]
        tau[i] = n[2]
    return tau


def run():
    arm2 = planar_2link(1.0, 1.0, 1.0, 1.0)
    puma, name = _puma()
    rng = np.random.default_rng(0)
    q6, qd6, qdd6 = rng.uniform(-1, 1, size=(3, 6))

    yield Row(TOPIC, "jacobian, planar 2-link", best_time(lambda: jacobian(arm2, [0.3, 0.4])))
    yield Row(TOPIC, f"jacobian, {name}", best_time(lambda: jacobian(puma, q6)))
    Q = rng.uniform(-np.pi, np.pi, size=(10_000, 6))
    yield Row(TOPIC, f"jacobian, {name}, batch of 10,000", best_time(lambda: jacobian(puma, Q), repeat=3) / 1e4, "state")

    # One Newton-Euler call for the PUMA: the alternatives.
    c = _data(puma)
    args = (q6.tolist(), qd6.tolist(), qdd6.tolist(), [0.0, 0.0, -9.81], [0.0] * 3, [0.0] * 3)
    yield Row(TOPIC, f"newton_euler, {name}, one call (pure-Python floats, the default)", best_time(lambda: newton_euler(puma, q6, qd6, qdd6)))
    yield Row(TOPIC, f"  the float recursion alone, without input checks", best_time(lambda: _rnea_scalar(c, *args)))
    one = [x[None, :] for x in (q6, qd6, qdd6)]
    z3 = np.zeros(3)
    g = np.array([0.0, 0.0, -9.81])
    yield Row(TOPIC, "  alternative: vectorised numpy recursion on a batch of one", best_time(lambda: _rnea_batch(puma, *one, g, z3, z3)))
    yield Row(TOPIC, "  alternative: per-link numpy with np.cross and 3x3 products", best_time(lambda: _naive_numpy(puma, q6, qd6, qdd6, g)))

    Qd, Qdd = rng.uniform(-1, 1, size=(2, 10_000, 6))
    yield Row(
        TOPIC,
        f"newton_euler, {name}, batch of 10,000 states",
        best_time(lambda: newton_euler(puma, Q, Qd, Qdd), repeat=3) / 1e4,
        "state",
        goal=12e-6,
    )
    yield Row(
        TOPIC,
        "simulate planar 2-link, 10 s at 1 ms, RK4",
        min(once(lambda: simulate(arm2, None, [0.3, 0.2], [0.0, 0.0], 1e-3, 10.0, method="rk4", gravity=(0, -9.81, 0), progress=False)) for _ in range(3)),
        "run",
        goal=1.0,
    )
    yield Row(
        TOPIC,
        "simulate planar 2-link, 10 s at 1 ms, Euler (6.117)",
        min(once(lambda: simulate(arm2, None, [0.3, 0.2], [0.0, 0.0], 1e-3, 10.0, method="euler", gravity=(0, -9.81, 0), progress=False)) for _ in range(3)),
        "run",
    )

    from robolib.symbolic import dynamics as sd

    from sympy.core.cache import clear_cache

    def cold_mvg():
        sd.planar2_mvg.cache_clear()
        clear_cache()  # sympy's own cache too, or the second run reuses the first's work
        sd.planar2_mvg()

    yield Row(TOPIC, "planar2_mvg() by Lagrange, cold (then cached)", min(once(cold_mvg) for _ in range(2)), "call")
    yield Row(TOPIC, "planar2_mvg(), cached", best_time(sd.planar2_mvg))
