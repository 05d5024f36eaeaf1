"""The bridge under moving loads in Exudyn: a linear time integration of the FE deck.

:func:`solve_passage` builds the deck on its free DOFs with
:func:`railbridge.bridge.exudyn_model.build_free_bridge`: the bearings' DOFs are held at zero by
elimination, so there are no constraint equations. It starts from the static deflection under the
self weight and the first row of loads. It steps with the shared Newmark sequence of
:mod:`railbridge.simulation`: average acceleration, one factorisation, one sparse solve per step,
the exact Newmark step of the linear system. A pre-step function sets the object's
``forceVector`` to self weight plus the loads of the step. The bearings' reactions follow from
the equations of motion at the held DOFs (:meth:`railbridge.bridge.sections.Readings.reactions`).

The result, :class:`BridgeResponse`, holds named numpy arrays only; it answers the common API of
the responses (:class:`railbridge.bridge.response.BeamResponse`).
"""

from __future__ import annotations

import time as wall_clock
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Literal

import exudyn as exu
import numpy as np
import scipy.sparse.linalg

from ..arguments import choice, finite_array, integer, number
from ..errors import ParameterError
from ..loads.moving_loads import LOAD_SCHEMES, ElementLoads, LoadScheme, MovingLoads
from ..simulation import (
    NEWMARK_BETA,
    NEWMARK_GAMMA,
    NewmarkRates,
    add_node_sensor,
    new_system,
    newmark_settings,
    read_sensor,
    solve_newmark,
)
from .beam import BeamModel
from .damping import RayleighDamping
from .exudyn_model import build_free_bridge
from .response import BeamReadout
from .sections import Readings, read

__all__ = [
    "RESPONSE_OUTPUTS",
    "BridgeResponse",
    "Integrator",
    "check_load_grid",
    "solve_passage",
]

Integrator = Literal["newmark"]
"""Time integrators of :func:`solve_passage`: ``"newmark"`` (average acceleration)."""

_INTEGRATORS: tuple[str, ...] = ("newmark",)

TIME_GRID_TOLERANCE = 1e-9
"""Relative tolerance [-] on the spacing of a MovingLoads time grid against ``time_step``:
round-off of a uniform grid, far below one step."""

RESPONSE_OUTPUTS = ("displacement", "velocity", "acceleration")
"""The deck's histories a passage returns."""


