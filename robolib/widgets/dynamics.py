"""Explorers for Chapters 5 and 6: the manipulability and force ellipses, and a torque-driven arm.

* :func:`ellipse_explorer` (live) and :func:`ellipse_web` (computed in the
  HTML book's page): a planar arm with its **velocity ellipse**, the tip
  velocities J qd that unit joint rates |qd| = 1 can produce, and its
  **force ellipse**, the tip forces F that unit joint torques |J^T F| = 1
  can hold.  The two share their axes, with reciprocal lengths.
* :func:`torque_explorer` (live) and :func:`torque_web` (computed in the
  HTML book's page, which ports the Newton-Euler forward dynamics and the
  RK4 steps): constant joint torques drive a simulation (RK4,
  :func:`robolib.dynamics.simulate`) of a planar arm under gravity (2 s at
  10 ms steps by default); the figure shows the arm every 0.1 s and the
  joint angles against time.

Each view draws into a plain matplotlib ``Figure`` on the Agg canvas; the
live explorers show it as a PNG in an ``ipywidgets.Image``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_vector, check_arm

from ..dynamics import Simulation, simulate
from ..kinematics import SerialArm, fk, link_frames
from ..plotting import ArmDrawing
from ..velocity import force_ellipse, jacobian, manipulability, velocity_ellipse
from . import FigureView

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = [
    "EllipseView",
    "ellipse_explorer",
    "ellipse_web",
    "TorqueView",
    "torque_explorer",
    "torque_web",
]

#: Colour of the velocity ellipse and its axes.
VELOCITY_COLOR = "tab:blue"
#: Colour of the force ellipse and its axes.
FORCE_COLOR = "tab:orange"


def _check_planar(arm):
    check_arm(arm)
    table = arm.dh_table()
    if not (np.allclose(table[:, 0], 0.0, rtol=0) and all(link.is_revolute for link in arm.links)):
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


class EllipseView(FigureView):
    """A planar arm with its velocity ellipse (blue) and force ellipse (orange) at the tip.

    ``v_scale`` (s) turns tip velocities (m/s) into lengths (m); ``f_scale``
    (m/N) does the same for forces.  By default both are chosen from the arm's
    reach.  A force radius that would leave the picture (near a singularity)
    is cut off at the edge, and the title says so.

    The velocity ellipse is {J qd : |qd| = 1}, with radii the singular values
    of the x-y rows of J; the force ellipse is {F : |J^T F| = 1}, with the
    same axes and the reciprocal radii.

    Parameters
    ----------
    arm : SerialArm
        A planar arm: every alpha_{i-1} = 0 and every joint revolute.
    q0 : array_like, optional
        The first joint angles in rad, shape (n,); default zeros.
    v_scale : float, optional
        Drawn length per tip speed, in s (m per m/s); default 0.3.
    f_scale : float, optional
        Drawn length per tip force, in m/N; default 0.12 reach^2.
    figsize : tuple of float, optional
        (width, height) in inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot (nothing to close).
    ax : matplotlib.axes.Axes
    q : numpy.ndarray
        The joint angles last drawn, rad.
    reach : float
        The sum of the link lengths (and tool offset), in m.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm``.
    ValueError
        If the arm is not planar with revolute joints.

    Examples
    --------
    For two unit links the manipulability is l1 l2 |sin theta2|, 1 with the elbow at 90 degrees:

    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> view = EllipseView(planar_2link(1.0, 1.0), [0.0, np.pi / 2], figsize=(2.5, 2.5))
    >>> print(view.title.get_text())
    θ1 = 0°, θ2 = 90°, manipulability 1.000
    velocity radii 1.62, 0.62 m/s; force radii 0.62, 1.62 N
    """

    def __init__(
        self,
        arm: SerialArm,
        q0: ArrayLike | None = None,
        v_scale: float | None = None,
        f_scale: float | None = None,
        figsize: tuple[float, float] = (5.6, 5.2),
    ):
        _check_planar(arm)
        self.arm = arm
        self.q = np.zeros(arm.n) if q0 is None else as_vector(q0, arm.n, "q0")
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

    def update(self, q: ArrayLike) -> float:
        """Redraw for joint angles ``q`` (radians); returns the manipulability sqrt(det J J^T) of the x-y rows.

        Parameters
        ----------
        q : array_like
            Joint angles in rad, shape (n,).

        Returns
        -------
        float
            The manipulability, in m^2 for two joints (0 at a singularity).

        Raises
        ------
        TypeError, ValueError
            For a ``q`` that :func:`robolib.kinematics.fk` refuses.

        Examples
        --------
        Stretched out, the arm is singular: no tip velocity along it, and an unbounded force.

        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> view = EllipseView(planar_2link(1.0, 1.0), figsize=(2.5, 2.5))
        >>> view.update([0.0, 0.0]), view.title.get_text().splitlines()[1]
        (0.0, 'singular: no tip velocity along the arm, and unbounded force')
        >>> round(view.update([0.3, np.pi / 6]), 4)  # l1 l2 sin(30 deg)
        0.5
        """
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
        seg = lambda r, s: np.concatenate(  # noqa: E731
            [
                [tip + min(r[k] * s, cap) * U[:2, k], tip - min(r[k] * s, cap) * U[:2, k], [np.nan, np.nan]]
                for k in range(2)
            ]
        )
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

def _angle_sliders(arm, q0, on_change):
    import ipywidgets as w

    sliders = []
    for i in range(arm.n):
        s = w.FloatSlider(
            value=float(np.degrees(q0[i])), min=-180.0, max=180.0, step=1.0, description=f"θ{i + 1} (deg)"
        )
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    return sliders


def ellipse_explorer(arm: SerialArm, q0: ArrayLike | None = None, **view_options) -> ipywidgets.HBox:
    """Live: one slider per joint angle; the arm, its velocity and force ellipses and the manipulability.

    Needs a running kernel; :func:`ellipse_web` is the kernel-free counterpart.

    Parameters
    ----------
    arm : SerialArm
        A planar arm with revolute joints.
    q0 : array_like, optional
        The first joint angles in rad, shape (n,).
    **view_options
        Passed to :class:`EllipseView` (``v_scale``, ``f_scale``, ``figsize``).

    Returns
    -------
    ipywidgets.HBox
        ``[Image, VBox(sliders)]``, one slider per joint in degrees, -180 to 180.

    Raises
    ------
    TypeError, ValueError
        As :class:`EllipseView`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> box = ellipse_explorer(planar_2link(1.0, 1.0), [0.0, np.pi / 2], figsize=(2.5, 2.5))
    >>> image, sliders = box.children[0], box.children[1].children
    >>> [(s.description, s.min, s.max, s.value) for s in sliders]
    [('θ1 (deg)', -180.0, 180.0, 0.0), ('θ2 (deg)', -180.0, 180.0, 90.0)]
    >>> before = image.value
    >>> sliders[1].value = 45.0
    >>> image.value != before
    True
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


