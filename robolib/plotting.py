"""Drawing frames and arms with matplotlib, in 2D and 3D."""

import numpy as np

from ._validate import as_transform

__all__ = ["use_book_style", "draw_frame", "draw_arm", "AXIS_COLORS"]

#: x, y, z axes are drawn red, green, blue, as in most robotics software.
AXIS_COLORS = ("tab:red", "tab:green", "tab:blue")


def use_book_style():
    """Large, readable defaults for lecture screens and the HTML book."""
    import matplotlib as mpl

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
        }
    )


def _is_3d(ax):
    return getattr(ax, "name", "") == "3d"


def draw_frame(ax, T, label="", length=1.0, linewidth=2.0, alpha=1.0):
    """Draw frame ``T`` (4 x 4) as three coloured arrows, labelled ``{label}``.

    On a 2D axes only the x and y axes of the frame are drawn, projected
    onto the plane of the page.
    """
    T = as_transform(T, "T", tol=1e-3)
    o = T[:3, 3]
    if _is_3d(ax):
        for i, color in enumerate(AXIS_COLORS):
            d = T[:3, i] * length
            ax.quiver(*o, *d, color=color, linewidth=linewidth, alpha=alpha, arrow_length_ratio=0.15)
        if label:
            ax.text(*(o - 0.15 * length * (T[:3, 0] + T[:3, 1])), f"{{{label}}}", fontsize=11)
    else:
        for i, color in enumerate(AXIS_COLORS[:2]):
            d = T[:2, i] * length
            ax.annotate(
                "",
                xy=o[:2] + d,
                xytext=o[:2],
                arrowprops=dict(arrowstyle="->", color=color, lw=linewidth, alpha=alpha),
            )
        if label:
            ax.text(*(o[:2] - 0.25 * length * (T[:2, 0] + T[:2, 1])), f"{{{label}}}", fontsize=11, ha="center", va="center")
    return ax


def draw_arm(ax, arm, q, frames=False, frame_length=None, color="0.25", label=None):
    """Draw ``arm`` at configuration ``q``: links as a polyline through the frame origins.

    Works on 2D axes (the x-y plane) and 3D axes.  With ``frames=True`` every
    link frame is drawn too.  Returns the ^0_i T stack that was drawn.
    """
    from .kinematics import link_frames

    Ts = link_frames(arm, q)
    pts = np.vstack([np.zeros(3), Ts[:, :3, 3]])
    reach = max(np.max(np.linalg.norm(pts, axis=1)), 1e-9)
    length = frame_length if frame_length is not None else 0.15 * reach
    if _is_3d(ax):
        ax.plot(*pts.T, "-o", color=color, linewidth=4, markersize=6, label=label)
    else:
        ax.plot(pts[:, 0], pts[:, 1], "-o", color=color, linewidth=4, markersize=7, label=label)
        ax.set_aspect("equal")
    if frames:
        draw_frame(ax, np.eye(4), "0", length)
        for i, T in enumerate(Ts):
            draw_frame(ax, T, str(i + 1) if i < arm.n else "T", length)
    return Ts
