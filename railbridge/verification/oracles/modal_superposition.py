"""A simple span's closed-form modes under moving forces, integrated exactly, and one mode's
closed-form response to a moving force."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import scipy.linalg

__all__ = ["exact_modal_superposition", "one_mode_moving_force"]


def exact_modal_superposition(
    span: Any,
    train: Any,
    speed: float,
    modes: int,
    step: float,
    rayleigh: tuple[float, float] | None = None,
    time_after: float = 0.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Mid-span deflection and acceleration of a simple span under a train of moving forces, by
    exact integration of each mode.

    Parameters
    ----------
    span : SimpleSpan-like
        ``span_length`` [m], ``first_frequency`` n_0 [Hz], ``mass_per_length`` [kg/m],
        ``damping_ratio`` [-].
    train : train-like
        ``positions`` of the axles behind the first [m], their ``loads`` [N], ``length`` [m].
    speed : float
        [m/s].
    modes : int
        The modes sin(j pi x / L), n_j = j^2 n_0, j = 1 ... modes.
    step : float
        The time step [s], from the first axle's entry until the last has left and
        ``time_after`` [s] more.
    rayleigh : (float, float) or None
        (alpha [1/s], beta [s]): mode j damped by alpha + beta omega_j^2 instead of the span's
        ratio.

    Returns
    -------
    displacement, acceleration : numpy.ndarray
        At mid-span, each step [m, m/s^2].

    Notes
    -----
    Each mode's equation, augmented with a load linear over the step (p = p_i + s t), is the
    linear system x' = A x; its transition over a step is the matrix exponential exp(A h), exact:
    a modal superposition independent of
    :func:`railbridge.bridge.simple_span.simple_span_passage` (its Newmark recurrence).
    """
    length = span.span_length
    time = np.arange(0.0, (length + train.length) / speed + time_after + step / 2, step)
    x = speed * time[:, None] - train.positions[None, :]
    inside = (x >= 0) & (x <= length)
    orders = np.arange(1, modes + 1)
    omega = 2 * math.pi * span.first_frequency * orders**2
    if rayleigh is None:
        zeta = np.full(modes, span.damping_ratio)
    else:
        zeta = (rayleigh[0] / omega + rayleigh[1] * omega) / 2
    # modal loads, (n_t, modes)
    shapes = np.sin(np.pi * orders[None, None, :] * x[..., None] / length)
    load = np.einsum("tk,tkj->tj", np.where(inside, train.loads, 0.0), shapes) / (
        span.mass_per_length * length / 2
    )
    q, v = _integrated_exactly(load, omega, zeta, step)
    phi = np.sin(orders * np.pi / 2)
    displacement = q @ phi
    acceleration = (load - 2 * zeta * omega * v - omega**2 * q) @ phi
    return displacement, acceleration


def _integrated_exactly(
    load: np.ndarray, omega: np.ndarray, zeta: np.ndarray, step: float
) -> tuple[np.ndarray, np.ndarray]:
    """Modal coordinates and velocities from rest under the modal loads per unit modal mass
    (n_t, modes), each step's transition the matrix exponential of the augmented system."""
    transitions = []
    for w, z in zip(omega, zeta, strict=True):
        system = np.zeros((4, 4))
        system[:2, :2] = [[0.0, 1.0], [-(w**2), -2 * z * w]]
        system[1, 2] = 1.0  # the load p = p_i + s t
        system[2, 3] = 1.0
        transitions.append(scipy.linalg.expm(system * step))
    transition = np.array(transitions)  # (modes, 4, 4)
    a11, a12 = transition[:, 0, 0], transition[:, 0, 1]
    a21, a22 = transition[:, 1, 0], transition[:, 1, 1]
    g1, h1 = transition[:, 0, 2], transition[:, 0, 3]
    g2, h2 = transition[:, 1, 2], transition[:, 1, 3]
    q = np.zeros_like(load)
    v = np.zeros_like(load)
    slope = np.diff(load, axis=0) / step
    for i in range(load.shape[0] - 1):
        q[i + 1] = a11 * q[i] + a12 * v[i] + g1 * load[i] + h1 * slope[i]
        v[i + 1] = a21 * q[i] + a22 * v[i] + g2 * load[i] + h2 * slope[i]
    return q, v


def one_mode_moving_force(
    time: np.ndarray,
    force: float,
    speed: float,
    span: float,
    modal_mass: float,
    frequency: float,
) -> np.ndarray:
    """The modal coordinate of one undamped mode sin(pi x / L) under a force crossing the span
    from rest: q = P / (M (w^2 - W^2)) (sin W t - (W / w) sin w t), W = pi V / L.

    Parameters
    ----------
    time : numpy.ndarray
        Times from the force's entry, within L / V [s].
    force : float
        P [N].
    speed : float
        V [m/s].
    span : float
        L [m].
    modal_mass : float
        M [kg].
    frequency : float
        The mode's frequency, w = 2 pi f [Hz]; away from the resonance W = w.

    Returns
    -------
    numpy.ndarray
        q [m].
    """
    w, big_w = 2 * np.pi * frequency, np.pi * speed / span
    return (
        force
        / (modal_mass * (w**2 - big_w**2))
        * (np.sin(big_w * time) - big_w / w * np.sin(w * time))
    )
