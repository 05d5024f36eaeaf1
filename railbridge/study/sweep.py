"""Sweeps: many scenarios from one base, run in parallel, stored as they finish, one table.

Orchestration only. For each point of a :class:`~railbridge.study.spec.StudySpec` the scenario is
built (:func:`~railbridge.study.spec.apply`; an invalid value fails that point only), keyed by the
hash of its inputs (:func:`~railbridge.study.store.scenario_key`) and, unless its record is
stored already, run by :func:`evaluate` on a local process pool or a Dask cluster
(:mod:`railbridge.study.executors`). Each record is stored the moment it arrives, so an
interrupted sweep started again computes only what is missing. The table holds, per scenario:

- its inputs;
- the maxima of every result history (largest and smallest too for the paper's Table 4
  quantities);
- the dynamic amplifications (:func:`amplification_columns`);
- the dominant frequency and amplitude of the five condensed interaction forces of the first car,
  with the nearest car and bridge modes;
- the undulations' excitation frequencies V / lambda = V n / (2 l).
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import math
import time as clock
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..assessment.resonance import interaction_frequencies
from ..budget import check_budget
from ..errors import ParameterError, RailbridgeWarning
from ..io import atomic_path, write_json, write_text
from ..quantities import TABLE4, units_of
from ..scenario import Scenario
from ..version import __version__
from .executors import open_pool
from .progress import Progress, ProgressBar
from .spec import (
    ALIASES,
    FORCE_UNITS,
    INTERACTION_FORCES,
    INTERACTION_SUFFIXES,
    PHASE_SHIFT_PATH,
    StudySpec,
    apply,
    as_spec,
    parse_path,
)
from .store import ScenarioStore, scenario_key

__all__ = [
    "SweepTable",
    "amplification_columns",
    "evaluate",
    "evaluate_scenarios",
    "scenario_outputs",
    "sweep",
]

TABLE_NAME = "sweep"
"""Stem of the table files: ``sweep.csv``, ``sweep.npz``, ``sweep.json``."""
ROW_FIELDS = ("index", "status", "error", "key")
"""The columns every row starts with."""

Record = dict[str, Any]


# --------------------------------------------------------------------------------------------
# One scenario (runs in a worker)
# --------------------------------------------------------------------------------------------


def amplification_columns(scenario_run: Any) -> dict[str, float]:
    """Dynamic amplification of the run's Table 4 quantities, as
    ``{"<quantity> amplification": DAF}`` (the run's assessment: the self weight kept out of the
    ratio; NaN where the static train response is zero).

    Parameters
    ----------
    scenario_run : ScenarioRun
        The scenario's run.

    Returns
    -------
    dict
        None where the amplification is undefined (so that tables compare equal and JSON holds).
    """
    return {
        f"{name} amplification": None if math.isnan(value) else value
        for name, value in scenario_run.assessment.amplification.items()
    }


def scenario_outputs(scenario_run: Any) -> tuple[dict[str, Any], dict[str, str]]:
    """The table columns of one finished scenario run, and their units.

    Parameters
    ----------
    scenario_run : ScenarioRun
        From :func:`railbridge.analysis.run_scenario`.

    Returns
    -------
    tuple of dict
        (column name to value, column name to unit).
    """
    result = scenario_run.result
    scenario: Scenario = scenario_run.scenario
    values: dict[str, Any] = {}
    units: dict[str, str] = {}
    table4 = units_of(TABLE4)
    for name, maximum in result.maxima().items():
        unit = result.units[name]
        values[f"{name} max"] = maximum.value
        units[f"{name} max"] = unit
        if name in table4:
            for part in ("largest", "smallest"):
                values[f"{name} {part}"] = getattr(maximum, part)
                units[f"{name} {part}"] = unit
    for name, value in amplification_columns(scenario_run).items():
        values[name] = value
        units[name] = "-"
    for name, value in (
        ("carbody vertical acceleration max", scenario_run.carbody_acceleration),
        ("deck vertical acceleration max", scenario_run.passage.deck_acceleration.peak),
    ):
        values[name] = None if value is None else float(value)
        units[name] = "m/s^2"
    speed = scenario.conditions.speed
    for number, undulation in enumerate(scenario.irregularities.undulations, start=1):
        values[f"undulation[{number}] frequency"] = speed / undulation.wavelength
        units[f"undulation[{number}] frequency"] = "Hz"
    bridge_modes = scenario_run.bridge_modes
    rows = interaction_frequencies(
        scenario_run.train_run.runs[0],
        scenario_run.vehicle_modes,
        [float(f) for f in bridge_modes.frequencies],
        list(bridge_modes.names),
    )
    for row in rows:
        force = row["force"]
        if force not in INTERACTION_FORCES:
            continue
        car, bridge = row["nearest_car_mode"], row["nearest_bridge_mode"]
        for suffix, value, unit in zip(
            INTERACTION_SUFFIXES,
            (
                row["dominant_hz"],
                row["amplitude"],
                car["label"],
                car["frequency_hz"],
                bridge["label"],
                bridge["frequency_hz"],
            ),
            ("Hz", FORCE_UNITS[force], "", "Hz", "", "Hz"),
            strict=True,
        ):
            values[f"{force} {suffix}"] = value
            units[f"{force} {suffix}"] = unit
    return values, units


def evaluate(task: Mapping[str, Any]) -> Record:
    """Run one scenario and return its record (the function the executors run).

    Parameters
    ----------
    task : mapping
        ``{"key": str, "scenario": Scenario}``.

    Returns
    -------
    dict
        ``{"key", "status": "done", "outputs", "units", "wall_time_s", "railbridge"}``, or with
        ``"status": "failed"`` and ``"error"`` (the exception's type and message) if the scenario
        raised: a failure is data, it does not stop the sweep.
    """
    from ..analysis import run_scenario  # in the worker: the chain imports Exudyn

    started = clock.perf_counter()
    record: Record = {"key": task["key"], "railbridge": __version__}
    try:
        run = run_scenario(task["scenario"], envelopes=False)  # no column needs them
        outputs, units = scenario_outputs(run)
    except Exception as error:  # a failed scenario is recorded, with its message
        record.update(status="failed", error=f"{type(error).__name__}: {error}")
    else:
        record.update(status="done", outputs=outputs, units=units)
    record["wall_time_s"] = clock.perf_counter() - started
    return record


# --------------------------------------------------------------------------------------------
# Many scenarios
# --------------------------------------------------------------------------------------------


def evaluate_scenarios(
    scenarios: Sequence[Scenario | BaseException],
    *,
    cache: ScenarioStore,
    processes: int | None = None,
    scheduler: Any = None,
    progress: bool | Progress = True,
    on_result: Callable[[Record], None] | None = None,
    label: str = "scenarios",
    pool: Any = None,
) -> list[Record]:
    """Records of many scenarios: stored ones read, the others computed in parallel and stored.

    Parameters
    ----------
    scenarios : sequence of Scenario or exception
        The scenarios; an exception stands for one that could not be built (an invalid value)
        and becomes a failed record with its message.
    cache : ScenarioStore
        Where records are read and stored.
    processes : int, optional
        Local processes [-]; all cores when None.
    scheduler : str or distributed.Client, optional
        Run on this Dask cluster instead.
    progress : bool or callable
        A progress line on stderr (True), none (False), or each line given to a callable.
    on_result : callable, optional
        Called with each record once it is stored (a raise there stops the evaluation; what is
        stored stays).
    label : str
        The progress line's label.
    pool : Pool, optional
        An open pool (from :func:`~railbridge.study.executors.open_pool`) to use instead of
        opening one (``processes`` and ``scheduler`` are then ignored).

    Returns
    -------
    list of dict
        One record per scenario, in order; each has ``key`` ("" for an unbuilt one), ``status``
        (``"done"``/``"failed"``), ``computed`` (whether it was run now) and, if done,
        ``outputs`` and ``units``, else ``error``.
    """
    records: list[Record | None] = [None] * len(scenarios)
    bar = ProgressBar(len(scenarios), label, progress)

    def finish(index: int, record: Record, computed: bool) -> None:
        records[index] = {**record, "computed": computed}
        bar.update(computed=computed, failed=record["status"] != "done", unbuilt=not record["key"])

    todo, tasks = _to_compute(scenarios, cache, finish)
    try:
        if tasks and pool is None:
            with open_pool(processes, scheduler) as opened:
                _run_tasks(opened, tasks, todo, cache, finish, on_result)
        elif tasks:
            _run_tasks(pool, tasks, todo, cache, finish, on_result)
    finally:
        bar.close()
    return [r for r in records if r is not None]


def _to_compute(
    scenarios: Sequence[Scenario | BaseException],
    cache: ScenarioStore,
    finish: Callable[[int, Record, bool], None],
) -> tuple[dict[str, list[int]], dict[str, Scenario]]:
    """Sort the scenarios: ``finish`` each unbuilt one (a failed record) and each stored one; the
    others by key, once each: the indices of the scenarios that have it, and the scenario."""
    todo: dict[str, list[int]] = {}
    tasks: dict[str, Scenario] = {}
    for index, scenario in enumerate(scenarios):
        if isinstance(scenario, BaseException):
            finish(index, {"key": "", "status": "failed", "error": _message(scenario)}, False)
            continue
        key = scenario_key(scenario)
        if key in todo:
            todo[key].append(index)
            continue
        stored = cache.get(key)
        if stored is not None:
            finish(index, stored, False)
            continue
        todo[key] = [index]
        tasks[key] = scenario
    return todo, tasks


def _run_tasks(
    pool: Any,
    tasks: Mapping[str, Scenario],
    todo: Mapping[str, list[int]],
    cache: ScenarioStore,
    finish: Callable[[int, Record, bool], None],
    on_result: Callable[[Record], None] | None,
) -> None:
    """Submit the tasks to an open pool; store and hand on each record as it arrives."""
    handles = {
        pool.submit(evaluate, {"key": key, "scenario": scenario}, key): key
        for key, scenario in tasks.items()
    }
    try:
        for handle, record, error in pool.completed(list(handles)):
            key = handles[handle]
            if error is not None:  # the worker itself failed: recorded, not stored
                record = {
                    "key": key,
                    "status": "failed",
                    "error": f"worker failed: {_message(error)}",
                }
            else:
                cache.put(record)
            for index in todo[key]:
                finish(index, record, index == todo[key][0])
            if on_result is not None:
                on_result(record)
    except BaseException:
        pool.cancel(list(handles))
        raise


def _message(error: BaseException) -> str:
    return f"{type(error).__name__}: {error}"


# --------------------------------------------------------------------------------------------
# The table
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class SweepTable:
    """One row per scenario of a sweep: its inputs and its results.

    Parameters
    ----------
    parameters : tuple of str
        The parameter paths varied (input columns).
    columns : tuple of str
        The result columns (see :func:`scenario_outputs`).
    units : dict of str to str
        Unit of every input and result column ("" for text).
    rows : tuple of dict
        Per scenario: ``index``, ``status`` ("done"/"failed"), ``error`` ("" when done), ``key``
        (the scenario's hash), its inputs and its results (missing for a failed one).
    metadata : dict
        The study, the package version, the base scenario.
    computed, cached : int
        How many scenarios this call ran, and how many it read from the store (not compared).
    """

    parameters: tuple[str, ...]
    columns: tuple[str, ...]
    units: dict[str, str]
    rows: tuple[dict[str, Any], ...]
    metadata: dict[str, Any] = field(default_factory=dict, compare=False)
    computed: int = field(default=0, compare=False)
    cached: int = field(default=0, compare=False)

    def __len__(self) -> int:
        return len(self.rows)

    @property
    def header(self) -> tuple[str, ...]:
        """Every column, in order."""
        return ROW_FIELDS + self.parameters + self.columns

    @property
    def failed(self) -> tuple[dict[str, Any], ...]:
        """The rows of the scenarios that failed."""
        return tuple(r for r in self.rows if r["status"] != "done")

    def column(self, name: str) -> np.ndarray:
        """One column as an array: floats (NaN where missing) or, for text, strings."""
        if name not in self.header:
            raise ParameterError(f"no column {name!r}; columns: {', '.join(self.header)}")
        values = [row.get(name) for row in self.rows]
        present = [v for v in values if v is not None]
        if all(isinstance(v, int | float) and not isinstance(v, bool) for v in present):
            return np.array([math.nan if v is None else float(v) for v in values])
        return np.array(["" if v is None else str(v) for v in values])

    def csv_text(self) -> str:
        """The table as CSV, the header with units in brackets."""
        buffer = io.StringIO()
        writer = csv.writer(buffer)
        writer.writerow([f"{n} [{self.units[n]}]" if self.units.get(n) else n for n in self.header])
        for row in self.rows:
            writer.writerow([_cell(row.get(n)) for n in self.header])
        return buffer.getvalue()

    def to_dataframe(self) -> Any:
        """The table as a pandas ``DataFrame``: one row per scenario, the columns of
        :attr:`header`, the units in ``frame.attrs["units"]`` (needs pandas:
        ``pip install 'railbridge[pandas]'``)."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - the extra is installed for the tests
            raise ImportError(
                "SweepTable.to_dataframe needs pandas: pip install 'railbridge[pandas]'"
            ) from error
        frame = pandas.DataFrame(
            [[row.get(name) for name in self.header] for row in self.rows],
            columns=list(self.header),
        )
        frame.attrs["units"] = {name: self.units.get(name, "") for name in self.header}
        return frame

    def as_data(self) -> dict[str, Any]:
        """The table as plain data (what ``sweep.json`` holds)."""
        return {
            "metadata": self.metadata,
            "parameters": list(self.parameters),
            "columns": list(self.columns),
            "units": self.units,
            "rows": [dict(r) for r in self.rows],
        }

    def save(self, folder: str | Path) -> dict[str, Path]:
        """Write ``sweep.csv``, ``sweep.npz`` and ``sweep.json`` into ``folder``, atomically."""
        folder = Path(folder)
        paths = {
            "csv": write_text(folder / f"{TABLE_NAME}.csv", self.csv_text()),
            "json": write_json(folder / f"{TABLE_NAME}.json", self.as_data()),
        }
        arrays = {name: self.column(name) for name in self.header}
        with atomic_path(folder / f"{TABLE_NAME}.npz") as temporary:
            np.savez_compressed(temporary, **arrays)
        paths["npz"] = folder / f"{TABLE_NAME}.npz"
        return paths

    @classmethod
    def load(cls, folder: str | Path) -> SweepTable:
        """Read a table written by :meth:`save` (from its JSON file)."""
        path = Path(folder) / f"{TABLE_NAME}.json"
        if not path.is_file():
            raise ParameterError(f"{folder}: no {TABLE_NAME}.json (not a saved sweep)")
        data = json.loads(path.read_text(encoding="utf-8"))
        return cls(
            parameters=tuple(data["parameters"]),
            columns=tuple(data["columns"]),
            units=data["units"],
            rows=tuple(data["rows"]),
            metadata=data["metadata"],
        )


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _input_unit(spec: StudySpec, path: str) -> str:
    """The unit of a parameter path, from its leaf field (``""`` if it has none)."""
    if path == PHASE_SHIFT_PATH:
        return "rad"
    steps = parse_path(path)
    obj: Any = spec.fixed_base()
    unit = ""
    for kind, argument in steps:
        if kind == "field":
            name = ALIASES.get(argument, argument)
            for f in dataclasses.fields(obj):
                if f.name == name:
                    unit = f.metadata.get("unit", "")
            obj = getattr(obj, name)
        elif kind == "index":
            obj = obj[argument - 1]
        else:
            obj = obj[0]
    return "" if unit == "-" else unit


def table_from_records(
    spec: StudySpec, points: Sequence[Mapping[str, Any]], records: Sequence[Record]
) -> SweepTable:
    """The :class:`SweepTable` of a sweep's points and their records (in the same order)."""
    parameters = tuple(dict.fromkeys(p for point in points for p in point)) or spec.parameters
    units = {p: _input_unit(spec, p) for p in parameters}
    columns: list[str] = []
    rows = []
    for index, (point, record) in enumerate(zip(points, records, strict=True)):
        row: dict[str, Any] = {
            "index": index,
            "status": record["status"],
            "error": record.get("error", ""),
            "key": record["key"],
        }
        row.update({p: _plain_input(point.get(p)) for p in parameters})
        outputs = record.get("outputs", {})
        for name in outputs:
            if name not in columns:
                columns.append(name)
        units.update(record.get("units", {}))
        row.update(outputs)
        rows.append(row)
    return SweepTable(
        parameters=parameters,
        columns=tuple(columns),
        units={n: units.get(n, "") for n in (*ROW_FIELDS, *parameters, *columns)},
        rows=tuple(rows),
        metadata={
            "railbridge": __version__,
            "study": spec.describe(),
            "base_scenario": spec.base.describe(),
        },
        computed=sum(bool(r.get("computed")) for r in records),
        cached=sum(not r.get("computed") and bool(r["key"]) for r in records),
    )


def _plain_input(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, tuple):
        return list(value)
    return value


def build_scenarios(
    spec: StudySpec, points: Sequence[Mapping[str, Any]]
) -> list[Scenario | ParameterError]:
    """The scenario of each point, or the :class:`ParameterError` that building it, or its cost
    (:func:`railbridge.budget.check_budget`), raised; the large points' warnings are given once,
    with their number."""
    base = spec.fixed_base()
    scenarios: list[Scenario | ParameterError] = []
    with warnings.catch_warnings(record=True) as large:
        warnings.simplefilter("always", RailbridgeWarning)
        for index, point in enumerate(points, start=1):
            try:
                scenario = apply(base, point)
                check_budget(scenario, where=f"point {index} of {len(points)}")
            except ParameterError as error:
                scenarios.append(error)
            else:
                scenarios.append(scenario)
    if large:
        more = f" (and {len(large) - 1} more warnings)" if len(large) > 1 else ""
        warnings.warn(f"{large[0].message}{more}", large[0].category, stacklevel=2)
    return scenarios


def sweep(
    spec_or_path: StudySpec | str | Path,
    *,
    output: str | Path,
    processes: int | None = None,
    scheduler: Any = None,
    progress: bool | Progress = True,
    on_result: Callable[[Record], None] | None = None,
    cache: str | Path | None = None,
) -> SweepTable:
    """Run every scenario of a study and write its table.

    Parameters
    ----------
    spec_or_path : StudySpec, str or Path
        The study (see :mod:`railbridge.study.spec`), or its file or catalogue name.
    output : str or Path
        Folder of the table (``sweep.csv``, ``sweep.npz``, ``sweep.json``) and, by default, of
        the store of finished scenarios (``scenarios/``).
    processes : int, optional
        Local processes [-]; all cores (``os.cpu_count()``) when None.
    scheduler : str or distributed.Client, optional
        Run on this Dask cluster instead (needs ``railbridge[distributed]``).
    progress : bool or callable
        A progress line on stderr (done/total and the time left), none, or a callable.
    on_result : callable, optional
        Called with each new record once it is stored.
    cache : str or Path, optional
        Folder of the store of finished scenarios, to share one between studies.

    Returns
    -------
    SweepTable
        Also written, atomically, into ``output``.
    """
    spec = as_spec(spec_or_path)
    output = Path(output)
    store = ScenarioStore(Path(cache) if cache is not None else output / "scenarios")
    points = spec.points()
    records = evaluate_scenarios(
        build_scenarios(spec, points),
        cache=store,
        processes=processes,
        scheduler=scheduler,
        progress=progress,
        on_result=on_result,
        label=f"sweep {spec.meta.name}",
    )
    table = table_from_records(spec, points, records)
    table.save(output)
    return table
