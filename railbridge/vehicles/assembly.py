"""Exudyn assembly of any vehicle type from its declarations.

With :mod:`railbridge.vehicles.modes` and :mod:`railbridge.vehicles.rigid_deck`, the only vehicle
modules that import exudyn.

Each :class:`~railbridge.vehicles.base.BodySpec` becomes a rigid body (``NodeRigidBodyRxyz``:
no algebraic equations, small rotations read directly as roll, pitch, yaw), its held DOFs tied to
ground by coordinate constraints. With ``wheels="constrained"`` each
:class:`~railbridge.vehicles.base.WheelSpec` becomes a massless ``NodePoint`` tied to ground by
coordinate constraints: their offsets are the prescribed wheel displacements (longitudinal 0,
lateral, vertical), their Lagrange multipliers the wheel-rail contact forces. With
``wheels="prescribed"`` a wheel has no node: the springs at it end on the ground at its reference
position, and the run moves that end in their force law. Each
:class:`~railbridge.vehicles.base.SuspensionSpec` becomes a ``CartesianSpringDamper``.

Two readings of gravity, side by side (see :func:`build_vehicle`):

- ``gravity_stiffness=False`` (the default; the paper's linear model, whose modes are Table 3):
  the reference configuration is the unloaded one and gravity enters only as a static load, so
  the dynamics are those of the linear model about static equilibrium;
- ``gravity_stiffness=True``: the car first sags under its weight (static solve) and moves about
  that preloaded state; the preloaded springs acting at lever arms add the (destabilising)
  geometric stiffness m g h to roll and pitch.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import exudyn as exu
import numpy as np
from exudyn.itemInterface import NodePoint
from exudyn.utilities import RigidBodyInertia

from ..arguments import choice, number
from ..errors import ParameterError, SimulationError
from ..simulation import new_system, quiet_settings
from .base import BODY_DOFS, VehicleType
from .run_options import WHEEL_MODELS

__all__ = [
    "DYNAMIC_CONSTRAINT_FORCE_SIGN",
    "STATIC_CONSTRAINT_FORCE_SIGN",
    "VehicleSystem",
    "assembled_vehicle",
    "build_vehicle",
    "settle",
    "static_wheel_loads",
]

CACHED_VEHICLES = 32
"""How many vehicles' static wheel loads a process keeps."""

STATIC_RELATIVE_TOLERANCE = 1e-10
"""Relative Newton tolerance of the static settling under gravity [-]."""
STATIC_ABSOLUTE_TOLERANCE = 1e-6
"""Absolute Newton tolerance of the static settling [N]: wheel loads are of order 1e4-1e5 N."""

WHEEL_DIRECTIONS = ("x", "y", "z")
"""Coordinates of a wheel contact point: longitudinal, lateral, vertical."""

STATIC_CONSTRAINT_FORCE_SIGN = 1.0
DYNAMIC_CONSTRAINT_FORCE_SIGN = -1.0
"""Sign from a CoordinateConstraint's ``Force`` output to the force it exerts on its node.

Exudyn 1.13.6 reports the Lagrange multiplier with opposite signs in its static and its dynamic
solvers. A mass of 10 kg hanging (g = 10 m/s^2) on a spring from a held node reads +100 N after
``SolveStatic`` and -100 N after ``SolveDynamic`` (Newmark or generalized-alpha, index 2 or 3).
tests/test_closed_form_vehicles.py and tests/test_rigid_deck.py pin both.
"""


