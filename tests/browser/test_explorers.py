"""The book's explorers, as a reader uses them: sliders moved in the built pages, numbers checked against robolib.

Serves the built book (``_build/html``, or the folder that the environment
variable ``BOOK_HTML`` names) on 127.0.0.1 and opens each chapter with an
explorer in headless Chromium.  For every explorer it moves the page's own sliders (the
native ``<input type="range">``, set as a drag sets it) to seeded random values,
reads the printed readout back from the page, and compares each number with
robolib's to the printed digits: forward kinematics with ``robolib.kinematics.fk``,
the planar and PUMA 560 inverse kinematics with ``robolib.inverse``, the
readings of a rotation with ``robolib.transforms``, the ellipses with
``robolib.velocity``, the torque-driven arm with ``robolib.dynamics.simulate``,
the via-point paths with ``robolib.trajectory``, the PD roots and response with
``robolib.control``, the force loop with ``robolib.force``, the threshold's
pixel count and histogram with ``robolib.vision`` and OpenCV.  It
also checks that an explorer works at 390 px with touch (a tap on a slider, a
drag of a 3-D view) and with the keyboard (focus and the arrow keys), and that
its page asked for nothing outside the book.

Run `make book` first; `make test` does.
"""

import os
from pathlib import Path

import numpy as np
import pytest
from conftest import serve

ROOT = Path(__file__).resolve().parents[2]
HTML = Path(os.environ.get("BOOK_HTML", ROOT / "_build" / "html"))
pytestmark = pytest.mark.skipif(not HTML.joinpath("index.html").exists(), reason="the book is not built: run `make book`")

CH02 = "notebooks/ch02_spatial_descriptions.html"
CH03 = "notebooks/ch03_forward_kinematics.html"
CH04 = "notebooks/ch04_inverse_kinematics.html"
CH05 = "notebooks/ch05_jacobians_statics.html"
CH06 = "notebooks/ch06_dynamics.html"
CH07 = "notebooks/ch07_trajectory_generation.html"
CH09 = "notebooks/ch09_linear_control.html"
CH11 = "notebooks/ch11_force_control.html"
VISION = "notebooks/robot_vision.html"
TRIALS = 4


@pytest.fixture(scope="module")
def base_url():
    with serve(HTML) as url:
        yield url


class Chapter:
    """One chapter page with its explorers, and what it asked for outside the book."""

    def __init__(self, browser, base_url, path, **context):
        self.context = browser.new_context(**({"viewport": {"width": 1280, "height": 900}} | context))
        self.page = self.context.new_page()
        self.outside, self.errors = [], []
        self.page.on("request", lambda r: None if r.url.startswith((base_url, "data:", "blob:")) else self.outside.append(r.url))
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(base_url + path, wait_until="load")
        self.page.wait_for_function("() => window.robolibExplorers && robolibExplorers.all.length > 0", timeout=20000)
        self.explorers = self.page.evaluate(
            "() => robolibExplorers.all.map(e => ({id: e.id, kind: e.kind, data: e.data}))")
        self.labelled_and_described()

    def labelled_and_described(self):
        """Every explorer as a screen reader meets it: described, a live region, labelled controls with units."""
        for ex in self.explorers:
            root = self.page.locator(f"#{ex['id']}")
            desc = root.get_attribute("aria-describedby")
            assert desc and self.page.locator(f"#{desc}").inner_text().strip(), f"{ex['id']} has no description"
            assert root.locator("[aria-live]").count() >= 1, f"{ex['id']} has no live region"
            unlabelled = root.locator("input, select").evaluate_all(
                "els => els.filter(e => !document.querySelector(`label[for='${e.id}']`)).map(e => e.id)")
            assert unlabelled == [], f"controls without a label: {unlabelled}"
            assert root.locator("svg[role=img][aria-label], canvas[role=img][aria-label]").count() >= 1
            assert root.locator(".robolib-explorer-fallback").is_hidden(), "the page did not start the explorer"
            units = [s["label"] for s in ex["data"]["sliders"]]
            assert all("(" in u for u in units), f"a slider label without its unit: {units}"

    def of_kind(self, kind):
        found = [e for e in self.explorers if e["kind"] == kind]
        assert found, f"no {kind!r} explorer on the page; found {[e['kind'] for e in self.explorers]}"
        return found

    def set(self, ex, values):
        """Move the explorer's sliders (and menus) as a reader does, then read its readout."""
        for name, value in values.items():
            control = self.page.locator(f"#{ex['id']}-{name}")
            if control.evaluate("el => el.tagName") == "SELECT":
                control.select_option(str(value))
            else:
                control.fill(str(value))  # sets the value and fires the input event, as a drag does
        return self.read(ex)

    def read(self, ex):
        """The readout as printed: data-key -> text, from the page's DOM.

        The page redraws at the next frame after a move; ``flush`` runs a redraw still waiting for it.
        """
        self.page.evaluate(f"() => robolibExplorers.get('{ex['id']}').flush()")
        return self.page.eval_on_selector_all(
            f"#{ex['id']} [data-key]", "els => Object.fromEntries(els.map(e => [e.dataset.key, e.textContent]))")

    def close(self):
        assert self.outside == [], f"requests outside the book: {self.outside}"
        assert self.errors == [], f"console errors: {self.errors}"
        self.context.close()


