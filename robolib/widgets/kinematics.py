"""Explorers for Chapters 3 and 4: forward and inverse kinematics, live and kernel-free.

Live explorers (:func:`fk_explorer`, :func:`ik_explorer`, :func:`puma_ik_explorer`)
are ipywidgets: sliders that redraw a figure on every move.  The figure is a
plain matplotlib ``Figure`` on the Agg canvas, shown as a PNG in an
``ipywidgets.Image``; only the moving artists change on each update, so a
redraw of the planar arm takes a few tens of milliseconds.

The HTML book's counterparts (:func:`fk_web`, :func:`ik_web`,
:func:`puma_ik_web`) compute in the reader's page: they hand the DH table,
the tool and the joint limits to ``book/assets/explorers.js`` as JSON
(:mod:`robolib.widgets.web`), with a PNG still of the first picture for the
PDF.

The views (:class:`ArmView`, :class:`PlanarIKView`, :class:`PumaIKView`)
hold the figure and do the drawing; both kinds of explorer share them, and
the benchmarks time their ``update`` and ``png`` methods.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_vector, check_arm

from ..inverse import ik_planar3, ik_puma560, is_puma560_like
from ..kinematics import SerialArm, fk
from ..plotting import ArmDrawing, set_axes_equal
from ..transforms import euler_zyz, transform
from . import figure_to_png

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = [
    "ArmView",
    "PlanarIKView",
    "PumaIKView",
    "fk_explorer",
    "fk_web",
    "ik_explorer",
    "ik_web",
    "puma_ik_explorer",
    "puma_ik_web",
    "is_planar",
]

#: One colour per IK solution, up to the PUMA's eight.
SOLUTION_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive")


def is_planar(arm: SerialArm) -> bool:
    """True when every joint axis is parallel to z0 and every d_i is zero: the arm moves in the x-y plane.

    That is, every twist alpha_{i-1} is 0, every offset d_i is 0 and every
    joint is revolute (Craig's modified DH table).

    Parameters
    ----------
    arm : SerialArm

    Returns
    -------
    bool

    Examples
    --------
    >>> from robolib.models import planar_3link, puma560
    >>> is_planar(planar_3link(0.1, 0.1, 0.05)), is_planar(puma560())
    (True, False)
    """
    table = arm.dh_table()
    in_plane = np.allclose(table[:, 0], 0.0, rtol=0) and np.allclose(table[:, 2], 0.0, rtol=0)
    return bool(in_plane and arm.joint_types == "R" * arm.n)


def _reach(arm):
    r = float(np.abs(arm.dh_table()[:, 1:3]).sum())
    if arm.tool is not None:
        r += float(np.linalg.norm(arm.tool[:3, 3]))
    return max(r, 1e-9)


def _new_figure(figsize, three_d):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=96)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(projection="3d") if three_d else fig.add_subplot()
    return fig, ax


def _style_3d(ax, center, radius, elev=22, azim=-58):
    set_axes_equal(ax, center, radius)
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")


def _default_q(arm, q0):
    """``q0``, or zeros moved into the joint limits where zero is outside them."""
    if q0 is not None:
        return as_vector(q0, arm.n, "q0")
    lim = arm.qlim
    return np.clip(np.zeros(arm.n), lim[:, 0], lim[:, 1])


class _View:
    """A figure whose moving artists can be blitted onto a cached background.

    :meth:`png` renders the whole figure.
    After :meth:`enable_blit` (the live explorers call it), :meth:`png` only
    redraws the artists that move, over a cached picture of the rest, which
    is several times faster.
    """

    fig = None
    _blit = False
    _background = None

    def _moving(self):
        raise NotImplementedError

    def _show_solutions(self):
        """Pose one arm drawing per IK solution in ``self.solutions``, and hide the spare ones."""
        for k, drawing in enumerate(self.drawings):
            if k < len(self.solutions):
                drawing.update(self.solutions[k])
            drawing.set_visible(k < len(self.solutions))

    def enable_blit(self):
        """Make :meth:`png` redraw only the moving artists over a cached background; returns ``self``.

        The live explorers call it.  The background is captured on the next
        :meth:`png`, at that call's ``dpi``.

        Returns
        -------
        _View
            ``self``, so that ``View(...).enable_blit()`` chains.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> view = ArmView(planar_2link(1.0, 1.0), figsize=(2, 2)).enable_blit()
        >>> first = view.png(dpi=50)
        >>> _ = view.update([1.0, 1.0])
        >>> second = view.png(dpi=50)
        >>> second != first, int.from_bytes(second[16:20], "big")  # a new picture, 2 in at 50 dpi
        (True, 100)
        """
        self._blit = True
        for artist in self._moving():
            artist.set_animated(True)
        self._background = None
        return self

    def png(self, dpi: float = 80) -> bytes:
        """The figure as PNG bytes: the whole figure, or after :meth:`enable_blit` only its moving parts redrawn.

        Parameters
        ----------
        dpi : float, optional
            Pixels per inch.  After :meth:`enable_blit` the first call fixes
            the resolution (the cached background is kept), and later values
            are ignored.

        Returns
        -------
        bytes
            A PNG of the whole figure.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> png = ArmView(planar_2link(1.0, 1.0), figsize=(2, 2)).png(dpi=40)
        >>> png[1:4], int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
        (b'PNG', 80, 80)
        """
        if not self._blit:
            return figure_to_png(self.fig, dpi)
        import io

        from PIL import Image

        canvas = self.fig.canvas
        if self._background is None:
            self.fig.set_dpi(dpi)
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.fig.bbox)
        canvas.restore_region(self._background)
        for artist in self._moving():
            self.fig.draw_artist(artist)
        width, height = canvas.get_width_height()
        image = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        buf = io.BytesIO()
        image.save(buf, format="png", compress_level=1)
        return buf.getvalue()


def _drawing_artists(drawing):
    out = [drawing.line, drawing.joints] + [line for triad in drawing.triads for line in triad]
    if drawing.trace_line is not None:
        out.append(drawing.trace_line)
    return out


class ArmView(_View):
    """One arm in one figure: 2D for planar arms, 3D otherwise; :meth:`update` moves it.

    The title line shows the tool position (and, in 2D, its angle phi).
    ``trace`` draws the path of the tool tip over the last updates.

    Parameters
    ----------
    arm : SerialArm
    q0 : array_like, optional
        The first joint values, shape (n,), rad or m; default zeros moved into the joint limits.
    figsize : tuple of float, optional
        (width, height) in inches; default (5.2, 4.4) for planar arms, (5.6, 5.0) otherwise.
    frames : {"tool", "all", None}, optional
        Which frames get a triad (see :class:`robolib.plotting.ArmDrawing`).
    trace : int, optional
        How many past tool positions the trace keeps; 0 for none.
    elev, azim : float, optional
        The 3D view's elevation and azimuth in degrees.
    title : str, optional
        A line above the readout.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot (nothing to close).
    ax : matplotlib.axes.Axes
    planar : bool
        :func:`is_planar` of the arm.
    q : numpy.ndarray
        The joint values last drawn.
    readout : matplotlib.text.Text
        The title that shows the tool position.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link, puma560
    >>> view = ArmView(planar_2link(1.0, 1.0), [0.0, np.pi / 2], figsize=(2.5, 2.5))
    >>> view.ax.name, view.readout.get_text()
    ('rectilinear', 'tool at x = 1.000 m, y = 1.000 m, phi = 90.0 deg')
    >>> view = ArmView(puma560(), figsize=(2.5, 2.5))  # not planar: drawn in 3D
    >>> view.ax.name, view.readout.get_text()
    ('3d', 'tool at (0.452, 0.150, -0.432) m')
    """

    def __init__(
        self,
        arm: SerialArm,
        q0: ArrayLike | None = None,
        figsize: tuple[float, float] | None = None,
        frames: str | None = "tool",
        trace: int = 0,
        elev: float = 22,
        azim: float = -58,
        title: str = "",
    ):
        check_arm(arm)
        self.arm = arm
        self.planar = is_planar(arm)
        self.q = _default_q(arm, q0)
        figsize = figsize or ((5.2, 4.4) if self.planar else (5.6, 5.0))
        self.fig, self.ax = _new_figure(figsize, three_d=not self.planar)
        reach = _reach(arm)
        if self.planar:
            self.ax.set_xlim(-1.1 * reach, 1.1 * reach)
            self.ax.set_ylim(-1.1 * reach, 1.1 * reach)
            self.ax.set_aspect("equal")
            self.ax.set_xlabel("x (m)")
            self.ax.set_ylabel("y (m)")
            self.ax.plot(
                *(reach * np.array([np.cos(np.linspace(0, 2 * np.pi, 200)), np.sin(np.linspace(0, 2 * np.pi, 200))])),
                color="0.8",
                lw=1,
            )
        else:
            lim = 0.75 * reach
            _style_3d(self.ax, (0, 0, 0), lim, elev, azim)
            self.ax.plot([0, 0], [0, 0], [-lim, 0], color="0.55", linewidth=7, solid_capstyle="butt")
        self.drawing = ArmDrawing(self.ax, arm, self.q, frames=frames, trace=trace)
        self.title = title
        self.readout = self.ax.set_title(" ", fontsize=10)
        self.update(self.q)
        self.fig.tight_layout()

    def update(self, q: ArrayLike) -> np.ndarray:
        """Redraw for joint values ``q`` (radians, metres); returns ^0_T T.

        Parameters
        ----------
        q : array_like
            Joint values, shape (n,): rad for revolute joints, m for prismatic ones.

        Returns
        -------
        numpy.ndarray
            ``fk(arm, q)``, the 4 x 4 pose of the tool frame in the base frame (position in m).

        Raises
        ------
        TypeError, ValueError
            For a ``q`` that :func:`robolib.kinematics.fk` refuses.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> view = ArmView(planar_2link(1.0, 1.0), figsize=(2.5, 2.5))
        >>> T = view.update([np.pi / 2, -np.pi / 2])  # up, then right: the tip at (1, 1), pointing along x
        >>> (T[:2, 3].round(6) + 0.0).tolist(), view.readout.get_text()
        ([1.0, 1.0], 'tool at x = 1.000 m, y = 1.000 m, phi = 0.0 deg')
        """
        self.q = np.asarray(q, dtype=float)
        self.drawing.update(self.q)
        T = fk(self.arm, self.q)
        p = T[:3, 3]
        head = f"{self.title}\n" if self.title else ""
        if self.planar:
            phi = np.degrees(np.arctan2(T[1, 0], T[0, 0]))
            self.readout.set_text(f"{head}tool at x = {p[0]:.3f} m, y = {p[1]:.3f} m, phi = {phi:.1f} deg")
        else:
            self.readout.set_text(f"{head}tool at ({p[0]:.3f}, {p[1]:.3f}, {p[2]:.3f}) m")
        return T

    def _moving(self):
        return _drawing_artists(self.drawing) + [self.readout]


def _matrix_html(T):
    rows = "".join(
        "<tr>" + "".join(f"<td style='padding:0 8px;text-align:right'>{v:+.4f}</td>" for v in row) + "</tr>"
        for row in T
    )
    return f"<div><b>^0_T T =</b><table style='font-family:monospace'>{rows}</table></div>"


def _joint_sliders(arm, q0, on_change):
    import ipywidgets as w

    sliders = []
    for i, link in enumerate(arm.links):
        lo, hi = arm.qlim[i]
        if link.is_revolute:
            lo = np.degrees(lo) if np.isfinite(lo) else -180.0
            hi = np.degrees(hi) if np.isfinite(hi) else 180.0
            s = w.FloatSlider(
                value=float(np.degrees(q0[i])),
                min=lo,
                max=hi,
                step=1.0,
                description=f"θ{i + 1} (deg)",
                continuous_update=True,
            )
        else:
            lo = lo if np.isfinite(lo) else -1.0
            hi = hi if np.isfinite(hi) else 1.0
            s = w.FloatSlider(
                value=float(q0[i]), min=lo, max=hi, step=0.005, description=f"d{i + 1} (m)", continuous_update=True
            )
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    return sliders


def _values(arm, sliders):
    return np.array([np.radians(s.value) if link.is_revolute else s.value for s, link in zip(sliders, arm.links)])


def fk_explorer(
    arm: SerialArm, q0: ArrayLike | None = None, frames: str | None = "tool", trace: int = 40
) -> ipywidgets.HBox:
    """Live forward kinematics: one slider per joint, the arm redrawn at once, and ^0_T T printed.

    Planar arms are drawn in the x-y plane, others in 3D.  Needs a running
    kernel; :func:`fk_web` is the kernel-free counterpart.

    Parameters
    ----------
    arm : SerialArm
    q0 : array_like, optional
        The first joint values, shape (n,), rad or m.
    frames : {"tool", "all", None}, optional
        Which frames get a triad.
    trace : int, optional
        How many past tool positions the trace keeps.

    Returns
    -------
    ipywidgets.HBox
        ``[Image, VBox(sliders + [HTML matrix])]``.  Revolute joints get a
        slider in degrees, prismatic ones in metres, over the joint limits
        (-180 to 180 degrees, or -1 to 1 m, where a limit is infinite).

    Raises
    ------
    TypeError, ValueError
        As :class:`ArmView`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import puma560
    >>> box = fk_explorer(puma560())
    >>> image, controls = box.children
    >>> [(s.description, s.min, s.max) for s in controls.children[:2]]  # the PUMA's joint limits
    [('θ1 (deg)', -160.0, 160.0), ('θ2 (deg)', -225.0, 45.0)]
    >>> before = image.value
    >>> controls.children[0].value = 30.0
    >>> image.value != before
    True
    """
    import ipywidgets as w

    view = ArmView(arm, q0, frames=frames, trace=trace).enable_blit()
    image = w.Image(value=view.png(), format="png")
    matrix = w.HTML(_matrix_html(fk(arm, view.q)))
    sliders = []

    def on_change(_):
        T = view.update(_values(arm, sliders))
        image.value = view.png()
        matrix.value = _matrix_html(T)

    sliders.extend(_joint_sliders(arm, view.q, on_change))
    return w.HBox([image, w.VBox(sliders + [matrix])])


def fk_web(
    arm: SerialArm,
    q0: ArrayLike | None = None,
    title: str | None = None,
    caption: str | None = None,
    trace: int = 40,
) -> WebExplorer:
    """Kernel-free forward kinematics that computes in the page: every joint on a slider, ^0_T T live.

    The HTML book's counterpart of :func:`fk_explorer`.  The page gets the
    arm's DH table, tool and joint limits as JSON (:func:`robolib.widgets.web.arm_data`)
    and runs its own port of :func:`robolib.kinematics.fk` (Craig eq. 3.6) on
    every slider move.  A planar arm is drawn in the x-y plane; any other in
    3-D, turned by dragging and zoomed by pinching or with the view's own
    sliders.  The readout is ^0_N T (^0_T T with a tool) and the tool
    position in m, to 4 decimals.

    Parameters
    ----------
    arm : SerialArm
    q0 : array_like, optional
        The starting joint values, shape (n,), rad or m; default zeros moved into the limits.
    title, caption : str, optional
        The explorer's title and text description; default ones name the arm.
    trace : int, optional
        How many past tool positions the dotted path keeps.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"fk"``, with a PNG still of the starting pose.

    Raises
    ------
    TypeError, ValueError
        As :class:`ArmView`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_3link
    >>> e = fk_web(planar_3link(0.1, 0.1, 0.05), np.radians([30, 40, 30]))
    >>> e.kind, [s["label"] for s in e.data["sliders"]], e.data["view"]["planar"]
    ('fk', ['θ1 (deg)', 'θ2 (deg)', 'θ3 (deg)'], True)
    >>> e.still is None, repr(e)  # no PNG still unless robolib.widgets.web.STILLS is set
    (True, 'Explorer (computes in the page of the HTML book, without a kernel; shown as HTML)')
    """
    from .web import arm_data, joint_sliders, setting_text, web_explorer

    view = ArmView(arm, q0, frames="tool", figsize=(4.6, 4.1) if is_planar(arm) else (5.0, 4.6))
    planar = view.planar
    name = arm.name or ("the planar arm" if planar else "the arm")
    sliders = joint_sliders(arm, view.q)
    frame = "T" if arm.tool is not None else str(arm.n)
    data = {
        "arm": arm_data(arm),
        "sliders": sliders,
        "view": {"planar": planar, "reach": _reach(arm), "frameLength": view.drawing.frame_length, "elev": 22,
                 "azim": -58},
        "digits": 4,
        "trace": int(trace),
        "label": f"Drawing of {name} at the sliders' joint values"
        + (", in the x-y plane, with its tool frame" if planar else ", in 3-D, with its last frame; drag to turn it"),
    }
    title = title or f"Forward kinematics, computed in the page: {name}"
    caption = caption or (
        f"One slider per joint ({', '.join(s['label'] for s in sliders)}). "
        + ("The drawing shows the arm in the x-y plane and the frame of its tool; "
           if planar else "The drawing shows the arm in 3-D with the axes of its last frame; drag it to turn it, "
           "pinch or use the view sliders to zoom; ")
        + "the dotted line is the path of the tool point over the last moves. "
        + f"Beside it, the transform ^0_{frame} T and the tool position in metres, to four decimals, "
        "computed in the page from the DH table (Craig eq. 3.6)."
    )
    return web_explorer("fk", data, title, caption, view.fig, setting_text(sliders))


class PlanarIKView(_View):
    """Every inverse-kinematics solution of the three-link planar arm for a goal (x, y, phi) of frame {3}.

    Draws the reachable annulus of the wrist, the goal frame, each solution
    in its own colour, and says how many there are, or "out of reach".
    The solutions are :func:`robolib.inverse.ik_planar3`'s.

    Parameters
    ----------
    arm : SerialArm
        A three-link planar arm (:func:`robolib.models.planar_3link`).
    goal : tuple of float, optional
        The first goal (x, y, phi): the origin of {3} in m, and the angle of its x axis in rad.
    figsize : tuple of float, optional
        (width, height) in inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot (nothing to close).
    solutions : list of numpy.ndarray
        The last goal's solutions, joint angles in rad.
    status : matplotlib.text.Text
        The title that counts them.

    Raises
    ------
    ValueError
        If ``arm`` is not a three-link planar arm.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_3link
    >>> view = PlanarIKView(planar_3link(0.1, 0.1, 0.05), figsize=(2.5, 2.5))
    >>> len(view.solutions), view.status.get_text()  # elbow up and elbow down
    (2, '2 solutions (deg): (27, 46, 28); (72, -46, 73)')
    """

    def __init__(
        self,
        arm: SerialArm,
        goal: tuple[float, float, float] = (0.12, 0.14, np.radians(100)),
        figsize: tuple[float, float] = (5.2, 4.6),
    ):
        table = arm.dh_table()
        if not is_planar(arm) or arm.n != 3:
            raise ValueError(f"arm must be a three-link planar arm (planar_3link), got {arm!r}")
        self.arm, self.L1, self.L2 = arm, float(table[1, 1]), float(table[2, 1])
        self.fig, self.ax = _new_figure(figsize, three_d=False)
        reach = _reach(arm)
        ax = self.ax
        ax.set_xlim(-1.1 * reach, 1.1 * reach)
        ax.set_ylim(-1.1 * reach, 1.1 * reach)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        t = np.linspace(0, 2 * np.pi, 200)
        outer, inner = self.L1 + self.L2, abs(self.L1 - self.L2)
        ax.fill(
            np.r_[outer * np.cos(t), inner * np.cos(t[::-1])],
            np.r_[outer * np.sin(t), inner * np.sin(t[::-1])],
            color="tab:green",
            alpha=0.08,
            label="wrist can reach",
        )
        q0 = np.zeros(3)
        self.drawings = [
            ArmDrawing(ax, arm, q0, frames=None, color=c, label=f"solution {k + 1}")
            for k, c in enumerate(SOLUTION_COLORS[:2])
        ]
        (self.goal_x,) = ax.plot([], [], color="tab:red", lw=2.5)
        (self.goal_y,) = ax.plot([], [], color="tab:green", lw=2.5)
        (self.goal_dot,) = ax.plot([], [], "k*", markersize=12, label="goal for {3}")
        self.status = ax.set_title(" ", fontsize=10)
        ax.legend(loc="lower left", fontsize=9)
        self.solutions = []
        self.update(*goal)
        self.fig.tight_layout()

    def update(self, x: float, y: float, phi: float) -> list:
        """Solve for the goal (x, y, phi) (metres, radians) and redraw; returns the solutions.

        Parameters
        ----------
        x, y : float
            The goal for the origin of {3}, in m.
        phi : float
            The goal for the angle of x_3 from x_0, in rad.

        Returns
        -------
        list of numpy.ndarray
            Each solution's joint angles in rad, shape (3,); empty when the goal is out of reach.

        Raises
        ------
        TypeError, ValueError
            For a goal that :func:`robolib.inverse.ik_planar3` refuses.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_3link
        >>> view = PlanarIKView(planar_3link(0.1, 0.1, 0.05), figsize=(2.5, 2.5))
        >>> view.update(1.0, 1.0, 0.0), view.status.get_text()  # beyond L1 + L2 = 0.2 m
        ([], 'out of reach: no solution')
        >>> len(view.update(0.15, 0.0, 0.0)), view.status.get_text()
        (2, '2 solutions (deg): (-41, 83, -41); (41, -83, 41)')
        """
        self.solutions = ik_planar3(x, y, phi, self.L1, self.L2)
        self._show_solutions()
        size = 0.25 * (self.L1 + self.L2)
        c, s = np.cos(phi), np.sin(phi)
        self.goal_x.set_data([x, x + size * c], [y, y + size * s])
        self.goal_y.set_data([x, x - size * s], [y, y + size * c])
        self.goal_dot.set_data([x], [y])
        n = len(self.solutions)
        if n == 0:
            self.status.set_text("out of reach: no solution")
            self.status.set_color("tab:red")
        else:
            angles = "; ".join("(" + ", ".join(f"{v:.0f}" for v in np.degrees(q)) + ")" for q in self.solutions)
            self.status.set_text(f"{n} solution{'s' if n > 1 else ''} (deg): {angles}")
            self.status.set_color("black")
        return self.solutions

    def _moving(self):
        return (
            [a for d in self.drawings for a in _drawing_artists(d)]
            + [self.goal_x, self.goal_y, self.goal_dot, self.status]
        )


def _goal_sliders(kind, goal, view=None, length_step=0.005):
    """The goal sliders that an inverse-kinematics explorer and its kernel-free twin share.

    Rows (name, label, lo, hi, step, value, unit), in the order of
    :func:`robolib.widgets.web.slider`'s arguments: for ``kind="planar"``
    x and y in m over +-1.1 (L1 + L2) of ``view`` (a :class:`PlanarIKView`)
    and phi in degrees from the goal's radians; for ``"puma"`` x, y, z in m
    over +-0.9 and the Z-Y-Z Euler angles alpha, beta, gamma in degrees.
    ``length_step`` is the step of the sliders in m.
    """
    if kind == "planar":
        reach = 1.1 * (view.L1 + view.L2)
        return [("x", "x (m)", -reach, reach, length_step, float(goal[0]), "m"),
                ("y", "y (m)", -reach, reach, length_step, float(goal[1]), "m"),
                ("phi", "φ (deg)", -180.0, 180.0, 1.0, float(np.degrees(goal[2])), "degrees")]
    limits = [(-0.9, 0.9)] * 3 + [(-180.0, 180.0), (0.0, 180.0), (-180.0, 180.0)]
    names = [("x", "x (m)"), ("y", "y (m)"), ("z", "z (m)"), ("alpha", "α (deg)"), ("beta", "β (deg)"),
             ("gamma", "γ (deg)")]
    return [(name, label, lo, hi, length_step if i < 3 else 1.0, float(v), "m" if i < 3 else "degrees")
            for i, ((name, label), (lo, hi), v) in enumerate(zip(names, limits, goal))]


def ik_explorer(arm: SerialArm, goal: tuple[float, float, float] = (0.12, 0.14, np.radians(100))) -> ipywidgets.HBox:
    """Live inverse kinematics of the planar arm: sliders for the goal (x, y, phi), every solution drawn.

    Needs a running kernel; :func:`ik_web` is the kernel-free counterpart.

    Parameters
    ----------
    arm : SerialArm
        A three-link planar arm.
    goal : tuple of float, optional
        The first goal (x, y, phi) for frame {3}: m, m, rad.

    Returns
    -------
    ipywidgets.HBox
        ``[Image, VBox([x slider, y slider, phi slider])]``: x and y in m over
        +-1.1 (L1 + L2), phi in degrees over +-180.

    Raises
    ------
    ValueError
        If ``arm`` is not a three-link planar arm.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_3link
    >>> box = ik_explorer(planar_3link(0.1, 0.1, 0.05))
    >>> [(s.description, round(s.min, 3), round(s.max, 3), s.value) for s in box.children[1].children]
    [('x (m)', -0.22, 0.22, 0.12), ('y (m)', -0.22, 0.22, 0.14), ('φ (deg)', -180.0, 180.0, 100.0)]
    """
    import ipywidgets as w

    view = PlanarIKView(arm, goal).enable_blit()
    image = w.Image(value=view.png(), format="png")
    sx, sy, sp = [w.FloatSlider(value=v, min=lo, max=hi, step=st, description=label)
                  for _, label, lo, hi, st, v, _ in _goal_sliders("planar", goal, view, length_step=0.002)]

    def on_change(_):
        view.update(sx.value, sy.value, np.radians(sp.value))
        image.value = view.png()

    for s in (sx, sy, sp):
        s.observe(on_change, names="value")
    return w.HBox([image, w.VBox([sx, sy, sp])])


class PumaIKView(_View):
    """Every solution of the PUMA 560 within its joint limits for a goal pose, drawn together in 3D.

    The solutions are :func:`robolib.inverse.ik_puma560`'s (Craig eq.
    4.64-4.83), each arm drawing in its own colour, with the goal frame as a
    small triad.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure (:func:`robolib.models.puma560`).
    figsize : tuple of float, optional
        (width, height) in inches.
    elev, azim : float, optional
        The 3D view's elevation and azimuth in degrees.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot (nothing to close).
    solutions : list of numpy.ndarray
        After :meth:`update`: the solutions in rad, shape (6,) each.
    status : matplotlib.text.Text

    Raises
    ------
    ValueError
        If ``arm`` does not have the PUMA 560 structure.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import puma560
    >>> view = PumaIKView(puma560(), figsize=(2.5, 2.5))
    >>> len(view.drawings)  # room for Craig's eight solutions
    8
    """

    def __init__(self, arm: SerialArm, figsize: tuple[float, float] = (5.8, 5.2), elev: float = 20, azim: float = -60):
        if not is_puma560_like(arm):
            raise ValueError(f"arm must have the PUMA 560 structure of Fig. 3.21, got {arm!r}")
        self.arm = arm
        self.fig, self.ax = _new_figure(figsize, three_d=True)
        reach = _reach(arm)
        _style_3d(self.ax, (0, 0, 0), 0.75 * reach, elev, azim)
        self.ax.plot([0, 0], [0, 0], [-0.75 * reach, 0], color="0.55", linewidth=7, solid_capstyle="butt")
        q0 = np.zeros(6)
        self.drawings = [
            ArmDrawing(self.ax, arm, q0, frames=None, color=c, linewidth=3, alpha=0.85) for c in SOLUTION_COLORS
        ]
        self.goal = [self.ax.plot([], [], [], color=c, lw=3)[0] for c in ("tab:red", "tab:green", "tab:blue")]
        self.status = self.ax.set_title(" ", fontsize=10)
        self.fig.tight_layout()

    def update(self, T: ArrayLike) -> list:
        """Solve for ``T`` (^0_6 T) and redraw; returns the solutions within the joint limits.

        Parameters
        ----------
        T : array_like
            The goal pose of frame {6} in the base frame, 4 x 4 homogeneous, position in m.

        Returns
        -------
        list of numpy.ndarray
            Joint angles in rad, shape (6,) each; empty when out of reach or beyond the limits.

        Raises
        ------
        TypeError, ValueError
            For a ``T`` that :func:`robolib.inverse.ik_puma560` refuses.

        Examples
        --------
        A pose that the arm reaches: every solution reproduces it.

        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.kinematics import fk
        >>> from robolib.models import puma560
        >>> arm = puma560()
        >>> view = PumaIKView(arm, figsize=(2.5, 2.5))
        >>> T = fk(arm, np.radians([10, -30, 20, 15, 40, -20]))
        >>> solutions = view.update(T)
        >>> len(solutions), all(np.allclose(fk(arm, q), T, rtol=0) for q in solutions), view.status.get_text()
        (2, True, '2 solutions within the joint limits')
        >>> view.update(np.array([[1.0, 0, 0, 5.0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]))  # 5 m away
        []
        """
        self.solutions = ik_puma560(self.arm, T, within_limits=True)
        self._show_solutions()
        o = T[:3, 3]
        for k, line in enumerate(self.goal):
            end = o + 0.12 * T[:3, k]
            line.set_data_3d([o[0], end[0]], [o[1], end[1]], [o[2], end[2]])
        n = len(self.solutions)
        if n == 0:
            self.status.set_text("out of reach (or beyond the joint limits)")
            self.status.set_color("tab:red")
        else:
            self.status.set_text(f"{n} solution{'s' if n > 1 else ''} within the joint limits")
            self.status.set_color("black")
        return self.solutions

    def _moving(self):
        return [a for d in self.drawings for a in _drawing_artists(d)] + self.goal + [self.status]


def _puma_goal(x, y, z, alpha, beta, gamma):
    return transform(euler_zyz(np.radians(alpha), np.radians(beta), np.radians(gamma)), [x, y, z])


def puma_ik_explorer(arm: SerialArm, goal: tuple[float, ...] = (0.45, 0.15, -0.2, 0.0, 180.0, 0.0)) -> ipywidgets.HBox:
    """Live inverse kinematics of the PUMA 560: sliders for the goal position and Z-Y-Z Euler angles of {6}.

    Needs a running kernel; :func:`puma_ik_web` is the kernel-free counterpart.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure.
    goal : tuple of float, optional
        (x, y, z, alpha, beta, gamma): the position of {6} in m and its Z-Y-Z
        Euler angles (Craig eq. 2.72) in degrees.

    Returns
    -------
    ipywidgets.HBox
        ``[Image, VBox(six sliders)]``: x, y, z in m over +-0.9, alpha and
        gamma over +-180 degrees, beta over 0 to 180 degrees.

    Raises
    ------
    ValueError
        If ``arm`` does not have the PUMA 560 structure.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import puma560
    >>> box = puma_ik_explorer(puma560())
    >>> [(s.description, s.min, s.max) for s in box.children[1].children][3:5]
    [('α (deg)', -180.0, 180.0), ('β (deg)', 0.0, 180.0)]
    """
    import ipywidgets as w

    view = PumaIKView(arm).enable_blit()
    view.update(_puma_goal(*goal))
    image = w.Image(value=view.png(), format="png")
    sliders = [w.FloatSlider(value=v, min=lo, max=hi, step=st, description=label)
               for _, label, lo, hi, st, v, _ in _goal_sliders("puma", goal)]

    def on_change(_):
        view.update(_puma_goal(*[s.value for s in sliders]))
        image.value = view.png()

    for s in sliders:
        s.observe(on_change, names="value")
    return w.HBox([image, w.VBox(sliders)])


def ik_web(
    arm: SerialArm,
    goal: tuple[float, float, float] = (0.12, 0.14, np.radians(100)),
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free inverse kinematics of the planar arm, computed in the page: goal sliders, every solution drawn.

    The HTML book's counterpart of :func:`ik_explorer`.  The page runs its own
    port of :func:`robolib.inverse.ik_planar3` (Craig eq. 4.14-4.28) on every
    move of the goal (x, y, phi) of frame {3}, draws each solution in its own
    colour and line style, and prints their joint angles, or "out of reach".

    Parameters
    ----------
    arm : SerialArm
        A three-link planar arm (:func:`robolib.models.planar_3link`).
    goal : tuple of float, optional
        The starting goal (x, y, phi) for frame {3}: m, m, rad.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"ik_planar"``; x and y sliders in m over +-1.1 (L1 + L2), phi in degrees over +-180.

    Raises
    ------
    ValueError
        If ``arm`` is not a three-link planar arm.

    Examples
    --------
    The sliders of :func:`ik_explorer`, with x and y in steps of 1 mm:

    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_3link
    >>> e = ik_web(planar_3link(0.1, 0.1, 0.05))
    >>> [(s["name"], round(s["max"], 3), s["step"], s["value"]) for s in e.data["sliders"]], e.kind
    ([('x', 0.22, 0.001, 0.12), ('y', 0.22, 0.001, 0.14), ('phi', 180.0, 1.0, 100.0)], 'ik_planar')
    """
    from .web import arm_data, setting_text, slider, web_explorer

    view = PlanarIKView(arm, goal, figsize=(4.8, 4.3))
    sliders = [slider(*spec) for spec in _goal_sliders("planar", goal, view, length_step=0.001)]
    view.update(sliders[0]["value"], sliders[1]["value"], np.radians(sliders[2]["value"]))
    data = {
        "arm": arm_data(arm), "L1": view.L1, "L2": view.L2, "reach": _reach(arm), "sliders": sliders,
        "label": "The planar arm drawn once for each inverse-kinematics solution, with the goal frame and the "
                 "ring the wrist can reach",
    }
    title = title or "Inverse kinematics of the planar arm, computed in the page"
    caption = caption or (
        "Three sliders set the goal for frame {3}, the wrist: its position x and y in metres and its angle φ in "
        "degrees. The drawing shows the ring the wrist can reach (shaded), the goal frame, and the arm once for "
        "each solution (elbow up in blue and solid, elbow down in orange and dashed). Beside it, the number of "
        "solutions and their joint angles in degrees, or out of reach, computed in the page with Craig's "
        "algebraic solution (eq. 4.14-4.28)."
    )
    return web_explorer("ik_planar", data, title, caption, view.fig, setting_text(sliders))


def puma_ik_web(
    arm: SerialArm,
    goal: tuple[float, ...] = (0.45, 0.15, -0.2, 0.0, 180.0, 0.0),
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free PUMA 560 inverse kinematics, computed in the page: six goal sliders, every solution in 3-D.

    The HTML book's counterpart of :func:`puma_ik_explorer`.  The page runs its
    own port of :func:`robolib.inverse.ik_puma560` (Craig eq. 4.64-4.83: the
    eight closed-form candidates, each checked against the pose, repeats
    removed, each angle shifted by 2 pi into the joint limits where that
    fits) on every move of the goal, draws each solution within the limits
    in its own colour and line style, and prints their joint angles.

    Parameters
    ----------
    arm : SerialArm
        An arm with the PUMA 560 structure (:func:`robolib.models.puma560`).
    goal : tuple of float, optional
        (x, y, z, alpha, beta, gamma): the position of {6} in m and its Z-Y-Z
        Euler angles (Craig eq. 2.72) in degrees.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"ik_puma"``: x, y, z sliders in m over +-0.9, alpha and gamma over
        +-180 degrees, beta over 0 to 180 degrees.

    Raises
    ------
    ValueError
        If ``arm`` does not have the PUMA 560 structure.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import puma560
    >>> e = puma_ik_web(puma560())
    >>> e.data["puma"], [s["name"] for s in e.data["sliders"]]
    ({'a2': 0.4318, 'a3': 0.0203, 'd3': 0.15005, 'd4': 0.4318}, ['x', 'y', 'z', 'alpha', 'beta', 'gamma'])
    """
    from .web import arm_data, setting_text, slider, web_explorer

    view = PumaIKView(arm, figsize=(5.2, 4.8))
    sliders = [slider(*spec) for spec in _goal_sliders("puma", goal)]
    view.update(_puma_goal(*[s["value"] for s in sliders]))
    table = arm.dh_table()
    data = {
        "arm": arm_data(arm),
        "puma": {"a2": float(table[2, 1]), "a3": float(table[3, 1]), "d3": float(table[2, 2]),
                 "d4": float(table[3, 2])},
        "view": {"reach": _reach(arm), "elev": 20, "azim": -60},
        "sliders": sliders,
        "label": "The PUMA 560 drawn once for each inverse-kinematics solution within its joint limits, in 3-D, "
                 "with the goal frame; drag to turn the view",
    }
    title = title or "Inverse kinematics of the PUMA 560, computed in the page"
    caption = caption or (
        "Six sliders set the goal for frame {6}: its position x, y, z in metres and its Z-Y-Z Euler angles α, β, γ "
        "in degrees. The drawing shows the goal frame and the arm once for each solution within the joint limits, "
        "each in its own colour and line style; drag it to turn the view. Beside it, the number of solutions and "
        "their six joint angles in degrees, or out of reach, computed in the page with Craig's closed form "
        "(eq. 4.64-4.83)."
    )
    return web_explorer("ik_puma", data, title, caption, view.fig, setting_text(sliders))
