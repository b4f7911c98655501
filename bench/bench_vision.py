"""Robot vision: the threshold slider's update on 640 x 480, and filtering a 1024 x 1024 image."""

import matplotlib

matplotlib.use("Agg")

import cv2  # noqa: E402
from harness import Row, best_time  # noqa: E402

from robolib import vision as vis  # noqa: E402
from robolib.widgets.vision import FilterExplorer, ThresholdExplorer  # noqa: E402


def run():
    scene = vis.make_scene((480, 640), noise=10.0, lighting=30.0)
    ex = ThresholdExplorer(scene)
    ts = iter(list(range(256)) * 10_000)
    yield Row("vision", "threshold slider update, 640x480 (binary + histogram PNGs)", best_time(lambda: ex.render(next(ts))), "move", goal=0.030)
    yield Row("vision", "Otsu threshold, 640x480 (robolib)", best_time(lambda: vis.otsu_threshold(scene)), "call")
    yield Row("vision", "Otsu threshold, 640x480 (OpenCV)", best_time(lambda: cv2.threshold(scene, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)), "call")
    fe = FilterExplorer(scene)
    cs = iter([0.05, 0.1, 0.2, 0.4] * 100_000)
    yield Row("vision", "cutoff slider update, 640x480 (3 panels PNG)", best_time(lambda: fe.render(next(cs))), "move", goal=0.100)
    big = vis.make_scene((1024, 1024), n_parts=12, noise=10.0)
    yield Row("vision", "1024x1024 Gaussian low-pass (FFT)", best_time(lambda: vis.lowpass(big, 0.1), repeat=3), "image")
    yield Row("vision", "1024x1024 ideal high-pass (FFT)", best_time(lambda: vis.highpass(big, 0.1, "ideal"), repeat=3), "image")
    yield Row("vision", "1024x1024 mean 5x5 (numpy summed-area)", best_time(lambda: vis.mean_filter(big, 5), repeat=3), "image")
    yield Row("vision", "1024x1024 mean 5x5 (OpenCV)", best_time(lambda: vis.mean_filter(big, 5, backend="opencv"), repeat=3), "image")
    yield Row("vision", "1024x1024 median 5x5 (numpy)", best_time(lambda: vis.median_filter(big, 5), repeat=2, min_time=0.0), "image")
    yield Row("vision", "1024x1024 median 5x5 (OpenCV)", best_time(lambda: vis.median_filter(big, 5, backend="opencv"), repeat=3), "image")
    yield Row("vision", "1024x1024 Gaussian sigma 2 (numpy separable)", best_time(lambda: vis.gaussian_filter(big, 2.0), repeat=3), "image")
    yield Row("vision", "1024x1024 Gaussian sigma 2 (OpenCV)", best_time(lambda: vis.gaussian_filter(big, 2.0, backend="opencv"), repeat=3), "image")
    yield Row("vision", "1024x1024 Sobel magnitude (numpy)", best_time(lambda: vis.edge_magnitude(big), repeat=3), "image")
