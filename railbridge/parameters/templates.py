"""Commented templates of parameter files, written from the schema (``railbridge new ...``).

:func:`template_text` writes a TOML file with one table per value-object class and every field
of each, preceded by a comment drawn from the class itself: the field's meaning (the class
docstring's ``Parameters`` section), its unit, range and usual range (:func:`quantity_field`'s
metadata), its allowed values (:func:`choice_field`'s) and its default. Required keys are
written with the values of an example file; optional keys are written commented out, with their
default. So a template cannot drift from the schema: a field added to a class appears in the
next template, and the template loads and runs as it is (its optional keys take their defaults).
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import re
import textwrap
import types
import typing
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ..arguments import range_text
from ..errors import ParameterError

__all__ = ["document_tables", "field_docs", "template_text", "toml_value"]

LINE_LENGTH = 99
"""The longest line of a template's comments [characters]."""

UNKNOWN = "..."
"""What a commented-out optional key shows when it has neither a default nor an example value."""

_ROLE = re.compile(r":[a-z]+:`~?(?:[^`<]*<)?([^`>]+)>?`")
_LITERAL = re.compile(r"``([^`]+)``")


def _plain(text: str) -> str:
    """Docstring markup as plain text: ``x`` as x, :role:`~a.b.c` as c, one line."""

    def role(match: re.Match[str]) -> str:
        target = match.group(1)
        return target.rsplit(".", 1)[-1] if match.group(0).count("~") else target

    return " ".join(_LITERAL.sub(r"\1", _ROLE.sub(role, text)).split())


def field_descriptions(cls: type) -> dict[str, str]:
    """Each field's description in the ``Parameters`` section of ``cls``'s docstring, its markup
    kept, on one line (``"start, end : float"`` gives the same text to both names).

    Parameters
    ----------
    cls : type
        A class with a numpydoc docstring.

    Returns
    -------
    dict of str to str
        Field name to its description (empty for a field the docstring names without one).
    """
    lines = (inspect.getdoc(cls) or "").splitlines()
    docs: dict[str, str] = {}
    names: list[str] = []
    inside = False
    for index, line in enumerate(lines):
        underline = index + 1 < len(lines) and set(lines[index + 1].strip()) == {"-"}
        if underline:
            inside = line.strip() == "Parameters"
            names = []
            continue
        if not inside or set(line.strip()) == {"-"}:
            continue
        if line and not line[0].isspace():
            names = [name.strip() for name in line.split(" : ")[0].split(",")]
            for name in names:
                docs.setdefault(name, "")
        elif line.strip():
            for name in names:
                docs[name] = f"{docs[name]} {line.strip()}".strip()
    return docs


def field_docs(cls: type) -> dict[str, str]:
    """:func:`field_descriptions` as plain text, the markup dropped (a literal as its text, a
    cross-reference as its target's name): a template's comments."""
    return {name: _plain(text) for name, text in field_descriptions(cls).items()}


def summary(cls: type) -> str:
    """The first line of ``cls``'s docstring, as plain text ("" without one)."""
    doc = inspect.getdoc(cls) or ""
    return _plain(doc.split("\n\n")[0])


def document_tables(cls: type) -> dict[str, type]:
    """The tables of a parameter file whose document class is ``cls``: each field that is a
    dataclass, by name, in the class's order."""
    hints = typing.get_type_hints(cls)
    return {
        f.name: hints[f.name]
        for f in dataclasses.fields(cls)  # type: ignore[arg-type]
        if dataclasses.is_dataclass(hints[f.name])
    }


def toml_value(value: Any) -> str:
    """``value`` written as TOML: a string, a boolean, an integer, a float (shortest digits, in
    exponent form outside 1e-4 ... 1e7) or a list of them.

    Raises
    ------
    ParameterError
        For a value TOML cannot hold here (None, a table).
    """
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # JSON's escapes are TOML's
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        number = float(value)
        if number != 0.0 and not 1e-4 <= abs(number) < 1e7:
            return np.format_float_scientific(number, unique=True, trim="-")
        return repr(number)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(toml_value(item) for item in value) + "]"
    raise ParameterError(f"a template value must be a string, a number or a list, got {value!r}")


_LOOKS_LIKE_KEY = re.compile(r"# [A-Za-z_][\w.]* = ")
"""A comment line that would read as a commented-out key (``# reference = "modes"``)."""


def _comment(text: str) -> list[str]:
    """``text`` as comment lines, none of which starts like a commented-out key (a word of
    the line before is moved onto it)."""
    # a unit ([kg m^2/m]) is not broken over two lines
    kept = re.sub(r"\[[^\]\s]*(?: [^\]\s]*)+\]", lambda m: m.group(0).replace(" ", "\0"), text)
    lines = textwrap.wrap(
        kept,
        width=LINE_LENGTH,
        initial_indent="# ",
        subsequent_indent="# ",
        break_on_hyphens=False,
    )
    lines = [line.replace("\0", " ") for line in lines]
    for index in range(1, len(lines)):
        previous = lines[index - 1].rsplit(" ", 1)
        if _LOOKS_LIKE_KEY.match(lines[index]) and len(previous) == 2 and previous[0] != "#":
            lines[index - 1] = previous[0]
            lines[index] = f"# {previous[1]} {lines[index][2:]}"
    return lines


