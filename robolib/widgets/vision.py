"""Vision explorers: a threshold slider and a filter-cutoff slider, live and kernel-free.

The live versions compose their pictures with numpy and encode them with
OpenCV instead of redrawing a matplotlib figure, so one slider move on a
640 x 480 image costs a few milliseconds: a lookup table turns the gray image
into the binary one, and the histogram is two pre-drawn bitmaps (the bars
below and above the cut) joined at the cut.  :func:`threshold_web` and
:func:`filter_web` are the HTML book's kernel-free versions: they put the
image's pixels into the page as JSON, and ``book/assets/explorers.js``
thresholds and filters them there (a 2-D FFT of any size), with no kernel.
Their PNG still for the PDF draws the same content with matplotlib.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import cv2
import numpy as np
from numpy.typing import ArrayLike

from .. import vision as vis

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = [
    "ThresholdExplorer",
    "threshold_explorer",
    "FilterExplorer",
    "filter_explorer",
    "threshold_web",
    "filter_web",
]

_BELOW = (150, 90, 40)  # BGR: a dark blue for the levels that become 0
_ABOVE = (40, 160, 240)  # BGR: orange for the levels that become 1
_CUT = (40, 40, 220)  # BGR: red


def _png(img):
    ok, buf = cv2.imencode(".png", img, [cv2.IMWRITE_PNG_COMPRESSION, 1])
    if not ok:  # pragma: no cover - OpenCV always encodes a uint8 array
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()


class ThresholdExplorer:
    """Binary image and histogram for any threshold t, as PNG bytes (see :func:`threshold_explorer`).

    The histogram picture is drawn once in two colours (levels that become 0
    in blue, those that become 1 in orange); each threshold only picks the
    columns of one or the other and marks the cut in red (Niku Sec. 8.6).

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray image, shape (h, w).
    hist_height : int, optional
        Height of the histogram's plot area in pixels (24 more hold the axis labels).
    bar_width : int, optional
        Width of each gray level's bar in pixels: the histogram is 256 bar_width wide.

    Attributes
    ----------
    gray : numpy.ndarray
        The image.
    hist : numpy.ndarray
        Its :func:`robolib.vision.histogram`, shape (256,).
    otsu : int
        Its :func:`robolib.vision.otsu_threshold`.

    Raises
    ------
    TypeError
        If ``image`` is not ``uint8``.
    ValueError
        If ``image`` is not 2-D or is empty.

    Examples
    --------
    A two-level image with ripples, half dark and half bright:

    >>> img = (np.add.outer(np.arange(8), np.arange(16)) % 5 * 6 + np.r_[[40] * 8, [170] * 8]).astype(np.uint8)
    >>> ex = ThresholdExplorer(img)
    >>> ex.otsu, ex.binary(ex.otsu)[0].tolist()
    (64, [0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1])
    """

    def __init__(self, image: ArrayLike, hist_height: int = 180, bar_width: int = 2):
        self.gray = vis.as_image(image, uint8=True)
        self.hist = vis.histogram(self.gray)
        self.otsu = vis.otsu_threshold(self.gray)
        self.bar = int(bar_width)
        H, W, pad = int(hist_height), 256 * self.bar, 24
        self._plot_h, self._pad = H, pad
        counts = self.hist.astype(float)
        top = max(np.percentile(counts[counts > 0], 99) if np.any(counts > 0) else 1.0, 1.0)
        heights = np.minimum(np.rint(counts / top * (H - 8)), H - 8).astype(int)
        rows = np.arange(H)[:, None]
        bars = np.repeat(rows >= (H - heights)[None, :], self.bar, axis=1)
        canvas = np.full((H + pad, W, 3), 255, np.uint8)
        self._below, self._above = canvas.copy(), canvas.copy()
        self._below[:H][bars] = _BELOW
        self._above[:H][bars] = _ABOVE
        for img in (self._below, self._above):
            img[H, :] = 0
            for level in (0, 64, 128, 192, 255):
                x = level * self.bar
                img[H : H + 4, min(x, W - 1)] = 0
                size = cv2.getTextSize(str(level), cv2.FONT_HERSHEY_SIMPLEX, 0.4, 1)[0][0]
                cv2.putText(
                    img,
                    str(level),
                    (int(np.clip(x - size // 2, 0, W - size)), H + 17),
                    cv2.FONT_HERSHEY_SIMPLEX,
                    0.4,
                    (0, 0, 0),
                    1,
                    cv2.LINE_AA,
                )
        self._columns = np.arange(W) // self.bar

    def binary(self, t: int) -> np.ndarray:
        """The binary image for threshold t (1 above t), via a 256-entry lookup table.

        The same as :func:`robolib.vision.threshold` for an integer t.

        Parameters
        ----------
        t : int
            The threshold, a gray level.

        Returns
        -------
        numpy.ndarray
            ``uint8`` 0/1, the image's shape.

        Examples
        --------
        >>> ex = ThresholdExplorer(np.array([[10, 100, 101, 200]], np.uint8))
        >>> ex.binary(100).tolist()
        [[0, 0, 1, 1]]
        """
        lut = (np.arange(256) > t).astype(np.uint8)
        return lut[self.gray]

    def render(self, t: int) -> tuple[bytes, bytes, float]:
        """``(binary_png, histogram_png, fraction_on)`` for threshold t.

        Parameters
        ----------
        t : int
            The threshold, clipped to 0..255.

        Returns
        -------
        binary_png : bytes
            The binary image, 0 black and 1 white, at the image's size.
        histogram_png : bytes
            The histogram, 256 bar_width by hist_height + 24 pixels, with the cut in red.
        fraction_on : float
            The fraction of pixels above t, 0 to 1.

        Examples
        --------
        >>> img = (np.add.outer(np.arange(8), np.arange(16)) % 5 * 6 + np.r_[[40] * 8, [170] * 8]).astype(np.uint8)
        >>> b, h, on = ThresholdExplorer(img).render(64)
        >>> size = lambda png: (int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big"))
        >>> size(b), size(h), on  # 16 x 8 image; 256 levels x 2 pixels wide, 180 + 24 high
        ((16, 8), (512, 204), 0.5)
        """
        t = int(np.clip(t, 0, 255))
        lut = np.where(np.arange(256) > t, 255, 0).astype(np.uint8)
        binary = cv2.LUT(self.gray, lut)
        hist = np.where((self._columns <= t)[None, :, None], self._below, self._above)
        x = min((t + 1) * self.bar, hist.shape[1] - 1)
        hist[: self._plot_h, max(x - 1, 0) : x + 1] = _CUT
        on = float(self.hist[t + 1 :].sum()) / self.gray.size
        return _png(binary), _png(hist), on


def threshold_explorer(image: ArrayLike, t: int | None = None) -> ipywidgets.VBox:
    """A live threshold slider: the binary image and the histogram with the cut marked (needs a kernel).

    Starts at Otsu's threshold.  Returns an ``ipywidgets.VBox``.

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray image, shape (h, w).
    t : int, optional
        The starting threshold; default Otsu's.

    Returns
    -------
    ipywidgets.VBox
        ``[IntSlider 0..255, Label, HBox([binary Image, histogram Image])]``;
        its ``explorer`` attribute is the :class:`ThresholdExplorer`.

    Raises
    ------
    TypeError, ValueError
        As :class:`ThresholdExplorer`.

    See Also
    --------
    threshold_web : the kernel-free counterpart.

    Examples
    --------
    >>> img = (np.add.outer(np.arange(8), np.arange(16)) % 5 * 6 + np.r_[[40] * 8, [170] * 8]).astype(np.uint8)
    >>> box = threshold_explorer(img)
    >>> slider, label = box.children[:2]
    >>> (slider.min, slider.max, slider.value), label.value
    ((0, 255, 64), 't = 64 (Otsu: 64); 50.0 % of the pixels are on')
    >>> slider.value = 20  # below every pixel
    >>> label.value
    't = 20 (Otsu: 64); 100.0 % of the pixels are on'
    """
    import ipywidgets as w

    ex = ThresholdExplorer(image)
    t = ex.otsu if t is None else int(t)
    slider = w.IntSlider(value=t, min=0, max=255, step=1, description="threshold", continuous_update=True)
    h, wd = ex.gray.shape
    scale = min(1.0, 480 / wd)
    img_w = w.Image(format="png", width=int(wd * scale), height=int(h * scale))
    hist_w = w.Image(format="png")
    label = w.Label()

    def update(_change=None):
        b, hist, on = ex.render(slider.value)
        img_w.value, hist_w.value = b, hist
        label.value = f"t = {slider.value} (Otsu: {ex.otsu}); {100 * on:.1f} % of the pixels are on"

    update()
    slider.observe(update, names="value")
    box = w.VBox([slider, label, w.HBox([img_w, hist_w])])
    box.explorer = ex
    return box


def _threshold_figure(ex):
    """``(fig, update)``: the binary image beside the histogram split at the cut; ``update(t)`` redraws for t."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(9.6, 3.4), dpi=72)
    FigureCanvasAgg(fig)
    ax_i, ax_h = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.15, 1]})
    im = ax_i.imshow(ex.binary(ex.otsu), cmap="gray", vmin=0, vmax=1, interpolation="nearest")
    ax_i.set_axis_off()
    edges = np.arange(257) - 0.5
    below = ax_h.stairs(ex.hist, edges, fill=True, color="tab:blue")
    above = ax_h.stairs(ex.hist, edges, fill=True, color="tab:orange")
    ax_h.set_xlim(-1, 256)
    ax_h.set_ylim(0, np.percentile(ex.hist[ex.hist > 0], 99) * 1.05)
    ax_h.set_xlabel("gray level")
    ax_h.set_ylabel("pixels")
    cut = ax_h.axvline(ex.otsu + 0.5, color="tab:red", lw=2.5)
    ax_h.axvline(ex.otsu + 0.5, color="0.3", lw=1, ls=":", label=f"Otsu's t = {ex.otsu}")
    ax_h.legend(loc="upper right")
    title = ax_i.set_title("")
    fig.tight_layout()

    def update(t):
        im.set_data(ex.binary(t))
        cut.set_xdata([t + 0.5, t + 0.5])
        low = np.arange(256) <= t
        below.set_data(np.where(low, ex.hist, 0))
        above.set_data(np.where(low, 0, ex.hist))
        on = float(ex.hist[t + 1 :].sum()) / ex.gray.size
        title.set_text(f"t = {t}: {100 * on:.1f} % of the pixels on")

    return fig, update


