"""A bridge file that names a modes file: the scenario chain, the coupled interaction and the
EN 1991-2 check on imported modes (:class:`railbridge.bridge.imported.ImportedBridge`).

The deck is our own 36 m beam (Table 2) written as a modes file (40 modes, sections at the
quarter span, mid-span and the first bearing, every reaction, the influence lines of a unit
vertical force, lateral force and torque). The oracles are independent of the imported path:
our FE passage in Exudyn (the beam's 438 DOFs, its Rayleigh damping), the coupled cars and
closed-form modes in one ODE system by ``solve_ivp`` (:func:`railbridge.verification.
oracles.linear_car.coupled_vehicle_ode`), our beam's own EN 1991-2 sweep.
"""

from __future__ import annotations

import dataclasses
import json
import warnings

import numpy as np
import pytest

from railbridge.analysis import run_scenario
from railbridge.bridge import beam_model, beam_modes, load_bridge
from railbridge.bridge.damping import rayleigh_damping_ratio
from railbridge.bridge.imported import ImportedBridge
from railbridge.errors import ParameterError, RailbridgeWarning
from railbridge.quantities import TABLE4
from railbridge.scenario import load_scenario
from railbridge.verification.imported import train_part_maxima


def write_deck(folder, bridge, **options):
    """Our beam as a bridge file naming its modes file (the manual's helper)."""
    from railbridge.verification.imported import imported_beam_bridge

    return imported_beam_bridge(folder, bridge, **options)


@pytest.fixture(scope="module")
def paper_runs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("imported")
    base = load_scenario("paper-n5")
    imported = load_bridge(write_deck(folder, base.bridge))
    assert isinstance(imported, ImportedBridge)
    return run_scenario(dataclasses.replace(base, bridge=imported)), run_scenario(base), base


def test_the_paper_scenario_on_imported_modes_against_our_fe_passage(paper_runs):
    # every Table 4 maximum within 1 % of the FE passage's train part (the accuracy required of
    # a bridge imported from its modes against the same beam's FE passage);
    # measured: 0.6 % on the horizontal moment, the others 0.03-0.7 %
    imported, fe, base = paper_runs
    for item in TABLE4:
        ours = imported.result.maximum(item.name).value
        reference = train_part_maxima(fe)[item.name]
        assert abs(ours - reference) <= 0.01 * abs(reference), (item.name, ours, reference)
    # the deck's acceleration (to 30 Hz) with the beam's damping mode by mode: 0.2 % measured
    peak, reference = imported.passage.deck_acceleration.peak, fe.passage.deck_acceleration.peak
    assert abs(peak - reference) <= 0.01 * reference
    # the dynamic amplification against the quasi-static of the file's influence lines
    for name, value in fe.assessment.amplification.items():
        other = imported.assessment.amplification[name]
        assert np.isnan(value) == np.isnan(other)
        if not np.isnan(value):
            assert abs(other - value) <= 0.01 * value, name
    metadata = imported.result.metadata
    assert metadata["bridge_model"] == "imported modes"
    assert metadata["imported_modes"]["not_carried"] == []


def test_a_file_without_a_section_reports_what_it_carries(tmp_path):
    base = load_scenario("paper-n5")
    path = write_deck(tmp_path, base.bridge, modes=20, sections={"midspan": 18.0})
    run = run_scenario(dataclasses.replace(base, bridge=load_bridge(path)))
    histories = run.result.histories
    assert "torsion moment quarter span" not in histories
    assert "vertical bending moment midspan" in histories
    assert "torsion moment quarter span" in run.result.metadata["imported_modes"]["not_carried"]
    # the file's own sections and reactions, under their names and units
    assert run.result.units["midspan My"] == "N m" and run.result.units["reaction start uz"] == "N"
    np.testing.assert_array_equal(histories["reaction start uz"], histories["Z reaction node 1"])
    from railbridge.output.report import markdown_report, summarise

    summary = summarise(run)
    assert "torsion moment quarter span" not in {row["result"] for row in summary["table4"]}
    report = markdown_report(run, summary)
    assert "Not in the modes file, so not reported: torsion moment quarter span" in report
    assert "| reaction end uz |" in report
    assert {row["result"] for row in summary["file_results"]} >= {"midspan My", "reaction end uz"}


