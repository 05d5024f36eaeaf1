"""Vehicles riding on the deflecting deck, solved together with it in one Exudyn system.

The deck on its modes (:mod:`railbridge.interaction.deck`), each vehicle's bodies, and each
massless wheel held on the deck by a coordinate constraint,

    z_wheel - phi(x_wheel(t)) . q - r(x_wheel(t)) = 0,

whose row phi holds the modes' vertical displacement at the wheel's position (zero off the span)
and r the rail's irregularity there; the pre-step function moves the row with the wheel. The
constraint's force is the contact force, which the deck receives through the same row. Index-3
generalized-alpha with modified Newton: the residual always uses the current row, so the
iteration converges to the coupled solution.

:func:`coupled_crossing` builds each vehicle as on the rigid deck
(:func:`railbridge.vehicles.assembly.build_vehicle`, the paper's linear reading), each wheel's
vertical ground constraint replaced by the coupling constraint (the lateral and longitudinal ones
stay on ground: the deck's lateral motion is not fed back). It enters with its front wheel at
x = 0 at t = 0 in static equilibrium on the rigid track before the deck (settled there), the deck
at rest; the run ends ``time_after`` after its last wheel leaves.

With ``irregularities``, each wheel reads its rail at its own track position (x along the deck, 0 at
the first bearing), the rigid-deck run's "wheel" sampling. The vertical irregularity minus its car's
notch on that wheel goes into the coupling's offset, the lateral one into its lateral ground
constraint. The car settles at rest on the profile where its wheels start. Where an input has a kink
(a wheel entering or leaving the deck, an undulation's start) the contact force jumps, and the
multipliers smear the jump over a few steps.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import exudyn as exu
import numpy as np
from exudyn.itemInterface import (
    MarkerNodeCoordinates,
    ObjectConnectorCoordinateVector,
)

from ..arguments import number
from ..constants import STANDARD_GRAVITY
from ..errors import ParameterError, RailbridgeWarning, SimulationError
from ..simulation import add_node_sensor, add_object_sensor, new_system, quiet_settings, read_sensor
from ..track.irregularities import IrregularitySet
from ..vehicles.assembly import build_vehicle, settle
from ..vehicles.base import VehicleType
from ..vehicles.train import Train
from .deck import (
    CONSTRAINT_SPECTRAL_RADIUS,
    NEWTON_TOLERANCES,
    STEPS_PER_PERIOD,
    ModalDeck,
    add_modal_deck,
)

__all__ = [
    "CoupledCrossing",
    "coupled_crossing",
]


@dataclass(frozen=True)
class CoupledCrossing:
    """A vehicle's coupled crossing of a deck.

    Parameters
    ----------
    time : numpy.ndarray
        [s], 0 when the front wheel enters the deck.
    modal_coordinates : numpy.ndarray
        (n_t, modes).
    contact_forces : dict of str to numpy.ndarray
        Each wheel's vertical contact force, compressive positive [N].
    wheel_positions : dict of str to numpy.ndarray
        Each wheel's x along the deck [m].
    body_accelerations : dict of str to numpy.ndarray
        Each body's vertical acceleration [m/s^2].
    deck : ModalDeck
    """

    time: np.ndarray
    modal_coordinates: np.ndarray
    contact_forces: dict[str, np.ndarray]
    wheel_positions: dict[str, np.ndarray]
    body_accelerations: dict[str, np.ndarray]
    deck: ModalDeck

    def deflection(self, x: float, y: float = 0.0) -> np.ndarray:
        """The deck's vertical displacement at (x, y) [m], upward positive."""
        return self.modal_coordinates @ self.deck.rows(np.array([x]), np.array([y]))[0]

    def unloading(self) -> dict[str, dict[str, float | bool]]:
        """Each wheel's largest unloading Delta Q / Q_0, its time and place, and whether its
        contact force would have become tensile."""
        out = {}
        for name, force in self.contact_forces.items():
            static = float(force[0])
            index = int(np.argmin(force))
            out[name] = {
                "static_wheel_load_N": static,
                "max_unloading": float((static - force[index]) / static),
                "time_s": float(self.time[index]),
                "position_m": float(self.wheel_positions[name][index]),
                "tensile": bool(force[index] < 0.0),
            }
        return out


