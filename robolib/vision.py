"""Robot vision: images, histograms, thresholds, frequency content and filters.

The notes' vision chapter follows Niku's Chapter 8 (Niku 2010): an image
is an array of pixels; a gray image becomes a binary one through its
histogram and a threshold; every signal, and every row of an image, is a sum
of sines and cosines (Sec. 8.8, the square wave of Fig. 8.7); noise and edges
are its high frequencies (Sec. 8.9, Fig. 8.8-8.9); a low-pass filter removes
noise and softens edges, a high-pass filter keeps edges and noise and drops
the slowly varying areas.

Conventions.  A gray image is a 2-D array, ``uint8`` (0-255) or float on the
same 0-255 scale; a colour image is (h, w, 3) in RGB order (matplotlib's, not
OpenCV's BGR); a binary image is a ``uint8`` array of 0s and 1s.  Filters
return float64 so that nothing is rounded or clipped on the way.

Built on OpenCV (``cv2``) and numpy.  What the chapter teaches is written out
with numpy (Otsu's criterion, the spatial filters, the frequency-domain
masks); the tests check each against OpenCV or scipy.  The spatial filters
take ``backend="opencv"`` for OpenCV's fast versions.  Nothing is
downloaded: :func:`make_scene` draws seeded synthetic scenes.

Units.  Images are measured in pixels and gray levels, not SI units:
positions and window sizes are in pixels, brightness in gray levels on the
0-255 scale, and frequencies (``cutoff``) as a fraction of the Nyquist
frequency, 0.5 cycles per pixel.  The angle ``t`` of the Fourier series is
in radians.
"""

from __future__ import annotations

import math
import numbers

import cv2
import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_float_array, as_scalar

__all__ = [
    "as_image",
    "make_scene",
    "to_gray",
    "add_gaussian_noise",
    "add_salt_pepper",
    "halftone",
    "histogram",
    "threshold",
    "between_class_variance",
    "otsu_threshold",
    "find_parts",
    "spectrum",
    "frequency_mask",
    "frequency_filter",
    "lowpass",
    "highpass",
    "correlate",
    "mean_filter",
    "median_filter",
    "gaussian_kernel",
    "gaussian_filter",
    "sobel",
    "edge_magnitude",
    "laplacian",
    "square_wave_series",
    "square_wave_terms",
    "pixel_row",
    "fourier_coefficients",
    "fourier_reconstruct",
]

#: The implementations a spatial filter can use: robolib's own numpy code, or OpenCV's.
BACKENDS = ("numpy", "opencv")
#: The low-pass profiles H(r) that :func:`frequency_mask` and :func:`frequency_filter` know.
FILTER_SHAPES = ("ideal", "gaussian", "butterworth")


# --------------------------------------------------------------------------
# input checks
# --------------------------------------------------------------------------


def as_image(
    image: ArrayLike, name: str = "image", gray: bool = True, uint8: bool = False, allow_color: bool = False
) -> np.ndarray:
    """Check an image and return it as an ndarray (not copied).

    Accepts ``uint8`` or floating arrays (float images must be finite).  With
    ``uint8=True`` only ``uint8`` is accepted (histograms and Otsu count 256
    gray levels).  ``gray=True`` wants a 2-D array; ``allow_color`` also lets
    (h, w, 3) through.  Every function of this module checks its image with it.

    Parameters
    ----------
    image : array_like
        The pixels: shape (h, w), or (h, w, 3) RGB where allowed; ``uint8``
        (gray levels 0-255) or float (same scale).  Other integer dtypes and
        ``bool`` are refused, so that a 0/1 or 16-bit image is not mistaken
        for 0-255 gray levels.
    name : str, optional
        The argument's name, used in error messages.
    gray : bool, optional
        True (default): want a 2-D gray image (or RGB with ``allow_color``).
        False: accept (h, w) or (h, w, 3).
    uint8 : bool, optional
        Accept only ``uint8``.
    allow_color : bool, optional
        With ``gray=True``, also accept an (h, w, 3) colour image.

    Returns
    -------
    numpy.ndarray
        ``np.asarray(image)``, same dtype and shape, not copied.

    Raises
    ------
    TypeError
        If ``image`` is not an array of pixels (a string, None, a scalar), is
        ``bool``, of an integer dtype other than ``uint8``, or not numeric; or,
        with ``uint8=True``, not ``uint8``.
    ValueError
        If it is empty, of the wrong shape, or a float image with NaN or
        infinite pixels.

    Examples
    --------
    >>> as_image(np.zeros((2, 3), np.uint8)).shape
    (2, 3)
    >>> as_image(np.zeros((2, 3, 3)))
    Traceback (most recent call last):
        ...
    ValueError: image must have shape (h, w), a gray image, got shape (2, 3, 3)
    >>> as_image(np.zeros((2, 3, 3)), allow_color=True).shape
    (2, 3, 3)
    >>> as_image(np.zeros((2, 2), np.int64))
    Traceback (most recent call last):
        ...
    TypeError: image must be uint8 (0-255) or float, got dtype int64
    """
    if (
        isinstance(image, (str, bytes))
        or image is None
        or not hasattr(image, "__len__") and not isinstance(image, np.ndarray)
    ):
        raise TypeError(f"{name} must be an array of pixels, got {type(image).__name__}")
    arr = np.asarray(image)
    kind = arr.dtype.kind
    if kind == "b":
        raise TypeError(f"{name} must be uint8 or float, got bool: use .astype(np.uint8) for a binary image")
    if kind == "O" or kind in "USc":
        raise TypeError(f"{name} must be uint8 or float, got dtype {arr.dtype}")
    if uint8 and arr.dtype != np.uint8:
        raise TypeError(
            f"{name} must be uint8 (gray levels 0-255), got dtype {arr.dtype}: "
            "convert with np.clip(x, 0, 255).astype(np.uint8)"
        )
    if kind in "iu" and arr.dtype != np.uint8:
        raise TypeError(f"{name} must be uint8 (0-255) or float, got dtype {arr.dtype}")
    if arr.size == 0:
        raise ValueError(f"{name} is empty: shape {arr.shape}")
    ok_color = allow_color and arr.ndim == 3 and arr.shape[2] == 3
    if gray and arr.ndim != 2 and not ok_color:
        want = "(h, w) or (h, w, 3)" if allow_color else "(h, w), a gray image"
        raise ValueError(f"{name} must have shape {want}, got shape {arr.shape}")
    if not gray and not (arr.ndim == 2 or ok_color):
        raise ValueError(f"{name} must have shape (h, w) or (h, w, 3), got shape {arr.shape}")
    if kind == "f" and not np.all(np.isfinite(arr)):
        raise ValueError(
            f"{name} must be finite, got {int(np.count_nonzero(~np.isfinite(arr)))} NaN or infinite pixels"
        )
    return arr


def _int(value, name, lo=None, hi=None):
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an integer, got {type(value).__name__} {value!r}")
    value = int(value)
    if lo is not None and value < lo or hi is not None and value > hi:
        rng = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
        raise ValueError(f"{name} must be {rng}, got {value}")
    return value


def _odd_size(size, name="size"):
    size = _int(size, name, lo=1)
    if size % 2 == 0:
        raise ValueError(f"{name} must be odd, so that the window has a centre pixel, got {size}")
    return size


def _backend(backend):
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    return backend


# --------------------------------------------------------------------------
# synthetic scenes and basic conversions
# --------------------------------------------------------------------------

_PALETTE = np.array(
    [(230, 180, 60), (90, 200, 120), (220, 110, 90), (120, 170, 230), (210, 210, 210), (240, 140, 200), (170, 230, 90)],
    dtype=float,
)


def _part_mask(kind, h, w, cx, cy, s, angle):
    m = np.zeros((h, w), np.uint8)
    if kind == "disc":
        cv2.circle(m, (cx, cy), int(s), 1, -1)
    elif kind == "washer":
        cv2.circle(m, (cx, cy), int(s), 1, -1)
        cv2.circle(m, (cx, cy), int(0.45 * s), 0, -1)
    elif kind == "bar":
        box = cv2.boxPoints(((cx, cy), (2.4 * s, 0.8 * s), angle))
        cv2.fillPoly(m, [np.round(box).astype(np.int32)], 1)
    elif kind == "plate":
        box = cv2.boxPoints(((cx, cy), (1.6 * s, 1.3 * s), angle))
        cv2.fillPoly(m, [np.round(box).astype(np.int32)], 1)
    else:  # bracket: an L of two bars
        a = np.radians(angle)
        R = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        pts = np.array([[-1, -1], [1, -1], [1, -0.45], [-0.45, -0.45], [-0.45, 1], [-1, 1]]) * s
        pts = pts @ R.T + (cx, cy)
        cv2.fillPoly(m, [np.round(pts).astype(np.int32)], 1)
    return m.astype(bool)


