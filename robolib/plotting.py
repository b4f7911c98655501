"""Drawing frames and arms with matplotlib, in 2D and 3D.

:func:`draw_frame` and :func:`draw_arm` draw once.  :class:`ArmDrawing`
creates its artists once and moves them on :meth:`ArmDrawing.update`, which
is what sliders need: moving lines is much faster than drawing new ones.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_transform

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D
    from matplotlib.patches import Circle, Rectangle
    from matplotlib.text import Annotation
    from matplotlib.typing import ColorType
    from mpl_toolkits.mplot3d.axes3d import Axes3D

    from .kinematics import SerialArm

__all__ = [
    "use_book_style",
    "draw_frame",
    "draw_arm",
    "arm_skeleton",
    "ArmDrawing",
    "set_axes_equal",
    "draw_lower_pairs",
    "draw_link_parameters",
    "arrow",
    "check_axes",
    "block",
    "block_arrow",
    "JUNCTION_RADIUS",
    "summing_junction",
    "signal_line",
    "signal_dot",
    "signal_into_junction",
    "servo_loop",
    "spring_zigzag",
    "AXIS_COLORS",
    "AXIS_STYLES",
    "PALETTE",
]

#: x, y, z axes are drawn red, green, blue, as in most robotics software.
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")
#: ... and solid, dashed, dotted, so that a frame reads without colour too (in greyscale, or with
#: a red-green colour-vision deficiency).
AXIS_STYLES = ("-", "--", ":")

#: The book's line colours: Okabe and Ito's palette, told apart by readers with any common colour-vision
#: deficiency (yellow, the faintest on white, last).
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442")


def use_book_style() -> None:
    """Large, readable defaults for lecture screens and the HTML book.

    Sets matplotlib's global ``rcParams``: a 6.4 x 4.4 inch figure at 96 dpi,
    12 pt text, a light grid, tight bounding boxes when saving, and a cycle
    of colour-blind-safe line colours (:data:`PALETTE`).  Colour is never the
    only difference between curves: the chapters also give them their own
    line styles or markers.  Every chapter notebook calls it in its first cell.

    Examples
    --------
    >>> import matplotlib as mpl
    >>> with mpl.rc_context():  # the doctest leaves the global style as it was
    ...     use_book_style()
    ...     print(mpl.rcParams["font.size"], mpl.rcParams["axes.grid"], mpl.rcParams["savefig.bbox"])
    ...     print(mpl.rcParams["axes.prop_cycle"].by_key()["color"][:2])
    12.0 True tight
    ['#0072B2', '#D55E00']
    """
    import matplotlib as mpl
    from cycler import cycler

    mpl.rcParams.update(
        {
            "figure.figsize": (6.4, 4.4),
            "figure.dpi": 96,
            "font.size": 12,
            "axes.grid": True,
            "grid.alpha": 0.3,
            "axes.titlesize": 13,
            "legend.fontsize": 10,
            "savefig.bbox": "tight",
            "axes.prop_cycle": cycler(color=list(PALETTE)),
        }
    )


def _is_3d(ax):
    return getattr(ax, "name", "") == "3d"


def draw_frame(
    ax: Axes, T: ArrayLike, label: str = "", length: float = 1.0, linewidth: float = 2.0, alpha: float = 1.0
) -> Axes:
    """Draw frame ``T`` (4 x 4) as three coloured arrows, labelled ``{label}``.

    On a 2D axes only the x and y axes of the frame are drawn, projected
    onto the plane of the page.  The axes are red, green and blue
    (:data:`AXIS_COLORS`) for x, y and z, and also solid, dashed and dotted
    (:data:`AXIS_STYLES`), so that they are told apart without colour.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D axes, or a 3D one (``projection="3d"``).
    T : array_like
        The frame as a 4 x 4 homogeneous transform ^ref_F T, position in m.
        Its rotation must be orthonormal within 1e-3, so that matrices typed
        from the notes to four decimals draw.
    label : str, optional
        The frame's name, drawn as ``{label}`` near its origin; "" for none.
    length : float, optional
        The length of each arrow, in the units of the position (m).
    linewidth : float, optional
        Arrow width in points.
    alpha : float, optional
        Opacity, 0 to 1.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.

    Raises
    ------
    TypeError
        If ``T`` is not numeric.
    ValueError
        If ``T`` is not 4 x 4 and finite, its last row is not (0, 0, 0, 1), or
        its rotation is not a proper rotation within 1e-3.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> _ = draw_frame(ax, np.eye(4), "A")
    >>> [t.get_text() for t in ax.texts]  # two arrows (annotations without text) and the label
    ['', '', '{A}']
    >>> fig3 = plt.figure()
    >>> ax3 = fig3.add_subplot(projection="3d")
    >>> _ = draw_frame(ax3, np.eye(4), "B")
    >>> len(ax3.collections), [t.get_text() for t in ax3.texts]  # three arrows in 3D
    (3, ['{B}'])
    >>> [c.get_linestyle()[0][1] is None for c in ax3.collections]  # x solid; y and z dashed and dotted
    [True, False, False]
    >>> plt.close(fig); plt.close(fig3)
    """
    # 1e-3, looser than ROTATION_TOL: frames typed from the notes to four decimals must still draw.
    T = as_transform(T, "T", tol=1e-3)
    o = T[:3, 3]
    if _is_3d(ax):
        for i, (color, style) in enumerate(zip(AXIS_COLORS, AXIS_STYLES)):
            d = T[:3, i] * length
            ax.quiver(*o, *d, color=color, linestyle=style, linewidth=linewidth, alpha=alpha, arrow_length_ratio=0.15)
        if label:
            ax.text(*(o - 0.15 * length * (T[:3, 0] + T[:3, 1])), f"{{{label}}}", fontsize=11)
    else:
        for i, (color, style) in enumerate(zip(AXIS_COLORS[:2], AXIS_STYLES)):
            d = T[:2, i] * length
            ax.annotate(
                "",
                xy=o[:2] + d,
                xytext=o[:2],
                arrowprops=dict(arrowstyle="->", color=color, linestyle=style, lw=linewidth, alpha=alpha),
            )
        if label:
            ax.text(
                *(o[:2] - 0.25 * length * (T[:2, 0] + T[:2, 1])), f"{{{label}}}", fontsize=11, ha="center", va="center"
            )
    return ax


def arm_skeleton(arm: SerialArm, q: ArrayLike, frames: np.ndarray | None = None) -> np.ndarray:
    """The polyline that draws ``arm`` at ``q``: an (k, 3) array of points in the base frame.

    For each link it runs from the origin of {i-1} along x_{i-1} by a_{i-1}
    (the common normal, to the point where it meets axis i) and then along
    z_i by d_i to the origin of {i}; the tool origin comes last.  For planar
    arms this is the familiar chain of link lengths; for the PUMA it shows
    the shoulder offset d3 and the forearm offset a3 as they are.
    ``frames`` may pass a precomputed :func:`~robolib.kinematics.link_frames` stack.

    Parameters
    ----------
    arm : robolib.kinematics.SerialArm
        The arm (Craig's modified DH parameters).
    q : array_like
        Joint values, shape (n,): rad for revolute joints, m for prismatic ones.
    frames : numpy.ndarray, optional
        ``link_frames(arm, q)``, shape (n, 4, 4), or (n + 1, 4, 4) with a tool, to save recomputing it.

    Returns
    -------
    numpy.ndarray
        Shape (k, 3), in m in the base frame {0}: the base origin first, the
        tool origin (or the origin of {n}) last.  A point repeats where a
        length is zero.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm`` or ``q`` is not numeric (when ``frames`` is None).
    ValueError
        If ``q`` does not have shape (n,) or is not finite (when ``frames`` is None).

    Examples
    --------
    The two-link planar arm (l1 = 1, l2 = 0.5, the second length as a tool
    offset) with its elbow bent 90 degrees:

    >>> from robolib.models import planar_2link
    >>> pts = arm_skeleton(planar_2link(1.0, 0.5), [0.0, np.pi / 2])
    >>> (pts.round(4) + 0.0).tolist()
    [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.5, 0.0]]
    """
    from .kinematics import link_frames

    Ts = link_frames(arm, q) if frames is None else frames
    pts = [np.zeros(3)]
    prev = np.eye(4)
    for i, link in enumerate(arm.links):
        if link.a != 0.0:
            pts.append(prev[:3, 3] + link.a * prev[:3, 0])
        pts.append(Ts[i][:3, 3])
        prev = Ts[i]
    if arm.tool is not None:
        pts.append(Ts[arm.n][:3, 3])
    return np.array(pts)


def set_axes_equal(ax: Axes, center: ArrayLike, radius: float) -> None:
    """Equal scale on every axis of a 3D (or 2D) axes: a cube (square) of half-width ``radius`` about ``center``.

    On a 3D axes the box aspect is set to a cube and each axis gets at most
    five major ticks; on a 2D axes the aspect is set to "equal".

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D or 3D axes.
    center : array_like
        The centre (x, y, z) in m; on a 2D axes (x, y) is enough.
    radius : float
        Half the side of the cube, in m.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> ax = fig.add_subplot(projection="3d")
    >>> set_axes_equal(ax, (1.0, 0.0, 0.5), 2.0)
    >>> [[float(v) for v in lim] for lim in (ax.get_xlim(), ax.get_ylim(), ax.get_zlim())]
    [[-1.0, 3.0], [-2.0, 2.0], [-1.5, 2.5]]
    >>> plt.close(fig)
    """
    c = np.asarray(center, dtype=float)
    ax.set_xlim(c[0] - radius, c[0] + radius)
    ax.set_ylim(c[1] - radius, c[1] + radius)
    if _is_3d(ax):
        from matplotlib.ticker import MaxNLocator

        ax.set_zlim(c[2] - radius, c[2] + radius)
        ax.set_box_aspect((1, 1, 1))
        for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
            axis.set_major_locator(MaxNLocator(5))
    else:
        ax.set_aspect("equal")


def draw_arm(
    ax: Axes,
    arm: SerialArm,
    q: ArrayLike,
    frames: bool = False,
    frame_length: float | None = None,
    color: ColorType = "0.25",
    label: str | None = None,
) -> np.ndarray:
    """Draw ``arm`` at configuration ``q``: links as the polyline of :func:`arm_skeleton`.

    Works on 2D axes (the x-y plane) and 3D axes.  With ``frames=True`` every
    link frame is drawn too; frames that share an origin (such as {0} and
    {1}, or a spherical wrist's {4}, {5}, {6}) get one joint label, "{4,5,6}".
    Returns the ^0_i T stack that was drawn.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D or 3D axes.
    arm : robolib.kinematics.SerialArm
    q : array_like
        Joint values, shape (n,): rad or m.
    frames : bool, optional
        Draw every link frame ({0} to {n}, and {T} for a tool).
    frame_length : float, optional
        Arrow length in m; default 0.15 times the farthest skeleton point's distance from the base.
    color : matplotlib color, optional
        The links' colour.
    label : str, optional
        A legend label for the links.

    Returns
    -------
    numpy.ndarray
        ``link_frames(arm, q)``: shape (n, 4, 4), or (n + 1, 4, 4) with a tool.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm`` or ``q`` is not numeric.
    ValueError
        If ``q`` does not have shape (n,) or is not finite.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import planar_2link
    >>> fig, ax = plt.subplots()
    >>> Ts = draw_arm(ax, planar_2link(1.0, 0.5), [0.0, np.pi / 2], frames=True)
    >>> len(Ts), len(ax.lines)  # {1}, {2} and the tool {T}; one polyline
    (3, 1)
    >>> [t.get_text() for t in ax.texts if t.get_text()]  # {0} and {1} share their origin
    ['{0,1}', '{2}', '{T}']
    >>> plt.close(fig)
    """
    from .kinematics import link_frames

    Ts = link_frames(arm, q)
    pts = arm_skeleton(arm, q, frames=Ts)
    reach = max(np.max(np.linalg.norm(pts, axis=1)), 1e-9)
    length = frame_length if frame_length is not None else 0.15 * reach
    if _is_3d(ax):
        ax.plot(*pts.T, "-o", color=color, linewidth=4, markersize=6, label=label)
    else:
        ax.plot(pts[:, 0], pts[:, 1], "-o", color=color, linewidth=4, markersize=7, label=label)
        ax.set_aspect("equal")
    if frames:
        all_T = [np.eye(4)] + list(Ts)
        names = ["0"] + [str(i + 1) if i < arm.n else "T" for i in range(len(Ts))]
        groups = []
        for T, name in zip(all_T, names):
            draw_frame(ax, T, "", length)
            for group in groups:
                if np.allclose(group[0][:3, 3], T[:3, 3], atol=1e-9 * reach, rtol=0):
                    group[1].append(name)
                    break
            else:
                groups.append((T, [name]))
        for T, group_names in groups:
            text = "{" + ",".join(group_names) + "}"
            o = T[:3, 3]
            if _is_3d(ax):
                ax.text(*(o + 0.25 * length * np.array([1.0, -1.0, -1.0])), text, fontsize=10)
            else:
                ax.text(o[0] + 0.3 * length, o[1] - 0.35 * length, text, fontsize=10, ha="left", va="center")
    return Ts


class ArmDrawing:
    """An arm on an axes whose artists are made once and moved by :meth:`update`.

    ``frames`` is None (no triads), ``"tool"`` (a triad at the last frame)
    or ``"all"`` (a triad at every frame).  ``trace`` keeps a line through
    the last ``trace`` tool positions.  In 2D the x-y plane is drawn.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        A 2D or 3D axes.
    arm : robolib.kinematics.SerialArm
    q : array_like
        The first configuration, shape (n,): rad or m.
    frames : {"tool", "all", None}, optional
    frame_length : float, optional
        Triad length in m; default 0.12 times the sum of |a| and |d| over the links (plus the tool offset).
    color : matplotlib color, optional
    linewidth : float, optional
        The links' width in points.
    label : str, optional
        A legend label for the links.
    trace : int, optional
        How many past tool positions the dotted trace keeps; 0 for no trace.
    alpha : float, optional
        Opacity, 0 to 1.

    Attributes
    ----------
    line, joints : matplotlib.lines.Line2D
        The links, and the joints as circles.
    triads : list of list of Line2D
        One [x, y(, z)] triple of lines per drawn frame.
    trace_line : Line2D or None

    Raises
    ------
    ValueError
        If ``frames`` is not "tool", "all" or None.
    TypeError, ValueError
        For a bad ``arm`` or ``q``, as :func:`robolib.kinematics.link_frames`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from matplotlib.figure import Figure
    >>> from robolib.models import planar_3link
    >>> ax = Figure().add_subplot()
    >>> from robolib.kinematics import fk
    >>> arm = planar_3link(0.1, 0.1, 0.05)
    >>> drawing = ArmDrawing(ax, arm, [0, 0, 0])
    >>> len(ax.lines)  # links, joints, and the x and y lines of the tool triad
    4
    >>> bool(np.allclose(drawing.update([0.1, 0.2, 0.3])[-1], fk(arm, [0.1, 0.2, 0.3])[:3, 3], rtol=0))
    True
    """

    def __init__(
        self,
        ax: Axes,
        arm: SerialArm,
        q: ArrayLike,
        frames: str | None = "tool",
        frame_length: float | None = None,
        color: ColorType = "0.25",
        linewidth: float = 4,
        label: str | None = None,
        trace: int = 0,
        alpha: float = 1.0,
    ) -> None:
        from .kinematics import link_frames

        if frames not in (None, "tool", "all"):
            raise ValueError(f'frames must be None, "tool" or "all", got {frames!r}')
        self.ax, self.arm = ax, arm
        self.is_3d = _is_3d(ax)
        self.mode = frames
        Ts = link_frames(arm, q)
        pts = arm_skeleton(arm, q, frames=Ts)
        if frame_length is None:
            dims = np.abs(arm.dh_table()[:, 1:3]).sum()
            if arm.tool is not None:
                dims += np.linalg.norm(arm.tool[:3, 3])
            frame_length = 0.12 * max(dims, 1e-9)
        self.frame_length = frame_length
        dim = slice(0, 3) if self.is_3d else slice(0, 2)
        (self.line,) = ax.plot(
            *pts[:, dim].T, "-", color=color, linewidth=linewidth, solid_capstyle="round", label=label, alpha=alpha
        )
        (self.joints,) = ax.plot(
            *pts[:, dim].T, "o", color="white", markeredgecolor=color, markersize=6, markeredgewidth=1.5, alpha=alpha
        )
        self.triads = []
        n_triads = {None: 0, "tool": 1, "all": len(Ts)}[frames]
        for _ in range(n_triads):
            self.triads.append(
                [
                    ax.plot(*np.zeros((2, 3 if self.is_3d else 2)).T, color=c, ls=ls, linewidth=2, alpha=alpha)[0]
                    for c, ls in zip(AXIS_COLORS[: 3 if self.is_3d else 2], AXIS_STYLES)
                ]
            )
        self.trace_len = int(trace)
        self.trace_pts = []
        self.trace_line = (
            ax.plot(*np.zeros((0, 3 if self.is_3d else 2)).T, ":", color="tab:purple", linewidth=1.5)[0]
            if trace
            else None
        )
        self.update(q, frames=Ts, points=pts)

    def _set(self, line, xyz):
        if self.is_3d:
            line.set_data_3d(xyz[:, 0], xyz[:, 1], xyz[:, 2])
        else:
            line.set_data(xyz[:, 0], xyz[:, 1])

    def update(self, q: ArrayLike, frames: np.ndarray | None = None, points: np.ndarray | None = None) -> np.ndarray:
        """Move the drawing to configuration ``q``; returns the skeleton points.

        Parameters
        ----------
        q : array_like
            Joint values, shape (n,): rad or m.
        frames : numpy.ndarray, optional
            A precomputed ``link_frames(arm, q)``.
        points : numpy.ndarray, optional
            A precomputed ``arm_skeleton(arm, q)``.

        Returns
        -------
        numpy.ndarray
            The skeleton, shape (k, 3), in m; its last row is the tool position.

        Raises
        ------
        TypeError, ValueError
            For a bad ``q``, as :func:`robolib.kinematics.link_frames` (when ``frames`` is None).

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from matplotlib.figure import Figure
        >>> from robolib.models import planar_2link
        >>> ax = Figure().add_subplot()
        >>> drawing = ArmDrawing(ax, planar_2link(1.0, 1.0), [0.0, 0.0], trace=2)
        >>> for q in ([0.0, 0.0], [np.pi / 2, 0.0], [np.pi, 0.0]):
        ...     tip = drawing.update(q)[-1]
        >>> (tip.round(4) + 0.0).tolist(), len(drawing.trace_line.get_xdata())  # the trace keeps the last 2
        ([-2.0, 0.0, 0.0], 2)
        """
        from .kinematics import link_frames

        Ts = link_frames(self.arm, q) if frames is None else frames
        pts = arm_skeleton(self.arm, q, frames=Ts) if points is None else points
        self._set(self.line, pts)
        self._set(self.joints, pts[:-1] if self.arm.tool is not None else pts)
        chosen = Ts[-1:] if self.mode == "tool" else Ts
        for triad, T in zip(self.triads, chosen):
            o = T[:3, 3]
            for k, line in enumerate(triad):
                self._set(line, np.array([o, o + self.frame_length * T[:3, k]]))
        if self.trace_line is not None:
            self.trace_pts = (self.trace_pts + [pts[-1]])[-self.trace_len :]
            self._set(self.trace_line, np.array(self.trace_pts))
        return pts

    def set_visible(self, visible: bool) -> None:
        """Show or hide the links, joints and triads (the trace stays as it is).

        Parameters
        ----------
        visible : bool

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from matplotlib.figure import Figure
        >>> from robolib.models import planar_2link
        >>> drawing = ArmDrawing(Figure().add_subplot(), planar_2link(1.0, 1.0), [0.0, 0.0])
        >>> drawing.set_visible(False)
        >>> drawing.line.get_visible(), drawing.triads[0][0].get_visible()
        (False, False)
        """
        for artist in [self.line, self.joints] + [line for triad in self.triads for line in triad]:
            artist.set_visible(visible)


# --- schematic figures for Chapter 3 --------------------------------------------------------


def _curved_arrow(ax, start, end, rad=0.5, color="tab:red", lw=2.0):
    from matplotlib.patches import FancyArrowPatch

    ax.add_patch(
        FancyArrowPatch(
            start, end, connectionstyle=f"arc3,rad={rad}", arrowstyle="-|>", mutation_scale=14, color=color, lw=lw
        )
    )


def _straight_arrow(ax, start, end, color="tab:blue", lw=2.0, both=True):
    from matplotlib.patches import FancyArrowPatch

    ax.add_patch(
        FancyArrowPatch(start, end, arrowstyle="<|-|>" if both else "-|>", mutation_scale=14, color=color, lw=lw)
    )


def draw_lower_pairs(fig: Figure) -> np.ndarray:
    """The six lower pairs as 2D schematics on ``fig`` (2 x 3 panels): body A grey, body B blue.

    Red arrows are rotations, blue arrows translations; each title gives
    the number of degrees of freedom the joint leaves between the bodies.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        An empty figure; the panels are added to it.

    Returns
    -------
    numpy.ndarray
        The 2 x 3 array of axes.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> axes = draw_lower_pairs(fig)
    >>> axes.shape, [ax.get_title() for ax in axes.flat][:3]
    ((2, 3), ['revolute: 1 DOF', 'prismatic: 1 DOF', 'cylindrical: 2 DOF'])
    >>> plt.close(fig)
    """
    from matplotlib.patches import Circle, Polygon, Rectangle, Wedge

    axes = fig.subplots(2, 3)
    grey, blue = "0.6", "#7aa6d6"
    panels = [
        ("revolute: 1 DOF", "rotation about the pin"),
        ("prismatic: 1 DOF", "sliding along the rail"),
        ("cylindrical: 2 DOF", "slide and turn, independently"),
        ("screw: 1 DOF", "turning makes it advance"),
        ("spherical: 3 DOF", "any rotation about the centre"),
        ("planar: 3 DOF", "two slides and a turn in the plane"),
    ]
    for ax, (title, caption) in zip(axes.flat, panels):
        ax.set_xlim(0, 10)
        ax.set_ylim(0, 7)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.set_title(title, fontsize=11)
        ax.text(5, 0.3, caption, ha="center", fontsize=9, color="0.3")
    a = axes.flat
    # revolute: two bars and a pin
    a[0].add_patch(Rectangle((1, 3.2), 4, 1, color=grey))
    a[0].add_patch(Polygon([[5, 3.7], [8.2, 5.6], [8.7, 4.8], [5.4, 3.0]], color=blue))
    a[0].add_patch(Circle((5, 3.7), 0.45, color="0.2"))
    _curved_arrow(a[0], (6.3, 2.2), (7.4, 4.0), rad=0.5)
    # prismatic: a block on a rail
    a[1].add_patch(Rectangle((0.8, 3.0), 8.4, 0.6, color=grey))
    a[1].add_patch(Rectangle((3.5, 3.6), 3, 1.6, color=blue))
    _straight_arrow(a[1], (2.5, 5.9), (7.5, 5.9))
    # cylindrical: a rod through a sleeve
    a[2].add_patch(Rectangle((0.8, 3.3), 8.4, 0.7, color=grey))
    a[2].add_patch(Rectangle((3.6, 2.6), 2.8, 2.1, color=blue, alpha=0.85))
    _straight_arrow(a[2], (2.5, 5.6), (7.5, 5.6))
    _curved_arrow(a[2], (7.6, 2.3), (7.6, 5.0), rad=0.8)
    # screw: a threaded rod and a nut
    a[3].add_patch(Rectangle((0.8, 3.3), 8.4, 0.7, color=grey))
    xs = np.linspace(1.0, 9.0, 33)
    a[3].plot(xs, 3.3 + 0.7 * (np.arange(33) % 2), color="0.35", lw=1)
    a[3].add_patch(Rectangle((4.0, 2.5), 2.0, 2.3, color=blue, alpha=0.9))
    _curved_arrow(a[3], (3.4, 2.0), (3.4, 5.2), rad=-0.8)
    _straight_arrow(a[3], (6.6, 5.6), (8.6, 5.6), both=False)
    # spherical: a ball in a socket
    a[4].add_patch(Wedge((5, 3.2), 2.0, 200, 340, width=0.6, color=grey))
    a[4].add_patch(Circle((5, 3.2), 1.3, color=blue))
    a[4].add_patch(Rectangle((4.7, 4.3), 0.6, 2.0, color=blue))
    _curved_arrow(a[4], (2.4, 4.2), (3.6, 5.8), rad=-0.4)
    _curved_arrow(a[4], (7.6, 4.2), (6.4, 5.8), rad=0.4)
    _curved_arrow(a[4], (3.2, 1.4), (6.8, 1.4), rad=0.3)
    # planar: a block on a plane
    a[5].add_patch(Polygon([[0.6, 1.4], [7.6, 1.4], [9.4, 3.8], [2.4, 3.8]], color=grey, alpha=0.6))
    a[5].add_patch(Rectangle((4.0, 2.3), 2.2, 1.4, color=blue))
    _straight_arrow(a[5], (2.8, 4.8), (7.4, 4.8))
    _straight_arrow(a[5], (8.1, 1.9), (8.9, 3.4))
    _curved_arrow(a[5], (4.2, 5.6), (6.0, 5.6), rad=-0.6)
    return axes


def draw_link_parameters(
    ax: Axes3D,
    a: float = 0.8,
    alpha: float = np.radians(50),
    half: float = 0.7,
    d: float = 0.6,
    theta: float = np.radians(60),
    a_next: float = 0.8,
    alpha_next: float = np.radians(-40),
) -> Axes3D:
    r"""Two consecutive links on a 3D axes: axes i-1, i and i+1 with a_{i-1}, alpha_{i-1}, d_i and theta_i.

    Axis i-1 is the z axis of frame {i-1}.  Axis i passes through (a, 0, 0)
    with direction Rx(alpha) z, as Craig's convention makes it (modified DH:
    a_{i-1} and alpha_{i-1} are measured along and about X_{i-1}); frame {i}
    sits on axis i, d along it from X_{i-1} and turned by theta about it, and
    axis i+1 is a_next along X_i, twisted by alpha_next about X_i.  The
    common normals X_{i-1} and X_i are red, the offset d_i along axis i is a
    dashed blue segment, the twist an arc about X_{i-1} between a dotted copy
    of Z_{i-1} and Z_i, and the joint angle an arc about Z_i between a
    dotted copy of X_{i-1} and X_i.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        A 3D axes.
    a : float, optional
        The link length a_{i-1}, the length of the common normal, in m.
    alpha : float, optional
        The link twist alpha_{i-1}, in rad.
    half : float, optional
        Half the drawn length of each joint axis, in m.
    d : float, optional
        The link offset d_i, in m.
    theta : float, optional
        The joint angle theta_i, in rad.
    a_next, alpha_next : float, optional
        The next link's length a_i (m) and twist alpha_i (rad), which place axis i+1.

    Returns
    -------
    mpl_toolkits.mplot3d.axes3d.Axes3D
        ``ax``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> ax = draw_link_parameters(fig.add_subplot(projection="3d"))
    >>> sorted(t.get_text() for t in ax.texts if t.get_text().startswith("$") and not t.get_text().startswith(r"$\{"))
    ['$\\alpha_{i-1}$', '$\\theta_i$', '$a_i$', '$a_{i-1}$', '$d_i$']
    >>> plt.close(fig)
    """
    from .kinematics import link_transform

    T_i = link_transform(alpha, a, d, theta)
    x_prev, z_prev = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    o_i, x_i, z_i = T_i[:3, 3], T_i[:3, 0], T_i[:3, 2]
    foot = a * x_prev  # where X_{i-1} meets axis i
    next_foot = o_i + a_next * x_i  # where X_i meets axis i+1
    z_next = T_i[:3, :3] @ np.array([0.0, -np.sin(alpha_next), np.cos(alpha_next)])
    for p, u, name, color, ls in (
        (np.zeros(3), z_prev, r"axis $i-1$", "0.3", "-"),
        (foot + 0.5 * d * z_i, z_i, r"axis $i$", "tab:blue", "-"),
        (next_foot, z_next, r"axis $i+1$", "tab:green", "-"),
    ):
        pts = np.array([p - half * u, p + half * u])
        ax.plot(*pts.T, color=color, lw=2.5, ls=ls, label=name)
        ax.text(*(p + 1.05 * half * u), name, color=color, fontsize=10)
    ax.plot(*np.array([np.zeros(3), foot]).T, color="tab:red", lw=3, label=r"common normals $\hat X_{i-1}$, $\hat X_i$")
    ax.plot(*np.array([o_i, next_foot]).T, color="tab:red", lw=3)
    ax.plot(*np.array([foot, o_i]).T, "--", color="tab:blue", lw=3.5, label=r"offset $d_i$ along $\hat Z_i$")
    ax.text(*(foot / 2 + [0, 0, -0.15]), r"$a_{i-1}$", color="tab:red", fontsize=14, ha="center")
    ax.text(*((o_i + next_foot) / 2 + 0.08 * z_i), r"$a_i$", color="tab:red", fontsize=14, ha="center")
    ax.text(*(foot + 0.5 * d * z_i - 0.14 * x_prev), r"$d_i$", color="tab:blue", fontsize=14)
    # the twist: from a copy of Z_{i-1} at the foot to Z_i, about X_{i-1}
    ax.plot(*np.array([foot, foot + 0.55 * z_prev]).T, ":", color="0.3", lw=2)
    t = np.linspace(0, alpha, 30)
    arc = foot + 0.4 * np.stack([np.zeros_like(t), -np.sin(t), np.cos(t)], axis=1)
    ax.plot(*arc.T, color="tab:purple", lw=2, label=r"twist $\alpha_{i-1}$ about $\hat X_{i-1}$")
    ax.text(*(foot + 0.5 * np.array([0.0, -np.sin(alpha / 2), np.cos(alpha / 2)])), r"$\alpha_{i-1}$",
            color="tab:purple", fontsize=14)
    # the joint angle: from a copy of X_{i-1} at o_i to X_i, about Z_i
    y_i0 = np.cross(z_i, x_prev)  # X_{i-1} turned 90 degrees about Z_i
    ax.plot(*np.array([o_i, o_i + 0.45 * x_prev]).T, ":", color="tab:red", lw=2)
    t = np.linspace(0, theta, 30)
    arc = o_i + 0.35 * (np.cos(t)[:, None] * x_prev + np.sin(t)[:, None] * y_i0)
    ax.plot(*arc.T, "-.", color="tab:orange", lw=2.2, label=r"joint angle $\theta_i$ about $\hat Z_i$")
    mid = o_i + 0.45 * (np.cos(theta / 2) * x_prev + np.sin(theta / 2) * y_i0)
    ax.text(*mid, r"$\theta_i$", color="tab:orange", fontsize=14)
    for p in (np.zeros(3), foot, o_i, next_foot):
        ax.scatter(*p, color="k", s=18)
    ax.text(*(np.zeros(3) + [-0.05, 0, -0.12]), r"$\{i-1\}$", fontsize=11)
    ax.text(*(o_i + 0.2 * z_i - 0.25 * x_i), r"$\{i\}$", fontsize=11)
    set_axes_equal(ax, np.mean([np.zeros(3), foot, o_i, next_foot], axis=0), 0.75)
    ax.set_axis_off()
    return ax


# --- arrows and block diagrams --------------------------------------------------------------


def check_axes(ax: object, name: str = "ax") -> Axes:
    """``ax`` itself if it is matplotlib Axes (2D or 3D); else a ``TypeError`` naming ``name``.

    Every drawing function checks its axes with this, so that a wrong
    argument fails at once, with its name, rather than deep in matplotlib.

    Parameters
    ----------
    ax : object
        What the caller passed as axes.
    name : str, optional
        The argument's name, for the message.

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.

    Raises
    ------
    TypeError
        If ``ax`` is not an Axes.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> check_axes(ax) is ax
    True
    >>> check_axes(fig, "hist_ax")
    Traceback (most recent call last):
    ...
    TypeError: hist_ax must be a matplotlib Axes, got Figure
    >>> plt.close(fig)
    """
    from matplotlib.axes import Axes

    if not isinstance(ax, Axes):
        raise TypeError(f"{name} must be a matplotlib Axes, got {type(ax).__name__}")
    return ax


def arrow(ax: Axes, start: ArrayLike, vec: ArrayLike, color: ColorType, label: str | None = None, **kw) -> Annotation:
    """Draw the vector ``vec`` as an arrow from ``start`` on 2D axes, with an optional legend entry.

    Only the first two components of ``start`` and ``vec`` are used, so 3-vectors
    in the plane can be passed as they are.  The arrow is drawn even where it
    leaves the axes.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes.
    start : array_like
        The tail, (x, y) or (x, y, z).
    vec : array_like
        The vector; the head is at ``start + vec``.
    color : color
        Any matplotlib colour.
    label : str, optional
        A legend entry for the arrow (shown by ``ax.legend()``).
    **kw
        Further ``arrowprops``, e.g. ``connectionstyle="arc3,rad=0.2"``.

    Returns
    -------
    matplotlib.text.Annotation
        The arrow.

    Raises
    ------
    ValueError
        If ``start`` or ``vec`` has fewer than two components.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> a = arrow(ax, [0, 0], [1.0, 0.5, 0.0], "tab:purple", label="v")
    >>> a.xy, [t.get_text() for t in ax.legend().get_texts()]
    ((1.0, 0.5), ['v'])
    >>> plt.close(fig)
    """
    start, vec = np.asarray(start, dtype=float), np.asarray(vec, dtype=float)
    if start.size < 2 or vec.size < 2:
        raise ValueError(f"start and vec need at least 2 components, got {start.size} and {vec.size}")
    head = tuple(float(v) for v in start[:2] + vec[:2])
    artist = ax.annotate(
        "",
        xy=head,
        xytext=tuple(float(v) for v in start[:2]),
        annotation_clip=False,
        arrowprops=dict(arrowstyle="-|>", color=color, lw=2.2, mutation_scale=16, **kw),
    )
    if label:
        ax.plot([], [], color=color, lw=2.2, label=label)
    return artist


#: The radius of a block diagram's summing junction, in data units (the blocks are 1.6 x 0.8).
JUNCTION_RADIUS = 0.22


def summing_junction(ax: Axes, x: float, y: float, minus: tuple = ()) -> Circle:
    """A block diagram's summing junction at (x, y): a circle with "+", and a red minus by each subtracted input.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    x, y : float
        The centre.
    minus : tuple of str, optional
        The inputs that are subtracted: any of ``"top"``, ``"bottom"``, ``"left"``.

    Returns
    -------
    matplotlib.patches.Circle
        The circle, of radius :data:`JUNCTION_RADIUS`.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> summing_junction(ax, 1.0, 2.0, minus=("top",)).get_radius(), [t.get_text() for t in ax.texts]
    (0.22, ['+', '$-$'])
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    circle = plt.Circle((x, y), JUNCTION_RADIUS, fill=False, lw=2)
    ax.add_patch(circle)
    ax.text(x, y, "+", ha="center", va="center", fontsize=13)
    offsets = {"top": (0.17, 0.36), "bottom": (0.17, -0.36), "left": (-0.36, 0.17)}
    for side in minus:
        dx, dy = offsets[side]
        ax.text(x + dx, y + dy, "$-$", ha="center", va="center", fontsize=13, color="tab:red")
    return circle


