"""The coupled vehicle-bridge passage against independent solutions.

The classical benchmark: a sprung mass crossing a simply supported beam (Y.-B. Yang and
J.-D. Yau, "Vehicle-bridge interaction element for dynamic analysis", J. Struct. Eng. 123(11),
1997: L = 25 m, E = 2.87 GPa, I = 2.9 m^4, m = 2 303 kg/m, M = 5 750 kg, k = 1 595 kN/m,
100 km/h). The oracle is the same physics written here as first-order ODEs on the beam's
closed-form modes and integrated by ``scipy.integrate.solve_ivp`` at a tight tolerance, apart
from the Exudyn system of :mod:`railbridge.interaction`: the contact force of the massless wheel
F = M g + k (z_w - z_m) + c (z_w' - z_m'), z_w = phi(V t) . q, acting down on the beam as
-F phi_j(V t) on mode j. The limits: a very soft suspension carries its weight as a moving
force (Frýba's series), a very stiff one is a moving mass (the mass riding on the beam, its
inertia M d^2/dt^2 [phi(V t) . q] in the contact force, solved here by solve_ivp too).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from railbridge.bridge.simple_span import SimpleSpan
from railbridge.constants import STANDARD_GRAVITY
from railbridge.errors import ParameterError
from railbridge.interaction.sprung_mass import MovingOscillator, sprung_mass_crossing
from railbridge.verification.oracles.sprung_mass import moving_mass_ode, sprung_mass_ode

BEAM = SimpleSpan.from_stiffness(25.0, 2.87e9 * 2.9, 2303.0)
VEHICLE = MovingOscillator(5750.0, 1595e3)
SPEED = 100 / 3.6
MODES = 10

TOLERANCE = 0.005
"""0.5 % on the peak mid-span deflection and the peak vehicle acceleration: the accuracy required
of the coupled crossing against the independent ODE solution."""


def paper_beam(bridge):
    """The paper's deck as a simply supported beam on its closed-form modes."""
    section = bridge.section
    return SimpleSpan.from_stiffness(
        bridge.geometry.span_length,
        bridge.material.elastic_modulus * section.vertical_bending_inertia,
        section.mass_per_length,
    )


def oracle_sprung(vehicle, speed, modes=MODES):
    return sprung_mass_ode(BEAM, vehicle, speed, modes)


def oracle_moving_mass(mass, speed, modes=MODES):
    return moving_mass_ode(BEAM, mass, speed, modes)


def test_the_sprung_mass_benchmark_against_an_independent_ode_solution():
    result = sprung_mass_crossing(BEAM, VEHICLE, SPEED, modes=MODES)
    deflection, acceleration = oracle_sprung(VEHICLE, SPEED)
    summary = result.summary()
    assert summary["peak_midspan_deflection_m"] == pytest.approx(np.max(-deflection), rel=TOLERANCE)
    assert summary["peak_vehicle_acceleration_m_s2"] == pytest.approx(
        np.max(np.abs(acceleration)), rel=TOLERANCE
    )
    # the vehicle's weight on average, and the histories themselves (peak-normalised)
    weight = VEHICLE.mass * STANDARD_GRAVITY
    assert summary["contact_force_min_N"] < weight < summary["contact_force_max_N"]
    oracle_time = np.linspace(0.0, BEAM.span_length / SPEED, 20001)
    ours = np.interp(oracle_time, result.time, result.midspan_deflection)
    assert np.max(np.abs(ours - deflection)) < TOLERANCE * np.max(np.abs(deflection))


def test_a_soft_suspension_is_a_moving_force():
    soft = MovingOscillator(VEHICLE.mass, VEHICLE.mass * (2 * math.pi * 0.05) ** 2)  # 0.05 Hz
    result = sprung_mass_crossing(BEAM, soft, SPEED, modes=MODES)
    summary = result.summary()
    assert summary["peak_midspan_deflection_m"] == pytest.approx(
        summary["moving_force_peak_midspan_deflection_m"], rel=TOLERANCE
    )