def coupled_crossing(
    deck: ModalDeck,
    vehicle: VehicleType | Train,
    speed: float,
    *,
    eccentricity: float = 0.0,
    gravity: float = STANDARD_GRAVITY,
    time_step: float | None = None,
    time_after: float = 0.0,
    irregularities: IrregularitySet | None = None,
) -> CoupledCrossing:
    """A vehicle or a train crossing a deck on its modes, solved together with it in Exudyn.

    Any registered vehicle type; every car is on the deck at the same time in one system.

    The vehicle is built, enters and reads its rails as the module docstring says.

    Parameters
    ----------
    deck : ModalDeck
    vehicle : VehicleType or Train
        One vehicle, or a train (its vehicle at each of its ``car_offsets`` behind the first):
        then wheels and bodies are named ``"car 2 axle 1 left"``, ``"car 2 carbody"``, ...
    speed : float
        [m/s].
    eccentricity : float
        Of the track axis from the deck axis, + left [m]; a wheel runs at eccentricity + its y.
    gravity : float
        [m/s^2].
    time_step : float, optional
        [s]; by default :data:`STEPS_PER_PERIOD` steps a period of the highest mode kept, at
        most 1 ms.
    time_after : float
        [s].
    irregularities : IrregularitySet, optional
        Rail undulations and wheel notches; None: smooth rails.

    Returns
    -------
    CoupledCrossing

    Warns
    -----
    RailbridgeWarning
        Where a contact force would be tensile (contact is assumed never lost).
    """
    speed = number("speed", speed, "m/s", "positive")
    eccentricity = number("eccentricity", eccentricity, "m", "any")
    gravity = number("gravity", gravity, "m/s^2", "non_negative")
    time_after = number("time_after", time_after, "s", "non_negative")
    wheels = _TrainWheels.of(vehicle, eccentricity)
    duration = (deck.span_length + wheels.front - wheels.rear) / speed + time_after
    time_step, steps = _crossing_steps(deck, duration, time_step)
    system = new_system()  # kept alive while it solves
    mbs = system.mbs
    built = _build_crossing(mbs, deck, wheels, gravity)
    rails = None if irregularities is None else _rail_inputs(mbs, wheels, built, irregularities)
    read = _solve_crossing(mbs, deck, wheels, built, rails, speed, duration, time_step, steps)
    return _crossing(deck, wheels, read, speed, np.arange(steps + 1) * time_step)


@dataclass(frozen=True)
class _TrainWheels:
    """Every wheel of every car of a crossing, in the train's frame (first car's first).

    Parameters
    ----------
    car_type : VehicleType
    prefixes : tuple of str
        Each car's prefix of its items' names (``"car 2 "``; ``""`` for one vehicle).
    local_x, lateral, heights : numpy.ndarray
        Each wheel's x in the train's frame, its lateral position on the deck (eccentricity +
        its y) and its height [m].
    names : tuple of str
        ``"car 2 axle 1 left"``, ...
    rails : tuple of str
        Each wheel's rail.
    notched : tuple of (int, str)
        Each wheel's (car number, wheel name), for its notches.
    """

    car_type: VehicleType
    offsets: tuple[float, ...]
    prefixes: tuple[str, ...]
    local_x: np.ndarray
    lateral: np.ndarray
    heights: np.ndarray
    names: tuple[str, ...]
    rails: tuple[str, ...]
    notched: tuple[tuple[int, str], ...]

    @classmethod
    def of(cls, vehicle: VehicleType | Train, eccentricity: float) -> _TrainWheels:
        """The wheels of one vehicle, or of a train (its vehicle at each of its offsets)."""
        if isinstance(vehicle, Train):
            car_type, offsets = vehicle.vehicle, tuple(float(o) for o in vehicle.car_offsets)
            prefixes = tuple(f"car {number} " for number in range(1, len(offsets) + 1))
        else:
            car_type, offsets, prefixes = vehicle, (0.0,), ("",)
        wheels = car_type.wheels()
        return cls(
            car_type=car_type,
            offsets=offsets,
            prefixes=prefixes,
            local_x=np.array([w.position[0] - offset for offset in offsets for w in wheels]),
            lateral=np.array([eccentricity + w.position[1] for _ in offsets for w in wheels]),
            heights=np.array([float(w.position[2]) for _ in offsets for w in wheels]),
            names=tuple(prefix + w.name for prefix in prefixes for w in wheels),
            rails=tuple(w.rail for _ in offsets for w in wheels),
            notched=tuple((car, w.name) for car in range(1, len(offsets) + 1) for w in wheels),
        )

    @property
    def front(self) -> float:
        """The foremost wheel's x [m]."""
        return float(np.max(self.local_x))

    @property
    def rear(self) -> float:
        """The rearmost wheel's x [m]."""
        return float(np.min(self.local_x))


