"""The store of finished scenarios: one JSON file per scenario, under a hash of its inputs.

The key of a scenario is the SHA-256 of a canonical JSON text (sorted keys, no whitespace, floats in
their shortest round-trip form) of everything that enters its computation. That is the conditions,
the options of the vehicle run and of the passage, the bridge, the train with its vehicle's
parameters and the irregularities, with the railbridge and Exudyn versions and the format of the
records. Names, sources and assumptions (the ``meta`` tables), the model names (a train's vehicle
name too: its parameters enter instead) and the file path do not enter it: two scenarios that
compute the same thing share a key.

Each record is written with :func:`railbridge.io.write_json` (a temporary file renamed onto its
name), so a record is either complete or absent; an interrupted sweep finds every finished
scenario, and a failed one with its error message. A record carries its format and the SHA-256
checksum of its contents: one that does not check (edited, truncated, of an older format, its
outputs emptied, under another key's name) is treated as absent, and its scenario is computed
again.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..io import strict_json, write_json
from ..scenario import Scenario
from ..version import __version__

__all__ = [
    "RECORD_FORMAT",
    "record_checks",
    "sealed",
    "MemoryStore",
    "ScenarioStore",
    "canonical_json",
    "exudyn_version",
    "plain_inputs",
    "scenario_inputs",
    "scenario_key",
]

RECORD_FORMAT = 2
"""Version of the record layout; a change makes every older record a miss (2: with a checksum)."""

EXCLUDED_FIELDS = ("meta",)
"""Fields left out of a scenario's inputs (descriptions, not inputs)."""

REFERENCE_FIELDS = {"TrainComposition": ("vehicle",), "ImportedBridge": ("deck", "path")}
"""Fields that name another model file, by class: left out, the model's contents enter instead
(an imported deck's modes by their file's SHA-256)."""

SCENARIO_FIELDS = ("conditions", "vehicle_run", "passage", "bridge", "train", "irregularities")
"""The fields of a :class:`Scenario` that enter its computation."""


def exudyn_version() -> str | None:
    """Exudyn's installed version, read without importing it."""
    try:
        return metadata.version("exudyn")
    except metadata.PackageNotFoundError:
        return None


def _plain(value: Any) -> Any:
    """Plain JSON data of a value object, without its ``meta`` tables."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        out: dict[str, Any] = {}
        type_name = getattr(type(value), "type_name", None)
        if isinstance(type_name, str):
            out["type"] = type_name
        skipped = EXCLUDED_FIELDS + REFERENCE_FIELDS.get(type(value).__name__, ())
        for f in dataclasses.fields(value):
            if f.name not in skipped:
                out[f.name] = _plain(getattr(value, f.name))
        return out
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    if value is None or isinstance(value, bool | int | float | str):
        return value
    raise ParameterError(f"cannot describe {type(value).__name__} {value!r} as a scenario input")


def plain_inputs(value: Any) -> Any:
    """Plain JSON data of a parameter object without its ``meta`` tables (what enters a key)."""
    return _plain(value)


def scenario_inputs(scenario: Scenario) -> dict[str, Any]:
    """Everything that enters a scenario's computation, as plain data (see the module docstring).

    Raises
    ------
    ParameterError
        For anything but a :class:`~railbridge.scenario.Scenario`.
    """
    if not isinstance(scenario, Scenario):
        raise ParameterError(f"scenario must be a Scenario, got {type(scenario).__name__}")
    return {name: _plain(getattr(scenario, name)) for name in SCENARIO_FIELDS}


def canonical_json(data: Any) -> str:
    """Sorted keys, no whitespace, no NaN: the text that is hashed."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False)


def scenario_key(scenario: Scenario) -> str:
    """The SHA-256 key of a scenario's inputs with the package versions.

    Returns
    -------
    str
        64 hexadecimal characters.
    """
    document = {
        "format": RECORD_FORMAT,
        "railbridge": __version__,
        "exudyn": exudyn_version(),
        "inputs": scenario_inputs(scenario),
    }
    return hashlib.sha256(canonical_json(document).encode("utf-8")).hexdigest()


def _checksum(record: dict[str, Any]) -> str:
    body = {k: v for k, v in record.items() if k != "checksum"}
    return hashlib.sha256(canonical_json(strict_json(body)).encode("utf-8")).hexdigest()


def sealed(record: dict[str, Any]) -> dict[str, Any]:
    """The record as stored: strict JSON data with its format and checksum."""
    body = strict_json({**{k: v for k, v in record.items() if k != "checksum"}})
    body["format"] = RECORD_FORMAT
    return {**body, "checksum": _checksum(body)}


def record_checks(record: Any, key: str) -> bool:
    """A stored record is whole: of this format, under its own key, with a status, a non-empty
    table of outputs if done (an error text if failed), and the checksum of its contents."""
    if not isinstance(record, dict) or record.get("format") != RECORD_FORMAT:
        return False
    if record.get("key") != key or record.get("checksum") != _checksum(record):
        return False
    if record.get("status") == "done":
        outputs = record.get("outputs")
        return isinstance(outputs, dict) and bool(outputs)
    return record.get("status") == "failed" and isinstance(record.get("error"), str)


class ScenarioStore:
    """Finished scenarios as ``<folder>/<key>.json`` records.

    Parameters
    ----------
    folder : str or Path
        Where the records live (created on the first write).

    A record is a dict with at least ``key`` and ``status`` (``"done"`` or ``"failed"``); a done
    record holds ``outputs``, a failed one ``error``.
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)

    def path(self, key: str) -> Path:
        """The record file of ``key``."""
        if (
            not isinstance(key, str)
            or len(key) != 64
            or not all(c in "0123456789abcdef" for c in key)
        ):
            raise ParameterError(f"key must be a SHA-256 hex digest, got {key!r}")
        return self.folder / f"{key}.json"

    def get(self, key: str) -> dict[str, Any] | None:
        """The record of ``key``, or None if there is none or it does not check
        (:func:`record_checks`)."""
        path = self.path(key)
        if not path.is_file():
            return None
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError):
            return None
        return record if record_checks(record, key) else None

    def put(self, record: dict[str, Any]) -> Path:
        """Store a record atomically under its ``key``, with its format and checksum."""
        if record.get("status") not in ("done", "failed"):
            raise ParameterError(f"record status must be 'done' or 'failed', got {record!r}")
        return write_json(self.path(record["key"]), sealed(record))

    def __contains__(self, key: str) -> bool:
        return self.get(key) is not None

    def keys(self) -> list[str]:
        """The keys of every stored record."""
        if not self.folder.is_dir():
            return []
        return sorted(p.stem for p in self.folder.glob("*.json") if len(p.stem) == 64)


class MemoryStore(ScenarioStore):
    """A store that lives in memory (a search without an output folder)."""

    def __init__(self) -> None:
        super().__init__(Path("."))
        self._records: dict[str, dict[str, Any]] = {}

    def get(self, key: str) -> dict[str, Any] | None:
        """The record of ``key``, or None."""
        return self._records.get(key)

    def put(self, record: dict[str, Any]) -> Path:
        """Keep a record under its ``key``."""
        self._records[record["key"]] = dict(record)
        return Path(".")

    def keys(self) -> list[str]:
        """The keys of every kept record."""
        return sorted(self._records)
