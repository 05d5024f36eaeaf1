"""The resonance map: a result's measure against n at a fixed speed, and against V at a fixed n.

A harmonic rail undulation of n half waves over the length l excites the car at
f = V n / (2 l) (the paper's Eq. 1 read at x = V t). The map sweeps n at the base scenario's speed
and V at its n: two sweeps sharing one store of finished scenarios. It gives the positions where
f meets the car's and the bridge's natural frequencies, n = 2 l f / V and V = 2 l f / n. The
paper's three cases are marked at their n, or at the n or V that gives their excitation frequency.
The figures are drawn by :func:`railbridge.output.study_figures.plot_resonance_map`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis import deck_modes
from ..assessment.resonance import PASSAGE_HARMONICS
from ..errors import ParameterError
from ..io import write_json
from ..scenario import Scenario, load_scenario
from ..vehicles.modes import vehicle_modes
from .progress import Progress
from .spec import (
    HALF_WAVES_PATH,
    PHASE_SHIFT_PATH,
    SPEED_PATH,
    ResonanceMapSpec,
    StudySpec,
    as_spec,
    get_values,
    objective_column,
    study_spec,
)
from .sweep import SweepTable, sweep

__all__ = ["ResonanceMap", "excitation_frequency", "resonance_map"]

MAP_FILE = "resonance_map.json"


def excitation_frequency(speed: float, half_waves: float, length: float) -> float:
    """The excitation frequency f = V n / (2 l) of a harmonic undulation [Hz].

    Parameters
    ----------
    speed : float
        V [m/s].
    half_waves : float
        n [-].
    length : float
        l [m], > 0.

    Returns
    -------
    float
        f [Hz].
    """
    if not length > 0:
        raise ParameterError(f"length must be > 0 [m], got {length!r}")
    return speed * half_waves / (2.0 * length)


@dataclass(frozen=True)
class ResonanceMap:
    """The data of a resonance map.

    Parameters
    ----------
    column : str
        The plotted sweep-table column; ``unit`` its unit.
    length : float
        The undulations' length l [m].
    speed : float
        The fixed speed of the n sweep [m/s].
    fixed_half_waves : float
        The fixed n of the speed sweep [-].
    half_waves, values_against_half_waves : numpy.ndarray
        The n sweep [-] and the measure's magnitude (NaN where a scenario failed).
    speeds, values_against_speed : numpy.ndarray
        The speed sweep [m/s] and the measure's magnitude.
    car_modes, bridge_modes : tuple of (str, float)
        (label, frequency [Hz]) of the car's and the bridge's modes.
    marked : tuple of dict
        The marked scenarios: ``name``, ``half_waves``, ``speed``, ``frequency_hz``.
    phases : int
        Each point is the largest magnitude over this many equal phase shifts [-].
    car_spacing : float
        Distance between consecutive cars d [m]: the speed map also marks the critical speeds
        V = f_1 d / k where the cars' passage harmonics meet the first bridge mode.
    tables : dict of str to SweepTable
        The two sweeps, ``"half_waves"`` and ``"speed"``.
    """

    column: str
    unit: str
    length: float
    speed: float
    fixed_half_waves: float
    half_waves: np.ndarray
    values_against_half_waves: np.ndarray
    speeds: np.ndarray
    values_against_speed: np.ndarray
    car_modes: tuple[tuple[str, float], ...]
    bridge_modes: tuple[tuple[str, float], ...]
    marked: tuple[dict[str, Any], ...]
    car_spacing: float = 0.0
    phases: int = 1
    tables: dict[str, SweepTable] = field(default_factory=dict, repr=False)

    def half_waves_at(self, frequency: float) -> float:
        """n = 2 l f / V at the fixed speed [-]."""
        return 2.0 * self.length * frequency / self.speed

    def speed_at(self, frequency: float) -> float:
        """V = 2 l f / n at the fixed n [m/s]."""
        return 2.0 * self.length * frequency / self.fixed_half_waves

    def summary(self) -> dict[str, Any]:
        """Plain data (what ``resonance_map.json`` holds)."""
        return {
            "column": self.column,
            "unit": self.unit,
            "length_m": self.length,
            "speed_m_s": self.speed,
            "fixed_half_waves": self.fixed_half_waves,
            "half_waves": self.half_waves.tolist(),
            "values_against_half_waves": [_finite(v) for v in self.values_against_half_waves],
            "speeds_m_s": self.speeds.tolist(),
            "values_against_speed": [_finite(v) for v in self.values_against_speed],
            "car_modes": [{"label": m, "frequency_hz": f} for m, f in self.car_modes],
            "bridge_modes": [{"label": m, "frequency_hz": f} for m, f in self.bridge_modes],
            "marked": list(self.marked),
            "car_spacing_m": self.car_spacing,
            "phases": self.phases,
            "critical_speeds_m_s": self.critical_speeds(),
        }

    def critical_speeds(self) -> list[dict[str, float]]:
        """V = f_1 d / k (k = 1 .. 4) inside the speed sweep: the cars' passage harmonic k
        meeting the first bridge mode (Frýba 1999, ch. 9)."""
        if not self.car_spacing > 0 or not self.bridge_modes:
            return []
        first = self.bridge_modes[0][1]
        speeds = [(k, first * self.car_spacing / k) for k in range(1, PASSAGE_HARMONICS + 1)]
        low, high = float(np.min(self.speeds)), float(np.max(self.speeds))
        return [{"harmonic": k, "speed_m_s": v} for k, v in speeds if low <= v <= high]


def _envelope(table: SweepTable, path: str, values: tuple[float, ...], column: str) -> np.ndarray:
    """The largest magnitude of ``column`` over the rows of each swept value (over the phase
    shifts, when swept too); NaN where every row of a value failed."""
    out = np.full(len(values), np.nan)
    for row in table.rows:
        if row["status"] != "done" or row.get(column) is None:
            continue
        index = int(np.argmin(np.abs(np.asarray(values, dtype=float) - float(row[path]))))
        magnitude = abs(float(row[column]))
        if math.isnan(out[index]) or magnitude > out[index]:
            out[index] = magnitude
    return out


def _finite(value: float) -> float | None:
    return float(value) if np.isfinite(value) else None


def _single(values: list[Any], what: str) -> float:
    distinct = sorted(set(values))
    if len(distinct) != 1:
        raise ParameterError(f"the base scenario's {what} differ ({distinct}); the map needs one")
    return float(distinct[0])


def resonance_map(
    spec: StudySpec | str | Path,
    *,
    output: str | Path,
    processes: int | None = None,
    scheduler: Any = None,
    progress: bool | Progress = True,
    cache: str | Path | None = None,
    figures: bool = True,
) -> ResonanceMap:
    """Sweep n at the base speed and V at the base n; write the tables, JSON and PNG figures.

    Parameters
    ----------
    spec : StudySpec, str or Path
        A study with a ``[resonance_map]`` table.
    output : str or Path
        Folder: ``half_waves/`` and ``speed/`` (the two sweep tables), ``resonance_map.json``,
        the figures, and (by default) the store of finished scenarios ``scenarios/``.
    processes, scheduler, progress
        As for :func:`~railbridge.study.sweep.sweep`.
    cache : str or Path, optional
        The store of finished scenarios.
    figures : bool
        Draw the PNG figures (needs matplotlib).

    Returns
    -------
    ResonanceMap
    """
    study = as_spec(spec)
    if study.resonance_map is None:
        raise ParameterError(f"study {study.meta.name!r} has no [resonance_map] table")
    options = study.resonance_map
    output = Path(output)
    store = Path(cache) if cache is not None else output / "scenarios"
    base = study.fixed_base()
    lengths = get_values(base, "irregularities.undulation.*.length")
    length = _single(lengths, "undulation lengths")
    speed = float(base.conditions.speed)
    fixed_half_waves = _single(get_values(base, HALF_WAVES_PATH), "numbers of half waves")
    column = objective_column(options)
    tables = _sweeps(study, base, output, store, processes, scheduler, progress)
    unit = _column_unit(tables, column, options)
    car_modes, bridge_modes = _natural_frequencies(base)
    result = ResonanceMap(
        column=column,
        unit=unit,
        length=length,
        speed=speed,
        fixed_half_waves=fixed_half_waves,
        half_waves=np.asarray(options.half_waves, dtype=float),
        values_against_half_waves=_envelope(
            tables["half_waves"], HALF_WAVES_PATH, options.half_waves, column
        ),
        speeds=np.asarray(options.speeds, dtype=float),
        values_against_speed=_envelope(tables["speed"], SPEED_PATH, options.speeds, column),
        car_modes=car_modes,
        bridge_modes=bridge_modes,
        marked=tuple(_marked_cases(study)),
        car_spacing=base.train.vehicle.length,
        phases=options.phases,
        tables=tables,
    )
    write_json(output / MAP_FILE, result.summary())
    if figures:
        from ..output.study_figures import plot_resonance_map  # matplotlib only when drawn

        plot_resonance_map(result, output, title=study.meta.name)
    return result


def _column_unit(tables: dict[str, SweepTable], column: str, options: ResonanceMapSpec) -> str:
    """The unit of the mapped ``column`` in the sweep tables ("" if none gives it).

    Raises
    ------
    ParameterError
        If a finished scenario's row has no such column (naming the map's quantity and measure).
    """
    done = [r for t in tables.values() for r in t.rows if r["status"] == "done"]
    if done and column not in done[0]:
        raise ParameterError(
            f"[resonance_map] quantity {options.quantity!r} ({options.measure}): no column "
            f"{column!r} in the sweep table"
        )
    return next((t.units.get(column, "") for t in tables.values() if column in t.units), "")


def _natural_frequencies(
    base: Scenario,
) -> tuple[tuple[tuple[str, float], ...], tuple[tuple[str, float], ...]]:
    """The car's and the bridge's modes of the base scenario as (label, frequency [Hz]) pairs:
    the car's in the scenario's reading of gravity, the deck's from its bridge."""
    modes = vehicle_modes(
        base.train.vehicle,
        gravity=base.conditions.gravity,
        gravity_stiffness=base.vehicle_run.gravity_stiffness,
    )
    bridge = deck_modes(base.bridge)
    car_modes = tuple(
        (label, float(f)) for label, f in zip(modes.labels, modes.frequencies, strict=True)
    )
    bridge_modes = tuple(
        (label, float(f)) for label, f in zip(bridge.names, bridge.frequencies, strict=True)
    )
    return car_modes, bridge_modes


