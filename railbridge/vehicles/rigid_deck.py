"""A vehicle running at constant speed on a rigid, fixed deck over irregular rails (Exudyn).

The vehicle stays at x = 0 in the Exudyn model and the track moves under it: at time t its centre
is at track position s(t) = s_0 + V t and wheel w at s(t) + x_w. Each wheel is moved to its
prescribed displacement:

- lateral:  the rail's lateral irregularity;
- vertical: the rail's vertical irregularity minus the wheel's own notch depth at its position.

With ``wheels = "constrained"`` the displacement is the offset of the coordinate constraints that
hold the wheel's node, set by a pre-step function or, for the undulations, a symbolic function of
time. With ``"prescribed"``, the default with symbolic rails, there is no wheel node: the
displacement enters the force law of the springs at the wheel
(:func:`railbridge.simulation.symbolic_spring_input`), the notches as an offset of those springs
set around each impact. The two wheel models agree to the discretisation of the wheel's rate
(tests/test_fast_car_run.py); symbolic and tabulated rails agree to round-off
(tests/test_rigid_deck.py).

Two samplings of the rail irregularity, side by side (``sampling``):

- ``"wheel"`` (default, physically right): each wheel reads the rail at its own position s + x_w;
- ``"car"``: every wheel reads the rail at the car's position s (each rail its own profile): one
  reading of the paper's Eq. 1, where x = V t is "the space travelled by the car". With it the
  bogies cannot filter the excitation: for the paper's car the bounce force at n = 11.7
  (lambda = 6.15 m against a bogie spacing of 15.6 m) does not cancel as it does per wheel.

Gravity: in the paper's linear reading (``gravity_stiffness=False``) the run is the motion about
static equilibrium (no gravity in the dynamic model) and each wheel's static load, from Exudyn's
static solution, is added to its contact force; with ``gravity_stiffness=True`` the car first
settles under gravity and runs preloaded.

Since every car of a train traverses the same track at the same speed, its loads as a function of
the car's position depend only on the irregularities it meets: :func:`run_train` simulates each
distinct excitation once and gives every car its history by position
(:mod:`railbridge.vehicles.train_run`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import exudyn as exu
import numpy as np

from ..arguments import integer, number, suggest
from ..constants import STANDARD_GRAVITY
from ..errors import ParameterError
from ..loads.condensation import CONDENSED_LOADS, condense
from ..simulation import (
    HarmonicTerm,
    add_node_sensor,
    add_object_sensor,
    held_rates,
    new_system,
    newmark_settings,
    read_sensor,
    solve_newmark,
    symbolic_offset,
    symbolic_spring_input,
)
from .assembly import (
    DYNAMIC_CONSTRAINT_FORCE_SIGN,
    VehicleSystem,
    build_vehicle,
    settle,
    static_wheel_loads,
)
from .base import BODY_DOFS, VehicleType
from .linear import linear_vehicle
from .run_options import RunOptions, choose_time_step

__all__ = [
    "VehicleRun",
    "check_notch_wheels",
    "highest_frequency",
    "run_on_rigid_deck",
    "run_time_step",
    "steady_state",
]

NEWTON_TOLERANCES = (1e-10, 1e-6)
"""(relative [-], absolute [N]) Newton tolerances of the preloaded (nonlinear) reading: contact
forces are of order 1e4-1e5 N."""


@dataclass(frozen=True)
class VehicleRun:
    """Time histories of a vehicle run on the rigid deck.

    Parameters
    ----------
    vehicle : VehicleType
    speed : float
        The run's constant speed [m/s].
    gravity : float
        Gravitational acceleration [m/s^2].
    options : RunOptions
        How it ran.
    car_number : int
        Which car of the train it is (1-based): it has that car's notches [-].
    time_step : float
        The step used [s].
    time : numpy.ndarray
        Time from the start of the recorded part [s].
    position : numpy.ndarray
        Track position of the vehicle's centre [m].
    wheel_names : tuple of str
    vertical_force, lateral_force : numpy.ndarray
        (n_times, n_wheels): the rail's force on each wheel, upward and to the left, static load
        included [N].
    dofs : tuple of (str, str)
        (body, dof) of the columns of ``displacement`` and ``acceleration``.
    displacement, acceleration : numpy.ndarray
        (n_times, n_dofs): body motions about static equilibrium [m, rad] and [m/s^2, rad/s^2].
    static_vertical_force : numpy.ndarray
        Static load of each wheel [N].
    metadata : dict
        Provenance: Exudyn's version, the number of steps.
    """

    vehicle: VehicleType
    speed: float
    gravity: float
    options: RunOptions
    car_number: int
    time_step: float
    time: np.ndarray
    position: np.ndarray
    wheel_names: tuple[str, ...]
    vertical_force: np.ndarray
    lateral_force: np.ndarray
    dofs: tuple[tuple[str, str], ...]
    displacement: np.ndarray
    acceleration: np.ndarray
    static_vertical_force: np.ndarray
    metadata: dict[str, Any] = field(default_factory=dict)

    def condensed_loads(
        self, reference_point: tuple[float, float, float] | None = None
    ) -> np.ndarray:
        """The five condensed loads (n_times, 5) at the centre of gravity (or another point).

        See :func:`railbridge.loads.condensation.condense` for the sign convention.
        """
        point = self.vehicle.centre_of_gravity if reference_point is None else reference_point
        return condense(
            self.vertical_force,
            self.lateral_force,
            [w.position for w in self.vehicle.wheels()],
            point,
        )

    def histories(self) -> dict[str, np.ndarray]:
        """All time histories by name: ``"axle 1 left vertical force"``, ``"carbody z"``,
        ``"carbody z acceleration"``, ``"bounce force"``, ... [SI units]."""
        out: dict[str, np.ndarray] = {"time": self.time, "position": self.position}
        for i, name in enumerate(self.wheel_names):
            out[f"{name} vertical force"] = self.vertical_force[:, i]
            out[f"{name} lateral force"] = self.lateral_force[:, i]
        for i, (body, dof) in enumerate(self.dofs):
            out[f"{body} {dof}"] = self.displacement[:, i]
            out[f"{body} {dof} acceleration"] = self.acceleration[:, i]
        for name, column in zip(CONDENSED_LOADS, self.condensed_loads().T, strict=True):
            out[name] = column
        return out


def _wheel_offsets(
    vehicle: VehicleType,
    irregularities: Any,
    positions: np.ndarray,
    sampling: str,
    car_number: int,
) -> tuple[dict[tuple[str, str], np.ndarray], dict[str, np.ndarray]]:
    """Prescribed (lateral, vertical) displacement of each wheel at each vehicle position, and
    each wheel's notch depth there."""
    offsets = {}
    depths = {}
    for wheel in vehicle.wheels():
        at_wheel = positions + wheel.position[0]
        sample = at_wheel if sampling == "wheel" else positions
        lateral = irregularities.rail(wheel.rail, "lateral", sample)
        depth = irregularities.notch(car_number, wheel.name, at_wheel)
        vertical = irregularities.rail(wheel.rail, "vertical", sample) - depth
        depths[wheel.name] = depth
        offsets[(wheel.name, "y")] = np.asarray(lateral, dtype=float)
        offsets[(wheel.name, "z")] = np.asarray(vertical, dtype=float)
    return offsets, depths


