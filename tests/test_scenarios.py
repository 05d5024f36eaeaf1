"""Scenario files: the paper's three cases load, state their readings, and bad files are refused.

Oracle: the paper (section 3): the dynamic cases are n = 5, 8.7 and 11.7 at 20 m/s on its bridge
and train, with the loads condensed at the cars' centres of gravity.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from railbridge import ParameterError
from railbridge.parameters import models_directory
from railbridge.scenario import load_scenario


@pytest.mark.parametrize("n", [5.0, 8.7, 11.7])
def test_paper_scenarios(n):
    scenario = load_scenario(f"paper-n{n:g}")
    assert scenario.conditions.speed == 20.0
    assert scenario.bridge.geometry.span_length == 36.0
    assert scenario.train.number_of_cars == 8
    assert {u.half_waves for u in scenario.irregularities.undulations} == {n}
    assert scenario.passage.load_model == "condensed"
    # the file says which sampling the paper's cases use, and why
    assert scenario.vehicle_run.sampling == "car"
    assert any("Sampling" in text and "Eq. 1" in text for text in scenario.meta.assumptions)


def variant(tmp_path: Path, old: str, new: str) -> Path:
    text = (models_directory() / "scenarios" / "paper-n5.toml").read_text()
    assert old in text
    path = tmp_path / "scenario.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    ("old", "new", "pattern"),
    [
        (
            "speed = 20.0",
            "speed = -20.0",
            r"\[conditions\] speed = -20\.0: Conditions\.speed must be > 0 \[m/s\]",
        ),
        (
            'sampling = "car"',
            'sampling = "cars"',
            r"RunOptions\.sampling must be one of .* \(did you mean 'car'\?\)",
        ),
        (
            'load_model = "condensed"',
            'load_model = "wheel"',
            r"PassageOptions\.load_model must be one of .* \(did you mean 'wheels'\?\)",
        ),
        ("[passage]", "[pasage]", r"unknown table \[pasage\] \(did you mean 'passage'\?\)"),
        (
            'irregularities = "paper-n5"',
            'irregularities = "paper-n6"',
            r"no irregularities file named 'paper-n6' \(did you mean 'paper-n5'\?\)",
        ),
        ("time_after = 1.0", "time_after = -1.0", r"PassageOptions\.time_after must be >= 0 \[s\]"),
    ],
)
def test_bad_scenarios(tmp_path, old, new, pattern):
    with pytest.raises(ParameterError, match=pattern):
        load_scenario(variant(tmp_path, old, new))


def test_a_bridge_step_too_long_for_the_passage_is_refused():
    import dataclasses

    from railbridge.analysis import run_scenario

    scenario = load_scenario("paper-n5")
    from railbridge.errors import RailbridgeWarning

    with pytest.warns(RailbridgeWarning, match="outside the usual range"):
        passage = dataclasses.replace(scenario.passage, time_step=0.5)
    scenario = dataclasses.replace(scenario, passage=passage)
    with pytest.raises(ParameterError, match=r"passage\.time_step = 0\.5 s leaves fewer than 100"):
        run_scenario(scenario)
