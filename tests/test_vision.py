"""Tests of robolib.vision against OpenCV, scipy and numpy, and against facts we know by hand."""

import math

import cv2
import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from scipy import ndimage

from robolib import vision as vis

small_u8 = arrays(np.uint8, st.tuples(st.integers(3, 40), st.integers(3, 40)))


# ----------------------------------------------------------------------------
# scenes
# ----------------------------------------------------------------------------


def test_scenes_are_seeded_and_hold_the_parts_asked_for():
    a, mask, n = vis.make_scene(seed=3, return_mask=True)
    assert a.shape == (480, 640) and a.dtype == np.uint8
    assert np.array_equal(a, vis.make_scene(seed=3))
    assert not np.array_equal(a, vis.make_scene(seed=4))
    assert n == 6
    _, count = ndimage.label(mask, structure=np.ones((3, 3)))
    assert count == n  # the parts do not touch


def test_colour_scene_is_rgb_and_its_gray_is_the_bt601_mix():
    rgb = vis.make_scene((120, 160), seed=2, color=True)
    assert rgb.shape == (120, 160, 3)
    gray = vis.to_gray(rgb)
    ref = rgb.astype(float) @ [0.299, 0.587, 0.114]
    assert np.max(np.abs(gray - ref)) <= 1.0  # OpenCV rounds in fixed point


def test_otsu_segments_a_noisy_scene_and_finds_every_part():
    img, mask, n = vis.make_scene(noise=12.0, lighting=30.0, seed=5, return_mask=True)
    b = vis.threshold(img, vis.otsu_threshold(img))
    assert np.mean(b.astype(bool) == mask) > 0.995
    assert len(vis.find_parts(b, min_area=50)) == n


# ----------------------------------------------------------------------------
# histogram, threshold, Otsu
# ----------------------------------------------------------------------------


@settings(deadline=None)
@given(small_u8)
def test_histogram_matches_opencv(img):
    h = vis.histogram(img)
    ref = cv2.calcHist([img], [0], None, [256], [0, 256]).ravel()
    assert np.array_equal(h, ref) and h.sum() == img.size


@settings(deadline=None)
@given(small_u8, st.integers(0, 255))
def test_threshold_matches_opencv(img, t):
    _, ref = cv2.threshold(img, t, 1, cv2.THRESH_BINARY)
    assert np.array_equal(vis.threshold(img, t), ref)
    _, ref_inv = cv2.threshold(img, t, 1, cv2.THRESH_BINARY_INV)
    assert np.array_equal(vis.threshold(img, t, invert=True), ref_inv)


def _otsu_agrees(img):
    ours = vis.otsu_threshold(img)
    ref, _ = cv2.threshold(img, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)
    if ours == int(ref):
        return True
    # a genuine tie, which OpenCV's rounding breaks the other way: the criterion is equal at both
    s = vis.between_class_variance(vis.histogram(img))
    return int(ref) > ours and math.isclose(s[ours], s[int(ref)], rel_tol=1e-12)


@settings(max_examples=200, deadline=None)
@given(small_u8)
def test_otsu_equals_opencv_on_arbitrary_images(img):
    assert _otsu_agrees(img)


@settings(max_examples=100, deadline=None)
@given(st.integers(0, 255), st.integers(0, 255), st.floats(0, 40), st.floats(0.05, 0.95), st.integers(0, 2**32 - 1))
@example(a=134, b=134, sigma=0.140625, frac=0.5, seed=134)  # a tie: 133 and 134 split the image equally well
def test_otsu_equals_opencv_on_two_level_images(a, b, sigma, frac, seed):
    rng = np.random.default_rng(seed)
    levels = np.where(rng.random((60, 80)) < frac, a, b) + rng.normal(0, sigma, (60, 80))
    img = np.clip(np.rint(levels), 0, 255).astype(np.uint8)
    assert _otsu_agrees(img)


def test_otsu_on_a_constant_image_is_zero_as_in_opencv():
    img = np.full((10, 10), 77, np.uint8)
    assert vis.otsu_threshold(img) == int(cv2.threshold(img, 0, 255, cv2.THRESH_BINARY + cv2.THRESH_OTSU)[0]) == 0


