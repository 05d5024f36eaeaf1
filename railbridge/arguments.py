"""Checks of function arguments and parameter values: one home for every module's checks.

Each check returns the value in its checked form or raises
:class:`~railbridge.errors.ParameterError` with a message naming the argument, its value and its
unit, in one format throughout railbridge::

    time_step must be > 0 [s], got -0.001
    rail must be one of 'left', 'right', got 'rigth' (did you mean 'right'?)

Pure Python and numpy; every other module of railbridge may import it.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable
from typing import Any, Literal

import numpy as np

from .errors import ParameterError

__all__ = [
    "RANGE_CHECKS",
    "Check",
    "choice",
    "finite_array",
    "integer",
    "number",
    "range_text",
    "satisfies",
    "suggest",
]

Check = Literal["any", "positive", "non_negative", "fraction"]
"""The ranges a number can be checked against: finite, > 0, >= 0, [0, 1)."""

RANGE_CHECKS: dict[str, tuple[Any, str]] = {
    "any": (lambda v: True, "finite"),
    "positive": (lambda v: v > 0, "> 0"),
    "non_negative": (lambda v: v >= 0, ">= 0"),
    "fraction": (lambda v: 0 <= v < 1, "in [0, 1)"),
}
"""Each range check's test and its words in a message."""

SUGGESTION_CUTOFF = 0.6
"""Similarity (difflib ratio) above which a known name is suggested for a misspelt one [-]."""


def suggest(key: str, candidates: Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` for the known name closest to ``key``, or ``""``."""
    close = difflib.get_close_matches(
        str(key), [str(c) for c in candidates], n=1, cutoff=SUGGESTION_CUTOFF
    )
    return f" (did you mean {close[0]!r}?)" if close else ""


def is_number(value: Any) -> bool:
    """Whether ``value`` is a real number (an int or float, numpy's too; not a bool)."""
    return not isinstance(value, bool) and isinstance(value, int | float | np.integer | np.floating)


def satisfies(value: float, check: str) -> bool:
    """Whether a number is finite and within the range ``check`` (see :data:`Check`)."""
    test, _ = RANGE_CHECKS[check]
    return math.isfinite(value) and bool(test(value))


def range_text(check: str) -> str:
    """The words of a range check in a message (``"> 0"``)."""
    return RANGE_CHECKS[check][1]


def number(name: str, value: Any, unit: str, check: Check = "any") -> float:
    """A finite number within a range, as a float.

    Parameters
    ----------
    name : str
        The argument's name, as written in the message.
    value : object
        The value to check.
    unit : str
        Its unit, as written in the message (``"m/s"``, ``"-"``).
    check : {"any", "positive", "non_negative", "fraction"}
        The range.
    """
    if check not in RANGE_CHECKS:
        raise ParameterError(f"check must be one of {', '.join(map(repr, RANGE_CHECKS))}")
    if not is_number(value):
        raise ParameterError(f"{name} must be a number [{unit}], got {value!r}")
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite [{unit}], got {value!r}")
    if not satisfies(value, check):
        raise ParameterError(f"{name} must be {range_text(check)} [{unit}], got {value!r}")
    return float(value)


def integer(
    name: str,
    value: Any,
    unit: str = "-",
    minimum: int | None = None,
    maximum: int | None = None,
) -> int:
    """An integer (not a bool, not a float), at least ``minimum`` and at most ``maximum`` when
    given."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise ParameterError(f"{name} must be an integer [{unit}], got {value!r}")
    if minimum is not None and value < minimum:
        raise ParameterError(f"{name} must be >= {minimum} [{unit}], got {value!r}")
    if maximum is not None and value > maximum:
        raise ParameterError(f"{name} must be <= {maximum} [{unit}], got {value!r}")
    return int(value)


def finite_array(name: str, value: Any, unit: str) -> np.ndarray:
    """A new float array of finite numbers."""
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ParameterError(f"{name} must be numbers [{unit}], got {value!r}") from error
    if not np.all(np.isfinite(array)):
        raise ParameterError(f"{name} must be finite [{unit}]")
    return array


def choice(name: str, value: Any, allowed: Iterable[Any]) -> Any:
    """One of the ``allowed`` values, with a close-match suggestion for a misspelt one."""
    options = tuple(allowed)
    try:
        known = value in options
    except TypeError:  # an unhashable or incomparable value is not one of them
        known = False
    if not known:
        words = ", ".join(map(repr, options))
        hint = suggest(value, [str(o) for o in options]) if isinstance(value, str) else ""
        raise ParameterError(f"{name} must be one of {words}, got {value!r}{hint}")
    return value
