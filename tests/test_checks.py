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


# --- self_check and the expected answers in robolib.answers ---------------------------------

import json
import re
from pathlib import Path

from robolib import answers
from robolib.checks import NO_ANSWER, compare_printed, parse_printed, self_check
from robolib.checks import Comparison, printed_tol

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


def _cells(path, kind):
    return ["".join(cell["source"]) for cell in json.loads(path.read_text())["cells"] if cell["cell_type"] == kind]


def _notebook_labels():
    """{notebook name: the labels of its exercises}, read from the :label: lines of its markdown."""
    found = {}
    for path in NOTEBOOKS:
        labels = []
        for source in _cells(path, "markdown"):
            if ":::{exercise}" in source:
                labels += re.findall(r"^:label:\s*(\S+)", source, flags=re.M)
        found[path.stem] = labels
    return found


LABELS = list(answers.ANSWERS)


def _wrong(value, tol):
    value = np.asarray(value, dtype=float)
    return value + 10 * tol + 1.0   # an error well above the tolerance, also for integer answers


def test_the_notebooks_are_found():
    assert len(NOTEBOOKS) >= 8


@pytest.mark.parametrize("label", LABELS)
def test_every_expected_answer_is_finite(label):
    value, hint, tol = answers.expected(label)
    assert np.all(np.isfinite(np.asarray(value, dtype=float))), value
    assert isinstance(hint, str) and tol >= 0


@pytest.mark.parametrize("label", LABELS)
def test_every_label_is_an_exercise_in_exactly_one_notebook(label):
    exercise = label.split("/")[0]   # "<label>/<part>" for exercises with several answers
    holders = [name for name, labels in _notebook_labels().items() for _ in range(labels.count(exercise))]
    assert len(holders) == 1, f"{exercise} is a :label: in {holders}"


@pytest.mark.parametrize("label", LABELS)
def test_self_check_says_correct_for_the_right_answer_and_not_yet_for_a_wrong_one(capsys, label):
    value, hint, tol = answers.expected(label)
    assert self_check(label, value) is True
    assert capsys.readouterr().out.startswith("Correct")
    assert self_check(label, _wrong(value, tol)) is False
    out = capsys.readouterr().out
    assert out.startswith("Not yet") and out.rstrip().endswith(hint)


def test_self_check_without_an_answer_asks_for_one(capsys):
    assert self_check("ex-ch03-reach", None) is None
    assert capsys.readouterr().out == NO_ANSWER + "\n"
    assert "None" in NO_ANSWER and NO_ANSWER.startswith("No answer yet")


def test_self_check_rejects_an_unknown_label_and_lists_the_chapters_labels():
    with pytest.raises(ValueError, match="ex-ch03-rech") as info:
        self_check("ex-ch03-rech", None)   # even before there is an answer
    message = str(info.value)
    assert all(label in message for label in answers.labels("ch03"))
    assert "ex-ch04-" not in message
    with pytest.raises(TypeError, match="exercise"):
        self_check(3, 1.0)


def test_self_check_takes_an_explicit_tolerance_and_explains_non_numbers(capsys):
    value, _, _ = answers.expected("ex-vision-pitch")
    assert not self_check("ex-vision-pitch", value + 0.5)            # the exercise's own tolerance, 1e-3
    assert self_check("ex-vision-pitch", value + 0.5, tol=1.0)
    capsys.readouterr()
    assert not self_check("ex-vision-pitch", "4.4 um")
    assert "Not a number" in capsys.readouterr().out


def test_answers_are_computed_once(monkeypatch):
    calls = []
    monkeypatch.setitem(answers.ANSWERS, "ex-test-once", answers.Answer(lambda: calls.append(1) or 2.5, "", 0.1))
    monkeypatch.setattr(answers, "_computed", {})
    assert answers.expected("ex-test-once")[0] == 2.5
    assert answers.expected("ex-test-once")[0] == 2.5
    assert calls == [1]


