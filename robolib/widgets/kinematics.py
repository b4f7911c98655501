"""Explorers for Chapters 3 and 4: forward and inverse kinematics, live and kernel-free.

Live explorers (:func:`fk_explorer`, :func:`ik_explorer`, :func:`puma_ik_explorer`)
are ipywidgets: sliders that redraw a figure on every move.  The figure is a
plain matplotlib ``Figure`` on the Agg canvas, shown as a PNG in an
``ipywidgets.Image``; only the moving artists change on each update, so a
redraw of the planar arm takes a few tens of milliseconds.

Kernel-free counterparts (:func:`fk_scrubber`, :func:`ik_scrubber`,
:func:`puma_ik_scrubber`) pre-render one picture per slider value with
:func:`robolib.widgets.scrubber`, for readers of the HTML book.

The views (:class:`ArmView`, :class:`PlanarIKView`, :class:`PumaIKView`)
hold the figure and do the drawing; both kinds of explorer share them, and
the benchmarks time their ``update`` and ``png`` methods.
"""

import numpy as np

from .._validate import check_arm

from ..inverse import ik_planar3, ik_puma560, is_puma560_like
from ..kinematics import fk
from ..plotting import ArmDrawing, set_axes_equal
from ..transforms import euler_zyz, transform
from . import figure_to_png, scrubber

__all__ = [
    "ArmView",
    "PlanarIKView",
    "PumaIKView",
    "fk_explorer",
    "fk_scrubber",
    "ik_explorer",
    "ik_scrubber",
    "puma_ik_explorer",
    "puma_ik_scrubber",
    "is_planar",
]

SOLUTION_COLORS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive")


def is_planar(arm):
    """True when every joint axis is parallel to z0 and every d_i is zero: the arm moves in the x-y plane."""
    table = arm.dh_table()
    return bool(np.allclose(table[:, 0], 0.0) and np.allclose(table[:, 2], 0.0) and arm.joint_types == "R" * arm.n)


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
        return np.asarray(q0, dtype=float)
    lim = arm.qlim
    return np.clip(np.zeros(arm.n), lim[:, 0], lim[:, 1])


class _View:
    """A figure whose moving artists can be blitted onto a cached background.

    :meth:`png` renders the whole figure, as the kernel-free scrubber does.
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
        self._blit = True
        for artist in self._moving():
            artist.set_animated(True)
        self._background = None
        return self

    def png(self, dpi=80):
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
    """

    def __init__(self, arm, q0=None, figsize=None, frames="tool", trace=0, elev=22, azim=-58, title=""):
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
            self.ax.plot(*(reach * np.array([np.cos(np.linspace(0, 2 * np.pi, 200)), np.sin(np.linspace(0, 2 * np.pi, 200))])), color="0.8", lw=1)
        else:
            lim = 0.75 * reach
            _style_3d(self.ax, (0, 0, 0), lim, elev, azim)
            self.ax.plot([0, 0], [0, 0], [-lim, 0], color="0.55", linewidth=7, solid_capstyle="butt")
        self.drawing = ArmDrawing(self.ax, arm, self.q, frames=frames, trace=trace)
        self.title = title
        self.readout = self.ax.set_title(" ", fontsize=10)
        self.update(self.q)
        self.fig.tight_layout()

    def update(self, q):
        """Redraw for joint values ``q`` (radians, metres); returns ^0_T T."""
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
    rows = "".join("<tr>" + "".join(f"<td style='padding:0 8px;text-align:right'>{v:+.4f}</td>" for v in row) + "</tr>" for row in T)
    return f"<div><b>^0_T T =</b><table style='font-family:monospace'>{rows}</table></div>"


