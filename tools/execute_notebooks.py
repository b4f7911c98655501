"""Execute notebooks in place, each in a fresh kernel, and store their outputs.

    python tools/execute_notebooks.py notebooks/ch02_spatial_descriptions.ipynb ...

The stored outputs are what nbval compares and what the HTML book shows, and
the PDF is built from them, so the kernel runs with ``ROBOLIB_STILLS=1``: only
then does an explorer that computes in the page also draw its PNG still, the
PDF's picture of it (a live kernel in JupyterLab shows the page and skips
that work).  Execution is made reproducible: the working directory is notebooks/, no
timing metadata or widget state is stored, and execution counts run 1, 2, ...
Every PNG is stored with a palette of at most 256 colours (:func:`compact_png`),
a quarter of the bytes for the same picture, so that the notebooks stay small.
"""

import base64
import io
import os
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbconvert.preprocessors import CoalesceStreamsPreprocessor


def compact_png(png: bytes) -> bytes:
    """The same picture as a PNG of at most 256 colours, chosen for it (Pillow's octree, no dithering).

    A plot has few colours besides the shades that antialiasing adds, so the
    palette image looks the same as the full-colour one at about a quarter of
    its size.  An image that is already a palette image is returned as it is.

    >>> import matplotlib; matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> from PIL import Image
    >>> fig, ax = plt.subplots(); _ = ax.plot([0, 1, 2], [0, 2, 1], lw=3); _ = ax.set_title("a plot")
    >>> buf = io.BytesIO(); fig.savefig(buf, format="png"); plt.close(fig); png = buf.getvalue()
    >>> small = compact_png(png)
    >>> Image.open(io.BytesIO(small)).mode, len(small) < len(png), compact_png(small) == small
    ('P', True, True)
    """
    from PIL import Image

    image = Image.open(io.BytesIO(png))
    if image.mode == "P":
        return png
    palette = image.convert("RGBA").quantize(colors=256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
    out = io.BytesIO()
    palette.save(out, format="png", optimize=True)
    return out.getvalue()


def compact_images(nb):
    """Replace every PNG output of ``nb`` by :func:`compact_png`'s, in place."""
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            if "image/png" in data:
                png = compact_png(base64.b64decode(data["image/png"]))
                data["image/png"] = base64.b64encode(png).decode("ascii")


def execute(path):
    nb = nbformat.read(path, as_version=4)
    client = NotebookClient(
        nb,
        timeout=600,
        kernel_name="python3",
        resources={"metadata": {"path": str(Path(path).parent)}},
        record_timing=False,
        store_widget_state=False,
    )
    start = time.perf_counter()
    client.execute(env={**os.environ, "ROBOLIB_STILLS": "1"})
    elapsed = time.perf_counter() - start
    nb.metadata.pop("widgets", None)
    # The kernelspec JupyterLab writes when it starts the venv's kernel: a different one marks the notebook modified.
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    compact_images(nb)
    # How a cell's printing is cut into outputs depends on the kernel's timing; merged, it is the same every run.
    CoalesceStreamsPreprocessor().preprocess(nb, {})
    nbformat.write(nb, path)
    return elapsed


def main(paths):
    for path in paths:
        print(f"{path}: {execute(path):.1f} s", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
