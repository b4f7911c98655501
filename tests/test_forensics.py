"""Tests of robolib.forensics: the typing-slip search of Chapter 2, Problem 2.13."""

import numpy as np
import pytest

from robolib.forensics import apply_slips, search, slips
from robolib.transforms import rotx, rotz, transform

# Problem 2.13 as the notes print it: B_A T given, and the two inverses of step 1
BOTTOM = [[0, 0, 0, 1.0]]
T_B_A = np.array([[1, 0, 0, 0], [0, 0.866, -0.5, 10.0], [0, 0.5, 0.866, -20.0], *BOTTOM])
T_A_U = np.array([[0.866, 0.5, 0, -9.026], [-0.5, 0.866, 0, 6.366], [0, 0, 1, -8.0], *BOTTOM])
T_U_C = np.array([[0.866, 0.433, 0.25, 3.147], [-0.5, 0.75, 0.433, -0.549], [0, -0.5, 0.866, -4.098], *BOTTOM])
NOTES_FINAL = np.array([[0.499, 0.749, 0.433, -6.575], [-0.749, 0.625, -0.217, 14.783],
                        [-0.433, -0.216, 0.874, -28.311]])
INPUTS = {"B_A T": T_B_A, "U_A T^-1": T_A_U, "C_U T^-1": T_U_C}


def test_slips_family():
    s = slips(10.0)
    assert 10.0 not in s
    for v in (-10.0, 11.0, 9.0, 15.0, 5.0, 20.0, 0.0, 100.0, 1.0):
        assert v in s
    assert s == sorted(s)
    # neighbouring digits swapped, never across the point
    assert -4.089 in slips(-4.098) and -4.908 in slips(-4.098)
    assert all(abs(x) != 40.98 or x == -40.98 for x in slips(-4.098))
    assert 0.0 not in slips(0.0) and -0.0 not in slips(0.0)


def test_slips_decimals():
    assert 1.02 in slips(1.2, decimals=2)       # "1.20" -> "1.02"
    assert 1.02 not in slips(1.2, decimals=1)   # "1.2": no pair of digits on one side of the point
    assert 21.0 in slips(12.0, decimals=0)


def test_the_correct_chain_does_not_reproduce_the_notes():
    product = T_B_A @ T_A_U @ T_U_C
    assert np.abs(product[:3] - NOTES_FINAL).max() > 5
    assert search(INPUTS, product[:3], 0) == [[]]  # no slip reproduces the chain itself


def test_problem_2_13_single_and_pairs():
    assert search(INPUTS, NOTES_FINAL, 1) == []
    pairs = search(INPUTS, NOTES_FINAL, 2)
    assert pairs == [[(("B_A T", 1, 3), 5.0), (("C_U T^-1", 2, 3), -4.089)]]
    assert np.abs(apply_slips(INPUTS, pairs[0])[:3] - NOTES_FINAL).max() <= 1e-3


def test_search_finds_a_planted_slip():
    A = transform(rotz(0.3), [1.0, -2.0, 0.5])
    B = transform(rotx(-0.7), [0.2, 4.0, 3.0])
    typo = B.copy()
    typo[1, 3] = 40.0   # a factor of 10
    found = search({"A": A, "B": B}, (A @ typo)[:3], 1, tol=1e-9)
    assert [(("B", 1, 3), 40.0)] in found
    for f in found:
        assert np.allclose(apply_slips({"A": A, "B": B}, f)[:3], (A @ typo)[:3], atol=1e-9, rtol=0)


def test_apply_slips_leaves_inputs_alone():
    before = {k: v.copy() for k, v in INPUTS.items()}
    apply_slips(INPUTS, [(("B_A T", 1, 3), 5.0)])
    for k in INPUTS:
        assert np.array_equal(INPUTS[k], before[k])


@pytest.mark.parametrize("v", [0.866, -0.5, 3.147, -28.311, 0.0])
def test_slips_are_finite_and_distinct(v):
    s = slips(v)
    assert len(s) == len(set(s)) and np.all(np.isfinite(s)) and v not in s
