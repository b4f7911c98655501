"""Sliders: live ipywidgets in a kernel, and a kernel-free scrubber for the HTML book.

A live slider calls Python on every move, so it needs a running kernel.  The
HTML book has none; there :func:`scrubber` stands in.  It renders one picture
per value of a parameter ahead of time and embeds them, with a range input
and a few lines of inline JavaScript that swap the picture.  The output is
self-contained: it makes no network request and works offline.

Chapter-specific explorers (``fk_explorer``, ``pd_explorer``,
``threshold_explorer`` ...) are added here, each a live ipywidgets version
and a :func:`scrubber` counterpart.
"""

import base64
import hashlib
import html
import io
import json

import numpy as np

__all__ = ["scrubber", "figure_to_png", "Scrubber"]


def figure_to_png(fig, dpi=72, bbox_inches=None):
    """The figure as PNG bytes, without the software tag that changes between versions.

    By default the whole canvas is rendered; ``bbox_inches`` (a matplotlib
    ``Bbox`` in inches) crops every frame of a scrubber to one common box.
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
    """The HTML of a kernel-free slider; displays itself in a notebook."""

    def __init__(self, html_text):
        self.html = html_text

    def _repr_html_(self):
        return self.html

    def __repr__(self):
        return "Scrubber (a slider that works without a kernel; shown as HTML)"


def scrubber(fig, update, values, label, *, fmt="{:.3g}", initial=None, alt="", dpi=72):
    """A kernel-free slider over ``values``: one pre-rendered picture per value.

    ``update(value)`` redraws ``fig`` for one value of the parameter.  The
    figure is closed afterwards, so that the notebook does not also show it.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(); line, = ax.plot([0, 1], [0, 0])
    >>> s = scrubber(fig, lambda v: line.set_ydata([0, v]), [0, 1], "slope", alt="a line of varying slope")
    >>> "type=\\"range\\"" in s.html
    True
    """
    import matplotlib.pyplot as plt

    values = list(values)
    if len(values) < 2:
        raise ValueError(f"values must hold at least 2 parameter values, got {len(values)}")
    if not alt:
        raise ValueError("alt must describe the picture for readers who cannot see it, got an empty string")
    box = _common_box(fig, update, values)
    frames = []
    for v in values:
        update(v)
        frames.append("data:image/png;base64," + base64.b64encode(figure_to_png(fig, dpi, box)).decode("ascii"))
    plt.close(fig)
    start = len(values) // 2 if initial is None else int(np.argmin([abs(v - initial) for v in values]))
    labels = [fmt.format(v) for v in values]
    # A content hash, not a random id, so the same input gives the same HTML.
    uid = "scrub-" + hashlib.sha1(("".join(frames[:1]) + label + "".join(labels)).encode()).hexdigest()[:10]
    label_html = html.escape(label)
    text = f"""<div class="robolib-scrubber" id="{uid}">
<img class="robolib-scrubber-frame" src="{frames[start]}" alt="{html.escape(alt)}" style="max-width:100%">
<div><label>{label_html} <input type="range" min="0" max="{len(values) - 1}" step="1" value="{start}" aria-label="{label_html}" style="width:60%;vertical-align:middle"></label>
<output>{html.escape(labels[start])}</output></div>
<script type="application/json" class="robolib-scrubber-data">{json.dumps({"frames": frames, "labels": labels})}</script>
<script>(function () {{
  var root = document.getElementById("{uid}");
  var data = JSON.parse(root.querySelector(".robolib-scrubber-data").textContent);
  var img = root.querySelector("img"), out = root.querySelector("output");
  root.querySelector("input").addEventListener("input", function () {{
    img.src = data.frames[this.value]; out.textContent = data.labels[this.value];
  }});
}})();</script>
</div>"""
    return Scrubber(text)



# The chapter explorers live beside each other in submodules; they are also
# reachable here (``from robolib.widgets import fk_explorer``), loaded on first use
# so that importing robolib.widgets stays cheap.
_EXPLORERS = {
    "rotation_explorer": "transforms",
    "rotation_scrubber": "transforms",
    "fk_explorer": "kinematics",
    "fk_scrubber": "kinematics",
    "ik_explorer": "kinematics",
    "ik_scrubber": "kinematics",
    "puma_ik_explorer": "kinematics",
    "puma_ik_scrubber": "kinematics",
    "ellipse_explorer": "dynamics",
    "ellipse_scrubber": "dynamics",
    "torque_explorer": "dynamics",
    "torque_scrubber": "dynamics",
    "pd_explorer": "control",
    "pd_scrubber": "control",
    "threshold_explorer": "vision",
    "threshold_scrubber": "vision",
    "filter_explorer": "vision",
    "filter_scrubber": "vision",
}


def __getattr__(name):
    if name in _EXPLORERS:
        import importlib

        return getattr(importlib.import_module(f".{_EXPLORERS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_EXPLORERS))
