"""A via-point explorer for Chapter 7: drag the via points, watch position, velocity and acceleration.

:class:`ViaExplorer` draws one joint's path through its via points, three
ways: cubics with Craig's heuristic via velocities, cubics with continuous
acceleration (the clamped spline), and linear segments with parabolic blends
(Craig Sec. 7.3).  :func:`via_explorer` puts a slider on every interior via
point and a choice of scheme above the picture; it needs a running kernel.
:func:`via_web` is its kernel-free counterpart for the HTML book: the page
computes the three schemes itself (``book/assets/explorers.js`` ports
:func:`robolib.trajectory.cubic_via` and :func:`robolib.trajectory.lspb_via`),
with every via point, one via time and the blend acceleration on sliders.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from .. import trajectory as tr
from . import Blit

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = ["ViaExplorer", "via_explorer", "via_web", "via_paths", "SCHEMES"]

#: The schemes the explorer offers, by the name on its buttons.
SCHEMES = ("heuristic", "continuous", "lspb")


class ViaExplorer:
    """The figure behind :func:`via_explorer`: one joint's path through via points, in degrees.

    ``draw(values, scheme)`` recomputes the path with the interior via points
    at ``values`` and redraws; ``render(values, scheme)`` returns it as PNG,
    redrawing only the curves and the title over a kept background while the
    axes need not widen (blitting, as :class:`robolib.widgets.control.PDExplorer`).

    Parameters
    ----------
    points : sequence of float
        The via points, degrees, k >= 3: start, interior points, goal.
    times : sequence of float
        Their times, s, increasing.
    acc : float, optional
        The blend acceleration of the "lspb" scheme, deg/s^2.
    dpi : float, optional
        Pixels per inch.
    figsize : tuple of float, optional
        (width, height) in inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot.
    axes : tuple of Axes
        Position, velocity, acceleration.
    points : numpy.ndarray
        The current via points, degrees.

    Raises
    ------
    TypeError
        If ``points`` or ``times`` is not numeric.
    ValueError
        If there are fewer than 3 points, or the times do not increase.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> ex = ViaExplorer([0, 40, 20, 60], [0, 1, 2, 3], figsize=(4.0, 4.0))
    >>> ex.draw([40, 20], "continuous")   # v1 = v2 = 12 deg/s, so the first cubic starts at 2 a2 = 216 deg/s²
    'continuous acceleration: peak 216.0 deg/s², peak speed 57.2 deg/s'
    >>> ex.draw([40, 20], "heuristic").startswith("heuristic")
    True
    """

    def __init__(
        self,
        points: Sequence[float],
        times: Sequence[float],
        acc: float = 400.0,
        dpi: float = 72,
        figsize: tuple[float, float] = (8.0, 6.4),
    ):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        P, T, _ = tr._via_points(points, times)
        if len(T) < 3:
            raise ValueError(f"points must hold at least 3 points (one via point to move), got {len(T)}")
        self.points = P[:, 0].copy()
        self.times = T
        self.acc = float(acc)
        self.dpi = dpi
        self.t = np.linspace(T[0], T[-1], 400)
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.axes = tuple(self.fig.subplots(3, 1, sharex=True))
        ax_q, ax_v, ax_a = self.axes
        (self.line_q,) = ax_q.plot([], [], lw=2.2, color="#0072B2")
        (self.dots,) = ax_q.plot([], [], "o", color="k", mfc="white", ms=7, zorder=5)
        (self.line_v,) = ax_v.plot([], [], lw=2.2, ls="--", color="#D55E00")
        (self.line_a,) = ax_a.plot([], [], lw=2.2, ls="-.", color="#009E73")
        for ax, label in zip(self.axes, ("position (deg)", "velocity (deg/s)", "acceleration (deg/s²)")):
            ax.set_ylabel(label)
            ax.axhline(0.0, color="0.5", lw=0.6)
            for tv in T:
                ax.axvline(tv, color="0.7", lw=0.8, ls=":")
            ax.grid(True, alpha=0.3)
        ax_a.set_xlabel("time (s)")
        ax_q.set_xlim(T[0], T[-1])
        self.title = ax_q.set_title("a title of a line, to keep room for one")
        self.fig.tight_layout()
        self.title.set_text("")
        self._blit = Blit(self.fig, self.title, (self.line_q, self.dots, self.line_v, self.line_a))
        self._fresh = np.ones(3, dtype=bool)  # which axes have not been fitted to a curve yet

    def path(self, values: Sequence[float] | None = None, scheme: str = "continuous") -> tr.Trajectory:
        """The trajectory for interior via points ``values`` (degrees) and a scheme of :data:`SCHEMES`.

        Parameters
        ----------
        values : sequence of float, optional
            The interior via points, degrees; default the current ones.
        scheme : {"heuristic", "continuous", "lspb"}, optional

        Returns
        -------
        robolib.trajectory.Trajectory

        Raises
        ------
        ValueError
            For an unknown scheme, the wrong number of values, or an "lspb"
            acceleration too small for the new points.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = ViaExplorer([0, 40, 20, 60], [0, 1, 2, 3], figsize=(3.0, 3.0))
        >>> q, qd, qdd = ex.path([30, 10], "continuous")(np.array([0.0, 1.0, 2.0, 3.0]))
        >>> (q.round(9) + 0.0).tolist(), ex.points.tolist()  # through the new points, which become the current ones
        ([0.0, 30.0, 10.0, 60.0], [0.0, 30.0, 10.0, 60.0])
        """
        if scheme not in SCHEMES:
            raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
        if values is not None:
            v = np.asarray(values, dtype=float)
            if v.shape != (len(self.points) - 2,):
                raise ValueError(
                    f"values must hold the {len(self.points) - 2} interior via points, got shape {v.shape}"
                )
            self.points[1:-1] = v
        if scheme == "lspb":
            return tr.lspb_via(self.points, self.times, self.acc)
        return tr.cubic_via(self.points, self.times, scheme)

    def draw(self, values: Sequence[float] | None = None, scheme: str = "continuous") -> str:
        """Redraw for the interior via points ``values`` (degrees); returns the title.

        Parameters
        ----------
        values : sequence of float, optional
            The interior via points, degrees.
        scheme : {"heuristic", "continuous", "lspb"}, optional

        Returns
        -------
        str
            The title: the scheme, its peak acceleration and peak speed, or
            why the scheme cannot make this path.

        Raises
        ------
        ValueError
            For an unknown scheme or the wrong number of values.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = ViaExplorer([0, 40, 60], [0, 1, 2], figsize=(3.0, 3.0), acc=10.0)
        >>> ex.draw([30], "lspb")  # a blend of 10 deg/s² cannot turn the path in time
        'LSPB: 10 deg/s² is too small for these points'
        >>> ex.draw([30], "heuristic").startswith("heuristic velocities: peak")
        True
        """
        names = {"heuristic": "heuristic velocities", "continuous": "continuous acceleration", "lspb": "LSPB"}
        try:
            traj = self.path(values, scheme)
        except ValueError as exc:
            if scheme != "lspb" or "too small" not in str(exc):
                raise
            for line in (self.line_q, self.line_v, self.line_a):
                line.set_data([], [])
            self.dots.set_data(self.times, self.points)
            self._fit(self.axes[0], self.points)
            text = f"LSPB: {self.acc:g} deg/s² is too small for these points"
            self.title.set_text(text)
            return text
        q, qd, qdd = traj(self.t)
        self.line_q.set_data(self.t, q)
        self.line_v.set_data(self.t, qd)
        self.line_a.set_data(self.t, qdd)
        self.dots.set_data(self.times, self.points)
        for ax, y in zip(self.axes, (np.r_[q, self.points], qd, qdd)):
            self._fit(ax, y)
        self._fresh[:] = False
        text = f"{names[scheme]}: peak {np.max(np.abs(qdd)):.1f} deg/s², peak speed {np.max(np.abs(qd)):.1f} deg/s"
        self.title.set_text(text)
        return text

    def _fit(self, ax, y):
        """Widen (never narrow) ``ax``'s y range to hold ``y``, with a margin; a change redraws the background."""
        i = self.axes.index(ax)
        lo, hi = float(np.min(y)), float(np.max(y))
        pad = 0.3 * max(hi - lo, 1.0)
        if self._fresh[i]:
            ax.set_ylim(lo - pad, hi + pad)
            self._blit.reset()
            return
        low, high = ax.get_ylim()
        if lo < low or hi > high:
            ax.set_ylim(min(low, lo - pad), max(high, hi + pad))
            self._blit.reset()

    def render(self, values: Sequence[float] | None = None, scheme: str = "continuous") -> bytes:
        """The figure for ``values`` and ``scheme`` as PNG bytes (the curves over a kept background).

        Parameters
        ----------
        values : sequence of float, optional
            The interior via points, degrees.
        scheme : {"heuristic", "continuous", "lspb"}, optional

        Returns
        -------
        bytes
            A PNG of the whole figure.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = ViaExplorer([0, 40, 60], [0, 1, 2], figsize=(3.0, 3.0))
        >>> png = ex.render([30], "heuristic")
        >>> png[1:4], ex.render([50], "heuristic") != png
        (b'PNG', True)
        """
        self.draw(values, scheme)
        return self._blit.png()


