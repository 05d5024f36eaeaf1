"""The bridge passage on a modal model of the deck, in Exudyn (the fast reading beside the FE one).

The deck's lowest modes (mass-normalised shapes Phi, circular frequencies omega, from
:func:`railbridge.bridge.modes.beam_modes`) become one ``NodeGenericODE2`` with
``ObjectGenericODE2``: M = I, K = diag(omega^2), D = alpha I + beta diag(omega^2), the Rayleigh
damping exactly. It is stepped by the shared Newmark sequence of :mod:`railbridge.simulation`,
the modal loads Phi^T f(t) set each step. The displacements are

    u(t) = u_self weight + Phi q(t) + R f(t),    R = K^-1 - Phi Omega^-2 Phi^T,

R f being the static correction of the truncated modes (the mode-acceleration method, e.g.
Clough and Penzien, Dynamics of Structures, 1993, section 13-3; on by default), so that section
forces and reactions converge with few modes. The self weight's deflection is static (the deck
starts at rest under it). Velocities and accelerations are those of the modes kept.

Nothing is built per DOF and step: the modal loads and the static correction come from the loads'
element vectors in blocks (:meth:`railbridge.loads.moving_loads.ElementLoads.products`), and every
result is a linear reading of (q, q', q'', f) (:meth:`ModalResponse.read`). What depends only on
the beam and the cutoff (the modes, R, the self weight's deflection) is computed once per beam
(:func:`modal_basis`).

Two integrators of the modal equations, the same Newmark scheme (average acceleration): Exudyn's
(``integrator="exudyn"``, the system above) and its exact recurrence in numpy
(``integrator="recurrence"``, the default). With a constant step each decoupled modal equation
q'' + c q' + omega^2 q = f under Newmark is a linear time-invariant recurrence of second order
from f to q, its coefficients from Newmark's update (:func:`newmark_filter`). It is run by
:func:`railbridge.signals.recursive_filter_rows` (LAPACK's banded triangular solve, all modes in
one), with no per-step cost in Python or Exudyn. The two agree to round-off
(tests/test_modal_recurrence.py). Exudyn's system stays the one the coupled vehicle-bridge models
build on.
"""

from __future__ import annotations

import dataclasses
import functools
import time as wall_clock
from dataclasses import dataclass, field
from typing import Any

import exudyn as exu
import numpy as np
import scipy.linalg
from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2

from ..arguments import choice, number
from ..errors import ParameterError
from ..loads.moving_loads import ElementLoads, LoadScheme, MovingLoads
from ..signals import recursive_filter_rows
from ..simulation import (
    add_node_sensor,
    new_system,
    newmark_rates,
    newmark_settings,
    read_sensor,
    solve_newmark,
)
from .beam import BeamModel
from .damping import RayleighDamping
from .modes import MODAL_CUTOFF_FREQUENCY, MODAL_INTEGRATORS, BeamModes, beam_modes_below
from .passage import RESPONSE_OUTPUTS, check_load_grid, solver_metadata
from .response import BeamReadout
from .sections import Readings

__all__ = [
    "DEFAULT_CUTOFF_FREQUENCY",
    "ModalBasis",
    "ModalResponse",
    "exudyn_newmark",
    "kept_modes",
    "modal_basis",
    "newmark_filter",
    "newmark_recurrence",
    "solve_modal_passage",
]

DEFAULT_CUTOFF_FREQUENCY = MODAL_CUTOFF_FREQUENCY
"""Modes up to this frequency are kept by default [Hz] (see
:data:`railbridge.bridge.modes.MODAL_CUTOFF_FREQUENCY`)."""

CACHED_BASES = 16
"""How many (beam, cutoff) modal bases a process keeps."""


def kept_modes(model: BeamModel, cutoff_frequency: float) -> BeamModes:
    """The beam's modes up to ``cutoff_frequency`` [Hz] (computed once per beam and cutoff:
    :func:`railbridge.bridge.modes.beam_modes_below`).

    Raises
    ------
    ParameterError
        If the cutoff keeps no mode.
    """
    return beam_modes_below(model, cutoff_frequency)


