"""``railbridge new bridge|scenario|vehicle``: the templates load and run as they are, hold the
example files' numbers, and cover every key of the schema.

Oracles: the bundled example files the templates take their values from (the paper's box girder,
car and n = 5 case); the classes' own defaults, for what a commented key means; closed forms of a
simply supported Euler-Bernoulli beam (its first bending frequency, Blevins 1979 table 8-1a; its
bearing reactions q L / 2 under the self weight) and of a sprung mass (sqrt(k / m) / (2 pi)), for
what the templates run; the dataclasses' fields, for the keys; :mod:`tomllib`, for the values.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from railbridge.analysis import run_scenario
from railbridge.bridge.files import load_bridge
from railbridge.bridge.parameters import Bridge, BridgeSection
from railbridge.cli import main
from railbridge.closed_form import bending_frequency
from railbridge.constants import STANDARD_GRAVITY
from railbridge.parameters.schema import quantity_field
from railbridge.parameters.templates import (
    document_tables,
    field_docs,
    template_text,
    toml_value,
)
from railbridge.scenario import TABLES, PassageOptions, QuasiStaticOptions, load_scenario
from railbridge.vehicles.modes import vehicle_modes
from railbridge.vehicles.registry import (
    ENTRY_POINT_GROUP,
    load_vehicle,
    refresh_vehicle_types,
    vehicle_type,
)
from railbridge.vehicles.run_options import RunOptions

ROOT = Path(__file__).resolve().parent.parent

FIRST_FREQUENCY_TOLERANCE = 1e-3
"""The template's 72-element beam against the closed-form first bending frequency [-] (the
elements' error is far below; the margin is the eigen-solver's and the 3D beam's shear-free
coupling, none)."""

AT_REST = 1e-9
"""The deck's bearing reactions before the train arrives against q L / 2 [-]: it starts at rest
under its weight; Newmark's round-off over the first steps."""

FREQUENCY_TOLERANCE = 1e-9
"""Exudyn's sprung-mass mode against sqrt(k / m) / (2 pi) [-]: an eigen-solver's round-off."""


def new(tmp_path: Path, *arguments: str) -> Path:
    """``railbridge new KIND NAME ...`` into ``tmp_path``; the file it wrote."""
    kind, name, *options = arguments
    output = tmp_path / f"{name}.toml"
    assert main(["new", kind, name, "--output", str(output), *options]) == 0
    return output


def test_the_bridge_template_holds_the_paper_deck_and_checks(tmp_path, capsys):
    path = new(tmp_path, "bridge", "my-deck")
    assert f"Written: {path}" in capsys.readouterr().out
    bridge = load_bridge(path)  # no warning: warnings are errors in the tests
    paper = load_bridge("box-girder-36m")
    assert bridge.meta.name == "my-deck"
    assert (bridge.material, bridge.section, bridge.supports) == (
        paper.material,
        paper.section,
        paper.supports,
    )
    assert bridge.geometry.span_length == paper.geometry.span_length
    assert bridge.geometry.number_of_elements == paper.geometry.number_of_elements
    # the commented keys take the classes' defaults
    assert bridge.geometry.track_eccentricity == 0.0
    assert (bridge.damping.reference, bridge.damping.modes) == ("modes", (1, 5))
    # EN 1991-2 check: one train at two speeds (40 m/s and 1.2 x 150 km/h)
    output = tmp_path / "check"
    arguments = ["--quiet", "check", str(path), "--line-speed-kmh", "150", "--trains", "A1"]
    assert main([*arguments, "--speed-step-kmh", "90", "--output", str(output)]) == 0
    summary = json.loads((output / "check.json").read_text(encoding="utf-8"))
    section = bridge.section
    exact = bending_frequency(
        1,
        36.0,
        bridge.material.elastic_modulus * section.vertical_bending_inertia,
        section.mass_per_length,
    )
    assert summary["first_frequency_hz"] == pytest.approx(exact, rel=FIRST_FREQUENCY_TOLERANCE)
    assert summary["trains"]["HSLM-A1"]["speed_at_max_acceleration_kmh"] in (144.0, 180.0)


