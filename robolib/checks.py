"""Comparing our numbers with the notes, and self-checks for exercises.

:func:`compare` builds the small table that every worked example ends with:
the value the notes print, the value robolib computes, their largest
difference, and a verdict.  :func:`check` is the helper a student calls on an
exercise answer.
"""

import html

import numpy as np

from ._validate import as_nonnegative

__all__ = ["Comparison", "compare", "check", "fmt", "fmt_diff"]


#: Differences below this are rounding noise, whose last bits vary between machines;
#: they are shown as "< 1e-12" so that stored notebook outputs stay the same everywhere.
NOISE = 1e-12


def fmt(value, digits=4):
    """Format a number or array for a table: ``digits`` decimals, no ``-0``.

    Entries below 1e-12 are rounding noise and print as 0.  An array whose
    largest entry is below 10^-(digits-1) (say 5.93e-4) would print as
    0.0006 with fixed decimals, so it is shown in scientific notation.
    """
    arr = np.asarray(value, dtype=float)
    arr = np.where(np.abs(arr) < NOISE, 0.0, arr)
    biggest = float(np.max(np.abs(arr))) if arr.size else 0.0
    small = 10.0 ** -(digits - 1) if digits >= 2 else 0.5 * 10.0**-digits
    spec = f".{max(digits - 1, 1)}e" if 0.0 < biggest < small else f".{digits}f"
    arr = np.where(np.abs(arr) < 0.5 * 10.0**-digits, 0.0, arr) if spec.endswith("f") else arr
    return _fmt(arr, spec)


def _fmt(arr, spec):
    if arr.ndim == 0:
        return format(float(arr), spec)
    if arr.ndim == 1:
        return "[" + ", ".join(format(float(v), spec) for v in arr) + "]"
    return "[" + ",\n ".join(_fmt(row, spec) for row in arr) + "]"


def fmt_diff(diff):
    """A difference with two significant digits, or ``< 1e-12`` for rounding noise."""
    return f"< {NOISE:g}" if diff < NOISE else f"{diff:.2e}"


class Comparison:
    """Rows of (quantity, the notes' value, ours, max |difference|, verdict).

    Renders as an HTML table in a notebook and as aligned text elsewhere.
    ``all_agree`` says whether every row is within its tolerance.
    """

    def __init__(self, title=""):
        self.title = title
        self.rows = []

    def add(self, quantity, printed, ours, tol, note=""):
        printed_arr = np.asarray(printed, dtype=float)
        ours_arr = np.asarray(ours, dtype=float)
        if printed_arr.shape != ours_arr.shape:
            raise ValueError(f"{quantity}: the notes' value has shape {printed_arr.shape}, ours {ours_arr.shape}")
        diff = float(np.max(np.abs(printed_arr - ours_arr)))
        agrees = diff <= tol
        verdict = f"agrees (within {tol:g})" if agrees else f"differs (beyond {tol:g})"
        if note:
            verdict += f": {note}"
        self.rows.append((quantity, printed_arr, ours_arr, diff, agrees, verdict))
        return self

    @property
    def all_agree(self):
        return all(row[4] for row in self.rows)

    def disagreements(self):
        """The quantities whose difference is beyond tolerance."""
        return [row[0] for row in self.rows if not row[4]]

    def __repr__(self):
        lines = [self.title] if self.title else []
        for quantity, printed, ours, diff, _, verdict in self.rows:
            lines.append(f"{quantity}: max |diff| = {fmt_diff(diff)}, {verdict}")
            lines.append("  notes:   " + fmt(printed).replace("\n", "\n           "))
            lines.append("  robolib: " + fmt(ours).replace("\n", "\n           "))
        return "\n".join(lines)

    def _repr_html_(self):
        def cell(arr):
            return "<pre>" + html.escape(fmt(arr)) + "</pre>"

        head = "<tr><th>quantity</th><th>the notes</th><th>robolib</th><th>max |diff|</th><th>verdict</th></tr>"
        body = "".join(
            f"<tr><td>{html.escape(q)}</td><td>{cell(p)}</td><td>{cell(o)}</td>"
            f"<td>{html.escape(fmt_diff(d))}</td><td>{'&#10004; ' if ok else '&#10008; '}{html.escape(v)}</td></tr>"
            for q, p, o, d, ok, v in self.rows
        )
        caption = f"<caption>{html.escape(self.title)}</caption>" if self.title else ""
        return f'<table class="robolib-comparison">{caption}<thead>{head}</thead><tbody>{body}</tbody></table>'


def compare(quantity, printed, ours, tol, note="", title=""):
    """A one-row :class:`Comparison`; call ``.add`` on it for more rows."""
    return Comparison(title).add(quantity, printed, ours, tol, note)


def check(answer, expected, tol=1e-3, hint=""):
    """Check an exercise answer against the expected value, within ``tol``.

    Prints a verdict rather than raising, so that a wrong answer teaches
    instead of stopping the notebook, and returns True or False.  A
    ``tol`` that is negative or not finite is the author's mistake, not the
    student's, and raises ``ValueError``.
    """
    tol = as_nonnegative(tol, "tol")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        print(f"Not a number: your answer is {type(answer).__name__} {answer!r}.")
        return False
    e = np.asarray(expected, dtype=float)
    if a.shape != e.shape:
        print(f"Not yet: your answer has shape {a.shape}, the expected one {e.shape}.")
        return False
    if not np.all(np.isfinite(a)):
        print("Not yet: your answer contains NaN or infinity.")
        return False
    err = float(np.max(np.abs(a - e)))
    if err <= tol:
        print(f"Correct (largest error {fmt_diff(err)}, tolerance {tol:g}).")
        return True
    message = f"Not yet: the largest error is {err:.3g}, above the tolerance {tol:g}."
    if e.ndim == 0 and e != 0:
        ratio = abs(float(a) / float(e))
        if np.isclose(ratio, np.pi / 180, rtol=1e-3) or np.isclose(ratio, 180 / np.pi, rtol=1e-3):
            message += " Check degrees against radians."
        elif np.isclose(float(a), -float(e), rtol=1e-3):
            message += " Check the sign."
    if hint:
        message += f" Hint: {hint}"
    print(message)
    return False