def signal_line(ax: Axes, xs: Sequence[float], ys: Sequence[float]) -> Line2D:
    """A block diagram's signal line through the points ``xs``, ``ys``, without an arrow head.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    xs, ys : sequence of float
        The points' coordinates, the same number of each.

    Returns
    -------
    matplotlib.lines.Line2D
        The line, grey, 1.4 points wide.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> signal_line(ax, [0, 1, 1], [0, 0, 2]).get_xydata().tolist()
    [[0.0, 0.0], [1.0, 0.0], [1.0, 2.0]]
    >>> plt.close(fig)
    """
    (line,) = ax.plot(xs, ys, color="0.3", lw=1.4)
    return line


def signal_dot(ax: Axes, x: float, y: float) -> Line2D:
    """The dot where a block diagram's signal branches, at (x, y).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    x, y : float
        Where the signal branches.

    Returns
    -------
    matplotlib.lines.Line2D
        The marker, a grey disc.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> signal_dot(ax, 2.0, 1.0).get_marker()
    'o'
    >>> plt.close(fig)
    """
    (dot,) = ax.plot([x], [y], "o", color="0.3", ms=5)
    return dot


def signal_into_junction(ax: Axes, x: float, y: float, xs: Sequence[float], ys: Sequence[float]) -> Annotation:
    """A block diagram's signal that runs through the points ``xs``, ``ys`` and ends in an arrow into a junction.

    The signal line (:func:`signal_line`) joins the points; the last one lies
    straight above, below, left or right of the summing junction centred on
    (x, y), and the arrow (:func:`block_arrow`) runs from it to the circle's
    edge, :data:`JUNCTION_RADIUS` from the centre.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    x, y : float
        The junction's centre.
    xs, ys : sequence of float
        The signal's points, the same number of each, at least one; with one
        point the signal is the arrow alone.

    Returns
    -------
    matplotlib.text.Annotation
        The arrow.

    Raises
    ------
    ValueError
        If ``xs`` and ``ys`` differ in length or are empty, or the last point
        is not straight above, below, left or right of the junction, outside it.

    Examples
    --------
    A signal that comes along y = 2 and turns down into a junction at (3, 0):

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> head = signal_into_junction(ax, 3.0, 0.0, [0.0, 3.0], [2.0, 2.0])
    >>> head.xy, head.xyann, ax.lines[-1].get_xydata().tolist()
    ((3.0, 0.22), (3.0, 2.0), [[0.0, 2.0], [3.0, 2.0]])
    >>> plt.close(fig)
    """
    xs, ys = [float(v) for v in xs], [float(v) for v in ys]
    if not xs or len(xs) != len(ys):
        raise ValueError(f"xs and ys must hold the same number of points, at least one, got {len(xs)} and {len(ys)}")
    dx, dy = xs[-1] - x, ys[-1] - y
    if (dx != 0.0) == (dy != 0.0) or max(abs(dx), abs(dy)) <= JUNCTION_RADIUS:
        raise ValueError(f"the signal's last point {(xs[-1], ys[-1])} must lie straight above, below, left or right "
                         f"of the junction at {(x, y)}, outside its circle")
    if len(xs) > 1:
        signal_line(ax, xs, ys)
    edge = (x + math.copysign(JUNCTION_RADIUS, dx) if dx else x, y + math.copysign(JUNCTION_RADIUS, dy) if dy else y)
    return block_arrow(ax, (xs[-1], ys[-1]), edge)


