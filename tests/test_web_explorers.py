"""The explorers the HTML book computes in the page: their Python side, and the JavaScript ports against robolib.

robolib.widgets.web.WebExplorer writes each explorer's data into the cell's
output as JSON; book/assets/explorers.js reads it and computes in the page.
These tests check the Python side (deterministic HTML, a fixed plain-text
line, a PNG still, sliders with units), and run the page's mathematics in
Node (when ``node`` is on the PATH) on many seeded random inputs against
robolib: fk, ik_planar3, ik_puma560, the Chapter 2 readings, Newton-Euler,
the mass matrix, the forward dynamics and the simulation of Chapter 6, the
via-point paths of Chapter 7, the PD roots and response, the force loop of
Chapter 11, the histogram and the 2-D FFT.  tests/browser/test_explorers.py
does the same through the sliders of the built pages.
"""

import json
import re
import shutil
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from arm_strategies import JOINT_LIMITS, on_limit  # noqa: E402

from robolib import control as ctl  # noqa: E402
from robolib import transforms as tf  # noqa: E402
from robolib import vision as vis  # noqa: E402
from robolib.inverse import ik_planar3, ik_puma560  # noqa: E402
from robolib.kinematics import fk, random_configurations  # noqa: E402
from robolib.models import planar_2link, planar_3link, puma560  # noqa: E402
from robolib.widgets import web  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "book" / "assets" / "explorers.js"


def _explorers():
    from robolib.widgets.control import pd_web
    from robolib.widgets.dynamics import ellipse_web, torque_web
    from robolib.widgets.force import force_web
    from robolib.widgets.kinematics import fk_web, ik_web, puma_ik_web
    from robolib.widgets.transforms import rotation_web
    from robolib.widgets.trajectory import via_web
    from robolib.widgets.vision import filter_web, threshold_web

    img = (np.add.outer(np.arange(12), np.arange(16)) * 7 % 256).astype(np.uint8)
    return {
        "fk planar": lambda: fk_web(planar_3link(0.1, 0.1, 0.05), np.radians([30, 40, 30])),
        "fk puma": lambda: fk_web(puma560(), np.radians([30, -40, -50, 40, 50, 0])),
        "ik planar": lambda: ik_web(planar_3link(0.1, 0.1, 0.05)),
        "ik puma": lambda: puma_ik_web(puma560()),
        "rotation": lambda: rotation_web(30, 45, 20),
        "ellipse": lambda: ellipse_web(planar_2link(1.0, 0.6), np.radians([30, 60])),
        "torque": lambda: torque_web(planar_2link(1.0, 1.0, 1.0, 1.0), [0.0, 0.0], tau=[20.0, 9.81], duration=0.5),
        "via": lambda: via_web(),
        "pd": lambda: pd_web(),
        "force": lambda: force_web(),
        "threshold": lambda: threshold_web(img),
        "filter": lambda: filter_web(img),
    }


EXPLORERS = _explorers()


@pytest.fixture(scope="module")
def built():
    with pytest.MonkeyPatch.context() as mp:  # made once for the module, before the autouse fixture sets STILLS
        mp.setenv(web.STILLS, "1")
        return {name: make() for name, make in EXPLORERS.items()}


def _data(html):
    return json.loads(re.search(r'class="robolib-explorer-data">(.*?)</script>', html, re.S).group(1))


def test_a_live_kernel_draws_no_still_and_closes_the_figure(monkeypatch):
    """Without STILLS set (JupyterLab, nbval) the explorer is the same HTML, without the PDF's picture."""
    import matplotlib.pyplot as plt

    from robolib.widgets.control import pd_web

    with_still = pd_web(m=1.0, b=1.0, k=1.0, kp=15.0, kv=7.0)
    monkeypatch.delenv(web.STILLS)
    before = plt.get_fignums()
    live = pd_web(m=1.0, b=1.0, k=1.0, kp=15.0, kv=7.0)
    assert live.still is None and live._repr_png_() is None and with_still.still[:4] == b"\x89PNG"
    assert live._repr_html_() == with_still._repr_html_()
    assert plt.get_fignums() == before  # the figure made for the still is not left for the notebook to show