@dataclass(frozen=True, eq=False)
class ModalBasis:
    """What a modal passage needs of a beam, computed once per beam and cutoff.

    Parameters
    ----------
    model : BeamModel
    modes : BeamModes
        The kept modes.
    flexibility : numpy.ndarray
        (n_dofs, n_dofs) K^-1 on the free DOFs (zeros at the held ones) [m/N, ...].
    residual_flexibility : numpy.ndarray
        (n_dofs, n_dofs) R = K^-1 - Phi Omega^-2 Phi^T: the static response of the modes left out.
    """

    model: BeamModel
    modes: BeamModes
    flexibility: np.ndarray
    residual_flexibility: np.ndarray

    @property
    def omega(self) -> np.ndarray:
        """Circular frequencies of the kept modes [rad/s]."""
        return 2.0 * np.pi * self.modes.frequencies


@functools.lru_cache(maxsize=CACHED_BASES)
def modal_basis(
    model: BeamModel, cutoff_frequency: float, families: tuple[str, ...] | None = None
) -> ModalBasis:
    """The modes up to the cutoff (of the given families only, when given), the flexibility
    and the residual flexibility of a beam (the static response of every mode left out)."""
    modes = kept_modes(model, cutoff_frequency)
    if families is not None:
        keep = np.array([name.rsplit(" ", 1)[0] in families for name in modes.names])
        if not np.any(keep):
            raise ParameterError(f"no mode of the families {families} below the cutoff")
        modes = BeamModes(
            frequencies=modes.frequencies[keep],
            shapes=modes.shapes[:, keep],
            names=tuple(n for n, k in zip(modes.names, keep, strict=True) if k),
        )
    free = model.free_dofs
    stiffness = model.stiffness_matrix[free][:, free].toarray()
    inverse = scipy.linalg.cho_solve(scipy.linalg.cho_factor(stiffness), np.eye(free.size))
    flexibility = np.zeros((model.number_of_dofs, model.number_of_dofs))
    flexibility[np.ix_(free, free)] = 0.5 * (inverse + inverse.T)
    omega = 2.0 * np.pi * modes.frequencies
    residual = flexibility - (modes.shapes / omega**2) @ modes.shapes.T
    for array in (flexibility, residual):
        array.setflags(write=False)
    return ModalBasis(model, modes, flexibility, residual)


