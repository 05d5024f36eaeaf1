"""Second method: the Exudyn car running on a rigid deck against its own frequency response.

The reference is the steady-state response of the car's linear model (M, C, K assembled in numpy
from the declarations, railbridge.vehicles.linear, solved with numpy at f = V / lambda): it shares
no code with the Exudyn run. The simulated steady state is fitted by least squares with
c0 + a cos(wt) + b sin(wt) over the recorded part, after a run-in that lets the start transient
die out. Also: a car on perfect track carries its weight, in both readings of gravity (this pins
the sign of Exudyn's dynamic constraint forces), and the condensed loads balance the wheel forces.
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.loads.condensation import condense, expand_resultant
from railbridge.track.irregularities import IrregularitySet, load_irregularities
from railbridge.vehicles import RunOptions, run_on_rigid_deck
from railbridge.verification.car_response import (
    harmonic_rails,
    slowest_decay_time,
    steady_state_against_response,
)
from railbridge.verification.oracles.linear_car import response_loads
from railbridge.verification.oracles.phasor import fitted_phasor

FREQUENCY_RESPONSE_TOLERANCE = 0.01
"""Steady-state amplitude and phase within 1 % of the frequency response: room for the time
step's error and for the fit of the steady state, while a wrong model would be far off."""
STEP = 2e-3
"""Time step of these runs [s]: Newmark's period error at 3.3 Hz is (w h)^2 / 12 = 1.4e-4."""
SPEED = 20.0
AMPLITUDE = 1e-3
DECAY_TIMES = 7.0
"""Run-in: seven time constants of the slowest-decaying car mode (e^-7 < 1e-3 left)."""
RECORDED = 100.0


@pytest.fixture(scope="module")
def run_in(car) -> float:
    return DECAY_TIMES * slowest_decay_time(car) * SPEED


def harmonic(direction: str, wavelength: float, right_phase: float) -> IrregularitySet:
    """One harmonic undulation on both rails, the right one shifted by ``right_phase``."""
    return harmonic_rails(direction, wavelength, right_phase, AMPLITUDE)


def reference_loads(car, irregularity, frequency, start_position, sampling):
    """Condensed-load phasors from the linear model's frequency response."""
    return response_loads(car, irregularity, frequency, start_position, sampling)


CASES = [
    # (direction, right-rail phase, condensed load checked, its column, frequencies [Hz])
    ("vertical", 0.0, "bounce force", 0, (0.8, 1.334, 3.3)),
    ("lateral", 0.0, "sway force", 1, (0.5, 1.23, 3.3)),
    ("vertical", np.pi, "roll moment", 2, (0.645, 1.5, 3.3)),
]


@pytest.mark.parametrize(
    ("direction", "right_phase", "name", "column", "frequency"),
    [(d, p, n, c, f) for d, p, n, c, fs in CASES for f in fs],
)
def test_steady_state_equals_frequency_response(
    car, gravity, run_in, direction, right_phase, name, column, frequency
):
    simulated, expected = steady_state_against_response(
        car, direction, right_phase, column, frequency, run_in=run_in, gravity=gravity
    )
    assert abs(simulated - expected) <= FREQUENCY_RESPONSE_TOLERANCE * abs(expected), (
        name,
        frequency,
        simulated,
        expected,
    )


def test_car_sampling_also_equals_frequency_response(car, gravity, run_in):
    frequency = SPEED / 6.15  # the paper's n = 11.7, where per-wheel sampling nearly cancels
    irregularity = harmonic("vertical", 6.15, 0.0)
    run = run_on_rigid_deck(
        car,
        irregularity,
        speed=SPEED,
        start=0.0,
        end=RECORDED,
        gravity=gravity,
        options=RunOptions(run_in=run_in, initial_state="rest", time_step=STEP, sampling="car"),
    )
    simulated = fitted_phasor(run.time, run.condensed_loads()[:, 0], frequency)
    expected = reference_loads(car, irregularity, frequency, run.position[0], "car")[0]
    assert abs(simulated - expected) <= FREQUENCY_RESPONSE_TOLERANCE * abs(expected)
    # and per wheel the bounce force nearly cancels (bogie spacing 15.6 m = 2.54 wavelengths)
    per_wheel = reference_loads(car, irregularity, frequency, run.position[0], "wheel")[0]
    assert abs(per_wheel) < 0.05 * abs(expected)


