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
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from ._validate import as_nonnegative

__all__ = [
    "Comparison", "Row", "compare", "printed_tol", "check", "self_check", "parse_printed", "compare_printed",
    "fmt", "fmt_diff",
]


#: Differences below this are rounding noise, whose last bits vary between machines;
#: they are shown as "< 1e-12" so that stored notebook outputs stay the same everywhere.
NOISE = 1e-12

#: The label of a value the notes print.
NOTES = "the notes"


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


class Row(NamedTuple):
    """One row of a :class:`Comparison`: a reference value, ours, and the verdict.

    Attributes
    ----------
    quantity : str
        What is compared, e.g. ``"p_x of ^0_3 T"``.
    source, by : str
        Where ``reference`` and ``ours`` come from ("the notes", "given", "scipy"; "robolib", "this cell").
    reference, ours : numpy.ndarray
        The two values, of one shape.
    diff : float
        The largest absolute difference.
    agrees : bool
        Whether ``diff`` is within the row's tolerance.
    verdict : str
        The words the table shows for it.
    digits : int
        The decimals the values are shown with.

    Examples
    --------
    >>> table = compare("x", 1.25, 1.2504, tol=5e-3, source="the notes")
    >>> row = table.rows[0]
    >>> row.source, row.by, row.agrees, f"{row.diff:.1e}"
    ('the notes', 'robolib', True, '4.0e-04')
    """

    quantity: str
    source: str  # where the reference value comes from: "the notes", "given", "by hand", "scipy", ...
    reference: np.ndarray
    by: str  # what computed the other value: "robolib", "sympy", ...
    ours: np.ndarray
    diff: float
    agrees: bool
    verdict: str
    digits: int = 4  # decimals shown


