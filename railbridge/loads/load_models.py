"""The load models: how a train's forces reach the deck as moving loads (the one home).

Two models, side by side (a scenario's ``[passage] load_model``):

- ``"condensed"`` (the paper's): each car's wheel forces condensed into the five loads of
  :func:`railbridge.loads.condensation.condense` at its centre of gravity, at the track's
  eccentricity plus the centre of gravity's lateral offset;
- ``"wheels"``: each wheel's vertical and lateral force at its own position and rail.

Both serve both analyses: :func:`passage_loads` moves the cars' forces from their rigid-deck runs
(:class:`~railbridge.vehicles.train_run.TrainRun`) over the span in time; :func:`static_loads`
places the cars' static loads (times a code's impact coefficient, with its lateral force) at a
sequence of train positions.

Pure numpy/scipy on the vehicles' static wheel loads
(:func:`railbridge.vehicles.assembly.static_wheel_loads`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from ..arguments import choice, number
from ..vehicles.assembly import static_wheel_loads
from ..vehicles.base import VehicleType
from ..vehicles.train import Train
from .condensation import CONDENSED_LOADS, condense
from .moving_loads import MovingLoads

__all__ = [
    "ENTRY_MARGIN",
    "LOAD_MODELS",
    "LoadModel",
    "LoadPoints",
    "car_loads",
    "load_points",
    "passage_loads",
    "passage_window",
    "static_loads",
]

LoadModel = Literal["condensed", "wheels"]
"""How the train's loads reach the deck: condensed at each car's centre of gravity, or per wheel."""

LOAD_MODELS: tuple[str, ...] = ("condensed", "wheels")
"""The readings of :data:`LoadModel`."""

ENTRY_MARGIN = 1.0
"""Distance of the first load before the span at time 0 of a passage [m]."""

_BOUNCE, _SWAY, _ROLL = (CONDENSED_LOADS.index(name) for name in CONDENSED_LOADS[:3])


@dataclass(frozen=True, slots=True)
class LoadPoints:
    """Where a car's loads act, in the vehicle frame.

    Parameters
    ----------
    x : numpy.ndarray
        (n_points,) distance of each load point ahead of the reference point [m].
    y : numpy.ndarray
        (n_points,) lateral offset of each load point from the track axis, to the left [m].
    """

    x: np.ndarray
    y: np.ndarray

    @property
    def front(self) -> float:
        """The foremost point's x [m]."""
        return float(self.x.max())

    @property
    def rear(self) -> float:
        """The rearmost point's x [m]."""
        return float(self.x.min())


def load_points(
    vehicle: VehicleType, load_model: str, reference: Literal["centre", "gravity"] = "centre"
) -> LoadPoints:
    """The load points of a car in a load model.

    Parameters
    ----------
    vehicle : VehicleType
        The car.
    load_model : {"condensed", "wheels"}
        One point at the centre of gravity, or one per wheel (in the order of
        ``vehicle.wheels()``).
    reference : {"centre", "gravity"}
        Whether x is measured from the vehicle frame's origin (the car's centre) or from its
        centre of gravity.
    """
    choice("load_model", load_model, LOAD_MODELS)
    choice("reference", reference, ("centre", "gravity"))
    cg = vehicle.centre_of_gravity
    if load_model == "condensed":
        x = np.array([cg[0] if reference == "centre" else 0.0])
        return LoadPoints(x=x, y=np.array([cg[1]]))
    wheels = vehicle.wheels()
    wheel_x = np.array([w.position[0] for w in wheels], dtype=float)
    if reference == "gravity":
        wheel_x = wheel_x - float(cg[0])
    return LoadPoints(x=wheel_x, y=np.array([w.position[1] for w in wheels], dtype=float))


def car_loads(
    vehicle: VehicleType, vertical: np.ndarray, lateral: np.ndarray, load_model: str
) -> np.ndarray:
    """A car's loads on the track at its load points, from the rail's forces on its wheels.

    Parameters
    ----------
    vehicle : VehicleType
        The car.
    vertical, lateral : numpy.ndarray
        (..., n_wheels) upward and leftward force of the rail on each wheel [N].
    load_model : {"condensed", "wheels"}
        The load model.

    Returns
    -------
    numpy.ndarray
        (..., n_points, 5) the loads on the track in the order of
        :data:`railbridge.loads.condensation.CONDENSED_LOADS` (condensed: one point; wheels: the
        bounce and sway forces of each wheel, minus the rail's forces on it).
    """
    choice("load_model", load_model, LOAD_MODELS)
    vertical = np.asarray(vertical, dtype=float)
    lateral = np.asarray(lateral, dtype=float)
    if load_model == "condensed":
        wheels = [w.position for w in vehicle.wheels()]
        return condense(vertical, lateral, wheels, vehicle.centre_of_gravity)[..., np.newaxis, :]
    loads = np.zeros((*vertical.shape, len(CONDENSED_LOADS)))
    loads[..., _BOUNCE] = -vertical
    loads[..., _SWAY] = -lateral
    return loads


