"""Published table and second method: the paper's n = 5 scenario end to end.

- Table 4 (n = 5 column) of the paper: the vertical support reactions are dominated by the deck's
  self weight and the static train load, so they must come within 3 % whatever the unknown
  irregularity amplitudes (a larger error would be a modelling error, not an unknown amplitude).
  The other rows depend on those amplitudes; the report of ``railbridge run paper-n5`` prints
  them beside the paper's, and they are not asserted here.
- Second method: the modal bridge (modes up to 100 Hz plus the static correction of the rest)
  against the 438-DOF finite-element bridge, on the same loads.
- The two load models (condensed at the centre of gravity, wheel by wheel) run from the same car
  runs, and on this span the condensed one gives the larger mid-span moment (the whole car's
  weight at one point).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge.analysis import run_scenario
from railbridge.output.report import published_column
from railbridge.quantities import TABLE4_QUANTITIES
from railbridge.scenario import load_scenario

REACTION_TOLERANCE = 0.03
"""The vertical reactions against Table 4 (n = 5): 3 %, since the deck's self weight and the
static train load make most of them, whatever the paper's unknown irregularity amplitudes."""
MODAL_TOLERANCE = 0.02
"""Modal (100 Hz, static correction) against FE, relative to each history's peak. Measured: 1.3 %
for the lateral reactions (a 5 kN peak, the small difference of the inertia of the truncated
modes and the elastic forces at the bearings), 0.8 % for the torsion at quarter span (the load
sits on the section), 1e-5 to 6e-3 for the others."""


@pytest.fixture(scope="module")
def paper_n5():
    return run_scenario(load_scenario("paper-n5"), compare_load_models=True)


def test_vertical_reactions_within_three_percent_of_table4(paper_n5):
    paper = published_column(paper_n5.scenario.meta.reference)
    for name in ("Z reaction node 1", "Z reaction node 2"):
        value = paper_n5.result.maximum(name).value
        assert abs(value - paper[name]) <= REACTION_TOLERANCE * abs(paper[name]), (name, value)


def test_every_table4_quantity_is_reported(paper_n5):
    for name, unit in TABLE4_QUANTITIES:
        assert paper_n5.result.units[name] == unit
        assert np.all(np.isfinite(paper_n5.result.histories[name]))


def test_condensed_loads_give_the_larger_midspan_moment(paper_n5):
    difference = paper_n5.load_model_difference()["vertical bending moment midspan"]
    assert abs(difference["condensed"]) > abs(difference["wheels"])


def test_modal_bridge_equals_fe_bridge(paper_n5):
    scenario = paper_n5.scenario
    modal = dataclasses.replace(
        scenario, passage=dataclasses.replace(scenario.passage, bridge_model="modal")
    )
    result = run_scenario(modal).result
    for name, _ in TABLE4_QUANTITIES:
        fe = paper_n5.result.histories[name]
        difference = np.max(np.abs(result.histories[name] - fe))
        assert difference <= MODAL_TOLERANCE * np.max(np.abs(fe)), name


def test_any_section_gives_the_stored_histories(paper_n5):
    """The stored mid-span and quarter-span histories are those of the general section query."""
    section = paper_n5.section([9.0, 18.0])
    np.testing.assert_allclose(
        section["T"][:, 0], paper_n5.result.histories["torsion moment quarter span"]
    )
    np.testing.assert_allclose(
        section["My"][:, 1], paper_n5.result.histories["vertical bending moment midspan"]
    )
    np.testing.assert_allclose(
        section["uz"][:, 1], paper_n5.result.histories["vertical displacement midspan"]
    )


STANDING_TOLERANCE = 0.005
"""0.5 %, relative to the car's share of the moment: room for the small dynamic part of a crossing
at 1 m/s, which is slow but not static."""


def test_a_car_nearly_standing_on_the_span(gravity):
    """Closed form, through the whole chain (cars on the rigid deck, loads, Exudyn passage): one
    car crossing at 1 m/s on perfect track; with its centre at mid-span the condensed model's
    mid-span moment is W L / 4, the wheel-by-wheel model's the sum of the wheel loads times the
    mid-span influence line (x / 2 for x <= L / 2), each beside the self weight's q L^2 / 8."""
    from railbridge.track.irregularities import load_irregularities

    base = load_scenario("paper-n5")
    composition = dataclasses.replace(base.train.composition, number_of_units=1, cars_per_unit=1)
    scenario = dataclasses.replace(
        base,
        train=dataclasses.replace(base.train, composition=composition),
        irregularities=load_irregularities("none"),
        conditions=dataclasses.replace(base.conditions, speed=1.0),
        passage=dataclasses.replace(base.passage, time_step=0.01),
    )
    run = run_scenario(scenario, compare_load_models=True)
    g = scenario.conditions.gravity
    span = scenario.bridge.geometry.span_length
    vehicle = scenario.train.vehicle
    weight = vehicle.total_mass * g
    self_weight = scenario.bridge.section.mass_per_length * g * span**2 / 8
    x = span / 2 + np.array([w.position[0] for w in vehicle.wheels()])
    influence = np.minimum(x, span - x) / 2
    expected = {
        "condensed": -(self_weight + weight * span / 4),
        "wheels": -(self_weight + np.sum(weight / len(x) * influence)),
    }
    for result in (run.result, run.alternative.result):
        model = result.metadata["load_model"]
        index = int(np.argmin(np.abs(result.train_position - span / 2)))
        moment = result.histories["vertical bending moment midspan"][index]
        train_part = abs(expected[model] + self_weight)
        assert abs(moment - expected[model]) <= STANDING_TOLERANCE * train_part, (model, moment)
