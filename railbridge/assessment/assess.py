"""A scenario's dynamic results judged against the codes: quasi-static design, amplification,
checks.

Orchestration only, on :mod:`railbridge.assessment.quasistatic`, :mod:`railbridge.codes` and
:mod:`railbridge.codes.en1990`; :func:`railbridge.analysis.run_scenario` calls it, so that a
run carries its assessment:

- the quasi-static analysis of the scenario's train with its code's impact coefficient and
  lateral force (``[quasi_static]`` of the scenario file), self weight included;
- the static response of the same train loads without any coefficient, self weight apart;
- the dynamic amplification of every Table 4 quantity: max |dynamic - self weight| over
  max |static train response| (the self weight is kept out of the ratio), beside each code's
  coefficient;
- the design checks (EN 1990 A2): deck acceleration, deflection L/600, carbody acceleration.

:func:`assess_passage` is handed the scenario's pieces (bridge, train, gravity, the
``[quasi_static]`` and ``[passage]`` tables); :func:`quasi_static_for`, :func:`static_response_for`
and :func:`amplification_for` read the same from a whole scenario.

The two scans are kept per bridge, train and options (:data:`CACHED_SCANS`): the runs of a study
that differ only in speed or irregularities share them.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from ..bridge.imported import ImportedBridge
from ..bridge.parameters import Bridge
from ..codes.en1990 import CheckResult, design_checks
from ..codes.impact import code_coefficients
from ..quantities import TABLE4, DeckAcceleration
from ..scenario import PassageOptions, QuasiStaticOptions, Scenario
from ..vehicles.train import Train
from .quasistatic import (
    AmplificationRow,
    QuasiStaticResult,
    compare_with_codes,
    dynamic_amplification,
    quasi_static_analysis,
    static_train_response,
)

__all__ = [
    "Assessment",
    "amplification_for",
    "assess_passage",
    "quasi_static_for",
    "static_response_for",
]

CACHED_SCANS = 32
"""How many quasi-static scans (per bridge, train and options) a process keeps."""


@dataclass(frozen=True)
class Assessment:
    """A dynamic result beside the codes.

    Parameters
    ----------
    quasi_static : QuasiStaticResult
        The code's quasi-static design (self weight included).
    static : QuasiStaticResult
        The train's static response without coefficient (self weight apart).
    amplification : dict of str to float
        Dynamic amplification of each quantity [-] (NaN where the static response is zero).
    codes : tuple of AmplificationRow
        Each amplification beside each code's coefficient.
    checks : tuple of CheckResult
        The design checks.
    """

    quasi_static: QuasiStaticResult
    static: QuasiStaticResult
    amplification: dict[str, float]
    codes: tuple[AmplificationRow, ...]
    checks: tuple[CheckResult, ...]

    def summary(self) -> dict[str, Any]:
        """Plain data: quasi-static extremes, amplifications, code comparison, checks."""

        def clean(value: float) -> float | None:
            return (
                None if value is None or (isinstance(value, float) and math.isnan(value)) else value
            )

        return {
            "quasi_static": {
                name: {
                    "value": extreme.value,
                    "first_car_position_m": extreme.first_car_position,
                    "car_centres_on_span_m": list(extreme.car_centres_on_span),
                }
                for name, extreme in self.quasi_static.extremes.items()
            },
            "quasi_static_settings": self.quasi_static.settings,
            "amplification": {name: clean(value) for name, value in self.amplification.items()},
            "codes": [
                {k: clean(v) if isinstance(v, float) else v for k, v in asdict(row).items()}
                for row in self.codes
            ],
            "checks": [asdict(check) for check in self.checks],
        }


@functools.lru_cache(maxsize=CACHED_SCANS)
def _quasi_static(bridge: Any, train: Any, gravity: float, options: Any, passage: Any) -> Any:
    span = bridge.geometry.span_length
    return quasi_static_analysis(
        bridge,
        train,
        impact_coefficient=code_coefficients(span)[options.impact_code],
        lateral_fraction=options.lateral_fraction,
        gravity=gravity,
        load_model=passage.load_model,
        load_height=passage.load_height,
        lateral_load_height=options.lateral_load_height,
        scheme=passage.load_scheme,
        lateral_direction=options.lateral_direction,
    )


def quasi_static_for(scenario: Scenario, load_model: str | None = None) -> QuasiStaticResult:
    """The quasi-static analysis the scenario's ``[quasi_static]`` table asks for.

    Parameters
    ----------
    scenario : Scenario
    load_model : {"condensed", "wheels"}, optional
        Overrides the scenario's load model.
    """
    passage = scenario.passage
    if load_model is not None:
        passage = dataclasses.replace(passage, load_model=load_model)
    return _quasi_static(
        scenario.bridge, scenario.train, scenario.conditions.gravity, scenario.quasi_static, passage
    )


@functools.lru_cache(maxsize=CACHED_SCANS)
def _static_response(
    bridge: Any, train: Any, gravity: float, load_model: str, load_height: float, scheme: str
) -> QuasiStaticResult:
    return static_train_response(
        bridge,
        train,
        gravity=gravity,
        load_model=load_model,
        load_height=load_height,
        scheme=scheme,
    )


def _static_response_in(
    bridge: Any, train: Any, gravity: float, passage: PassageOptions
) -> QuasiStaticResult:
    """The train's static response with the passage's load model, height and scheme."""
    return _static_response(
        bridge, train, gravity, passage.load_model, passage.load_height, passage.load_scheme
    )


def static_response_for(scenario: Scenario, load_model: str | None = None) -> QuasiStaticResult:
    """The train's static response in the scenario (no coefficient, self weight apart): the
    reference of the dynamic amplification."""
    passage = scenario.passage
    return _static_response(
        scenario.bridge,
        scenario.train,
        scenario.conditions.gravity,
        load_model or passage.load_model,
        passage.load_height,
        passage.load_scheme,
    )


def _amplification(
    histories: Mapping[str, np.ndarray], static: QuasiStaticResult
) -> dict[str, float]:
    """Each Table 4 quantity's max |dynamic - self weight| over max |static train response| [-]."""
    table4 = {item.name: histories[item.name] for item in TABLE4 if item.name in histories}
    if not table4:  # a chain of decks: its decks' results are the file's, not Table 4's
        return {}
    return dynamic_amplification(table4, static, static.self_weight)


