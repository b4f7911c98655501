"""Comparing our numbers with the notes, and self-checks for exercises.

:func:`compare` builds the small table that every worked example ends with:
the value the notes print, the value robolib computes, their largest
difference, and a verdict; :func:`parse_printed` and :func:`compare_printed`
build its rows from a matrix typed as the notes print it.  :func:`check`
compares an answer with an expected value, and :func:`self_check` is what a
student calls on an exercise answer: it looks the expected value up in
:mod:`robolib.answers`, so that the notebook does not show it.
"""

from __future__ import annotations

import html

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_nonnegative

__all__ = ["Comparison", "compare", "check", "self_check", "parse_printed", "compare_printed", "fmt", "fmt_diff"]


#: Differences below this are rounding noise, whose last bits vary between machines;
#: they are shown as "< 1e-12" so that stored notebook outputs stay the same everywhere.
NOISE = 1e-12


def fmt(value: ArrayLike, digits: int = 4) -> str:
    """Format a number or array for a table: ``digits`` decimals, no ``-0``.

    Entries below 1e-12 are rounding noise and print as 0.  An array whose
    largest entry is below 10^-(digits-1) (say 5.93e-4) would print as
    0.0006 with fixed decimals, so it is shown in scientific notation.

    Parameters
    ----------
    value : array_like
        A number or an array of numbers (any units; printed as they are).
    digits : int, optional
        Decimals in fixed notation (or ``digits - 1`` significant decimals in
        scientific notation, at least 1).

    Returns
    -------
    str
        The number, or a bracketed list (one row a line for 2-D arrays).

    Raises
    ------
    TypeError, ValueError
        numpy's own errors when ``value`` is not numeric.

    Examples
    --------
    >>> fmt(1 / 3), fmt(-1e-13), fmt([1.0, -0.00001])  # noise and tiny entries print as 0, never -0
    ('0.3333', '0.0000', '[1.0000, 0.0000]')
    >>> fmt([5.93e-4, 1e-5])  # all small: scientific, so that the digits are not lost
    '[5.930e-04, 1.000e-05]'
    >>> print(fmt(np.eye(2)))
    [[1.0000, 0.0000],
     [0.0000, 1.0000]]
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


def fmt_diff(diff: float) -> str:
    """A difference with two significant digits, or ``< 1e-12`` for rounding noise.

    Parameters
    ----------
    diff : float
        A non-negative difference, such as a largest absolute error.

    Returns
    -------
    str
        ``"< 1e-12"`` below :data:`NOISE`, else scientific notation with two decimals.

    Examples
    --------
    >>> fmt_diff(3e-13), fmt_diff(0.00123)
    ('< 1e-12', '1.23e-03')
    """
    return f"< {NOISE:g}" if diff < NOISE else f"{diff:.2e}"


class Comparison:
    """Rows of (quantity, the notes' value, ours, max |difference|, verdict).

    Renders as an HTML table in a notebook and as aligned text elsewhere.
    ``all_agree`` says whether every row is within its tolerance.  A worked
    example ends with one (see :func:`compare`).

    Parameters
    ----------
    title : str, optional
        A caption for the table.

    Attributes
    ----------
    title : str
    rows : list of tuple
        (quantity, printed array, our array, max |difference|, agrees, verdict), one per :meth:`add`.

    Examples
    --------
    >>> table = Comparison("Example 2.1")
    >>> table = table.add("x", 1.2346, 1.23456789, tol=5e-4)
    >>> table = table.add("y", [0.5, 0.5], [0.5, 0.52], tol=5e-4, note="a misprint")
    >>> table.all_agree, table.disagreements()
    (False, ['y'])
    >>> print(table)
    Example 2.1
    x: max |diff| = 3.21e-05, agrees (within 0.0005)
      notes:   1.2346
      robolib: 1.2346
    y: max |diff| = 2.00e-02, differs (beyond 0.0005): a misprint
      notes:   [0.5000, 0.5000]
      robolib: [0.5000, 0.5200]
    >>> table._repr_html_().startswith('<table class="robolib-comparison"><caption>Example 2.1</caption>')
    True
    """

    def __init__(self, title: str = ""):
        self.title = title
        self.rows = []

    def add(self, quantity: str, printed: ArrayLike, ours: ArrayLike, tol: float, note: str = "") -> Comparison:
        """Add a row: the notes' value against ours, agreeing when max |printed - ours| <= ``tol``.

        Parameters
        ----------
        quantity : str
            What is compared, e.g. ``"^0_3 T, Fig. 3.8 arm"``.
        printed : array_like
            The value the notes print (any shape, in robolib's units).
        ours : array_like
            robolib's value, the same shape.
        tol : float
            The tolerance: the rounding of the printed digits (5e-4 for four
            decimals).  It is not checked; a NaN difference never agrees.
        note : str, optional
            Appended to the verdict, e.g. the cause of a disagreement.

        Returns
        -------
        Comparison
            ``self``, so that calls chain.

        Raises
        ------
        ValueError
            If ``printed`` and ``ours`` have different shapes (or are empty).
        TypeError, ValueError
            numpy's own errors when a value is not numeric.

        Examples
        --------
        >>> Comparison().add("pi", 3.1416, np.pi, tol=5e-5).all_agree
        True
        >>> Comparison().add("v", [1.0, 2.0], [1.0, 2.0, 3.0], tol=1e-3)
        Traceback (most recent call last):
            ...
        ValueError: v: the notes' value has shape (2,), ours (3,)
        """
        tol = as_nonnegative(tol, "tol")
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
    def all_agree(self) -> bool:
        """True when every row is within its tolerance (also when there are no rows).

        Examples
        --------
        >>> Comparison().add("a", 1.0, 1.0001, tol=1e-3).all_agree
        True
        """
        return all(row[4] for row in self.rows)

    def disagreements(self) -> list[str]:
        """The quantities whose difference is beyond tolerance, in the order they were added.

        Returns
        -------
        list of str

        Examples
        --------
        >>> compare("a", 1.0, 1.0, 1e-3).add("b", 2.0, 2.5, 1e-3).disagreements()
        ['b']
        """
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


def compare(
    quantity: str, printed: ArrayLike, ours: ArrayLike, tol: float, note: str = "", title: str = ""
) -> Comparison:
    """A one-row :class:`Comparison`; call ``.add`` on it for more rows.

    Parameters
    ----------
    quantity, printed, ours, tol, note
        As :meth:`Comparison.add`.
    title : str, optional
        The table's caption.

    Returns
    -------
    Comparison

    Raises
    ------
    ValueError
        If ``printed`` and ``ours`` have different shapes.

    Examples
    --------
    A rotation printed to four decimals, against the exact one:

    >>> c = np.cos(np.radians(30))
    >>> printed = [[0.866, -0.5], [0.5, 0.866]]
    >>> table = compare("R(30 deg)", printed, [[c, -0.5], [0.5, c]], tol=5e-4)
    >>> table.all_agree
    True
    >>> print(table)
    R(30 deg): max |diff| = 2.54e-05, agrees (within 0.0005)
      notes:   [[0.8660, -0.5000],
                [0.5000, 0.8660]]
      robolib: [[0.8660, -0.5000],
                [0.5000, 0.8660]]
    """
    return Comparison(title).add(quantity, printed, ours, tol, note)


def check(answer: object, expected: ArrayLike, tol: float = 1e-3, hint: str = "") -> bool:
    """Check an exercise answer against the expected value, within ``tol``.

    Prints a verdict rather than raising, so that a wrong answer teaches
    instead of stopping the notebook, and returns True or False.  A
    ``tol`` that is negative or not finite is the author's mistake, not the
    student's, and raises ``ValueError``.

    The answer is correct when it has the expected shape, is finite, and
    max |answer - expected| <= ``tol``.  For a wrong scalar answer the
    verdict also points at two common slips: degrees for radians (or the
    reverse), when the ratio is 180/pi or pi/180, and a flipped sign.

    Parameters
    ----------
    answer : object
        The student's answer: a number or array_like; anything else prints "Not a number".
    expected : array_like
        The right answer.
    tol : float, optional
        The largest absolute error accepted (>= 0), in the answer's units.
    hint : str, optional
        Printed after a wrong answer's verdict.

    Returns
    -------
    bool
        True for a correct answer.

    Raises
    ------
    TypeError
        If ``tol`` is not a real number.
    ValueError
        If ``tol`` is negative or not finite.

    Examples
    --------
    >>> check(0.5236, np.pi / 6)
    Correct (largest error 1.22e-06, tolerance 0.001).
    True
    >>> check(30, np.pi / 6, hint="see Sec. 2.8")
    Not yet: the largest error is 29.5, above the tolerance 0.001. Check degrees against radians. Hint: see Sec. 2.8
    False
    >>> check(-0.5, 0.5)
    Not yet: the largest error is 1, above the tolerance 0.001. Check the sign.
    False
    >>> check([1, 2], [1, 2, 3])
    Not yet: your answer has shape (2,), the expected one (3,).
    False
    >>> check("abc", 1.0)
    Not a number: your answer is str 'abc'.
    False
    """
    tol = as_nonnegative(tol, "tol")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        print(f"Not a number: your answer is {type(answer).__name__} {answer!r}.")
        return False
    e = np.asarray(expected, dtype=float)
    if not np.all(np.isfinite(e)):  # the exercise's author's mistake, not the student's
        raise ValueError(f"expected must be finite, got {e.tolist()}")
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


#: What :func:`self_check` prints while an exercise's answer is still ``None``.
NO_ANSWER = "No answer yet: put your answer in place of None and run this cell again."


def self_check(exercise: str, answer: object, tol: float | None = None) -> bool | None:
    """Check a student's answer to the exercise labelled ``exercise``.

    The expected value, the hint and the tolerance come from
    :mod:`robolib.answers`, so that a notebook's cells do not give the answer
    away; the verdict is :func:`check`'s.  Both the answer and the expected
    value are rounded to 9 decimals first, so that the verdict does not depend
    on a machine's last bits.

    Parameters
    ----------
    exercise : str
        The exercise's ``:label:`` in its notebook, e.g. ``"ex-ch03-reach"``;
        ``"<label>/<part>"`` for one part of an exercise with several answers.
    answer : object
        The student's answer; ``None`` means there is none yet.
    tol : float, optional
        The largest absolute error accepted; by default the exercise's own.

    Returns
    -------
    bool or None
        None when ``answer`` is None, else True for a correct answer.

    Raises
    ------
    TypeError
        If ``exercise`` is not a string, or ``tol`` not a real number.
    ValueError
        If there is no exercise ``exercise`` (the message lists the chapter's
        labels), or ``tol`` is negative.

    Examples
    --------
    >>> self_check("ex-ch09-classify", None)
    No answer yet: put your answer in place of None and run this cell again.
    >>> self_check("ex-ch09-classify", 0.5)
    Correct (largest error < 1e-12, tolerance 0.001).
    True
    >>> self_check("ex-ch09-classify", 0.7)
    Not yet: the largest error is 0.2, above the tolerance 0.001. Hint: zeta = b / (2 sqrt(m k))
    False
    >>> self_check("ex-ch09-clasify", 0.5)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    ValueError: no expected answer for exercise 'ex-ch09-clasify'; the labels of ch09 are: ex-ch09-classify, ...
    """
    from . import answers  # here, not at the top: answers imports the chapter modules

    item = answers.entry(exercise)  # an unknown label fails even before there is an answer
    if answer is None:
        print(NO_ANSWER)
        return None
    expected, hint, default_tol = answers.expected(exercise)
    try:
        answer = np.round(np.asarray(answer, dtype=float), 9)
    except (TypeError, ValueError):
        pass  # check() says what is wrong with it
    return check(answer, np.round(np.asarray(expected, dtype=float), 9), item.tol if tol is None else tol, hint=hint)


def parse_printed(text: str) -> tuple[np.ndarray, np.ndarray]:
    """A matrix or vector typed as the notes print it, and the decimals of each entry.

    Parameters
    ----------
    text : str
        Numbers separated by spaces, rows by ``;``: ``"0.866 -0.5; 0.5 0.866"``.

    Returns
    -------
    values : numpy.ndarray
        The numbers: 1-D for a single row, else 2-D.
    decimals : numpy.ndarray
        The number of digits after the decimal point of each, same shape.

    Raises
    ------
    TypeError
        If ``text`` is not a string.
    ValueError
        If an entry is not a number or the rows differ in length.

    Examples
    --------
    >>> values, decimals = parse_printed("0.866 -0.5 0; 0.5 0.866 0")
    >>> values.tolist(), decimals.tolist()
    ([[0.866, -0.5, 0.0], [0.5, 0.866, 0.0]], [[3, 1, 0], [1, 3, 0]])
    >>> parse_printed("-1.34 22.32 30.0")[0].tolist()
    [-1.34, 22.32, 30.0]
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a string of numbers, got {type(text).__name__} {text!r}")
    rows = [row.split() for row in text.strip().split(";")]
    if len({len(row) for row in rows}) != 1:
        raise ValueError(f"text must have rows of equal length, got {[len(row) for row in rows]} entries in {text!r}")
    values = np.array([[float(x) for x in row] for row in rows])
    decimals = np.array([[len(x.partition(".")[2]) for x in row] for row in rows])
    if len(rows) == 1:
        values, decimals = values[0], decimals[0]
    return values, decimals


def compare_printed(table: Comparison, quantity: str, text: str, ours: ArrayLike) -> Comparison:
    """Add rows to ``table`` comparing a value typed as the notes print it with ours.

    Each entry's tolerance is one unit of its last printed digit (an entry
    written ``0`` counts with the finest precision of the others).  If every
    entry agrees to the finest precision there is one row; otherwise one row
    per precision, naming the entries it holds (``11 23`` for row 1 column 1
    and row 2 column 3).  A transform (4 columns) is compared as its ``R`` and
    ``p``; vectors longer than 3 are shown as columns.  ``ours`` is rounded
    to 12 decimals, the last bits of floating point varying between machines.

    Parameters
    ----------
    table : Comparison
        The table to add the rows to.
    quantity : str
        What is compared.
    text : str
        The notes' value, as :func:`parse_printed` reads it.
    ours : array_like
        robolib's value, the same shape (for a transform, the top 3 rows or all 4).

    Returns
    -------
    Comparison
        ``table``, so that calls chain.

    Raises
    ------
    TypeError
        If ``text`` is not a string.
    ValueError
        If the shapes differ, as :meth:`Comparison.add`.

    Examples
    --------
    >>> c = np.cos(np.radians(30))
    >>> table = compare_printed(Comparison(), "R", "0.866 -0.5; 0.5 0.866", [[c, -0.5], [0.5, c]])
    >>> print(table)
    R: max |diff| = 2.54e-05, agrees (within 0.001)
      notes:   [[0.8660, -0.5000],
                [0.5000, 0.8660]]
      robolib: [[0.8660, -0.5000],
                [0.5000, 0.8660]]
    >>> compare_printed(Comparison(), "v", "1.25 2.0", [1.2504, 2.2]).disagreements()
    ['v, entries 2 (1 d.p.)']
    """
    values, decimals = parse_printed(text)
    ours = np.round(np.asarray(ours, dtype=float), 12)
    if values.ndim == 2 and values.shape[1] == 4:  # a transform: its R and its p apart
        for part, cols in [("R", slice(0, 3)), ("p", 3)]:
            _compare_values(table, f"{quantity}: {part}", values[:3, cols], decimals[:3, cols], ours[:3, cols])
        return table
    return _compare_values(table, quantity, values, decimals, ours)


def _compare_values(table, quantity, values, decimals, ours):
    # One row if every entry agrees to the finest printed precision, else one row per precision
    column = lambda x: x[:, None] if x.ndim == 1 and x.size > 3 else x  # long lists as columns: narrow tables
    decimals = np.where(decimals == 0, decimals.max(), decimals)
    finest = decimals.max()
    if np.all(np.abs(values - ours) <= 10.0**-finest):
        return table.add(quantity, column(values), column(ours), 10.0**-finest)
    for d in sorted(set(decimals.ravel().tolist()), reverse=True):
        mask = decimals == d
        names = " ".join("".join(str(i) for i in idx) for idx in np.argwhere(mask) + 1)
        table.add(f"{quantity}, entries {names} ({d} d.p.)", column(values[mask]), column(ours[mask]), 10.0**-d)
    return table
