"""AREMA *Manual for Railway Engineering*: the impact of chapters 15 (steel) and 8 (concrete).

AREMA works in feet: metres are converted once, at the top of each function, with :data:`FOOT`.
Pure functions, SI units at the interface.
"""

from __future__ import annotations

import math

from ..arguments import number

__all__ = [
    "FOOT",
    "arema_concrete_impact",
    "arema_steel_impact",
]

FOOT = 0.3048
"""One international foot [m]; AREMA's lengths are in feet."""

PERCENT = 100.0
"""Percent per unit [-]."""

AREMA_STEEL_BREAK_LENGTH_FEET = 80.0
"""Chapter 15: span at which the impact formula changes [ft]."""
AREMA_CONCRETE_SHORT_LIMIT_FEET = 14.0
"""Chapter 8: spans up to this length take the short-span impact [ft]."""
AREMA_CONCRETE_LONG_LIMIT_FEET = 127.0
"""Chapter 8: spans beyond this length take the long-span impact [ft]."""
AREMA_CONCRETE_SHORT_IMPACT_PERCENT = 60.0
"""Chapter 8: impact of spans up to 14 ft [%]."""
AREMA_CONCRETE_LONG_IMPACT_PERCENT = 20.0
"""Chapter 8: impact of spans beyond 127 ft [%]."""


def arema_steel_impact(span_length: float) -> float:
    """AREMA chapter 15 (steel spans) impact factor, rolling equipment without hammer blow.

    With L in feet: I = 40 - 3 L^2 / 1600 [%] for L < 80 ft, I = 16 + 600 / (L - 30) [%] for
    L >= 80 ft; the two agree at 80 ft, 28 %. The paper's 36 m = 118.11 ft gives 22.81 %, its
    1.228.
    Only the vertical effect: the full rule adds a rocking effect of 100 / S [%] (S the distance
    between girder centres) and takes 90 % of the sum for ballasted decks. Holds for
    span_length > 0.

    Parameters
    ----------
    span_length : float
        Span length [m] (converted to feet here).

    Returns
    -------
    float
        The factor 1 + I / 100 on the static live load [-].
    """
    span_feet = number("span_length", span_length, "m", "positive") / FOOT
    if span_feet < AREMA_STEEL_BREAK_LENGTH_FEET:
        percent = 40.0 - 3.0 * span_feet**2 / 1600.0
    else:
        percent = 16.0 + 600.0 / (span_feet - 30.0)
    return 1.0 + percent / PERCENT


def arema_concrete_impact(span_length: float) -> float:
    """AREMA chapter 8 (concrete structures) impact factor (clause text to confirm).

    With L in feet: I = 225 / sqrt(L) [%] for 14 < L <= 127 ft, 60 % for L <= 14 ft, 20 % for
    L > 127 ft; 1.207 at 36 m. The rule is to confirm: it was not checked against the clause
    text, which could not be opened. Holds for span_length > 0.

    Parameters
    ----------
    span_length : float
        Span length [m] (converted to feet here).

    Returns
    -------
    float
        The factor 1 + I / 100 [-].
    """
    span_feet = number("span_length", span_length, "m", "positive") / FOOT
    if span_feet <= AREMA_CONCRETE_SHORT_LIMIT_FEET:
        percent = AREMA_CONCRETE_SHORT_IMPACT_PERCENT
    elif span_feet <= AREMA_CONCRETE_LONG_LIMIT_FEET:
        percent = 225.0 / math.sqrt(span_feet)
    else:
        percent = AREMA_CONCRETE_LONG_IMPACT_PERCENT
    return 1.0 + percent / PERCENT
