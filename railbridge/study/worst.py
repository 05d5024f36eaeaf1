"""The worst case: a bounded global search for the largest measure of a chosen result.

:func:`worst_case` maximises, over the ``[worst.bounds]`` of a study, a measure of a result (the
magnitude of the maximum of the vertical bending moment at mid-span, its dynamic amplification,
or any numeric column of the sweep table) with :func:`scipy.optimize.differential_evolution`
(seeded, so that a search repeats). Each generation's scenarios run in parallel on the study's
pool and are stored as they finish (:mod:`railbridge.study.sweep`), so a repeated or resumed
search recomputes nothing. The engine is generic: ``objective`` may be any function of a
:class:`~railbridge.scenario.Scenario`, in which case no scenario is run during the search.

The optimum is explained by the interaction force behind the result: the bounce force for a
vertical quantity, the sway force for a lateral one, the roll moment for torsion. Its dominant
frequency is set beside the car's and the bridge's nearest modes, and the undulations' excitation
frequency f = V n / (2 l). The optimum's scenario is written as a scenario file, with whichever of
its models differ from the base's, in a ``models/``-like folder, so that ``railbridge run`` reruns
it.
"""

from __future__ import annotations

import dataclasses
import inspect
import json
import math
import sys
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis import deck_modes
from ..arguments import suggest
from ..assessment.resonance import passage_resonance
from ..bridge.parameters import unused_across_tables
from ..errors import ParameterError, RailbridgeError, SimulationError
from ..io import write_json, write_text
from ..parameters import catalogue
from ..parameters.catalogue import resolve_reference
from ..parameters.schema import Meta, unused_keys
from ..scenario import OPTIONAL_TABLES, Scenario, load_scenario, unused_options
from ..vehicles.train import Train
from .executors import open_pool
from .progress import Progress, progress_sink
from .spec import ALIASES, StudySpec, WorstSpec, apply, as_spec, objective_column
from .store import MemoryStore, ScenarioStore, scenario_key
from .sweep import evaluate, evaluate_scenarios

__all__ = ["WorstCase", "objective_column", "worst_case", "write_scenario"]

FORCE_OF_QUANTITY = (
    ("torsion", "roll moment"),
    ("horizontal", "sway force"),
    ("lateral", "sway force"),
    ("Y reaction", "sway force"),
    ("vertical", "bounce force"),
    ("Z reaction", "bounce force"),
)
"""The interaction force that drives a result, by a word of its name (first match wins)."""
DEFAULT_FORCE = "bounce force"
FAILED_VALUE = math.inf
"""What the minimiser sees for a scenario that failed (it is never the optimum)."""
WORST_FILE = "worst.json"
"""The search's summary, in the output folder."""

Objective = Callable[[Scenario], float]


def _force(worst: WorstSpec) -> str:
    if worst.force is not None:
        return worst.force
    for word, force in FORCE_OF_QUANTITY:
        if word in worst.quantity:
            return force
    return DEFAULT_FORCE


