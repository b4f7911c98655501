"""Explorers for Chapters 5 and 6: the manipulability and force ellipses, and a torque-driven arm.

* :func:`ellipse_explorer` (live) and :func:`ellipse_scrubber` (kernel-free):
  a planar arm with its **velocity ellipse**, the tip velocities J qd that
  unit joint rates |qd| = 1 can produce, and its **force ellipse**, the tip
  forces F that unit joint torques |J^T F| = 1 can hold.  The two share
  their axes, with reciprocal lengths.
* :func:`torque_explorer` (live) and :func:`torque_scrubber` (kernel-free):
  constant joint torques drive a simulation (RK4, :func:`robolib.dynamics.simulate`)
  of a planar arm under gravity (2 s at 10 ms steps by default); the figure
  shows the arm every 0.1 s and the joint angles against time.

Each view draws into a plain matplotlib ``Figure`` on the Agg canvas; the
live explorers show it as a PNG in an ``ipywidgets.Image``.
"""

import numpy as np

from .._validate import check_arm

from ..dynamics import simulate
from ..kinematics import fk, link_frames
from ..plotting import ArmDrawing
from ..velocity import force_ellipse, jacobian, manipulability, velocity_ellipse
from . import figure_to_png, scrubber

__all__ = [
    "EllipseView",
    "ellipse_explorer",
    "ellipse_scrubber",
    "TorqueView",
    "torque_explorer",
    "torque_scrubber",
]

VELOCITY_COLOR = "tab:blue"
FORCE_COLOR = "tab:orange"


def _check_planar(arm):
    check_arm(arm)
    table = arm.dh_table()
    if not (np.allclose(table[:, 0], 0.0) and all(link.is_revolute for link in arm.links)):
        raise ValueError("these explorers draw planar arms: every alpha_{i-1} = 0 and every joint revolute")


def _reach(arm):
    r = float(np.abs(arm.dh_table()[:, 1]).sum())
    if arm.tool is not None:
        r += float(np.linalg.norm(arm.tool[:2, 3]))
    return max(r, 1e-9)


def _figure(figsize, ncols=1, width_ratios=None):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=96)
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, ncols, gridspec_kw={"width_ratios": width_ratios} if width_ratios else None)
    return fig, axes


def _ellipse_points(radii, axes, scale, cap):
    t = np.linspace(0.0, 2.0 * np.pi, 121)
    r = np.minimum(np.asarray(radii, float) * scale, cap)
    return (axes[:, :2] * r) @ np.vstack([np.cos(t), np.sin(t)])


