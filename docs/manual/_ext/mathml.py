"""Sphinx math renderer that writes MathML at build time (latex2mathml), so that the pages need
no JavaScript and no network to show equations; browsers render MathML Core natively."""

from typing import NoReturn

from docutils import nodes
from latex2mathml.converter import convert
from sphinx.application import Sphinx
from sphinx.writers.html5 import HTML5Translator


def _visit_math(self: HTML5Translator, node: nodes.Element) -> NoReturn:
    self.body.append(convert(node.astext()))
    raise nodes.SkipNode


def _visit_displaymath(self: HTML5Translator, node: nodes.Element) -> NoReturn:
    for part in (p.strip() for p in node.astext().split("\n\n")):
        if part:
            self.body.append(f'<div class="math">{convert(part, display="block")}</div>')
    raise nodes.SkipNode


def setup(app: Sphinx) -> dict[str, bool]:
    app.add_html_math_renderer("mathml", (_visit_math, None), (_visit_displaymath, None))
    return {"parallel_read_safe": True, "parallel_write_safe": True}
