"""Chapter 9's block diagrams: control-law partitioning and the servos built on it.

Each function draws one diagram on the axes it is given, in the same style
(:func:`robolib.plotting.block` boxes, :func:`robolib.plotting.block_arrow`
signals, circles for summing junctions, and :func:`robolib.plotting.servo_loop`
where a loop closes on its error) and returns what it drew, so that a
test can check the diagram without looking at pixels:

* :func:`spring_mass_damper`: the block of Craig eq. 9.34 on its spring and
  damper, pushed by an actuator;
* :func:`partitioning_diagram`: f = alpha f' + beta turns the plant into a
  unit mass (Craig Sec. 9.5);
* :func:`trajectory_following_diagram`: the servo law f' = x_d'' + kv e' + kp e
  (Craig eq. 9.50) around the partitioned plant;
* :func:`disturbance_rejection_diagram`: the same with a disturbance force
  entering at the plant (eq. 9.53) and, optionally, the integral term of
  eq. 9.57;
* :func:`computed_torque_diagram`: the same structure for an arm, with
  alpha = M(theta) and beta = V(theta, theta') + G(theta);
* :func:`arm_tracking_figure`: the joint errors of arm simulations and
  snapshots of the arm, for the computed-torque runs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from numpy.typing import ArrayLike

from ..plotting import (
    JUNCTION_RADIUS,
    block,
    block_arrow,
    check_axes,
    servo_loop,
    signal_dot,
    signal_into_junction,
    signal_line,
    spring_zigzag,
    summing_junction,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.typing import ColorType

    from ..control import Response
    from ..kinematics import SerialArm

__all__ = [
    "spring_mass_damper",
    "partitioning_diagram",
    "trajectory_following_diagram",
    "disturbance_rejection_diagram",
    "computed_torque_diagram",
    "arm_tracking_figure",
]

def _region(ax, x0, y0, x1, y1, text, color, inset=0.08):
    """A dashed outline around part of a diagram, named just below its lower edge, ``inset`` from its left."""
    rect = plt.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ls="--", lw=1.2, edgecolor=color)
    ax.add_patch(rect)
    ax.text(x0 + inset, y0 - 0.04, text, ha="left", va="top", fontsize=10, color=color)
    return rect


def spring_mass_damper(ax: Axes) -> dict:
    """Draw the block of Craig eq. 9.34: mass m on a spring k and a damper b from a wall, pushed by a force f.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the drawing sets their limits and aspect and hides the frame.

    Returns
    -------
    dict
        ``"spring"``: the spring's line, ``"damper"``: the lines of the dashpot,
        ``"mass"``: the block's rectangle, ``"force"``: the actuator's arrow.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = spring_mass_damper(ax)
    >>> drawn["mass"].get_xy(), len(drawn["damper"])
    ((2.0, -0.8), 4)
    >>> plt.close(fig)
    """
    check_axes(ax)
    ax.fill_between([-0.25, 0.0], -0.9, 0.9, color="0.75", hatch="///", edgecolor="0.4")  # the wall
    ax.plot([0, 0], [-0.9, 0.9], color="0.3", lw=2)
    (spring,) = ax.plot(*spring_zigzag(0, 2.0, 0.45), color="tab:blue", lw=2)
    ax.text(1.0, 0.68, "spring $k$", ha="center", color="tab:blue")
    damper = [
        ax.plot(xs, ys, color="tab:purple", lw=2)[0]
        for xs, ys in [([0, 0.9], [-0.45, -0.45]), ([0.9, 0.9], [-0.62, -0.28]),
                       ([0.75, 1.35, 1.35, 0.75], [-0.66, -0.66, -0.24, -0.24]), ([1.35, 2.0], [-0.45, -0.45])]
    ]
    ax.text(1.05, -0.9, "damper $b$", ha="center", color="tab:purple")
    mass = plt.Rectangle((2.0, -0.8), 1.1, 1.6, color="0.55")
    ax.add_patch(mass)
    ax.text(2.55, 0.0, "$m$", ha="center", va="center", fontsize=18, color="w")
    force = ax.annotate("", xy=(4.0, 0.0), xytext=(3.1, 0.0),
                        arrowprops=dict(arrowstyle="-|>", lw=2.5, color="tab:red"))
    ax.text(3.6, 0.15, "actuator\nforce $f$", color="tab:red", ha="center", va="bottom")
    ax.annotate("", xy=(3.0, -1.15), xytext=(2.0, -1.15), arrowprops=dict(arrowstyle="-|>", lw=1.5))
    ax.plot([2.0, 2.0], [-1.25, -1.05], color="k")
    ax.text(2.5, -1.4, "$x$ (0 where the spring is relaxed)", ha="center")
    ax.set(xlim=(-0.4, 4.4), ylim=(-1.6, 1.0), aspect="equal")
    ax.set_axis_off()
    return {"spring": spring, "damper": damper, "mass": mass, "force": force}


def partitioning_diagram(ax: Axes) -> dict:
    """Draw control-law partitioning, f = alpha f' + beta with alpha = m, beta = b x' + k x (Craig Sec. 9.5).

    The servo law computes f' from the measured x and x'; alpha scales it, a
    summing junction adds beta, and the sum f drives the plant
    m x'' + b x' + k x = f, whose state is fed back.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the diagram sets their limits and hides the frame.

    Returns
    -------
    dict
        ``"blocks"``: name -> the outlined rectangle ("servo", "alpha", "beta", "plant");
        ``"junctions"``: the summing junctions' circles.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = partitioning_diagram(ax)
    >>> sorted(drawn["blocks"]), len(drawn["junctions"])
    (['alpha', 'beta', 'plant', 'servo'], 1)
    >>> plt.close(fig)
    """
    check_axes(ax)
    blocks = {
        "servo": block(ax, 1.5, 1.2, "servo law\n$f' = -k_v\\dot x - k_p x$", w=2.5, h=1.0, color="tab:green"),
        "alpha": block(ax, 4.3, 1.2, "$\\alpha = m$", w=1.2),
        "plant": block(ax, 8.1, 1.2, "plant\n$m\\ddot x + b\\dot x + kx = f$", w=2.6, h=1.0, color="0.3"),
        "beta": block(ax, 6.0, -0.4, "$\\beta = b\\dot x + kx$", w=2.0),
    }
    junctions = [summing_junction(ax, 6.0, 1.2)]
    block_arrow(ax, (2.75, 1.2), (3.7, 1.2), "$f'$")
    signal_into_junction(ax, 6.0, 1.2, [4.9], [1.2])
    block_arrow(ax, (6.0 + JUNCTION_RADIUS, 1.2), (6.8, 1.2), "$f$")
    signal_into_junction(ax, 6.0, 1.2, [6.0], [0.0])
    signal_line(ax, [9.4, 10.0, 10.0, 0.2, 0.2], [1.2, 1.2, -1.3, -1.3, 1.2])
    block_arrow(ax, (0.2, 1.2), (0.25, 1.2))
    block_arrow(ax, (6.0, -1.3), (6.0, -0.8))
    signal_dot(ax, 6.0, -1.3)
    ax.text(10.1, -0.2, "$x, \\dot x$", fontsize=12)
    ax.text(4.5, 2.15, "model-based part: $\\alpha$ and $\\beta$ make the plant a unit mass", ha="center",
            color="tab:blue")
    ax.set(xlim=(-0.2, 10.8), ylim=(-1.6, 2.5))
    ax.set_axis_off()
    return {"blocks": blocks, "junctions": junctions}


def _servo_diagram(ax, arm=False, disturbance=False, integral=False):
    """The partitioned trajectory-following servo, for a block or (``arm``) an arm."""
    check_axes(ax)
    if arm:
        x, xd, xdd = "\\theta", "\\dot\\theta", "\\ddot\\theta"
        e, ed, kp, kv, ki = "E", "\\dot E", "K_p", "K_v", "K_i"
        fp, f = "\\tau'", "\\tau"
        alpha, beta, bw = "$\\alpha = M(\\theta)$", "$\\beta = V(\\theta, \\dot\\theta) + G(\\theta)$", 2.7
        plant = "arm\n$M\\ddot\\theta + V + G = \\tau$"
    else:
        x, xd, xdd = "x", "\\dot x", "\\ddot x"
        e, ed, kp, kv, ki = "e", "\\dot e", "k_p", "k_v", "k_i"
        fp, f = "f'", "f"
        alpha, beta, bw = "$\\alpha = m$", "$\\beta = b\\dot x + kx$", 1.8
        plant = "plant\n$m\\ddot x + b\\dot x + kx = f$"
        if disturbance:
            plant = "plant\n$m\\ddot x + b\\dot x + kx$\n$= f - f_{dist}$"
    yx, ya, yv = 2.6, 1.2, 0.0           # the rows of x_d, x_d'' and x_d'
    top, bottom = 3.4, -0.9               # the feedback lines of x and of x'
    xs, xm = 2.6, 5.8                     # the error junctions and the servo's junction
    xr = 13.0                             # where the measured state turns back
    blocks = {"trajectory": block(ax, 0.8, ya, "trajectory\ngenerator", w=1.4, h=3.2, color="0.3")}
    # the errors e = x_d - x and e' = x_d' - x', the measured state fed back over the top and under the bottom
    junctions = {"e": servo_loop(ax, xs, yx, 1.5, 3.55, ([xr, xr, xs], [bottom, top, top]), f"${x}_d$", f"${e}$"),
                 "ed": servo_loop(ax, xs, yv, 1.5, 3.55, ([xr, xs], [bottom, bottom]), f"${xd}_d$", f"${ed}$"),
                 "servo": summing_junction(ax, xm, ya)}
    signal_into_junction(ax, xm, ya, [1.5], [ya])
    ax.text(2.0, ya + 0.18, f"${xdd}_d$", ha="center", fontsize=11)
    blocks["kp"] = block(ax, 4.0, yx, f"${kp}$", w=0.9, h=0.6, color="tab:green")
    blocks["kv"] = block(ax, 4.0, yv, f"${kv}$", w=0.9, h=0.6, color="tab:green")
    if integral:
        blocks["ki"] = block(ax, 4.0, 1.85, f"${ki}\\int {e}\\,dt$", w=1.1, h=0.55, color="tab:green")
        signal_line(ax, [3.3, 3.3], [yx, 1.85])
        signal_dot(ax, 3.3, yx)
        block_arrow(ax, (3.3, 1.85), (3.45, 1.85))
        junctions["integral"] = summing_junction(ax, 5.0, yx)
        signal_into_junction(ax, 5.0, yx, [4.45], [yx])
        signal_into_junction(ax, 5.0, yx, [4.55, 5.0], [1.85, 1.85])
        signal_into_junction(ax, xm, ya, [5.0 + JUNCTION_RADIUS, xm], [yx, yx])
    else:
        signal_into_junction(ax, xm, ya, [4.45, xm], [yx, yx])
    signal_into_junction(ax, xm, ya, [4.45, xm], [yv, yv])
    # the model-based part
    xa, wa = 7.35, 1.5 if arm else 1.1
    blocks["alpha"] = block(ax, xa, ya, alpha, w=wa, h=0.6)
    block_arrow(ax, (xm + JUNCTION_RADIUS, ya), (xa - wa / 2, ya))
    ax.text(6.35, ya + 0.18, f"${fp}$", ha="center", fontsize=11)
    xb = 8.7
    junctions["beta"] = summing_junction(ax, xb, ya)
    signal_into_junction(ax, xb, ya, [xa + wa / 2], [ya])
    blocks["beta"] = block(ax, xb, 0.0, beta, w=bw, h=0.6)
    signal_into_junction(ax, xb, ya, [xb], [0.3])
    block_arrow(ax, (xb, bottom), (xb, -0.3))
    signal_dot(ax, xb, bottom)
    xp, wp = 11.65, 2.3
    if disturbance:
        xdist = 10.0
        junctions["disturbance"] = summing_junction(ax, xdist, ya, minus=("top",))
        block_arrow(ax, (xb + JUNCTION_RADIUS, ya), (xdist - JUNCTION_RADIUS, ya), f"${f}$")
        signal_into_junction(ax, xdist, ya, [xdist], [2.45])
        ax.text(xdist + 0.12, 2.5, "$f_{dist}$", ha="left", va="bottom", fontsize=12, color="tab:red")
        block_arrow(ax, (xdist + JUNCTION_RADIUS, ya), (xp - wp / 2, ya))
    else:
        block_arrow(ax, (xb + JUNCTION_RADIUS, ya), (xp - wp / 2, ya))
        ax.text((xb + bw / 2 + 0.1 + xp - wp / 2) / 2, ya + 0.18, f"${f}$", ha="center", fontsize=11)
    blocks["plant"] = block(ax, xp, ya, plant, w=wp, h=1.2 if disturbance else 1.0, color="0.3")
    # the measured state, out of the plant to where it turns back to the error junctions
    signal_line(ax, [xp + wp / 2, xr], [ya, ya])
    signal_dot(ax, xr, ya)
    ax.text(7.5, top + 0.08, f"${x}$", ha="center", va="bottom", fontsize=12)
    ax.text(11.0, bottom - 0.1, f"${x},\\ {xd}$", ha="center", va="top", fontsize=12)
    ax.text(3.1, bottom - 0.1, f"${xd}$", ha="center", va="top", fontsize=12)
    regions = {
        "servo": _region(ax, 2.15, -0.5, 6.15, 3.05, "servo part (9.50)" if not integral else "servo part (9.57)",
                         "tab:green", inset=0.6),
        "model": _region(ax, 6.55, -0.5, xb + bw / 2 + 0.1, 1.85, "model-based part", "tab:blue"),
    }
    ax.set(xlim=(-0.1, 13.3), ylim=(-1.5, 3.9))
    ax.set_axis_off()
    return {"blocks": blocks, "junctions": junctions, "regions": regions}


def trajectory_following_diagram(ax: Axes) -> dict:
    """Draw the trajectory-following servo f' = x_d'' + kv e' + kp e (Craig eq. 9.50) on the partitioned block.

    A trajectory generator gives x_d, x_d' and x_d''; two summing junctions
    form the errors e = x_d - x and e' = x_d' - x' (eq. 9.2) from the measured
    state; the gains and the fed-forward x_d'' add up to f'; and the
    model-based part alpha = m, beta = b x' + k x turns f' into the force f.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the diagram sets their limits and hides the frame.

    Returns
    -------
    dict
        ``"blocks"``: name -> rectangle ("trajectory", "kp", "kv", "alpha",
        "beta", "plant"); ``"junctions"``: name -> circle ("e", "ed",
        "servo", "beta"); ``"regions"``: the dashed outlines of the servo
        and model-based parts.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = trajectory_following_diagram(ax)
    >>> sorted(drawn["junctions"])
    ['beta', 'e', 'ed', 'servo']
    >>> plt.close(fig)
    """
    return _servo_diagram(ax)


def disturbance_rejection_diagram(ax: Axes, integral: bool = False) -> dict:
    """Draw the partitioned servo with a disturbance f_dist entering at the plant (Craig eq. 9.53).

    The diagram of :func:`trajectory_following_diagram`, with a junction
    before the plant that subtracts f_dist; with ``integral`` the servo part
    also has the term ki * integral of e (eq. 9.57), the PID law.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the diagram sets their limits and hides the frame.
    integral : bool, optional
        Draw the integral term.

    Returns
    -------
    dict
        As :func:`trajectory_following_diagram`, with the junction
        "disturbance" and, with ``integral``, the block "ki" and the
        junction "integral".

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes, or ``integral`` is not a bool.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = disturbance_rejection_diagram(ax, integral=True)
    >>> "disturbance" in drawn["junctions"], "ki" in drawn["blocks"]
    (True, True)
    >>> plt.close(fig)
    """
    if not isinstance(integral, bool):
        raise TypeError(f"integral must be True or False, got {integral!r}")
    return _servo_diagram(ax, disturbance=True, integral=integral)


def computed_torque_diagram(ax: Axes) -> dict:
    """Draw computed-torque control of an arm: tau = M(theta) tau' + V(theta, theta') + G(theta).

    The same structure as :func:`trajectory_following_diagram`, with vectors:
    the servo part tau' = theta_d'' + Kv E' + Kp E, and the model-based part
    alpha = M(theta), beta = V(theta, theta') + G(theta), both computed at
    the measured state.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the diagram sets their limits and hides the frame.

    Returns
    -------
    dict
        As :func:`trajectory_following_diagram`.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = computed_torque_diagram(ax)
    >>> drawn["blocks"]["alpha"].get_width() > 1.0
    True
    >>> plt.close(fig)
    """
    return _servo_diagram(ax, arm=True)


def arm_tracking_figure(
    fig: Figure,
    arm: SerialArm,
    runs: Sequence[tuple[str, Response, ColorType]],
    predicted: ArrayLike | None = None,
    error_runs: int = 2,
    every: int = 25,
    until: int = 200,
) -> dict:
    """Draw the joint errors of arm simulations over time (top row) and snapshots of the arm (bottom row).

    The top row has one panel per joint with the error of the first
    ``error_runs`` runs in degrees (solid, dashed, dash-dotted, ...), and ``predicted`` (the solution of
    Craig eq. 9.52) dotted; the bottom row has one panel per run, with the
    arm drawn every ``every`` samples up to sample ``until``, in its colour
    over the desired poses in thick grey.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        An empty figure.
    arm : SerialArm
        The planar arm whose links are drawn (its x-y plane).
    runs : sequence of (str, Response, color)
        The runs' names, their :class:`robolib.control.Response` (arrays (N, n))
        and colours.
    predicted : array_like, shape (N, n), optional
        The errors (rad) that eq. 9.52 predicts, on the first run's times.
    error_runs : int, optional
        How many of the runs have their errors drawn in the top row.
    every, until : int, optional
        The sampling of the snapshots.

    Returns
    -------
    dict
        ``"errors"``: the top row's axes, one per joint; ``"arms"``: the
        bottom row's, one per run.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib Figure.
    ValueError
        If ``runs`` is empty, or ``error_runs`` is not between 1 and len(runs).

    Examples
    --------
    >>> from robolib.control import computed_torque, quintic_trajectory
    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.8)
    >>> r = computed_torque(arm, quintic_trajectory([0, 0], [1, -1], 0.5), kp=100, kv=20, duration=0.5, dt=0.05)
    >>> fig = plt.figure()
    >>> drawn = arm_tracking_figure(fig, arm, [("exact", r, "tab:green")], error_runs=1, every=2, until=10)
    >>> len(drawn["errors"]), len(drawn["arms"])
    (2, 1)
    >>> plt.close(fig)
    """
    from matplotlib.figure import Figure

    from ..kinematics import link_frames

    if not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    runs = list(runs)
    if not runs:
        raise ValueError("runs must hold at least one (name, Response, color)")
    if not 1 <= error_runs <= len(runs):
        raise ValueError(f"error_runs must be between 1 and {len(runs)}, got {error_runs!r}")
    n, k = runs[0][1].q.shape[1], len(runs)
    gs = fig.add_gridspec(2, n * k, height_ratios=[1, 1.15])
    errors, arms = [], []
    for j in range(n):
        ax = fig.add_subplot(gs[0, k * j:k * j + k])
        for (name, r, colour), style in zip(runs[:error_runs], ["-", "--", "-.", (0, (5, 1, 1, 1))] * len(runs)):
            ax.plot(r.t, np.degrees(r.e[:, j]), ls=style, lw=2.2, color=colour, label=name)
        if predicted is not None:
            ax.plot(runs[0][1].t, np.degrees(np.asarray(predicted)[:, j]), ":", color="k", lw=1.5, label="(9.52)")
        ax.axhline(0, color="0.4", lw=0.8)
        ax.set(xlabel="time (s)", ylabel=f"$E_{j + 1}$ (degrees)", title=f"joint {j + 1} error, computed torque")
        ax.legend(fontsize=9)
        errors.append(ax)
    snaps = slice(0, until, every)
    for col, (name, r, colour) in enumerate(runs):
        ax = fig.add_subplot(gs[1, n * col:n * col + n])
        for qs, c, lw in [(r.x_des[snaps], "0.8", 5), (r.q[snaps], colour, 2.5)]:
            pts = link_frames(arm, qs)[:, :, :2, 3]  # the joints' and the tip's positions, a batch
            pts = np.concatenate([np.zeros((len(qs), 1, 2)), pts], axis=1)
            for p in pts:
                ax.plot(p[:, 0], p[:, 1], "-o", color=c, lw=lw, ms=4)
        ax.set(xlim=(-0.8, 1.9), ylim=(-1.4, 1.5), aspect="equal", title=name)
        ax.title.set_fontsize(10)
        arms.append(ax)
    fig.subplots_adjust(hspace=0.35, wspace=0.9)
    return {"errors": errors, "arms": arms}
