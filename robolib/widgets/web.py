"""Explorers that compute in the reader's page: the HTML book's kernel-free sliders.

A :class:`WebExplorer` is what a notebook cell returns for the HTML book.  It
holds no pictures of the answer: only the data the page needs to compute it
(a DH table, joint limits, gains, an image's pixels), written into the cell's
output as JSON.  One small JavaScript module, ``book/assets/explorers.js``,
reads that JSON and builds the sliders, the drawing and the live readout; it
is a port of the robolib functions each explorer shows (``fk``,
``ik_planar3``, ``ik_puma560``, ``to_euler_zyz`` ...), and
``tests/browser/test_explorers.py`` checks its numbers against robolib's.
The Sphinx extension ``book/_ext/explorers.py`` adds the module (and
``explorers.css``) to the pages that hold an explorer, and only to those.

The output has three representations:

- ``text/html``: a ``<div class="robolib-explorer">`` with a title, a caption
  (the explorer's text description, which the page links to the sliders with
  ``aria-describedby``), a line for places without the module (JupyterLab:
  the live ipywidgets explorer above the cell is the one to use there) and
  the JSON.  It is deterministic (the element's id is a hash of the content,
  the JSON is written with sorted keys), so nbval compares it.
- ``image/png``: a still of the starting picture with the line of
  :data:`robolib.widgets.STILL_NOTE`, for formats without JavaScript (the PDF).
  Drawing it is most of an explorer's cost in the kernel, and a live kernel
  has no use for it (JupyterLab shows the HTML), so it is drawn only when the
  environment variable :data:`STILLS` is set, as ``tools/execute_notebooks.py``
  sets it when it stores the outputs the PDF is built from.
- ``text/plain``: one fixed sentence (:data:`TEXT`).

Chapter modules build their explorers with :func:`web_explorer` (``fk_web``
in :mod:`robolib.widgets.kinematics`, ``pd_web`` in
:mod:`robolib.widgets.control` ...).
"""

from __future__ import annotations

import hashlib
import html
import io
import json
import math
import os
import textwrap
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from . import STILL_NOTE, figure_to_png

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from ..kinematics import SerialArm

__all__ = ["WebExplorer", "web_explorer", "still_png", "slider", "table_slider", "arm_data", "arm_dynamics_data",
           "joint_sliders", "renard_series", "setting_text", "TEXT", "MARKER", "KINDS"]

#: The plain-text representation of every explorer (what nbval and a terminal see).
TEXT = "Explorer (computes in the page of the HTML book, without a kernel; shown as HTML)"

#: The class that marks an explorer in a page; the Sphinx extension looks for it.
MARKER = "robolib-explorer"

#: The kinds ``explorers.js`` knows, one per explorer.
#: The environment variable that asks for each explorer's PNG still (any value but "" or "0").
STILLS = "ROBOLIB_STILLS"

KINDS = ("fk", "ik_planar", "ik_puma", "rotation", "ellipse", "torque", "via", "pd", "force", "threshold", "filter")

#: What the page says where the JavaScript module is not loaded (JupyterLab, a notebook viewer).
FALLBACK = (
    "This explorer computes in the page of the HTML book. "
    "In JupyterLab, use the live explorer of the cell above instead."
)


def _plain(x):
    """``x`` with numpy scalars and arrays as Python numbers and lists; non-finite floats are refused."""
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return _plain(x.tolist())
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    if isinstance(x, (float, np.floating)):
        v = float(x)
        if not math.isfinite(v):
            raise ValueError(f"explorer data must be finite numbers, got {v}")
        return v + 0.0  # no -0.0
    if x is None or isinstance(x, str):
        return x
    raise TypeError(f"explorer data must be numbers, strings, lists or dicts, got {type(x).__name__}")