def _harmonic_terms(
    vehicle: VehicleType, irregularities: Any, *, position: float, speed: float, sampling: str
) -> dict[tuple[str, str], list[HarmonicTerm]]:
    """Each wheel constraint's rail undulations as functions of the run's time.

    A wheel reading the rail at x(t) = x_0 + V t sees A sin(2 pi x / lambda + Phi), i.e.
    A sin(omega t + phi) with omega = 2 pi V / lambda and phi = 2 pi x_0 / lambda + Phi, between
    the times it is at the undulation's start and end.
    """
    terms: dict[tuple[str, str], list[HarmonicTerm]] = {}
    for wheel in vehicle.wheels():
        x0 = position + (wheel.position[0] if sampling == "wheel" else 0.0)
        for axis, direction in (("y", "lateral"), ("z", "vertical")):
            terms[(wheel.name, axis)] = [
                HarmonicTerm(
                    amplitude=u.amplitude,
                    angular_frequency=2.0 * math.pi * speed / u.wavelength,
                    phase=2.0 * math.pi * x0 / u.wavelength + u.phase,
                    start=-math.inf if u.start is None else (u.start - x0) / speed,
                    end=math.inf if u.end is None else (u.end - x0) / speed,
                )
                for u in irregularities.undulations
                if u.rail == wheel.rail and u.direction == direction
            ]
    return terms