def via_explorer(
    points: Sequence[float] = (0.0, 40.0, 20.0, 60.0),
    times: Sequence[float] = (0.0, 1.0, 2.0, 3.0),
    scheme: str = "continuous",
    acc: float = 400.0,
    span: float = 60.0,
) -> ipywidgets.VBox:
    """Live sliders for the interior via points of one joint's path (needs a kernel).

    Each interior via point has a slider (degrees); buttons choose the
    scheme.  Moving either redraws position, velocity and acceleration.

    Parameters
    ----------
    points : sequence of float, optional
        The starting via points, degrees (k >= 3).
    times : sequence of float, optional
        Their times, s.
    scheme : {"heuristic", "continuous", "lspb"}, optional
        The scheme shown first.
    acc : float, optional
        The blend acceleration of the "lspb" scheme, deg/s^2.
    span : float, optional
        How far each slider reaches either side of its starting point, degrees.

    Returns
    -------
    ipywidgets.VBox
        ``[ToggleButtons, HBox(sliders), Image]``; its ``explorer`` attribute is
        the :class:`ViaExplorer`.

    Raises
    ------
    ValueError
        As :class:`ViaExplorer`, or for an unknown scheme.

    Examples
    --------
    The widgets can be built without a kernel; they only need one to be shown.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> box = via_explorer()
    >>> buttons, sliders, image = box.children
    >>> [s.description for s in sliders.children], buttons.value
    (['via 1', 'via 2'], 'continuous')
    >>> before = image.value
    >>> sliders.children[0].value = 55.0   # what dragging does: the picture is redrawn
    >>> image.value != before, box.explorer.points.tolist()
    (True, [0.0, 55.0, 20.0, 60.0])
    """
    import ipywidgets as w

    if scheme not in SCHEMES:
        raise ValueError(f"scheme must be one of {SCHEMES}, got {scheme!r}")
    ex = ViaExplorer(points, times, acc=acc)
    sliders = [
        w.FloatSlider(value=float(p), min=float(p) - span, max=float(p) + span, step=1.0,
                      description=f"via {i}", continuous_update=True)
        for i, p in enumerate(ex.points[1:-1], start=1)
    ]
    buttons = w.ToggleButtons(options=list(SCHEMES), value=scheme, description="scheme")
    image = w.Image(value=ex.render(None, scheme), format="png")

    def update(_change=None):
        image.value = ex.render([s.value for s in sliders], buttons.value)

    for s in sliders:
        s.observe(update, names="value")
    buttons.observe(update, names="value")
    box = w.VBox([buttons, w.HBox(sliders), image])
    box.explorer = ex
    return box


