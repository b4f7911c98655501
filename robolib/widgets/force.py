"""The force-control explorer of Chapter 11: a mass pressing on an environment spring.

Sliders set the environment's stiffness k_e and the force gains kpf and kvf
of Craig's law (:func:`robolib.force.force_law`); the picture shows the two
closed-loop roots of s^2 + kvf s + k' = 0 and the measured force f_e(t) after
the desired force steps from 0 to f_d, in closed form
(:func:`robolib.force.force_step_response`).  The live version keeps one
matplotlib figure, moves only its lines and sends a PNG to an
``ipywidgets.Image``, as :mod:`robolib.widgets.control` does; it needs a kernel.

:func:`force_web` is its kernel-free counterpart for the HTML book: the same
sliders and menu, with the roots and the response computed in the reader's
page (``book/assets/explorers.js`` ports the closed loop and its closed-form
step response).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .. import control as ctl
from .. import force as fo
from .._validate import as_nonnegative, as_positive
from . import Blit

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = ["ForceExplorer", "force_explorer", "force_web"]

_COLORS = {
    "underdamped": "tab:orange",
    "critically damped": "tab:green",
    "overdamped": "tab:blue",
    "undamped": "tab:red",
}


class ForceExplorer:
    """The figure behind :func:`force_explorer`.

    ``draw(k_e, kpf, kvf, feedforward)`` updates it; ``render(...)`` returns
    it as PNG bytes.  The axes are fixed by the sliders' ranges, so the
    picture does not jump while they move.

    Left, the closed-loop roots in the s-plane (:func:`robolib.force.force_closed_loop`);
    right, f_e(t) from light contact at rest after f_d is commanded at
    t = 0, with f_d and the steady-state force f_d - e_ss as dotted lines.

    Parameters
    ----------
    m : float, optional
        The mass, kg, > 0.
    f_d : float, optional
        The desired force, N, > 0.
    duration : float, optional
        The response's length, s (400 samples).
    k_e_max, kpf_max, kvf_max : float, optional
        The sliders' upper ends (N/m, 1/s^2, 1/s); they set the axes.
    dpi : float, optional
        Pixels per inch.
    figsize : tuple of float, optional
        (width, height), inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot.
    ax_s, ax_f : matplotlib.axes.Axes
        The s-plane and the force response.
    t : numpy.ndarray, shape (400,)
        The sample times, s.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is not > 0.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> ex = ForceExplorer(m=2.0, figsize=(3.0, 2.0))
    >>> ex.draw(5000.0, 400.0, 40.0, "measured")          # s^2 + 40 s + 400: a double root at -20
    'critically damped'
    >>> ex.draw(5000.0, 400.0, 40.0, "desired")           # s^2 + 40 s + 2900: k_e / m adds to the stiffness
    'underdamped'
    >>> ex.title.get_text()
    'underdamped: ζ = 0.37, ωn = 53.9 rad/s, e_ss = 0 N'
    """

    def __init__(
        self,
        m: float = 2.0,
        f_d: float = 10.0,
        duration: float = 0.5,
        k_e_max: float = 1e5,
        kpf_max: float = 2000.0,
        kvf_max: float = 300.0,
        dpi: float = 72,
        figsize: tuple[float, float] = (9.6, 3.9),
    ):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.m, self.f_d = as_positive(m, "m"), as_positive(f_d, "f_d")
        duration = as_positive(duration, "duration")
        k_e_max, kpf_max = as_positive(k_e_max, "k_e_max"), as_positive(kpf_max, "kpf_max")
        kvf_max = as_positive(kvf_max, "kvf_max")
        self.k_e_max, self.kpf_max, self.kvf_max = k_e_max, kpf_max, kvf_max
        self.dpi = dpi
        self.t = np.linspace(0.0, duration, 400)
        re_min = -1.05 * kvf_max
        im_max = 1.1 * np.sqrt(kpf_max + k_e_max / self.m)
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.ax_s, self.ax_f = self.fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1.5]})
        ax = self.ax_s
        ax.axhline(0, color="0.5", lw=0.8)
        ax.axvline(0, color="0.5", lw=0.8)
        ax.set_xlim(re_min, 0.08 * abs(re_min))
        ax.set_ylim(-im_max, im_max)
        ax.set_xlabel("real part (1/s)")
        ax.set_ylabel("imaginary part (rad/s)")
        ax.set_title("closed-loop roots")
        (self.roots,) = ax.plot([], [], "x", ms=13, mew=3)
        ax = self.ax_f
        (self.target,) = ax.plot([0, duration], [self.f_d, self.f_d], ":", color="0.3", lw=1.5, label="$f_d$")
        (self.rest,) = ax.plot([], [], "--", color="0.55", lw=1.5, label="at rest")
        (self.line,) = ax.plot([], [], lw=2.5)  # coloured by the kind of response, so not in the legend
        ax.set_xlim(0, duration)
        ax.set_ylim(-0.05 * self.f_d, 2.05 * self.f_d)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("contact force $f_e$ (N)")
        ax.legend(loc="upper right")
        self.title = ax.set_title("", fontsize=11)
        self.fig.tight_layout()
        self._blit = Blit(self.fig, self.title, (self.roots, self.rest, self.line))

    def draw(self, k_e: float, kpf: float, kvf: float, feedforward: str = "desired") -> str:
        """Redraw for one environment and one pair of gains; returns the kind of response.

        Parameters
        ----------
        k_e : float
            Environment stiffness, N/m, > 0.
        kpf, kvf : float
            Force gains, 1/s^2 and 1/s, >= 0.
        feedforward : {"desired", "measured", "none"}
            The law's term beta.

        Returns
        -------
        str
            :func:`robolib.control.classify` of s^2 + kvf s + k' ("underdamped",
            "critically damped", "overdamped", "undamped"), or "no rest state"
            when k' = 0 (beta = f_e with kpf = 0: nothing pulls the force to f_d).

        Raises
        ------
        TypeError, ValueError
            For a bad argument, as :func:`robolib.force.force_closed_loop`.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = ForceExplorer(figsize=(3.0, 2.0))
        >>> ex.draw(5000.0, 0.0, 40.0, "measured")
        'no rest state'
        """
        b_closed, k_closed = fo.force_closed_loop(self.m, k_e, kpf, kvf, feedforward)
        if k_closed == 0:
            self.roots.set_data([0.0, -b_closed], [0.0, 0.0])
            self.roots.set_color("tab:red")
            self.line.set_data([], [])
            self.rest.set_data([], [])
            self.title.set_text("k' = 0: no rest state")
            return "no rest state"
        kind = ctl.classify(1.0, b_closed, k_closed)
        color = _COLORS.get(kind, "k")
        s = ctl.characteristic_roots(1.0, b_closed, k_closed)
        self.roots.set_data(s.real, s.imag)
        self.roots.set_color(color)
        f_e = fo.force_step_response(self.m, k_e, kpf, kvf, self.f_d, self.t, feedforward=feedforward)
        self.line.set_data(self.t, f_e)
        self.line.set_color(color)
        e_ss = fo.force_steady_state_error(self.m, k_e, kpf, self.f_d, 0.0, feedforward)
        self.rest.set_data([self.t[0], self.t[-1]], [self.f_d - e_ss] * 2)
        zeta = ctl.damping_ratio(1.0, b_closed, k_closed)
        wn = ctl.natural_frequency(1.0, k_closed)
        self.title.set_text(f"{kind}: ζ = {zeta:.2f}, ωn = {wn:.1f} rad/s, e_ss = {e_ss:.3g} N")
        return kind

    def render(self, k_e: float, kpf: float, kvf: float, feedforward: str = "desired") -> bytes:
        """The figure as PNG bytes; only the roots, the curves and the title are redrawn.

        Parameters
        ----------
        k_e, kpf, kvf, feedforward
            As :meth:`draw`.

        Returns
        -------
        bytes
            A PNG of the whole figure.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = ForceExplorer(figsize=(3.0, 2.0), dpi=72)
        >>> png = ex.render(5000.0, 400.0, 40.0)
        >>> png[1:4], int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
        (b'PNG', 216, 144)
        >>> ex.render(20000.0, 400.0, 40.0) != png
        True
        """
        self.draw(k_e, kpf, kvf, feedforward)
        return self._blit.png()


def _kvf_stops(kvf_max, kvf):
    """The kvf slider's stops, 1/s: every whole number from 0 to ``kvf_max``, and ``kvf`` itself."""
    return sorted({float(v) for v in np.arange(0.0, math.floor(kvf_max) + 1.0)} | {float(kvf)})