@pytest.fixture
def chapter(browser, base_url):
    opened = []

    def open_chapter(path, **context):
        c = Chapter(browser, base_url, path, **context)
        opened.append(c)
        return c

    yield open_chapter
    for c in opened:
        c.close()


def number(text):
    """A printed number: the page writes a minus sign as U+2212 and infinity as the sign."""
    text = text.strip().replace("−", "-")
    return {"∞": np.inf, "-∞": -np.inf}.get(text, None) if text in ("∞", "-∞") else float(text)


def agree(printed, value, digits, spread=0.0):
    """Whether ``printed`` is ``value`` to ``digits`` decimals (half a unit of the last digit, and rounding noise).

    ``spread`` widens the bound where ``value`` itself is only that certain (a chaotic simulation).
    """
    return abs(number(printed) - value) <= 0.5 * 10.0 ** -digits + 1e-9 + spread


def random_values(rng, sliders, skip=()):
    """Seeded random slider values on each slider's own grid (min + k step)."""
    out = {}
    for s in sliders:
        if s["name"] in skip:
            continue
        steps = int(round((s["max"] - s["min"]) / s["step"]))
        value = s["min"] + int(rng.integers(0, steps + 1)) * s["step"]
        out[s["name"]] = round(value, s["digits"])
    return out


def slider_values(values, sliders, names=None):
    """The float each slider holds: the browser parses the string we wrote, and so does float()."""
    return [float(str(values[s["name"]])) for s in sliders if names is None or s["name"] in names]


def value_of(values, sliders, name):
    """What the explorer computes with for slider ``name``: its number, or its table's entry (a table slider holds the index)."""
    (s,) = [s for s in sliders if s["name"] == name]
    v = float(str(values[name]))
    return s["values"][int(round(v))] if s.get("scale") == "table" else v


def table_index(sliders, name, value):
    """The index of ``value`` on table slider ``name``."""
    (s,) = [s for s in sliders if s["name"] == name]
    return s["values"].index(value)


# ----------------------------------------------------------------------------- Chapter 3


def _model_for(arm_json):
    """The robolib model that the page's DH table describes (and so checks that the JSON is right)."""
    from robolib.models import planar_3link, puma560

    for arm in (planar_3link(0.10, 0.10, 0.05), puma560()):
        same_tool = (arm.tool is None) == (arm_json["tool"] is None) and (
            arm.tool is None or np.allclose(arm.tool, arm_json["tool"], rtol=0, atol=1e-15))
        if np.array_equal(arm.dh_table(), np.array(arm_json["dh"])) and arm.joint_types == arm_json["joints"] and same_tool:
            return arm
    raise AssertionError(f"no robolib model has the DH table {arm_json['dh']}")


def test_forward_kinematics_readout_is_robolibs_fk(chapter):
    from robolib.kinematics import fk

    c = chapter(CH03)
    explorers = c.of_kind("fk")
    assert len(explorers) == 2  # the planar arm and the PUMA 560
    rng = np.random.default_rng(3)
    for ex in explorers:
        arm = _model_for(ex["data"]["arm"])
        sliders = ex["data"]["sliders"]
        assert len(sliders) == arm.n, "every joint has a slider"
        for _ in range(TRIALS):
            values = random_values(rng, sliders)
            out = c.set(ex, values)
            T = fk(arm, np.radians(slider_values(values, sliders)))
            for i in range(4):
                for j in range(4):
                    assert agree(out[f"T{i}{j}"], T[i, j], 4), (arm.name, values, i, j, out[f"T{i}{j}"], T[i, j])
            for k, axis in enumerate("xyz"):
                assert agree(out[axis], T[k, 3], 4), (arm.name, values, axis)
            if "phi" in out:
                assert agree(out["phi"], np.degrees(np.arctan2(T[1, 0], T[0, 0])), 1)