@dataclass(frozen=True)
class WorstCase:
    """The result of a worst-case search.

    Parameters
    ----------
    parameters : dict of str to float
        The optimum, parameter path to value [the parameter's unit].
    value : float
        The measure there (the largest found) [the column's unit].
    column : str
        What was maximised (the column name, or ``"objective"`` for an injected function).
    evaluations : int
        How many distinct scenarios the search evaluated [-].
    scenario : Scenario
        The optimum's scenario.
    scenario_file : Path or None
        Its scenario file (``railbridge run`` reruns it), when an output folder was given.
    outputs : dict
        The optimum's sweep-table columns (the scenario run), when it was run.
    explanation : dict
        The interaction force, its dominant frequency, the nearest car and bridge modes, the
        excitation frequencies.
    seed : int
    message : str
        The optimiser's message.
    """

    parameters: dict[str, float]
    value: float
    column: str
    evaluations: int
    scenario: Scenario = field(repr=False)
    scenario_file: Path | None
    outputs: dict[str, Any] = field(repr=False)
    explanation: dict[str, Any]
    seed: int
    message: str

    def summary(self) -> dict[str, Any]:
        """Plain data (what ``worst.json`` holds)."""
        return {
            "parameters": self.parameters,
            "value": self.value,
            "column": self.column,
            "evaluations": self.evaluations,
            "scenario_file": None if self.scenario_file is None else str(self.scenario_file),
            "explanation": self.explanation,
            "seed": self.seed,
            "message": self.message,
            "outputs": self.outputs,
        }

    def describe(self) -> str:
        """One paragraph: the optimum and why."""
        where = ", ".join(f"{p} = {v:.6g}" for p, v in self.parameters.items())
        text = f"worst {self.column} = {self.value:.6g} at {where}"
        e = self.explanation
        if e:
            text += (
                f"; the {e['force']} has its dominant frequency at {e['dominant_frequency_hz']:.4g}"
                f" Hz, beside the car's mode {e['car_mode']!r} ({e['car_mode_frequency_hz']:.4g}"
                f" Hz) and the bridge's mode {e['bridge_mode']!r}"
                f" ({e['bridge_mode_frequency_hz']:.4g} Hz)"
            )
            if e.get("excitation_frequencies_hz"):
                frequencies = ", ".join(f"{f:.4g}" for f in e["excitation_frequencies_hz"])
                text += f"; excitation f = V n / (2 l) = {frequencies} Hz"
            passage = e.get("car_passage")
            if passage:
                text += (
                    f"; the cars pass at V / d = {passage['passage_frequency_hz']:.4g} Hz, whose "
                    f"harmonic {passage['harmonic']} ({passage['harmonic_frequency_hz']:.4g} Hz) "
                    f"is {100 * passage['relative_distance']:+.1f} % from the bridge's mode "
                    f"{passage['label']!r} ({passage['mode_frequency_hz']:.4g} Hz)"
                )
        return text


def _explanation(outputs: dict[str, Any], force: str, scenario: Scenario) -> dict[str, Any]:
    if f"{force} dominant frequency" not in outputs:
        return {}
    modes = deck_modes(scenario.bridge)
    passage = passage_resonance(
        scenario.conditions.speed, scenario.train.vehicle.length, modes.frequencies, modes.names
    )
    return {
        "car_passage": passage,
        "force": force,
        "dominant_frequency_hz": outputs[f"{force} dominant frequency"],
        "amplitude": outputs[f"{force} amplitude"],
        "car_mode": outputs[f"{force} nearest car mode"],
        "car_mode_frequency_hz": outputs[f"{force} nearest car mode frequency"],
        "bridge_mode": outputs[f"{force} nearest bridge mode"],
        "bridge_mode_frequency_hz": outputs[f"{force} nearest bridge mode frequency"],
        "excitation_frequencies_hz": sorted(
            {v for k, v in outputs.items() if k.startswith("undulation[") and v is not None}
        ),
    }


def _differential_evolution_seed(seed: int) -> dict[str, Any]:
    """The seed keyword of this SciPy's differential_evolution (``rng`` since 1.15)."""
    from scipy.optimize import differential_evolution

    if "rng" in inspect.signature(differential_evolution).parameters:
        return {"rng": seed}
    return {"seed": seed}  # pragma: no cover - SciPy < 1.15


