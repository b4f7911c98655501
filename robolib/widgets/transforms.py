"""Explorers for Chapter 2: three angles turn a frame, and every convention reads it back.

:func:`rotation_explorer` is the live version (ipywidgets, needs a kernel):
three sliders set the angles of one convention, a 3D picture shows the
rotated frame {B} over the reference frame {A}, and a table beside it gives
the same orientation as X-Y-Z fixed angles, Z-Y-X Euler angles, Z-Y-Z Euler
angles and an equivalent angle-axis pair.

:func:`rotation_web` is its counterpart for the HTML book, computed in the
reader's page (``book/assets/explorers.js``, fed by :mod:`robolib.widgets.web`).

Angles are in degrees here, at the edge where people read them; robolib
itself works in radians.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from .. import transforms as tf
from ..plotting import AXIS_COLORS, draw_frame
from . import figure_to_png

if TYPE_CHECKING:
    import ipywidgets
    from matplotlib.figure import Figure
    from mpl_toolkits.mplot3d.axes3d import Axes3D

    from .web import WebExplorer

__all__ = [
    "CONVENTIONS",
    "orientation",
    "readings",
    "readings_text",
    "readings_html",
    "orientation_figure",
    "rotation_explorer",
    "rotation_web",
]

#: The conventions a slider can drive: name -> (label, function of (alpha, beta, gamma) in radians).
CONVENTIONS = {
    "zyx": ("Z-Y-X Euler (same matrix as X-Y-Z fixed)", tf.euler_zyx),
    "zyz": ("Z-Y-Z Euler", tf.euler_zyz),
}


def orientation(alpha: float, beta: float, gamma: float, convention: str = "zyx") -> np.ndarray:
    """The rotation matrix for three angles in degrees: Z-Y-X (Craig eq. 2.71) or Z-Y-Z Euler (eq. 2.72).

    For ``"zyx"``, ``orientation(a, b, g)`` equals ``fixed_xyz(g, b, a)`` (eq. 2.64),
    since rotations about moving axes Z, Y, X give the same matrix as rotations about
    fixed axes X, Y, Z taken in the opposite order.

    Parameters
    ----------
    alpha, beta, gamma : float
        The three angles in degrees (not radians: this is the slider edge),
        in the convention's order: first about Z, then about the new Y (or
        Z), then about the newest X (or Z).
    convention : {"zyx", "zyz"}, optional
        A key of :data:`CONVENTIONS`.

    Returns
    -------
    numpy.ndarray
        ^A_B R, shape (3, 3).

    Raises
    ------
    ValueError
        If ``convention`` is not a key of :data:`CONVENTIONS`.

    Warnings
    --------
    The names follow Craig: alpha is the first rotation, about Z, and gamma
    the last.  Texts that call Z-Y-X angles yaw, pitch and roll, or that list
    X-Y-Z fixed angles as (roll, pitch, yaw), give the same matrix with the
    angles in another order.

    Examples
    --------
    >>> (orientation(90, 0, 0).round(6) + 0.0).tolist()  # 90 degrees about Z
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    >>> from robolib.transforms import fixed_xyz
    >>> bool(np.allclose(orientation(30, 20, 10), fixed_xyz(*np.radians([10, 20, 30])), rtol=0))
    True
    """
    if convention not in CONVENTIONS:
        raise ValueError(f"convention must be one of {sorted(CONVENTIONS)}, got {convention!r}")
    return CONVENTIONS[convention][1](*np.radians([alpha, beta, gamma]))


def readings(R: ArrayLike) -> dict:
    """The orientation ``R`` in every Chapter 2 convention, angles in degrees.

    Returns a dict: ``"fixed_xyz"`` -> (gamma, beta, alpha), ``"euler_zyx"`` -> (alpha, beta, gamma),
    ``"euler_zyz"`` -> (alpha, beta, gamma), ``"angle_axis"`` -> (k, theta).  At a gimbal lock the
    extraction follows Craig's convention (alpha = 0), so the angles read back may differ from the
    ones that made ``R`` while describing the same matrix.

    Parameters
    ----------
    R : array_like
        A rotation matrix, shape (3, 3).

    Returns
    -------
    dict
        ``"fixed_xyz"``, ``"euler_zyx"``, ``"euler_zyz"``: tuples of three
        angles in degrees (numpy floats); ``"angle_axis"``: (unit axis k, an
        array of shape (3,); theta in degrees, a float).

    Raises
    ------
    TypeError, ValueError
        For an ``R`` that is not a proper rotation (see :mod:`robolib.transforms`).

    Examples
    --------
    >>> r = readings(orientation(30, 20, 10))
    >>> [round(float(a), 4) for a in r["euler_zyx"]], [round(float(a), 4) for a in r["fixed_xyz"]]
    ([30.0, 20.0, 10.0], [10.0, 20.0, 30.0])

    At the gimbal lock beta = 90 degrees only alpha - gamma is defined; the
    reading sets alpha = 0 and still gives the same matrix:

    >>> R = orientation(30, 90, 10)
    >>> back = readings(R)["euler_zyx"]
    >>> [round(float(a), 4) + 0.0 for a in back], bool(np.allclose(orientation(*back), R, rtol=0))
    ([0.0, 90.0, -20.0], True)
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