def test_an_explorer_works_by_touch_on_a_phone(chapter):
    c = chapter(CH03, viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True, device_scale_factor=2)
    planar, puma = c.of_kind("fk")
    root = c.page.locator(f"#{planar['id']}")
    overflow = root.evaluate("el => el.scrollWidth - el.clientWidth")
    assert overflow <= 1, f"the explorer is {overflow} px wider than the phone's column"
    slider = c.page.locator(f"#{planar['id']}-q1")
    box = slider.bounding_box()
    assert box["width"] > 120 and box["height"] >= 24, box  # a slider a thumb can use
    before = c.read(planar)
    slider.tap(position={"x": box["width"] * 0.15, "y": box["height"] / 2})
    after = c.read(planar)
    assert after["T03"] != before["T03"] and float(slider.input_value()) < 0, (before["T03"], after["T03"])
    # a finger dragged across the PUMA's picture turns the view
    svg = c.page.locator(f"#{puma['id']} svg.rx-3d")
    svg.scroll_into_view_if_needed()
    b = svg.bounding_box()
    azim = c.page.locator(f"#{puma['id']}-view-azim")
    start = azim.input_value()
    cdp = c.context.new_cdp_session(c.page)
    x, y = b["x"] + b["width"] / 2, b["y"] + b["height"] / 2
    cdp.send("Input.dispatchTouchEvent", {"type": "touchStart", "touchPoints": [{"x": x, "y": y}]})
    for step in range(1, 6):
        cdp.send("Input.dispatchTouchEvent", {"type": "touchMove", "touchPoints": [{"x": x + 15 * step, "y": y}]})
    cdp.send("Input.dispatchTouchEvent", {"type": "touchEnd", "touchPoints": []})
    assert azim.input_value() != start, "dragging the 3-D view by touch did not turn it"


def test_an_explorer_works_with_the_keyboard(chapter):
    c = chapter(CH03)
    planar = c.of_kind("fk")[0]
    slider = c.page.locator(f"#{planar['id']}-q2")
    label = c.page.locator(f"label[for='{planar['id']}-q2']").inner_text()
    assert label == "θ2 (deg)"
    # Start at the explorer's title, just before its controls in the page, and Tab on as a keyboard user does.
    c.page.locator(f"#{planar['id']}-title").evaluate("el => { el.tabIndex = -1; el.focus(); }")
    for _ in range(2):
        c.page.keyboard.press("Tab")
    assert slider.evaluate("el => el === document.activeElement"), "two presses of Tab did not reach the second slider"
    before, value = c.read(planar), float(slider.input_value())
    c.page.keyboard.press("ArrowRight")
    assert float(slider.input_value()) == value + 1
    after = c.read(planar)
    assert after["T03"] != before["T03"], "the arrow key moved the slider but not the readout"
    c.page.keyboard.press("ArrowLeft")
    assert c.read(planar) == before


def test_every_chapter_with_explorers_is_opened_here():
    """Chapter.labelled_and_described runs on every page a test opens: each chapter with explorers must be one."""
    opened = {CH02, CH03, CH04, CH05, CH06, CH07, CH09, CH11, VISION}
    with_explorers = {p.relative_to(HTML).as_posix() for p in HTML.glob("notebooks/*.html")
                      if "robolib-explorer" in p.read_text(encoding="utf-8")}
    assert with_explorers <= opened, f"chapters with explorers that no test opens: {sorted(with_explorers - opened)}"


# ----------------------------------------------------------------------------- Chapter 9


def test_pd_roots_damping_and_response_are_robolibs(chapter):
    from robolib import control as ctl

    c = chapter(CH09)
    (ex,) = c.of_kind("pd")
    d = ex["data"]
    rng = np.random.default_rng(9)
    trials = [{"kp": 15.0, "kv": 7.0}, {"kp": 24.0, "kv": 1.0}, {"kp": 0.0, "kv": 0.0}, {"kp": 100.0, "kv": 0.0}]
    trials += [random_values(rng, d["sliders"]) for _ in range(TRIALS)]
    for values in trials:
        out = c.set(ex, values)
        kp, kv = float(str(values["kp"])), float(str(values["kv"]))
        bp, kpr = ctl.closed_loop(d["m"], d["b"], d["k"], kp, kv)
        assert agree(out["bp"], bp, 2) and agree(out["kp"], kpr, 2)
        assert out["kind"] == ctl.classify(d["m"], bp, kpr), (values, out["kind"])
        roots = ctl.characteristic_roots(d["m"], bp, kpr)
        for name, s in zip(("s1", "s2"), roots):
            text = out[name].replace("−", "-").replace(" ", "")
            re_text, im_text = (text, None) if "i" not in text else (text[: max(text.rfind("+"), text.rfind("-"))],
                                                                     text[max(text.rfind("+"), text.rfind("-")):-1])
            assert agree(re_text, s.real, 4) and (im_text is None and abs(s.imag) < 5e-5 or agree(im_text, s.imag, 4)), (
                values, name, out[name], s)
        if kpr > 0:
            assert agree(out["zeta"], ctl.damping_ratio(d["m"], bp, kpr), 4)
            assert agree(out["wn"], ctl.natural_frequency(d["m"], kpr), 4)
        x, _ = ctl.free_response(d["m"], bp, kpr, d["x0"], 0.0, [0.5, 1.0, 2.0])
        for key, value in zip(("x0.5", "x1", "x2"), x):
            assert agree(out[key], value, 4), (values, key, out[key], value)
    # the whole curve, as drawn, is free_response at the page's sample times
    state = c.page.evaluate(f"() => {{ const s = robolibExplorers.get('{ex['id']}').state; return [s.t, s.x]; }}")
    x, _ = ctl.free_response(d["m"], *ctl.closed_loop(d["m"], d["b"], d["k"], *[float(str(trials[-1][k])) for k in ("kp", "kv")]),
                             d["x0"], 0.0, state[0])
    assert np.allclose(state[1], x, rtol=0, atol=1e-9)


