"""The classical benchmark of vehicle-bridge interaction: a sprung mass crossing a simple beam.

A point mass on a spring and a dashpot over a massless wheel crosses a simply supported
Euler-Bernoulli beam at constant speed, the two solved together in Exudyn; the moving force of the
same weight is given beside it (the uncoupled reading). References: L. Frýba, *Vibration of Solids
and Structures under Moving Loads*, 1999, ch. 8; Y.-B. Yang, J.-D. Yau and Y.-S. Wu,
*Vehicle-Bridge Interaction Dynamics*, 2004, ch. 2. Contact is assumed never lost: a tensile
contact force is reported, not modelled.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import exudyn as exu
import numpy as np
from exudyn.itemInterface import (
    MarkerNodeCoordinate,
    MarkerNodeCoordinates,
    ObjectConnectorCoordinateSpringDamper,
    ObjectConnectorCoordinateVector,
    ObjectGenericODE2,
)

from ..arguments import integer, number
from ..bridge.simple_span import SimpleSpan
from ..closed_form import moving_force_deflection
from ..constants import STANDARD_GRAVITY
from ..errors import ParameterError, RailbridgeWarning
from ..simulation import add_node_sensor, add_object_sensor, new_system
from .crossing import solve_coupled
from .deck import SPECTRAL_RADIUS, STEPS_PER_PERIOD, add_modal_deck, add_node

__all__ = [
    "MovingOscillator",
    "SprungMassCrossing",
    "sprung_mass_crossing",
]


@dataclass(frozen=True)
class MovingOscillator:
    """The benchmark's sprung mass: a point mass on a spring and a dashpot over a massless wheel
    (the "moving oscillator" of the literature; the vehicle type of the same physics is
    :class:`railbridge.vehicles.sprung_mass.SprungMass`).

    Parameters
    ----------
    mass : float
        M [kg].
    stiffness : float
        k [N/m].
    damping : float
        c [N s/m] (0: undamped).
    """

    mass: float
    stiffness: float
    damping: float = 0.0

    def __post_init__(self) -> None:
        number("MovingOscillator.mass", self.mass, "kg", "positive")
        number("MovingOscillator.stiffness", self.stiffness, "N/m", "positive")
        number("MovingOscillator.damping", self.damping, "N s/m", "non_negative")

    @property
    def frequency(self) -> float:
        """sqrt(k / M) / 2 pi [Hz]."""
        return math.sqrt(self.stiffness / self.mass) / (2.0 * math.pi)


@dataclass(frozen=True)
class SprungMassCrossing:
    """The coupled crossing's histories (from the entry of the wheel to its exit).

    Parameters
    ----------
    time : numpy.ndarray
        [s], 0 when the wheel enters the span.
    position : numpy.ndarray
        The wheel's x [m].
    midspan_deflection : numpy.ndarray
        Upward positive [m].
    vehicle_acceleration : numpy.ndarray
        The mass's vertical acceleration [m/s^2].
    contact_force : numpy.ndarray
        Compressive positive, the vehicle's weight included [N].
    moving_force_midspan_deflection : numpy.ndarray
        The same beam under the constant moving force M g (uncoupled) [m].
    modal_coordinates, modal_velocities : numpy.ndarray
        (n_t, modes) [m] and [m/s].
    vehicle_displacement, vehicle_velocity : numpy.ndarray
        The mass's vertical motion from its static position [m] and [m/s].
    """

    time: np.ndarray
    position: np.ndarray
    midspan_deflection: np.ndarray
    vehicle_acceleration: np.ndarray
    contact_force: np.ndarray
    moving_force_midspan_deflection: np.ndarray
    modal_coordinates: np.ndarray
    modal_velocities: np.ndarray
    vehicle_displacement: np.ndarray
    vehicle_velocity: np.ndarray

    def unloading(self) -> dict[str, float | bool]:
        """The wheel's unloading Delta Q / Q_0 (a running-safety indicator): its largest value,
        when and where, and whether the contact force would have become tensile."""
        static = float(self.contact_force[0])
        index = int(np.argmin(self.contact_force))
        return {
            "static_wheel_load_N": static,
            "max_unloading": float((static - self.contact_force[index]) / static),
            "time_s": float(self.time[index]),
            "position_m": float(self.position[index]),
            "tensile": bool(self.contact_force[index] < 0.0),
        }

    def summary(self) -> dict[str, float]:
        """The benchmark's figures (deflections as positive magnitudes)."""
        peak = int(np.argmax(-self.midspan_deflection))
        return {
            "peak_midspan_deflection_m": float(-self.midspan_deflection[peak]),
            "position_at_peak_m": float(self.position[peak]),
            "peak_vehicle_acceleration_m_s2": float(np.max(np.abs(self.vehicle_acceleration))),
            "contact_force_min_N": float(np.min(self.contact_force)),
            "contact_force_max_N": float(np.max(self.contact_force)),
            "moving_force_peak_midspan_deflection_m": float(
                np.max(-self.moving_force_midspan_deflection)
            ),
        }


