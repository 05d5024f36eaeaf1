"""The catalogue of vehicle types: the built-in ones, plug-ins from other packages, and the
loader of vehicle files.

A vehicle file names its type in its top-level ``type`` key. The types railbridge knows are

1. its own (``car15``: the paper's 15-DOF car; ``sprung_mass``);
2. those other installed packages declare in the entry-point group
   :data:`ENTRY_POINT_GROUP` (``railbridge.vehicle_types``), which every process (the command
   line, sweep workers) discovers on first use, for example in a plug-in's ``pyproject.toml``::

       [project.entry-points."railbridge.vehicle_types"]
       two_axle_wagon = "two_axle_wagon:TwoAxleWagon"

   (the entry point's name must be the class's ``type_name``);
3. those registered in this process with :func:`register_vehicle_type` (a notebook, a test).
"""

from __future__ import annotations

import functools
from importlib import metadata
from pathlib import Path
from typing import Any

from ..arguments import suggest
from ..errors import ParameterError
from ..parameters.catalogue import read_toml, resolve
from ..parameters.schema import build_document
from .base import VehicleType
from .car15 import Car15
from .sprung_mass import SprungMass

__all__ = [
    "BUILT_IN_TYPES",
    "ENTRY_POINT_GROUP",
    "load_vehicle",
    "refresh_vehicle_types",
    "register_vehicle_type",
    "vehicle_type",
    "vehicle_type_origins",
    "vehicle_types",
]

ENTRY_POINT_GROUP = "railbridge.vehicle_types"
"""The entry-point group through which other packages declare vehicle types."""

BUILT_IN_TYPES: tuple[type[VehicleType], ...] = (Car15, SprungMass)
"""railbridge's own vehicle types."""

_REGISTERED: dict[str, type[VehicleType]] = {}
"""Types registered in this process by :func:`register_vehicle_type`."""


def _check_type(cls: Any, where: str) -> type[VehicleType]:
    if not isinstance(cls, type) or not issubclass(cls, VehicleType):
        raise ParameterError(f"{where} must be a subclass of railbridge.vehicles.VehicleType")
    name = getattr(cls, "type_name", None)
    if not isinstance(name, str) or not name:
        raise ParameterError(f"{where}: {cls.__name__}.type_name must be a non-empty string")
    if not isinstance(getattr(cls, "parameters_class", None), type):
        raise ParameterError(f"{where}: {cls.__name__}.parameters_class must be a dataclass")
    return cls


@functools.cache
def _installed() -> dict[str, tuple[type[VehicleType], str]]:
    """The built-in and the entry-point types, with where each comes from (loaded once)."""
    found: dict[str, tuple[type[VehicleType], str]] = {
        cls.type_name: (cls, "railbridge") for cls in BUILT_IN_TYPES
    }
    for entry in metadata.entry_points(group=ENTRY_POINT_GROUP):
        origin = f"entry point {entry.name!r} = {entry.value!r}"
        if entry.dist is not None:
            origin += f" of {entry.dist.name} {entry.dist.version}"
        try:
            cls = entry.load()
        except Exception as error:  # a broken plug-in: say which, and why
            raise ParameterError(
                f"vehicle type plug-in {origin} failed to load: {type(error).__name__}: {error}"
            ) from error
        cls = _check_type(cls, f"vehicle type plug-in {origin}")
        if cls.type_name != entry.name:
            raise ParameterError(
                f"vehicle type plug-in {origin}: the entry point's name must be the class's "
                f"type_name {cls.type_name!r}"
            )
        if cls.type_name in found and found[cls.type_name][0] is not cls:
            raise ParameterError(
                f"vehicle type plug-in {origin}: type {cls.type_name!r} is already provided by "
                f"{found[cls.type_name][1]}"
            )
        found[cls.type_name] = (cls, origin)
    return found


def refresh_vehicle_types() -> dict[str, type[VehicleType]]:
    """Look for plug-ins again, after installing one in a running session.

    Returns
    -------
    dict of str to type
        Every known vehicle type by ``type_name`` (:func:`vehicle_types`).
    """
    _installed.cache_clear()
    return vehicle_types()


def register_vehicle_type(cls: type[VehicleType]) -> type[VehicleType]:
    """Make a vehicle type known in this process under its ``type_name`` (usable as a decorator).

    Other processes (the ``railbridge`` command, sweep workers) see a type declared as an entry
    point in the group :data:`ENTRY_POINT_GROUP`.

    Parameters
    ----------
    cls : type
        A subclass of :class:`~railbridge.vehicles.base.VehicleType`.

    Returns
    -------
    type
        ``cls``, unchanged.

    Raises
    ------
    ParameterError
        If it is no vehicle type, or another class already holds that name.
    """
    cls = _check_type(cls, "a vehicle type")
    name = cls.type_name
    installed = _installed().get(name)
    holder = _REGISTERED.get(name) or (installed[0] if installed else None)
    if holder is not None and holder is not cls:
        raise ParameterError(f"vehicle type {name!r} is already registered by {holder}")
    _REGISTERED[name] = cls
    return cls


def vehicle_types() -> dict[str, type[VehicleType]]:
    """Every known vehicle type, by ``type_name``: built-in, plug-ins, registered here."""
    types = {name: cls for name, (cls, _) in _installed().items()}
    types.update(_REGISTERED)
    return types


def vehicle_type_origins() -> dict[str, str]:
    """Where each known vehicle type comes from (railbridge, a plug-in, this process)."""
    origins = {name: origin for name, (_, origin) in _installed().items()}
    origins.update(dict.fromkeys(_REGISTERED, "registered in this process"))
    return origins


def vehicle_type(name: Any, where: str = "") -> type[VehicleType]:
    """The vehicle type called ``name``.

    Parameters
    ----------
    name : str
        A ``type_name``: ``"car15"``, ``"sprung_mass"`` or a plug-in's.
    where : str
        A prefix for the message (the file that names the type).

    Returns
    -------
    type
        The :class:`~railbridge.vehicles.base.VehicleType` subclass.

    Raises
    ------
    ParameterError
        If no known type has that name: the message suggests a close name and lists what is
        installed, with where each type comes from.
    """
    types = vehicle_types()
    if isinstance(name, str) and name in types:
        return types[name]
    known = "; ".join(f"{n} ({origin})" for n, origin in vehicle_type_origins().items())
    hint = suggest(name, types) if isinstance(name, str) else ""
    raise ParameterError(f"{where}unknown vehicle type {name!r}{hint}; installed: {known}")


def load_vehicle(name_or_path: str | Path) -> VehicleType:
    """Load a vehicle file by catalogue name or path; its top-level ``type`` picks the type.

    Parameters
    ----------
    name_or_path : str or Path
        A name in ``models/vehicles/`` (``"xia-passenger-car"``) or a TOML file.

    Returns
    -------
    VehicleType
        An instance of the file's type.

    Raises
    ------
    ParameterError
        Naming the file: not found, no or an unknown ``type``, or a bad table or key.
    """
    path = resolve("vehicles", name_or_path)
    document = read_toml(path)
    if "type" not in document:
        loose = [k for k in document if not isinstance(document[k], dict | list)]
        hint = f" (is {loose[0]!r} meant?)" if loose else ""
        raise ParameterError(
            f"{path}: missing top-level key 'type'{hint}; installed: {', '.join(vehicle_types())}"
        )
    cls = vehicle_type(document["type"], where=f"{path}: ")
    parameters = build_document(cls.parameters_class, document, path, skip=("type",))
    return cls(parameters)
