"""Reproduction of the paper's Table 4: the quasi-static column and the three dynamic cases.

Orchestration only. The quasi-static column comes from
:func:`railbridge.assessment.quasi_static_for` on the paper's scenario files, the dynamic columns
from :func:`railbridge.analysis.run_scenario` on ``paper-n5``, ``paper-n8.7`` and
``paper-n11.7``, in both load models (condensed, the paper's, and wheel by wheel).

The paper gives no phase for its undulations. Besides the files' phase (Phi = 0 at the start of
the bridge), each dynamic case can therefore be run over ``phases`` equal shifts of all its
undulations' phases together. The worst (largest magnitude) of each result over them is reported:
the envelope over the unknown phase, the same for every case.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from typing import Any

from ..analysis import run_scenario
from ..arguments import integer
from ..assessment.assess import quasi_static_for
from ..parameters.catalogue import load_published
from ..quantities import TABLE4, Quantity, display_scale
from ..results import compare_with_published, signed_extreme
from ..scenario import Scenario, load_scenario
from ..track.irregularities import shift_phases

__all__ = ["PAPER_CASES", "format_table4", "reproduce_table4"]

PAPER_CASES = (("n5", "paper-n5"), ("n8.7", "paper-n8.7"), ("n11.7", "paper-n11.7"))
"""Table 4's dynamic columns and the scenario files that reproduce them."""


def _dynamic_maxima(
    scenario: Scenario, load_model: str, phases: int, bridge_model: str
) -> tuple[dict[str, float], float]:
    """Table 4 maxima (worst over the phase shifts) and the largest mid-span acceleration."""
    passage = dataclasses.replace(
        scenario.passage, load_model=load_model, bridge_model=bridge_model
    )
    maxima: dict[str, list[float]] = {item.name: [] for item in TABLE4}
    accelerations = []
    for k in range(phases):
        shifted = dataclasses.replace(
            scenario,
            passage=passage,
            irregularities=shift_phases(scenario.irregularities, 2.0 * math.pi * k / phases),
        )
        result = run_scenario(shifted).result
        for name in maxima:
            maxima[name].append(result.maximum(name).value)
        accelerations.append(abs(result.maximum("vertical acceleration midspan").value))
    return {name: signed_extreme(v) for name, v in maxima.items()}, max(accelerations)


def reproduce_table4(
    *,
    phases: int = 1,
    load_models: tuple[str, ...] = ("condensed", "wheels"),
    bridge_model: str = "fe",
    progress: Callable[[str], None] = lambda message: None,
) -> dict[str, Any]:
    """Table 4 of the paper beside ours.

    Parameters
    ----------
    phases : int
        Number of equal phase shifts over which the dynamic maxima are taken (1: the files'
        phase only).
    load_models : tuple of str
        The load models to run the dynamic cases in; the first is the paper's comparison.
    bridge_model : {"fe", "modal"}
        Bridge model of the dynamic runs.
    progress : callable
        Receives a line per case.

    Returns
    -------
    dict
        ``{"rows": [{"result", "unit", "paper": {...}, "model": {...}, "model_<load model>":
        {...}, "relative_difference": {...}}], "max_midspan_acceleration_m_s2": {...},
        "assumptions": [...], "phases": phases}`` in the paper's units (kN m, kN, mm).
    """
    integer("phases", phases, minimum=1)
    published = {
        row["result"]: row
        for row in load_published("paper-table4", required={"row": {"result": str, "unit": str}})[
            "row"
        ]
    }
    scenarios = {column: load_scenario(name) for column, name in PAPER_CASES}
    first = scenarios["n5"]
    models: dict[str, dict[str, dict[str, float]]] = {}
    accelerations: dict[str, dict[str, float]] = {}
    for load_model in load_models:
        models[load_model], accelerations[load_model] = _model_columns(
            scenarios, load_model, phases, bridge_model, progress
        )
    rows = [_table_row(item, published[item.name], models, load_models) for item in TABLE4]
    paper_acceleration = load_published(
        "paper-table4", required={"other": {"max_midspan_acceleration": float}}
    )["other"]["max_midspan_acceleration"]
    assumptions = list(first.meta.assumptions) + [
        f"Dynamic maxima: the worst over {phases} equal shift(s) of all undulation phases "
        "(the paper gives no phase)."
        if phases > 1
        else "Dynamic maxima at the files' phase (Phi = 0 at the start of the bridge).",
        f"Bridge model: {bridge_model}; deck accelerations counted up to 30 Hz (EN 1990 A2).",
    ]
    return {
        "rows": rows,
        "max_midspan_acceleration_m_s2": {"paper": paper_acceleration, **accelerations},
        "assumptions": assumptions,
        "phases": phases,
        "load_models": list(load_models),
    }


