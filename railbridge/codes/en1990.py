"""EN 1990:2002/A1:2005 Annex A2: the serviceability limits and checks of a railway bridge.

The limits (deck acceleration A2.4.4.2.1, deflection A2.4.4.2.3, passenger comfort A2.4.4.3, the
frequency up to which deck accelerations are counted) and the checks that judge a dynamic result
against them. Each check returns a :class:`CheckResult`: the value, the limit, whether it passes
and the clause. Every check of a run is made from its peaks by :func:`design_checks`. A check
that cannot apply (no vehicle body has the role ``"carbody"``, so there is no passenger to be
comfortable) is returned as not applicable, with the reason.

The deflection limit L / 600 is stated for Load Model 71 times Phi; applied to a real train's
dynamic deflection (the deck's own weight taken out) it is an indication, not the code's check.
Pure functions, SI units.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from ..arguments import choice, number
from ..errors import ParameterError

__all__ = [
    "CheckResult",
    "check_carbody_acceleration",
    "check_deck_acceleration",
    "check_deflection",
    "comfort_level",
    "comfort_not_applicable",
    "design_checks",
    "TRACK_FORMS",
    "en1990_comfort_levels",
    "en1990_deck_acceleration_limit",
    "en1990_deflection_limit",
]

EN1990_DECK_ACCELERATION_LIMITS = {"ballasted": 3.5, "direct": 5.0}
"""A2.4.4.2.1: peak deck vertical acceleration limits by track form [m/s^2]."""
EN1990_COMFORT_LEVELS = {"very good": 1.0, "good": 1.3, "acceptable": 2.0}
"""A2.4.4.3: vertical carbody acceleration of each comfort level [m/s^2], best level first."""
EN1990_DEFLECTION_RATIO = 600.0
"""A2.4.4.2.3: the maximum vertical deflection is L / 600 [-]."""
Track = Literal["ballasted", "direct"]
TRACK_FORMS = ("ballasted", "direct")
"""Track forms of EN 1990 A2.4.4.2.1."""


def en1990_deck_acceleration_limit(track: Track = "ballasted") -> float:
    """EN 1990 A2.4.4.2.1: peak vertical deck acceleration limit.

    3.5 m/s^2 on a ballasted track, 5.0 m/s^2 on a direct-fastened track, counting frequencies
    up to max(30 Hz, 1.5 f_1, f_3).

    Parameters
    ----------
    track : {"ballasted", "direct"}
        Track form.

    Returns
    -------
    float
        Limit [m/s^2].
    """
    choice("track", track, TRACK_FORMS)
    return EN1990_DECK_ACCELERATION_LIMITS[track]


def en1990_comfort_levels() -> dict[str, float]:
    """EN 1990 A2.4.4.3: vertical carbody acceleration of each passenger-comfort level.

    1.0 m/s^2 very good, 1.3 m/s^2 good, 2.0 m/s^2 acceptable (the level names as the project's
    record of the code gives them).

    Returns
    -------
    dict of str to float
        Level name to its acceleration limit [m/s^2], best level first (a new dict).
    """
    return dict(EN1990_COMFORT_LEVELS)


def en1990_deflection_limit(span_length: float) -> float:
    """EN 1990 A2.4.4.2.3: maximum total vertical deflection L / 600.

    Under Load Model 71 times Phi (and SW/0 where relevant), measured along any track. Holds for
    span_length > 0.

    Parameters
    ----------
    span_length : float
        Span L [m].

    Returns
    -------
    float
        Deflection limit [m] (a magnitude).
    """
    return number("span_length", span_length, "m", "positive") / EN1990_DEFLECTION_RATIO


EN1990_ACCELERATION_FREQUENCY = 30.0
"""EN 1990 A2.4.4.2.1(4): deck accelerations are counted up to at least this frequency [Hz]."""
EN1990_FIRST_MODE_FACTOR = 1.5
"""... and up to 1.5 times the first vertical bending frequency."""


def en1990_acceleration_frequency(vertical_bending_frequencies: np.ndarray) -> float:
    """EN 1990 A2.4.4.2.1(4): the highest frequency to count in the deck's acceleration [Hz].

    max(30 Hz, 1.5 f_1, f_3), f_i the deck's vertical bending frequencies.

    Parameters
    ----------
    vertical_bending_frequencies : numpy.ndarray
        The deck's vertical bending frequencies, ascending [Hz], > 0 (at least the first).

    Returns
    -------
    float
        The counting frequency [Hz].

    Raises
    ------
    ParameterError
        For no frequency or one that is not positive.
    """
    values = np.asarray(vertical_bending_frequencies, dtype=float)
    if values.size < 1 or not np.all(values > 0):
        raise ParameterError(
            f"vertical_bending_frequencies must be > 0 [Hz], at least one, got {values!r}"
        )
    third = float(values[2]) if values.size > 2 else 0.0
    return max(EN1990_ACCELERATION_FREQUENCY, EN1990_FIRST_MODE_FACTOR * float(values[0]), third)


@dataclass(frozen=True, slots=True)
class CheckResult:
    """The outcome of one design check.

    Parameters
    ----------
    name : str
        What is checked.
    value : float or None
        The checked magnitude [unit]; None when the check does not apply.
    limit : float
        Its limit [unit].
    unit : str
        Unit of value and limit.
    passed : bool or None
        Whether value <= limit; None when the check does not apply.
    clause : str
        The code clause of the limit.
    note : str
        Why the check does not apply, or a caveat ("" if none).
    """

    name: str
    value: float | None
    limit: float
    unit: str
    passed: bool | None
    clause: str
    note: str = ""

    @property
    def applies(self) -> bool:
        """Whether the check could be made."""
        return self.passed is not None


def _magnitude(name: str, value: float, unit: str) -> float:
    return abs(number(name, value, unit))


def check_deck_acceleration(peak_acceleration: float, track: Track = "ballasted") -> CheckResult:
    """Peak deck vertical acceleration against EN 1990 A2.4.4.2.1 (3.5 or 5.0 m/s^2).

    Parameters
    ----------
    peak_acceleration : float
        Peak vertical deck acceleration (its magnitude is used) [m/s^2].
    track : {"ballasted", "direct"}
        Track form.
    """
    value = _magnitude("peak_acceleration", peak_acceleration, "m/s^2")
    limit = en1990_deck_acceleration_limit(track)
    return CheckResult(
        name=f"deck vertical acceleration ({track} track)",
        value=value,
        limit=limit,
        unit="m/s^2",
        passed=value <= limit,
        clause="EN 1990 A2.4.4.2.1",
    )


def check_deflection(maximum_deflection: float, span_length: float) -> CheckResult:
    """Vertical deflection due to traffic against L / 600 (EN 1990 A2.4.4.2.3).

    Parameters
    ----------
    maximum_deflection : float
        Largest vertical deflection due to the train, without the deck's own weight (its
        magnitude is used) [m].
    span_length : float
        Span L [m].
    """
    value = _magnitude("maximum_deflection", maximum_deflection, "m")
    limit = en1990_deflection_limit(span_length)
    return CheckResult(
        name="vertical deflection due to traffic",
        value=value,
        limit=limit,
        unit="m",
        passed=value <= limit,
        clause="EN 1990 A2.4.4.2.3 (stated for LM71 x Phi)",
    )


def comfort_level(peak_acceleration: float) -> str | None:
    """The best EN 1990 A2.4.4.3 comfort level a peak carbody acceleration reaches.

    Parameters
    ----------
    peak_acceleration : float
        Peak vertical carbody acceleration (its magnitude is used) [m/s^2].

    Returns
    -------
    str or None
        ``"very good"``, ``"good"`` or ``"acceptable"``; None beyond the acceptable level.
    """
    value = _magnitude("peak_acceleration", peak_acceleration, "m/s^2")
    for level, limit in en1990_comfort_levels().items():
        if value <= limit:
            return level
    return None


def check_carbody_acceleration(peak_acceleration: float, level: str = "very good") -> CheckResult:
    """Peak vertical carbody acceleration against an EN 1990 A2.4.4.3 comfort level.

    Parameters
    ----------
    peak_acceleration : float
        Peak vertical carbody acceleration (its magnitude is used) [m/s^2].
    level : {"very good", "good", "acceptable"}
        The comfort level required (1.0, 1.3, 2.0 m/s^2).
    """
    levels = en1990_comfort_levels()
    choice("level", level, levels)
    value = _magnitude("peak_acceleration", peak_acceleration, "m/s^2")
    limit = levels[level]
    return CheckResult(
        name=f"carbody vertical acceleration ({level} comfort)",
        value=value,
        limit=limit,
        unit="m/s^2",
        passed=value <= limit,
        clause=COMFORT_CLAUSE,
    )


COMFORT_CLAUSE = "EN 1990 A2.4.4.3"
"""The clause of the passenger-comfort check."""


def comfort_not_applicable(level: str, reason: str) -> CheckResult:
    """The comfort check of a run whose vehicles carry no passengers (or no carbody)."""
    levels = en1990_comfort_levels()
    choice("level", level, levels)
    return CheckResult(
        name=f"carbody vertical acceleration ({level} comfort)",
        value=None,
        limit=levels[level],
        unit="m/s^2",
        passed=None,
        clause=COMFORT_CLAUSE,
        note=f"not applicable: {reason}",
    )


def design_checks(
    *,
    deck_acceleration: float,
    deflection: np.ndarray,
    self_weight_deflection: float,
    span_length: float,
    carbody_acceleration: float | None,
    track: Track = "ballasted",
    comfort: str = "very good",
    no_carbody_reason: str = "no vehicle body has the role 'carbody'",
) -> tuple[CheckResult, ...]:
    """The serviceability checks of a dynamic run, from its peaks.

    Parameters
    ----------
    deck_acceleration : float
        Peak vertical deck acceleration, counted up to the EN 1990 cutoff [m/s^2].
    deflection : numpy.ndarray
        Mid-span vertical displacement history, the self weight's included [m].
    self_weight_deflection : float
        The deck's own-weight mid-span displacement contained in it, taken out before the
        deflection check (negative downwards; 0 if the history excludes it) [m]; e.g.
        ``QuasiStaticResult.self_weight["vertical displacement midspan"]``.
    span_length : float
        Span [m].
    carbody_acceleration : float or None
        Peak vertical carbody acceleration [m/s^2]; None when no body is a carbody: the comfort
        check is then returned as not applicable.
    track : {"ballasted", "direct"}
        Track form, for the deck acceleration.
    comfort : {"very good", "good", "acceptable"}
        Comfort level required of the carbody acceleration.
    no_carbody_reason : str
        Why there is no carbody acceleration, for the not-applicable check.

    Returns
    -------
    tuple of CheckResult
        Deck acceleration, deflection and carbody acceleration.
    """
    weight = number("self_weight_deflection", self_weight_deflection, "m")
    history = np.asarray(deflection, dtype=float)
    if history.ndim != 1 or history.size == 0:
        raise ParameterError(f"deflection must be a history (n_t,) [m], got {history.shape}")
    traffic = float(np.max(np.abs(history - weight)))
    comfort_check = (
        comfort_not_applicable(comfort, no_carbody_reason)
        if carbody_acceleration is None
        else check_carbody_acceleration(carbody_acceleration, comfort)
    )
    return (
        check_deck_acceleration(deck_acceleration, track),
        check_deflection(traffic, span_length),
        comfort_check,
    )