def steady_state(
    vehicle: VehicleType,
    irregularities: Any,
    position: float,
    speed: float,
    sampling: str,
) -> tuple[tuple[tuple[str, str], ...], np.ndarray, np.ndarray]:
    """Displacements and velocities of the body DOFs in the linear model's steady state.

    Each rail undulation active under every wheel at ``position`` contributes the response of
    :meth:`~railbridge.vehicles.linear.LinearVehicle.frequency_response` at f = V / lambda.

    Returns
    -------
    tuple
        (dofs, displacement [m, rad], velocity [m/s, rad/s]) at the moment the vehicle's centre is
        at ``position``.
    """
    linear = linear_vehicle(vehicle)
    wheels = {w.name: w for w in vehicle.wheels()}
    front = position + max(w.position[0] for w in wheels.values())
    rear = position + min(w.position[0] for w in wheels.values())
    displacement = np.zeros(len(linear.dofs))
    velocity = np.zeros(len(linear.dofs))
    for undulation in irregularities.undulations:
        if undulation.start is not None and undulation.start > rear:
            continue
        if undulation.end is not None and undulation.end < front:
            continue
        direction = "z" if undulation.direction == "vertical" else "y"
        inputs = np.zeros(len(linear.inputs), dtype=complex)
        for i, (name, axis) in enumerate(linear.inputs):
            wheel = wheels[name]
            if axis != direction or wheel.rail != undulation.rail:
                continue
            x = position + (wheel.position[0] if sampling == "wheel" else 0.0)
            angle = 2.0 * np.pi * x / undulation.wavelength + undulation.phase
            inputs[i] = undulation.amplitude * np.exp(1j * angle)
        frequency = speed / undulation.wavelength
        q = linear.frequency_response(frequency, inputs)["q"]
        displacement += q.imag
        velocity += (1j * 2.0 * np.pi * frequency * q).imag
    return linear.dofs, displacement, velocity


def check_notch_wheels(vehicle: VehicleType, irregularities: Any) -> None:
    """Every wheel a notch names must be one of the vehicle's.

    Raises
    ------
    ParameterError
        Naming the notch, the unknown wheel (with a suggestion) and the vehicle's wheels.
    """
    names = [w.name for w in vehicle.wheels()]
    for index, notch in enumerate(irregularities.notches, start=1):
        for wheel in notch.wheels:
            if wheel not in names:
                raise ParameterError(
                    f"notch[{index}] names wheel {wheel!r}{suggest(wheel, names)}, which "
                    f"{vehicle.name!r} does not have; its wheels: {', '.join(names)}"
                )


def highest_frequency(vehicle: VehicleType, options: RunOptions) -> float:
    """The highest frequency a run resolves [Hz]: the options', else the vehicle's highest
    linear mode."""
    if options.highest_frequency is not None:
        return options.highest_frequency
    return float(linear_vehicle(vehicle).frequencies()[-1])


def run_time_step(
    vehicle: VehicleType, irregularities: Any, *, speed: float, options: RunOptions
) -> float:
    """A run's (fine) time step [s], from :func:`~.run_options.choose_time_step` on the
    vehicle's highest frequency, the rails' shortest wavelength and the shortest notch."""
    return choose_time_step(
        speed,
        highest_frequency=highest_frequency(vehicle, options),
        shortest_wavelength=irregularities.shortest_wavelength,
        shortest_notch=irregularities.shortest_notch,
        time_step=options.time_step,
    )


@dataclass(frozen=True)
class _Grid:
    """A run's time grid and what its wheels meet on it.

    Parameters
    ----------
    step : float
        The (fine) step [s].
    steps : int
        The number of fine steps [-].
    times, positions : numpy.ndarray
        (steps + 1,) the fine steps' times [s] and the vehicle centre's track positions [m].
    offsets : dict of (str, str) to numpy.ndarray
        Each wheel's prescribed lateral (``"y"``) and vertical (``"z"``) displacement [m].
    depths : dict of str to numpy.ndarray
        Each wheel's notch depth [m].
    visited : numpy.ndarray or None
        The steps a variable-step run visits; None: every step.
    """

    step: float
    steps: int
    times: np.ndarray
    positions: np.ndarray
    offsets: dict[tuple[str, str], np.ndarray]
    depths: dict[str, np.ndarray]
    visited: np.ndarray | None


def _offsets_on_grid(
    vehicle: VehicleType,
    irregularities: Any,
    options: RunOptions,
    *,
    speed: float,
    start: float,
    end: float,
    car_number: int,
) -> _Grid:
    """The run's (fine) grid from ``start - run_in`` to ``end`` [m], the prescribed wheel
    offsets and notch depths on it, and the steps a variable-step run visits."""
    highest = highest_frequency(vehicle, options)
    step = run_time_step(vehicle, irregularities, speed=speed, options=options)
    distance = end - start + options.run_in
    steps = math.ceil(distance / (speed * step))
    times = np.arange(steps + 1) * step
    positions = start - options.run_in + speed * times
    offsets, depths = _wheel_offsets(
        vehicle, irregularities, positions, options.sampling, car_number
    )
    on_notch = np.logical_or.reduce([depth > 0.0 for depth in depths.values()])
    grid = None
    if options.stepping == "variable" and irregularities.shortest_notch is not None:
        # the set's notches set the fine step; this car's own impacts (if any) get the windows
        coarse = choose_time_step(
            speed,
            highest_frequency=highest,
            shortest_wavelength=irregularities.shortest_wavelength,
        )
        multiple = max(1, math.floor(coarse / step + 1e-9))
        if multiple > 1:
            pulse = irregularities.shortest_notch / speed
            grid = notch_window_grid(
                on_notch,
                multiple=multiple,
                after=math.ceil(NOTCH_WINDOW_AFTER * pulse / step - 1e-9),
            )
    return _Grid(step, steps, times, positions, offsets, depths, grid)