def servo_loop(
    ax: Axes,
    x: float,
    y: float,
    x_in: float,
    x_out: float,
    feedback: tuple[Sequence[float], Sequence[float]],
    reference: str = "",
    error: str = "",
) -> Circle:
    """Where a block diagram's servo loop closes: the error e = reference - measured, formed at a summing junction.

    The reference's arrow runs from (x_in, y) into the junction at (x, y),
    the error's from the junction to (x_out, y), and the measured signal comes
    back along ``feedback`` (:func:`signal_into_junction`) into the junction's
    top or bottom, where a minus sign marks that it is subtracted (Craig
    eq. 9.2, e = x_d - x).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    x, y : float
        The junction's centre.
    x_in, x_out : float
        Where the reference's arrow starts (left of the junction) and where
        the error's arrow ends (right of it): the edges of the blocks they join.
    feedback : (sequence of float, sequence of float)
        The points (xs, ys) of the fed-back signal, from the plant's output to
        a point straight above or below the junction.
    reference, error : str, optional
        The names of the two signals (mathtext allowed), written above their arrows.

    Returns
    -------
    matplotlib.patches.Circle
        The junction's circle.

    Raises
    ------
    ValueError
        If the feedback does not end straight above or below the junction.

    Examples
    --------
    The position loop of a servo, its measured x fed back from the right over the top:

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> circle = servo_loop(ax, 1.0, 0.0, 0.0, 2.0, ([4.0, 4.0, 1.0], [0.0, 1.0, 1.0]), "$x_d$", "$e$")
    >>> circle.center, [t.get_text() for t in ax.texts if t.get_text()]  # the arrows are texts without text
    ((1.0, 0.0), ['+', '$-$', '$x_d$', '$e$'])
    >>> plt.close(fig)
    """
    xs, ys = feedback
    side = "top" if len(ys) and float(ys[-1]) > y else "bottom"
    if not len(xs) or float(xs[-1]) != x:
        raise ValueError(f"feedback must end straight above or below the junction at {(x, y)}")
    circle = summing_junction(ax, x, y, minus=(side,))
    block_arrow(ax, (x_in, y), (x - JUNCTION_RADIUS, y), reference)
    block_arrow(ax, (x + JUNCTION_RADIUS, y), (x_out, y), error)
    signal_into_junction(ax, x, y, xs, ys)
    return circle


