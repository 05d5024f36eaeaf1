"""The manual's section on the car and the deck against the paper's Table 3 (their natural
frequencies)."""

from __future__ import annotations

from ..bridge.exudyn_model import exudyn_beam_modes
from ..constants import STANDARD_GRAVITY
from ..paper.table3 import compare_table3
from ..vehicles.modes import vehicle_modes
from ..vehicles.registry import load_vehicle
from .bridges import paper_bridge
from .check import Check, Curves, Section, relative_check

__all__ = ["SECTION", "TABLE3_BRIDGE_TOLERANCES", "TABLE3_CAR_TOLERANCE", "table3_checks"]

TABLE3_CAR_TOLERANCE = 0.01
"""The car's frequencies against Table 3: 1 %, for a car whose Table 1 leaves five distances to
be read (the car file's stated assumptions)."""
TABLE3_BRIDGE_TOLERANCES = {"vertical bending 1": 0.01, "torsion 1": 0.02}
"""The beam's modes that the paper's shell model also has, against Table 3: a beam's bending
(1 %) is closer to a shell's than its torsion (2 %)."""


def table3_checks() -> tuple[list[Check], Curves]:
    """The car's ten frequencies and the beam's first bending and torsion against Table 3."""
    car = load_vehicle("xia-passenger-car")
    _, model = paper_bridge()
    comparison = compare_table3(
        vehicle_modes(car, gravity=STANDARD_GRAVITY), exudyn_beam_modes(model, 10)
    )
    checks = [
        relative_check(
            f"car mode {row['mode']}: {row['paper_label']}",
            row["model_hz"],
            row["paper_hz"],
            "Hz",
            TABLE3_CAR_TOLERANCE,
        )
        for row in comparison["car"]
    ]
    for row in comparison["bridge"]:
        if row["paper_hz"] is not None and row["name"] in TABLE3_BRIDGE_TOLERANCES:
            checks.append(
                relative_check(
                    f"bridge {row['name']} (the paper's mode {row['paper_mode']})",
                    row["model_hz"],
                    row["paper_hz"],
                    "Hz",
                    TABLE3_BRIDGE_TOLERANCES[row["name"]],
                )
            )
    return checks, {}


SECTION = Section(
    "The car and the deck against the paper's Table 3",
    'Table 3, "Vibration modes", of the paper (Characterization of track geometric '
    "imperfections leading to maximal dynamic amplification of internal forces in railway "
    "bridges; models/published/paper-table3.toml); the bridge's shell-model modes that a "
    "beam has (first vertical bending, first torsion).",
    table3_checks,
    "1 % on the car: the paper's Table 1 leaves five of the car's distances to be read "
    "(models/vehicles/xia-passenger-car.toml states the reading); 1 % bending, 2 % torsion on "
    "the bridge: the "
    "paper's frequencies are of a shell model, which a beam follows closer in bending than in "
    "torsion",
)
"""The manual's section."""
