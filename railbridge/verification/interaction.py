"""The manual's section on vehicle-bridge interaction: the sprung mass of Yang and Yau's
benchmark and its limits, the paper's car coupled to its beam's modes, the coupled scenario and
the notch, each against a second method."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..analysis import run_scenario
from ..bridge.simple_span import SimpleSpan
from ..interaction.crossing import coupled_crossing
from ..interaction.deck import beam_deck
from ..interaction.sprung_mass import MovingOscillator, sprung_mass_crossing
from ..parameters.schema import Meta
from ..track.irregularities import IrregularitySet, Undulation, load_irregularities
from ..vehicles.registry import load_vehicle
from .bridges import paper_bridge
from .check import Check, Curves, Section, of_peak_check, relative_check
from .coupled_scenario import (
    COUPLED_SCENARIO_CONTACT_TOLERANCE,
    COUPLED_SCENARIO_KINK_WINDOW,
    coupled_scenario,
    coupled_scenario_comparison,
)
from .oracles.linear_car import coupled_vehicle_ode
from .oracles.sprung_mass import moving_mass_ode, sprung_mass_ode

__all__ = [
    "COUPLED_CONTACT_TOLERANCE",
    "COUPLED_NOTCH_CONTACT_TOLERANCE",
    "INTERACTION_BEAM",
    "INTERACTION_TOLERANCE",
    "INTERACTION_VEHICLE",
    "KINK_WINDOW",
    "SECTION",
    "coupled_irregular_checks",
    "coupled_notch_checks",
    "coupled_scenario_checks",
    "interaction_checks",
]

INTERACTION_BEAM = (25.0, 2.87e9, 2.9, 2303.0)
"""Yang and Yau's (1997) beam: L [m], E [N/m^2], I [m^4], m [kg/m]."""
INTERACTION_VEHICLE = (5750.0, 1595e3)
"""Their sprung mass: M [kg], k [N/m]; at 100 km/h, ten modes."""
INTERACTION_TOLERANCE = 0.005
"""0.5 % on the peaks, for two integrations of the same equations (measured 6e-7 on the
sprung mass's deflection, 2.5e-6 on its acceleration)."""
COUPLED_CONTACT_TOLERANCE = 0.025
"""The coupled car's contact forces against the independent solution, of their dynamic range
(tests/test_interaction.py: measured 1.9 %, at the wheels' entry and exit)."""
KINK_WINDOW = 0.01
"""Around a kink of a wheel's input (entering or leaving the deck, an undulation's start) the
contact force jumps and the multipliers smear the jump over a few steps: the contact forces are
compared outside 10 ms either side [s] (inside, 8 % of the dynamic range; outside, 1.5 %)."""
COUPLED_NOTCH_CONTACT_TOLERANCE = 0.02
"""The notched wheel's extreme contact forces, iteration against the monolithic system, of the
contact force's dynamic range [-]. Measured: 0.4 % on the least and 1.3 % on the largest. The
iteration's coupling increments are on the bridge's 1.5 ms steps, the notch's 2.5 ms impact on
the car's 0.25 ms ones; the monolithic system resolves the coupled impact at 0.25 ms."""
CAR_SPEED = 20.0
"""The speed of the paper's car coupled to its beam [m/s]."""


