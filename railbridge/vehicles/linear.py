"""The linear (small-motion) model of any vehicle, assembled in numpy from its declarations.

This is a second method beside the Exudyn assembly: the same declarations (bodies, suspensions,
wheels) give the mass, damping and stiffness matrices directly, with the kinematics of small
rotations, u = t + omega x r, at each spring's attachment point. It knows nothing of Exudyn, so it
checks the Exudyn model in the tests (modes, frequency response), and gives frequency responses
to wheel displacements cheaply.

Equations of motion, q the free body DOFs and w the prescribed wheel displacements (lateral and
vertical of each wheel)::

    M q'' + C q' + K q = C_w w' + K_w w
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ParameterError
from .base import BODY_DOFS, VehicleType

__all__ = ["LinearVehicle", "input_positions", "linear_vehicle"]

CACHED_VEHICLES = 32
"""How many vehicles' linear models a process keeps (they do not change between runs)."""

WHEEL_INPUTS = ("y", "z")
"""Prescribed directions of a wheel contact point: lateral and vertical."""


def point_kinematics(offset: tuple[float, float, float]) -> np.ndarray:
    """3 x 6 matrix from a body's [x, y, z, rx, ry, rz] to the displacement of a point on it.

    Parameters
    ----------
    offset : tuple of float
        The point relative to the body's centre of gravity [m].
    """
    rx, ry, rz = offset
    return np.array(
        [
            [1.0, 0.0, 0.0, 0.0, rz, -ry],
            [0.0, 1.0, 0.0, -rz, 0.0, rx],
            [0.0, 0.0, 1.0, ry, -rx, 0.0],
        ]
    )