# ----------------------------------------------------------------------------- Chapter 2


def _same_angle(printed, rad, digits=1):
    """A printed angle in degrees against one in radians, to the printed digits, +180 and -180 being the same."""
    diff = (number(printed) - np.degrees(rad) + 180.0) % 360.0 - 180.0
    return abs(diff) <= 0.5 * 10.0 ** -digits + 1e-9


def test_rotation_readings_are_robolibs_including_gimbal_lock(chapter):
    from robolib import transforms as tf

    c = chapter(CH02)
    (ex,) = c.of_kind("rotation")
    rng = np.random.default_rng(2)
    trials = [("zyx", {"alpha": 30, "beta": 90, "gamma": 10}), ("zyx", {"alpha": 30, "beta": -90, "gamma": 10}),
              ("zyz", {"alpha": 30, "beta": 0, "gamma": 10}), ("zyz", {"alpha": 30, "beta": 180, "gamma": 10}),
              ("zyx", {"alpha": 0, "beta": 0, "gamma": 0}), ("zyz", {"alpha": 90, "beta": 180, "gamma": -90})]
    trials += [(("zyx", "zyz")[k % 2], random_values(rng, ex["data"]["sliders"])) for k in range(TRIALS)]
    for convention, values in trials:
        out = c.set(ex, {"convention": convention, **values})
        a, b, g = np.radians([float(str(values[k])) for k in ("alpha", "beta", "gamma")])
        R = tf.euler_zyx(a, b, g) if convention == "zyx" else tf.euler_zyz(a, b, g)
        for i in range(3):
            for j in range(3):
                assert agree(out[f"R{i}{j}"], R[i, j], 4), (convention, values, i, j)
        gamma, beta, alpha = tf.to_fixed_xyz(R)
        expected = {"fixed.gamma": gamma, "fixed.beta": beta, "fixed.alpha": alpha}
        expected.update(zip(("zyx.alpha", "zyx.beta", "zyx.gamma"), tf.to_euler_zyx(R)))
        expected.update(zip(("zyz.alpha", "zyz.beta", "zyz.gamma"), tf.to_euler_zyz(R)))
        k, theta = tf.to_angle_axis(R)
        expected["aa.theta"] = theta
        for key, rad in expected.items():
            assert _same_angle(out[key], rad), (convention, values, key, out[key], np.degrees(rad))
        if theta > 1e-6 and abs(theta - np.pi) > 1e-6:  # at 0 any axis, at 180 degrees k and -k, serve
            for i in range(3):
                assert agree(out[f"aa.k{i}"], k[i], 3), (convention, values, i, out[f"aa.k{i}"], k[i])
        # robolib's gimbal-lock branches (transforms.GIMBAL_TOL), whichever convention the sliders are in
        assert ("X-Y-Z and Z-Y-X" in out["lock"]) == (np.hypot(R[0, 0], R[1, 0]) < tf.GIMBAL_TOL), (values, out["lock"])
        assert ("of the Z-Y-Z" in out["lock"]) == (np.hypot(R[2, 0], R[2, 1]) < tf.GIMBAL_TOL), (values, out["lock"])
        if convention == "zyx" and abs(np.cos(b)) < 1e-9 or convention == "zyz" and abs(np.sin(b)) < 1e-9:
            assert "Gimbal lock" in out["lock"], (convention, values)


# ----------------------------------------------------------------------------- Chapter 4


def _solutions(out, rows, cols):
    return [[number(out[f"s{k}.{j}"]) for j in range(cols)] for k in range(rows) if out.get(f"s{k}.0", "").strip()]


def test_planar_ik_solutions_are_robolibs(chapter):
    from robolib.inverse import ik_planar3
    from robolib.kinematics import link_frames

    c = chapter(CH04)
    (ex,) = c.of_kind("ik_planar")
    d = ex["data"]
    arm = _model_for(d["arm"])
    rng = np.random.default_rng(4)
    trials = [{"x": 0.2, "y": 0.0, "phi": 0}, {"x": 0.21, "y": 0.05, "phi": 30}]  # on the boundary; out of reach
    for _ in range(TRIALS):  # goals the wrist reaches: frame {3} of random joint angles, rounded to the sliders' grid
        q = rng.uniform(-np.pi, np.pi, 3)
        p = link_frames(arm, q)[2][:2, 3]
        trials.append({"x": round(float(p[0]), 3), "y": round(float(p[1]), 3), "phi": int(rng.integers(-180, 181))})
    trials += [random_values(rng, d["sliders"]) for _ in range(2)]
    for values in trials:
        out = c.set(ex, values)
        x, y, phi = float(str(values["x"])), float(str(values["y"])), np.radians(float(str(values["phi"])))
        expected = ik_planar3(x, y, phi, d["L1"], d["L2"])
        got = _solutions(out, 2, 3)
        assert len(got) == len(expected), (values, out["status"], expected)
        assert ("Out of reach" in out["status"]) == (not expected)
        for g, e in zip(got, expected):
            assert all(agree(str(gv), ev, 2) for gv, ev in zip(g, np.degrees(e))), (values, g, np.degrees(e))
            assert np.allclose(link_frames(arm, np.radians(g))[2][:2, 3], [x, y], atol=1e-3)