def make_scene(
    shape: tuple[int, int] = (480, 640),
    n_parts: int = 6,
    seed: int | None = 0,
    noise: float = 8.0,
    background: float = 60.0,
    foreground: float = 190.0,
    lighting: float = 0.0,
    color: bool = False,
    blur: float = 0.8,
    return_mask: bool = False,
) -> np.ndarray | tuple[np.ndarray, np.ndarray, int]:
    """A synthetic, seeded picture of machine parts on a plain background.

    Discs, washers, bars, plates and L-brackets, none touching another, at
    gray level ``foreground`` (give or take 15) on ``background``, seen
    through a slightly soft lens (Gaussian blur ``blur`` pixels), with a
    brightness ramp of ``lighting`` gray levels from left to right and
    Gaussian noise of standard deviation ``noise``.  ``color=True`` paints
    each part a colour and returns (h, w, 3) RGB.  Same ``seed``, same image.
    With ``return_mask`` also returns the true part mask and the number of
    parts placed (fewer than ``n_parts`` if they do not fit).

    Parameters
    ----------
    shape : tuple of int, optional
        (h, w), the image size in pixels; each side at least 16.
    n_parts : int, optional
        How many parts to try to place (>= 0); each gets 200 attempts.
    seed : int or None, optional
        Seed of ``np.random.default_rng``: the same seed gives the same image.
    noise : float, optional
        Standard deviation of the added Gaussian noise, in gray levels (>= 0).
    background, foreground : float, optional
        Gray levels (0-255) of the background and of the parts.
    lighting : float, optional
        Total rise in gray levels of a left-to-right brightness ramp (may be negative).
    color : bool, optional
        True: an (h, w, 3) RGB scene, each part in its own colour.
    blur : float, optional
        Standard deviation in pixels of the lens blur (>= 0; 0 for sharp edges).
    return_mask : bool, optional
        Also return the true part mask and the number of parts placed.

    Returns
    -------
    image : numpy.ndarray
        ``uint8``, shape (h, w), or (h, w, 3) RGB with ``color=True``.
    mask : numpy.ndarray
        Only with ``return_mask``: bool (h, w), True on the parts (before blur and noise).
    n_placed : int
        Only with ``return_mask``: the number of parts placed.

    Raises
    ------
    TypeError
        If a side of ``shape`` or ``n_parts`` is not an integer, or a level is not a real number.
    ValueError
        If ``shape`` does not have two entries, a side is below 16, ``n_parts``
        is negative, or ``noise`` or ``blur`` is negative or a value is not finite.

    Notes
    -----
    The blur is ``cv2.GaussianBlur(img, (0, 0), blur)`` on a float image, so
    OpenCV picks the window itself, about 8 ``blur`` + 1 pixels wide (see
    :func:`gaussian_filter`).

    Examples
    --------
    >>> img = make_scene((120, 160), n_parts=3, seed=1)
    >>> img.shape, img.dtype.name
    ((120, 160), 'uint8')
    >>> bool(np.array_equal(img, make_scene((120, 160), n_parts=3, seed=1)))  # same seed, same image
    True
    >>> img, mask, n = make_scene((64, 64), n_parts=2, seed=0, noise=0.0, return_mask=True)
    >>> n, mask.shape, mask.dtype.name
    (2, (64, 64), 'bool')
    """
    if len(shape) != 2:
        raise ValueError(f"shape must be (h, w), got {shape!r}")
    h, w = (_int(v, "shape", lo=16) for v in shape)
    n_parts = _int(n_parts, "n_parts", lo=0)
    noise, lighting, blur = (
        as_scalar(v, name) for v, name in ((noise, "noise"), (lighting, "lighting"), (blur, "blur"))
    )
    background, foreground = as_scalar(background, "background"), as_scalar(foreground, "foreground")
    if noise < 0 or blur < 0:
        raise ValueError(f"noise and blur must be >= 0, got noise = {noise}, blur = {blur}")
    rng = np.random.default_rng(seed)
    kinds = ("disc", "washer", "bar", "plate", "bracket")
    taken = np.zeros((h, w), bool)
    parts = []
    base = min(h, w)
    for i in range(n_parts):
        for _attempt in range(200):
            kind = kinds[(i + int(rng.integers(0, len(kinds)))) % len(kinds)]
            s = rng.uniform(0.07, 0.12) * base
            cx = int(rng.uniform(0.15 * w, 0.85 * w))
            cy = int(rng.uniform(0.15 * h, 0.85 * h))
            m = _part_mask(kind, h, w, cx, cy, s, rng.uniform(0, 180))
            grown = cv2.dilate(m.astype(np.uint8), np.ones((9, 9), np.uint8)).astype(bool)
            if (
                m.any()
                and not (grown & taken).any()
                and not (m[0].any() or m[-1].any() or m[:, 0].any() or m[:, -1].any())
            ):
                taken |= m
                parts.append((m, i))
                break
    ramp = lighting * (np.arange(w) / max(w - 1, 1) - 0.5)
    if color:
        img = np.empty((h, w, 3))
        img[:] = np.array([0.85, 0.95, 1.15]) * background
        img += ramp[None, :, None]
        for m, i in parts:
            c = _PALETTE[i % len(_PALETTE)] * (foreground / 190.0) + rng.uniform(-15, 15)
            img[m] = c + ramp[np.nonzero(m)[1]][:, None]
    else:
        img = np.full((h, w), background) + ramp[None, :]
        for m, _ in parts:
            img[m] = foreground + rng.uniform(-15, 15) + ramp[np.nonzero(m)[1]]
    if blur > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur)
    if noise > 0:
        img = img + rng.normal(0.0, noise, img.shape)
    img = np.clip(np.rint(img), 0, 255).astype(np.uint8)
    if return_mask:
        return img, taken, len(parts)
    return img


def to_gray(image: ArrayLike) -> np.ndarray:
    """A colour (h, w, 3) RGB image as gray: 0.299 R + 0.587 G + 0.114 B (ITU-R BT.601, as OpenCV).

    A gray image is returned unchanged.  ``uint8`` stays ``uint8``.

    Parameters
    ----------
    image : array_like
        RGB (h, w, 3) or gray (h, w), ``uint8`` or float gray levels (0-255).

    Returns
    -------
    numpy.ndarray
        Shape (h, w): ``uint8`` (OpenCV's ``COLOR_RGB2GRAY``, rounded in fixed
        point) for ``uint8`` input, float64 (the exact weighted sum) otherwise.

    Raises
    ------
    TypeError, ValueError
        For an image that :func:`as_image` refuses (with ``allow_color=True``).

    Warnings
    --------
    The channels are in RGB order, matplotlib's; an image read with
    ``cv2.imread`` is BGR and must be converted first.

    Examples
    --------
    >>> to_gray(np.array([[[255.0, 0.0, 0.0], [0.0, 0.0, 255.0]]])).round(3).tolist()  # pure red, pure blue
    [[76.245, 29.07]]
    >>> to_gray(np.array([[[255, 0, 0], [0, 0, 255]]], np.uint8)).tolist()
    [[76, 29]]
    """
    img = as_image(image, allow_color=True)
    if img.ndim == 2:
        return img
    if img.dtype == np.uint8:
        return cv2.cvtColor(img, cv2.COLOR_RGB2GRAY)
    return img.astype(float) @ np.array([0.299, 0.587, 0.114])


