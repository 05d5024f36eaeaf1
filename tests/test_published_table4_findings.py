"""Published findings: the paper's conclusions about Table 4 hold in ours.

Source: the paper, sections 3 and 4: (1) "the results obtained for a quasi-static study would be
superior to dynamic analyses, for all the efforts considered"; (2) the cases n = 5 and n = 11.7
(interaction force in resonance with the car's bounce mode and with the bridge's first mode)
load the bridge more than n = 8.7 (no resonance), for the vertical bending moment at mid-span.
One set of irregularity amplitudes serves all three cases (models/irregularities/paper-n*.toml).

The paper gives no phase for its undulations, and at a single phase the ordering is decided by
where each car's bounce force stands when the car is over mid-span: it does not hold at the
files' phase (Phi = 0) in either sampling. Over the unknown phase, the envelope of eight equal
shifts of all undulations together (the same for every case) gives the paper's ordering when the
wheels sample the rail at the car's position (sampling "car", the paper's Eq. 1 read literally),
and not when each wheel samples it at its own position (the bogies filter n = 11.7 out). The
envelope runs use the modal bridge, equal to the FE bridge within 1e-4 on this moment
(tests/test_published_table4_dynamic.py).

Also (closed form): without irregularities at a very low speed, the dynamic amplification is 1.
"""

from __future__ import annotations

import dataclasses
import math

import pytest

from railbridge.analysis import run_scenario
from railbridge.assessment import quasi_static_for
from railbridge.quantities import TABLE4_QUANTITIES
from railbridge.scenario import load_scenario
from railbridge.track.irregularities import load_irregularities, shift_phases

PHASES = 8
"""Equal shifts of the undulations' phase over which the envelope is taken."""
MOMENT = "vertical bending moment midspan"
QUASI_STATIC_AMPLIFICATION_TOLERANCE = 0.005
"""The amplification of a case without irregularities at low speed is 1 within 0.5 %: such a
crossing has almost no dynamic part, so a larger departure would be an error of the chain."""
LOW_SPEED = 2.0
"""A crossing slow against the deck's first period (36 m / 2 m/s = 18 s against 0.3 s) [m/s]."""


def variant(name: str, **changes) -> object:
    scenario = load_scenario(name)
    vehicle_run = dataclasses.replace(scenario.vehicle_run, **changes.pop("vehicle_run", {}))
    passage = dataclasses.replace(scenario.passage, **changes.pop("passage", {}))
    return dataclasses.replace(scenario, vehicle_run=vehicle_run, passage=passage, **changes)


@pytest.fixture(scope="module")
def dynamic_maxima():
    return {
        n: run_scenario(load_scenario(f"paper-n{n}"), compare_load_models=True)
        for n in ("5", "8.7", "11.7")
    }


def test_every_dynamic_maximum_is_below_the_quasi_static_one(dynamic_maxima):
    quasi_static = quasi_static_for(load_scenario("paper-n5"))
    for run in dynamic_maxima.values():
        for result in (run.result, run.alternative.result):
            for name, _ in TABLE4_QUANTITIES:
                dynamic = abs(result.maximum(name).value)
                assert dynamic < abs(quasi_static.extremes[name].value), (name, dynamic)


def envelope(sampling: str) -> dict[str, float]:
    out = {}
    for n in ("5", "8.7", "11.7"):
        scenario = variant(
            f"paper-n{n}", vehicle_run={"sampling": sampling}, passage={"bridge_model": "modal"}
        )
        values = []
        for k in range(PHASES):
            shifted = dataclasses.replace(
                scenario,
                irregularities=shift_phases(scenario.irregularities, 2 * math.pi * k / PHASES),
            )
            values.append(abs(run_scenario(shifted).result.maximum(MOMENT).value))
        out[n] = max(values)
    return out


def test_resonant_cases_load_the_bridge_more_over_the_unknown_phase():
    car = envelope("car")
    assert car["5"] > car["8.7"] and car["11.7"] > car["8.7"], car


@pytest.mark.slow
def test_per_wheel_sampling_does_not_give_the_papers_ordering():
    wheel = envelope("wheel")
    assert wheel["11.7"] < wheel["8.7"], wheel


def test_no_irregularity_at_low_speed_amplifies_nothing():
    scenario = variant(
        "paper-n5",
        irregularities=load_irregularities("none"),
        conditions=dataclasses.replace(load_scenario("paper-n5").conditions, speed=LOW_SPEED),
        passage={"bridge_model": "modal", "time_step": 0.01},
    )
    amplification = run_scenario(scenario).assessment.amplification
    for name in (MOMENT, "vertical displacement midspan", "torsion moment quarter span"):
        assert abs(amplification[name] - 1.0) <= QUASI_STATIC_AMPLIFICATION_TOLERANCE, (
            name,
            amplification[name],
        )