def force_explorer(
    m: float = 2.0,
    f_d: float = 10.0,
    k_e: float = 5000.0,
    kpf: float = 400.0,
    kvf: float = 110.0,
    feedforward: str = "desired",
    k_e_max: float = 1e5,
    kpf_max: float = 2000.0,
    kvf_max: float = 300.0,
    duration: float = 0.5,
) -> ipywidgets.VBox:
    """Live sliders for force control of a mass on an environment spring (needs a kernel).

    k_e moves over the preferred numbers from 100 N/m to ``k_e_max`` (twenty
    per decade, :func:`robolib.widgets.web.renard_series`), kpf in steps of
    10 / s^2 and kvf in steps of 1 / s with ``kvf`` itself as one more stop, as
    in :func:`force_web`: every stop is an exact value, so 5000 N/m is 5000 and
    gains tuned critical stay critical.  A menu picks beta.  Under the sliders
    a line gives the kvf that would make the loop critically damped in the
    current environment (:func:`robolib.force.critical_force_gains`).  Returns
    an ``ipywidgets.VBox``.

    Parameters
    ----------
    m : float, optional
        The mass, kg.
    f_d : float, optional
        The desired force, N.
    k_e, kpf, kvf : float, optional
        The starting values, N/m, 1/s^2, 1/s: the nearest stops of their sliders.
    feedforward : {"desired", "measured", "none"}, optional
        The starting beta.
    k_e_max, kpf_max, kvf_max : float, optional
        The sliders' upper ends.
    duration : float, optional
        The response's length, s.

    Returns
    -------
    ipywidgets.VBox
        ``[HBox([k_e, kpf, kvf]), HBox([menu, hint]), Image]``; its ``explorer``
        attribute is the :class:`ForceExplorer`.

    Raises
    ------
    TypeError, ValueError
        For a bad argument, as :class:`ForceExplorer`.

    Examples
    --------
    The widgets can be built without a kernel; they only need one to be shown.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> box = force_explorer()
    >>> s_ke, s_kpf, s_kvf = box.children[0].children
    >>> menu, hint = box.children[1].children
    >>> (s_ke.description, s_kpf.options[-1], s_kvf.value, menu.value)
    ('k_e (N/m)', ('2000', 2000.0), 110.0, 'desired')
    >>> hint.value
    'critically damped at this k_e: kvf = 107.7'
    >>> before = box.children[2].value
    >>> s_ke.value = 20000.0      # what dragging the slider does: a stiffer surface
    >>> box.children[2].value != before, hint.value
    (True, 'critically damped at this k_e: kvf = 204')

    One step of the stiffness slider, as the arrow key gives, lands on the
    next round value:

    >>> s_ke.index = s_ke.index + 1
    >>> s_ke.value, s_ke.label
    (22400.0, '22400')
    """
    import ipywidgets as w

    from .web import renard_series

    ex = ForceExplorer(m, f_d, duration=duration, k_e_max=k_e_max, kpf_max=kpf_max, kvf_max=kvf_max)
    style = {"description_width": "initial"}

    def stops(label, values, value, fmt):
        value = min(values, key=lambda v: abs(v - value))
        return w.SelectionSlider(options=[(format(v, fmt), v) for v in values], value=value,
                                 description=label, style=style)

    s_ke = stops("k_e (N/m)", renard_series(100.0, ex.k_e_max, per_decade=20), as_positive(k_e, "k_e"), "g")
    s_kpf = stops("kpf (1/s²)", [float(v) for v in np.arange(0.0, ex.kpf_max + 5.0, 10.0)], as_nonnegative(kpf, "kpf"),
                  "g")
    kvf = as_nonnegative(kvf, "kvf")
    s_kvf = stops("kvf (1/s)", _kvf_stops(ex.kvf_max, kvf), kvf, ".4g")
    names = {"desired": "f_d (desired)", "measured": "f_e (measured)", "none": "0 (none)"}
    menu = w.Dropdown(options=[(names[k], k) for k in fo.FEEDFORWARD], value=feedforward, description="beta =",
                      style=style)
    hint = w.Label()
    image = w.Image(format="png")

    def update(_change=None):
        try:
            _, kvf_c = fo.critical_force_gains(ex.m, s_ke.value, s_kpf.value, menu.value)
            hint.value = f"critically damped at this k_e: kvf = {kvf_c:.4g}"
        except ValueError:
            hint.value = "no critical damping: k' = 0"
        image.value = ex.render(s_ke.value, s_kpf.value, s_kvf.value, menu.value)

    for widget in (s_ke, s_kpf, s_kvf, menu):
        widget.observe(update, names="value")
    update()
    box = w.VBox([w.HBox([s_ke, s_kpf, s_kvf]), w.HBox([menu, hint]), image])
    box.explorer = ex
    return box


