"""The verification manual's checks: railbridge against references independent of it.

Each check computes a number with railbridge and compares it with one it does not compute: a
closed form (Blevins' frequencies, the statics of a beam, Frýba's moving-force series), a
published table (the paper's Tables 3 and 4), or a second method (an independent linear model in
numpy, the modal bridge against the finite-element one, the fast car run against the fine-step
reference). ``scripts/verification.py`` runs them all and writes ``docs/VERIFICATION.md`` with
each number, its tolerance and whether it passes; the tests in ``tests/`` assert the same
comparisons one by one.

The tolerances are the issues' targets (stated with each check), never fitted to the results.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg

from .analysis import run_scenario
from .bridge.beam import BeamModel, beam_model
from .bridge.damping import bridge_rayleigh, rayleigh_damping_ratio
from .bridge.exudyn_model import exudyn_beam_modes, solve_static
from .bridge.files import load_bridge
from .bridge.modes import beam_modes
from .bridge.parameters import Bridge
from .bridge.passage import solve_passage
from .bridge.simple_span import SimpleSpan, point_load_deflection, simple_span_passage
from .closed_form import (
    bending_frequency,
    midspan_deflection_point_load,
    moving_force_deflection,
    torsional_frequency,
)
from .constants import STANDARD_GRAVITY
from .errors import RailbridgeWarning
from .loads.axle_trains import HSLM_A, hslm_a, hslm_a_trains, hslm_b
from .loads.moving_loads import MovingLoads
from .output.report import published_column
from .paper.table3 import compare_table3
from .parameters.schema import Meta
from .quantities import TABLE4
from .scenario import load_scenario
from .study.spec import apply
from .track.irregularities import IrregularitySet, Undulation
from .vehicles.assembly import static_wheel_loads
from .vehicles.linear import linear_vehicle
from .vehicles.modes import vehicle_modes
from .vehicles.registry import load_vehicle
from .vehicles.rigid_deck import run_on_rigid_deck
from .vehicles.run_options import RunOptions
from .vehicles.train_run import run_train

__all__ = [
    "SECTIONS",
    "Check",
    "comparison_checks",
    "en1991_checks",
    "filter_checks",
    "hslm_b_checks",
    "exact_modal_superposition",
    "Section",
    "fitted_phasor",
    "harmonic_rails",
    "response_loads",
    "run_sections",
    "slowest_decay_time",
    "steady_state_against_response",
]


@dataclass(frozen=True)
class Check:
    """One comparison.

    Parameters
    ----------
    name : str
        What is compared.
    measured, expected : float
        railbridge's number and the reference's [unit].
    unit : str
    error : float
        The compared measure (see ``measure``).
    tolerance : float
        The largest ``error`` that passes.
    measure : str
        How ``error`` is taken: ``"relative"`` |measured - expected| / |expected|,
        ``"of peak"`` the largest difference over a history relative to the reference's peak,
        ``"order"`` |observed order - expected order|, ``"of range"`` the largest difference over
        histories relative to their dynamic range.
    known : str
        For a difference found, explained and kept (the tests mark it an expected failure): why.
        Such a check still fails its tolerance; the manual says so, with the reason.
    """

    name: str
    measured: float
    expected: float
    unit: str
    error: float
    tolerance: float
    measure: str = "relative"
    known: str = ""

    @property
    def passed(self) -> bool:
        return bool(self.error <= self.tolerance)

    @property
    def status(self) -> str:
        """``"pass"``, ``"known difference"`` (failing, explained) or ``"FAIL"``."""
        if self.passed:
            return "pass"
        return "known difference" if self.known else "FAIL"


@dataclass(frozen=True)
class Section:
    """A group of checks against one reference.

    Parameters
    ----------
    title : str
    reference : str
        The independent reference, with its source.
    run : callable
        Computes the checks, and the figure's curves (label to (x, y)) when it has one.
    tolerance_note : str
        Where the tolerance comes from.
    figure : str or None
        Axis labels of the figure, "x label|y label".
    """

    title: str
    reference: str
    run: Callable[[], tuple[list[Check], dict[str, tuple[np.ndarray, np.ndarray]]]]
    tolerance_note: str
    figure: str | None = None
    checks: list[Check] = field(default_factory=list)


def _relative(name: str, measured: float, expected: float, unit: str, tolerance: float) -> Check:
    error = abs(measured - expected) / abs(expected)
    return Check(name, float(measured), float(expected), unit, float(error), tolerance)


def _of_peak(name: str, history: np.ndarray, reference: np.ndarray, unit: str, tol: float) -> Check:
    peak = float(np.max(np.abs(reference)))
    index = int(np.argmax(np.abs(reference)))
    error = float(np.max(np.abs(np.asarray(history) - np.asarray(reference))) / peak)
    return Check(name, float(history[index]), float(reference[index]), unit, error, tol, "of peak")


def _paper_bridge() -> tuple[Bridge, BeamModel]:
    bridge = load_bridge("box-girder-36m")
    return bridge, beam_model(bridge)


# --------------------------------------------------------------------------------------------
# The deck against closed forms
# --------------------------------------------------------------------------------------------

FREQUENCY_TOLERANCE = 5e-3
"""Beam frequencies against the closed forms (issue 2's 0.5 %)."""
STATIC_TOLERANCE = 5e-3
"""Statics against the closed forms (issue 2's 0.5 %)."""
POINT_LOAD = 1.0e6
"""Mid-span point load of the static check [N]."""


def _beam_checks() -> tuple[list[Check], dict]:
    bridge, model = _paper_bridge()
    span = bridge.geometry.span_length
    material, section = bridge.material, bridge.section
    vertical = material.elastic_modulus * section.vertical_bending_inertia
    lateral = material.elastic_modulus * section.lateral_bending_inertia
    torsion = material.shear_modulus * section.torsion_constant
    checks = []
    for solver, modes in (
        ("numpy", beam_modes(model, 20)),
        ("Exudyn", exudyn_beam_modes(model, 20)),
    ):
        for name, expected in (
            ("vertical bending 1", bending_frequency(1, span, vertical, section.mass_per_length)),
            ("vertical bending 2", bending_frequency(2, span, vertical, section.mass_per_length)),
            ("vertical bending 3", bending_frequency(3, span, vertical, section.mass_per_length)),
            ("lateral bending 1", bending_frequency(1, span, lateral, section.mass_per_length)),
            ("lateral bending 2", bending_frequency(2, span, lateral, section.mass_per_length)),
            ("torsion 1", torsional_frequency(1, span, torsion, section.torsional_mass_inertia)),
            ("torsion 2", torsional_frequency(2, span, torsion, section.torsional_mass_inertia)),
        ):
            checks.append(
                _relative(
                    f"{name} ({solver} eigen-solver)",
                    modes.frequency(name),
                    expected,
                    "Hz",
                    FREQUENCY_TOLERANCE,
                )
            )
    loads = np.zeros(model.number_of_dofs)
    midspan = model.number_of_nodes // 2 + 1
    loads[model.dof(midspan, "uz")] = -POINT_LOAD
    solution = solve_static(model, loads)
    checks.append(
        _relative(
            "mid-span deflection under a point load, P L^3 / 48 E I",
            solution.displacement[model.dof(midspan, "uz")],
            midspan_deflection_point_load(-POINT_LOAD, span, vertical),
            "m",
            STATIC_TOLERANCE,
        )
    )
    weight = solve_static(model, gravity=STANDARD_GRAVITY)
    half = section.mass_per_length * STANDARD_GRAVITY * span / 2
    for end in ("start", "end"):
        checks.append(
            _relative(
                f"self-weight reaction at the {end}, m g L / 2",
                weight.reactions[f"{end} uz"],
                half,
                "N",
                STATIC_TOLERANCE,
            )
        )
    return checks, {}


# --------------------------------------------------------------------------------------------
# The passage against Frýba's series
# --------------------------------------------------------------------------------------------

FORCE = 597.1e3
"""The paper's car weight as one force [N]."""
FRYBA_STEP = 1e-3
"""Time step of the moving-force runs [s]."""
FRYBA_MODES = 40
"""Terms of Frýba's series (they fall as j^-4)."""
FRYBA_TOLERANCE = 0.01
"""Mid-span deflection history against Frýba's series, relative to its peak (issue 4's 1 %)."""
FREE_VIBRATION = 0.5
"""Time followed after the force has left the span [s]."""
ORDER_TOLERANCE = 0.2
"""Newmark's average acceleration is second order: the observed order within 2 +- 0.2."""


def _crossing(
    model: BeamModel, bridge: Bridge, speed: float, step: float, damped: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    span = bridge.geometry.span_length
    time = np.arange(0.0, span / speed + FREE_VIBRATION + step / 2, step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [FORCE])
    damping = bridge_rayleigh(bridge) if damped else None
    response = solve_passage(model, moving, step, damping=damping)
    deflection = response.history(model.number_of_nodes // 2 + 1, "uz")
    stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    mass = bridge.section.mass_per_length
    ratio: float | np.ndarray = 0.0
    if damped:
        first = bending_frequency(1, span, stiffness, mass)
        ratio = rayleigh_damping_ratio(*damping, first * np.arange(1, FRYBA_MODES + 1) ** 2)
    reference = moving_force_deflection(
        span / 2, time, -FORCE, speed, span, stiffness, mass, ratio, FRYBA_MODES
    )
    return time, deflection, reference


def _fryba_checks() -> tuple[list[Check], dict]:
    bridge, model = _paper_bridge()
    checks, curves = [], {}
    for speed in (20.0, 80.0, 130.0):
        for damped in (False, True):
            time, deflection, reference = _crossing(model, bridge, speed, FRYBA_STEP, damped)
            label = f"{speed:.0f} m/s, {'Rayleigh damping' if damped else 'undamped'}"
            checks.append(
                _of_peak(
                    f"mid-span deflection, {label}", deflection, reference, "m", FRYBA_TOLERANCE
                )
            )
            if damped:
                curves[f"railbridge {speed:.0f} m/s"] = (time * speed, deflection * 1e3)
                curves[f"Fryba {speed:.0f} m/s"] = (time * speed, reference * 1e3)
    errors = []
    for step in (2e-3, 1e-3):
        _, deflection, reference = _crossing(model, bridge, 80.0, step, True)
        errors.append(np.max(np.abs(deflection - reference)) / np.max(np.abs(reference)))
    order = math.log2(errors[0] / errors[1])
    checks.append(
        Check(
            "Newmark's convergence order (80 m/s, damped, 2 ms and 1 ms)",
            order,
            2.0,
            "-",
            abs(order - 2.0),
            ORDER_TOLERANCE,
            "order",
        )
    )
    return checks, curves


# --------------------------------------------------------------------------------------------
# The car: Table 3, its statics, its frequency response
# --------------------------------------------------------------------------------------------

TABLE3_CAR_TOLERANCE = 0.01
"""The car's frequencies against Table 3 (issue 2's 1 %)."""
TABLE3_BRIDGE_TOLERANCES = {"vertical bending 1": 0.01, "torsion 1": 0.02}
"""The beam's modes that the paper's shell model also has, against Table 3 (issue 2)."""
WHEEL_LOAD_TOLERANCE = 1e-9
"""Each of the eight wheels carries an eighth of the weight (the car is symmetric)."""
RESPONSE_TOLERANCE = 0.01
"""The Exudyn car's steady state against its linear model's frequency response (issue 3)."""
RESPONSE_SPEED = 20.0
RESPONSE_AMPLITUDE = 1e-3
RESPONSE_STEP = 2e-3
RESPONSE_RECORDED = 100.0
RESPONSE_RUN_IN = 7.0
"""Run-in, in time constants of the slowest-decaying mode of the car."""


def _table3_checks() -> tuple[list[Check], dict]:
    car = load_vehicle("xia-passenger-car")
    _, model = _paper_bridge()
    comparison = compare_table3(
        vehicle_modes(car, gravity=STANDARD_GRAVITY), exudyn_beam_modes(model, 10)
    )
    checks = [
        _relative(
            f"car mode {row['mode']}: {row['paper_label']}",
            row["model_hz"],
            row["paper_hz"],
            "Hz",
            TABLE3_CAR_TOLERANCE,
        )
        for row in comparison["car"]
    ]
    for row in comparison["bridge"]:
        if row["paper_hz"] is not None and row["name"] in TABLE3_BRIDGE_TOLERANCES:
            checks.append(
                _relative(
                    f"bridge {row['name']} (the paper's mode {row['paper_mode']})",
                    row["model_hz"],
                    row["paper_hz"],
                    "Hz",
                    TABLE3_BRIDGE_TOLERANCES[row["name"]],
                )
            )
    return checks, {}


def harmonic_rails(
    direction: str, wavelength: float, right_phase: float, amplitude: float = RESPONSE_AMPLITUDE
) -> IrregularitySet:
    """One harmonic undulation on both rails, the right one shifted by ``right_phase`` [rad]."""
    return IrregularitySet(
        meta=Meta("verification", "a harmonic undulation"),
        undulations=tuple(
            Undulation(
                rail=rail,
                direction=direction,
                amplitude=amplitude,
                length=wavelength / 2.0,
                half_waves=1.0,
                phase=phase,
            )
            for rail, phase in (("left", 0.0), ("right", right_phase))
        ),
        notches=(),
    )


def slowest_decay_time(vehicle) -> float:
    """The longest modal time constant 1 / (zeta w) of a vehicle's linear model [s]."""
    linear = linear_vehicle(vehicle)
    n = len(linear.dofs)
    state = np.block(
        [
            [np.zeros((n, n)), np.eye(n)],
            [
                -np.linalg.solve(linear.mass, linear.stiffness),
                -np.linalg.solve(linear.mass, linear.damping),
            ],
        ]
    )
    return float(np.max(-1.0 / np.linalg.eigvals(state).real))


def fitted_phasor(time: np.ndarray, signal: np.ndarray, frequency: float) -> complex:
    """Complex amplitude F of signal = c0 + Im(F exp(i w t)), by least squares."""
    w = 2 * np.pi * frequency
    basis = np.column_stack([np.ones_like(time), np.cos(w * time), np.sin(w * time)])
    (_, cosine, sine), *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return complex(sine, cosine)


def response_loads(
    vehicle, irregularity: IrregularitySet, frequency: float, start: float, sampling: str
) -> np.ndarray:
    """The condensed loads' phasors (bounce, sway, roll, pitch, yaw) from the linear model's
    frequency response, the car's centre at ``start`` [m] at t = 0 [N, N m]."""
    linear = linear_vehicle(vehicle)
    wheels = vehicle.wheels()
    by_name = {w.name: w for w in wheels}
    inputs = np.zeros(len(linear.inputs), dtype=complex)
    for i, (name, axis) in enumerate(linear.inputs):
        wheel = by_name[name]
        x = start + (wheel.position[0] if sampling == "wheel" else 0.0)
        for u in irregularity.undulations:
            if u.rail == wheel.rail and (u.direction == "lateral") == (axis == "y"):
                inputs[i] += u.amplitude * np.exp(1j * (2 * np.pi * x / u.wavelength + u.phase))
    contact = linear.frequency_response(frequency, inputs)["contact"]
    fz = -np.array([contact[linear.inputs.index((w.name, "z"))] for w in wheels])  # on the track
    fy = -np.array([contact[linear.inputs.index((w.name, "y"))] for w in wheels])
    arm = np.array([w.position for w in wheels]) - np.asarray(vehicle.centre_of_gravity)
    return np.array(
        [
            fz.sum(),
            fy.sum(),
            (fz * arm[:, 1] - fy * arm[:, 2]).sum(),
            -(fz * arm[:, 0]).sum(),
            (fy * arm[:, 0]).sum(),
        ]
    )


def steady_state_against_response(
    vehicle,
    direction: str,
    right_phase: float,
    column: int,
    frequency: float,
    *,
    run_in: float,
    gravity: float = STANDARD_GRAVITY,
    sampling: str = "wheel",
    wavelength: float | None = None,
) -> tuple[complex, complex]:
    """The Exudyn run's fitted steady-state phasor of condensed load ``column`` under a 1 mm
    harmonic undulation at 20 m/s, and the linear model's frequency response (both complex)."""
    wavelength = RESPONSE_SPEED / frequency if wavelength is None else wavelength
    irregularity = harmonic_rails(direction, wavelength, right_phase)
    run = run_on_rigid_deck(
        vehicle,
        irregularity,
        speed=RESPONSE_SPEED,
        start=0.0,
        end=RESPONSE_RECORDED,
        gravity=gravity,
        options=RunOptions(
            run_in=run_in, initial_state="rest", time_step=RESPONSE_STEP, sampling=sampling
        ),
    )
    simulated = fitted_phasor(run.time, run.condensed_loads()[:, column], frequency)
    expected = response_loads(vehicle, irregularity, frequency, run.position[0], sampling)[column]
    return simulated, expected


def _response_checks() -> tuple[list[Check], dict]:
    car = load_vehicle("xia-passenger-car")
    run_in = RESPONSE_RUN_IN * slowest_decay_time(car) * RESPONSE_SPEED
    weight = car.total_mass * STANDARD_GRAVITY
    checks = [
        _relative(
            f"static load of wheel {name}, W / 8", load, weight / 8, "N", WHEEL_LOAD_TOLERANCE
        )
        for name, load in static_wheel_loads(car, gravity=STANDARD_GRAVITY).items()
    ]
    cases = (
        ("vertical", 0.0, "bounce force", 0, 1.334),
        ("lateral", 0.0, "sway force", 1, 1.23),
        ("vertical", math.pi, "roll moment", 2, 0.645),
    )
    for direction, right_phase, label, column, frequency in cases:
        simulated, expected = steady_state_against_response(
            car, direction, right_phase, column, frequency, run_in=run_in
        )
        checks.append(
            Check(
                f"{label} at {frequency} Hz: complex amplitude",
                abs(simulated),
                abs(expected),
                "N" if column < 2 else "N m",
                abs(simulated - expected) / abs(expected),
                RESPONSE_TOLERANCE,
            )
        )
    return checks, {}


# --------------------------------------------------------------------------------------------
# The paper's Table 4, and the second methods of the chain
# --------------------------------------------------------------------------------------------

REACTION_TOLERANCE = 0.03
"""Vertical reactions of the n = 5 case against Table 4 (issue 4's 3 %; the other dynamic rows
depend on the paper's unstated irregularity amplitudes)."""
MODAL_TOLERANCE = 0.005
"""The modal bridge against the FE bridge, Table 4 histories relative to their peaks (issue 10's
0.5 %)."""
CAR_RUN_TOLERANCE = 0.005
"""The fast car run against the 0.25 ms fixed-step reference, contact forces relative to their
peak (issue 10's 0.5 %)."""
PRESCRIBED_WHEELS_TOLERANCE = 1e-4
"""The wheels as their springs' moved ends against wheel nodes held by constraints, the same fine
step, contact forces relative to the largest dynamic one (tests/test_fast_car_run.py: two
discretisations of the same wheel velocity)."""


def _chain_checks() -> tuple[list[Check], dict]:
    scenario = load_scenario("paper-n5")
    fe = run_scenario(scenario, envelopes=False, compare_load_models=True)
    paper = published_column(scenario.meta.reference)
    checks = [
        _relative(
            f"Table 4 n = 5: {name}",
            fe.result.maximum(name).value,
            paper[name],
            "N",
            REACTION_TOLERANCE,
        )
        for name in ("Z reaction node 1", "Z reaction node 2")
    ]
    # the load models compared on the modal bridge (what railbridge run does beside an FE run:
    # tests/test_load_model_comparison.py) against the same comparison on the FE bridge
    modal = run_scenario(
        apply(scenario, {"passage.bridge_model": "modal"}),
        envelopes=False,
        compare_load_models=True,
    )
    checks += comparison_checks(
        fe.load_model_difference(), modal.load_model_difference(), fe.result.units
    )
    curves = {}
    for quantity in TABLE4:
        name = quantity.name
        reference = fe.result.histories[name]
        checks.append(
            _of_peak(
                f"modal against FE bridge: {name}",
                modal.result.histories[name],
                reference,
                fe.result.units[name],
                MODAL_TOLERANCE,
            )
        )
        if name == "vertical bending moment midspan":
            curves["FE bridge"] = (fe.result.time, reference / 1e3)
            curves["modal bridge"] = (modal.result.time, modal.result.histories[name] / 1e3)
    options = scenario.vehicle_run
    arguments = dict(
        speed=scenario.conditions.speed,
        span_length=scenario.bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
    )
    fast = run_train(scenario.train, scenario.irregularities, options=options, **arguments)
    reference_options = dataclasses.replace(options, stepping="fixed", rail_input="table")
    reference = run_train(
        scenario.train, scenario.irregularities, options=reference_options, **arguments
    )
    for run, ref in zip(fast.runs, reference.runs, strict=True):
        for kind in ("vertical_force", "lateral_force"):
            worst = max(
                (
                    _of_peak(
                        f"fast car run against the 0.25 ms reference: {kind.replace('_', ' ')} "
                        f"of wheel {wheel} (the worst wheel)",
                        np.interp(ref.time, run.time, getattr(run, kind)[:, column]),
                        getattr(ref, kind)[:, column],
                        "N",
                        CAR_RUN_TOLERANCE,
                    )
                    for column, wheel in enumerate(ref.wheel_names)
                ),
                key=lambda check: check.error,
            )
            checks.append(worst)
    # the two wheel models at the same fine step, on the symbolic rails
    fixed = {
        wheels: run_train(
            scenario.train,
            scenario.irregularities,
            options=dataclasses.replace(options, stepping="fixed", wheels=wheels),
            **arguments,
        ).runs[0]
        for wheels in ("prescribed", "constrained")
    }
    prescribed, constrained = fixed["prescribed"], fixed["constrained"]
    for kind in ("vertical_force", "lateral_force"):
        static = constrained.static_vertical_force if kind == "vertical_force" else 0.0
        checks.append(
            _of_peak(
                f"prescribed against constrained wheels, 0.25 ms: dynamic {kind.replace('_', ' ')} "
                f"(all wheels, relative to the largest)",
                (getattr(prescribed, kind) - static).ravel(),
                (getattr(constrained, kind) - static).ravel(),
                "N",
                PRESCRIBED_WHEELS_TOLERANCE,
            )
        )
    return checks, curves


def comparison_checks(
    reference: dict[str, dict[str, float]],
    compared: dict[str, dict[str, float]],
    units: dict[str, str],
) -> list[Check]:
    """Every maximum of both load models in ``compared`` against ``reference`` (their
    :meth:`ScenarioRun.load_model_difference`), relative to the larger of the quantity's two
    maxima in the reference; ``units`` each quantity's."""
    checks = []
    for quantity, row in reference.items():
        peak = max(abs(row["condensed"]), abs(row["wheels"]))
        for load_model in ("condensed", "wheels"):
            measured = compared[quantity][load_model]
            checks.append(
                Check(
                    f"load models compared on the modal bridge against the FE bridge: "
                    f"{quantity}, {load_model}",
                    float(measured),
                    float(row[load_model]),
                    units[quantity],
                    float(abs(measured - row[load_model]) / peak),
                    MODAL_TOLERANCE,
                    "of peak",
                )
            )
    return checks


FILTER_TOLERANCE = 1e-10
"""railbridge.signals' filters against scipy.signal's (round-off of the two implementations)."""

THREE_DB_TOLERANCE = 0.01
"""A sine at the low-pass filter's cutoff against 1 / sqrt(2) of its amplitude (the filter's
ripple over the sampled record)."""


def filter_checks() -> tuple[list[Check], dict]:
    """The deck acceleration's low-pass filter and the modal recurrence's recursive filter
    against scipy.signal (``butter``, ``sosfiltfilt`` with even extension, ``lfilter``), and the
    closed-form 3 dB point."""
    from scipy import signal

    from .signals import LOW_PASS_ORDER, butterworth_sections, low_pass, recursive_filter

    step, cutoff = 1.5e-3, 30.0  # the paper's bridge step, EN 1990's counting frequency
    design = cutoff / (np.sqrt(2.0) - 1.0) ** (1.0 / (2 * LOW_PASS_ORDER))
    ours = butterworth_sections(LOW_PASS_ORDER, design, 1.0 / step)
    theirs = signal.butter(LOW_PASS_ORDER, design, fs=1.0 / step, output="sos")
    _, h_ours = signal.sosfreqz(ours, worN=2048, fs=1.0 / step)
    _, h_theirs = signal.sosfreqz(theirs, worN=2048, fs=1.0 / step)
    error = float(np.max(np.abs(h_ours - h_theirs)))
    checks = [
        Check(
            "Butterworth sections' frequency response against scipy.signal.butter's (2048 "
            "frequencies to Nyquist)",
            float(np.max(np.abs(h_ours))),
            float(np.max(np.abs(h_theirs))),
            "-",
            error,
            FILTER_TOLERANCE,
            "absolute",
        )
    ]
    values = np.random.default_rng(11).standard_normal((7000, 4)).cumsum(axis=0)
    filtered = signal.sosfiltfilt(theirs, values, axis=0, padtype="even")
    checks.append(
        _of_peak(
            "low-pass of a random walk (7000 steps, 4 columns) against scipy.signal.sosfiltfilt",
            low_pass(values, step, cutoff).ravel(),
            filtered.ravel(),
            "-",
            FILTER_TOLERANCE,
        )
    )
    numerator, denominator = [0.0, 0.3, 0.2], [1.0, -1.8, 0.85]  # a lightly damped mode
    checks.append(
        _of_peak(
            "recursive filter (the modal recurrence's) against scipy.signal.lfilter",
            recursive_filter(numerator, denominator, values[:, 0]),
            signal.lfilter(numerator, denominator, values[:, 0]),
            "-",
            FILTER_TOLERANCE,
        )
    )
    time = np.arange(0.0, 20.0, 1e-3)
    middle = slice(time.size // 4, 3 * time.size // 4)
    at_cutoff = low_pass(np.sin(2 * np.pi * cutoff * time), 1e-3, cutoff)
    checks.append(
        _relative(
            "low-pass: a sine at the cutoff keeps 1 / sqrt(2) of its amplitude",
            float(np.max(np.abs(at_cutoff[middle]))),
            1.0 / np.sqrt(2.0),
            "-",
            THREE_DB_TOLERANCE,
        )
    )
    return checks, {}


RECURRENCE_TOLERANCE = 1e-9
"""Newmark's recurrence against Exudyn's Newmark and against the trapezoidal rule's poles
(round-off)."""


def _recurrence_checks() -> tuple[list[Check], dict]:
    from .bridge.modal_passage import (
        exudyn_newmark,
        modal_basis,
        newmark_filter,
        newmark_recurrence,
    )
    from .loads.moving_loads import ElementLoads

    scenario = apply(load_scenario("paper-n5"), {"passage.bridge_model": "modal"})
    run = run_scenario(scenario, envelopes=False)
    response = run.passage.response
    basis = modal_basis(run.beam, scenario.passage.cutoff_frequency)
    alpha, beta = response.damping
    omega = basis.omega
    damping = alpha + beta * omega**2
    _, _, denominator = newmark_filter(omega, damping, response.time_step)
    zeta = damping / (2 * omega)
    lam = -zeta * omega + 1j * omega * np.sqrt(1 - zeta.astype(complex) ** 2)
    expected = (1 + lam * response.time_step / 2) / (1 - lam * response.time_step / 2)
    worst = max(
        float(np.min(np.abs(np.roots(denominator[m]) - expected[m])) / abs(expected[m]))
        for m in range(omega.size)
    )
    checks = [
        Check(
            f"poles of the recurrence, the worst of {omega.size} modes",
            worst,
            0.0,
            "-",
            worst,
            RECURRENCE_TOLERANCE,
            "relative",
        )
    ]
    loads = ElementLoads.of(run.beam, run.passage.moving_loads, "consistent").products(
        basis.modes.shapes.T
    )
    exudyn = exudyn_newmark(loads, omega, damping, response.time_step)
    ours = newmark_recurrence(loads, omega, damping, response.time_step)
    for index, label in ((0, "modal coordinates"), (1, "modal velocities")):
        reference = exudyn[index].ravel()
        checks.append(
            _of_peak(
                f"recurrence against Exudyn's Newmark, paper n = 5: {label}",
                ours[index].ravel(),
                reference,
                "-",
                RECURRENCE_TOLERANCE,
            )
        )
    return checks, {}


# --------------------------------------------------------------------------------------------
# HSLM-A and the simple span
# --------------------------------------------------------------------------------------------

CALDINTAV_A1_HEAD = [0.0, 3.0, 14.0, 17.0, 20.525, 22.525, 35.7625, 37.7625, 53.7625]
CALDINTAV_A1_TAIL = [361.7625, 375.0, 377.0, 380.525, 383.525, 394.525, 397.525]
"""HSLM-A1's first and last axles [m]: UPM's caldintav v3.0, ``trains/a01.def`` (an open
implementation of EN 1991-2 with full axle lists)."""
HSLM_LENGTHS = {
    1: 397.525,
    2: 398.525,
    3: 397.525,
    4: 394.525,
    5: 389.525,
    6: 382.525,
    7: 397.525,
    8: 387.525,
    9: 375.525,
    10: 388.525,
}
"""First to last axle of HSLM-A1 ... A10 [m], from the axle lists of caldintav and
SincBridgeDynamics.jl (the research notes in shared/CODES.md)."""
HSLM_WEIGHTS_KN = {
    1: 8500,
    2: 9600,
    3: 8280,
    4: 8360,
    5: 7140,
    6: 7200,
    7: 7600,
    8: 7220,
    9: 7560,
    10: 7560,
}
"""Total weights of HSLM-A1 ... A10 [kN], (2 N + 14) P from Table 6.3."""


HSLM_PASSAGE_TOLERANCE = 0.005
"""The simple span's passage against the exact modal superposition (issue 12's 0.5 %)."""
HSLM_SPAN = SimpleSpan(
    span_length=20.0, first_frequency=5.0, mass_per_length=15_000.0, damping_ratio=0.01
)
"""The span of the HSLM checks: 20 m, 5 Hz, 15 t/m, 1 %."""


def exact_modal_superposition(
    span, train, speed: float, modes: int, step: float, rayleigh=None, time_after: float = 0.0
):
    """Mid-span deflection and acceleration of a simple span under a train of moving forces, by
    exact integration of each mode (the matrix exponential of the mode's equation augmented with
    a load linear over each step): a modal superposition independent of
    :func:`railbridge.bridge.simple_span.simple_span_passage` (its Newmark recurrence).

    ``rayleigh`` (alpha [1/s], beta [s]) damps mode j by alpha + beta omega_j^2 instead of the
    span's ratio."""
    length = span.span_length
    time = np.arange(0.0, (length + train.length) / speed + time_after + step / 2, step)
    x = speed * time[:, None] - train.positions[None, :]
    inside = (x >= 0) & (x <= length)
    orders = np.arange(1, modes + 1)
    omega = 2 * math.pi * span.first_frequency * orders**2
    if rayleigh is None:
        zeta = np.full(modes, span.damping_ratio)
    else:
        zeta = (rayleigh[0] / omega + rayleigh[1] * omega) / 2
    # modal loads, (n_t, modes)
    shapes = np.sin(np.pi * orders[None, None, :] * x[..., None] / length)
    load = np.einsum("tk,tkj->tj", np.where(inside, train.loads, 0.0), shapes) / (
        span.mass_per_length * length / 2
    )
    transitions = []
    for w, z in zip(omega, zeta, strict=True):
        system = np.zeros((4, 4))
        system[:2, :2] = [[0.0, 1.0], [-(w**2), -2 * z * w]]
        system[1, 2] = 1.0  # the load p = p_i + s t
        system[2, 3] = 1.0
        transitions.append(scipy.linalg.expm(system * step))
    transition = np.array(transitions)  # (modes, 4, 4)
    a11, a12 = transition[:, 0, 0], transition[:, 0, 1]
    a21, a22 = transition[:, 1, 0], transition[:, 1, 1]
    g1, h1 = transition[:, 0, 2], transition[:, 0, 3]
    g2, h2 = transition[:, 1, 2], transition[:, 1, 3]
    q = np.zeros_like(load)
    v = np.zeros_like(load)
    slope = np.diff(load, axis=0) / step
    for i in range(time.size - 1):
        q[i + 1] = a11 * q[i] + a12 * v[i] + g1 * load[i] + h1 * slope[i]
        v[i + 1] = a21 * q[i] + a22 * v[i] + g2 * load[i] + h2 * slope[i]
    phi = np.sin(orders * np.pi / 2)
    displacement = q @ phi
    acceleration = (load - 2 * zeta * omega * v - omega**2 * q) @ phi
    return displacement, acceleration


def _hslm_checks() -> tuple[list[Check], dict]:
    checks = []
    a1 = hslm_a(1).positions
    listed = np.array(CALDINTAV_A1_HEAD + CALDINTAV_A1_TAIL)
    ours = np.concatenate([a1[: len(CALDINTAV_A1_HEAD)], a1[-len(CALDINTAV_A1_TAIL) :]])
    deviation = float(np.max(np.abs(ours - listed)))
    checks.append(
        Check(
            "HSLM-A1 axles against caldintav's list",
            deviation,
            0.0,
            "m",
            deviation,
            1e-9,
            "absolute",
        )
    )
    for number, train in enumerate(hslm_a_trains(), start=1):
        checks.append(
            _relative(
                f"HSLM-A{number}: first to last axle",
                train.length,
                HSLM_LENGTHS[number],
                "m",
                1e-12,
            )
        )
        checks.append(
            _relative(
                f"HSLM-A{number}: total weight",
                train.total_load,
                HSLM_WEIGHTS_KN[number] * 1e3,
                "N",
                1e-12,
            )
        )
    curves = {}
    for number, speed in ((1, 90.0), (4, 105.0), (9, 70.0)):
        train = hslm_a(number)
        response = simple_span_passage(HSLM_SPAN, train, speed, modes=3)
        displacement, acceleration = exact_modal_superposition(
            HSLM_SPAN, train, speed, 3, response.time[1] / 5
        )
        label = f"HSLM-A{number} at {speed * 3.6:.0f} km/h, 3 modes"
        for name, ours_, reference in (
            ("displacement", response.displacement, displacement),
            ("acceleration", response.acceleration, acceleration),
        ):
            checks.append(
                _relative(
                    f"{label}: peak mid-span {name}",
                    float(np.max(np.abs(ours_))),
                    float(np.max(np.abs(reference))),
                    "m" if name == "displacement" else "m/s^2",
                    HSLM_PASSAGE_TOLERANCE,
                )
            )
        if number == 4:
            fine = np.arange(displacement.size) * response.time[1] / 5
            curves["railbridge HSLM-A4, 378 km/h (resonance)"] = (
                response.time,
                response.acceleration,
            )
            curves["exact modal superposition"] = (fine, acceleration)
    return checks, curves


DER_TOLERANCE = 0.05
"""DER (a simplified method) against the time integration of the first mode at resonance: an
approximation; the test records the measured band."""


def _simplified_checks(method: str, estimate: Callable, tolerance: float) -> list[Check]:
    """A simplified method's peak mid-span acceleration at each HSLM-A train's resonance
    n_0 D against the first mode's time integration on the HSLM span."""
    checks = []
    for number in sorted(HSLM_A):
        train = hslm_a(number)
        speed = HSLM_SPAN.first_frequency * HSLM_A[number][1]
        integrated = float(
            np.max(np.abs(simple_span_passage(HSLM_SPAN, train, speed, modes=1).acceleration))
        )
        checks.append(
            _relative(
                f"HSLM-A{number} at its resonance n_0 D = {speed * 3.6:.0f} km/h: {method} "
                f"against the first mode's time integration",
                estimate(HSLM_SPAN, train, speed),
                integrated,
                "m/s^2",
                tolerance,
            )
        )
    return checks


def _der_checks() -> tuple[list[Check], dict]:
    from .codes.simplified import der_acceleration

    return _simplified_checks("DER", der_acceleration, DER_TOLERANCE), {}


LIR_TOLERANCE = 0.12
"""LIR (a simplified method) against the time integration of the first mode at resonance: an
approximation, mostly on the safe side; the test records the measured band."""


def _lir_checks() -> tuple[list[Check], dict]:
    from .codes.simplified import lir_acceleration

    return _simplified_checks("LIR", lir_acceleration, LIR_TOLERANCE), {}


CLAMPED_PINNED_ROOT = 3.926602312
"""lambda L of the first mode of a clamped-pinned Euler-Bernoulli beam (Blevins, table 8-1)."""

MULTI_SPAN_TOLERANCE = 0.005
"""Frequencies of the continuous beam [-] (the reactions: round-off, 1e-9)."""


def three_moment_reactions(
    force: float, position: float, first: float, second: float
) -> tuple[float, float, float]:
    """Reactions (start, pier, end) [N] of a beam continuous over two spans under a downward
    force at ``position`` from the start of the first span, by Clapeyron's three-moment
    equation: the pier moment M_B = -P a (L1^2 - a^2) / (2 L1 (L1 + L2)) (Timoshenko and Young,
    Theory of Structures, 1965, 10.3)."""
    moment = -force * position * (first**2 - position**2) / (2 * first * (first + second))
    start = force * (first - position) / first + moment / first
    end = moment / second
    return start, force - start - end, end


def _multi_span_checks() -> tuple[list[Check], dict]:
    bridge = load_bridge("box-girder-2x18m")
    model = beam_model(bridge)
    section, length = bridge.section, 18.0
    stiffness = bridge.material.elastic_modulus * section.vertical_bending_inertia
    speed = math.sqrt(stiffness / section.mass_per_length) / (2 * math.pi)
    vertical = beam_modes(model, 12).family("vertical bending")
    checks = [
        _relative(
            "two equal spans: vertical bending 1 (antisymmetric: a pinned span)",
            vertical[0],
            (math.pi / length) ** 2 * speed,
            "Hz",
            MULTI_SPAN_TOLERANCE,
        ),
        _relative(
            "two equal spans: vertical bending 2 (symmetric: a clamped-pinned span)",
            vertical[1],
            (CLAMPED_PINNED_ROOT / length) ** 2 * speed,
            "Hz",
            MULTI_SPAN_TOLERANCE,
        ),
    ]
    force, position = 500e3, 6.0
    node = int(np.argmin(np.abs(model.node_positions - position))) + 1
    loads = np.zeros(model.number_of_dofs)
    loads[model.dof(node, "uz")] = -force
    reactions = model.reactions(model.static_solution(loads), loads)
    expected = three_moment_reactions(force, position, length, length)
    for name, value in zip(("start uz", "pier 1 uz", "end uz"), expected, strict=True):
        checks.append(
            _relative(
                f"500 kN at 6 m: reaction {name} (three-moment equation)",
                reactions[name],
                value,
                "N",
                1e-9,
            )
        )
    return checks, {}


INTERACTION_BEAM = (25.0, 2.87e9, 2.9, 2303.0)
"""Yang and Yau's (1997) beam: L [m], E [N/m^2], I [m^4], m [kg/m]."""
INTERACTION_VEHICLE = (5750.0, 1595e3)
"""Their sprung mass: M [kg], k [N/m]; at 100 km/h, ten modes."""
INTERACTION_TOLERANCE = 0.005
"""The issue's 0.5 % (measured 6e-7 on the deflection, 2.5e-6 on the acceleration)."""


def _modal_shapes(beam, x, modes, derivative=0):
    j = np.arange(1, modes + 1) * math.pi / beam.span_length
    if derivative == 0:
        return np.sin(j * x)
    if derivative == 1:
        return j * np.cos(j * x)
    return -(j**2) * np.sin(j * x)


def sprung_mass_ode(beam, vehicle, speed, modes, samples=20001):
    """The sprung mass crossing a simply supported beam as first-order ODEs on the beam's
    closed-form modes, integrated by ``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-10),
    independently of Exudyn: F = M g + k (z_w - z_m) + c (z_w' - z_m'), z_w = phi(V t) . q,
    -F phi_j(V t) on mode j. Returns (mid-span deflection, vehicle acceleration) on
    ``samples`` times from 0 to L / V."""
    from scipy.integrate import solve_ivp

    omega = beam.angular_frequencies(modes)
    modal_mass = beam.mass_per_length * beam.span_length / 2
    weight = vehicle.mass * STANDARD_GRAVITY
    k, c = vehicle.stiffness, vehicle.damping

    def rates(t, y):
        q, dq, z, dz = y[:modes], y[modes : 2 * modes], y[-2], y[-1]
        x = speed * t
        phi, slope = _modal_shapes(beam, x, modes), _modal_shapes(beam, x, modes, 1)
        zw, dzw = phi @ q, phi @ dq + speed * slope @ q
        force = weight + k * (zw - z) + c * (dzw - dz)
        ddq = (
            -modal_mass * omega**2 * q
            - 2 * beam.damping_ratio * omega * modal_mass * dq
            - force * phi
        ) / modal_mass
        return np.concatenate([dq, ddq, [dz, (force - weight) / vehicle.mass]])

    end = beam.span_length / speed
    solution = solve_ivp(
        rates,
        (0.0, end),
        np.zeros(2 * modes + 2),
        method="DOP853",
        rtol=1e-10,
        atol=1e-13,
        dense_output=True,
        max_step=end / 2000,
    )
    t = np.linspace(0.0, end, samples)
    y = solution.sol(t)
    deflection = _modal_shapes(beam, beam.span_length / 2, modes) @ y[:modes]
    acceleration = np.array([rates(ti, yi)[-1] for ti, yi in zip(t, y.T, strict=True)])
    return deflection, acceleration


def moving_mass_ode(beam, mass, speed, modes, samples=20001):
    """A mass riding on the beam (the stiff-suspension limit): (m_b I + M phi phi^T) q'' =
    -K q - phi (M g + M (2 V phi' . q' + V^2 phi'' . q)), by ``solve_ivp``; the mid-span
    deflection on ``samples`` times from 0 to L / V."""
    from scipy.integrate import solve_ivp

    omega = beam.angular_frequencies(modes)
    modal_mass = beam.mass_per_length * beam.span_length / 2
    weight = mass * STANDARD_GRAVITY

    def rates(t, y):
        q, dq = y[:modes], y[modes:]
        x = speed * t
        phi = _modal_shapes(beam, x, modes)
        slope, curve = _modal_shapes(beam, x, modes, 1), _modal_shapes(beam, x, modes, 2)
        matrix = modal_mass * np.eye(modes) + mass * np.outer(phi, phi)
        right = -modal_mass * omega**2 * q - phi * (
            weight + mass * (2 * speed * slope @ dq + speed**2 * curve @ q)
        )
        return np.concatenate([dq, np.linalg.solve(matrix, right)])

    end = beam.span_length / speed
    solution = solve_ivp(
        rates,
        (0.0, end),
        np.zeros(2 * modes),
        method="DOP853",
        rtol=1e-10,
        atol=1e-13,
        dense_output=True,
        max_step=end / 2000,
    )
    t = np.linspace(0.0, end, samples)
    return _modal_shapes(beam, beam.span_length / 2, modes) @ solution.sol(t)[:modes]


def coupled_vehicle_ode(
    beam, vehicle, speed, modes, samples=4001, offsets=(0.0,), irregularities=None
):
    """Any vehicle's linear model (:func:`railbridge.vehicles.linear.linear_vehicle`, numpy, no
    Exudyn) coupled to a simply supported beam's closed-form modes, integrated by ``solve_ivp``
    (DOP853, rtol 1e-8): the wheels' vertical inputs z_i = phi(x_i(t)) . q (their lateral ones
    zero), each car M q'' + C q' + K q = C_w w' + K_w w about its static equilibrium, the beam
    loaded by each wheel's contact force Q_0i + f_i (its static load and the dynamic part of
    the linear model) through -phi(x_i). Cars at ``offsets`` behind the first (a train). With
    ``irregularities`` (undulations only), each wheel's inputs add its rail's vertical and
    lateral irregularity at its position, their rates by central differences. Integrated piece
    by piece between the kinks of the inputs (a wheel at 0 or L, at an undulation's start or
    end), so that no step straddles one. The front wheel enters at t = 0. Returns (time,
    mid-span deflection, the first car's carbody vertical acceleration, the contact forces
    (n_t, wheels of every car))."""
    from scipy.integrate import solve_ivp

    from .vehicles.assembly import static_wheel_loads
    from .vehicles.linear import linear_vehicle

    linear = linear_vehicle(vehicle)
    wheels = vehicle.wheels()
    cars = len(offsets)
    local = np.array([w.position[0] - offset for offset in offsets for w in wheels])
    shift = (local - local.max()).reshape(cars, len(wheels))
    static = static_wheel_loads(vehicle, gravity=STANDARD_GRAVITY)
    loads = np.array([static[w.name] for w in wheels])
    vertical = np.array([linear.inputs.index((w.name, "z")) for w in wheels])
    sideways = np.array([linear.inputs.index((w.name, "y")) for w in wheels])
    rails = [w.rail for w in wheels]
    one = len(linear.dofs)
    n = one * cars
    omega = beam.angular_frequencies(modes)
    modal_mass = beam.mass_per_length * beam.span_length / 2
    mass_inverse = np.linalg.inv(linear.mass)
    d_q, k_q, d_w, k_w = linear.contact_matrices
    carbody = linear.dofs.index(("carbody", "z"))
    inputs = len(linear.inputs)

    def shapes(x, derivative=0):
        j = np.arange(1, modes + 1) * math.pi / beam.span_length
        on = ((x >= 0.0) & (x <= beam.span_length))[:, None]
        value = np.sin(np.outer(x, j)) if derivative == 0 else j * np.cos(np.outer(x, j))
        return np.where(on, value, 0.0)

    def parts(t, y):
        # every car at once: q (cars, dofs), the wheel inputs w (cars, inputs)
        q = y[:n].reshape(cars, one)
        dq = y[n : 2 * n].reshape(cars, one)
        b, db = y[2 * n : 2 * n + modes], y[2 * n + modes :]
        x = speed * t + shift
        phi = shapes(x.ravel()).reshape(cars, len(wheels), modes)
        slope = shapes(x.ravel(), 1).reshape(cars, len(wheels), modes)
        w, dw = np.zeros((cars, inputs)), np.zeros((cars, inputs))
        w[:, vertical] = phi @ b
        dw[:, vertical] = phi @ db + speed * slope @ b
        if irregularities is not None:
            step = 1e-7
            for rail in ("left", "right"):
                on = np.array([k for k, name in enumerate(rails) if name == rail], dtype=int)
                if on.size == 0:
                    continue
                at = x[:, on]
                for direction, columns in (("vertical", vertical), ("lateral", sideways)):
                    value = irregularities.rail(rail, direction, at)
                    ahead = irregularities.rail(rail, direction, at + step)
                    behind = irregularities.rail(rail, direction, at - step)
                    w[:, columns[on]] += value
                    dw[:, columns[on]] += speed * (ahead - behind) / (2 * step)
        force = (
            -dq @ linear.damping.T
            - q @ linear.stiffness.T
            + dw @ linear.input_damping.T
            + w @ linear.input_stiffness.T
        )
        contact = (-(dq @ d_q.T + q @ k_q.T) + (dw @ d_w.T + w @ k_w.T))[:, vertical] + loads
        ddb = (-modal_mass * omega**2 * b - np.einsum("cw,cwm->m", contact, phi)) / modal_mass
        return (force @ mass_inverse.T).ravel(), ddb, contact.ravel()

    def rates(t, y):
        ddq, ddb, _ = parts(t, y)
        return np.concatenate([y[n : 2 * n], ddq, y[2 * n + modes :], ddb])

    end = (beam.span_length - shift.min()) / speed
    places = [0.0, beam.span_length]
    if irregularities is not None:
        for undulation in irregularities.undulations:
            places += [p for p in (undulation.start, undulation.end) if p is not None]
    kinks = sorted(
        {float(t) for p in places for t in ((p - shift.ravel()) / speed) if 0.0 < t < end}
    )
    t = np.linspace(0.0, end, samples)
    y = np.zeros((2 * n + 2 * modes, t.size))
    state, start = np.zeros(2 * n + 2 * modes), 0.0
    for stop in [*kinks, end]:
        piece = solve_ivp(
            rates,
            (start, stop),
            state,
            method="DOP853",
            rtol=1e-8,
            atol=1e-12,
            dense_output=True,
            max_step=end / 4000,
        )
        inside = (t >= start) & (t <= stop)
        y[:, inside] = piece.sol(t[inside])
        state, start = piece.y[:, -1], stop
    middle = np.sin(np.arange(1, modes + 1) * math.pi / 2)
    deflection = middle @ y[2 * n : 2 * n + modes]
    evaluated = [parts(ti, yi) for ti, yi in zip(t, y.T, strict=True)]
    acceleration = np.array([e[0][carbody] for e in evaluated])
    contact = np.array([e[2] for e in evaluated])
    return t, deflection, acceleration, contact


COUPLED_CONTACT_TOLERANCE = 0.025
"""The coupled car's contact forces against the independent solution, of their dynamic range
(tests/test_interaction.py: measured 1.9 %, at the wheels' entry and exit)."""


KINK_WINDOW = 0.01
"""Around a kink of a wheel's input (entering or leaving the deck, an undulation's start) the
contact force jumps and the multipliers smear the jump over a few steps: the contact forces are
compared outside 10 ms either side [s] (inside, 8 % of the dynamic range; outside, 1.5 %)."""


def _coupled_car_comparison(
    label: str,
    *,
    modes: int,
    cutoff: float,
    irregularities: IrregularitySet | None = None,
    time_step: float | None = None,
    kink_window: float = 0.0,
) -> list[Check]:
    """The paper's car coupled to its FE beam's vertical modes up to ``cutoff`` (Exudyn, at
    20 m/s) against its linear model on the first ``modes`` closed-form modes by solve_ivp: the
    peak mid-span deflection, the peak carbody acceleration, and the contact forces of their
    dynamic range, ``kink_window`` [s] away from the inputs' kinks."""
    from .interaction.crossing import coupled_crossing
    from .interaction.deck import beam_deck
    from .vehicles.registry import load_vehicle

    bridge, model = _paper_bridge()
    car = load_vehicle("xia-passenger-car")
    section, span, speed = bridge.section, bridge.geometry.span_length, 20.0
    beam = SimpleSpan.from_stiffness(
        span,
        bridge.material.elastic_modulus * section.vertical_bending_inertia,
        section.mass_per_length,
    )
    time, deflection, acceleration, contact = coupled_vehicle_ode(
        beam, car, speed, modes, irregularities=irregularities
    )
    deck = beam_deck(model, cutoff_frequency=cutoff, families=("vertical bending",))
    result = coupled_crossing(deck, car, speed, irregularities=irregularities, time_step=time_step)
    front = max(w.position[0] for w in car.wheels())
    keep = np.ones(time.size, dtype=bool)
    for wheel in car.wheels():
        for place in (0.0, span):
            keep &= np.abs(time - (place + front - wheel.position[0]) / speed) > kink_window
    forces = np.array([result.contact_forces[w.name] for w in car.wheels()])
    ours = np.array([np.interp(time, result.time, row) for row in forces]).T
    difference = np.where(keep[:, None], np.abs(ours - contact), 0.0)
    index = np.unravel_index(int(np.argmax(difference)), difference.shape)
    away = f", {1e3 * kink_window:g} ms away from the inputs' kinks" if kink_window else ""
    return [
        _relative(
            f"{label}: peak mid-span deflection",
            float(np.max(-result.deflection(span / 2))),
            float(np.max(-deflection)),
            "m",
            INTERACTION_TOLERANCE,
        ),
        _relative(
            f"{label}: peak carbody vertical acceleration",
            float(np.max(np.abs(result.body_accelerations["carbody"]))),
            float(np.max(np.abs(acceleration))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        Check(
            f"{label}: contact forces, of their dynamic range{away}",
            float(ours[index]),
            float(contact[index]),
            "N",
            float(difference[index] / np.max(np.abs(contact - contact[0]))),
            COUPLED_CONTACT_TOLERANCE,
            "of range",
        ),
    ]


def _coupled_car_checks() -> list[Check]:
    return _coupled_car_comparison(
        "the paper's car, coupled, 20 m/s (FE modes, Exudyn, vs the linear car on closed-form "
        "modes, solve_ivp)",
        modes=6,
        cutoff=130.0,
    )


def coupled_irregular_checks() -> list[Check]:
    """The paper's car coupled to its beam's vertical modes to 40 Hz over harmonic rails (3 mm
    vertical on both rails, 2 mm lateral on the left, 5 half waves over 36 m from x = 0), at
    20 m/s, against its linear model on the closed-form modes by solve_ivp."""
    from .parameters.schema import Meta

    rails = IrregularitySet(
        meta=Meta("harmonic rails", "the verification manual"),
        undulations=(
            Undulation("left", "vertical", 3e-3, 36.0, 5.0, 0.0, 0.0, None),
            Undulation("right", "vertical", 3e-3, 36.0, 5.0, 0.0, 0.0, None),
            Undulation("left", "lateral", 2e-3, 36.0, 5.0, 0.0, 0.0, None),
        ),
        notches=(),
    )
    return _coupled_car_comparison(
        "the paper's car on harmonic rails, coupled",
        modes=3,
        cutoff=40.0,
        irregularities=rails,
        time_step=2.5e-4,
        kink_window=KINK_WINDOW,
    )


def _interaction_checks() -> tuple[list[Check], dict]:
    from .interaction.sprung_mass import MovingOscillator, sprung_mass_crossing

    length, modulus, inertia, mass = INTERACTION_BEAM
    beam = SimpleSpan.from_stiffness(length, modulus * inertia, mass)
    vehicle = MovingOscillator(*INTERACTION_VEHICLE)
    speed, modes = 100 / 3.6, 10
    result = sprung_mass_crossing(beam, vehicle, speed, modes=modes)
    summary = result.summary()
    deflection, acceleration = sprung_mass_ode(beam, vehicle, speed, modes)
    soft = MovingOscillator(vehicle.mass, vehicle.mass * (2 * math.pi * 0.05) ** 2)
    soft_summary = sprung_mass_crossing(beam, soft, speed, modes=modes).summary()
    stiff = sprung_mass_crossing(beam, MovingOscillator(vehicle.mass, 1e11), speed, modes=modes)
    moving_mass = moving_mass_ode(beam, vehicle.mass, speed, modes)
    checks = [
        _relative(
            "sprung mass, 100 km/h: peak mid-span deflection (coupled Exudyn vs solve_ivp)",
            summary["peak_midspan_deflection_m"],
            float(np.max(-deflection)),
            "m",
            INTERACTION_TOLERANCE,
        ),
        _relative(
            "sprung mass, 100 km/h: peak vehicle acceleration (coupled Exudyn vs solve_ivp)",
            summary["peak_vehicle_acceleration_m_s2"],
            float(np.max(np.abs(acceleration))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        _relative(
            "a 0.05 Hz suspension: peak deflection against the moving force (Fryba)",
            soft_summary["peak_midspan_deflection_m"],
            soft_summary["moving_force_peak_midspan_deflection_m"],
            "m",
            INTERACTION_TOLERANCE,
        ),
        _relative(
            "a 1e11 N/m suspension: peak deflection against the moving mass (solve_ivp)",
            stiff.summary()["peak_midspan_deflection_m"],
            float(np.max(-moving_mass)),
            "m",
            INTERACTION_TOLERANCE,
        ),
    ]
    checks += _coupled_car_checks() + coupled_irregular_checks()
    checks += coupled_scenario_checks("modal") + coupled_scenario_checks("fe")
    checks += coupled_notch_checks()
    curves = {
        "railbridge coupled (Exudyn)": (result.position, 1e3 * result.midspan_deflection),
        "solve_ivp": (
            np.linspace(0.0, beam.span_length, deflection.size),
            1e3 * deflection,
        ),
        "railbridge moving force (uncoupled)": (
            result.position,
            1e3 * result.moving_force_midspan_deflection,
        ),
    }
    return checks, curves


LM71_GROUP = (-2.4, -0.8, 0.8, 2.4)
"""LM71's four forces about the group's centre [m] (EN 1991-2 Figure 6.1), written out."""
LM71_CLEAR = 3.2
"""From the group's centre to the start of its distributed load [m]."""
LM71_TOLERANCE = 2e-3
"""The static checks under LM71 against the closed forms (the group moved in 0.1 m steps)."""


def lm71_brute_force(line: Callable[[float], float], span: float, sign: float = 1.0) -> float:
    """The largest ``sign`` x effect of LM71 (250 kN x 4 at 1.6 m, 80 kN/m on either side from
    0.8 m outside) on a deck [0, span] with the influence line ``line`` (per N downward): the
    group at 1 cm steps, the distributed load integrated by quad wherever it adds."""
    from scipy.integrate import quad

    best = -math.inf
    for centre in np.arange(-LM71_CLEAR, span + LM71_CLEAR + 1e-9, 0.01):
        total = sign * sum(
            250e3 * line(centre + a) for a in LM71_GROUP if 0.0 <= centre + a <= span
        )
        for a, b in ((0.0, centre - LM71_CLEAR), (centre + LM71_CLEAR, span)):
            if b > a:
                total += 80e3 * quad(lambda x: max(sign * line(x), 0.0), a, b, limit=200)[0]
        best = max(best, total)
    return sign * best


def phi3_written_out(length: float) -> float:
    """EN 1991-2 eq. (6.5): 2.16 / (sqrt(L) - 0.2) + 0.73 within [1, 2]."""
    return min(max(2.16 / (math.sqrt(length) - 0.2) + 0.73, 1.0), 2.0)


def lm71_checks() -> tuple[list[Check], dict]:
    """The static checks under LM71 (:func:`railbridge.codes.lm71.lm71_check`) on the paper's deck
    against the closed forms and the brute force: the mid-span deflection (the simply supported
    Euler-Bernoulli influence line), the twist over 3 m (a bar held against twist at both ends)
    and the worst arrangement on a line of both signs."""
    from .codes.lm71 import lm71_check, lm71_extreme

    bridge = load_bridge("box-girder-36m")
    span, eccentricity = bridge.geometry.span_length, bridge.geometry.track_eccentricity
    bending = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    torsion = bridge.material.shear_modulus * bridge.section.torsion_constant
    check = lm71_check(bridge, 300 / 3.6)
    phi = phi3_written_out(span)

    def deflection(a: float) -> float:
        a = min(a, span - a)
        return a * (3 * span**2 - 4 * a**2) / (48 * bending) if a >= 0 else 0.0

    def rotation(x: float, a: float) -> float:
        if not 0 <= a <= span:
            return 0.0
        return -eccentricity * (x * (span - a) if x <= a else a * (span - x)) / (torsion * span)

    twist = max(
        abs(
            lm71_brute_force(
                lambda a, x0=x0: 1.5 * (rotation(x0 + 3, a) - rotation(x0, a)), span, s
            )
        )
        for x0 in (0.0, span - 3.0)
        for s in (1.0, -1.0)
    )
    stations = np.linspace(0.0, 40.0, 401)

    def sine(x: float) -> float:
        return math.sin(2 * math.pi * x / 40.0) * 1e-9

    largest, least = lm71_extreme(stations, np.array([[sine(x) for x in stations]]), step=0.01)
    label = "LM71 x Phi3 on the paper's 36 m deck"
    checks = [
        _relative(
            f"{label}: mid-span deflection against the closed-form influence line",
            check.deflections[0],
            lm71_brute_force(deflection, span) * phi,
            "m",
            LM71_TOLERANCE,
        ),
        _relative(
            f"{label}: twist over 3 m against the closed-form torsion of the deck",
            check.twist,
            twist * phi,
            "m",
            LM71_TOLERANCE,
        ),
        _relative(
            "LM71's worst arrangement on a line of both signs: the largest effect against the "
            "brute force",
            float(largest[0]),
            lm71_brute_force(sine, 40.0, 1.0),
            "-",
            LM71_TOLERANCE,
        ),
        _relative(
            "LM71's worst arrangement on a line of both signs: the least effect against the "
            "brute force",
            float(least[0]),
            lm71_brute_force(sine, 40.0, -1.0),
            "-",
            LM71_TOLERANCE,
        ),
    ]
    return checks, {}


def _exact_passage_rows(
    bridge: Bridge,
    model: BeamModel,
    damping: tuple[Any, float, float, float],
    train: Any,
    speeds: np.ndarray,
    where: str,
) -> tuple[Any, list[Check]]:
    """The check's sweep of ``train`` over ``speeds`` on a simply supported beam deck, and its
    peak mid-span deflection and acceleration at each speed against the closed-form modes'
    superposition integrated exactly with the same Rayleigh damping (``damping``: the check's
    Rayleigh coefficients, n_0, the counting frequency and the ratio)."""
    from .codes.dynamic_check import STEPS_PER_PERIOD, TIME_AFTER, train_sweep

    rayleigh, first, counting, ratio = damping
    span = bridge.geometry.span_length
    sweep = train_sweep(
        (
            model,
            train,
            speeds,
            rayleigh,
            counting,
            bridge.geometry.track_eccentricity,
            np.array([]),
            [span / 2],
        )
    )
    simple = SimpleSpan(span, first, bridge.section.mass_per_length, ratio)
    step = 1.0 / (STEPS_PER_PERIOD * counting) / 3
    coefficients = (rayleigh.alpha, rayleigh.beta)
    checks = []
    for index, speed in enumerate(speeds):
        displacement, _ = exact_modal_superposition(
            simple, train, speed, 9, step, coefficients, TIME_AFTER
        )
        _, acceleration = exact_modal_superposition(
            simple, train, speed, 3, step, coefficients, TIME_AFTER
        )
        label = f"{train.name} at {speed * 3.6:.0f} km/h {where}"
        checks.append(
            _relative(
                f"{label}: peak mid-span deflection",
                float(sweep.displacement[index]),
                float(np.max(np.abs(displacement))),
                "m",
                HSLM_PASSAGE_TOLERANCE,
            )
        )
        checks.append(
            _relative(
                f"{label}: peak mid-span acceleration (modes to {counting:.3g} Hz)",
                float(sweep.midspan_acceleration[index]),
                float(np.max(np.abs(acceleration))),
                "m/s^2",
                HSLM_PASSAGE_TOLERANCE,
            )
        )
    return sweep, checks


def en1991_checks() -> tuple[list[Check], dict]:
    """The EN 1991-2 check's passage on the paper's deck (its FE beam's modes to 700 Hz, the
    static correction, the modes to the counting frequency for the acceleration) against the
    exactly integrated superposition of the closed-form modes, with the same Rayleigh damping;
    its static deflection against the point-load formula."""
    from .codes.dynamic_check import check_damping

    bridge = load_bridge("box-girder-36m")
    model = beam_model(bridge)
    damping, first, counting = check_damping(model, 0.01)
    train = hslm_a(1)
    speeds = np.array([50.0, 59.75, 80.0])  # 59.75 m/s: the resonance n_0 D = 3.32 x 18
    sweep, checks = _exact_passage_rows(
        bridge, model, (damping, first, counting, 0.01), train, speeds, "on the paper's deck"
    )
    span = bridge.geometry.span_length
    stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    heads = np.linspace(0.0, span + train.length, 20_000)
    where = heads[:, None] - train.positions[None, :]
    loads = np.where((where >= 0) & (where <= span), train.loads, 0.0)
    static = float(np.max(point_load_deflection(span / 2, where, loads, span, stiffness)))
    checks.append(
        _relative(
            "HSLM-A1's largest static mid-span deflection, P b x (L^2 - b^2 - x^2) / 6 L E I",
            sweep.static_displacement,
            static,
            "m",
            HSLM_PASSAGE_TOLERANCE,
        )
    )
    return checks, {}


def short_span_bridge(span: float = 6.0) -> Bridge:
    """The 18 m box girder's material on a short slab-like span (I = 0.05 m^4, 10 t/m: about
    15 Hz at 6 m), 0.5 m elements: a simply supported span under 7 m, which EN 1991-2 Table 6.4
    checks with HSLM-B. Not a published bridge."""
    bridge = load_bridge("box-girder-18m")
    geometry = dataclasses.replace(
        bridge.geometry, span_length=span, number_of_elements=round(span / 0.5)
    )
    section = dataclasses.replace(
        bridge.section, vertical_bending_inertia=0.05, mass_per_length=10_000.0
    )
    return dataclasses.replace(bridge, geometry=geometry, section=section)


HSLM_B_EXAMPLE = (10, 3.0)
"""The HSLM-B of the verification (N [-], d [m]): an example, not the standard's figure's
values for the span."""


def hslm_b_checks() -> tuple[list[Check], dict]:
    """HSLM-B through the check's passage on a 6 m span (:func:`short_span_bridge`, 2 %
    damping), at its resonance n_0 d and 1.4 times it, against the closed-form simply supported
    modes' superposition integrated exactly with the same Rayleigh damping."""
    from .codes.dynamic_check import check_damping

    bridge = short_span_bridge()
    model = beam_model(bridge)
    ratio = 0.02
    damping, first, counting = check_damping(model, ratio)
    count, spacing = HSLM_B_EXAMPLE
    speeds = np.array([first * spacing, 1.4 * first * spacing])
    _, checks = _exact_passage_rows(
        bridge,
        model,
        (damping, first, counting, ratio),
        hslm_b(count, spacing),
        speeds,
        f"on a {bridge.geometry.span_length:g} m span",
    )
    return checks, {}


QUASI_STATIC_TOLERANCE = 0.01
"""The quasi-static column of Table 4 (issue 5's 1 %)."""
QUASI_STATIC_BY_MAGNITUDE = (
    "horizontal bending moment midspan",
    "Y reaction node 1",
    "Y reaction node 2",
)
"""Rows compared by magnitude: the nosing force acts either way, and the paper's signs of these
rows fit no single direction (tests/test_published_table4_quasistatic.py)."""
QUASI_STATIC_KNOWN = {
    "vertical displacement midspan": (
        "the paper's named position (cars at 29.5 m and 7.0 m) gives 29.16 + 9.81 mm in "
        "Euler-Bernoulli statics; its -38.35 mm is what one car over mid-span gives (38.31 mm), "
        "while the statically determinate rows match to 0.01 %"
    )
}
"""Differences found and explained (the test marks the row an expected failure)."""


def _quasi_static_checks() -> tuple[list[Check], dict]:
    from .parameters.catalogue import load_published

    scenario = load_scenario("paper-n5")
    extremes = run_scenario(scenario, envelopes=False).assessment.quasi_static.extremes
    rows = load_published("paper-table4", required={"row": {"result": str}})["row"]
    checks = []
    for row in rows:
        name, expected = row["result"], float(row["quasi_static"])
        measured = extremes[name].value
        if name in QUASI_STATIC_BY_MAGNITUDE:
            measured, expected = abs(measured), abs(expected)
        check = _relative(
            f"Table 4 quasi-static: {name}"
            + (" (magnitude)" if name in QUASI_STATIC_BY_MAGNITUDE else ""),
            measured,
            expected,
            row["unit"],
            QUASI_STATIC_TOLERANCE,
        )
        checks.append(dataclasses.replace(check, known=QUASI_STATIC_KNOWN.get(name, "")))
    return checks, {}


COUPLED_SCENARIO_MODES = 6
"""The closed-form modes of the coupled scenario's oracle: with 3 the carbody's acceleration is
0.7 % (its history 1.9 %) from the FE beam's, whose modal bridge also has the static correction
of the rest; with 6 and 12, 0.015 % and 0.005 % (history 0.07 %); the deflection 0.07 %, 0.018 %,
0.007 % (the paper's two cars at 20 m/s)."""

COUPLED_SCENARIO_CONTACT_TOLERANCE = 0.03
"""The coupled scenario's contact forces against the oracle, of their dynamic range, 20 ms away
from the wheels' entries and exits [-] (measured 1.4-2.0 %: the bridge's step is 2 ms)."""

COUPLED_SCENARIO_KINK_WINDOW = 0.02
"""[s] either side of a wheel entering or leaving the span where the coupled scenario's contact
forces are not compared: their jump is smeared over a bridge step or two (2 ms each)."""


def coupled_scenario(
    cars: int = 2,
    speed: float = 20.0,
    bridge_model: str = "modal",
    undamped: bool = True,
    **passage: Any,
):
    """The paper's n = 5 scenario made comparable with :func:`coupled_vehicle_ode`: ``cars`` of
    its train over its bridge, undamped (or with its damping), the track on the deck's axis,
    smooth rails, every wheel its own load, g = 9.80665 m/s^2, ``interaction = "coupled"``."""
    from .track.irregularities import load_irregularities

    base = load_scenario("paper-n5")
    train = dataclasses.replace(
        base.train,
        composition=dataclasses.replace(
            base.train.composition, number_of_units=1, cars_per_unit=cars
        ),
    )
    damping = base.bridge.damping
    if undamped:
        with warnings.catch_warnings():  # outside the usual range, and meant
            warnings.simplefilter("ignore", RailbridgeWarning)
            damping = dataclasses.replace(damping, damping_ratio=0.0)
    bridge = dataclasses.replace(
        base.bridge,
        geometry=dataclasses.replace(base.bridge.geometry, track_eccentricity=0.0),
        damping=damping,
    )
    options = {
        "bridge_model": bridge_model,
        "interaction": "coupled",
        "load_model": "wheels",
        **passage,
    }
    return dataclasses.replace(
        base,
        train=train,
        bridge=bridge,
        irregularities=load_irregularities("none"),
        conditions=dataclasses.replace(base.conditions, speed=speed, gravity=STANDARD_GRAVITY),
        vehicle_run=dataclasses.replace(base.vehicle_run, sampling="wheel"),
        passage=dataclasses.replace(base.passage, **options),
    )


def coupled_scenario_comparison(
    run: Any, beam_bridge: Any = None
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """A coupled run of :func:`coupled_scenario` and its independent solution
    (:func:`coupled_vehicle_ode` on the closed-form modes of ``beam_bridge``, by default the
    run's own bridge; give the beam when the run's deck is a modes file exported from it), on
    the oracle's times while the first car's run lasts: ``{"deflection" (the train's part at
    mid-span), "acceleration" (the first carbody's), "contact" (every wheel of every car),
    "away" (the times :data:`COUPLED_SCENARIO_KINK_WINDOW` away from a wheel's entry or exit):
    (ours, oracle)}``."""
    scenario = run.scenario
    bridge, train = beam_bridge or scenario.bridge, scenario.train
    vehicle, speed = train.vehicle, scenario.conditions.speed
    span = bridge.geometry.span_length
    beam = SimpleSpan.from_stiffness(
        span,
        bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia,
        bridge.section.mass_per_length,
    )
    time, deflection, acceleration, contact = coupled_vehicle_ode(
        beam, vehicle, speed, COUPLED_SCENARIO_MODES, offsets=train.car_offsets
    )
    front = max(w.position[0] for w in vehicle.wheels())
    head = speed * time - front  # the first car's centre; its front wheel enters at t = 0
    keep = head <= run.train_run.car_run(1).position[-1]
    time, head = time[keep], head[keep]
    uz = run.result.histories["vertical displacement midspan"]
    ours_deflection = np.interp(head, run.result.train_position, uz - uz[0])
    first = run.train_run.car_run(1)
    column = first.dofs.index(("carbody", "z"))
    ours_acceleration = np.interp(head, first.position, first.acceleration[:, column])
    forces = []
    for car, offset in enumerate(train.car_offsets, start=1):
        car_run = run.train_run.car_run(car)
        for k in range(len(car_run.wheel_names)):
            forces.append(np.interp(head - offset, car_run.position, car_run.vertical_force[:, k]))
    wheels_x = np.array([w.position[0] - o for o in train.car_offsets for w in vehicle.wheels()])
    kinks = np.concatenate([front - wheels_x, front - wheels_x + span]) / speed
    away = np.min(np.abs(time[:, None] - kinks[None, :]), axis=1) > COUPLED_SCENARIO_KINK_WINDOW
    return {
        "deflection": (ours_deflection, deflection[keep]),
        "acceleration": (ours_acceleration, acceleration[keep]),
        "contact": (np.array(forces).T, contact[keep]),
        "away": (away, away),
    }


COUPLED_NOTCH_CONTACT_TOLERANCE = 0.02
"""The notched wheel's extreme contact forces, iteration against the monolithic system, of the
contact force's dynamic range [-] (measured 0.4 % on the least and 1.3 % on the largest: the
iteration's coupling increments are on the bridge's 1.5 ms steps, the notch's 2.5 ms impact on
the car's 0.25 ms ones; the monolithic system resolves the coupled impact at 0.25 ms)."""


def coupled_notch_checks() -> list[Check]:
    """One car of the paper's train over its bridge (damped, the track on the axis, smooth rails
    but the paper's notch) at 20 m/s, coupled: the scenario's iteration (modal bridge) against
    the monolithic Exudyn system (:func:`railbridge.interaction.crossing.coupled_crossing`, the
    beam's vertical modes to 130 Hz, 0.25 ms steps, the same Rayleigh damping): two methods apart,
    one system against a staggered iteration with the car's linear superposition."""
    from .interaction.crossing import coupled_crossing
    from .interaction.deck import beam_deck
    from .track.irregularities import load_irregularities

    base = coupled_scenario(cars=1, speed=20.0, bridge_model="modal", undamped=False)
    notch_only = dataclasses.replace(load_irregularities("paper-n5"), undulations=())
    scenario = dataclasses.replace(base, irregularities=notch_only)
    run = run_scenario(scenario)
    deck = beam_deck(
        run.beam,
        cutoff_frequency=130.0,
        damping=(run.damping.alpha, run.damping.beta),
        families=("vertical bending",),
    )
    vehicle = scenario.train.vehicle
    mono = coupled_crossing(deck, vehicle, 20.0, irregularities=notch_only, time_step=2.5e-4)
    front = max(w.position[0] for w in vehicle.wheels())
    car = run.train_run.car_run(1)
    head = 20.0 * mono.time - front
    keep = head <= car.position[-1]
    head = head[keep]
    uz = run.section(18.0)["uz"][:, 0]
    deflection = np.interp(head, run.result.train_position, uz - uz[0])
    column = car.dofs.index(("carbody", "z"))
    acceleration = np.interp(head, car.position, car.acceleration[:, column])
    wheel = car.wheel_names.index("axle 1 left")
    contact = np.interp(head, car.position, car.vertical_force[:, wheel])
    reference = mono.contact_forces["axle 1 left"][keep]
    spread = float(np.max(reference) - np.min(reference))
    label = "one car with the paper's notch, coupled (iteration vs the monolithic system)"
    checks = [
        _relative(
            f"{label}: peak mid-span deflection",
            float(np.max(-deflection)),
            float(np.max(-mono.deflection(18.0)[keep])),
            "m",
            INTERACTION_TOLERANCE,
        ),
        _of_peak(
            f"{label}: carbody vertical acceleration",
            acceleration,
            mono.body_accelerations["carbody"][keep],
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
    ]
    for name, ours, theirs in (
        ("least", float(np.min(contact)), float(np.min(reference))),
        ("largest", float(np.max(contact)), float(np.max(reference))),
    ):
        checks.append(
            Check(
                f"{label}: the notched wheel's {name} contact force, of its dynamic range",
                ours,
                theirs,
                "N",
                abs(ours - theirs) / spread,
                COUPLED_NOTCH_CONTACT_TOLERANCE,
                "of range",
            )
        )
    return checks


def coupled_scenario_checks(bridge_model: str = "modal") -> list[Check]:
    """Two cars of the paper's train coupled to its bridge in a scenario (by iteration, the
    scenario's bridge model) against the cars' linear model on the closed-form modes in one ODE
    system (solve_ivp)."""
    run = run_scenario(coupled_scenario(bridge_model=bridge_model))
    parts = coupled_scenario_comparison(run)
    label = f"two cars, coupled scenario, {bridge_model} bridge (iteration vs solve_ivp)"
    ours, oracle = parts["contact"]
    away = parts["away"][0]
    difference = np.where(away[:, None], np.abs(ours - oracle), 0.0)
    index = np.unravel_index(int(np.argmax(difference)), difference.shape)
    return [
        _relative(
            f"{label}: peak mid-span deflection",
            float(np.max(-parts["deflection"][0])),
            float(np.max(-parts["deflection"][1])),
            "m",
            INTERACTION_TOLERANCE,
        ),
        _relative(
            f"{label}: peak carbody vertical acceleration",
            float(np.max(np.abs(parts["acceleration"][0]))),
            float(np.max(np.abs(parts["acceleration"][1]))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        Check(
            f"{label}: contact forces, of their dynamic range, "
            f"{1e3 * COUPLED_SCENARIO_KINK_WINDOW:g} ms away from the wheels' entries and exits",
            float(ours[index]),
            float(oracle[index]),
            "N",
            float(difference[index] / np.max(np.abs(oracle - oracle[0]))),
            COUPLED_SCENARIO_CONTACT_TOLERANCE,
            "of range",
        ),
    ]


PUBLISHED_FRA = {5: (0.2095, 0.0762, 0.8209, 0.8245), 6: (0.0339, 0.0339, 0.4380, 0.8245)}
"""FRA classes 5 and 6 as published (Garg and Dukkipati 1984, after Hamid and Yang 1981):
A_v, A_a [cm^2 rad/m], Omega_s, Omega_c [rad/m]; k = 0.25."""


def published_fra(track_class: int, component: str, omega: Any) -> Any:
    """The FRA spectrum of a class as published, written out here apart from
    :mod:`railbridge.track.spectra`: cm^2/(rad/m) x 1e-4 = m^2/(rad/m); the gauge as the cross
    level (the textbooks' convention)."""
    a_v, a_a, o_s, o_c = PUBLISHED_FRA[track_class]
    k = 0.25
    if component in ("vertical profile", "alignment"):
        a = a_v if component == "vertical profile" else a_a
        cm2 = k * a * o_c**2 / (omega**2 * (omega**2 + o_c**2))
    else:
        cm2 = 4 * k * a_v * o_c**2 / ((omega**2 + o_c**2) * (omega**2 + o_s**2))
    return cm2 * 1e-4


def published_german(level: str, component: str, omega: Any) -> Any:
    """The German spectrum as published (Zhai 2020, Table 3.2: A in m^2 rad/m, Omega in rad/m),
    written out here apart from :mod:`railbridge.track.spectra`; the cross level's angle times
    (2 b)^2 as the rails' height difference, b = 0.75 m."""
    a_v, a_a, a_g = {"low": (4.032e-7, 2.119e-7, 0.532e-7), "high": (10.80e-7, 6.125e-7, 1.032e-7)}[
        level
    ]
    o_c, o_r, o_s, b = 0.8246, 0.0206, 0.4380, 0.75
    base = o_c**2 / ((omega**2 + o_r**2) * (omega**2 + o_c**2))
    twist = base * omega**2 / (omega**2 + o_s**2)
    return {
        "vertical profile": a_v * base,
        "alignment": a_a * base,
        "cross level": (2 * b) ** 2 * a_v / b**2 * twist,
        "gauge": a_g * twist,
    }[component]


def band_quadrature(density: Callable[[float], float], band: tuple[float, float]) -> float:
    """The integral of a PSD over a wavelength band by ``scipy.integrate.quad`` on Omega, split
    at the spectra's corners."""
    from scipy.integrate import quad

    low, high = 2 * math.pi / band[1], 2 * math.pi / band[0]
    corners = [p for p in (0.0206, 0.438, 0.6046, 0.8209, 0.8246, 1.0) if low < p < high]
    points = sorted({low, high, *corners})
    return sum(
        quad(density, a, b, limit=400, epsrel=1e-11)[0]
        for a, b in zip(points, points[1:], strict=False)
    )


TRACK_RMS_TOLERANCE = 0.02
"""The issue's 2 % on the RMS of samples, averaged over seeds, against the band's integral."""

TRACK_WELCH_TOLERANCE = 0.1
"""The issue's 10 % on the Welch estimate of a long sample per octave band."""


def _track_checks() -> tuple[list[Check], dict]:
    from .track.spectra import COMPONENTS, DEFAULT_BAND, estimated_psd, sample_track, spectrum

    checks = []
    cases = (
        ("fra-5", lambda c, o: published_fra(5, c, o)),
        ("german-high", lambda c, o: published_german("high", c, o)),
    )
    for name, published in cases:
        chosen = spectrum(name)
        samples = [sample_track(chosen, band=DEFAULT_BAND, length=1000.0, seed=s) for s in range(8)]
        for component in COMPONENTS:
            expected = math.sqrt(
                band_quadrature(lambda o, c=component, p=published: p(c, o), DEFAULT_BAND)
            )
            measured = math.sqrt(np.mean([np.mean(s.components[component] ** 2) for s in samples]))
            checks.append(
                _relative(
                    f"{name}, {component}, 1-150 m: RMS of 8 samples of 1 km against the published "
                    "PSD's band integral (quad)",
                    measured,
                    expected,
                    "m",
                    TRACK_RMS_TOLERANCE,
                )
            )
        long = sample_track(chosen, band=DEFAULT_BAND, length=30_000.0, seed=7)
        worst = (0.0, 0.0, 0.0, "")
        for component in COMPONENTS:
            omega, density = estimated_psd(long, component)
            low = 2 * math.pi / DEFAULT_BAND[1]
            while 2 * low <= 2 * math.pi / DEFAULT_BAND[0]:
                octave = (omega >= low) & (omega < 2 * low)
                estimate = float(np.trapezoid(density[octave], omega[octave]))
                target = float(np.trapezoid(published(component, omega[octave]), omega[octave]))
                if abs(estimate / target - 1) > worst[0]:
                    worst = (
                        abs(estimate / target - 1),
                        estimate,
                        target,
                        f"{component}, {low:.3g} rad/m",
                    )
                low *= 2
        checks.append(
            Check(
                f"{name}: Welch PSD of a 30 km sample per octave band against the published PSD "
                f"(largest difference: {worst[3]})",
                worst[1],
                worst[2],
                "m^2",
                worst[0],
                TRACK_WELCH_TOLERANCE,
                "relative",
            )
        )
    return checks, {}


SHEAR_LINE_TOLERANCE = 1e-9
"""A modes file's shear and torque influence lines against the simple beam's statics, of the
unit load (round-off: the lines are piecewise linear, exact between the stations)."""


def influence_line_checks() -> list[Check]:
    """Our beam's modes file (box-girder-18m) against the simply supported beam's statics: the
    shear at the first bearing's section, (L - p) / L for a unit load at p (1 just after the
    bearing: the line's jump, held by the station just inside the section's element), the shear
    at mid-span either side of its jump (-p / L, (L - p) / L), the torque at the start
    ((L - p) / L of a unit torque: a bar held against twist at both ends)."""
    from .bridge.imported_passage import beam_modes_file

    bridge = load_bridge("box-girder-18m")
    model = beam_model(bridge)
    span = bridge.geometry.span_length
    modes = beam_modes_file(
        model,
        beam_modes(model, 6),
        name="box-girder-18m",
        source="railbridge",
        sections={"start": 0.0, "midspan": span / 2},
    )
    rows = (
        ("start Vz_N", "vertical", 0.1, (span - 0.1) / span, "shear at the start section"),
        ("start Vz_N", "vertical", 0.25, (span - 0.25) / span, "shear at the start section"),
        ("midspan Vz_N", "vertical", span / 2 - 0.25, -(span / 2 - 0.25) / span, "mid-span shear"),
        ("midspan Vz_N", "vertical", span / 2 + 0.25, (span / 2 - 0.25) / span, "mid-span shear"),
        ("start T_N_m", "torque", 0.25, (span - 0.25) / span, "torque at the start section"),
    )
    checks = []
    for name, kind, at, expected, what in rows:
        line = modes.influence_lines(kind)[name]
        measured = float(np.interp(at, modes.stations, line))
        checks.append(
            Check(
                f"modes file of box-girder-18m: {what}, unit {kind} load at {at:g} m, against "
                "the simple beam's statics",
                measured,
                expected,
                "-",
                abs(measured - expected),
                SHEAR_LINE_TOLERANCE,
                "absolute",
            )
        )
    return checks


def imported_mode_checks() -> list[Check]:
    """One imported mode under a moving force against the closed form; the paper's n = 5 loads
    on our beam's modes through a modes file against the FE passage (the deflection, and the
    moment and a reaction with the file's influence lines)."""
    import json
    import tempfile
    from pathlib import Path

    from .bridge.imported import load_modes, write_modes
    from .bridge.imported_passage import beam_modes_file, solve_imported_passage
    from .bridge.sections import Readings

    checks = []
    # one mode sin(pi x / L), modal mass M, frequency f, a force P at speed V: the undamped modal
    # equation's closed form q = P / (M (w^2 - W^2)) (sin W t - (W / w) sin w t), W = pi V / L
    span, mass, frequency, force, speed = 10.0, 1000.0, 2.0, -1e4, 5.0
    stations = np.linspace(0.0, span, 401)
    document = {
        "format": "railbridge-modes-1",
        "meta": {"name": "one mode", "source": "the verification manual"},
        "span_length_m": span,
        "stations_m": stations.tolist(),
        "modes": [
            {
                "frequency_hz": frequency,
                "modal_mass_kg": mass,
                "damping_ratio": 0.0,
                "vertical_m": np.sin(np.pi * stations / span).tolist(),
            }
        ],
    }
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "one.json"
        path.write_text(json.dumps(document), encoding="utf-8")
        one = load_modes(path)
        step = 1e-4
        time = np.arange(0.0, span / speed, step)
        loads = np.zeros((time.size, 1, 5))
        loads[:, 0, 0] = force
        moving = MovingLoads(time, speed * time[:, None], np.zeros(1), np.zeros(1), loads)
        q = solve_imported_passage(one, moving, step).coordinates[:, 0]
        w, big_w = 2 * np.pi * frequency, np.pi * speed / span
        exact = (
            force
            / (mass * (w**2 - big_w**2))
            * (np.sin(big_w * time) - big_w / w * np.sin(w * time))
        )
        checks.append(
            _of_peak(
                "one imported mode under a moving force: its modal coordinate against the "
                "closed form",
                q,
                exact,
                "m",
                1e-3,
            )
        )
        _, model = _paper_bridge()
        own = beam_modes_file(
            model,
            beam_modes(model, 40),
            name="own",
            source="railbridge",
            sections={"midspan": 18.0},
        )
        own = load_modes(write_modes(own, Path(folder) / "own.json"))
    run = run_scenario(load_scenario("paper-n5"))
    response = solve_imported_passage(
        own, run.moving_loads, run.response.time_step, damping=(run.damping.alpha, run.damping.beta)
    )
    section = run.section(18.0)
    reaction = run.response.read(Readings.reactions(model, ["start uz"]))[:, 0]
    label = "the paper's n = 5 loads on our beam's 40 modes through a modes file"
    for name, ours, theirs, unit in (
        ("mid-span deflection", response.displacement(18.0), section["uz"][:, 0], "m"),
        (
            "mid-span bending moment (with the static correction)",
            response.section_force("midspan", "My_N_m"),
            section["My"][:, 0],
            "N m",
        ),
        (
            "Z reaction node 1 (with the static correction)",
            response.reaction("start uz"),
            reaction,
            "N",
        ),
    ):
        checks.append(
            _of_peak(
                f"{label}: {name}, the train's part, against the FE passage",
                ours,
                theirs - theirs[0],
                unit,
                0.01,
            )
        )
    return checks


TABLE4_SECTIONS = {"quarter span": 9.0, "midspan": 18.0, "start": 0.0}
"""The sections of the paper's Table 4 (and the first bearing's shears) on its 36 m deck [m]."""
IMPORTED_BRIDGE_FILE = """[meta]
name = "{name}"
source = "railbridge's own beam {beam!r}, written as a modes file"

[modes]
file = "{file}"
{damping}
[geometry]
track_eccentricity = {eccentricity!r}
{supports}"""


def imported_beam_bridge(
    folder: Any,
    bridge: Bridge,
    *,
    modes: int = 40,
    ratios: Any = None,
    sections: dict[str, float] | None = None,
    damping: str = "",
    eccentricity: float | None = None,
    supports: tuple[float, ...] = (),
) -> Any:
    """Our beam ``bridge`` as a deck of imported modes: its ``modes`` lowest modes written as a
    modes file (:func:`railbridge.bridge.imported_passage.beam_modes_file`; ``sections`` by
    default Table 4's), each mode damped with ``ratios`` (a number or one per mode; by default
    the beam's own Rayleigh damping at its frequency), and a bridge file naming it, in
    ``folder``; returns the bridge file's path. ``damping`` is a line for its ``[modes]`` table
    (``"damping_ratio = 0.02"``)."""
    import json
    from pathlib import Path

    from .bridge.imported_passage import beam_modes_file

    folder = Path(folder)
    model = beam_model(bridge)
    own = beam_modes_file(
        model,
        beam_modes(model, modes),
        name=f"{bridge.meta.name} modes",
        source="railbridge",
        sections=TABLE4_SECTIONS if sections is None else sections,
    )
    document = own.as_data()
    if ratios is None:
        rayleigh = bridge_rayleigh(bridge, beam_modes(model, 10))
        ratios = rayleigh_damping_ratio(rayleigh.alpha, rayleigh.beta, own.frequencies)
    ratios = np.broadcast_to(np.asarray(ratios, dtype=float), own.frequencies.shape)
    for mode, ratio in zip(document["modes"], ratios, strict=True):
        mode["damping_ratio"] = float(ratio)
    (folder / "deck.json").write_text(json.dumps(document), encoding="utf-8")
    path = folder / "deck.toml"
    path.write_text(
        IMPORTED_BRIDGE_FILE.format(
            name=f"{bridge.meta.name}-modes",
            beam=bridge.meta.name,
            file="deck.json",
            damping=damping,
            eccentricity=(
                bridge.geometry.track_eccentricity if eccentricity is None else eccentricity
            ),
            supports=f"supports = {list(supports)!r}\n" if supports else "",
        ),
        encoding="utf-8",
    )
    return path


def train_part_maxima(run: Any) -> dict[str, float]:
    """Each Table 4 maximum of a run on our beam, the train's part: the history less the deck's
    own weight (what a deck of imported modes reports), its value of largest magnitude."""
    from .assessment.assess import static_response_for

    self_weight = static_response_for(run.scenario).self_weight
    out = {}
    for item in TABLE4:
        history = run.result.histories[item.name] - self_weight[item.name]
        out[item.name] = float(history[np.argmax(np.abs(history))])
    return out


IMPORTED_TABLE4_TOLERANCE = 0.01
"""Each Table 4 maximum of the paper's scenario on a deck of imported modes against our FE
passage's train part, and its deck acceleration (issue 15's 1 %)."""
IMPORTED_SWEEP_TOLERANCE = 2e-3
"""The EN 1991-2 sweep on imported modes against our beam's, with the same damping mode by mode,
of the peak (measured 2.6e-4 and 1.6e-4)."""


def imported_bridge_checks() -> list[Check]:
    """The paper's n = 5 scenario on a bridge file naming our beam's modes file against our FE
    passage (each Table 4 maximum, the deck acceleration); two coupled cars on it against the
    independent ODE; the EN 1991-2 sweep of HSLM-A1 on it against our beam's."""
    import tempfile

    from .codes.dynamic_check import check_damping, imported_train_sweep, train_sweep

    checks = []
    base = load_scenario("paper-n5")
    label = "the paper's n = 5 scenario on a bridge file naming our beam's modes file"
    with tempfile.TemporaryDirectory() as folder:
        imported = load_bridge(imported_beam_bridge(folder, base.bridge))
    run = run_scenario(dataclasses.replace(base, bridge=imported))
    fe = run_scenario(base)
    for item in TABLE4:
        checks.append(
            _relative(
                f"{label}: {item.name} maximum against the FE passage's train part",
                run.result.maximum(item.name).value,
                train_part_maxima(fe)[item.name],
                item.unit,
                IMPORTED_TABLE4_TOLERANCE,
            )
        )
    checks.append(
        _relative(
            f"{label}: deck acceleration (to 30 Hz) against the FE passage",
            run.passage.deck_acceleration.peak,
            fe.passage.deck_acceleration.peak,
            "m/s^2",
            IMPORTED_TABLE4_TOLERANCE,
        )
    )
    scenario = coupled_scenario(2, 20.0, "modal")
    with tempfile.TemporaryDirectory() as folder:
        path = imported_beam_bridge(folder, scenario.bridge, ratios=0.0, eccentricity=0.0)
        deck = load_bridge(path)
    coupled = run_scenario(dataclasses.replace(scenario, bridge=deck))
    found = coupled_scenario_comparison(coupled, scenario.bridge)
    for name, unit in (("deflection", "m"), ("acceleration", "m/s^2")):
        ours, oracle = found[name]
        what = "mid-span deflection" if name == "deflection" else "first carbody's acceleration"
        checks.append(
            _relative(
                f"two cars coupled to our beam's imported modes: peak {what} against the "
                "independent coupled ODE (solve_ivp)",
                float(np.max(np.abs(ours))),
                float(np.max(np.abs(oracle))),
                unit,
                INTERACTION_TOLERANCE,
            )
        )
    bridge, model = _paper_bridge()
    damping, _, counting = check_damping(model, 0.01)
    ratios = rayleigh_damping_ratio(damping.alpha, damping.beta, beam_modes(model, 40).frequencies)
    with tempfile.TemporaryDirectory() as folder:
        deck = load_bridge(imported_beam_bridge(folder, bridge, ratios=ratios))
    train, speeds = hslm_a_trains()[0], np.array([50.0, 60.0, 70.0])
    tail = (counting, bridge.geometry.track_eccentricity, np.array([]), [18.0])
    ours = imported_train_sweep((deck.deck, train, speeds, np.asarray(ratios), *tail))
    theirs = train_sweep((model, train, speeds, damping, *tail))
    for name, unit in (("acceleration", "m/s^2"), ("displacement", "m")):
        checks.append(
            _of_peak(
                f"EN 1991-2 sweep of HSLM-A1 on our beam's imported modes, 180-252 km/h: peak "
                f"deck {name} against our beam's sweep (the same damping mode by mode)",
                getattr(ours, name),
                getattr(theirs, name),
                unit,
                IMPORTED_SWEEP_TOLERANCE,
            )
        )
    return checks


CHAIN_TOLERANCES = {"moment": 0.01, "bearing": 0.01, "deflection": 0.002}
"""A chain's deck against the single span's FE passage, of the peak (measured 0.18 %, 0.40 %,
0.08 %)."""


def chain_checks() -> list[Check]:
    """chain-2x18m (box-girder-18m twice) as one deck of imported modes under four constant
    axle forces at 30 m/s: each deck's mid-span moment, bearings and deflection against our FE
    passage on the single 18 m span under the same forces (for deck 2, 18 m further back),
    leaving out the steps with an axle on the joint itself (the two single-span passages put
    it on their bearing each, the chain on the first deck's)."""
    from .bridge.imported_passage import solve_imported_passage
    from .bridge.sections import Readings

    chain = load_bridge("chain-2x18m")
    single = load_bridge("box-girder-18m")
    model = beam_model(single)
    damping = bridge_rayleigh(single, beam_modes(model, 10))
    speed, step = 30.0, 1e-3
    axles, forces = np.array([0.0, 2.5, 17.5, 20.0]), np.full(4, 1.5e5)
    time = np.arange(int((36.0 + 20.0 + 10.0) / speed / step)) * step

    def moving(entry: float) -> MovingLoads:
        return MovingLoads.constant_forces(
            time, speed, axles, forces, eccentricity=2.4, entry_position=entry
        )

    ours = solve_imported_passage(
        chain.deck, moving(0.0), step, damping_ratios=chain.damping_ratios
    )
    readings = Readings.join(
        [
            Readings.sections(model, [9.0], components=("My",)),
            Readings.reactions(model, ["start uz", "end uz"]),
            Readings.displacements(model, [9.0], "uz"),
        ]
    )
    away = np.all(np.abs(moving(0.0).position - 18.0) > 1e-3, axis=1)
    checks = []
    for span, entry in ((1, 0.0), (2, -18.0)):
        fe = solve_passage(model, moving(entry), step, damping=damping, gravity=0.0).read(readings)
        for k, (label, what, theirs, unit) in enumerate(
            (
                (
                    "moment",
                    "mid-span bending moment",
                    ours.section_force(f"span {span} midspan", "My_N_m"),
                    "N m",
                ),
                (
                    "bearing",
                    "first bearing's reaction",
                    ours.reaction(f"span {span} start uz"),
                    "N",
                ),
                ("bearing", "second bearing's reaction", ours.reaction(f"span {span} end uz"), "N"),
                (
                    "deflection",
                    "mid-span deflection",
                    ours.displacement(9.0 + 18.0 * (span - 1)),
                    "m",
                ),
            )
        ):
            checks.append(
                _of_peak(
                    f"chain of two simply supported 18 m decks as imported modes, deck {span}: "
                    f"{what} against our FE passage on the single span",
                    theirs[away],
                    fe[away, k],
                    unit,
                    CHAIN_TOLERANCES[label],
                )
            )
    return checks


CHAIN_RUN_TOLERANCE = 0.01
"""The chain's modes against its decks' FE beams in the paper's scenario, of the maxima."""
CHAIN_RUN_KNOWN = {
    "uz": (
        "a bearing's reaction converges slowly with the number of modes (the inertia of the "
        "mass next to the bearing, loaded by the notches' impacts): 2.4 % with 40 modes a "
        "deck, 1.7 % with 120"
    ),
    "start Vz": (
        "at a bearing the shear is the bearing's reaction (equal to 0.2 % in the FE chain): "
        "as the reaction, slow in the number of modes"
    ),
}
"""Known differences of the modal chain from the FE chain, by the end of the history's name."""


def chain_run_checks() -> list[Check]:
    """The paper's n = 5 scenario on chain-2x18m: its modal model (the decks' 40 modes each,
    merged, with the static correction) against its FE model (each deck's beam stepped in
    Exudyn, :mod:`railbridge.bridge.chain`), the maxima of each deck's moments at mid-span and
    quarter span, the mid-span deflections, the bearings' reactions, the start section's shear
    and torque, and the deck acceleration."""
    from .analysis import run_scenario
    from .scenario import load_scenario

    base = load_scenario("paper-n5")
    runs = {}
    for model in ("fe", "modal"):
        passage = dataclasses.replace(base.passage, bridge_model=model)
        scenario = dataclasses.replace(base, bridge=load_bridge("chain-2x18m"), passage=passage)
        runs[model] = run_scenario(scenario, envelopes=False)
    fe, modal = (runs[m].result.histories for m in ("fe", "modal"))
    names = [
        f"span {k} {what}"
        for k in (1, 2)
        for what in ("midspan My", "quarter span My", "start Vz", "start T")
    ] + [f"reaction span {k} {end} uz" for k in (1, 2) for end in ("start", "end")]
    checks = []
    for name in names:
        check = _relative(
            f"chain-2x18m, the paper's n = 5 scenario: largest {name}, modes against the "
            "decks' FE beams",
            float(np.max(np.abs(modal[name]))),
            float(np.max(np.abs(fe[name]))),
            "N m" if name.endswith(("My", "T")) else "N",
            CHAIN_RUN_TOLERANCE,
        )
        known = next((text for end, text in CHAIN_RUN_KNOWN.items() if name.endswith(end)), "")
        checks.append(dataclasses.replace(check, known=known if not check.passed else ""))
    for k, x in ((1, 9.0), (2, 27.0)):
        checks.append(
            _relative(
                f"chain-2x18m, the paper's n = 5 scenario: deck {k}'s peak mid-span deflection, "
                "modes against the decks' FE beams",
                float(np.max(np.abs(runs["modal"].response.displacement(x)))),
                float(np.max(np.abs(runs["fe"].response.displacement(x)))),
                "m",
                CHAIN_RUN_TOLERANCE,
            )
        )
    checks.append(
        _relative(
            "chain-2x18m, the paper's n = 5 scenario: peak deck acceleration (to "
            f"{runs['fe'].passage.deck_acceleration.cutoff_frequency:.4g} Hz), modes against "
            "the decks' FE beams",
            runs["modal"].passage.deck_acceleration.peak,
            runs["fe"].passage.deck_acceleration.peak,
            "m/s^2",
            CHAIN_RUN_TOLERANCE,
        )
    )
    return checks


def _imported_checks() -> tuple[list[Check], dict]:
    return (
        imported_mode_checks()
        + influence_line_checks()
        + imported_bridge_checks()
        + chain_checks()
        + chain_run_checks(),
        {},
    )


SECTIONS: tuple[Section, ...] = (
    Section(
        "The deck against closed forms",
        "Blevins, Formulas for Natural Frequency and Mode Shape, 1979, tables 8-1a and 8-19 "
        "(pinned-pinned bending, torsion held at both ends); Timoshenko and Gere, Mechanics of "
        "Materials, 1972, appendix G (P L^3 / 48 E I); statics (m g L / 2). The paper's 36 m "
        "box girder as 72 Euler-Bernoulli elements, both eigen-solvers.",
        _beam_checks,
        "issue 2: 0.5 % on frequencies and statics",
    ),
    Section(
        "The passage against Frýba's series",
        "Frýba, Vibration of Solids and Structures under Moving Loads, 3rd ed., 1999, chapter 1: "
        "a constant force (the paper's car weight, 597.1 kN) crossing the simply supported "
        "span, 40 terms, Rayleigh damping per mode where damped; 1 ms steps.",
        _fryba_checks,
        "issue 4: 1 % of the peak over the whole history; Newmark's order 2",
        figure="position of the force [m]|mid-span deflection [mm]",
    ),
    Section(
        "The car and the deck against the paper's Table 3",
        "Table 3 of the paper (shared/paper/TABLES.md); the bridge's shell-model modes that a "
        "beam has (first vertical bending, first torsion).",
        _table3_checks,
        "issue 2: 1 % on the car; 1 % bending, 2 % torsion on the bridge",
    ),
    Section(
        "The car against its linear model",
        "The car's linear model assembled in numpy from the same declarations "
        "(railbridge.vehicles.linear, no Exudyn): its steady-state frequency response to a 1 mm "
        "harmonic rail undulation at 20 m/s, against the Exudyn run's fitted steady state; the "
        "static wheel loads against W / 8.",
        _response_checks,
        "issue 3: 1 % on the complex amplitude",
    ),
    Section(
        "The chain: Table 4 and the second methods",
        "Table 4 of the paper (n = 5, the vertical reactions, which the unknown irregularity "
        "amplitudes hardly change); the modal bridge (modes to 700 Hz and the static correction) "
        "against the 438-DOF FE bridge on the same loads, and the two load models compared on "
        "it (what railbridge run does beside an FE run) against the same comparison on the FE "
        "bridge; the fast car run (variable step, symbolic rails) against the 0.25 ms "
        "fixed-step run.",
        _chain_checks,
        "issue 4: 3 % on the reactions; issue 10: 0.5 % of the peak",
        figure="time [s]|vertical bending moment at mid-span [kN m]",
    ),
    Section(
        "The modal bridge's time stepping",
        "Newmark's average acceleration is the trapezoidal rule: each continuous eigenvalue "
        "lambda of a mode maps to z = (1 + lambda h / 2) / (1 - lambda h / 2) (Hughes, The "
        "Finite Element Method, 1987, section 9.1), which the recurrence's poles must be; and "
        "Exudyn's Newmark on the same modal system, the paper's n = 5 loads.",
        _recurrence_checks,
        "round-off (1e-9)",
    ),
    Section(
        "The filters against scipy.signal",
        "scipy.signal's butter, sosfiltfilt (padtype='even') and lfilter, a second "
        "implementation of railbridge.signals' Butterworth low-pass of the deck acceleration "
        "(EN 1990 A2.4.4.2.1's counting frequency, 30 Hz at the paper's 1.5 ms step) and of the "
        "recursive filter of the modal bridge's Newmark recurrence (railbridge writes them to "
        "spare a run scipy.signal's import); the closed form: a Butterworth filter run forwards "
        "and backwards is 3 dB down at the cutoff it is designed for.",
        filter_checks,
        "round-off of two implementations (1e-10); 1 % on the 3 dB point (the record's ripple)",
    ),
    Section(
        "HSLM-A and the simple span",
        "HSLM-A1 ... A10 (EN 1991-2:2003 6.4.6.1.1, Fig. 6.12, Table 6.3) against the axle lists "
        "of UPM's caldintav and SincBridgeDynamics.jl (lengths, weights, A1's axles); the simple "
        "span's moving-force passage (Newmark's recurrence on the closed-form modes) against a "
        "modal superposition integrated exactly (matrix exponential, loads linear over a step "
        "five times shorter), 20 m, 5 Hz, 15 t/m, 1 %.",
        _hslm_checks,
        "issue 12: 0.5 % on displacement and acceleration; the geometry to round-off",
        figure="time [s]|mid-span acceleration [m/s^2]",
    ),
    Section(
        "DER, the simplified method, against the time integration",
        "The DER estimate of the peak mid-span acceleration at resonance (ERRI D214, EN 1991-2 "
        "Annex E; the formula of shared/CODES.md) against Newmark's recurrence on the first "
        "closed-form mode of the 20 m, 5 Hz, 15 t/m, 1 % span, each HSLM-A train at v = n_0 D.",
        _der_checks,
        "5 %: DER is an approximation (measured +1.2 to +3.6 % here; -2.5 to +4.7 % on a 30 m "
        "span, and zero where the span cancels the excitation: tests/test_hslm.py)",
    ),
    Section(
        "LIR, the second simplified method, against the time integration",
        "The LIR estimate (the residual vibrations of the axles that have left, derived from the "
        "first mode in railbridge.codes.simplified.lir_acceleration) against Newmark's "
        "recurrence on the first closed-form mode of the 20 m, 5 Hz, 15 t/m, 1 % span, each "
        "HSLM-A train at v = n_0 D.",
        _lir_checks,
        "12 %: LIR is an approximation (measured +0.4 to +10.2 %, mostly high; for one axle it "
        "is the exact residual vibration: tests/test_hslm.py)",
    ),
    Section(
        "A beam continuous over two spans",
        "The paper's section on two 18 m spans (models/bridges/box-girder-2x18m.toml): its "
        "first two vertical bending frequencies against a pinned and a clamped-pinned span "
        "(Blevins, Formulas for Natural Frequency and Mode Shape, 1979, table 8-1), its static "
        "reactions against Clapeyron's three-moment equation.",
        _multi_span_checks,
        "issue 12: 0.5 % on the frequencies; round-off (1e-9) on the reactions",
    ),
    Section(
        "The EN 1991-2 check's passage",
        "The paper's 36 m deck in the check of railbridge.codes.dynamic_check (its beam's modes, "
        "the static "
        "correction, the modes up to the counting frequency for the acceleration, 60 steps a "
        "period of it) against the closed-form simply supported modes' superposition integrated "
        "exactly, with the same Rayleigh damping (1 % at n_0 and at 30 Hz); the static "
        "deflection against Timoshenko and Gere's point-load formula.",
        en1991_checks,
        "issue 12: 0.5 %",
    ),
    Section(
        "HSLM-B on a short span",
        "HSLM-B (EN 1991-2 6.4.6.1.1(2): N forces of 170 kN, d apart; here N = 10, d = 3 m, an "
        "example: the standard's figure of N and d against the span is not carried) through the "
        "check's passage on a 6 m span of about 15 Hz, at its resonance n_0 d and 1.4 times it, "
        "against the closed-form modes' superposition integrated exactly with the same Rayleigh "
        "damping (2 %).",
        hslm_b_checks,
        "issue 12: 0.5 %",
    ),
    Section(
        "The static checks under Load Model 71",
        "EN 1990 A2.4.4.2's deflection and twist under LM71 x Phi (railbridge.codes.lm71: "
        "influence "
        "lines, the distributed load where it adds) on the paper's deck against the simply "
        "supported Euler-Bernoulli beam's closed-form influence line and the closed-form torsion "
        "of a bar held against twist at both ends, LM71's worst arrangement found by brute force "
        "(the group at 1 cm steps, the distributed load by quad); Phi3 written out from eq. 6.5.",
        lm71_checks,
        "issue 12: 0.2 %",
    ),
    Section(
        "Vehicle-bridge interaction: the sprung mass",
        "Yang and Yau's (1997) benchmark (a 25 m simply supported beam, E = 2.87 GPa, "
        "I = 2.9 m^4, 2 303 kg/m; a 5 750 kg mass on 1 595 kN/m; 100 km/h; ten modes) coupled "
        "in Exudyn (railbridge.interaction) against the same physics as ODEs integrated by "
        "scipy's solve_ivp at rtol 1e-10; the limits: a very soft suspension against Fryba's "
        "moving force, a very stiff one against the moving mass (solve_ivp); the paper's car "
        "(any registered vehicle through the same coupling) on its FE beam's vertical modes to "
        "130 Hz against the car's linear numpy model on the closed-form modes, solve_ivp; two "
        "cars of the paper's train in a coupled scenario (interaction = 'coupled': the "
        "iteration between the cars and the modal or the FE bridge) against the same linear "
        "cars on six closed-form modes in one ODE system, solve_ivp; one car with the paper's "
        "notch, the iteration against the monolithic Exudyn system.",
        _interaction_checks,
        "issue 13: 0.5 % on the peak deflection and the peak vehicle acceleration",
        figure="position of the wheel [m]|mid-span deflection [mm]",
    ),
    Section(
        "The quasi-static design against Table 4",
        "Table 4 of the paper, its quasi-static column: the former NBR 7187 impact coefficient "
        "1.321 on the vertical loads, a lateral force of 20 % of the heaviest axle per car at the "
        "top of the rail, the deck's own weight, g = 10 m/s^2 (the paper's n = 5 scenario file "
        "states each reading).",
        _quasi_static_checks,
        "issue 5: 1 %",
    ),
    Section(
        "Random track irregularities",
        "The FRA class 5 spectra (Hamid and Yang, TRR 838, 1981; Garg and Dukkipati, Dynamics of "
        "Railway Vehicle Systems, 1984) and the German high-interference spectra (Zhai, "
        "Vehicle-Track Coupled Dynamics, 2020, Table 3.2) as published, written out apart from "
        "railbridge.track.spectra and integrated over the band by scipy's quad; Welch's "
        "estimate (scipy.signal.welch) of a long sample per octave band. (A whole sample's mean "
        "square is its harmonics' variances, which add up to the band's by construction: the "
        "RMS rows check the spectra's formulas, units, one-sidedness and the cm^2 factor; the "
        "Welch rows the sample's phases and its distribution over the frequencies.)",
        _track_checks,
        "issue 14: 2 % on the RMS, 10 % per octave",
    ),
    Section(
        "A bridge from another FE program: imported modes",
        "The closed form of one mode under a moving force (the undamped modal equation's "
        "solution); railbridge's FE passage of the paper's n = 5 loads against the same loads on "
        "its beam's modes written to and read from a modes file (railbridge.bridge.imported); "
        "the whole scenario on a bridge file naming that modes file against the FE passage "
        "(Table 4, the deck acceleration), two cars coupled to it against the independent "
        "coupled ODE, and the EN 1991-2 sweep on it against our beam's; a chain of two simply "
        "supported decks made one deck of imported modes against our single span's FE passage, "
        "and in the paper's scenario against the chain's FE model (each deck's beam stepped in "
        "Exudyn); the shear and torque influence lines of our beam's modes file against the "
        "simple beam's statics (their jump at the section). The comparison with the "
        "paper's beam built in OpenSeesPy and exported (tests/test_imported_modes.py: "
        "frequencies 0.5 %, the influence lines 1e-6, every Table 4 maximum of the scenario "
        "1 %) needs the 'opensees' extra and is not in this manual.",
        _imported_checks,
        "issue 15: 1 % on the deflection and on every Table 4 maximum",
    ),
)
"""The manual's sections, in order."""


def run_sections(
    sections: tuple[Section, ...] = SECTIONS, progress: Callable[[str], None] = lambda m: None
) -> list[tuple[Section, list[Check], dict]]:
    """Run every section's checks: (section, checks, curves) each."""
    out = []
    for section in sections:
        progress(section.title)
        checks, curves = section.run()
        out.append((section, checks, curves))
    return out
