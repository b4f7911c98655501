"""What the unit tests share: matplotlib without a display, a fresh 2-D axes per test, and explorers with stills."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402


@pytest.fixture
def ax():
    """2-D axes on a new figure, closed after the test."""
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


@pytest.fixture(autouse=True)
def explorer_stills(monkeypatch):
    """Every explorer draws its PNG still, as when the notebooks' outputs are stored (tools/execute_notebooks.py)."""
    from robolib.widgets.web import STILLS

    monkeypatch.setenv(STILLS, "1")
