"""Sliders: live ipywidgets in a kernel, and kernel-free explorers for the HTML book.

A live slider calls Python on every move, so it needs a running kernel.  The
HTML book has none.  There, each chapter's explorer has a counterpart that
computes in the reader's page: ``fk_web``, ``ik_web``, ``puma_ik_web``,
``rotation_web``, ``ellipse_web``, ``torque_web``, ``via_web``, ``pd_web``,
``force_web``, ``threshold_web`` and ``filter_web`` return a
:class:`robolib.widgets.web.WebExplorer`, which holds only the data the page
needs (a DH table and mass properties, joint limits, via points, gains, an
image's pixels) as JSON, with a PNG still for the PDF.  One JavaScript module,
``book/assets/explorers.js``, ports the robolib functions they show and draws
the sliders, the picture and the live readout; ``tests/browser/test_explorers.py``
checks its numbers against robolib's.

:func:`scrubber` is the older way, kept for what is not worth computing in the
page (no chapter uses it now): it renders one picture per value of a
parameter ahead of time and embeds them, with a range input and a few lines
of inline JavaScript that swap the picture.  The output is self-contained: it
makes no network request and works offline.

Chapter-specific explorers (``fk_explorer``, ``pd_explorer``,
``threshold_explorer`` ...) live in the submodules, each a live ipywidgets
version and a kernel-free counterpart, and are also reachable from here.
"""

from __future__ import annotations

import base64
import hashlib
import html
import io
import json
from collections.abc import Callable, Sequence

import numpy as np

__all__ = ["scrubber", "frame_scrubber", "figure_to_png", "Scrubber"]


def figure_to_png(fig, dpi: float = 72, bbox_inches=None) -> bytes:
    """The figure as PNG bytes, without the software tag that changes between versions.

    By default the whole canvas is rendered; ``bbox_inches`` (a matplotlib
    ``Bbox`` in inches) crops every frame of a scrubber to one common box.
    The book style's ``savefig.bbox = "tight"`` is switched off while saving,
    so that the picture has the figure's own size.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        Any figure with a canvas (pyplot's, or a ``Figure`` on ``FigureCanvasAgg``).
    dpi : float, optional
        Pixels per inch of the PNG.
    bbox_inches : matplotlib.transforms.Bbox, optional
        The part of the figure to save, in inches; None for the whole canvas.

    Returns
    -------
    bytes
        A PNG file (RGBA), width x height = figure size in inches times ``dpi``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from matplotlib.figure import Figure
    >>> png = figure_to_png(Figure(figsize=(2, 1)), dpi=10)
    >>> png[:8] == b"\\x89PNG\\r\\n\\x1a\\n", int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    (True, 20, 10)
    >>> b"matplotlib" in png  # no version tag, so the bytes do not change with matplotlib's version
    False
    """
    import matplotlib as mpl

    buf = io.BytesIO()
    with mpl.rc_context({"savefig.bbox": "standard"}):
        fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None}, bbox_inches=bbox_inches)
    return buf.getvalue()