def test_the_coupled_interaction_on_imported_modes_against_the_independent_ode(tmp_path):
    # two cars coupled to the deck given by its modes file, against the cars' linear model and
    # the beam's closed-form modes in one ODE system (the oracle of tests/
    # test_interaction_scenario.py): the same tolerances as our own beam there
    from railbridge.verification.coupled_scenario import (
        coupled_scenario,
        coupled_scenario_comparison,
    )

    scenario = coupled_scenario(2, 20.0, "modal")
    path = write_deck(tmp_path, scenario.bridge, ratios=0.0, eccentricity=0.0)
    run = run_scenario(dataclasses.replace(scenario, bridge=load_bridge(path)))
    found = coupled_scenario_comparison(run, scenario.bridge)
    for name in ("deflection", "acceleration"):
        ours, oracle = found[name]
        peak = np.max(np.abs(oracle))
        assert abs(np.max(np.abs(ours)) - peak) <= 1e-3 * peak, name
        assert np.max(np.abs(ours - oracle)) <= 5e-3 * peak, name
    assert run.coupling.iterations >= 2
    assert run.uncoupled is not None


def test_the_en1991_sweep_on_imported_modes_against_our_beams(tmp_path):
    # the same damping mode by mode (the beam's Rayleigh ratios in the file): measured 2.6e-4
    # on the acceleration, 1.6e-4 on the deflection, against our beam's modal sweep
    from railbridge.codes.dynamic_check import check_damping, imported_train_sweep, train_sweep
    from railbridge.loads.axle_trains import hslm_a_trains

    bridge = load_bridge("box-girder-36m")
    model = beam_model(bridge)
    damping, first, counting = check_damping(model, 0.01)
    ratios = rayleigh_damping_ratio(damping.alpha, damping.beta, beam_modes(model, 40).frequencies)
    imported = load_bridge(write_deck(tmp_path, bridge, ratios=ratios))
    train = hslm_a_trains()[0]
    speeds = np.array([50.0, 60.0, 70.0])
    args = (train, speeds)
    tail = (counting, bridge.geometry.track_eccentricity, np.array([]), [18.0])
    ours = imported_train_sweep((imported.deck, *args, np.asarray(ratios), *tail))
    theirs = train_sweep((model, *args, damping, *tail))
    for name in ("acceleration", "displacement"):
        a, b = getattr(ours, name), getattr(theirs, name)
        assert np.max(np.abs(a - b)) <= 2e-3 * np.max(b), name
    assert abs(ours.static_displacement - theirs.static_displacement) <= 1e-3 * (
        theirs.static_displacement
    )


def test_the_check_on_an_imported_two_span_deck(tmp_path):
    # the two-span beam exported with its bearings: the check finds the same first and counting
    # frequencies and the same static deflections of the two spans' middles as on the beam; with
    # the beam's Rayleigh damping mode by mode, the same sweep (the check itself damps every
    # imported mode with the code's ratio, our beam by Rayleigh's fit at n0 and the counting
    # frequency: measured 13 % apart in the peak acceleration near resonance)
    from railbridge.codes.dynamic_check import (
        check_bridge,
        check_damping,
        imported_train_sweep,
        train_sweep,
    )
    from railbridge.loads.axle_trains import hslm_a_trains

    bridge = load_bridge("box-girder-2x18m")
    model = beam_model(bridge)
    damping, first, counting = check_damping(model, 0.015)
    ratios = rayleigh_damping_ratio(damping.alpha, damping.beta, beam_modes(model, 40).frequencies)
    path = write_deck(
        tmp_path, bridge, sections={"pier": 18.0}, ratios=ratios, supports=(0.0, 18.0, 36.0)
    )
    imported = load_bridge(path)
    assert imported.geometry.number_of_spans == 2
    trains = hslm_a_trains()[:1]
    options = {"trains": trains, "speed_step": 20 / 3.6, "damping_ratio": 0.015}
    with pytest.warns(RailbridgeWarning, match="not the bridge file's own damping_ratio = 0.03"):
        theirs = check_bridge(bridge, 160 / 3.6, **options)
    ours = check_bridge(imported, 160 / 3.6, **options)  # the modes file's own ratios differ
    assert ours.first_frequency == pytest.approx(theirs.first_frequency, rel=1e-6)
    assert ours.counting_frequency == pytest.approx(theirs.counting_frequency, rel=1e-6)
    np.testing.assert_allclose(ours.sweeps[0].span_static, theirs.sweeps[0].span_static, rtol=2e-3)
    speeds = np.array([45.0, 53.0])
    tail = (counting, bridge.geometry.track_eccentricity, np.array([]), [9.0, 27.0])
    a = imported_train_sweep((imported.deck, trains[0], speeds, np.asarray(ratios), *tail))
    b = train_sweep((model, trains[0], speeds, damping, *tail))
    for name in ("acceleration", "span_displacements"):
        x, y = getattr(a, name), getattr(b, name)
        assert np.max(np.abs(x - y)) <= 2e-3 * np.max(y), name


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda t: t.replace('file = "deck.json"', 'file = "missing.json"'), "no such file"),
        (lambda t: t.replace('file = "deck.json"', 'file = ""'), "must name the modes file"),
        (lambda t: t + "\n[material]\nelastic_modulus = 1.0\n", "unknown table [material]"),
        (lambda t: t + "span_length = 30.0\n", "disagrees with the modes file"),
        (lambda t: t + "supports = [0.0, 20.0]\n", "supports must run from 0 to the span"),
        (lambda t: t + "supports = [0.0, 20.0, 10.0, 36.0]\n", "strictly increasing"),
        (lambda t: t.replace("[modes]", "[modes]\ndamping_ratio = 1.5"), "damping_ratio"),
    ],
)
def test_bad_imported_bridge_files_are_refused(tmp_path, change, message):
    path = write_deck(tmp_path, load_bridge("box-girder-36m"), modes=6)
    path.write_text(change(path.read_text()))
    with pytest.raises(ParameterError, match=f"{path}.*" + message.replace("[", r"\[")):
        load_bridge(path)


