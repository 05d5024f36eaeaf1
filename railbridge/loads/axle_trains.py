"""Trains of moving axle loads: the codes' moving-force model (no vehicle dynamics).

A train is its axles' positions, measured from the first axle backwards, and their static loads.
The ten HSLM-A trains of EN 1991-2 are generated from their four parameters by the composition
rule of the standard's figure (:func:`hslm_a`).

Source of HSLM-A: EN 1991-2:2003, 6.4.6.1.1, Figure 6.12 and Table 6.3 (the universal dynamic
train HSLM-A; some summaries number it Annex E, Table E.1). The parameters N (intermediate
coaches), D (coach length), d (bogie axle spacing) and P (point force) below, and the rule, were
read from open implementations of the standard's tables, not from its printed text. They agree
with the axle lists of UPM's caldintav v3.0 (github.com/khanh-nguyen-gia/caldintav) and of
SincBridgeDynamics.jl (github.com/antonioaro/SincBridgeDynamics.jl, ``src/TRAIN_MODELS.jl``);
``tests/test_hslm.py`` compares A1's axles and every train's length with them.

The rule: a power car with axles at 0, 3, 14 and 17 m, then 3.525 m to the end coach's outer bogie
(axles d apart). Then N + 1 shared (Jacobs) bogies of two axles d apart, their centres D apart,
the first at 18.7625 + D from the head. The rear half is the mirror image of the front: 2 N + 14
axles over 37.525 + (N + 2) D m, all of load P.

HSLM-B (:func:`hslm_b`, for simply supported spans under 7 m, EN 1991-2 6.4.6.1.1(2) and Table
6.4): N point forces of 170 kN at a uniform spacing d. The standard gives N and d as curves
against the span in a figure whose values railbridge does not carry (no source available to us
reproduced them): the caller gives both, read from the standard.

Real trains are files in ``models/axle_trains/`` (:func:`load_axle_train`), each citing its
source in ``[meta]``: groups of axles that follow one another (``[[group]]``: ``axles`` from the
group's first axle [m], ``load`` or ``loads`` [N], repeated ``count`` times every ``pitch`` [m],
``gap`` [m] to the next group's first axle).

Numpy and the parameter files.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..arguments import integer, number
from ..errors import ParameterError
from ..parameters.catalogue import read_toml, resolve
from ..parameters.schema import Meta, Parameters, build_table, quantity_field, warn_unused

__all__ = [
    "HSLM_A",
    "HSLM_A_SOURCE",
    "HSLM_B_FORCE",
    "HSLM_B_SOURCE",
    "AxleGroup",
    "AxleTrain",
    "hslm_a",
    "hslm_a_trains",
    "hslm_b",
    "hslm_resonant_speeds",
    "load_axle_train",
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
HSLM_B_FORCE = 170e3
"""HSLM-B's point force [N] (EN 1991-2:2003 6.4.6.1.1(2))."""
HSLM_B_SOURCE = (
    "EN 1991-2:2003, 6.4.6.1.1(2) and Table 6.4 (HSLM-B: N point forces of 170 kN at a uniform "
    "spacing d; N and d read by the user from the standard's figure for the span)"
)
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
    regular_length : float, optional
        The regular spacing of its axle groups (HSLM-A's coach length D, HSLM-B's spacing d)
        [m]: its resonant speeds are v_i = n_0 regular_length / i (EN 1991-2 eq. 6.9), around
        which a check refines its speeds; None for a train without one.
    """

    name: str
    positions: np.ndarray
    loads: np.ndarray
    source: str = ""
    regular_length: float | None = None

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
        if self.regular_length is not None:
            number(f"{where}: regular_length", self.regular_length, "m", "positive")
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

    def resonant_speeds(
        self, first_frequency: float, orders: tuple[int, ...] = (1, 2, 3, 4)
    ) -> np.ndarray:
        """EN 1991-2, 6.4.6 (eq. 6.9): v_i = n_0 lambda / i, lambda the train's
        :attr:`regular_length` [m/s] (empty for a train without one).

        Parameters
        ----------
        first_frequency : float
            n_0, the span's first bending frequency [Hz].
        orders : tuple of int
            i [-].
        """
        frequency = number("first_frequency", first_frequency, "Hz", "positive")
        if not orders or any(not isinstance(i, int) or i < 1 for i in orders):
            raise ParameterError(f"orders must be integers >= 1 [-], got {orders!r}")
        if self.regular_length is None:
            return np.array([])
        return np.array([frequency * self.regular_length / i for i in orders])


def hslm_a(number_: int) -> AxleTrain:
    """HSLM-A1 ... A10 of EN 1991-2 6.4.6.1.1, by the rule of the module docstring.

    Parameters
    ----------
    number_ : int
        1 ... 10.

    Returns
    -------
    AxleTrain

    Raises
    ------
    ParameterError
        For a number outside 1 ... 10.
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
        regular_length=coach,
    )


