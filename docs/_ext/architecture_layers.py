"""The package's layers, read from the architecture test at build time.

``.. architecture-layers::`` writes the table of layers (bottom first), each with its modules
and the comment the test gives it, and which modules may import Exudyn and matplotlib, from
``tests/test_architecture.py``'s ``LAYERS``, ``EXUDYN_MODULES`` and ``MATPLOTLIB_MODULES``
(read with :mod:`ast`, not imported), so that the page says what the test enforces.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path
from typing import Any

from docutils import nodes
from docutils.statemachine import StringList
from sphinx.application import Sphinx
from sphinx.util.docutils import SphinxDirective

TEST = Path(__file__).resolve().parents[2] / "tests" / "test_architecture.py"


def _assignment(tree: ast.Module, name: str) -> ast.AST:
    for node in tree.body:
        targets = []
        if isinstance(node, ast.Assign):
            targets = node.targets
        elif isinstance(node, ast.AnnAssign):
            targets = [node.target]
        if any(isinstance(t, ast.Name) and t.id == name for t in targets):
            return node.value  # type: ignore[return-value]
    raise LookupError(f"{TEST} has no {name}")


def layers() -> list[tuple[str, tuple[str, ...]]]:
    """(the test's comment, the modules) of each layer, bottom first."""
    source = TEST.read_text(encoding="utf-8")
    lines = source.splitlines()
    tree = ast.parse(source)
    value = _assignment(tree, "LAYERS")
    found = []
    for element in value.elts:  # type: ignore[attr-defined]
        comment: list[str] = []
        row = element.lineno - 2
        while row >= 0 and lines[row].strip().startswith("#"):
            comment.insert(0, lines[row].strip().lstrip("#").strip())
            row -= 1
        text = re.sub(r"^\d+:?\s*", "", " ".join(comment))
        found.append((text, tuple(ast.literal_eval(element))))
    return found


def module_set(name: str) -> list[str]:
    tree = ast.parse(TEST.read_text(encoding="utf-8"))
    return sorted(ast.literal_eval(_assignment(tree, name)))


def _module(name: str) -> str:
    return "``railbridge``" if not name else f"``{name}``"


class ArchitectureLayersDirective(SphinxDirective):
    has_content = False

    def run(self) -> list[nodes.Node]:
        self.env.note_dependency(str(TEST))
        lines = [
            ".. list-table::",
            "   :header-rows: 1",
            "   :widths: 6 44 50",
            "   :class: layer-table",
            "",
            "   * - layer",
            "     - modules (below ``railbridge.``)",
            "     - what",
        ]
        for number, (comment, members) in enumerate(layers()):
            lines += [
                f"   * - {number}",
                f"     - {', '.join(_module(m) for m in members)}",
                f"     - {comment or ' '}",
            ]
        exudyn = ", ".join(_module(m) for m in module_set("EXUDYN_MODULES"))
        matplotlib = ", ".join(_module(m) for m in module_set("MATPLOTLIB_MODULES"))
        lines += [
            "",
            f"Only these modules import Exudyn: {exudyn}. Only these import matplotlib: "
            f"{matplotlib}.",
            "",
        ]
        node = nodes.section()
        node.document = self.state.document
        self.state.nested_parse(StringList(lines, source=str(TEST)), 0, node)
        return node.children


def setup(app: Sphinx) -> dict[str, Any]:
    app.add_directive("architecture-layers", ArchitectureLayersDirective)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
