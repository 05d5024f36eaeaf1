"""The manual's section on the chain: the paper's Table 4 reactions, and each stage against a
second method (the modal bridge against the FE bridge, the fast car run against the fine-step
one, the two wheel models)."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..analysis import run_scenario
from ..output.report import published_column
from ..quantities import TABLE4
from ..scenario import Scenario, load_scenario
from ..scenario_run import ScenarioRun
from ..study.spec import apply
from ..vehicles.train_run import run_train
from .check import Check, Curves, Section, of_peak_check, relative_check

__all__ = [
    "CAR_RUN_TOLERANCE",
    "MODAL_TOLERANCE",
    "PRESCRIBED_WHEELS_TOLERANCE",
    "REACTION_TOLERANCE",
    "SECTION",
    "comparison_checks",
    "second_method_checks",
]

REACTION_TOLERANCE = 0.03
"""Vertical reactions of the n = 5 case against Table 4: 3 %. They are the self-weight and the
static train load for the most part, which the paper's unstated irregularity amplitudes hardly
change (its other dynamic rows depend on them)."""
MODAL_TOLERANCE = 0.005
"""The modal bridge against the FE bridge, Table 4 histories relative to their peaks: 0.5 %, the
modal bridge's target beside the FE one."""
CAR_RUN_TOLERANCE = 0.005
"""The fast car run against the 0.25 ms fixed-step reference, contact forces relative to their
peak: 0.5 %, the fast run's target beside the reference."""
PRESCRIBED_WHEELS_TOLERANCE = 1e-4
"""The wheels as their springs' moved ends against wheel nodes held by constraints, the same fine
step, contact forces relative to the largest dynamic one (tests/test_fast_car_run.py: two
discretisations of the same wheel velocity)."""


def comparison_checks(
    reference: dict[str, dict[str, float]],
    compared: dict[str, dict[str, float]],
    units: dict[str, str],
) -> list[Check]:
    """Every maximum of both load models in ``compared`` against ``reference``.

    Parameters
    ----------
    reference, compared : dict
        :meth:`ScenarioRun.load_model_difference` of two runs: quantity to ``{"condensed",
        "wheels"}`` maxima.
    units : dict
        Each quantity's unit.

    Returns
    -------
    list of Check
        Each relative to the larger of the quantity's two maxima in the reference.
    """
    checks = []
    for quantity, row in reference.items():
        peak = max(abs(row["condensed"]), abs(row["wheels"]))
        for load_model in ("condensed", "wheels"):
            measured = compared[quantity][load_model]
            checks.append(
                Check(
                    f"load models compared on the modal bridge against the FE bridge: "
                    f"{quantity}, {load_model}",
                    float(measured),
                    float(row[load_model]),
                    units[quantity],
                    float(abs(measured - row[load_model]) / peak),
                    MODAL_TOLERANCE,
                    "of peak",
                )
            )
    return checks


def _reaction_checks(fe: ScenarioRun, scenario: Scenario) -> list[Check]:
    """The FE run's vertical reactions against Table 4's n = 5 column."""
    paper = published_column(scenario.meta.reference)
    return [
        relative_check(
            f"Table 4 n = 5: {name}",
            fe.result.maximum(name).value,
            paper[name],
            "N",
            REACTION_TOLERANCE,
        )
        for name in ("Z reaction node 1", "Z reaction node 2")
    ]


def _modal_against_fe(fe: ScenarioRun, modal: ScenarioRun) -> tuple[list[Check], Curves]:
    """Each Table 4 history of the modal run against the FE run's; the mid-span moment's curves."""
    checks, curves = [], {}
    for quantity in TABLE4:
        name = quantity.name
        reference = fe.result.histories[name]
        checks.append(
            of_peak_check(
                f"modal against FE bridge: {name}",
                modal.result.histories[name],
                reference,
                fe.result.units[name],
                MODAL_TOLERANCE,
            )
        )
        if name == "vertical bending moment midspan":
            curves["FE bridge"] = (fe.result.time, reference / 1e3)
            curves["modal bridge"] = (modal.result.time, modal.result.histories[name] / 1e3)
    return checks, curves


