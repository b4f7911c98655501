"""Drawings for Chapter 2: frames in the plane and in space, and turns about moving axes.

* :func:`frame2d`: a frame on 2D axes with its x and y axes named after the frame.
* :func:`frame_axes`: a turned frame (bold) over a faint reference frame, on 3D axes.
* :func:`label3d`: the name ``{B}`` of a frame next to its origin, on 3D axes.
* :func:`euler_zyz_steps`: the three turns of the Z-Y-Z Euler angles, one panel
  each, every turn about an axis of the frame as it stands (Craig eq. 2.72).
* :func:`angle_axis_accuracy`: the errors of two angle-axis extractions as the
  angle approaches 0 and 180 degrees (Craig eq. 2.81-2.82).
* :func:`draw_frames_and_point`, :func:`draw_general_mapping` (eq. 2.19),
  :func:`draw_operators` (eq. 2.25-2.29), :func:`draw_compound` (eq. 2.41) and
  :func:`draw_frame_diagram`: the chapter's other pictures.

Each draws on axes or a figure it is given and returns what it drew, so that
tests can check the drawing without looking at pixels.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_scalar
from ..plotting import AXIS_COLORS, draw_frame
from ..transforms import rot_axis, rotz, transform

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.text import Text
    from mpl_toolkits.mplot3d.axes3d import Axes3D

__all__ = [
    "frame2d", "frame_axes", "label3d", "euler_zyz_steps", "angle_axis_accuracy", "draw_frames_and_point",
    "draw_general_mapping", "draw_operators", "draw_compound", "draw_frame_diagram",
]


def frame2d(ax: Axes, T: ArrayLike, name: str, length: float = 1.0, **style) -> list:
    """Draw frame ``T`` on 2D axes and write ``x_name``, ``y_name`` beyond its arrow tips.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes.
    T : array_like, shape (4, 4)
        The frame, as :func:`robolib.plotting.draw_frame` takes it.
    name : str
        The frame's name, e.g. ``"A"``.
    length : float, optional
        Arrow length, in the units of the position.
    **style
        ``linewidth`` and ``alpha``, passed on to ``draw_frame``.

    Returns
    -------
    list of matplotlib.text.Text
        The two axis labels.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> [t.get_text() for t in frame2d(ax, np.eye(4), "A")]
    ['$x_{A}$', '$y_{A}$']
    >>> plt.close(fig)
    """
    T = np.asarray(T, dtype=float)
    draw_frame(ax, T, length=length, **style)
    labels = []
    for i in range(2):
        tip = T[:2, 3] + 1.15 * length * T[:2, i]
        labels.append(ax.text(*tip, f"${'xy'[i]}_{{{name}}}$", color=AXIS_COLORS[i], ha="center", va="center",
                              alpha=style.get("alpha", 1.0)))
    return labels


def frame_axes(ax: Axes3D, R: ArrayLike, title: str = "", lim: float = 1.1) -> Axes3D:
    """Draw the turned frame ``R`` (bold, axes x, y, z) over the reference frame (faint, X, Y, Z) on 3D axes.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        3D axes; the panes and ticks are turned off, since the faint frame is the reference.
    R : array_like, shape (3, 3)
        The rotation of the turned frame relative to the reference.
    title : str, optional
        The panel's title.
    lim : float, optional
        Half the width of the cube shown.

    Returns
    -------
    mpl_toolkits.mplot3d.axes3d.Axes3D
        ``ax``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> ax = frame_axes(fig.add_subplot(projection="3d"), np.eye(3), "start")
    >>> sorted(t.get_text() for t in ax.texts)
    ['X', 'Y', 'Z', 'x', 'y', 'z']
    >>> plt.close(fig)
    """
    R = np.asarray(R, dtype=float)
    draw_frame(ax, np.eye(4), length=1.0, linewidth=1.0, alpha=0.3)
    draw_frame(ax, transform(R, [0, 0, 0]), length=1.0, linewidth=2.5)
    for i, name in enumerate("xyz"):
        ax.text(*(1.12 * R[:, i]), name, color=AXIS_COLORS[i])  # the turned frame: x, y, z
        ax.text(*(1.28 * np.eye(3)[i]), name.upper(), color=AXIS_COLORS[i], alpha=0.5, fontsize=9)  # reference
    ax.set(xlim=(-lim, lim), ylim=(-lim, lim), zlim=(-lim, lim))
    ax.set_axis_off()
    ax.set_box_aspect((1, 1, 1), zoom=1.3)
    ax.view_init(elev=22, azim=35)
    ax.set_title(title, fontsize=11, pad=12)
    return ax


def label3d(ax: Axes3D, T: ArrayLike, name: str, offset: ArrayLike = (0.0, 0.0, 0.0)) -> Text:
    """Write ``{name}`` next to the origin of frame ``T`` on 3D axes, moved by ``offset`` to clear its arrows.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        3D axes.
    T : array_like, shape (4, 4)
        The frame, in the axes' coordinates.
    name : str
        The frame's name, written in braces.
    offset : array_like, shape (3,), optional
        Where the label sits relative to the origin, in the axes' units.

    Returns
    -------
    matplotlib.text.Text
        The label.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> label3d(fig.add_subplot(projection="3d"), np.eye(4), "U").get_text()
    '{U}'
    >>> plt.close(fig)
    """
    T = np.asarray(T, dtype=float)
    return ax.text(*(T[:3, 3] + np.asarray(offset, dtype=float)), f"{{{name}}}", fontsize=12, ha="center",
                   va="center")


def _dashed_frame(ax, R):
    for i, color in enumerate(AXIS_COLORS):
        ax.plot(*np.column_stack([np.zeros(3), R[:, i]]), ls="--", lw=1.3, color=color, alpha=0.8)


def euler_zyz_steps(fig: Figure, alpha: float, beta: float, gamma: float) -> list:
    """The Z-Y-Z Euler angles as three panels: turn by alpha about z, beta about the new y, gamma about the newest z.

    Each turn is about an axis of the frame as it stands before that turn
    (a moving axis), so the frames are R_Z(alpha), R_Z(alpha) R_Y(beta) and
    R_Z(alpha) R_Y(beta) R_Z(gamma) (Craig eq. 2.72).  In each panel the
    frame before the turn is dashed, the frame after it solid, the axis of
    the turn a thick black line, and a dotted arc with a dot at its end
    traces the tip of one axis that the turn moves.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure; three 3D panels are added to it in a row.
    alpha, beta, gamma : float
        The three angles, in radians.

    Returns
    -------
    list of numpy.ndarray
        The rotation matrices after each turn, the last equal to
        :func:`robolib.transforms.euler_zyz` (alpha, beta, gamma).

    Raises
    ------
    TypeError, ValueError
        If an angle is not a finite real number.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.transforms import euler_zyz
    >>> fig = plt.figure()
    >>> steps = euler_zyz_steps(fig, 0.5, 0.7, 0.3)
    >>> len(fig.axes), np.allclose(steps[-1], euler_zyz(0.5, 0.7, 0.3), rtol=0)
    (3, True)
    >>> plt.close(fig)
    """
    angles = [as_scalar(alpha, "alpha"), as_scalar(beta, "beta"), as_scalar(gamma, "gamma")]
    turns = [(2, "α", "z"), (1, "β", "y′"), (2, "γ", "z″")]  # which column of the current frame is the axis
    arc_of = {2: 0, 1: 2}  # the axis whose tip is traced: x for a turn about z, z for a turn about y
    R = np.eye(3)
    steps = []
    for k, ((col, symbol, axis_name), angle) in enumerate(zip(turns, angles)):
        ax = fig.add_subplot(1, 3, k + 1, projection="3d")
        before = R
        axis = before[:, col]
        R = rot_axis(axis, angle) @ before  # about the current axis, written in {A}: the same as before @ R_axis
        steps.append(R)
        frame_axes(ax, R, f"{k + 1}. {symbol} = {np.degrees(angle):.0f}° about {axis_name}")
        _dashed_frame(ax, before)
        for a, b in [(-1.4, 0.0), (1.05, 1.5)]:  # the turn axis, around the arrow that lies on it
            ax.plot(*np.column_stack([a * axis, b * axis]), color="k", lw=3)
        tip0 = before[:, arc_of[col]]
        path = np.array([rot_axis(axis, t) @ tip0 for t in np.linspace(0, angle, 30)])
        ax.plot(*path.T, ":", color="k", lw=2)
        ax.plot(*path[-1], "o", color="k", ms=4)
        ax.text(*(1.15 * path[len(path) // 2]), symbol, fontsize=13)
        ax.view_init(elev=20, azim=10)  # every turn axis and traced tip in view
    return steps


def angle_axis_accuracy(axes: Sequence[Axes], K: ArrayLike, gaps: ArrayLike, methods: dict) -> dict:
    """Plot the errors of angle-axis extractions as theta nears 0 (left panel) and pi (right panel).

    For each gap g the rotation ``rot_axis(K, theta)`` with theta = g or pi - g
    is read back with each method; the plot shows the angle's error divided
    by g (solid) and the largest error in the axis (dashed), on log axes,
    with zeros drawn at 1e-17.

    Parameters
    ----------
    axes : sequence of two matplotlib.axes.Axes
        Left: near 0; right: near pi.
    K : array_like, shape (3,)
        The unit axis.
    gaps : array_like
        Distances from 0 or pi, in radians, all in (0, pi/2).
    methods : dict
        ``{name: (function, colour)}``; each function maps R to (k, theta).

    Returns
    -------
    dict
        ``{(name, near_pi): (theta_error / gap, axis_error)}``, arrays over ``gaps``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.transforms import to_angle_axis
    >>> fig, axes = plt.subplots(1, 2)
    >>> errors = angle_axis_accuracy(axes, [0, 0, 1], [1e-3, 1e-2], {"robolib": (to_angle_axis, "tab:orange")})
    >>> sorted(errors), bool(np.max(errors[("robolib", True)][1]) < 1e-12)
    ([('robolib', False), ('robolib', True)], True)
    >>> plt.close(fig)
    """
    import matplotlib as mpl

    K = np.asarray(K, dtype=float)
    gaps = np.asarray(gaps, dtype=float)
    floor = lambda e: np.where(np.isfinite(e), np.maximum(e, 1e-17), np.nan)  # log axes: no zeros
    errors = {}
    for ax, near_pi in zip(axes, (False, True)):
        for name, (method, color) in methods.items():
            theta_err, k_err = [], []
            for g in gaps:
                theta_true = np.pi - g if near_pi else g
                with np.errstate(all="ignore"):  # the textbook formula divides by 0 at the end
                    k_est, theta_est = method(rot_axis(K, theta_true))
                theta_err.append(abs(theta_est - theta_true) / g)
                k_err.append(np.abs(k_est - K).max())
            errors[(name, near_pi)] = (np.array(theta_err), np.array(k_err))
            ax.loglog(gaps, floor(errors[(name, near_pi)][0]), "-", color=color, lw=2, label=f"{name}: θ")
            ax.loglog(gaps, floor(errors[(name, near_pi)][1]), "--", color=color, lw=2, label=f"{name}: K")
        ax.set(xlabel=("π − θ" if near_pi else "θ") + " (radians)", title="near 180°" if near_pi else "near 0°")
        for axis in (ax.xaxis, ax.yaxis):  # plain "1e-08" tick labels
            axis.set_major_formatter(mpl.ticker.LogFormatter(labelOnlyBase=True))
            axis.set_minor_locator(mpl.ticker.NullLocator())
    axes[0].set_ylabel("θ error / gap; K error")
    axes[1].legend(loc="upper right", fontsize=9)
    return errors


def _axis_letters(ax, T, length: float, size: int = 10) -> list:
    """Write x, y, z just beyond the arrow tips of frame ``T`` on 3D axes, so the axes read without colour."""
    T = np.asarray(T, dtype=float)
    return [ax.text(*(T[:3, 3] + 1.15 * length * T[:3, i]), name, color=color, fontsize=size)
            for i, (name, color) in enumerate(zip("xyz", AXIS_COLORS))]


def draw_frames_and_point(ax: Axes3D, frames: dict, P: ArrayLike, title: str = "", length: float = 1.0) -> dict:
    """Frames in 3D, each labelled ``{name}`` and its axes x, y, z, and a grey arrow from the origin to the point ``P``.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        3D axes.
    frames : dict
        ``{name: (T, offset)}``: each frame as a 4 x 4 transform in the axes'
        coordinates, and where its label goes relative to its origin.
    P : array_like, shape (3,)
        The point, in the axes' coordinates.
    title : str, optional
    length : float, optional
        Arrow length of the frames.

    Returns
    -------
    dict
        ``{name: label}``, the frames' labels, and ``"P"``: the point's arrow.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> drawn = draw_frames_and_point(fig.add_subplot(projection="3d"), {"U": (np.eye(4), (0, 0, 0))}, [1, 1, 1])
    >>> sorted(drawn)
    ['P', 'U']
    >>> plt.close(fig)
    """
    P = np.asarray(P, dtype=float)
    drawn = {}
    for name, (T, offset) in frames.items():
        draw_frame(ax, T, length=length)
        _axis_letters(ax, T, length)
        drawn[name] = label3d(ax, T, name, offset)
    drawn["P"] = ax.quiver(0, 0, 0, *P, color="0.4", arrow_length_ratio=0.08)
    ax.scatter(*P, color="k")
    ax.text(*(P + 0.1), "P")
    ax.text(*(0.5 * P + [0.1, -0.1, 0.15]), "ᵁP", color="0.3", fontsize=13)
    ax.set(xlabel="x", ylabel="y", zlabel="z")
    ax.set_title(title)
    return drawn


def draw_general_mapping(ax: Axes3D, T_A_B: ArrayLike, P_A: ArrayLike) -> list:
    """The mapping ^A P = ^A_B R ^B P + ^A P_BORG (Craig eq. 2.19) as a triangle of arrows, with frames {A} and {B}.

    The origin offset is dashed grey, the turned ^B P dotted purple, and
    their sum ^A P solid black.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        3D axes.
    T_A_B : array_like, shape (4, 4)
        Frame {B} in {A}.
    P_A : array_like, shape (3,)
        The point in {A}.

    Returns
    -------
    list
        The three arrows: the origin offset, the turned ^B P, and ^A P.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> len(draw_general_mapping(fig.add_subplot(projection="3d"), np.eye(4), [1.0, 2.0, 3.0]))
    3
    >>> plt.close(fig)
    """
    T_A_B, P_A = np.asarray(T_A_B, dtype=float), np.asarray(P_A, dtype=float)
    for T, name, offset in [(np.eye(4), "A", (0.5, -0.5, -0.4)), (T_A_B, "B", (0.5, -0.6, -0.3))]:
        draw_frame(ax, T, length=1.5)
        _axis_letters(ax, T, 1.5)
        label3d(ax, T, name, offset)
    o_B = T_A_B[:3, 3]
    arrows = [((0, 0, 0), o_B, "0.55", "--", "$^A P_{BORG}$: the origin of {B}"),
              (o_B, P_A - o_B, "tab:purple", ":", "$^A_B R\\,^B P$: the point seen from {B}'s origin"),
              ((0, 0, 0), P_A, "k", "-", "$^A P$: their sum")]
    drawn = [ax.quiver(*start, *vec, color=color, linestyle=ls, arrow_length_ratio=0.06, lw=2, label=label)
             for start, vec, color, ls, label in arrows]
    ax.scatter(*P_A, color="k")
    ax.text(*(P_A + [0.15, 0, 0.2]), "P")
    return drawn


def draw_operators(axes: Sequence[Axes], P1_moved: ArrayLike, Q: ArrayLike, P1: ArrayLike, angle: float) -> dict:
    """Two panels: the translation operator moving a point by Q, and the rotation operator R_Z(angle) turning a vector.

    Parameters
    ----------
    axes : sequence of two matplotlib.axes.Axes
        2D axes.
    P1_moved : array_like, shape (3,)
        The point the translation moves (left).
    Q : array_like, shape (3,)
        The translation (eq. 2.25).
    P1 : array_like, shape (3,)
        The vector the rotation turns (right; eq. 2.27, 2.29).
    angle : float
        The turn about z, in radians.

    Returns
    -------
    dict
        ``"P2 moved"`` and ``"P2 turned"``: where the two operators take the points.

    Raises
    ------
    TypeError
        If ``angle`` is not a real number.
    ValueError
        If ``angle`` is not finite.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, axes = plt.subplots(1, 2)
    >>> out = draw_operators(axes, [1, 0.5, 0], [1.5, 1, 0], [0, 2, 0], np.pi / 2)
    >>> out["P2 moved"].tolist(), np.round(out["P2 turned"], 12).tolist()
    ([2.5, 1.5, 0.0], [-2.0, 0.0, 0.0])
    >>> plt.close(fig)
    """
    P1_moved, Q, P1 = (np.asarray(v, dtype=float) for v in (P1_moved, Q, P1))
    angle = as_scalar(angle, "angle")
    P2_moved, P2 = P1_moved + Q, rotz(angle) @ P1
    ax = axes[0]
    frame2d(ax, np.eye(4), "A", length=0.8)
    ax.annotate("", xy=P2_moved[:2], xytext=P1_moved[:2], arrowprops=dict(arrowstyle="->", color="tab:purple", lw=2))
    ax.plot(*np.column_stack([P1_moved[:2], P2_moved[:2]]), "ko", ls="none")
    ax.text(*(P1_moved[:2] + [-0.1, 0.15]), "P₁")
    ax.text(*(P2_moved[:2] + [0.08, 0]), "P₂")
    ax.text(*((P1_moved + Q / 2)[:2] + [0.05, -0.25]), "Q", color="tab:purple")
    ax.set(xlim=(-0.4, 3.2), ylim=(-0.4, 2.2), aspect="equal", title="translation operator $D_Q$")
    ax = axes[1]
    frame2d(ax, np.eye(4), "A", length=0.8)
    arc = np.array([rotz(a) @ P1 for a in np.linspace(0, angle, 20)])
    ax.plot(arc[:, 0], arc[:, 1], "--", color="tab:purple")
    for point, name in [(P1, "P₁"), (P2, "P₂")]:
        ax.annotate("", xy=point[:2], xytext=(0, 0), arrowprops=dict(arrowstyle="->", color="k", lw=1.5))
        ax.text(*(point[:2] + [0.05, 0.08]), name)
    ax.text(*(1.06 * arc[len(arc) // 2, :2] + [-0.2, 0.0]), f"{np.degrees(angle):.0f}°", color="tab:purple")
    ax.set(xlim=(-1.6, 1.2), ylim=(-0.4, 2.4), aspect="equal",
           title=f"rotation operator $R_Z({np.degrees(angle):.0f}°)$")
    return {"P2 moved": P2_moved, "P2 turned": P2}


def draw_compound(ax: Axes, T_A_B: ArrayLike, T_B_C: ArrayLike) -> dict:
    """Frames {A}, {B}, {C} in the plane with arrows A to B, B to C and A to C = ^A_B T ^B_C T (Craig eq. 2.41).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes.
    T_A_B, T_B_C : array_like, shape (4, 4)
        {B} in {A} and {C} in {B}; only their x-y parts are drawn.

    Returns
    -------
    dict
        The three frames in {A}, by name.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> frames = draw_compound(ax, transform(np.eye(3), [1, 0, 0]), transform(np.eye(3), [0, 1, 0]))
    >>> frames["C"][:3, 3].tolist()
    [1.0, 1.0, 0.0]
    >>> plt.close(fig)
    """
    T_A_B, T_B_C = np.asarray(T_A_B, dtype=float), np.asarray(T_B_C, dtype=float)
    frames = {"A": np.eye(4), "B": T_A_B, "C": T_A_B @ T_B_C}
    for name, T in frames.items():
        frame2d(ax, T, name, length=0.6)
    links = [("A", "B", 0.0, "$^A_B T$"), ("B", "C", 0.0, "$^B_C T$"),
             ("A", "C", -0.35, "$^A_C T = {}^A_B T\\; {}^B_C T$")]
    for a, b, rad, label in links:
        pa, pb = frames[a][:2, 3], frames[b][:2, 3]
        ax.annotate("", xy=pb, xytext=pa, arrowprops=dict(arrowstyle="->", color="0.4", lw=1.2, shrinkA=4, shrinkB=4,
                                                          connectionstyle=f"arc3,rad={rad}"))
        d = pb - pa
        side = np.array([d[1], -d[0]]) / np.hypot(*d)  # to the right of the arrow
        middle = (pa + pb) / 2 + (np.array([-0.5, 0.75]) if rad else 0.4 * side)
        ax.text(*middle, label, ha="center", fontsize=12)
    ax.set(aspect="equal", title="Compound transforms chain frame to frame")
    return frames


def draw_frame_diagram(ax: Axes3D, frames: dict, links: list, length: float = 5.0) -> list:
    """A frame diagram in 3D: every frame (given in one common frame) and a labelled dotted line per known transform.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        3D axes; the limits are set 5 units beyond the origins.
    frames : dict
        ``{name: T}``, each frame as a 4 x 4 transform in the common frame.
    links : list of ((str, str), colour, str)
        The pairs of frames a given transform relates, its colour and label.
    length : float, optional
        Arrow length of the frames.

    Returns
    -------
    list of matplotlib.text.Text
        The links' labels.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> frames = {"U": np.eye(4), "A": transform(np.eye(3), [10, 0, 0])}
    >>> [t.get_text() for t in draw_frame_diagram(fig.add_subplot(projection="3d"), frames, [(("U", "A"), "k", "T")])]
    ['T']
    >>> plt.close(fig)
    """
    for name, T in frames.items():
        draw_frame(ax, T, length=length)
        label3d(ax, T, name, offset=(-0.8 * length, 0.0, 0.0))
    labels = []
    for (a, b), color, text in links:
        pa, pb = np.asarray(frames[a])[:3, 3], np.asarray(frames[b])[:3, 3]
        ax.plot(*np.column_stack([pa, pb]), ls=":", lw=1.5, color=color)
        labels.append(ax.text(*((pa + pb) / 2 + [2.0, 0, 1.0]), text, color=color, fontsize=12))
    origins = np.array([np.asarray(T)[:3, 3] for T in frames.values()])
    lo, hi = origins.min(axis=0) - length, origins.max(axis=0) + length
    ax.set(xlim=(lo[0], hi[0]), ylim=(lo[1], hi[1]), zlim=(lo[2], hi[2]))
    ax.set_box_aspect(hi - lo)
    return labels