def _sweeps(
    study: StudySpec,
    base: Any,
    output: Path,
    store: Path,
    processes: int | None,
    scheduler: Any,
    progress: bool | Progress,
) -> dict[str, SweepTable]:
    """The two sweeps, n at the base speed and V at the base n (each over the phase shifts)."""
    options = study.resonance_map
    assert options is not None
    tables = {}
    for name, path, values in (
        ("half_waves", HALF_WAVES_PATH, options.half_waves),
        ("speed", SPEED_PATH, options.speeds),
    ):
        grid: dict[str, list[float]] = {path: list(values)}
        if options.phases > 1:
            grid[PHASE_SHIFT_PATH] = [
                2.0 * math.pi * k / options.phases for k in range(options.phases)
            ]
        part = study_spec(
            base, name=f"{study.meta.name}-{name}", source=study.meta.source, grid=grid
        )
        tables[name] = sweep(
            part,
            output=output / name,
            processes=processes,
            scheduler=scheduler,
            progress=progress,
            cache=store,
        )
    return tables


def _marked_cases(study: StudySpec) -> list[dict[str, Any]]:
    """The cases the map marks (the paper's three by default): their n, V and f = V n / (2 l)."""
    assert study.resonance_map is not None
    marked = []
    for name in study.resonance_map.marked:
        case = load_scenario(_marked_reference(name, study))
        case_n = _single(get_values(case, HALF_WAVES_PATH), f"{name}: numbers of half waves")
        case_length = _single(
            get_values(case, "irregularities.undulation.*.length"), f"{name}: lengths"
        )
        marked.append(
            {
                "name": case.meta.name,
                "half_waves": case_n,
                "speed": float(case.conditions.speed),
                "frequency_hz": excitation_frequency(case.conditions.speed, case_n, case_length),
            }
        )
    return marked


def _marked_reference(name: str, study: StudySpec) -> str | Path:
    if study.path is not None and name.endswith(".toml"):
        return study.path.parent / name
    return name
