"""A bridge's modes imported from another FE program (:mod:`railbridge.bridge.imported`).

The oracle: the paper's 36 m beam built in OpenSeesPy (a different FE code: its own
``elasticBeamColumn`` elements, its own eigen-solver), exported with
:func:`railbridge.bridge.opensees_export.export_opensees_modes`, imported, and the paper's n = 5
loads run on its modes, against railbridge's own FE beam and FE passage. Skipped where
``openseespy`` is not installed (``pip install 'railbridge[opensees]'``; it needs the system's
BLAS/LAPACK libraries), with that reason.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from railbridge.bridge import beam_model, load_bridge
from railbridge.bridge.imported import load_modes, write_modes
from railbridge.bridge.imported_passage import beam_modes_file, solve_imported_passage
from railbridge.bridge.modes import beam_modes
from railbridge.bridge.sections import Readings
from railbridge.errors import ParameterError


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    ops = pytest.importorskip(
        "openseespy.opensees", reason="openseespy not installed (the 'opensees' extra)"
    )
    from railbridge.bridge.opensees_export import build_opensees_beam, export_opensees_modes

    bridge = load_bridge("box-girder-36m")
    model = beam_model(bridge)
    nodes = build_opensees_beam(ops, bridge, model)  # the user's model
    path = tmp_path_factory.mktemp("modes") / "opensees.json"
    last = len(nodes)
    export_opensees_modes(
        ops,
        nodes,
        40,
        name="paper deck in OpenSees",
        path=path,
        # Table 4's sections (the end of element 18 is x = 9 m) and bearings, named as ours
        sections={"quarter span": (18, "end"), "midspan": (36, "end"), "start": (1, "start")},
        reactions={
            f"{end} {dof}": (node, dof)
            for end, node in (("start", 1), ("end", last))
            for dof in ("uy", "uz", "rx")
        },
    )
    ops.wipe()
    return bridge, model, load_modes(path), path


def test_the_opensees_modes_against_our_beam(exported):
    bridge, model, imported, _ = exported
    ours = beam_modes(model, 12)
    for family in ("vertical bending", "lateral bending", "axial"):
        for frequency in ours.family(family):
            nearest = imported.frequencies[np.argmin(np.abs(imported.frequencies - frequency))]
            assert nearest == pytest.approx(frequency, rel=0.005), family
    # OpenSees's shapes are mass-normalised: the first mode's mid-span amplitude is
    # sqrt(2 / (m L)) (the closed form of a simply supported beam)
    section = bridge.section
    mid = imported.stations.size // 2
    expected = math.sqrt(2.0 / (section.mass_per_length * bridge.geometry.span_length))
    assert abs(imported.vertical[mid, 0]) == pytest.approx(expected, rel=0.005)
    # OpenSees's statics (its unit loads, element end forces and reactions) against ours: the
    # influence lines of the same beam (measured 2e-11)
    own = beam_modes_file(
        model,
        beam_modes(model, 6),
        name="own",
        source="railbridge",
        sections={"quarter span": 9.0, "midspan": 18.0, "start": 0.0},
    )
    # both with a station 0.1 mm inside each section's element, where its force's line takes
    # its jump: at the nodes the same statics (1e-6); at those stations OpenSees's line is the
    # node's plus the jump, ours the unit load there: apart by the load's share eps / l = 2e-4
    np.testing.assert_array_equal(own.stations, imported.stations)
    nodes = np.asarray(model.node_positions)
    at_nodes = np.isin(own.stations, nodes)
    assert np.count_nonzero(~at_nodes) == 3
    for kind in ("vertical", "lateral", "torque"):
        lines = imported.influence_lines(kind)
        assert len(lines) == 3 * 6 + 6
        largest = max(np.max(np.abs(line)) for line in own.influence_lines(kind).values())
        for name, line in lines.items():
            reference = own.influence_lines(kind)[name]
            tolerance = 1e-6 * np.max(np.abs(reference)) + 1e-9 * largest  # zero lines: round-off
            assert np.max(np.abs(line - reference)[at_nodes]) <= tolerance, (kind, name)
            inside = np.abs(line - reference)[~at_nodes]
            assert np.max(inside) <= 5e-4 * np.max(np.abs(reference)) + 1e-9 * largest, name


def test_the_paper_scenario_on_the_opensees_modes_against_our_fe_passage(exported, tmp_path):
    # the paper's n = 5 scenario on a bridge file naming the OpenSees export (with our beam's
    # Rayleigh damping mode by mode): every Table 4 maximum within 1 % of our FE passage's train
    # part, the accuracy required of a bridge imported from its modes (measured 0.05-0.7 %), the
    # deck acceleration 0.1 %
    import dataclasses
    import json

    from railbridge.analysis import run_scenario
    from railbridge.bridge import bridge_rayleigh
    from railbridge.bridge.damping import rayleigh_damping_ratio
    from railbridge.quantities import TABLE4
    from railbridge.scenario import load_scenario
    from railbridge.verification.imported import train_part_maxima

    bridge, model, _, path = exported
    document = json.loads(path.read_text())
    rayleigh = bridge_rayleigh(bridge, beam_modes(model, 10))
    for mode in document["modes"]:
        ratio = rayleigh_damping_ratio(rayleigh.alpha, rayleigh.beta, mode["frequency_hz"])
        mode["damping_ratio"] = float(ratio)
    (tmp_path / "deck.json").write_text(json.dumps(document))
    (tmp_path / "deck.toml").write_text(
        '[meta]\nname = "opensees deck"\nsource = "test"\n[modes]\nfile = "deck.json"\n'
        "[geometry]\ntrack_eccentricity = 2.4\n"
    )
    base = load_scenario("paper-n5")
    run = run_scenario(dataclasses.replace(base, bridge=load_bridge(tmp_path / "deck.toml")))
    fe = run_scenario(base)
    for item in TABLE4:
        reference = train_part_maxima(fe)[item.name]
        value = run.result.maximum(item.name).value
        assert abs(value - reference) <= 0.01 * abs(reference), (item.name, value, reference)
    peak, reference = run.passage.deck_acceleration.peak, fe.passage.deck_acceleration.peak
    assert abs(peak - reference) <= 0.01 * reference
    # the passage function alone, with the beam's Rayleigh coefficients: the deflection
    response = solve_imported_passage(
        load_modes(path),
        fe.moving_loads,
        fe.response.time_step,
        damping=(fe.damping.alpha, fe.damping.beta),
    )
    ours = fe.section(18.0)["uz"][:, 0]
    ours = ours - ours[0]
    assert np.max(np.abs(response.displacement(18.0) - ours)) < 0.01 * np.max(np.abs(ours))


def test_our_beam_exports_the_same_file_and_runs_on_it(tmp_path):
    from railbridge.analysis import run_scenario
    from railbridge.scenario import load_scenario

    bridge = load_bridge("box-girder-36m")
    model = beam_model(bridge)
    own = beam_modes_file(
        model, beam_modes(model, 40), name="own", source="railbridge", sections={"midspan": 18.0}
    )
    path = write_modes(own, tmp_path / "own.json")
    again = load_modes(path)
    np.testing.assert_array_equal(again.frequencies, own.frequencies)
    np.testing.assert_array_equal(again.vertical, own.vertical)
    assert set(again.reactions) >= {"start uz", "end uz"}
    run = run_scenario(load_scenario("paper-n5"))
    response = solve_imported_passage(
        again,
        run.moving_loads,
        run.response.time_step,
        damping=(run.damping.alpha, run.damping.beta),
    )
    ours = run.section(18.0)
    deflection = ours["uz"][:, 0] - ours["uz"][0, 0]
    assert np.max(np.abs(response.displacement(18.0) - deflection)) < 0.005 * np.max(
        np.abs(deflection)
    )
    # the mid-span moment and a bearing's reaction, by mode displacement plus the static
    # correction from the file's influence lines (measured 0.21 % and 0.93 % of their peaks;
    # without the correction 3.6 % and 75 %)
    moment = ours["My"][:, 0] - ours["My"][0, 0]
    error = np.max(np.abs(response.section_force("midspan", "My_N_m") - moment))
    assert error < 0.01 * np.max(np.abs(moment))
    reaction = run.response.read(Readings.reactions(model, ["start uz"]))[:, 0]
    reaction = reaction - reaction[0]
    error = np.max(np.abs(response.reaction("start uz") - reaction))
    assert error < 0.01 * np.max(np.abs(reaction))
    assert len(again.influence) == 6 + len(again.reactions)


def good_document():
    return {
        "format": "railbridge-modes-1",
        "meta": {"name": "two modes", "source": "test"},
        "span_length_m": 10.0,
        "stations_m": [0.0, 5.0, 10.0],
        "modes": [
            {"frequency_hz": 2.0, "modal_mass_kg": 1000.0, "vertical_m": [0.0, 1.0, 0.0]},
            {"frequency_hz": 8.0, "modal_mass_kg": 1000.0, "vertical_m": [0.0, 0.0, 0.0]},
        ],
    }


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.update(modes=[]), "non-empty"),
        (lambda d: d.update(stations_m=[0.0, 6.0, 5.0]), "strictly increasing"),
        (lambda d: d.update(stations_m=[0.0, 5.0, 9.0]), "cover the deck"),
        (lambda d: d["modes"][0].update(frequency_rad_s=12.0), "frequency_hz"),
        (lambda d: d.update(stations_mm=[0.0, 5000.0, 10000.0]), "stations_m"),
        (lambda d: d["modes"][0].update(vertical_m=[0.0, float("nan"), 0.0]), "not finite"),
        (lambda d: d["modes"][1].update(vertical_m=[0.0, 1.0]), "3 values"),
        (lambda d: d["modes"][1].update(frequency_hz=1.0), "increasing frequency"),
        (lambda d: d["modes"][0].update(modal_mass_kg=-1.0), "modal_mass_kg must be > 0"),
        (lambda d: d["modes"][0].pop("vertical_m"), "missing key 'vertical_m'"),
        (lambda d: d.update(influence_lines={"midspan My": [0.0, 1.0, 0.0]}), "of no section"),
    ],
)
def test_bad_modes_files_are_refused(tmp_path, change, message):
    document = good_document()
    change(document)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document).replace("NaN", "NaN"))
    with pytest.raises(ParameterError, match=message):
        load_modes(path)


def test_the_manuals_imported_mode_checks():
    # one imported mode under a moving force against the undamped modal equation's closed form
    # (1e-3 of its peak), and the paper's loads on our beam's modes file against the FE passage
    from railbridge.verification.imported import imported_mode_checks

    checks = imported_mode_checks()
    assert len(checks) == 4
    for check in checks:
        assert check.passed, (check.name, check.error, check.tolerance)


def test_a_two_span_beam_from_opensees_against_the_closed_form_and_our_multi_span_beam(tmp_path):
    # two equal continuous spans of the paper's section (models/bridges/box-girder-2x18m.toml):
    # the antisymmetric mode is a pinned 18 m span, the symmetric one a clamped-pinned span
    # (Blevins, table 8-1); a moving force's deflection in span 1 against our FE passage
    ops = pytest.importorskip(
        "openseespy.opensees", reason="openseespy not installed (the 'opensees' extra)"
    )
    from railbridge.bridge.opensees_export import build_opensees_beam, export_opensees_modes
    from railbridge.bridge.passage import solve_passage
    from railbridge.loads.moving_loads import MovingLoads

    bridge = load_bridge("box-girder-2x18m")
    model = beam_model(bridge)
    nodes = build_opensees_beam(ops, bridge, model)
    imported = export_opensees_modes(ops, nodes, 16, name="two spans", path=tmp_path / "m.json")
    ops.wipe()
    imported = load_modes(tmp_path / "m.json")
    section = bridge.section
    stiffness = bridge.material.elastic_modulus * section.vertical_bending_inertia
    for root in (math.pi, 3.926602312):
        expected = (
            (root / 18.0) ** 2 * math.sqrt(stiffness / section.mass_per_length) / (2 * math.pi)
        )
        nearest = imported.frequencies[np.argmin(np.abs(imported.frequencies - expected))]
        assert nearest == pytest.approx(expected, rel=0.005)
    step, speed, force = 2e-3, 20.0, -500e3
    time = np.arange(0.0, 36.0 / speed + 1.0, step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [force])
    ours = solve_passage(model, moving, step, damping=(0.0, 0.0)).read(
        Readings.displacements(model, [9.0])
    )[:, 0]
    ours = ours - ours[0]
    theirs = solve_imported_passage(imported, moving, step, damping=(0.0, 0.0)).displacement(9.0)
    assert np.max(np.abs(theirs - ours)) < 0.01 * np.max(np.abs(ours))


def test_the_opensees_example_deck_against_our_two_span_beam(tmp_path):
    # examples/opensees_deck: a user's OpenSeesPy model of the two-span deck, exported, its
    # bridge file and the paper's scenario on it; against our FE passage on box-girder-2x18m
    # (the same deck, our elements and solver), with our beam's Rayleigh damping mode by mode:
    # every Table 4 maximum within 1 % (the mid-span deflection is the pier's: zero in both)
    import dataclasses
    import importlib.util
    import json
    import shutil

    pytest.importorskip(
        "openseespy.opensees", reason="openseespy not installed (the 'opensees' extra)"
    )
    from railbridge.analysis import run_scenario
    from railbridge.bridge import bridge_rayleigh
    from railbridge.bridge.damping import rayleigh_damping_ratio
    from railbridge.quantities import TABLE4
    from railbridge.scenario import load_scenario
    from railbridge.verification.imported import train_part_maxima

    example = Path(__file__).resolve().parent.parent / "examples" / "opensees_deck"
    spec = importlib.util.spec_from_file_location("export_deck", example / "export_deck.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    for name in ("deck.toml", "scenario.toml"):
        shutil.copy(example / name, tmp_path / name)
    assert module.main(["--output", str(tmp_path / "deck-modes.json")]) == 0
    scenario = load_scenario(tmp_path / "scenario.toml")  # the example as it is
    assert scenario.bridge.geometry.number_of_spans == 2
    beam = load_bridge("box-girder-2x18m")
    model = beam_model(beam)
    rayleigh = bridge_rayleigh(beam, beam_modes(model, 10))
    document = json.loads((tmp_path / "deck-modes.json").read_text())
    for mode in document["modes"]:
        ratio = rayleigh_damping_ratio(rayleigh.alpha, rayleigh.beta, mode["frequency_hz"])
        mode["damping_ratio"] = float(ratio)
    (tmp_path / "deck-modes.json").write_text(json.dumps(document))
    toml = (tmp_path / "deck.toml").read_text().replace("damping_ratio = 0.03", "")
    (tmp_path / "deck.toml").write_text(toml)
    run = run_scenario(load_scenario(tmp_path / "scenario.toml"))
    reference_scenario = dataclasses.replace(scenario, bridge=beam)
    fe = run_scenario(reference_scenario)
    for item in TABLE4:
        reference = train_part_maxima(fe)[item.name]
        value = run.result.maximum(item.name).value
        if item.name == "vertical displacement midspan":
            assert abs(value) < 1e-9 and abs(reference) < 1e-9
            continue
        # the peak magnitudes: the quarter span's torsion swings to +665.1 and -665.8 kN m in
        # the FE passage, so the sign of its larger extreme flips with a 0.1 % change
        assert abs(abs(value) - abs(reference)) <= 0.01 * abs(reference), (item.name, value)
    peak, reference = run.passage.deck_acceleration.peak, fe.passage.deck_acceleration.peak
    assert abs(peak - reference) <= 0.01 * reference
    # the file's own results are reported too: the pier's reaction (no Table 4 row) against
    # ours, the train's part (the train is off the deck at the first step; measured 0.62 %)
    pier = fe.response.read(Readings.reactions(fe.beam, ["pier 1 uz"]))[:, 0]
    pier = pier - pier[0]
    reference = pier[np.argmax(np.abs(pier))]
    value = run.result.maximum("reaction pier 1 uz").value
    assert run.result.units["reaction pier 1 uz"] == "N"
    assert abs(value - reference) <= 0.01 * abs(reference), (value, reference)


def test_our_modes_files_influence_lines_hold_the_jump_at_a_section():
    # the verification manual's rows: the shear and torque lines of our beam's modes file against
    # the simply supported beam's statics, just after the bearing (the jump) and either side of
    # the mid-span section
    from railbridge.verification.imported import SHEAR_LINE_TOLERANCE, influence_line_checks

    checks = influence_line_checks()
    assert len(checks) == 5
    for check in checks:
        assert check.tolerance == SHEAR_LINE_TOLERANCE
        assert check.passed, (check.name, check.measured, check.expected)