def amplification_for(
    scenario: Scenario, histories: Mapping[str, np.ndarray], load_model: str | None = None
) -> dict[str, float]:
    """Dynamic amplification of each Table 4 quantity [-]: max |dynamic - self weight| over
    max |static train response|; NaN where the static response is zero."""
    return _amplification(histories, static_response_for(scenario, load_model))


def assess_passage(
    histories: Mapping[str, np.ndarray],
    *,
    bridge: Bridge | ImportedBridge,
    train: Train,
    gravity: float,
    quasi_static: QuasiStaticOptions,
    passage: PassageOptions,
    deck_acceleration: DeckAcceleration,
    carbody_acceleration: float | None,
    span_deflections: list[tuple[np.ndarray, float]] | None = None,
) -> Assessment:
    """Judge a passage's results against the code of its ``[quasi_static]`` table (see the
    module docstring).

    Parameters
    ----------
    histories : mapping
        The passage's result histories (at least Table 4's) [SI].
    bridge : Bridge or ImportedBridge
        The deck the train crossed.
    train : Train
        The train.
    gravity : float
        Gravitational acceleration [m/s^2].
    quasi_static : QuasiStaticOptions
        The scenario's ``[quasi_static]`` table: the impact code, the lateral force, the track
        form and the comfort level of the checks.
    passage : PassageOptions
        The ``[passage]`` table the passage ran with: its load model, load height and scheme.
    deck_acceleration : DeckAcceleration
        Its peak deck acceleration.
    carbody_acceleration : float or None
        Its cars' peak vertical carbody acceleration [m/s^2]; None when no vehicle body has the
        role ``"carbody"`` (the comfort check then does not apply).
    span_deflections : list of (numpy.ndarray, float), optional
        A deck of several spans: each span's middle's deflection history, the train's part
        [m], with the span's length [m]; the deflection check takes the span whose peak is the
        largest fraction of its length (Table 4's mid-span is then a pier or a joint).
    """
    span = bridge.geometry.span_length
    design = _quasi_static(bridge, train, gravity, quasi_static, passage)
    static = _static_response_in(bridge, train, gravity, passage)
    amplification = _amplification(histories, static)
    deflection, deflected_span, weight = _checked_deflection(
        histories, static, span, span_deflections
    )
    checks = design_checks(
        deck_acceleration=deck_acceleration.peak,
        deflection=deflection,
        self_weight_deflection=weight,
        span_length=deflected_span,
        carbody_acceleration=carbody_acceleration,
        track=quasi_static.track,
        comfort=quasi_static.comfort,
        no_carbody_reason=f"no body of vehicle {train.vehicle.name!r} has the role 'carbody'",
    )
    return Assessment(
        design, static, amplification, compare_with_codes(amplification, span), checks
    )


def _checked_deflection(
    histories: Mapping[str, np.ndarray],
    static: QuasiStaticResult,
    span: float,
    span_deflections: list[tuple[np.ndarray, float]] | None,
) -> tuple[np.ndarray, float, float]:
    """The deflection history the L/600 check reads [m], its span [m] and the self weight's
    part in it [m]: the span whose peak is the largest fraction of its length (the train's part
    alone), or Table 4's mid-span (self weight included) on one span."""
    if span_deflections:
        deflection, deflected_span = max(
            span_deflections, key=lambda d: np.max(np.abs(d[0])) / d[1]
        )
        return deflection, deflected_span, 0.0
    weight = static.self_weight["vertical displacement midspan"]
    return histories["vertical displacement midspan"], span, weight