@dataclass(frozen=True)
class BridgeResponse(BeamReadout):
    """Time histories of the deck during a passage (a :class:`~.response.BeamResponse`).

    Parameters
    ----------
    time : numpy.ndarray
        (n_out,) output times [s]: the start, every ``output_every``-th step, the last step.
    displacement : numpy.ndarray
        (n_out, n_dofs) global displacements, total (self weight included when it was applied)
        [m, rad], DOF order of the model (6 per node: ux uy uz rx ry rz).
    reactions : dict of str to numpy.ndarray
        (n_out,) force of each bearing on the deck, keyed ``"start uz"``, ``"end uy"``, ...
        (``model.constrained_names``), positive in the DOF's positive direction (upward for
        gravity) [N, N m].
    model : BeamModel
        The beam that was solved.
    time_step : float
        Integration step [s].
    damping : RayleighDamping or (alpha, beta) or None
        The damping it was solved with.
    gravity : float
        g of the self weight it includes [m/s^2].
    element_loads : ElementLoads or None
        The moving loads as element vectors, at the output times (None for a nodal load
        history).
    metadata : dict
        Exudyn version, integrator and solver settings, scheme, damping, gravity, output
        period, wall time.
    rates : NewmarkRates or (numpy.ndarray, numpy.ndarray)
        Where the velocities and accelerations come from. With every step stored, the Newmark
        relations on the displacements (:class:`railbridge.simulation.NewmarkRates`); the full
        fields are built only when :attr:`velocity` or :attr:`acceleration` is read, and
        :meth:`read` takes each reading's rates from its own displacement part. With
        ``output_every`` > 1, the (n_out, n_dofs) fields Exudyn stored.
    """

    time: np.ndarray
    displacement: np.ndarray
    reactions: dict[str, np.ndarray]
    model: BeamModel
    time_step: float
    damping: RayleighDamping | tuple[float, float] | None = None
    gravity: float = 0.0
    element_loads: ElementLoads | None = None
    metadata: dict[str, Any] = field(default_factory=dict)
    rates: NewmarkRates | tuple[np.ndarray, np.ndarray] | None = None

    @cached_property
    def _fields(self) -> tuple[np.ndarray, np.ndarray]:
        if isinstance(self.rates, NewmarkRates):
            fields = self.rates.of(self.displacement)
            for values in fields:
                values.setflags(write=False)
            return fields
        if self.rates is None:
            raise ParameterError("this response holds no velocities or accelerations")
        return self.rates

    @property
    def velocity(self) -> np.ndarray:
        """(n_out, n_dofs) [m/s, rad/s] (built on first use when derived)."""
        return self._fields[0]

    @property
    def acceleration(self) -> np.ndarray:
        """(n_out, n_dofs) [m/s^2, rad/s^2] (built on first use when derived)."""
        return self._fields[1]

    def read(self, readings: Readings) -> np.ndarray:
        """The readings (section forces, displacements, reactions, ...) at the output times,
        (n_out, n_readings) (:mod:`railbridge.bridge.sections`)."""
        return _read(
            self.displacement, self.rates, readings, self.damping, self.gravity, self.element_loads
        )

    def history(self, node: int, name: str, quantity: str = "displacement") -> np.ndarray:
        """History of DOF ``name`` at 1-based ``node`` [m, rad (per s, per s^2)].

        ``quantity`` is ``"displacement"``, ``"velocity"`` or ``"acceleration"``.
        """
        choice("quantity", quantity, RESPONSE_OUTPUTS)
        dof = self.model.dof(node, name)
        if quantity != "displacement" and isinstance(self.rates, NewmarkRates):
            which = RESPONSE_OUTPUTS.index(quantity) - 1
            row = np.zeros((1, self.model.number_of_dofs))
            row[0, dof] = 1.0
            return self.rates.of_reading(self.displacement, row, which)[:, 0]
        return getattr(self, quantity)[:, dof]


def _read(
    displacement: np.ndarray,
    rates: NewmarkRates | tuple[np.ndarray, np.ndarray] | None,
    readings: Readings,
    damping: RayleighDamping | tuple[float, float] | None,
    gravity: float,
    element_loads: ElementLoads | None,
) -> np.ndarray:
    """Readings of a displacement history and its rates (derived or stored)."""
    common = {"damping": damping, "gravity": gravity, "element_loads": element_loads}
    if isinstance(rates, NewmarkRates):
        return read(readings, displacement, rates=rates, **common)
    velocity, acceleration = rates if rates is not None else (None, None)
    return read(readings, displacement, velocity=velocity, acceleration=acceleration, **common)


def check_load_grid(moving: MovingLoads, time_step: float) -> None:
    """A passage's loads must sit on a uniform time grid of step ``time_step``."""
    spacing = np.diff(moving.time)
    if moving.number_of_times < 2 or not np.allclose(
        spacing, time_step, rtol=TIME_GRID_TOLERANCE, atol=0.0
    ):
        raise ParameterError(
            f"loads.time must be a uniform grid of step time_step = {time_step!r} [s] with "
            "at least 2 points"
        )


class _DenseLoads:
    """Load row of each step from a dense (n_t, n_dofs) history."""

    def __init__(self, history: np.ndarray) -> None:
        self.history = history

    def row(self, index: int) -> np.ndarray:
        return self.history[index]

    def columns(self, dofs: np.ndarray) -> np.ndarray:
        """(n_t, len(dofs)) the loads on the given global DOFs [N, N m]."""
        return self.history[:, dofs]


class _ElementLoads:
    """Load row of each step from the loads' sparse nodal history (12 entries a load on the
    span, :attr:`ElementLoads.nodal`): no dense (steps x loads x 12) arrays."""

    def __init__(self, loads: ElementLoads) -> None:
        self.loads = loads
        nodal = loads.nodal
        self.pointers, self.indices, self.values = nodal.indptr, nodal.indices, nodal.data
        self.size = loads.model.number_of_dofs

    def row(self, index: int) -> np.ndarray:
        row = np.zeros(self.size)
        start, end = self.pointers[index], self.pointers[index + 1]
        row[self.indices[start:end]] = self.values[start:end]
        return row


