"""A user's vehicle type for railbridge: a two-axle freight wagon (a plug-in, outside the package).

A carbody on two single axles, with no bogies: each axle's two axle boxes carry a vertical and a
lateral spring-damper (the link suspension, linearised) between the carbody and a massless wheel
in permanent contact with its rail, acting at the wheel's contact point. The carbody has sway,
bounce, roll, pitch and yaw; its longitudinal motion is held. A freight wagon carries no
passengers: its body's role is ``"other"``, so railbridge's comfort check reports that it does not
apply.

This module is what a third party writes to extend railbridge: parameter dataclasses declared
with :func:`railbridge.parameters.quantity_field`, a :class:`railbridge.vehicles.VehicleType`
subclass, and (in ``pyproject.toml``) the entry point that makes the command line and sweep
workers see it::

    [project.entry-points."railbridge.vehicle_types"]
    two_axle_wagon = "two_axle_wagon:TwoAxleWagon"

Vehicle frame (railbridge's): x forward, y to the left, z up, origin midway between the axles
at the wheel contact level.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

from railbridge.errors import ParameterError
from railbridge.parameters import Meta, Parameters, quantity_field
from railbridge.vehicles import BodySpec, SuspensionSpec, VehicleType, WheelSpec

__all__ = ["TwoAxleWagon", "WagonBody", "WagonGeometry", "WagonParameters", "WagonSuspension"]

SIDES = (("left", 1.0), ("right", -1.0))


@dataclass(frozen=True, slots=True)
class WagonBody(Parameters):
    """The carbody with its load.

    Parameters
    ----------
    mass : float
        Mass, tare and load [kg].
    roll_inertia, pitch_inertia, yaw_inertia : float
        Principal moments of inertia about its centre of gravity [kg m^2].
    """

    mass: float = quantity_field("kg")
    roll_inertia: float = quantity_field("kg m^2")
    pitch_inertia: float = quantity_field("kg m^2")
    yaw_inertia: float = quantity_field("kg m^2")


@dataclass(frozen=True, slots=True)
class WagonSuspension(Parameters):
    """One axle box's suspension (linearised).

    Parameters
    ----------
    vertical_stiffness, lateral_stiffness : float
        [N/m].
    vertical_damping, lateral_damping : float
        Equivalent viscous damping [N s/m].
    """

    vertical_stiffness: float = quantity_field("N/m")
    lateral_stiffness: float = quantity_field("N/m")
    vertical_damping: float = quantity_field("N s/m", "non_negative")
    lateral_damping: float = quantity_field("N s/m", "non_negative")


@dataclass(frozen=True, slots=True)
class WagonGeometry(Parameters):
    """Lengths of the wagon.

    Parameters
    ----------
    length_over_buffers : float
        Spacing of consecutive wagons in a train [m].
    wheelbase : float
        Distance between the two axles [m].
    centre_of_gravity_height : float
        Carbody centre of gravity above the wheel contact level [m].
    half_gauge : float
        Lateral half-spacing of the wheel contact points and the axle boxes [m].
    """

    length_over_buffers: float = quantity_field("m")
    wheelbase: float = quantity_field("m")
    centre_of_gravity_height: float = quantity_field("m")
    half_gauge: float = quantity_field("m")

    def _check(self) -> None:
        if self.wheelbase >= self.length_over_buffers:
            raise ParameterError(
                f"WagonGeometry.wheelbase must be < length_over_buffers = "
                f"{self.length_over_buffers} [m], got {self.wheelbase}"
            )


@dataclass(frozen=True, slots=True)
class WagonParameters:
    """The tables of a wagon file."""

    meta: Meta
    body: WagonBody
    suspension: WagonSuspension
    geometry: WagonGeometry


@dataclass(frozen=True)
class TwoAxleWagon(VehicleType):
    """A carbody on two single axles: 5 degrees of freedom, 4 wheels."""

    type_name: ClassVar[str] = "two_axle_wagon"
    parameters_class: ClassVar[type] = WagonParameters
    example: ClassVar[Path] = Path(__file__).parent / "models" / "vehicles" / "two-axle-wagon.toml"
    parameters: WagonParameters

    @property
    def length(self) -> float:
        """Length over buffers [m]."""
        return self.parameters.geometry.length_over_buffers

    def bodies(self) -> tuple[BodySpec, ...]:
        """The carbody (role "other": a freight wagon carries no passengers)."""
        body, geometry = self.parameters.body, self.parameters.geometry
        inertia = (body.roll_inertia, body.pitch_inertia, body.yaw_inertia)
        position = (0.0, 0.0, geometry.centre_of_gravity_height)
        return (BodySpec("carbody", body.mass, inertia, position, role="other"),)

    def wheels(self) -> tuple[WheelSpec, ...]:
        """Four wheels, axle 1 at the front."""
        geometry = self.parameters.geometry
        half_base = geometry.wheelbase / 2.0
        return tuple(
            WheelSpec(f"axle {axle} {rail}", (x, sign * geometry.half_gauge, 0.0), rail, axle)
            for axle, x in ((1, half_base), (2, -half_base))
            for rail, sign in SIDES
        )

    def suspensions(self) -> tuple[SuspensionSpec, ...]:
        """One spring-damper per axle box, from the carbody to its wheel, acting at the wheel's
        contact point (the two ends coincide in the reference state)."""
        s = self.parameters.suspension
        stiffness = (0.0, s.lateral_stiffness, s.vertical_stiffness)
        damping = (0.0, s.lateral_damping, s.vertical_damping)
        return tuple(
            SuspensionSpec(
                f"axle box {wheel.name}", "carbody", wheel.name, wheel.position, stiffness, damping
            )
            for wheel in self.wheels()
        )
