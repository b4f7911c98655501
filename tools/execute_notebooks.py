"""Execute notebooks in place, each in a fresh kernel, and store their outputs.

    python tools/execute_notebooks.py notebooks/ch02_spatial_descriptions.ipynb ...

The stored outputs are what nbval compares and what the HTML book shows, so
execution is made reproducible: the working directory is notebooks/, no
timing metadata or widget state is stored, and execution counts run 1, 2, ...
"""

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient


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
    client.execute()
    elapsed = time.perf_counter() - start
    nb.metadata.pop("widgets", None)
    # The kernelspec JupyterLab writes when it starts the venv's kernel: a different one marks the notebook modified.
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    nbformat.write(nb, path)
    return elapsed


def main(paths):
    for path in paths:
        print(f"{path}: {execute(path):.1f} s", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
