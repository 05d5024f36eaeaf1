"""The paper's Table 3: the car's and the bridge's natural frequencies beside the model's.

The modes themselves come from their homes, :func:`railbridge.vehicles.modes.vehicle_modes` and
:mod:`railbridge.bridge.modes` (or Exudyn's eigen-solver,
:func:`railbridge.bridge.exudyn_model.exudyn_beam_modes`); this module only compares them with
the published table. A vehicle or bridge file says which table it is checked against in its
``[meta] reference`` (``"paper-table3 car"``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..errors import ParameterError
from ..parameters.catalogue import load_published

__all__ = ["TABLE3", "compare_table3", "format_table3", "published_reference"]

TABLE3 = "paper-table3"
"""The published data set of Table 3."""


def published_reference(meta: Any, part: str) -> str | None:
    """The published set a model's ``[meta] reference`` names for ``part`` (``"car"``,
    ``"bridge"``), or None: ``reference = "paper-table3 car"`` -> ``"paper-table3"``."""
    reference = getattr(meta, "reference", None)
    if not reference:
        return None
    words = reference.split()
    return words[0] if len(words) == 2 and words[1] == part else None


def _difference(model: float | None, paper: float | None) -> float | None:
    if model is None or paper is None:
        return None
    return (model - paper) / paper


def _car_rows(car_modes: Any, table: dict[str, Any], published: str | Path) -> list[dict[str, Any]]:
    """One row per published car mode beside the model's."""
    if len(car_modes) < len(table["car"]):
        raise ParameterError(
            f"the vehicle has {len(car_modes)} modes, Table 3 lists {len(table['car'])}"
        )
    rows = []
    for row in table["car"]:
        if row["mode"] > len(car_modes):
            raise ParameterError(
                f"{published}: [car] mode {row['mode']}, but the vehicle has {len(car_modes)} modes"
            )
        i = row["mode"] - 1
        model = float(car_modes.frequencies[i])
        rows.append(
            {
                "mode": row["mode"],
                "paper_hz": row["frequency"],
                "model_hz": model,
                "label": car_modes.labels[i],
                "paper_label": row["label"],
                "relative_difference": _difference(model, row["frequency"]),
            }
        )
    return rows


def _bridge_rows(bridge_modes: Any, table: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per model bridge mode, beside the paper's shell mode where it is the same."""
    matched = {row["beam_mode"]: row for row in table["bridge"] if "beam_mode" in row}
    rows = []
    for i, (name, frequency) in enumerate(
        zip(bridge_modes.names, bridge_modes.frequencies, strict=True)
    ):
        paper = matched.get(name)
        rows.append(
            {
                "mode": i + 1,
                "name": name,
                "model_hz": float(frequency),
                "paper_hz": paper["frequency"] if paper else None,
                "paper_mode": paper["mode"] if paper else None,
                "relative_difference": _difference(
                    float(frequency), paper["frequency"] if paper else None
                ),
            }
        )
    return rows


def compare_table3(
    vehicle_modes: Any, bridge_modes: Any, published: str | Path = TABLE3
) -> dict[str, Any]:
    """Table 3 of the paper beside the model's frequencies, for the car, the bridge or both.

    Parameters
    ----------
    vehicle_modes : VehicleModes or None
        The car's modes (None: no car part).
    bridge_modes : BeamModes or None
        The bridge's modes (None: no bridge part).
    published : str or Path
        The published set.

    Returns
    -------
    dict
        - ``"car"`` (with a car): one row per published car mode, ``{"mode", "paper_hz",
          "model_hz", "label", "paper_label", "relative_difference"}``;
        - ``"bridge"`` (with a bridge): one row per model bridge mode, ``{"mode", "name",
          "model_hz", "paper_hz", "paper_mode", "relative_difference"}``, ``paper_hz`` where the
          paper's shell mode is the beam's mode, else None;
        - ``"bridge_shell_only"``: the paper's shell modes a beam does not have.

    Raises
    ------
    ParameterError
        The published set cannot be read, or the vehicle has fewer modes than it lists.
    """
    table = load_published(
        published,
        required={
            "car": {"mode": int, "frequency": float, "label": str},
            "bridge": {"mode": int, "frequency": float},
        },
    )
    comparison: dict[str, Any] = {}
    if vehicle_modes is not None:
        comparison["car"] = _car_rows(vehicle_modes, table, published)
    if bridge_modes is not None:
        comparison["bridge"] = _bridge_rows(bridge_modes, table)
        comparison["bridge_shell_only"] = [
            {"paper_mode": row["mode"], "paper_hz": row["frequency"], "label": row["label"]}
            for row in table["bridge"]
            if "beam_mode" not in row
        ]
    return comparison


def format_table3(comparison: dict[str, Any]) -> str:
    """Plain-text rendering of :func:`compare_table3` (its car part, its bridge part or both)."""

    def percent(value: float | None) -> str:
        return "" if value is None else f"{100 * value:+.2f} %"

    lines: list[str] = []
    if "car" in comparison:
        lines += [
            "Car (Table 3)",
            f"{'mode':>4} {'paper Hz':>9} {'model Hz':>9} {'diff':>9}  label (paper)",
        ]
        for r in comparison["car"]:
            lines.append(
                f"{r['mode']:>4} {r['paper_hz']:>9.3f} {r['model_hz']:>9.3f} "
                f"{percent(r['relative_difference']):>9}  {r['label']} ({r['paper_label']})"
            )
    if "bridge" not in comparison:
        return "\n".join(lines)
    lines += [*([""] if lines else []), "Bridge (beam model; paper: shell model)"]
    lines.append(f"{'mode':>4} {'model Hz':>9} {'paper Hz':>9} {'diff':>9}  name")
    for r in comparison["bridge"]:
        paper = "" if r["paper_hz"] is None else f"{r['paper_hz']:.3f}"
        note = "" if r["paper_mode"] is None else f" (paper mode {r['paper_mode']})"
        lines.append(
            f"{r['mode']:>4} {r['model_hz']:>9.3f} {paper:>9} "
            f"{percent(r['relative_difference']):>9}  {r['name']}{note}"
        )
    shell = ", ".join(
        f"{r['paper_hz']:.2f} Hz ({r['label']})" for r in comparison["bridge_shell_only"]
    )
    lines += ["", f"Shell modes with no beam counterpart: {shell}"]
    return "\n".join(lines)
