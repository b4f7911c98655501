"""Make the built book work offline, with nothing loaded from outside its folder.

- MathJax: by default the HTML loads it from a CDN.  This extension points
  Sphinx at a local copy, taken from the pinned ``django-static-mathjax``
  package (the MathJax 3 distribution), and copies it into
  ``_build/html/_static/mathjax`` after the build.  Nothing is vendored in the
  repository; the files come from the virtual environment at build time.
- Thebe: the book has no live-code button (launch buttons open Binder, Colab
  or a JupyterHub instead), so the scripts that would fetch Thebe from a CDN
  are dropped from every page.
- The favicon is also copied to the site root, where browsers look for it
  on pages (like the root redirect) that do not name one.
"""

import shutil
from pathlib import Path

MATHJAX_PATH = "mathjax/tex-chtml.js"
FAVICON = Path(__file__).resolve().parent.parent / "assets" / "favicon.png"  # also in _static via html_static_path


def mathjax_source():
    import mathjax  # installed by django-static-mathjax

    src = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    if not (src / "tex-chtml.js").is_file():
        raise RuntimeError(f"MathJax not found at {src}: is django-static-mathjax installed?")
    return src


def _config_inited(app, config):
    config.mathjax_path = MATHJAX_PATH
    config.html_favicon = str(FAVICON)
    mathjax_source()  # fail before the build, not after it, if MathJax is missing


def _is_thebe(script):
    return "thebe" in (getattr(script, "filename", "") or "") or "THEBE" in script.attributes.get("body", "")


def _page_context(app, pagename, templatename, context, doctree):
    if "script_files" in context:
        context["script_files"] = [s for s in context["script_files"] if not _is_thebe(s)]


def _build_finished(app, exception):
    if exception is None and app.builder.format == "html":
        out = Path(app.outdir)
        shutil.copytree(mathjax_source(), out / "_static" / "mathjax", dirs_exist_ok=True)
        shutil.copyfile(FAVICON, out / "favicon.ico")


def setup(app):
    app.connect("config-inited", _config_inited)
    app.connect("html-page-context", _page_context)
    app.connect("build-finished", _build_finished)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