@pytest.mark.parametrize("name", sorted(EXPLORERS))
def test_an_explorer_is_deterministic_html_with_a_still_and_a_fixed_line(built, name):
    e = built[name]
    assert isinstance(e, web.WebExplorer) and e.kind in web.KINDS
    assert repr(e) == web.TEXT
    again = EXPLORERS[name]()
    assert again._repr_html_() == e._repr_html_(), "the same input must give the same HTML (nbval compares it)"
    assert e._repr_png_().startswith(b"\x89PNG")
    html = e._repr_html_()
    assert 'class="robolib-explorer"' in html and f'data-kind="{e.kind}"' in html
    assert "http" not in html and "<script>" not in html and "0x" not in html  # nothing to fetch, run or vary
    assert _data(html) == e.data
    assert f'aria-describedby="{e.uid}-desc"' in html and e.caption in html.replace("&#x27;", "'")


@pytest.mark.parametrize("name", sorted(EXPLORERS))
def test_every_slider_is_labelled_with_its_unit_and_starts_on_its_grid(built, name):
    for s in built[name].data["sliders"]:
        assert re.search(r"\(.+\)$", s["label"]), s["label"]  # "θ1 (deg)", "x (m)", "kp (N/m)"
        assert s["min"] <= s["value"] <= s["max"]
        k = (s["value"] - s["min"]) / s["step"]
        assert abs(k - round(k)) < 1e-6, (s["name"], s["value"])
        if s.get("scale") == "table":  # the range input holds an index into increasing values
            assert (s["min"], s["max"], s["step"]) == (0.0, len(s["values"]) - 1.0, 1.0) and isinstance(s["value"], int)
            assert all(b > a for a, b in zip(s["values"], s["values"][1:]))


def test_every_kind_is_built_by_the_page_script():
    text = SCRIPT.read_text()
    for kind in web.KINDS:
        assert f"KINDS.{kind} = function" in text, kind


def test_the_json_cannot_close_its_script_element():
    e = web.WebExplorer("pd", {"note": "</script><script>alert(1)</script> & more"}, "t", "c")
    assert "</script><script>" not in e.html and e.html.count("</script>") == 1
    assert _data(e.html)["note"] == "</script><script>alert(1)</script> & more"


def test_bad_explorers_are_refused():
    with pytest.raises(ValueError, match="kind must be one of"):
        web.WebExplorer("movie", {}, "t", "c")
    with pytest.raises(ValueError, match="title and a caption"):
        web.WebExplorer("pd", {}, "t", " ")
    with pytest.raises(ValueError, match="finite"):
        web.WebExplorer("pd", {"x": float("inf")}, "t", "c")
    with pytest.raises(ValueError, match="step > 0"):
        web.slider("x", "x (m)", 0, 1, 0, 0.5)


def test_the_sphinx_extension_adds_the_script_only_where_an_explorer_is():
    import sys

    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    from explorers import has_explorer

    assert has_explorer(EXPLORERS["pd"]()._repr_html_())
    assert not has_explorer('<div class="robolib-scrubber">') and not has_explorer(None)


# ----------------------------------------------------------------------------- the page's mathematics, in Node

NODE = shutil.which("node")
needs_node = pytest.mark.skipif(NODE is None, reason="node is not installed")

HARNESS = """
const fs = require("fs"), vm = require("vm");
const sandbox = {window: {addEventListener: () => {}}, document: {readyState: "complete", querySelectorAll: () => []}, console, performance};
vm.createContext(sandbox);
vm.runInContext(fs.readFileSync(process.argv[1], "utf8"), sandbox);
const m = sandbox.window.robolibExplorers.math;
const input = JSON.parse(fs.readFileSync(0, "utf8"));
const out = input.map(([fn, args]) => (fn === "fft2" ? fft2(...args) : fn === "filterReal" ? filter(...args) : m[fn](...args)));
function filter(Fre, Fim, g, h, w) {
  const out = new Float64Array(h * w);
  m.filterReal(Float64Array.from(Fre), Float64Array.from(Fim), Float64Array.from(g), h, w,
               {w: m.makeFFT(w), h: m.makeFFT(h)}, out);
  return Array.from(out);
}
function fft2(re, im, h, w) {
  const R = Float64Array.from(re), I = Float64Array.from(im);
  m.fft2(R, I, h, w, false, {w: m.makeFFT(w), h: m.makeFFT(h)});
  return [Array.from(R), Array.from(I)];
}
process.stdout.write(JSON.stringify(out, (k, v) => (v === Infinity ? "inf" : v)));
"""