def moving_average(values: np.ndarray, window: int) -> np.ndarray:
    """Moving average of a 1-D signal over ``window`` samples (impulse-preserving), the ends
    extended by their values.

    The window of ``scipy.ndimage.uniform_filter1d(values, window, mode="nearest")``: samples
    i - window // 2 ... i + (window - 1) // 2 (the tests compare the two to round-off), without
    importing scipy.ndimage, slow to import, in every run."""
    values = np.asarray(values, dtype=float)
    if window <= 1:
        return values
    before = window // 2
    padded = np.concatenate(
        [np.full(before, values[0]), values, np.full(window - 1 - before, values[-1])]
    )
    return np.convolve(padded, np.full(window, 1.0 / window), mode="valid")


def passage_window(
    train: Train, load_model: str, span_length: float, speed: float, time_after: float
) -> tuple[float, float]:
    """Where the first car's centre is when a passage starts [m], and how long it lasts [s]:
    from :data:`ENTRY_MARGIN` before the first load reaches the span to ``time_after`` after the
    last leaves it (:func:`passage_loads`)."""
    points = load_points(train.vehicle, load_model, "centre")
    start = -points.front - ENTRY_MARGIN
    end = span_length - points.rear + train.car_offsets[-1] + ENTRY_MARGIN
    return start, (end - start) / speed + time_after


def passage_loads(
    train_run: Any,
    *,
    span_length: float,
    track_eccentricity: float,
    load_model: str,
    load_height: float,
    time_step: float,
    time_after: float,
) -> MovingLoads:
    """The train's loads on the bridge from its cars' rigid-deck runs, every ``time_step``.

    Time 0: the train's first load (the first car's centre of gravity, or its first wheel) is
    :data:`ENTRY_MARGIN` before the span; the history ends ``time_after`` seconds after the last
    load has left it. The train moves at its runs' speed. Each car's loads are averaged over a
    bridge step (a moving box filter over the cars' finer steps), so that a notch's impulse is
    kept although its pulse is shorter than the bridge step.

    Parameters
    ----------
    train_run : TrainRun
        The cars on the rigid deck (:func:`railbridge.vehicles.train_run.run_train`).
    span_length : float
        Span [m].
    track_eccentricity : float
        Lateral offset of the track from the deck axis, to the left [m].
    load_model : {"condensed", "wheels"}
        The load model.
    load_height : float
        Height of the loads' point of application above the beam axis [m].
    time_step : float
        The bridge's step [s].
    time_after : float
        How long the passage is followed after the last load leaves the span [s].

    Returns
    -------
    MovingLoads
        On the bridge's step grid from time 0.
    """
    time_step = number("time_step", time_step, "s", "positive")
    time_after = number("time_after", time_after, "s", "non_negative")
    train, speed = train_run.train, train_run.speed
    start, duration = passage_window(train, load_model, span_length, speed, time_after)
    points = load_points(train.vehicle, load_model, "centre")
    times = np.arange(int(np.ceil(duration / time_step)) + 1) * time_step
    head = start + speed * times
    window = max(1, round(time_step / train_run.time_step))
    loads, position = _moving_car_loads(train_run, load_model, points, head, window)
    # a load only acts while on the span; outside its car's run it is zero by construction
    return MovingLoads(
        time=times,
        position=position,
        eccentricity=np.tile(track_eccentricity + points.y, train.number_of_cars),
        height=np.full(position.shape[1], load_height),
        loads=loads,
    )