class TorqueView(FigureView):
    """A planar arm driven by constant joint torques, simulated from rest at ``q0`` under ``gravity``.

    Left: the arm every ``strobe`` seconds (lighter is earlier), the final pose
    dark, and the tip's path.  Right: the joint angles against time.  The
    motion is :func:`robolib.dynamics.simulate`: the forward dynamics
    (Craig eq. 6.115) stepped with RK4.

    Parameters
    ----------
    arm : SerialArm
        A planar arm with revolute joints and masses.
    q0 : array_like
        The starting joint angles in rad, shape (n,); the arm starts at rest.
    duration : float, optional
        Simulated time in s.
    dt : float, optional
        Time step in s.
    gravity : array_like, optional
        Gravity in the base frame, m/s^2, shape (3,); the notes' planar arms hang along -y.
    strobe : float, optional
        Time between drawn poses, in s.
    figsize : tuple of float, optional
        (width, height) in inches.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm``.
    ValueError
        If the arm is not planar with revolute joints.

    Examples
    --------
    The torques that hold the two-link arm (unit point masses at the ends of
    unit links) level against gravity are G = ((m1 + m2) g l1 + m2 g l2, m2 g l2)
    = (3 g, g): with them it does not move.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> view = TorqueView(planar_2link(1.0, 1.0), [0.0, 0.0], duration=0.2, figsize=(3, 2))
    >>> sim = view.update([3 * 9.81, 9.81])
    >>> sim.q.shape, bool(np.allclose(sim.q, 0.0, atol=1e-9, rtol=0)), view.title.get_text()
    ((21, 2), True, 'τ1 = 29.4 N m, τ2 = 9.8 N m')
    >>> len(view.strobe.get_segments())  # poses at t = 0, 0.1, 0.2 s
    3
    """

    def __init__(
        self,
        arm: SerialArm,
        q0: ArrayLike,
        duration: float = 2.0,
        dt: float = 0.01,
        gravity: ArrayLike = (0.0, -9.81, 0.0),
        strobe: float = 0.1,
        figsize: tuple[float, float] = (9.6, 4.4),
    ):
        from matplotlib.collections import LineCollection

        _check_planar(arm)
        self.arm, self.q0 = arm, as_vector(q0, arm.n, "q0")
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
        ax.annotate(
            "",
            xy=(0.9 * lim, -0.55 * lim),
            xytext=(0.9 * lim, -0.25 * lim),
            arrowprops=dict(arrowstyle="->", color="0.4"),
        )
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

    def update(self, tau: ArrayLike) -> Simulation:
        """Simulate with constant torques ``tau`` (N m) and redraw; returns the :class:`~robolib.dynamics.Simulation`.

        Parameters
        ----------
        tau : array_like
            Joint torques in N m, shape (n,), constant over the run.

        Returns
        -------
        robolib.dynamics.Simulation
            Times ``t`` (s) and joint angles ``q`` (rad) and rates of the run.

        Raises
        ------
        TypeError, ValueError
            For a ``tau`` that :func:`robolib.dynamics.simulate` refuses.

        Examples
        --------
        With no torque the arm falls: the shoulder angle goes negative.

        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> view = TorqueView(planar_2link(1.0, 1.0), [0.0, 0.0], duration=0.2, figsize=(3, 2))
        >>> bool(view.update([0.0, 0.0]).q[-1, 0] < 0)
        True
        """
        tau = np.asarray(tau, dtype=float)
        sim = simulate(
            self.arm, tau, self.q0, np.zeros(self.arm.n), self.dt, self.duration, "rk4", self.gravity, progress=False
        )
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

