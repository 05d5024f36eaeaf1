"""The former ABNT NBR 7187 (railway bridges): the impact coefficient and the lateral force.

The impact coefficient is the paper's Eq. 3. Pure functions, SI units; an argument outside a
formula's range raises :class:`~railbridge.errors.ParameterError` naming it.
"""

from __future__ import annotations

import math

from ..arguments import number

__all__ = [
    "nbr7187_impact_coefficient",
    "nbr7187_lateral_force",
]

NBR7187_MINIMUM_IMPACT = 1.2
"""Lower bound of the NBR 7187 impact coefficient [-]."""
NBR7187_LATERAL_FRACTION = 0.20
"""NBR 7187 lateral force as a fraction of the heaviest axle load [-]."""


def nbr7187_impact_coefficient(span_length: float) -> float:
    """Impact coefficient of the former NBR 7187 for railway bridges.

    phi = 0.001 (1600 - 60 sqrt(l) + 2.25 l) >= 1.2, l the theoretical span [m]: the paper's
    Eq. (3), 1.321 at 36 m. The formula has its minimum, exactly 1.2, at sqrt(l) = 60 / (2 x 2.25),
    l = 177.8 m, and grows again beyond it; the text as recorded gives no upper limit of span.
    Holds for span_length > 0.

    Parameters
    ----------
    span_length : float
        Theoretical span l [m].

    Returns
    -------
    float
        Impact coefficient phi [-], applied to the vertical train loads.
    """
    span = number("span_length", span_length, "m", "positive")
    value = 0.001 * (1600.0 - 60.0 * math.sqrt(span) + 2.25 * span)
    return max(value, NBR7187_MINIMUM_IMPACT)


def nbr7187_lateral_force(heaviest_axle_load: float) -> float:
    """Lateral (nosing) force of the former NBR 7187: 20 % of the heaviest axle load.

    Horizontal, normal to the track, at the top of the rail (clause number to confirm: the
    clause text could not be opened). Holds for a load > 0.

    Parameters
    ----------
    heaviest_axle_load : float
        Static load of the heaviest axle [N].

    Returns
    -------
    float
        Lateral force magnitude [N].
    """
    load = number("heaviest_axle_load", heaviest_axle_load, "N", "positive")
    return NBR7187_LATERAL_FRACTION * load