def test_a_stiff_suspension_is_a_moving_mass():
    stiff = MovingOscillator(VEHICLE.mass, 1e11)
    result = sprung_mass_crossing(BEAM, stiff, SPEED, modes=MODES)
    reference = oracle_moving_mass(VEHICLE.mass, SPEED)
    assert result.summary()["peak_midspan_deflection_m"] == pytest.approx(
        np.max(-reference), rel=TOLERANCE
    )


def test_bad_input_is_refused():
    with pytest.raises(ParameterError, match=r"MovingOscillator.stiffness must be > 0 \[N/m\]"):
        MovingOscillator(1000.0, -1.0)
    with pytest.raises(ParameterError, match=r"speed must be > 0 \[m/s\]"):
        sprung_mass_crossing(BEAM, VEHICLE, 0.0)


def test_the_script_prints_the_benchmark_as_json(load_script, capsys):
    import json

    script = load_script("sprung_mass_crossing")
    arguments = [
        "--span", "25", "--elastic-modulus", "2.87e9", "--inertia", "2.9",
        "--mass-per-length", "2303", "--vehicle-mass", "5750", "--stiffness", "1.595e6",
        "--speed", str(SPEED), "--json",
    ]  # fmt: skip
    assert script.main(arguments) == 0
    printed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert set(printed) == {
        "peak_midspan_deflection_m",
        "position_at_peak_m",
        "peak_vehicle_acceleration_m_s2",
        "contact_force_min_N",
        "contact_force_max_N",
        "moving_force_peak_midspan_deflection_m",
    }
    deflection, acceleration = oracle_sprung(VEHICLE, SPEED)
    assert printed["peak_midspan_deflection_m"] == pytest.approx(np.max(-deflection), rel=TOLERANCE)
    assert printed["peak_vehicle_acceleration_m_s2"] == pytest.approx(
        np.max(np.abs(acceleration)), rel=TOLERANCE
    )
    assert script.main([*arguments[:-3], "--speed", "-1"]) == 2
    assert "speed must be > 0 [m/s]" in capsys.readouterr().err


ENERGY_TOLERANCE = 1e-6
"""The undamped coupled run's energy balance, relative to the largest energy of motion (the
beam's and the vehicle's kinetic and elastic energy) [-]: measured 2e-9 (the trapezoidal rule,
spectral radius 1, conserves a linear system's energy; the work term, integrated here by the
trapezoidal rule too, is 80 % of that energy)."""


def test_an_undamped_coupled_run_balances_its_energy():
    # E = beam kinetic + strain + vehicle kinetic + spring + gravity (M g z); it changes only by
    # the work of the contact force carried along the deflected track, F V dw/dx at the wheel
    # (the wheel moves along the slope of the beam at constant speed)
    result = sprung_mass_crossing(BEAM, VEHICLE, SPEED, modes=MODES)
    omega = BEAM.angular_frequencies(MODES)
    modal_mass = BEAM.modal_mass
    weight = VEHICLE.mass * STANDARD_GRAVITY
    x = result.position
    j = np.arange(1, MODES + 1) * math.pi / BEAM.span_length
    q, dq = result.modal_coordinates, result.modal_velocities
    wheel = np.sum(np.sin(np.outer(x, j)) * q, axis=1)
    slope = np.sum(j * np.cos(np.outer(x, j)) * q, axis=1)
    z, dz = result.vehicle_displacement, result.vehicle_velocity
    compression = weight / VEHICLE.stiffness + wheel - z
    motion = (
        0.5 * modal_mass * np.sum(dq**2 + (omega * q) ** 2, axis=1) + 0.5 * VEHICLE.mass * dz**2
    )
    energy = motion + 0.5 * VEHICLE.stiffness * compression**2 + weight * z
    power = result.contact_force * SPEED * slope
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(result.time))])
    imbalance = np.max(np.abs(energy - energy[0] - work))
    assert imbalance < ENERGY_TOLERANCE * np.max(motion)