def _moving_car_loads(
    train_run: Any, load_model: str, points: LoadPoints, head: np.ndarray, window: int
) -> tuple[np.ndarray, np.ndarray]:
    """Every car's loads with the first car's centre at ``head`` (n_t,) [m], each averaged
    over ``window`` of the cars' steps: (loads (n_t, n_loads, 5) [N, N m], their track
    positions (n_t, n_loads) [m]), car by car, point by point."""
    train = train_run.train
    n_points = points.x.size
    # filled car by car, column by column: no (steps x loads) temporaries beside the result
    loads = np.zeros((head.size, train.number_of_cars * n_points, len(CONDENSED_LOADS)))
    position = np.empty((head.size, train.number_of_cars * n_points))
    for car in range(1, train.number_of_cars + 1):
        run = train_run.car_run(car)
        at = train_run.car_position(car, head)
        history = car_loads(train.vehicle, run.vertical_force, run.lateral_force, load_model)
        first = (car - 1) * n_points
        for point in range(n_points):
            for component in range(history.shape[2]):
                column = history[:, point, component]
                if np.any(column):
                    loads[:, first + point, component] = np.interp(
                        at, run.position, moving_average(column, window), left=0.0, right=0.0
                    )
        position[:, first : first + n_points] = at[:, None] + points.x[None, :]
    return loads, position


def static_loads(
    train: Train,
    positions: np.ndarray,
    *,
    vertical_factor: float,
    lateral_force: float,
    gravity: float,
    load_model: str,
    track_eccentricity: float,
    load_height: float,
    lateral_load_height: float,
) -> MovingLoads:
    """The train's static loads at a sequence of train positions (a pseudo-time: 1 m/s).

    Parameters
    ----------
    train : Train
        The train.
    positions : numpy.ndarray
        (n_positions,) position of the first car's centre of gravity along the span [m].
    vertical_factor : float
        Factor on the static wheel loads (a code's impact coefficient) [-].
    lateral_force : float
        Lateral force per car, to the left, acting on the track [N]; condensed: at the centre of
        gravity; wheels: shared equally by the car's wheels.
    gravity : float
        Gravitational acceleration [m/s^2].
    load_model : {"condensed", "wheels"}
        The load model.
    track_eccentricity : float
        Lateral offset of the track from the deck axis, to the left [m].
    load_height : float
        Height above the beam axis of the loads' point of application [m].
    lateral_load_height : float
        Height of the lateral force above the beam axis [m]: its torque is -h F_y.

    Returns
    -------
    MovingLoads
        One row per position, at the pseudo-times (positions - positions[0]) / (1 m/s).
    """
    vehicle = train.vehicle
    heights = (load_height, lateral_load_height)
    per_car = _static_car_loads(
        vehicle, vertical_factor, lateral_force, gravity, load_model, heights
    )
    offsets = np.asarray(train.car_offsets, dtype=float)
    n_positions = positions.size
    points = load_points(vehicle, load_model, "gravity")
    centres = positions[:, None] - offsets[None, :]
    position = (centres[:, :, None] + points.x[None, None, :]).reshape(n_positions, -1)
    loads = np.broadcast_to(
        np.tile(per_car, (offsets.size, 1)),
        (n_positions, offsets.size * points.x.size, len(CONDENSED_LOADS)),
    )
    return MovingLoads(
        time=positions - positions[0],
        position=position,
        eccentricity=np.tile(track_eccentricity + points.y, offsets.size),
        height=np.full(position.shape[1], load_height),
        loads=np.array(loads),
    )


def _static_car_loads(
    vehicle: VehicleType,
    vertical_factor: float,
    lateral_force: float,
    gravity: float,
    load_model: str,
    heights: tuple[float, float],
) -> np.ndarray:
    """One car's static loads (n_points, 5) (:func:`static_loads`'s arguments; ``heights``:
    the loads' and the lateral force's above the beam axis [m]), the lateral force's torque
    about the beam axis taken at its own height."""
    load_height, lateral_load_height = heights
    wheels = vehicle.wheels()
    static = static_wheel_loads(vehicle, gravity=gravity)
    vertical = vertical_factor * np.array([static[w.name] for w in wheels])
    lateral_per_wheel = np.full(len(wheels), lateral_force / len(wheels))
    # the rail's lateral force on each wheel is minus the car's on the track
    per_car = car_loads(vehicle, vertical, -lateral_per_wheel, load_model)
    # the loads act at load_height; the lateral force at the rail (the condensation puts it at the
    # wheels' level, the centre of gravity's height below the condensed point): move it to
    # lateral_load_height (torque -h F_y about the beam axis)
    cg_height = vehicle.centre_of_gravity[2] - float(np.mean([w.position[2] for w in wheels]))
    rail_height = load_height - cg_height if load_model == "condensed" else load_height
    per_car[:, _ROLL] += (rail_height - lateral_load_height) * per_car[:, _SWAY]
    return per_car