def add_gaussian_noise(image: ArrayLike, sigma: float, seed: int | None = 0) -> np.ndarray:
    """``image`` plus Gaussian noise of standard deviation ``sigma`` gray levels, rounded and clipped to uint8.

    Parameters
    ----------
    image : array_like
        Gray (h, w) or RGB (h, w, 3), ``uint8`` or float gray levels (0-255).
    sigma : float
        Standard deviation of the noise, in gray levels (>= 0).
    seed : int or None, optional
        Seed of ``np.random.default_rng``: the same seed gives the same noise.

    Returns
    -------
    numpy.ndarray
        ``uint8``, the shape of ``image``.

    Raises
    ------
    TypeError
        If ``image`` is not a valid image, or ``sigma`` is not a real number.
    ValueError
        If ``sigma`` is negative or not finite, or ``image`` is empty, of a wrong shape or not finite.

    Examples
    --------
    >>> img = np.full((4, 4), 250, np.uint8)
    >>> noisy = add_gaussian_noise(img, 20.0, seed=1)
    >>> noisy.dtype.name, int(noisy.max())  # clipped at 255
    ('uint8', 255)
    >>> bool(np.array_equal(noisy, add_gaussian_noise(img, 20.0, seed=1)))
    True
    >>> bool(np.array_equal(add_gaussian_noise(img, 0.0), img))  # no noise, no change
    True
    """
    img = as_image(image, allow_color=True)
    sigma = as_scalar(sigma, "sigma")
    if sigma < 0:
        raise ValueError(f"sigma must be >= 0, got {sigma}")
    noisy = img.astype(float) + np.random.default_rng(seed).normal(0.0, sigma, img.shape)
    return np.clip(np.rint(noisy), 0, 255).astype(np.uint8)


def add_salt_pepper(image: ArrayLike, amount: float, seed: int | None = 0) -> np.ndarray:
    """``image`` with a fraction ``amount`` of its pixels set to 0 or 255 at random (impulse noise).

    Each pixel is hit with probability ``amount``; a hit pixel turns black or
    white with equal chance.  The input is not modified.

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray (h, w) image.
    amount : float
        The probability in [0, 1] that a pixel is hit.
    seed : int or None, optional
        Seed of ``np.random.default_rng``.

    Returns
    -------
    numpy.ndarray
        ``uint8``, shape (h, w): a noisy copy.

    Raises
    ------
    TypeError
        If ``image`` is not ``uint8``, or ``amount`` is not a real number.
    ValueError
        If ``amount`` is outside [0, 1], or ``image`` has a wrong shape or is empty.

    Examples
    --------
    >>> img = np.full((8, 8), 128, np.uint8)
    >>> set(np.unique(add_salt_pepper(img, 1.0)).tolist()) <= {0, 255}  # every pixel hit: black or white
    True
    >>> bool(np.array_equal(add_salt_pepper(img, 0.0), img))
    True
    """
    img = np.array(as_image(image, uint8=True), copy=True)
    amount = as_scalar(amount, "amount")
    if not 0 <= amount <= 1:
        raise ValueError(f"amount must be a fraction in [0, 1], got {amount}")
    rng = np.random.default_rng(seed)
    hit = rng.random(img.shape) < amount
    img[hit] = np.where(rng.random(int(hit.sum())) < 0.5, 0, 255)
    return img


