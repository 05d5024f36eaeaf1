"""Every car of a train on the rigid deck: load histories by time and by position.

All cars run over the same track at the same speed, so a car's loads as a function of its own
position depend only on the irregularities it meets: the rail undulations (the same for every car)
and its own wheels' notches. Cars whose wheels carry the same notches therefore share one
simulation, and each car reads its history at its own position: car c, ``offset_c`` behind the
first car, is at s_c(t) = s_1(t) - offset_c. Each distinct excitation is simulated once, over the
positions where any of the car's wheels is on the span (plus a margin).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..arguments import choice, integer, number
from ..constants import STANDARD_GRAVITY
from ..errors import ParameterError
from .rigid_deck import RunOptions, VehicleRun, run_on_rigid_deck
from .train import Train

__all__ = [
    "TrainRun",
    "check_notch_cars",
    "distinct_runs",
    "run_extent",
    "run_train",
]

POSITION_MARGIN = 1.0
"""Track run before the first wheel reaches the span and after the last leaves it [m]."""


@dataclass(frozen=True)
class TrainRun:
    """The rigid-deck runs of a train's cars.

    Parameters
    ----------
    train : Train
    speed : float
        Train speed [m/s], the speed of every run (the load models read it from here).
    runs : tuple of VehicleRun
        One run per distinct excitation.
    car_runs : tuple of int
        For each car (first car first), the index of its run in ``runs``.
    """

    train: Train
    speed: float
    runs: tuple[VehicleRun, ...]
    car_runs: tuple[int, ...]

    @property
    def number_of_simulations(self) -> int:
        """How many rigid-deck simulations the train needed [-]."""
        return len(self.runs)

    @property
    def time_step(self) -> float:
        """The cars' time step [s] (the same for every run)."""
        return self.runs[0].time_step

    def car_run(self, car_number: int) -> VehicleRun:
        """The run that car ``car_number`` (1-based) follows."""
        integer("car_number", car_number, minimum=1)
        if car_number > len(self.car_runs):
            raise ParameterError(
                f"car_number must be in 1..{len(self.car_runs)} [-], got {car_number}"
            )
        return self.runs[self.car_runs[car_number - 1]]

    def car_position(self, car_number: int, first_car_position: np.ndarray) -> np.ndarray:
        """Track position of car ``car_number``'s centre when the first car's centre is at the given
        positions [m]."""
        offset = self.train.car_offsets[car_number - 1]
        return np.asarray(first_car_position, dtype=float) - offset

    def _interpolate(
        self, run: VehicleRun, values: np.ndarray, positions: np.ndarray
    ) -> np.ndarray:
        positions = np.asarray(positions, dtype=float)
        inside = (positions >= run.position[0]) & (positions <= run.position[-1])
        out = np.empty(positions.shape + values.shape[1:])
        for column in range(values.shape[1]):
            out[..., column] = np.interp(positions, run.position, values[:, column])
        out[~inside] = np.nan
        return out

    def condensed_loads(self, car_number: int, positions: np.ndarray) -> np.ndarray:
        """The five condensed loads of a car with its centre at ``positions`` (..., 5) [N, N m].

        NaN where the car's run did not cover the position.
        """
        run = self.car_run(car_number)
        return self._interpolate(run, run.condensed_loads(), positions)

    def wheel_forces(self, car_number: int, positions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Vertical and lateral rail forces on each wheel (..., n_wheels) with the car's centre at
        ``positions`` [N]; NaN outside the run."""
        run = self.car_run(car_number)
        return (
            self._interpolate(run, run.vertical_force, positions),
            self._interpolate(run, run.lateral_force, positions),
        )


def _excitation_key(irregularities: Any, car_number: int, wheels: tuple[str, ...]) -> tuple:
    return tuple(
        tuple(n for n in irregularities.notches if n.applies_to(car_number, wheel))
        for wheel in wheels
    )


EXTENTS = ("wheels", "centre")
"""What a train run covers: every position where a wheel is on the span, or where the car's
centre of gravity is."""


def check_notch_cars(train: Train, irregularities: Any) -> None:
    """Every car a notch names must be one of the train's.

    Raises
    ------
    ParameterError
        Naming the notch, the car and the train's number of cars.
    """
    for index, notch in enumerate(irregularities.notches, start=1):
        for car in notch.cars:
            if not 1 <= car <= train.number_of_cars:
                raise ParameterError(
                    f"notch[{index}] names car {car}, but the train has cars 1 to "
                    f"{train.number_of_cars}"
                )


def run_extent(
    train: Train, irregularities: Any, *, span_length: float, extent: str = "wheels"
) -> tuple[float, float]:
    """The car positions a train run covers, (start, end) [m] (see :func:`run_train`'s
    ``extent``): from where the first wheel (or the centre of gravity) reaches the span, or
    before a notch's first impact, to where the last one leaves it, with a margin."""
    vehicle = train.vehicle
    if extent == "wheels":
        reach = [w.position[0] for w in vehicle.wheels()]
    else:
        reach = [vehicle.centre_of_gravity[0]]
    start = -max(reach) - POSITION_MARGIN
    end = span_length - min(reach) + POSITION_MARGIN
    # a notch's impacts are not part of the steady start: begin before the first one
    first_impacts = [
        notch.first_impact - wheel.position[0]
        for notch in irregularities.notches
        for wheel in vehicle.wheels()
        if any(notch.applies_to(car, wheel.name) for car in range(1, train.number_of_cars + 1))
    ]
    if first_impacts:
        start = min(start, min(first_impacts) - POSITION_MARGIN)
    return start, end


def distinct_runs(train: Train, irregularities: Any) -> int:
    """How many rigid-deck simulations a train run needs: one per distinct set of notches met
    by the cars' wheels (cars with the same excitation share one run)."""
    wheels = tuple(w.name for w in train.vehicle.wheels())
    return len(
        {_excitation_key(irregularities, car, wheels) for car in range(1, train.number_of_cars + 1)}
    )


def run_train(
    train: Train,
    irregularities: Any,
    *,
    speed: float,
    span_length: float,
    gravity: float = STANDARD_GRAVITY,
    options: RunOptions | None = None,
    extent: str = "wheels",
) -> TrainRun:
    """Run every car of a train over the irregular rails on a rigid deck.

    Parameters
    ----------
    train : Train
        The train (all its cars use ``train.vehicle``).
    irregularities : IrregularitySet
        Rail undulations and wheel notches.
    speed : float
        Train speed [m/s].
    span_length : float
        The bridge's span [m]: the runs cover every position where a wheel of the car is on it.
    gravity : float
        Gravitational acceleration [m/s^2].
    options : RunOptions, optional
        How the cars run (sampling, reading of gravity, initial state, run-in, step).
    extent : {"wheels", "centre"}
        Cover every position where a wheel is on the span (both load models can use the runs),
        or only those where the car's centre of gravity is (enough for the condensed model). The
        runs always begin before a notch's first impact, which the steady start leaves out.

    Returns
    -------
    TrainRun

    Raises
    ------
    ParameterError
        A bad argument, or a notch naming a car or a wheel the train does not have.
    SimulationError
        If Exudyn's solver fails.
    """
    speed = number("speed", speed, "m/s", "positive")
    number("span_length", span_length, "m", "positive")
    choice("extent", extent, EXTENTS)
    check_notch_cars(train, irregularities)
    start, end = run_extent(train, irregularities, span_length=span_length, extent=extent)
    firsts, car_runs = _shared_runs(train, irregularities)
    runs = tuple(
        run_on_rigid_deck(
            train.vehicle,
            irregularities,
            speed=speed,
            start=start,
            end=end,
            gravity=gravity,
            options=options,
            car_number=car,
        )
        for car in firsts
    )
    return TrainRun(train=train, speed=speed, runs=runs, car_runs=car_runs)


def _shared_runs(train: Train, irregularities: Any) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """(the first car of each distinct excitation, which is the one simulated; for each car,
    the index of its excitation's run)."""
    wheels = tuple(w.name for w in train.vehicle.wheels())
    keys: dict[tuple, int] = {}
    firsts, car_runs = [], []
    for car in range(1, train.number_of_cars + 1):
        key = _excitation_key(irregularities, car, wheels)
        if key not in keys:
            keys[key] = len(firsts)
            firsts.append(car)
        car_runs.append(keys[key])
    return tuple(firsts), tuple(car_runs)
