#!/usr/bin/env python3
"""Link checker for a folder of built HTML pages (the manual, the FMU's documentation/).

Every `href`, `src` and `srcset` of every page is resolved: a relative target must be a file
inside the folder (or a folder with an index.html), and a `#fragment` must name an `id` (or an
`<a name>`) of the page it points into. A page that loads anything from the network (a script,
style sheet, image or font by `http:`, `https:` or `//`) fails: the pages must work offline.
Links *to* other sites (`<a href="https://...">`) are allowed and not followed.

    python scripts/docs_links.py FOLDER [FOLDER ...]

Prints each problem as `page: message` and exits 1 when there is any.
"""

import html.parser
import pathlib
import sys
import urllib.parse
from collections.abc import Sequence

EXTERNAL = ("http:", "https:", "//")
IGNORED = ("mailto:", "data:", "javascript:")


class Page(html.parser.HTMLParser):
    """The ids of one page and the references it makes: (tag, attribute, value)."""

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.ids: set[str] = set()
        self.refs: list[tuple[str, str, str]] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        a = dict(attrs)
        if ident := a.get("id"):
            self.ids.add(ident)
        if tag == "a" and (name := a.get("name")):
            self.ids.add(name)
        for attr in ("href", "src"):
            if (value := a.get(attr)) is not None:
                self.refs.append((tag, attr, value.strip()))
        if srcset := a.get("srcset"):
            for part in srcset.split(","):
                if part.strip():
                    self.refs.append((tag, "srcset", part.split()[0]))


def parse(path: pathlib.Path) -> Page:
    p = Page()
    p.feed(path.read_text(errors="replace"))
    return p


def check(folder: pathlib.Path) -> list[str]:
    """The problems of the pages under `folder`, one line each."""
    folder = folder.resolve()
    pages = {p.resolve(): parse(p) for p in sorted(folder.rglob("*.html"))}
    problems: list[str] = []
    if not pages:
        return [f"{folder}: no HTML page"]
    for path, page in pages.items():
        where = path.relative_to(folder)
        for tag, attr, ref in page.refs:
            if not ref or ref.startswith(IGNORED):
                continue
            if ref.lower().startswith(EXTERNAL):
                if not (tag == "a" and attr == "href"):
                    problems.append(f"{where}: <{tag} {attr}> loads {ref} from the network")
                continue
            parts = urllib.parse.urlsplit(ref)
            if parts.scheme:
                problems.append(f"{where}: <{tag} {attr}> uses the scheme of {ref}")
                continue
            target = path if not parts.path else (path.parent / urllib.parse.unquote(parts.path)).resolve()
            if target.is_dir():
                target = target / "index.html"
            if folder not in target.parents and target != folder:
                problems.append(f"{where}: {ref} points outside {folder.name}/")
                continue
            if not target.is_file():
                problems.append(f"{where}: {ref}: no such file")
                continue
            if parts.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else parse(target).ids
                if urllib.parse.unquote(parts.fragment) not in ids:
                    problems.append(f"{where}: {ref}: no id {parts.fragment!r} in {target.relative_to(folder)}")
    return problems


def main(argv: Sequence[str]) -> int:
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    problems: list[str] = []
    for f in argv:
        found = check(pathlib.Path(f))
        print(f"{f}: {len(list(pathlib.Path(f).rglob('*.html')))} pages, {len(found)} broken links or network loads")
        problems += found
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