def test_contact_unloading_and_a_tensile_contact_force_is_reported():
    from railbridge.errors import RailbridgeWarning

    result = sprung_mass_crossing(BEAM, VEHICLE, SPEED, modes=MODES)
    unloading = result.unloading()
    weight = VEHICLE.mass * STANDARD_GRAVITY
    assert unloading["static_wheel_load_N"] == pytest.approx(weight)
    assert unloading["max_unloading"] == pytest.approx(
        (weight - np.min(result.contact_force)) / weight
    )
    assert not unloading["tensile"]
    # a heavy, stiffly sprung vehicle fast over a soft beam would lift its wheel (Delta Q / Q_0
    # above 1): said, not modelled
    heavy = MovingOscillator(1e5, 1e8)
    with pytest.warns(RailbridgeWarning, match=r"contact force would be tensile .* from t = "):
        lifted = sprung_mass_crossing(
            SimpleSpan.from_stiffness(25.0, 2.87e9 * 0.05, 2303.0), heavy, 60.0, modes=6
        )
    assert lifted.unloading()["tensile"] and lifted.unloading()["max_unloading"] > 1.0


COUPLED_CONTACT_TOLERANCE = 0.025
"""The coupled car's contact force histories against the independent solution, relative to
their dynamic range (the largest |F - Q_0|, 631 N on 73.2 kN here) [-]: measured 1.9 %, that is
0.02 % of the wheel load, largest where a wheel enters or leaves the span (its vertical velocity
jumps with the deck's slope there)."""


def test_the_paper_car_coupled_to_the_fe_beam_against_its_linear_model_on_closed_form_modes():
    # production: the 15-DOF car built in Exudyn, riding on the FE beam's vertical bending
    # modes to 130 Hz (six), coupled; oracle: the car's linear model in numpy on the closed-form
    # modes of the same beam, by solve_ivp (verification.oracles.linear_car)
    from railbridge.bridge import beam_model, load_bridge
    from railbridge.interaction.crossing import coupled_crossing
    from railbridge.interaction.deck import beam_deck
    from railbridge.vehicles.registry import load_vehicle
    from railbridge.verification.oracles.linear_car import coupled_vehicle_ode

    bridge = load_bridge("box-girder-36m")
    car = load_vehicle("xia-passenger-car")
    beam = paper_beam(bridge)
    time, deflection, acceleration, contact = coupled_vehicle_ode(beam, car, 20.0, 6)
    deck = beam_deck(beam_model(bridge), cutoff_frequency=130.0, families=("vertical bending",))
    assert deck.number_of_modes == 6
    result = coupled_crossing(deck, car, 20.0)
    assert np.max(-result.deflection(18.0)) == pytest.approx(np.max(-deflection), rel=TOLERANCE)
    assert np.max(np.abs(result.body_accelerations["carbody"])) == pytest.approx(
        np.max(np.abs(acceleration)), rel=TOLERANCE
    )
    forces = np.array([result.contact_forces[w.name] for w in car.wheels()])
    ours = np.array([np.interp(time, result.time, row) for row in forces]).T
    dynamic = np.max(np.abs(contact - contact[0]))
    assert np.max(np.abs(ours - contact)) < COUPLED_CONTACT_TOLERANCE * dynamic
    # at the start every wheel carries its static load (the car settled on the rigid track)
    np.testing.assert_allclose(forces[:, 0], contact[0], rtol=1e-9)


def test_any_vehicle_type_couples_like_the_dedicated_sprung_mass():
    # the registered sprung-mass type through the general coupling equals sprung_mass_crossing
    from railbridge.interaction.crossing import coupled_crossing
    from railbridge.interaction.deck import closed_form_deck
    from railbridge.vehicles.registry import load_vehicle

    vehicle = load_vehicle("sprung-mass")
    body = vehicle.bodies()[0]
    spring = vehicle.suspensions()[0]
    deck = closed_form_deck(BEAM, MODES)
    general = coupled_crossing(deck, vehicle, SPEED, time_step=2.5e-5)
    dedicated = sprung_mass_crossing(
        BEAM,
        MovingOscillator(body.mass, spring.stiffness[2], spring.damping[2]),
        SPEED,
        modes=MODES,
        time_step=2.5e-5,
    )
    summary = dedicated.summary()
    assert np.max(-general.deflection(12.5)) == pytest.approx(
        summary["peak_midspan_deflection_m"], rel=1e-4
    )
    assert np.max(np.abs(general.body_accelerations[body.name])) == pytest.approx(
        summary["peak_vehicle_acceleration_m_s2"], rel=1e-3
    )