def readings_text(R: ArrayLike) -> str:
    """The readings of ``R`` as fixed-width text, one convention a line (angles in degrees).

    Angles are rounded to 0.1 degree and the axis to three decimals, with no ``-0.0``.

    Parameters
    ----------
    R : array_like
        A rotation matrix, shape (3, 3).

    Returns
    -------
    str

    Raises
    ------
    TypeError, ValueError
        As :func:`readings`.

    Examples
    --------
    >>> print(readings_text(orientation(30, 20, 10)))
    X-Y-Z fixed:
      γ=10.0  β=20.0  α=30.0
    Z-Y-X Euler:
      α=30.0  β=20.0  γ=10.0
    Z-Y-Z Euler:
      α=2.7  β=22.3  γ=25.5
    angle-axis:
      θ=35.8
      k=(0.124, 0.616, 0.778)
    """
    rows, (k, th) = _rows(R)
    lines = []
    for name, names, vals in rows:
        lines.append(f"{name}:")
        lines.append("  " + "  ".join(f"{_GREEK[n]}={_deg(v).strip()}" for n, v in zip(names, vals)))
    lines.append("angle-axis:")
    lines.append(f"  θ={_deg(th).strip()}")
    lines.append("  k=(" + ", ".join(f"{c + 0.0:.3f}" for c in k) + ")")
    return "\n".join(lines)