def node(calls):
    """Run ``[(function, args), ...]`` of ``robolibExplorers.math`` in Node; returns the results."""
    proc = subprocess.run([NODE, "-e", HARNESS, str(SCRIPT)], input=json.dumps(calls), capture_output=True, text=True,
                          check=True, timeout=120)
    return json.loads(proc.stdout)


def _arm_json(arm):
    spec = web.arm_data(arm)
    return spec


@needs_node
@pytest.mark.parametrize("arm", [planar_3link(0.1, 0.1, 0.05), puma560(), planar_2link(1.0, 0.6)], ids=lambda a: a.name)
def test_the_page_fk_is_robolibs(arm):
    Q = random_configurations(arm, 200, seed=1)
    prepared = ["prepareArm", [_arm_json(arm)]]
    (spec,) = node([prepared])
    out = node([["fk", [spec, q.tolist()]] for q in Q])
    assert np.allclose(np.array(out), fk(arm, Q), rtol=0, atol=1e-12)


@needs_node
def test_the_page_ik_is_robolibs():
    arm = puma560()
    (spec,) = node([["prepareArm", [_arm_json(arm)]]])
    params = {"a2": 0.4318, "a3": 0.0203, "d3": 0.15005, "d4": 0.4318}
    Ts = fk(arm, random_configurations(arm, 150, seed=2))
    far = Ts[0].copy()
    far[:3, 3] = [2.0, 0.0, 0.0]
    # each joint on each of its limits: the solutions come back a few ulps to either side
    on_limits = [fk(arm, on_limit(arm, joint, side)) for joint, side in JOINT_LIMITS]
    Ts = list(Ts) + [far] + on_limits
    got = node([["ikPuma560", [spec, params, T.tolist()]] for T in Ts])
    assert len(got[-12]) == len(ik_puma560(arm, on_limits[0])) == 2  # joint 1 at -160 deg keeps its solution
    for T, g in zip(Ts, got):
        want = ik_puma560(arm, T)
        assert len(g) == len(want) and np.allclose(np.reshape(g, (-1, 6)), np.reshape(want, (-1, 6)), rtol=0, atol=1e-9)
    rng = np.random.default_rng(3)
    goals = np.column_stack([rng.uniform(-0.22, 0.22, (300, 2)), rng.uniform(-np.pi, np.pi, 300)])
    got = node([["ikPlanar3", [x, y, phi, 0.1, 0.1]] for x, y, phi in goals] + [["ikPlanar3", [0.2, 0.0, 0.0, 0.1, 0.1]]])
    for (x, y, phi), g in zip(list(goals) + [(0.2, 0.0, 0.0)], got):
        want = ik_planar3(x, y, phi, 0.1, 0.1)
        assert len(g) == len(want) and np.allclose(np.reshape(g, (-1, 3)), np.reshape(want, (-1, 3)), rtol=0, atol=1e-12)


@needs_node
def test_the_page_rotation_readings_are_robolibs_at_and_away_from_gimbal_lock():
    rng = np.random.default_rng(4)
    angles = [list(a) for a in np.radians(rng.integers(-180, 181, (200, 3)).astype(float))]
    angles += [list(np.radians(a)) for a in ([30, 90, 10], [30, -90, 10], [30, 0, 10], [30, 180, 10], [0, 0, 0],
                                              [180, 0, 0], [90, 180, -90], [45, 120, 180])]
    calls = []
    for a in angles:
        calls += [["eulerZYX", a], ["eulerZYZ", a]]
    Rs = node(calls)
    assert np.allclose(Rs[0::2], [tf.euler_zyx(*a) for a in angles], rtol=0, atol=1e-15)
    assert np.allclose(Rs[1::2], [tf.euler_zyz(*a) for a in angles], rtol=0, atol=1e-15)
    Rs = [tf.euler_zyx(*a) for a in angles] + [tf.euler_zyz(*a) for a in angles]
    near = [tf.rot_axis(k / np.linalg.norm(k), 4.5e-9) for k in rng.normal(size=(10, 3))]  # just off the lock
    Rs += near + [R @ tf.roty(np.pi / 2) for R in near] + [tf.rotx(np.pi) @ R for R in near]
    out = node([[fn, [R.tolist()]] for R in Rs for fn in ("toFixedXYZ", "toEulerZYZ", "toAngleAxis")])
    for R, (fx, zyz, aa) in zip(Rs, zip(out[0::3], out[1::3], out[2::3])):
        assert np.allclose([fx["gamma"], fx["beta"], fx["alpha"]], tf.to_fixed_xyz(R), rtol=0, atol=1e-9)
        assert np.allclose([zyz["alpha"], zyz["beta"], zyz["gamma"]], tf.to_euler_zyz(R), rtol=0, atol=1e-9)
        assert fx["lock"] == bool(np.hypot(R[0, 0], R[1, 0]) < tf.GIMBAL_TOL)
        k, theta = tf.to_angle_axis(R)
        assert abs(aa["theta"] - theta) < 1e-9
        if 1e-6 < theta < np.pi - 1e-6:
            assert np.allclose(aa["k"], k, rtol=0, atol=1e-9)
        assert np.allclose(tf.rot_axis(aa["k"], aa["theta"]), R, rtol=0, atol=1e-9)


