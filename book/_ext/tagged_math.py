"""Let multi-line display math carry Craig's equation numbers with ``\\tag``.

Sphinx wraps a display equation that contains ``\\\\`` in a ``split``
environment, and MathJax rejects ``\\tag`` inside ``split``.  The notebooks
write ``$$ a = b \\\\ c = d \\tag{2.19} $$`` as one would in LaTeX (and as
JupyterLab renders it), so such a block is rewritten here into
``\\begin{equation}\\begin{split} ... \\end{split}\\tag{2.19}\\end{equation}``,
which is valid LaTeX and shows the number once, beside the block.

The LaTeX builder (``make pdf``) wraps *every* display block in ``split``,
so there any block with one ``\\tag`` is rewritten, one line or several.
"""

import re

from docutils import nodes

TAG = re.compile(r"\\tag\*?\{([^{}]*)\}")


def rewrite(latex, multiline_only=True):
    r"""The block as one tagged equation, or None when it needs no rewriting.

    >>> rewrite(r"a = b \\ c = d \tag{2.19}")
    '\\begin{equation}\\begin{split}a = b \\\\ c = d\\end{split}\\tag{2.19}\\end{equation}'
    >>> rewrite(r"a = b \tag{2.1}") is None, rewrite(r"a = b \tag{2.1}", multiline_only=False) is None
    (True, False)
    """
    tags = TAG.findall(latex)
    if len(tags) != 1 or (multiline_only and "\\\\" not in latex) or "\n\n" in latex.strip():
        return None
    body = TAG.sub("", latex).strip()
    return "\\begin{equation}\\begin{split}" + body + "\\end{split}\\tag{" + tags[0] + "}\\end{equation}"


def _doctree_read(app, doctree):
    multiline_only = app.builder.format != "latex"
    for node in list(doctree.findall(nodes.math_block)):
        if node.get("nowrap"):
            continue
        new = rewrite(node.astext(), multiline_only)
        if new is not None:
            node.children = [nodes.Text(new)]
            node["nowrap"] = True


def setup(app):
    app.connect("doctree-read", _doctree_read)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
