"""Chapter 11's drawings: contact, constraints, force control and the wall task.

Each function draws on the axes (or figure) it is given and returns what it
drew, so that a test can check a drawing without looking at pixels:

* :func:`contact_force_vs_error`: the force a position servo presses with
  against surfaces of several stiffnesses (why position control alone fails);
* :func:`constraint_sketches`: Craig's three example tasks (turning a crank,
  sliding a peg on a surface, inserting it in a hole) with their compliance
  frames {C};
* :func:`mass_spring_sketch`: the mass on an environment spring of Craig's
  force-control section;
* :func:`force_responses`: measured-force histories against time;
* :func:`hybrid_diagram`: the hybrid position/force controller's block diagram,
  with its selection matrices S and I - S;
* :func:`wall_task_figure`: the planar arm along a wall, with its force and
  position errors;
* :func:`surface_error_figure`: the force each controller presses with when the
  wall is not where it is believed to be.

Axes of {C}: X_C is drawn solid red, Y_C dashed green, Z_C dotted blue (as
:func:`robolib.plotting.draw_frame` does), and an axis normal to the page as
a dot (towards the reader) or a cross (away).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from numpy.typing import ArrayLike

from ..plotting import (
    JUNCTION_RADIUS,
    PALETTE,
    block,
    block_arrow,
    check_axes,
    draw_arm,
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

    from ..force import Wall
    from ..kinematics import SerialArm

__all__ = [
    "contact_force_vs_error",
    "constraint_sketches",
    "mass_spring_sketch",
    "force_responses",
    "hybrid_diagram",
    "wall_task_figure",
    "surface_error_figure",
]

_AXIS_STYLE = {"X": ("tab:red", "-"), "Y": ("tab:green", "--"), "Z": ("tab:blue", ":")}
_LINES = ["-", "--", "-.", ":"]
_COLORS = list(PALETTE[:5])


def contact_force_vs_error(ax: Axes, k_servo: float, stiffnesses: Sequence[float], max_error: float = 1e-3) -> dict:
    """The force a position servo of stiffness ``k_servo`` presses with, against the set point's error.

    One line per environment stiffness (:func:`robolib.force.position_servo_contact_force`),
    and the servo's own stiffness times the error, the limit of a rigid surface.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    k_servo : float
        The servo's stiffness, N/m.
    stiffnesses : sequence of float
        The environments' stiffnesses, N/m.
    max_error : float, optional
        The largest error drawn, m (the axis is in mm).

    Returns
    -------
    dict
        ``"lines"``: {k_e: Line2D}, ``"rigid"``: the limit's line.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = contact_force_vs_error(ax, 1e5, [1e4, 1e6])
    >>> round(float(drawn["lines"][1e6].get_ydata()[-1]), 2)
    90.91
    >>> plt.close(fig)
    """
    from ..force import position_servo_contact_force

    check_axes(ax)
    err = np.linspace(0.0, max_error, 101)
    lines = {}
    for i, k_e in enumerate(stiffnesses):
        f = position_servo_contact_force(k_servo, k_e, err)
        (lines[k_e],) = ax.plot(1e3 * err, f, _LINES[i % 4], color=_COLORS[i % 5], lw=2.5,
                                label=f"surface $k_e$ = {k_e:.0e} N/m".replace("e+0", "e"))
    (rigid,) = ax.plot(1e3 * err, k_servo * err, color="0.4", lw=1.2, ls=(0, (1, 3)),
                       label="a rigid surface: $k_{servo}\\,\\delta$")
    ax.set(xlabel="set point inside the surface, $\\delta$ (mm)", ylabel="contact force (N)",
           title=f"a position servo of $k_{{servo}}$ = {k_servo:.0e} N/m pressing".replace("e+0", "e"),
           xlim=(0, 1e3 * max_error), ylim=(0, None))
    ax.legend(loc="upper left")
    return {"lines": lines, "rigid": rigid}


def _axis_arrow(ax, origin, direction, name, length=0.6, offset=(0.0, 0.0), gap=0.12, boxed=False):
    color, ls = _AXIS_STYLE[name[0]]
    o, d = np.asarray(origin, float), np.asarray(direction, float)
    head = o + length * d / np.hypot(*d)
    ax.annotate("", xy=tuple(head), xytext=tuple(o),
                arrowprops=dict(arrowstyle="-|>", color=color, lw=2.5, ls=ls, mutation_scale=17), zorder=6)
    tip = head + gap * d / np.hypot(*d) + np.asarray(offset)
    box = dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.85) if boxed else None
    return ax.text(tip[0], tip[1], f"${name[0]}_C$", color=color, ha="center", va="center", fontsize=12, bbox=box,
                   zorder=7)


def _normal_axis(ax, origin, name, towards_reader, offset=(0.16, 0.14)):
    """An axis normal to the page: a dot in a circle (towards the reader) or a cross (away)."""
    color, _ = _AXIS_STYLE[name[0]]
    x, y = origin
    ax.add_patch(plt.Circle((x, y), 0.09, fill=True, fc="white", lw=2.0, ec=color, zorder=5))
    if towards_reader:
        ax.plot([x], [y], "o", ms=4.5, color=color, zorder=6)
    else:
        ax.plot([x - 0.055, x + 0.055], [y - 0.055, y + 0.055], color=color, lw=1.8, zorder=6)
        ax.plot([x - 0.055, x + 0.055], [y + 0.055, y - 0.055], color=color, lw=1.8, zorder=6)
    return ax.text(x + offset[0], y + offset[1], f"${name[0]}_C$", color=color, fontsize=12, ha="left")


def _hatched(ax, x0, x1, y0, y1):
    ax.fill_between([x0, x1], y0, y1, color="0.85", hatch="///", edgecolor="0.5", lw=0)


def _crank(ax):
    a = np.radians(30.0)
    r = 1.0
    u, v = np.array([np.cos(a), np.sin(a)]), np.array([-np.sin(a), np.cos(a)])
    ax.add_patch(plt.Circle((0, 0), 0.12, color="0.35"))  # the axle, seen end on
    ax.plot([0, r * u[0]], [0, r * u[1]], color="0.45", lw=9, solid_capstyle="round")  # the lever
    h = r * u
    ax.add_patch(plt.Circle(tuple(h), 0.13, color="0.2", zorder=4))  # the handle, end on
    ang = np.linspace(-0.4, 2.6, 100)
    ax.plot(r * np.cos(ang), r * np.sin(ang), ":", color="0.5", lw=1.2)
    arc = np.linspace(a + 0.35, a + 1.5, 40)  # the crank turns at the rate alpha
    ax.plot(0.38 * np.cos(arc), 0.38 * np.sin(arc), color="0.2", lw=1.6)
    ax.annotate("", xy=(0.38 * np.cos(arc[-1] + 0.05), 0.38 * np.sin(arc[-1] + 0.05)),
                xytext=(0.38 * np.cos(arc[-2]), 0.38 * np.sin(arc[-2])),
                arrowprops=dict(arrowstyle="-|>", lw=1.6, color="0.2"))
    ax.text(0.5 * np.cos(a + 0.9), 0.5 * np.sin(a + 0.9), "$\\alpha$", fontsize=13, ha="center", va="center")
    ax.text(0.42 * u[0] + 0.06, 0.42 * u[1] - 0.2, "$r$", fontsize=13)
    texts = [_axis_arrow(ax, h, u, "X"), _axis_arrow(ax, h, v, "Y"), _normal_axis(ax, h, "Z", True, (0.12, -0.32))]
    ax.text(0.0, -0.55, "the crank's axle is normal to the page;\nthe handle, end on, spins on its own axis",
            ha="center", va="top", fontsize=10.5)
    ax.set(xlim=(-1.1, 1.9), ylim=(-1.05, 1.6), title="turning a crank")
    return texts


def _peg(ax, x, y_bottom, width=0.3, height=0.9):
    """A peg held near its top by a two-fingered gripper."""
    ax.add_patch(plt.Rectangle((x - width / 2, y_bottom), width, height, color="0.6", zorder=3))
    top = y_bottom + height
    for left in (x - width / 2 - 0.1, x + width / 2 + 0.02):  # the fingers
        ax.add_patch(plt.Rectangle((left, top - 0.3), 0.08, 0.45, color="0.3", zorder=4))
    ax.add_patch(plt.Rectangle((x - width / 2 - 0.12, top + 0.15), width + 0.24, 0.1, color="0.3", zorder=4))


def _peg_sliding(ax):
    _hatched(ax, -1.4, 0.85, -0.7, 0.0)
    _hatched(ax, 1.25, 1.9, -0.7, 0.0)
    _hatched(ax, 0.85, 1.25, -0.7, -0.55)  # the hole's floor
    ax.plot([-1.4, 0.85, 0.85, 1.25, 1.25, 1.9], [0, 0, -0.55, -0.55, 0, 0], color="0.3", lw=1.5)
    x0 = -0.6
    _peg(ax, x0, 0.0)
    ax.annotate("", xy=(0.75, 0.55), xytext=(-0.2, 0.55), arrowprops=dict(arrowstyle="-|>", lw=1.8, color="0.2"))
    ax.text(-0.2, 0.65, "slides towards\nthe hole", ha="left", va="bottom", fontsize=10.5)
    texts = [_normal_axis(ax, (x0, 0.0), "X", False, (-0.42, -0.35)), _axis_arrow(ax, (x0, 0.0), (1, 0), "Y"),
             _axis_arrow(ax, (x0, 0.0), (0, -1), "Z", length=0.55, offset=(0.2, 0.08))]
    ax.set(xlim=(-1.4, 1.9), ylim=(-1.05, 1.6), title="sliding a peg on a surface")
    return texts


def _peg_insertion(ax):
    _hatched(ax, -1.4, -0.19, -1.05, 0.0)
    _hatched(ax, 0.19, 1.9, -1.05, 0.0)
    ax.plot([-1.4, -0.19, -0.19, 0.19, 0.19, 1.9], [0, 0, -1.05, -1.05, 0, 0], color="0.3", lw=1.5)
    yb = -0.3
    _peg(ax, 0.0, yb, width=0.34, height=1.2)
    ax.annotate("", xy=(0.55, 0.2), xytext=(0.55, 0.95), arrowprops=dict(arrowstyle="-|>", lw=1.8, color="0.2"))
    ax.text(0.65, 0.6, "slides into\nthe hole", ha="left", va="center", fontsize=10.5)
    texts = [_axis_arrow(ax, (0.0, yb), (1, 0), "X", length=0.6, offset=(0.02, -0.14)),
             _normal_axis(ax, (0.0, yb), "Y", True, (-0.5, 0.05)),
             _axis_arrow(ax, (0.0, yb), (0, -1), "Z", length=0.55, offset=(0.22, 0.1))]
    ax.set(xlim=(-1.4, 1.9), ylim=(-1.1, 1.6), title="inserting a peg in a hole")
    return texts


def constraint_sketches(fig: Figure) -> dict:
    """Craig's three example tasks, each with its compliance frame {C}, in three panels of ``fig``.

    Turning a crank, seen along its axle; sliding a peg across a surface
    towards a hole, and inserting it, seen from the side.  The frames match
    :data:`robolib.force.TASKS`.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        An empty figure.

    Returns
    -------
    dict
        {"crank", "peg-sliding", "peg-insertion"}: the axes' labels (Text) of each panel.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib Figure.

    Examples
    --------
    >>> fig = plt.figure(figsize=(9, 3))
    >>> drawn = constraint_sketches(fig)
    >>> sorted(drawn), [t.get_text() for t in drawn["crank"]]
    (['crank', 'peg-insertion', 'peg-sliding'], ['$X_C$', '$Y_C$', '$Z_C$'])
    >>> plt.close(fig)
    """
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    axes = fig.subplots(1, 3)
    drawn = {}
    for ax, (name, draw) in zip(axes, [("crank", _crank), ("peg-sliding", _peg_sliding),
                                       ("peg-insertion", _peg_insertion)]):
        drawn[name] = draw(ax)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        for side in ax.spines.values():
            side.set_visible(False)
    return drawn


def mass_spring_sketch(ax: Axes) -> dict:
    """The mass m pressing on an environment spring k_e, pushed by the actuator's force f.

    x is measured from first contact, so the force the mass exerts on the
    environment, as a force sensor reads it, is f_e = k_e x.  A disturbance
    f_dist pushes back.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the drawing sets their limits and aspect and hides the frame.

    Returns
    -------
    dict
        ``"mass"``: the block, ``"spring"``: the environment's spring,
        ``"force"``, ``"disturbance"``: the arrows.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = mass_spring_sketch(ax)
    >>> drawn["mass"].get_xy(), "$f_e = k_e x$" in [t.get_text() for t in ax.texts]
    ((1.0, -0.6), True)
    >>> plt.close(fig)
    """
    check_axes(ax)
    mass = plt.Rectangle((1.0, -0.6), 1.2, 1.2, color="0.55")
    ax.add_patch(mass)
    ax.text(1.6, 0.0, "$m$", ha="center", va="center", fontsize=18, color="w")
    force = ax.annotate("", xy=(1.0, 0.2), xytext=(0.0, 0.2),
                        arrowprops=dict(arrowstyle="-|>", lw=2.5, color="tab:red"))
    ax.text(0.5, 0.33, "actuator $f$", color="tab:red", ha="center", va="bottom")
    dist = ax.annotate("", xy=(0.1, -0.3), xytext=(1.0, -0.3),
                       arrowprops=dict(arrowstyle="-|>", lw=2.0, color="tab:orange", ls="--"))
    ax.text(0.5, -0.45, "$f_{dist}$", color="tab:orange", ha="center", va="top")
    (spring,) = ax.plot(*spring_zigzag(2.2, 3.8, 0.0, n=8, h=0.16), color="tab:blue", lw=2.2)
    ax.text(3.0, 0.3, "environment $k_e$", ha="center", color="tab:blue")
    ax.text(3.0, -0.42, "$f_e = k_e x$", ha="center", color="tab:blue")
    ax.fill_between([3.8, 4.1], -0.8, 0.8, color="0.85", hatch="///", edgecolor="0.5")
    ax.plot([3.8, 3.8], [-0.8, 0.8], color="0.3", lw=2)
    ax.annotate("", xy=(3.0, -0.95), xytext=(2.2, -0.95), arrowprops=dict(arrowstyle="-|>", lw=1.5))
    ax.plot([2.2, 2.2], [-1.05, -0.85], color="k")
    ax.text(2.6, -1.1, "$x$ (0 at first contact)", ha="center", va="top")
    ax.set(xlim=(-0.2, 4.3), ylim=(-1.45, 0.9), aspect="equal")
    ax.set_axis_off()
    return {"mass": mass, "spring": spring, "force": force, "disturbance": dist}


def force_responses(ax: Axes, curves: Sequence[tuple[str, ArrayLike, ArrayLike]], f_d: float,
                    predicted: Sequence[tuple[ArrayLike, ArrayLike]] = (), title: str = "") -> list:
    """Measured-force histories f_e(t), one line style each, with f_d dotted and optional closed forms.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    curves : sequence of (str, array_like, array_like)
        (label, t in s, f_e in N).
    f_d : float
        The desired force, N, drawn as a dotted line.
    predicted : sequence of (array_like, array_like), optional
        Closed-form (t, f_e) curves, drawn as thin black dots on top.
    title : str, optional

    Returns
    -------
    list of matplotlib.lines.Line2D
        The curves' lines, in order.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> lines = force_responses(ax, [("a", [0, 1], [0, 10]), ("b", [0, 1], [0, 9])], 10.0)
    >>> [line.get_linestyle() for line in lines]
    ['-', '--']
    >>> plt.close(fig)
    """
    check_axes(ax)
    t_max = max(float(np.max(t)) for _, t, _ in curves)
    ax.axhline(f_d, color="0.3", lw=1.2, ls=":", label=f"$f_d$ = {f_d:g} N")
    lines = []
    for i, (label, t, f) in enumerate(curves):
        (line,) = ax.plot(t, f, _LINES[i % 4], color=_COLORS[i % 5], lw=2.5, label=label)
        lines.append(line)
    for j, (t, f) in enumerate(predicted):
        ax.plot(t, f, ".", color="k", ms=2.5, label="closed form" if j == 0 else None)
    ax.set(xlabel="time (s)", ylabel="contact force $f_e$ (N)", xlim=(0, t_max), title=title)
    ax.legend(loc="lower right")
    return lines


def hybrid_diagram(ax: Axes) -> dict:
    """The hybrid position/force controller (Raibert and Craig) for an arm, as a block diagram.

    The position servo works on the position error, the force servo on the
    force error, both in the compliance frame; S passes the position servo's
    output on the position-controlled axes and I - S the force servo's on
    the others; Cartesian decoupling turns the sum a* into joint torques and
    feeds the desired force forward.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the drawing sets their limits and hides the frame.

    Returns
    -------
    dict
        ``"blocks"``: {name: Rectangle} for "position", "force", "S", "I-S",
        "decoupling", "arm"; ``"junctions"``: {name: Circle} for "position",
        "force", "sum".

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = hybrid_diagram(ax)
    >>> sorted(drawn["blocks"]), sorted(drawn["junctions"])
    (['I-S', 'S', 'arm', 'decoupling', 'force', 'position'], ['force', 'position', 'sum'])
    >>> plt.close(fig)
    """
    check_axes(ax)
    yp, yf, ym = 3.0, 0.0, 1.5  # the position row, the force row, the middle
    top, bottom = 4.1, -1.1
    xj = 1.5
    xa, wa = 13.85, 1.5  # the arm's block
    xr = xa + wa / 2 + 0.35  # where the measurements turn back
    # the errors: the position (and rate) from the joint sensors over the top, f_e from the force sensor underneath
    junctions = {
        "position": servo_loop(ax, xj, yp, 0.1, 2.45, ([xa + wa / 2, xr, xr, xj], [ym + 0.3, ym + 0.3, top, top]),
                               "$x_d$", "$e$"),
        "force": servo_loop(ax, xj, yf, 0.1, 2.45,
                            ([xa + wa / 2, xr + 0.2, xr + 0.2, xj], [ym - 0.3, ym - 0.3, bottom, bottom]),
                            "$f_d$", "$e_f$"),
    }
    blocks = {
        "position": block(ax, 3.9, yp, "position servo\n$R^T\\ddot x_d + K_v\\dot e + K_p e$", w=2.9, h=1.0,
                          color="tab:green"),
        "force": block(ax, 3.9, yf, "force servo\n$k_{pf}\\,e_f/k_e - k_{vf}R^T\\dot x$", w=2.9, h=1.0,
                       color="tab:orange"),
    }
    blocks["S"] = block(ax, 6.3, yp, "$S$", w=0.8, h=0.7, color="tab:green")
    blocks["I-S"] = block(ax, 6.3, yf, "$I - S$", w=1.0, h=0.7, color="tab:orange")
    block_arrow(ax, (5.35, yp), (5.9, yp))
    block_arrow(ax, (5.35, yf), (5.8, yf))
    xs = 7.6
    junctions["sum"] = summing_junction(ax, xs, ym)
    signal_into_junction(ax, xs, ym, [6.7, xs], [yp, yp])
    signal_into_junction(ax, xs, ym, [6.8, xs], [yf, yf])
    xd, wd = 10.45, 4.5
    blocks["decoupling"] = block(
        ax, xd, ym,
        "Cartesian decoupling\n$\\tau = M J^{-1}(R\\,a^* - \\dot J\\dot\\theta) + V + G$\n$+\\ J^T R\\,(I - S) f_d$",
        w=wd, h=1.5, color="tab:blue")
    block_arrow(ax, (xs + JUNCTION_RADIUS, ym), (xd - wd / 2, ym))
    ax.text(7.95, ym + 0.2, "$a^*$", ha="center", fontsize=11)
    blocks["arm"] = block(ax, xa, ym, "arm\nand wall", w=wa, h=1.1, color="0.3")
    block_arrow(ax, (xd + wd / 2, ym), (xa - wa / 2, ym), "$\\tau$")
    # f_d fed forward to the decoupling block
    signal_line(ax, [0.6, 0.6, xd], [yf, -0.6, -0.6])
    signal_dot(ax, 0.6, yf)
    block_arrow(ax, (xd, -0.6), (xd, ym - 0.75))
    ax.text(8.0, top + 0.08, "$x,\\ \\dot x$ (joint sensors, $R^T$ into {C})", ha="center", va="bottom", fontsize=11)
    ax.text(8.0, bottom - 0.1, "$f_e$ (force sensor)", ha="center", va="top", fontsize=11)
    ax.set(xlim=(-0.1, 15.4), ylim=(-1.7, 4.6))
    ax.set_axis_off()
    return {"blocks": blocks, "junctions": junctions}


def wall_task_figure(fig: Figure, arm: SerialArm, wall: Wall, runs: Sequence[tuple[str, object]],
                     snapshots: Sequence[float] = (0.0, 0.6, 1.0, 1.5), drawn_run: int = 0) -> dict:
    """The arm along the wall (top), and each run's contact force and position error along the wall (below).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        An empty figure.
    arm : SerialArm
        The arm the runs simulated.
    wall : robolib.force.Wall
    runs : sequence of (str, WallRun)
        Labelled runs of :func:`robolib.force.wall_task`, drawn with one line style each.
    snapshots : sequence of float, optional
        The times (s) at which run ``drawn_run`` is drawn, lighter to darker.
    drawn_run : int, optional
        Which run the left panel shows.

    Returns
    -------
    dict
        ``"arm"``, ``"force"``, ``"error"``: the three axes; ``"lines"``:
        {label: (force line, error line)}.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib Figure.
    ValueError
        If there are no runs.

    Examples
    --------
    A tenth of a second of the hybrid controller pressing on a table with 10 N:

    >>> from robolib.control import quintic_trajectory
    >>> from robolib.force import Wall, wall_task
    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 0.8, m1=2.0, m2=1.5)
    >>> table = Wall((0.0, -0.5), (0.0, -1.0), 1e4)
    >>> run = wall_task(arm, table, quintic_trajectory(0.6, 0.62, 0.1), f_d=10.0, duration=0.1, dt=0.005)
    >>> fig = plt.figure(figsize=(7.4, 6))
    >>> drawn = wall_task_figure(fig, arm, table, [("hybrid", run)], snapshots=(0.0, 0.1))
    >>> sorted(drawn["lines"]), drawn["force"].get_ylabel()
    (['hybrid'], 'contact force $f_e$ (N)')
    >>> plt.close(fig)
    """
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    if not runs:
        raise ValueError("runs must hold at least one (label, WallRun)")
    # the arm across the top, the two histories side by side below it: at about 7.4 inches wide the
    # figure fits the book's text column without being scaled down, so its labels stay readable
    grid = fig.add_gridspec(2, 2, height_ratios=[1.2, 1.0], hspace=0.38, wspace=0.36)
    ax_arm = fig.add_subplot(grid[0, :])
    ax_f, ax_e = fig.add_subplot(grid[1, 0]), fig.add_subplot(grid[1, 1])
    run = runs[drawn_run][1]
    t_hat, n_hat = wall.tangent, wall.normal
    s_lo, s_hi = float(run.s.min()) - 0.45, float(run.s.max()) + 0.3
    a, b = wall.point + s_lo * t_hat, wall.point + s_hi * t_hat
    depth = 0.16
    poly = np.array([a, b, b + depth * n_hat, a + depth * n_hat])
    ax_arm.add_patch(plt.Polygon(poly, closed=True, facecolor="0.85", hatch="///", edgecolor="0.5"))
    ax_arm.plot([a[0], b[0]], [a[1], b[1]], color="0.3", lw=2)
    shades = np.linspace(0.75, 0.1, len(snapshots))
    for t_snap, shade in zip(snapshots, shades):
        i = int(np.argmin(np.abs(run.t - t_snap)))
        draw_arm(ax_arm, arm, run.q[i], color=str(shade))
        ax_arm.text(*(run.p[i] + 0.09 * n_hat), f"{round(float(run.t[i]), 2):g} s", fontsize=10.5, ha="center",
                    va="center", color=str(min(shade, 0.45)),
                    bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.85))
    ax_arm.plot([0], [0], "s", color="0.2", ms=9)
    origin = wall.point + (s_lo + 0.06) * t_hat  # {C}'s axes, drawn clear of the arm at the wall's near end
    _axis_arrow(ax_arm, origin, t_hat, "X", length=0.17, gap=0.0, offset=0.07 * n_hat, boxed=True)
    _axis_arrow(ax_arm, origin, n_hat, "Y", length=0.1, gap=0.0, offset=0.07 * t_hat + 0.02 * n_hat, boxed=True)
    ax_arm.set(aspect="equal", xlabel="x (m)", ylabel="y (m)", title="the arm along the wall")
    lines = {}
    ax_f.axhline(run.f_d, color="0.3", lw=1.2, ls=":", label=f"$f_d$ = {run.f_d:g} N")
    for i, (label, r) in enumerate(runs):
        (lf,) = ax_f.plot(r.t, r.f_e, _LINES[i % 4], color=_COLORS[i % 5], lw=2.2, label=label)
        (le,) = ax_e.plot(r.t, 1e3 * r.e_s, _LINES[i % 4], color=_COLORS[i % 5], lw=2.2, label=label)
        lines[label] = (lf, le)
    ax_f.set(xlabel="time (s)", ylabel="contact force $f_e$ (N)", title="force into the wall")
    ax_e.set(xlabel="time (s)", ylabel="$s_d - s$ (mm)", title="error along the wall")
    ax_e.axhline(0, color="0.5", lw=0.8)
    ax_f.legend(loc="lower right", fontsize=10)
    return {"arm": ax_arm, "force": ax_f, "error": ax_e, "lines": lines}


def surface_error_figure(ax: Axes, predicted: dict, simulated: dict, f_d: float) -> dict:
    """The force each controller presses with at rest, against how far the wall is from where it is believed.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    predicted : dict
        {label: (errors in m, forces in N)}, drawn as lines.
    simulated : dict
        {label: (errors in m, forces in N)}, drawn as markers on the line of the same label.
    f_d : float
        The desired force, N.

    Returns
    -------
    dict
        {label: (line, markers)}.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.

    Examples
    --------
    >>> fig, ax = plt.subplots()
    >>> drawn = surface_error_figure(ax, {"a": ([0, 1e-3], [10, 12])}, {"a": ([0], [10.0])}, 10.0)
    >>> drawn["a"][1].get_marker()
    'o'
    >>> plt.close(fig)
    """
    check_axes(ax)
    markers = ["o", "s", "^", "D"]
    drawn = {}
    ax.axhline(f_d, color="0.3", lw=1.0, ls=":")
    for i, (label, (err, force)) in enumerate(predicted.items()):
        (line,) = ax.plot(1e3 * np.asarray(err), force, _LINES[i % 4], color=_COLORS[i % 5], lw=2.2, label=label)
        pts = None
        if label in simulated:
            e_s, f_s = simulated[label]
            (pts,) = ax.plot(1e3 * np.asarray(e_s), f_s, markers[i % 4], color=_COLORS[i % 5], ms=8, mfc="none",
                             mew=2)
        drawn[label] = (line, pts)
    ax.plot([], [], "o", color="0.3", mfc="none", mew=2, label="simulated")
    ax.set(xlabel="the wall is nearer than believed by (mm)", ylabel="contact force at rest (N)")
    ax.legend(loc="upper left", fontsize=9)
    return drawn
