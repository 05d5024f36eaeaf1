"""Results as data: time histories, their extremes and envelopes, metadata; saved and loaded.

The one home of extremes: :func:`extreme_index` (the row of the largest magnitude, the largest or
the smallest value), :func:`signed_extreme`, :func:`maxima` (per column, with time),
:func:`envelopes` (along the span), :class:`Maximum` (of one named history).

A :class:`Result` holds named time histories on one time axis (SI units, names with their unit in
:attr:`Result.units`), the maxima of each (value with its sign, time, train position), envelopes
along the span, and metadata (package and Exudyn versions, input file hashes, solver settings).
It saves to a folder as ``result.npz`` (arrays), ``result.json`` (metadata, maxima, units) and
``histories.csv`` (for a spreadsheet), each written to a temporary file and renamed, and loads
back from ``result.npz`` + ``result.json``.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal, NamedTuple

import numpy as np

from .arguments import choice
from .errors import ParameterError
from .io import atomic_path, write_json, write_text

__all__ = [
    "EXTREME_KINDS",
    "Envelope",
    "Extremum",
    "Maximum",
    "Result",
    "compare_with_published",
    "envelopes",
    "extreme_index",
    "file_hash",
    "maxima",
    "maximum_of",
    "signed_extreme",
]

EXTREME_KINDS = ("absolute", "maximum", "minimum")
"""What an extreme is: the value of largest magnitude (with its sign), the largest, the smallest."""


def extreme_index(
    values: np.ndarray, kind: Literal["absolute", "maximum", "minimum"] = "absolute"
) -> np.ndarray:
    """Row of the extreme of ``values`` along the first axis, per column (the first one on ties).

    Parameters
    ----------
    values : numpy.ndarray
        (n, ...) values [any unit].
    kind : {"absolute", "maximum", "minimum"}
        The value of largest magnitude, or the largest, or the smallest.
    """
    choice("kind", kind, EXTREME_KINDS)
    values = np.asarray(values, dtype=float)
    if kind == "absolute":
        return np.argmax(np.abs(values), axis=0)
    if kind == "maximum":
        return np.argmax(values, axis=0)
    return np.argmin(values, axis=0)


def signed_extreme(values: Sequence[float] | np.ndarray) -> float:
    """The value of largest magnitude, with its sign (the first one on ties)."""
    array = np.asarray(values, dtype=float).ravel()
    if array.size == 0:
        raise ParameterError("values must not be empty")
    return float(array[int(extreme_index(array))])


def compare_with_published(model: float, published: float) -> dict[str, float | bool]:
    """How a model value compares with a published one: ``relative_difference`` of the magnitudes,
    (|model| - |published|) / |published| (positive: the model's is larger), and ``same_sign``.

    Magnitudes, because most of the compared results are negative (sagging moments, downward
    deflections, torsion): a signed difference would read "+3 %" for a moment 3 % smaller.
    """
    return {
        "relative_difference": (abs(model) - abs(published)) / abs(published),
        "same_sign": bool((model >= 0) == (published >= 0)),
    }


@dataclass(frozen=True, slots=True)
class Maximum:
    """The extreme of a history.

    Parameters
    ----------
    value : float
        The value of largest magnitude, with its sign [unit of the history].
    time : float
        When it occurs [s].
    train_position : float
        Where the train's head (first car's centre) is then [m, track coordinate].
    largest, smallest : float
        The largest and the smallest value of the history.
    """

    value: float
    time: float
    train_position: float
    largest: float
    smallest: float


def maximum_of(time: np.ndarray, values: np.ndarray, train_position: np.ndarray) -> Maximum:
    """The :class:`Maximum` of one history (NaN-free, same length as ``time``)."""
    values = np.asarray(values, dtype=float)
    if values.shape != np.shape(time):
        raise ParameterError(
            f"values must have the shape of time {np.shape(time)}, got {values.shape}"
        )
    index = int(extreme_index(values))
    return Maximum(
        value=float(values[index]),
        time=float(time[index]),
        train_position=float(train_position[index]),
        largest=float(values.max()),
        smallest=float(values.min()),
    )


class Extremum(NamedTuple):
    """The extreme value of a history and when it occurs.

    Parameters
    ----------
    value : numpy.ndarray
        The extreme value, with its sign [unit of the history].
    time : numpy.ndarray
        Time of the extreme [s].
    index : numpy.ndarray
        Row index of the extreme [-].
    """

    value: np.ndarray
    time: np.ndarray
    index: np.ndarray


class Envelope(NamedTuple):
    """Largest and smallest value over time of each section's history.

    Parameters
    ----------
    maximum : numpy.ndarray
        (n_sections,) [unit of the history].
    minimum : numpy.ndarray
        (n_sections,) [unit of the history].
    """

    maximum: np.ndarray
    minimum: np.ndarray


def maxima(
    time: np.ndarray,
    history: np.ndarray,
    kind: Literal["absolute", "maximum", "minimum"] = "absolute",
) -> Extremum:
    """Extreme of a history over time, per column.

    Parameters
    ----------
    time : numpy.ndarray
        (n_t,) [s].
    history : numpy.ndarray
        (n_t,) or (n_t, ...) values [any unit].
    kind : {"absolute", "maximum", "minimum"}
        ``"absolute"``: the value of largest magnitude, with its sign; or the largest or the
        smallest value.

    Returns
    -------
    Extremum
        value, time and row index, each of shape ``history.shape[1:]``.
    """
    times = np.asarray(time, dtype=float)
    values = np.asarray(history, dtype=float)
    if times.ndim != 1 or values.ndim < 1 or values.shape[0] != times.size or times.size == 0:
        raise ParameterError(
            f"history must have shape (n_t = {times.size}, ...) matching time, got {values.shape}"
        )
    index = extreme_index(values, kind)
    value = np.take_along_axis(values, np.expand_dims(index, 0), axis=0)[0]
    return Extremum(value=value, time=times[index], index=index)


def envelopes(history: np.ndarray) -> Envelope:
    """Largest and smallest value over time of each section (column) of ``history``.

    Parameters
    ----------
    history : numpy.ndarray
        (n_t, n_sections) values [any unit], e.g. one entry of :func:`section_forces`.

    Returns
    -------
    Envelope
        maximum and minimum, each (n_sections,).
    """
    values = np.asarray(history, dtype=float)
    if values.ndim != 2 or values.shape[0] == 0:
        raise ParameterError(f"history must have shape (n_t, n_sections), got {values.shape}")
    return Envelope(maximum=values.max(axis=0), minimum=values.min(axis=0))


def file_hash(path: str | Path) -> str:
    """SHA-256 of a file's bytes (for result metadata)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@dataclass(frozen=True)