class EllipseView:
    """A planar arm with its velocity ellipse (blue) and force ellipse (orange) at the tip.

    ``v_scale`` (s) turns tip velocities (m/s) into lengths (m); ``f_scale``
    (m/N) does the same for forces.  By default both are chosen from the arm's
    reach.  A force radius that would leave the picture (near a singularity)
    is cut off at the edge, and the title says so.
    """

    def __init__(self, arm, q0=None, v_scale=None, f_scale=None, figsize=(5.6, 5.2)):
        _check_planar(arm)
        self.arm = arm
        self.q = np.zeros(arm.n) if q0 is None else np.asarray(q0, dtype=float)
        reach = _reach(arm)
        self.reach = reach
        # Typical singular values of a planar arm's J are of the order of its reach (m/rad).
        self.v_scale = 0.3 if v_scale is None else float(v_scale)
        self.f_scale = 0.12 * reach * reach if f_scale is None else float(f_scale)
        self.fig, ax = _figure(figsize)
        self.ax = ax
        lim = 1.45 * reach
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        t = np.linspace(0, 2 * np.pi, 200)
        ax.plot(reach * np.cos(t), reach * np.sin(t), color="0.8", lw=1, zorder=0)
        self.drawing = ArmDrawing(ax, arm, self.q, frames=None)
        (self.v_line,) = ax.plot([], [], color=VELOCITY_COLOR, lw=2.2, label="velocity ellipse: J qd, |qd| = 1")
        (self.f_line,) = ax.plot([], [], color=FORCE_COLOR, lw=2.2, ls="--", label="force ellipse: |Jᵀ F| = 1")
        (self.v_axes,) = ax.plot([], [], color=VELOCITY_COLOR, lw=1, alpha=0.7)
        (self.f_axes,) = ax.plot([], [], color=FORCE_COLOR, lw=1, alpha=0.7)
        ax.legend(loc="lower left", fontsize=9, framealpha=0.9)
        self.title = ax.set_title("line one\nline two", fontsize=11)
        self.fig.tight_layout()
        self.update(self.q)

    def update(self, q):
        """Redraw for joint angles ``q`` (radians); returns the manipulability sqrt(det J J^T) of the x-y rows."""
        self.q = np.asarray(q, dtype=float)
        self.drawing.update(self.q)
        tip = fk(self.arm, self.q)[:2, 3]
        J = jacobian(self.arm, self.q)[:2]
        w = manipulability(J)
        cap = 1.4 * self.reach
        rv, U = velocity_ellipse(J)
        rf, _ = force_ellipse(J)
        pv = _ellipse_points(rv, U, self.v_scale, cap)
        pf = _ellipse_points(rf, U, self.f_scale, cap)
        self.v_line.set_data(tip[0] + pv[0], tip[1] + pv[1])
        self.f_line.set_data(tip[0] + pf[0], tip[1] + pf[1])
        seg = lambda r, s: np.concatenate([[tip + min(r[k] * s, cap) * U[:2, k], tip - min(r[k] * s, cap) * U[:2, k], [np.nan, np.nan]] for k in range(2)])  # noqa: E731
        va, fa = seg(rv, self.v_scale), seg(rf, self.f_scale)
        self.v_axes.set_data(va[:, 0], va[:, 1])
        self.f_axes.set_data(fa[:, 0], fa[:, 1])
        angles = ", ".join(f"θ{i + 1} = {np.degrees(v):.0f}°" for i, v in enumerate(self.q))
        if not np.isfinite(rf[-1]):
            note = "singular: no tip velocity along the arm, and unbounded force"
        elif rf[-1] * self.f_scale > cap:
            note = "near a singularity: the force ellipse runs off the picture"
        else:
            note = f"velocity radii {rv[0]:.2f}, {rv[-1]:.2f} m/s; force radii {rf[0]:.2f}, {rf[-1]:.2f} N"
        self.title.set_text(f"{angles}, manipulability {w:.3f}\n{note}")
        return w

    def png(self, dpi=80):
        return figure_to_png(self.fig, dpi)


def _angle_sliders(arm, q0, on_change):
    import ipywidgets as w

    sliders = []
    for i in range(arm.n):
        s = w.FloatSlider(value=float(np.degrees(q0[i])), min=-180.0, max=180.0, step=1.0, description=f"θ{i + 1} (deg)")
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    return sliders


def ellipse_explorer(arm, q0=None, **view_options):
    """Live: one slider per joint angle; the arm, its velocity and force ellipses and the manipulability.

    Needs a running kernel; :func:`ellipse_scrubber` is the kernel-free counterpart.
    """
    import ipywidgets as w

    view = EllipseView(arm, q0, **view_options)
    image = w.Image(value=view.png(), format="png")
    sliders = []

    def on_change(_):
        view.update(np.radians([s.value for s in sliders]))
        image.value = view.png()

    sliders.extend(_angle_sliders(arm, view.q, on_change))
    return w.HBox([image, w.VBox(sliders)])


def ellipse_scrubber(arm, q0, joint, values_deg, alt, **view_options):
    """Kernel-free: scrub joint ``joint`` (0-based) over ``values_deg`` with the other joints at ``q0``."""
    view = EllipseView(arm, q0, **view_options)
    q0 = np.asarray(q0, dtype=float)

    def update(v):
        q = q0.copy()
        q[joint] = np.radians(v)
        view.update(q)

    return scrubber(view.fig, update, list(values_deg), f"θ{joint + 1} (deg)", fmt="{:.0f}", alt=alt)