def _sprung_mass_checks() -> tuple[list[Check], Curves]:
    """Yang and Yau's sprung mass coupled in Exudyn against solve_ivp; a very soft suspension
    against the moving force and a very stiff one against the moving mass."""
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
        relative_check(
            "sprung mass, 100 km/h: peak mid-span deflection (coupled Exudyn vs solve_ivp)",
            summary["peak_midspan_deflection_m"],
            float(np.max(-deflection)),
            "m",
            INTERACTION_TOLERANCE,
        ),
        relative_check(
            "sprung mass, 100 km/h: peak vehicle acceleration (coupled Exudyn vs solve_ivp)",
            summary["peak_vehicle_acceleration_m_s2"],
            float(np.max(np.abs(acceleration))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        relative_check(
            "a 0.05 Hz suspension: peak deflection against the moving force (Fryba)",
            soft_summary["peak_midspan_deflection_m"],
            soft_summary["moving_force_peak_midspan_deflection_m"],
            "m",
            INTERACTION_TOLERANCE,
        ),
        relative_check(
            "a 1e11 N/m suspension: peak deflection against the moving mass (solve_ivp)",
            stiff.summary()["peak_midspan_deflection_m"],
            float(np.max(-moving_mass)),
            "m",
            INTERACTION_TOLERANCE,
        ),
    ]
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


def _contact_check(
    label: str,
    ours: np.ndarray,
    oracle: np.ndarray,
    keep: np.ndarray,
    tolerance: float,
    away: str,
) -> Check:
    """Contact forces (times, wheels) against the oracle's where ``keep``, of the oracle's
    dynamic range (its difference from its first value)."""
    difference = np.where(keep[:, None], np.abs(ours - oracle), 0.0)
    index = np.unravel_index(int(np.argmax(difference)), difference.shape)
    return Check(
        f"{label}: contact forces, of their dynamic range{away}",
        float(ours[index]),
        float(oracle[index]),
        "N",
        float(difference[index] / np.max(np.abs(oracle - oracle[0]))),
        tolerance,
        "of range",
    )


def _coupled_car_comparison(
    label: str,
    *,
    modes: int,
    cutoff: float,
    irregularities: IrregularitySet | None = None,
    time_step: float | None = None,
    kink_window: float = 0.0,
) -> list[Check]:
    """The paper's car coupled to its FE beam's modes against its linear model on closed-form ones.

    Exudyn at 20 m/s with the beam's vertical modes up to ``cutoff``, against the linear model on
    the first ``modes`` closed-form modes by solve_ivp. Compared: the peak mid-span deflection,
    the peak carbody acceleration, and the contact forces of their dynamic range,
    ``kink_window`` [s] away from the inputs' kinks."""
    bridge, model = paper_bridge()
    car = load_vehicle("xia-passenger-car")
    section, span, speed = bridge.section, bridge.geometry.span_length, CAR_SPEED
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
    away = f", {1e3 * kink_window:g} ms away from the inputs' kinks" if kink_window else ""
    return [
        relative_check(
            f"{label}: peak mid-span deflection",
            float(np.max(-result.deflection(span / 2))),
            float(np.max(-deflection)),
            "m",
            INTERACTION_TOLERANCE,
        ),
        relative_check(
            f"{label}: peak carbody vertical acceleration",
            float(np.max(np.abs(result.body_accelerations["carbody"]))),
            float(np.max(np.abs(acceleration))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        _contact_check(label, ours, contact, keep, COUPLED_CONTACT_TOLERANCE, away),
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


def coupled_scenario_checks(bridge_model: str = "modal") -> list[Check]:
    """Two cars of the paper's train coupled to its bridge in a scenario (by iteration, the
    scenario's bridge model) against the cars' linear model on the closed-form modes in one ODE
    system (solve_ivp)."""
    run = run_scenario(coupled_scenario(bridge_model=bridge_model))
    parts = coupled_scenario_comparison(run)
    label = f"two cars, coupled scenario, {bridge_model} bridge (iteration vs solve_ivp)"
    ours, oracle = parts["contact"]
    window = f", {1e3 * COUPLED_SCENARIO_KINK_WINDOW:g} ms away from the wheels' entries and exits"
    return [
        relative_check(
            f"{label}: peak mid-span deflection",
            float(np.max(-parts["deflection"][0])),
            float(np.max(-parts["deflection"][1])),
            "m",
            INTERACTION_TOLERANCE,
        ),
        relative_check(
            f"{label}: peak carbody vertical acceleration",
            float(np.max(np.abs(parts["acceleration"][0]))),
            float(np.max(np.abs(parts["acceleration"][1]))),
            "m/s^2",
            INTERACTION_TOLERANCE,
        ),
        _contact_check(
            label, ours, oracle, parts["away"][0], COUPLED_SCENARIO_CONTACT_TOLERANCE, window
        ),
    ]


def _notch_runs():
    """One car of the paper's train with the notch only: the scenario's coupled run (modal
    bridge) and the monolithic Exudyn crossing of the same car over the same beam's modes."""
    base = coupled_scenario(cars=1, speed=CAR_SPEED, bridge_model="modal", undamped=False)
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
    mono = coupled_crossing(deck, vehicle, CAR_SPEED, irregularities=notch_only, time_step=2.5e-4)
    return run, mono, vehicle


def coupled_notch_checks() -> list[Check]:
    """One car of the paper's train over its bridge at 20 m/s, coupled, with the paper's notch.

    The bridge is damped, the track on the axis, the rails smooth but for the notch. The
    scenario's iteration (modal bridge) is compared with the monolithic Exudyn system
    (:func:`railbridge.interaction.crossing.coupled_crossing`: the beam's vertical modes to
    130 Hz, 0.25 ms steps, the same Rayleigh damping). Two methods apart: one system against a
    staggered iteration with the car's linear superposition."""
    run, mono, vehicle = _notch_runs()
    front = max(w.position[0] for w in vehicle.wheels())
    car = run.train_run.car_run(1)
    head = CAR_SPEED * mono.time - front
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
        relative_check(
            f"{label}: peak mid-span deflection",
            float(np.max(-deflection)),
            float(np.max(-mono.deflection(18.0)[keep])),
            "m",
            INTERACTION_TOLERANCE,
        ),
        of_peak_check(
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


def interaction_checks() -> tuple[list[Check], Curves]:
    """The sprung mass and its limits, the paper's car coupled (smooth and harmonic rails), the
    coupled scenario on both bridge models, the notch."""
    checks, curves = _sprung_mass_checks()
    checks += _coupled_car_checks() + coupled_irregular_checks()
    checks += coupled_scenario_checks("modal") + coupled_scenario_checks("fe")
    checks += coupled_notch_checks()
    return checks, curves


SECTION = Section(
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
    interaction_checks,
    "0.5 % on the peak deflection and the peak vehicle acceleration, for two solutions of the "
    "same coupled system by different methods (coupled in Exudyn or by the scenario's "
    "iteration, against solve_ivp or the monolithic Exudyn system); the contact forces to 2 to "
    "3 % of their dynamic range, as each row states",
    figure="position of the wheel [m]|mid-span deflection [mm]",
)
"""The manual's section."""
