"""Closed-form references for a simply supported beam.

Pure numpy, no Exudyn: the textbook oracles the finite-element and Exudyn models are tested
against. Each function cites its source. Later additions (Frýba's moving-force series) belong
here too.

Moving force (Frýba 1999, chapter 1): a constant force P crossing a simply supported
Euler-Bernoulli beam at constant speed V. With w(x, t) = sum_j sin(j pi x / L) q_j(t), each modal
coordinate is a damped oscillator

    q_j'' + 2 zeta_j omega_j q_j' + omega_j^2 q_j = (2 P / (m L)) sin(j pi V t / L),  0 <= t <= L/V,

with zero initial conditions, and free after the force leaves the span at t = L / V.
:func:`moving_force_deflection` sums the closed-form solutions of these oscillators (forced phase
and free vibration).

References
----------
R. D. Blevins, *Formulas for Natural Frequency and Mode Shape*, Van Nostrand Reinhold, 1979,
tables 8-1 (strings, rods and shafts) and 8-1a (beams).
S. P. Timoshenko and J. M. Gere, *Mechanics of Materials*, 1972 (beam deflections, appendix G).
L. Frýba, *Vibration of Solids and Structures under Moving Loads*, 3rd ed., Thomas Telford, 1999.
"""

from __future__ import annotations

import math

import numpy as np

from .arguments import integer, number
from .errors import ParameterError

__all__ = [
    "axial_frequency",
    "bending_frequency",
    "midspan_deflection_point_load",
    "moving_force_deflection",
    "moving_force_static_deflection",
    "torsional_frequency",
    "uniform_load_reactions",
]


def bending_frequency(
    mode_number: int, span_length: float, bending_stiffness: float, mass_per_length: float
) -> float:
    """Natural frequency of bending mode n of a simply supported Euler-Bernoulli beam.

    f_n = n^2 pi / (2 L^2) sqrt(E I / m) (Blevins 1979, table 8-1a, pinned-pinned).

    Parameters
    ----------
    mode_number : int
        n, 1-based [-].
    span_length : float
        L [m].
    bending_stiffness : float
        E I [N m^2].
    mass_per_length : float
        m [kg/m].

    Returns
    -------
    float
        f_n [Hz].
    """
    integer("mode_number", mode_number, minimum=1)
    number("span_length", span_length, "m", "positive")
    number("bending_stiffness", bending_stiffness, "N m^2", "positive")
    number("mass_per_length", mass_per_length, "kg/m", "positive")
    return (
        mode_number**2
        * math.pi
        / (2.0 * span_length**2)
        * math.sqrt(bending_stiffness / mass_per_length)
    )


def torsional_frequency(
    mode_number: int,
    span_length: float,
    torsional_stiffness: float,
    torsional_mass_inertia: float,
) -> float:
    """Natural frequency of torsion mode n of a shaft with twist held at both ends.

    f_n = n / (2 L) sqrt(G J / Ir_x) (Blevins 1979, table 8-1, fixed-fixed shaft).

    Parameters
    ----------
    mode_number : int
        n, 1-based [-].
    span_length : float
        L [m].
    torsional_stiffness : float
        G J [N m^2].
    torsional_mass_inertia : float
        Polar mass moment of inertia per length Ir_x [kg m^2/m].

    Returns
    -------
    float
        f_n [Hz].
    """
    integer("mode_number", mode_number, minimum=1)
    number("span_length", span_length, "m", "positive")
    number("torsional_stiffness", torsional_stiffness, "N m^2", "positive")
    number("torsional_mass_inertia", torsional_mass_inertia, "kg m^2/m", "positive")
    return (
        mode_number / (2.0 * span_length) * math.sqrt(torsional_stiffness / torsional_mass_inertia)
    )


def axial_frequency(
    mode_number: int, span_length: float, axial_stiffness: float, mass_per_length: float
) -> float:
    """Natural frequency of axial mode n of a rod fixed at one end and free at the other.

    The deck's bearings are pinned (ux held) at the start and a roller (ux free) at the end, so
    the axial problem is fixed-free: f_n = (2 n - 1) / (4 L) sqrt(E A / m) (Blevins 1979,
    table 8-1, fixed-free rod).

    Parameters
    ----------
    mode_number : int
        n, 1-based [-].
    span_length : float
        L [m].
    axial_stiffness : float
        E A [N].
    mass_per_length : float
        m [kg/m].

    Returns
    -------
    float
        f_n [Hz].
    """
    integer("mode_number", mode_number, minimum=1)
    number("span_length", span_length, "m", "positive")
    number("axial_stiffness", axial_stiffness, "N", "positive")
    number("mass_per_length", mass_per_length, "kg/m", "positive")
    return (
        (2 * mode_number - 1) / (4.0 * span_length) * math.sqrt(axial_stiffness / mass_per_length)
    )


