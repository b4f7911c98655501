"""Linear control (Chapter 9): the PD slider's update, and the servo and computed-torque simulations."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from harness import Row, best_time  # noqa: E402

from robolib import control as ctl  # noqa: E402
from robolib.models import planar_2link  # noqa: E402
from robolib.plotting import use_book_style  # noqa: E402
from robolib.widgets.control import PDExplorer  # noqa: E402


def run():
    use_book_style()
    ex = PDExplorer(1.0, 1.0, 1.0)
    ex.render(15.0, 7.0)  # the first call renders the static background
    gains = iter(np.tile(np.linspace(1.0, 99.0, 97), 10_000))
    yield Row("control", "PD slider update (roots + response, PNG)", best_time(lambda: ex.render(next(gains), 7.0), repeat=5), "move", goal=0.030)
    yield Row("control", "PD closed-form response, 400 samples", best_time(lambda: ctl.free_response(1.0, 8.0, 16.0, 1.0, 0.0, ex.t)), "call")
    yield Row("control", "PD regulation, 3 s at dt = 1 ms (RK4)", best_time(lambda: ctl.pd_control(1, 1, 1, 15, 7, x0=1.0), repeat=3), "simulation")
    traj = ctl.quintic_trajectory(0.0, 1.0, 2.0)
    yield Row(
        "control",
        "PID servo on a quintic, 5 s at dt = 1 ms",
        best_time(lambda: ctl.servo(1, 0, 0, 100, 20, ki=100, reference=traj, f_dist=1.0, duration=5.0), repeat=3),
        "simulation",
    )
    arm = planar_2link(1.0, 0.8, 2.0, 1.5)
    path = ctl.quintic_trajectory([0.0, 0.0], [np.pi / 2, -np.pi / 3], 2.0)
    yield Row(
        "control",
        "computed torque, 2-link, 3 s at dt = 5 ms",
        best_time(lambda: ctl.computed_torque(arm, path, kp=100, kv=20, duration=3.0), repeat=3, min_time=0.0),
        "simulation",
        goal=2.0,
    )