class Result:
    """Named time histories on one time axis, with maxima, envelopes and metadata.

    Parameters
    ----------
    time : numpy.ndarray
        (n_t,) [s].
    train_position : numpy.ndarray
        (n_t,) track position of the first car's centre [m].
    histories : dict of str to numpy.ndarray
        (n_t,) each, SI units.
    units : dict of str to str
        Unit of each history.
    envelopes : dict of str to numpy.ndarray
        Along-span envelopes: ``"x"`` [m] and, per quantity, ``"<name> max"`` / ``"<name> min"``.
    metadata : dict
        Plain JSON-serialisable data.
    """

    time: np.ndarray
    train_position: np.ndarray
    histories: dict[str, np.ndarray]
    units: dict[str, str]
    envelopes: dict[str, np.ndarray] = field(default_factory=dict)
    metadata: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        n = np.shape(self.time)
        if np.shape(self.train_position) != n:
            raise ParameterError(f"train_position must have the shape of time {n}")
        for name, values in self.histories.items():
            if np.shape(values) != n:
                raise ParameterError(
                    f"history {name!r} must have the shape of time {n}, got {np.shape(values)}"
                )
            if name not in self.units:
                raise ParameterError(f"history {name!r} has no unit")

    def maxima(self) -> dict[str, Maximum]:
        """The :class:`Maximum` of every history."""
        return {
            name: maximum_of(self.time, values, self.train_position)
            for name, values in self.histories.items()
        }

    def maximum(self, name: str) -> Maximum:
        """The :class:`Maximum` of one history."""
        if name not in self.histories:
            raise ParameterError(f"no history named {name!r}; known: {', '.join(self.histories)}")
        return maximum_of(self.time, self.histories[name], self.train_position)

    def summary(self) -> dict[str, Any]:
        """Maxima and metadata as plain data (what ``result.json`` holds)."""
        return {
            "metadata": self.metadata,
            "units": self.units,
            "maxima": {
                name: {"unit": self.units[name], **asdict(m)} for name, m in self.maxima().items()
            },
        }

    def csv_text(self) -> str:
        """The histories as CSV: a header with units, one row per time."""
        buffer = io.StringIO()
        writer = csv.writer(buffer)
        names = list(self.histories)
        writer.writerow(
            ["time [s]", "train position [m]"] + [f"{n} [{self.units[n]}]" for n in names]
        )
        columns = [self.time, self.train_position] + [self.histories[n] for n in names]
        # the rows as csv.writer writes them (its "\r\n" ends; plain numbers are not quoted),
        # one format string a row: a third of the time of a writer call per row
        row = ",".join(["%.9g"] * len(columns))
        for values in np.column_stack(columns).tolist():
            buffer.write(row % tuple(values))
            buffer.write(writer.dialect.lineterminator)
        return buffer.getvalue()

    def save(self, folder: str | Path, *, csv_file: bool = True) -> Path:
        """Write ``result.npz``, ``result.json`` (and ``histories.csv``) into ``folder``."""
        folder = Path(folder)
        arrays = {"time": self.time, "train_position": self.train_position}
        arrays.update({f"history/{n}": v for n, v in self.histories.items()})
        arrays.update({f"envelope/{n}": v for n, v in self.envelopes.items()})
        with atomic_path(folder / "result.npz") as temporary:
            np.savez_compressed(temporary, **arrays)
        write_json(folder / "result.json", self.summary())
        if csv_file:
            write_text(folder / "histories.csv", self.csv_text())
        return folder

    @classmethod
    def load(cls, folder: str | Path) -> Result:
        """Read a result written by :meth:`save`."""
        folder = Path(folder)
        for name in ("result.npz", "result.json"):
            if not (folder / name).is_file():
                raise ParameterError(f"{folder}: no {name} (not a saved result)")
        summary = json.loads((folder / "result.json").read_text())
        with np.load(folder / "result.npz") as data:
            histories = {
                k.split("/", 1)[1]: data[k] for k in data.files if k.startswith("history/")
            }
            envelopes = {
                k.split("/", 1)[1]: data[k] for k in data.files if k.startswith("envelope/")
            }
            return cls(
                time=data["time"],
                train_position=data["train_position"],
                histories=histories,
                units=summary["units"],
                envelopes=envelopes,
                metadata=summary["metadata"],
            )
