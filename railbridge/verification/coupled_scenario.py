"""The paper's scenario made comparable with the coupled car's independent ODE
(:func:`~railbridge.verification.oracles.linear_car.coupled_vehicle_ode`), and the comparison of
a coupled run with it: used by the sections on vehicle-bridge interaction and on imported
modes."""

from __future__ import annotations

import dataclasses
import warnings
from typing import Any

import numpy as np

from ..bridge.parameters import Bridge
from ..bridge.simple_span import SimpleSpan
from ..constants import STANDARD_GRAVITY
from ..errors import RailbridgeWarning
from ..scenario import Scenario, load_scenario
from ..scenario_run import ScenarioRun
from ..track.irregularities import load_irregularities
from .oracles.linear_car import coupled_vehicle_ode

__all__ = [
    "COUPLED_SCENARIO_CONTACT_TOLERANCE",
    "COUPLED_SCENARIO_KINK_WINDOW",
    "COUPLED_SCENARIO_MODES",
    "coupled_scenario",
    "coupled_scenario_comparison",
]

COUPLED_SCENARIO_MODES = 6
"""The closed-form modes of the coupled scenario's oracle [-], on the paper's two cars at 20 m/s.

With 3 modes the carbody's acceleration is 0.7 % (its history 1.9 %) from the FE beam's, whose
modal bridge also has the static correction of the rest. With 6 and 12 it is 0.015 % and 0.005 %
(history 0.07 %). The deflection is 0.07 %, 0.018 % and 0.007 % from it."""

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
) -> Scenario:
    """The paper's n = 5 scenario made comparable with the coupled car's ODE.

    Parameters
    ----------
    cars : int
        Cars of its train over its bridge.
    speed : float
        [m/s].
    bridge_model : str
        ``"modal"`` or ``"fe"``.
    undamped : bool
        The bridge undamped, or with its damping.
    **passage
        Further fields of the scenario's ``passage``.

    Returns
    -------
    Scenario
        The track on the deck's axis, smooth rails, every wheel its own load,
        g = 9.80665 m/s^2, ``interaction = "coupled"``.
    """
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
    run: ScenarioRun, beam_bridge: Bridge | None = None
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """A coupled run of :func:`coupled_scenario` and its independent solution.

    Parameters
    ----------
    run : ScenarioRun
        The coupled run.
    beam_bridge : Bridge or None
        The beam whose closed-form modes the oracle takes; by default the run's own bridge (give
        the beam when the run's deck is a modes file exported from it).

    Returns
    -------
    dict
        On the oracle's times while the first car's run lasts, each (ours, oracle):
        ``"deflection"`` (the train's part at mid-span), ``"acceleration"`` (the first
        carbody's), ``"contact"`` (every wheel of every car), ``"away"`` (the times
        :data:`COUPLED_SCENARIO_KINK_WINDOW` away from a wheel's entry or exit).
    """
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
    ours = _run_on_oracle_times(run, head)
    wheels_x = np.array([w.position[0] - o for o in train.car_offsets for w in vehicle.wheels()])
    kinks = np.concatenate([front - wheels_x, front - wheels_x + span]) / speed
    away = np.min(np.abs(time[:, None] - kinks[None, :]), axis=1) > COUPLED_SCENARIO_KINK_WINDOW
    return {
        "deflection": (ours["deflection"], deflection[keep]),
        "acceleration": (ours["acceleration"], acceleration[keep]),
        "contact": (ours["contact"], contact[keep]),
        "away": (away, away),
    }


def _run_on_oracle_times(run: ScenarioRun, head: np.ndarray) -> dict[str, np.ndarray]:
    """The run's mid-span deflection (the train's part), first carbody acceleration and every
    wheel's contact force with the first car's centre at ``head`` [m]."""
    uz = run.result.histories["vertical displacement midspan"]
    first = run.train_run.car_run(1)
    column = first.dofs.index(("carbody", "z"))
    forces = []
    for car, offset in enumerate(run.scenario.train.car_offsets, start=1):
        car_run = run.train_run.car_run(car)
        for k in range(len(car_run.wheel_names)):
            forces.append(np.interp(head - offset, car_run.position, car_run.vertical_force[:, k]))
    return {
        "deflection": np.interp(head, run.result.train_position, uz - uz[0]),
        "acceleration": np.interp(head, first.position, first.acceleration[:, column]),
        "contact": np.array(forces).T,
    }