def _joint_sliders(arm, q0, on_change):
    import ipywidgets as w

    sliders = []
    for i, link in enumerate(arm.links):
        lo, hi = arm.qlim[i]
        if link.is_revolute:
            lo = np.degrees(lo) if np.isfinite(lo) else -180.0
            hi = np.degrees(hi) if np.isfinite(hi) else 180.0
            s = w.FloatSlider(value=float(np.degrees(q0[i])), min=lo, max=hi, step=1.0, description=f"θ{i + 1} (deg)", continuous_update=True)
        else:
            lo = lo if np.isfinite(lo) else -1.0
            hi = hi if np.isfinite(hi) else 1.0
            s = w.FloatSlider(value=float(q0[i]), min=lo, max=hi, step=0.005, description=f"d{i + 1} (m)", continuous_update=True)
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    return sliders


def _values(arm, sliders):
    return np.array([np.radians(s.value) if link.is_revolute else s.value for s, link in zip(sliders, arm.links)])


def fk_explorer(arm, q0=None, frames="tool", trace=40):
    """Live forward kinematics: one slider per joint, the arm redrawn at once, and ^0_T T printed.

    Planar arms are drawn in the x-y plane, others in 3D.  Needs a running
    kernel; :func:`fk_scrubber` is the kernel-free counterpart.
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


def fk_scrubber(arm, q0, joint, values_deg, alt, trace=True, title="", figsize=None):
    """Kernel-free forward kinematics: scrub joint ``joint`` (0-based) over ``values_deg`` with the others at ``q0``."""
    if figsize is None:
        figsize = (4.8, 4.2) if is_planar(arm) else (5.0, 4.6)
    view = ArmView(arm, q0, trace=len(values_deg) if trace else 0, title=title, figsize=figsize)
    q0 = np.asarray(q0, dtype=float)
    # Draw the trace of the whole sweep first, so that every frame shows the path.
    if trace:
        for v in values_deg:
            q = q0.copy()
            q[joint] = np.radians(v)
            view.update(q)

    def update(v):
        q = q0.copy()
        q[joint] = np.radians(v)
        view.update(q)

    return scrubber(view.fig, update, list(values_deg), f"θ{joint + 1} (deg)", fmt="{:.0f}", alt=alt)


class PlanarIKView(_View):
    """Every inverse-kinematics solution of the three-link planar arm for a goal (x, y, phi) of frame {3}.

    Draws the reachable annulus of the wrist, the goal frame, each solution
    in its own colour, and says how many there are, or "out of reach".
    """

    def __init__(self, arm, goal=(0.12, 0.14, np.radians(100)), figsize=(5.2, 4.6)):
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
        ax.fill(np.r_[outer * np.cos(t), inner * np.cos(t[::-1])], np.r_[outer * np.sin(t), inner * np.sin(t[::-1])], color="tab:green", alpha=0.08, label="wrist can reach")
        q0 = np.zeros(3)
        self.drawings = [ArmDrawing(ax, arm, q0, frames=None, color=c, label=f"solution {k + 1}") for k, c in enumerate(SOLUTION_COLORS[:2])]
        (self.goal_x,) = ax.plot([], [], color="tab:red", lw=2.5)
        (self.goal_y,) = ax.plot([], [], color="tab:green", lw=2.5)
        (self.goal_dot,) = ax.plot([], [], "k*", markersize=12, label="goal for {3}")
        self.status = ax.set_title(" ", fontsize=10)
        ax.legend(loc="lower left", fontsize=9)
        self.solutions = []
        self.update(*goal)
        self.fig.tight_layout()

    def update(self, x, y, phi):
        """Solve for the goal (x, y, phi) (metres, radians) and redraw; returns the solutions."""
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
        return [a for d in self.drawings for a in _drawing_artists(d)] + [self.goal_x, self.goal_y, self.goal_dot, self.status]


def ik_explorer(arm, goal=(0.12, 0.14, np.radians(100))):
    """Live inverse kinematics of the planar arm: sliders for the goal (x, y, phi), every solution drawn."""
    import ipywidgets as w

    view = PlanarIKView(arm, goal).enable_blit()
    image = w.Image(value=view.png(), format="png")
    reach = 1.1 * (view.L1 + view.L2)
    sx = w.FloatSlider(value=goal[0], min=-reach, max=reach, step=0.002, description="x (m)")
    sy = w.FloatSlider(value=goal[1], min=-reach, max=reach, step=0.002, description="y (m)")
    sp = w.FloatSlider(value=float(np.degrees(goal[2])), min=-180, max=180, step=1.0, description="φ (deg)")

    def on_change(_):
        view.update(sx.value, sy.value, np.radians(sp.value))
        image.value = view.png()

    for s in (sx, sy, sp):
        s.observe(on_change, names="value")
    return w.HBox([image, w.VBox([sx, sy, sp])])


def ik_scrubber(arm, y, phi, xs, alt):
    """Kernel-free inverse kinematics of the planar arm: scrub the goal's x over ``xs`` at fixed y and phi."""
    view = PlanarIKView(arm, (xs[0], y, phi))
    return scrubber(view.fig, lambda x: view.update(x, y, phi), list(xs), "goal x (m)", fmt="{:.3f}", alt=alt)


