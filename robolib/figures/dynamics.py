"""Drawings for Chapter 6: the two problems of dynamics, the notes' steel links, and the forces on them.

* :func:`draw_two_problems`: inverse dynamics (Newton-Euler, 6.45-6.53) and
  forward dynamics with integration (6.115, 6.117) as two rows of boxes.
* :func:`draw_cylinder_links`: a planar arm with each link drawn as the
  solid cylinder it is, to scale, and its centre of mass marked.
* :func:`draw_link_forces`: a planar arm with the inertial force F_i at each
  centre of mass and the joint force f_i at each joint (6.49, 6.51), turned
  into the base frame, and the load the hand exerts.

The free-body diagram of one link is :func:`robolib.figures.statics.draw_link_free_body`.
Each function draws on 2D axes it is given and returns the artists by name,
so that tests can check what was drawn without looking at pixels.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_positive, as_vector, check_arm
from ..kinematics import SerialArm, link_frames
from ..plotting import draw_arm

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..dynamics import NewtonEulerTrace

__all__ = ["draw_two_problems", "draw_cylinder_links", "draw_link_forces"]

_BLUE_BOX = dict(boxstyle="round,pad=0.4", fc="#eef3fb", ec="tab:blue")
_ORANGE_BOX = dict(boxstyle="round,pad=0.4", fc="#fdf0e6", ec="tab:orange")


def _arrow(ax, tail, head, color="k", lw=1.8, style="-|>", ls="-"):
    return ax.annotate(
        "", xy=tuple(head), xytext=tuple(tail), annotation_clip=False,
        arrowprops=dict(arrowstyle=style, color=color, lw=lw, linestyle=ls),
    )


def draw_two_problems(ax: Axes) -> dict:
    """Draw the two problems of dynamics: inverse (top row) and forward (bottom row).

    Top: theta, theta-dot, theta-ddot into Newton-Euler (6.45-6.53), torques
    out.  Bottom: torques into forward dynamics (6.115), then an integrator
    (6.117), the motion out.  Inverse-dynamics boxes are blue, forward ones
    orange and dashed-edged, so the rows differ without colour too.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the drawing uses the unit square and turns the axes off.

    Returns
    -------
    dict
        ``"inverse"``: the Newton-Euler box; ``"forward"``, ``"integrate"``:
        the two boxes of the bottom row; ``"arrows"``: the five arrows.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> drawn = draw_two_problems(plt.subplots()[1])
    >>> len(drawn["arrows"]), "6.115" in drawn["forward"].get_text()
    (5, True)
    >>> plt.close("all")
    """
    ax.set_axis_off()
    orange = dict(_ORANGE_BOX, ls="--")
    ax.text(0.02, 0.75, "θ, θ̇, θ̈", fontsize=13, va="center")
    inverse = ax.text(0.33, 0.75, "inverse dynamics\nNewton–Euler (6.45–6.53)", ha="center", va="center",
                      bbox=_BLUE_BOX, fontsize=11)
    ax.text(0.62, 0.75, "τ", fontsize=14, va="center")
    ax.text(0.02, 0.2, "τ", fontsize=14, va="center")
    forward = ax.text(0.30, 0.2, "forward dynamics\nθ̈ = M⁻¹(τ − V − G)  (6.115)", ha="center", va="center",
                      bbox=orange, fontsize=11)
    integrate = ax.text(0.66, 0.2, "integrate (6.117)", ha="center", va="center", bbox=orange, fontsize=11)
    ax.text(0.86, 0.2, "θ(t), θ̇(t)", fontsize=13, va="center")
    spans = (((0.13, 0.75), (0.2, 0.75)), ((0.46, 0.75), (0.6, 0.75)), ((0.06, 0.2), (0.15, 0.2)),
             ((0.46, 0.2), (0.56, 0.2)), ((0.76, 0.2), (0.84, 0.2)))
    arrows = [_arrow(ax, tail, head) for tail, head in spans]
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    return {"inverse": inverse, "forward": forward, "integrate": integrate, "arrows": arrows}


def draw_cylinder_links(ax: Axes, arm: SerialArm, q: ArrayLike, radius: float, frames: bool = True) -> dict:
    """Draw a planar arm with each link as a cylinder of ``radius`` around it, to scale, and its centre of mass.

    Link i is drawn from the origin of {i} along its x axis for the link's
    length (the next link's ``a``, or the tool's offset for the last link),
    as a grey rectangle 2 ``radius`` wide; its centre of mass
    (``arm.links[i].com``) is a red dot.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes (the x-y plane).
    arm : robolib.kinematics.SerialArm
        A planar arm whose links lie along their x axes.
    q : array_like, shape (n,)
        Joint angles, rad.
    radius : float
        The cylinders' radius, m, > 0.
    frames : bool, optional
        Draw the link frames too (:func:`robolib.plotting.draw_arm`).

    Returns
    -------
    dict
        ``"bodies"``: the filled rectangles, one per link (the last link only if the arm has a tool
        frame at its end); ``"com"``: the n centre-of-mass markers.

    Raises
    ------
    ValueError
        If ``radius`` is not positive, or ``q`` is not of shape (n,).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import planar_3link
    >>> arm = planar_3link(0.3, 0.25, 0.2, com=[(0.15, 0, 0), (0.125, 0, 0), (0.1, 0, 0)])
    >>> drawn = draw_cylinder_links(plt.subplots()[1], arm, [0.5, 1.4, 0.0], 0.02)
    >>> len(drawn["bodies"]), [round(float(x), 3) for x in drawn["com"][0].get_xydata()[0]]
    (3, [0.132, 0.072])
    >>> plt.close("all")
    """
    check_arm(arm)
    radius = as_positive(radius, "radius")
    Ts = draw_arm(ax, arm, q, frames=frames, frame_length=0.07 if frames else None)
    ends = [T[:2, 3] for T in Ts[1:]]  # the next origin (the tool's for the last link, if there is a tool)
    bodies, coms = [], []
    for i, link in enumerate(arm.links):
        c, s = Ts[i][0, 0], Ts[i][1, 0]
        o = Ts[i][:2, 3]
        if i < len(ends):
            length = float(np.linalg.norm(ends[i] - o))
            axis, across = np.array([c, s]), np.array([-s, c]) * radius
            corners = np.array([o + across, o + length * axis + across, o + length * axis - across, o - across])
            bodies.append(ax.fill(corners[:, 0], corners[:, 1], color="tab:gray", alpha=0.35, lw=0)[0])
        com = o + Ts[i][:2, :2] @ np.asarray(link.com, dtype=float)[:2]
        coms.append(ax.plot(*com, "o", color="tab:red", ms=7, label="centre of mass" if i == 0 else None)[0])
    return {"bodies": bodies, "com": coms}


def draw_link_forces(
    ax: Axes,
    arm: SerialArm,
    q: ArrayLike,
    trace: NewtonEulerTrace,
    f_tip: ArrayLike | None = None,
    scale: float = 0.005,
) -> dict:
    """Draw a planar arm with F_i at each centre of mass, f_i at each joint, and the hand's load, in the base frame.

    ``trace`` is the :class:`robolib.dynamics.NewtonEulerTrace` of
    :func:`robolib.dynamics.newton_euler` at ``q``; each vector, given in its
    link's frame, is turned into {0} by ^0_iR.  F_i = m_i vdot_Ci (6.49) is
    red and dashed, f_i (6.51), the force link i-1 exerts on link i, blue and
    solid, and ``f_tip``, what the hand exerts on the world, purple and dotted.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes (the x-y plane).
    arm : robolib.kinematics.SerialArm
    q : array_like, shape (n,)
        Joint angles, rad.
    trace : robolib.dynamics.NewtonEulerTrace
        The trace of one state (arrays of shape (n, 3)).
    f_tip : array_like, shape (3,), optional
        The force the hand exerts, N, in the last frame; not drawn if None.
    scale : float, optional
        Metres of arrow per newton, > 0.

    Returns
    -------
    dict
        ``"F"`` and ``"f"``: the n arrows of each; ``"f_tip"``: the hand's arrow or None.

    Raises
    ------
    ValueError
        If ``scale`` is not positive, or ``trace`` does not have one row per link.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.dynamics import newton_euler
    >>> from robolib.models import planar_2link
    >>> arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    >>> _, tr = newton_euler(arm, [0, 0], [0, 0], [0, 0], gravity=(0, -9.81, 0), trace=True)
    >>> drawn = draw_link_forces(plt.subplots()[1], arm, [0, 0], tr, scale=0.02)
    >>> len(drawn["F"]), len(drawn["f"]), drawn["f_tip"] is None
    (2, 2, True)
    >>> plt.close("all")
    """
    check_arm(arm)
    scale = as_positive(scale, "scale")
    F_all, f_all = np.asarray(trace.F), np.asarray(trace.f)
    if F_all.shape != (arm.n, 3) or f_all.shape != (arm.n, 3):
        raise ValueError(
            f"trace must hold one state of a {arm.n}-link arm, arrays of shape ({arm.n}, 3), got {F_all.shape}"
        )
    Ts = link_frames(arm, q)
    draw_arm(ax, arm, q)
    drawn = {"F": [], "f": [], "f_tip": None}
    styles = {"F": ("tab:red", "--", "F_i = m_i v̇_Ci, the inertial force"),
              "f": ("tab:blue", "-", "f_i, exerted on link i through joint i")}
    for i, link in enumerate(arm.links):
        R0, o = Ts[i, :3, :3], Ts[i, :3, 3]
        com = o + R0 @ np.asarray(link.com, dtype=float)
        for key, start, vec in (("F", com, F_all[i]), ("f", o, f_all[i])):
            color, ls, label = styles[key]
            drawn[key].append(_arrow(ax, start[:2], (start + scale * (R0 @ vec))[:2], color, lw=2, ls=ls))
            if i == 0:
                ax.plot([], [], color=color, ls=ls, lw=2, label=label)
    if f_tip is not None:
        f_tip = as_vector(f_tip, 3, "f_tip")
        tip, R_tip = Ts[-1, :3, 3], Ts[-1, :3, :3]
        drawn["f_tip"] = _arrow(ax, tip[:2], (tip + scale * (R_tip @ f_tip))[:2], "tab:purple", lw=2, ls=":")
        ax.plot([], [], color="tab:purple", ls=":", lw=2, label="f_tip, the hand's push on the world")
    return drawn