def torque_explorer(arm: SerialArm, q0: ArrayLike, tau_max: float = 40.0, **view_options) -> ipywidgets.VBox:
    """Live: one slider per joint torque (N m, constant in time); the simulated motion is redrawn on each move.

    Needs a running kernel; :func:`torque_web` is the kernel-free counterpart.
    The sliders update on release (``continuous_update=False``), since each
    move runs a simulation.

    Parameters
    ----------
    arm : SerialArm
        A planar arm with revolute joints and masses.
    q0 : array_like
        The starting joint angles in rad, shape (n,).
    tau_max : float, optional
        Each slider runs from -tau_max to tau_max, in N m.
    **view_options
        Passed to :class:`TorqueView` (``duration``, ``dt``, ``gravity``, ``strobe``, ``figsize``).

    Returns
    -------
    ipywidgets.VBox
        ``[Image, HBox(sliders)]``.

    Raises
    ------
    TypeError, ValueError
        As :class:`TorqueView`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> box = torque_explorer(planar_2link(1.0, 1.0), [0.0, 0.0], tau_max=20.0, duration=0.1, figsize=(3, 2))
    >>> [(s.description, s.min, s.max) for s in box.children[1].children]
    [('τ1 (N m)', -20.0, 20.0), ('τ2 (N m)', -20.0, 20.0)]
    """
    import ipywidgets as w

    view = TorqueView(arm, q0, **view_options)
    sliders = []

    def on_change(_):
        view.update([s.value for s in sliders])
        image.value = view.png()

    for i in range(arm.n):
        s = w.FloatSlider(
            value=0.0, min=-tau_max, max=tau_max, step=0.5, description=f"τ{i + 1} (N m)", continuous_update=False
        )
        s.style.description_width = "70px"
        s.observe(on_change, names="value")
        sliders.append(s)
    view.update(np.zeros(arm.n))
    image = w.Image(value=view.png(), format="png")
    return w.VBox([image, w.HBox(sliders)])