def test_exact_ties_are_ties_and_the_first_is_taken():
    img = np.repeat(np.array([49, 50, 51], np.uint8), [11, 4778, 11])[None, :]  # symmetric: t = 49 and 50 tie
    s = vis.between_class_variance(vis.histogram(img))
    assert s[49] == s[50] > 0
    assert vis.otsu_threshold(img) == 49


def test_between_class_variance_of_fractional_weights():
    h = np.array([0.5, 0.0, 1.25, 3.0, 0.25])
    s = vis.between_class_variance(h)
    assert np.allclose(s, vis.between_class_variance(h * 4), rtol=0)  # scale-free


def test_between_class_variance_is_the_product_form():
    rng = np.random.default_rng(0)
    h = rng.integers(0, 50, 256).astype(float)
    s = vis.between_class_variance(h)
    p = h / h.sum()
    i = np.arange(256)
    for t in (10, 100, 200):
        w0, w1 = p[: t + 1].sum(), p[t + 1 :].sum()
        m0, m1 = (i[: t + 1] * p[: t + 1]).sum() / w0, (i[t + 1 :] * p[t + 1 :]).sum() / w1
        assert np.isclose(s[t], w0 * w1 * (m0 - m1) ** 2, rtol=0)


# ----------------------------------------------------------------------------
# the frequency domain
# ----------------------------------------------------------------------------


def test_spectrum_matches_opencv_dft():
    img = vis.make_scene((64, 96), seed=1)
    dft = cv2.dft(img.astype(np.float64), flags=cv2.DFT_COMPLEX_OUTPUT)
    ref = np.log1p(np.fft.fftshift(np.hypot(dft[..., 0], dft[..., 1])))
    assert np.allclose(vis.spectrum(img), ref, rtol=0)


def _grating(h, w, f):
    """cos(2 pi f x) across the columns, f in cycles per pixel."""
    return np.tile(np.cos(2 * np.pi * f * np.arange(w)), (h, 1))


def test_ideal_filters_split_a_low_and_a_high_grating():
    h, w = 64, 128
    low, high = _grating(h, w, 8 / w), _grating(h, w, 48 / w)  # 0.125 and 0.75 of Nyquist
    img = 100 + 30 * low + 20 * high
    lp = vis.lowpass(img, 0.5, shape="ideal")
    hp = vis.highpass(img, 0.5, shape="ideal")
    assert np.allclose(lp, 100 + 30 * low, atol=1e-9, rtol=0)
    assert np.allclose(hp, 20 * high, atol=1e-9, rtol=0)


@pytest.mark.parametrize("shape", ["ideal", "gaussian", "butterworth"])
def test_lowpass_and_highpass_add_back_to_the_image(shape):
    img = vis.make_scene((50, 70), seed=0)
    total = vis.lowpass(img, 0.3, shape) + vis.highpass(img, 0.3, shape)
    assert np.allclose(total, img, rtol=0)
    assert abs(vis.highpass(img, 0.3, shape).mean()) < 1e-9  # the mean brightness is the lowest frequency


@pytest.mark.parametrize("sigma", [1.5, 3.0])
def test_gaussian_lowpass_is_a_gaussian_blur(sigma):
    """A Gaussian of spatial std sigma has frequency std 1 / (2 pi sigma) cycles per pixel."""
    img = vis.make_scene((96, 128), seed=2).astype(float)
    cutoff = (1 / (2 * np.pi * sigma)) / 0.5
    ours = vis.lowpass(img, cutoff, shape="gaussian")
    ref = ndimage.gaussian_filter(img, sigma, mode="wrap", truncate=8)
    assert np.max(np.abs(ours - ref)) < 1e-3 * 255


def test_frequency_mask_is_the_centred_filter():
    m = vis.frequency_mask((65, 65), 0.5, "lowpass", "ideal")
    assert m[32, 32] == 1 and m[0, 0] == 0
    assert np.allclose(vis.frequency_mask((64, 80), 0.2, "highpass") + vis.frequency_mask((64, 80), 0.2, "lowpass"), 1, rtol=0)


def test_colour_images_are_filtered_per_channel():
    rgb = vis.make_scene((40, 60), seed=1, color=True)
    out = vis.lowpass(rgb, 0.2)
    for c in range(3):
        assert np.allclose(out[..., c], vis.lowpass(rgb[..., c], 0.2), rtol=0)


# ----------------------------------------------------------------------------
# spatial filters against OpenCV
# ----------------------------------------------------------------------------