@dataclass(frozen=True)
class ModalResponse(BeamReadout):
    """The deck's response on its modes: modal coordinates, and the readings of any result.

    A :class:`~.response.BeamResponse`.

    Parameters
    ----------
    time : numpy.ndarray
        (n_t,) [s].
    coordinates, velocities, accelerations : numpy.ndarray
        (n_t, n_modes) q, q', q'' of the kept modes.
    basis : ModalBasis
    element_loads : ElementLoads
        The moving loads as element vectors.
    damping : RayleighDamping or (alpha, beta) or None
    gravity : float
        g of the self weight [m/s^2].
    static_correction : bool
        Whether R f enters the displacements.
    time_step : float
        [s].
    metadata : dict
    """

    time: np.ndarray
    coordinates: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    basis: ModalBasis
    element_loads: ElementLoads
    damping: RayleighDamping | tuple[float, float] | None
    gravity: float
    static_correction: bool
    time_step: float
    metadata: dict[str, Any] = field(default_factory=dict)

    @functools.cached_property
    def reactions(self) -> dict[str, np.ndarray]:
        """(n_t,) the force of each bearing on the deck, by name [N, N m] (read on first use)."""
        values = self.read(Readings.reactions(self.model))
        return {name: values[:, i] for i, name in enumerate(self.model.constrained_names)}

    @property
    def model(self) -> BeamModel:
        """The beam."""
        return self.basis.model

    @functools.cached_property
    def _self_weight(self) -> np.ndarray:
        return self.basis.flexibility @ self.model.self_weight_vector(self.gravity)

    def read(self, readings: Readings) -> np.ndarray:
        """The readings (section forces, displacements, reactions, ...) at every step,
        (n_t, n_readings), from the modal coordinates and the static correction."""
        stiffness, viscous, inertia, constant = readings.matrices(self.damping, self.gravity)
        shapes = self.basis.modes.shapes
        values = stiffness @ self._self_weight + constant
        values = values + self.coordinates @ (stiffness @ shapes).T
        # (displacement readings have no rate terms: their products are skipped)
        if self.damping is not None and np.any(viscous):
            values += self.velocities @ (viscous @ shapes).T
        if np.any(inertia):
            values += self.accelerations @ (inertia @ shapes).T
        if self.static_correction:
            values += self.element_loads.products(stiffness @ self.basis.residual_flexibility)
        return readings.load_terms(self.element_loads, out=values)

    def history(self, node: int, name: str, quantity: str = "displacement") -> np.ndarray:
        """History of DOF ``name`` at 1-based ``node`` [m, rad (per s, per s^2)], as
        :meth:`railbridge.bridge.passage.BridgeResponse.history`: the displacement with the
        self weight's and the static correction, the rates of the kept modes.

        ``quantity`` is ``"displacement"``, ``"velocity"`` or ``"acceleration"``.
        """
        choice("quantity", quantity, RESPONSE_OUTPUTS)
        dof = self.model.dof(node, name)
        shape = self.basis.modes.shapes[dof]
        if quantity == "velocity":
            return self.velocities @ shape
        if quantity == "acceleration":
            return self.accelerations @ shape
        values = self._self_weight[dof] + self.coordinates @ shape
        if self.static_correction:
            row = self.basis.residual_flexibility[dof : dof + 1]
            values = values + self.element_loads.products(row)[:, 0]
        return values

    def _field(self, kind: str) -> np.ndarray:
        shapes = self.basis.modes.shapes
        if kind == "velocity":
            return self.velocities @ shapes.T
        if kind == "acceleration":
            return self.accelerations @ shapes.T
        field = self._self_weight + self.coordinates @ shapes.T
        if self.static_correction:
            field += self.element_loads.products(self.basis.residual_flexibility)
        return field

    @property
    def displacement(self) -> np.ndarray:
        """(n_t, n_dofs) the full displacement field, rebuilt (memory: n_t x n_dofs) [m, rad]."""
        return self._field("displacement")

    @property
    def velocity(self) -> np.ndarray:
        """(n_t, n_dofs) the full velocity field of the kept modes, rebuilt [m/s, rad/s]."""
        return self._field("velocity")

    @property
    def acceleration(self) -> np.ndarray:
        """(n_t, n_dofs) the full acceleration field of the kept modes, rebuilt [m/s^2]."""
        return self._field("acceleration")


def _modal_system(
    mbs: exu.MainSystem, omega: np.ndarray, damping: np.ndarray, initial: np.ndarray
) -> tuple[int, int]:
    """The modal coordinates as one ``NodeGenericODE2`` and ``ObjectGenericODE2`` with M = I,
    K = diag(omega^2), D = diag(damping); returns (node, object)."""
    count = omega.size
    node = mbs.AddNode(
        NodeGenericODE2(
            numberOfODE2Coordinates=count,
            referenceCoordinates=[0.0] * count,
            initialCoordinates=initial.tolist(),
            initialCoordinates_t=[0.0] * count,
        )
    )
    matrices = []
    index = np.arange(count)
    for diagonal in (np.ones(count), omega**2, damping):
        # diagonal and sparse: Exudyn's sparse products and solver then cost O(modes) a step
        # (faster than dense matrices, the same numbers to 3e-15)
        container = exu.MatrixContainer()
        container.SetWithSparseMatrix(
            np.column_stack([index, index, diagonal]),
            numberOfRows=count,
            numberOfColumns=count,
            useDenseMatrix=False,
        )
        matrices.append(container)
    body = mbs.AddObject(
        ObjectGenericODE2(
            nodeNumbers=[node],
            massMatrix=matrices[0],
            stiffnessMatrix=matrices[1],
            dampingMatrix=matrices[2],
        )
    )
    return node, body