class _Search:
    """One differential-evolution search: its points, their measures, its progress lines.

    ``values`` maps each evaluated point (a tuple of the parameters' values) to what the
    minimiser sees: minus the measure, or :data:`FAILED_VALUE` for a failed scenario.
    """

    def __init__(
        self,
        study: StudySpec,
        objective: Objective | None,
        store: ScenarioStore,
        progress: bool | Progress,
    ) -> None:
        assert study.worst is not None
        self.study = study
        self.worst: WorstSpec = study.worst
        self.paths = tuple(self.worst.bounds)
        self.base = study.fixed_base()
        self.objective = objective
        self.store = store
        self.column = objective_column(self.worst) if objective is None else "objective"
        self.shown, self.sink = progress_sink(progress)
        self.values: dict[tuple[float, ...], float] = {}
        self.generation = 0

    def point_of(self, x: Sequence[float]) -> dict[str, float]:
        """The parameters of a point, by path."""
        return {p: float(v) for p, v in zip(self.paths, x, strict=True)}

    def scenario_of(self, x: Sequence[float]) -> Scenario | ParameterError:
        """The scenario of a point, or the error building it raised."""
        try:
            return apply(self.base, self.point_of(x))
        except ParameterError as error:
            return error

    def measure(self, record: dict[str, Any]) -> float:
        """Minus the measure of a record (:data:`FAILED_VALUE` when it failed or is not finite)."""
        if record["status"] != "done":
            return FAILED_VALUE
        outputs = record["outputs"]
        if self.column not in outputs:
            raise ParameterError(
                f"[worst] quantity {self.worst.quantity!r} ({self.worst.measure}): no column "
                f"{self.column!r}{suggest(self.column, outputs)}"
            )
        value = outputs[self.column]
        if value is None or not math.isfinite(float(value)):
            return FAILED_VALUE
        return -abs(float(value))

    def evaluate(self, population: list[tuple[float, ...]], pool: Any) -> None:
        """Evaluate the points not evaluated yet (in parallel on the pool)."""
        missing = [x for x in dict.fromkeys(population) if x not in self.values]
        if not missing:
            return
        if self.objective is not None:
            for x in missing:
                scenario = self.scenario_of(x)
                self.values[x] = (
                    FAILED_VALUE
                    if isinstance(scenario, ParameterError)
                    else -float(self.objective(scenario))
                )
            return
        records = evaluate_scenarios(
            [self.scenario_of(x) for x in missing], cache=self.store, progress=False, pool=pool
        )
        for x, record in zip(missing, records, strict=True):
            self.values[x] = self.measure(record)

    def report(self) -> None:
        """One progress line per generation."""
        if not self.shown:
            return
        self.generation += 1
        finite = {x: v for x, v in self.values.items() if math.isfinite(v)}
        best = min(finite, key=finite.__getitem__) if finite else None
        where = ", ".join(f"{p} = {v:.6g}" for p, v in self.point_of(best).items()) if best else "-"
        value = -finite[best] if best else math.nan
        line = (
            f"worst {self.study.meta.name}: generation {self.generation}, {len(self.values)} "
            f"scenarios, best {self.column} = {value:.6g} at {where}"
        )
        if self.sink is not None:
            self.sink(line)
        else:
            print(line, file=sys.stderr, flush=True)

    def run(self, pool: Any) -> Any:
        """The optimiser's result."""

        def negative(x: np.ndarray) -> float:
            key = tuple(float(v) for v in x)
            self.evaluate([key], pool)
            return self.values[key]

        def batch_map(function: Callable[[np.ndarray], float], population: Any) -> list[float]:
            members = [np.asarray(x, dtype=float) for x in population]
            self.evaluate([tuple(float(v) for v in x) for x in members], pool)
            self.report()
            return [function(x) for x in members]

        worst = self.worst
        return _search(
            negative,
            [worst.bounds[p] for p in self.paths],
            maxiter=worst.maxiter,
            popsize=worst.popsize,
            tol=worst.tolerance,
            polish=worst.polish,
            updating="deferred",
            workers=batch_map,
            **_differential_evolution_seed(worst.seed),
        )


def _optimum_outputs(store: ScenarioStore, scenario: Scenario) -> dict[str, Any]:
    """The optimum's sweep-table columns, from the store or run now."""
    key = scenario_key(scenario)
    record = store.get(key)
    if record is None:
        record = evaluate({"key": key, "scenario": scenario})
        if record["status"] == "done":
            store.put(record)
    if record["status"] != "done":
        raise SimulationError(f"the optimum's scenario failed: {record.get('error')}")
    return record["outputs"]