class Comparison:
    """Rows of (quantity, a reference value, ours, max |difference|, verdict).

    Each row says what its two values are: ``source`` names where the
    reference comes from ("the notes" by default; "given" for an input the
    notes state, "by hand", "scipy", ...) and ``by`` what computed the other
    ("robolib" by default).  Only a row whose source is "the notes" is an
    agreement with the notes; :meth:`agreements` counts them.  Renders as an
    HTML table in a notebook and as aligned text elsewhere.

    Parameters
    ----------
    title : str, optional
        A caption for the table.
    source, by : str, optional
        The labels of the rows that do not give their own.

    Attributes
    ----------
    title : str
    rows : list of Row
        One per :meth:`add`.

    Examples
    --------
    >>> table = Comparison("Example 2.1")
    >>> table = table.add("x", 1.2346, 1.23456789, tol=5e-5)
    >>> table = table.add("y", [0.5, 0.5], [0.5, 0.52], tol=5e-5, note="a misprint")
    >>> table = table.add("z", 2.0, 2.0 + 1e-9, tol=1e-6, source="by hand")
    >>> table.all_agree, table.disagreements(), table.agreements()
    (False, ['y'], 1)
    >>> print(table)
    Example 2.1
    x: max |diff| = 3.21e-05, agrees (within 5e-05)
      the notes: 1.2346
      robolib:   1.2346
    y: max |diff| = 2.00e-02, differs (beyond 5e-05): a misprint
      the notes: [0.5000, 0.5000]
      robolib:   [0.5000, 0.5200]
    z: max |diff| = 1.00e-09, agrees (within 1e-06)
      by hand: 2.0000
      robolib: 2.0000
    >>> table._repr_html_().startswith('<table class="robolib-comparison"><caption>Example 2.1</caption>')
    True
    """

    def __init__(self, title: str = "", source: str = NOTES, by: str = "robolib"):
        self.title = title
        self.source = _label(source, "source")
        self.by = _label(by, "by")
        self.rows: list[Row] = []

    def add(
        self,
        quantity: str,
        printed: ArrayLike,
        ours: ArrayLike,
        tol: float,
        note: str = "",
        source: str | None = None,
        by: str | None = None,
        digits: int = 4,
    ) -> Comparison:
        """Add a row: a reference value against ours, agreeing when max |printed - ours| <= ``tol``.

        Parameters
        ----------
        quantity : str
            What is compared, e.g. ``"^0_3 T, Fig. 3.8 arm"``.
        printed : array_like
            The reference value (any shape, in robolib's units): what the
            notes print, unless ``source`` says otherwise.
        ours : array_like
            The value computed here, the same shape.
        tol : float
            The tolerance.  For a value the notes print rounded it is half a
            unit of the last printed digit (5e-5 for four decimals); for one
            their program printed, which truncates, one unit (see
            :func:`printed_tol`).  A NaN difference never agrees.
        note : str, optional
            Appended to the verdict, e.g. the cause of a disagreement.
        source, by : str, optional
            What the two values are; the table's labels by default.
        digits : int, optional
            Decimals shown for both values (see :func:`fmt`).

        Returns
        -------
        Comparison
            ``self``, so that calls chain.

        Raises
        ------
        ValueError
            If ``printed`` and ``ours`` have different shapes (or are empty),
            ``tol`` is negative or not finite, or a label is empty.
        TypeError, ValueError
            numpy's own errors when a value is not numeric.

        Examples
        --------
        >>> Comparison().add("pi", 3.1416, np.pi, tol=5e-5).all_agree
        True
        >>> Comparison().add("v", [1.0, 2.0], [1.0, 2.0, 3.0], tol=1e-3)
        Traceback (most recent call last):
            ...
        ValueError: v: the value from the notes has shape (2,), robolib's (3,)
        """
        tol = as_nonnegative(tol, "tol")
        source = self.source if source is None else _label(source, "source")
        by = self.by if by is None else _label(by, "by")
        printed_arr = np.asarray(printed, dtype=float)
        ours_arr = np.asarray(ours, dtype=float)
        if printed_arr.shape != ours_arr.shape:
            raise ValueError(
                f"{quantity}: the value from {source} has shape {printed_arr.shape}, {by}'s {ours_arr.shape}"
            )
        diff = float(np.max(np.abs(printed_arr - ours_arr)))
        agrees = diff <= tol + NOISE  # a value exactly half a unit off is not lost to rounding noise
        verdict = f"agrees (within {tol:g})" if agrees else f"differs (beyond {tol:g})"
        if note:
            verdict += f": {note}"
        self.rows.append(Row(quantity, source, printed_arr, by, ours_arr, diff, agrees, verdict, int(digits)))
        return self

    @property
    def all_agree(self) -> bool:
        """True when every row is within its tolerance (also when there are no rows).

        Examples
        --------
        >>> Comparison().add("a", 1.0, 1.0001, tol=1e-3).all_agree
        True
        """
        return all(row.agrees for row in self.rows)

    def agreements(self, source: str = NOTES) -> int:
        """How many rows whose reference comes from ``source`` agree.

        Parameters
        ----------
        source : str, optional
            The reference's origin, as the rows were added with (default the notes).

        Returns
        -------
        int
            The number of such rows within their tolerance.

        Examples
        --------
        >>> table = compare("a", 1.0, 1.0, 1e-3).add("b", 2.0, 2.0, 1e-3, source="given")
        >>> table.agreements(), table.agreements("given")
        (1, 1)
        """
        return sum(row.agrees and row.source == source for row in self.rows)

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
        return [row.quantity for row in self.rows if not row.agrees]

    def __repr__(self):
        lines = [self.title] if self.title else []
        for row in self.rows:
            width = max(len(row.source), len(row.by)) + 2
            lines.append(f"{row.quantity}: max |diff| = {fmt_diff(row.diff)}, {row.verdict}")
            for label, value in [(row.source, row.reference), (row.by, row.ours)]:
                text = fmt(value, row.digits)
                lines.append(f"  {label + ':':<{width}}" + text.replace("\n", "\n" + " " * (width + 2)))
        return "\n".join(lines)

    def _repr_html_(self):
        one_pair = len({(row.source, row.by) for row in self.rows}) <= 1
        heads = (self.rows[0].source, self.rows[0].by) if self.rows and one_pair else ("reference", "computed")

        def cell(label, arr, digits):
            named = "" if one_pair else f"<em>{html.escape(label)}</em>"
            return f"<td>{named}<pre>{html.escape(fmt(arr, digits))}</pre></td>"

        head = (f"<tr><th>quantity</th><th>{html.escape(heads[0])}</th><th>{html.escape(heads[1])}</th>"
                "<th>max |diff|</th><th>verdict</th></tr>")
        body = "".join(
            f"<tr><td>{html.escape(r.quantity)}</td>"
            f"{cell(r.source, r.reference, r.digits)}{cell(r.by, r.ours, r.digits)}"
            f"<td>{html.escape(fmt_diff(r.diff))}</td>"
            f"<td>{'&#10004; ' if r.agrees else '&#10008; '}{html.escape(r.verdict)}</td></tr>"
            for r in self.rows
        )
        caption = f"<caption>{html.escape(self.title)}</caption>" if self.title else ""
        return f'<table class="robolib-comparison">{caption}<thead>{head}</thead><tbody>{body}</tbody></table>'