def test_some_answers_against_independent_references():
    # the nearest IK solution is the configuration the chapter's goal was made from
    assert np.allclose(answers.expected("ex-ch04-nearest")[0], np.radians([30, -40, -50, 40, 50, 20]), rtol=0)
    # the inverse of a rotation is its transpose; Z-Y-Z angles become Z-X-Z ones with alpha + 90, gamma - 90
    from robolib.transforms import rotx

    assert np.allclose(answers.expected("ex-ch02-inverse-rotation")[0], rotx(np.radians(60)).T, rtol=0)
    assert np.allclose(answers.expected("ex-ch02-zxz")[0], [120.0, 40.0, -40.0], rtol=0)  # Z-Y-Z (30, 40, 50) = Z-X-Z (30 + 90, 40, 50 - 90)
    from scipy.spatial.transform import Rotation

    from robolib.transforms import euler_zyz

    R = euler_zyz(*np.radians([30.0, 40.0, 50.0]))
    np.testing.assert_allclose(answers.expected("ex-ch02-zxz")[0], Rotation.from_matrix(R).as_euler("ZXZ", degrees=True),
                               rtol=0, atol=1e-9)
    # the PUMA's largest wrist distance, with Craig's dimensions but a forearm d4 = 0.5 m
    assert np.isclose(answers.expected("ex-ch03-reach")[0], np.sqrt((0.4318 + np.hypot(0.0203, 0.5)) ** 2 + 0.15005**2), rtol=0)
    # eq. 4.14-4.28 by hand: (0, 90, 0) and (90, -90, 90) degrees
    assert np.allclose(np.degrees(answers.expected("ex-ch04-planar")[0]), [[0, 90, 0], [90, -90, 90]], rtol=0)
    # uniform rods: M11 = 1/3 + 1 + 1/3 + 1 at theta2 = 0
    assert np.isclose(answers.expected("ex-ch06-rods")[0], 8 / 3, rtol=0)


def test_every_self_check_in_the_notebooks_names_an_exercise_of_that_notebook():
    labels = _notebook_labels()
    seen = 0
    for path in NOTEBOOKS:
        for source in _cells(path, "code"):
            assert "_EXPECTED" not in source and "def self_check" not in source, path.name
            for label in re.findall(r'self_check\("([^"]+)"', source):
                assert label in answers.ANSWERS, (path.name, label)
                assert label.split("/")[0] in labels[path.stem], (path.name, label)
                seen += 1
    assert seen >= len(answers.ANSWERS)


# --- the notes' printed numbers --------------------------------------------------------------


def test_parse_printed_reads_rows_and_decimals():
    values, decimals = parse_printed(" 0.866 -0.5 0; 0.5 0.866 0 ")
    assert values.tolist() == [[0.866, -0.5, 0.0], [0.5, 0.866, 0.0]]
    assert decimals.tolist() == [[3, 1, 0], [1, 3, 0]]
    values, decimals = parse_printed("-1.34 22.32 30.0 0.0")
    assert values.shape == (4,) and decimals.tolist() == [2, 2, 1, 1]


def test_parse_printed_rejects_bad_text():
    with pytest.raises(TypeError, match="text"):
        parse_printed([1.0, 2.0])
    with pytest.raises(ValueError, match="equal length"):
        parse_printed("1 2; 3")
    with pytest.raises(ValueError):
        parse_printed("1 two")


def test_compare_printed_gives_one_row_when_all_agree_to_the_finest_precision():
    table = compare_printed(Comparison(), "R", "0.866 -0.5 0; 0.5 0.866 0; 0 0 1", [[0.8663, -0.5, 0], [0.5, 0.8663, 0], [0, 0, 1]])
    assert [row.quantity for row in table.rows] == ["R"] and table.rows[0].agrees is True
    assert table.rows[0].verdict == "agrees (within 0.0005)"


def test_compare_printed_splits_rows_by_precision_and_names_the_entries():
    table = compare_printed(Comparison(), "M", "0.87 -0.43; 0.5 0.750", [[0.866, -0.433], [0.5, 0.75]])
    assert [row.quantity for row in table.rows] == ["M, entries 22 (3 d.p.)", "M, entries 11 12 (2 d.p.)", "M, entries 21 (1 d.p.)"]
    assert table.all_agree
    table = compare_printed(Comparison(), "v", "1.25 2.0", [1.2504, 2.2])
    assert table.disagreements() == ["v, entries 2 (1 d.p.)"]


