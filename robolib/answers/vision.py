"""The expected answers of the exercises of the robot-vision chapter; see :mod:`robolib.answers`."""

from __future__ import annotations

import numpy as np

from . import Answer

def _vision_bytes():
    gray = np.zeros((480, 640), dtype=np.uint8)
    colour = np.zeros((480, 640, 3), dtype=np.uint8)
    return np.array([colour.nbytes, gray.nbytes, np.packbits(gray.astype(bool)).nbytes])


def _vision_otsu():
    from ..vision import between_class_variance

    return int(np.argmax(between_class_variance(np.array([0, 4, 8, 3, 0, 2, 6, 1]))))


def _vision_median():
    from ..vision import pixel_row

    return float(np.median(pixel_row()[1][6:9]))  # pixels 135, 136, 137


ANSWERS: dict[str, Answer] = {
    "ex-vision-bytes": Answer(_vision_bytes, "bytes = pixels x channels x bits per pixel / 8", 1e-3),
    "ex-vision-pitch": Answer(
        lambda: np.sqrt((25.4 / 16) * (25.4 / 4) / 520_000) * 1000,
        "the pitch is the square root of the area per pixel",
        1e-3,
    ),
    "ex-vision-otsu": Answer(_vision_otsu, "maximise omega0 omega1 (mu0 - mu1)^2; with a tie, take the first", 1e-3),
    "ex-vision-series": Answer(
        lambda: sum(1 / n * np.sin(n * np.pi / 2) for n in range(1, 16, 2)),
        "sin(n pi / 2) is +1, -1, +1, ... for n = 1, 3, 5, ...",
        1e-3,
    ),
    "ex-vision-median": Answer(_vision_median, "the median of pixels 135, 136, 137", 1e-3),
    "ex-vision-sigma": Answer(
        lambda: 1 / (np.pi * 0.1), "sigma_f = c / 2 cycles per pixel and sigma = 1 / (2 pi sigma_f)", 1e-3
    ),
    "ex-vision-mean-response": Answer(
        lambda: np.arccos(-0.5) / (2 * np.pi), "solve 1 + 2 cos(2 pi f) = 0", 1e-3
    ),
}