class _FreeRows:
    """The force vector on the free DOFs of each step: the base force plus the step's loads.

    From element loads, each step's nonzero entries are mapped to the free DOFs once, those on
    held DOFs dropped. A step then costs a copy of the base and one indexed addition, cheaper
    than building the full row and taking its free part; the numbers are the same, since a step's
    entries are on distinct DOFs."""

    def __init__(self, source: _DenseLoads | _ElementLoads, base: np.ndarray, free: np.ndarray):
        self.source, self.base, self.free = source, base[free], free
        self.mapped: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        if isinstance(source, _ElementLoads):
            position = np.full(source.size, -1)
            position[free] = np.arange(free.size)
            where = position[source.indices]
            kept = where >= 0
            pointers = np.concatenate(([0], np.cumsum(kept)))[source.pointers]
            self.mapped = (pointers, where[kept], source.values[kept])

    def __getitem__(self, index: int) -> np.ndarray:
        if self.mapped is None:
            return self.base + self.source.row(index)[self.free]
        pointers, where, values = self.mapped
        start, end = pointers[index], pointers[index + 1]
        row = self.base.copy()
        row[where[start:end]] += values[start:end]
        return row


def solver_metadata(
    *,
    number_of_steps: int,
    damping: RayleighDamping | tuple[float, float] | None,
    gravity: float,
    wall_time: float,
    **settings: Any,
) -> dict[str, Any]:
    """A passage's provenance: Exudyn's version, the integrator, the solver's settings."""
    return {
        "exudyn_version": exu.__version__,
        "integrator": "Newmark average acceleration (Exudyn generalized-alpha, useNewmark)",
        "newmark_beta": NEWMARK_BETA,
        "newmark_gamma": NEWMARK_GAMMA,
        "newton": "inactive: linear system, one factorisation, one solve per step",
        "number_of_steps": number_of_steps,
        "damping": None if damping is None else tuple(float(value) for value in damping),
        "gravity": float(gravity),
        **settings,
        "wall_time_s": wall_time,
    }


def _load_source(
    model: BeamModel,
    loads: np.ndarray | MovingLoads,
    time_step: float,
    scheme: LoadScheme,
    start_time: float,
) -> tuple[_DenseLoads | _ElementLoads, int, float]:
    """The load row of each step, the number of rows and the time of the first."""
    if isinstance(loads, MovingLoads):
        check_load_grid(loads, time_step)
        source = _ElementLoads(ElementLoads.of(model, loads, scheme))
        return source, loads.number_of_times, float(loads.time[0])
    history = finite_array("loads", loads, "N, N m")
    size = model.number_of_dofs
    if history.ndim != 2 or history.shape[1] != size or history.shape[0] < 2:
        raise ParameterError(
            f"loads must have shape (n_t >= 2, {size}) [N, N m], got {history.shape}"
        )
    return _DenseLoads(history), history.shape[0], float(start_time)


def _integrate(
    model: BeamModel,
    source: _DenseLoads | _ElementLoads,
    base: np.ndarray,
    time_step: float,
    number_of_steps: int,
    damping: RayleighDamping | tuple[float, float] | None,
    output_every: int,
    start_from_self_weight: bool,
) -> tuple[np.ndarray, np.ndarray, NewmarkRates | tuple[np.ndarray, np.ndarray]]:
    """The Exudyn solve of the free DOFs: the output steps, the full displacement history (zero
    at the held DOFs) and its rates (derived, or stored when not every step is). The system
    and its stored sensor data are freed on return."""
    exudyn_system = new_system()
    mbs = exudyn_system.mbs
    # with every step stored, the displacements alone: the velocities and accelerations follow
    # from Newmark's relations (simulation.newmark_rates), what Exudyn stores to round-off, and
    # Exudyn then keeps one (steps x DOFs) table instead of three
    derived = output_every == 1
    outputs = RESPONSE_OUTPUTS[:1] if derived else RESPONSE_OUTPUTS
    bridge, sensors = _free_bridge(
        mbs, model, source, base, damping, outputs, start_from_self_weight
    )
    what = "Exudyn dynamic solve of the bridge"
    # Exudyn runs from 0 (its start time may not be negative); times are shifted afterwards
    solve_newmark(
        mbs,
        newmark_settings(time_step, number_of_steps, output_every=output_every),
        time_step=time_step,
        number_of_steps=number_of_steps,
        inputs=[(bridge.object_number, "forceVector", _FreeRows(source, base, model.free_dofs))],
        what=what,
    )
    stored = {}
    for output, sensor in sensors.items():
        step_numbers, stored[output] = read_sensor(
            mbs,
            sensor,
            time_step=time_step,
            number_of_steps=number_of_steps,
            output_every=output_every,
            what=what,
        )
    # free Exudyn's copy of the sensors before the full fields
    del mbs
    exudyn_system.container.Reset()
    histories = _on_every_dof(model, stored)
    if not derived:
        return step_numbers, histories[0], (histories[1], histories[2])
    return step_numbers, histories[0], _derived_rates(model, source, base, histories[0], time_step)


