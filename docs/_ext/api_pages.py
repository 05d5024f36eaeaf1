"""The Python API reference, one page per module of the package, written at build time.

Every module of ``railbridge`` gets a page under ``reference/api/`` (generated, not committed):
a package's page shows its docstring and the table of the public names it gathers; a module's
page documents its members (its ``__all__``) with autodoc and numpydoc. Each object is documented
once, where it is defined; a reference through a package or the top level
(``railbridge.run_scenario``, ``railbridge.bridge.BeamModel``) is resolved to that definition.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
from pathlib import Path
from typing import Any

from docutils import nodes
from sphinx.addnodes import pending_xref
from sphinx.application import Sphinx
from sphinx.util.nodes import make_refnode

PACKAGE = "railbridge"
OUTPUT = Path("reference") / "api"


def modules() -> list[tuple[str, bool]]:
    """(dotted name, is a package) of every module of the package, the package first."""
    package = importlib.import_module(PACKAGE)
    found = [(PACKAGE, True)]
    for info in pkgutil.walk_packages(package.__path__, prefix=f"{PACKAGE}."):
        found.append((info.name, info.ispkg))
    return sorted(found, key=lambda item: item[0])


def _title(name: str) -> str:
    text = f"``{name}``"
    return f"{text}\n{'=' * len(text)}\n"


def _summary(name: str) -> str:
    module = importlib.import_module(name)
    doc = (module.__doc__ or "").strip().splitlines()
    return doc[0] if doc else ""


def _package_page(name: str, children: list[str]) -> str:
    module = importlib.import_module(name)
    lines = [
        f".. currentmodule:: {name}",
        "",
        _title(name),
        f".. automodule:: {name}",
        "   :no-members:",
        "",
    ]
    public = [n for n in getattr(module, "__all__", ()) if not n.startswith("__")]
    if public:
        lines += [
            "Public names",
            "------------",
            "",
            "Gathered here for users; each is documented in the module that defines it.",
            "",
            ".. autosummary::",
            "",
            *(f"   {n}" for n in public),
            "",
        ]
    if children:
        lines += [
            "Modules",
            "-------",
            "",
            ".. toctree::",
            "   :maxdepth: 1",
            "",
            *(f"   {child}" for child in children),
            "",
        ]
    return "\n".join(lines)


def _module_page(name: str) -> str:
    return "\n".join([_title(name), f".. automodule:: {name}", ""])


def write_pages(app: Sphinx) -> None:
    """Write ``reference/api/<module>.rst`` for every module (only those whose text changed)."""
    folder = Path(app.srcdir) / OUTPUT
    folder.mkdir(parents=True, exist_ok=True)
    found = modules()
    names = {name for name, _ in found}
    pages: dict[str, str] = {}
    for name, is_package in found:
        if is_package:
            children = sorted(n for n in names if n.rpartition(".")[0] == name and n != name)
            pages[name] = _package_page(name, children)
        else:
            pages[name] = _module_page(name)
    for stale in folder.glob("railbridge*.rst"):
        if stale.stem not in pages:
            stale.unlink()
    for name, text in pages.items():
        path = folder / f"{name}.rst"
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")


def _definition(target: str) -> str | None:
    """The dotted name of the object ``target`` names, where it is defined."""
    parts = target.split(".")
    for split in range(len(parts) - 1, 0, -1):
        try:
            obj: Any = importlib.import_module(".".join(parts[:split]))
        except ImportError:
            continue
        try:
            for attribute in parts[split:]:
                obj = getattr(obj, attribute)
        except AttributeError:
            return None
        module = getattr(obj, "__module__", None)
        qualname = getattr(obj, "__qualname__", None)
        if isinstance(obj, type(importlib)):
            return obj.__name__
        if module and qualname and module.startswith(PACKAGE):
            return f"{module}.{qualname}"
        return None
    return None


def resolve_alias(
    app: Sphinx, env: Any, node: pending_xref, contnode: nodes.Element
) -> nodes.Element | None:
    """Resolve a reference to a re-exported name (``railbridge.bridge.BeamModel``) to its
    definition (``railbridge.bridge.beam.BeamModel``)."""
    if node.get("refdomain") != "py":
        return None
    target = node.get("reftarget", "")
    if not target.startswith(PACKAGE):
        return None
    definition = _definition(target)
    if definition is None or definition == target:
        return None
    domain = env.get_domain("py")
    entry = domain.objects.get(definition)
    if entry is None:
        return None
    return make_refnode(
        app.builder, node["refdoc"], entry.docname, entry.node_id, contnode, definition
    )


_LITERAL_SPAN = re.compile(r"(``.+?``|:[a-z:]+:`[^`]*`|`[^`]*`)")


def _escape_bars(text: str) -> str:
    parts = _LITERAL_SPAN.split(text)
    return "".join(p if i % 2 else p.replace("|", r"\|") for i, p in enumerate(parts))


def escape_absolute_values(
    app: Sphinx, what: str, name: str, obj: Any, options: Any, lines: list[str]
) -> None:
    """Read ``|x|`` in a docstring as an absolute value, not a reST substitution.

    The docstrings write magnitudes as ``|dynamic - self weight|``; outside inline literals,
    roles and literal blocks each ``|`` is escaped.
    """
    literal_indent: int | None = None
    for k, line in enumerate(lines):
        stripped = line.strip()
        indent = len(line) - len(line.lstrip())
        if literal_indent is not None:
            if not stripped or indent > literal_indent:
                continue
            literal_indent = None
        if stripped.startswith(">>>"):
            continue
        lines[k] = _escape_bars(line)
        if stripped.endswith("::"):
            literal_indent = indent


def setup(app: Sphinx) -> dict[str, Any]:
    app.connect("builder-inited", write_pages)
    app.connect("autodoc-process-docstring", escape_absolute_values, priority=600)
    app.connect("missing-reference", resolve_alias)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