def worst_case(
    spec: StudySpec | str | Path,
    *,
    objective: Objective | None = None,
    output: str | Path | None = None,
    processes: int | None = None,
    scheduler: Any = None,
    progress: bool | Progress = True,
    cache: str | Path | None = None,
    explain: bool = True,
) -> WorstCase:
    """Search the study's ``[worst]`` bounds for the largest measure of its quantity.

    Parameters
    ----------
    spec : StudySpec, str or Path
        A study with a ``[worst]`` table (see :mod:`railbridge.study.spec`).
    objective : callable, optional
        ``objective(scenario) -> float``, the value to maximise; by default the study's measure
        of its quantity from a full scenario run.
    output : str or Path, optional
        Folder for ``worst.json``, the optimum's scenario files and (by default) the store of
        finished scenarios; nothing is written when None (the store then lives in memory only
        if ``cache`` is None too).
    processes : int, optional
        Local processes for the scenario runs [-]; all cores when None.
    scheduler : str or distributed.Client, optional
        Run the scenarios on this Dask cluster instead.
    progress : bool or callable
        One line per generation on stderr (True), none, or a callable.
    cache : str or Path, optional
        The store of finished scenarios (shared with sweeps of the same base).
    explain : bool
        Run the optimum's scenario (when ``objective`` was given) to explain it.

    Returns
    -------
    WorstCase
    """
    study = as_spec(spec)
    if study.worst is None:
        raise ParameterError(f"study {study.meta.name!r} has no [worst] table")
    output_folder = Path(output) if output is not None else None
    store = _store(cache, output_folder)
    search = _Search(study, objective, store, progress)
    if objective is None:
        with open_pool(processes, scheduler) as pool:
            found = search.run(pool)
    else:
        found = search.run(None)
    parameters = search.point_of(tuple(float(v) for v in found.x))
    scenario = apply(search.base, parameters)
    outputs = _optimum_outputs(store, scenario) if objective is None or explain else {}
    value = -float(found.fun)
    scenario_file = None
    if output_folder is not None:
        scenario_file = _optimum_file(
            study, scenario, parameters, f"{search.column} = {value:.6g}", output_folder
        )
    result = WorstCase(
        parameters=parameters,
        value=value,
        column=search.column,
        evaluations=len(search.values),
        scenario=scenario,
        scenario_file=scenario_file,
        outputs=outputs,
        explanation=_explanation(outputs, _force(study.worst), scenario),
        seed=study.worst.seed,
        message=str(found.message),
    )
    if output_folder is not None:
        write_json(output_folder / WORST_FILE, result.summary())
    return result


def _store(cache: str | Path | None, output_folder: Path | None) -> ScenarioStore:
    """The store of finished scenarios: ``cache``, else ``scenarios/`` in the output folder, else
    one in memory."""
    if cache is not None:
        return ScenarioStore(cache)
    if output_folder is not None:
        return ScenarioStore(output_folder / "scenarios")
    return MemoryStore()


def _optimum_file(
    study: StudySpec,
    scenario: Scenario,
    parameters: Mapping[str, float],
    found: str,
    output_folder: Path,
) -> Path:
    """Write the optimum's ``scenario`` (at the search's ``parameters``) under
    ``output_folder/worst``, its ``[meta]`` naming the study, what was ``found`` and every value
    the study set; return the scenario file (:func:`write_scenario`)."""
    name = f"{study.meta.name}-worst"
    set_values = {**study.fixed, **parameters}
    meta = Meta(
        name=name,
        source=f"railbridge worst: the optimum of study {study.meta.name!r} "
        f"({study.path or 'from Python'}), {found}",
        assumptions=study.base.meta.assumptions
        + (
            "Set by the worst-case search: "
            + ", ".join(f"{p} = {v!r}" for p, v in set_values.items()),
        ),
    )
    return write_scenario(scenario, output_folder / "worst", name, meta, reference=study.base)


class _Abort(RailbridgeError):
    """Carries an error out of the optimiser (which turns a ValueError into a RuntimeError)."""

    def __init__(self, error: BaseException) -> None:
        super().__init__(str(error))
        self.error = error


def _search(function: Callable[[np.ndarray], float], bounds: Any, **options: Any) -> Any:
    """:func:`scipy.optimize.differential_evolution`, re-raising our errors as they were."""
    # here: every sweep's worker imports this package, and scipy.optimize is slow to import
    from scipy.optimize import differential_evolution

    def guarded(x: np.ndarray) -> float:
        try:
            return function(x)
        except ParameterError as error:
            raise _Abort(error) from error

    workers = options.pop("workers")

    def guarded_map(inner: Callable[[np.ndarray], float], population: Any) -> list[float]:
        try:
            return workers(inner, population)
        except ParameterError as error:
            raise _Abort(error) from error

    try:
        return differential_evolution(guarded, bounds, workers=guarded_map, **options)
    except _Abort as abort:
        raise abort.error from None


# --------------------------------------------------------------------------------------------
# Scenario files
# --------------------------------------------------------------------------------------------

FILE_NAMES = {v: k for k, v in ALIASES.items()}
"""Tuple fields written as arrays of tables under the irregularity files' names."""


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ParameterError(f"cannot write the non-finite value {value!r} to TOML")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, tuple | list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise ParameterError(f"cannot write {type(value).__name__} {value!r} to TOML")


