"""The expected answers of the exercises of Chapter 9 (linear control); see :mod:`robolib.answers`.

Each answer is computed from the exercise's data, with the relation the
exercise asks for; the notebook's solution cells derive the same values their
own way and assert them with :func:`robolib.checks.self_check`.

Examples
--------
>>> from robolib.answers import expected
>>> expected("ex-ch09-pid-triple")[0].tolist()    # (s + 5)^3 = s^3 + 15 s^2 + 75 s + 125
[75.0, 15.0, 125.0]
>>> round(float(expected("ex-ch09-wrong-mass")[0]), 6)
0.1
"""

from __future__ import annotations

import numpy as np

from . import Answer


def _ctl():
    from .. import control

    return control


def _pid_triple(a=5.0):
    """(kp, kv, ki) that put the three roots of s^3 + kv s^2 + kp s + ki at s = -a."""
    _, kv, kp, ki = np.poly([-a, -a, -a])
    return np.array([kp, kv, ki])


def _payload_estimate():
    """Ex. 9.7: the first-order rest error at the goal, degrees, of the arm carrying 0.5 kg more than its model."""
    from .. import dynamics
    from ..models import planar_2link

    model = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)  # the notebook's arm, which the controller believes in
    real = planar_2link(1.0, 0.8, m1=2.0, m2=2.0)  # the same arm with a 0.5 kg payload at its tip
    q_goal, g = np.radians([90.0, -60.0]), (0.0, -9.81, 0.0)
    kp, _ = _ctl().gains_for(1, 0, 0, wn=20.0)
    gap = dynamics.gravity_terms(real, q_goal, g) - dynamics.gravity_terms(model, q_goal, g)
    return np.degrees(np.linalg.solve(kp * dynamics.mass_matrix(model, q_goal), gap))


ANSWERS: dict[str, Answer] = {
    "ex-ch09-classify": Answer(lambda: _ctl().damping_ratio(2, 4, 8), "zeta = b / (2 sqrt(m k))", 1e-3),
    "ex-ch09-gains": Answer(
        lambda: np.array(_ctl().critical_gains(1, 1, 1, 25)), "k' = k + kp and b' = b + kv = 2 sqrt(m k')", 1e-3
    ),
    "ex-ch09-unstable": Answer(
        lambda: _ctl().characteristic_roots(1, 1 - 2, 1 + 15)[0].real, "the real part of the roots is -b' / 2m", 1e-3
    ),
    "ex-ch09-kp-needed": Answer(  # the load over the largest error allowed, e = f_dist / kp (eq. 9.56)
        lambda: _ctl().steady_state_error(1.0, 2.0) / 0.001, "e = f_dist / kp", 1e-3
    ),
    "ex-ch09-wrong-mass": Answer(  # at rest the servo's force m^ kp e carries the load
        lambda: 20.0 / (2.0 * 100.0),
        "at rest the actuator's force, alpha kp e with alpha the model's mass, must carry the whole load",
        1e-3,
    ),
    "ex-ch09-pid-triple": Answer(
        _pid_triple, "expand (s + 5)^3 and match it with s^3 + kv s^2 + kp s + ki; answer (kp, kv, ki)", 1e-3
    ),
    "ex-ch09-payload": Answer(
        _payload_estimate,
        "E = (Kp M^(theta_f))^-1 (G(theta_f) - G^(theta_f)) with Kp = wn^2 and the model's M^; answer in degrees",
        5e-3,
    ),
}
