"""What a scenario will cost, estimated before any work, and refused when it cannot be done.

A mistyped unit can turn a short run into one that allocates terabytes (a speed of 2e-5 m/s
instead of km/h, a notch of 5e-8 m, 72 000 elements).

- :func:`estimate` counts, from the scenario's parameters alone (closed forms, no simulation, no
  eigen-analysis), the steps of the cars' rigid-deck runs and of the bridge passage and the
  memory the largest arrays take;
- :func:`check_estimate` refuses a run whose estimate exceeds the memory limit, naming what
  drives it, and warns when it is large;
- :func:`estimate_run` takes the models and options it needs; :func:`estimate` and
  :func:`check_budget` take a whole scenario.

The estimate follows the chain's own choices (:func:`railbridge.vehicles.rigid_deck.run_time_step`,
:func:`railbridge.vehicles.train_run.run_extent`, :func:`railbridge.analysis.bridge_time_step`
with the deck's first bending frequency from the simply supported closed form): it is an upper
bound of the arrays a run holds at once, within a small factor, not an exact count.

Limits (environment variables, in GiB): ``RAILBRIDGE_MEMORY_LIMIT_GB`` (refused above it;
default half the machine's memory, at most :data:`DEFAULT_MEMORY_LIMIT_GB`) and
``RAILBRIDGE_MEMORY_WARNING_GB`` (a warning above it; default :data:`DEFAULT_MEMORY_WARNING_GB`).

Pure arithmetic on the loaded parameters.
"""

from __future__ import annotations

import math
import os
import warnings
from dataclasses import dataclass
from typing import Any

from .bridge.modes import resolving_step
from .closed_form import bending_frequency
from .codes.en1990 import en1990_acceleration_frequency
from .errors import ParameterError, RailbridgeWarning
from .loads.load_models import passage_window
from .scenario import PassageOptions, Scenario
from .vehicles.rigid_deck import run_time_step
from .vehicles.run_options import RunOptions
from .vehicles.train_run import distinct_runs, run_extent

__all__ = [
    "DEFAULT_MEMORY_LIMIT_GB",
    "DEFAULT_MEMORY_WARNING_GB",
    "Estimate",
    "check_budget",
    "check_eigen_analysis",
    "check_estimate",
    "estimate",
    "estimate_run",
    "memory_limits",
]

DEFAULT_MEMORY_LIMIT_GB = 16.0
"""The largest default memory limit [GiB] (the default is half the machine's memory, at most
this)."""
DEFAULT_MEMORY_WARNING_GB = 2.0
"""Default size above which a run is warned about [GiB]."""
GIB = 2.0**30
BYTES_PER_NUMBER = 8
CAR_ARRAYS_PER_WHEEL = 8
"""Histories a rigid-deck run keeps per wheel (offsets, depths, forces, their interpolation)."""
CAR_ARRAYS_PER_BODY = 18
"""Histories a rigid-deck run keeps per body (coordinates, velocities, accelerations)."""
FE_ARRAYS = 3
"""(steps x free DOFs) arrays an FE passage holds at once: displacements, velocities and
accelerations from Newmark's relations."""
ENVELOPE_FIELDS = 6
"""Histories per node of the envelopes along the span."""
DENSE_EIGEN_COPIES = 4
"""(DOFs x DOFs) dense arrays of the beam's eigen-analysis: stiffness, mass, the vectors and
LAPACK's work copy."""
IMPORTED_SHAPE_ARRAYS = 8
"""Arrays of (loads on the deck x modes) a passage on imported modes holds at once: the five
shapes at the loads and the interpolation's temporaries [-]."""
HIGHER_BENDING_MODE = 3
"""The deck's bending mode whose frequency counts in the step (EN 1990 A2.4.4.2.1: f_3)."""


@dataclass(frozen=True)
class Estimate:
    """What a scenario's run will need.

    Parameters
    ----------
    car_time_step : float
        The cars' (fine) step [s].
    car_steps : int
        Steps of one rigid-deck run [-].
    car_simulations : int
        Rigid-deck runs (one per distinct excitation) [-].
    bridge_time_step : float
        The passage's step (the scenario's, or estimated from the closed-form frequencies) [s].
    bridge_steps : int
        Steps of the passage [-].
    bridge_dofs : int
        The beam's degrees of freedom [-].
    memory : dict of str to float
        The largest arrays of each stage [bytes]: ``"car runs"``, ``"eigen-analysis"``,
        ``"passage"``, ``"loads"``.
    """

    car_time_step: float
    car_steps: int
    car_simulations: int
    bridge_time_step: float
    bridge_steps: int
    bridge_dofs: int
    memory: dict[str, float]

    @property
    def peak_memory(self) -> float:
        """The largest stage's memory [bytes] (the stages do not hold theirs at once, except the
        loads, counted with the passage)."""
        return max(self.memory.values())

    def largest(self) -> str:
        """The stage that needs the most memory, and what drives it, in words."""
        stage = max(self.memory, key=self.memory.__getitem__)
        size = f"{self.memory[stage] / GIB:.3g} GiB"
        if stage == "car runs":
            why = (
                f"{self.car_simulations} run(s) of {self.car_steps:,} steps of "
                f"{self.car_time_step:.3g} s"
            )
        elif stage == "eigen-analysis":
            why = f"a dense eigen-analysis of {self.bridge_dofs:,} DOFs"
        else:
            why = (
                f"{self.bridge_steps:,} steps of {self.bridge_time_step:.3g} s "
                f"on {self.bridge_dofs:,} DOFs"
            )
        return f"{stage}: {size} ({why})"