class PumaIKView(_View):
    """Every solution of the PUMA 560 within its joint limits for a goal pose, drawn together in 3D."""

    def __init__(self, arm, figsize=(5.8, 5.2), elev=20, azim=-60):
        if not is_puma560_like(arm):
            raise ValueError(f"arm must have the PUMA 560 structure of Fig. 3.21, got {arm!r}")
        self.arm = arm
        self.fig, self.ax = _new_figure(figsize, three_d=True)
        reach = _reach(arm)
        _style_3d(self.ax, (0, 0, 0), 0.75 * reach, elev, azim)
        self.ax.plot([0, 0], [0, 0], [-0.75 * reach, 0], color="0.55", linewidth=7, solid_capstyle="butt")
        q0 = np.zeros(6)
        self.drawings = [ArmDrawing(self.ax, arm, q0, frames=None, color=c, linewidth=3, alpha=0.85) for c in SOLUTION_COLORS]
        self.goal = [self.ax.plot([], [], [], color=c, lw=3)[0] for c in ("tab:red", "tab:green", "tab:blue")]
        self.status = self.ax.set_title(" ", fontsize=10)
        self.fig.tight_layout()

    def update(self, T):
        """Solve for ``T`` (^0_6 T) and redraw; returns the solutions within the joint limits."""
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


def puma_ik_explorer(arm, goal=(0.45, 0.15, -0.2, 0.0, 180.0, 0.0)):
    """Live inverse kinematics of the PUMA 560: sliders for the goal position and Z-Y-Z Euler angles of {6}."""
    import ipywidgets as w

    view = PumaIKView(arm).enable_blit()
    view.update(_puma_goal(*goal))
    image = w.Image(value=view.png(), format="png")
    specs = [("x (m)", -0.9, 0.9, 0.005), ("y (m)", -0.9, 0.9, 0.005), ("z (m)", -0.9, 0.9, 0.005), ("α (deg)", -180, 180, 1), ("β (deg)", 0, 180, 1), ("γ (deg)", -180, 180, 1)]
    sliders = [w.FloatSlider(value=float(v), min=lo, max=hi, step=st, description=d) for v, (d, lo, hi, st) in zip(goal, specs)]

    def on_change(_):
        view.update(_puma_goal(*[s.value for s in sliders]))
        image.value = view.png()

    for s in sliders:
        s.observe(on_change, names="value")
    return w.HBox([image, w.VBox(sliders)])


def puma_ik_scrubber(arm, xs, alt, y=0.15, z=-0.2, euler_deg=(0.0, 180.0, 0.0)):
    """Kernel-free PUMA 560 inverse kinematics: scrub the goal's x over ``xs``, orientation fixed."""
    view = PumaIKView(arm)
    return scrubber(view.fig, lambda x: view.update(_puma_goal(x, y, z, *euler_deg)), list(xs), "goal x (m)", fmt="{:.2f}", alt=alt)

