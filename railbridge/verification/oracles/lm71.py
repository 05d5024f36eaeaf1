"""Load Model 71 written out (EN 1991-2 6.3.2, Figure 6.1) and placed by brute force, Phi3
written out (EN 1991-2 6.4.5.2, eq. 6.5), and the simply supported beam's influence lines it is
placed on: all apart from :mod:`railbridge.codes.lm71` and :mod:`railbridge.codes.en1991`."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy.integrate import quad

__all__ = [
    "LM71_CLEAR",
    "LM71_GROUP",
    "lm71_brute_force",
    "midspan_deflection_line",
    "phi3_written_out",
    "torsion_rotation_line",
]

LM71_GROUP = (-2.4, -0.8, 0.8, 2.4)
"""LM71's four forces about the group's centre [m] (EN 1991-2 Figure 6.1), written out."""
LM71_CLEAR = 3.2
"""From the group's centre to the start of its distributed load [m]."""
LM71_FORCE = 250e3
"""Each of the group's four forces [N]."""
LM71_DISTRIBUTED = 80e3
"""The distributed load on either side of the group [N/m]."""


def lm71_brute_force(line: Callable[[float], float], span: float, sign: float = 1.0) -> float:
    """The largest ``sign`` x effect of LM71 on a deck [0, span], by brute force.

    Parameters
    ----------
    line : callable
        The influence line: the effect of 1 N downward at x [m].
    span : float
        The deck's length [m].
    sign : float
        1 for the largest effect, -1 for the least.

    Returns
    -------
    float
        The effect [the line's unit times N].

    Notes
    -----
    LM71: 250 kN x 4 at 1.6 m, 80 kN/m on either side from 0.8 m outside. The group at 1 cm
    steps from wholly before the deck to wholly after it, the distributed load integrated by
    quad wherever it adds.
    """
    best = -math.inf
    for centre in np.arange(-LM71_CLEAR, span + LM71_CLEAR + 1e-9, 0.01):
        total = sign * sum(
            LM71_FORCE * line(centre + a) for a in LM71_GROUP if 0.0 <= centre + a <= span
        )
        for a, b in ((0.0, centre - LM71_CLEAR), (centre + LM71_CLEAR, span)):
            if b > a:
                total += (
                    LM71_DISTRIBUTED * quad(lambda x: max(sign * line(x), 0.0), a, b, limit=200)[0]
                )
        best = max(best, total)
    return sign * best


def phi3_written_out(length: float) -> float:
    """EN 1991-2 eq. (6.5), Phi3 = 2.16 / (sqrt(L) - 0.2) + 0.73 within [1, 2].

    Parameters
    ----------
    length : float
        The determinant length L_Phi [m].
    """
    return min(max(2.16 / (math.sqrt(length) - 0.2) + 0.73, 1.0), 2.0)


def midspan_deflection_line(a: float, span: float, bending: float) -> float:
    """The mid-span deflection of a simply supported Euler-Bernoulli beam under 1 N downward at
    ``a`` [m/N], a (3 L^2 - 4 a^2) / 48 E I for a <= L / 2, by symmetry beyond, zero off it.

    Parameters
    ----------
    a : float
        The load's position [m].
    span : float
        L [m].
    bending : float
        E I [N m^2].
    """
    a = min(a, span - a)
    return a * (3 * span**2 - 4 * a**2) / (48 * bending) if a >= 0 else 0.0


def torsion_rotation_line(
    x: float, a: float, span: float, torsion: float, eccentricity: float
) -> float:
    """The rotation at ``x`` of a bar held against twist at both ends, under an eccentric 1 N.

    1 N downward at ``a`` with the lever ``eccentricity`` e [rad/N]: -e x (L - a) / (G J L) for
    x <= a, -e a (L - x) / (G J L) beyond, zero for a load off the bar.

    Parameters
    ----------
    x, a : float
        The section and the load's position [m].
    span : float
        L [m].
    torsion : float
        G J [N m^2].
    eccentricity : float
        The load's distance from the bar's axis [m].
    """
    if not 0 <= a <= span:
        return 0.0
    return -eccentricity * (x * (span - a) if x <= a else a * (span - x)) / (torsion * span)