@dataclass(frozen=True)
class VehicleSystem:
    """A vehicle built into an Exudyn system: its items by name (kept inside railbridge).

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle built.
    origin : tuple of float
        Global position of the vehicle frame's origin [m].
    gravity : float
        Gravitational acceleration applied [m/s^2].
    gravity_stiffness : bool
        Which reading of gravity was built (see the module docstring).
    body_nodes, body_objects : dict
        Exudyn node and object of each body, by name.
    wheel_nodes : dict
        Exudyn node of each wheel, by name.
    wheel_constraints : dict
        Exudyn coordinate constraint of each wheel and direction, keyed
        ``(wheel, "x" | "y" | "z")``.
    suspension_objects : dict
        Exudyn spring-damper of each suspension, by name.
    gravity_loads : tuple
        Exudyn loads carrying the bodies' weights.
    wheel_springs : dict
        With prescribed wheels (``build_vehicle(..., wheels="prescribed")``): the names of the
        suspensions whose lower (second) end is each wheel, by wheel name (a suspension's upper
        end is always a body: :meth:`VehicleType.check`). Empty with constrained wheels.
    """

    vehicle: VehicleType
    origin: tuple[float, float, float]
    gravity: float
    gravity_stiffness: bool
    body_nodes: dict[str, Any]
    body_objects: dict[str, Any]
    wheel_nodes: dict[str, Any]
    wheel_constraints: dict[tuple[str, str], Any]
    suspension_objects: dict[str, Any]
    gravity_loads: tuple[Any, ...]
    wheel_springs: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def held_coordinates(self, mbs: Any) -> list[int]:
        """Global ODE2 indices of every coordinate held by a constraint (wheels, held body DOFs)."""
        held = []
        for node in self.wheel_nodes.values():
            start = mbs.GetNodeODE2Index(node)
            held.extend(range(start, start + len(WHEEL_DIRECTIONS)))
        for body in self.vehicle.bodies():
            start = mbs.GetNodeODE2Index(self.body_nodes[body.name])
            held.extend(start + i for i, d in enumerate(BODY_DOFS) if d not in body.free_dofs)
        return sorted(held)

    def body_coordinates(self, mbs: Any) -> dict[tuple[str, str], int]:
        """Global ODE2 index of each free body DOF, keyed ``(body, dof)``."""
        index = {}
        for body in self.vehicle.bodies():
            start = mbs.GetNodeODE2Index(self.body_nodes[body.name])
            for i, dof in enumerate(BODY_DOFS):
                if dof in body.free_dofs:
                    index[(body.name, dof)] = start + i
        return index

    def wheel_forces(self, mbs: Any) -> dict[tuple[str, str], float]:
        """Force of the rail on each wheel after a static solve, keyed ``(wheel, "y" | "z")`` [N].

        Positive upwards (z) and to the left (y): the force the rail exerts on the vehicle.
        """
        forces = {}
        for (wheel, direction), constraint in self.wheel_constraints.items():
            if direction == "x":
                continue
            multiplier = mbs.GetObjectOutput(constraint, exu.OutputVariableType.Force)
            value = float(np.asarray(multiplier).ravel()[0])
            forces[(wheel, direction)] = STATIC_CONSTRAINT_FORCE_SIGN * value
        return forces


def _inertia(mass: float, principal: tuple[float, float, float]) -> RigidBodyInertia:
    """Exudyn inertia of a body, without Exudyn's triangle-inequality warning.

    Lumped vehicle parameter sets need not be those of one solid body (the paper's bogie has
    I_x + I_y < I_z, its wheelsets being left out); the small-rotation dynamics only need the
    three principal moments.
    """
    inertia = RigidBodyInertia()
    inertia.mass = mass
    inertia.inertiaTensor = np.diag(principal)
    inertia.com = np.zeros(3)
    return inertia


def build_vehicle(
    mbs: Any,
    vehicle: VehicleType,
    *,
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0),
    gravity: float,
    gravity_stiffness: bool = False,
    prefix: str = "",
    wheels: str = "constrained",
) -> VehicleSystem:
    """Add a vehicle to an Exudyn system.

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The system to add to (not yet assembled).
    vehicle : VehicleType
        The vehicle to build.
    origin : tuple of float
        Global position of the vehicle frame's origin [m].
    gravity : float
        Gravitational acceleration, acting along -z [m/s^2].
    gravity_stiffness : bool
        False: the paper's linear reading (modes about the unloaded reference state);
        True: the preloaded reading (call :func:`settle` after ``mbs.Assemble()``).
    prefix : str
        Put before the Exudyn names of its items (``"car 2 "``: several cars in one system need
        unique names); the returned maps stay keyed by the vehicle's own names.
    wheels : {"constrained", "prescribed"}
        "constrained": each wheel a point node held by coordinate constraints whose offsets carry
        the rail (the reference, and the only way a wheel can ride on a deck). "prescribed": no
        wheel nodes; each spring's wheel end is fixed at the wheel's reference position, and
        :func:`railbridge.simulation.symbolic_spring_input` moves it. The bodies and springs are
        the same.

    Returns
    -------
    VehicleSystem
    """
    if not gravity >= 0:
        raise ParameterError(f"gravity must be >= 0 [m/s^2], got {gravity}")
    choice("wheels", wheels, WHEEL_MODELS)
    vehicle.check()
    at = np.asarray(origin, dtype=float)
    bodies = _add_bodies(mbs, vehicle, at, gravity, prefix)
    held = _add_wheels(mbs, vehicle, at, prefix, prescribed=wheels == "prescribed")
    suspension_objects, wheel_springs = _add_suspensions(mbs, vehicle, at, prefix, bodies, held)
    return VehicleSystem(
        vehicle=vehicle,
        origin=tuple(float(v) for v in at),  # type: ignore[arg-type]
        gravity=float(gravity),
        gravity_stiffness=gravity_stiffness,
        body_nodes=bodies.nodes,
        body_objects=bodies.objects,
        wheel_nodes=held.nodes,
        wheel_constraints=held.constraints,
        suspension_objects=suspension_objects,
        gravity_loads=bodies.loads,
        wheel_springs=wheel_springs,
    )


