"""Chapter 1's map of the book: which chapter builds on which."""

from __future__ import annotations

from typing import TYPE_CHECKING

from matplotlib.patches import FancyBboxPatch, Patch

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["CHAPTERS", "USES", "draw_chapter_map"]

#: key -> (label, centre (x, y), whether the book teaches it: solid box, else dashed)
CHAPTERS: dict[str, tuple[str, tuple[float, float], bool]] = {
    "1": ("1  Introduction", (0.0, 3.0), True),
    "2": ("2  Spatial descriptions", (0.0, 2.0), True),
    "3": ("3  Forward kinematics", (-1.8, 1.0), True),
    "V": ("Robot vision", (2.6, 1.0), True),
    "4": ("4  Inverse kinematics", (-3.6, 0.0), True),
    "5": ("5  Jacobians and statics", (0.2, 0.0), True),
    "7": ("7  Trajectories", (-3.6, -1.0), True),
    "6": ("6  Dynamics", (0.2, -1.0), True),
    "8": ("8  Design and sensors", (3.9, -1.0), False),
    "9": ("9  Linear control", (0.2, -2.0), True),
    "10": ("10  Nonlinear control", (-2.4, -3.0), False),
    "11": ("11  Force control", (3.0, -3.0), True),
}

#: the fill of a taught chapter's box; the untaught ones are white
TAUGHT_FILL = "#dbe9f6"

#: (a, b): chapter a is used by chapter b
USES: list[tuple[str, str]] = [
    ("1", "2"), ("2", "3"), ("2", "V"), ("3", "4"), ("3", "5"), ("4", "7"), ("5", "6"),
    ("5", "7"), ("6", "8"), ("5", "8"), ("6", "9"), ("7", "9"), ("9", "10"), ("9", "11"),
]


def draw_chapter_map(ax: Axes, chapters: dict[str, tuple[str, tuple[float, float], bool]] | None = None,
                     uses: list[tuple[str, str]] | None = None, width: float = 3.2, height: float = 0.5,
                     legend: bool = True) -> dict:
    """Draw the chapters as boxes and "is used by" as arrows on ``ax``.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    chapters : dict, optional
        key -> (label, (x, y), taught); :data:`CHAPTERS` by default.  Taught
        chapters get a filled box with a solid edge, the others a dashed one.
    uses : list of (str, str), optional
        The arrows, from the chapter used to the chapter using it; :data:`USES` by default.
    width, height : float, optional
        The size of a box, in data units.
    legend : bool, optional
        True (the default) adds a legend in the upper left that says what
        the two box styles mean, so that the map reads without its colours.

    Returns
    -------
    dict
        key -> the box patch drawn for it.

    Raises
    ------
    ValueError
        If an arrow names a chapter that has no box.

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots()
    >>> boxes = draw_chapter_map(ax)
    >>> sorted(boxes) == sorted(CHAPTERS), len(ax.texts), boxes["8"].get_linestyle()  # 12 labels, 14 arrows
    (True, 26, '--')
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['a chapter of this book', 'named only, not taught']
    >>> draw_chapter_map(ax, uses=[("1", "12")])
    Traceback (most recent call last):
        ...
    ValueError: uses names chapter '12', which has no box; the boxes are 1, 2, 3, V, 4, 5, 7, 6, 8, 9, 10, 11
    >>> plt.close(fig)
    """
    chapters = CHAPTERS if chapters is None else chapters
    uses = USES if uses is None else uses
    for key in {k for pair in uses for k in pair} - set(chapters):
        raise ValueError(f"uses names chapter {key!r}, which has no box; the boxes are {', '.join(chapters)}")
    patches = {}
    for key, (label, (x, y), taught) in chapters.items():
        patches[key] = FancyBboxPatch((x - width / 2, y - height / 2), width, height, boxstyle="round,pad=0.05",
                                      facecolor=TAUGHT_FILL if taught else "white",
                                      edgecolor="0.25", linestyle="-" if taught else "--", lw=1.5)
        ax.add_patch(patches[key])
        ax.text(x, y, label, ha="center", va="center", fontsize=11)
    for a, b in uses:
        ax.annotate("", xy=chapters[b][1], xytext=chapters[a][1],
                    arrowprops=dict(arrowstyle="-|>", color="0.35", lw=1.3, patchA=patches[a],
                                    patchB=patches[b], shrinkA=2, shrinkB=2))
    xs = [x for _, (x, _), _ in chapters.values()]
    ys = [y for _, (_, y), _ in chapters.values()]
    if legend:
        handles = [Patch(facecolor=TAUGHT_FILL, edgecolor="0.25", linestyle="-", lw=1.5,
                         label="a chapter of this book"),
                   Patch(facecolor="white", edgecolor="0.25", linestyle="--", lw=1.5,
                         label="named only, not taught")]
        ax.legend(handles=handles, loc="upper left", frameon=False, fontsize=10)
    ax.set(xlim=(min(xs) - width / 2 - 0.2, max(xs) + width / 2 + 0.2),
           ylim=(min(ys) - height - 0.2, max(ys) + height - 0.1), aspect="equal")
    ax.axis("off")
    return patches