def force_web(
    m: float = 2.0,
    f_d: float = 10.0,
    k_e: float = 5000.0,
    kpf: float = 400.0,
    kvf: float | None = None,
    feedforward: str = "desired",
    k_e_range: tuple[float, float] = (100.0, 1e5),
    kpf_max: float = 2000.0,
    kvf_max: float = 300.0,
    duration: float = 0.5,
    probes: tuple[float, ...] = (0.02, 0.05, 0.1),
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free force control that computes in the page: k_e, kpf and kvf sliders and a menu for beta.

    The HTML book's counterpart of :func:`force_explorer`.  The page gets the
    mass, the desired force and the sliders as JSON and runs its own port of
    :func:`robolib.force.force_closed_loop`,
    :func:`~robolib.force.force_steady_state_error`,
    :func:`~robolib.force.critical_force_gains` and the closed form of
    :func:`~robolib.force.force_step_response` (the free response of
    s^2 + b' s + k' of :func:`robolib.control.free_response`, and the name of
    its damping by :func:`robolib.control.classify`) on every move (Craig
    Section 11.5).

    k_e moves over the preferred numbers from ``k_e_range[0]`` to
    ``k_e_range[1]`` (twenty per decade, :func:`robolib.widgets.web.renard_series`):
    round values on a logarithmic scale.  kpf moves in steps of 10 / s^2, kvf in
    steps of 1 / s with ``kvf`` itself as one more stop, so that the gains
    tuned critical on one surface are exactly on the slider.

    Parameters
    ----------
    m : float, optional
        The mass, kg, > 0.
    f_d : float, optional
        The desired force, N, > 0.
    k_e : float, optional
        The starting stiffness, N/m: the nearest of the slider's values.
    kpf : float, optional
        The starting force-error gain, 1/s^2, on the slider's grid of 10.
    kvf : float, optional
        The starting force-rate gain, 1/s; default critical at ``k_e``
        (:func:`robolib.force.critical_force_gains`).
    feedforward : {"desired", "measured", "none"}, optional
        The starting beta.
    k_e_range : (float, float), optional
        The stiffness slider's ends, N/m.
    kpf_max, kvf_max : float, optional
        The gain sliders' upper ends (they start at 0).
    duration : float, optional
        The response's length, s (400 samples).
    probes : tuple of float, optional
        Times, s, at which the readout prints f_e.
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"force"``, with the PNG still of :class:`ForceExplorer` at the starting values.

    Raises
    ------
    TypeError
        If an argument is not a real number.
    ValueError
        If an argument is out of range (as :class:`ForceExplorer` and
        :func:`robolib.force.force_closed_loop`), ``feedforward`` is unknown,
        or a starting gain lies beyond its slider.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> e = force_web()
    >>> ke, kpf, kvf = e.data["sliders"]
    >>> ke["values"][ke["value"]], kpf["value"], round(kvf["values"][kvf["value"]], 4)
    (5000.0, 400.0, 107.7033)
    >>> len(ke["values"]), ke["values"][:4], kvf["values"][106:110]
    (61, [100.0, 112.0, 125.0, 140.0], [106.0, 107.0, 107.70329614269008, 108.0])
    """
    from .web import renard_series, slider, table_slider, web_explorer

    m, f_d = as_positive(m, "m"), as_positive(f_d, "f_d")
    k_e = as_positive(k_e, "k_e")
    feedforward = fo._feedforward(feedforward)
    ke_values = renard_series(*(as_positive(v, "k_e_range") for v in k_e_range), per_decade=20)
    ke_slider = table_slider("ke", "k_e (N/m)", ke_values, k_e, "newtons per metre", 0)
    k_e = ke_slider["values"][ke_slider["value"]]
    if kvf is None:
        kvf = fo.critical_force_gains(m, k_e, kpf, feedforward)[1]
    kpf_max, kvf_max = as_positive(kpf_max, "kpf_max"), as_positive(kvf_max, "kvf_max")
    if not 0 <= kpf <= kpf_max or not 0 <= kvf <= kvf_max:
        raise ValueError(f"kpf and kvf must start on their sliders, 0 to {kpf_max:g} and 0 to {kvf_max:g}, "
                         f"got {kpf:g} and {kvf:g}")
    kvf_values = _kvf_stops(kvf_max, kvf)
    sliders = [
        ke_slider,
        slider("kpf", "kpf (1/s²)", 0.0, kpf_max, 10.0, kpf, "per second squared", 0),
        table_slider("kvf", "kvf (1/s)", kvf_values, kvf, "per second", 2),
    ]
    kpf = sliders[1]["value"]
    ex = ForceExplorer(m, f_d, duration=duration, k_e_max=ke_values[-1], kpf_max=kpf_max, kvf_max=kvf_max,
                       figsize=(9.4, 3.7))
    kind = ex.draw(k_e, kpf, kvf, feedforward)
    names = {"desired": "β = f_d (desired)", "measured": "β = f_e (measured)", "none": "β = 0 (none)"}
    data = {
        "m": m, "fd": f_d, "duration": float(duration), "samples": 400, "feedforward": feedforward,
        "options": [[k, names[k]] for k in fo.FEEDFORWARD], "probes": [float(t) for t in probes],
        "keMax": ke_values[-1], "kpfMax": kpf_max, "kvfMax": kvf_max, "sliders": sliders,
        "labelRoots": "The two roots of the force loop in the complex s-plane, as crosses coloured by the damping",
        "labelResponse": f"The contact force f_e against time after f_d = {f_d:g} N is commanded from light contact",
    }
    title = title or "Force control of a mass on a spring, computed in the page"
    caption = caption or (
        f"A mass of {m:g} kg pressing on an environment of stiffness k_e, under Craig's force law with the gains kpf "
        f"and kvf, after the desired force steps to f_d = {f_d:g} N from light contact at rest. Three sliders set "
        "k_e (newtons per metre, on a logarithmic scale), kpf (per second squared) and kvf (per second); a menu sets "
        "the feedforward term beta: f_d, the measured force f_e, or nothing. Left, the two roots of the force loop "
        "s^2 + b' s + k' = 0 in the s-plane; right, the contact force against time, with f_d and the force at rest. "
        "Below, b' and k', the roots, the damping ratio and natural frequency, the name of the damping, the "
        "steady-state error, the force at three times and its peak, and the kvf that would be critically damped on "
        "this surface, all computed in the page (Craig Section 11.5)."
    )
    beta = {"desired": "f_d", "measured": "f_e", "none": "0"}[feedforward]
    setting = f"k_e = {k_e:g} N/m, kpf = {kpf:g}, kvf = {kvf:.4g}, β = {beta} ({kind})"
    return web_explorer("force", data, title, caption, ex.fig, setting)