def _common_box(fig, update, values):
    """One crop box for all frames: the union of the tight boxes of the first, middle and last frame.

    A box fitted to each frame would make the picture jump as the slider
    moves; the whole canvas can cut off titles that stick out of it.
    """
    from matplotlib.transforms import Bbox

    boxes = []
    for v in (values[0], values[len(values) // 2], values[-1]):
        update(v)
        fig.canvas.draw()
        boxes.append(fig.get_tightbbox(fig.canvas.get_renderer()))
    return Bbox.union(boxes).padded(0.08)


class Scrubber:
    """The HTML of a kernel-free slider; displays itself in a notebook.

    Made by :func:`scrubber`.  Jupyter shows it through ``_repr_html_``;
    the PNG still (one frame with a line saying where the slider is) is what
    a format without JavaScript shows, such as the PDF of the book.  Its
    plain ``repr`` is one fixed sentence, so that stored notebook outputs do
    not hold megabytes of base64 or change between machines.

    Parameters
    ----------
    html_text : str
        The complete, self-contained HTML.
    still : bytes, optional
        A PNG of the picture the slider starts at.

    Attributes
    ----------
    html : str
    still : bytes or None

    Examples
    --------
    >>> s = Scrubber("<div>frames</div>")
    >>> s._repr_html_(), s._repr_png_(), repr(s)
    ('<div>frames</div>', None, 'Scrubber (a slider that works without a kernel; shown as HTML)')
    """

    def __init__(self, html_text: str, still: bytes | None = None):
        self.html = html_text
        self.still = still

    def _repr_html_(self):
        return self.html

    def _repr_png_(self):
        return self.still

    def __repr__(self):
        return "Scrubber (a slider that works without a kernel; shown as HTML)"


def scrubber(
    fig,
    update: Callable[[float], object],
    values: Sequence[float],
    label: str,
    *,
    fmt: str = "{:.3g}",
    initial: float | None = None,
    alt: str = "",
    dpi: float = 72,
) -> Scrubber:
    """A kernel-free slider over ``values``: one pre-rendered picture per value.

    ``update(value)`` redraws ``fig`` for one value of the parameter.  The
    figure is closed afterwards, so that the notebook does not also show it.

    Every frame is cropped to one common box, the union of the tight boxes
    of the first, middle and last frames, so that the picture does not jump
    as the slider moves.  The frames are embedded as base64 PNGs with a range
    input and a few lines of inline JavaScript: no network request, works
    offline.  The element's id is a hash of the content, so the same input
    gives the same HTML.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure that ``update`` draws on.
    update : callable
        ``update(value)`` redraws ``fig`` for one value; its return value is ignored.
    values : sequence of float
        The parameter's values, at least 2, in slider order (in whatever unit ``label`` names).
    label : str
        The slider's label, e.g. ``"θ1 (deg)"``.
    fmt : str, optional
        Format of the value shown beside the slider.
    initial : float, optional
        The value shown first (the nearest one in ``values``); default the middle one.
    alt : str
        Alt text describing the picture, for readers who cannot see it; required.
    dpi : float, optional
        Pixels per inch of each frame.

    Returns
    -------
    Scrubber
        Its ``html`` holds ``len(values)`` frames.

    Raises
    ------
    ValueError
        If there are fewer than 2 values, or ``alt`` is empty.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); line, = ax.plot([0, 1], [0, 0])
    >>> s = scrubber(fig, lambda v: line.set_ydata([0, v]), [0, 1], "slope", alt="a line of varying slope")
    >>> "type=\\"range\\"" in s.html
    True
    >>> import json, re
    >>> data = json.loads(re.search(r'robolib-scrubber-data">(.*?)</script>', s.html).group(1))
    >>> len(data["frames"]), data["labels"]  # one picture per value
    (2, ['0', '1'])
    >>> 'min="0" max="1"' in s.html, plt.fignum_exists(fig.number)  # the figure was closed
    (True, False)
    """
    import matplotlib.pyplot as plt

    values = list(values)
    try:
        if len(values) < 2:
            raise ValueError(f"values must hold at least 2 parameter values, got {len(values)}")
        if not alt:
            raise ValueError("alt must describe the picture for readers who cannot see it, got an empty string")
        box = _common_box(fig, update, values)
        frames = []
        for v in values:
            update(v)
            frames.append("data:image/png;base64," + base64.b64encode(figure_to_png(fig, dpi, box)).decode("ascii"))
        start = len(values) // 2 if initial is None else int(np.argmin([abs(v - initial) for v in values]))
        labels = [fmt.format(v) for v in values]
        still = _still(fig, update, values[start], f"{label} = {labels[start]}", dpi, box)
    finally:
        plt.close(fig)  # also when a check fails, so that no figure is left open in the notebook
    return frame_scrubber(frames, labels, label, start, alt, still)


def frame_scrubber(frames: Sequence[str], labels: Sequence[str], label: str, start: int, alt: str,
                   still: bytes | None = None) -> Scrubber:
    """The kernel-free slider over pictures already rendered: what :func:`scrubber` returns for its frames.

    Parameters
    ----------
    frames : sequence of str
        One picture per slider position, as ``data:image/png;base64,...`` URLs.
    labels : sequence of str
        The value shown beside the slider at each position.
    label : str
        The slider's label.
    start : int
        The position shown first.
    alt : str
        Alt text describing the picture.
    still : bytes, optional
        The PNG a format without JavaScript shows (the PDF).

    Returns
    -------
    Scrubber
        Its id is a hash of the content, so the same input gives the same HTML.

    Examples
    --------
    >>> s = frame_scrubber(["data:image/png;base64,AA==", "data:image/png;base64,AQ=="], ["0", "1"], "x", 1, "a dot")
    >>> 'value="1"' in s.html, s.html.count("data:image/png;base64,")
    (True, 3)
    """
    uid = "scrub-" + hashlib.sha1(("".join(frames) + label + "".join(labels)).encode()).hexdigest()[:10]
    label_html = html.escape(label)
    text = (
        f"""<div class="robolib-scrubber" id="{uid}">
<img class="robolib-scrubber-frame" src="{frames[start]}" alt="{html.escape(alt)}" style="max-width:100%">
<div><label>{label_html} <input type="range" min="0" max="{len(frames) - 1}" step="1" value="{start}" """
        f"""aria-label="{label_html}" style="width:60%;vertical-align:middle"></label>
<output>{html.escape(labels[start])}</output></div>
<script type="application/json" class="robolib-scrubber-data">"""
        f"""{json.dumps({"frames": list(frames), "labels": list(labels)})}</script>
<script>(function () {{
  var root = document.getElementById("{uid}");
  var data = JSON.parse(root.querySelector(".robolib-scrubber-data").textContent);
  var img = root.querySelector("img"), out = root.querySelector("output");
  root.querySelector("input").addEventListener("input", function () {{
    img.src = data.frames[this.value]; out.textContent = data.labels[this.value];
  }});
}})();</script>
</div>"""
    )
    return Scrubber(text, still)


#: The line under a scrubber's still frame, where the book has no JavaScript (the PDF).
STILL_NOTE = "A still of an interactive slider, at {}.\nMove it in the HTML book or in JupyterLab."


def _still(fig, update, value, setting, dpi, box):
    from matplotlib.transforms import Bbox

    update(value)
    height = fig.get_size_inches()[1]
    note = fig.text((box.x0 + 0.05) / fig.get_size_inches()[0], (box.y0 - 0.12) / height, STILL_NOTE.format(setting),
                    ha="left", va="top", fontsize=9, style="italic", color="0.3")
    try:
        return figure_to_png(fig, dpi, Bbox.from_extents(box.x0, box.y0 - 0.5, box.x1, box.y1))
    finally:
        note.remove()



# The chapter explorers live beside each other in submodules; they are also
# reachable here (``from robolib.widgets import fk_explorer``), loaded on first use
# so that importing robolib.widgets stays cheap.
_EXPLORERS = {
    "WebExplorer": "web",
    "web_explorer": "web",
    "rotation_explorer": "transforms",
    "rotation_scrubber": "transforms",
    "rotation_web": "transforms",
    "fk_explorer": "kinematics",
    "fk_scrubber": "kinematics",
    "fk_web": "kinematics",
    "ik_explorer": "kinematics",
    "ik_scrubber": "kinematics",
    "ik_web": "kinematics",
    "puma_ik_explorer": "kinematics",
    "puma_ik_scrubber": "kinematics",
    "puma_ik_web": "kinematics",
    "ellipse_explorer": "dynamics",
    "ellipse_scrubber": "dynamics",
    "ellipse_web": "dynamics",
    "torque_explorer": "dynamics",
    "torque_scrubber": "dynamics",
    "torque_web": "dynamics",
    "via_explorer": "trajectory",
    "via_web": "trajectory",
    "pd_explorer": "control",
    "pd_scrubber": "control",
    "pd_web": "control",
    "force_explorer": "force",
    "force_web": "force",
    "threshold_explorer": "vision",
    "threshold_scrubber": "vision",
    "threshold_web": "vision",
    "filter_explorer": "vision",
    "filter_scrubber": "vision",
    "filter_web": "vision",
}


def __getattr__(name):
    if name in _EXPLORERS:
        import importlib

        return getattr(importlib.import_module(f".{_EXPLORERS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_EXPLORERS))