def sprung_mass_crossing(
    beam: SimpleSpan,
    vehicle: MovingOscillator,
    speed: float,
    *,
    modes: int = 10,
    time_step: float | None = None,
    gravity: float = STANDARD_GRAVITY,
) -> SprungMassCrossing:
    """A sprung mass crossing a simply supported beam at constant speed, coupled (Exudyn).

    The wheel enters at x = 0 at t = 0 with the vehicle in static equilibrium (the spring
    compressed by M g / k, at rest) and the beam at rest undeformed; the run ends when the wheel
    leaves (x = L). The beam's own weight is left out (its static deflection does not interact).

    Parameters
    ----------
    beam : SimpleSpan
        The beam (:meth:`SimpleSpan.from_stiffness` for E I); its closed-form modes.
    vehicle : MovingOscillator
    speed : float
        [m/s].
    modes : int
        Beam modes kept [-].
    time_step : float, optional
        [s]; by default :data:`STEPS_PER_PERIOD` steps a period of the highest mode kept or of
        the vehicle, whichever is shorter, and at least 200 steps over the span.
    gravity : float
        [m/s^2].

    Returns
    -------
    SprungMassCrossing

    Warns
    -----
    RailbridgeWarning
        Where the contact force would be tensile (contact is assumed never lost).
    """
    speed = number("speed", speed, "m/s", "positive")
    modes = integer("modes", modes, minimum=1)
    gravity = number("gravity", gravity, "m/s^2", "non_negative")
    omega = beam.angular_frequencies(modes)
    time_step, steps = _crossing_steps(beam, vehicle, speed, omega, time_step)
    weight = vehicle.mass * gravity
    system = new_system()  # kept alive while it solves
    mbs = system.mbs
    contact, sensors = _build_sprung_mass(mbs, beam, vehicle, omega, weight)
    read = _solve_sprung_mass(mbs, beam, modes, contact, sensors, speed, time_step, steps)
    return _crossing(beam, read, weight, speed, np.arange(steps + 1) * time_step)


def _crossing_steps(
    beam: SimpleSpan,
    vehicle: MovingOscillator,
    speed: float,
    omega: np.ndarray,
    time_step: float | None,
) -> tuple[float, int]:
    """The crossing's step [s] (made a whole fraction of the crossing's duration) and number
    of steps (see :func:`sprung_mass_crossing`'s ``time_step``).

    Raises
    ------
    ParameterError
        A bad step, or one giving more than 1e7 steps over the span.
    """
    crossing = beam.span_length / speed
    if time_step is None:
        highest = max(float(omega[-1]), 2.0 * math.pi * vehicle.frequency)
        time_step = min(2.0 * math.pi / highest / STEPS_PER_PERIOD, crossing / 200.0)
    time_step = number("time_step", time_step, "s", "positive")
    steps = max(int(round(crossing / time_step)), 1)
    time_step = crossing / steps
    if steps > 10_000_000:
        raise ParameterError(f"time_step gives {steps} steps over the span; at most 1e7 [-]")
    return time_step, steps