@dataclass(frozen=True)
class LinearVehicle:
    """Linear matrices of a vehicle.

    Parameters
    ----------
    dofs : tuple of (str, str)
        (body, dof) of each generalised coordinate.
    inputs : tuple of (str, str)
        (wheel, direction) of each prescribed wheel displacement.
    mass, damping, stiffness : numpy.ndarray
        M [kg, kg m^2], C [N s/m], K [N/m] on the body DOFs.
    input_damping, input_stiffness : numpy.ndarray
        C_w and K_w: generalised force per unit wheel velocity and displacement.
    contact_damping, contact_stiffness : numpy.ndarray
        Rows of the (dynamic part of the) rail's force on each wheel input direction:
        f = -(D_q q' + K_q q) + (D_w w' + K_w w), stored as ``(D_q, K_q, D_w, K_w)``.
    """

    dofs: tuple[tuple[str, str], ...]
    inputs: tuple[tuple[str, str], ...]
    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    input_damping: np.ndarray
    input_stiffness: np.ndarray
    contact_matrices: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]

    def frequencies(self) -> np.ndarray:
        """Undamped natural frequencies, ascending [Hz]."""
        from scipy.linalg import eigh

        values = eigh(self.stiffness, self.mass, eigvals_only=True)
        return np.sqrt(np.abs(values)) / (2.0 * np.pi)

    def time_response(self, time_step: float, wheel_inputs: np.ndarray) -> dict[str, np.ndarray]:
        """Response from rest to wheel displacement histories, by the trapezoidal rule (for a
        linear system the same as Newmark's average acceleration, the rigid-deck run's scheme).

        Parameters
        ----------
        time_step : float
            [s] between the inputs' samples.
        wheel_inputs : numpy.ndarray
            (n_t, n_inputs, ...) each input of :attr:`inputs` at t = k time_step [m]; any
            trailing axes are independent runs of the same vehicle (the cars of a train). The
            vehicle is at rest at t = 0: the inputs should start at zero.

        Returns
        -------
        dict
            ``"q"``, ``"velocity"``, ``"acceleration"``: (n_t, n_dofs, ...) the body DOFs
            [m, rad, /s, /s^2]; ``"contact"``: (n_t, n_inputs, ...) the rail's force on each
            wheel input, its dynamic part [N]. The inputs' rates are their central differences.
        """
        if not time_step > 0:
            raise ParameterError(f"time_step must be > 0 [s], got {time_step}")
        w = np.asarray(wheel_inputs, dtype=float)
        m = len(self.inputs)
        if w.ndim < 2 or w.shape[1] != m:
            raise ParameterError(f"wheel_inputs must be (n_t, {m}, ...) [m], got shape {w.shape}")
        n_t, tail = w.shape[0], w.shape[2:]
        w = np.moveaxis(w.reshape(n_t, m, -1), 1, 0)  # (inputs, n_t, runs): matrices act on rows
        h = float(time_step)
        q, velocity = self._trapezoidal(h, w)
        rate = np.gradient(w, h, axis=1) if n_t > 1 else np.zeros_like(w)
        d_q, k_q, d_w, k_w = self.contact_matrices
        generalised = (
            _apply(self.input_stiffness, w)
            + _apply(self.input_damping, rate)
            - _apply(self.damping, velocity)
            - _apply(self.stiffness, q)
        )
        acceleration = _apply(np.linalg.inv(self.mass), generalised)
        contact = _apply(d_w, rate) + _apply(k_w, w) - _apply(d_q, velocity) - _apply(k_q, q)

        def back(values: np.ndarray) -> np.ndarray:
            return np.moveaxis(values, 0, 1).reshape(n_t, values.shape[0], *tail)

        return {
            "q": back(q),
            "velocity": back(velocity),
            "acceleration": back(acceleration),
            "contact": back(contact),
        }

    def _trapezoidal(self, h: float, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(q, q') (n_dofs, n_t, runs) from rest under the inputs w (n_inputs, n_t, runs) on
        steps of h [s], by the trapezoidal rule as one linear recurrence of the state."""
        n = len(self.dofs)
        mass, damping, stiffness = self.mass, self.damping, self.stiffness
        # S dv = -(h C + h^2/2 K) v_n - h K q_n + h/2 K_w (w_n + w_n+1) + C_w (w_n+1 - w_n),
        # q_n+1 = q_n + h/2 (v_n + v_n+1)
        inverse = np.linalg.inv(mass + 0.5 * h * damping + 0.25 * h * h * stiffness)
        dv_q = -h * inverse @ stiffness
        dv_v = -inverse @ (h * damping + 0.5 * h * h * stiffness)
        step = np.block(
            [
                [np.eye(n) + 0.5 * h * dv_q, h * np.eye(n) + 0.5 * h * dv_v],
                [dv_q, np.eye(n) + dv_v],
            ]
        )
        forcing_v = _apply(inverse @ self.input_stiffness, 0.5 * h * (w[:, 1:] + w[:, :-1]))
        forcing_v += _apply(inverse @ self.input_damping, np.diff(w, axis=1))
        state = _recurrence(step, np.concatenate([0.5 * h * forcing_v, forcing_v]))
        return state[:n], state[n:]

    def frequency_response(
        self, frequency: float, wheel_amplitudes: np.ndarray
    ) -> dict[str, np.ndarray]:
        """Steady-state complex response to harmonic wheel displacements.

        Parameters
        ----------
        frequency : float
            Excitation frequency [Hz].
        wheel_amplitudes : numpy.ndarray
            Complex amplitude of each input of :attr:`inputs` [m].

        Returns
        -------
        dict
            ``"q"``: complex amplitudes of the body DOFs; ``"contact"``: of the rail's force on
            each wheel input [N] (dynamic part, static weight excluded).
        """
        if not frequency >= 0:
            raise ParameterError(f"frequency must be >= 0 [Hz], got {frequency}")
        w = np.asarray(wheel_amplitudes, dtype=complex)
        if w.shape != (len(self.inputs),):
            raise ParameterError(
                f"wheel_amplitudes must have {len(self.inputs)} entries, got shape {w.shape}"
            )
        omega = 2.0 * np.pi * frequency
        dynamic = -(omega**2) * self.mass + 1j * omega * self.damping + self.stiffness
        q = np.linalg.solve(dynamic, (1j * omega * self.input_damping + self.input_stiffness) @ w)
        d_q, k_q, d_w, k_w = self.contact_matrices
        contact = -(1j * omega * d_q + k_q) @ q + (1j * omega * d_w + k_w) @ w
        return {"q": q, "contact": contact}


CONDITION_LIMIT = 1e8
"""Largest condition number of the step matrix's eigenvectors with which :func:`_recurrence`
runs diagonalised (beyond it, step by step) [-]."""


def _apply(matrix: np.ndarray, values: np.ndarray) -> np.ndarray:
    """matrix @ values over the first axis of (k, n_t, runs) values (one BLAS product)."""
    return (matrix @ values.reshape(values.shape[0], -1)).reshape(
        matrix.shape[0], *values.shape[1:]
    )


def _recurrence(step: np.ndarray, forcing: np.ndarray) -> np.ndarray:
    """x_0 = 0, x_k+1 = P x_k + g_k for every k: (n, n_t, b) from g (n, n_t - 1, b).

    On P's eigenvectors (P = V diag(lambda) V^-1) each component is a first-order recurrence,
    which ``scipy.signal.lfilter`` runs in C along the time axis; step by step in numpy when the
    eigenvectors are ill-conditioned (a defective P)."""
    n, steps, runs = forcing.shape
    state = np.zeros((n, steps + 1, runs))
    values, vectors = np.linalg.eig(step)
    if np.linalg.cond(vectors) > CONDITION_LIMIT:
        for k in range(steps):
            state[:, k + 1] = step @ state[:, k] + forcing[:, k]
        return state
    from scipy.signal import lfilter  # here: scipy.signal is slow to import

    # P is real: of a complex-conjugate pair of eigenvalues one component is the other's
    # conjugate, so the upper one is run and counted twice
    keep = np.flatnonzero(values.imag >= 0.0)
    weight = np.where(values[keep].imag > 0.0, 2.0, 1.0)
    modal = _apply(np.linalg.inv(vectors)[keep], forcing.astype(complex))
    out = np.zeros((keep.size, steps + 1, runs), dtype=complex)
    for i, value in enumerate(values[keep]):
        out[i, 1:] = lfilter([1.0], [1.0, -value], modal[i], axis=0)
    state[:] = _apply(vectors[:, keep] * weight, out).real
    return state


def _read_only(array: np.ndarray) -> np.ndarray:
    array.setflags(write=False)
    return array


@functools.lru_cache(maxsize=CACHED_VEHICLES)
def linear_vehicle(vehicle: VehicleType) -> LinearVehicle:
    """Assemble the linear model of a vehicle from its declarations (once per vehicle and
    process: the result is kept and read-only).

    Parameters
    ----------
    vehicle : VehicleType
        Any vehicle type.
    """
    vehicle.check()
    dofs = tuple((b.name, d) for b in vehicle.bodies() for d in BODY_DOFS if d in b.free_dofs)
    inputs = tuple((w.name, d) for w in vehicle.wheels() for d in WHEEL_INPUTS)
    mass = _mass_matrix(vehicle, dofs)
    stiffness, damping, input_stiffness, input_damping, contact = _spring_matrices(
        vehicle, dofs, inputs
    )
    return LinearVehicle(
        dofs=dofs,
        inputs=inputs,
        mass=_read_only(mass),
        damping=_read_only(damping),
        stiffness=_read_only(stiffness),
        input_damping=_read_only(input_damping),
        input_stiffness=_read_only(input_stiffness),
        contact_matrices=tuple(_read_only(c) for c in contact),  # type: ignore[arg-type]
    )


def _mass_matrix(vehicle: VehicleType, dofs: tuple[tuple[str, str], ...]) -> np.ndarray:
    """M on the body DOFs: each body's mass on its translations, its principal moments of
    inertia on its rotations [kg, kg m^2]."""
    bodies = {b.name: b for b in vehicle.bodies()}
    mass = np.zeros((len(dofs), len(dofs)))
    inertia_axis = {"rx": 0, "ry": 1, "rz": 2}
    for i, (body, dof) in enumerate(dofs):
        b = bodies[body]
        mass[i, i] = b.mass if dof in ("x", "y", "z") else b.inertia[inertia_axis[dof]]
    return mass


def _spring_matrices(
    vehicle: VehicleType,
    dofs: tuple[tuple[str, str], ...],
    inputs: tuple[tuple[str, str], ...],
) -> tuple[np.ndarray, ...]:
    """Every suspension's stiffness and damping on the body DOFs and the wheel inputs, with the
    kinematics of small rotations at its attachment point: (K, C, K_w, C_w, the contact rows
    (D_q, K_q, D_w, K_w) of :class:`LinearVehicle`)."""
    bodies = {b.name: b for b in vehicle.bodies()}
    index = {dof: i for i, dof in enumerate(dofs)}
    input_index = {inp: i for i, inp in enumerate(inputs)}
    n, m = len(dofs), len(inputs)
    stiffness = np.zeros((n, n))
    damping = np.zeros((n, n))
    input_stiffness = np.zeros((n, m))
    input_damping = np.zeros((n, m))
    contact = [np.zeros((m, n)), np.zeros((m, n)), np.zeros((m, m)), np.zeros((m, m))]

    def body_map(name: str, point: np.ndarray) -> np.ndarray:
        """3 x n map from q to the displacement of ``point`` on body ``name``."""
        b = bodies[name]
        full = point_kinematics(tuple(point - np.asarray(b.position)))
        out = np.zeros((3, n))
        for j, dof in enumerate(BODY_DOFS):
            if (name, dof) in index:
                out[:, index[(name, dof)]] = full[:, j]
        return out

    for spring in vehicle.suspensions():
        point = np.asarray(spring.position)
        k = np.diag(spring.stiffness)
        c = np.diag(spring.damping)
        upper = body_map(spring.upper, point)
        if spring.lower in bodies:
            relative = upper - body_map(spring.lower, point)
            stiffness += relative.T @ k @ relative
            damping += relative.T @ c @ relative
            continue
        # lower end on a wheel: relative displacement = upper(q) - wheel(w)
        wheel = np.zeros((3, m))
        for axis, direction in ((1, "y"), (2, "z")):
            wheel[axis, input_index[(spring.lower, direction)]] = 1.0
        stiffness += upper.T @ k @ upper
        damping += upper.T @ c @ upper
        input_stiffness += upper.T @ k @ wheel
        input_damping += upper.T @ c @ wheel
        # the massless wheel is in balance: the rail's force on it is minus the spring's,
        # k (wheel - upper) + c (wheel' - upper'), per axis
        rows = wheel.T  # m x 3: this wheel's y and z inputs
        contact[0] += rows @ c @ upper
        contact[1] += rows @ k @ upper
        contact[2] += rows @ c @ wheel
        contact[3] += rows @ k @ wheel
    return stiffness, damping, input_stiffness, input_damping, tuple(contact)


def input_positions(
    train: Any, head: np.ndarray, eccentricity: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Where each wheel input of the train's linear model (:attr:`LinearVehicle.inputs`) is, step
    by step: x (n_t, n_inputs, n_cars) along the track [m] with the first car's centre at
    ``head`` (n_t,), y (n_inputs,) its rail's lateral position with the track at
    ``eccentricity`` [m], and whether each input is vertical (n_inputs,) [bool]."""
    vehicle = train.vehicle
    inputs = linear_vehicle(vehicle).inputs
    wheels = {w.name: w for w in vehicle.wheels()}
    wheel_x = np.array([wheels[name].position[0] for name, _ in inputs])
    wheel_y = eccentricity + np.array([wheels[name].position[1] for name, _ in inputs])
    offsets = np.asarray(train.car_offsets, dtype=float)
    head = np.asarray(head, dtype=float)
    x = head[:, None, None] - offsets[None, None, :] + wheel_x[None, :, None]
    return x, wheel_y, np.array([axis == "z" for _, axis in inputs])