def readings_html(R: ArrayLike) -> str:
    """The readings of ``R`` as a small HTML table (for the live explorer).

    Parameters
    ----------
    R : array_like
        A rotation matrix, shape (3, 3).

    Returns
    -------
    str
        A ``<table>``: one row per convention and one for the angle-axis pair, angles in degrees.

    Raises
    ------
    TypeError, ValueError
        As :func:`readings`.

    Examples
    --------
    >>> html = readings_html(orientation(30, 20, 10))
    >>> html.startswith("<table"), "<td>Z-Y-X Euler</td><td>&alpha; = 30.0&deg;</td>" in html
    (True, True)
    """
    rows, (k, th) = _rows(R)
    sym = {"alpha": "&alpha;", "beta": "&beta;", "gamma": "&gamma;"}
    body = "".join(
        f"<tr><td>{name}</td>"
        + "".join(f"<td>{sym[n]} = {_deg(v).strip()}&deg;</td>" for n, v in zip(names, vals))
        + "</tr>"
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
    # mathtext would be parsed again on every redraw of the live explorer, which is slow.
    for i, name in enumerate("xyz"):
        ax.text(*(1.1 * np.eye(3)[:, i]), name.upper() + "A", color=AXIS_COLORS[i], fontsize=9, alpha=0.6)
        ax.text(*(1.12 * R[:, i]), name + "B", color=AXIS_COLORS[i], fontsize=12)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_axis_off()  # no panes, grid or ticks: the faint frame {A} is the reference, and it draws faster
    ax.set_box_aspect((1, 1, 1), zoom=1.4)
    ax.view_init(elev=22, azim=35)


def orientation_figure(
    convention: str = "zyx", with_text: bool = True, figsize: tuple[float, float] | None = None
) -> tuple[Figure, Axes3D, Callable[[float, float, float], np.ndarray]]:
    """``(fig, ax, update)``: a figure of frame {B}, and ``update(alpha, beta, gamma)`` (degrees) that redraws it.

    With ``with_text`` the readings in every convention are printed beside the frame.
    The figure is a pyplot figure: close it (or hand it to :func:`robolib.widgets.web.web_explorer`, which does).

    Parameters
    ----------
    convention : {"zyx", "zyz"}, optional
        The convention of the angles ``update`` takes.
    with_text : bool, optional
        Print the readings (:func:`readings_text`) beside the frame.
    figsize : tuple of float, optional
        (width, height) in inches; default (7.6, 3.9) with text, (4.8, 4.4) without.

    Returns
    -------
    fig : matplotlib.figure.Figure
    ax : mpl_toolkits.mplot3d.axes3d.Axes3D
    update : callable
        ``update(alpha, beta, gamma)``, angles in degrees: redraws and returns
        the rotation matrix (shape (3, 3)).

    Raises
    ------
    ValueError
        If ``convention`` is not a key of :data:`CONVENTIONS`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax, update = orientation_figure(figsize=(3, 2))
    >>> R = update(30, 20, 10)
    >>> bool(np.allclose(R, orientation(30, 20, 10), rtol=0)), fig.texts[1].get_text()
    (True, 'Z-Y-X Euler: α = 30°, β = 20°, γ = 10°   (faint: frame {A}; bold: frame {B})')
    >>> fig.texts[0].get_text().splitlines()[:2]
    ['Read back:', '']
    >>> plt.close(fig)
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


def rotation_explorer(
    alpha: float = 30.0, beta: float = 20.0, gamma: float = 10.0, convention: str = "zyx"
) -> ipywidgets.VBox:
    """Live explorer (needs a kernel): three angle sliders, a convention menu, the frame and its readings.

    The picture is re-rendered to a PNG on every move, so it works with any
    matplotlib backend.

    Parameters
    ----------
    alpha, beta, gamma : float, optional
        The starting angles in degrees.
    convention : {"zyx", "zyz"}, optional
        The convention the sliders start in; the menu switches it.

    Returns
    -------
    ipywidgets.VBox
        ``[Dropdown, HBox([VBox([alpha, beta, gamma sliders, Image]), HTML table])]``;
        each slider runs from -180 to 180 degrees.

    Raises
    ------
    ValueError
        If ``convention`` is not a key of :data:`CONVENTIONS`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> box = rotation_explorer(30.0, 20.0, 10.0)
    >>> menu, (controls, table) = box.children[0], box.children[1].children
    >>> [(s.description, s.min, s.max, s.value) for s in controls.children[:3]]
    [('α (°)', -180.0, 180.0, 30.0), ('β (°)', -180.0, 180.0, 20.0), ('γ (°)', -180.0, 180.0, 10.0)]
    >>> menu.value = "zyz"  # the sliders now mean Z-Y-Z angles: the table shows alpha = 30 there
    >>> "<td>Z-Y-Z Euler</td><td>&alpha; = 30.0&deg;</td>" in table.value
    True
    """
    import ipywidgets as w
    import matplotlib.pyplot as plt

    fig, _, update = orientation_figure(convention, with_text=False)
    plt.close(fig)
    state = {"fig": fig, "update": update}

    def slider(name, value, lo, hi):
        return w.FloatSlider(value=value, min=lo, max=hi, step=1.0, description=name + " (°)", continuous_update=True)

    sa, sb, sg = slider("α", alpha, -180, 180), slider("β", beta, -180, 180), slider("γ", gamma, -180, 180)
    conv = w.Dropdown(
        options=[(label, key) for key, (label, _) in CONVENTIONS.items()], value=convention, description="sliders are"
    )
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


def rotation_web(
    alpha: float = 30.0,
    beta: float = 20.0,
    gamma: float = 10.0,
    convention: str = "zyx",
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free rotation explorer that computes in the page: three angle sliders, the frame in 3-D, every reading.

    The HTML book's counterpart of :func:`rotation_explorer`.  The page runs
    its own port of :func:`robolib.transforms.euler_zyx`, ``euler_zyz``,
    ``to_fixed_xyz``, ``to_euler_zyx``, ``to_euler_zyz`` and ``to_angle_axis``,
    gimbal-lock branches included (Craig eq. 2.64-2.82), on every move: frame
    {B} drawn over {A} in a view that turns when dragged, the rotation matrix,
    and the orientation read back as X-Y-Z fixed, Z-Y-X Euler and Z-Y-Z Euler
    angles and as an angle and axis.

    Parameters
    ----------
    alpha, beta, gamma : float, optional
        The starting angles in degrees, in the convention's order.
    convention : {"zyx", "zyz"}, optional
        What the sliders mean at first; a menu in the page switches it.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"rotation"``, with a PNG still of the starting orientation and its readings.

    Raises
    ------
    ValueError
        If ``convention`` is not a key of :data:`CONVENTIONS`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> e = rotation_web(30, 90, 10)
    >>> e.kind, [(s["label"], s["value"]) for s in e.data["sliders"]], e.data["convention"]
    ('rotation', [('α (deg)', 30.0), ('β (deg)', 90.0), ('γ (deg)', 10.0)], 'zyx')
    """
    from .web import slider, web_explorer

    if convention not in CONVENTIONS:
        raise ValueError(f"convention must be one of {sorted(CONVENTIONS)}, got {convention!r}")
    sliders = [
        slider(name, f"{symbol} (deg)", -180.0, 180.0, 1.0, value, "degrees")
        for name, symbol, value in (("alpha", "α", alpha), ("beta", "β", beta), ("gamma", "γ", gamma))
    ]
    data = {
        "sliders": sliders,
        "convention": convention,
        "conventions": [[key, label] for key, (label, _) in CONVENTIONS.items()],
        "label": "Frame B drawn in bold over the faint reference frame A, in 3-D; drag to turn the view",
    }
    title = title or "Three angles turn a frame, computed in the page"
    caption = caption or (
        "Three sliders set the angles α, β and γ in degrees, and a menu says whether they are Z-Y-X or Z-Y-Z "
        "Euler angles. The drawing shows frame {B} (bold; x solid red, y dashed green, z dotted blue) over "
        "the reference frame {A} (faint); drag it to turn the view. Beside it, the same orientation read back in "
        "every convention of the chapter (X-Y-Z fixed, Z-Y-X Euler and Z-Y-Z Euler angles, and an angle and axis), "
        "with a note at a gimbal lock, and the rotation matrix, all computed in the page (Craig eq. 2.64-2.82)."
    )
    fig, _, update = orientation_figure(convention, with_text=True)
    update(*[s["value"] for s in sliders])
    setting = ", ".join(f"{s['label'].split(' ')[0]} = {s['value']:g}°" for s in sliders)
    return web_explorer("rotation", data, title, caption, fig, f"{CONVENTIONS[convention][0].split(' (')[0]} {setting}")