@settings(max_examples=30, deadline=None)
@given(small_u8, st.sampled_from([1, 3, 5]), st.sampled_from([1, 3, 5]), st.integers(0, 1000))
def test_correlate_matches_filter2d(img, kh, kw, seed):
    if min(img.shape) <= max(kh, kw) // 2:
        return
    k = np.random.default_rng(seed).normal(size=(kh, kw))
    ref = cv2.filter2D(img.astype(np.float64), -1, k, borderType=cv2.BORDER_REFLECT_101)
    assert np.allclose(vis.correlate(img, k), ref, rtol=0)


@settings(max_examples=30, deadline=None)
@given(small_u8, st.sampled_from([1, 3, 5, 7]))
def test_mean_filter_matches_opencv_and_scipy(img, size):
    if min(img.shape) <= size // 2:
        return
    ours = vis.mean_filter(img, size)
    assert np.allclose(ours, vis.mean_filter(img, size, backend="opencv"), rtol=0)
    assert np.allclose(ours, ndimage.uniform_filter(img.astype(float), size, mode="mirror"), rtol=0)


@settings(max_examples=30, deadline=None)
@given(small_u8, st.sampled_from([3, 5, 7]))
def test_median_filter_matches_opencv_and_scipy(img, size):
    ours = vis.median_filter(img, size)
    assert np.array_equal(ours, cv2.medianBlur(img, size).astype(float))
    assert np.array_equal(ours, ndimage.median_filter(img, size, mode="nearest").astype(float))


@pytest.mark.parametrize("sigma, size", [(0.8, None), (1.5, 7), (2.5, None)])
def test_gaussian_filter_matches_opencv(sigma, size):
    img = vis.make_scene((60, 80), seed=4)
    ours = vis.gaussian_filter(img, sigma, size)
    assert np.allclose(ours, vis.gaussian_filter(img, sigma, size, backend="opencv"), rtol=0)
    assert np.allclose(vis.gaussian_kernel(7, 1.5), cv2.getGaussianKernel(7, 1.5).ravel(), rtol=0)


def test_edge_filters_match_opencv():
    img = vis.make_scene((60, 80), seed=4)
    gx, gy = vis.sobel(img)
    ox, oy = vis.sobel(img, backend="opencv")
    assert np.allclose(gx, ox, rtol=0) and np.allclose(gy, oy, rtol=0)
    assert np.allclose(vis.laplacian(img), vis.laplacian(img, backend="opencv"), rtol=0)


def test_sobel_signs_and_a_ramp():
    ramp = np.tile(np.arange(10.0) * 3, (8, 1))  # brighter to the right by 3 per pixel
    gx, gy = vis.sobel(ramp)
    assert np.allclose(gx[:, 1:-1], 8 * 3, rtol=0) and np.allclose(gy, 0, rtol=0)
    assert np.allclose(vis.laplacian(ramp)[:, 1:-1], 0, rtol=0)


def test_median_beats_averaging_on_impulse_noise_and_keeps_edges():
    clean = vis.make_scene((120, 160), noise=0.0, seed=6)
    noisy = vis.add_salt_pepper(clean, 0.05, seed=1)
    err = lambda x: np.mean(np.abs(x - clean))  # noqa: E731
    assert err(vis.median_filter(noisy, 3)) < 0.25 * err(vis.mean_filter(noisy, 3))


# ----------------------------------------------------------------------------
# Fourier series of signals
# ----------------------------------------------------------------------------


def test_square_wave_has_the_odd_terms_up_to_15():
    n, amp = vis.square_wave_terms(15)
    assert n.tolist() == [1, 3, 5, 7, 9, 11, 13, 15] and np.allclose(amp * n, 1, rtol=0)


def test_square_wave_spectrum_by_fft():
    N = 256
    t = 2 * np.pi * np.arange(N) / N
    F = np.fft.rfft(vis.square_wave_series(t, 15))
    amp = 2 * np.abs(F) / N
    expected = np.zeros_like(amp)
    expected[1:16:2] = 1 / np.arange(1, 16, 2)
    assert np.allclose(amp, expected, atol=1e-12, rtol=0)


def test_square_wave_tends_to_pi_over_four():
    t = np.array([np.pi / 2, 3 * np.pi / 2])
    assert np.allclose(vis.square_wave_series(t, 20001), [np.pi / 4, -np.pi / 4], atol=1e-4, rtol=0)


