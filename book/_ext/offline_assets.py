"""Make the built book work offline.

By default the HTML loads MathJax from a CDN.  This extension points Sphinx
at a local copy, taken from the pinned ``django-static-mathjax`` package (the
MathJax 3 distribution), and copies that copy into ``_build/html/_static``.
Nothing is vendored in the repository; the files come from the virtual
environment at build time.
"""

import shutil
from pathlib import Path

MATHJAX_PATH = "mathjax/tex-chtml.js"


def mathjax_source():
    import mathjax  # installed by django-static-mathjax

    src = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    if not (src / "tex-chtml.js").is_file():
        raise RuntimeError(f"MathJax not found at {src}: is django-static-mathjax installed?")
    return src


def _config_inited(app, config):
    config.mathjax_path = MATHJAX_PATH
    mathjax_source()  # fail early, before the build, if it is missing


def _build_finished(app, exception):
    if exception is None and app.builder.format == "html":
        dest = Path(app.outdir) / "_static" / "mathjax"
        shutil.copytree(mathjax_source(), dest, dirs_exist_ok=True)


def setup(app):
    app.connect("config-inited", _config_inited)
    app.connect("build-finished", _build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
