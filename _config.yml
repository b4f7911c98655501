# Jupyter Book 1.x configuration.  The notebooks are committed executed, so the
# build never runs code: it renders the stored outputs.
title: "Robot Mechanics and Control"
author: "The robolib authors"
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [".venv", "_build", "README.md", "CONTRIBUTING.md", "tests", "bench", "tools", "**.ipynb_checkpoints"]

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions: [amsmath, colon_fence, dollarmath, deflist, substitution]

bibtex_bibfiles:
  - book/references.bib

# The repository and hub a course's copy links to: set them here or, at build time,
# in BOOK_REPOSITORY_URL and BOOK_JUPYTERHUB_URL (book/_ext/launch_config.py).
# Unset, the buttons that need them are not rendered.
repository:
  url: ""
  path_to_book: ""
  branch: main

html:
  use_repository_button: false  # turned on by book/_ext/launch_config.py when a repository is set
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: false

launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: "https://mybinder.org"
  jupyterhub_url: ""
  colab_url: "https://colab.research.google.com"
  thebe: false

# make pdf: xelatex for the Unicode in the text (θ, °, ₁); Sphinx's own LaTeX class, since Jupyter Book's
# needs bbm.sty, which only Debian's 500 MB texlive-fonts-extra has.
latex:
  latex_engine: xelatex
  use_jupyterbook_latex: false
  latex_documents:
    targetname: book.tex

sphinx:
  extra_extensions:
    - sphinx_exercise
    - sphinx_proof
    - offline_assets
    - tagged_math
    - launch_config
    - page_anchors
    - explorers
  local_extensions:
    offline_assets: book/_ext
    tagged_math: book/_ext
    launch_config: book/_ext
    page_anchors: book/_ext
    explorers: book/_ext
  config:
    latex_use_xindy: false  # make pdf: no index, so no xindy to install
    html_show_copyright: false
    html_last_updated_fmt: null
    nb_render_image_options: {}
    nb_merge_streams: true  # a print split across output blocks shows as one block
    myst_heading_anchors: 3
    bibtex_reference_style: author_year
    bibtex_cite_id: "cite-{key}"  # each entry's anchor on the references page, which the notebooks link to
    html_static_path: [book/assets]
    html_css_files: [book.css]
    html_js_files: [a11y.js]
    html_context:
      default_mode: auto