def _kind(hint: Any) -> str:
    """What a field's value is, in words."""
    base = hint
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        base = next(a for a in typing.get_args(hint) if a is not type(None))
    if typing.get_origin(base) is tuple:
        (item,) = {a for a in typing.get_args(base) if a is not Ellipsis}
        return f"a list of {_kind(item).removeprefix('a ').removeprefix('an ')}s"
    return {
        str: "a string",
        bool: "true or false",
        int: "an integer",
        float: "a number",
    }.get(base, "a value")


def _limits(low: float, high: float) -> str:
    return f"{low:g} to {high:g}"


def _rules(f: dataclasses.Field, hint: Any) -> str:
    """The field's type, unit, range and default, in one sentence."""
    parts = []
    if "choices" in f.metadata:
        parts.append("one of " + ", ".join(toml_value(c) for c in f.metadata["choices"]))
    else:
        parts.append(_kind(hint))
    unit = f.metadata.get("unit")
    if unit is not None and unit != "-":
        parts[-1] += f" [{unit}]"
    elif unit == "-":
        parts[-1] += " [-]"
    check = f.metadata.get("check")
    bounds, usual = f.metadata.get("bounds"), f.metadata.get("usual")
    if bounds is not None:
        parts.append(f"from {_limits(*bounds)}")
    elif check is not None and check != "any":
        parts.append(range_text(check))
    if usual is not None:
        parts.append(f"usually {_limits(*usual)}")
    if f.default is not dataclasses.MISSING and f.default is not None:
        parts.append(f"optional, default {toml_value(f.default)}")
    elif f.default_factory is not dataclasses.MISSING:
        parts.append(f"optional, default {toml_value(f.default_factory())}")
    elif f.default is None:
        parts.append("optional")
    else:
        parts.append("required")
    text = "; ".join(parts) + "."
    return text[0].upper() + text[1:]


def _table_lines(
    name: str, cls: type, example: Mapping[str, Any], note: str, where: str
) -> list[str]:
    lines = [""]
    lines += _comment(" ".join(part for part in (summary(cls), note) if part))
    lines.append(f"[{name}]")
    docs = field_docs(cls)
    hints = typing.get_type_hints(cls)
    for f in dataclasses.fields(cls):  # type: ignore[arg-type]
        lines += _comment(
            " ".join(part for part in (docs.get(f.name, ""), _rules(f, hints[f.name])) if part)
        )
        required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
        if required:
            if f.name not in example:
                raise ParameterError(
                    f"{where}: [{name}] {f.name} is required and the example gives no value"
                )
            lines.append(f"{f.name} = {toml_value(example[f.name])}")
            continue
        if f.default_factory is not dataclasses.MISSING:
            shown = f.default_factory()
        elif f.default is not None:
            shown = f.default
        else:
            shown = example.get(f.name)
        lines.append(f"# {f.name} = {UNKNOWN if shown is None else toml_value(shown)}")
    return lines


def template_text(
    tables: Mapping[str, type],
    example: Mapping[str, Any],
    *,
    header: Sequence[str],
    notes: Mapping[str, str] | None = None,
    top: Mapping[str, tuple[Any, str]] | None = None,
    where: str = "template",
) -> str:
    """A commented TOML parameter file of the given tables (see the module docstring).

    Parameters
    ----------
    tables : mapping of str to type
        Each table's name and its value-object class (a dataclass; :func:`document_tables`
        gives a document class's), in the file's order.
    example : mapping
        A parameter file's tables (``{"material": {"elastic_modulus": 2.38e10, ...}}``): the
        values of the required keys, and of optional keys that have no default.
    header : sequence of str
        The paragraphs of the comment at the top (what the file is, how to run it).
    notes : mapping of str to str, optional
        A sentence per table, after its class's summary (a document class's ``field_docs``).
    top : mapping of str to (value, str), optional
        Keys before the first table (a vehicle file's ``type``), each with its comment.
    where : str
        The template's name, for messages.

    Returns
    -------
    str
        The file's text, ending with a newline.

    Raises
    ------
    ParameterError
        If a required key has no value in ``example``.
    """
    lines: list[str] = []
    for paragraph in header:
        lines += _comment(paragraph) if paragraph else ["#"]
    for key, (value, comment) in (top or {}).items():
        lines += [""] + _comment(comment) + [f"{key} = {toml_value(value)}"]
    for name, cls in tables.items():
        table = example.get(name, {})
        lines += _table_lines(name, cls, table, (notes or {}).get(name, ""), where)
    return "\n".join(lines) + "\n"