def test_puma_ik_solutions_are_robolibs(chapter):
    from robolib.inverse import ik_puma560
    from robolib.kinematics import fk, random_configurations
    from robolib.transforms import euler_zyz, to_euler_zyz, transform

    c = chapter(CH04)
    (ex,) = c.of_kind("ik_puma")
    arm = _model_for(ex["data"]["arm"])
    trials = [{"x": 0.45, "y": 0.15, "z": -0.2, "alpha": 0, "beta": 180, "gamma": 0},
              {"x": 0.9, "y": 0.9, "z": 0.9, "alpha": 0, "beta": 90, "gamma": 0}]  # out of reach
    for q in random_configurations(arm, TRIALS, seed=11):  # poses the arm reaches, rounded to the sliders' grid
        T = fk(arm, q)
        a, b, g = np.degrees(to_euler_zyz(T[:3, :3]))
        p = np.clip(np.round(T[:3, 3] / 0.005) * 0.005, -0.9, 0.9)
        trials.append({"x": round(p[0], 3), "y": round(p[1], 3), "z": round(p[2], 3),
                       "alpha": int(round(a)), "beta": int(round(b)), "gamma": int(round(g))})
    for values in trials:
        out = c.set(ex, values)
        v = {k: float(str(values[k])) for k in values}
        T = transform(euler_zyz(*np.radians([v["alpha"], v["beta"], v["gamma"]])), [v["x"], v["y"], v["z"]])
        expected = ik_puma560(arm, T)
        got = _solutions(out, 8, 6)
        assert len(got) == len(expected), (values, out["status"], [np.degrees(e).round(2) for e in expected])
        for g, e in zip(got, expected):
            assert all(agree(str(gv), ev, 2) for gv, ev in zip(g, np.degrees(e))), (values, g, np.degrees(e).round(2))
        assert ("Out of reach" in out["status"]) == (not expected)


# ----------------------------------------------------------------------------- Chapter 5


def test_manipulability_and_ellipses_are_robolibs(chapter):
    from robolib.models import planar_2link
    from robolib.velocity import force_ellipse, jacobian, manipulability, singularity, velocity_ellipse

    c = chapter(CH05)
    (ex,) = c.of_kind("ellipse")
    d = ex["data"]
    arm = planar_2link(1.0, 0.6)
    assert np.array_equal(arm.dh_table(), np.array(d["arm"]["dh"])) and np.allclose(arm.tool, d["arm"]["tool"])
    rng = np.random.default_rng(6)
    trials = [{"q1": 30, "q2": 0}, {"q1": -45, "q2": 180}, {"q1": 10, "q2": 90}, {"q1": 0, "q2": 1}]
    trials += [random_values(rng, d["sliders"]) for _ in range(TRIALS)]
    for values in trials:
        out = c.set(ex, values)
        q = np.radians(slider_values(values, d["sliders"]))
        J = jacobian(arm, q)[:2]
        rv, _ = velocity_ellipse(J)
        rf, _ = force_ellipse(J)
        assert agree(out["w"], manipulability(J), 4), (values, out["w"])
        assert agree(out["smax"], rv[0], 4) and agree(out["smin"], rv[1], 4), (values, out["smax"], out["smin"], rv)
        assert agree(out["smin"], singularity(arm, q, rows=(0, 1)).sigma_min, 4)
        assert agree(out["v1"], rv[0], 4) and agree(out["v2"], rv[1], 4)
        for key, r in zip(("f1", "f2"), rf):
            assert (out[key] == "∞") if not np.isfinite(r) else agree(out[key], r, 4), (values, key, out[key], r)
        t2 = float(str(values["q2"]))
        assert agree(out["dist"], min(abs(t2) % 180, 180 - abs(t2) % 180), 1)
        assert ("Singular" in out["note"]) == (not np.isfinite(rf[-1]))


# ----------------------------------------------------------------------------- vision


def _page_image(data):
    import base64

    return np.frombuffer(base64.b64decode(data["pixels"]), np.uint8).reshape(data["height"], data["width"])