def hslm_b(number_of_forces: int, spacing: float) -> AxleTrain:
    """HSLM-B: ``number_of_forces`` point forces of 170 kN, ``spacing`` apart.

    N and d are read by the caller from the standard's figure for the span (see the module
    docstring).

    Parameters
    ----------
    number_of_forces : int
        N [-], >= 1.
    spacing : float
        d [m], > 0.

    Returns
    -------
    AxleTrain
    """
    count = integer("HSLM-B number_of_forces", number_of_forces, minimum=1)
    distance = number("HSLM-B spacing", spacing, "m", "positive")
    positions = distance * np.arange(count, dtype=float)
    return AxleTrain(
        name=f"HSLM-B (N = {count}, d = {distance:g} m)",
        positions=positions,
        loads=np.full(count, HSLM_B_FORCE),
        source=HSLM_B_SOURCE,
        regular_length=distance,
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
    return hslm_a(number_).resonant_speeds(first_frequency, orders)


@dataclass(frozen=True, slots=True)
class AxleGroup(Parameters):
    """Axles that follow one another in a train file (``[[group]]``).

    Parameters
    ----------
    axles : tuple of float
        Positions from the group's first axle, ascending, the first 0 [m].
    load : float, optional
        Every axle's load [N] (or ``loads``).
    loads : tuple of float, optional
        Each axle's load [N].
    count : int
        How many such groups in a row [-]; 1 by default.
    pitch : float
        From one repeated group's first axle to the next's [m] (used with ``count`` > 1).
    gap : float
        From the (last repeated) group's last axle to the next group's first [m] (not used by
        the last group).
    """

    axles: tuple[float, ...] = quantity_field("m", "non_negative", bounds=(0.0, 1000.0))
    load: float | None = quantity_field("N", default=None, bounds=(1e3, 1e6), usual=(5e4, 3.5e5))
    loads: tuple[float, ...] | None = quantity_field(
        "N", default=None, bounds=(1e3, 1e6), usual=(5e4, 3.5e5)
    )
    count: int = quantity_field("-", default=1, bounds=(1, 200))
    pitch: float = quantity_field("m", "non_negative", default=0.0, bounds=(0.0, 1000.0))
    gap: float = quantity_field("m", "non_negative", default=0.0, bounds=(0.0, 1000.0))

    def _check(self) -> None:
        if (
            not self.axles
            or self.axles[0] != 0.0
            or any(b < a for a, b in zip(self.axles, self.axles[1:], strict=False))
        ):
            raise ParameterError(
                f"AxleGroup.axles must start at 0 and not decrease [m], got {list(self.axles)}"
            )
        if (self.load is None) == (self.loads is None):
            raise ParameterError("AxleGroup: give exactly one of 'load' and 'loads' [N]")
        if self.loads is not None and len(self.loads) != len(self.axles):
            raise ParameterError(
                f"AxleGroup.loads must give one load per axle ({len(self.axles)}), got "
                f"{len(self.loads)} [N]"
            )
        if self.count > 1 and self.pitch < self.axles[-1]:
            raise ParameterError(
                f"AxleGroup.pitch = {self.pitch} m is shorter than the group ({self.axles[-1]} m): "
                f"the repeated groups would overlap [m]"
            )

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        if "pitch" in given and self.count == 1:
            return {"pitch": "the group is not repeated (count = 1)"}
        return {}

    def axle_loads(self) -> list[float]:
        """Each axle's load [N]."""
        return list(self.loads) if self.loads is not None else [self.load] * len(self.axles)


def load_axle_train(name_or_path: str | Path) -> AxleTrain:
    """A train of axle loads from ``models/axle_trains`` by catalogue name, or from a file.

    Parameters
    ----------
    name_or_path : str or Path

    Returns
    -------
    AxleTrain

    Raises
    ------
    ParameterError
        Naming the file, the group and the key.

    Warns
    -----
    UnusedParameterWarning
        For a group's ``pitch`` without repetition, and the last group's ``gap``.
    """
    path = resolve("axle_trains", name_or_path)
    document = read_toml(path)
    for key in document:
        if key not in ("meta", "group"):
            raise ParameterError(
                f"{path}: unknown table [{key}] (a train has [meta] and [[group]])"
            )
    if "meta" not in document:
        raise ParameterError(f"{path}: missing table [meta]")
    meta = build_table(Meta, document["meta"], path, "meta")
    groups = document.get("group")
    if not isinstance(groups, list) or not groups:
        raise ParameterError(f"{path}: a train needs at least one [[group]] of axles")
    positions: list[float] = []
    loads: list[float] = []
    cursor = 0.0
    for number_, table in enumerate(groups, start=1):
        group = build_table(AxleGroup, table, path, f"group {number_}")
        for repeat in range(group.count):
            start = cursor + repeat * group.pitch
            positions.extend(start + x for x in group.axles)
            loads.extend(group.axle_loads())
        cursor = positions[-1] + group.gap
        if number_ == len(groups) and "gap" in table:
            warn_unused(
                path, f"group {number_}", "gap", table["gap"], "m", "no group follows the last"
            )
    return AxleTrain(
        name=meta.name, positions=np.array(positions), loads=np.array(loads), source=meta.source
    )
