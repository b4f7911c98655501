"""Drawings for Chapter 7: joint trajectories, Cartesian paths and their geometric problems.

* :func:`profiles`: position, velocity and acceleration of one or more
  single-joint trajectories against time, with via points and marks;
* :func:`tool_paths`: tool paths seen from above and from the side, such as a
  Cartesian straight line against a joint-space move;
* :func:`joint_rates`: the six joint rates of a path against time;
* :func:`reach_top_view`: a path seen from above with the points the PUMA
  560's wrist cannot reach (Craig Sec. 7.5, type 1);
* :func:`peak_rates`: the largest joint rate against the distance from a
  singularity, on log scales (type 2);
* :func:`solution_branches`: a joint angle of two solutions along a path,
  with the joint limits (type 3).

Each function draws on the axes it is given and returns what it drew by
name, so that tests can check the picture without looking at pixels.  Curves
differ in line style as well as colour (:data:`robolib.plotting.PALETTE`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import FuncFormatter, NullFormatter
from numpy.typing import ArrayLike

from ..plotting import PALETTE

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["profiles", "tool_paths", "joint_rates", "reach_top_view", "peak_rates", "solution_branches"]

#: Line styles that tell curves apart without colour, in the order curves are drawn.
STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 2)))


def _check_axes(ax, name="ax"):
    if not isinstance(ax, plt.Axes):
        raise TypeError(f"{name} must be matplotlib Axes, got {type(ax).__name__}")


def _check_axes_list(axes, count, name="axes"):
    axes = list(np.ravel(axes)) if not isinstance(axes, plt.Axes) else [axes]
    if len(axes) != count:
        raise ValueError(f"{name} must be {count} matplotlib Axes, got {len(axes)}")
    for a in axes:
        _check_axes(a, name)
    return axes


def profiles(
    axes: Sequence[Axes],
    trajectories: Mapping[str, object],
    t: ArrayLike,
    unit: str = "deg",
    points: tuple[ArrayLike, ArrayLike] | None = None,
    marks: Sequence[float] = (),
    lines: bool = False,
) -> dict:
    """Position, velocity and acceleration of single-joint trajectories against time.

    Parameters
    ----------
    axes : sequence of 3 matplotlib.axes.Axes
        For position, velocity and acceleration, in that order.
    trajectories : mapping of str to callable
        Label -> a single-joint trajectory ``t -> (q, qd, qdd)`` (a
        :class:`robolib.trajectory.Trajectory` made from numbers).
    t : array_like, shape (m,)
        The times to draw, s.
    unit : str, optional
        The unit of q for the axis labels ("deg", "rad", "m"); the values are
        drawn as they come.
    points : (times, values), optional
        Via points to mark on the position axes, as circles.
    marks : sequence of float, optional
        Times to mark with thin dotted vertical lines on every axes (blend
        boundaries, say), s.
    lines : bool, optional
        Also draw the straight lines that join the via ``points`` (thin, grey).

    Returns
    -------
    dict
        ``"q"``, ``"qd"``, ``"qdd"``: lists of the lines drawn on each axes,
        one per trajectory; ``"points"``: the via-point markers or None;
        ``"marks"``: the vertical lines.

    Raises
    ------
    TypeError
        If an axes is not matplotlib Axes.
    ValueError
        If ``axes`` does not hold three axes, or ``trajectories`` is empty.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.trajectory import cubic
    >>> fig, axes = plt.subplots(3, 1)
    >>> drawn = profiles(axes, {"cubic": cubic(15.0, 75.0, 3.0)}, np.linspace(0, 3, 31))
    >>> len(drawn["q"]), axes[2].get_ylabel()
    (1, 'acceleration (deg/s²)')
    >>> plt.close(fig)
    """
    ax_q, ax_v, ax_a = _check_axes_list(axes, 3)
    if not trajectories:
        raise ValueError("trajectories must name at least one trajectory")
    t = np.asarray(t, dtype=float)
    drawn: dict = {"q": [], "qd": [], "qdd": [], "points": None, "marks": []}
    for i, (label, traj) in enumerate(trajectories.items()):
        q, qd, qdd = traj(t)
        style = dict(color=PALETTE[i % len(PALETTE)], ls=STYLES[i % len(STYLES)], lw=2.2)
        drawn["q"].append(ax_q.plot(t, q, label=label, **style)[0])
        drawn["qd"].append(ax_v.plot(t, qd, label=label, **style)[0])
        drawn["qdd"].append(ax_a.plot(t, qdd, label=label, **style)[0])
    if points is not None:
        tp, qp = (np.asarray(a, dtype=float) for a in points)
        if lines:
            ax_q.plot(tp, qp, color="0.6", lw=1.0, zorder=1, label="straight lines")
        (drawn["points"],) = ax_q.plot(tp, qp, "o", color="k", mfc="white", ms=7, zorder=5, label="via points")
    for ax in (ax_q, ax_v, ax_a):
        for tm in marks:
            drawn["marks"].append(ax.axvline(tm, color="0.5", lw=0.8, ls=":"))
        ax.axhline(0.0, color="0.5", lw=0.6)
    ax_q.set_ylabel(f"position ({unit})")
    ax_v.set_ylabel(f"velocity ({unit}/s)")
    ax_a.set_ylabel(f"acceleration ({unit}/s²)")
    ax_a.set_xlabel("time (s)")
    ax_q.legend(loc="best")
    return drawn


def tool_paths(axes: Axes | Sequence[Axes], paths: Mapping[str, ArrayLike], unit_scale: float = 1.0) -> dict:
    """Tool (or wrist) paths seen from above (x-y) and, with a second axes, from the side (x-z).

    Parameters
    ----------
    axes : matplotlib.axes.Axes, or a sequence of 1 or 2 of them
        The top view, and optionally the side view.
    paths : mapping of str to array_like of shape (m, 3)
        Label -> positions in the base frame, m.  Start and end are marked
        with a square and a triangle; the base's z axis with a cross.
    unit_scale : float, optional
        Multiplies the positions before drawing (1 for m, 1000 for mm).

    Returns
    -------
    dict
        ``"top"`` and ``"side"``: lists of the lines drawn, one per path
        (``"side"`` empty without a second axes).

    Raises
    ------
    TypeError
        If an axes is not matplotlib Axes.
    ValueError
        If ``axes`` does not hold one or two axes, or a path does not have shape (m, 3).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax = plt.subplots()
    >>> drawn = tool_paths(ax, {"line": [[0, 0, 0], [1, 1, 0.5]]})
    >>> drawn["top"][0].get_xydata().tolist(), drawn["side"]
    ([[0.0, 0.0], [1.0, 1.0]], [])
    >>> plt.close(fig)
    """
    views = list(np.ravel(axes)) if not isinstance(axes, plt.Axes) else [axes]
    if len(views) not in (1, 2):
        raise ValueError(f"axes must be 1 or 2 matplotlib Axes (top view, side view), got {len(views)}")
    for a in views:
        _check_axes(a, "axes")
    unit = "m" if unit_scale == 1.0 else "mm" if unit_scale == 1000.0 else "scaled"
    drawn: dict = {"top": [], "side": []}
    planes = [((0, 1), "top")] + ([((0, 2), "side")] if len(views) == 2 else [])
    for i, (label, p) in enumerate(paths.items()):
        p = np.asarray(p, dtype=float) * unit_scale
        if p.ndim != 2 or p.shape[1] != 3:
            raise ValueError(f"path {label!r} must have shape (m, 3), got shape {p.shape}")
        style = dict(color=PALETTE[i % len(PALETTE)], ls=STYLES[i % len(STYLES)], lw=2.2)
        for ax, ((a, b), key) in zip(views, planes):
            drawn[key].append(ax.plot(p[:, a], p[:, b], label=label, **style)[0])
            ax.plot(p[0, a], p[0, b], "s", color=style["color"], ms=8)
            ax.plot(p[-1, a], p[-1, b], "^", color=style["color"], ms=9)
    views[0].plot(0, 0, "k+", ms=12, mew=2)
    views[0].annotate("$Z_0$", (0, 0), xytext=(6, 6), textcoords="offset points")
    views[0].set(xlabel=f"x ({unit})", ylabel=f"y ({unit})", title="from above")
    if len(views) == 2:
        views[1].set(xlabel=f"x ({unit})", ylabel=f"z ({unit})", title="from the side")
    for ax in views:
        ax.set_aspect("equal", adjustable="datalim")
    views[0].legend(loc="best")
    return drawn


def joint_rates(
    ax: Axes,
    t: ArrayLike,
    qd: ArrayLike,
    limit: float | None = None,
    unit: str = "deg/s",
    quantity: str = "joint rate",
    legend_outside: bool = False,
) -> dict:
    """The joint rates (or angles) of a path against time, one curve per joint.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    t : array_like, shape (m,)
        Times, s.
    qd : array_like, shape (m, n)
        Joint rates, in ``unit``.
    limit : float, optional
        A rate limit to shade beyond, in ``unit``.
    unit : str, optional
        For the axis label.
    quantity : str, optional
        What is drawn, for the axis label ("joint rate", "joint angle").
    legend_outside : bool, optional
        Put the legend to the right of the axes, where it hides no curve
        (for curves that fill the whole axes, such as joint angles).

    Returns
    -------
    dict
        ``"lines"``: one line per joint, labelled "joint 1" ...; ``"limit"``:
        the two limit lines or []; ``"legend"``: the legend.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.
    ValueError
        If ``qd`` is not (m, n) with m = len(t).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax = plt.subplots()
    >>> drawn = joint_rates(ax, [0, 1], [[0, 1], [2, 3]], limit=2.5)
    >>> [l.get_label() for l in drawn["lines"]], len(drawn["limit"])
    (['joint 1', 'joint 2'], 2)
    >>> plt.close(fig)
    """
    _check_axes(ax)
    t = np.asarray(t, dtype=float)
    qd = np.asarray(qd, dtype=float)
    if qd.ndim != 2 or qd.shape[0] != t.shape[0]:
        raise ValueError(f"qd must have shape ({t.shape[0]}, n), one row per time, got shape {qd.shape}")
    drawn: dict = {"lines": [], "limit": []}
    for j in range(qd.shape[1]):
        drawn["lines"].append(ax.plot(t, qd[:, j], color=PALETTE[j % len(PALETTE)], ls=STYLES[j % len(STYLES)],
                                      lw=2.0, label=f"joint {j + 1}")[0])
    if limit is not None:
        for sign in (1, -1):
            drawn["limit"].append(ax.axhline(sign * limit, color="tab:red", lw=1.2, ls="--"))
        ax.text(t[0], limit, " rate limit", color="tab:red", va="bottom", fontsize=10)
    ax.set(xlabel="time (s)", ylabel=f"{quantity} ({unit})")
    if legend_outside:
        drawn["legend"] = ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    else:
        drawn["legend"] = ax.legend(loc="best", ncol=2)
    return drawn


def reach_top_view(ax: Axes, positions: ArrayLike, reachable: ArrayLike, radius: float) -> dict:
    """A path seen from above, with the cylinder its wrist cannot enter (Craig Sec. 7.5, type 1).

    The PUMA 560's wrist centre stays at least d3 from the z0 axis (Craig
    eq. 4.64 needs px^2 + py^2 >= d3^2), so a circle of radius d3 about the
    base marks the hole of its workspace.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    positions : array_like, shape (m, 3)
        The wrist centres along the path, m.
    reachable : array_like of bool, shape (m,)
        Which of them the arm can reach.
    radius : float
        The radius of the hole, m (d3).

    Returns
    -------
    dict
        ``"hole"``: the circle; ``"reached"``, ``"missed"``: the two marker lines.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.
    ValueError
        If the shapes do not match.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax = plt.subplots()
    >>> drawn = reach_top_view(ax, [[0.5, 0, 0], [0, 0, 0]], [True, False], 0.15)
    >>> len(drawn["missed"].get_xdata()), drawn["hole"].get_radius()
    (1, 0.15)
    >>> plt.close(fig)
    """
    _check_axes(ax)
    p = np.asarray(positions, dtype=float)
    ok = np.asarray(reachable, dtype=bool)
    if p.ndim != 2 or p.shape[1] != 3 or ok.shape != (p.shape[0],):
        raise ValueError(f"positions must be (m, 3) and reachable (m,), got {p.shape} and {ok.shape}")
    hole = plt.Circle((0, 0), radius, fc="0.88", ec="0.4", hatch="//", zorder=0)
    ax.add_patch(hole)
    ax.text(0, -0.45 * radius, "no wrist\nhere", ha="center", va="center", fontsize=9)
    (reached,) = ax.plot(p[ok, 0], p[ok, 1], "o", ms=4, color=PALETTE[0], label="reachable")
    (missed,) = ax.plot(p[~ok, 0], p[~ok, 1], "x", ms=6, mew=2, color=PALETTE[1], label="out of reach")
    ax.plot(0, 0, "k+", ms=10)
    ax.set(xlabel="x (m)", ylabel="y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best")
    return {"hole": hole, "reached": reached, "missed": missed}


def peak_rates(
    ax: Axes, distances: ArrayLike, peaks: ArrayLike, speed: float | None = None, unit: str = "deg/s"
) -> dict:
    """The largest joint rate on a path against its closest distance to a singularity, log-log (type 2).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    distances : array_like, shape (k,)
        How close each path passes, m (> 0).
    peaks : array_like, shape (k,)
        Its largest joint rate, in ``unit``.
    speed : float, optional
        The tool's speed, m/s: draws the estimate speed / distance (in rad/s,
        converted to deg/s when ``unit`` is "deg/s").
    unit : str, optional

    Returns
    -------
    dict
        ``"measured"``: the markers; ``"estimate"``: the line or None.

    Raises
    ------
    TypeError
        If ``ax`` is not matplotlib Axes.
    ValueError
        If the shapes differ or a distance is not > 0.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, ax = plt.subplots()
    >>> drawn = peak_rates(ax, [0.01, 0.1], [1000.0, 100.0], speed=0.2)
    >>> ax.get_xscale(), drawn["estimate"] is not None
    ('log', True)
    >>> plt.close(fig)
    """
    _check_axes(ax)
    d = np.asarray(distances, dtype=float)
    pk = np.asarray(peaks, dtype=float)
    if d.shape != pk.shape or d.ndim != 1 or np.any(d <= 0):
        raise ValueError(f"distances (> 0) and peaks must be vectors of one shape, got {d.shape} and {pk.shape}")
    (measured,) = ax.plot(d * 1000, pk, "o", ms=8, color=PALETTE[0], label="largest rate on the path")
    estimate = None
    if speed is not None:
        dd = np.geomspace(d.min(), d.max(), 50)
        est = speed / dd * (180 / np.pi if unit == "deg/s" else 1.0)
        (estimate,) = ax.plot(dd * 1000, est, "--", color=PALETTE[1], lw=2, label="speed / distance")
    ax.set_xscale("log")
    ax.set_yscale("log")
    # plain numbers at the measured distances and at 1-2-5 rates: log axes' own minor labels (3 x 10^1 ...) overlap
    ax.set_xticks(d * 1000)
    ylo, yhi = np.min(pk), np.max(pk)
    if estimate is not None:
        ylo, yhi = min(ylo, est.min()), max(yhi, est.max())
    decades = np.arange(np.floor(np.log10(ylo)), np.ceil(np.log10(yhi)) + 1)
    steps = (10.0 ** decades[:, None] * np.array([1.0, 2.0, 5.0])).ravel()
    ax.set_yticks(steps[(steps >= ylo / 1.5) & (steps <= yhi * 1.5)])
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(FuncFormatter(lambda v, _pos: f"{v:g}"))
        axis.set_minor_formatter(NullFormatter())
    ax.set(xlabel="closest distance to the singularity (mm)", ylabel=f"largest joint rate ({unit})")
    ax.legend(loc="best")
    return {"measured": measured, "estimate": estimate}


def solution_branches(
    axes: Sequence[Axes],
    s: ArrayLike,
    branches: Mapping[str, ArrayLike],
    limits: tuple[float, float],
    fits: ArrayLike,
    unit: str = "deg",
    followed: ArrayLike | None = None,
) -> dict:
    """One joint's angle along a path in several solutions, and which solutions fit the limits (type 3).

    Top: the joint angle of each branch, with the joint's range (outside it
    shaded), and optionally, as a wide pale band under the branches, the
    angle the arm follows.  Bottom: for each of the PUMA 560's eight candidate
    solutions (k = 4 * shoulder + 2 * elbow + flip), a bar where it exists and
    fits every joint limit, in the colour of its shoulder, hatched for
    shoulder 1 (solid bars, so that a bar never looks interrupted).

    Parameters
    ----------
    axes : sequence of 2 matplotlib.axes.Axes
        The angle panel and the solution map.
    s : array_like, shape (m,)
        The path fraction (or time) of each point.
    branches : mapping of str to array_like of shape (m,)
        Label -> the joint angle in that solution, in ``unit``, NaN where it
        does not exist or is not followed.
    limits : (float, float)
        The joint's range, in ``unit``.
    fits : array_like of bool, shape (m, 8)
        Which candidates fit the joint limits at each point.
    unit : str, optional
    followed : array_like of shape (m,), optional
        The joint angle the arm follows, in ``unit``, NaN where it does not.

    Returns
    -------
    dict
        ``"lines"``: one per branch; ``"followed"``: the band or None;
        ``"limits"``: the two shaded spans; ``"bars"``: the eight lists of
        bars (rectangles).

    Raises
    ------
    TypeError
        If an axes is not matplotlib Axes.
    ValueError
        If a branch or ``fits`` does not match ``s``, or the limits are not increasing.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> fig, axes = plt.subplots(2, 1)
    >>> fits = np.zeros((2, 8), bool); fits[0, 3] = fits[1, 4] = True
    >>> drawn = solution_branches(axes, [0, 1], {"a": [0, 170], "b": [-20, 50]}, (-160, 160), fits,
    ...                           followed=[0, np.nan])
    >>> len(drawn["lines"]), len(drawn["limits"]), [len(b) for b in drawn["bars"]]
    (2, 2, [0, 0, 0, 1, 1, 0, 0, 0])
    >>> drawn["followed"].get_label()
    'followed by the arm'
    >>> plt.close(fig)
    """
    ax, ax_map = _check_axes_list(axes, 2)
    s = np.asarray(s, dtype=float)
    lo, hi = (float(v) for v in limits)
    if not lo < hi:
        raise ValueError(f"limits must be (low, high) with low < high, got {limits}")
    fits = np.asarray(fits, dtype=bool)
    if fits.shape != (s.shape[0], 8):
        raise ValueError(f"fits must have shape ({s.shape[0]}, 8), one row per point, got {fits.shape}")
    drawn: dict = {"lines": [], "followed": None, "limits": [], "bars": []}
    if followed is not None:
        f = np.asarray(followed, dtype=float)
        if f.shape != s.shape:
            raise ValueError(f"followed must have the shape of s, {s.shape}, got {f.shape}")
        (drawn["followed"],) = ax.plot(s, f, color=PALETTE[2], lw=9, alpha=0.35, solid_capstyle="butt", zorder=1,
                                       label="followed by the arm")
    values = []
    for i, (label, y) in enumerate(branches.items()):
        y = np.asarray(y, dtype=float)
        if y.shape != s.shape:
            raise ValueError(f"branch {label!r} must have the shape of s, {s.shape}, got {y.shape}")
        values.append(y)
        drawn["lines"].append(ax.plot(s, y, color=PALETTE[i % len(PALETTE)], ls=STYLES[i % len(STYLES)],
                                      lw=2.4, label=label, zorder=2)[0])
    top = max(hi + 60, np.nanmax(values) + 20)
    bottom = min(lo - 60, np.nanmin(values) - 20)
    drawn["limits"].append(ax.axhspan(hi, top, color="tab:red", alpha=0.12, lw=0))
    drawn["limits"].append(ax.axhspan(bottom, lo, color="tab:red", alpha=0.12, lw=0))
    for v, va in ((hi, "bottom"), (lo, "top")):
        ax.axhline(v, color="tab:red", lw=1.2, ls="--")
        ax.text(s[0], v, f" joint limit {v:g} {unit}", color="tab:red", va=va, fontsize=10)
    ax.set_ylim(bottom, top)
    ax.set(ylabel=f"angle ({unit})")
    ax.legend(loc="best")
    edges = np.r_[s[0], (s[1:] + s[:-1]) / 2, s[-1]]  # each point owns the interval around it
    for k in range(8):
        shoulder = k // 4
        style = dict(height=0.55, color=PALETTE[shoulder], edgecolor="white" if shoulder else PALETTE[0],
                     hatch="//" if shoulder else None, lw=0.0)
        bars = []
        inside = np.flatnonzero(fits[:, k])
        if inside.size:
            runs = np.split(inside, np.flatnonzero(np.diff(inside) > 1) + 1)
            for run in runs:
                left, right = edges[run[0]], edges[run[-1] + 1]
                bars.append(ax_map.barh(k, right - left, left=left, **style)[0])
        drawn["bars"].append(bars)
    ax_map.set_yticks(range(8))
    ax_map.set_yticklabels([f"shoulder {k // 4}, elbow {(k // 2) % 2}, flip {k % 2}" for k in range(8)], fontsize=9)
    ax_map.set_ylim(7.6, -0.6)
    ax_map.set_title("solutions within the joint limits", fontsize=11)
    return drawn
