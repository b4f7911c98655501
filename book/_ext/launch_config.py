"""The repository and JupyterHub a course's copy of the book links to: one setting each, at build time.

    BOOK_REPOSITORY_URL=https://github.com/our-course/robotics-book \\
    BOOK_JUPYTERHUB_URL=https://hub.our-university.edu  make book

(or ``repository.url`` and ``launch_buttons.jupyterhub_url`` in ``_config.yml``;
the environment wins).  Whatever is unset is not rendered: with no repository
there is no repository button and no Binder, Colab or JupyterHub button, since
each of them opens the notebook from the repository; with no hub there is no
JupyterHub button.  The download button needs neither and always stays.  So the
book never shows a button that leads nowhere.
"""

import os


def launch_theme_options(options, repository_url, hub_url):
    """The theme options with the buttons that need an unset URL removed.

    >>> opts = {"repository_url": "", "use_repository_button": False,
    ...         "launch_buttons": {"binderhub_url": "https://mybinder.org", "jupyterhub_url": ""}}
    >>> hidden = launch_theme_options(opts, "", "")
    >>> hidden["launch_buttons"], hidden["use_repository_button"]
    ({}, False)
    >>> launch_theme_options(opts, "https://github.com/a/b", "")["launch_buttons"]
    {'binderhub_url': 'https://mybinder.org'}
    >>> sorted(launch_theme_options(opts, "https://github.com/a/b", "https://hub.example.edu")["launch_buttons"])
    ['binderhub_url', 'jupyterhub_url']
    """
    options = dict(options)
    launch = {k: v for k, v in dict(options.get("launch_buttons") or {}).items() if v not in ("", None)}
    if repository_url:
        options["repository_url"] = repository_url
        options["use_repository_button"] = True
        if hub_url:
            launch["jupyterhub_url"] = hub_url
        else:
            launch.pop("jupyterhub_url", None)
    else:
        options["repository_url"] = ""
        options["use_repository_button"] = False
        options["use_issues_button"] = False
        options["use_edit_page_button"] = False
        launch = {}
    options["launch_buttons"] = launch
    return options


def book_urls(repository_url, hub_url, environ=os.environ):
    """The repository and hub URLs the build uses: the environment's if set, else the configured ones.

    >>> book_urls("https://github.com/a/b/", "", environ={})
    ('https://github.com/a/b', '')
    >>> book_urls("", "", environ={"BOOK_JUPYTERHUB_URL": "https://hub.example.edu"})
    ('', 'https://hub.example.edu')
    """
    repository = environ.get("BOOK_REPOSITORY_URL", repository_url or "").strip().rstrip("/")
    hub = environ.get("BOOK_JUPYTERHUB_URL", hub_url or "").strip()
    return repository, hub


def _config_inited(app, config):
    options = dict(config.html_theme_options or {})
    launch = options.get("launch_buttons") or {}
    repository, hub = book_urls(options.get("repository_url"), launch.get("jupyterhub_url"))
    config.html_theme_options = launch_theme_options(options, repository, hub)


def setup(app):
    app.connect("config-inited", _config_inited)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