def _is_table(value: Any) -> bool:
    return dataclasses.is_dataclass(value) and not isinstance(value, type)


def _is_array_of_tables(value: Any) -> bool:
    return isinstance(value, tuple) and bool(value) and all(_is_table(v) for v in value)


def _keys(obj: Any) -> list[str]:
    """A value object's field names (none for another value)."""
    return [f.name for f in dataclasses.fields(obj)] if _is_table(obj) else []


def _left_out(obj: Any, unused: Sequence[str] = ()) -> set[str]:
    """The fields of ``obj`` a written file leaves out: those without effect (its class's, and
    ``unused``) that hold their default, so that the file loads back the same and without a
    warning of a key given but unused."""
    names = set(unused) | set(unused_keys(obj, [f.name for f in dataclasses.fields(obj)]))
    return {
        f.name
        for f in dataclasses.fields(obj)
        if f.name in names
        and f.default is not dataclasses.MISSING
        and getattr(obj, f.name) == f.default
    }


def _toml_tables(
    obj: Any,
    prefix: str = "",
    skip: tuple[str, ...] = (),
    unused: Mapping[str, Sequence[str]] | None = None,
) -> list[str]:
    """TOML lines of a dataclass: its values, then its tables, then its arrays of tables (no
    key without effect at its default: :func:`_left_out`; ``unused``: by table name, the keys
    another table leaves without effect)."""
    lines: list[str] = []
    unused = unused or {}
    skip = (*skip, *_left_out(obj, unused.get(prefix.removesuffix("."), ())))
    fields = [(f.name, getattr(obj, f.name)) for f in dataclasses.fields(obj) if f.name not in skip]
    for name, value in fields:
        if value is None or _is_table(value) or _is_array_of_tables(value):
            continue
        if isinstance(value, tuple) and not value and name in FILE_NAMES:
            continue
        lines.append(f"{name} = {_toml_value(value)}")
    for name, value in fields:
        if _is_table(value):
            table = f"{prefix}{name}"
            lines += ["", f"[{table}]", *_toml_tables(value, f"{table}.", unused=unused)]
    for name, value in fields:
        if _is_array_of_tables(value):
            table = f"{prefix}{FILE_NAMES.get(name, name)}"
            for item in value:
                lines += ["", f"[[{table}]]", *_toml_tables(item, f"{table}.")]
    return lines


def _bridge_tables(bridge: Any) -> list[str]:
    """A bridge's TOML lines: a beam's tables, or a modes bridge's (its modes file by its
    absolute path). A chain of decks is refused: its decks are other files."""
    if not hasattr(bridge, "deck"):
        every_key = {f.name: _keys(getattr(bridge, f.name)) for f in dataclasses.fields(bridge)}
        unused: dict[str, list[str]] = {}
        for table, key in unused_across_tables(bridge, every_key):
            unused.setdefault(table, []).append(key)
        return _toml_tables(bridge, unused=unused)
    if bridge.path is None or bridge.modes.file.startswith("("):
        raise ParameterError(
            f"bridge {bridge.meta.name!r}: a varied chain of decks cannot be written as one "
            "bridge file; vary its decks' files instead"
        )
    file = Path(bridge.modes.file)
    absolute = file if file.is_absolute() else (bridge.path.parent / file).resolve()
    modes = dataclasses.replace(bridge.modes, file=str(absolute))
    return _toml_tables(
        dataclasses.replace(bridge, modes=modes), skip=("deck", "path", "modes_sha256")
    )


def _document(header: str, lines: list[str]) -> str:
    body = "\n".join(lines).lstrip("\n")
    return f"# {header}\n\n{body}\n"


def _reference(kind: str, name: str, referring_file: Path | None, key: str) -> str:
    """A model reference valid from anywhere: the catalogue name, or an absolute path."""
    if referring_file is None:
        return name
    found = resolve_reference(kind, name, referring_file, key)
    return name if catalogue(kind).get(name) == found else str(found.resolve())