#: The legend names of the schemes, in :data:`SCHEMES` order.
SCHEME_NAMES = {"heuristic": "cubics, heuristic velocities", "continuous": "cubics, continuous acceleration",
                "lspb": "linear segments, parabolic blends"}


#: The short names of the schemes, for the rows of a table.
SCHEME_SHORT = {"heuristic": "cubics, heuristic", "continuous": "cubics, continuous", "lspb": "LSPB"}


def via_paths(points: Sequence[float], times: Sequence[float], acc: float = 400.0) -> dict:
    """The path through ``points`` (degrees) at ``times`` (s) in each scheme of :data:`SCHEMES`, by legend name.

    A scheme that cannot make the path (an LSPB whose ``acc``, deg/s^2, is
    too small for these points) is left out.

    Parameters
    ----------
    points : sequence of float
        The via points, degrees, k >= 2.
    times : sequence of float
        Their times, s, increasing.
    acc : float, optional
        The blend acceleration of the LSPB, deg/s^2.

    Returns
    -------
    dict
        Legend name -> :class:`robolib.trajectory.Trajectory`, in :data:`SCHEMES` order.

    Examples
    --------
    >>> list(via_paths([10, 40, 60], [0, 1, 2], acc=150.0))
    ['cubics, heuristic velocities', 'cubics, continuous acceleration', 'linear segments, parabolic blends']
    >>> list(via_paths([10, 100, 60], [0, 1, 2], acc=150.0))   # 150 deg/s² cannot reach 100 in 1 s
    ['cubics, heuristic velocities', 'cubics, continuous acceleration']
    """
    out = {}
    for scheme in SCHEMES:
        try:
            out[SCHEME_NAMES[scheme]] = (
                tr.lspb_via(points, times, acc) if scheme == "lspb" else tr.cubic_via(points, times, scheme)
            )
        except ValueError as exc:
            if scheme != "lspb" or "too small" not in str(exc):
                raise
    return out