@dataclass(frozen=True)
class _Bodies:
    """A vehicle's bodies in an Exudyn system: node, object and global position of each, by
    name, and the loads carrying their weights."""

    nodes: dict[str, Any]
    objects: dict[str, Any]
    positions: dict[str, np.ndarray]
    loads: tuple[Any, ...]


def _add_bodies(
    mbs: Any, vehicle: VehicleType, origin: np.ndarray, gravity: float, prefix: str
) -> _Bodies:
    """Each body a rigid body (``NodeRigidBodyRxyz``) under gravity along -z, its held DOFs
    tied to ground by coordinate constraints."""
    nodes, objects, positions, loads = {}, {}, {}, []
    for body in vehicle.bodies():
        position = origin + np.asarray(body.position)
        positions[body.name] = position
        created = mbs.CreateRigidBody(
            name=prefix + body.name,
            inertia=_inertia(body.mass, body.inertia),
            referencePosition=list(position),
            nodeType=exu.NodeType.RotationRxyz,
            gravity=[0.0, 0.0, -gravity],
            returnDict=True,
        )
        nodes[body.name] = created["nodeNumber"]
        objects[body.name] = created["bodyNumber"]
        if "loadNumber" in created:
            loads.append(created["loadNumber"])
        for i, dof in enumerate(BODY_DOFS):
            if dof not in body.free_dofs:
                mbs.CreateCoordinateConstraint(
                    itemNumbers=[None, created["nodeNumber"]], coordinates=[None, i]
                )
    return _Bodies(nodes, objects, positions, tuple(loads))


@dataclass(frozen=True)
class _Wheels:
    """A vehicle's wheels in an Exudyn system: each constrained wheel's node and constraints
    (keyed (wheel, direction)), every wheel's global position, by name; the ground of the
    prescribed wheels' springs (None with constrained wheels)."""

    nodes: dict[str, Any]
    constraints: dict[tuple[str, str], Any]
    positions: dict[str, np.ndarray]
    ground: Any


def _add_wheels(
    mbs: Any, vehicle: VehicleType, origin: np.ndarray, prefix: str, *, prescribed: bool
) -> _Wheels:
    """Constrained wheels: each a point node held by three coordinate constraints. Prescribed
    wheels: no node, a ground for the springs' wheel ends."""
    nodes, constraints, positions = {}, {}, {}
    ground = mbs.CreateGround(referencePosition=[0.0, 0.0, 0.0]) if prescribed else None
    for wheel in vehicle.wheels():
        position = origin + np.asarray(wheel.position)
        positions[wheel.name] = position
        if prescribed:
            continue
        node = mbs.AddNode(NodePoint(name=prefix + wheel.name, referenceCoordinates=list(position)))
        nodes[wheel.name] = node
        for i, direction in enumerate(WHEEL_DIRECTIONS):
            constraints[(wheel.name, direction)] = mbs.CreateCoordinateConstraint(
                itemNumbers=[None, node], coordinates=[None, i]
            )
    return _Wheels(nodes, constraints, positions, ground)