@needs_node
def test_the_page_pd_roots_and_response_are_robolibs():
    rng = np.random.default_rng(5)
    cases = [(1.0, 8.0, 16.0), (1.0, 2.0, 25.0), (1.0, 21.0, 1.0), (1.0, 0.0, 16.0), (1.0, 1.0, 0.0), (2.0, 8.0, 8.0)]
    cases += [(float(rng.uniform(0.2, 3)), float(rng.uniform(0, 20)), float(rng.uniform(0, 100))) for _ in range(100)]
    t = np.linspace(0, 3, 50).tolist()
    out = node([c for m, b, k in cases for c in (["charRoots", [m, b, k]], ["classify", [m, b, k]],
                                                   ["freeResponse", [m, b, k, 1.0, 0.0, t]])])
    for (m, b, k), roots, kind, x in zip(cases, out[0::3], out[1::3], out[2::3]):
        want = ctl.characteristic_roots(m, b, k)
        assert np.allclose([complex(r["re"], r["im"]) for r in roots], want, rtol=0, atol=1e-12)
        assert kind == ctl.classify(m, b, k)
        assert np.allclose(x, ctl.free_response(m, b, k, 1.0, 0.0, t)[0], rtol=0, atol=1e-12)


@needs_node
def test_the_page_histogram_and_fft_are_numpys():
    img = vis.make_scene((36, 40), noise=5.0, seed=2)
    (hist,) = node([["histogram", [img.ravel().tolist()]]])
    assert np.array_equal(hist, vis.histogram(img))
    for h, w in ((36, 40), (7, 11), (1, 9), (16, 15), (2, 67), (180, 240)):
        x = np.random.default_rng(h).normal(size=(h, w))
        ((re_, im_),) = node([["fft2", [x.ravel().tolist(), [0.0] * (h * w), h, w]]])
        F = np.fft.fft2(x)
        assert np.allclose(np.reshape(re_, (h, w)), F.real, rtol=0, atol=1e-9)
        assert np.allclose(np.reshape(im_, (h, w)), F.imag, rtol=0, atol=1e-9)


@needs_node
@pytest.mark.parametrize("shape", ["gaussian", "ideal", "butterworth"])
def test_the_page_filters_are_robolibs(shape):
    for h, w in ((36, 40), (7, 11), (180, 240), (9, 1)):
        img = np.random.default_rng(w).integers(0, 256, (h, w)).astype(float)
        F = np.fft.fft2(img)
        g = vis._mask(vis._radius(h, w, False), 0.15, "lowpass", shape, 2)
        (out,) = node([["filterReal", [F.real.ravel().tolist(), F.imag.ravel().tolist(), g.ravel().tolist(), h, w]]])
        assert np.allclose(np.reshape(out, (h, w)), vis.frequency_filter(img, 0.15, "lowpass", shape, 2), rtol=0, atol=1e-9)


