"""robolib.integrate against analytic solutions and scipy.integrate.solve_ivp."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from robolib.integrate import euler_step, integrate, rk4_step


def oscillator(i, stage, y):
    return [y[1], -4.0 * y[0]]  # x'' = -4 x: x = cos 2t from (1, 0)


def test_rk4_follows_the_oscillator_to_fourth_order():
    errors = []
    for steps in (50, 100):
        y = integrate(oscillator, [1.0, 0.0], steps, 2.0 / steps)
        errors.append(abs(y[-1, 0] - np.cos(4.0)))
    assert errors[1] < 1e-7
    assert 12 < errors[0] / errors[1] < 20  # halving h divides the error by 2^4


def test_rk4_matches_solve_ivp_with_a_time_dependent_right_hand_side():
    h = 0.01
    forced = lambda t, y: [y[1], np.sin(3.0 * t) - 0.5 * y[1] - 2.0 * y[0]]
    y = integrate(lambda i, stage, y: forced(i * h + 0.5 * stage * h, y), [0.2, 0.0], 300, h)
    ref = solve_ivp(forced, (0.0, 3.0), [0.2, 0.0], t_eval=np.arange(301) * h, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(y, ref.y.T, rtol=0, atol=1e-8)


def test_the_stage_tells_the_start_middle_and_end_of_each_step():
    seen = []
    rk4_step(lambda i, stage, y: seen.append((i, stage)) or [0.0], 7, [1.0], 0.1)
    assert seen == [(7, 0), (7, 1), (7, 1), (7, 2)]


def test_euler_is_the_notes_scheme_6_117():
    """One step by hand: q + q' h + q'' h^2 / 2 and q' + q'' h, with q'' taken at the start."""
    acc = lambda i, stage, y: [y[2], y[3], -y[0], 3.0]
    q1, q2, v1, v2 = euler_step(acc, 0, [1.0, 2.0, 0.5, -1.0], 0.1)
    assert (q1, q2, v1, v2) == pytest.approx((1.0 + 0.05 - 0.005, 2.0 - 0.1 + 0.015, 0.5 - 0.1, -1.0 + 0.3), abs=1e-15)


def test_euler_is_first_order():
    errors = [abs(integrate(oscillator, [1.0, 0.0], n, 2.0 / n, method="euler")[-1, 0] - np.cos(4.0)) for n in (2000, 4000)]
    assert 1.7 < errors[0] / errors[1] < 2.3


def test_after_step_is_called_once_per_step():
    calls = []
    integrate(oscillator, [1.0, 0.0], 5, 0.1, after_step=calls.append)
    assert calls == [0, 1, 2, 3, 4]


@pytest.mark.parametrize(
    "kwargs, word",
    [({"method": "midpoint"}, "method"), ({"h": 0.0}, "h must be > 0"), ({"steps": -1}, "steps must be >= 0")],
)
def test_bad_input_is_rejected(kwargs, word):
    args = {"deriv": oscillator, "y0": [1.0, 0.0], "steps": 3, "h": 0.1, **kwargs}
    with pytest.raises(ValueError, match=word):
        integrate(**args)


def test_euler_asks_for_the_acceleration_once_at_the_start_of_the_step():
    calls = []
    euler_step(lambda i, stage, y: calls.append((i, stage)) or [y[1], 0.0], 7, [0.0, 1.0], 0.1)
    assert calls == [(7, 0)]


def test_zero_steps_give_the_initial_state_alone():
    ys = integrate(lambda i, stage, y: [y[1], -1.0], [1, 2], 0, 0.1)
    assert ys.shape == (1, 2) and ys.dtype == float and ys.tolist() == [[1.0, 2.0]]
