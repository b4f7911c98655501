"""The notes' Newton-Euler program log (Chapter 6), typed in, and the table audit.

The course notes follow their three-link dynamics table with the log of the
program that computed it: for each step, the numbers typed in and the
numbers printed out.  This module holds those numbers exactly as the log
shows them, so that the chapter's cells can run each step again from its own
inputs, and the helper that sets a printed table beside a Newton-Euler trace.

Data, keyed by link ``i`` (1, 2, 3):

* :data:`TYPED_R`: ^{i-1}_i R as typed (from pi = 22/7; ^2_3 R = I).
* :data:`TYPED_MASS`, :data:`TYPED_INERTIA`: the rounded masses (kg) and
  inertia tensors about the centres of mass (kg m^2).
* :data:`TYPED_P` (^{i-1}P_i, and ^3P_4 under key 4) and :data:`TYPED_PC`
  (^iP_Ci), in metres.
* :data:`OUTWARD_IN`: (omega, omegadot, vdot) of link i-1, typed into the
  outward step that computes link i.
* :data:`INWARD_IN`: (f_{i+1}, n_{i+1}, F_i, N_i), typed into the inward step
  that computes link i; f_4 is the hand's push on the world.
* :data:`LOG`: what the program printed for link i, as text, by column.

Function:

* :func:`against_notes`: a printed table (or the log) against a trace of
  :func:`robolib.dynamics.newton_euler`, under the book's rule for the
  program's truncated output (one unit of the last printed digit).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from .checks import Comparison, compare_printed, parse_printed, printed_tol

__all__ = [
    "TYPED_R",
    "TYPED_MASS",
    "TYPED_INERTIA",
    "TYPED_P",
    "TYPED_PC",
    "OUTWARD_IN",
    "INWARD_IN",
    "LOG",
    "COLUMNS",
    "against_notes",
]

#: ^{i-1}_i R as typed into the program ("TYPE ROTATIONAL MATRIX [R] NOT ITS TRANSPOSE").
TYPED_R: dict[int, np.ndarray] = {
    1: np.array([[0.8659, -0.5001, 0], [0.5001, 0.8659, 0], [0, 0, 1]]),
    2: np.array([[0.1730, -0.9849, 0], [0.9849, 0.1730, 0], [0, 0, 1]]),
    3: np.eye(3),
}

#: The masses typed in, kg.
TYPED_MASS: dict[int, float] = {1: 2.965, 2: 2.471, 3: 1.977}

#: The inertia tensors typed in, about each centre of mass, kg m^2.
TYPED_INERTIA: dict[int, np.ndarray] = {
    1: np.diag([5.93e-4, 2.253e-2, 2.253e-2]),
    2: np.diag([4.94e-4, 1.31e-2, 1.31e-2]),
    3: np.diag([3.95e-4, 6.78e-3, 6.78e-3]),
}

#: ^{i-1}P_i typed in, m; key 4 is ^3P_4, the tool point.
TYPED_P: dict[int, np.ndarray] = {i: np.array([x, 0.0, 0.0]) for i, x in {1: 0.0, 2: 0.3, 3: 0.25, 4: 0.2}.items()}

#: ^iP_Ci typed in, m.
TYPED_PC: dict[int, np.ndarray] = {i: np.array([x, 0.0, 0.0]) for i, x in {1: 0.15, 2: 0.125, 3: 0.1}.items()}

#: (omega, omegadot, vdot) of link i-1, typed into the outward step for link i.
OUTWARD_IN: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]] = {
    1: (np.zeros(3), np.zeros(3), np.array([0, 9.81, 0])),  # the base, accelerating up at g
    2: (np.array([0, 0, 3.0]), np.array([0, 0, 4.0]), np.array([4.905, 8.494, 0])),
    3: (np.array([0, 0, 5.0]), np.array([0, 0, 9.0]), np.array([9.929, -0.495, 0])),
}

#: (f_{i+1}, n_{i+1}, F_i, N_i), typed into the inward step for link i.
INWARD_IN: dict[int, tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = {
    3: (np.array([8.6602, 5.0, 0]), np.zeros(3), np.array([-8.740, 6.633, 0]), np.array([0, 0, 0.1085])),
    2: (np.array([-7.97e-2, 11.633, 0]), np.array([0, 0, 1.7718]), np.array([16.812, 1.557, 0]),
        np.array([0, 0, 0.118])),
    1: (np.array([16.732, 13.190, 0]), np.array([0, 0, 4.992]), np.array([10.543, 26.965, 0]),
        np.array([0, 0, 9.012e-2])),
}

#: The columns of a trace, in the table's order.
COLUMNS = ("omega", "omegadot", "vdot", "vdot_c", "F", "N", "f", "n")

#: What the program printed for link i, exactly as the log writes it.
LOG: dict[int, dict[str, str]] = {
    1: {"omega": "0.0 0.0 3.0", "omegadot": "0.0 0.0 4.0", "vdot": "4.905 8.494 0.", "vdot_c": "3.556 9.094 0.",
        "F": "10.543 26.965 0.0", "N": "0 0 9.012e-2", "f": "0.4468 45.726 0.", "n": "0.0 0.0 14.7552"},
    2: {"omega": "0.0 0.0 5.000000", "omegadot": "0.00 0.00 9.000000", "vdot": "9.929 -0.495 0.",
        "vdot_c": "6.804 0.630 0.", "F": "16.812 1.557 0.0", "N": "0 0 0.118", "f": "16.732 13.190 0.",
        "n": "0.0 0.0 4.992"},
    3: {"omega": "0.0 0.0 9.000000", "omegadot": "0.0 0.0 16.0", "vdot": "3.679 1.755 0.0",
        "vdot_c": "-4.421 3.355 0.0", "F": "-8.740 6.633 0.00", "N": "0 0 0.1085", "f": "-7.97E-2 11.633 0.0",
        "n": "0.0 0.0 1.7718"},
}


def against_notes(
    printed_rows: Mapping[int, Mapping[str, str]], trace: object, title: str, by: str = "robolib"
) -> Comparison:
    """A table printed by the notes' program against a Newton-Euler trace.

    Each printed vector is compared with the same column of ``trace`` for the
    same link, within one unit of its last printed digit (the program
    truncates; :func:`robolib.checks.printed_tol`).  A vector printed as bare
    zeros (``"0 0 0"``) carries no digits of its own; it is judged at three
    decimals, the precision of the rest of the notes' tables.

    Parameters
    ----------
    printed_rows : mapping
        ``{link i: {column: printed text}}``, the columns being attributes of
        ``trace`` (see :data:`COLUMNS`), as :func:`robolib.checks.parse_printed` reads them.
    trace : object
        A trace from ``newton_euler(..., trace=True)``: ``getattr(trace, column)[i - 1]``
        is link i's vector.
    title : str
        The table's caption.
    by : str, optional
        What computed the trace.

    Returns
    -------
    Comparison
        One row per printed vector (more where its entries differ in precision).

    Examples
    --------
    >>> from types import SimpleNamespace
    >>> tr = SimpleNamespace(omega=[[0, 0, 3.0]], n=[[0, 0, 14.77035]])
    >>> table = against_notes({1: {"omega": "0 0 0", "n": "0 0 4.7552"}}, tr, "two slips")
    >>> table.disagreements()
    ['link 1: omega', 'link 1: n, entries 1 2 3 (4 d.p.)']
    >>> print(against_notes({1: {"omega": LOG[1]["omega"]}}, tr, "The log's omega_1"))
    The log's omega_1
    link 1: omega: max |diff| = < 1e-12, agrees (within 0.1)
      the notes: [0.0000, 0.0000, 3.0000]
      robolib:   [0.0000, 0.0000, 3.0000]
    """
    table = Comparison(title, by=by)
    for i, row in printed_rows.items():
        for key, text in row.items():
            ours = np.asarray(getattr(trace, key)[i - 1], dtype=float)
            if not text.replace("0", "").replace(".", "").strip():  # bare zeros: three decimals
                table.add(f"link {i}: {key}", parse_printed(text)[0], ours, printed_tol(3, truncated=True))
            else:
                compare_printed(table, f"link {i}: {key}", text, ours, truncated=True)
    return table