@pytest.mark.parametrize(
    ("direction", "right_phase", "column", "frequency"),
    [
        ("vertical", 0.0, 0, 1.334),
        ("vertical", np.pi, 2, 0.645),
    ],
)
def test_steady_start_has_no_transient(car, gravity, direction, right_phase, column, frequency):
    """Started in the linear steady state, the run matches the frequency response from t = 0."""
    irregularity = harmonic(direction, SPEED / frequency, right_phase)
    run = run_on_rigid_deck(
        car,
        irregularity,
        speed=SPEED,
        start=0.0,
        end=SPEED / frequency,
        gravity=gravity,
        options=RunOptions(time_step=STEP),
    )
    simulated = fitted_phasor(run.time, run.condensed_loads()[:, column], frequency)
    expected = reference_loads(car, irregularity, frequency, run.position[0], "wheel")[column]
    assert abs(simulated - expected) <= FREQUENCY_RESPONSE_TOLERANCE * abs(expected)


@pytest.mark.parametrize("gravity_stiffness", [False, True])
def test_perfect_track_carries_the_static_weight(car, gravity_stiffness):
    gravity = 5.0  # any value: the parameter, not a constant, must set the loads
    run = run_on_rigid_deck(
        car,
        load_irregularities("none"),
        speed=SPEED,
        start=0.0,
        end=20.0,
        gravity=gravity,
        options=RunOptions(time_step=STEP, gravity_stiffness=gravity_stiffness),
    )
    weight = car.total_mass * gravity
    np.testing.assert_allclose(run.vertical_force, weight / 8, rtol=1e-6)
    np.testing.assert_allclose(run.vertical_force.sum(axis=1), weight, rtol=1e-6)
    np.testing.assert_allclose(run.lateral_force, 0.0, atol=1e-6 * weight)
    loads = run.condensed_loads()
    np.testing.assert_allclose(loads[:, 0], -weight, rtol=1e-6)
    np.testing.assert_allclose(loads[:, 1:], 0.0, atol=1e-6 * weight)


def test_condensed_loads_balance_the_wheel_forces(car, gravity):
    """Same resultant and same moment about any point as the eight wheel forces."""
    irregularity = harmonic("vertical", 14.4, 0.7)
    run = run_on_rigid_deck(
        car,
        irregularity,
        speed=SPEED,
        start=0.0,
        end=10.0,
        gravity=gravity,
        options=RunOptions(time_step=STEP),
    )
    cg = car.centre_of_gravity
    loads = run.condensed_loads()
    point = (3.0, -1.0, 0.5)
    resultant = expand_resultant(loads, point, cg)
    positions = np.array([w.position for w in car.wheels()]) - np.asarray(point)
    forces = np.stack(
        [np.zeros_like(run.vertical_force), -run.lateral_force, -run.vertical_force], axis=-1
    )
    moment = np.cross(positions[None, :, :], forces).sum(axis=1)
    np.testing.assert_allclose(resultant[:, :3], forces.sum(axis=1), rtol=1e-12, atol=1e-6)
    np.testing.assert_allclose(resultant[:, 3:], moment, rtol=1e-12, atol=1e-3)
    # and condense() about the point directly equals moving the CG loads there
    direct = condense(
        run.vertical_force, run.lateral_force, [w.position for w in car.wheels()], point
    )
    np.testing.assert_allclose(direct[:, 2:], resultant[:, 3:], rtol=1e-12, atol=1e-3)


def test_halving_the_step_changes_the_peak_force_little(car, gravity):
    irregularity = harmonic("vertical", 15.0, 0.0)
    peaks = []
    for step in (2e-3, 1e-3):
        run = run_on_rigid_deck(
            car,
            irregularity,
            speed=SPEED,
            start=0.0,
            end=30.0,
            gravity=gravity,
            options=RunOptions(run_in=40.0, time_step=step),
        )
        # the dynamic part: the static share (73 kN) would hide a change of the 2 kN dynamic force
        peaks.append(np.max(np.abs(run.vertical_force - run.static_vertical_force)))
    assert abs(peaks[1] - peaks[0]) < 0.005 * peaks[1]
