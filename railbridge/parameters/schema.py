"""The schema of parameter files: fields with units and ranges, value objects, table builders.

A vehicle, a bridge, a train, an irregularity set and a scenario are TOML files. Each table maps
onto a frozen dataclass whose fields declare their unit and range with :func:`quantity_field`, or
their allowed values with :func:`choice_field`. :class:`Parameters` checks them on creation.

:func:`build_table` and :func:`build_document` build the dataclasses from a file's tables. An
unknown key (with a close-match suggestion), a missing key, a wrong type and a value out of range
raise :class:`~railbridge.errors.ParameterError` naming the file, the table, the key, the value and
the unit. A key given where it has no effect (a class says which in :meth:`Parameters._unused`)
gives an :class:`~railbridge.errors.UnusedParameterWarning` (:func:`warn_unused`).

Units are SI throughout.
"""

from __future__ import annotations

import dataclasses
import types
import typing
import warnings
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from .. import arguments
from ..arguments import Check
from ..errors import ParameterError, RailbridgeWarning, UnusedParameterWarning

__all__ = [
    "Meta",
    "Parameters",
    "build_document",
    "build_table",
    "choice_field",
    "coerce",
    "quantity_field",
    "unused_keys",
    "warn_unused",
]

P = TypeVar("P")


Bounds = tuple[float, float]
"""(lower, upper) limits of a quantity, in its unit."""


def quantity_field(
    unit: str,
    check: Check = "positive",
    default: Any = dataclasses.MISSING,
    *,
    bounds: Bounds | None = None,
    usual: Bounds | None = None,
) -> Any:
    """A dataclass field holding a number with a unit and a range check.

    Parameters
    ----------
    unit : str
        The SI unit, as written in messages (``"N/m"``, ``"kg m^2"``, ``"-"``).
    check : {"positive", "non_negative", "fraction", "any"}
        The range the value must lie in.
    default : optional
        Default value; without it the key is required in a file. A default of None makes the
        field optional (None: not given).
    bounds : (float, float), optional
        Hard limits (inclusive): a value outside is refused, as physically meaningless for a
        railway bridge or its traffic, or beyond what the solvers can take (with the limits in
        the message).
    usual : (float, float), optional
        Soft limits (inclusive): a value outside is accepted with a
        :class:`~railbridge.errors.RailbridgeWarning` (an unusual value: a typing error?).
    """
    metadata: dict[str, Any] = {"unit": unit, "check": check}
    if bounds is not None:
        metadata["bounds"] = bounds
    if usual is not None:
        metadata["usual"] = usual
    return field(default=default, metadata=metadata)


def _limits_text(limits: Bounds, unit: str) -> str:
    low, high = limits
    return f"between {low:g} and {high:g} [{unit}]"


def choice_field(allowed: Iterable[Any], default: Any = dataclasses.MISSING) -> Any:
    """A dataclass field holding one of a few allowed values (names, integers).

    Parameters
    ----------
    allowed : iterable
        The allowed values, in the order messages list them.
    default : optional
        Default value; without it the key is required in a file.
    """
    return field(default=default, metadata={"choices": tuple(allowed)})