def memory_limits() -> tuple[float, float]:
    """(refusal limit, warning size) [bytes], from the environment (see the module docstring).

    Raises
    ------
    ParameterError
        When a variable is not a positive number.
    """
    limits = []
    for name, default in (
        ("RAILBRIDGE_MEMORY_LIMIT_GB", _default_limit_gb()),
        ("RAILBRIDGE_MEMORY_WARNING_GB", DEFAULT_MEMORY_WARNING_GB),
    ):
        text = os.environ.get(name)
        if text is None:
            limits.append(default * GIB)
            continue
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and value > 0.0):
            raise ParameterError(f"environment {name} must be a number > 0 [GiB], got {text!r}")
        limits.append(value * GIB)
    return limits[0], limits[1]


def _default_limit_gb() -> float:
    try:
        physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / GIB
    except (AttributeError, ValueError, OSError):
        return DEFAULT_MEMORY_LIMIT_GB
    return min(DEFAULT_MEMORY_LIMIT_GB, 0.5 * physical)


def _bridge_step(bridge: Any, fixed_step: float | None, car_step: float) -> float:
    """The passage's step [s]: the scenario's, else the chain's choice on the deck's
    frequencies (a modes file's counting frequency, our beam's from the closed form)."""
    if fixed_step is not None:
        return fixed_step
    if hasattr(bridge, "deck"):  # imported modes: their own counting frequency
        return resolving_step(bridge.deck.counting_frequency, car_step)
    section = bridge.section
    first = bending_frequency(
        1,
        bridge.geometry.span_length,
        bridge.material.elastic_modulus * section.vertical_bending_inertia,
        section.mass_per_length,
    )
    highest = en1990_acceleration_frequency(
        [first * n**2 for n in range(1, HIGHER_BENDING_MODE + 1)]
    )
    return resolving_step(highest, car_step)


def _car_runs(
    train: Any, irregularities: Any, span: float, speed: float, options: RunOptions, extent: str
) -> tuple[float, int, int, float]:
    """The cars' rigid-deck runs: (their step [s], steps of one run, runs, memory [bytes])."""
    vehicle = train.vehicle
    with warnings.catch_warnings():
        # the run itself gives the step's warnings
        warnings.simplefilter("ignore", RailbridgeWarning)
        car_step = run_time_step(vehicle, irregularities, speed=speed, options=options)
    start, end = run_extent(train, irregularities, span_length=span, extent=extent)
    car_steps = math.ceil((end - start + options.run_in) / (speed * car_step))
    simulations = distinct_runs(train, irregularities)
    wheels, bodies = len(vehicle.wheels()), len(vehicle.bodies())
    per_car_step = CAR_ARRAYS_PER_WHEEL * wheels + CAR_ARRAYS_PER_BODY * bodies
    memory = simulations * (car_steps + 1) * per_car_step * BYTES_PER_NUMBER
    return car_step, car_steps, simulations, float(memory)


def _passage_memory(
    train: Any, deck: Any, passage: PassageOptions, span: float, sizes: tuple[int, int, int]
) -> float:
    """The passage's largest arrays [bytes], its loads' included: ``sizes`` are (steps, nodes,
    DOFs) of the passage; ``deck`` a modes file's modes, or None for our beam."""
    bridge_steps, nodes, dofs = sizes
    wheels = len(train.vehicle.wheels())
    if deck is not None:
        # the modal coordinates and their rates, the generalised forces of each kind of load,
        # and the shapes at the loads on the deck (a share span / (span + train) of them)
        per_car = 1 if passage.load_model == "condensed" else wheels
        loads_on = train.number_of_cars * max(1, per_car)
        loads_on *= min(1.0, span / (span + train.length))
        memory = (FE_ARRAYS + 5) * (bridge_steps + 1) * dofs * BYTES_PER_NUMBER
        memory += IMPORTED_SHAPE_ARRAYS * (bridge_steps + 1) * loads_on * dofs * BYTES_PER_NUMBER
    elif passage.bridge_model == "fe":
        memory = FE_ARRAYS * (bridge_steps + 1) * dofs * BYTES_PER_NUMBER
    else:
        # the modes kept are at most the DOFs; their histories and the envelope readings
        memory = FE_ARRAYS * (bridge_steps + 1) * min(dofs, 3 * nodes) * BYTES_PER_NUMBER
    memory += (bridge_steps + 1) * nodes * ENVELOPE_FIELDS * BYTES_PER_NUMBER
    loads_per_step = 5 * train.number_of_cars * max(1, wheels)
    return float(memory + (bridge_steps + 1) * loads_per_step * BYTES_PER_NUMBER)


