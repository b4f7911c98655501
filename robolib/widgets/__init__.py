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
checks its numbers against robolib's.  This is the one way to make a
kernel-free explorer; this module itself holds only what the stills share
(:func:`figure_to_png` and :data:`STILL_NOTE`) and what the live explorers
share (:class:`Blit`, the fast redraw of a figure's moving parts).

Chapter-specific explorers (``fk_explorer``, ``pd_explorer``,
``threshold_explorer`` ...) live in the submodules, each a live ipywidgets
version and a kernel-free counterpart, and are also reachable from here.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matplotlib.artist import Artist
    from matplotlib.figure import Figure
    from matplotlib.text import Text
    from matplotlib.transforms import Bbox

__all__ = ["figure_to_png", "STILL_NOTE", "Blit", "FigureView"]


class Blit:
    """A live explorer's figure redrawn fast: only its moving artists, over a bitmap of everything else.

    The first :meth:`png` renders the figure once without the moving artists
    (and with the title's text emptied, so that its place above the axes is
    kept) and keeps that bitmap; every call restores it, draws the moving
    artists and the title over it, and encodes the PNG with OpenCV.  Call
    :meth:`reset` when something in the bitmap changes, such as an axis limit.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        A figure on an Agg canvas.
    title : matplotlib.text.Text
        The title, whose text changes from frame to frame.
    moving : sequence of matplotlib.artist.Artist
        The artists that change, each on an axes of ``fig``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
    >>> from matplotlib.figure import Figure
    >>> fig = Figure(figsize=(2, 1), dpi=50); _ = FigureCanvasAgg(fig); ax = fig.add_subplot()
    >>> line, = ax.plot([0, 1], [0, 1]); title = ax.set_title("a")
    >>> blit = Blit(fig, title, [line])
    >>> first = blit.png()
    >>> _ = line.set_ydata([1, 0]); title.set_text("b")
    >>> second = blit.png()
    >>> first[1:4], second != first, int.from_bytes(second[16:20], "big")  # 2 in at 50 dpi
    (b'PNG', True, 100)
    """

    def __init__(self, fig: Figure, title: Text, moving: Sequence[Artist]) -> None:
        self.fig, self.title, self.moving = fig, title, tuple(moving)
        self._background = None

    def reset(self) -> None:
        """Forget the bitmap: the next :meth:`png` renders the still parts again.

        Examples
        --------
        After an axis limit changes, the bitmap must be made again:

        >>> import matplotlib; matplotlib.use("Agg")
        >>> from matplotlib.backends.backend_agg import FigureCanvasAgg
        >>> from matplotlib.figure import Figure
        >>> fig = Figure(figsize=(2, 1), dpi=50); _ = FigureCanvasAgg(fig); ax = fig.add_subplot()
        >>> line, = ax.plot([0, 1], [0, 1]); blit = Blit(fig, ax.set_title("a"), [line])
        >>> _ = blit.png(); _ = ax.set_ylim(0, 2)
        >>> blit.reset()
        >>> blit.png() == Blit(fig, ax.title, [line]).png()  # as if drawn from scratch
        True
        """
        self._background = None

    def png(self) -> bytes:
        """The whole figure as PNG bytes, with the moving artists as they are now.

        Returns
        -------
        bytes
            A PNG of figsize times dpi pixels.

        Examples
        --------
        The first call renders everything; its size is the figure's:

        >>> import matplotlib; matplotlib.use("Agg")
        >>> import matplotlib.pyplot as plt
        >>> fig, ax = plt.subplots(figsize=(2, 1), dpi=50)
        >>> png = Blit(fig, ax.set_title("a"), ax.plot([0, 1], [0, 1])).png()
        >>> plt.close(fig)
        >>> png[1:4], int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")  # 2 x 1 in at 50 dpi
        (b'PNG', 100, 50)
        """
        import cv2
        import numpy as np

        canvas = self.fig.canvas
        if self._background is None:
            text = self.title.get_text()
            self.title.set_text("")  # an empty, visible title keeps its place above the axes
            for a in self.moving:
                a.set_visible(False)
            canvas.draw()
            self._background = canvas.copy_from_bbox(self.fig.bbox)
            for a in self.moving:
                a.set_visible(True)
            self.title.set_text(text)
        canvas.restore_region(self._background)
        for a in (*self.moving, self.title):
            a.axes.draw_artist(a)
        rgba = np.asarray(canvas.buffer_rgba())
        return cv2.imencode(".png", cv2.cvtColor(rgba, cv2.COLOR_RGBA2BGR))[1].tobytes()


class FigureView:
    """A view that owns a matplotlib figure ``self.fig`` and gives it as PNG bytes.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from robolib.models import planar_2link
    >>> from robolib.widgets.dynamics import EllipseView, TorqueView
    >>> png = EllipseView(planar_2link(1.0, 1.0), figsize=(2.0, 2.0)).png(dpi=50)
    >>> png[1:4], int.from_bytes(png[16:20], "big")  # 2 in at 50 dpi
    (b'PNG', 100)
    >>> png = TorqueView(planar_2link(1.0, 1.0), [0.0, 0.0], duration=0.1, figsize=(3, 2)).png(dpi=50)
    >>> int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    (150, 100)
    """

    fig = None

    def png(self, dpi: float = 80) -> bytes:
        """The figure as PNG bytes (:func:`figure_to_png`).

        Parameters
        ----------
        dpi : float, optional
            Pixels per inch.

        Returns
        -------
        bytes
            A PNG of the whole figure, figsize times ``dpi`` pixels.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> from robolib.models import planar_2link
        >>> from robolib.widgets.dynamics import EllipseView
        >>> png = EllipseView(planar_2link(1.0, 1.0), figsize=(2.0, 1.5)).png(dpi=40)
        >>> int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")  # 2 x 1.5 in at 40 dpi
        (80, 60)
        """
        return figure_to_png(self.fig, dpi)


def figure_to_png(fig: Figure, dpi: float = 72, bbox_inches: Bbox | None = None) -> bytes:
    """The figure as PNG bytes, without the software tag that changes between versions.

    By default the whole canvas is rendered; ``bbox_inches`` (a matplotlib
    ``Bbox`` in inches) crops it, as :func:`robolib.widgets.web.still_png`
    crops an explorer's still to the drawing and its note.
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


#: The line under an explorer's PNG still, where the book has no JavaScript (the PDF).
STILL_NOTE = "A still of an interactive slider, at {}.\nMove it in the HTML book or in JupyterLab."


# The chapter explorers live beside each other in submodules; they are also
# reachable here (``from robolib.widgets import fk_explorer``), loaded on first use
# so that importing robolib.widgets stays cheap.
_EXPLORERS = {
    "WebExplorer": "web",
    "web_explorer": "web",
    "rotation_explorer": "transforms",
    "rotation_web": "transforms",
    "fk_explorer": "kinematics",
    "fk_web": "kinematics",
    "ik_explorer": "kinematics",
    "ik_web": "kinematics",
    "puma_ik_explorer": "kinematics",
    "puma_ik_web": "kinematics",
    "ellipse_explorer": "dynamics",
    "ellipse_web": "dynamics",
    "torque_explorer": "dynamics",
    "torque_web": "dynamics",
    "via_explorer": "trajectory",
    "via_web": "trajectory",
    "pd_explorer": "control",
    "pd_web": "control",
    "force_explorer": "force",
    "force_web": "force",
    "threshold_explorer": "vision",
    "threshold_web": "vision",
    "filter_explorer": "vision",
    "filter_web": "vision",
}


def __getattr__(name):
    if name in _EXPLORERS:
        import importlib

        return getattr(importlib.import_module(f".{_EXPLORERS[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(list(globals()) + list(_EXPLORERS))