def _random_massive_arm(rng, n):
    """An arm of n links with random DH parameters, revolute and prismatic joints, masses and rotated box inertias."""
    from robolib.dynamics import box_inertia, rotate_inertia
    from robolib.kinematics import Link, SerialArm
    from robolib.transforms import rot_axis

    links = []
    for i in range(n):
        mass = float(rng.uniform(0.2, 4.0))
        inertia = rotate_inertia(box_inertia(mass, *rng.uniform(0.05, 0.4, 3)), rot_axis(rng.normal(size=3), rng.uniform(-3, 3)))
        links.append(Link(float(rng.choice([0.0, np.pi / 2, -np.pi / 2, rng.uniform(-3, 3)])), float(rng.uniform(0, 0.5)),
                          float(rng.uniform(-0.3, 0.3)), float(rng.uniform(-3, 3)),
                          joint="prismatic" if i and rng.random() < 0.3 else "revolute",
                          mass=mass, com=rng.uniform(-0.3, 0.3, 3), inertia=inertia))
    return SerialArm(links)


@needs_node
def test_the_page_dynamics_is_robolibs():
    """Newton-Euler, the mass matrix and the forward dynamics of the page on random arms, against robolib.dynamics."""
    from robolib import dynamics as dy

    rng = np.random.default_rng(6)
    arms = [planar_2link(1.0, 1.0, 1.0, 1.0), puma560()] + [_random_massive_arm(rng, n) for n in (1, 2, 3, 4, 6)]
    for arm in arms:
        (spec,) = node([["prepareDynamics", [web.arm_dynamics_data(arm)]]])
        states = [rng.uniform(-2, 2, (4, arm.n)) for _ in range(8)]
        g = rng.normal(size=3) * 5
        calls = []
        for q, qd, qdd, tau in states:
            calls += [["newtonEuler", [spec, q.tolist(), qd.tolist(), qdd.tolist(), g.tolist()]],
                      ["massMatrix", [spec, q.tolist()]],
                      ["forwardDynamics", [spec, q.tolist(), qd.tolist(), tau.tolist(), g.tolist()]]]
        out = node(calls)
        for (q, qd, qdd, tau), ne, M, fd in zip(states, out[0::3], out[1::3], out[2::3]):
            assert np.allclose(ne, dy.newton_euler(arm, q, qd, qdd, gravity=g), rtol=0, atol=1e-11), arm.name
            assert np.allclose(M, dy.mass_matrix(arm, q), rtol=0, atol=1e-12), arm.name
            assert np.allclose(fd, dy.forward_dynamics(arm, q, qd, tau, gravity=g), rtol=1e-9, atol=1e-9), arm.name


@needs_node
@pytest.mark.parametrize("method", ["rk4", "euler"])
def test_the_page_simulation_is_robolibs_step_for_step(method):
    from robolib.dynamics import simulate

    rng = np.random.default_rng(7)
    arm = planar_2link(1.0, 1.0, 1.0, 1.0)
    (spec,) = node([["prepareDynamics", [web.arm_dynamics_data(arm)]]])
    g = [0.0, -9.81, 0.0]
    cases = [([29.43, 9.81], [0.0, 0.0]), ([0.0, 0.0], [0.3, -0.5])] + [
        (rng.uniform(-50, 50, 2).tolist(), rng.uniform(-1, 1, 2).tolist()) for _ in range(4)]
    out = node([["simulateArm", [spec, tau, q0, [0.0, 0.0], 0.01, 200, method, g]] for tau, q0 in cases])
    for (tau, q0), sim in zip(cases, out):
        want = simulate(arm, tau, q0, [0.0, 0.0], 0.01, 2.0, method, g, progress=False)
        assert np.allclose(sim["q"], want.q, rtol=0, atol=1e-9), (tau, q0, np.abs(np.array(sim["q"]) - want.q).max())
        assert np.allclose(sim["qd"], want.qd, rtol=0, atol=1e-8), (tau, q0)


def _via_cases(rng, count):
    cases = [([10.0, 40.0, 60.0, 20.0, 30.0], [0.0, 1.0, 2.5, 3.5, 5.0], 150.0),
             ([0.0, 1.0, 0.0], [0.0, 1.0, 2.0], 20.0), ([10.0, 100.0, 60.0], [0.0, 1.0, 2.0], 150.0),  # too small
             ([0.0, 0.0, 5.0, 5.0], [0.0, 1.0, 2.0, 3.0], 40.0), ([10.0, 40.0, 60.0], [0.0, 1.0, 2.0], 70.0)]
    for _ in range(count):
        k = int(rng.integers(3, 8))
        times = np.cumsum(np.r_[rng.uniform(0, 1), rng.uniform(0.3, 2.0, k - 1)])
        cases.append((rng.uniform(-90, 90, k).round(0).tolist(), times.tolist(), float(rng.choice([30.0, 100.0, 400.0, 2000.0]))))
    return cases