def spring_zigzag(x0: float, x1: float, y: float, n: int = 7, h: float = 0.12) -> tuple[np.ndarray, np.ndarray]:
    """The points of a spring's zig-zag from x0 to x1 at height y: n teeth of height h, straight at both ends.

    Parameters
    ----------
    x0, x1 : float
        Where the spring starts and ends, in data coordinates.
    y : float
        Its height, the line its straight ends lie on.
    n : int, optional
        The number of teeth: tips alternately h above and h below y.
    h : float, optional
        The teeth's height.

    Returns
    -------
    xs, ys : numpy.ndarray
        2 n + 3 points, for ``ax.plot(xs, ys)``.

    Examples
    --------
    >>> xs, ys = spring_zigzag(0.0, 1.0, 0.5, n=2, h=0.1)
    >>> len(xs), ys.round(2).tolist()
    (7, [0.5, 0.5, 0.6, 0.4, 0.6, 0.5, 0.5])
    """
    xs = np.linspace(x0, x1, 2 * n + 3)
    ys = np.full_like(xs, y)
    ys[2:-2:2], ys[3:-2:2] = y + h, y - h
    return xs, ys


def block(
    ax: Axes, x: float, y: float, text: str, w: float = 1.6, h: float = 0.8, color: ColorType = "tab:blue"
) -> Rectangle:
    """A block of a block diagram: an outlined rectangle centred on (x, y), with its text.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    x, y : float
        The centre.
    text : str
        The label (mathtext allowed), centred.
    w, h : float, optional
        Width and height.
    color : color, optional
        The outline's colour.

    Returns
    -------
    matplotlib.patches.Rectangle
        The outline.

    Raises
    ------
    ValueError
        If ``w`` or ``h`` is not positive.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> block(ax, 1.5, 1.0, "plant", w=2.0, h=1.0).get_xy()
    (0.5, 0.5)
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    from ._validate import as_positive

    w, h = as_positive(w, "w"), as_positive(h, "h")
    rect = plt.Rectangle((x - w / 2, y - h / 2), w, h, fill=False, lw=2, edgecolor=color)
    ax.add_patch(rect)
    ax.text(x, y, text, ha="center", va="center", fontsize=12)
    return rect


def block_arrow(ax: Axes, p: ArrayLike, q: ArrayLike, text: str = "", dy: float = 0.18) -> Annotation:
    """A signal of a block diagram: an arrow from point ``p`` to point ``q``, labelled above its middle.

    Unlike :func:`arrow`, it joins two points (not a point and a vector), in
    black, and its label is text on the diagram rather than a legend entry.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes, in data coordinates.
    p, q : array_like
        The tail and the head, (x, y).
    text : str, optional
        The signal's name (mathtext allowed); none by default.
    dy : float, optional
        How far above the middle of the arrow the name goes.

    Returns
    -------
    matplotlib.text.Annotation
        The arrow.

    Raises
    ------
    ValueError
        If ``p`` or ``q`` is not a pair of numbers.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> block_arrow(ax, (0, 1), (2, 1), "$f$").xy
    (2.0, 1.0)
    >>> ax.texts[-1].get_text()
    '$f$'
    >>> plt.close(fig)
    """
    from ._validate import as_vector

    p, q = as_vector(p, 2, "p"), as_vector(q, 2, "q")
    artist = ax.annotate("", xy=tuple(q.tolist()), xytext=tuple(p.tolist()), arrowprops=dict(arrowstyle="-|>", lw=1.6))
    if text:
        ax.text((p[0] + q[0]) / 2, (p[1] + q[1]) / 2 + dy, text, ha="center", fontsize=11)
    return artist
