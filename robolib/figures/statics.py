"""Drawings for Chapters 5 and 6: the free-body diagram of one link, and sketches of planar arms.

* :func:`draw_link_free_body`: link i cut free from its neighbours, with the
  force and moment f_i, n_i that link i-1 exerts on it at joint i, the
  reaction -f_{i+1}, -n_{i+1} of link i+1 at joint i+1, the vector
  P_{i+1} between the two origins, the centre of mass C_i and the weight
  m_i g (Craig eq. 5.76-5.77, and 6.51-6.52 once the link moves).
* :func:`sketch_planar_arm`: a planar arm as the notes sketch it, with
  revolute joints as circles, prismatic joints as a sleeve along the
  sliding axis, each joint angle as an arc, and each link's length.

Both draw on 2D axes they are given and return the artists by name, so that
tests can check what was drawn without looking at pixels.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.patches import Arc, Circle, FancyArrowPatch, Polygon
from numpy.typing import ArrayLike

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..kinematics import SerialArm

__all__ = ["draw_link_free_body", "sketch_planar_arm"]


def _force(ax, tail, vec, color, style="-|>", lw=2.4):
    arrow = FancyArrowPatch(tuple(tail), tuple(np.asarray(tail) + vec), arrowstyle=style, mutation_scale=18,
                            color=color, lw=lw, zorder=4)
    ax.add_patch(arrow)
    return arrow


def _moment(ax, centre, radius, color, clockwise=False):
    """A curved arrow round ``centre``: a moment about the axis out of the page (anticlockwise positive)."""
    start, end = (np.radians(200), np.radians(-20)) if clockwise else (np.radians(-20), np.radians(200))
    a = np.asarray(centre) + radius * np.array([np.cos(start), np.sin(start)])
    b = np.asarray(centre) + radius * np.array([np.cos(end), np.sin(end)])
    arrow = FancyArrowPatch(tuple(a), tuple(b), connectionstyle=f"arc3,rad={-0.9 if clockwise else 0.9}",
                            arrowstyle="-|>", mutation_scale=16, color=color, lw=2.0, ls="--", zorder=4)
    ax.add_patch(arrow)
    return arrow


def draw_link_free_body(ax: Axes, gravity: bool = True, com: float = 0.45) -> dict:
    """Draw link i as a free body: the forces and moments on it at its two joints, its centre of mass and weight.

    The link runs from the origin of {i} (joint i) to the origin of {i+1}
    (joint i+1).  At joint i, link i-1 pushes on it with f_i and twists it
    with n_i (solid and dashed, blue); at joint i+1, link i+1 pushes back
    with -f_{i+1} and -n_{i+1} (orange), since f_{i+1}, n_{i+1} are what
    link i exerts on link i+1.  The vector P_{i+1} joins the two origins.
    Static balance is f_i - f_{i+1} = 0 and n_i - n_{i+1} - P_{i+1} x f_{i+1} = 0
    (Craig eq. 5.76-5.77); with ``gravity`` the weight m_i g acts at the
    centre of mass C_i as well, as in the dynamics of Chapter 6 (eq. 6.51-6.52).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes; the drawing fills about (-0.4, 2.6) x (-1.3, 1.6) and turns the axes off.
    gravity : bool, optional
        Draw the weight m_i g at the centre of mass (True) or leave the link massless (False,
        the statics of Chapter 5).
    com : float, optional
        Where the centre of mass lies along the link, as a fraction of its length, in (0, 1).

    Returns
    -------
    dict
        The artists by name: ``"link"``, ``"f_i"``, ``"n_i"``, ``"f_i+1"``, ``"n_i+1"``, ``"P_i+1"``,
        ``"com"`` and, with ``gravity``, ``"weight"``; and ``"labels"``, the list of label texts.

    Raises
    ------
    ValueError
        If ``com`` is not strictly between 0 and 1.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> drawn = draw_link_free_body(ax)
    >>> sorted(k for k in drawn if k != "labels")
    ['P_i+1', 'com', 'f_i', 'f_i+1', 'link', 'n_i', 'n_i+1', 'weight']
    >>> "$-f_{i+1}$" in [t.get_text() for t in drawn["labels"]]
    True
    >>> "weight" in draw_link_free_body(plt.subplots()[1], gravity=False)
    False
    >>> plt.close("all")
    """
    com = float(com)
    if not 0.0 < com < 1.0:
        raise ValueError(f"com must be a fraction of the link's length strictly between 0 and 1, got {com!r}")
    o_i, o_next = np.array([0.0, 0.0]), np.array([2.2, 0.9])
    axis = (o_next - o_i) / np.linalg.norm(o_next - o_i)
    normal = np.array([-axis[1], axis[0]])
    w = 0.16
    outline = [o_i + w * normal, o_next + w * normal, o_next - w * normal, o_i - w * normal]
    drawn = {"link": ax.add_patch(Polygon(outline, closed=True, facecolor="0.88", edgecolor="0.3", lw=1.5))}
    for o in (o_i, o_next):
        ax.add_patch(Circle(tuple(o), 0.09, facecolor="white", edgecolor="0.2", lw=1.5, zorder=3))
    labels = []

    def label(xy, text, color="k", **kw):
        labels.append(ax.text(*xy, text, color=color, fontsize=13, **kw))

    drawn["P_i+1"] = _force(ax, o_i + 0.0 * normal, o_next - o_i, "0.35", style="->", lw=1.2)
    label(o_i + 0.55 * (o_next - o_i) - 0.42 * normal, "${}^iP_{i+1}$", "0.3", ha="center")
    f_i = np.array([-0.55, 0.75])
    drawn["f_i"] = _force(ax, o_i - f_i, f_i, "tab:blue")
    label(o_i - 0.5 * f_i + [0.12, -0.05], "$f_i$", "tab:blue", ha="left")
    drawn["n_i"] = _moment(ax, o_i, 0.34, "tab:blue")
    label(o_i + [-0.5, 0.12], "$n_i$", "tab:blue", ha="right")
    drawn["f_i+1"] = _force(ax, o_next, -f_i, "tab:orange")
    label(o_next - f_i + [0.08, -0.05], "$-f_{i+1}$", "tab:orange", ha="left", va="top")
    drawn["n_i+1"] = _moment(ax, o_next, 0.34, "tab:orange", clockwise=True)
    label(o_next + [0.05, 0.42], "$-n_{i+1}$", "tab:orange", ha="left")
    c = o_i + com * (o_next - o_i)
    drawn["com"] = ax.plot(*c, marker="o", ms=11, mfc="white", mec="k", mew=1.8, ls="none", zorder=5)[0]
    ax.plot(*c, marker="+", ms=11, color="k", zorder=6)
    label(c + 0.2 * normal + [0.0, 0.05], "$C_i$", ha="right")
    if gravity:
        drawn["weight"] = _force(ax, c, np.array([0.0, -0.95]), "tab:green")
        label(c + [0.08, -0.8], "$m_i\\,g$", "tab:green", ha="left")
    label(o_i + [0.12, -0.3], "$\\{i\\}$", "0.2", ha="left")
    label(o_next + [0.14, -0.26], "$\\{i+1\\}$", "0.2", ha="left")
    drawn["labels"] = labels
    ax.set_xlim(-0.9, 3.2)
    ax.set_ylim(-1.3, 1.75)
    ax.set_aspect("equal")
    ax.axis("off")
    return drawn


def sketch_planar_arm(
    ax: Axes,
    arm: SerialArm,
    q: ArrayLike,
    names: Sequence[str] | None = None,
    tip: ArrayLike | None = None,
    angle_names: Sequence[str] | None = None,
) -> dict:
    """Sketch a planar arm as the notes draw it: joints, links with their lengths, and joint angles.

    Revolute joints (axes out of the page) are circles with an arc for theta_i
    from the previous link's direction; a prismatic joint whose axis lies in
    the page is a sleeve along that axis, labelled with its offset d_i.  The
    links join the origins of the frames (and the tool point, if the arm has a
    tool, or ``tip``, a point given in the last frame).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        2D axes (the x-y plane of {0}).
    arm : robolib.kinematics.SerialArm
        A planar arm: revolute axes along z0, prismatic axes in the x-y plane.
    q : array_like, shape (n,)
        Joint values, rad or m.
    names : sequence of str, optional
        A label for each drawn segment, base outward (default "L1", "L2", ...).
    tip : array_like, shape (3,), optional
        A tip point in the last frame, drawn as the end E of the last link.
    angle_names : sequence of str, optional
        The label of each revolute joint's arc (default "θ1", "θ2", ...).

    Returns
    -------
    dict
        ``"points"`` (the joint origins and the tip, (k, 2) array in m), ``"links"`` (the line),
        ``"joints"`` (one patch per joint), ``"labels"`` (the texts).

    Raises
    ------
    TypeError, ValueError
        As :func:`robolib.kinematics.link_frames` for a bad ``arm`` or ``q``; ValueError if
        ``names`` has the wrong length.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import planar_3link
    >>> fig, ax = plt.subplots()
    >>> drawn = sketch_planar_arm(ax, planar_3link(0.05, 0.10, 0.05), np.radians([30, 80, 0]))
    >>> drawn["points"].round(4).tolist()[-1]   # the tip, in m
    [-0.008, 0.166]
    >>> [t.get_text() for t in drawn["labels"]][:3]
    ['L1', 'L2', 'L3']
    >>> plt.close(fig)
    """
    from ..kinematics import link_frames

    Ts = link_frames(arm, q)
    pts = [np.zeros(2)] + [T[:2, 3] for T in Ts[1:]]
    last = Ts[-1]
    if tip is not None:
        pts.append((last @ np.r_[np.asarray(tip, dtype=float), 1.0])[:2])
    pts = np.array(pts)
    # remove repeated points (frames that share an origin)
    keep = [0] + [k for k in range(1, len(pts)) if np.linalg.norm(pts[k] - pts[k - 1]) > 1e-12]
    pts = pts[keep]
    nseg = len(pts) - 1
    names = [f"L{k + 1}" for k in range(nseg)] if names is None else list(names)
    if len(names) != nseg:
        raise ValueError(f"names must have one label per drawn link ({nseg}), got {len(names)}")
    scale = max(float(np.max(np.linalg.norm(pts, axis=1))), 1e-9)
    r = 0.045 * scale
    drawn = {"points": pts, "joints": [], "labels": []}
    drawn["links"] = ax.plot(pts[:, 0], pts[:, 1], "-", color="0.25", lw=5, solid_capstyle="round", zorder=2)[0]
    for k in range(nseg):
        mid = 0.5 * (pts[k] + pts[k + 1])
        d = pts[k + 1] - pts[k]
        nrm = np.array([-d[1], d[0]]) / np.linalg.norm(d)
        drawn["labels"].append(ax.text(*(mid + 0.1 * scale * nrm), names[k], ha="center", va="center", fontsize=12))
    angle_names = angle_names or [f"θ{k + 1}" for k in range(arm.n)]
    prev_dir = 0.0
    for i, link in enumerate(arm.links):
        o = Ts[i][:2, 3]
        x_dir = np.degrees(np.arctan2(Ts[i][1, 0], Ts[i][0, 0]))
        if link.is_revolute:
            joint = Circle(tuple(o), r, facecolor="white", edgecolor="k", lw=1.8, zorder=4)
            drawn["joints"].append(ax.add_patch(joint))
            a0, a1 = sorted((prev_dir, x_dir))
            if abs(a1 - a0) > 1.0:
                rad = 0.16 * scale
                ax.add_patch(Arc(tuple(o), 2 * rad, 2 * rad, theta1=a0, theta2=a1, color="tab:blue", lw=1.4))
                mid = np.radians(0.5 * (a0 + a1))
                drawn["labels"].append(ax.text(*(o + 1.25 * rad * np.array([np.cos(mid), np.sin(mid)])),
                                               angle_names[i], color="tab:blue", ha="center", va="center", fontsize=11))
            for direction in (prev_dir, x_dir):   # the previous x axis and this one, dotted
                u = np.array([np.cos(np.radians(direction)), np.sin(np.radians(direction))])
                ax.plot(*np.c_[o, o + 0.3 * scale * u], ":", color="0.45", lw=1.2)
            prev_dir = x_dir
        else:
            z = Ts[i][:2, 2]
            start = Ts[i - 1][:2, 3] if i > 0 else np.zeros(2)
            nz = np.array([-z[1], z[0]])
            c0, c1 = start + 0.1 * scale * z, start + 0.45 * scale * z
            sleeve = [c0 + 1.4 * r * nz, c1 + 1.4 * r * nz, c1 - 1.4 * r * nz, c0 - 1.4 * r * nz]
            joint = Polygon(sleeve, closed=True, facecolor="none", edgecolor="k", lw=1.8, zorder=4)
            drawn["joints"].append(ax.add_patch(joint))
            tail = c0 - 3.0 * r * nz
            _force(ax, tail, 0.3 * scale * z, "tab:purple", lw=1.5)
            drawn["labels"].append(ax.text(*(tail + 0.15 * scale * z - 1.8 * r * nz), f"$\\dot d_{i + 1}$",
                                           color="tab:purple", fontsize=12, ha="center", va="center"))
    ax.plot(*pts[-1], "o", color="tab:red", ms=7, zorder=5)
    drawn["labels"].append(ax.text(*(pts[-1] + 0.05 * scale), "E", color="tab:red", fontsize=12))
    ax.margins(0.15)
    ax.set_aspect("equal")
    return drawn