@settings(deadline=None)
@given(st.integers(4, 40), st.integers(0, 1000))
def test_fourier_reconstruction_is_the_least_squares_fit_of_the_harmonics(N, seed):
    s = np.random.default_rng(seed).normal(size=N) * 50 + 100
    for n in range(0, N // 2 + 1):
        i = np.arange(N)
        cols = [np.ones(N)] + [f(2 * np.pi * k * i / N) for k in range(1, n + 1) for f in (np.cos, np.sin)]
        A = np.column_stack(cols)
        fit = A @ np.linalg.lstsq(A, s, rcond=None)[0]
        assert np.allclose(vis.fourier_reconstruct(s, n), fit, rtol=0)
        a, b = vis.fourier_coefficients(s, n)
        series = a[0] / 2 + sum(a[k] * np.cos(2 * np.pi * k * i / N) + b[k] * np.sin(2 * np.pi * k * i / N) for k in range(1, n + 1))
        assert np.allclose(series, fit, rtol=0)


def test_pixel_row_holds_noise_at_136_and_edges_at_134_and_141():
    pixels, row = vis.pixel_row()
    assert pixels.tolist() == list(range(129, 145))
    d = np.diff(row)
    jumps = pixels[1:][np.abs(d) > 40]
    # noise: a pixel far from both neighbours, which agree with each other
    i = np.argmax(np.abs(row[1:-1] - (row[:-2] + row[2:]) / 2)) + 1
    assert pixels[i] == 136
    assert 134 in jumps and 141 in jumps or 142 in jumps


# ----------------------------------------------------------------------------
# bad input
# ----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "image, exc, words",
    [
        (np.zeros((4, 4), np.int64), TypeError, "uint8"),
        (np.zeros((4, 4), bool), TypeError, "bool"),
        (np.zeros((4, 4), complex), TypeError, "dtype"),
        ("picture.png", TypeError, "array"),
        (None, TypeError, "array"),
        (np.zeros((0, 4), np.uint8), ValueError, "empty"),
        (np.zeros((4, 4, 4), np.uint8), ValueError, "shape"),
        (np.array([[1.0, np.nan], [0.0, 1.0]]), ValueError, "NaN"),
    ],
)
def test_bad_images_are_rejected(image, exc, words):
    with pytest.raises(exc, match=words):
        vis.mean_filter(image)


def test_histogram_and_otsu_want_uint8():
    with pytest.raises(TypeError, match="uint8"):
        vis.otsu_threshold(np.zeros((4, 4)))


@pytest.mark.parametrize("cutoff", [0.0, -0.1, 1.5, float("nan")])
def test_cutoff_out_of_range_is_rejected(cutoff):
    with pytest.raises(ValueError, match="cutoff"):
        vis.lowpass(np.zeros((8, 8)), cutoff)


@pytest.mark.parametrize(
    "call",
    [
        lambda: vis.mean_filter(np.zeros((8, 8)), 4),
        lambda: vis.median_filter(np.zeros((8, 8)), 0),
        lambda: vis.gaussian_filter(np.zeros((8, 8)), -1.0),
        lambda: vis.frequency_filter(np.zeros((8, 8)), 0.5, kind="bandpass"),
        lambda: vis.frequency_filter(np.zeros((8, 8)), 0.5, shape="box"),
        lambda: vis.mean_filter(np.zeros((8, 8)), 3, backend="torch"),
        lambda: vis.fourier_reconstruct([1.0, 2.0, 3.0, 4.0], 3),
        lambda: vis.square_wave_terms(0),
        lambda: vis.add_salt_pepper(np.zeros((4, 4), np.uint8), 2.0),
    ],
)
def test_bad_parameters_are_rejected(call):
    with pytest.raises(ValueError):
        call()


def test_non_integer_sizes_are_type_errors():
    with pytest.raises(TypeError):
        vis.mean_filter(np.zeros((8, 8)), 3.0)
    with pytest.raises(TypeError):
        vis.square_wave_terms(True)


# ----------------------------------------------------------------------------
# the explorers (robolib.widgets.vision)
# ----------------------------------------------------------------------------


def _decode(png):
    return cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_UNCHANGED)


