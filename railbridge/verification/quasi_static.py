"""The manual's section on the quasi-static design against the paper's Table 4 (its
quasi-static column)."""

from __future__ import annotations

import dataclasses

from ..analysis import run_scenario
from ..parameters.catalogue import load_published
from ..scenario import load_scenario
from .check import Check, Curves, Section, relative_check

__all__ = [
    "QUASI_STATIC_BY_MAGNITUDE",
    "QUASI_STATIC_KNOWN",
    "QUASI_STATIC_TOLERANCE",
    "SECTION",
    "quasi_static_checks",
]

QUASI_STATIC_TOLERANCE = 0.01
"""The quasi-static column of Table 4: 1 %, for statics under loads that the scenario file
states."""
QUASI_STATIC_BY_MAGNITUDE = (
    "horizontal bending moment midspan",
    "Y reaction node 1",
    "Y reaction node 2",
)
"""Rows compared by magnitude: the nosing force acts either way, and the paper's signs of these
rows fit no single direction (tests/test_published_table4_quasistatic.py)."""
QUASI_STATIC_KNOWN = {
    "vertical displacement midspan": (
        "the paper's named position (cars at 29.5 m and 7.0 m) gives 29.16 + 9.81 mm in "
        "Euler-Bernoulli statics; its -38.35 mm is what one car over mid-span gives (38.31 mm), "
        "while the statically determinate rows match to 0.01 %"
    )
}
"""Differences found and explained (the test marks the row an expected failure)."""


def quasi_static_checks() -> tuple[list[Check], Curves]:
    """Every row of Table 4's quasi-static column against the paper's n = 5 scenario's
    quasi-static extremes."""
    scenario = load_scenario("paper-n5")
    extremes = run_scenario(scenario, envelopes=False).assessment.quasi_static.extremes
    rows = load_published("paper-table4", required={"row": {"result": str}})["row"]
    checks = []
    for row in rows:
        name, expected = row["result"], float(row["quasi_static"])
        measured = extremes[name].value
        if name in QUASI_STATIC_BY_MAGNITUDE:
            measured, expected = abs(measured), abs(expected)
        check = relative_check(
            f"Table 4 quasi-static: {name}"
            + (" (magnitude)" if name in QUASI_STATIC_BY_MAGNITUDE else ""),
            measured,
            expected,
            row["unit"],
            QUASI_STATIC_TOLERANCE,
        )
        checks.append(dataclasses.replace(check, known=QUASI_STATIC_KNOWN.get(name, "")))
    return checks, {}


SECTION = Section(
    "The quasi-static design against Table 4",
    "Table 4 of the paper, its quasi-static column: the former NBR 7187 impact coefficient "
    "1.321 on the vertical loads, a lateral force of 20 % of the heaviest axle per car at the "
    "top of the rail, the deck's own weight, g = 10 m/s^2 (the paper's n = 5 scenario file "
    "states each reading).",
    quasi_static_checks,
    "1 %: statics under loads that the scenario file states, with no unknown amplitude (a row "
    "outside it is a misread load, or a difference explained above); the paper prints some "
    "rows to two or three figures (41 kN, 269 kN m)",
)
"""The manual's section."""
