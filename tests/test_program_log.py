"""Tests of robolib.program_log: the notes' Newton-Euler program log of Chapter 6."""

from types import SimpleNamespace

import numpy as np
import pytest

from robolib.checks import Comparison, compare_printed, parse_printed
from robolib.dynamics import inward_step, link_forces, newton_euler, outward_step
from robolib.program_log import (
    COLUMNS, INWARD_IN, LOG, OUTWARD_IN, TYPED_INERTIA, TYPED_MASS, TYPED_P, TYPED_PC, TYPED_R, against_notes,
)

QD, QDD = (3.0, 2.0, 4.0), (4.0, 5.0, 7.0)


def test_log_has_every_column_of_every_link():
    assert set(LOG) == {1, 2, 3}
    for row in LOG.values():
        assert tuple(row) == COLUMNS
        for text in row.values():
            assert parse_printed(text)[0].shape == (3,)


def test_typed_rotations_are_rotations_to_their_digits():
    for R in TYPED_R.values():
        assert np.allclose(R @ R.T, np.eye(3), atol=3e-4, rtol=0)
        assert np.isclose(np.linalg.det(R), 1.0, atol=3e-4, rtol=0)


def test_typed_inputs_are_the_printed_outputs_of_the_step_before():
    # outward: link i's inputs are link i-1's printed omega, omegadot, vdot
    for i in (2, 3):
        for typed, key in zip(OUTWARD_IN[i], ("omega", "omegadot", "vdot")):
            assert np.allclose(typed, parse_printed(LOG[i - 1][key])[0], atol=0, rtol=0)
    # inward: F_i, N_i as printed for link i; f_{i+1}, n_{i+1} as printed for link i+1
    for i in (1, 2, 3):
        f_next, n_next, F, N = INWARD_IN[i]
        assert np.array_equal(F, parse_printed(LOG[i]["F"])[0]) and np.array_equal(N, parse_printed(LOG[i]["N"])[0])
        if i < 3:
            assert np.array_equal(f_next, parse_printed(LOG[i + 1]["f"])[0])
            assert np.array_equal(n_next, parse_printed(LOG[i + 1]["n"])[0])


def test_every_logged_output_follows_from_its_typed_inputs():
    audit = Comparison("log")
    for i in (1, 2, 3):
        w, e, a = outward_step(TYPED_R[i], *OUTWARD_IN[i], TYPED_P[i], QD[i - 1], QDD[i - 1])
        ac, F, N = link_forces(w, e, a, TYPED_PC[i], TYPED_MASS[i], TYPED_INERTIA[i])
        for key, ours in zip(COLUMNS[:6], (w, e, a, ac, F, N)):
            compare_printed(audit, f"link {i}: {key}", LOG[i][key], ours, truncated=True)
        R_next = np.eye(3) if i == 3 else TYPED_R[i + 1]
        f, n = inward_step(R_next, *INWARD_IN[i], TYPED_P[i + 1], TYPED_PC[i])
        compare_printed(audit, f"link {i}: f", LOG[i]["f"], f, truncated=True)
        compare_printed(audit, f"link {i}: n", LOG[i]["n"], n, truncated=True)
    assert audit.all_agree, audit.disagreements()
    assert len(audit.rows) >= 24


def test_against_notes_finds_only_the_inputs_rounding_in_the_log():
    from robolib.dynamics import cylinder_inertia, cylinder_mass
    from robolib.models import planar_3link

    L = (0.3, 0.25, 0.2)
    m = [cylinder_mass(0.02, x, 7865.0) for x in L]
    arm = planar_3link(*L, m=m, com=[(x / 2, 0, 0) for x in L],
                       inertia=[cylinder_inertia(mi, 0.02, x, axis="x") for mi, x in zip(m, L)])
    _, tr = newton_euler(arm, np.radians([30, 80, 0]), QD, QDD, gravity=(0, -9.81, 0),
                         f_tip=INWARD_IN[3][0], trace=True)
    table = against_notes(LOG, tr, "log against exact")
    assert table.by == "robolib" and len(table.rows) >= 24
    worst = max(r.diff for r in table.rows)
    assert 0.005 < worst < 0.05                          # pi = 22/7 and rounded inputs: hundredths, no more
    for key in ("omega", "omegadot"):                      # the rates are exact in the log
        assert not [d for d in table.disagreements() if d.startswith(f"link 1: {key}")]


def test_against_notes_bare_zeros_and_labels():
    tr = SimpleNamespace(N=[[0.0, 0.0, 0.0009]], f=[[1.0, 2.0, 0.0]])
    table = against_notes({1: {"N": "0 0 0", "f": "1.0 2.0 0."}}, tr, "t", by="sympy")
    assert table.all_agree and table.rows[0].by == "sympy"
    tr.N = [[0.0, 0.0, 0.0011]]                           # beyond one unit of the third decimal
    assert against_notes({1: {"N": "0 0 0"}}, tr, "t").disagreements() == ["link 1: N"]
    with pytest.raises(AttributeError):
        against_notes({1: {"tau": "1"}}, tr, "t")