def _model_columns(
    scenarios: dict[str, Scenario],
    load_model: str,
    phases: int,
    bridge_model: str,
    progress: Callable[[str], None],
) -> tuple[dict[str, dict[str, float]], dict[str, float]]:
    """Our Table 4 columns in one load model, in SI units: the quasi-static column (from the
    ``"n5"`` scenario) and each dynamic case's maxima (:func:`_dynamic_maxima`), each by column
    key; and each case's largest mid-span acceleration [m/s^2]."""
    progress(f"quasi-static, {load_model} loads ...")
    quasi_static = quasi_static_for(scenarios["n5"], load_model)
    column = {"quasi_static": {n: e.value for n, e in quasi_static.extremes.items()}}
    accelerations = {}
    for key, scenario in scenarios.items():
        progress(f"{scenario.meta.name}, {load_model} loads, {phases} phase(s) ...")
        maxima, acceleration = _dynamic_maxima(scenario, load_model, phases, bridge_model)
        column[key] = maxima
        accelerations[key] = acceleration
    return column, accelerations


def _table_row(
    item: Quantity,
    published: dict[str, Any],
    models: dict[str, dict[str, dict[str, float]]],
    load_models: tuple[str, ...],
) -> dict[str, Any]:
    """One row of :func:`reproduce_table4`: the ``published`` row and our columns in each load
    model, in the paper's units; the first load model compared with the paper (relative
    difference, same sign)."""
    name = item.name
    scale, display = display_scale(item.unit)
    paper = {key: published[key] * scale for key in ("quasi_static", "n5", "n8.7", "n11.7")}
    row: dict[str, Any] = {"result": name, "unit": display, "paper": paper}
    for index, load_model in enumerate(load_models):
        values = {key: value[name] * scale for key, value in models[load_model].items()}
        row["model" if index == 0 else f"model_{load_model}"] = values
        if index == 0:
            comparison = {key: compare_with_published(values[key], paper[key]) for key in paper}
            row["relative_difference"] = {
                key: c["relative_difference"] for key, c in comparison.items()
            }
            row["same_sign"] = {key: c["same_sign"] for key, c in comparison.items()}
    return row


def format_table4(table: dict[str, Any]) -> str:
    """Plain-text rendering of :func:`reproduce_table4`, in the paper's units."""
    columns = ("quasi_static", "n5", "n8.7", "n11.7")
    lines = []
    for key in ["model"] + [f"model_{m}" for m in table["load_models"][1:]]:
        model = table["load_models"][0] if key == "model" else key[len("model_") :]
        lines.append(f"Table 4: paper | ours ({model} loads) | difference")
        lines.append(f"{'result':<36} {'unit':<5}" + "".join(f"{c:>28}" for c in columns))
        for row in table["rows"]:
            cells = []
            for column in columns:
                ours = row[key][column]
                paper = row["paper"][column]
                comparison = compare_with_published(ours, paper)
                difference = comparison["relative_difference"]
                mark = " " if comparison["same_sign"] else "*"
                cells.append(f"{paper:9.1f} {ours:9.1f} {100 * difference:+6.1f}%{mark}")
            lines.append(
                f"{row['result']:<36} {row['unit']:<5}" + "".join(f"{c:>28}" for c in cells)
            )
        lines.append("")
    lines.append(
        "difference: (|ours| - |paper|) / |paper|; * the signs differ (the code's lateral force "
        "acts either way, so the quasi-static lateral rows' sign is a choice)"
    )
    acc = table["max_midspan_acceleration_m_s2"]
    lines.append(f"max mid-span acceleration (<= 30 Hz), paper {acc['paper']} m/s^2:")
    for model in table["load_models"]:
        lines.append("  " + model + ": " + ", ".join(f"{k} {v:.3f}" for k, v in acc[model].items()))
    return "\n".join(lines)
