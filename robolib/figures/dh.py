"""Chapter 3's drawings of link parameters and frame assignment (Craig Sections 3.3 to 3.7).

:func:`draw_dh_chain` draws an arm as the chain of its link lengths and
offsets, each segment labelled with its symbol (the PUMA 560's a2, d3, a3
and d4).  :func:`offset_arm_geometry` and :func:`draw_assignment_step` draw
the chapter's worked frame assignment, a three-joint arm with a sideways
offset, one step of Craig's procedure at a time.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .._validate import as_nonnegative, as_positive, as_vector, check_arm
from ..plotting import draw_frame, set_axes_equal

if TYPE_CHECKING:
    from mpl_toolkits.mplot3d.axes3d import Axes3D

    from ..kinematics import SerialArm

__all__ = ["draw_dh_chain", "offset_arm_geometry", "draw_assignment_step", "STEPS"]

#: The steps of the worked frame assignment, as :func:`draw_assignment_step` draws them.
STEPS = (
    "the sketch: joint axes as lines",
    "axes 1 and 2 meet; axes 2 and 3 are parallel",
    "frames {1} and {2}: Z on the axes, X along the normals",
    "the ends: {0} and {3}, and the tool point",
)


def draw_dh_chain(ax: Axes3D, arm: SerialArm, q: ArrayLike, names: dict[str, str] | None = None, axes: bool = True,
                  frames: bool = False, frame_length: float = 0.08, label_offset: float = 0.04) -> list:
    """Draw ``arm`` at ``q`` as its chain of link lengths and offsets, each labelled.

    For each link i the length a_{i-1} is a solid red segment along
    X_{i-1}, from the origin of {i-1} to axis i, and the offset d_i a dashed
    blue segment along Z_i, on to the origin of {i}; each non-zero one is
    labelled with its symbol.  Joint axes are thin dash-dot lines.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        A 3D axes.
    arm : robolib.kinematics.SerialArm
        The arm, in Craig's modified DH parameters.
    q : array_like, shape (n,)
        The joint values (rad, or m for a prismatic joint).
    names : dict, optional
        Labels by parameter, e.g. ``{"a2": "$a_2$"}``; by default every
        non-zero ``a{i-1}`` and ``d{i}`` gets ``$a_{i-1}$``, ``$d_i$``.
        A parameter mapped to ``""`` is drawn without a label.
    axes : bool, optional
        Draw the joint axes.
    frames : bool, optional
        Draw the link frames too.
    frame_length : float, optional
        The length of the frame arrows and half the drawn length of each axis, m.
    label_offset : float, optional
        How far each label stands off the middle of its segment, m (>= 0):
        along -Z_{i-1} for a length, along X_{i-1} for an offset.  A
        magnified view needs a smaller one.

    Returns
    -------
    list of matplotlib.text.Text
        The labels drawn, in chain order.

    Raises
    ------
    TypeError
        If ``arm`` is not a SerialArm.
    ValueError
        If ``q`` has the wrong shape, ``frame_length`` is not positive or
        ``label_offset`` is negative.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from robolib.models import puma560
    >>> fig = plt.figure()
    >>> texts = draw_dh_chain(fig.add_subplot(projection="3d"), puma560(), np.zeros(6))
    >>> [t.get_text() for t in texts]
    ['$a_{2}$', '$d_{3}$', '$a_{3}$', '$d_{4}$']
    >>> plt.close(fig)
    """
    from ..kinematics import link_frames

    check_arm(arm, "arm")
    frame_length = as_positive(frame_length, "frame_length")
    label_offset = as_nonnegative(label_offset, "label_offset")
    Ts = link_frames(arm, q)
    names = {} if names is None else dict(names)
    texts = []
    prev = np.eye(4)
    for i, link in enumerate(arm.links, start=1):
        T = Ts[i - 1]
        foot = prev[:3, 3] + link.a * prev[:3, 0]
        if axes:
            ends = np.array([T[:3, 3] - 2.5 * frame_length * T[:3, 2], T[:3, 3] + 2.5 * frame_length * T[:3, 2]])
            ax.plot(*ends.T, "-.", color="0.55", lw=1)
        for key, start, end, style, color, offset in (
            (f"a{i - 1}", prev[:3, 3], foot, "-", "tab:red", -prev[:3, 2]),
            (f"d{i}", foot, T[:3, 3], "--", "tab:blue", prev[:3, 0]),
        ):
            length = float(np.linalg.norm(end - start))
            if length < 1e-12:
                continue
            ax.plot(*np.array([start, end]).T, style, color=color, lw=3)
            label = names.get(key, f"${key[0]}_{{{key[1:]}}}$")
            if label:
                at = (start + end) / 2 + label_offset * offset / max(np.linalg.norm(offset), 1e-12)
                texts.append(ax.text(*at, label, color=color, fontsize=13))
        if frames:
            draw_frame(ax, T, "", length=frame_length)
        prev = T
    return texts


def _check_dims(a2, L3, e):
    return as_positive(a2, "a2"), as_positive(L3, "L3"), as_nonnegative(e, "e")


def offset_arm_geometry(q: ArrayLike, a2: float, L3: float, e: float) -> dict[str, np.ndarray]:
    """The worked example's arm at ``q``, built from its geometry alone (no link table).

    The waist axis is vertical through the origin; the shoulder axis is
    horizontal and meets it at the origin; the upper arm (length ``a2``) and
    the forearm (length ``L3``, out to the tool point) lie in a vertical plane
    ``e`` to the side of the waist axis; the elbow axis is parallel to the
    shoulder axis.  theta1 turns the whole arm about the vertical, theta2 is
    the upper arm's elevation and theta3 the forearm's, relative to the upper arm.

    Parameters
    ----------
    q : array_like, shape (3,)
        (theta1, theta2, theta3), rad.
    a2, L3 : float
        The upper arm and the forearm, m (> 0).
    e : float
        The sideways offset of the arm's plane, m (>= 0).

    Returns
    -------
    dict of numpy.ndarray
        ``"shoulder"`` (where the axes 1 and 2 meet), ``"hub"`` (the shoulder
        axis where it meets the arm's plane), ``"elbow"``, ``"tip"`` (points,
        m) and ``"z1"``, ``"z2"`` (the directions of the waist and shoulder
        axes; the elbow axis is parallel to ``"z2"``), in the base frame.

    Raises
    ------
    ValueError
        If ``q`` does not have shape (3,) or a length is not positive (``e`` negative).

    Examples
    --------
    >>> g = offset_arm_geometry([0.0, 0.0, 0.0], 0.35, 0.30, 0.10)
    >>> (g["tip"].round(12) + 0.0).tolist(), (g["z2"] + 0.0).tolist()
    ([0.65, -0.1, 0.0], [0.0, -1.0, 0.0])
    """
    t1, t2, t3 = as_vector(q, 3, "q")
    a2, L3, e = _check_dims(a2, L3, e)
    out = np.array([np.cos(t1), np.sin(t1), 0.0])  # horizontal, in the arm's plane
    side = np.array([np.sin(t1), -np.cos(t1), 0.0])  # along the shoulder axis, towards the arm
    up = np.array([0.0, 0.0, 1.0])
    hub = e * side
    elbow = hub + a2 * (np.cos(t2) * out + np.sin(t2) * up)
    tip = elbow + L3 * (np.cos(t2 + t3) * out + np.sin(t2 + t3) * up)
    return {"shoulder": np.zeros(3), "hub": hub, "elbow": elbow, "tip": tip, "z1": up, "z2": side}


def _line(ax, p, d, half, **kw):
    ax.plot(*np.array([p - half * d, p + half * d]).T, **kw)


def draw_assignment_step(ax: Axes3D, step: int, q: ArrayLike, a2: float, L3: float, e: float) -> list[str]:
    """Draw the worked frame assignment up to ``step`` (0 to 3, see :data:`STEPS`) on a 3D axes.

    Step 0 is the sketch: the links (grey), the joint axes as dash-dot lines
    and the tool point (a star).  Step 1 marks where axes 1 and 2 meet and
    the common normal chosen between the parallel axes 2 and 3.  Step 2 adds
    frames {1} and {2}; step 3 frame {0}, frame {3} and the tool point's
    offset from {3}.  The frames come from Craig's rules applied to the
    geometry of :func:`offset_arm_geometry`; the link table is not used.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
        A 3D axes.
    step : int
        0, 1, 2 or 3; each step draws the earlier ones too.
    q : array_like, shape (3,)
        The joint angles, rad.
    a2, L3, e : float
        As :func:`offset_arm_geometry`.

    Returns
    -------
    list of str
        The labels drawn, in order.

    Raises
    ------
    ValueError
        If ``step`` is not 0 to 3, or as :func:`offset_arm_geometry`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig = plt.figure()
    >>> draw_assignment_step(fig.add_subplot(projection="3d"), 1, [0.5, 0.6, -1.0], 0.35, 0.30, 0.10)
    ['axis 1', 'axis 2', 'axis 3', 'tool point', 'axes 1, 2 meet', '$a_2$']
    >>> plt.close(fig)
    """
    if isinstance(step, bool) or not isinstance(step, (int, np.integer)) or not 0 <= step <= 3:
        raise ValueError(f"step must be 0, 1, 2 or 3, got {step!r}")
    g = offset_arm_geometry(q, a2, L3, e)
    reach = a2 + L3
    labels = []

    def label(at, text, **kw):
        ax.text(*at, text, **({"fontsize": 11} | kw))
        labels.append(text)

    # the sketch: a pedestal, the links, the axes and the tool point
    ax.plot([0, 0], [0, 0], [-0.45 * reach, -0.05 * reach], color="0.7", lw=8)
    body = np.array([g["shoulder"], g["hub"], g["elbow"], g["tip"]])
    ax.plot(*body.T, color="0.45", lw=5, solid_capstyle="round")
    half = 0.55 * reach
    for name, p, d in (("axis 1", g["shoulder"], g["z1"]), ("axis 2", g["hub"], g["z2"]),
                       ("axis 3", g["elbow"], g["z2"])):
        _line(ax, p, d, half, ls="-.", color="0.3", lw=1.2)
        label(p + 1.02 * half * d, name, color="0.3")
    ax.plot(*g["tip"], "k*", markersize=13)
    label(g["tip"] + [0, 0, 0.04 * reach], "tool point")
    if step >= 1:
        ax.plot(*g["shoulder"], "o", color="tab:purple", markersize=8)
        label(g["shoulder"] + [0.03 * reach, 0, -0.1 * reach], "axes 1, 2 meet", color="tab:purple")
        foot = g["elbow"] - e * g["z2"]  # the normal through the shoulder point, so that d2 = 0
        ax.plot(*np.array([g["shoulder"], foot]).T, "--", color="tab:red", lw=2.5)
        ax.plot(*foot, "o", color="tab:red", markersize=6)
        label((g["shoulder"] + foot) / 2 + [0, 0, 0.05 * reach], "$a_2$", color="tab:red", fontsize=13)
    if step >= 2:
        t1, t2, _ = np.asarray(q, dtype=float)
        x1 = np.cross(g["z1"], g["z2"])
        x2 = (foot - g["shoulder"]) / a2
        for name, x, z in (("1", x1, g["z1"]), ("2", x2, g["z2"])):
            T = np.eye(4)
            T[:3, 0], T[:3, 2], T[:3, 1] = x, z, np.cross(z, x)
            draw_frame(ax, T, "", length=0.22 * reach)
            label(0.24 * reach * (x + 0.15 * z) + (0.0 if name == "1" else 0.06 * reach) * z, f"$X_{name}$",
                  color="tab:red")
        label([-0.12 * reach, 0, 0.06 * reach], "{1}, {2}")
        label(0.25 * reach * g["z1"], "$Z_1$", color="tab:blue")
        label(0.25 * reach * g["z2"] + [0, 0, 0.03 * reach], "$Z_2$", color="tab:blue")
    if step >= 3:
        T0 = np.eye(4)
        draw_frame(ax, T0, "", length=0.16 * reach, alpha=0.5)
        label([0.17 * reach, 0, -0.05 * reach], "$X_0$", color="tab:red", alpha=0.7)
        x3 = (g["tip"] - g["elbow"]) / L3
        T3 = np.eye(4)
        T3[:3, 0], T3[:3, 2], T3[:3, 1], T3[:3, 3] = x3, g["z2"], np.cross(g["z2"], x3), foot
        draw_frame(ax, T3, "", length=0.18 * reach)
        label(foot + 0.22 * reach * x3 + [0, 0, 0.05 * reach], "$X_3$", color="tab:red")
        label(foot + 0.22 * reach * g["z2"], "$Z_3$", color="tab:blue")
        label(foot + [0, 0, 0.06 * reach], "{3}")
        label([-0.14 * reach, 0, -0.06 * reach], "{0}", alpha=0.7)
        ax.plot(*np.array([foot, foot + L3 * x3, g["tip"]]).T, ":", color="tab:orange", lw=2.5)
        label(g["tip"] + [0, 0, -0.12 * reach], "$(L_3, 0, e)$ in {3}",
              color="tab:orange")
    set_axes_equal(ax, (0.3 * reach, -0.05 * reach, 0.1 * reach), 0.5 * reach)
    ax.set(xlabel="x (m)", ylabel="y (m)", zlabel="z (m)")
    return labels
