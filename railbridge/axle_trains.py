"""Trains of moving axle loads: the codes' moving-force model (no vehicle dynamics).

A train is its axles' positions, measured from the first axle backwards, and their static loads.
The ten HSLM-A trains of EN 1991-2 are generated from their four parameters by the composition
rule of the standard's figure (:func:`hslm_a`).

Source of HSLM-A: EN 1991-2:2003, 6.4.6.1.1, Figure 6.12 and Table 6.3 (the universal dynamic
train HSLM-A; the brief's "Annex E, Table E.1" numbering). The parameters N (intermediate
coaches), D (coach length), d (bogie axle spacing) and P (point force) below, and the rule, agree
in six public implementations (recorded in ``shared/CODES.md``); the rule: a power car with axles
at 0, 3, 14 and 17 m, 3.525 m to the end coach's outer bogie (axles d apart), N + 1 shared
(Jacobs) bogies of two axles d apart with their centres D apart, the first at 18.7625 + D from
the head, and the rear half the mirror image of the front: 2 N + 14 axles over
37.525 + (N + 2) D m, all of load P.

Pure numpy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .arguments import integer, number
from .errors import ParameterError

__all__ = [
    "HSLM_A",
    "HSLM_A_SOURCE",
    "AxleTrain",
    "hslm_a",
    "hslm_a_trains",
    "hslm_resonant_speeds",
]

HSLM_A: dict[int, tuple[int, float, float, float]] = {
    1: (18, 18.0, 2.0, 170e3),
    2: (17, 19.0, 3.5, 200e3),
    3: (16, 20.0, 2.0, 180e3),
    4: (15, 21.0, 3.0, 190e3),
    5: (14, 22.0, 2.0, 170e3),
    6: (13, 23.0, 2.0, 180e3),
    7: (13, 24.0, 2.0, 190e3),
    8: (12, 25.0, 2.5, 190e3),
    9: (11, 26.0, 2.0, 210e3),
    10: (11, 27.0, 2.0, 210e3),
}
"""HSLM-A1 ... A10: (N intermediate coaches [-], D coach length [m], d bogie axle spacing [m],
P point force [N]) (EN 1991-2:2003 Table 6.3)."""
HSLM_A_SOURCE = "EN 1991-2:2003, 6.4.6.1.1, Figure 6.12 and Table 6.3 (HSLM-A)"
POWER_CAR_AXLES = (0.0, 3.0, 14.0, 17.0)
"""A power car's axles from the train's head [m] (Figure 6.12)."""
POWER_CAR_TO_END_COACH = 3.525
"""From the power car's last axle to the end coach's first [m] (Figure 6.12)."""


@dataclass(frozen=True)
class AxleTrain:
    """A train of moving axle loads.

    Parameters
    ----------
    name : str
    positions : numpy.ndarray
        (n_axles,) each axle's distance behind the first axle, ascending, the first 0 [m].
    loads : numpy.ndarray
        (n_axles,) each axle's static load, downward, > 0 [N].
    source : str
        Where the train comes from.
    """

    name: str
    positions: np.ndarray
    loads: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        positions = np.array(self.positions, dtype=float)
        loads = np.array(self.loads, dtype=float)
        where = f"train {self.name!r}"
        if positions.ndim != 1 or positions.size < 1 or positions.shape != loads.shape:
            raise ParameterError(
                f"{where}: positions and loads must be two lists of the same length (one per "
                f"axle), got {positions.shape} and {loads.shape}"
            )
        if not (np.all(np.isfinite(positions)) and np.all(np.isfinite(loads))):
            raise ParameterError(f"{where}: positions [m] and loads [N] must be finite")
        if positions[0] != 0.0 or np.any(np.diff(positions) < 0.0):
            raise ParameterError(
                f"{where}: positions must start at 0 (the first axle) and not decrease [m], got "
                f"{positions[:4].tolist()}..."
            )
        if np.any(loads <= 0.0):
            raise ParameterError(f"{where}: axle loads must be > 0 [N]")
        for value in (positions, loads):
            value.setflags(write=False)
        object.__setattr__(self, "positions", positions)
        object.__setattr__(self, "loads", loads)

    @property
    def number_of_axles(self) -> int:
        return int(self.positions.size)

    @property
    def length(self) -> float:
        """From the first axle to the last [m]."""
        return float(self.positions[-1])

    @property
    def total_load(self) -> float:
        """[N]."""
        return float(self.loads.sum())


def hslm_a(number_: int) -> AxleTrain:
    """HSLM-A1 ... A10 (see the module docstring).

    Parameters
    ----------
    number_ : int
        1 ... 10.
    """
    index = integer("number", number_, minimum=1)
    if index not in HSLM_A:
        raise ParameterError(f"HSLM-A number must be 1 to 10 [-], got {number_!r}")
    coaches, coach, spacing, force = HSLM_A[index]
    front = list(POWER_CAR_AXLES)
    end_coach = POWER_CAR_AXLES[-1] + POWER_CAR_TO_END_COACH
    front += [end_coach, end_coach + spacing]
    first_centre = POWER_CAR_AXLES[-1] + POWER_CAR_TO_END_COACH / 2 + coach
    shared = [
        first_centre + k * coach + side * spacing / 2
        for k in range(coaches + 1)
        for side in (-1.0, 1.0)
    ]
    length = 2 * (POWER_CAR_AXLES[-1] + POWER_CAR_TO_END_COACH / 2) + (coaches + 2) * coach
    rear = [length - x for x in reversed(front)]
    positions = np.array(front + shared + rear)
    return AxleTrain(
        name=f"HSLM-A{index}",
        positions=positions,
        loads=np.full(positions.size, force),
        source=HSLM_A_SOURCE,
    )


def hslm_a_trains() -> tuple[AxleTrain, ...]:
    """The ten HSLM-A trains, A1 first."""
    return tuple(hslm_a(k) for k in sorted(HSLM_A))


def hslm_resonant_speeds(
    number_: int, first_frequency: float, orders: tuple[int, ...] = (1, 2, 3, 4)
) -> np.ndarray:
    """EN 1991-2, 6.4.6 (eq. 6.9): the resonant speeds v_i = n_0 D / i of HSLM-A``number_``,
    its coaches' length D the regular spacing of its axle groups [m/s].

    Parameters
    ----------
    number_ : int
        1 ... 10.
    first_frequency : float
        n_0, the span's first bending frequency [Hz].
    orders : tuple of int
        i [-].
    """
    hslm_a(number_)
    frequency = number("first_frequency", first_frequency, "Hz", "positive")
    coach = HSLM_A[number_][1]
    if not orders or any(not isinstance(i, int) or i < 1 for i in orders):
        raise ParameterError(f"orders must be integers >= 1 [-], got {orders!r}")
    return np.array([frequency * coach / i for i in orders])
