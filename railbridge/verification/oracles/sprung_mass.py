"""The sprung mass and the moving mass crossing a simply supported beam, as ODEs on the beam's
closed-form modes integrated by ``scipy.integrate.solve_ivp``, independently of Exudyn and of
:mod:`railbridge.interaction`."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from ...constants import STANDARD_GRAVITY

__all__ = ["moving_mass_ode", "sprung_mass_ode"]


def _angular_frequencies(beam: Any, modes: int) -> np.ndarray:
    """omega_j = 2 pi j^2 n_0, j = 1 ... modes [rad/s]."""
    return 2 * math.pi * (beam.first_frequency * np.arange(1, modes + 1) ** 2)


def _modal_shapes(beam: Any, x: float, modes: int, derivative: int = 0) -> np.ndarray:
    """sin(j pi x / L), j = 1 ... modes, or its first or second derivative in x."""
    j = np.arange(1, modes + 1) * math.pi / beam.span_length
    if derivative == 0:
        return np.sin(j * x)
    if derivative == 1:
        return j * np.cos(j * x)
    return -(j**2) * np.sin(j * x)


def sprung_mass_ode(
    beam: Any, vehicle: Any, speed: float, modes: int, samples: int = 20001
) -> tuple[np.ndarray, np.ndarray]:
    """The sprung mass crossing a simply supported beam, by ``solve_ivp`` (DOP853, rtol 1e-10).

    Parameters
    ----------
    beam : SimpleSpan-like
        ``span_length`` [m], ``first_frequency`` [Hz], ``mass_per_length`` [kg/m],
        ``damping_ratio`` [-].
    vehicle : MovingOscillator-like
        ``mass`` [kg], ``stiffness`` [N/m], ``damping`` [N s/m].
    speed : float
        [m/s].
    modes : int
        The beam's modes sin(j pi x / L).
    samples : int
        Times from 0 to L / V.

    Returns
    -------
    deflection, acceleration : numpy.ndarray
        The mid-span deflection [m] and the vehicle's acceleration [m/s^2] at ``samples`` times.

    Notes
    -----
    F = M g + k (z_w - z_m) + c (z_w' - z_m'), z_w = phi(V t) . q; -F phi_j(V t) loads mode j.
    """
    omega = _angular_frequencies(beam, modes)
    modal_mass = beam.mass_per_length * beam.span_length / 2
    weight = vehicle.mass * STANDARD_GRAVITY
    k, c = vehicle.stiffness, vehicle.damping

    def rates(t, y):
        q, dq, z, dz = y[:modes], y[modes : 2 * modes], y[-2], y[-1]
        x = speed * t
        phi, slope = _modal_shapes(beam, x, modes), _modal_shapes(beam, x, modes, 1)
        zw, dzw = phi @ q, phi @ dq + speed * slope @ q
        force = weight + k * (zw - z) + c * (dzw - dz)
        ddq = (
            -modal_mass * omega**2 * q
            - 2 * beam.damping_ratio * omega * modal_mass * dq
            - force * phi
        ) / modal_mass
        return np.concatenate([dq, ddq, [dz, (force - weight) / vehicle.mass]])

    t, y = _integrated(rates, 2 * modes + 2, beam.span_length / speed, samples)
    deflection = _modal_shapes(beam, beam.span_length / 2, modes) @ y[:modes]
    acceleration = np.array([rates(ti, yi)[-1] for ti, yi in zip(t, y.T, strict=True)])
    return deflection, acceleration


def moving_mass_ode(
    beam: Any, mass: float, speed: float, modes: int, samples: int = 20001
) -> np.ndarray:
    """A mass riding on the beam (the stiff-suspension limit), by ``solve_ivp``.

    Parameters
    ----------
    beam : SimpleSpan-like
        As for :func:`sprung_mass_ode` (undamped here).
    mass : float
        M [kg].
    speed : float
        [m/s].
    modes : int
        The beam's modes.
    samples : int
        Times from 0 to L / V.

    Returns
    -------
    numpy.ndarray
        The mid-span deflection at ``samples`` times [m].

    Notes
    -----
    (m_b I + M phi phi^T) q'' = -K q - phi (M g + M (2 V phi' . q' + V^2 phi'' . q)).
    """
    omega = _angular_frequencies(beam, modes)
    modal_mass = beam.mass_per_length * beam.span_length / 2
    weight = mass * STANDARD_GRAVITY

    def rates(t, y):
        q, dq = y[:modes], y[modes:]
        x = speed * t
        phi = _modal_shapes(beam, x, modes)
        slope, curve = _modal_shapes(beam, x, modes, 1), _modal_shapes(beam, x, modes, 2)
        matrix = modal_mass * np.eye(modes) + mass * np.outer(phi, phi)
        right = -modal_mass * omega**2 * q - phi * (
            weight + mass * (2 * speed * slope @ dq + speed**2 * curve @ q)
        )
        return np.concatenate([dq, np.linalg.solve(matrix, right)])

    _, y = _integrated(rates, 2 * modes, beam.span_length / speed, samples)
    return _modal_shapes(beam, beam.span_length / 2, modes) @ y[:modes]


def _integrated(rates: Any, size: int, end: float, samples: int) -> tuple[np.ndarray, np.ndarray]:
    """The ODE from rest over [0, end] by DOP853 (rtol 1e-10, atol 1e-13, steps of at most
    end / 2000), on ``samples`` times: (t, y (size, samples))."""
    solution = solve_ivp(
        rates,
        (0.0, end),
        np.zeros(size),
        method="DOP853",
        rtol=1e-10,
        atol=1e-13,
        dense_output=True,
        max_step=end / 2000,
    )
    t = np.linspace(0.0, end, samples)
    return t, solution.sol(t)
