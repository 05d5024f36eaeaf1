"""The paper's 15-degree-of-freedom passenger car: a carbody on two two-axle bogies.

Each of the three rigid bodies has bounce, sway, roll, pitch and yaw (Table 1 of the paper; the
vehicle of Xia et al.). Primary spring-dampers (vertical and lateral) sit at each of the eight
axle boxes, between a bogie and its massless wheel; secondary ones at each side of each bogie,
between the bogie and the carbody. No longitudinal stiffness is given by the paper, so none is
modelled: the bodies do not move along the track.

Geometry, one reading of Table 1's five distances (``models/vehicles/xia-passenger-car.toml``):
the wheel contact points and the primary springs lie at the axle-box level z = 0, at y = ±d_v.
The bogie centre of gravity is b_z above them, the secondary springs a_z above that at y = ±l_v,
the carbody centre of gravity l_z above the secondary springs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from ..errors import ParameterError
from ..parameters.schema import Meta, Parameters, quantity_field
from .base import BodySpec, SuspensionSpec, VehicleType, WheelSpec

__all__ = ["BodyInertia", "Car15", "Car15Parameters", "CarGeometry", "Suspension"]


@dataclass(frozen=True, slots=True)
class BodyInertia(Parameters):
    """Mass and principal moments of inertia of a rigid body.

    Parameters
    ----------
    mass : float
        Mass [kg].
    roll_inertia : float
        Moment of inertia about the longitudinal axis x [kg m^2].
    pitch_inertia : float
        Moment of inertia about the lateral axis y [kg m^2].
    yaw_inertia : float
        Moment of inertia about the vertical axis z [kg m^2].
    """

    mass: float = quantity_field("kg", bounds=(1e-3, 1e7), usual=(10.0, 2e5))
    roll_inertia: float = quantity_field("kg m^2", bounds=(1e-6, 1e9), usual=(1.0, 1e7))
    pitch_inertia: float = quantity_field("kg m^2", bounds=(1e-6, 1e9), usual=(1.0, 1e7))
    yaw_inertia: float = quantity_field("kg m^2", bounds=(1e-6, 1e9), usual=(1.0, 1e7))


@dataclass(frozen=True, slots=True)
class Suspension(Parameters):
    """One spring-damper of a suspension stage.

    Parameters
    ----------
    vertical_stiffness : float
        Vertical stiffness [N/m].
    lateral_stiffness : float
        Lateral stiffness [N/m].
    vertical_damping : float
        Vertical viscous damping [N s/m].
    lateral_damping : float
        Lateral viscous damping [N s/m].
    """

    vertical_stiffness: float = quantity_field("N/m", bounds=(1.0, 1e12), usual=(1e4, 1e10))
    lateral_stiffness: float = quantity_field("N/m", bounds=(1.0, 1e12), usual=(1e4, 1e10))
    vertical_damping: float = quantity_field(
        "N s/m", "non_negative", bounds=(0.0, 1e10), usual=(0.0, 1e7)
    )
    lateral_damping: float = quantity_field(
        "N s/m", "non_negative", bounds=(0.0, 1e10), usual=(0.0, 1e7)
    )


@dataclass(frozen=True, slots=True)
class CarGeometry(Parameters):
    """Lengths and lever arms of the car (Table 1).

    Parameters
    ----------
    car_length : float
        Coupler-to-coupler length [m].
    bogie_spacing : float
        Distance between the bogie centres, 2 l_x [m].
    wheelbase : float
        Distance between the axles of a bogie, 2 d_x [m].
    carbody_height : float
        Carbody centre of gravity above the secondary suspension, l_z [m].
    secondary_height : float
        Secondary suspension above the bogie centre of gravity, a_z [m].
    bogie_height : float
        Bogie centre of gravity above the primary suspension (axle-box level), b_z [m].
    primary_half_spacing : float
        Lateral half-spacing of the primary springs and wheel contact points, d_v [m].
    secondary_half_spacing : float
        Lateral half-spacing of the secondary springs, l_v [m].
    """

    car_length: float = quantity_field("m", bounds=(0.5, 100.0), usual=(5.0, 40.0))
    bogie_spacing: float = quantity_field("m", bounds=(0.1, 100.0), usual=(1.0, 30.0))
    wheelbase: float = quantity_field("m", bounds=(0.1, 20.0), usual=(1.0, 5.0))
    carbody_height: float = quantity_field(
        "m", "non_negative", bounds=(0.0, 10.0), usual=(0.0, 4.0)
    )
    secondary_height: float = quantity_field(
        "m", "non_negative", bounds=(0.0, 10.0), usual=(0.0, 4.0)
    )
    bogie_height: float = quantity_field("m", "non_negative", bounds=(0.0, 10.0), usual=(0.0, 4.0))
    primary_half_spacing: float = quantity_field("m", bounds=(0.01, 10.0), usual=(0.3, 2.0))
    secondary_half_spacing: float = quantity_field("m", bounds=(0.01, 10.0), usual=(0.3, 2.0))

    def _check(self) -> None:
        if self.bogie_spacing >= self.car_length:
            raise ParameterError(
                f"CarGeometry.bogie_spacing must be < car_length = {self.car_length} [m], "
                f"got {self.bogie_spacing}"
            )
        if self.wheelbase >= self.bogie_spacing:
            raise ParameterError(
                f"CarGeometry.wheelbase must be < bogie_spacing = {self.bogie_spacing} [m], "
                f"got {self.wheelbase}"
            )


@dataclass(frozen=True, slots=True)
class Car15Parameters:
    """Parameter set of a :class:`Car15` (the tables of its file).

    Parameters
    ----------
    meta : Meta
    carbody : BodyInertia
    bogie : BodyInertia
        Each of the two equal bogies.
    primary : Suspension
        Per axle box.
    secondary : Suspension
        Per bogie side.
    geometry : CarGeometry
    """

    meta: Meta
    carbody: BodyInertia
    bogie: BodyInertia
    primary: Suspension
    secondary: Suspension
    geometry: CarGeometry


BOGIES = ("front bogie", "rear bogie")
SIDES = (("left", 1.0), ("right", -1.0))


@dataclass(frozen=True)
class Car15(VehicleType):
    """The 15-DOF car: carbody and two bogies, each with bounce, sway, roll, pitch and yaw.

    Parameters
    ----------
    parameters : Car15Parameters
        Its file's tables (:func:`railbridge.vehicles.registry.load_vehicle`).
    """

    type_name: ClassVar[str] = "car15"
    parameters_class: ClassVar[type] = Car15Parameters
    example: ClassVar[str] = "xia-passenger-car"
    parameters: Car15Parameters

    @property
    def length(self) -> float:
        """Coupler-to-coupler length [m]."""
        return self.parameters.geometry.car_length

    def _levels(self) -> tuple[float, float, float]:
        g = self.parameters.geometry
        bogie = g.bogie_height
        secondary = bogie + g.secondary_height
        return bogie, secondary, secondary + g.carbody_height

    def _bogie_x(self) -> tuple[float, float]:
        half = self.parameters.geometry.bogie_spacing / 2.0
        return (half, -half)

    def bodies(self) -> tuple[BodySpec, ...]:
        """Carbody, front bogie, rear bogie."""
        p = self.parameters
        bogie_z, _, carbody_z = self._levels()

        def inertia(b: BodyInertia) -> tuple[float, float, float]:
            return (b.roll_inertia, b.pitch_inertia, b.yaw_inertia)

        carbody = BodySpec(
            "carbody", p.carbody.mass, inertia(p.carbody), (0.0, 0.0, carbody_z), role="carbody"
        )
        bogies = tuple(
            BodySpec(name, p.bogie.mass, inertia(p.bogie), (x, 0.0, bogie_z), role="bogie")
            for name, x in zip(BOGIES, self._bogie_x(), strict=True)
        )
        return (carbody, *bogies)

    def wheels(self) -> tuple[WheelSpec, ...]:
        """Eight wheels, two per axle, axle 1 at the front."""
        g = self.parameters.geometry
        half_base = g.wheelbase / 2.0
        wheels = []
        axle = 0
        for x_bogie in self._bogie_x():
            for x in (x_bogie + half_base, x_bogie - half_base):
                axle += 1
                for rail, sign in SIDES:
                    wheels.append(
                        WheelSpec(
                            f"axle {axle} {rail}",
                            (x, sign * g.primary_half_spacing, 0.0),
                            rail,
                            axle,
                        )
                    )
        return tuple(wheels)

    def suspensions(self) -> tuple[SuspensionSpec, ...]:
        """Primary per axle box (bogie to wheel), secondary per bogie side (carbody to bogie)."""
        p = self.parameters
        g = p.geometry
        _, secondary_z, _ = self._levels()

        def stage(s: Suspension) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
            stiffness = (0.0, s.lateral_stiffness, s.vertical_stiffness)
            damping = (0.0, s.lateral_damping, s.vertical_damping)
            return stiffness, damping

        springs = []
        k2, c2 = stage(p.secondary)
        for bogie, x in zip(BOGIES, self._bogie_x(), strict=True):
            for rail, sign in SIDES:
                position = (x, sign * g.secondary_half_spacing, secondary_z)
                name = f"secondary {bogie.split()[0]} {rail}"
                springs.append(SuspensionSpec(name, "carbody", bogie, position, k2, c2))
        k1, c1 = stage(p.primary)
        wheels = self.wheels()
        for wheel in wheels:
            bogie = BOGIES[0] if wheel.axle <= 2 else BOGIES[1]
            springs.append(
                SuspensionSpec(f"primary {wheel.name}", bogie, wheel.name, wheel.position, k1, c1)
            )
        return tuple(springs)

    @property
    def mirror_pairs(self) -> tuple[tuple[str, str], ...]:
        """The two bogies mirror each other."""
        return (BOGIES,)

    def mode_label(
        self, energy: dict[str, dict[str, float]], shape: dict[str, dict[str, float]]
    ) -> str:
        """Name a mode in the paper's words (Table 3).

        The carbody's coupled lateral modes are both roll and sway; they are told apart by where
        the carbody's roll centre lies: below its centre of gravity (the lower sway mode) is the
        paper's "roll", above it (the upper sway mode) its "roll and sway". Bogie modes get the
        phase between the two bogies: "in phase" or "opposite".
        """
        carbody_share = sum(energy["carbody"].values())
        if carbody_share >= 0.5:
            dofs = energy["carbody"]
            dominant = max(dofs, key=dofs.__getitem__)
            lateral = dofs["y"] + dofs["rx"]
            if dominant in ("y", "rx") and min(dofs["y"], dofs["rx"]) > 0.1 * lateral:
                roll = shape["carbody"]["rx"]
                # height above the CG of the point that does not move sideways: y - roll * h = 0
                centre = shape["carbody"]["y"] / roll
                return "roll" if centre < 0 else "roll and sway"
            return {"y": "sway", "z": "bounce", "rx": "roll", "ry": "pitch", "rz": "yaw"}[dominant]
        totals = {d: sum(energy[b][d] for b in BOGIES) for d in energy[BOGIES[0]]}
        dominant = max(totals, key=totals.__getitem__)
        front, rear = (shape[b][dominant] for b in BOGIES)
        word = {"y": "sway", "z": "bounce", "rx": "roll", "ry": "pitch", "rz": "yaw"}[dominant]
        if min(abs(front), abs(rear)) < 0.1 * max(abs(front), abs(rear)):
            return f"bogie {word}, one bogie"
        return f"bogie {word}, {'in phase' if front * rear > 0 else 'opposite'}"