def via_web(
    points: Sequence[float] = (10.0, 40.0, 60.0, 20.0, 30.0),
    times: Sequence[float] = (0.0, 1.0, 2.5, 3.5, 5.0),
    acc: float = 150.0,
    span: float = 60.0,
    timed: int | None = None,
    acc_range: tuple[float, float] = (50.0, 1000.0),
    t: float | None = None,
    samples: int = 301,
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free via points that compute in the page: the three schemes of :data:`SCHEMES`, redrawn live.

    The HTML book's counterpart of :func:`via_explorer`.  The page gets the via
    points and times as JSON and runs its own port of
    :func:`robolib.trajectory.cubic_via` (Craig's heuristic velocities and the
    velocities of continuous acceleration, eq. 7.11 per segment) and of
    :func:`robolib.trajectory.lspb_via` (eq. 7.24-7.26) on every move, as
    :func:`via_paths` makes them: a slider on every interior via point
    (degrees), one on the time of the via point ``timed``, one on the LSPB's
    blend acceleration and one on a time t at which the readout gives each
    scheme's position, velocity and acceleration.  Beside them: the three
    schemes' position, velocity and acceleration against time, the velocities
    at the via points, the peak speed and acceleration of each scheme, the
    blend times, and why the LSPB cannot be made when its acceleration is too
    small.

    Parameters
    ----------
    points : sequence of float, optional
        The via points, degrees, k >= 3: start, interior points, goal.
    times : sequence of float, optional
        Their times, s, increasing.
    acc : float, optional
        The starting blend acceleration of the LSPB, deg/s^2, on the slider's
        grid of 10 deg/s^2 within ``acc_range``.
    span : float, optional
        How far each via point's slider reaches either side of its point, degrees.
    timed : int, optional
        The interior via point whose time has a slider; default the middle one,
        ``len(points) // 2``.
    acc_range : (float, float), optional
        The blend acceleration slider's ends, deg/s^2.
    t : float, optional
        Where the time slider starts, s; default the time of ``timed``.
    samples : int, optional
        Sample times of the drawn curves (the breaks are added to them).
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"via"``, with a PNG still of the three schemes at the starting points.

    Raises
    ------
    TypeError
        If an argument is not numeric.
    ValueError
        For fewer than 3 points, times that do not increase, a ``timed`` that is
        not an interior via point, an ``acc`` outside ``acc_range``, or an
        ``acc`` too small for an LSPB through the points as given.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> e = via_web()
    >>> [(s["name"], s["min"], s["max"], s["value"]) for s in e.data["sliders"]][:4]
    [('via1', -20.0, 100.0, 40.0), ('via2', 0.0, 120.0, 60.0), ('via3', -40.0, 80.0, 20.0), ('time2', 1.25, 3.25, 2.5)]
    >>> e.kind, e.data["timed"], [s["name"] for s in e.data["sliders"]][4:]
    ('via', 2, ['acc', 't'])
    >>> via_web([10, 40, 60], [0, 1, 2], timed=0)
    Traceback (most recent call last):
        ...
    ValueError: timed must be an interior via point, 1 to 1, got 0
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from .._validate import as_positive
    from ..figures.trajectory import profiles
    from .web import setting_text, slider, web_explorer

    P, T, _ = tr._via_points(points, times)
    if P.shape[1] != 1:
        raise ValueError(f"points must be one joint's via points, shape (k,), got shape {np.shape(points)}")
    k = len(T)
    if k < 3:
        raise ValueError(f"points must hold at least 3 points (one via point to move), got {k}")
    if timed is None:
        timed = k // 2
    if isinstance(timed, bool) or not isinstance(timed, (int, np.integer)) or not 1 <= timed <= k - 2:
        raise ValueError(f"timed must be an interior via point, 1 to {k - 2}, got {timed!r}")
    timed = int(timed)
    acc, span = as_positive(acc, "acc"), as_positive(span, "span")
    lo_acc, hi_acc = (as_positive(a, "acc_range") for a in acc_range)
    if not lo_acc <= acc <= hi_acc:
        raise ValueError(f"acc must lie in acc_range, {lo_acc:g} to {hi_acc:g} deg/s^2, got {acc:g}")
    p = P[:, 0]
    paths = via_paths(p, T, acc)
    if len(paths) < len(SCHEMES):
        raise ValueError(f"acc = {acc:g} deg/s^2 is too small for an LSPB through the points as given, {p.tolist()}")
    gap = T[timed + 1] - T[timed - 1]
    t_lo = math.ceil((T[timed - 1] + 0.1 * gap) / 0.05 - 1e-9) * 0.05
    t_hi = math.floor((T[timed + 1] - 0.1 * gap) / 0.05 + 1e-9) * 0.05
    sliders = [slider(f"via{i}", f"via {i} (deg)", p[i] - span, p[i] + span, 1.0, p[i], "degrees", 0)
               for i in range(1, k - 1)]
    sliders += [
        slider(f"time{timed}", f"time of via {timed} (s)", t_lo, t_hi, 0.05, T[timed], "seconds", 2),
        slider("acc", "blend q̈ (deg/s²)", lo_acc, hi_acc, 10.0, acc, "degrees per second squared", 0),
        slider("t", "time t (s)", T[0], T[-1], 0.01, T[timed] if t is None else t, "seconds", 2),
    ]
    data = {
        "points": p, "times": T, "acc": acc, "timed": timed, "samples": int(samples), "sliders": sliders,
        "schemes": [[s, SCHEME_NAMES[s], SCHEME_SHORT[s]] for s in SCHEMES],
        "labelQ": "Position against time of the three schemes, with the via points as circles",
        "labelV": "Velocity against time of the three schemes",
        "labelA": "Acceleration against time of the three schemes",
    }
    fig = Figure(figsize=(7.5, 7.4))
    FigureCanvasAgg(fig)
    axes = fig.subplots(3, 1, sharex=True)
    tt = np.linspace(T[0], T[-1], 400)
    profiles(axes, paths, tt, points=(T, p))
    axes[0].get_legend().remove()  # one legend above the panels, where no curve can run under it
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncol=2, fontsize=10, frameon=False)
    for ax in axes:
        ax.grid(True, alpha=0.3)
    fig.tight_layout(rect=(0.0, 0.0, 1.0, 0.91))
    title = title or "Via points, computed in the page: three schemes through the same points"
    inner = ", ".join(f"{v:g}" for v in p[1:-1])
    caption = caption or (
        f"One joint's path through {k} points, {p[0]:g} degrees at {T[0]:g} s to {p[-1]:g} degrees at {T[-1]:g} s, "
        f"with the via points {inner} degrees in between, drawn three ways: cubics with Craig's heuristic via "
        "velocities (solid), cubics with the velocities that make the acceleration continuous (dashed), and "
        "linear segments with parabolic blends (dash-dotted). Sliders move each via point (degrees), the time of "
        f"via {timed} (seconds), the blends' acceleration (degrees per second squared) and a time t. Three plots "
        "show position, velocity and acceleration against time. Below, a table gives each scheme's position, "
        "velocity and acceleration at t and its peak speed and acceleration; then the velocities at the via points, "
        "the blend times, and a message when the acceleration is too small for the blends. All of it is computed "
        "in the page with the formulas of robolib.trajectory (Craig eq. 7.11 and 7.24-7.26)."
    )
    return web_explorer("via", data, title, caption, fig, setting_text(sliders[:-1]))