def _label(label, name):
    if not isinstance(label, str) or not label.strip():
        raise ValueError(f"{name} must be a non-empty label such as 'the notes' or 'by hand', got {label!r}")
    return label


def printed_tol(decimals: int, truncated: bool = False) -> float:
    """The book's tolerance for a value printed with ``decimals`` digits after the point.

    A value the notes round agrees when it is within half a unit of its last
    printed digit; a value their program printed, which truncates, when it is
    within one unit.

    Parameters
    ----------
    decimals : int
        Digits after the decimal point; negative for a value printed in
        tens, hundreds ... (``1.5E2`` has -1).
    truncated : bool, optional
        True for the output of the notes' program.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``decimals`` is not a whole number.

    Examples
    --------
    >>> printed_tol(4), printed_tol(4, truncated=True), printed_tol(0), printed_tol(-1)
    (5e-05, 0.0001, 0.5, 5.0)
    """
    if isinstance(decimals, bool) or not isinstance(decimals, (int, np.integer)):
        raise ValueError(f"decimals must be a whole number, got {decimals!r}")
    return (1.0 if truncated else 0.5) * 10.0 ** -int(decimals)


def compare(
    quantity: str,
    printed: ArrayLike,
    ours: ArrayLike,
    tol: float,
    note: str = "",
    title: str = "",
    source: str = NOTES,
    by: str = "robolib",
) -> Comparison:
    """A one-row :class:`Comparison`; call ``.add`` on it for more rows.

    Parameters
    ----------
    quantity, printed, ours, tol, note
        As :meth:`Comparison.add`.
    title : str, optional
        The table's caption.
    source, by : str, optional
        What the two values are, and the table's labels for later rows.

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
      the notes: [[0.8660, -0.5000],
                  [0.5000, 0.8660]]
      robolib:   [[0.8660, -0.5000],
                  [0.5000, 0.8660]]
    >>> print(compare("tip x", 1.7, 1.7, 1e-9, source="by hand", by="sympy"))
    tip x: max |diff| = < 1e-12, agrees (within 1e-09)
      by hand: 1.7000
      sympy:   1.7000
    """
    return Comparison(title, source, by).add(quantity, printed, ours, tol, note)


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
        The default, 1e-3, accepts an answer a student copied with three or
        four decimals, as the notes print them, and rejects a slip in the
        second decimal.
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
        The number of digits after the decimal point of each, same shape; for
        E-notation, the mantissa's decimals minus the exponent (``-6.32E-4``
        has 2 + 4 = 6).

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
    >>> parse_printed("-6.32E-4 2.1635e-4 1.5E2")[1].tolist()
    [6, 8, -1]
    """
    if not isinstance(text, str):
        raise TypeError(f"text must be a string of numbers, got {type(text).__name__} {text!r}")
    rows = [row.split() for row in text.strip().split(";")]
    if len({len(row) for row in rows}) != 1:
        raise ValueError(f"text must have rows of equal length, got {[len(row) for row in rows]} entries in {text!r}")
    values = np.array([[float(x) for x in row] for row in rows])
    decimals = np.array([[_decimals(x) for x in row] for row in rows])
    if len(rows) == 1:
        values, decimals = values[0], decimals[0]
    return values, decimals


def _decimals(entry):
    mantissa, _, exponent = entry.lower().partition("e")
    return len(mantissa.partition(".")[2]) - (int(exponent) if exponent else 0)


def compare_printed(
    table: Comparison,
    quantity: str,
    text: str,
    ours: ArrayLike,
    truncated: bool = False,
    source: str = NOTES,
    by: str | None = None,
) -> Comparison:
    """Add rows to ``table`` comparing a value typed as the notes print it with ours.

    Each entry's tolerance follows the book's rule (:func:`printed_tol`):
    half a unit of its last printed digit, or one unit with ``truncated``
    for the output of the notes' program.  An entry written ``0`` counts
    with the finest precision of the others.  If every entry agrees to the
    finest precision there is one row; otherwise one row per precision,
    naming the entries it holds (``11 23`` for row 1 column 1 and row 2
    column 3).  A transform (4 columns) is compared as its ``R`` and ``p``;
    vectors longer than 3 are shown as columns.  Both values are shown to
    the printed precision (4 decimals at least).  ``ours`` is rounded to 12
    decimals, the last bits of floating point varying between machines.

    Parameters
    ----------
    table : Comparison
        The table to add the rows to.
    quantity : str
        What is compared.
    text : str
        The printed value, as :func:`parse_printed` reads it.
    ours : array_like
        The value computed here, the same shape (for a transform, the top 3 rows or all 4).
    truncated : bool, optional
        True when the notes' program printed the value, truncating it.
    source : str, optional
        Where the printed value comes from; "the notes" by default.
    by : str, optional
        What computed ``ours``; the table's label by default.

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
    R: max |diff| = 2.54e-05, agrees (within 0.0005)
      the notes: [[0.8660, -0.5000],
                  [0.5000, 0.8660]]
      robolib:   [[0.8660, -0.5000],
                  [0.5000, 0.8660]]
    >>> compare_printed(Comparison(), "v", "1.25 2.0", [1.2504, 2.2]).disagreements()
    ['v, entries 2 (1 d.p.)']
    >>> compare_printed(Comparison(), "x", "0.8660", [0.86609]).all_agree  # rounded: 0.8661
    False
    >>> compare_printed(Comparison(), "x", "0.8660", [0.86609], truncated=True).all_agree
    True
    """
    values, decimals = parse_printed(text)
    ours = np.round(np.asarray(ours, dtype=float), 12)
    args = (truncated, source, by)
    if values.ndim == 2 and values.shape[1] == 4:  # a transform: its R and its p apart
        for part, cols in [("R", slice(0, 3)), ("p", 3)]:
            _compare_values(table, f"{quantity}: {part}", values[:3, cols], decimals[:3, cols], ours[:3, cols], *args)
        return table
    return _compare_values(table, quantity, values, decimals, ours, *args)


def _compare_values(table, quantity, values, decimals, ours, truncated, source, by):
    # One row if every entry agrees to the finest printed precision, else one row per precision
    column = lambda x: x[:, None] if x.ndim == 1 and x.size > 3 else x  # long lists as columns: narrow tables
    if values.shape != ours.shape:
        return table.add(quantity, values, ours, 0.0, source=source, by=by)  # raises, naming both shapes
    decimals = np.where(decimals == 0, decimals.max(), decimals)
    finest = decimals.max()
    tol = lambda d: printed_tol(int(d), truncated)
    shown = max(4, int(finest))
    if np.all(np.abs(values - ours) <= tol(finest)):
        return table.add(quantity, column(values), column(ours), tol(finest), source=source, by=by, digits=shown)
    for d in sorted(set(decimals.ravel().tolist()), reverse=True):
        mask = decimals == d
        names = " ".join("".join(str(i) for i in idx) for idx in np.argwhere(mask) + 1)
        quantity_d = f"{quantity}, entries {names} ({d} d.p.)"
        table.add(quantity_d, column(values[mask]), column(ours[mask]), tol(d), source=source, by=by, digits=shown)
    return table
