"""Tests of robolib.symbolic.display."""

import IPython.display
import pytest
import sympy as sp

from robolib.symbolic.display import equation, show


def test_equation_is_lhs_equals_sympys_latex():
    x = sp.Symbol("x")
    assert equation("y", x**2) == "y = x^{2}"
    assert equation(r"{}^0J", sp.Matrix([[1, x]])) == r"{}^0J = " + sp.latex(sp.Matrix([[1, x]]))
    with pytest.raises(TypeError, match="lhs"):
        equation(sp.Symbol("y"), x)


def test_show_displays_the_equation_as_math(monkeypatch):
    shown = []
    monkeypatch.setattr(IPython.display, "display", lambda obj: shown.append(obj))
    assert show("m", sp.pi * sp.Symbol("R") ** 2) is None
    assert len(shown) == 1 and isinstance(shown[0], IPython.display.Math)
    assert shown[0].data == r"m = \pi R^{2}"
