"""A car's linear model as a second method: coupled to a simply supported beam's closed-form
modes and integrated by ``scipy.integrate.solve_ivp``, and its frequency response as the
condensed loads.

The car's matrices are input data here: they come from :mod:`railbridge.vehicles.linear` (numpy,
no Exudyn; checked against the Exudyn car in the manual's section on the car's linear model), and
its static wheel loads from :func:`railbridge.vehicles.assembly.static_wheel_loads`. What these
oracles check is the coupling to the deck (Exudyn's monolithic system, the scenario's iteration)
and the Exudyn car's steady state, not the car's matrices.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from ...constants import STANDARD_GRAVITY
from ...vehicles.assembly import static_wheel_loads
from ...vehicles.linear import linear_vehicle

__all__ = ["coupled_vehicle_ode", "response_loads"]

DIFFERENCE_STEP = 1e-7
"""The step of the central differences of the rails' irregularities [m]."""


class _CoupledCars:
    """The cars' linear models on the beam's modes as one first-order system: y = (q, q', b, b')
    of every car's DOFs q and the beam's modal coordinates b."""

    def __init__(
        self,
        beam: Any,
        vehicle: Any,
        speed: float,
        modes: int,
        offsets: tuple[float, ...],
        irregularities: Any,
    ) -> None:
        self.linear = linear = linear_vehicle(vehicle)
        self.beam, self.speed, self.modes, self.irregularities = beam, speed, modes, irregularities
        wheels = vehicle.wheels()
        self.cars, self.wheels = len(offsets), len(wheels)
        local = np.array([w.position[0] - offset for offset in offsets for w in wheels])
        self.shift = (local - local.max()).reshape(self.cars, len(wheels))
        static = static_wheel_loads(vehicle, gravity=STANDARD_GRAVITY)
        self.loads = np.array([static[w.name] for w in wheels])
        self.vertical = np.array([linear.inputs.index((w.name, "z")) for w in wheels])
        self.sideways = np.array([linear.inputs.index((w.name, "y")) for w in wheels])
        self.rails = [w.rail for w in wheels]
        self.one = len(linear.dofs)
        self.n = self.one * self.cars
        self.omega = 2 * math.pi * (beam.first_frequency * np.arange(1, modes + 1) ** 2)
        self.modal_mass = beam.mass_per_length * beam.span_length / 2
        self.mass_inverse = np.linalg.inv(linear.mass)
        self.carbody = linear.dofs.index(("carbody", "z"))
        self.size = 2 * self.n + 2 * modes

    def shapes(self, x: np.ndarray, derivative: int = 0) -> np.ndarray:
        """The modes sin(j pi x / L) (or their slopes) at x, zero off the span: (x, modes)."""
        j = np.arange(1, self.modes + 1) * math.pi / self.beam.span_length
        on = ((x >= 0.0) & (x <= self.beam.span_length))[:, None]
        value = np.sin(np.outer(x, j)) if derivative == 0 else j * np.cos(np.outer(x, j))
        return np.where(on, value, 0.0)

    def wheel_inputs(
        self, x: np.ndarray, phi: np.ndarray, slope: np.ndarray, b: np.ndarray, db: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Every car's wheel inputs w and their rates (cars, inputs): the deck's deflection
        under each wheel, and the rails' irregularities there."""
        inputs = len(self.linear.inputs)
        w, dw = np.zeros((self.cars, inputs)), np.zeros((self.cars, inputs))
        w[:, self.vertical] = phi @ b
        dw[:, self.vertical] = phi @ db + self.speed * slope @ b
        if self.irregularities is None:
            return w, dw
        step = DIFFERENCE_STEP
        for rail in ("left", "right"):
            on = np.array([k for k, name in enumerate(self.rails) if name == rail], dtype=int)
            if on.size == 0:
                continue
            at = x[:, on]
            for direction, columns in (("vertical", self.vertical), ("lateral", self.sideways)):
                value = self.irregularities.rail(rail, direction, at)
                ahead = self.irregularities.rail(rail, direction, at + step)
                behind = self.irregularities.rail(rail, direction, at - step)
                w[:, columns[on]] += value
                dw[:, columns[on]] += self.speed * (ahead - behind) / (2 * step)
        return w, dw

    def parts(self, t: float, y: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The cars' accelerations q'', the beam's b'' and every wheel's contact force at t."""
        n, modes, linear = self.n, self.modes, self.linear
        q = y[:n].reshape(self.cars, self.one)
        dq = y[n : 2 * n].reshape(self.cars, self.one)
        b, db = y[2 * n : 2 * n + modes], y[2 * n + modes :]
        x = self.speed * t + self.shift
        phi = self.shapes(x.ravel()).reshape(self.cars, self.wheels, modes)
        slope = self.shapes(x.ravel(), 1).reshape(self.cars, self.wheels, modes)
        w, dw = self.wheel_inputs(x, phi, slope, b, db)
        d_q, k_q, d_w, k_w = linear.contact_matrices
        force = (
            -dq @ linear.damping.T
            - q @ linear.stiffness.T
            + dw @ linear.input_damping.T
            + w @ linear.input_stiffness.T
        )
        contact = (-(dq @ d_q.T + q @ k_q.T) + (dw @ d_w.T + w @ k_w.T))[:, self.vertical]
        contact = contact + self.loads
        ddb = (
            -self.modal_mass * self.omega**2 * b - np.einsum("cw,cwm->m", contact, phi)
        ) / self.modal_mass
        return (force @ self.mass_inverse.T).ravel(), ddb, contact.ravel()

    def rates(self, t: float, y: np.ndarray) -> np.ndarray:
        ddq, ddb, _ = self.parts(t, y)
        n = self.n
        return np.concatenate([y[n : 2 * n], ddq, y[2 * n + self.modes :], ddb])

    def kinks(self, end: float) -> list[float]:
        """The times in (0, end) of a wheel at 0 or L or at an undulation's start or end [s]."""
        places = [0.0, self.beam.span_length]
        if self.irregularities is not None:
            for undulation in self.irregularities.undulations:
                places += [p for p in (undulation.start, undulation.end) if p is not None]
        return sorted(
            {
                float(t)
                for p in places
                for t in ((p - self.shift.ravel()) / self.speed)
                if 0.0 < t < end
            }
        )


def coupled_vehicle_ode(
    beam: Any,
    vehicle: Any,
    speed: float,
    modes: int,
    samples: int = 4001,
    offsets: tuple[float, ...] = (0.0,),
    irregularities: Any = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Any vehicle's linear model coupled to a simply supported beam's closed-form modes, by
    ``solve_ivp`` (DOP853, rtol 1e-8).

    Parameters
    ----------
    beam : SimpleSpan-like
        ``span_length`` [m], ``first_frequency`` [Hz], ``mass_per_length`` [kg/m]; undamped.
    vehicle : VehicleType
        Any registered vehicle type (its linear model:
        :func:`railbridge.vehicles.linear.linear_vehicle`).
    speed : float
        [m/s].
    modes : int
        The beam's modes sin(j pi x / L).
    samples : int
        Times from the front wheel's entry (t = 0) until the last wheel has left.
    offsets : tuple of float
        Cars at these distances behind the first (a train) [m].
    irregularities : IrregularitySet or None
        Undulations only: each wheel's inputs add its rail's vertical and lateral irregularity
        at its position, their rates by central differences.

    Returns
    -------
    time, deflection, acceleration, contact : numpy.ndarray
        The times [s], the mid-span deflection [m], the first car's carbody vertical
        acceleration [m/s^2], the contact forces (n_t, wheels of every car) [N].

    Notes
    -----
    - The wheels' vertical inputs are z_i = phi(x_i(t)) . q, their lateral ones zero;
    - each car is M q'' + C q' + K q = C_w w' + K_w w about its static equilibrium;
    - the beam is loaded by each wheel's contact force Q_0i + f_i (its static load and the
      dynamic part of the linear model) through -phi(x_i).

    Integrated piece by piece between the kinks of the inputs (a wheel at 0 or
    L, at an undulation's start or end), so that no step straddles one.
    """
    system = _CoupledCars(beam, vehicle, speed, modes, offsets, irregularities)
    end = (beam.span_length - system.shift.min()) / speed
    t = np.linspace(0.0, end, samples)
    y = np.zeros((system.size, t.size))
    state, start = np.zeros(system.size), 0.0
    for stop in [*system.kinks(end), end]:
        piece = solve_ivp(
            system.rates,
            (start, stop),
            state,
            method="DOP853",
            rtol=1e-8,
            atol=1e-12,
            dense_output=True,
            max_step=end / 4000,
        )
        inside = (t >= start) & (t <= stop)
        y[:, inside] = piece.sol(t[inside])
        state, start = piece.y[:, -1], stop
    n = system.n
    middle = np.sin(np.arange(1, modes + 1) * math.pi / 2)
    deflection = middle @ y[2 * n : 2 * n + modes]
    evaluated = [system.parts(ti, yi) for ti, yi in zip(t, y.T, strict=True)]
    acceleration = np.array([e[0][system.carbody] for e in evaluated])
    contact = np.array([e[2] for e in evaluated])
    return t, deflection, acceleration, contact


def response_loads(
    vehicle: Any, irregularity: Any, frequency: float, start: float, sampling: str
) -> np.ndarray:
    """The condensed loads' phasors from the linear model's frequency response.

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle.
    irregularity : IrregularitySet
        Harmonic undulations of the same frequency on the rails.
    frequency : float
        f = V / lambda [Hz].
    start : float
        The car's centre at t = 0 [m].
    sampling : str
        ``"wheel"`` (each wheel at its own position) or ``"car"`` (every wheel at the car's).

    Returns
    -------
    numpy.ndarray
        The phasors of the bounce, sway, roll, pitch and yaw loads on the track [N, N m].
    """
    linear = linear_vehicle(vehicle)
    wheels = vehicle.wheels()
    by_name = {w.name: w for w in wheels}
    inputs = np.zeros(len(linear.inputs), dtype=complex)
    for i, (name, axis) in enumerate(linear.inputs):
        wheel = by_name[name]
        x = start + (wheel.position[0] if sampling == "wheel" else 0.0)
        for u in irregularity.undulations:
            if u.rail == wheel.rail and (u.direction == "lateral") == (axis == "y"):
                inputs[i] += u.amplitude * np.exp(1j * (2 * np.pi * x / u.wavelength + u.phase))
    contact = linear.frequency_response(frequency, inputs)["contact"]
    fz = -np.array([contact[linear.inputs.index((w.name, "z"))] for w in wheels])  # on the track
    fy = -np.array([contact[linear.inputs.index((w.name, "y"))] for w in wheels])
    arm = np.array([w.position for w in wheels]) - np.asarray(vehicle.centre_of_gravity)
    return np.array(
        [
            fz.sum(),
            fy.sum(),
            (fz * arm[:, 1] - fy * arm[:, 2]).sum(),
            -(fz * arm[:, 0]).sum(),
            (fy * arm[:, 0]).sum(),
        ]
    )
