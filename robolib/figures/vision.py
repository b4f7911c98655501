"""The drawings of the robot-vision chapter: cameras, images, histograms and signals.

Each function draws on the axes (or figure) it is given and returns what it
drew, so that a test can check the drawing without looking at pixels.  The
acquisition schematics (:func:`vidicon_schematic`, :func:`raster_scan`,
:func:`ccd_readout`) are the book's own sketches of what Niku's Sec. 8.5
describes; the others lay out the chapter's computed images and signals.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import matplotlib.patches as mpatches
import numpy as np
from matplotlib.axes import Axes
from numpy.typing import ArrayLike

from ..plotting import check_axes

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from matplotlib.image import AxesImage

__all__ = [
    "show_image",
    "vidicon_schematic",
    "raster_scan",
    "ccd_readout",
    "parts_found",
    "otsu_panels",
    "square_wave_panels",
    "pixel_row_panels",
]


def show_image(ax: Axes, img: ArrayLike, title: str = "", **kw) -> AxesImage:
    """Show an image on ``ax`` without ticks; a gray image on the 0-255 scale unless told otherwise.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    img : array_like
        (h, w) gray levels or (h, w, 3) RGB.
    title : str, optional
    **kw
        Passed to ``imshow`` (``vmax=1`` for a binary image, ``cmap`` ...).

    Returns
    -------
    matplotlib.image.AxesImage

    Raises
    ------
    TypeError
        If ``ax`` is not an Axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> im = show_image(ax, np.zeros((4, 5)), "black")
    >>> im.get_clim(), ax.get_title(), ax.axison
    ((0.0, 255.0), 'black', False)
    >>> plt.close(fig)
    """
    ax = check_axes(ax)
    img = np.asarray(img)
    if img.ndim == 2:
        kw = {"cmap": "gray", "vmin": 0, "vmax": 255, **kw}
    im = ax.imshow(img, interpolation="nearest", **kw)
    ax.set_title(title, fontsize=11)
    ax.set_axis_off()
    return im


def vidicon_schematic(ax: Axes) -> dict:
    """A side view of a vidicon tube (Niku Fig. 8.2, our drawing).

    From left to right: the scene, the lens, the target (a transparent
    metallic film in front of a photoconductive mosaic), two pairs of
    deflection plates, and the electron gun; the beam runs from the gun
    through the plates to one spot of the mosaic, and the film is wired to
    a load resistor across which the output voltage V = I R is read.

    Parameters
    ----------
    ax : matplotlib.axes.Axes

    Returns
    -------
    dict
        The labelled parts: ``"film"``, ``"mosaic"``, ``"lens"``, ``"gun"``,
        ``"plates"`` (four patches), ``"beam"`` (a Line2D) and ``"labels"`` (texts).

    Raises
    ------
    TypeError
        If ``ax`` is not an Axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> parts = vidicon_schematic(ax)
    >>> len(parts["plates"]), any("mosaic" in t.get_text() for t in parts["labels"])
    (4, True)
    >>> plt.close(fig)
    """
    ax = check_axes(ax)
    labels = []

    def label(x, y, text, **kw):
        labels.append(ax.text(x, y, text, **{"fontsize": 9.5, "ha": "center", **kw}))

    # the scene: an arrow-shaped object, and rays through the lens that turn it upside down
    ax.annotate("", xy=(0.6, 4.4), xytext=(0.6, 2.6), arrowprops=dict(arrowstyle="-|>", lw=2.5, color="tab:green"))
    label(0.6, 1.9, "scene")
    lens = mpatches.Ellipse((2.4, 3.3), 0.45, 3.0, facecolor="lightblue", edgecolor="k")
    ax.add_patch(lens)
    label(2.4, 1.35, "lens")
    for y_obj, y_img in [(4.4, 1.95), (2.6, 3.95)]:
        ax.plot([0.6, 2.4, 4.45], [y_obj, 3.3 + (y_obj - 3.3) * 0.1, y_img], color="tab:green", lw=0.8, ls="--")
    # the target: film and mosaic
    film = mpatches.Rectangle((4.45, 1.2), 0.12, 4.2, facecolor="gold", edgecolor="k")
    mosaic = mpatches.Rectangle((4.57, 1.2), 0.28, 4.2, facecolor="0.75", edgecolor="k", hatch="....")
    ax.add_patch(film)
    ax.add_patch(mosaic)
    label(3.3, 5.75, "transparent\nmetallic film")
    label(5.9, 5.75, "photoconductive\nmosaic")
    # deflection plates: one pair above and below the beam (up-down), one pair seen end-on (left-right)
    plates = [
        mpatches.Rectangle((7.2, 4.0), 1.1, 0.14, facecolor="tab:blue"),
        mpatches.Rectangle((7.2, 2.45), 1.1, 0.14, facecolor="tab:blue"),
        mpatches.Rectangle((8.8, 3.55), 0.9, 0.45, facecolor="none", edgecolor="tab:purple", lw=1.5),
        mpatches.Rectangle((8.8, 2.6), 0.9, 0.45, facecolor="none", edgecolor="tab:purple", lw=1.5, hatch="///"),
    ]
    for p in plates:
        ax.add_patch(p)
    label(7.75, 4.45, "up-down\nplates", color="tab:blue")
    label(9.25, 4.25, "left-right\nplates", color="tab:purple", va="bottom")
    # the electron gun and its beam, bent by the plates towards one spot of the mosaic
    gun = mpatches.FancyBboxPatch((10.2, 2.85), 1.5, 0.8, boxstyle="round,pad=0.05", facecolor="0.9", edgecolor="k")
    ax.add_patch(gun)
    label(10.95, 3.25, "electron\ngun", va="center")
    xs = np.linspace(4.85, 10.2, 60)
    beam_y = 3.25 + 0.75 * np.clip((9.0 - xs) / 4.15, 0, 1) ** 1.5
    (beam,) = ax.plot(xs, beam_y, color="tab:red", lw=2)
    ax.annotate("", xy=(4.9, beam_y[0]), xytext=(5.6, beam_y[6]), arrowprops=dict(arrowstyle="-|>", color="tab:red"))
    label(6.4, 4.35, "electron beam", color="tab:red")
    # the output: the film wired through a load resistor
    ax.plot([4.51, 4.51, 6.6], [1.2, 0.5, 0.5], color="k", lw=1.2)
    zig_x = np.linspace(6.6, 7.8, 9)
    ax.plot(zig_x, 0.5 + 0.15 * np.array([0, 1, -1, 1, -1, 1, -1, 1, 0]), color="k", lw=1.2)
    ax.plot([7.8, 9.0], [0.5, 0.5], color="k", lw=1.2)
    label(7.2, 0.0, "load resistor: output voltage V = I R", va="top")
    t = np.linspace(9.2, 11.8, 80)
    ax.plot(t, 0.5 + 0.35 * np.sin(7 * t) * np.cos(1.3 * t), color="k", lw=1)
    label(10.5, 0.0, "voltage vs time", va="top", fontsize=9)
    ax.set(xlim=(0, 12), ylim=(-0.6, 6.4), aspect="equal")
    ax.set_axis_off()
    return {"film": film, "mosaic": mosaic, "lens": lens, "gun": gun, "plates": plates, "beam": beam, "labels": labels}


def raster_scan(ax: Axes, n_lines: int = 12) -> dict:
    """An interlaced raster scan (Niku Fig. 8.3, our drawing).

    ``n_lines`` gently sloping lines, the odd ones solid (field 1) and the
    even ones dashed (field 2), dotted diagonals for the beam's quick return
    within a field, and a curved arrow for the return to the top between
    the fields.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    n_lines : int, optional
        How many scan lines to draw (an even number >= 4).

    Returns
    -------
    dict
        ``"lines"``: the scan lines, ``"returns"``: the dotted returns,
        ``"labels"``: the texts.

    Raises
    ------
    TypeError
        If ``ax`` is not an Axes or ``n_lines`` not an integer.
    ValueError
        If ``n_lines`` is odd or below 4.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> drawn = raster_scan(ax, 8)
    >>> len(drawn["lines"]), len(drawn["returns"]), drawn["lines"][1].get_linestyle()
    (8, 6, '--')
    >>> plt.close(fig)
    """
    ax = check_axes(ax)
    if isinstance(n_lines, bool) or not isinstance(n_lines, (int, np.integer)):
        raise TypeError(f"n_lines must be an integer, got {type(n_lines).__name__} {n_lines!r}")
    if n_lines < 4 or n_lines % 2:
        raise ValueError(f"n_lines must be an even number >= 4, got {n_lines}")
    colours, styles = ["tab:blue", "tab:orange"], ["-", "--"]
    lines, returns, labels = [], [], []
    for i in range(n_lines):
        field = i % 2
        lines += ax.plot([0, 10], [-i, -i - 0.4], color=colours[field], lw=2, ls=styles[field])
        if i + 2 < n_lines:  # the quick return to the left, within a field
            returns += ax.plot([10, 0], [-i - 0.4, -i - 2], color=colours[field], lw=0.8, ls=":", alpha=0.6)
    bottom = -(n_lines - 2) - 0.4
    ax.annotate("", xy=(-0.3, -1), xytext=(10.2, bottom),
                arrowprops=dict(arrowstyle="-|>", color="0.45", lw=1.3, ls="--", connectionstyle="arc3,rad=-0.25"))
    labels.append(ax.text(11, -1.2, "field 1: lines 1, 3, 5 ...", color="tab:blue", fontsize=11))
    labels.append(ax.text(11, -2.6, "field 2: lines 2, 4, 6 ...", color="tab:orange", fontsize=11))
    labels.append(ax.text(11, -0.45 * n_lines, "grey arrow: the beam's return to the top\nbetween the fields",
                          fontsize=10, color="0.3"))
    labels.append(ax.text(11, -0.78 * n_lines, "two fields make one picture", fontsize=10))
    ax.set(xlim=(-1, 18), ylim=(-n_lines - 0.5, 0.8))
    ax.set_axis_off()
    return {"lines": lines, "returns": returns, "labels": labels}


def ccd_readout(ax_chip: Axes, ax_signal: Axes, charges: ArrayLike) -> dict:
    """How a CCD is read (Niku Fig. 8.4 and 8.5(a), our drawing).

    Left: the chip.  Each photosite (a square, its charge drawn as a dot
    whose area grows with it) has a light-shielded vertical shift register
    beside its column (dark strips); the registers move the charges down one
    row at a time into a horizontal register, which clocks them one by one
    to the output amplifier.  Right: the output, one voltage sample per
    photosite in the order read, the bottom row first.

    Parameters
    ----------
    ax_chip, ax_signal : matplotlib.axes.Axes
    charges : array_like
        (rows, cols) non-negative charges, at most 8 x 8, largest 1 or less.

    Returns
    -------
    dict
        ``"sites"`` (the photosite patches), ``"registers"`` (the shielded
        strips, vertical then horizontal), ``"samples"``: the voltages in
        the order read, shape (rows * cols,).

    Raises
    ------
    TypeError
        If an axes is not an Axes.
    ValueError
        If ``charges`` is not 2-D with at most 8 rows and columns, or has a
        value outside [0, 1].

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, (a, b) = plt.subplots(1, 2)
    >>> out = ccd_readout(a, b, [[0.1, 0.2], [0.3, 0.4]])
    >>> len(out["sites"]), len(out["registers"]), out["samples"].tolist()  # bottom row first
    (4, 3, [0.3, 0.4, 0.1, 0.2])
    >>> plt.close(fig)
    """
    ax_chip, ax_signal = check_axes(ax_chip, "ax_chip"), check_axes(ax_signal, "ax_signal")
    q = np.asarray(charges, dtype=float)
    if q.ndim != 2 or not (1 <= q.shape[0] <= 8 and 1 <= q.shape[1] <= 8):
        raise ValueError(f"charges must be a (rows, cols) array of at most 8 x 8, got shape {q.shape}")
    if not np.all((q >= 0) & (q <= 1)):
        raise ValueError("charges must lie in [0, 1]")
    rows, cols = q.shape
    sites, registers = [], []
    for c in range(cols):
        x = 1.6 * c
        reg = mpatches.Rectangle((x + 1.0, 0.0), 0.35, 1.2 * rows, facecolor="0.3", edgecolor="k")
        ax_chip.add_patch(reg)
        registers.append(reg)
        for r in range(rows):
            y = 1.2 * (rows - 1 - r) + 0.1
            site = mpatches.Rectangle((x, y), 1.0, 1.0, facecolor="lightyellow", edgecolor="k")
            ax_chip.add_patch(site)
            sites.append(site)
            ax_chip.add_patch(mpatches.Circle((x + 0.5, y + 0.5), 0.45 * np.sqrt(q[r, c]), color="tab:blue"))
            ax_chip.annotate("", xy=(x + 1.12, y + 0.5), xytext=(x + 0.88, y + 0.5),
                             arrowprops=dict(arrowstyle="->", color="tab:red", lw=1))
        ax_chip.annotate("", xy=(x + 1.17, -0.55), xytext=(x + 1.17, 0.35),
                         arrowprops=dict(arrowstyle="->", color="w", lw=1.2))
    width = 1.6 * cols
    hreg = mpatches.Rectangle((0.0, -1.0), width, 0.6, facecolor="0.3", edgecolor="k")
    ax_chip.add_patch(hreg)
    registers.append(hreg)
    ax_chip.annotate("", xy=(width + 0.9, -0.7), xytext=(width - 0.1, -0.7),
                     arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=1.5))
    ax_chip.add_patch(mpatches.Polygon([[width + 0.9, -1.1], [width + 0.9, -0.3], [width + 1.6, -0.7]],
                                       facecolor="w", edgecolor="k"))
    ax_chip.text(width + 1.25, -1.35, "amplifier:\noutput", ha="center", va="top", fontsize=9)
    ax_chip.text(width / 2, -1.35, "horizontal shift register (shielded)", ha="center", va="top", fontsize=9)
    ax_chip.text(width / 2, 1.2 * rows + 0.25, "photosites (dot: charge) and shielded vertical registers",
                 ha="center", va="bottom", fontsize=9)
    ax_chip.set(xlim=(-0.3, width + 2.0), ylim=(-2.3, 1.2 * rows + 1.0), aspect="equal")
    ax_chip.set_axis_off()
    samples = q[::-1].ravel()  # the bottom row reaches the horizontal register first
    k = np.arange(samples.size)
    markers, stems, base = ax_signal.stem(k, samples, basefmt=" ")
    for r in range(1, rows):
        ax_signal.axvline(r * cols - 0.5, color="0.6", ls=":", lw=1)
    ax_signal.set(xlabel="sample (time, one per photosite)", ylabel="output voltage", ylim=(0, 1.1),
                  title="the output: a voltage sampled in time")
    return {"sites": sites, "registers": registers, "samples": samples}


def parts_found(axes: Sequence[Axes], scene: ArrayLike, binary: ArrayLike, parts: list[dict]) -> list:
    """Three panels: the camera's image, the processed binary image, and the parts found, boxed and numbered.

    Parameters
    ----------
    axes : sequence of three Axes
    scene : array_like
        The gray image.
    binary : array_like
        The binary image (0 and 1).
    parts : list of dict
        From :func:`robolib.vision.find_parts` (each with a ``"bbox"``).

    Returns
    -------
    list of matplotlib.patches.Rectangle
        One box per part.

    Raises
    ------
    ValueError
        If ``axes`` does not hold three axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, axes = plt.subplots(1, 3)
    >>> len(parts_found(axes, np.zeros((8, 8)), np.zeros((8, 8)), [{"bbox": (1, 1, 3, 3)}]))
    1
    >>> plt.close(fig)
    """
    axes = list(np.ravel(axes))
    if len(axes) != 3:
        raise ValueError(f"axes must hold three axes, got {len(axes)}")
    show_image(axes[0], scene, "the camera's image")
    show_image(axes[1], binary, "processed: median filter and threshold", vmax=1)
    show_image(axes[2], scene, "analysed: the parts found")
    boxes = []
    for i, p in enumerate(parts, 1):
        x, y, w, h = p["bbox"]
        boxes.append(axes[2].add_patch(mpatches.Rectangle((x - 3, y - 3), w + 6, h + 6, fill=False,
                                                          color="tab:orange", lw=2)))
        axes[2].text(x - 3, y - 5, str(i), color="k", fontsize=9, va="bottom",
                     bbox=dict(boxstyle="square,pad=0.15", facecolor="tab:orange", edgecolor="none"))
    return boxes


def otsu_panels(
    fig: Figure,
    image: ArrayLike,
    hist: ArrayLike,
    sigma_b: ArrayLike,
    t_otsu: int,
    tries: tuple[int, int] = (70, 200),
) -> dict:
    """The histogram with Otsu's criterion over it, and the binary images at three thresholds.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    image : array_like
        The gray image (``uint8``).
    hist : array_like
        Its 256 counts.
    sigma_b : array_like
        The between-class variance for t = 0..255.
    t_otsu : int
        The chosen threshold.
    tries : tuple of two int, optional
        A low and a high threshold to show beside Otsu's.

    Returns
    -------
    dict
        ``"hist"`` (the histogram axes), ``"criterion"`` (its twin) and
        ``"binary"`` (the three image axes).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> img = np.repeat(np.array([[10, 200]], np.uint8), 4, axis=0)
    >>> out = otsu_panels(plt.figure(), img, np.bincount(img.ravel(), minlength=256), np.zeros(256), 10)
    >>> [ax.get_title() for ax in out["binary"]]
    ['t = 70', 't = 10 (Otsu)', 't = 200']
    >>> plt.close("all")
    """
    gs = fig.add_gridspec(2, 3)
    ax = fig.add_subplot(gs[0, :])
    ax.stairs(hist, np.arange(257) - 0.5, fill=True, color="tab:blue", label="histogram")
    ax.set(xlim=(-1, 256), xlabel="gray level", ylabel="pixels")
    ax2 = ax.twinx()
    ax2.plot(np.arange(256), sigma_b, color="tab:red", lw=2, ls="-", label="between-class variance")
    ax2.set_ylabel("$\\sigma_B^2(t)$ (red line)", color="tab:red")
    ax2.grid(False)
    ax.axvline(t_otsu, color="k", ls="--")
    ax.text(t_otsu + 3, np.max(hist) * 0.9, f"Otsu: t = {t_otsu}")
    binary_axes = []
    for col, t in enumerate([tries[0], t_otsu, tries[1]]):
        a = fig.add_subplot(gs[1, col])
        show_image(a, (np.asarray(image) > t).astype(np.uint8), f"t = {t}" + (" (Otsu)" if t == t_otsu else ""),
                   vmax=1)
        binary_axes.append(a)
    fig.subplots_adjust(hspace=0.42, wspace=0.05)
    return {"hist": ax, "criterion": ax2, "binary": binary_axes}


def square_wave_panels(
    ax_time: Axes,
    ax_freq: Axes,
    series: Callable[[np.ndarray, int], np.ndarray],
    n: ArrayLike,
    amplitude: ArrayLike,
) -> list:
    """The notes' Fig. 8.7: partial sums of sin(nt)/n over two periods, and the spectrum as stems.

    Parameters
    ----------
    ax_time, ax_freq : matplotlib.axes.Axes
    series : callable
        ``series(t, n_max)``, e.g. :func:`robolib.vision.square_wave_series`.
    n, amplitude : array_like
        The harmonics and their amplitudes, drawn as stems.

    Returns
    -------
    list of matplotlib.lines.Line2D
        The partial sums for n up to 1, 3, 7 and 15, then the pi/4 square wave.

    Raises
    ------
    TypeError
        If ``ax_time`` or ``ax_freq`` is not matplotlib Axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from robolib.vision import square_wave_series, square_wave_terms
    >>> fig, (a, b) = plt.subplots(1, 2)
    >>> [l.get_linestyle() for l in square_wave_panels(a, b, square_wave_series, *square_wave_terms(15))]
    ['-', '-.', '--', '-', ':']
    >>> plt.close(fig)
    """
    ax_time, ax_freq = check_axes(ax_time, "ax_time"), check_axes(ax_freq, "ax_freq")
    tt = np.linspace(0, 4 * np.pi, 1200)
    lines = []
    for n_max, colour, ls in [(1, "0.6", "-"), (3, "tab:blue", "-."), (7, "tab:orange", "--"), (15, "tab:red", "-")]:
        label = "sin t" if n_max == 1 else f"odd n up to {n_max}"
        lines += ax_time.plot(tt, series(tt, n_max), color=colour, ls=ls, lw=2 if n_max < 15 else 2.5, label=label)
    lines += ax_time.plot(tt, np.pi / 4 * np.sign(np.sin(tt)), ":", color="k", lw=1.2, label="±π/4 square wave")
    ax_time.set(xlabel="t (rad)", ylabel="f(t)", title="time domain")
    ax_time.legend(fontsize=9, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=3)
    ax_freq.stem(n, amplitude, basefmt=" ")
    ax_freq.set(xlabel="frequency n", ylabel="amplitude 1/n", xticks=n, title="frequency domain, n up to 15")
    return lines


def pixel_row_panels(
    ax_signal: Axes,
    ax_rebuilt: Axes,
    pixels: ArrayLike,
    row: ArrayLike,
    rebuilt: dict,
    noise: int = 136,
    edges: tuple[int, ...] = (134, 141),
) -> list:
    """The notes' Fig. 8.8-8.9: a row of pixels as bars, and its rebuilds from the first harmonics.

    Parameters
    ----------
    ax_signal, ax_rebuilt : matplotlib.axes.Axes
    pixels, row : array_like
        The pixel numbers and their gray levels.
    rebuilt : dict
        Number of harmonics -> the rebuilt row.
    noise : int, optional
        The pixel to mark as noise.
    edges : tuple of int, optional
        The pixels to mark as edges.

    Returns
    -------
    list of matplotlib.lines.Line2D
        One per rebuilt row, in the order of ``rebuilt``.

    Raises
    ------
    TypeError
        If ``ax_signal`` or ``ax_rebuilt`` is not matplotlib Axes.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from robolib.vision import pixel_row, fourier_reconstruct
    >>> p, r = pixel_row()
    >>> fig, (a, b) = plt.subplots(1, 2)
    >>> [l.get_marker() for l in pixel_row_panels(a, b, p, r, {k: fourier_reconstruct(r, k) for k in (2, 4, 8)})]
    ['s', 'o', '^']
    >>> plt.close(fig)
    """
    ax_signal, ax_rebuilt = check_axes(ax_signal, "ax_signal"), check_axes(ax_rebuilt, "ax_rebuilt")
    pixels, row = np.asarray(pixels), np.asarray(row, dtype=float)
    at = lambda p: row[pixels == p][0]  # noqa: E731
    ax_signal.bar(pixels, row, color="0.55", width=0.8)
    ax_signal.annotate("noise", xy=(noise, at(noise)), xytext=(noise + 1.5, at(noise) - 18),
                       arrowprops=dict(arrowstyle="->"), color="tab:red")
    for k, p in enumerate(edges):
        ax_signal.annotate("edge", xy=(p, at(p) + 3), xytext=(p - 1.3 if k == 0 else p + 0.3, 140),
                           arrowprops=dict(arrowstyle="->"), color="tab:blue")
    ax_signal.set(xlabel="pixel (row 9)", ylabel="gray level", ylim=(0, 300),
                  title=f"(a) the signal, pixels {pixels[0]}-{pixels[-1]}", xticks=pixels[1::3])
    ax_rebuilt.bar(pixels, row, color="0.85", width=0.8, label="signal")
    styles = ["-", "-", ":"]
    markers = ["s", "o", "^"]
    colours = ["tab:blue", "tab:red", "k"]
    lines = []
    for j, (n_h, values) in enumerate(rebuilt.items()):
        lines += ax_rebuilt.plot(pixels, values, marker=markers[j % 3], color=colours[j % 3], ls=styles[j % 3],
                                 lw=2 if j == 1 else 1.3, ms=4, label=f"mean + {n_h} harmonics")
    ax_rebuilt.set(xlabel="pixel", ylim=(0, 300), title="(b) rebuilt from the first harmonics",
                   xticks=pixels[1::3])
    ax_rebuilt.legend(fontsize=8.5, loc="upper left", ncol=2)
    return lines