def test_a_file_without_damping_needs_the_bridge_files(tmp_path):
    path = write_deck(tmp_path, load_bridge("box-girder-36m"), modes=6)
    document = json.loads((tmp_path / "deck.json").read_text())
    for mode in document["modes"]:
        del mode["damping_ratio"]
    (tmp_path / "deck.json").write_text(json.dumps(document))
    with pytest.raises(ParameterError, match=r"\[modes\] damping_ratio is not given"):
        load_bridge(path)
    path.write_text(path.read_text().replace("[modes]", "[modes]\ndamping_ratio = 0.03"))
    with warnings.catch_warnings():
        warnings.simplefilter("error", RailbridgeWarning)
        bridge = load_bridge(path)
    assert np.all(bridge.damping_ratios == 0.03)
    # equal by parameters and the file's hash, not by its arrays: a study key can hold it
    assert bridge == load_bridge(path) and hash(bridge) == hash(load_bridge(path))


def test_the_commands_on_a_scenario_and_a_study_naming_an_imported_deck(tmp_path, capsys):
    # the scenario file names the bridge file by path; `railbridge run` writes its folder whole
    # with the imported section, a sweep of two speeds runs through the study store
    from railbridge.cli import main

    write_deck(tmp_path, load_bridge("box-girder-36m"), modes=20)
    base = (load_scenario("paper-n5").path).read_text(encoding="utf-8")
    # (a deck of imported modes has no load scheme: the key would be given but unused)
    text = (
        base.replace('bridge = "box-girder-36m"', 'bridge = "deck.toml"')
        .replace('reference = "paper-table4 n5"\n', "")
        .replace('load_scheme = "consistent"\n', "")
    )
    (tmp_path / "scenario.toml").write_text(text, encoding="utf-8")
    output = tmp_path / "out"
    arguments = ["run", str(tmp_path / "scenario.toml"), "--output", str(output), "--json"]
    assert main([*arguments, "--no-compare"]) == 0
    printed = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    summary = json.loads((output / "summary.json").read_text(encoding="utf-8"))
    assert printed["table4"] == summary["table4"] and len(summary["table4"]) == len(TABLE4)
    assert summary["metadata"]["bridge_model"] == "imported modes"
    assert "## The deck's imported modes" in (output / "report.md").read_text(encoding="utf-8")
    (tmp_path / "study.toml").write_text(
        '[meta]\nname = "imported sweep"\nsource = "test"\n[base]\nscenario = "scenario.toml"\n'
        '[grid]\n"conditions.speed" = [20.0, 30.0]\n',
        encoding="utf-8",
    )
    assert main(["sweep", str(tmp_path / "study.toml"), "--output", str(tmp_path / "s")]) == 0
    table = json.loads((tmp_path / "s" / "sweep.json").read_text(encoding="utf-8"))
    assert len(table["rows"]) == 2


