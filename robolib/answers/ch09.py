"""The expected answers of the exercises of Chapter 9 (linear control); see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

def _ctl():
    from .. import control

    return control


ANSWERS: dict[str, Answer] = {
    "ex-ch09-classify": Answer(lambda: _ctl().damping_ratio(2, 4, 8), "zeta = b / (2 sqrt(m k))", 1e-3),
    "ex-ch09-gains": Answer(
        lambda: np.array(_ctl().critical_gains(1, 1, 1, 25)), "k' = k + kp and b' = b + kv = 2 sqrt(m k')", 1e-3
    ),
    "ex-ch09-unstable": Answer(
        lambda: _ctl().characteristic_roots(1, 1 - 2, 1 + 15)[0].real, "the real part of the roots is -b' / 2m", 1e-3
    ),
    "ex-ch09-kp-needed": Answer(lambda: 2.0 / 0.001, "e = f_dist / kp", 1e-3),  # f_dist / the largest error
    "ex-ch09-heavy": Answer(
        lambda: 20.0 / (4.0 * 100.0), "the servo acts on the unit mass: divide the force by m", 1e-3
    ),  # f_dist / (m kp)
    "ex-ch09-pid": Answer(lambda: 100.0 * 20.0, "Routh-Hurwitz: kv kp > ki", 1e-3),  # kp kv
    # Robot vision
}