def torque_web(
    arm: SerialArm,
    q0: ArrayLike,
    tau: ArrayLike | None = None,
    tau_max: float = 50.0,
    duration: float = 2.0,
    dt: float = 0.01,
    gravity: ArrayLike = (0.0, -9.81, 0.0),
    strobe: float = 0.1,
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free torque-driven simulation that computes in the page: a slider per joint torque, and a time.

    The HTML book's counterpart of :func:`torque_explorer`.  The page gets the
    arm's DH table and mass properties as JSON and runs its own port of
    :func:`robolib.dynamics.simulate`: Newton-Euler (Craig eq. 6.45-6.53) for
    V + G, the mass matrix column by column, the forward dynamics qdd =
    M^-1 (tau - V - G) (eq. 6.115), and RK4 steps of ``dt`` from rest at
    ``q0``, as :mod:`robolib.integrate` takes them, on every move.  It draws
    the arm every ``strobe`` seconds and at the time t of its slider, the
    tip's path and the joint angles against time, and prints the angles and
    rates at t and at the end.

    Each torque slider moves in steps of 0.5 N m from -``tau_max`` to
    ``tau_max``, with the holding torque G_i(q0) as one more stop, so that the
    torques that keep the arm still are exactly on the sliders.

    Parameters
    ----------
    arm : SerialArm
        A planar arm with revolute joints and masses.
    q0 : array_like
        The starting joint angles, rad, shape (n,); the arm starts at rest.
    tau : array_like, optional
        The starting torques, N m, shape (n,) (each the nearest stop of its
        slider); default the holding torques G(q0).
    tau_max : float, optional
        The torque sliders' ends, N m.
    duration : float, optional
        Simulated time, s, a whole number of steps ``dt``.
    dt : float, optional
        The RK4 step, s.
    gravity : array_like, optional
        Gravity in the base frame, m/s^2, shape (3,).
    strobe : float, optional
        Time between the drawn poses, s.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"torque"``, with the PNG still of :class:`TorqueView` at the starting torques.

    Raises
    ------
    TypeError
        If ``arm`` is not a ``SerialArm`` or an argument is not numeric.
    ValueError
        If the arm is not planar with revolute joints, a shape is wrong,
        ``duration`` is not a whole number of steps, or a torque lies beyond
        ``tau_max``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> e = torque_web(planar_2link(1.0, 1.0), [0.0, 0.0], tau=[20.0, 9.81], duration=0.5)
    >>> [(s["label"], s["values"][s["value"]]) for s in e.data["sliders"][:2]], e.data["steps"]
    ([('τ1 (N m)', 20.0), ('τ2 (N m)', 9.81)], 50)
    >>> [round(g, 2) for g in e.data["G"]], e.data["sliders"][2]["label"]
    ([29.43, 9.81], 'time t (s)')
    """
    from .._validate import as_nonnegative, as_positive, whole_steps
    from ..dynamics import gravity_terms
    from .web import arm_dynamics_data, setting_text, slider, table_slider, web_explorer

    _check_planar(arm)
    q0 = as_vector(q0, arm.n, "q0")
    g = as_vector(gravity, 3, "gravity")
    dt, duration = as_positive(dt, "dt"), as_positive(duration, "duration")
    tau_max, strobe = as_positive(tau_max, "tau_max"), as_nonnegative(strobe, "strobe")
    steps = whole_steps(duration, dt)
    G = gravity_terms(arm, q0, g)
    tau = G if tau is None else as_vector(tau, arm.n, "tau")
    if np.any(np.abs(tau) > tau_max) or np.any(np.abs(G) > tau_max):
        raise ValueError(f"the torques and the holding torques G(q0) = {G.round(4).tolist()} must lie within "
                         f"±tau_max = {tau_max:g} N m, got tau = {tau.tolist()}")
    grid = np.round(np.arange(-tau_max, tau_max + 0.25, 0.5), 9)
    sliders = [table_slider(f"tau{i + 1}", f"τ{i + 1} (N m)", sorted(set(grid.tolist()) | {float(G[i])}), tau[i],
                            "newton metres", 2) for i in range(arm.n)]
    tau = np.array([s["values"][s["value"]] for s in sliders])
    sliders.append(slider("t", "time t (s)", 0.0, steps * dt, dt, steps * dt, "seconds", 2))
    view = TorqueView(arm, q0, duration=duration, dt=dt, gravity=tuple(g), strobe=strobe, figsize=(8.8, 4.0))
    view.update(tau)
    data = {
        "arm": arm_dynamics_data(arm), "q0": q0, "gravity": g, "dt": dt, "steps": steps, "method": "rk4",
        "every": view.every, "reach": _reach(arm), "G": G, "sliders": sliders,
        "labelArm": (
            "The arm at rest at the start, every tenth of a second after it and at the time t, with the tip's path"
        ),
        "labelAngles": "The joint angles against time, with the time t marked",
    }
    title = title or "A torque-driven arm, simulated in the page"
    caption = caption or (
        f"The {arm.n}-link planar arm starts at rest at joint angles "
        + ", ".join(f"{np.degrees(q):g}" for q in q0)
        + " degrees, under gravity, driven by constant joint torques that the sliders set (newton metres); the "
        f"holding torques G = ({', '.join(f'{x:.2f}' for x in G)}) N m are stops on the sliders. The page simulates "
        f"{duration:g} s of its motion with the forward dynamics of Craig eq. 6.115 (Newton-Euler and the mass "
        f"matrix) in RK4 steps of {dt * 1000:g} ms, as robolib.dynamics.simulate does, on every move. Left, the arm "
        f"every {view.every * dt:g} s (lighter is earlier), at the time t that a third slider sets (dark) and the "
        "tip's path; right, the joint angles against time with t marked. Below, each joint's angle and rate at t, "
        "where the tip is, and the angles at the end."
    )
    return web_explorer("torque", data, title, caption, view.fig, setting_text(sliders[:-1]))


def ellipse_web(
    arm: SerialArm,
    q0: ArrayLike | None = None,
    v_scale: float | None = None,
    f_scale: float | None = None,
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free manipulability and force ellipses, computed in the page: joint sliders, both ellipses live.

    The HTML book's counterpart of :func:`ellipse_explorer`.  The page runs its
    own port of :func:`robolib.kinematics.fk`, the linear rows of
    :func:`robolib.velocity.jacobian` and their singular values (a 2 x n
    singular value decomposition in closed form) on every move: the velocity
    ellipse {J qd : |qd| = 1}, the force ellipse {F : |J^T F| = 1}, the
    manipulability, sigma_max and sigma_min (the distance, in the matrix norm,
    from J to the nearest singular matrix) and, for a two-link arm, how far
    theta2 is from the nearest singular pose.

    Parameters
    ----------
    arm : SerialArm
        A planar arm: every alpha_{i-1} = 0 and every joint revolute.
    q0 : array_like, optional
        The starting joint angles in rad, shape (n,); default zeros.
    v_scale, f_scale : float, optional
        Drawn length per tip speed (s) and per tip force (m/N), as :class:`EllipseView`.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"ellipse"``, one slider per joint in degrees from -180 to 180.

    Raises
    ------
    TypeError, ValueError
        As :class:`EllipseView`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> e = ellipse_web(planar_2link(1.0, 0.6), np.radians([30, 60]))
    >>> [(s["label"], s["value"]) for s in e.data["sliders"]], e.data["reach"]
    ([('θ1 (deg)', 30.0), ('θ2 (deg)', 60.0)], 1.6)
    """
    from .web import arm_data, setting_text, slider, web_explorer

    view = EllipseView(arm, q0, v_scale=v_scale, f_scale=f_scale, figsize=(5.0, 4.7))
    sliders = [slider(f"q{i + 1}", f"θ{i + 1} (deg)", -180.0, 180.0, 1.0, float(np.degrees(q)), "degrees")
               for i, q in enumerate(view.q)]
    view.update(np.radians([s["value"] for s in sliders]))
    data = {
        "arm": arm_data(arm), "sliders": sliders, "reach": view.reach, "vScale": view.v_scale, "fScale": view.f_scale,
        "label": "The planar arm with its velocity ellipse (solid) and force ellipse (dashed) drawn at the tip",
    }
    title = title or "Manipulability and force ellipses, computed in the page"
    caption = caption or (
        "One slider per joint angle, in degrees. The drawing shows the arm with two ellipses at its tip: the "
        "velocity ellipse (blue, solid), the tip velocities that joint rates of unit size can produce, and the force "
        "ellipse (orange, dashed), the tip forces that joint torques of unit size can hold; their axes are drawn "
        "too. Beside it, the manipulability, the largest and smallest singular values of the Jacobian "
        "(sigma_min is how far J is from the nearest singular matrix), the radii of both ellipses and how far "
        "the arm is from a singular pose, all computed in the page (Craig eq. 5.66-5.69 and 5.96)."
    )
    return web_explorer("ellipse", data, title, caption, view.fig, setting_text(sliders))