def _json(data) -> str:
    """Deterministic JSON that is safe inside ``<script>``: sorted keys, no spaces, ``<`` escaped."""
    text = json.dumps(_plain(data), sort_keys=True, separators=(",", ":"), ensure_ascii=False, allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


class WebExplorer:
    """An explorer for the HTML book: its data as JSON, a PNG still, and a fixed plain-text line.

    Made by :func:`web_explorer`.  Jupyter shows it through ``_repr_html_``;
    the book's ``explorers.js`` turns that HTML into sliders, a drawing and a
    readout computed in the page.  The PDF shows the still.

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`: which explorer ``explorers.js`` builds.
    data : dict
        What it needs, JSON-serialisable (numpy values are converted).
    title : str
        A short name, shown above the explorer and naming its group of controls.
    caption : str
        What the explorer shows and how to use it: the text description for
        readers who cannot see the drawing.
    still : bytes, optional
        A PNG of the starting picture, for formats without JavaScript.

    Attributes
    ----------
    kind, data, title, caption, still
    uid : str
        The element's id, ``rx-`` and a hash of the content.

    Examples
    --------
    >>> e = WebExplorer("pd", {"m": 1.0, "b": 1}, "PD gains", "Two sliders.")
    >>> repr(e) == TEXT, e._repr_png_() is None
    (True, True)
    >>> html = e._repr_html_()
    >>> 'class="robolib-explorer"' in html, 'data-kind="pd"' in html, '{"b":1,"m":1.0}' in html
    (True, True, True)
    >>> e.uid == WebExplorer("pd", {"b": 1, "m": 1.0}, "PD gains", "Two sliders.").uid  # same content, same id
    True
    """

    def __init__(self, kind: str, data: dict, title: str, caption: str, still: bytes | None = None) -> None:
        if kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
        if not str(title).strip() or not str(caption).strip():
            raise ValueError("an explorer needs a title and a caption (its text description), got an empty one")
        self.kind, self.title, self.caption, self.still = kind, str(title), str(caption), still
        self.data = _plain(dict(data))
        self.json = _json(self.data)
        digest = hashlib.sha1("\n".join([kind, self.title, self.caption, self.json]).encode()).hexdigest()
        self.uid = "rx-" + digest[:10]

    @property
    def html(self) -> str:
        """The output's HTML: title, caption, fallback line and the JSON, in one ``div``."""
        u = self.uid
        return (
            f'<div class="{MARKER}" id="{u}" data-kind="{self.kind}" role="group" '
            f'aria-labelledby="{u}-title" aria-describedby="{u}-desc">\n'
            f'<p class="{MARKER}-title" id="{u}-title"><strong>{html.escape(self.title)}</strong></p>\n'
            f'<p class="{MARKER}-caption" id="{u}-desc">{html.escape(self.caption)}</p>\n'
            f'<p class="{MARKER}-fallback"><em>{html.escape(FALLBACK)}</em></p>\n'
            f'<script type="application/json" class="{MARKER}-data">{self.json}</script>\n'
            "</div>"
        )

    def _repr_html_(self):
        return self.html

    def _repr_png_(self):
        return self.still

    def __repr__(self):
        return TEXT


def still_png(fig: Figure, setting: str, dpi: float = 72, colors: int = 96) -> bytes:
    """A PNG of ``fig`` with the :data:`~robolib.widgets.STILL_NOTE` line under it, in a small palette.

    The figure is cropped to its tight box; the note says where the sliders
    are (``setting``).  The picture is reduced to ``colors`` colours, which
    makes it several times smaller than a full-colour PNG; it is only the
    PDF's picture of an explorer.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Any figure with a canvas; it is left as it was (the note is removed again).
    setting : str
        Where the sliders are, e.g. ``"θ1 = 30°, θ2 = 40°"``.
    dpi : float, optional
    colors : int, optional
        Size of the palette (2 to 256).

    Returns
    -------
    bytes
        A PNG (palette image).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(3, 2)); _ = fig.add_subplot().plot([0, 1], [0, 1])
    >>> png = still_png(fig, "x = 1")
    >>> png[:8] == b"\\x89PNG\\r\\n\\x1a\\n", len(fig.texts)
    (True, 0)
    """
    from matplotlib.transforms import Bbox
    from PIL import Image

    if fig.canvas is None or not hasattr(fig.canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    # Measure the tight box at the still's own resolution: text is wider at a low dpi, where glyphs snap to pixels.
    old_dpi = fig.dpi
    fig.set_dpi(dpi)
    fig.canvas.draw()
    box = fig.get_tightbbox(fig.canvas.get_renderer()).padded(0.08)
    fig.set_dpi(old_dpi)
    width, height = fig.get_size_inches()
    # The note, wrapped to the picture's width (about 15 characters of 9 pt italic per inch).
    chars = max(30, int(box.width * 15))
    lines = [textwrap.fill(part, chars) for part in STILL_NOTE.format(setting).split("\n")]
    text = "\n".join(lines)
    note = fig.text((box.x0 + 0.05) / width, (box.y0 - 0.12) / height, text,
                    ha="left", va="top", fontsize=9, style="italic", color="0.3")
    try:
        bottom = box.y0 - 0.25 - 0.16 * text.count("\n")
        png = figure_to_png(fig, dpi, Bbox.from_extents(box.x0, bottom, box.x1, box.y1))
    finally:
        note.remove()
    image = Image.open(io.BytesIO(png)).convert("RGB").quantize(colors=int(colors), dither=Image.Dither.NONE)
    buf = io.BytesIO()
    image.save(buf, format="png", optimize=True)
    return buf.getvalue()


def web_explorer(kind: str, data: dict, title: str, caption: str, still_figure: Figure | None = None,
                 setting: str = "", dpi: float = 72) -> WebExplorer:
    """A :class:`WebExplorer`, with its still drawn from ``still_figure`` (then closed if it is pyplot's).

    Parameters
    ----------
    kind : str
        One of :data:`KINDS`.
    data : dict
        The JSON data of the explorer.
    title, caption : str
        As :class:`WebExplorer`.
    still_figure : matplotlib.figure.Figure, optional
        The starting picture, for the PNG still; None for no still.  It is
        drawn only when :data:`STILLS` is set in the environment.
    setting : str, optional
        Where the sliders start, for the still's note.
    dpi : float, optional
        Resolution of the still.

    Returns
    -------
    WebExplorer

    Examples
    --------
    >>> e = web_explorer("pd", {"m": 1.0}, "PD gains", "Two sliders and a plot.")
    >>> e.still is None, e.kind
    (True, 'pd')

    With a figure, the still is drawn when :data:`STILLS` asks for it:

    >>> import os, matplotlib; matplotlib.use("Agg")
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(3, 2)); _ = fig.add_subplot().plot([0, 1], [0, 1])
    >>> os.environ[STILLS] = "1"
    >>> web_explorer("pd", {"m": 1.0}, "PD gains", "A plot.", fig).still[:4] == b"\\x89PNG"
    True
    >>> del os.environ[STILLS]
    >>> web_explorer("pd", {"m": 1.0}, "PD gains", "A plot.", fig).still is None
    True
    """
    still = None
    if still_figure is not None:
        try:
            if os.environ.get(STILLS, "") not in ("", "0"):
                still = still_png(still_figure, setting, dpi)
        finally:
            import matplotlib.pyplot as plt

            if getattr(still_figure, "number", None) is not None and plt.fignum_exists(still_figure.number):
                plt.close(still_figure)  # a pyplot figure: not shown again by the notebook
    return WebExplorer(kind, data, title, caption, still)


def slider(name: str, label: str, lo: float, hi: float, step: float, value: float, unit: str = "",
           digits: int | None = None) -> dict:
    """One slider's description for ``explorers.js``: a native ``<input type="range">`` with a label.

    Parameters
    ----------
    name : str
        The key the page's readout and the tests use (``"q1"``, ``"kp"``).
    label : str
        The visible label, with its unit, e.g. ``"θ1 (deg)"``.
    lo, hi, step, value : float
        Range, step and starting value, in the slider's unit.
    unit : str, optional
        The unit a screen reader says after the value (``"degrees"``, ``"m"``).
    digits : int, optional
        Decimals shown beside the slider; default from ``step``.

    Returns
    -------
    dict

    Examples
    --------
    >>> slider("q1", "θ1 (deg)", -180, 180, 1, 30, "degrees")["digits"]
    0
    >>> slider("x", "x (m)", -0.2, 0.2, 0.001, 0.1, "m")["digits"]
    3
    """
    if not lo <= hi or step <= 0:
        raise ValueError(f"slider {name!r}: need lo <= hi and step > 0, got {lo}, {hi}, {step}")
    if digits is None:
        digits = max(0, -int(math.floor(math.log10(step) + 1e-9)))
    # no rounding noise in the page's range (-0.22, not -0.22000000000000003)
    lo, hi = round(float(lo), 9), round(float(hi), 9)
    # On the slider's grid lo + k step, as the browser would snap it.
    value = min(max(float(lo) + round((float(value) - lo) / step) * step, float(lo)), float(hi))
    return {"name": name, "label": label, "min": float(lo), "max": float(hi), "step": float(step),
            "value": round(value, digits), "unit": unit, "digits": int(digits)}


def table_slider(name: str, label: str, values: Sequence[float], value: float, unit: str = "", digits: int = 0) -> dict:
    """A slider over a table of values (a logarithmic series, say): the range input holds the index.

    The page shows ``values[index]`` beside the slider and tells screen
    readers that number with its unit; the explorer computes with it.  Use it
    where round numbers on a logarithmic scale matter (k_e = 5000 N/m exactly),
    which a slider over log10 values cannot give.

    Parameters
    ----------
    name : str
        The key the page's readout and the tests use.
    label : str
        The visible label, with its unit, e.g. ``"k_e (N/m)"``.
    values : sequence of float
        The values in slider order, at least 2, increasing.
    value : float
        The starting value: the nearest of ``values``.
    unit : str, optional
        The unit a screen reader says after the value.
    digits : int, optional
        Decimals shown beside the slider.

    Returns
    -------
    dict
        As :func:`slider` (``min`` 0, ``max`` len(values) - 1, ``step`` 1, ``value``
        the starting index), with ``scale = "table"`` and the ``values``.

    Raises
    ------
    ValueError
        If there are fewer than 2 values, or they do not increase.

    Examples
    --------
    >>> s = table_slider("ke", "k_e (N/m)", [1000, 2000, 5000, 10000], 5000, "newtons per metre")
    >>> s["min"], s["max"], s["value"], s["values"][s["value"]], s["scale"]
    (0.0, 3.0, 2, 5000.0, 'table')
    >>> table_slider("x", "x (m)", [1.0, 1.0], 1.0)
    Traceback (most recent call last):
        ...
    ValueError: slider 'x': need at least 2 increasing values, got [1.0, 1.0]
    """
    vals = [float(v) for v in values]
    if len(vals) < 2 or any(b <= a for a, b in zip(vals, vals[1:])) or not all(map(math.isfinite, vals)):
        raise ValueError(f"slider {name!r}: need at least 2 increasing values, got {vals}")
    index = int(np.argmin([abs(v - float(value)) for v in vals]))
    return {"name": name, "label": label, "min": 0.0, "max": float(len(vals) - 1), "step": 1.0, "value": index,
            "unit": unit, "digits": int(digits), "scale": "table", "values": vals}


def renard_series(lo: float, hi: float, per_decade: int = 10) -> list:
    """The preferred numbers (Renard series R5, R10, R20: 1, 1.25, 1.6, 2, 2.5, ...) from ``lo`` to ``hi``.

    Round numbers evenly spaced on a logarithmic scale, for :func:`table_slider`.

    Parameters
    ----------
    lo, hi : float
        The ends, > 0; each is included when it is one of the series' numbers.
    per_decade : {5, 10, 20}, optional
        How many numbers per factor of ten.

    Returns
    -------
    list of float

    Raises
    ------
    ValueError
        For an unknown ``per_decade`` or ends that are not 0 < lo < hi.

    Examples
    --------
    >>> renard_series(100, 1000)
    [100.0, 125.0, 160.0, 200.0, 250.0, 315.0, 400.0, 500.0, 630.0, 800.0, 1000.0]
    >>> renard_series(1, 10, 5)
    [1.0, 1.6, 2.5, 4.0, 6.3, 10.0]
    """
    base = {5: (1, 1.6, 2.5, 4, 6.3), 10: (1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8),
            20: (1, 1.12, 1.25, 1.4, 1.6, 1.8, 2, 2.24, 2.5, 2.8, 3.15, 3.55, 4, 4.5, 5, 5.6, 6.3, 7.1, 8, 9)}
    if per_decade not in base:
        raise ValueError(f"per_decade must be 5, 10 or 20, got {per_decade!r}")
    if not 0 < lo < hi:
        raise ValueError(f"need 0 < lo < hi, got lo = {lo}, hi = {hi}")
    out = []
    for e in range(math.floor(math.log10(lo)) - 1, math.ceil(math.log10(hi)) + 1):
        for b in base[per_decade]:
            v = float(f"{b * 10.0 ** e:.6g}")
            if lo * (1 - 1e-12) <= v <= hi * (1 + 1e-12):
                out.append(v)
    return out


def arm_data(arm: SerialArm) -> dict:
    """The arm as ``explorers.js`` reads it: the modified DH table, joint types, tool and joint limits.

    Parameters
    ----------
    arm : robolib.kinematics.SerialArm

    Returns
    -------
    dict
        ``dh``: rows (alpha_{i-1}, a_{i-1}, d_i, theta_i) in rad and m (Craig
        eq. 3.6); ``joints``: ``"R"`` or ``"P"`` per joint; ``tool``: ^N_T T
        as a 4 x 4 list, or None; ``qlim``: (lower, upper) per joint in rad or
        m, None where there is no limit.

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> d = arm_data(planar_2link(1.0, 0.5))
    >>> d["dh"], d["joints"], d["tool"][0], d["qlim"]
    ([[0.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]], 'RR', [1.0, 0.0, 0.0, 0.5], [[None, None], [None, None]])
    """
    from .._validate import check_arm

    check_arm(arm)
    qlim = [[float(v) if np.isfinite(v) else None for v in row] for row in arm.qlim]
    return {
        "dh": arm.dh_table().tolist(),
        "joints": arm.joint_types,
        "tool": None if arm.tool is None else arm.tool.tolist(),
        "qlim": qlim,
    }


def arm_dynamics_data(arm: SerialArm) -> dict:
    """:func:`arm_data` with each link's mass properties, for the page's Newton-Euler.

    Parameters
    ----------
    arm : robolib.kinematics.SerialArm

    Returns
    -------
    dict
        :func:`arm_data`'s keys, and ``mass`` (kg per link), ``com`` (the
        centre of mass in the link's frame, m, per link) and ``inertia`` (the
        3 x 3 inertia tensor about the centre of mass in the link's frame,
        kg m^2, per link, row by row as 9 numbers).

    Examples
    --------
    >>> from robolib.models import planar_2link
    >>> d = arm_dynamics_data(planar_2link(1.0, 0.5, 2.0, 1.0))
    >>> d["mass"], d["com"], d["inertia"][0][:3]
    ([2.0, 1.0], [[1.0, 0.0, 0.0], [0.5, 0.0, 0.0]], [0.0, 0.0, 0.0])
    """
    out = arm_data(arm)
    out["mass"] = [float(link.mass) for link in arm.links]
    out["com"] = [[float(c) for c in link.com] for link in arm.links]
    out["inertia"] = [[float(c) for c in np.asarray(link.inertia).ravel()] for link in arm.links]
    return out


def joint_sliders(arm: SerialArm, q0: ArrayLike) -> list:
    """One slider per joint: revolute in degrees (step 1) over the limits or +-180, prismatic in m (step 0.005).

    Parameters
    ----------
    arm : robolib.kinematics.SerialArm
    q0 : array_like
        The starting joint values, shape (n,), rad or m.

    Returns
    -------
    list of dict
        :func:`slider` descriptions named ``q1``, ``q2``, ...

    Examples
    --------
    >>> from robolib.models import puma560
    >>> [(s["label"], s["min"], s["max"], s["value"]) for s in joint_sliders(puma560(), np.zeros(6))[:2]]
    [('θ1 (deg)', -160.0, 160.0, 0.0), ('θ2 (deg)', -225.0, 45.0, 0.0)]
    """
    out = []
    for i, (link, (lo, hi), q) in enumerate(zip(arm.links, arm.qlim, np.asarray(q0, dtype=float))):
        if link.is_revolute:
            lo = float(np.degrees(lo)) if np.isfinite(lo) else -180.0
            hi = float(np.degrees(hi)) if np.isfinite(hi) else 180.0
            out.append(slider(f"q{i + 1}", f"θ{i + 1} (deg)", lo, hi, 1.0, float(np.degrees(q)), "degrees"))
        else:
            lo = float(lo) if np.isfinite(lo) else -1.0
            hi = float(hi) if np.isfinite(hi) else 1.0
            out.append(slider(f"q{i + 1}", f"d{i + 1} (m)", lo, hi, 0.005, float(q), "m"))
    return out


def setting_text(sliders: Sequence[dict]) -> str:
    """Where the sliders stand, for a still's note: ``"θ1 = 30°, θ2 = 40°"``.

    Parameters
    ----------
    sliders : sequence of dict
        As made by :func:`slider` or :func:`table_slider`; each label ends in
        its unit in parentheses, ``"θ1 (deg)"``, and degrees are written ``°``.

    Returns
    -------
    str
        ``name = value unit`` for each slider, with the slider's own decimals.

    Examples
    --------
    >>> setting_text([slider("q1", "θ1 (deg)", -180, 180, 1, 30), slider("x", "x (m)", -1, 1, 0.001, 0.25)])
    'θ1 = 30°, x = 0.250 m'
    >>> setting_text([table_slider("ke", "k_e (N/m)", [1000, 5000], 5000)])
    'k_e = 5000 N/m'
    """
    parts = []
    for s in sliders:
        name, _, unit = s["label"].partition(" (")
        unit = unit.rstrip(")")
        v = s["values"][int(s["value"])] if s.get("scale") == "table" else s["value"]
        value = f"{v:.{s['digits']}f}"
        parts.append(f"{name} = {value}°" if unit == "deg" else f"{name} = {value} {unit}".rstrip())
    return ", ".join(parts)