class Parameters:
    """Mixin for parameter value objects: checks every :func:`quantity_field` and
    :func:`choice_field` field on creation.

    A failed check raises ``ParameterError: Class.field must be > 0 [unit], got value`` or
    ``Class.field must be one of 'a', 'b', got 'c'``; a field whose default is None may be None
    (not given). Subclasses add cross-field checks in ``_check()`` and say in ``_unused()``
    which of the keys a file gives have no effect.
    """

    __slots__ = ()

    def __post_init__(self) -> None:
        unusual = []
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            value = getattr(self, f.name)
            where = f"{type(self).__name__}.{f.name}"
            if "choices" in f.metadata:
                if not (value is None and f.default is None):
                    arguments.choice(where, value, f.metadata["choices"])
                continue
            check = f.metadata.get("check")
            if check is None or (value is None and f.default is None):
                continue
            unit = f.metadata["unit"]
            bounds, usual = f.metadata.get("bounds"), f.metadata.get("usual")
            for v in value if isinstance(value, tuple) else (value,):
                if not arguments.is_number(v):
                    raise ParameterError(f"{where} must be a number [{unit}], got {v!r}")
                if not arguments.satisfies(v, check):
                    raise ParameterError(
                        f"{where} must be {arguments.range_text(check)} [{unit}], got {v!r}"
                    )
                if bounds is not None and not bounds[0] <= v <= bounds[1]:
                    raise ParameterError(f"{where} must be {_limits_text(bounds, unit)}, got {v!r}")
                if usual is not None and not usual[0] <= v <= usual[1]:
                    unusual.append(
                        f"{where} = {v!r} [{unit}] is outside the usual range "
                        f"({_limits_text(usual, unit)}): is it meant?"
                    )
        self._check()
        # only a valid object warns: an error says what is wrong first
        for message in unusual:
            warnings.warn(message, RailbridgeWarning, stacklevel=3)

    def _check(self) -> None:
        """Cross-field checks; override in subclasses."""

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        """The keys of ``given`` (those a file's table gives) that have no effect with the
        others, each with the reason (``{"frequencies": "reference = 'modes' fits ..."}``);
        override in subclasses. :func:`build_table` warns of each."""
        return {}


@dataclass(frozen=True, slots=True)
class Meta:
    """The ``[meta]`` table of a parameter file.

    Parameters
    ----------
    name : str
        Catalogue name of the set.
    source : str
        Where the numbers come from (table, clause, reference); empty by default.
    assumptions : tuple of str
        What the file assumes beyond its source.
    reference : str or None
        Published results to compare with, as ``"<published set> <part>"``: a scenario's
        column of a table (``"paper-table4 n5"``), a vehicle's or a bridge's modes
        (``"paper-table3 car"``).
    """

    name: str
    source: str = ""
    assumptions: tuple[str, ...] = ()
    reference: str | None = None