def _add_suspensions(
    mbs: Any,
    vehicle: VehicleType,
    origin: np.ndarray,
    prefix: str,
    bodies: _Bodies,
    wheels: _Wheels,
) -> tuple[dict[str, Any], dict[str, tuple[str, ...]]]:
    """Each suspension a ``CartesianSpringDamper`` between its two ends (a body, a wheel node,
    or with prescribed wheels the ground at the wheel's reference position). Returns (the
    spring-dampers by name, the springs at each prescribed wheel)."""
    body_objects, ground = bodies.objects, wheels.ground
    positions = {**bodies.positions, **wheels.positions}
    objects = {}
    wheel_springs: dict[str, list[str]] = {}
    for spring in vehicle.suspensions():
        point = origin + np.asarray(spring.position)

        def item(name: str, point: np.ndarray = point) -> tuple[Any, list[float]]:
            if name in body_objects:
                return body_objects[name], list(point - positions[name])
            if ground is not None:  # the wheel's reference position on the ground
                return ground, list(positions[name])
            return wheels.nodes[name], [0.0, 0.0, 0.0]

        upper, upper_local = item(spring.upper)
        lower, lower_local = item(spring.lower)
        objects[spring.name] = mbs.CreateCartesianSpringDamper(
            name=prefix + spring.name,
            itemNumbers=[upper, lower],
            localPosition0=upper_local,
            localPosition1=lower_local,
            stiffness=list(spring.stiffness),
            damping=list(spring.damping),
        )
        if ground is not None and spring.lower not in body_objects:
            wheel_springs.setdefault(spring.lower, []).append(spring.name)
    return objects, {name: tuple(springs) for name, springs in wheel_springs.items()}


def settle(mbs: Any, system: VehicleSystem) -> None:
    """Solve the static equilibrium under gravity and make it the initial state.

    Raises
    ------
    SimulationError
        If Exudyn's static solver fails.
    """
    settings = quiet_settings()
    settings.staticSolver.newton.relativeTolerance = STATIC_RELATIVE_TOLERANCE
    settings.staticSolver.newton.absoluteTolerance = STATIC_ABSOLUTE_TOLERANCE
    try:
        converged = mbs.SolveStatic(settings, updateInitialValues=True)
    except exu.ExudynError as error:  # pragma: no cover - Exudyn failure
        raise SimulationError(f"static solve of {system.vehicle.name!r} failed: {error}") from error
    if converged is False:  # pragma: no cover - Exudyn failure
        raise SimulationError(f"static solve of {system.vehicle.name!r} did not converge")


def assembled_vehicle(
    vehicle: VehicleType, *, gravity: float, gravity_stiffness: bool = False, settled: bool
) -> tuple[Any, VehicleSystem]:
    """A vehicle alone in a fresh, assembled Exudyn system (settled under gravity if asked).

    Returns
    -------
    tuple
        (the :class:`railbridge.simulation.System`, which keeps the system alive, and the
        :class:`VehicleSystem`).
    """
    exudyn_system = new_system()
    mbs = exudyn_system.mbs
    system = build_vehicle(mbs, vehicle, gravity=gravity, gravity_stiffness=gravity_stiffness)
    mbs.Assemble()
    if settled:
        settle(mbs, system)
    return exudyn_system, system


@functools.lru_cache(maxsize=CACHED_VEHICLES)
def static_wheel_loads(vehicle: VehicleType, *, gravity: float) -> dict[str, float]:
    """Static vertical force of the rail on each wheel, by wheel name [N]: the static solution
    of the assembled vehicle standing on level, perfect rails (once per vehicle, gravity and
    process).

    The one source of static wheel loads in railbridge: the rigid-deck run adds them to the
    dynamic contact forces of the linear reading, the quasi-static analysis places them on the
    deck. The tests check them against the linear statics K q = W of the vehicle's linear model
    and against its weight.

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle.
    gravity : float
        Gravitational acceleration [m/s^2].
    """
    gravity = number("gravity", gravity, "m/s^2", "non_negative")
    exudyn_system, system = assembled_vehicle(vehicle, gravity=gravity, settled=True)
    forces = system.wheel_forces(exudyn_system.mbs)
    return {wheel.name: forces[(wheel.name, "z")] for wheel in vehicle.wheels()}
