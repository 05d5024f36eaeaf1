"""The load models' comparison on the modal bridge against the same comparison on the FE bridge.

``railbridge run`` compares the condensed loads with the wheel-by-wheel ones on the modal bridge
(``comparison_bridge_model="modal"``: both load models on the beam's modes to the cutoff with the
static correction), beside an FE run. Oracle: the same two passages on the FE bridge (the second
method, the 438-DOF beam stepped by Exudyn). Tolerance: the accuracy required of the modal bridge
against the FE bridge, 0.5 % of the peak, on every compared maximum of both load models
(measured: 0.11 % at most, on the paper's n = 8.7 scenario's Z reaction at node 2; 0.02 % or less
on every other).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge.analysis import run_scenario
from railbridge.errors import ParameterError
from railbridge.scenario import load_scenario
from railbridge.verification.second_methods import comparison_checks

TOLERANCE = 0.005


def _modal(scenario):
    passage = dataclasses.replace(scenario.passage, bridge_model="modal")
    return dataclasses.replace(scenario, passage=passage)


@pytest.mark.parametrize("name", ["paper-n5", "paper-n8.7"])
def test_the_modal_comparison_against_the_fe_one(name):
    scenario = load_scenario(name)
    assert scenario.passage.bridge_model == "fe"
    on_fe = run_scenario(scenario, compare_load_models=True)
    on_modal = run_scenario(scenario, compare_load_models=True, comparison_bridge_model="modal")
    assert on_fe.comparison_bridge_model == "fe" and on_fe.comparison_base is None
    assert on_modal.comparison_bridge_model == "modal"
    # the run's own results stay the FE bridge's
    for item, history in on_fe.result.histories.items():
        np.testing.assert_array_equal(on_modal.result.histories[item], history)
    fe, modal = on_fe.load_model_difference(), on_modal.load_model_difference()
    assert fe.keys() == modal.keys() and len(fe) == 8
    # every maximum of both load models, relative to the larger of the two FE maxima
    checks = comparison_checks(fe, modal, on_fe.result.units)
    assert len(checks) == 16
    for check in checks:
        assert check.tolerance == TOLERANCE
        assert check.error <= TOLERANCE, (check.name, check.error)


def test_the_comparison_on_the_modal_bridge_is_the_modal_runs():
    """Both load models run on the modal bridge: its condensed maxima are a modal run's own."""
    scenario = load_scenario("paper-n5")
    run = run_scenario(scenario, compare_load_models=True, comparison_bridge_model="modal")
    modal = run_scenario(_modal(scenario), compare_load_models=True)
    assert modal.comparison_base is None  # the run's own bridge model: its passage is the base
    for quantity, row in modal.load_model_difference().items():
        for key, value in row.items():
            assert run.load_model_difference()[quantity][key] == pytest.approx(value, rel=1e-12)


def test_the_scenarios_own_loads_are_made_once_for_both_bridge_models(monkeypatch):
    """The comparison's condensed passage on the modal bridge and the FE passage take the same
    loads: built once (the wheels once too), and equal to those built anew."""
    import railbridge.analysis as analysis

    built = []
    original = analysis._moving_loads

    def counted(deck, train_run, load_model):
        built.append(load_model)
        return original(deck, train_run, load_model)

    monkeypatch.setattr(analysis, "_moving_loads", counted)
    scenario = load_scenario("paper-n5")
    run = run_scenario(scenario, compare_load_models=True, comparison_bridge_model="modal")
    assert sorted(built) == ["condensed", "wheels"]
    options, gravity = scenario.passage, scenario.conditions.gravity
    deck = analysis._deck(scenario.bridge, options, gravity, run.train_run.time_step)
    assert deck.step == run.passage.response.time_step
    fresh = original(deck, run.train_run, "condensed")
    for name in ("time", "position", "eccentricity", "height", "loads"):
        np.testing.assert_array_equal(getattr(run.passage.moving_loads, name), getattr(fresh, name))


def test_a_bad_comparison_bridge_model_is_refused():
    with pytest.raises(ParameterError, match="comparison_bridge_model.*'fe', 'modal'"):
        run_scenario(load_scenario("paper-n5"), comparison_bridge_model="shell")
