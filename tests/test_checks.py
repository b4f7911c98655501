"""Tests of the comparison tables and the students' self-check helper."""

import numpy as np
import pytest

from robolib.checks import check, compare, fmt


def test_fmt_is_stable_and_has_no_negative_zero():
    assert fmt(-1e-13) == "0.0000"
    assert fmt([1, -0.00001, 2.5]) == "[1.0000, 0.0000, 2.5000]"
    assert fmt(np.eye(2), 1) == "[[1.0, 0.0],\n [0.0, 1.0]]"


def test_comparison_agrees_within_tolerance_and_flags_beyond_it():
    table = compare("x", [1.0, 2.0], [1.0004, 2.0], tol=5e-4)
    assert table.all_agree and table.disagreements() == []
    table.add("y", 0.5, 0.6, tol=1e-3, note="see errata")
    assert not table.all_agree and table.disagreements() == ["y"]
    text, page = repr(table), table._repr_html_()
    assert "differs (beyond 0.001): see errata" in text
    assert "<table" in page and "&#10008;" in page and "&#10004;" in page


def test_comparison_rejects_mismatched_shapes():
    with pytest.raises(ValueError, match="shape"):
        compare("T", np.eye(3), np.eye(4), tol=1e-3)


def test_check_accepts_a_right_answer(capsys):
    assert check(0.5001, 0.5, tol=1e-3)
    assert capsys.readouterr().out.startswith("Correct")


@pytest.mark.parametrize(
    "answer, expected, says",
    [
        (30.0, np.radians(30), "degrees against radians"),
        (-0.5, 0.5, "sign"),
        ([1, 2], [1, 2, 3], "shape"),
        ("abc", 1.0, "Not a number"),
        (float("nan"), 1.0, "NaN"),
        (0.7, 0.5, "Hint: look at eq. 2.3"),
    ],
)
def test_check_explains_a_wrong_answer(capsys, answer, expected, says):
    assert not check(answer, expected, tol=1e-3, hint="look at eq. 2.3")
    assert says in capsys.readouterr().out


def test_fmt_switches_to_scientific_for_small_values_and_drops_noise():
    assert fmt(5.93e-4) == "5.930e-04"
    assert fmt([5.93e-4, -1e-5]) == "[5.930e-04, -1.000e-05]"
    assert fmt([1e-17, 2e-16]) == "[0.0000, 0.0000]"
    assert fmt([0.5, 5.93e-4]) == "[0.5000, 0.0006]"


def test_fmt_with_few_digits():
    assert fmt(12.34, 0) == "12"
    assert fmt(0.2, 0) == "2.0e-01"
    assert fmt([3.14159, 2.5], 1) == "[3.1, 2.5]"


@pytest.mark.parametrize("tol", [float("nan"), -1e-3])
def test_check_refuses_a_tolerance_that_is_not_a_non_negative_number(tol):
    from robolib.checks import check

    with pytest.raises(ValueError, match="tol"):
        check(1.0, 1.0, tol=tol)


@pytest.mark.parametrize("tol", [float("nan"), -1.0])
def test_a_comparison_row_refuses_a_tolerance_that_is_not_a_non_negative_number(tol):
    with pytest.raises(ValueError, match="tol"):
        compare("x", 1.0, 1.0, tol=tol)


def test_check_refuses_an_expected_value_that_is_not_finite():
    with pytest.raises(ValueError, match="expected must be finite"):
        check(1.0, float("nan"))
