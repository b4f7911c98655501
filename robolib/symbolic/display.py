"""Typesetting sympy results in a notebook."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import sympy

__all__ = ["show", "equation"]


def equation(lhs: str, expr: sympy.Basic | sympy.MatrixBase) -> str:
    """The LaTeX of ``lhs = expr``, with ``expr`` typeset by sympy.

    Parameters
    ----------
    lhs : str
        The left-hand side, in LaTeX, e.g. ``r"{}^0J"``.
    expr : sympy expression or matrix
        The right-hand side.

    Returns
    -------
    str

    Raises
    ------
    TypeError
        If ``lhs`` is not a string.

    Examples
    --------
    >>> import sympy as sp
    >>> equation(r"\\dot x", sp.Symbol("v") * sp.cos(sp.Symbol("theta")))
    '\\\\dot x = v \\\\cos{\\\\left(\\\\theta \\\\right)}'
    """
    import sympy as sp

    if not isinstance(lhs, str):
        raise TypeError(f"lhs must be a LaTeX string, got {type(lhs).__name__} {lhs!r}")
    return lhs + " = " + sp.latex(expr)


def show(lhs: str, expr: sympy.Basic | sympy.MatrixBase) -> None:
    """Display ``lhs = expr`` as typeset math in a notebook (sympy's LaTeX for ``expr``).

    Parameters
    ----------
    lhs : str
        The left-hand side, in LaTeX.
    expr : sympy expression or matrix
        The right-hand side.

    Returns
    -------
    None
        The equation is displayed, as an ``IPython.display.Math`` object.

    Raises
    ------
    TypeError
        If ``lhs`` is not a string.

    Examples
    --------
    Outside a notebook IPython prints the object's plain-text form:

    >>> import sympy as sp
    >>> show("m", sp.pi * sp.Symbol("R") ** 2)
    <IPython.core.display.Math object>
    """
    from IPython.display import Math, display

    display(Math(equation(lhs, expr)))