def test_the_scenario_template_runs_the_paper_train_with_the_default_readings(tmp_path):
    new(tmp_path, "bridge", "my-deck")
    path = new(tmp_path, "scenario", "my-run", "--bridge", "my-deck.toml")
    scenario = load_scenario(path)
    paper = load_scenario("paper-n5")
    assert (scenario.names.train, scenario.names.irregularities) == ("xia-emu-2x4", "paper-n5")
    assert scenario.bridge == load_bridge(tmp_path / "my-deck.toml")
    assert scenario.conditions.speed == paper.conditions.speed
    assert scenario.conditions.gravity == STANDARD_GRAVITY
    assert (scenario.vehicle_run, scenario.passage, scenario.quasi_static) == (
        RunOptions(),
        PassageOptions(),
        QuasiStaticOptions(),
    )
    # a short passage: one car of the train
    composition = dataclasses.replace(
        scenario.train.composition, number_of_units=1, cars_per_unit=1
    )
    short = dataclasses.replace(
        scenario,
        train=dataclasses.replace(scenario.train, composition=composition),
        passage=dataclasses.replace(scenario.passage, time_after=0.1),
    )
    result = run_scenario(short, compare_load_models=False).result
    section, span = scenario.bridge.section, scenario.bridge.geometry.span_length
    weight = section.mass_per_length * scenario.conditions.gravity * span / 2
    for bearing in ("Z reaction node 1", "Z reaction node 2"):
        history = result.histories[bearing]
        assert history[0] == pytest.approx(weight, rel=AT_REST)
        assert np.max(history) > weight  # the car came over the deck


@pytest.mark.parametrize("type_name", ["car15", "sprung_mass"])
def test_the_vehicle_template_holds_its_example_and_has_its_modes(tmp_path, type_name):
    arguments = ["--type", type_name] if type_name != "car15" else []
    vehicle = load_vehicle(new(tmp_path, "vehicle", "my-car", *arguments))
    example = load_vehicle(vehicle_type(type_name).example)
    assert vehicle.type_name == type_name
    for name in document_tables(type(vehicle.parameters)):
        if name != "meta":
            assert getattr(vehicle.parameters, name) == getattr(example.parameters, name)
    modes = vehicle_modes(vehicle, gravity=STANDARD_GRAVITY)
    np.testing.assert_array_equal(
        modes.frequencies, vehicle_modes(example, gravity=STANDARD_GRAVITY).frequencies
    )
    if type_name == "sprung_mass":
        body, suspension = vehicle.parameters.body, vehicle.parameters.suspension
        exact = math.sqrt(suspension.stiffness / body.mass) / (2 * math.pi)
        assert modes.frequencies[0] == pytest.approx(exact, rel=FREQUENCY_TOLERANCE)


def _dist_info(folder: Path) -> Path:
    """An installed-looking distribution declaring the example plug-in's entry point."""
    info = folder / "railbridge_two_axle_wagon-0.1.0.dist-info"
    info.mkdir(parents=True)
    (info / "METADATA").write_text(
        "Metadata-Version: 2.1\nName: railbridge-two-axle-wagon\nVersion: 0.1.0\n"
    )
    (info / "entry_points.txt").write_text(
        f"[{ENTRY_POINT_GROUP}]\ntwo_axle_wagon = two_axle_wagon:TwoAxleWagon\n"
    )
    return folder


@pytest.fixture
def plug_in(tmp_path_factory):
    """The example plug-in (examples/two_axle_wagon) 'installed' on sys.path."""
    added = [
        str(_dist_info(tmp_path_factory.mktemp("site"))),
        str(ROOT / "examples" / "two_axle_wagon"),
    ]
    sys.path[:0] = added
    refresh_vehicle_types()
    yield os.pathsep.join(added)
    for entry in added:
        sys.path.remove(entry)
    sys.modules.pop("two_axle_wagon", None)
    refresh_vehicle_types()


def test_a_plug_in_type_has_a_template(tmp_path, plug_in):
    vehicle = load_vehicle(new(tmp_path, "vehicle", "wagon", "--type", "two_axle_wagon"))
    example = load_vehicle(vehicle_type("two_axle_wagon").example)
    assert vehicle.type_name == "two_axle_wagon"
    assert dataclasses.replace(vehicle.parameters, meta=example.parameters.meta) == (
        example.parameters
    )