def write_scenario(
    scenario: Scenario,
    folder: str | Path,
    name: str,
    meta: Meta,
    *,
    reference: Scenario | None = None,
) -> Path:
    """Write a scenario, and its models that differ from ``reference``'s, as parameter files.

    The files go into a ``models/``-like folder: ``scenarios/NAME.toml`` and, where changed,
    ``bridges/``, ``trains/``, ``vehicles/``, ``irregularities/NAME.toml``; unchanged models are
    referred to by catalogue name or absolute path. The written scenario is loaded back and
    checked to have the same inputs (:func:`~railbridge.study.store.scenario_key`).

    Parameters
    ----------
    scenario : Scenario
        The scenario to write.
    folder : str or Path
        The ``models/``-like folder.
    name : str
        The file names' stem.
    meta : Meta
        The scenario file's ``[meta]``.
    reference : Scenario, optional
        The scenario loaded from files whose models are reused when equal (the study's base).

    Returns
    -------
    Path
        The scenario file.
    """
    folder = Path(folder)
    reference = reference or scenario
    header = f"Written by railbridge.study: {meta.source}".replace("\n", " ")
    names = _model_references(reference)
    if scenario.bridge != reference.bridge:
        write_text(
            folder / "bridges" / f"{name}.toml",
            _document(header, _bridge_tables(scenario.bridge)),
        )
        names["bridge"] = name
    if scenario.irregularities != reference.irregularities:
        write_text(
            folder / "irregularities" / f"{name}.toml",
            _document(header, _toml_tables(scenario.irregularities)),
        )
        names["irregularities"] = name
    if scenario.train != reference.train:
        names["train"] = _write_train(scenario.train, reference, folder, name, header)
    document = dataclasses.replace(
        scenario, meta=meta, names=dataclasses.replace(scenario.names, **names)
    )
    path = write_text(
        folder / "scenarios" / f"{name}.toml", _document(header, _scenario_lines(document))
    )
    if scenario_key(load_scenario(path)) != scenario_key(scenario):
        raise SimulationError(f"{path}: the written scenario does not load back the same")
    return path


def _model_references(reference: Scenario) -> dict[str, str]:
    """The reference scenario's bridge, train and irregularities as a written scenario file
    refers to them, by ``[models]`` key (:func:`_reference`)."""
    origin = reference.path
    return {
        "bridge": _reference("bridges", reference.names.bridge, origin, "[models] bridge"),
        "train": _reference("trains", reference.names.train, origin, "[models] train"),
        "irregularities": _reference(
            "irregularities", reference.names.irregularities, origin, "[models] irregularities"
        ),
    }


def _write_train(train: Train, reference: Scenario, folder: Path, name: str, header: str) -> str:
    """Write ``trains/NAME.toml`` under ``folder``, and ``vehicles/NAME.toml`` when its vehicle
    differs from ``reference``'s; return the name the scenario file refers to it by."""
    vehicle = train.vehicle
    vehicle_ref = train.composition.vehicle
    if vehicle != reference.train.vehicle:
        write_text(
            folder / "vehicles" / f"{name}.toml",
            _document(
                header,
                [f"type = {_toml_value(vehicle.type_name)}", *_toml_tables(vehicle.parameters)],
            ),
        )
        vehicle_ref = name
    elif reference.path is not None:
        train_file = resolve_reference(
            "trains", reference.names.train, reference.path, "[models] train"
        )
        vehicle_ref = _reference("vehicles", vehicle_ref, train_file, "[composition] vehicle")
    composition = dataclasses.replace(train.composition, vehicle=vehicle_ref)
    written = dataclasses.replace(train, composition=composition)
    write_text(
        folder / "trains" / f"{name}.toml",
        _document(header, _toml_tables(written, skip=("vehicle",))),
    )
    return name


def _scenario_lines(document: Scenario) -> list[str]:
    """The scenario file's TOML lines: ``[meta]``, ``[models]`` and the option tables, without
    the keys that have no effect with its models (:func:`~railbridge.scenario.unused_options`)
    at their defaults."""
    lines = [
        "",
        "[meta]",
        *_toml_tables(document.meta),
        "",
        "[models]",
        *_toml_tables(document.names),
    ]
    every_key = {table: _keys(getattr(document, table)) for table in OPTIONAL_TABLES}
    unused = unused_options(document, every_key)
    for table in ("conditions", "vehicle_run", "passage"):
        keys = [key for (name, key) in unused if name == table]
        lines += ["", f"[{table}]", *_toml_tables(getattr(document, table), unused={"": keys})]
    return lines
