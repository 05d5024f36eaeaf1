"""The vehicle extension point: what a vehicle type declares, and the frame it declares it in.

A vehicle type is a small class holding its parameter set (a frozen dataclass loaded from a TOML
file) and declaring, in the **vehicle frame**, three lists:

- :class:`BodySpec`: its rigid bodies (mass, principal inertias, centre of gravity, free DOFs);
- :class:`SuspensionSpec`: its spring-dampers, each joining a body to another body or to a wheel
  at one point, with stiffness and damping along the global axes;
- :class:`WheelSpec`: its massless, rigid wheel-rail contact points, each on one rail, whose
  vertical and lateral positions are prescribed (rail and wheel irregularities).

Everything else in railbridge (the Exudyn assembly, the rigid-deck run, the condensation of the
contact forces, the bridge passage) works on these declarations only, so a new vehicle needs no
change anywhere else: subclass :class:`VehicleType`, register it with
:func:`railbridge.vehicles.register_vehicle_type`, and give it a parameter file.

Vehicle frame: x forward (direction of travel), y to the left, z up; the origin lies midway along
the vehicle (for a car: midway between the bogie centres) at the level of the wheel contact points.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, ClassVar, Literal

from ..arguments import choice
from ..errors import ParameterError

__all__ = ["BODY_DOFS", "BODY_ROLES", "BodySpec", "SuspensionSpec", "VehicleType", "WheelSpec"]

BODY_DOFS = ("x", "y", "z", "rx", "ry", "rz")
"""Rigid-body degrees of freedom: translations and small rotations about x (roll), y (pitch),
z (yaw)."""

BODY_ROLES = ("carbody", "bogie", "wheelset", "other")
"""What a body is to the checks: a ``"carbody"`` carries the passengers (the comfort check of
EN 1990 A2.4.4.3 reads its vertical acceleration); ``"bogie"`` and ``"wheelset"`` are running
gear; ``"other"`` is none of these."""

DOF_WORDS = {"x": "surge", "y": "sway", "z": "bounce", "rx": "roll", "ry": "pitch", "rz": "yaw"}
"""The railway name of each rigid-body degree of freedom."""

Vector3 = tuple[float, float, float]


def _vector(name: str, value: Sequence[float]) -> Vector3:
    if len(value) != 3 or not all(math.isfinite(float(v)) for v in value):
        raise ParameterError(f"{name} must be three finite numbers, got {value!r}")
    return (float(value[0]), float(value[1]), float(value[2]))


@dataclass(frozen=True, slots=True)
class BodySpec:
    """A rigid body of a vehicle.

    Parameters
    ----------
    name : str
        Unique name, used in every result (``"carbody"``, ``"front bogie"``).
    mass : float
        Mass [kg].
    inertia : tuple of float
        Principal moments of inertia about the body's x, y, z axes through its centre of gravity
        (roll, pitch, yaw) [kg m^2].
    position : tuple of float
        Centre of gravity in the vehicle frame [m].
    free_dofs : tuple of str
        The degrees of freedom the body has, from ``x y z rx ry rz``; the others are held.
    role : {"carbody", "bogie", "wheelset", "other"}
        What the body is to the checks (see :data:`BODY_ROLES`).
    """

    name: str
    mass: float
    inertia: Vector3
    position: Vector3
    free_dofs: tuple[str, ...] = ("y", "z", "rx", "ry", "rz")
    role: str = "other"

    def __post_init__(self) -> None:
        if not self.mass > 0:
            raise ParameterError(
                f"BodySpec.mass of {self.name!r} must be > 0 [kg], got {self.mass}"
            )
        if not all(i > 0 for i in self.inertia):
            raise ParameterError(
                f"BodySpec.inertia of {self.name!r} must be > 0 [kg m^2], got {self.inertia}"
            )
        _vector(f"BodySpec.position of {self.name!r} [m]", self.position)
        for dof in self.free_dofs:
            if dof not in BODY_DOFS:
                raise ParameterError(
                    f"BodySpec.free_dofs of {self.name!r}: unknown {dof!r}, "
                    f"expected some of {', '.join(BODY_DOFS)}"
                )
        choice(f"BodySpec.role of {self.name!r}", self.role, BODY_ROLES)


@dataclass(frozen=True, slots=True)
class WheelSpec:
    """A massless, rigid wheel in permanent contact with its rail.

    Parameters
    ----------
    name : str
        Unique name (``"axle 1 left"``).
    position : tuple of float
        Contact point in the vehicle frame [m]; its x gives the wheel's place along the track.
    rail : {"left", "right"}
        The rail it runs on (left: +y).
    axle : int
        Number of its axle, 1 at the front [-].
    """

    name: str
    position: Vector3
    rail: Literal["left", "right"]
    axle: int

    def __post_init__(self) -> None:
        _vector(f"WheelSpec.position of {self.name!r} [m]", self.position)
        if self.rail not in ("left", "right"):
            raise ParameterError(
                f"WheelSpec.rail of {self.name!r} must be 'left' or 'right', got {self.rail!r}"
            )


@dataclass(frozen=True, slots=True)
class SuspensionSpec:
    """A spring-damper joining two items at one point (zero length in the reference state).

    Parameters
    ----------
    name : str
        Unique name (``"secondary front left"``).
    upper : str
        Name of the body above (carries the spring at ``position``).
    lower : str
        Name of the body or wheel below.
    position : tuple of float
        Attachment point in the vehicle frame, the same for both ends [m].
    stiffness : tuple of float
        Stiffness along global x, y, z [N/m].
    damping : tuple of float
        Viscous damping along global x, y, z [N s/m].
    """

    name: str
    upper: str
    lower: str
    position: Vector3
    stiffness: Vector3
    damping: Vector3

    def __post_init__(self) -> None:
        _vector(f"SuspensionSpec.position of {self.name!r} [m]", self.position)
        if any(k < 0 for k in self.stiffness):
            raise ParameterError(
                f"SuspensionSpec.stiffness of {self.name!r} must be >= 0 [N/m], "
                f"got {self.stiffness}"
            )
        if any(c < 0 for c in self.damping):
            raise ParameterError(
                f"SuspensionSpec.damping of {self.name!r} must be >= 0 [N s/m], got {self.damping}"
            )


@dataclass(frozen=True)
class VehicleType(ABC):
    """Base of every vehicle type.

    A subclass sets the class attributes ``type_name``, the ``type`` key of its files, and
    ``parameters_class``, a frozen dataclass whose fields are the file's tables. Its ``example``
    is a parameter file of the type (a catalogue name or a path) for the conformance tests and
    the catalogue. It implements :meth:`bodies`, :meth:`suspensions`, :meth:`wheels` and
    :attr:`length`, and may override :meth:`mode_label` and :attr:`mirror_pairs` to name its
    modes in its own words.

    Parameters
    ----------
    parameters : object
        The vehicle's parameter set (an instance of ``parameters_class``).
    """

    type_name: ClassVar[str]
    parameters_class: ClassVar[type]
    example: ClassVar[str | Path | None] = None
    parameters: Any

    @property
    def name(self) -> str:
        """Catalogue name of the parameter set."""
        return str(self.parameters.meta.name)

    @property
    @abstractmethod
    def length(self) -> float:
        """Coupler-to-coupler length [m]: the spacing of consecutive vehicles in a train."""

    @abstractmethod
    def bodies(self) -> tuple[BodySpec, ...]:
        """The rigid bodies."""

    @abstractmethod
    def suspensions(self) -> tuple[SuspensionSpec, ...]:
        """The spring-dampers."""

    @abstractmethod
    def wheels(self) -> tuple[WheelSpec, ...]:
        """The wheel-rail contact points, front axle first."""

    @property
    def mirror_pairs(self) -> tuple[tuple[str, str], ...]:
        """Pairs of bodies that mirror each other fore and aft (used to name modes)."""
        return ()

    @property
    def total_mass(self) -> float:
        """Sum of the body masses [kg] (the wheels are massless)."""
        return sum(body.mass for body in self.bodies())

    @property
    def centre_of_gravity(self) -> Vector3:
        """Centre of gravity of the whole vehicle in the vehicle frame [m]."""
        bodies = self.bodies()
        mass = self.total_mass
        return tuple(  # type: ignore[return-value]
            sum(b.mass * b.position[i] for b in bodies) / mass for i in range(3)
        )

    def bodies_with_role(self, role: str) -> tuple[BodySpec, ...]:
        """The bodies declaring ``role`` (see :data:`BODY_ROLES`); empty if none does."""
        choice("role", role, BODY_ROLES)
        return tuple(body for body in self.bodies() if body.role == role)

    @property
    def number_of_dofs(self) -> int:
        """Number of degrees of freedom of the vehicle [-]."""
        return sum(len(body.free_dofs) for body in self.bodies())

    def mode_label(
        self, energy: dict[str, dict[str, float]], shape: dict[str, dict[str, float]]
    ) -> str:
        """Name a mode from its modal kinetic energy per body and DOF and its shape.

        The default names the body and the DOF holding most of the energy
        (``"carbody bounce"``); vehicle types override it with their own vocabulary.

        Parameters
        ----------
        energy : dict
            ``energy[body][dof]``: share of the modal kinetic energy [-], summing to 1.
        shape : dict
            ``shape[body][dof]``: mode-shape amplitude [m or rad].
        """
        body, dof = max(
            ((b, d) for b in energy for d in energy[b]), key=lambda bd: energy[bd[0]][bd[1]]
        )
        return f"{body} {DOF_WORDS[dof]}"

    def check(self) -> None:
        """Check the declarations hang together: unique names, suspensions joining known items."""
        bodies = {b.name for b in self.bodies()}
        wheels = {w.name for w in self.wheels()}
        names = [b.name for b in self.bodies()] + [w.name for w in self.wheels()]
        if len(set(names)) != len(names):
            raise ParameterError(f"{type(self).__name__}: body and wheel names must be unique")
        for s in self.suspensions():
            if s.upper not in bodies:
                raise ParameterError(f"suspension {s.name!r}: unknown upper body {s.upper!r}")
            if s.lower not in bodies | wheels:
                raise ParameterError(f"suspension {s.name!r}: unknown lower item {s.lower!r}")
