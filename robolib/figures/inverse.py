"""Drawings of Chapter 4 (inverse kinematics): the planar arm's two solutions, the PUMA's eight, convergence.

Each function draws on the axes or figure it is given and returns what it
drew, so that a test can check the drawing without looking at pixels.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_positive, check_arm
from ..kinematics import SerialArm, wrap_to_limits
from ..plotting import draw_arm, set_axes_equal

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

__all__ = ["planar_two_solutions", "puma_eight_solutions", "convergence"]

_STYLES = [("tab:blue", "-", "o"), ("tab:orange", "--", "s"), ("tab:green", "-.", "^"), ("tab:red", ":", "v")]


def _new_lines(ax, before):
    return ax.lines[before:]


def planar_two_solutions(
    ax: Axes, arm: SerialArm, solutions: Sequence[ArrayLike], goal_xy: ArrayLike, l1: float, l2: float
) -> dict:
    """The planar arm at each of its solutions, with the angles beta and psi of the geometric method.

    The first solution is drawn solid and blue, the second dashed and orange;
    a dotted line of length r joins the shoulder and the wrist; arcs mark
    beta = Atan2(y, x) and psi on either side of it, where
    cos psi = (r^2 + l1^2 - l2^2) / (2 l1 r) (the law of cosines at the shoulder).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D axes.
    arm : SerialArm
        The planar arm (its tool, if any, is drawn too).
    solutions : sequence of array_like, each shape (3,)
        One or two joint vectors, rad.
    goal_xy : array_like, shape (2,)
        The wrist goal (x, y), m.
    l1, l2 : float
        The first two link lengths, m.

    Returns
    -------
    dict
        ``"beta"`` and ``"psi"`` (rad), ``"r"`` (m), and ``"arm_lines"``: one
        list of Line2D per solution.

    Raises
    ------
    ValueError
        If the goal is out of reach of links ``l1`` and ``l2`` (then psi does not exist).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import planar_3link
    >>> from robolib.inverse import ik_planar3
    >>> fig, ax = plt.subplots()
    >>> sols = ik_planar3(0.1, 0.1, np.radians(90), 0.1, 0.1)
    >>> drawn = planar_two_solutions(ax, planar_3link(0.1, 0.1, 0.05), sols, (0.1, 0.1), 0.1, 0.1)
    >>> round(float(np.degrees(drawn["beta"])), 6), round(float(np.degrees(drawn["psi"])), 6)
    (45.0, 45.0)
    >>> plt.close(fig)
    """
    check_arm(arm)
    l1, l2 = as_positive(l1, "l1"), as_positive(l2, "l2")
    x, y = np.asarray(goal_xy, dtype=float)
    r, beta = float(np.hypot(x, y)), float(np.arctan2(y, x))
    cos_psi = (r**2 + l1**2 - l2**2) / (2 * l1 * r) if r > 0 else np.nan
    if not abs(cos_psi) <= 1:
        raise ValueError(f"goal_xy must be within reach of links of {l1} m and {l2} m, got r = {r:.4f} m")
    psi = float(np.arccos(cos_psi))
    arm_lines = []
    for k, sol in enumerate(solutions):
        color, style, _ = _STYLES[k % len(_STYLES)]
        before = len(ax.lines)
        label = "solution {}: ({}) deg".format(k + 1, ", ".join(f"{v:.0f}" for v in np.degrees(sol)))
        draw_arm(ax, arm, sol, color=color, label=label)
        lines = _new_lines(ax, before)
        for line in lines:
            line.set_linestyle(style)
        arm_lines.append(list(lines))
    ax.plot([0, x], [0, y], "k:", lw=1.5)
    ax.text(x / 2 + 0.005, y / 2 - 0.012, "$r$", fontsize=13)
    for radius, a0, a1, text, color in [
        (0.035, 0.0, beta, r"$\beta$", "k"),
        (0.06, beta - psi, beta, r"$\psi$", _STYLES[0][0]),
        (0.06, beta, beta + psi, r"$\psi$", _STYLES[1][0]),
    ]:
        arc = np.linspace(a0, a1, 40)
        ax.plot(radius * np.cos(arc), radius * np.sin(arc), color=color, lw=1.5)
        mid = (a0 + a1) / 2
        ax.text(1.25 * radius * np.cos(mid), 1.25 * radius * np.sin(mid), text, color=color, fontsize=13,
                ha="center", va="center")
    ax.set(aspect="equal", xlabel="x (m)", ylabel="y (m)")
    ax.legend(loc="lower right", fontsize=9)
    return {"beta": beta, "psi": psi, "r": r, "arm_lines": arm_lines}


def puma_eight_solutions(fig: Figure, arm: SerialArm, solutions: Sequence[ArrayLike], T: ArrayLike) -> list:
    """One small 3D drawing per solution of the PUMA 560 for the goal ``T``, in a grid of two rows.

    Each arm is blue (solid) when it is within the joint limits and grey
    (dashed) when not; an orange stub along x4 shows the wrist's posture, a
    black one along z6 the hand's axis, and a red star the wrist centre of the goal.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    arm : SerialArm
        The PUMA 560 (its joint limits colour the arms).
    solutions : sequence of array_like, each shape (6,)
        Up to eight joint vectors, rad.
    T : array_like, shape (4, 4)
        The goal ^0_6 T, m.

    Returns
    -------
    list of (Axes, bool)
        Each subplot and whether its solution is within the limits.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import puma560
    >>> from robolib.kinematics import fk
    >>> puma, q = puma560(), np.radians([30, -40, -50, 40, 50, 20])
    >>> fig = plt.figure()
    >>> [ok for _, ok in puma_eight_solutions(fig, puma, [q], fk(puma, q))]
    [True]
    >>> plt.close(fig)
    """
    check_arm(arm)
    T = np.asarray(T, dtype=float)
    drawn = []
    for k, s in enumerate(solutions):
        ax = fig.add_subplot(2, 4, k + 1, projection="3d")
        ok = bool(wrap_to_limits(arm, s)[1])
        before = len(ax.lines)
        F = draw_arm(ax, arm, s, color="tab:blue" if ok else "0.55")
        for line in _new_lines(ax, before):
            line.set_linestyle("-" if ok else "--")
        ax.plot([0, 0], [0, 0], [-0.6, 0], color="0.7", lw=4)
        wc = F[3][:3, 3]
        ax.plot(*np.array([wc, wc + 0.15 * F[3][:3, 0]]).T, color="tab:orange", lw=3)  # x4: the wrist's posture
        ax.plot(*np.array([wc, wc + 0.15 * F[5][:3, 2]]).T, color="k", lw=2)  # z6: the hand, the same in all
        ax.plot(*T[:3, 3], "r*", markersize=6)
        set_axes_equal(ax, (0.15, 0.15, 0.0), 0.5)
        ax.view_init(elev=20, azim=-60)
        ax.set_xticklabels([]), ax.set_yticklabels([]), ax.set_zticklabels([])
        title = f"{k + 1}: " + ", ".join(f"{v:.0f}" for v in np.degrees(s))
        ax.set_title(title + ("" if ok else "\n(beyond the limits)"), fontsize=8)
        drawn.append((ax, ok))
    return drawn


def convergence(ax: Axes, runs: Mapping[str, Sequence[float]]) -> list:
    """The error norm |e| of each iterative run against the iteration, on a log scale.

    Each run gets its own colour, line style and marker.  A run whose last
    entry is not finite (a step that could not be taken) is drawn up to its
    last finite value.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    runs : mapping of str to sequence of float
        Label -> |e| at iterations 0, 1, 2, ... (m and rad combined).

    Returns
    -------
    list of matplotlib.lines.Line2D
        One per run.

    Raises
    ------
    ValueError
        If ``runs`` is empty or a run has no finite positive value.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> lines = convergence(ax, {"a": [1.0, 0.1, 1e-3], "b": [1.0, 0.5]})
    >>> [len(line.get_xdata()) for line in lines], ax.get_yscale()
    ([3, 2], 'log')
    >>> plt.close(fig)
    """
    if not runs:
        raise ValueError("runs must name at least one run, got an empty mapping")
    lines = []
    for k, (label, values) in enumerate(runs.items()):
        v = np.asarray(values, dtype=float)
        keep = np.isfinite(v) & (v > 0)
        if not keep.any():
            raise ValueError(f"run {label!r} must have a finite positive |e|, got {v.tolist()}")
        color, style, marker = _STYLES[k % len(_STYLES)]
        (line,) = ax.semilogy(np.arange(len(v))[keep], v[keep], color=color, linestyle=style, marker=marker,
                              label=label)
        lines.append(line)
    ax.set(xlabel="iteration", ylabel="|e| (m and rad)")
    ax.legend()
    return lines
