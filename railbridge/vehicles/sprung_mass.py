"""The simplest vehicle: one mass bouncing on one spring-damper over one contact point.

It shows the extension point at its smallest, and serves as the classical moving sprung mass of
bridge dynamics (Frýba, Yang and Yau): its natural frequency is sqrt(k / m) / (2 pi).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from ..parameters.schema import Meta, Parameters, quantity_field
from .base import BodySpec, SuspensionSpec, VehicleType, WheelSpec

__all__ = ["SprungMass", "SprungMassBody", "SprungMassParameters", "SprungMassSuspension"]


@dataclass(frozen=True, slots=True)
class SprungMassBody(Parameters):
    """The mass.

    Parameters
    ----------
    mass : float
        Mass [kg].
    length : float
        Spacing of consecutive sprung masses in a train [m].
    height : float
        Height of its centre of gravity above the contact point [m], 1 m by default. It changes
        no result, to round-off (the mass only bounces, its rotations held, and it takes no
        lateral force): a file need not give it.
    """

    mass: float = quantity_field("kg", bounds=(1e-3, 1e7), usual=(10.0, 2e5))
    length: float = quantity_field("m", bounds=(0.1, 100.0), usual=(1.0, 40.0))
    height: float = quantity_field("m", default=1.0, bounds=(1e-3, 10.0), usual=(0.1, 5.0))

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        if "height" not in given:
            return {}
        return {
            "height": "the sprung mass only bounces (its rotations are held) and takes no "
            "lateral force, so the height of its centre of gravity changes no result (to "
            "round-off)"
        }


@dataclass(frozen=True, slots=True)
class SprungMassSuspension(Parameters):
    """The spring-damper under the mass.

    Parameters
    ----------
    stiffness : float
        Vertical stiffness [N/m].
    damping : float
        Vertical viscous damping [N s/m].
    """

    stiffness: float = quantity_field("N/m", bounds=(1.0, 1e12), usual=(1e4, 1e10))
    damping: float = quantity_field("N s/m", "non_negative", bounds=(0.0, 1e10), usual=(0.0, 1e7))


@dataclass(frozen=True, slots=True)
class SprungMassParameters:
    """Parameter set of a :class:`SprungMass` (the tables of its file).

    Parameters
    ----------
    meta : Meta
    body : SprungMassBody
    suspension : SprungMassSuspension
    """

    meta: Meta
    body: SprungMassBody
    suspension: SprungMassSuspension


@dataclass(frozen=True)
class SprungMass(VehicleType):
    """One body with bounce only, on one vertical spring-damper over one wheel.

    Parameters
    ----------
    parameters : SprungMassParameters
        Its file's tables (:func:`railbridge.vehicles.registry.load_vehicle`).
    """

    type_name: ClassVar[str] = "sprung_mass"
    parameters_class: ClassVar[type] = SprungMassParameters
    example: ClassVar[str] = "sprung-mass"
    parameters: SprungMassParameters

    @property
    def length(self) -> float:
        """Spacing of consecutive sprung masses in a train [m]."""
        return self.parameters.body.length

    def bodies(self) -> tuple[BodySpec, ...]:
        """The mass, the vehicle's body (role ``"carbody"``: its acceleration is the vehicle's);
        its inertias are irrelevant (rotations held) and set to a nominal 1 kg m^2."""
        body = self.parameters.body
        nominal = (1.0, 1.0, 1.0)
        return (
            BodySpec("mass", body.mass, nominal, (0.0, 0.0, body.height), ("z",), role="carbody"),
        )

    def wheels(self) -> tuple[WheelSpec, ...]:
        """One contact point under the mass (on the left rail: a single-rail vehicle)."""
        return (WheelSpec("wheel", (0.0, 0.0, 0.0), "left", 1),)

    def suspensions(self) -> tuple[SuspensionSpec, ...]:
        """The vertical spring-damper."""
        s = self.parameters.suspension
        return (
            SuspensionSpec(
                "suspension",
                "mass",
                "wheel",
                (0.0, 0.0, 0.0),
                (0.0, 0.0, s.stiffness),
                (0.0, 0.0, s.damping),
            ),
        )

    def mode_label(self, energy, shape) -> str:  # noqa: ANN001 - see VehicleType
        """Its one mode is bounce."""
        return "bounce"
