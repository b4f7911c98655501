"""Explorers for Chapter 2: three angles turn a frame, and every convention reads it back.

:func:`rotation_explorer` is the live version (ipywidgets, needs a kernel):
three sliders set the angles of one convention, a 3D picture shows the
rotated frame {B} over the reference frame {A}, and a table beside it gives
the same orientation as X-Y-Z fixed angles, Z-Y-X Euler angles, Z-Y-Z Euler
angles and an equivalent angle-axis pair.

:func:`rotation_scrubber` is its kernel-free counterpart for the HTML book:
it sweeps one of the three angles, pre-renders one picture per value (with
the readings printed beside the frame) and embeds them with
:func:`robolib.widgets.scrubber`.

Angles are in degrees here, at the edge where people read them; robolib
itself works in radians.
"""


import numpy as np

from .. import transforms as tf
from ..plotting import AXIS_COLORS, draw_frame
from . import figure_to_png, scrubber

__all__ = [
    "CONVENTIONS",
    "orientation",
    "readings",
    "readings_text",
    "readings_html",
    "orientation_figure",
    "rotation_explorer",
    "rotation_scrubber",
]

#: The conventions a slider can drive: name -> (label, function of (alpha, beta, gamma) in radians).
CONVENTIONS = {
    "zyx": ("Z-Y-X Euler (same matrix as X-Y-Z fixed)", tf.euler_zyx),
    "zyz": ("Z-Y-Z Euler", tf.euler_zyz),
}


def orientation(alpha, beta, gamma, convention="zyx"):
    """The rotation matrix for three angles in degrees: Z-Y-X (Craig eq. 2.71) or Z-Y-Z Euler (eq. 2.72).

    For ``"zyx"``, ``orientation(a, b, g)`` equals ``fixed_xyz(g, b, a)`` (eq. 2.64),
    since rotations about moving axes Z, Y, X give the same matrix as rotations about
    fixed axes X, Y, Z taken in the opposite order.
    """
    if convention not in CONVENTIONS:
        raise ValueError(f"convention must be one of {sorted(CONVENTIONS)}, got {convention!r}")
    return CONVENTIONS[convention][1](*np.radians([alpha, beta, gamma]))


def readings(R):
    """The orientation ``R`` in every Chapter 2 convention, angles in degrees.

    Returns a dict: ``"fixed_xyz"`` -> (gamma, beta, alpha), ``"euler_zyx"`` -> (alpha, beta, gamma),
    ``"euler_zyz"`` -> (alpha, beta, gamma), ``"angle_axis"`` -> (k, theta).  At a gimbal lock the
    extraction follows Craig's convention (alpha = 0), so the angles read back may differ from the
    ones that made ``R`` while describing the same matrix.
    """
    k, theta = tf.to_angle_axis(R)
    return {
        "fixed_xyz": tuple(np.degrees(tf.to_fixed_xyz(R))),
        "euler_zyx": tuple(np.degrees(tf.to_euler_zyx(R))),
        "euler_zyz": tuple(np.degrees(tf.to_euler_zyz(R))),
        "angle_axis": (np.asarray(k), float(np.degrees(theta))),
    }


def _deg(x):
    # Round to 0.1 degree and never print "-0.0".
    x = round(float(x), 1)
    return f"{x + 0.0:7.1f}"


def _rows(R):
    r = readings(R)
    g, b, a = r["fixed_xyz"]
    a2, b2, g2 = r["euler_zyx"]
    a3, b3, g3 = r["euler_zyz"]
    k, th = r["angle_axis"]
    k = np.where(np.abs(k) < 5e-4, 0.0, k)
    return [
        ("X-Y-Z fixed", ("gamma", "beta", "alpha"), (g, b, a)),
        ("Z-Y-X Euler", ("alpha", "beta", "gamma"), (a2, b2, g2)),
        ("Z-Y-Z Euler", ("alpha", "beta", "gamma"), (a3, b3, g3)),
    ], (k, th)


_GREEK = {"alpha": "α", "beta": "β", "gamma": "γ"}


def readings_text(R):
    """The readings of ``R`` as fixed-width text, one convention a line (angles in degrees)."""
    rows, (k, th) = _rows(R)
    lines = []
    for name, names, vals in rows:
        lines.append(f"{name}:")
        lines.append("  " + "  ".join(f"{_GREEK[n]}={_deg(v).strip()}" for n, v in zip(names, vals)))
    lines.append("angle-axis:")
    lines.append(f"  θ={_deg(th).strip()}")
    lines.append("  k=(" + ", ".join(f"{c + 0.0:.3f}" for c in k) + ")")
    return "\n".join(lines)


def readings_html(R):
    """The readings of ``R`` as a small HTML table (for the live explorer)."""
    rows, (k, th) = _rows(R)
    sym = {"alpha": "&alpha;", "beta": "&beta;", "gamma": "&gamma;"}
    body = "".join(
        f"<tr><td>{name}</td>" + "".join(f"<td>{sym[n]} = {_deg(v).strip()}&deg;</td>" for n, v in zip(names, vals)) + "</tr>"
        for name, names, vals in rows
    )
    kk = ", ".join(f"{c + 0.0:.3f}" for c in k)
    body += f"<tr><td>angle-axis</td><td>&theta; = {_deg(th).strip()}&deg;</td><td colspan='2'>k = ({kk})</td></tr>"
    return (
        "<table style='font-family:monospace;border-collapse:collapse' cellpadding='4'>"
        "<tr><th>convention</th><th colspan='3'>angles (in the convention's order)</th></tr>"
        f"{body}</table>"
    )