def _free_bridge(
    mbs: Any,
    model: BeamModel,
    source: _DenseLoads | _ElementLoads,
    base: np.ndarray,
    damping: RayleighDamping | tuple[float, float] | None,
    outputs: tuple[str, ...],
    start_from_self_weight: bool,
) -> tuple[Any, dict[str, int]]:
    """The deck on its free DOFs under the first step's loads (at rest in their static
    deflection when ``start_from_self_weight``), a sensor for each of ``outputs``."""
    free = model.free_dofs
    first_row = source.row(0)
    bridge = build_free_bridge(mbs, model, damping, force_vector=(base + first_row)[free])
    if start_from_self_weight:  # at rest in the static deflection of the first step's loads
        initial = model.static_solution(base + first_row)[free]
        mbs.SetNodeParameter(bridge.node_number, "initialCoordinates", initial.tolist())
    sensors = {output: add_node_sensor(mbs, bridge.node_number, output) for output in outputs}
    return bridge, sensors


def _on_every_dof(model: BeamModel, stored: dict[str, np.ndarray]) -> list[np.ndarray]:
    """Each stored (n_out, free DOFs) history as a read-only (n_out, n_dofs) one, zero at the
    held DOFs, in the order stored; each stored table freed once copied."""
    free = model.free_dofs
    histories = []
    for output in list(stored):
        values = stored.pop(output)
        full = np.zeros((values.shape[0], model.number_of_dofs))
        full[:, free] = values
        del values
        full.setflags(write=False)
        histories.append(full)
    return histories


def _derived_rates(
    model: BeamModel,
    source: _DenseLoads | _ElementLoads,
    base: np.ndarray,
    displacement: np.ndarray,
    time_step: float,
) -> NewmarkRates:
    """The velocities and accelerations of every stored step from Newmark's relations, from
    rest and Exudyn's initial accelerations M a_0 = f_0 - K u_0 (zero at the held DOFs, as
    their displacements)."""
    free = model.free_dofs
    mass = model.mass_matrix[free][:, free]
    stiffness = model.stiffness_matrix[free][:, free]
    initial = np.zeros(model.number_of_dofs)
    force = (base + source.row(0))[free] - stiffness @ displacement[0, free]
    initial[free] = scipy.sparse.linalg.spsolve(mass.tocsc(), force)
    return NewmarkRates(time_step, np.zeros(model.number_of_dofs), initial)