def midspan_deflection_point_load(
    force: float, span_length: float, bending_stiffness: float
) -> float:
    """Mid-span deflection of a simply supported beam under a central point load.

    w = P L^3 / (48 E I), in the direction of the load (Timoshenko and Gere 1972, appendix G,
    case 5).

    Parameters
    ----------
    force : float
        Point load P at mid-span [N] (any sign).
    span_length : float
        L [m].
    bending_stiffness : float
        E I [N m^2].

    Returns
    -------
    float
        Deflection, same sign as ``force`` [m].
    """
    number("force", force, "N")
    number("span_length", span_length, "m", "positive")
    number("bending_stiffness", bending_stiffness, "N m^2", "positive")
    return force * span_length**3 / (48.0 * bending_stiffness)


def uniform_load_reactions(load_per_length: float, span_length: float) -> tuple[float, float]:
    """Support reactions of a simply supported beam under a uniform load.

    R_start = R_end = q L / 2 (statics; Timoshenko and Gere 1972, appendix G, case 1).

    Parameters
    ----------
    load_per_length : float
        Uniform load q, positive in the direction the reactions resist (for self weight,
        q = m g) [N/m].
    span_length : float
        L [m].

    Returns
    -------
    start : float
        Reaction at the first bearing [N].
    end : float
        Reaction at the second bearing [N].
    """
    number("load_per_length", load_per_length, "N/m")
    number("span_length", span_length, "m", "positive")
    reaction = load_per_length * span_length / 2.0
    return reaction, reaction


def moving_force_static_deflection(
    x: np.ndarray | float,
    load_position: np.ndarray | float,
    force: float,
    span_length: float,
    bending_stiffness: float,
) -> np.ndarray:
    """Static deflection of a simply supported beam under a point load (influence line).

    For the load at a (b = L - a) and x <= a: w = P b x (L^2 - b^2 - x^2) / (6 L E I); for
    x > a by symmetry (Timoshenko and Gere 1972, appendix G, case 6). Zero for a load off the
    span (a < 0 or a > L).

    Parameters
    ----------
    x : float or numpy.ndarray
        Section positions, 0 <= x <= L [m].
    load_position : float or numpy.ndarray
        Load position a [m] (broadcast against ``x``).
    force : float
        P, positive in the direction of the returned deflection [N].
    span_length : float
        L [m].
    bending_stiffness : float
        E I [N m^2].

    Returns
    -------
    numpy.ndarray
        Deflection in the direction of ``force`` [m], shape of ``x`` broadcast with
        ``load_position``.
    """
    number("force", force, "N")
    number("span_length", span_length, "m", "positive")
    number("bending_stiffness", bending_stiffness, "N m^2", "positive")
    sections = np.asarray(x, dtype=float)
    positions = np.asarray(load_position, dtype=float)
    if np.any(sections < 0) or np.any(sections > span_length) or not np.all(np.isfinite(sections)):
        raise ParameterError(f"x must be in [0, span_length = {span_length}] [m]")
    if not np.all(np.isfinite(positions)):
        raise ParameterError("load_position must be finite [m]")
    sections, positions = np.broadcast_arrays(sections, positions)
    near = np.minimum(sections, positions)  # the section or load nearer to the start
    far = np.maximum(sections, positions)
    remaining = span_length - far
    deflection = (
        force
        * remaining
        * near
        * (span_length**2 - remaining**2 - near**2)
        / (6.0 * span_length * bending_stiffness)
    )
    on_span = (positions >= 0) & (positions <= span_length)
    return np.where(on_span, deflection, 0.0)