def test_an_existing_file_is_not_overwritten(tmp_path, capsys):
    path = tmp_path / "mine.toml"
    path.write_text("# my own bridge\n", encoding="utf-8")
    assert main(["new", "bridge", "mine", "--output", str(path)]) == 2
    assert f"railbridge: error: {path} exists: railbridge new does not overwrite a file" in (
        capsys.readouterr().err
    )
    assert path.read_text(encoding="utf-8") == "# my own bridge\n"


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["bridge", "x", "--type", "car15"], "--type is an option of `railbridge new vehicle`"),
        (["vehicle", "x", "--bridge", "b"], "--bridge is an option of `railbridge new scenario`"),
        (["bridge", "a/b"], "NAME must be a file name without a folder, got 'a/b'"),
        (["vehicle", "x", "--type", "car16"], "unknown vehicle type 'car16' (did you mean"),
        (["scenario", "x", "--bridge", "missing.toml"], "--bridge = 'missing.toml': parameter"),
    ],
)
def test_bad_options_are_refused_and_nothing_is_written(tmp_path, capsys, arguments, message):
    assert main(["new", *arguments, "--output", str(tmp_path / "x.toml")]) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------------------------
# The templates are the schema
# --------------------------------------------------------------------------------------------


def _keys(cls: type) -> list[str]:
    return [f.name for f in dataclasses.fields(cls)]


KEY_LINE = re.compile(r"^(?:# )?([A-Za-z_]\w*) = ")
"""A key's line in a template, given or commented out."""


def _written(text: str, table: str) -> list[str]:
    """The keys the template writes in ``[table]``, given or commented out, in order."""
    block = text.split(f"\n[{table}]\n", 1)[1].split("\n[", 1)[0]
    return [match.group(1) for line in block.splitlines() if (match := KEY_LINE.match(line))]


@pytest.mark.parametrize(
    ("arguments", "tables"),
    [
        (("bridge", "b"), document_tables(Bridge)),
        (("scenario", "s"), TABLES),
        (("vehicle", "v"), document_tables(vehicle_type("car15").parameters_class)),
        (
            ("vehicle", "v", "--type", "sprung_mass"),
            document_tables(vehicle_type("sprung_mass").parameters_class),
        ),
    ],
)
def test_each_template_writes_every_key_of_its_classes(tmp_path, arguments, tables):
    text = new(tmp_path, *arguments).read_text(encoding="utf-8")
    parsed = tomllib.loads(text)
    assert [name for name in parsed if name != "type"] == list(tables)
    for name, cls in tables.items():
        assert _written(text, name) == _keys(cls), name
    # each key's meaning (its class's docstring) in the comments
    comments = " ".join(line[2:] for line in text.splitlines() if line.startswith("# "))
    for cls in tables.values():
        for key, description in field_docs(cls).items():
            assert description in comments, key
    # the units and ranges of the metadata: one key of each kind
    if arguments[0] == "bridge":
        assert "Young's modulus E [N/m^2]. A number [N/m^2]; from 1e+06 to 1e+13;" in comments
        assert 'else "modes". One of "frequencies", "modes"; optional.' in comments


def test_a_key_added_to_a_class_is_in_the_template():
    @dataclasses.dataclass(frozen=True, slots=True)
    class DeepSection(BridgeSection):
        """Cross-section of a deck with a web.

        Parameters
        ----------
        web_thickness : float
            Thickness of each web t_w [m].
        """

        web_thickness: float = quantity_field("m", default=0.4, bounds=(0.05, 2.0))

    tables = {**document_tables(Bridge), "section": DeepSection}
    example = tomllib.loads((ROOT / "models" / "bridges" / "box-girder-36m.toml").read_text())
    text = template_text(tables, example, header=["test"])
    assert _written(text, "section") == _keys(DeepSection)
    assert (
        "# Thickness of each web t_w [m]. A number [m]; from 0.05 to 2; optional, default 0.4.\n"
        "# web_thickness = 0.4\n"
    ) in text


@pytest.mark.parametrize(
    "value",
    [1134090.97, 2.38e10, 1e-5, 0.0, -3.5e-7, 1.0 / 3.0, 9.80665, 72, 'a "quoted" name', [1, 5]],
)
def test_a_template_value_reads_back_as_itself(value):
    assert tomllib.loads(f"x = {toml_value(value)}")["x"] == value
