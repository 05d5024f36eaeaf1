"""Every code's impact coefficient for one span, side by side: NBR 7187, AREMA, EN 1991-2."""

from __future__ import annotations

from ..errors import ParameterError
from .arema import arema_concrete_impact, arema_steel_impact
from .en1991 import Maintenance, en1991_phi2, en1991_phi3, en1991_real_train_phi
from .nbr7187 import nbr7187_impact_coefficient

__all__ = [
    "IMPACT_CODES",
    "code_coefficients",
]

IMPACT_CODES = ("NBR 7187", "AREMA steel", "AREMA concrete", "EN 1991-2 Phi2", "EN 1991-2 Phi3")
"""The codes whose coefficient can multiply a quasi-static design's vertical loads (the keys of
:func:`code_coefficients` for any span)."""


def code_coefficients(
    span_length: float,
    *,
    speed: float | None = None,
    first_frequency: float | None = None,
    maintenance: Maintenance = "careful",
) -> dict[str, float]:
    """Every code's dynamic coefficient for a simply supported span, by code name.

    NBR 7187 (former) and the two AREMA factors multiply a real train's static effects; EN 1991-2
    Phi_2 and Phi_3 multiply Load Model 71's (listed for comparison only); the EN 1991-2 Annex C
    real-train factor is included when ``speed`` and ``first_frequency`` are given. The span is
    taken as the determinant length L_Phi.

    Parameters
    ----------
    span_length : float
        Span [m].
    speed : float, optional
        Train speed [m/s], for Annex C.
    first_frequency : float, optional
        First bending frequency of the deck [Hz], for Annex C.
    maintenance : {"careful", "standard"}
        Track maintenance for Annex C.

    Returns
    -------
    dict of str to float
        Code name to coefficient [-].
    """
    coefficients = {
        "NBR 7187": nbr7187_impact_coefficient(span_length),
        "AREMA steel": arema_steel_impact(span_length),
        "AREMA concrete": arema_concrete_impact(span_length),
        "EN 1991-2 Phi2": en1991_phi2(span_length),
        "EN 1991-2 Phi3": en1991_phi3(span_length),
    }
    if (speed is None) != (first_frequency is None):
        raise ParameterError(
            "speed and first_frequency must be given together (EN 1991-2 Annex C), got "
            f"speed={speed!r}, first_frequency={first_frequency!r}"
        )
    if speed is not None and first_frequency is not None:
        coefficients["EN 1991-2 Annex C"] = en1991_real_train_phi(
            speed, span_length, first_frequency, maintenance
        ).factor
    return coefficients