def test_compare_printed_splits_a_transform_into_r_and_p_and_shows_long_vectors_as_columns():
    T = np.eye(4)
    T[:3, 3] = [11.0, -3.0, 9.0]
    table = compare_printed(Comparison(), "T", "1 0 0 11.0; 0 1 0 -3.0; 0 0 1 9.0; 0 0 0 1", T)
    assert [row.quantity for row in table.rows] == ["T: R", "T: p"] and table.all_agree
    table = compare_printed(Comparison(), "V", "-1.34 22.32 30.0 0.0", [-1.34, 22.32, 30.0, 1e-13])
    assert table.rows[0].reference.shape == (4, 1) and table.all_agree
    assert table.rows[0].ours[3, 0] == 0.0   # ours rounded to 12 decimals: no machine noise in the table


def test_rows_say_what_their_values_are_and_only_the_notes_rows_count_as_agreements():
    table = Comparison("t").add("a", 1.0, 1.0, 1e-3).add("b", 2.0, 2.0, 1e-3, source="given")
    table.add("c", 3.0, 3.0, 1e-3, source="by hand", by="sympy")
    assert [(r.source, r.by) for r in table.rows] == [("the notes", "robolib"), ("given", "robolib"), ("by hand", "sympy")]
    assert table.agreements() == 1 and table.agreements("by hand") == 1
    assert "  given:   2.0000" in repr(table)
    html = table._repr_html_()
    assert "<th>reference</th><th>computed</th>" in html and "<em>given</em>" in html
    one_pair = compare("a", 1.0, 1.0, 1e-3, source="scipy")._repr_html_()
    assert "<th>scipy</th><th>robolib</th>" in one_pair and "<em>" not in one_pair
    with pytest.raises(ValueError, match="source must be a non-empty label"):
        Comparison().add("a", 1.0, 1.0, 1e-3, source="")


@pytest.mark.parametrize("decimals, truncated, tol", [(4, False, 5e-5), (4, True, 1e-4), (1, False, 0.05), (0, True, 1.0)])
def test_printed_tol_is_half_a_unit_when_rounded_and_one_unit_when_truncated(decimals, truncated, tol):
    assert printed_tol(decimals, truncated) == tol


@pytest.mark.parametrize("bad", [1.5, True, "4", None])
def test_printed_tol_names_a_bad_number_of_decimals(bad):
    with pytest.raises(ValueError, match="decimals must be a whole number"):
        printed_tol(bad)


def test_compare_printed_applies_the_rule_at_its_edges():
    # 0.25 printed to one decimal as 0.3 is exactly half a unit off: it agrees; 0.2499 does not
    assert compare_printed(Comparison(), "x", "0.3", [0.25]).all_agree
    assert not compare_printed(Comparison(), "x", "0.3", [0.2499]).all_agree
    # a truncating program prints 0.86609 as 0.8660: within one unit, not within half
    assert not compare_printed(Comparison(), "x", "0.8660", [0.86609]).all_agree
    assert compare_printed(Comparison(), "x", "0.8660", [0.86609], truncated=True).all_agree
    assert compare_printed(Comparison(), "x", "1.0", [1.0], source="given").rows[0].source == "given"
    with pytest.raises(ValueError, match="shape"):
        compare_printed(Comparison(), "x", "1.0 2.0", [1.0])


def test_parse_printed_reads_e_notation_as_the_mantissas_decimals_plus_the_exponent():
    values, decimals = parse_printed("9.012e-2 -6.32E-4 1.5E2 3")
    assert values.tolist() == [0.09012, -0.000632, 150.0, 3.0] and decimals.tolist() == [5, 6, -1, 0]
    table = compare_printed(Comparison(), "x", "-6.32E-4", [-0.0006324])
    assert table.all_agree and "within 5e-07" in table.rows[0].verdict
    assert not compare_printed(Comparison(), "x", "-6.32E-4", [-0.0006326]).all_agree


def test_compare_printed_passes_its_by_label_and_shows_the_printed_precision():
    table = compare_printed(Comparison(), "v", "0.04325 1.54325", [0.043251, 1.543249], by="sympy")
    row = table.rows[0]
    assert row.by == "sympy" and row.digits == 5 and "0.04325" in repr(table)
    assert Comparison().add("x", 1.0, 1.0, 1e-3).rows[0].digits == 4
