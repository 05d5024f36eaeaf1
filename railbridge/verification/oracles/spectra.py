"""The published track spectra written out, apart from :mod:`railbridge.track.spectra`, and
their integral over a band of wavelengths by quadrature."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from scipy.integrate import quad

__all__ = ["PUBLISHED_FRA", "band_quadrature", "published_fra", "published_german"]

PUBLISHED_FRA = {5: (0.2095, 0.0762, 0.8209, 0.8245), 6: (0.0339, 0.0339, 0.4380, 0.8245)}
"""FRA classes 5 and 6 as published (Garg and Dukkipati 1984, after Hamid and Yang 1981):
A_v, A_a [cm^2 rad/m], Omega_s, Omega_c [rad/m]; k = 0.25."""


def published_fra(track_class: int, component: str, omega: Any) -> Any:
    """The FRA spectrum of a class as published.

    Parameters
    ----------
    track_class : int
        5 or 6.
    component : str
        ``"vertical profile"``, ``"alignment"``, ``"cross level"`` or ``"gauge"``.
    omega : float or numpy.ndarray
        The spatial angular frequency [rad/m].

    Returns
    -------
    float or numpy.ndarray
        The PSD [m^2/(rad/m)]: cm^2/(rad/m) x 1e-4; the gauge as the cross level (the
        textbooks' convention).
    """
    a_v, a_a, o_s, o_c = PUBLISHED_FRA[track_class]
    k = 0.25
    if component in ("vertical profile", "alignment"):
        a = a_v if component == "vertical profile" else a_a
        cm2 = k * a * o_c**2 / (omega**2 * (omega**2 + o_c**2))
    else:
        cm2 = 4 * k * a_v * o_c**2 / ((omega**2 + o_c**2) * (omega**2 + o_s**2))
    return cm2 * 1e-4


def published_german(level: str, component: str, omega: Any) -> Any:
    """The German spectrum as published (Zhai, Vehicle-Track Coupled Dynamics, 2020, Table 3.2:
    A in m^2 rad/m, Omega in rad/m).

    Parameters
    ----------
    level : str
        ``"low"`` or ``"high"`` interference.
    component : str
        ``"vertical profile"``, ``"alignment"``, ``"cross level"`` or ``"gauge"``.
    omega : float or numpy.ndarray
        The spatial angular frequency [rad/m].

    Returns
    -------
    float or numpy.ndarray
        The PSD [m^2/(rad/m)]; the cross level's angle times (2 b)^2 as the rails' height
        difference, b = 0.75 m.
    """
    a_v, a_a, a_g = {"low": (4.032e-7, 2.119e-7, 0.532e-7), "high": (10.80e-7, 6.125e-7, 1.032e-7)}[
        level
    ]
    o_c, o_r, o_s, b = 0.8246, 0.0206, 0.4380, 0.75
    base = o_c**2 / ((omega**2 + o_r**2) * (omega**2 + o_c**2))
    twist = base * omega**2 / (omega**2 + o_s**2)
    return {
        "vertical profile": a_v * base,
        "alignment": a_a * base,
        "cross level": (2 * b) ** 2 * a_v / b**2 * twist,
        "gauge": a_g * twist,
    }[component]


def band_quadrature(density: Callable[[float], float], band: tuple[float, float]) -> float:
    """The integral of a PSD over a band of wavelengths, by ``scipy.integrate.quad`` on Omega
    split at the spectra's corners.

    Parameters
    ----------
    density : callable
        The PSD of Omega [m^2/(rad/m)].
    band : (float, float)
        The shortest and the longest wavelength [m].

    Returns
    -------
    float
        The variance in the band [m^2].
    """
    low, high = 2 * math.pi / band[1], 2 * math.pi / band[0]
    corners = [p for p in (0.0206, 0.438, 0.6046, 0.8209, 0.8246, 1.0) if low < p < high]
    points = sorted({low, high, *corners})
    return sum(
        quad(density, a, b, limit=400, epsrel=1e-11)[0]
        for a, b in zip(points, points[1:], strict=False)
    )
