"""The paper's columns appear only where the scenario or the model files are the paper's.

Oracle: the files' own ``[meta] reference`` (``models/published/``): the paper's car and bridge
name ``paper-table3 car`` and ``paper-table3 bridge``, the paper's scenarios ``paper-table4 n5``
and so on; a user's bridge or scenario names none, and then no paper column is printed. The
published numbers are read from ``models/published/paper-table4.toml`` with :mod:`tomllib`.
"""

from __future__ import annotations

import dataclasses
import json
import tomllib
from pathlib import Path

import pytest

from railbridge.analysis import run_scenario
from railbridge.cli import main
from railbridge.output.report import format_summary, markdown_report, summarise
from railbridge.parameters.catalogue import models_directory
from railbridge.scenario import load_scenario

QUICK = Path(__file__).parent / "data" / "study" / "scenarios" / "quick.toml"
"""A cheap scenario of its own bridge and train (no ``[meta] reference``)."""

OWN_BRIDGE = """\
[meta]
name = "own-deck"
source = "a user's deck (test data)"

[material]
elastic_modulus = 3.4e10
poisson_ratio = 0.2

[section]
area = 5.0
vertical_bending_inertia = 2.5
lateral_bending_inertia = 20.0
torsion_constant = 5.0
mass_per_length = 12000.0
torsional_mass_inertia = 40000.0
bending_mass_inertia = 1.0

[geometry]
span_length = 25.0
number_of_elements = 25
track_eccentricity = 0.0

[supports]
start = ["ux", "uy", "uz", "rx"]
end = ["uy", "uz", "rx"]

[damping]
damping_ratio = 0.02
modes = [1, 3]
frequencies = [4.0, 20.0]
reference = "modes"
"""


def test_modes_of_a_user_s_bridge_has_no_shell_model_column(tmp_path, capsys):
    bridge = tmp_path / "own-deck.toml"
    bridge.write_text(OWN_BRIDGE, encoding="utf-8")
    assert main(["modes", "--bridge", str(bridge), "--output", str(tmp_path / "own")]) == 0
    out = capsys.readouterr().out
    assert "Car (Table 3)" in out  # the paper's car (its file names the table)
    assert "shell model" not in out and "Shell modes" not in out and "paper mode" not in out
    assert "bridge mode   1:" in out
    summary = json.loads((tmp_path / "own" / "modes.json").read_text())
    assert set(summary["table3"]) == {"car"}
    # the paper's bridge with a car of no published table: the bridge's columns only
    argv = ["modes", "--vehicle", "sprung-mass", "--output", str(tmp_path / "paper")]
    assert main(argv) == 0
    out = capsys.readouterr().out
    assert "Bridge (beam model; paper: shell model)" in out and "Car (Table 3)" not in out
    assert "vehicle mode  1:" in out
    summary = json.loads((tmp_path / "paper" / "modes.json").read_text())
    assert set(summary["table3"]) == {"bridge", "bridge_shell_only"}


@pytest.fixture(scope="module")
def quick_run():
    return run_scenario(load_scenario(QUICK))


def test_a_run_of_a_user_s_scenario_prints_no_paper_column(quick_run):
    assert quick_run.scenario.meta.reference is None
    summary = summarise(quick_run)
    text = format_summary(summary)
    assert "paper" not in text and "diff" not in text
    assert text.splitlines()[0].split() == ["result", "maximum", "unit"]
    report = markdown_report(quick_run, summary)
    assert "| result | dynamic | at train position | quasi-static | amplification |" in report
    assert "| paper |" not in report


def test_a_scenario_naming_the_paper_s_column_prints_it(quick_run):
    meta = dataclasses.replace(quick_run.scenario.meta, reference="paper-table4 n5")
    run = dataclasses.replace(
        quick_run, scenario=dataclasses.replace(quick_run.scenario, meta=meta)
    )
    summary = summarise(run)
    text = format_summary(summary)
    assert text.splitlines()[1].split() == ["result", "model", "paper", "diff", "unit"]
    table = tomllib.loads((models_directory() / "published" / "paper-table4.toml").read_text())
    published = {row["result"]: row["n5"] for row in table["row"]}
    rows = {row["result"]: row for row in summary["table4"]}
    assert (
        rows["vertical bending moment midspan"]["paper"]
        == published["vertical bending moment midspan"]
    )
    assert "| paper |" in markdown_report(run, summary)