def _build_sprung_mass(
    mbs: Any, beam: SimpleSpan, vehicle: MovingOscillator, omega: np.ndarray, weight: float
) -> tuple[int, dict[str, int]]:
    """The beam on its modes, the mass on its spring and dashpot over a massless wheel, the
    wheel held on the beam by a constraint whose row the pre-step function moves: (the
    constraint, the sensors)."""
    modes = omega.size
    masses = np.full(modes, beam.modal_mass)
    stiffness = masses * omega**2
    damping = 2.0 * beam.damping_ratio * omega * masses
    deck = add_modal_deck(mbs, masses, stiffness, damping)
    body = add_node(mbs, 1)
    mbs.AddObject(
        ObjectGenericODE2(
            nodeNumbers=[body],
            massMatrix=exu.MatrixContainer(np.array([[vehicle.mass]])),
            forceVector=[-weight],
        )
    )
    wheel = add_node(mbs, 1)
    body_marker = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=body, coordinate=0))
    wheel_marker = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=wheel, coordinate=0))
    # force on the body's marker k (z_wheel - z_body - offset) upwards: offset -M g / k leaves
    # the spring carrying M g at z_body = z_wheel (the static equilibrium the vehicle enters in)
    suspension = mbs.AddObject(
        ObjectConnectorCoordinateSpringDamper(
            markerNumbers=[body_marker, wheel_marker],
            stiffness=vehicle.stiffness,
            damping=vehicle.damping,
            offset=-weight / vehicle.stiffness,
        )
    )
    deck_markers = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=deck))
    wheel_markers = mbs.AddMarker(MarkerNodeCoordinates(nodeNumber=wheel))
    contact = mbs.AddObject(
        ObjectConnectorCoordinateVector(
            markerNumbers=[deck_markers, wheel_markers],
            scalingMarker0=np.zeros((1, modes)),
            scalingMarker1=np.ones((1, 1)),
            offset=[0.0],
        )
    )
    sensors = {
        "deck": add_node_sensor(mbs, deck, "displacement"),
        "deck rate": add_node_sensor(mbs, deck, "velocity"),
        "body": add_node_sensor(mbs, body, "acceleration"),
        "body position": add_node_sensor(mbs, body, "displacement"),
        "body rate": add_node_sensor(mbs, body, "velocity"),
        "suspension": add_object_sensor(mbs, suspension, "force"),
    }
    return contact, sensors


def _solve_sprung_mass(
    mbs: Any,
    beam: SimpleSpan,
    modes: int,
    contact: int,
    sensors: dict[str, int],
    speed: float,
    time_step: float,
    steps: int,
) -> dict[str, np.ndarray]:
    """Assemble and step the crossing at ``speed`` [m/s], ``steps`` of ``time_step`` [s], each
    step's pre-step function moving the contact's row (the shapes of the beam's first
    ``modes`` modes under the wheel) with the wheel; the sensors' histories."""
    shapes, crossing = beam.shapes, beam.span_length / speed

    def pre_step(main_system: object, t: float) -> bool:
        row = shapes(speed * min(t, crossing), modes)[np.newaxis, :]
        mbs.SetObjectParameter(contact, "scalingMarker0", row)
        return True

    mbs.Assemble()
    return solve_coupled(
        mbs,
        pre_step,
        sensors,
        time_step=time_step,
        steps=steps,
        spectral_radius=SPECTRAL_RADIUS,
        sparse=False,
        what="coupled sprung-mass crossing",
    )


def _crossing(
    beam: SimpleSpan, read: dict[str, np.ndarray], weight: float, speed: float, time: np.ndarray
) -> SprungMassCrossing:
    """The crossing's histories from its sensors at ``time`` [s], the moving force of the
    vehicle's ``weight`` [N] beside them; a warning where the contact force would be tensile."""
    modes = read["deck"].shape[1]
    position = speed * time
    middle = beam.shapes(beam.span_length / 2.0, modes)
    q = np.array(read["deck"])
    # the suspension's force output is k (z_wheel - z_body - offset) + c (...): upward on the
    # body, the compressive contact force of a massless wheel
    contact_force = np.array(read["suspension"][:, 0])
    tensile = np.flatnonzero(contact_force < 0.0)
    if tensile.size:
        first = int(tensile[0])
        warnings.warn(
            f"sprung-mass crossing: the contact force would be tensile (the wheel would lift) "
            f"from t = {time[first]:.4g} s, x = {position[first]:.3g} m, "
            f"{tensile.size} of {time.size} steps; contact is assumed never lost",
            RailbridgeWarning,
            stacklevel=3,
        )
    moving_force = moving_force_deflection(
        beam.span_length / 2.0,
        time,
        -weight,
        speed,
        beam.span_length,
        beam.bending_stiffness,
        beam.mass_per_length,
        beam.damping_ratio,
        modes,
    )
    return SprungMassCrossing(
        time=time,
        position=position,
        midspan_deflection=q @ middle,
        vehicle_acceleration=np.array(read["body"][:, 0]),
        contact_force=contact_force,
        moving_force_midspan_deflection=np.ravel(moving_force),
        modal_coordinates=q,
        modal_velocities=np.array(read["deck rate"]),
        vehicle_displacement=np.array(read["body position"][:, 0]),
        vehicle_velocity=np.array(read["body rate"][:, 0]),
    )