def exudyn_newmark(
    modal_loads: np.ndarray, omega: np.ndarray, damping: np.ndarray, time_step: float
) -> list[np.ndarray]:
    """q, q', q'' of the modal equations under the modal loads, by Exudyn's Newmark; the system
    and its sensors are freed on return."""
    exudyn_system = new_system()
    mbs = exudyn_system.mbs
    node, body = _modal_system(mbs, omega, damping, modal_loads[0] / omega**2)
    mbs.SetObjectParameter(body, "forceVector", modal_loads[0].tolist())
    # the modal displacements alone; velocities and accelerations from Newmark's relations
    # (simulation.newmark_rates: Exudyn's own to round-off), a third of the sensor work
    sensor = add_node_sensor(mbs, node, "displacement")
    number_of_steps = modal_loads.shape[0] - 1
    what = "Exudyn modal solve of the bridge"
    solve_newmark(
        mbs,
        newmark_settings(time_step, number_of_steps),
        time_step=time_step,
        number_of_steps=number_of_steps,
        inputs=[(body, "forceVector", modal_loads)],
        what=what,
    )
    q = np.array(
        read_sensor(mbs, sensor, time_step=time_step, number_of_steps=number_of_steps, what=what)[1]
    )
    # at rest at t = 0: v_0 = 0 and Exudyn's initial accelerations a_0 = f_0 - omega^2 q_0
    q_t, q_tt = newmark_rates(q, time_step, np.zeros(omega.size), modal_loads[0] - omega**2 * q[0])
    return [q, q_t, q_tt]