class TorqueView:
    """A planar arm driven by constant joint torques, simulated from rest at ``q0`` under ``gravity``.

    Left: the arm every ``strobe`` seconds (lighter is earlier), the final pose
    dark, and the tip's path.  Right: the joint angles against time.
    """

    def __init__(self, arm, q0, duration=2.0, dt=0.01, gravity=(0.0, -9.81, 0.0), strobe=0.1, figsize=(9.6, 4.4)):
        from matplotlib.collections import LineCollection

        _check_planar(arm)
        self.arm, self.q0 = arm, np.asarray(q0, dtype=float)
        self.duration, self.dt, self.gravity = float(duration), float(dt), tuple(gravity)
        self.every = max(1, int(round(strobe / dt)))
        self.fig, (self.ax, self.ax_q) = _figure(figsize, 2, width_ratios=[1.0, 1.15])
        reach = _reach(arm)
        lim = 1.15 * reach
        ax = self.ax
        ax.set_xlim(-lim, lim)
        ax.set_ylim(-lim, lim)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.annotate("", xy=(0.9 * lim, -0.55 * lim), xytext=(0.9 * lim, -0.25 * lim), arrowprops=dict(arrowstyle="->", color="0.4"))
        ax.text(0.84 * lim, -0.4 * lim, "g", ha="right", va="center", color="0.4")
        self.strobe = LineCollection([], colors="0.5", linewidths=2)
        ax.add_collection(self.strobe)
        (self.path,) = ax.plot([], [], color="tab:purple", lw=1.2, label="tip path")
        self.drawing = ArmDrawing(ax, arm, self.q0, frames=None)
        ax.legend(loc="upper left", fontsize=9)
        self.title = ax.set_title(" ", fontsize=11)
        axq = self.ax_q
        axq.set_xlim(0.0, self.duration)
        axq.set_xlabel("t (s)")
        axq.set_ylabel("joint angle (deg)")
        self.q_lines = [axq.plot([], [], lw=2, label=f"θ{i + 1}")[0] for i in range(arm.n)]
        axq.legend(loc="upper left", fontsize=9)
        self.fig.tight_layout()

    def update(self, tau):
        """Simulate with constant torques ``tau`` (N m) and redraw; returns the :class:`~robolib.dynamics.Simulation`."""
        tau = np.asarray(tau, dtype=float)
        sim = simulate(self.arm, tau, self.q0, np.zeros(self.arm.n), self.dt, self.duration, "rk4", self.gravity, progress=False)
        snaps = sim.q[:: self.every]
        Ts = link_frames(self.arm, snaps)
        pts = np.concatenate([np.zeros((len(snaps), 1, 2)), Ts[:, :, :2, 3]], axis=1)
        shades = np.linspace(0.85, 0.45, len(snaps))
        self.strobe.set_segments(list(pts))
        self.strobe.set_color([(s, s, s) for s in shades])
        tips = link_frames(self.arm, sim.q[::2])[:, -1, :2, 3]
        self.path.set_data(tips[:, 0], tips[:, 1])
        self.drawing.update(sim.q[-1])
        deg = np.degrees(sim.q)
        for i, line in enumerate(self.q_lines):
            line.set_data(sim.t, deg[:, i])
        lo, hi = float(deg.min()), float(deg.max())
        pad = max(10.0, 0.08 * (hi - lo))
        self.ax_q.set_ylim(lo - pad, hi + pad)
        self.title.set_text(", ".join(f"τ{i + 1} = {t:.1f} N m" for i, t in enumerate(tau)))
        return sim

    def png(self, dpi=80):
        return figure_to_png(self.fig, dpi)


def torque_explorer(arm, q0, tau_max=40.0, **view_options):
    """Live: one slider per joint torque (N m, constant in time); the simulated motion is redrawn on each move.

    Needs a running kernel; :func:`torque_scrubber` is the kernel-free counterpart.
    """
    import ipywidgets as w

    view = TorqueView(arm, q0, **view_options)
    sliders = []

    def on_change(_):
        view.update([s.value for s in sliders])
        image.value = view.png()

    for i in range(arm.n):
        s = w.FloatSlider(value=0.0, min=-tau_max, max=tau_max, step=0.5, description=f"τ{i + 1} (N m)", continuous_update=False)
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    view.update(np.zeros(arm.n))
    image = w.Image(value=view.png(), format="png")
    return w.VBox([image, w.HBox(sliders)])


def torque_scrubber(arm, q0, joint, values, tau, alt, **view_options):
    """Kernel-free: scrub joint ``joint``'s torque (0-based) over ``values`` (N m), the others fixed at ``tau``."""
    view = TorqueView(arm, q0, **view_options)
    tau = np.asarray(tau, dtype=float)

    def update(v):
        t = tau.copy()
        t[joint] = v
        view.update(t)

    return scrubber(view.fig, update, list(values), f"τ{joint + 1} (N m)", fmt="{:.1f}", alt=alt)