def test_a_chain_of_simply_supported_decks_against_our_single_span_fe():
    # chain-2x18m (box-girder-18m twice, a joint at the pier) as one deck of imported modes,
    # four constant axle forces at 30 m/s: each deck's mid-span moment, bearings and deflection
    # against our FE passage on the single 18 m span under the same forces (for deck 2 the
    # forces 18 m further back), with that span's Rayleigh damping (the chain's decks carry it
    # mode by mode); measured 0.18 % (moment), 0.40 % (bearings), 0.08 % (deflection) of the
    # peaks (the manual's checks)
    from railbridge.verification.imported_chain import chain_checks

    chain = load_bridge("chain-2x18m")
    assert chain.geometry.support_positions == (0.0, 18.0, 36.0)
    assert chain.deck.joints and abs(chain.deck.joints[0] - 18.0) < 1e-5
    checks = chain_checks()
    assert len(checks) == 8
    for check in checks:
        assert check.passed, (check.name, check.error, check.tolerance)


@pytest.mark.parametrize(
    ("decks", "message"),
    [
        ('["box-girder-18m"]', "at least two decks"),
        ('["box-girder-18m", "box-girder-2x18m"]', "has 2 spans"),
        ('["box-girder-18m", "no-such-deck"]', r"decks\[2\]"),
    ],
)
def test_bad_chains_are_refused(tmp_path, decks, message):
    path = tmp_path / "chain.toml"
    path.write_text(f'[meta]\nname = "c"\nsource = "test"\n[chain]\ndecks = {decks}\n')
    with pytest.raises(ParameterError, match=message):
        load_bridge(path)


def test_the_studies_read_an_imported_decks_modes():
    # the worst-case explanation and the resonance map mark the deck's modes: a modes file's
    from railbridge.analysis import deck_modes

    chain = deck_modes(load_bridge("chain-2x18m"))
    assert chain.frequencies[0] == pytest.approx(13.277, rel=1e-3)
    assert chain.names[0] == "mode 1 (vertical)"
    beam = deck_modes(load_bridge("box-girder-36m"))
    assert beam.names[0] == "vertical bending 1"


def test_chain_decks_and_bad_modes_documents_are_refused(tmp_path):
    # a chain's deck of several spans (a modes bridge with supports) and decks of different
    # eccentricities without the chain's own; a modes file whose sections are a list, or whose
    # joints are not inside the deck
    write_deck(tmp_path, load_bridge("box-girder-2x18m"), modes=6, supports=(0.0, 18.0, 36.0))
    (tmp_path / "chain.toml").write_text(
        '[meta]\nname = "c"\nsource = "test"\n[chain]\ndecks = ["deck.toml", "box-girder-18m"]\n'
    )
    with pytest.raises(ParameterError, match="deck 1 .* has 2 spans"):
        load_bridge(tmp_path / "chain.toml")
    single = tmp_path / "single"
    single.mkdir()
    write_deck(single, load_bridge("box-girder-18m"), modes=6, eccentricity=0.0)
    (tmp_path / "chain.toml").write_text(
        '[meta]\nname = "c"\nsource = "test"\n'
        '[chain]\ndecks = ["single/deck.toml", "box-girder-18m"]\n'
    )
    with pytest.raises(ParameterError, match="different track eccentricities"):
        load_bridge(tmp_path / "chain.toml")
    with open(tmp_path / "chain.toml", "a") as file:
        file.write("[geometry]\ntrack_eccentricity = 1.0\n")
    assert load_bridge(tmp_path / "chain.toml").geometry.track_eccentricity == 1.0
    document = json.loads((single / "deck.json").read_text())
    for key, value, message in (
        ("sections", ["midspan"], "sections must be an object"),
        ("joints_m", [20.0], "joints_m must be strictly increasing positions inside the deck"),
    ):
        bad = dict(document, **{key: value})
        (single / "bad.json").write_text(json.dumps(bad))
        from railbridge.bridge.imported import load_modes

        with pytest.raises(ParameterError, match=message):
            load_modes(single / "bad.json")


def test_a_chain_counts_each_decks_own_frequencies():
    # max(30 Hz, 1.5 n0, n3) of each deck (the 18 m deck's third bending mode, 119.5 Hz), not
    # the merged decks' third mode (their second, 53.1 Hz)
    from railbridge.analysis import counting_frequency, deck_modes

    chain = load_bridge("chain-2x18m")
    single = counting_frequency(deck_modes(load_bridge("box-girder-18m")))
    assert chain.deck.counting_frequency == pytest.approx(single, rel=1e-6)
    assert single == pytest.approx(119.5, rel=1e-3)
