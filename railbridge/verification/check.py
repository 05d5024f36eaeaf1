"""A check of the verification manual, a section of it, and the two ways a check is built."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeAlias

import numpy as np

__all__ = ["Check", "Section", "of_peak_check", "relative_check"]

Curves: TypeAlias = dict[str, tuple[np.ndarray, np.ndarray]]
"""A section's figure: each curve's label to its (x, y)."""


@dataclass(frozen=True)
class Check:
    """One comparison.

    Parameters
    ----------
    name : str
        What is compared.
    measured, expected : float
        railbridge's number and the reference's [unit].
    unit : str
    error : float
        The compared measure (see ``measure``).
    tolerance : float
        The largest ``error`` that passes.
    measure : str
        How ``error`` is taken: ``"relative"`` |measured - expected| / |expected|,
        ``"of peak"`` the largest difference over a history relative to the reference's peak,
        ``"order"`` |observed order - expected order|, ``"of range"`` the largest difference over
        histories relative to their dynamic range, ``"absolute"`` in the check's unit.
    known : str
        For a difference found, explained and kept (the tests mark it an expected failure): why.
        Such a check still fails its tolerance; the manual says so, with the reason.
    """

    name: str
    measured: float
    expected: float
    unit: str
    error: float
    tolerance: float
    measure: str = "relative"
    known: str = ""

    @property
    def passed(self) -> bool:
        return bool(self.error <= self.tolerance)

    @property
    def status(self) -> str:
        """``"pass"``, ``"known difference"`` (failing, explained) or ``"FAIL"``."""
        if self.passed:
            return "pass"
        return "known difference" if self.known else "FAIL"


@dataclass(frozen=True)
class Section:
    """A group of checks against one reference.

    Parameters
    ----------
    title : str
    reference : str
        The independent reference, with its source.
    run : callable
        Computes the checks, and the figure's curves (label to (x, y)) when it has one.
    tolerance_note : str
        The tolerances, each with its reason.
    figure : str or None
        Axis labels of the figure, "x label|y label".
    """

    title: str
    reference: str
    run: Callable[[], tuple[list[Check], Curves]]
    tolerance_note: str
    figure: str | None = None


def relative_check(
    name: str, measured: float, expected: float, unit: str, tolerance: float
) -> Check:
    """A check of |measured - expected| / |expected| against ``tolerance``."""
    error = abs(measured - expected) / abs(expected)
    return Check(name, float(measured), float(expected), unit, float(error), tolerance)


def of_peak_check(
    name: str, history: np.ndarray, reference: np.ndarray, unit: str, tolerance: float
) -> Check:
    """A check of a history against a reference history: the largest difference relative to the
    reference's peak, both shown at the reference's peak."""
    peak = float(np.max(np.abs(reference)))
    index = int(np.argmax(np.abs(reference)))
    error = float(np.max(np.abs(np.asarray(history) - np.asarray(reference))) / peak)
    return Check(
        name, float(history[index]), float(reference[index]), unit, error, tolerance, "of peak"
    )
