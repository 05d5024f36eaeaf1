"""Trains: compositions of equal vehicles, and their parameter files.

A train file (``models/trains/*.toml``) has a ``[meta]`` and a ``[composition]`` table; its
vehicle is named by catalogue name or by a path relative to the train file
(:func:`railbridge.parameters.resolve_reference`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..arguments import suggest
from ..errors import ParameterError
from ..parameters.catalogue import read_toml, resolve, resolve_reference
from ..parameters.schema import Meta, Parameters, build_table, quantity_field
from .base import VehicleType
from .registry import load_vehicle

__all__ = ["Train", "TrainComposition", "load_train"]

TRAIN_TABLES = ("meta", "composition")
"""The tables of a train file."""


@dataclass(frozen=True, slots=True)
class TrainComposition(Parameters):
    """How many cars, in how many units, and of which vehicle.

    Parameters
    ----------
    vehicle : str
        Catalogue name of the vehicle file every car uses, or its path relative to the train
        file.
    number_of_units : int
        Number of multiple units coupled together [-].
    cars_per_unit : int
        Cars in each unit [-].
    gap_between_units : float
        Extra distance between the couplers of two units, beyond the cars' own lengths [m];
        0 by default, used with two units or more.
    """

    vehicle: str
    number_of_units: int = quantity_field("-", bounds=(1, 100), usual=(1, 20))
    cars_per_unit: int = quantity_field("-", bounds=(1, 100), usual=(1, 30))
    gap_between_units: float = quantity_field(
        "m", "non_negative", default=0.0, bounds=(0.0, 1000.0), usual=(0.0, 50.0)
    )

    def _check(self) -> None:
        for name in ("number_of_units", "cars_per_unit"):
            if not isinstance(getattr(self, name), int):
                raise ParameterError(
                    f"TrainComposition.{name} must be an integer [-], got {getattr(self, name)!r}"
                )

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        if "gap_between_units" in given and self.number_of_units == 1:
            return {"gap_between_units": "the train is one unit (number_of_units = 1)"}
        return {}


@dataclass(frozen=True, slots=True)
class Train:
    """A train: a composition of equal cars.

    Parameters
    ----------
    meta : Meta
    composition : TrainComposition
    vehicle : VehicleType
        The vehicle every car is (see :mod:`railbridge.vehicles`).
    """

    meta: Meta
    composition: TrainComposition
    vehicle: VehicleType

    @property
    def number_of_cars(self) -> int:
        """Total number of cars [-]."""
        return self.composition.number_of_units * self.composition.cars_per_unit

    @property
    def car_offsets(self) -> tuple[float, ...]:
        """Distance of each car's centre behind the first car's centre [m], first car 0."""
        length = self.vehicle.length
        offsets = []
        for unit in range(self.composition.number_of_units):
            for car in range(self.composition.cars_per_unit):
                index = unit * self.composition.cars_per_unit + car
                offsets.append(index * length + unit * self.composition.gap_between_units)
        return tuple(offsets)

    @property
    def length(self) -> float:
        """Coupler-to-coupler length of the whole train [m]."""
        return self.car_offsets[-1] + self.vehicle.length

    @property
    def total_mass(self) -> float:
        """Mass of the whole train [kg]."""
        return self.number_of_cars * self.vehicle.total_mass


def load_train(name_or_path: str | Path) -> Train:
    """Load a train file by catalogue name or path, with its vehicle.

    Parameters
    ----------
    name_or_path : str or Path
        A name in ``models/trains/`` or a TOML file.

    Returns
    -------
    Train

    Raises
    ------
    ParameterError
        Naming the file: not found, an unknown or missing table, a bad key, or a vehicle that
        does not load.
    """
    path = resolve("trains", name_or_path)
    document = read_toml(path)
    for key in document:
        if key not in TRAIN_TABLES:
            raise ParameterError(f"{path}: unknown table [{key}]{suggest(key, TRAIN_TABLES)}")
    for key in TRAIN_TABLES:
        if key not in document:
            raise ParameterError(f"{path}: missing table [{key}]")
    meta = build_table(Meta, document["meta"], path, "meta")
    composition = build_table(TrainComposition, document["composition"], path, "composition")
    vehicle_file = resolve_reference("vehicles", composition.vehicle, path, "[composition] vehicle")
    return Train(meta=meta, composition=composition, vehicle=load_vehicle(vehicle_file))
