"""Links to a place on another page, written so that both Sphinx and JupyterLab read them.

JupyterLab's MyST renderer resolves ``{term}`` and ``{ref}`` only against the
notebook it shows, so a reference to another page (a glossary term, an
erratum) would show there as a broken reference and log a console error.  The
notebooks therefore write such a reference as a Markdown link to the file,
with the anchor::

    [frames](../book/glossary.md#term-Frame)
    [the erratum](../book/errata.md#errata-ch05-pi)

myst-parser resolves ``file.md#anchor`` only when the anchor is a heading's
slug.  This extension adds every other id of each page (glossary terms,
labels, bibliography entries) to those slugs, so that such a link resolves
to the right place, while a misspelt anchor is still a warning, and so an
error under ``-W``.  A citation is written the same way,
``[Craig, 2005](../book/references.md#cite-craig2005)``: the entries' anchors
are ``cite-`` and the BibTeX key (``bibtex_cite_id`` in ``_config.yml``).
"""

from docutils import nodes


def record_page_ids(app, doctree):
    env = app.env
    slugs = env.metadata[env.docname].setdefault("myst_slugs", {})
    for node in doctree.findall(nodes.Element):
        for node_id in node.get("ids", []):
            if node_id not in slugs:
                slugs[node_id] = (node.line or 0, node_id, node.astext().strip())
    # The bibliography's entries are placed in the tree only when it is resolved, but their ids are known now.
    for node_id, node in doctree.ids.items():
        if node_id not in slugs:
            slugs[node_id] = (node.line or 0, node_id, node_id)


def setup(app):
    app.connect("doctree-read", record_page_ids)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