def _crossing_steps(deck: ModalDeck, duration: float, time_step: float | None) -> tuple[float, int]:
    """The crossing's step [s] (by default :data:`STEPS_PER_PERIOD` a period of the deck's
    highest mode, at most 1 ms) and its number of steps over ``duration`` [s].

    Raises
    ------
    ParameterError
        A bad step, or one giving more than 1e7 steps.
    """
    if time_step is None:
        time_step = min(2.0 * math.pi / float(deck.omega[-1]) / STEPS_PER_PERIOD, 1e-3)
    time_step = number("time_step", time_step, "s", "positive")
    steps = max(int(math.ceil(duration / time_step)), 1)
    if steps > 10_000_000:
        raise ParameterError(f"time_step gives {steps} steps; at most 1e7 [-]")
    return time_step, steps


@dataclass(frozen=True)
class _CrossingSystem:
    """A crossing's items in its Exudyn system: the cars, each wheel's coupling to the deck and
    its lateral ground constraint (wheel by wheel, as :class:`_TrainWheels`), the sensors."""

    cars: tuple[Any, ...]
    couplings: tuple[int, ...]
    lateral: tuple[int, ...]
    sensors: dict[str, int]


def _build_crossing(
    mbs: Any, deck: ModalDeck, wheels: _TrainWheels, gravity: float
) -> _CrossingSystem:
    """The deck on its modes and every car, each wheel's vertical ground constraint replaced by
    its coupling to the deck; sensors on the deck, the couplings' forces and the bodies'
    accelerations."""
    deck_node = add_modal_deck(
        mbs, deck.modal_mass, deck.modal_mass * deck.omega**2, deck.modal_damping
    )
    deck_marker = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=deck_node))
    sensors = {"deck": add_node_sensor(mbs, deck_node, "displacement")}
    car_type, modes = wheels.car_type, deck.number_of_modes
    cars, couplings, lateral = [], [], []
    for prefix, offset in zip(wheels.prefixes, wheels.offsets, strict=True):
        built = build_vehicle(
            mbs, car_type, origin=(-offset, 0.0, 0.0), gravity=gravity, prefix=prefix
        )
        cars.append(built)
        for wheel in car_type.wheels():
            ground = built.wheel_constraints[(wheel.name, "z")]
            mbs.SetObjectParameter(ground, "activeConnector", False)
            lateral.append(built.wheel_constraints[(wheel.name, "y")])
            marker = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=built.wheel_nodes[wheel.name]))
            # the marker includes the node's reference position: its z goes into the offset
            coupling = mbs.AddObject(
                ObjectConnectorCoordinateVector(
                    markerNumbers=[deck_marker, marker],
                    scalingMarker0=np.zeros((1, modes)),
                    scalingMarker1=np.array([[0.0, 0.0, 1.0]]),
                    offset=[float(wheel.position[2])],
                )
            )
            couplings.append(coupling)
            sensors[prefix + wheel.name] = add_object_sensor(mbs, coupling, "force")
        for body in car_type.bodies():
            sensors[f"body {prefix}{body.name}"] = add_node_sensor(
                mbs, built.body_nodes[body.name], "acceleration"
            )
    return _CrossingSystem(tuple(cars), tuple(couplings), tuple(lateral), sensors)


def _rail_inputs(
    mbs: Any, wheels: _TrainWheels, built: _CrossingSystem, irregularities: IrregularitySet
) -> Callable[[np.ndarray], None]:
    """The function that sets, for the wheels at track positions x, each coupling's offset to
    the wheel's height plus its rail's vertical irregularity less its notch, and each lateral
    constraint's offset to its rail's lateral irregularity (each wheel at its own position)."""
    rails, heights = wheels.rails, wheels.heights
    by_rail = {
        rail: np.array([k for k, name in enumerate(rails) if name == rail], dtype=int)
        for rail in set(rails)
    }

    def set_inputs(x: np.ndarray) -> None:
        vertical, side = np.zeros(x.size), np.zeros(x.size)
        for rail, on in by_rail.items():
            vertical[on] = irregularities.rail(rail, "vertical", x[on])
            side[on] = irregularities.rail(rail, "lateral", x[on])
        if irregularities.notches:
            for k, (car, wheel) in enumerate(wheels.notched):
                vertical[k] -= irregularities.notch(car, wheel, x[k : k + 1])[0]
        for k, item in enumerate(built.couplings):
            mbs.SetObjectParameter(item, "offset", [heights[k] + vertical[k]])
            mbs.SetObjectParameter(built.lateral[k], "offset", float(side[k]))

    return set_inputs