def test_a_train_coupled_every_car_on_the_deck_at_once():
    # two cars of the paper's train in one system on the FE beam's modes to 40 Hz, against two
    # linear car models on the closed-form modes (solve_ivp)
    import dataclasses

    from railbridge.bridge import beam_model, load_bridge
    from railbridge.interaction.crossing import coupled_crossing
    from railbridge.interaction.deck import beam_deck
    from railbridge.vehicles.train import load_train
    from railbridge.verification.oracles.linear_car import coupled_vehicle_ode

    bridge = load_bridge("box-girder-36m")
    train = load_train("xia-emu-2x4")
    two = dataclasses.replace(
        train,
        composition=dataclasses.replace(train.composition, number_of_units=1, cars_per_unit=2),
    )
    beam = paper_beam(bridge)
    time, deflection, acceleration, contact = coupled_vehicle_ode(
        beam, train.vehicle, 20.0, 3, offsets=two.car_offsets
    )
    deck = beam_deck(beam_model(bridge), cutoff_frequency=40.0, families=("vertical bending",))
    result = coupled_crossing(deck, two, 20.0, time_step=5e-4)
    assert np.max(-result.deflection(18.0)) == pytest.approx(np.max(-deflection), rel=TOLERANCE)
    assert np.max(np.abs(result.body_accelerations["car 1 carbody"])) == pytest.approx(
        np.max(np.abs(acceleration)), rel=TOLERANCE
    )
    assert len(result.contact_forces) == 16 and "car 2 axle 4 right" in result.contact_forces
    # the static loads at the start; the contact force histories are compared at the default
    # (fine) step in the single-car test: at this 0.5 ms step the jumps where wheels enter and
    # leave the span are 13 % of the dynamic range from the independent solution
    np.testing.assert_allclose(
        [force[0] for force in result.contact_forces.values()], contact[0], rtol=1e-9
    )


def test_the_coupled_car_on_irregular_rails_against_its_linear_model():
    # the manual's checks: the paper's car over harmonic rails (vertical and lateral) coupled to
    # its FE beam's modes, against its linear model on the closed-form modes by solve_ivp
    # (deflection and carbody acceleration 0.5 %, contact forces 2.5 % of their dynamic range
    # away from the inputs' kinks)
    from railbridge.verification.interaction import coupled_irregular_checks

    checks = coupled_irregular_checks()
    assert len(checks) == 3
    for check in checks:
        assert check.passed, (check.name, check.error, check.tolerance)


def test_the_coupled_cars_time_step_convergence():
    # the paper's car on the beam's three closed-form modes (Exudyn, generalized-alpha at
    # spectral radius 0.9) at 2, 1 and 0.5 ms, against the same physics by solve_ivp: the
    # deflection's history error falls as h^1.4 (measured 3.8e-4, 1.5e-4, 5.3e-5 of its peak),
    # not h^2 (the scheme's order on smooth motion): each wheel's vertical velocity jumps where it
    # meets the deck's end slope, and the constraint takes the jump within one step
    from railbridge.bridge import load_bridge
    from railbridge.interaction.crossing import coupled_crossing
    from railbridge.interaction.deck import closed_form_deck
    from railbridge.vehicles.registry import load_vehicle
    from railbridge.verification.oracles.linear_car import coupled_vehicle_ode

    beam = paper_beam(load_bridge("box-girder-36m"))
    car = load_vehicle("xia-passenger-car")
    time, deflection, _, _ = coupled_vehicle_ode(beam, car, 20.0, 3)
    deck = closed_form_deck(beam, 3)
    common = np.arange(0.0, time[-1], 2e-3)
    errors = []
    for step in (2e-3, 1e-3, 5e-4):
        result = coupled_crossing(deck, car, 20.0, time_step=step)
        ours = result.deflection(18.0)[np.round(common / step).astype(int)]
        exact = np.interp(common, time, deflection)
        errors.append(np.max(np.abs(ours - exact)) / np.max(np.abs(exact)))
    assert errors[0] > errors[1] > errors[2]
    order = math.log2(errors[0] / errors[2]) / 2
    assert order > 1.2, errors