def _decaying_basis(
    t: np.ndarray, omega: float, zeta: float
) -> tuple[np.ndarray, np.ndarray, float]:
    """exp(-zeta omega t) c(t), exp(-zeta omega t) s(t) and omega_d^2 for the free oscillator.

    c and s solve the undamped-like equation c'' = -omega_d^2 c with c(0) = 1, c'(0) = 0,
    s(0) = 0, s'(0) = 1, omega_d^2 = omega^2 (1 - zeta^2). They are cos and sin / omega_d when
    under-damped, 1 and t when critically damped, cosh and sinh / kappa when over-damped
    (Rayleigh damping over-damps the high modes). The exponentials are combined so that no
    factor overflows.
    """
    decay = zeta * omega
    squared = omega**2 * (1.0 - zeta**2)
    if abs(1.0 - zeta) <= CRITICAL_DAMPING_TOLERANCE:
        envelope = np.exp(-decay * t)
        return envelope, envelope * t, 0.0
    if zeta < 1.0:
        damped = math.sqrt(squared)
        envelope = np.exp(-decay * t)
        return envelope * np.cos(damped * t), envelope * np.sin(damped * t) / damped, squared
    kappa = math.sqrt(-squared)
    slow, fast = np.exp((kappa - decay) * t), np.exp((-kappa - decay) * t)
    return 0.5 * (slow + fast), 0.5 * (slow - fast) / kappa, squared


def _free_response(
    t: np.ndarray, omega: float, zeta: float, position: float, velocity: float
) -> tuple[np.ndarray, np.ndarray]:
    """Free vibration of q'' + 2 zeta omega q' + omega^2 q = 0 from q(0), q'(0), t >= 0."""
    decay = zeta * omega
    cosine, sine, squared = _decaying_basis(t, omega, zeta)
    first, second = position, velocity + decay * position
    q = first * cosine + second * sine
    dq = (second - decay * first) * cosine - (decay * second + first * squared) * sine
    return q, dq


def _modal_response(
    t: np.ndarray, omega: float, zeta: float, forcing_frequency: float, amplitude: float
) -> tuple[np.ndarray, np.ndarray]:
    """Displacement and velocity of q'' + 2 zeta omega q' + omega^2 q = A sin(Omega t), q(0) =
    q'(0) = 0, for t >= 0 (closed form; undamped resonance as its limit)."""
    detuning = omega**2 - forcing_frequency**2
    denominator = detuning**2 + (2.0 * zeta * omega * forcing_frequency) ** 2
    if denominator <= (RESONANCE_TOLERANCE * omega**2) ** 2:
        # undamped resonance: q = A / (2 omega^2) (sin omega t - omega t cos omega t)
        scale = amplitude / (2.0 * omega**2)
        q = scale * (np.sin(omega * t) - omega * t * np.cos(omega * t))
        dq = scale * omega**2 * t * np.sin(omega * t)
        return q, dq
    sine = amplitude * detuning / denominator
    cosine = -amplitude * 2.0 * zeta * omega * forcing_frequency / denominator
    # steady state A_s sin + A_c cos, plus the free vibration cancelling its initial values
    free_q, free_dq = _free_response(t, omega, zeta, -cosine, -sine * forcing_frequency)
    phase = forcing_frequency * t
    q = sine * np.sin(phase) + cosine * np.cos(phase) + free_q
    dq = forcing_frequency * (sine * np.cos(phase) - cosine * np.sin(phase)) + free_dq
    return q, dq


CRITICAL_DAMPING_TOLERANCE = 1e-9
"""Distance |1 - zeta| [-] below which a mode is taken as critically damped (the limit of the
under- and over-damped forms, which divide by omega_d)."""

RESONANCE_TOLERANCE = 1e-9
"""Relative distance |omega^2 - Omega^2| / omega^2 [-] below which an undamped mode is taken as
exactly resonant (the closed form's limit), to avoid dividing by round-off."""