def newmark_filter(
    omega: np.ndarray, damping: np.ndarray, time_step: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The recurrences from the modal load f to the modal coordinate q and to its velocity v
    under Newmark's average acceleration, one per mode:
    q_n = sum_i b_i f_(n-i) - a_1 q_(n-1) - a_2 q_(n-2), and the same for v with its own b.

    With a_n = f_n - c v_n - k q_n (the equation of motion at each step) Newmark's update is
    x_(n+1) = A x_n + B0 f_n + B1 f_(n+1) on x = (q, v). With y = x - B1 f it is the state
    space y_(n+1) = A y_n + (A B1 + B0) f_n, x_n = y_n + B1 f_n. Its transfer functions have
    the denominator det(z I - A) and the numerators
    e_i^T adj(z I - A) (A B1 + B0) + B1_i det(z I - A).

    Parameters
    ----------
    omega, damping : numpy.ndarray
        (n_modes,) omega [rad/s] and c = alpha + beta omega^2 [1/s] of each mode.
    time_step : float
        h [s].

    Returns
    -------
    (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        The numerators of q and of v and the denominator, (n_modes, 3) each, a[:, 0] = 1.
    """
    h = time_step
    k = np.asarray(omega, dtype=float) ** 2
    c = np.asarray(damping, dtype=float)
    one = np.ones_like(k)
    effective = 1.0 + c * h / 2.0 + k * h**2 / 4.0
    # predictor (q*, v*) from (q_n, v_n, f_n), then the corrector with f_(n+1)
    predictor = np.array(
        [[1.0 - k * h**2 / 4.0, h - c * h**2 / 4.0], [-k * h / 2.0, 1.0 - c * h / 2.0]]
    )
    load_now = np.array([h**2 / 4.0 * one, h / 2.0 * one])
    corrector = np.array(
        [
            [1.0 - k * h**2 / (4.0 * effective), -c * h**2 / (4.0 * effective)],
            [-k * h / (2.0 * effective), 1.0 - c * h / (2.0 * effective)],
        ]
    )
    load_next = np.array([h**2 / (4.0 * effective), h / (2.0 * effective)])
    a = np.einsum("ijm,jkm->ikm", corrector, predictor)
    b = np.einsum("ijm,jm->im", a, load_next) + np.einsum("ijm,jm->im", corrector, load_now)
    denominator = np.column_stack(
        [one, -(a[0, 0] + a[1, 1]), a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]]
    )
    zero = 0.0 * one
    # adj(z I - A) = [[z - A11, A01], [A10, z - A00]]
    q = load_next[0][:, None] * denominator + np.column_stack(
        [zero, b[0], -a[1, 1] * b[0] + a[0, 1] * b[1]]
    )
    v = load_next[1][:, None] * denominator + np.column_stack(
        [zero, b[1], a[1, 0] * b[0] - a[0, 0] * b[1]]
    )
    return q, v, denominator


def newmark_recurrence(
    modal_loads: np.ndarray, omega: np.ndarray, damping: np.ndarray, time_step: float
) -> list[np.ndarray]:
    """q, q', q'' of the modal equations by Newmark's recurrence, from rest in the static state
    of the first loads (as :func:`exudyn_newmark`); q'' from the equation of motion."""
    static = modal_loads[0] / omega**2
    for_q, for_v, denominator = newmark_filter(omega, damping, time_step)
    # the motion about the static state starts at zero: filters from rest, one a mode
    change = np.ascontiguousarray((modal_loads - modal_loads[0]).T)
    q, v = recursive_filter_rows(np.stack([for_q, for_v]), denominator, change)
    q = q.T + static
    v = np.ascontiguousarray(v.T)
    a = modal_loads - damping * v - omega**2 * q
    return [q, v, a]


def solve_modal_passage(
    model: BeamModel,
    moving: MovingLoads | ElementLoads,
    time_step: float,
    *,
    scheme: LoadScheme = "consistent",
    damping: RayleighDamping | tuple[float, float] | None = None,
    gravity: float = 0.0,
    cutoff_frequency: float = DEFAULT_CUTOFF_FREQUENCY,
    static_correction: bool = True,
    integrator: str = "recurrence",
    families: tuple[str, ...] | None = None,
) -> ModalResponse:
    """Time history of the deck under moving loads, on its modes (Exudyn, Newmark).

    Parameters
    ----------
    model : BeamModel
        The assembled beam.
    moving : MovingLoads or ElementLoads
        The loads; ``moving.time`` must be a uniform grid of step ``time_step``. Or the loads
        already as element loads on the steps 0, h, 2 h, ... (with ``scheme`` theirs), as
        :func:`railbridge.loads.moving_loads.constant_force_pairs` builds them.
    time_step : float
        Integration step [s].
    scheme : {"consistent", "node"}
        Load transfer scheme.
    damping : RayleighDamping or (alpha, beta), optional
        Rayleigh coefficients; None: undamped.
    gravity : float
        Gravitational acceleration for the self weight [m/s^2].
    cutoff_frequency : float
        Modes up to this frequency are kept [Hz].
    static_correction : bool
        Add the static response of the truncated modes (mode-acceleration method).
    integrator : {"recurrence", "exudyn"}
        Newmark's recurrence in numpy, or Exudyn's Newmark on the modal system (the same
        scheme; see the module docstring).
    families : tuple of str, optional
        Keep only the modes of these families (``("vertical bending",)``), the others entering
        statically through the correction: the same vertical response of a straight beam under
        vertical loads, with fewer modal equations.

    Returns
    -------
    ModalResponse
        At every step; its ``read`` gives any result, its ``displacement`` the full field.

    Raises
    ------
    ParameterError
        A bad argument (named, with its value and unit), loads off the step grid, element loads
        of another beam or scheme, or no mode of ``families`` below the cutoff.
    """
    time_step, gravity, times = _checked_modal(model, moving, time_step, gravity, scheme)
    choice("integrator", integrator, MODAL_INTEGRATORS)
    basis = modal_basis(
        model, float(cutoff_frequency), None if families is None else tuple(families)
    )
    started = wall_clock.perf_counter()
    element_loads = (
        moving if isinstance(moving, ElementLoads) else ElementLoads.of(model, moving, scheme)
    )
    q, q_t, q_tt = _modal_coordinates(basis, element_loads, damping, time_step, integrator)
    response = ModalResponse(
        times, q, q_t, q_tt, basis, element_loads, damping, gravity, static_correction, time_step
    )
    wall_time = wall_clock.perf_counter() - started
    metadata = _modal_metadata(response, wall_time, float(cutoff_frequency), scheme, integrator)
    return dataclasses.replace(response, metadata=metadata)


def _modal_metadata(
    response: ModalResponse, wall_time: float, cutoff: float, scheme: LoadScheme, integrator: str
) -> dict[str, Any]:
    """A modal passage's provenance (:func:`railbridge.bridge.passage.solver_metadata`'s, the
    modes kept, the cutoff, the static correction, the integrator)."""
    metadata = solver_metadata(
        number_of_steps=response.time.size - 1,
        damping=_rayleigh(response.damping),
        gravity=response.gravity,
        wall_time=wall_time,
        linear_solver="dense",
        bridge_model="modal",
        number_of_modes=int(response.basis.omega.size),
        cutoff_frequency_hz=cutoff,
        static_correction=response.static_correction,
        scheme=scheme,
    )
    if integrator == "recurrence":
        metadata["integrator"] = RECURRENCE
    return metadata


def _rayleigh(damping: RayleighDamping | tuple[float, float] | None) -> tuple[float, float]:
    """(alpha [1/s], beta [s]); (0, 0) undamped."""
    return damping if damping is not None else (0.0, 0.0)


def _modal_coordinates(
    basis: ModalBasis,
    element_loads: ElementLoads,
    damping: RayleighDamping | tuple[float, float] | None,
    time_step: float,
    integrator: str,
) -> list[np.ndarray]:
    """q, q', q'' of the kept modes under the loads' modal forces, by Newmark's recurrence or
    Exudyn's Newmark (``integrator``), the modal damping alpha + beta omega^2."""
    omega = basis.omega
    alpha, beta = _rayleigh(damping)
    modal_loads = element_loads.products(basis.modes.shapes.T)
    step = newmark_recurrence if integrator == "recurrence" else exudyn_newmark
    return step(modal_loads, omega, alpha + beta * omega**2, time_step)


RECURRENCE = (
    "Newmark average acceleration, its exact recurrence per mode (a recursive filter, LAPACK "
    "dtbtrs)"
)
"""The integrator of the modal passage's recurrence, in the metadata's words."""


def _checked_modal(
    model: BeamModel,
    moving: MovingLoads | ElementLoads,
    time_step: float,
    gravity: float,
    scheme: LoadScheme,
) -> tuple[float, float, np.ndarray]:
    """:func:`solve_modal_passage`'s arguments checked: (the step [s], g [m/s^2], the loads'
    times [s]).

    Raises
    ------
    ParameterError
        Naming the argument, its value and unit; element loads of another beam or scheme.
    """
    if not isinstance(model, BeamModel):
        raise ParameterError(f"model must be a BeamModel, got {type(model).__name__}")
    time_step = number("time_step", time_step, "s", "positive")
    gravity = number("gravity", gravity, "m/s^2", "non_negative")
    if isinstance(moving, ElementLoads):
        if moving.model is not model or moving.scheme != scheme:
            raise ParameterError(
                "moving: element loads of another beam or load scheme than the passage's"
            )
        return time_step, gravity, np.arange(moving.number_of_times) * time_step
    check_load_grid(moving, time_step)
    return time_step, gravity, moving.time.copy()
