"""What the unit tests share: matplotlib without a display, and a fresh 2-D axes per test."""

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