def coerce(value: Any, hint: Any, where: str, unit: str) -> Any:
    """Convert a TOML value to a field's type.

    Parameters
    ----------
    value : object
        As TOML read it.
    hint : type
        The field's type annotation.
    where, unit : str
        The place (``"file: [table] key"``) and the unit, for the message.

    Raises
    ------
    ParameterError
        Naming the place, the unit and the value, for a value of the wrong type.
    """
    origin = typing.get_origin(hint)
    if hint is float:
        if not arguments.is_number(value):
            raise ParameterError(f"{where} must be a number [{unit}], got {value!r}")
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParameterError(f"{where} must be an integer [{unit}], got {value!r}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ParameterError(f"{where} must be a string, got {value!r}")
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ParameterError(f"{where} must be true or false, got {value!r}")
        return value
    if origin is tuple:
        (item,) = {a for a in typing.get_args(hint) if a is not Ellipsis}
        if not isinstance(value, list):
            raise ParameterError(f"{where} must be a list [{unit}], got {value!r}")
        return tuple(coerce(v, item, where, unit) for v in value)
    if origin in (types.UnionType, typing.Union):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if value is None:
            return None
        return coerce(value, args[0], where, unit)
    return value


def unused_keys(obj: Any, given: Iterable[str]) -> dict[str, str]:
    """The keys of ``given`` that have no effect in the value object ``obj``, each with why
    (its class's ``_unused``; empty for an object that is not :class:`Parameters`)."""
    return obj._unused(frozenset(given)) if isinstance(obj, Parameters) else {}


def warn_unused(
    path: Path | str, table_name: str, key: str, value: Any, unit: str, reason: str
) -> None:
    """Warn that a file's key has no effect: ``path: [table] key = value [unit] is given but
    unused: reason`` (an :class:`~railbridge.errors.UnusedParameterWarning`).

    Parameters
    ----------
    path : Path or str
        The file.
    table_name : str
        Its table (``"damping"``, ``"group 2"``).
    key : str
        The key.
    value : object
        Its value as the file gives it.
    unit : str
        Its unit (``""`` for a name or a flag).
    reason : str
        Why it has no effect, and when it would have one.
    """
    shown = f" [{unit}]" if unit and unit != "-" else ""
    warnings.warn(
        f"{path}: [{table_name}] {key} = {value!r}{shown} is given but unused: {reason}",
        UnusedParameterWarning,
        stacklevel=3,
    )


def build_table(cls: type[P], table: dict[str, Any], path: Path, table_name: str) -> P:
    """Build the dataclass ``cls`` from one TOML table.

    Raises
    ------
    ParameterError
        Naming ``path``, ``[table_name]`` and the key: an unknown key (with a suggestion), a
        missing required key, a wrong type, a value out of range.

    Warns
    -----
    UnusedParameterWarning
        For a key the class finds without effect (``_unused``).
    """
    if not isinstance(table, dict):
        raise ParameterError(f"{path}: [{table_name}] must be a table, got {table!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    hints = typing.get_type_hints(cls)
    for key in table:
        if key not in fields:
            raise ParameterError(
                f"{path}: [{table_name}] unknown key {key!r}{arguments.suggest(key, fields)}"
            )
    values: dict[str, Any] = {}
    for name, f in fields.items():
        unit = f.metadata.get("unit", "")
        where = f"{path}: [{table_name}] {name}"
        if name not in table:
            required = f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
            if required and not dataclasses.is_dataclass(hints[name]):
                raise ParameterError(f"{path}: [{table_name}] missing key {name!r} [{unit}]")
            if required:
                raise ParameterError(f"{path}: missing table [{table_name}.{name}]")
            continue
        hint = hints[name]
        if dataclasses.is_dataclass(hint):
            values[name] = build_table(hint, table[name], path, f"{table_name}.{name}")
        else:
            values[name] = coerce(table[name], hint, where, unit)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RailbridgeWarning)
            built = cls(**values)
        for warning in caught:
            if issubclass(warning.category, RailbridgeWarning):
                warnings.warn(f"{path}: [{table_name}] {warning.message}", warning.category, 2)
            else:
                warnings.warn_explicit(
                    warning.message, warning.category, warning.filename, warning.lineno
                )
    except ParameterError as error:
        key = _failed_field(str(error), fields)
        value = f" = {values[key]!r}" if key in values else ""
        place = f"[{table_name}] {key}{value}" if key else f"[{table_name}]"
        raise ParameterError(f"{path}: {place}: {error}") from error
    for key, reason in unused_keys(built, table).items():
        unit = fields[key].metadata.get("unit", "")
        warn_unused(path, table_name, key, table[key], unit, reason)
    return built


def _failed_field(message: str, fields: dict[str, Any]) -> str:
    for name in sorted(fields, key=len, reverse=True):
        if f".{name} " in message:
            return name
    return ""


def build_document(
    cls: type[P], document: dict[str, Any], path: Path, skip: tuple[str, ...] = ()
) -> P:
    """Build a top-level dataclass whose fields are the file's tables.

    A table whose field has a default may be left out: the default is taken. ``skip`` names
    top-level keys that are not tables of ``cls`` (a vehicle file's ``type``).

    Raises
    ------
    ParameterError
        Naming ``path`` and the table: an unknown or missing table, or any error of
        :func:`build_table`.
    """
    fields = {f.name: f for f in dataclasses.fields(cls)}  # type: ignore[arg-type]
    hints = typing.get_type_hints(cls)
    for key in document:
        if key not in fields and key not in skip:
            raise ParameterError(f"{path}: unknown table [{key}]{arguments.suggest(key, fields)}")
    values: dict[str, Any] = {}
    for name in fields:
        hint = hints[name]
        if not dataclasses.is_dataclass(hint):
            continue
        if name not in document:
            optional = not (
                fields[name].default is dataclasses.MISSING
                and fields[name].default_factory is dataclasses.MISSING
            )
            if optional:
                continue
            raise ParameterError(f"{path}: missing table [{name}]")
        values[name] = build_table(hint, document[name], path, name)
    return cls(**values)