def estimate_run(
    train: Any,
    irregularities: Any,
    bridge: Any,
    *,
    speed: float,
    vehicle_run: RunOptions,
    passage: PassageOptions,
    extent: str = "wheels",
) -> Estimate:
    """What :func:`railbridge.analysis.run_scenario` will need for a scenario of these
    models and options (see the module docstring); no simulation is run.

    Parameters
    ----------
    train, irregularities, bridge
        The scenario's models (:class:`~railbridge.bridge.imported.ImportedBridge` too).
    speed : float
        [m/s].
    vehicle_run, passage : RunOptions, PassageOptions
        The scenario's ``[vehicle_run]`` and ``[passage]`` tables.
    extent : {"wheels", "centre"}
        What the cars' runs cover (:func:`railbridge.vehicles.train_run.run_train`).
    """
    span = bridge.geometry.span_length
    car_step, car_steps, simulations, car_memory = _car_runs(
        train, irregularities, span, speed, vehicle_run, extent
    )
    deck = getattr(bridge, "deck", None)  # imported modes
    if deck is None:
        nodes = bridge.geometry.number_of_elements + 1
        dofs = 6 * nodes
    else:
        nodes, dofs = deck.stations.size, deck.number_of_modes
    bridge_step = _bridge_step(bridge, passage.time_step, car_step)
    _, duration = passage_window(train, passage.load_model, span, speed, passage.time_after)
    bridge_steps = math.ceil(duration / bridge_step)
    memory = _passage_memory(train, deck, passage, span, (bridge_steps, nodes, dofs))
    return Estimate(
        car_time_step=car_step,
        car_steps=car_steps,
        car_simulations=simulations,
        bridge_time_step=bridge_step,
        bridge_steps=bridge_steps,
        bridge_dofs=dofs,
        memory={
            "car runs": car_memory,
            "eigen-analysis": 0.0 if deck is not None else _eigen_memory(dofs),
            "passage": memory,
        },
    )


def estimate(scenario: Scenario, *, extent: str = "wheels") -> Estimate:
    """:func:`estimate_run` of a scenario's models and options."""
    return estimate_run(
        scenario.train,
        scenario.irregularities,
        scenario.bridge,
        speed=scenario.conditions.speed,
        vehicle_run=scenario.vehicle_run,
        passage=scenario.passage,
        extent=extent,
    )


def _eigen_memory(dofs: int) -> float:
    """The dense eigen-analysis of ``dofs`` DOFs [bytes]."""
    return float(DENSE_EIGEN_COPIES * dofs**2 * BYTES_PER_NUMBER)


def check_eigen_analysis(bridge, *, where: str = "bridge") -> float:
    """Refuse a bridge whose dense eigen-analysis would exceed the memory limit (the modes of
    every model are computed dense); returns its estimated memory [bytes].

    Raises
    ------
    ParameterError
        Naming the number of elements, the memory and the limit.
    """
    dofs = 6 * (bridge.geometry.number_of_elements + 1)
    memory = _eigen_memory(dofs)
    limit, _ = memory_limits()
    if memory > limit:
        raise ParameterError(
            f"{where}: its eigen-analysis would need about {memory / GIB:.3g} GiB ({dofs:,} "
            f"DOFs from geometry.number_of_elements = {bridge.geometry.number_of_elements}), "
            f"over the limit of {limit / GIB:.3g} GiB (RAILBRIDGE_MEMORY_LIMIT_GB)"
        )
    return memory


def check_budget(
    scenario: Scenario, *, where: str = "scenario", extent: str = "wheels"
) -> Estimate:
    """:func:`check_estimate` of a scenario's :func:`estimate` (``extent`` as there)."""
    return check_estimate(estimate(scenario, extent=extent), where=where)


def check_estimate(found: Estimate, *, where: str = "scenario") -> Estimate:
    """Refuse a run whose estimate exceeds the memory limit; warn when it is large.

    Parameters
    ----------
    found : Estimate
        From :func:`estimate_run` (or :func:`estimate`).
    where : str
        What to call the scenario in the message (its file, a sweep row).

    Returns
    -------
    Estimate
        ``found``.

    Raises
    ------
    ParameterError
        Naming the stage, its size, what drives it and the limit.

    Warns
    -----
    RailbridgeWarning
        Above the warning size.
    """
    limit, warn = memory_limits()
    if found.peak_memory > limit:
        raise ParameterError(
            f"{where}: the run would need about {found.peak_memory / GIB:.3g} GiB, over the "
            f"limit of {limit / GIB:.3g} GiB (RAILBRIDGE_MEMORY_LIMIT_GB): {found.largest()}; "
            f"check the speed [m/s], the notch lengths [m], the time steps [s] and the number "
            f"of elements"
        )
    if found.peak_memory > warn:
        warnings.warn(
            f"{where}: the run will need about {found.peak_memory / GIB:.3g} GiB "
            f"({found.largest()})",
            RailbridgeWarning,
            stacklevel=2,
        )
    return found