@needs_node
def test_the_page_via_paths_are_robolibs():
    """cubic_via (both velocity rules) and lspb_via of the page against robolib.trajectory, refusals included."""
    from robolib import trajectory as tr

    rng = np.random.default_rng(8)
    cases = _via_cases(rng, 60)
    calls = []
    for P, T, acc in cases:
        calls += [["cubicVia", [P, T, "heuristic"]], ["cubicVia", [P, T, "continuous"]], ["lspbVia", [P, T, acc]]]
    out = node(calls)
    probes = []
    for (P, T, acc), h, c, lsp in zip(cases, out[0::3], out[1::3], out[2::3]):
        ts = np.r_[np.linspace(T[0] - 0.5, T[-1] + 0.5, 37), T, rng.uniform(T[0], T[-1], 5)]
        for got, scheme in ((h, "heuristic"), (c, "continuous")):
            want = tr.cubic_via(P, T, scheme)
            assert np.allclose(got["velocities"], want.info["velocities"][:, 0], rtol=0, atol=1e-9), (P, T, scheme)
            probes.append((want, got, ts))
        try:
            want = tr.lspb_via(P, T, acc)
        except ValueError as exc:
            assert "too small" in str(exc) and "error" in lsp, (P, T, acc, lsp)
            continue
        assert "error" not in lsp, (P, T, acc, lsp["error"])
        for key, name in (("blendTimes", "blend_times"), ("velocities", "velocities"), ("linearTimes", "linear_times")):
            assert np.allclose(lsp[key], want.info[name][:, 0], rtol=0, atol=1e-9), (P, T, acc, key)
        probes.append((want, lsp, np.r_[ts, np.ravel(want.breaks)]))
    values = node([["evalPath", [got, float(t)]] for _, got, ts in probes for t in ts])
    peaks = node([["pathPeaks", [got]] for _, got, _ in probes])
    i = 0
    for (want, got, ts), peak in zip(probes, peaks):
        q, qd, qdd = want(ts)
        page = np.array(values[i:i + len(ts)])
        i += len(ts)
        assert np.allclose(page[:, 0], q, rtol=0, atol=1e-9) and np.allclose(page[:, 1], qd, rtol=0, atol=1e-9)
        assert np.allclose(page[:, 2], qdd, rtol=0, atol=1e-9), want.kind
        # the exact peaks are those of a dense sampling, with both sides of every break
        dense = np.r_[np.linspace(want.t0, want.tf, 20001), want.breaks[:, 0], want.breaks[:, 0] - 1e-9]
        dense = dense[(dense >= want.t0) & (dense <= want.tf)]
        _, qd, qdd = want(dense)
        assert abs(peak["speed"] - np.abs(qd).max()) < 1e-4 * max(1.0, np.abs(qd).max()), (want.kind, peak)
        assert abs(peak["acc"] - np.abs(qdd).max()) < 1e-5 * max(1.0, np.abs(qdd).max()), (want.kind, peak)