NOTCH_WINDOW_BEFORE = 2
"""Fine steps before a notch's pulse in a variable-step run [-]."""
NOTCH_WINDOW_AFTER = 2.0
"""Fine steps after a notch's pulse in a variable-step run, in durations of the shortest notch's
pulse (b / V) [-]. Measured on the paper's train (n = 5, 8.7, 11.7; 20 and 60 m/s; both
samplings; both readings of gravity) against the fine step everywhere: 1, 2 and 4 pulses after
gave the same agreement, 5e-5 to 1.4e-3 of the peak dynamic contact force; none after, 60 %."""


def notch_window_grid(on_notch: np.ndarray, *, multiple: int, after: int) -> np.ndarray:
    """The steps a variable-step run visits: every one in a window around each notch pulse
    (:data:`NOTCH_WINDOW_BEFORE` steps before it, ``after`` steps after it), every
    ``multiple``-th elsewhere, and the last.

    Parameters
    ----------
    on_notch : numpy.ndarray
        (n_steps + 1,) bool: a wheel is on a notch at the step [-].
    multiple : int
        The coarse step in fine steps [-].
    after : int
        Fine steps after each pulse [-].

    Returns
    -------
    numpy.ndarray
        Increasing step numbers from 0 to n_steps [-].
    """
    kernel = np.ones(NOTCH_WINDOW_BEFORE + after + 1)
    # window [i - after, i + before] of each notch step i: a step is fine if a notch step is
    # at most ``before`` steps after it or ``after`` steps before it
    near = np.convolve(on_notch.astype(float), kernel, mode="full")
    fine = near[NOTCH_WINDOW_BEFORE : NOTCH_WINDOW_BEFORE + on_notch.size] > 0.5
    last = on_notch.size - 1
    visited = np.union1d(np.arange(0, last + 1, multiple), np.flatnonzero(fine))
    if visited[-1] != last:
        visited = np.append(visited, last)
    return visited