def test_threshold_counts_and_histogram_are_robolibs_and_opencvs(chapter):
    import cv2

    from robolib import vision as vis

    c = chapter(VISION)
    (ex,) = c.of_kind("threshold")
    img = _page_image(ex["data"])
    assert np.array_equal(img, vis.make_scene((240, 320), noise=12.0, lighting=30.0, seed=0)), "the page has the scene"
    hist = c.page.evaluate(f"() => robolibExplorers.get('{ex['id']}').state.hist")
    assert np.array_equal(hist, vis.histogram(img))
    assert np.array_equal(hist, cv2.calcHist([img], [0], None, [256], [0, 256]).ravel().astype(int))
    assert ex["data"]["otsu"] == vis.otsu_threshold(img)
    rng = np.random.default_rng(8)
    for t in [0, 255, int(ex["data"]["otsu"])] + [int(v) for v in rng.integers(0, 256, TRIALS)]:
        out = c.set(ex, {"t": t})
        on = int(vis.threshold(img, t).sum())
        assert on == int(cv2.threshold(img, t, 1, cv2.THRESH_BINARY)[1].sum())
        assert int(out["on"]) == on and out["t"] == str(t), (t, out)
        assert agree(out["percent"], 100 * on / img.size, 1)
    # the binary picture the page drew is robolib's threshold, pixel for pixel
    drawn = c.page.evaluate(f"""() => {{
        const c = document.querySelector('#{ex['id']} canvas');
        return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data.filter((_, i) => i % 4 == 0));
    }}""")
    assert np.array_equal(np.array(drawn).reshape(img.shape) // 255, vis.threshold(img, t))


def test_filter_results_are_robolibs(chapter):
    from robolib import vision as vis

    c = chapter(VISION)
    (ex,) = c.of_kind("filter")
    img = _page_image(ex["data"])
    h, w = img.shape
    rng = np.random.default_rng(10)
    trials = [("gaussian", -0.7), ("ideal", -1.0), ("butterworth", 0.0)]
    trials += [(str(rng.choice(ex["data"]["shapes"])), round(-2 + 0.02 * int(rng.integers(0, 101)), 2)) for _ in range(3)]
    for shape, exponent in trials:
        out = c.set(ex, {"shape": shape, "cutoff": exponent})
        cutoff = 10.0 ** float(str(exponent))
        lp = vis.lowpass(img, cutoff, shape)
        hp = img - lp
        assert agree(out["cutoff"], cutoff, 3)
        assert agree(out["lpmean"], lp.mean(), 3) and agree(out["hprms"], np.sqrt((hp ** 2).mean()), 3), (shape, exponent, out)
        assert agree(out["clp"], lp[h // 2, w // 2], 3) and agree(out["chp"], hp[h // 2, w // 2], 3), (shape, exponent, out)
        page_lp = np.array(c.page.evaluate(f"() => Array.from(robolibExplorers.get('{ex['id']}').state.lowpass)"))
        assert np.allclose(page_lp.reshape(h, w), lp, rtol=0, atol=1e-9), (shape, exponent)


# ----------------------------------------------------------------------------- Chapter 6


def test_torque_driven_arm_is_robolibs_simulation(chapter):
    from robolib.dynamics import gravity_terms, simulate
    from robolib.kinematics import fk
    from robolib.models import planar_2link
    from robolib.widgets.web import arm_dynamics_data

    c = chapter(CH06)
    (ex,) = c.of_kind("torque")
    d = ex["data"]
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    assert d["arm"] == arm_dynamics_data(arm), "the page has the arm of Fig. 6.6, masses included"
    q0, g, dt, steps = np.array(d["q0"]), d["gravity"], d["dt"], d["steps"]
    G = gravity_terms(arm, q0, g)
    assert np.allclose(d["G"], G, rtol=0, atol=1e-12)
    sl = d["sliders"]
    rng = np.random.default_rng(6)
    hold = {"tau1": table_index(sl, "tau1", d["G"][0]), "tau2": table_index(sl, "tau2", d["G"][1]), "t": 2.0}
    trials = [{}, hold, {**hold, "tau1": 0, "t": 0.37}, {"tau1": len(sl[0]["values"]) - 1, "tau2": 0, "t": 1.5}]
    trials += [random_values(rng, sl) for _ in range(TRIALS)]

    def run(tau, start):
        return simulate(arm, tau, start, np.zeros(2), dt, steps * dt, "rk4", g, progress=False)

    for values in trials:
        out = c.set(ex, values) if values else c.read(ex)
        values = values or {s["name"]: s["value"] for s in sl}
        tau = [value_of(values, sl, f"tau{i}") for i in (1, 2)]
        sim = run(tau, q0)
        # Driven hard, the arm is chaotic: a start moved by 1e-14 rad, about the rounding that differs between
        # the page's arithmetic and numpy's, can end a degree away.  Each reading may differ by that much.
        nudged = [run(tau, q0 + 1e-14 * e) for e in (np.array([1.0, 0.0]), np.array([0.0, -1.0]))]
        spread_q = np.degrees(np.max([np.abs(s.q - sim.q) for s in nudged], axis=0))
        spread_qd = np.degrees(np.max([np.abs(s.qd - sim.qd) for s in nudged], axis=0))
        k = int(round(value_of(values, sl, "t") / dt))
        deg, rate = np.degrees(sim.q[k]), np.degrees(sim.qd[k])
        for i in range(2):
            assert (agree(out[f"q{i + 1}"], deg[i], 2, spread_q[k, i])
                    and agree(out[f"qd{i + 1}"], rate[i], 2, spread_qd[k, i])), (values, out, deg, rate, spread_q[k])
        T = fk(arm, sim.q[k])
        reach = np.radians(spread_q[k].sum())  # how far the tip can move for that spread (links of 1 m)
        assert agree(out["x"], T[0, 3], 3, reach) and agree(out["y"], T[1, 3], 3, reach) and agree(out["t"], sim.t[k], 2)
        for printed, want, spread in zip(out["qend"].split(","), np.degrees(sim.q[-1]), spread_q[-1]):
            assert agree(printed, want, 2, spread), (values, out["qend"], np.degrees(sim.q[-1]), spread_q[-1])
        if values is hold:  # the holding torques hold the arm where it started
            assert all(agree(out[f"q{i}"], 0.0, 2) for i in (1, 2)), out
    # the whole run, as drawn, is robolib's
    q = c.page.evaluate(f"() => robolibExplorers.get('{ex['id']}').state.q")
    assert np.all(np.abs(np.array(q) - sim.q) <= 1e-9 + np.radians(spread_q)), "the drawn run is not robolib's"


# ----------------------------------------------------------------------------- Chapter 7


def _peaks(traj):
    """The largest |qd| and |qdd| of a trajectory, from a dense sampling with both sides of every break."""
    t = np.r_[np.linspace(traj.t0, traj.tf, 200001), traj.breaks[:, 0], traj.breaks[:, 0] - 1e-9]
    _, qd, qdd = traj(t[(t >= traj.t0) & (t <= traj.tf)])
    return np.abs(qd).max(), np.abs(qdd).max()


def test_via_point_paths_are_robolibs(chapter):
    from robolib.widgets.trajectory import SCHEME_NAMES, via_paths

    c = chapter(CH07)
    (ex,) = c.of_kind("via")
    d = ex["data"]
    sl = d["sliders"]
    rng = np.random.default_rng(7)
    trials = [{}, {"via2": 30, "t": 1.0}, {"via1": 100, "acc": 50, "t": 2.5}, {"time2": 1.25, "via2": 120, "t": 1.25},
              {"acc": 1000, "t": 5.0}, {"t": 0.0}]
    trials += [random_values(rng, sl) for _ in range(TRIALS + 2)]
    absent = 0
    for values in trials:
        out = c.set(ex, values) if values else c.read(ex)
        # the sliders not moved keep what the last trial left; read every slider back from the page
        held = {s["name"]: c.page.locator(f"#{ex['id']}-{s['name']}").input_value() for s in sl}
        P, T = np.array(d["points"]), np.array(d["times"])
        for i in range(1, len(P) - 1):
            P[i] = float(held[f"via{i}"])
        T[d["timed"]] = float(held[f"time{d['timed']}"])
        acc, t = float(held["acc"]), float(held["t"])
        paths = via_paths(P, T, acc)
        assert agree(out["t"], t, 2)
        for key, name in SCHEME_NAMES.items():
            if name not in paths:
                assert key == "lspb" and out[f"q.{key}"] == "—" and "too small" in out["lspb"], (values, out["lspb"])
                absent += 1
                continue
            q, qd, qdd = paths[name](t)
            vmax, amax = _peaks(paths[name])
            for slot, want in (("q", q), ("qd", qd), ("qdd", qdd)):
                assert agree(out[f"{slot}.{key}"], float(want), 2), (values, key, slot, out[f"{slot}.{key}"], want)
            assert abs(number(out[f"vmax.{key}"]) - vmax) <= 0.005 + 1e-6, (values, key, out[f"vmax.{key}"], vmax)
            assert abs(number(out[f"amax.{key}"]) - amax) <= 0.005 + 1e-6, (values, key, out[f"amax.{key}"], amax)
        if SCHEME_NAMES["lspb"] in paths:
            assert out["lspb"] == ""
            for i, tb in enumerate(paths[SCHEME_NAMES["lspb"]].info["blend_times"][:, 0]):
                assert agree(out[f"tb{i}"], tb, 3), (values, i, out[f"tb{i}"], tb)
        for i in range(1, len(P) - 1):
            assert agree(out[f"vh{i}"], paths[SCHEME_NAMES["heuristic"]].info["velocities"][i, 0], 2)
            assert agree(out[f"vc{i}"], paths[SCHEME_NAMES["continuous"]].info["velocities"][i, 0], 2)
        if values.get("via2") == 30 and len(values) == 2:  # below via 1 (40): the heuristic turns at via 1
            assert number(out["vh1"]) == 0 and number(out["vh2"]) != 0
    assert absent >= 1, "no trial made the blends too slow"


# ----------------------------------------------------------------------------- Chapter 11


def _complex(text):
    text = text.replace("−", "-").replace(" ", "")
    if "i" not in text:
        return number(text), 0.0
    cut = max(text.rfind("+"), text.rfind("-"))
    return number(text[:cut]), number(text[cut:-1])


def test_force_loop_roots_and_response_are_robolibs(chapter):
    from robolib import control as ctl
    from robolib import force as fo

    c = chapter(CH11)
    (ex,) = c.of_kind("force")
    d = ex["data"]
    sl = d["sliders"]
    assert c.read(ex)["kind"] == "critically damped", "the gains tuned on 5000 N/m start critically damped"
    rng = np.random.default_rng(11)
    ke80 = table_index(sl, "ke", 80000.0)
    trials = [{"ke": ke80, "feedforward": "desired"}, {"feedforward": "measured", "kpf": 0},
              {"feedforward": "none", "kpf": 400, "kvf": 0}, {"feedforward": "measured", "kpf": 900, "kvf": 60}]
    trials += [{**random_values(rng, sl), "feedforward": str(rng.choice(fo.FEEDFORWARD))} for _ in range(TRIALS + 2)]
    seen = set()
    for values in trials:
        out = c.set(ex, values)
        held = {s["name"]: c.page.locator(f"#{ex['id']}-{s['name']}").input_value() for s in sl}
        ke, kpf, kvf = (value_of(held, sl, n) for n in ("ke", "kpf", "kvf"))
        ff = c.page.locator(f"#{ex['id']}-feedforward").input_value()
        b, k = fo.force_closed_loop(d["m"], ke, kpf, kvf, ff)
        assert agree(out["bp"], b, 2) and agree(out["kp"], k, 2), (values, out)
        if k == 0:
            assert out["kind"] == "k′ = 0: no rest state" and out["rest"] == "—", out
            seen.add("no rest state")
            continue
        kind = ctl.classify(1.0, b, k)
        seen.add(kind)
        assert out["kind"] == kind, (values, out["kind"], kind)
        for name, s in zip(("s1", "s2"), ctl.characteristic_roots(1.0, b, k)):
            re_, im_ = _complex(out[name])
            assert agree(str(re_), s.real, 3) and agree(str(im_), s.imag, 3), (values, name, out[name], s)
        assert agree(out["zeta"], ctl.damping_ratio(1.0, b, k), 4) and agree(out["wn"], ctl.natural_frequency(1.0, k), 3)
        ess = fo.force_steady_state_error(d["m"], ke, kpf, d["fd"], 0.0, ff)
        assert agree(out["ess"], ess, 3) and agree(out["rest"], d["fd"] - ess, 3), (values, out["ess"], ess)
        fe = fo.force_step_response(d["m"], ke, kpf, kvf, d["fd"], d["probes"], feedforward=ff)
        for j, f in enumerate(fe):
            assert agree(out[f"f{j}"], f, 3), (values, j, out[f"f{j}"], f)
        ts = c.page.evaluate(f"() => robolibExplorers.get('{ex['id']}').state.t")
        curve = fo.force_step_response(d["m"], ke, kpf, kvf, d["fd"], ts, feedforward=ff)
        assert agree(out["peak"], curve.max(), 3)
        page_fe = c.page.evaluate(f"() => robolibExplorers.get('{ex['id']}').state.fe")
        assert np.allclose(page_fe, curve, rtol=0, atol=1e-9)
        assert agree(out["critical"], fo.critical_force_gains(d["m"], ke, kpf, ff)[1], 2)
    assert {"underdamped", "undamped", "no rest state"} <= seen, seen


# ----------------------------------------------------------------------------- the new explorers on a phone and by keyboard


@pytest.mark.parametrize("path, kind, name", [(CH06, "torque", "tau1"), (CH07, "via", "via2"), (CH11, "force", "ke")])
def test_a_computed_explorer_fits_a_phone_and_moves_by_keyboard(chapter, path, kind, name):
    c = chapter(path, viewport={"width": 390, "height": 844}, has_touch=True, is_mobile=True, device_scale_factor=2)
    (ex,) = c.of_kind(kind)
    root = c.page.locator(f"#{ex['id']}")
    overflow = root.evaluate("el => el.scrollWidth - el.clientWidth")
    assert overflow <= 1, f"the {kind} explorer is {overflow} px wider than the phone's column"
    slider = c.page.locator(f"#{ex['id']}-{name}")
    box = slider.bounding_box()
    assert box["width"] > 120 and box["height"] >= 24, box
    for svg in root.locator("svg.rx-svg").all():
        assert svg.bounding_box()["width"] <= root.bounding_box()["width"] + 1
    slider.focus()
    before, value = c.read(ex), float(slider.input_value())
    c.page.keyboard.press("ArrowRight")
    assert float(slider.input_value()) > value
    after = c.read(ex)
    assert after != before, "the arrow key moved the slider but not the readout"
    c.page.keyboard.press("ArrowLeft")
    assert c.read(ex) == before
