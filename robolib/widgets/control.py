"""PD gain explorers for Chapter 9: a live ipywidgets version, and a kernel-free one for the HTML book.

:func:`pd_explorer` needs a kernel; :func:`pd_web` computes in the reader's
page (``book/assets/explorers.js``).

Both draw the same figure: the closed-loop roots of m s^2 + (b + kv) s + (k + kp) = 0
in the s-plane (Craig eq. 9.37-9.38), and the response of the block released
from x(0) = x0 at rest, which is the error's response to a unit step of the set
point.  The live version keeps one matplotlib figure and only moves its lines,
then sends a PNG to an ``ipywidgets.Image``, so a slider move costs one redraw.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .. import control as ctl
from . import Blit

if TYPE_CHECKING:
    import ipywidgets

    from .web import WebExplorer

__all__ = ["PDExplorer", "pd_explorer", "pd_web"]

_CLASS_COLORS = {
    "underdamped": "tab:orange",
    "critically damped": "tab:green",
    "overdamped": "tab:blue",
    "undamped": "tab:red",
    "marginally stable": "tab:red",
}


class PDExplorer:
    """The figure behind :func:`pd_explorer` and the still of :func:`pd_web`.

    ``draw(kp, kv)`` updates it for one pair of gains; ``render(kp, kv)``
    returns it as PNG bytes.  ``kp_max`` and ``kv_max`` fix the axes so the
    picture does not jump while the gains change.

    Left, the closed-loop roots of m s^2 + (b + kv) s + (k + kp) = 0 in the
    s-plane (Craig eq. 9.37-9.38), coloured by the kind of response; right,
    the block's position released from x(0) = ``x0`` at rest, with the
    envelope x0 e^(-zeta wn t) / sqrt(1 - zeta^2) when it is underdamped.

    Parameters
    ----------
    m : float, optional
        Mass in kg (> 0).
    b : float, optional
        Damping in N s/m.
    k : float, optional
        Stiffness in N/m.
    x0 : float, optional
        Initial position in m.
    duration : float, optional
        Length of the simulated response in s (400 samples).
    kp_max, kv_max : float, optional
        The largest gains the sliders reach, in N/m and N s/m: they set the axis limits.
    dpi : float, optional
        Pixels per inch of the figure.
    figsize : tuple of float, optional
        (width, height) in inches.

    Attributes
    ----------
    fig : matplotlib.figure.Figure
        On its own Agg canvas, outside pyplot (nothing to close).
    ax_s, ax_x : matplotlib.axes.Axes
        The s-plane and the response.
    t : numpy.ndarray
        The sample times in s, shape (400,).

    Raises
    ------
    TypeError
        If ``m``, ``b`` or ``k`` is not a real number.
    ValueError
        If ``m`` is not > 0 or a value is not finite.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> ex = PDExplorer(m=1.0, b=1.0, k=1.0, figsize=(3.0, 2.0))
    >>> ex.draw(15.0, 7.0)  # b' = 8, k' = 16: zeta = 8 / (2 sqrt(16)) = 1
    'critically damped'
    >>> ex.draw(24.0, 1.0), ex.title.get_text()  # b' = 2, k' = 25: zeta = 0.2, wn = 5 rad/s
    ('underdamped', 'ζ = 0.20, ωn = 5.00 rad/s: underdamped')
    >>> ex.draw(-5.0, 0.0)  # k' = 1 - 5 < 0
    'unstable'
    """

    def __init__(
        self,
        m: float = 1.0,
        b: float = 1.0,
        k: float = 1.0,
        x0: float = 1.0,
        duration: float = 3.0,
        kp_max: float = 100.0,
        kv_max: float = 20.0,
        dpi: float = 72,
        figsize: tuple[float, float] = (9.6, 3.9),
    ):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.m, self.b, self.k = ctl._mbk(m, b, k)
        self.x0 = float(x0)
        self.dpi = dpi
        self.t = np.linspace(0.0, float(duration), 400)
        bmax, kmax = self.b + kv_max, self.k + kp_max
        re_min = -bmax / self.m * 1.05 - 0.5
        im_max = np.sqrt(kmax / self.m) * 1.1 + 0.5
        # A figure outside pyplot, on its own Agg canvas: never shown by the notebook itself.
        self.fig = Figure(figsize=figsize, dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.ax_s, self.ax_x = self.fig.subplots(1, 2, gridspec_kw={"width_ratios": [1, 1.5]})
        ax = self.ax_s
        ax.axhline(0, color="0.5", lw=0.8)
        ax.axvline(0, color="0.5", lw=0.8)
        ax.axvspan(0, 10 * abs(re_min), color="tab:red", alpha=0.06)
        ax.set_xlim(re_min, 0.08 * abs(re_min))
        ax.set_ylim(-im_max, im_max)
        ax.set_xlabel("real part (1/s)")
        ax.set_ylabel("imaginary part (rad/s)")
        ax.set_title("closed-loop roots")
        (self.roots,) = ax.plot([], [], "x", ms=13, mew=3)
        ax = self.ax_x
        ax.axhline(0, color="0.5", lw=0.8)
        (self.env_hi,) = ax.plot([], [], ":", color="0.5", lw=1.2, label="envelope")
        (self.env_lo,) = ax.plot([], [], ":", color="0.5", lw=1.2)
        (self.line,) = ax.plot([], [], lw=2.5, label="x(t)")
        ax.set_xlim(0, self.t[-1])
        ax.set_ylim(-1.05 * abs(self.x0), 1.15 * abs(self.x0))
        ax.set_xlabel("time (s)")
        ax.set_ylabel("position x")
        ax.legend(loc="upper right")
        self.title = ax.set_title("")
        self.fig.tight_layout()
        self._blit = Blit(self.fig, self.title, (self.roots, self.env_hi, self.env_lo, self.line))

    def draw(self, kp: float, kv: float) -> str:
        """Redraw for the gains kp, kv; returns the classification.

        Parameters
        ----------
        kp : float
            Position gain in N/m.
        kv : float
            Velocity gain in N s/m.

        Returns
        -------
        str
            :func:`robolib.control.classify` of the closed loop ("underdamped",
            "critically damped", "overdamped", "undamped", "marginally stable"),
            or "unstable" when b + kv or k + kp is negative (then the roots and
            the response are not drawn).

        Raises
        ------
        TypeError
            If ``kp`` or ``kv`` is not a real number.

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = PDExplorer(figsize=(3.0, 2.0))
        >>> ex.draw(0.0, 20.0), len(ex.line.get_xdata())  # b' = 21, k' = 1: two real roots
        ('overdamped', 400)
        """
        try:
            bp, kpr = ctl.closed_loop(self.m, self.b, self.k, kp, kv)
        except ValueError:
            self.roots.set_data([], [])
            self.line.set_data([], [])
            self.title.set_text("b' or k' < 0: unstable")
            return "unstable"
        s = ctl.characteristic_roots(self.m, bp, kpr)
        kind = ctl.classify(self.m, bp, kpr)
        color = _CLASS_COLORS.get(kind, "k")
        self.roots.set_data(s.real, s.imag)
        self.roots.set_color(color)
        x, _ = ctl.free_response(self.m, bp, kpr, self.x0, 0.0, self.t)
        self.line.set_data(self.t, x)
        self.line.set_color(color)
        if kind == "underdamped":
            env = abs(self.x0) * np.exp(s[0].real * self.t) / np.sqrt(1 - ctl.damping_ratio(self.m, bp, kpr) ** 2)
            self.env_hi.set_data(self.t, env)
            self.env_lo.set_data(self.t, -env)
        else:
            self.env_hi.set_data([], [])
            self.env_lo.set_data([], [])
        if kpr > 0:
            zeta, wn = ctl.damping_ratio(self.m, bp, kpr), ctl.natural_frequency(self.m, kpr)
            text = f"ζ = {zeta:.2f}, ωn = {wn:.2f} rad/s: {kind}"
        else:
            text = kind
        self.title.set_text(text)
        return kind

    def render(self, kp: float, kv: float) -> bytes:
        """The figure for kp, kv as PNG bytes, fast: only the lines, markers and title are redrawn.

        The axes, ticks and labels are rendered once and kept as a bitmap
        (blitting); each call restores it, draws the moving artists over it
        and encodes the PNG with OpenCV.

        Parameters
        ----------
        kp : float
            Position gain in N/m.
        kv : float
            Velocity gain in N s/m.

        Returns
        -------
        bytes
            A PNG of the whole figure (figsize times dpi pixels).

        Examples
        --------
        >>> import matplotlib; matplotlib.use("Agg")
        >>> ex = PDExplorer(figsize=(3.0, 2.0), dpi=72)
        >>> png = ex.render(15.0, 7.0)
        >>> png[1:4], int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")  # 3 x 2 in at 72 dpi
        (b'PNG', 216, 144)
        >>> ex.render(40.0, 2.0) != png
        True
        """
        self.draw(kp, kv)
        return self._blit.png()


def pd_explorer(
    m: float = 1.0,
    b: float = 1.0,
    k: float = 1.0,
    kp: float = 15.0,
    kv: float = 7.0,
    kp_max: float = 100.0,
    kv_max: float = 20.0,
    x0: float = 1.0,
    duration: float = 3.0,
) -> ipywidgets.VBox:
    """Live sliders for the PD gains of m x'' + b x' + k x = -kp x - kv x' (needs a kernel).

    Dragging kp or kv moves the two closed-loop roots and redraws the
    response at once.  Returns an ``ipywidgets.VBox``.

    Parameters
    ----------
    m, b, k : float, optional
        The plant: mass (kg), damping (N s/m), stiffness (N/m).
    kp, kv : float, optional
        The starting gains, N/m and N s/m.
    kp_max, kv_max : float, optional
        The sliders' upper ends (they start at 0).
    x0 : float, optional
        Initial position in m.
    duration : float, optional
        Length of the response in s.

    Returns
    -------
    ipywidgets.VBox
        ``[HBox([kp slider, kv slider]), Image]``; its ``explorer`` attribute
        is the :class:`PDExplorer`.

    Raises
    ------
    TypeError, ValueError
        For a bad plant, as :class:`PDExplorer`.

    See Also
    --------
    pd_web : the kernel-free counterpart.

    Examples
    --------
    The widgets can be built without a kernel; they only need one to be shown.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> box = pd_explorer(kp_max=50.0)
    >>> s_kp, s_kv = box.children[0].children
    >>> (s_kp.description, s_kp.min, s_kp.max), (s_kv.description, s_kv.value)
    (('kp', 0.0, 50.0), ('kv', 7.0))
    >>> image = box.children[1]
    >>> before = image.value
    >>> s_kp.value = 30.0  # what dragging the slider does: the picture is redrawn
    >>> image.value != before
    True
    """
    import ipywidgets as w

    ex = PDExplorer(m, b, k, x0=x0, duration=duration, kp_max=kp_max, kv_max=kv_max)
    s_kp = w.FloatSlider(value=kp, min=0.0, max=kp_max, step=0.5, description="kp", continuous_update=True)
    s_kv = w.FloatSlider(value=kv, min=0.0, max=kv_max, step=0.1, description="kv", continuous_update=True)
    image = w.Image(value=ex.render(kp, kv), format="png")

    def update(_change=None):
        image.value = ex.render(s_kp.value, s_kv.value)

    s_kp.observe(update, names="value")
    s_kv.observe(update, names="value")
    box = w.VBox([w.HBox([s_kp, s_kv]), image])
    box.explorer = ex
    return box


def pd_web(
    m: float = 1.0,
    b: float = 1.0,
    k: float = 1.0,
    kp: float = 15.0,
    kv: float = 7.0,
    kp_max: float = 100.0,
    kv_max: float = 20.0,
    x0: float = 1.0,
    duration: float = 3.0,
    title: str | None = None,
    caption: str | None = None,
) -> WebExplorer:
    """Kernel-free PD gains that compute in the page: kp and kv sliders, the roots and x(t) in closed form.

    The HTML book's counterpart of :func:`pd_explorer`.  The page gets the
    plant (m, b, k) and the sliders' ranges as JSON and runs its own port of
    :func:`robolib.control.closed_loop`, :func:`~robolib.control.characteristic_roots`,
    :func:`~robolib.control.classify` and :func:`~robolib.control.free_response`
    (Craig eq. 9.34-9.38) on every move: the two closed-loop roots in the
    s-plane, the block released from x(0) = ``x0`` at rest, and the name of the
    damping.

    Parameters
    ----------
    m, b, k : float, optional
        The plant: mass (kg), damping (N s/m), stiffness (N/m), with b, k >= 0.
    kp, kv : float, optional
        The starting gains, N/m and N s/m.
    kp_max, kv_max : float, optional
        The sliders' upper ends (they start at 0).
    x0 : float, optional
        Initial position in m.
    duration : float, optional
        Length of the response in s (400 samples).
    title, caption : str, optional
        The explorer's title and text description.

    Returns
    -------
    robolib.widgets.web.WebExplorer
        Kind ``"pd"``, with a PNG still at the starting gains.

    Raises
    ------
    TypeError, ValueError
        For a bad plant, as :class:`PDExplorer`; ``ValueError`` for a negative b or k.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> e = pd_web()
    >>> e.kind, [(s["name"], s["min"], s["max"], s["value"]) for s in e.data["sliders"]]
    ('pd', [('kp', 0.0, 100.0, 15.0), ('kv', 0.0, 20.0, 7.0)])
    """
    from .web import slider, web_explorer

    m, b, k = ctl._mbk(m, b, k)
    if b < 0 or k < 0:
        raise ValueError(f"b and k must be >= 0 (the sliders start at kp = kv = 0), got b = {b}, k = {k}")
    ex = PDExplorer(m, b, k, x0=x0, duration=duration, kp_max=kp_max, kv_max=kv_max, figsize=(8.6, 3.6))
    kind = ex.draw(kp, kv)
    sliders = [
        slider("kp", "kp (N/m)", 0.0, kp_max, 0.5, kp, "newtons per metre", 1),
        slider("kv", "kv (N s/m)", 0.0, kv_max, 0.1, kv, "newton seconds per metre", 1),
    ]
    data = {
        "m": m, "b": b, "k": k, "x0": float(x0), "duration": float(duration), "samples": 400,
        "kpMax": float(kp_max), "kvMax": float(kv_max), "sliders": sliders,
        "labelRoots": "The two closed-loop roots in the complex s-plane, as crosses coloured by the kind of damping",
        "labelResponse": f"The block's position x(t), released from x = {x0:g} m at rest, over {duration:g} s",
    }
    title = title or "PD gains, computed in the page: closed-loop roots and response"
    caption = caption or (
        f"The plant m x'' + b x' + k x = f with m = {m:g} kg, b = {b:g} N s/m, k = {k:g} N/m, under the PD law "
        "f = -kp x - kv x'. Two sliders set the gains kp and kv. Left, the two roots of "
        "m s^2 + (b + kv) s + (k + kp) = 0 in the s-plane; right, the block released from "
        f"x = {x0:g} m at rest, in closed form, with the envelope when it oscillates. Below the sliders, "
        "the roots, the damping ratio, the natural frequency, the name of the damping and x(t) at three times, "
        "all computed in the page (Craig eq. 9.34-9.38)."
    )
    return web_explorer("pd", data, title, caption, ex.fig, f"kp = {kp:g} N/m, kv = {kv:g} N s/m ({kind})")