def halftone(image: ArrayLike, cell: int = 8) -> np.ndarray:
    """Print-style halftone of a gray image: one dot per ``cell`` x ``cell`` block (Niku Fig. 8.1).

    The ink covers the block's darkness (1 - mean / 255) times its area, so
    gray is made by the ratio of black to white, as in print: a black dot on
    white up to half dark, a white dot on black beyond.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels (0-255).
    cell : int, optional
        The side of a block in pixels (>= 2).

    Returns
    -------
    numpy.ndarray
        A binary ``uint8`` image (1 = white paper, 0 = ink), shape
        (cell * (h // cell), cell * (w // cell)): cropped to whole cells.

    Raises
    ------
    TypeError
        If ``cell`` is not an integer, or ``image`` is not a valid image.
    ValueError
        If ``cell`` < 2, or the image is smaller than one cell on a side.

    Examples
    --------
    >>> halftone(np.full((10, 9), 255.0), cell=4).shape  # cropped to whole 4 x 4 cells
    (8, 8)
    >>> int(halftone(np.full((8, 8), 255.0), cell=4).min()), int(halftone(np.zeros((8, 8)), cell=4).max())
    (1, 0)
    >>> ink = 1 - halftone(np.full((16, 16), 191.25), cell=16).mean()  # a quarter dark
    >>> round(float(ink), 3)  # a dot of a quarter of the cell, drawn in whole pixels
    0.234
    """
    img = as_image(image).astype(float)
    cell = _int(cell, "cell", lo=2)
    h, w = (img.shape[0] // cell) * cell, (img.shape[1] // cell) * cell
    if h == 0 or w == 0:
        raise ValueError(f"image must be at least cell = {cell} pixels on each side, got shape {img.shape}")
    blocks = img[:h, :w].reshape(h // cell, cell, w // cell, cell).mean(axis=(1, 3))
    dark = np.clip(1.0 - blocks / 255.0, 0.0, 1.0)
    # up to half dark, a black dot of area `dark` on white; beyond, a white dot of area 1 - dark on black
    spot = np.minimum(dark, 1.0 - dark)
    radius = cell * np.sqrt(spot / math.pi)
    yy, xx = np.mgrid[0:cell, 0:cell] + 0.5 - cell / 2
    dist = np.hypot(yy, xx)
    inside = dist[None, :, None, :] < radius[:, None, :, None]
    ink = np.where((dark > 0.5)[:, None, :, None], ~inside, inside)
    return (~ink).reshape(h, w).astype(np.uint8)


# --------------------------------------------------------------------------
# histograms and thresholds (Niku Sec. 8.6)
# --------------------------------------------------------------------------


def histogram(image: ArrayLike) -> np.ndarray:
    """The number of pixels at each gray level 0..255 of a ``uint8`` gray image (Niku Sec. 8.6).

    The same counts as ``cv2.calcHist([image], [0], None, [256], [0, 256])``.

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray (h, w) image.

    Returns
    -------
    numpy.ndarray
        Integer counts, shape (256,); they sum to h w.

    Raises
    ------
    TypeError
        If ``image`` is not ``uint8``.
    ValueError
        If it is not 2-D or is empty.

    Examples
    --------
    >>> histogram(np.array([[0, 0], [3, 255]], np.uint8))[[0, 3, 255]].tolist()
    [2, 1, 1]
    >>> int(histogram(np.zeros((3, 5), np.uint8)).sum())
    15
    """
    img = as_image(image, uint8=True)
    return np.bincount(img.ravel(), minlength=256)


def threshold(image: ArrayLike, t: float, invert: bool = False) -> np.ndarray:
    """A binary image: 1 where the gray level is above ``t``, 0 elsewhere (Niku Sec. 8.6).

    Pixels equal to ``t`` go to 0, as with OpenCV's ``THRESH_BINARY``.
    ``invert=True`` marks the dark pixels instead (dark parts on a light
    background), as ``THRESH_BINARY_INV``.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    t : float
        The threshold, in gray levels.
    invert : bool, optional
        True: 1 where the gray level is at most ``t``.

    Returns
    -------
    numpy.ndarray
        ``uint8`` 0/1, shape (h, w).

    Raises
    ------
    TypeError
        If ``t`` is not a real number, or ``image`` is not a valid image.
    ValueError
        If ``t`` is not finite, or ``image`` is not 2-D, empty or not finite.

    Examples
    --------
    >>> img = np.array([[10, 100, 101, 200]], np.uint8)
    >>> threshold(img, 100).tolist(), threshold(img, 100, invert=True).tolist()
    ([[0, 0, 1, 1]], [[1, 1, 0, 0]])
    >>> import cv2
    >>> bool(np.array_equal(threshold(img, 100), cv2.threshold(img, 100, 1, cv2.THRESH_BINARY)[1]))
    True
    """
    img = as_image(image)
    t = as_scalar(t, "t")
    on = img <= t if invert else img > t
    return on.astype(np.uint8)


def between_class_variance(hist: ArrayLike) -> np.ndarray:
    """Otsu's criterion sigma_B^2(t) for every threshold t = 0..len(hist)-1 (Otsu 1979).

    Class 0 holds the levels <= t and class 1 the rest.  With the level
    probabilities p_i, omega(t) = sum_{i<=t} p_i, mu(t) = sum_{i<=t} i p_i and
    mu_T = mu(L-1):

        sigma_B^2(t) = (mu_T omega(t) - mu(t))^2 / (omega(t) (1 - omega(t))),

    which is omega0 omega1 (mu0 - mu1)^2.  Where a class is (nearly) empty,
    as OpenCV judges it, the value is 0.  For a histogram of whole counts the
    difference mu_T omega - mu is formed exactly in integers, as
    (M_T W - N M) / N^2 with W and M the running counts and moments, so that
    thresholds that tie exactly also tie to rounding.

    Parameters
    ----------
    hist : array_like
        Counts (or weights) of the gray levels, shape (L,), L >= 2, non-negative
        with a positive sum; usually :func:`histogram`'s 256 counts.

    Returns
    -------
    numpy.ndarray
        float64, shape (L,): sigma_B^2(t) in gray levels squared.

    Raises
    ------
    ValueError
        If ``hist`` is not 1-D, has fewer than 2 entries, is not numeric (this
        check raises ``ValueError`` too), has a negative or non-finite entry, or
        sums to 0.

    Examples
    --------
    Two pixels at level 0 and two at level 3: every cut between them gives
    omega0 = omega1 = 1/2 and mu0 - mu1 = -3, so sigma_B^2 = 9/4; with t = 3
    class 1 is empty.

    >>> between_class_variance([2, 0, 0, 2]).tolist()
    [2.25, 2.25, 2.25, 0.0]
    """
    h = as_float_array(hist, "hist") if np.asarray(hist).dtype.kind not in "uif" else np.asarray(hist)
    if (
        h.ndim != 1
        or h.size < 2
        or h.dtype.kind not in "uif"
        or not np.all(np.isfinite(h))
        or np.any(h < 0)
        or h.sum() <= 0
    ):
        raise ValueError("hist must be a 1-D array of at least 2 non-negative counts with a positive sum")
    levels = np.arange(len(h))
    # OpenCV's THRESH_OTSU treats a class whose weight is below float32's epsilon as empty; so do we, to agree.
    eps = np.finfo(np.float32).eps
    whole = bool(np.all(h == np.round(h)))
    N = float(h.sum())
    if whole and (len(h) - 1) * N * N < 2.0**62:
        n = np.round(h).astype(np.int64)
        W, M = np.cumsum(n), np.cumsum(levels * n)
        d = (M[-1] * W - n.sum() * M).astype(float)  # exact in int64, then one rounding
        rest = (n.sum() - W).astype(float)
        W = W.astype(float)
    else:
        p = h.astype(float)
        W, M = np.cumsum(p), np.cumsum(levels * p)
        d = M[-1] * W - N * M
        rest = N - W
    out = np.zeros(len(h))
    ok = (W / N >= eps) & (rest / N >= eps)
    out[ok] = d[ok] ** 2 / (N * N * W[ok] * rest[ok])
    return out


def otsu_threshold(image: ArrayLike) -> int:
    """Otsu's threshold of a ``uint8`` gray image: the t that maximises :func:`between_class_variance`.

    The first t of the largest value (to rounding, 1e-12 relative), as
    OpenCV's ``THRESH_OTSU`` takes the first, so that
    ``threshold(img, otsu_threshold(img))`` is OpenCV's binary image.  (Where
    two thresholds tie exactly, OpenCV's own rounding may pick the later one.)
    A constant image gives 0.

    Parameters
    ----------
    image : array_like
        A ``uint8`` gray (h, w) image.

    Returns
    -------
    int
        The threshold t in 0..255: pixels above t are foreground.

    Raises
    ------
    TypeError
        If ``image`` is not ``uint8``.
    ValueError
        If it is not 2-D or is empty.

    Examples
    --------
    >>> otsu_threshold(np.array([[10, 10, 200, 200]], np.uint8))
    10
    >>> otsu_threshold(np.full((2, 2), 7, np.uint8))  # constant image: one class is empty at every t
    0

    The same threshold as OpenCV on a small two-level image with ripples:

    >>> import cv2
    >>> img = (np.add.outer(np.arange(8), np.arange(16)) % 5 * 6 + np.r_[[40] * 8, [170] * 8]).astype(np.uint8)
    >>> otsu_threshold(img), int(cv2.threshold(img, 0, 1, cv2.THRESH_BINARY + cv2.THRESH_OTSU)[0])
    (64, 64)
    """
    s = between_class_variance(histogram(image))
    top = s.max()
    if top <= 0:
        return 0
    # 1e-12 relative: thresholds whose criterion differs only in the last bits of float64 rounding are ties,
    # and the first of them is taken, as OpenCV does.
    return int(np.argmax(s >= top * (1.0 - 1e-12)))


def find_parts(binary: ArrayLike, min_area: int = 20) -> list[dict]:
    """Image analysis: the connected regions (8-connected) of a binary image, largest first.

    Each is a dict with ``area`` (pixels), ``centroid`` (x, y) and ``bbox``
    (x, y, w, h).  Regions smaller than ``min_area`` pixels (specks of
    noise) are dropped.  Built on ``cv2.connectedComponentsWithStats``.

    Parameters
    ----------
    binary : array_like
        A ``uint8`` (h, w) image; every non-zero pixel is foreground.
    min_area : int, optional
        The smallest area kept, in pixels (>= 0).

    Returns
    -------
    list of dict
        One dict per region, by decreasing area: ``"area"`` (int, pixels),
        ``"centroid"`` ((x, y) floats, pixels: x along columns, y down the
        rows) and ``"bbox"`` ((x, y, w, h) ints, pixels).

    Raises
    ------
    TypeError
        If ``binary`` is not ``uint8``, or ``min_area`` is not an integer.
    ValueError
        If ``min_area`` is negative, or ``binary`` is not 2-D or is empty.

    Examples
    --------
    >>> b = np.zeros((8, 8), np.uint8)
    >>> b[1:3, 1:3] = 1                       # a 2 x 2 square
    >>> b[5:8, 4:8] = 1                       # a 3 x 4 block
    >>> [(p["area"], p["bbox"]) for p in find_parts(b, min_area=1)]
    [(12, (4, 5, 4, 3)), (4, (1, 1, 2, 2))]
    >>> [p["centroid"] for p in find_parts(b, min_area=5)]  # the square is dropped as a speck
    [(5.5, 6.0)]
    """
    img = as_image(binary, uint8=True)
    min_area = _int(min_area, "min_area", lo=0)
    n, _, stats, cents = cv2.connectedComponentsWithStats((img > 0).astype(np.uint8), connectivity=8)
    parts = [
        {
            "area": int(stats[i, cv2.CC_STAT_AREA]),
            "centroid": (float(cents[i, 0]), float(cents[i, 1])),
            "bbox": tuple(int(v) for v in stats[i, :4]),
        }
        for i in range(1, n)
        if stats[i, cv2.CC_STAT_AREA] >= min_area
    ]
    return sorted(parts, key=lambda p: -p["area"])


# --------------------------------------------------------------------------
# the frequency domain (Niku Sec. 8.7-8.9)
# --------------------------------------------------------------------------


def spectrum(image: ArrayLike) -> np.ndarray:
    """The centred log-magnitude spectrum log(1 + |F(u, v)|) of a gray image (Niku Sec. 8.7).

    F is the 2-D discrete Fourier transform; ``np.fft.fftshift`` moves the
    zero frequency (the mean brightness) to the centre, so low frequencies are
    near the middle and high ones at the rim.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w): log(1 + |F|), zero frequency at index (h // 2, w // 2).

    Raises
    ------
    TypeError, ValueError
        For an image that :func:`as_image` refuses (not 2-D, empty, NaN, wrong dtype).

    Examples
    --------
    A constant image has only a zero-frequency term, F(0, 0) = the sum of the
    pixels = 16, at the centre:

    >>> spectrum(np.ones((4, 4))).round(4).tolist()
    [[0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 2.8332, 0.0], [0.0, 0.0, 0.0, 0.0]]
    >>> round(float(np.log1p(16)), 4)
    2.8332
    """
    img = as_image(image).astype(float)
    return np.log1p(np.abs(np.fft.fftshift(np.fft.fft2(img))))


def _check_cutoff(cutoff):
    c = as_scalar(cutoff, "cutoff")
    if not 0 < c <= 1:
        raise ValueError(
            f"cutoff must be in (0, 1], a fraction of the Nyquist frequency (0.5 cycles per pixel), got {c:g}"
        )
    return c


def _radius(h, w, rfft):
    fy = np.fft.fftfreq(h)[:, None]
    fx = (np.fft.rfftfreq(w) if rfft else np.fft.fftfreq(w))[None, :]
    return np.hypot(fy, fx) / 0.5  # 1.0 at the Nyquist frequency


def _mask(r, cutoff, kind, shape, order):
    if shape not in FILTER_SHAPES:
        raise ValueError(f"shape must be one of {FILTER_SHAPES}, got {shape!r}")
    if kind not in ("lowpass", "highpass"):
        raise ValueError(f"kind must be 'lowpass' or 'highpass', got {kind!r}")
    if shape == "ideal":
        lp = (r <= cutoff).astype(float)
    elif shape == "gaussian":
        lp = np.exp(-0.5 * (r / cutoff) ** 2)
    else:
        order = _int(order, "order", lo=1)
        lp = 1.0 / (1.0 + (r / cutoff) ** (2 * order))
    return lp if kind == "lowpass" else 1.0 - lp


def frequency_mask(
    shape_hw: tuple[int, int], cutoff: float, kind: str = "lowpass", shape: str = "gaussian", order: int = 2
) -> np.ndarray:
    """The filter H(u, v) of :func:`frequency_filter`, centred like :func:`spectrum`, for display.

    ``r`` is the distance from zero frequency as a fraction of the Nyquist
    frequency.  Low-pass: ideal H = [r <= cutoff]; Gaussian H = exp(-r^2 / 2 cutoff^2);
    Butterworth H = 1 / (1 + (r / cutoff)^(2 order)).  High-pass: 1 - low-pass.

    Parameters
    ----------
    shape_hw : tuple of int
        (h, w), the image size in pixels (each >= 1).
    cutoff : float
        In (0, 1], a fraction of the Nyquist frequency (0.5 cycles per pixel).
    kind : {"lowpass", "highpass"}, optional
    shape : {"gaussian", "ideal", "butterworth"}, optional
    order : int, optional
        The Butterworth order (>= 1); ignored by the other shapes.

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w), values in [0, 1], zero frequency at (h // 2, w // 2).

    Raises
    ------
    TypeError
        If a side of ``shape_hw`` or (Butterworth only) ``order`` is not an integer, or ``cutoff`` not
        a real number.
    ValueError
        If ``cutoff`` is outside (0, 1], ``kind`` or ``shape`` is unknown, ``order`` < 1,
        a side < 1, or ``shape_hw`` does not have two entries.

    Examples
    --------
    On an 8 x 8 grid, two steps from the centre is 0.25 cycles per pixel, half
    the Nyquist frequency: there r = cutoff = 0.5.

    >>> H = frequency_mask((8, 8), 0.5)
    >>> float(H[4, 4]), round(float(H[4, 6]), 4)  # 1 at zero frequency, exp(-1/2) at r = cutoff
    (1.0, 0.6065)
    >>> float(frequency_mask((8, 8), 0.5, shape="butterworth", order=3)[4, 6])  # 1/2 at r = cutoff, any order
    0.5
    >>> float(frequency_mask((8, 8), 0.5, kind="highpass")[4, 4])
    0.0
    """
    h, w = (_int(v, "shape_hw", lo=1) for v in shape_hw)
    return np.fft.fftshift(_mask(_radius(h, w, False), _check_cutoff(cutoff), kind, shape, order))


def frequency_filter(
    image: ArrayLike, cutoff: float, kind: str = "lowpass", shape: str = "gaussian", order: int = 2
) -> np.ndarray:
    """Filter a gray (or colour) image in the frequency domain: inverse FFT of H(u, v) F(u, v).

    ``cutoff`` is in (0, 1], a fraction of the Nyquist frequency; ``kind`` is
    "lowpass" (keeps the slowly varying areas, removes noise, softens edges)
    or "highpass" (keeps edges and noise, removes the slowly varying areas,
    Niku Sec. 8.9); ``shape`` is "ideal", "gaussian" or "butterworth" (see
    :func:`frequency_mask`).  The image is treated as periodic.  Returns
    float64; a high-pass result has mean 0 and negative values.

    Parameters
    ----------
    image : array_like
        Gray (h, w) or RGB (h, w, 3), ``uint8`` or float gray levels; colour
        channels are filtered one by one.
    cutoff : float
        In (0, 1], a fraction of the Nyquist frequency (0.5 cycles per pixel).
    kind : {"lowpass", "highpass"}, optional
    shape : {"gaussian", "ideal", "butterworth"}, optional
    order : int, optional
        The Butterworth order (>= 1).

    Returns
    -------
    numpy.ndarray
        float64, the shape of ``image``, in gray levels (not clipped).

    Raises
    ------
    TypeError
        If ``cutoff`` is not a real number, ``order`` not an integer (Butterworth only), or ``image``
        not a valid image.
    ValueError
        If ``cutoff`` is outside (0, 1], ``kind`` or ``shape`` is unknown, ``order`` < 1,
        or ``image`` has a wrong shape, is empty or not finite.

    Examples
    --------
    The low-pass and high-pass masks add up to 1, so the two results add up
    to the image; the low-pass keeps the mean (H = 1 at zero frequency), the
    high-pass removes it.

    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 8))
    >>> lp, hp = frequency_filter(img, 0.3), frequency_filter(img, 0.3, kind="highpass")
    >>> bool(np.allclose(lp + hp, img, rtol=0)), bool(np.isclose(lp.mean(), img.mean(), rtol=0))
    (True, True)
    >>> bool(abs(hp.mean()) < 1e-9)
    True
    >>> frequency_filter(np.zeros((8, 8, 3)), 0.3, shape="ideal").shape  # colour: channel by channel
    (8, 8, 3)
    """
    img = as_image(image, allow_color=True).astype(float)
    cutoff = _check_cutoff(cutoff)
    h, w = img.shape[:2]
    H = _mask(_radius(h, w, True), cutoff, kind, shape, order)
    if img.ndim == 3:
        H = H[..., None]
    F = np.fft.rfft2(img, axes=(0, 1))
    return np.fft.irfft2(F * H, s=(h, w), axes=(0, 1))


def lowpass(image: ArrayLike, cutoff: float, shape: str = "gaussian", order: int = 2) -> np.ndarray:
    """Low-pass :func:`frequency_filter`: keeps the slowly varying areas, removes noise, softens edges.

    Parameters
    ----------
    image : array_like
        Gray (h, w) or RGB (h, w, 3), ``uint8`` or float gray levels.
    cutoff : float
        In (0, 1], a fraction of the Nyquist frequency.
    shape : {"gaussian", "ideal", "butterworth"}, optional
    order : int, optional
        The Butterworth order (>= 1).

    Returns
    -------
    numpy.ndarray
        float64, the shape of ``image``.

    Raises
    ------
    TypeError, ValueError
        As :func:`frequency_filter`.

    Examples
    --------
    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 8))
    >>> smooth = lowpass(img, 0.2)
    >>> bool(smooth.std() < img.std()), bool(np.isclose(smooth.mean(), img.mean(), rtol=0))  # less varied, same mean
    (True, True)
    """
    return frequency_filter(image, cutoff, "lowpass", shape, order)


def highpass(image: ArrayLike, cutoff: float, shape: str = "gaussian", order: int = 2) -> np.ndarray:
    """High-pass :func:`frequency_filter`: keeps edges and noise, removes the slowly varying areas.

    Parameters
    ----------
    image : array_like
        Gray (h, w) or RGB (h, w, 3), ``uint8`` or float gray levels.
    cutoff : float
        In (0, 1], a fraction of the Nyquist frequency.
    shape : {"gaussian", "ideal", "butterworth"}, optional
    order : int, optional
        The Butterworth order (>= 1).

    Returns
    -------
    numpy.ndarray
        float64, the shape of ``image``; mean 0, with negative values.

    Raises
    ------
    TypeError, ValueError
        As :func:`frequency_filter`.

    Examples
    --------
    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 8))
    >>> bool(np.allclose(highpass(img, 0.2) + lowpass(img, 0.2), img, rtol=0))
    True
    >>> float(np.abs(highpass(np.full((8, 8), 90.0), 0.2)).max().round(9))  # a flat image has no edges
    0.0
    """
    return frequency_filter(image, cutoff, "highpass", shape, order)


# --------------------------------------------------------------------------
# spatial filters
# --------------------------------------------------------------------------


def correlate(image: ArrayLike, kernel: ArrayLike, border: str = "reflect101") -> np.ndarray:
    """Neighbourhood operation: out(y, x) = sum_{i, j} kernel(i, j) image(y + i - cy, x + j - cx).

    Written as a sum of shifted copies of the image, one per kernel entry.
    The kernel has odd sides; outside the image pixels are mirrored without
    repeating the edge (OpenCV's default border, ``BORDER_REFLECT_101``) or,
    with ``border="replicate"``, repeated.  This is correlation, as
    ``cv2.filter2D``; for symmetric kernels it is also convolution.
    Returns float64.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    kernel : array_like
        The weights, shape (kh, kw) with both sides odd; (cy, cx) = (kh // 2, kw // 2) is its centre.
    border : {"reflect101", "replicate"}, optional
        How pixels outside the image are made up.

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w).

    Raises
    ------
    ValueError
        If ``kernel`` is not a finite 2-D array with odd sides (also for a
        non-numeric kernel), ``border`` is unknown, or, with ``"reflect101"``, the
        kernel's half-width reaches the image's size.
    TypeError, ValueError
        For an image that :func:`as_image` refuses.

    Warnings
    --------
    This is correlation, not convolution: the kernel is not flipped.  Texts
    that define filtering as convolution flip it, which changes the sign of
    an antisymmetric kernel such as Sobel's.

    Examples
    --------
    A central difference along a row, out(x) = image(x + 1) - image(x - 1);
    at the ends the mirror gives 0:

    >>> correlate(np.array([[0.0, 1.0, 4.0, 9.0, 16.0]]), [[-1, 0, 1]]).tolist()
    [[0.0, 4.0, 8.0, 12.0, 0.0]]

    The same as OpenCV for any kernel:

    >>> import cv2
    >>> img = np.random.default_rng(0).uniform(0, 255, (8, 8))
    >>> k = np.array([[0.0, 1.0, 2.0], [0.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    >>> bool(np.allclose(correlate(img, k), cv2.filter2D(img, -1, k, borderType=cv2.BORDER_REFLECT_101), rtol=0))
    True
    """
    img = as_image(image).astype(float)
    k = np.asarray(kernel, dtype=float)
    if k.ndim != 2 or k.shape[0] % 2 == 0 or k.shape[1] % 2 == 0 or not np.all(np.isfinite(k)):
        raise ValueError(f"kernel must be a finite 2-D array with odd sides, got shape {k.shape}")
    modes = {"reflect101": "reflect", "replicate": "edge"}
    if border not in modes:
        raise ValueError(f"border must be one of {tuple(modes)}, got {border!r}")
    ry, rx = k.shape[0] // 2, k.shape[1] // 2
    if (ry >= img.shape[0] or rx >= img.shape[1]) and border == "reflect101":
        raise ValueError(f"kernel of shape {k.shape} is too large for an image of shape {img.shape}")
    p = np.pad(img, ((ry, ry), (rx, rx)), mode=modes[border])
    h, w = img.shape
    out = np.zeros((h, w))
    for i in range(k.shape[0]):
        for j in range(k.shape[1]):
            if k[i, j] != 0:
                out += k[i, j] * p[i : i + h, j : j + w]
    return out


def mean_filter(image: ArrayLike, size: int = 3, backend: str = "numpy") -> np.ndarray:
    """Neighbourhood averaging over a ``size`` x ``size`` window (a low-pass filter in the spatial domain).

    Each pixel becomes the mean of its window, so isolated noise is spread
    out and reduced, and edges are softened.  The numpy version uses a
    summed-area table (two cumulative sums), constant time per pixel whatever
    the size.  ``backend="opencv"`` calls ``cv2.blur``.  Borders are mirrored
    (``BORDER_REFLECT_101``).  Returns float64.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    size : int, optional
        The window's side in pixels, odd and >= 1.
    backend : {"numpy", "opencv"}, optional

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w).

    Raises
    ------
    TypeError
        If ``size`` is not an integer, or ``image`` is not a valid image.
    ValueError
        If ``size`` is even or < 1, ``backend`` is unknown, or (numpy backend)
        size // 2 reaches the image's smaller side.

    Examples
    --------
    A single bright pixel of 9 is spread evenly over its 3 x 3 neighbourhood:

    >>> img = np.zeros((5, 5))
    >>> img[2, 2] = 9.0
    >>> mean_filter(img)[1:4, 1:4].tolist()
    [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]

    The numpy and OpenCV backends agree:

    >>> img = np.random.default_rng(0).integers(0, 256, (8, 8)).astype(np.uint8)
    >>> bool(np.allclose(mean_filter(img, 5), mean_filter(img, 5, backend="opencv"), rtol=0))
    True
    """
    img = as_image(image).astype(float)
    size = _odd_size(size)
    if _backend(backend) == "opencv":
        return cv2.blur(img, (size, size), borderType=cv2.BORDER_REFLECT_101)
    r = size // 2
    if r >= min(img.shape):
        raise ValueError(f"size = {size} is too large for an image of shape {img.shape}")
    p = np.pad(img, r, mode="reflect")
    s = np.zeros((p.shape[0] + 1, p.shape[1] + 1))
    s[1:, 1:] = p.cumsum(0).cumsum(1)  # s[y, x] = sum of p[:y, :x]
    h, w = img.shape
    total = s[size : size + h, size : size + w] - s[:h, size : size + w] - s[size : size + h, :w] + s[:h, :w]
    return total / (size * size)


def median_filter(image: ArrayLike, size: int = 3, backend: str = "numpy") -> np.ndarray:
    """Median of each ``size`` x ``size`` window: removes impulse (salt-and-pepper) noise and keeps edges sharp.

    Unlike averaging, one wildly wrong pixel in a window does not move the
    median.  Borders repeat the edge pixel, as ``cv2.medianBlur`` does;
    ``backend="opencv"`` calls it (``uint8`` input for sizes above 5).
    Returns float64.  A window larger than the image is allowed: the edge pixels are repeated
    as far as it needs, as in OpenCV and in scipy's ``mode="nearest"``.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    size : int, optional
        The window's side in pixels, odd and >= 1.
    backend : {"numpy", "opencv"}, optional
        OpenCV's filter works on float images (as float32) only for sizes 3 and 5.

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w).

    Raises
    ------
    TypeError
        If ``size`` is not an integer, ``image`` is not a valid image, or, with
        ``backend="opencv"``, the image is float and ``size`` > 5.
    ValueError
        If ``size`` is even or < 1, or ``backend`` is unknown.

    Examples
    --------
    A salt pixel on a flat area disappears, where averaging would smear it:

    >>> img = np.full((5, 5), 50, np.uint8)
    >>> img[2, 2] = 255
    >>> float(median_filter(img).max()), round(float(mean_filter(img).max()), 1)
    (50.0, 72.8)

    The numpy and OpenCV backends agree:

    >>> img = np.random.default_rng(0).integers(0, 256, (8, 8)).astype(np.uint8)
    >>> bool(np.array_equal(median_filter(img, 5), median_filter(img, 5, backend="opencv")))
    True
    """
    img = as_image(image)
    size = _odd_size(size)
    if _backend(backend) == "opencv":
        src = img if img.dtype == np.uint8 else img.astype(np.float32)
        if src.dtype != np.uint8 and size > 5:
            raise TypeError(f"OpenCV's median filter needs a uint8 image for size > 5, got dtype {img.dtype}")
        return cv2.medianBlur(src, size).astype(float)
    r = size // 2
    p = np.pad(img.astype(float), r, mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(p, (size, size))
    return np.median(windows.reshape(img.shape + (size * size,)), axis=-1)


def gaussian_kernel(size: int, sigma: float) -> np.ndarray:
    """The normalised 1-D Gaussian kernel g_i = exp(-(i - (size - 1) / 2)^2 / (2 sigma^2)), as OpenCV's.

    The same weights as ``cv2.getGaussianKernel(size, sigma)``, divided by their sum.

    Parameters
    ----------
    size : int
        The number of taps, odd and >= 1.
    sigma : float
        The standard deviation in pixels (> 0).

    Returns
    -------
    numpy.ndarray
        float64, shape (size,), symmetric, summing to 1.

    Raises
    ------
    TypeError
        If ``size`` is not an integer or ``sigma`` not a real number.
    ValueError
        If ``size`` is even or < 1, or ``sigma`` is not > 0 or not finite.

    Examples
    --------
    With sigma = 1 the outer taps weigh exp(-1/2) = 0.6065 of the centre one:

    >>> gaussian_kernel(3, 1.0).round(4).tolist()
    [0.2741, 0.4519, 0.2741]
    >>> import cv2
    >>> bool(np.allclose(gaussian_kernel(7, 1.5), cv2.getGaussianKernel(7, 1.5).ravel(), rtol=0))
    True
    """
    size = _odd_size(size)
    sigma = as_scalar(sigma, "sigma")
    if sigma <= 0:
        raise ValueError(f"sigma must be > 0, got {sigma}")
    x = np.arange(size) - (size - 1) / 2
    g = np.exp(-(x**2) / (2 * sigma * sigma))
    return g / g.sum()


def gaussian_filter(image: ArrayLike, sigma: float, size: int | None = None, backend: str = "numpy") -> np.ndarray:
    """Gaussian smoothing: a weighted average that weights near neighbours most.

    Separable: one pass along rows and one along columns with
    :func:`gaussian_kernel`.  ``size`` defaults to 2 ceil(3 sigma) + 1.
    ``backend="opencv"`` calls ``cv2.GaussianBlur``.  Mirrored borders.
    Returns float64.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    sigma : float
        The standard deviation in pixels (> 0), the same along rows and columns.
    size : int or None, optional
        The window's side in pixels, odd; None gives 2 ceil(3 sigma) + 1.
    backend : {"numpy", "opencv"}, optional
        Both get the same explicit window, so they agree.

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w).

    Raises
    ------
    TypeError
        If ``sigma`` is not a real number, ``size`` not an integer, or ``image`` not a valid image.
    ValueError
        If ``sigma`` is not > 0, ``size`` is even or < 1, ``backend`` is unknown,
        or (numpy backend) size // 2 reaches a side of the image.

    Warnings
    --------
    OpenCV's own default window, ``cv2.GaussianBlur(img, (0, 0), sigma)``,
    is not ours.  OpenCV takes round(8 sigma + 1), made odd, for a float
    image and round(6 sigma + 1), made odd, for a ``uint8`` one; ours is
    2 ceil(3 sigma) + 1 for either.  So for sigma = 1 and a float image
    OpenCV uses 9 taps and we use 7.  (For ``uint8`` the two agree whenever
    3 sigma is a whole number.)  Give ``size`` to match OpenCV.

    Examples
    --------
    >>> img = np.random.default_rng(0).uniform(0, 255, (16, 16))
    >>> bool(np.allclose(gaussian_filter(img, 1.0), gaussian_filter(img, 1.0, backend="opencv"), rtol=0))
    True

    OpenCV's default window for a float image is 8 sigma + 1 = 9 taps here, not our 7:

    >>> import cv2
    >>> opencv_default = cv2.GaussianBlur(img, (0, 0), 1.0)
    >>> bool(np.allclose(opencv_default, gaussian_filter(img, 1.0), rtol=0))
    False
    >>> bool(np.allclose(opencv_default, gaussian_filter(img, 1.0, size=9), rtol=0))
    True

    and for a ``uint8`` image 6 sigma + 1, which for sigma = 3 is 19 taps, not 25:

    >>> u = img.astype(np.uint8)
    >>> [bool(np.array_equal(cv2.GaussianBlur(u, (0, 0), 3.0), cv2.GaussianBlur(u, (k, k), 3.0))) for k in (19, 25)]
    [True, False]
    """
    img = as_image(image).astype(float)
    sigma = as_scalar(sigma, "sigma")
    if sigma <= 0:
        raise ValueError(f"sigma must be > 0, got {sigma}")
    size = 2 * math.ceil(3 * sigma) + 1 if size is None else _odd_size(size)
    if _backend(backend) == "opencv":
        return cv2.GaussianBlur(img, (size, size), sigma, sigmaY=sigma, borderType=cv2.BORDER_REFLECT_101)
    g = gaussian_kernel(size, sigma)
    return correlate(correlate(img, g[None, :]), g[:, None])


_SOBEL_X = np.array([[-1.0, 0.0, 1.0], [-2.0, 0.0, 2.0], [-1.0, 0.0, 1.0]])
_LAPLACE = np.array([[0.0, 1.0, 0.0], [1.0, -4.0, 1.0], [0.0, 1.0, 0.0]])


def sobel(image: ArrayLike, backend: str = "numpy") -> tuple[np.ndarray, np.ndarray]:
    """The Sobel gradient (gx, gy): smoothed differences across columns (x) and rows (y).

    gx is positive where the image gets brighter to the right, gy where it
    gets brighter downwards.  ``backend="opencv"`` calls ``cv2.Sobel``.
    The kernel for gx is [[-1, 0, 1], [-2, 0, 2], [-1, 0, 1]] (applied by
    :func:`correlate`, mirrored borders), and its transpose for gy.

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    backend : {"numpy", "opencv"}, optional

    Returns
    -------
    gx, gy : numpy.ndarray
        float64, shape (h, w) each, in gray levels per pixel (times 8, the kernel's weight).

    Raises
    ------
    ValueError
        If ``backend`` is unknown, or the image is smaller than 2 pixels on a side (numpy backend).
    TypeError, ValueError
        For an image that :func:`as_image` refuses.

    Examples
    --------
    A ramp that rises 10 gray levels per column: gx = (1 + 2 + 1) (10 + 10) = 80
    inside, 0 at the mirrored edges, and gy = 0:

    >>> ramp = np.tile(np.arange(5.0) * 10, (5, 1))
    >>> gx, gy = sobel(ramp)
    >>> gx[2].tolist(), float(np.abs(gy).max())
    ([0.0, 80.0, 80.0, 80.0, 0.0], 0.0)
    >>> ox, oy = sobel(ramp, backend="opencv")
    >>> bool(np.allclose(ox, gx, rtol=0) and np.allclose(oy, gy, rtol=0))
    True
    """
    img = as_image(image).astype(float)
    if _backend(backend) == "opencv":
        return (
            cv2.Sobel(img, cv2.CV_64F, 1, 0, ksize=3, borderType=cv2.BORDER_REFLECT_101),
            cv2.Sobel(img, cv2.CV_64F, 0, 1, ksize=3, borderType=cv2.BORDER_REFLECT_101),
        )
    return correlate(img, _SOBEL_X), correlate(img, _SOBEL_X.T)


def edge_magnitude(image: ArrayLike, backend: str = "numpy") -> np.ndarray:
    """The length of the Sobel gradient, sqrt(gx^2 + gy^2): large on edges (and on noise).

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    backend : {"numpy", "opencv"}, optional

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w), >= 0.

    Raises
    ------
    TypeError, ValueError
        As :func:`sobel`.

    Examples
    --------
    A step of 100 gray levels between columns 2 and 3 gives 4 x 100 on both
    sides of it and 0 elsewhere:

    >>> step = np.zeros((5, 6))
    >>> step[:, 3:] = 100.0
    >>> edge_magnitude(step)[2].tolist()
    [0.0, 0.0, 400.0, 400.0, 0.0, 0.0]
    """
    gx, gy = sobel(image, backend)
    return np.hypot(gx, gy)


def laplacian(image: ArrayLike, backend: str = "numpy") -> np.ndarray:
    """The discrete Laplacian (4-neighbour kernel): a high-pass filter in the spatial domain.

    Zero on flat and linearly varying areas, large where the brightness
    bends: at edges and at noise.  ``backend="opencv"`` calls ``cv2.Laplacian``
    (``ksize=1``, the same kernel [[0, 1, 0], [1, -4, 1], [0, 1, 0]]).

    Parameters
    ----------
    image : array_like
        A gray (h, w) image, ``uint8`` or float gray levels.
    backend : {"numpy", "opencv"}, optional

    Returns
    -------
    numpy.ndarray
        float64, shape (h, w).

    Raises
    ------
    ValueError
        If ``backend`` is unknown, or the image is smaller than 2 pixels on a side (numpy backend).
    TypeError, ValueError
        For an image that :func:`as_image` refuses.

    Examples
    --------
    A single bright pixel gives the kernel itself:

    >>> img = np.zeros((5, 5))
    >>> img[2, 2] = 1.0
    >>> laplacian(img)[1:4, 1:4].tolist()
    [[0.0, 1.0, 0.0], [1.0, -4.0, 1.0], [0.0, 1.0, 0.0]]
    >>> bool(np.allclose(laplacian(img), laplacian(img, backend="opencv"), rtol=0))
    True
    """
    img = as_image(image).astype(float)
    if _backend(backend) == "opencv":
        return cv2.Laplacian(img, cv2.CV_64F, ksize=1, borderType=cv2.BORDER_REFLECT_101)
    return correlate(img, _LAPLACE)


# --------------------------------------------------------------------------
# Fourier series of signals (Niku Sec. 8.8-8.9)
# --------------------------------------------------------------------------


def square_wave_terms(n_max: int = 15) -> tuple[np.ndarray, np.ndarray]:
    """The frequencies n = 1, 3, 5, ... <= n_max and amplitudes 1/n of the notes' series (Fig. 8.7).

    Parameters
    ----------
    n_max : int, optional
        The highest harmonic allowed (>= 1).

    Returns
    -------
    n : numpy.ndarray
        The odd harmonics 1, 3, ..., int, shape (k,) with k = (n_max + 1) // 2.
    amplitude : numpy.ndarray
        1 / n, float64, shape (k,).

    Raises
    ------
    TypeError
        If ``n_max`` is not an integer.
    ValueError
        If ``n_max`` < 1.

    Examples
    --------
    >>> n, amp = square_wave_terms(7)
    >>> n.tolist(), amp.round(4).tolist()
    ([1, 3, 5, 7], [1.0, 0.3333, 0.2, 0.1429])
    """
    n_max = _int(n_max, "n_max", lo=1)
    n = np.arange(1, n_max + 1, 2)
    return n, 1.0 / n


def square_wave_series(t: ArrayLike, n_max: int = 15) -> np.ndarray:
    """f(t) = sum over odd n <= n_max of (1/n) sin(n t), the notes' Fig. 8.7.

    As n_max grows it tends to a square wave of height pi/4 (the Fourier
    series of sign(sin t) is (4/pi) times this sum), with a ripple at each
    jump that narrows but does not shrink (the Gibbs phenomenon).

    Parameters
    ----------
    t : array_like
        The angle(s) in rad, any shape.
    n_max : int, optional
        The highest harmonic kept (>= 1).

    Returns
    -------
    numpy.ndarray
        float64, the shape of ``t`` (a 0-d value for a scalar ``t``).

    Raises
    ------
    TypeError
        If ``t`` is not numeric or ``n_max`` not an integer.
    ValueError
        If ``t`` has a NaN or infinite entry, or ``n_max`` < 1.

    Examples
    --------
    At t = pi/2 the sum is 1 - 1/3 + 1/5 - ..., which tends to pi/4 = 0.7854:

    >>> float(square_wave_series(np.pi / 2, n_max=1))
    1.0
    >>> round(float(square_wave_series(np.pi / 2, n_max=2001)), 3)
    0.786
    >>> square_wave_series([0.0, np.pi]).round(12).tolist()  # zero at the jumps
    [0.0, 0.0]
    """
    t = as_float_array(t, "t")
    if not np.all(np.isfinite(t)):
        raise ValueError("t must be finite, got NaN or infinity")
    n, amp = square_wave_terms(n_max)
    return np.sin(np.multiply.outer(t, n)) @ amp


def pixel_row(seed: int | None = 9) -> tuple[np.ndarray, np.ndarray]:
    """A row of 16 gray values, pixels 129-144, with noise and two edges, like the notes' Fig. 8.8.

    Background near 50 up to pixel 133; an object near 170 from 135 to 140;
    pixels 134 and 141 half-cover the object's boundary (edges); pixel 136
    is a noise spike.  Small seeded variations make it look measured.
    Returns ``(pixels, values)``: int indices and float gray levels.

    Parameters
    ----------
    seed : int or None, optional
        Seed of ``np.random.default_rng`` for the variations of up to 4 gray levels.

    Returns
    -------
    pixels : numpy.ndarray
        int, shape (16,): 129, 130, ..., 144.
    values : numpy.ndarray
        float64, shape (16,): gray levels.

    Examples
    --------
    >>> pixels, values = pixel_row()
    >>> int(pixels[0]), int(pixels[-1]), float(values[pixels == 136][0])  # the spike is exactly 250
    (129, 144, 250.0)
    >>> bool(np.all(np.abs(values[:5] - 50) <= 4)), bool(np.all(np.abs(values[8:12] - 170) <= 4))
    (True, True)
    """
    rng = np.random.default_rng(seed)
    pixels = np.arange(129, 145)
    values = np.full(16, 50.0)
    values[(pixels >= 135) & (pixels <= 140)] = 170.0
    values[pixels == 134] = 112.0
    values[pixels == 141] = 106.0
    values += rng.integers(-4, 5, 16)
    values[pixels == 136] = 250.0
    return pixels, values


def _signal(signal):
    s = np.asarray(signal)
    if s.dtype.kind not in "uif":
        raise TypeError(f"signal must be numeric, got dtype {s.dtype}")
    s = s.astype(float)
    if s.ndim != 1 or s.size < 2:
        raise ValueError(f"signal must be 1-D with at least 2 samples, got shape {s.shape}")
    if not np.all(np.isfinite(s)):
        raise ValueError("signal must be finite, got NaN or infinity")
    return s


def fourier_coefficients(signal: ArrayLike, n_harmonics: int) -> tuple[np.ndarray, np.ndarray]:
    """The discrete Fourier series of N samples: a0/2 + sum_k a_k cos(2 pi k i / N) + b_k sin(2 pi k i / N).

    Returns ``(a, b)`` for k = 0..n_harmonics (b_0 = 0), from the DFT:
    a_k = 2/N sum s_i cos(2 pi k i / N), b_k = 2/N sum s_i sin(2 pi k i / N)
    (halved at the Nyquist term when N is even and n_harmonics = N / 2).

    Parameters
    ----------
    signal : array_like
        N >= 2 finite samples s_0 .. s_{N-1}, shape (N,), e.g. gray levels of a row of pixels.
    n_harmonics : int
        The highest harmonic k, in [0, N // 2].

    Returns
    -------
    a, b : numpy.ndarray
        float64, shape (n_harmonics + 1,) each, in the units of ``signal``.

    Raises
    ------
    TypeError
        If ``signal`` is not numeric or ``n_harmonics`` not an integer.
    ValueError
        If ``signal`` is not 1-D, has fewer than 2 samples or a non-finite one,
        or ``n_harmonics`` is outside [0, N // 2].

    Examples
    --------
    s_i = 3 + 2 cos(2 pi i / 8) + sin(4 pi i / 8) gives a0 / 2 = 3, a1 = 2 and b2 = 1:

    >>> i = np.arange(8)
    >>> a, b = fourier_coefficients(3 + 2 * np.cos(2 * np.pi * i / 8) + np.sin(4 * np.pi * i / 8), 3)
    >>> (a.round(4) + 0.0).tolist(), (b.round(4) + 0.0).tolist()
    ([6.0, 2.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0])

    The Nyquist term k = N / 2 is halved: (-1)^i is cos(pi i), of amplitude 1, not 2.

    >>> a, b = fourier_coefficients([1, -1, 1, -1], 2)
    >>> (a + 0.0).tolist(), (b + 0.0).tolist()
    ([0.0, 0.0, 1.0], [0.0, 0.0, 0.0])
    """
    s = _signal(signal)
    N = len(s)
    n_harmonics = _int(n_harmonics, "n_harmonics", lo=0, hi=N // 2)
    F = np.fft.rfft(s)[: n_harmonics + 1]
    a, b = 2.0 * F.real / N, -2.0 * F.imag / N
    if N % 2 == 0 and n_harmonics == N // 2:
        a[-1] /= 2.0
        b[-1] = 0.0
    return a, b


def fourier_reconstruct(signal: ArrayLike, n_harmonics: int = 4) -> np.ndarray:
    """The signal rebuilt from its mean and its first ``n_harmonics`` harmonics (Niku Fig. 8.9).

    Keeps k = 0..n_harmonics of the discrete Fourier transform and drops the
    rest: a low-pass filter on a row of pixels.  With n_harmonics = N // 2 the
    signal comes back exactly.

    Parameters
    ----------
    signal : array_like
        N >= 2 finite samples, shape (N,).
    n_harmonics : int, optional
        The highest harmonic kept, in [0, N // 2].

    Returns
    -------
    numpy.ndarray
        float64, shape (N,), in the units of ``signal``.

    Raises
    ------
    TypeError, ValueError
        As :func:`fourier_coefficients`.

    Examples
    --------
    >>> pixels, values = pixel_row()
    >>> bool(np.allclose(fourier_reconstruct(values, 8), values, rtol=0))  # N // 2 = 8: every harmonic, exact
    True
    >>> bool(np.allclose(fourier_reconstruct(values, 0), values.mean(), rtol=0))  # no harmonic: the mean
    True
    >>> rebuilt = fourier_reconstruct(values, 4)
    >>> bool(rebuilt[pixels == 136][0] < 250)  # the noise spike is flattened
    True
    """
    s = _signal(signal)
    n_harmonics = _int(n_harmonics, "n_harmonics", lo=0, hi=len(s) // 2)
    F = np.fft.rfft(s)
    F[n_harmonics + 1 :] = 0.0
    return np.fft.irfft(F, n=len(s))