def moving_force_deflection(
    x: np.ndarray | float,
    t: np.ndarray | float,
    force: float,
    speed: float,
    span_length: float,
    bending_stiffness: float,
    mass_per_length: float,
    damping_ratio: float | np.ndarray = 0.0,
    number_of_modes: int = 20,
) -> np.ndarray:
    """Deflection of a simply supported beam crossed by a constant force (Frýba's series).

    The force enters at x = 0 at t = 0 and moves at ``speed``; it leaves at t = L / V and the
    beam then vibrates freely. The deflection is w(x, t) = sum_j sin(j pi x / L) q_j(t), zero for
    t < 0. Each q_j is the closed-form response of a damped oscillator
    (omega_j = (j pi / L)^2 sqrt(E I / m), zeta_j) to (2 P / (m L)) sin(j pi V t / L), followed by
    its free vibration (Frýba 1999, chapter 1, eqs. 1.6-1.30, with damping per mode).

    Parameters
    ----------
    x : float or numpy.ndarray
        Section positions [m], (n_x,) or scalar.
    t : float or numpy.ndarray
        Times [s], (n_t,) or scalar.
    force : float
        P, positive in the direction of the returned deflection (pass -P for a downward force
        with z up) [N].
    speed : float
        V, > 0 [m/s].
    span_length : float
        L [m].
    bending_stiffness : float
        E I [N m^2].
    mass_per_length : float
        m [kg/m].
    damping_ratio : float or numpy.ndarray
        zeta, one for all modes or one per mode (``number_of_modes``,), >= 0 [-]; over-damped
        modes (zeta >= 1, as Rayleigh damping makes the high ones) are handled.
    number_of_modes : int
        Terms of the series [-]; the deflection converges as j^-4.

    Returns
    -------
    numpy.ndarray
        Deflection, shape (n_t, n_x) (scalar axes dropped) [m].
    """
    number("force", force, "N")
    number("speed", speed, "m/s", "positive")
    number("span_length", span_length, "m", "positive")
    number("bending_stiffness", bending_stiffness, "N m^2", "positive")
    number("mass_per_length", mass_per_length, "kg/m", "positive")
    integer("number_of_modes", number_of_modes, minimum=1)
    ratios = _damping_ratios(damping_ratio, number_of_modes)
    sections, times = _sections_and_times(x, t)
    section_row, time_row = np.atleast_1d(sections), np.atleast_1d(times)
    crossing_time = span_length / speed
    amplitude = 2.0 * force / (mass_per_length * span_length)
    wave = math.sqrt(bending_stiffness / mass_per_length)
    result = np.zeros((time_row.size, section_row.size))
    for mode in range(1, number_of_modes + 1):
        omega = (mode * math.pi / span_length) ** 2 * wave
        forcing_frequency = mode * math.pi * speed / span_length
        modal = _moving_force_coordinate(
            time_row, crossing_time, omega, float(ratios[mode - 1]), forcing_frequency, amplitude
        )
        shape = np.sin(mode * math.pi * section_row / span_length)
        result += modal[:, np.newaxis] * shape[np.newaxis, :]
    if sections.ndim == 0:
        result = result[:, 0]
    if times.ndim == 0:
        result = result[0]
    return result


def _damping_ratios(damping_ratio: float | np.ndarray, number_of_modes: int) -> np.ndarray:
    """:func:`moving_force_deflection`'s ``damping_ratio`` as one value per mode [-].

    Raises
    ------
    ParameterError
        If it is neither a number nor ``number_of_modes`` values, or a value is negative or not
        finite.
    """
    given = np.asarray(damping_ratio, dtype=float)
    if given.ndim > 1 or (given.ndim == 1 and given.size != number_of_modes):
        raise ParameterError(
            f"damping_ratio must be a number or {number_of_modes} values (one per mode) [-], "
            f"got {damping_ratio!r}"
        )
    ratios = np.broadcast_to(given, (number_of_modes,))
    if not np.all(np.isfinite(ratios)) or np.any(ratios < 0):
        raise ParameterError(f"damping_ratio must be >= 0 [-], got {damping_ratio!r}")
    return ratios


def _sections_and_times(
    x: np.ndarray | float, t: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray]:
    """The sections [m] and times [s] as float arrays, scalar or one-dimensional.

    Raises
    ------
    ParameterError
        If a value is not finite, or an argument has more than one dimension.
    """
    sections = np.asarray(x, dtype=float)
    times = np.asarray(t, dtype=float)
    if not np.all(np.isfinite(sections)) or not np.all(np.isfinite(times)):
        raise ParameterError("x [m] and t [s] must be finite")
    if sections.ndim > 1 or times.ndim > 1:
        raise ParameterError("x [m] and t [s] must be scalars or one-dimensional")
    return sections, times


def _moving_force_coordinate(
    time: np.ndarray,
    crossing_time: float,
    omega: float,
    zeta: float,
    forcing_frequency: float,
    amplitude: float,
) -> np.ndarray:
    """One mode's q_j at the times ``time`` [s]: zero before the force enters (t < 0), the
    response from rest to A sin(Omega t) while it crosses (t <= ``crossing_time``), then the free
    vibration from the state it leaves."""
    forced = np.clip(time, 0.0, crossing_time)
    after = np.maximum(time - crossing_time, 0.0)
    q, _ = _modal_response(forced, omega, zeta, forcing_frequency, amplitude)
    end_q, end_dq = _modal_response(
        np.array([crossing_time]), omega, zeta, forcing_frequency, amplitude
    )
    free, _ = _free_response(after, omega, zeta, float(end_q[0]), float(end_dq[0]))
    modal = np.where(time <= crossing_time, q, free)
    return np.where(time < 0.0, 0.0, modal)