class FilterExplorer:
    """Low-pass and high-pass results of a gray image for any cutoff, as one PNG (see :func:`filter_explorer`).

    The image's FFT is computed once; each cutoff only multiplies by the
    mask and transforms back.  The filters are those of
    :func:`robolib.vision.frequency_filter` (Niku Sec. 8.9), with Butterworth order 2.

    Parameters
    ----------
    image : array_like
        A gray image, shape (h, w), ``uint8`` or float gray levels.
    shape : {"gaussian", "ideal", "butterworth"}, optional
        The default filter shape.

    Attributes
    ----------
    gray : numpy.ndarray
        The image as float64.
    shape : str

    Raises
    ------
    TypeError, ValueError
        For an image that :func:`robolib.vision.as_image` refuses.

    Examples
    --------
    >>> from robolib import vision
    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 16))
    >>> ex = FilterExplorer(img)
    >>> bool(np.allclose(ex.filtered(0.3)[0], vision.lowpass(img, 0.3), rtol=0))
    True
    """

    def __init__(self, image: ArrayLike, shape: str = "gaussian"):
        self.gray = vis.as_image(image).astype(float)
        self.shape = shape
        h, w = self.gray.shape
        self._F = np.fft.rfft2(self.gray)
        self._r = vis._radius(h, w, True)
        self._spec = vis.spectrum(self.gray)
        self._spec = (self._spec - self._spec.min()) / (np.ptp(self._spec) or 1.0)
        self._r_full = np.fft.fftshift(vis._radius(h, w, False))

    def filtered(self, cutoff: float, shape: str | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(lowpass, highpass)`` for ``cutoff`` (a fraction of the Nyquist frequency).

        Parameters
        ----------
        cutoff : float
            In (0, 1], a fraction of the Nyquist frequency (0.5 cycles per pixel).
        shape : {"gaussian", "ideal", "butterworth"}, optional
            Default ``self.shape``.

        Returns
        -------
        lowpass, highpass : numpy.ndarray
            float64, the image's shape; highpass = image - lowpass.

        Raises
        ------
        TypeError, ValueError
            For a bad ``cutoff`` or ``shape``, as :func:`robolib.vision.frequency_filter`.

        Examples
        --------
        >>> img = np.random.default_rng(0).uniform(0, 255, (8, 16))
        >>> lp, hp = FilterExplorer(img).filtered(0.3, "ideal")
        >>> bool(np.allclose(lp + hp, img, rtol=0)), bool(abs(hp.mean()) < 1e-9)
        (True, True)
        """
        shape = shape or self.shape
        H = vis._mask(self._r, vis._check_cutoff(cutoff), "lowpass", shape, 2)
        lp = np.fft.irfft2(self._F * H, s=self.gray.shape)
        return lp, self.gray - lp

    def panels(self, cutoff: float, shape: str | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Three uint8 pictures: the low-pass image, the high-pass image (0 shown as mid-gray), the spectrum kept.

        The high-pass picture is 128 + 2 highpass, clipped; the spectrum is the
        normalised :func:`robolib.vision.spectrum`, dimmed to 30 % where the
        low-pass filter removes it.

        Parameters
        ----------
        cutoff : float
            In (0, 1], a fraction of the Nyquist frequency.
        shape : {"gaussian", "ideal", "butterworth"}, optional
            Default ``self.shape``.

        Returns
        -------
        lowpass, highpass, spectrum : numpy.ndarray
            ``uint8``, the image's shape each.

        Examples
        --------
        >>> a, b, c = FilterExplorer(np.full((8, 16), 90.0)).panels(0.3)
        >>> a.dtype.name, a.shape, int(a.max()), int(b.max())  # a flat image: unchanged, and no high-pass
        ('uint8', (8, 16), 90, 128)
        """
        shape = shape or self.shape
        lp, hp = self.filtered(cutoff, shape)
        keep = vis._mask(self._r_full, vis._check_cutoff(cutoff), "lowpass", shape, 2)
        spec = self._spec * (0.3 + 0.7 * keep)
        to8 = lambda x: np.clip(np.rint(x), 0, 255).astype(np.uint8)  # noqa: E731
        return to8(lp), to8(128 + 2 * hp), to8(255 * spec)

    def render(self, cutoff: float, shape: str | None = None) -> bytes:
        """The three panels side by side as PNG bytes.

        Parameters
        ----------
        cutoff : float
            In (0, 1], a fraction of the Nyquist frequency.
        shape : {"gaussian", "ideal", "butterworth"}, optional
            Default ``self.shape``.

        Returns
        -------
        bytes
            A gray PNG, 3 w + 16 pixels wide (two 8-pixel gaps) and h high.

        Examples
        --------
        >>> png = FilterExplorer(np.zeros((8, 16))).render(0.3)
        >>> int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
        (64, 8)
        """
        a, b, c = self.panels(cutoff, shape)
        gap = np.full((a.shape[0], 8), 255, np.uint8)
        return _png(np.hstack([a, gap, b, gap, c]))


def filter_explorer(image: ArrayLike, cutoff: float = 0.2, shape: str = "gaussian") -> ipywidgets.VBox:
    """A live cutoff slider for the frequency-domain filters (needs a kernel).

    Shows the low-pass result, the high-pass result and the part of the
    spectrum the low-pass filter keeps.  Returns an ``ipywidgets.VBox``.

    Parameters
    ----------
    image : array_like
        A gray image, shape (h, w), ``uint8`` or float gray levels.
    cutoff : float, optional
        The starting cutoff, a fraction of the Nyquist frequency.
    shape : {"gaussian", "ideal", "butterworth"}, optional
        The starting filter shape; a menu switches it.

    Returns
    -------
    ipywidgets.VBox
        ``[HBox([cutoff slider, shape menu]), Label, Image]``; the slider is
        logarithmic, from 0.01 to 1; its ``explorer`` attribute is the :class:`FilterExplorer`.

    Raises
    ------
    TypeError, ValueError
        For an image that :func:`robolib.vision.as_image` refuses, or a bad
        ``cutoff`` or ``shape`` (also the ipywidgets' own errors for a value
        outside their range or options).

    See Also
    --------
    filter_web : the kernel-free counterpart.

    Examples
    --------
    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 16))
    >>> box = filter_explorer(img)
    >>> slider, menu = box.children[0].children
    >>> (slider.base, slider.min, slider.max, slider.value), menu.options  # 10^-2 to 10^0
    ((10.0, -2.0, 0.0, 0.2), ('ideal', 'gaussian', 'butterworth'))
    >>> image = box.children[2]
    >>> before = image.value
    >>> menu.value = "ideal"
    >>> image.value != before
    True
    """
    import ipywidgets as w

    ex = FilterExplorer(image, shape)
    slider = w.FloatLogSlider(
        value=cutoff, base=10, min=-2, max=0, step=0.02, description="cutoff", readout_format=".3f"
    )
    kind = w.Dropdown(options=list(vis.FILTER_SHAPES), value=shape, description="filter")
    img = w.Image(format="png")
    label = w.Label("low-pass | high-pass (mid-gray = 0) | spectrum kept by the low-pass filter")

    def update(_change=None):
        img.value = ex.render(slider.value, kind.value)

    update()
    slider.observe(update, names="value")
    kind.observe(update, names="value")
    box = w.VBox([w.HBox([slider, kind]), label, img])
    box.explorer = ex
    return box


def _filter_figure(ex, shape, cutoff):
    """``(fig, update)``: low-pass and high-pass images and the two gains over the spectrum.

    ``update(cutoff)`` redraws them.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10.0, 3.0), dpi=72)
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 3, gridspec_kw={"width_ratios": [1, 1, 1.1]})
    lp, hp = ex.filtered(cutoff)
    ims = [
        axes[0].imshow(lp, cmap="gray", vmin=0, vmax=255),
        axes[1].imshow(128 + 2 * hp, cmap="gray", vmin=0, vmax=255),
    ]
    for ax, t in zip(axes, ("low-pass", "high-pass (gray = 0)")):
        ax.set_title(t)
        ax.set_axis_off()
    # the image's spectrum, averaged over rings of equal frequency, behind the two filters
    r_bins = np.linspace(0, np.sqrt(2), 60)
    which = np.digitize(ex._r_full.ravel(), r_bins) - 1
    ring = np.bincount(which, ex._spec.ravel(), len(r_bins)) / np.maximum(np.bincount(which, minlength=len(r_bins)), 1)
    ax = axes[2]
    ring = (ring - ring.min()) / (np.ptp(ring) or 1.0)
    ax.fill_between(r_bins, ring, color="0.85", label="image spectrum")
    r = np.linspace(0, np.sqrt(2), 300)
    (line_lp,) = ax.plot(r, np.ones_like(r), color="tab:blue", lw=2.5, label="low-pass H")
    (line_hp,) = ax.plot(r, np.zeros_like(r), color="tab:orange", lw=2.5, label="high-pass H")
    ax.set_xlim(0, np.sqrt(2))
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("frequency / Nyquist")
    ax.legend(loc="upper right", fontsize=9)
    sup = fig.suptitle(f"{shape} filters, cutoff = 1 of the Nyquist frequency")
    fig.tight_layout()

    def update(cutoff):
        lp, hp = ex.filtered(cutoff, shape)
        ims[0].set_data(lp)
        ims[1].set_data(128 + 2 * hp)
        H = vis._mask(r, cutoff, "lowpass", shape, 2)
        line_lp.set_ydata(H)
        line_hp.set_ydata(1 - H)
        sup.set_text(f"{shape} filters, cutoff = {cutoff:g} of the Nyquist frequency")

    return fig, update


def _pixels(gray):
    """A uint8 gray image as the page reads it: width, height and the rows' bytes in base64."""
    import base64

    gray = np.ascontiguousarray(gray, dtype=np.uint8)
    return {"width": int(gray.shape[1]), "height": int(gray.shape[0]),
            "pixels": base64.b64encode(gray.tobytes()).decode("ascii")}


def threshold_web(
    image: ArrayLike, t: int | None = None, title: str | None = None, caption: str | None = None
) -> WebExplorer:
    """Kernel-free threshold slider, computed in the page on the image's own pixels.

    The HTML book's counterpart of :func:`threshold_explorer`.  The image's
    pixels go into the JSON (base64 bytes); the page computes the histogram
    (:func:`robolib.vision.histogram`) once and, on every move, the binary image
    (:func:`robolib.vision.threshold`: 1 above t) and how many pixels are on,
    and redraws the histogram with the cut marked.

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray image, shape (h, w).  Every pixel is sent to the page
        (4/3 of a byte each), so keep it small: 320 x 240 is 100 kB.
    t : int, optional
        The starting threshold; default Otsu's (:func:`robolib.vision.otsu_threshold`).
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"threshold"``: one slider, 0 to 255.

    Raises
    ------
    TypeError, ValueError
        As :class:`ThresholdExplorer`; a ``ValueError`` also for a ``t`` that
        is not a whole gray level from 0 to 255.

    Examples
    --------
    >>> img = (np.add.outer(np.arange(8), np.arange(16)) % 5 * 6 + np.r_[[40] * 8, [170] * 8]).astype(np.uint8)
    >>> e = threshold_web(img)
    >>> e.data["width"], e.data["height"], e.data["otsu"], e.data["sliders"][0]["value"]
    (16, 8, 64, 64.0)
    >>> threshold_web(img, t=100.5)
    Traceback (most recent call last):
        ...
    ValueError: t must be a whole gray level from 0 to 255, got 100.5
    """
    from .._validate import as_scalar
    from .web import slider, web_explorer

    ex = ThresholdExplorer(image)
    if t is not None:
        level = as_scalar(t, "t")
        if level != int(level) or not 0 <= level <= 255:
            raise ValueError(f"t must be a whole gray level from 0 to 255, got {t}")
    t = ex.otsu if t is None else int(t)
    h, w = ex.gray.shape
    data = {
        **_pixels(ex.gray), "otsu": int(ex.otsu),
        "sliders": [slider("t", "threshold t (gray level)", 0, 255, 1, t, "")],
        "labelImage": f"The binary image, {w} by {h} pixels: white where the gray level is above the threshold",
        "labelHistogram": "The image's histogram of gray levels, the levels at or below the threshold in blue and "
                          "those above it in orange, with the cut as a red line and Otsu's threshold dotted",
    }
    title = title or "Thresholding, computed in the page"
    caption = caption or (
        f"A slider sets the threshold t, a gray level from 0 to 255. Left, the {w} by {h} image made binary: "
        "white where a pixel is brighter than t, black elsewhere. Right, the image's histogram, the levels that "
        "become black in blue and those that become white in orange, with the cut in red and Otsu's threshold "
        "dotted. Below, how many pixels are above t. All computed in the page from the image's pixels."
    )
    fig, update = _threshold_figure(ex)
    update(t)
    return web_explorer("threshold", data, title, caption, fig, f"t = {t}")


def filter_web(
    image: ArrayLike,
    cutoff: float = 0.2,
    shape: str = "gaussian",
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free frequency-domain filters, computed in the page: a cutoff slider and a shape menu.

    The HTML book's counterpart of :func:`filter_explorer`.  The image's pixels
    go into the JSON; the page takes their 2-D Fourier transform once (an FFT
    of any size, mixed radix) and, on every move, multiplies it by the mask of
    :func:`robolib.vision.frequency_filter` (ideal, Gaussian or Butterworth of
    order 2) and transforms back: the low-pass image, the high-pass image and
    the part of the spectrum the low-pass filter keeps.

    Parameters
    ----------
    image : array_like
        A gray image, shape (h, w), ``uint8`` (every pixel is sent to the page).
    cutoff : float, optional
        The starting cutoff, a fraction of the Nyquist frequency in [0.01, 1].
    shape : {"gaussian", "ideal", "butterworth"}, optional
        The starting filter shape.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"filter"``: a logarithmic cutoff slider (its value is log10 of
        the cutoff, from -2 to 0) and a menu of shapes.

    Raises
    ------
    TypeError, ValueError
        For an image that is not ``uint8`` gray, a cutoff outside [0.01, 1] or an unknown shape.

    Examples
    --------
    >>> img = (np.add.outer(np.arange(8), np.arange(16)) * 8).astype(np.uint8)
    >>> e = filter_web(img, cutoff=0.1)
    >>> e.data["sliders"][0]["value"], e.data["shapes"], e.data["order"]
    (-1.0, ['ideal', 'gaussian', 'butterworth'], 2)
    """
    from .web import slider, web_explorer

    gray = vis.as_image(image, uint8=True)
    cutoff = vis._check_cutoff(cutoff)
    if not 0.01 <= cutoff:
        raise ValueError(f"cutoff must be at least 0.01 (the slider's lower end), got {cutoff:g}")
    if shape not in vis.FILTER_SHAPES:
        raise ValueError(f"shape must be one of {vis.FILTER_SHAPES}, got {shape!r}")
    ex = FilterExplorer(gray, shape)
    h, w = gray.shape
    data = {
        **_pixels(gray), "shape": shape, "shapes": list(vis.FILTER_SHAPES), "order": 2,
        "sliders": [dict(slider("cutoff", "cutoff (of Nyquist)", -2.0, 0.0, 0.02, float(np.log10(cutoff)), ""),
                         scale="log10", digits=3)],
        "labelLow": f"The image after the low-pass filter, {w} by {h} pixels",
        "labelHigh": "The image after the high-pass filter, mid-gray where it is zero",
        "labelSpectrum": (
            "The image's spectrum, zero frequency in the middle, dimmed where the low-pass filter removes it"
        ),
    }
    cutoff = 10.0 ** data["sliders"][0]["value"]  # where the page starts: on the slider's grid of log10 values
    title = title or "Frequency-domain filters, computed in the page"
    caption = caption or (
        "A slider sets the cutoff, as a fraction of the Nyquist frequency (0.5 cycles per pixel) on a logarithmic "
        "scale from 0.01 to 1, and a menu the filter's shape (ideal, Gaussian or Butterworth). The three pictures "
        "are the image after the low-pass filter, after the matching high-pass filter (mid-gray is zero), and its "
        "spectrum, dimmed where the low-pass filter removes it. Below, the cutoff and how much the low-pass filter "
        "changes the image. The page takes the image's Fourier transform and filters it itself."
    )
    fig, update = _filter_figure(ex, shape, cutoff)
    update(cutoff)
    return web_explorer("filter", data, title, caption, fig, f"{shape} filters, cutoff = {cutoff:.3f}")