def solve_passage(
    model: BeamModel,
    loads: np.ndarray | MovingLoads,
    time_step: float,
    *,
    scheme: LoadScheme = "consistent",
    damping: RayleighDamping | tuple[float, float] | None = None,
    gravity: float = 0.0,
    output_every: int = 1,
    start_from_self_weight: bool = True,
    start_time: float = 0.0,
    integrator: Integrator = "newmark",
) -> BridgeResponse:
    """Time history of the deck under moving loads (Exudyn, Newmark average acceleration).

    Parameters
    ----------
    model : BeamModel
        The assembled beam.
    loads : numpy.ndarray or MovingLoads
        The nodal loads, (n_t, n_dofs) [N, N m], row i at ``start_time + i time_step``
        (:func:`railbridge.loads.moving_loads.nodal_loads`); or the moving loads, on a uniform
        time grid of step ``time_step``, which gives the start time. n_t - 1 steps are made.
    time_step : float
        Integration step [s].
    scheme : {"consistent", "node"}
        Load transfer scheme of moving loads.
    damping : RayleighDamping or (alpha, beta), optional
        Rayleigh coefficients (alpha [1/s], beta [s]), C = alpha M + beta K; None: undamped.
    gravity : float
        Gravitational acceleration for the self weight [m/s^2]; 0 for none.
    output_every : int
        Record every ``output_every``-th step, the initial state and the last step [-].
    start_from_self_weight : bool
        Start at rest in the static deflection under the self weight plus the first row of
        loads (zero when the loads enter from off the span); otherwise at rest undeformed.
    start_time : float
        Time of the first row of nodal loads [s].
    integrator : {"newmark"}
        Newmark average acceleration (beta 1/4, gamma 1/2).

    Returns
    -------
    BridgeResponse
        Every DOF's displacement (and rates) and the bearings' reactions at the output times.

    Raises
    ------
    ParameterError
        A bad argument, named with its value and unit.
    SimulationError
        If Exudyn's solver fails or returns non-finite values.
    """
    time_step, start_time = _checked_passage(
        model, time_step, scheme, integrator, output_every, start_time
    )
    source, number_of_times, start_time = _load_source(model, loads, time_step, scheme, start_time)
    base = model.self_weight_vector(gravity) if gravity > 0 else np.zeros(model.number_of_dofs)
    steps, started = number_of_times - 1, wall_clock.perf_counter()
    solved = _integrate(
        model, source, base, time_step, steps, damping, output_every, start_from_self_weight
    )
    metadata = solver_metadata(
        number_of_steps=steps,
        damping=damping,
        gravity=gravity,
        wall_time=wall_clock.perf_counter() - started,
        linear_solver="EigenSparse",
        output_every=int(output_every),
        scheme=scheme if isinstance(loads, MovingLoads) else "nodal load history",
        start_from_self_weight=bool(start_from_self_weight),
    )
    steps_at = (start_time, time_step)
    return _bridge_response(model, source, solved, steps_at, damping, gravity, metadata)


def _checked_passage(
    model: BeamModel,
    time_step: float,
    scheme: str,
    integrator: str,
    output_every: int,
    start_time: float,
) -> tuple[float, float]:
    """:func:`solve_passage`'s arguments checked: (the time step, the start time) [s].

    Raises
    ------
    ParameterError
        Naming the argument, its value and unit.
    """
    if not isinstance(model, BeamModel):
        raise ParameterError(f"model must be a BeamModel, got {type(model).__name__}")
    time_step = number("time_step", time_step, "s", "positive")
    choice("scheme", scheme, LOAD_SCHEMES)
    choice("integrator", integrator, _INTEGRATORS)
    integer("output_every", output_every, minimum=1)
    return time_step, number("start_time", start_time, "s")


def _bridge_response(
    model: BeamModel,
    source: _DenseLoads | _ElementLoads,
    solved: tuple[np.ndarray, np.ndarray, NewmarkRates | tuple[np.ndarray, np.ndarray]],
    steps_at: tuple[float, float],
    damping: RayleighDamping | tuple[float, float] | None,
    gravity: float,
    metadata: dict[str, Any],
) -> BridgeResponse:
    """The passage :func:`_integrate` ``solved`` (its output steps, displacements and rates),
    on steps of ``steps_at`` = (the start time, the step) [s], with its loads at the output
    steps and its bearings' reactions (the equations of motion at the held DOFs, less a nodal
    load history's loads there)."""
    step_numbers, displacement, rates = solved
    start_time, time_step = steps_at
    element_loads = (
        source.loads.at_steps(step_numbers) if isinstance(source, _ElementLoads) else None
    )
    values = _read(displacement, rates, Readings.reactions(model), damping, gravity, element_loads)
    if element_loads is None:  # a nodal load history: its loads at the held DOFs
        values -= source.columns(model.constrained_dofs)[step_numbers]
    reactions = {}
    for index, name in enumerate(model.constrained_names):
        reactions[name] = np.array(values[:, index])
        reactions[name].setflags(write=False)
    times = start_time + time_step * step_numbers
    times.setflags(write=False)
    return BridgeResponse(
        time=times,
        displacement=displacement,
        reactions=reactions,
        model=model,
        time_step=time_step,
        damping=damping,
        gravity=float(gravity),
        element_loads=element_loads,
        metadata=metadata,
        rates=rates,
    )
