"""Every internal link and anchor in the built book points at something that exists."""

import re
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest

HTML = Path(__file__).resolve().parents[2] / "_build" / "html"
pytestmark = pytest.mark.skipif(not HTML.joinpath("index.html").exists(), reason="the book is not built: run `make book`")


class LinkParser(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.ids = [], set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if "id" in attrs:
            self.ids.add(attrs["id"])
        if tag == "a" and attrs.get("name"):
            self.ids.add(attrs["name"])
        for key in ("href", "src"):
            if attrs.get(key) and not (tag == "link" and attrs.get("rel") in ("canonical",)):
                self.links.append(attrs[key])


def parse(path, cache={}):
    if path not in cache:
        p = LinkParser()
        p.feed(path.read_text(encoding="utf-8", errors="replace"))
        cache[path] = p
    return cache[path]


PAGES = sorted(p for p in HTML.rglob("*.html") if "_static" not in p.parts and "_sources" not in p.parts)


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.relative_to(HTML).as_posix())
def test_internal_links_resolve(page):
    broken = []
    for link in parse(page).links:
        parts = urlsplit(link)
        if parts.scheme or link.startswith(("//", "mailto:", "javascript:")) or re.match(r"^\{", link):
            continue
        target = page if not parts.path else (page.parent / unquote(parts.path)).resolve()
        if target.is_dir():
            target = target / "index.html"
        if not target.exists():
            broken.append(link)
            continue
        if parts.fragment and target.suffix == ".html" and unquote(parts.fragment) not in parse(target).ids:
            broken.append(link)
    assert broken == [], f"{page.relative_to(HTML)} has broken internal links: {broken}"


def _repository():
    """The repository and hub the book was built against, as book/_ext/launch_config.py chose them ('' when unset)."""
    import sys

    import yaml

    sys.path.insert(0, str(HTML.parents[1] / "book" / "_ext"))
    from launch_config import book_urls

    config = yaml.safe_load((HTML.parents[1] / "_config.yml").read_text())
    url, hub = book_urls(config["repository"]["url"], config["launch_buttons"]["jupyterhub_url"])
    return url, hub, config["repository"]["branch"]


CHAPTER_PAGES = sorted((HTML / "notebooks").glob("*.html"))


@pytest.mark.parametrize("page", CHAPTER_PAGES, ids=lambda p: p.stem)
def test_download_and_launch_buttons_are_well_formed_or_absent(page):
    """The download button always; Binder, Colab, hub and repository buttons only when their URLs are set."""
    url, hub, branch = _repository()
    nb = f"notebooks/{page.stem}.ipynb"
    links = parse(page).links
    assert f"../_sources/{nb}" in links, f"{page.name}: no download button"
    assert (HTML / "_sources" / nb).exists()
    launch = [link for link in links if re.search(r"mybinder|colab|git-pull\?repo=|github\.com", link)]
    if not url:
        assert launch == [], f"{page.name}: buttons that need a repository, with none set: {launch}"
        return
    slug = url.split("github.com/")[1]
    for link in (f"https://mybinder.org/v2/gh/{slug}/{branch}?urlpath=lab/tree/{nb}",
                 f"https://colab.research.google.com/github/{slug}/blob/{branch}/{nb}", url):
        assert link in links, f"{page.name}: no button links to {link}"
    hubs = [link for link in links if "git-pull?repo=" in link]
    if hub:
        assert hubs and all(link.startswith(hub) and nb in link and f"branch={branch}" in link for link in hubs), hubs
    else:
        assert hubs == [], f"{page.name}: a JupyterHub button with no hub set: {hubs}"