def _draw(ax, R, lim=1.2):
    ax.cla()
    draw_frame(ax, np.eye(4), length=1.0, linewidth=1.0, alpha=0.35)
    T = np.eye(4)
    T[:3, :3] = R
    draw_frame(ax, T, length=1.0, linewidth=2.5)
    # Plain-text labels (capitals for the reference frame {A}, lower case for {B}):
    # mathtext would be parsed again on every frame of a scrubber, which is slow.
    for i, name in enumerate("xyz"):
        ax.text(*(1.1 * np.eye(3)[:, i]), name.upper() + "A", color=AXIS_COLORS[i], fontsize=9, alpha=0.6)
        ax.text(*(1.12 * R[:, i]), name + "B", color=AXIS_COLORS[i], fontsize=12)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_axis_off()  # no panes, grid or ticks: the faint frame {A} is the reference, and it draws faster
    ax.set_box_aspect((1, 1, 1), zoom=1.4)
    ax.view_init(elev=22, azim=35)


def orientation_figure(convention="zyx", with_text=True, figsize=None):
    """``(fig, ax, update)``: a figure of frame {B}, and ``update(alpha, beta, gamma)`` (degrees) that redraws it.

    With ``with_text`` the readings in every convention are printed beside the frame.
    """
    import matplotlib.pyplot as plt

    if convention not in CONVENTIONS:
        raise ValueError(f"convention must be one of {sorted(CONVENTIONS)}, got {convention!r}")
    figsize = figsize or ((7.6, 3.9) if with_text else (4.8, 4.4))
    fig = plt.figure(figsize=figsize)
    ax = fig.add_axes([0.0, 0.02, 0.55 if with_text else 1.0, 0.88], projection="3d")
    text = fig.text(0.58, 0.47, "", family="monospace", fontsize=11, va="center") if with_text else None
    title = fig.text(0.03, 0.94, "", fontsize=12)

    def update(alpha, beta, gamma):
        R = orientation(alpha, beta, gamma, convention)
        _draw(ax, R)
        names = ("alpha", "beta", "gamma")
        title.set_text(
            f"{CONVENTIONS[convention][0].split(' (')[0]}: "
            + ", ".join(f"{_GREEK[n]} = {v:g}°" for n, v in zip(names, (alpha, beta, gamma)))
            + "   (faint: frame {A}; bold: frame {B})"
        )
        if text is not None:
            text.set_text("Read back:\n\n" + readings_text(R))
        return R

    return fig, ax, update


def rotation_explorer(alpha=30.0, beta=20.0, gamma=10.0, convention="zyx"):
    """Live explorer (needs a kernel): three angle sliders, a convention menu, the frame and its readings.

    The picture is re-rendered to a PNG on every move, so it works with any
    matplotlib backend.
    """
    import ipywidgets as w
    import matplotlib.pyplot as plt

    fig, _, update = orientation_figure(convention, with_text=False)
    plt.close(fig)
    state = {"fig": fig, "update": update}

    def slider(name, value, lo, hi):
        return w.FloatSlider(value=value, min=lo, max=hi, step=1.0, description=name + " (°)", continuous_update=True)

    sa, sb, sg = slider("α", alpha, -180, 180), slider("β", beta, -180, 180), slider("γ", gamma, -180, 180)
    conv = w.Dropdown(options=[(label, key) for key, (label, _) in CONVENTIONS.items()], value=convention, description="sliders are")
    image = w.Image(format="png", layout=w.Layout(width="420px"))
    table = w.HTML()

    def redraw(*_):
        R = state["update"](sa.value, sb.value, sg.value)
        image.value = figure_to_png(state["fig"], dpi=80)
        table.value = "<b>The same orientation read in every convention</b>" + readings_html(R)

    def change_convention(change):
        fig, _, upd = orientation_figure(change["new"], with_text=False)
        plt.close(fig)
        state.update(fig=fig, update=upd)
        redraw()

    for s in (sa, sb, sg):
        s.observe(redraw, names="value")
    conv.observe(change_convention, names="value")
    redraw()
    return w.VBox([conv, w.HBox([w.VBox([sa, sb, sg, image]), table])])


def rotation_scrubber(sweep="beta", values=None, alpha=30.0, beta=45.0, gamma=20.0, convention="zyx", alt="", dpi=80):
    """Kernel-free counterpart of :func:`rotation_explorer`: sweep one angle, the others held.

    ``values`` are the swept angle's values in degrees (default -90 to 90 in
    steps of 15).  Each picture shows the frame and its readings in every
    convention.
    """
    if sweep not in ("alpha", "beta", "gamma"):
        raise ValueError(f"sweep must be 'alpha', 'beta' or 'gamma', got {sweep!r}")
    values = list(np.arange(-90.0, 91.0, 15.0) if values is None else values)
    fig, _, update = orientation_figure(convention, with_text=True)
    held = {"alpha": alpha, "beta": beta, "gamma": gamma}

    def show(v):
        angles = dict(held, **{sweep: float(v)})
        update(angles["alpha"], angles["beta"], angles["gamma"])

    symbol = {"alpha": "α", "beta": "β", "gamma": "γ"}[sweep]
    alt = alt or (
        f"Frame B drawn over frame A as {symbol} of the {CONVENTIONS[convention][0]} angles is swept, "
        "with the orientation read back in every convention beside it."
    )
    return scrubber(fig, show, values, f"{symbol} (degrees)", fmt="{:g}°", initial=held[sweep], alt=alt, dpi=dpi)