def _solve_crossing(
    mbs: Any,
    deck: ModalDeck,
    wheels: _TrainWheels,
    built: _CrossingSystem,
    set_inputs: Callable[[np.ndarray], None] | None,
    speed: float,
    duration: float,
    time_step: float,
    steps: int,
) -> dict[str, np.ndarray]:
    """Assemble, settle and step a crossing; returns the sensors' histories.

    Every car settles on the rigid track before the deck, on the rails' profile where the wheels
    start (``set_inputs``). The crossing of ``duration`` [s] at ``speed`` [m/s] is ``steps`` of
    ``time_step`` [s]; each step's pre-step function moves the couplings' rows (and the rails'
    inputs) with the wheels."""
    shift = wheels.local_x - wheels.front

    def pre_step(main_system: object, t: float) -> bool:
        x = speed * min(t, duration) + shift
        rows = deck.rows(x, wheels.lateral)
        for item, row in zip(built.couplings, rows, strict=True):
            mbs.SetObjectParameter(item, "scalingMarker0", row[np.newaxis, :])
        if set_inputs is not None:
            set_inputs(x)
        return True

    mbs.Assemble()
    if set_inputs is not None:  # at rest on the rails' profile where the wheels start
        set_inputs(shift)
    settle(mbs, built.cars[0])  # every car on the rigid track before the deck (every row zero)
    return solve_coupled(
        mbs,
        pre_step,
        built.sensors,
        time_step=time_step,
        steps=steps,
        spectral_radius=CONSTRAINT_SPECTRAL_RADIUS,
        sparse=True,  # a train's bodies and wheels are many
        what=f"coupled crossing of {wheels.car_type.name!r}",
    )


def _crossing(
    deck: ModalDeck,
    wheels: _TrainWheels,
    read: dict[str, np.ndarray],
    speed: float,
    time: np.ndarray,
) -> CoupledCrossing:
    """The crossing's histories from its sensors at ``time`` [s]; a warning where a contact
    force would be tensile."""
    shift = wheels.local_x - wheels.front
    # the constraint's force is minus the compressive contact force (+1 on the wheel)
    forces = {name: -np.array(read[name][:, 0]) for name in wheels.names}
    tensile = [name for name, force in forces.items() if np.min(force) < 0.0]
    if tensile:
        warnings.warn(
            f"coupled crossing of {wheels.car_type.name!r}: the contact force would be tensile "
            f"at {', '.join(tensile)}; contact is assumed never lost",
            RailbridgeWarning,
            stacklevel=3,
        )
    bodies = wheels.car_type.bodies()
    return CoupledCrossing(
        time=time,
        modal_coordinates=np.array(read["deck"]),
        contact_forces=forces,
        wheel_positions={name: speed * time + shift[k] for k, name in enumerate(wheels.names)},
        body_accelerations={
            prefix + body.name: np.array(read[f"body {prefix}{body.name}"][:, 2])
            for prefix in wheels.prefixes
            for body in bodies
        },
        deck=deck,
    )


def solve_coupled(
    mbs: Any,
    pre_step: Callable[[Any, float], bool],
    sensors: dict[str, int],
    *,
    time_step: float,
    steps: int,
    spectral_radius: float,
    sparse: bool,
    what: str,
) -> dict[str, np.ndarray]:
    """Step an assembled coupled system by generalized-alpha with modified Newton, the pre-step
    function moving the wheels' rows; the sensors' histories on the step grid."""
    mbs.SetPreStepUserFunction(pre_step)
    settings = quiet_settings(sparse=sparse)
    settings.solution.sensors.writePeriod = time_step
    integration = settings.timeIntegration
    integration.endTime = steps * time_step
    integration.numberOfSteps = steps
    integration.generalizedAlpha.spectralRadius = spectral_radius
    integration.newton.useModifiedNewton = True
    integration.newton.relativeTolerance, integration.newton.absoluteTolerance = NEWTON_TOLERANCES
    printing = exu.config.printToConsole
    exu.config.printToConsole = False
    try:
        success = mbs.SolveDynamic(settings, storeSolver=False)
    except (exu.ExudynError, RuntimeError) as error:
        raise SimulationError(f"{what} failed: {error}") from error
    finally:
        exu.config.printToConsole = printing
        mbs.SetPreStepUserFunction(0)
    if success is False:
        raise SimulationError(f"{what} failed (Exudyn's solver returned False)")
    return {
        name: read_sensor(mbs, sensor, time_step=time_step, number_of_steps=steps, what=what)[1]
        for name, sensor in sensors.items()
    }