def on_fine_grid(grid: np.ndarray, values: np.ndarray, steps: int) -> np.ndarray:
    """Histories of a variable-step run on every fine step.

    The visited steps as they are; each other step by the cubic through the four nearest visited
    steps of its own stretch of coarse steps (fewer where the stretch has fewer). The history is
    smooth there, since no notch pulse lies off the fine windows; a stretch's interpolation never
    reaches into a window, so a pulse cannot ring into its neighbours.

    Parameters
    ----------
    grid : numpy.ndarray
        (n_visited,) the visited step numbers, from 0 to ``steps`` [-].
    values : numpy.ndarray
        (n_visited, n_columns) the histories at them.
    steps : int
        The number of fine steps [-].

    Returns
    -------
    numpy.ndarray
        (steps + 1, n_columns).
    """
    out = np.empty((steps + 1, values.shape[1]))
    out[grid] = values
    spacing = np.diff(grid)
    coarse = spacing > 1
    if not coarse.any():
        return out
    # the stretch of coarse intervals each interval belongs to: its first and last visited index
    begins = np.flatnonzero(coarse & ~np.concatenate(([False], coarse[:-1])))
    ends = np.flatnonzero(coarse & ~np.concatenate((coarse[1:], [False]))) + 1
    interval = np.repeat(np.arange(spacing.size)[coarse], spacing[coarse] - 1)
    target = grid[interval] + np.concatenate([np.arange(1, s) for s in spacing[coarse]])
    stretch = np.searchsorted(begins, interval, side="right") - 1
    first, last = begins[stretch], ends[stretch]
    count = np.minimum(4, last - first + 1)
    for n in np.unique(count):
        rows = count == n
        start = np.clip(interval[rows] - (n - 1) // 2, first[rows], last[rows] - n + 1)
        knots = start[:, None] + np.arange(n)  # (points, n) visited indices
        x = grid[knots].astype(float)
        t = target[rows].astype(float)[:, None]
        weights = np.ones_like(x)
        for j in range(n):
            for k in range(n):
                if k != j:
                    weights[:, j] *= (t[:, 0] - x[:, k]) / (x[:, j] - x[:, k])
        out[target[rows]] = np.einsum("pn,pnc->pc", weights, values[knots])
    return out


def _set_initial_state(
    mbs: Any,
    system: VehicleSystem,
    irregularities: Any,
    options: RunOptions,
    grid: _Grid,
    inputs: list[tuple[int, str, np.ndarray]],
    *,
    speed: float,
) -> None:
    """Wheel nodes on the profile (positions and velocities, no start-up kick), each input's
    parameter at its first value, bodies in the linear steady state on the undulations
    (``initial_state = "steady"``) or at rest."""
    vehicle, offsets, step, position = system.vehicle, grid.offsets, grid.step, grid.positions[0]
    for wheel in vehicle.wheels():
        if wheel.name not in system.wheel_nodes:  # prescribed wheels: no nodes
            continue
        lateral, vertical = offsets[(wheel.name, "y")], offsets[(wheel.name, "z")]
        node = system.wheel_nodes[wheel.name]
        mbs.SetNodeParameter(node, "initialCoordinates", [0.0, lateral[0], vertical[0]])
        mbs.SetNodeParameter(
            node,
            "initialVelocities",
            [0.0, (lateral[1] - lateral[0]) / step, (vertical[1] - vertical[0]) / step],
        )
    for item, parameter, values in inputs:
        mbs.SetObjectParameter(item, parameter, values[0].tolist())
    if options.initial_state != "steady":
        return
    dofs, q0, v0 = steady_state(vehicle, irregularities, position, speed, options.sampling)
    for body in vehicle.bodies():
        coordinates = np.zeros(len(BODY_DOFS))
        velocities = np.zeros(len(BODY_DOFS))
        for i, dof in enumerate(BODY_DOFS):
            if (body.name, dof) in dofs:
                coordinates[i] = q0[dofs.index((body.name, dof))]
                velocities[i] = v0[dofs.index((body.name, dof))]
        node = system.body_nodes[body.name]
        mbs.SetNodeParameter(node, "initialCoordinates", list(coordinates))
        mbs.SetNodeParameter(node, "initialVelocities", list(velocities))


def _wheel_forces(
    vehicle: VehicleType,
    constraint_sensors: dict[tuple[str, str], int],
    spring_sensors: dict[str, tuple[int, ...]],
    stored: Any,
) -> tuple[np.ndarray, np.ndarray]:
    """The rail's dynamic vertical and lateral forces on each wheel (n_times, n_wheels) [N]:
    from its constraints' forces (constrained wheels), or, a wheel being massless, from the
    springs at it (prescribed wheels: the sum of their laws f, each pulling its second end, the
    wheel, by -f)."""
    names = tuple(w.name for w in vehicle.wheels())
    if spring_sensors:
        forces = [sum(stored(sensor) for sensor in spring_sensors[n]) for n in names]
        return (
            np.column_stack([force[:, 2] for force in forces]),
            np.column_stack([force[:, 1] for force in forces]),
        )
    sign = DYNAMIC_CONSTRAINT_FORCE_SIGN
    return (
        sign * np.column_stack([stored(constraint_sensors[(n, "z")])[:, 0] for n in names]),
        sign * np.column_stack([stored(constraint_sensors[(n, "y")])[:, 0] for n in names]),
    )


def _with_static_loads(
    vehicle: VehicleType, vertical: np.ndarray, *, gravity: float, preloaded: bool
) -> tuple[np.ndarray, np.ndarray]:
    """The vertical contact forces with each wheel's static load (the linear reading runs
    about static equilibrium), and the static loads [N]."""
    static_loads = static_wheel_loads(vehicle, gravity=gravity)
    static_reference = np.array([static_loads[w.name] for w in vehicle.wheels()])
    if not preloaded:
        vertical = vertical + static_reference
    return vertical, static_reference


def _body_motions(
    vehicle: VehicleType, sensors: dict[tuple[str, str], int], stored: Any, preloaded: bool
) -> tuple[tuple[tuple[str, str], ...], np.ndarray, np.ndarray]:
    """The free body DOFs, their displacements about static equilibrium and accelerations."""
    dofs = tuple((b.name, d) for b in vehicle.bodies() for d in BODY_DOFS if d in b.free_dofs)
    columns = {d: i for i, d in enumerate(BODY_DOFS)}
    displacement, acceleration = (
        np.column_stack([stored(sensors[(b, output)])[:, columns[d]] for b, d in dofs])
        for output in ("displacement", "acceleration")
    )
    if preloaded:
        displacement = displacement - displacement[:1]  # about the settled state
    return dofs, displacement, acceleration


def _can_prescribe(vehicle: VehicleType, options: RunOptions) -> bool:
    """Whether the run may model the wheels as prescribed ends of their springs.

    It may when asked for, when every wheel ends a spring (a wheel with none carries no force,
    which only its node can say), and when every spring at a wheel has a vertical stiffness (a
    notch enters it as the equivalent offset n + (d / k) n')."""
    if options.wheels != "prescribed":
        return False
    wheels = {w.name for w in vehicle.wheels()}
    attached = {s.lower for s in vehicle.suspensions() if s.lower in wheels}
    if attached != wheels:
        return False
    return all(s.stiffness[2] > 0.0 for s in vehicle.suspensions() if s.lower in wheels)


def _notch_spring_offsets(
    vehicle: VehicleType,
    system: Any,
    depths: dict[str, np.ndarray],
    grid: np.ndarray | None,
    *,
    step: float,
    steps: int,
) -> list[tuple[int, str, np.ndarray]]:
    """The offset of each spring at a prescribed wheel (n_steps + 1, 3) [m]: the wheel's notch
    n = -depth and its rate n' as the one vertical offset -(n + (d_z / k_z) n') that gives the
    spring k_z (dp_z + n) + d_z (dv_z + n').

    n' is the rate Newmark's method gives a held node over each pulse
    (:func:`railbridge.simulation.held_rates`), from rest at the step before it through the step
    after it, and zero elsewhere. The constrained wheel has the same rate when the pulse spans
    whole steps, as the default step makes it (the rate left after a pulse is then 2e-11 of its
    peak). Otherwise the held node keeps a rate after the pulse, alternating from step to step,
    which the prescribed wheel has not. The offset is set only around the impacts."""
    visited = np.arange(steps + 1) if grid is None else np.asarray(grid)
    laws = {s.name: s for s in vehicle.suspensions()}
    inputs = []
    for wheel, attached in system.wheel_springs.items():
        notch = -depths[wheel]
        if not notch.any():
            continue
        on_grid = notch[visited]
        rate = np.zeros(on_grid.size)
        nonzero = on_grid != 0.0
        firsts = np.flatnonzero(nonzero & ~np.concatenate(([False], nonzero[:-1])))
        lasts = np.flatnonzero(nonzero & ~np.concatenate((nonzero[1:], [False])))
        for first, last in zip(firsts.tolist(), lasts.tolist(), strict=True):
            begin, stop = max(first - 1, 0), min(last + 2, on_grid.size)
            initial = 0.0 if first > 0 else (notch[1] - notch[0]) / step
            rate[begin:stop] = held_rates(on_grid[begin:stop], visited[begin:stop], step, initial)
        for spring in attached:
            law = laws[spring]
            offset = np.zeros((steps + 1, 3))
            offset[visited, 2] = -(on_grid + law.damping[2] / law.stiffness[2] * rate)
            inputs.append((system.suspension_objects[spring], "offset", offset))
    return inputs


@dataclass
class _Inputs:
    """What moves the wheels of a run in Exudyn, and what reads their forces.

    Parameters
    ----------
    functions : list
        Exudyn's symbolic functions of the undulations (kept alive while it solves).
    parameters : list of (int, str, numpy.ndarray)
        (item, parameter, its value at every fine step) set before each step.
    constraint_sensors : dict of (str, str) to int
        With constrained wheels: the force sensor of each wheel's constraint.
    spring_sensors : dict of str to tuple of int
        With prescribed wheels: the force sensors of the springs at each wheel.
    """

    functions: list[Any]
    parameters: list[tuple[int, str, np.ndarray]]
    constraint_sensors: dict[tuple[str, str], int] = field(default_factory=dict)
    spring_sensors: dict[str, tuple[int, ...]] = field(default_factory=dict)


def _wheel_model(
    vehicle: VehicleType, irregularities: Any, options: RunOptions
) -> tuple[bool, str]:
    """Whether the undulations enter as Exudyn's symbolic functions, and the wheels' model
    (``"prescribed"`` or ``"constrained"``).

    The undulations go into symbolic functions, the notches into an offset parameter, but not
    in the preloaded reading (Exudyn's static settling would evaluate the functions at a
    pseudo-time 0 ... 1 s), nor with random tracks or measured profiles, which are tables: then
    everything goes into the constraints' offset parameter."""
    preloaded = options.gravity_stiffness
    symbolic = options.rail_input == "symbolic" and not preloaded and not irregularities.tabulated
    wheels = "prescribed" if symbolic and _can_prescribe(vehicle, options) else "constrained"
    return symbolic, wheels


def _prescribed_inputs(
    mbs: Any, system: VehicleSystem, terms: dict[tuple[str, str], list[HarmonicTerm]], grid: _Grid
) -> _Inputs:
    """Prescribed wheels: the undulations in the springs' own force law, the notches in their
    offsets; the springs' forces read."""
    objects = system.suspension_objects
    functions = [
        symbolic_spring_input(mbs, objects[spring], ([], terms[(name, "y")], terms[(name, "z")]))
        for name, springs in system.wheel_springs.items()
        for spring in springs
    ]
    offsets = _notch_spring_offsets(
        system.vehicle, system, grid.depths, grid.visited, step=grid.step, steps=grid.steps
    )
    sensors = {
        name: tuple(add_object_sensor(mbs, objects[spring], "force") for spring in springs)
        for name, springs in system.wheel_springs.items()
    }
    return _Inputs(functions, offsets, spring_sensors=sensors)


def _constrained_inputs(
    mbs: Any,
    system: VehicleSystem,
    terms: dict[tuple[str, str], list[HarmonicTerm]],
    grid: _Grid,
    symbolic: bool,
) -> _Inputs:
    """Constrained wheels: the constraints' offsets (the notches alone when the undulations are
    symbolic functions, the whole profile otherwise); the constraints' forces read."""
    parameters = (
        {
            key: -grid.depths[key[0]] if key[1] == "z" else 0.0 * values
            for key, values in grid.offsets.items()
        }
        if symbolic
        else grid.offsets
    )
    constraints = system.wheel_constraints
    functions = [
        symbolic_offset(mbs, constraints[key], rail) for key, rail in terms.items() if rail
    ]
    inputs = [(constraints[key], "offset", values) for key, values in parameters.items()]
    sensors = {key: add_object_sensor(mbs, constraints[key], "force") for key in grid.offsets}
    return _Inputs(functions, inputs, constraint_sensors=sensors)


def _solve_run(
    mbs: Any, system: VehicleSystem, grid: _Grid, inputs: _Inputs, preloaded: bool, what: str
) -> None:
    """Step the run (Newmark, the fine step or the visited ones)."""
    # the linear reading: small motions about the unloaded reference, one Jacobian for the whole
    # run (no Newton iterations, so faster steps; forces agree with modified Newton to 1e-8
    # relative on the paper's n = 5 case)
    # Exudyn's dense solver: for a car's few coordinates its LU is cheaper than the sparse one's
    # (on the paper's train the contact forces are equal to 1e-6 N)
    settings = newmark_settings(
        grid.step,
        grid.steps,
        newton_tolerances=NEWTON_TOLERANCES if preloaded else None,
        sparse=False,
    )
    solve_newmark(
        mbs,
        settings,
        time_step=grid.step,
        number_of_steps=grid.steps,
        inputs=inputs.parameters,
        what=what,
        after_assemble=(lambda: settle(mbs, system)) if preloaded else None,
        grid=grid.visited,
    )


def _read_run(
    mbs: Any,
    system: VehicleSystem,
    grid: _Grid,
    inputs: _Inputs,
    body_sensors: dict[tuple[str, str], int],
    *,
    gravity: float,
    preloaded: bool,
    what: str,
) -> tuple[np.ndarray, ...]:
    """The solved run's wheel forces (static loads included), static loads and body motions,
    on every fine step: (vertical, lateral, static loads, dofs, displacement, acceleration)."""
    vehicle, step, steps, visited = system.vehicle, grid.step, grid.steps, grid.visited

    def stored(sensor: int) -> np.ndarray:
        return read_sensor(
            mbs, sensor, time_step=step, number_of_steps=steps, what=what, grid=visited
        )[1]

    vertical, lateral = _wheel_forces(
        vehicle, inputs.constraint_sensors, inputs.spring_sensors, stored
    )
    vertical, static_reference = _with_static_loads(
        vehicle, vertical, gravity=gravity, preloaded=preloaded
    )
    dofs, displacement, acceleration = _body_motions(vehicle, body_sensors, stored, preloaded)
    if visited is not None:
        parts = (vertical, lateral, displacement, acceleration)
        every = on_fine_grid(visited, np.hstack(parts), steps)
        vertical, lateral, displacement, acceleration = np.hsplit(
            every, np.cumsum([p.shape[1] for p in parts])[:-1]
        )
    return vertical, lateral, static_reference, dofs, displacement, acceleration


def _simulate(
    vehicle: VehicleType,
    irregularities: Any,
    grid: _Grid,
    options: RunOptions,
    *,
    speed: float,
    gravity: float,
) -> tuple[str, tuple[np.ndarray, ...]]:
    """Build the vehicle and its wheels' inputs in a fresh Exudyn system, step it, read it:
    (the wheels' model, :func:`_read_run`'s histories)."""
    exudyn_system = new_system()
    mbs = exudyn_system.mbs
    preloaded = options.gravity_stiffness
    symbolic, wheels = _wheel_model(vehicle, irregularities, options)
    weight = gravity if preloaded else 0.0
    system = build_vehicle(mbs, vehicle, gravity=weight, gravity_stiffness=preloaded, wheels=wheels)
    terms = {}
    if symbolic:
        position, sampling = grid.positions[0], options.sampling
        terms = _harmonic_terms(
            vehicle, irregularities, position=position, speed=speed, sampling=sampling
        )
    if wheels == "prescribed":
        inputs = _prescribed_inputs(mbs, system, terms, grid)
    else:
        inputs = _constrained_inputs(mbs, system, terms, grid, symbolic)
    body_sensors = {
        (body.name, output): add_node_sensor(mbs, system.body_nodes[body.name], output)
        for body in vehicle.bodies()
        for output in ("displacement", "acceleration")
    }
    _set_initial_state(mbs, system, irregularities, options, grid, inputs.parameters, speed=speed)
    what = f"rigid-deck run of {vehicle.name!r}"
    _solve_run(mbs, system, grid, inputs, preloaded, what)
    inputs.functions.clear()  # Exudyn held on to them while it solved
    read = _read_run(
        mbs, system, grid, inputs, body_sensors, gravity=gravity, preloaded=preloaded, what=what
    )
    return wheels, read


def run_on_rigid_deck(
    vehicle: VehicleType,
    irregularities: Any,
    *,
    speed: float,
    start: float,
    end: float,
    gravity: float = STANDARD_GRAVITY,
    options: RunOptions | None = None,
    car_number: int = 1,
) -> VehicleRun:
    """Run a vehicle over irregular rails on a rigid deck, in Exudyn (Newmark, constant step).

    Parameters
    ----------
    vehicle : VehicleType
        Any vehicle type.
    irregularities : IrregularitySet
        Rail undulations and wheel notches (:mod:`railbridge.track.irregularities`).
    speed : float
        Constant speed [m/s].
    start, end : float
        Track positions of the vehicle's centre when the recorded part begins and when the run
        ends [m], ``end > start``.
    gravity : float
        Gravitational acceleration [m/s^2].
    options : RunOptions, optional
        Sampling, reading of gravity, initial state, run-in, step (the defaults of
        :class:`RunOptions` when None).
    car_number : int
        Which car of the train this is (1-based): selects its wheels' notches.

    Returns
    -------
    VehicleRun

    Raises
    ------
    ParameterError
        A bad argument, or a notch naming a wheel the vehicle does not have.
    SimulationError
        If Exudyn's solver fails.
    """
    options, speed, start, end, gravity = _checked_run(
        options, speed, start, end, gravity, car_number
    )
    check_notch_wheels(vehicle, irregularities)
    grid = _offsets_on_grid(
        vehicle, irregularities, options, speed=speed, start=start, end=end, car_number=car_number
    )
    wheels, histories = _simulate(
        vehicle, irregularities, grid, options, speed=speed, gravity=gravity
    )
    recorded = grid.positions >= start - 1e-9 * max(1.0, abs(start))  # the run-in left out
    return _vehicle_run(
        vehicle, grid, histories, recorded, wheels, speed, gravity, options, car_number
    )


def _checked_run(
    options: RunOptions | None,
    speed: float,
    start: float,
    end: float,
    gravity: float,
    car_number: int,
) -> tuple[RunOptions, float, float, float, float]:
    """:func:`run_on_rigid_deck`'s arguments checked: (options, speed, start, end, gravity).

    Raises
    ------
    ParameterError
        Naming the argument, its value and unit.
    """
    options = RunOptions() if options is None else options
    if not isinstance(options, RunOptions):
        raise ParameterError(f"options must be a RunOptions, got {type(options).__name__}")
    speed = number("speed", speed, "m/s", "positive")
    start, end = number("start", start, "m"), number("end", end, "m")
    if not end > start:
        raise ParameterError(f"end must be > start = {start} [m], got {end}")
    gravity = number("gravity", gravity, "m/s^2", "non_negative")
    integer("car_number", car_number, minimum=1)
    return options, speed, start, end, gravity


def _vehicle_run(
    vehicle: VehicleType,
    grid: _Grid,
    histories: tuple[np.ndarray, ...],
    keep: np.ndarray,
    wheels: str,
    speed: float,
    gravity: float,
    options: RunOptions,
    car_number: int,
) -> VehicleRun:
    """The run's histories (:func:`_read_run`'s) on its recorded steps ``keep``."""
    vertical, lateral, static_reference, dofs, displacement, acceleration = histories
    return VehicleRun(
        vehicle=vehicle,
        speed=speed,
        gravity=gravity,
        options=options,
        car_number=car_number,
        time_step=grid.step,
        time=grid.times[keep] - grid.times[keep][0],
        position=grid.positions[keep],
        wheel_names=tuple(w.name for w in vehicle.wheels()),
        vertical_force=vertical[keep],
        lateral_force=lateral[keep],
        dofs=dofs,
        displacement=displacement[keep],
        acceleration=acceleration[keep],
        static_vertical_force=static_reference,
        metadata=_run_metadata(grid, wheels),
    )


def _run_metadata(grid: _Grid, wheels: str) -> dict[str, Any]:
    """A run's provenance: its steps, stepping, wheels' model, Exudyn's version."""
    return {
        "steps": grid.steps if grid.visited is None else len(grid.visited) - 1,
        "stepping": "fixed" if grid.visited is None else "variable",
        "wheels": wheels,
        "exudyn": exu.__version__,
    }
