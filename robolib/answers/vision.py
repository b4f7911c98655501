"""The expected answers of the exercises of the robot-vision chapter; see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer


def _vision_rate():
    colour = np.zeros((1024, 1280, 3), dtype=np.uint8)
    gray = colour[..., 0]
    return 30 * np.array([colour.nbytes, gray.nbytes, np.packbits(gray.astype(bool)).nbytes])


def _vision_otsu():
    from ..vision import between_class_variance

    return int(np.argmax(between_class_variance(np.array([0, 4, 8, 3, 0, 2, 6, 1]))))


def _vision_terms_actual():
    from ..vision import square_wave_series

    n_max = 1
    while abs(float(square_wave_series(np.pi / 2, n_max)) - np.pi / 4) >= 0.01:
        n_max += 2
    return n_max


def _vision_terms_bound():
    n_max = 1
    while 1 / (n_max + 2) >= 0.01:  # the next term bounds the error of an alternating series
        n_max += 2
    return n_max


def _vision_median():
    from ..vision import pixel_row

    return float(np.median(pixel_row()[1][6:9]))  # pixels 135, 136, 137


ANSWERS: dict[str, Answer] = {
    "ex-vision-rate": Answer(
        _vision_rate, "bytes a second = pixels x bytes per pixel (3, 1, 1/8) x pictures a second", 1e-3
    ),
    "ex-vision-pitch": Answer(
        lambda: np.sqrt((25.4 / 16) * (25.4 / 4) / 520_000) * 1000,
        "the pitch is the square root of the area per pixel, in micrometres",
        5e-3,  # asked to two decimals: half a unit of the last
    ),
    "ex-vision-pitch/rate": Answer(lambda: 520_000 * 30, "every site is read 30 times a second", 0.5),
    "ex-vision-otsu": Answer(_vision_otsu, "maximise omega0 omega1 (mu0 - mu1)^2; with a tie, take the first", 1e-3),
    "ex-vision-terms/bound": Answer(_vision_terms_bound, "the next term after 1/n_max is 1/(n_max + 2)", 1e-3),
    "ex-vision-terms/actual": Answer(
        _vision_terms_actual, "add odd terms until |sum - pi/4| < 0.01; an odd n_max", 1e-3
    ),
    "ex-vision-median": Answer(_vision_median, "the median of pixels 135, 136, 137", 1e-3),
    "ex-vision-halfcut": Answer(
        lambda: 0.5 / np.sqrt(2 * np.log(2)), "r = 0.25 / 0.5; solve exp(-r^2 / 2c^2) = 1/2 for c", 1e-3
    ),
    "ex-vision-mean-response": Answer(
        lambda: np.arccos(-0.5) / (2 * np.pi), "solve 1 + 2 cos(2 pi f) = 0", 1e-3
    ),
}