@needs_node
def test_the_page_force_loop_is_robolibs():
    from robolib import force as fo

    rng = np.random.default_rng(9)
    cases = [(2.0, 5000.0, 400.0, 2 * np.sqrt(2900.0), "desired"), (2.0, 5000.0, 400.0, 40.0, "measured"),
             (2.0, 80000.0, 400.0, 107.7, "desired"), (2.0, 1000.0, 0.0, 0.0, "none"), (2.0, 5000.0, 0.0, 30.0, "measured")]
    cases += [(float(rng.uniform(0.5, 5)), float(10 ** rng.uniform(2, 5)), float(rng.uniform(0, 2000)),
               float(rng.uniform(0, 300)), str(rng.choice(fo.FEEDFORWARD))) for _ in range(80)]
    t = np.linspace(0, 0.5, 41).tolist()
    calls = []
    for m, ke, kpf, kvf, ff in cases:
        calls += [["forceClosedLoop", [m, ke, kpf, kvf, ff]], ["forceSteadyStateError", [m, ke, kpf, 10.0, 1.5, ff]],
                  ["criticalForceGain", [m, ke, kpf, ff]], ["forceStepResponse", [m, ke, kpf, kvf, 10.0, t, ff]]]
    out = node(calls)
    for (m, ke, kpf, kvf, ff), cl, ess, crit, fe in zip(cases, out[0::4], out[1::4], out[2::4], out[3::4]):
        b, k = fo.force_closed_loop(m, ke, kpf, kvf, ff)
        assert np.isclose(cl["b"], b, rtol=1e-15, atol=0) and np.isclose(cl["k"], k, rtol=1e-15, atol=0)
        if k > 0:
            assert np.isclose(ess, fo.force_steady_state_error(m, ke, kpf, 10.0, 1.5, ff), rtol=1e-12, atol=1e-12)
            assert np.isclose(crit, fo.critical_force_gains(m, ke, kpf, ff)[1], rtol=1e-15, atol=0)
            want = fo.force_step_response(m, ke, kpf, kvf, 10.0, t, feedforward=ff)
            assert np.allclose(fe, want, rtol=0, atol=1e-9), (m, ke, kpf, kvf, ff)
        else:  # no rest state: robolib refuses, the page says NaN
            assert ess is None and crit is None
            with pytest.raises(ValueError, match="must be > 0"):
                fo.force_steady_state_error(m, ke, kpf, 10.0, 1.5, ff)


def test_the_torque_explorer_gives_the_page_the_arm_its_masses_and_the_holding_torques():
    from robolib.dynamics import gravity_terms
    from robolib.kinematics import Link, SerialArm
    from robolib.widgets.dynamics import torque_web

    arm = planar_2link(1.0, 0.8, 1.5, 0.5)
    e = torque_web(arm, [0.3, -0.2], tau=[10.0, -3.2], tau_max=40.0, duration=1.0, dt=0.02)
    d = e.data
    assert e.kind == "torque" and e.still[1:4] == b"PNG"
    assert d["arm"]["mass"] == [1.5, 0.5] and np.allclose(d["arm"]["com"], [l.com for l in arm.links], rtol=0, atol=0)
    assert np.array_equal(np.reshape(d["arm"]["inertia"], (2, 3, 3)), [l.inertia for l in arm.links])
    assert d["arm"]["dh"] == arm.dh_table().tolist() and d["q0"] == [0.3, -0.2]
    G = gravity_terms(arm, [0.3, -0.2], (0.0, -9.81, 0.0))
    assert d["G"] == G.tolist() and (d["steps"], d["dt"], d["method"], d["every"]) == (50, 0.02, "rk4", 5)
    tau1, tau2, t = d["sliders"]
    for s, g, start in ((tau1, G[0], 10.0), (tau2, G[1], -3.0)):  # -3.2 is not a stop: the nearest, -3.0, is
        assert g in s["values"] and s["values"][0] == -40.0 and s["values"][-1] == 40.0
        assert len(s["values"]) == 162 and s["values"][s["value"]] == start
    assert (t["label"], t["min"], t["max"], t["step"], t["value"]) == ("time t (s)", 0.0, 1.0, 0.02, 1.0)
    assert f"holding torques G = ({G[0]:.2f}, {G[1]:.2f}) N m" in e.caption
    assert "RK4 steps of 20 ms" in e.caption
    assert torque_web(arm, [0.0, 0.0]).data["sliders"][0]["values"][0] == -50.0  # by default it starts holding
    start = torque_web(arm, [0.0, 0.0]).data["sliders"]
    assert [s["values"][s["value"]] for s in start[:2]] == gravity_terms(arm, [0.0, 0.0], (0.0, -9.81, 0.0)).tolist()
    with pytest.raises(ValueError, match="within ±tau_max"):
        torque_web(arm, [0.0, 0.0], tau=[60.0, 0.0])
    with pytest.raises(ValueError, match="whole number of steps"):
        torque_web(arm, [0.0, 0.0], duration=1.005)
    with pytest.raises(ValueError, match="planar"):
        torque_web(SerialArm([Link(np.pi / 2, 0, 0, mass=1.0), Link(0, 1, 0, mass=1.0)]), [0.0, 0.0])
    with pytest.raises(ValueError, match=r"q0 must have shape \(2,\)"):
        torque_web(arm, [0.0, 0.0, 0.0])