def _car_run_checks(scenario: Scenario) -> list[Check]:
    """The fast car run against the 0.25 ms fixed-step run on tabulated rails, the worst wheel of
    each car and force; then the two wheel models at the same fine step."""
    options = scenario.vehicle_run
    arguments = dict(
        speed=scenario.conditions.speed,
        span_length=scenario.bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
    )
    fast = run_train(scenario.train, scenario.irregularities, options=options, **arguments)
    reference_options = dataclasses.replace(options, stepping="fixed", rail_input="table")
    reference = run_train(
        scenario.train, scenario.irregularities, options=reference_options, **arguments
    )
    checks = []
    for run, ref in zip(fast.runs, reference.runs, strict=True):
        for kind in ("vertical_force", "lateral_force"):
            worst = max(
                (
                    of_peak_check(
                        f"fast car run against the 0.25 ms reference: {kind.replace('_', ' ')} "
                        f"of wheel {wheel} (the worst wheel)",
                        np.interp(ref.time, run.time, getattr(run, kind)[:, column]),
                        getattr(ref, kind)[:, column],
                        "N",
                        CAR_RUN_TOLERANCE,
                    )
                    for column, wheel in enumerate(ref.wheel_names)
                ),
                key=lambda check: check.error,
            )
            checks.append(worst)
    return checks + _wheel_model_checks(scenario, arguments)


def _wheel_model_checks(scenario: Scenario, arguments: dict) -> list[Check]:
    """The prescribed against the constrained wheels at the same fine step, on the symbolic
    rails: the dynamic contact forces of all wheels."""
    options = scenario.vehicle_run
    fixed = {
        wheels: run_train(
            scenario.train,
            scenario.irregularities,
            options=dataclasses.replace(options, stepping="fixed", wheels=wheels),
            **arguments,
        ).runs[0]
        for wheels in ("prescribed", "constrained")
    }
    prescribed, constrained = fixed["prescribed"], fixed["constrained"]
    checks = []
    for kind in ("vertical_force", "lateral_force"):
        static = constrained.static_vertical_force if kind == "vertical_force" else 0.0
        checks.append(
            of_peak_check(
                f"prescribed against constrained wheels, 0.25 ms: dynamic {kind.replace('_', ' ')} "
                f"(all wheels, relative to the largest)",
                (getattr(prescribed, kind) - static).ravel(),
                (getattr(constrained, kind) - static).ravel(),
                "N",
                PRESCRIBED_WHEELS_TOLERANCE,
            )
        )
    return checks


def second_method_checks() -> tuple[list[Check], Curves]:
    """The paper's n = 5 scenario: Table 4's reactions; the load models compared on the modal
    bridge (what railbridge run does beside an FE run: tests/test_load_model_comparison.py)
    against the same comparison on the FE bridge; the modal bridge against the FE one; the car
    runs."""
    scenario = load_scenario("paper-n5")
    fe = run_scenario(scenario, envelopes=False, compare_load_models=True)
    checks = _reaction_checks(fe, scenario)
    modal = run_scenario(
        apply(scenario, {"passage.bridge_model": "modal"}),
        envelopes=False,
        compare_load_models=True,
    )
    checks += comparison_checks(
        fe.load_model_difference(), modal.load_model_difference(), fe.result.units
    )
    bridge_checks, curves = _modal_against_fe(fe, modal)
    return checks + bridge_checks + _car_run_checks(scenario), curves


SECTION = Section(
    "The chain: Table 4 and the second methods",
    "Table 4 of the paper (n = 5, the vertical reactions, which the unknown irregularity "
    "amplitudes hardly change); the modal bridge (modes to 700 Hz and the static correction) "
    "against the 438-DOF FE bridge on the same loads, and the two load models compared on "
    "it (what railbridge run does beside an FE run) against the same comparison on the FE "
    "bridge; the fast car run (variable step, symbolic rails) against the 0.25 ms "
    "fixed-step run.",
    second_method_checks,
    "3 % on the reactions: mostly the self-weight and the static train load, which the paper's "
    "unstated irregularity amplitudes hardly change, so that a larger difference is a modelling "
    "error; 0.5 % of the peak for a faster method against its reference (the modal bridge's "
    "and the fast car run's target)",
    figure="time [s]|vertical bending moment at mid-span [kN m]",
)
"""The manual's section."""