def test_threshold_explorer_renders_the_binary_image_and_the_cut():
    from robolib.widgets.vision import ThresholdExplorer

    img = vis.make_scene((120, 160), seed=1)
    ex = ThresholdExplorer(img)
    assert ex.otsu == vis.otsu_threshold(img)
    b_png, h_png, on = ex.render(ex.otsu)
    assert np.array_equal(_decode(b_png) // 255, vis.threshold(img, ex.otsu))
    assert np.isclose(on, vis.threshold(img, ex.otsu).mean(), rtol=0)
    hist = _decode(h_png)
    red = np.all(hist == (40, 40, 220), axis=-1).any(axis=0)
    assert red.nonzero()[0].min() // ex.bar in (ex.otsu, ex.otsu + 1)  # the cut is drawn at t


def test_live_explorers_update_their_pictures():
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets.vision import filter_explorer, threshold_explorer

    img = vis.make_scene((60, 80), seed=1)
    box = threshold_explorer(img)
    slider, image = box.children[0], box.children[2].children[0]
    before = image.value
    slider.value = 10
    assert image.value != before
    box = filter_explorer(img, cutoff=0.2)
    slider, image = box.children[0].children[0], box.children[2]
    before = image.value
    slider.value = 0.05
    assert image.value != before


def test_the_figures_of_the_stills_redraw_for_each_value():
    """The matplotlib figures behind threshold_web's and filter_web's stills: a new picture for each value."""
    import matplotlib

    matplotlib.use("Agg")
    from robolib.widgets import figure_to_png
    from robolib.widgets.vision import FilterExplorer, ThresholdExplorer, _filter_figure, _threshold_figure

    img = vis.make_scene((48, 64), seed=1)
    for (fig, update), values in [(_threshold_figure(ThresholdExplorer(img)), [0, 100, 200]),
                                  (_filter_figure(FilterExplorer(img), "gaussian", 0.1), [0.1, 0.5])]:
        pictures = []
        for v in values:
            update(v)
            pictures.append(figure_to_png(fig, dpi=30))
        assert len(set(pictures)) == len(values)


def test_filter_web_names_a_cutoff_outside_its_slider():
    from robolib.widgets.vision import filter_web

    img = vis.make_scene((48, 64), seed=1)
    with pytest.raises(ValueError, match="cutoff"):
        filter_web(img, cutoff=2.0)
    with pytest.raises(ValueError, match="at least 0.01"):
        filter_web(img, cutoff=0.005)


@pytest.mark.parametrize("sigma", [0.7, 1.0, 1.6, 2.5])
def test_gaussian_filter_default_window_is_2_ceil_3_sigma_plus_1(sigma):
    """The documented default window, checked with scipy's own Gaussian filter (mirrored borders)."""
    img = np.random.default_rng(4).uniform(0, 255, (40, 50))
    ref = ndimage.gaussian_filter(img, sigma, mode="mirror", radius=math.ceil(3 * sigma))
    np.testing.assert_allclose(vis.gaussian_filter(img, sigma), ref, rtol=0, atol=1e-9)


def test_median_filter_with_a_window_larger_than_the_image_repeats_the_edges():
    """The documented behaviour, against scipy's median filter with repeated edges."""
    img = np.random.default_rng(7).uniform(0, 255, (3, 9))
    np.testing.assert_array_equal(vis.median_filter(img, 7), ndimage.median_filter(img, 7, mode="nearest"))


@pytest.mark.parametrize("shape", [(1, 1), (1, 6), (3, 3), (4, 9)])
@pytest.mark.parametrize("size", [5, 7, 15, 101])
def test_median_filter_with_a_window_larger_than_the_image_is_cv2_median_blur(shape, size):
    """The docstring says "as in OpenCV": checked against cv2.medianBlur's own call, on windows up to 100 times
    the image, with both backends."""
    img = np.random.default_rng(size).integers(0, 256, shape).astype(np.uint8)
    expected = cv2.medianBlur(img, size).astype(float)
    np.testing.assert_array_equal(vis.median_filter(img, size), expected)
    np.testing.assert_array_equal(vis.median_filter(img, size, backend="opencv"), expected)


def test_between_class_variance_names_a_non_numeric_histogram():
    with pytest.raises(TypeError, match="hist must be numeric"):
        vis.between_class_variance(["a", "b"])
