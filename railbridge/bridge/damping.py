"""Rayleigh damping of the deck: C = alpha M + beta K, fitted to a damping ratio at two frequencies.

References
----------
R. W. Clough and J. Penzien, *Dynamics of Structures*, 2nd ed., 1993, section 12-7.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..arguments import number
from ..errors import ParameterError
from .modes import BeamModes
from .parameters import Bridge

__all__ = ["RayleighDamping", "bridge_rayleigh", "rayleigh_coefficients", "rayleigh_damping_ratio"]


class RayleighDamping(NamedTuple):
    """Rayleigh damping coefficients of C = alpha M + beta K.

    Parameters
    ----------
    alpha : float
        Mass-proportional coefficient [1/s].
    beta : float
        Stiffness-proportional coefficient [s].
    """

    alpha: float
    beta: float


def rayleigh_coefficients(
    damping_ratio: float, frequency_1: float, frequency_2: float
) -> RayleighDamping:
    """Rayleigh coefficients giving the same damping ratio at two frequencies.

    With C = alpha M + beta K the modal damping ratio is zeta(omega) = alpha / (2 omega) + beta
    omega / 2 (Clough and Penzien 1993, eq. 12-32). Setting zeta(omega_1) = zeta(omega_2) = zeta
    gives alpha = 2 zeta omega_1 omega_2 / (omega_1 + omega_2) and beta = 2 zeta / (omega_1 +
    omega_2).

    Parameters
    ----------
    damping_ratio : float
        Target damping ratio zeta [-], in [0, 1).
    frequency_1, frequency_2 : float
        The two frequencies [Hz], different.

    Returns
    -------
    RayleighDamping
        (alpha [1/s], beta [s]).
    """
    number("damping_ratio", damping_ratio, "-", "non_negative")
    if damping_ratio >= 1:
        raise ParameterError(f"damping_ratio must be < 1 [-], got {damping_ratio!r}")
    number("frequency_1", frequency_1, "Hz", "positive")
    number("frequency_2", frequency_2, "Hz", "positive")
    if frequency_1 == frequency_2:
        raise ParameterError(
            f"frequency_2 must differ from frequency_1 [Hz], got {frequency_2!r} twice"
        )
    omega_1, omega_2 = 2.0 * np.pi * frequency_1, 2.0 * np.pi * frequency_2
    alpha = 2.0 * damping_ratio * omega_1 * omega_2 / (omega_1 + omega_2)
    beta = 2.0 * damping_ratio / (omega_1 + omega_2)
    return RayleighDamping(float(alpha), float(beta))


def rayleigh_damping_ratio(
    alpha: float, beta: float, frequency: float | np.ndarray
) -> float | np.ndarray:
    """Modal damping ratio of Rayleigh damping at ``frequency``.

    zeta = alpha / (2 omega) + beta omega / 2 with omega = 2 pi f (Clough and Penzien 1993).

    Parameters
    ----------
    alpha : float
        Mass-proportional coefficient [1/s].
    beta : float
        Stiffness-proportional coefficient [s].
    frequency : float or numpy.ndarray
        Frequency [Hz], > 0.

    Returns
    -------
    float or numpy.ndarray
        Damping ratio [-].
    """
    number("alpha", alpha, "1/s", "non_negative")
    number("beta", beta, "s", "non_negative")
    frequencies = np.asarray(frequency, dtype=float)
    if not np.all(np.isfinite(frequencies)) or np.any(frequencies <= 0):
        raise ParameterError(f"frequency must be > 0 [Hz], got {frequency!r}")
    omega = 2.0 * np.pi * frequencies
    ratio = alpha / (2.0 * omega) + beta * omega / 2.0
    return float(ratio) if ratio.ndim == 0 else ratio


def bridge_rayleigh(bridge: Bridge, modes: BeamModes | None = None) -> RayleighDamping:
    """Rayleigh coefficients of ``bridge.damping``.

    Parameters
    ----------
    bridge : Bridge
        Its ``damping`` gives the ratio and either the two reference frequencies
        (``reference = "frequencies"``) or two 1-based mode numbers of our own model
        (``reference = "modes"``).
    modes : BeamModes, optional
        The beam's modes; required when ``reference = "modes"``.

    Returns
    -------
    RayleighDamping
        (alpha [1/s], beta [s]).

    Raises
    ------
    ParameterError
        For no beam bridge, no modes with ``reference = "modes"``, or a mode number beyond them.
    """
    if not isinstance(bridge, Bridge):
        raise ParameterError(f"bridge must be a railbridge Bridge, got {type(bridge).__name__}")
    damping = bridge.damping
    if damping.reference == "frequencies":
        frequency_1, frequency_2 = damping.frequencies
    else:
        if not isinstance(modes, BeamModes):
            raise ParameterError(
                "modes must be a BeamModes when bridge.damping.reference = 'modes', "
                f"got {type(modes).__name__}"
            )
        for mode in damping.modes:
            if not 1 <= mode <= modes.number_of_modes:
                raise ParameterError(
                    f"bridge.damping.modes must be in 1..{modes.number_of_modes} "
                    f"(computed modes) [-], got {damping.modes!r}"
                )
        frequency_1, frequency_2 = (float(modes.frequencies[n - 1]) for n in damping.modes)
    return rayleigh_coefficients(damping.damping_ratio, frequency_1, frequency_2)
