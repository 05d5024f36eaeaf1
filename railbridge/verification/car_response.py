"""The manual's section on the car against its linear model: the Exudyn car's steady state under
a harmonic rail undulation against the linear model's frequency response, and its static wheel
loads against an eighth of its weight."""

from __future__ import annotations

import math

import numpy as np

from ..constants import STANDARD_GRAVITY
from ..parameters.schema import Meta
from ..track.irregularities import IrregularitySet, Undulation
from ..vehicles.assembly import static_wheel_loads
from ..vehicles.base import VehicleType
from ..vehicles.linear import linear_vehicle
from ..vehicles.registry import load_vehicle
from ..vehicles.rigid_deck import run_on_rigid_deck
from ..vehicles.run_options import RunOptions
from .check import Check, Curves, Section, relative_check
from .oracles.linear_car import response_loads
from .oracles.phasor import fitted_phasor

__all__ = [
    "RESPONSE_AMPLITUDE",
    "RESPONSE_RECORDED",
    "RESPONSE_RUN_IN",
    "RESPONSE_SPEED",
    "RESPONSE_STEP",
    "RESPONSE_TOLERANCE",
    "SECTION",
    "WHEEL_LOAD_TOLERANCE",
    "car_response_checks",
    "harmonic_rails",
    "slowest_decay_time",
    "steady_state_against_response",
]

WHEEL_LOAD_TOLERANCE = 1e-9
"""Each of the eight wheels carries an eighth of the weight (the car is symmetric)."""
RESPONSE_TOLERANCE = 0.01
"""The Exudyn car's steady state against its linear model's frequency response: 1 %, far above
what the run-in's transient and Newmark's period error at 2 ms leave."""
RESPONSE_SPEED = 20.0
"""The car's speed [m/s]."""
RESPONSE_AMPLITUDE = 1e-3
"""The undulation's amplitude [m]."""
RESPONSE_STEP = 2e-3
"""The Exudyn run's time step [s]."""
RESPONSE_RECORDED = 100.0
"""The record ends with the car's centre here, from 0 after the run-in [m]."""
RESPONSE_RUN_IN = 7.0
"""Run-in, in time constants of the slowest-decaying mode of the car."""


def harmonic_rails(
    direction: str, wavelength: float, right_phase: float, amplitude: float = RESPONSE_AMPLITUDE
) -> IrregularitySet:
    """One harmonic undulation on both rails.

    Parameters
    ----------
    direction : str
        ``"vertical"`` or ``"lateral"``.
    wavelength : float
        [m].
    right_phase : float
        The right rail's shift [rad].
    amplitude : float
        [m].
    """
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


def slowest_decay_time(vehicle: VehicleType) -> float:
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


def steady_state_against_response(
    vehicle: VehicleType,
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
    """The Exudyn run's steady state against the linear model's frequency response.

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle, on the rigid deck at :data:`RESPONSE_SPEED`.
    direction, right_phase
        The undulation (:func:`harmonic_rails`, :data:`RESPONSE_AMPLITUDE`).
    column : int
        The condensed load: bounce, sway, roll, pitch, yaw (0 ... 4).
    frequency : float
        [Hz]; the wavelength V / f unless ``wavelength`` [m] is given.
    run_in : float
        The distance run before the record [m].
    gravity : float
        [m/s^2].
    sampling : str
        ``"wheel"`` or ``"car"``.

    Returns
    -------
    (complex, complex)
        The run's fitted phasor and the frequency response's [N or N m].
    """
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


def car_response_checks() -> tuple[list[Check], Curves]:
    """The wheels' static loads, then bounce, sway and roll at one frequency each."""
    car = load_vehicle("xia-passenger-car")
    run_in = RESPONSE_RUN_IN * slowest_decay_time(car) * RESPONSE_SPEED
    weight = car.total_mass * STANDARD_GRAVITY
    checks = [
        relative_check(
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


SECTION = Section(
    "The car against its linear model",
    "The car's linear model assembled in numpy from the same declarations "
    "(railbridge.vehicles.linear, no Exudyn): its steady-state frequency response to a 1 mm "
    "harmonic rail undulation at 20 m/s, against the Exudyn run's fitted steady state; the "
    "static wheel loads against W / 8.",
    car_response_checks,
    "1 % on the complex amplitude: the same car by two methods, apart only by what the run-in's "
    "transient leaves after seven time constants of its slowest mode (e^-7) and by Newmark's "
    "period error at 2 ms",
)
"""The manual's section."""
