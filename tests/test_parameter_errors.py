"""Bad parameter files and values: each raises ParameterError naming file, table, key, value, unit.

The oracle is a list of cases written from the rules a parameter file obeys: an unknown key
(with a "did you mean"), a missing key, a non-positive mass, inertia or stiffness, a negative
damping, inconsistent geometry (bogie centres farther apart than the car is long, a wheelbase
longer than the bogie spacing).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from railbridge import ParameterError, load_bridge, load_train, load_vehicle
from railbridge.parameters import catalogue, models_directory
from railbridge.vehicles.car15 import Suspension


def variant(tmp_path: Path, kind: str, name: str, old: str, new: str) -> Path:
    """A copy of a bundled file with one line changed."""
    text = (models_directory() / kind / f"{name}.toml").read_text()
    assert old in text, old
    path = tmp_path / f"{name}-variant.toml"
    path.write_text(text.replace(old, new, 1))
    return path


def car_variant(tmp_path: Path, old: str, new: str) -> Path:
    return variant(tmp_path, "vehicles", "xia-passenger-car", old, new)


def test_bundled_files_load():
    assert {"xia-passenger-car", "sprung-mass"} <= set(catalogue("vehicles"))
    assert "box-girder-36m" in catalogue("bridges")
    assert "xia-emu-2x4" in catalogue("trains")


def test_load_by_path_equals_load_by_name(car):
    path = models_directory() / "vehicles" / "xia-passenger-car.toml"
    assert load_vehicle(path) == car


def test_unknown_key_suggests_the_close_one(tmp_path):
    path = car_variant(tmp_path, "vertical_stiffness = 2.976e6", "vertical_stifness = 2.976e6")
    with pytest.raises(
        ParameterError,
        match=r"xia-passenger-car-variant\.toml: \[primary\] unknown key 'vertical_stifness' "
        r"\(did you mean 'vertical_stiffness'\?\)",
    ):
        load_vehicle(path)


def test_unknown_table_suggests_the_close_one(tmp_path):
    path = car_variant(tmp_path, "[secondary]", "[secundary]")
    with pytest.raises(
        ParameterError, match=r"unknown table \[secundary\] \(did you mean 'secondary'\?\)"
    ):
        load_vehicle(path)


def test_missing_key(tmp_path):
    path = car_variant(tmp_path, "pitch_inertia = 1.96e6", "")
    with pytest.raises(
        ParameterError, match=r"\[carbody\] missing key 'pitch_inertia' \[kg m\^2\]"
    ):
        load_vehicle(path)


def test_missing_table(tmp_path):
    path = variant(tmp_path, "bridges", "box-girder-36m", "[damping]", "[damping_unused]")
    with pytest.raises(ParameterError, match=r"unknown table \[damping_unused\]"):
        load_bridge(path)


@pytest.mark.parametrize(
    ("old", "new", "pattern"),
    [
        (
            "mass = 50990.0",
            "mass = -50990.0",
            r"\[carbody\] mass = -50990\.0: BodyInertia\.mass must be > 0 \[kg\], got -50990\.0",
        ),
        (
            "mass = 4360.0",
            "mass = 0.0",
            r"\[bogie\] mass = 0\.0: BodyInertia\.mass must be > 0 \[kg\], got 0\.0",
        ),
        (
            "roll_inertia = 1.55e5",
            "roll_inertia = -1.55e5",
            r"\[carbody\] roll_inertia = -155000\.0: "
            r"BodyInertia\.roll_inertia must be > 0 \[kg m\^2\]",
        ),
        (
            "vertical_stiffness = 2.976e6",
            "vertical_stiffness = -2.6e6",
            r"\[primary\] vertical_stiffness = -2600000\.0: "
            r"Suspension\.vertical_stiffness must be > 0 \[N/m\], got -2600000\.0",
        ),
        (
            "lateral_stiffness = 4.6e5",
            "lateral_stiffness = 0",
            r"\[secondary\] lateral_stiffness = 0\.0: "
            r"Suspension\.lateral_stiffness must be > 0 \[N/m\]",
        ),
        (
            "vertical_damping = 3.0e4",
            "vertical_damping = -3.0e4",
            r"\[secondary\] vertical_damping = -30000\.0: "
            r"Suspension\.vertical_damping must be >= 0 \[N s/m\], got -30000\.0",
        ),
        (
            "bogie_spacing = 15.6",
            "bogie_spacing = 23.0",
            r"\[geometry\] bogie_spacing = 23\.0: CarGeometry\.bogie_spacing must be < "
            r"car_length = 22\.5 \[m\], got 23\.0",
        ),
        (
            "wheelbase = 2.5",
            "wheelbase = 16.0",
            r"\[geometry\] wheelbase = 16\.0: CarGeometry\.wheelbase must be < "
            r"bogie_spacing = 15\.6 \[m\], got 16\.0",
        ),
        (
            "mass = 50990.0",
            'mass = "heavy"',
            r"\[carbody\] mass must be a number \[kg\], got 'heavy'",
        ),
    ],
)
def test_bad_vehicle_values(tmp_path, old, new, pattern):
    with pytest.raises(ParameterError, match=pattern):
        load_vehicle(car_variant(tmp_path, old, new))


@pytest.mark.parametrize(
    ("old", "new", "pattern"),
    [
        (
            "area = 4.56",
            "area = -4.56",
            r"\[section\] area = -4\.56: BridgeSection\.area must be > 0 \[m\^2\]",
        ),
        (
            "mass_per_length = 11169.84",
            "mass_per_length = 0",
            r"\[section\] mass_per_length = 0\.0: "
            r"BridgeSection\.mass_per_length must be > 0 \[kg/m\]",
        ),
        (
            "elastic_modulus = 2.38e10",
            "elastic_modulus = -1",
            r"\[material\] elastic_modulus = -1\.0: "
            r"Material\.elastic_modulus must be > 0 \[N/m\^2\]",
        ),
        (
            "damping_ratio = 0.03",
            "damping_ratio = -0.03",
            r"\[damping\] damping_ratio = -0\.03: "
            r"BridgeDamping\.damping_ratio must be in \[0, 1\) \[-\]",
        ),
        (
            "number_of_elements = 72",
            "number_of_elements = 72.5",
            r"\[geometry\] number_of_elements must be an integer \[-\], got 72\.5",
        ),
        (
            'end = ["uy", "uz", "rx"]',
            'end = ["uy", "uzz", "rx"]',
            r"Supports\.end degree of freedom must be one of 'ux', 'uy', 'uz', 'rx', 'ry', 'rz', "
            r"got 'uzz' \(did you mean 'uz'\?\)",
        ),
    ],
)
def test_bad_bridge_values(tmp_path, old, new, pattern):
    with pytest.raises(ParameterError, match=pattern):
        load_bridge(variant(tmp_path, "bridges", "box-girder-36m", old, new))


def test_bad_train_values(tmp_path):
    path = variant(tmp_path, "trains", "xia-emu-2x4", "cars_per_unit = 4", "cars_per_unit = 0")
    with pytest.raises(
        ParameterError,
        match=r"\[composition\] cars_per_unit = 0: TrainComposition\.cars_per_unit must be > 0",
    ):
        load_train(path)


def test_unknown_catalogue_name_suggests():
    with pytest.raises(
        ParameterError,
        match=r"no vehicles file named 'xia-pasenger-car' \(did you mean 'xia-passenger-car'\?\)",
    ):
        load_vehicle("xia-pasenger-car")


def test_unknown_vehicle_type(tmp_path):
    path = car_variant(tmp_path, 'type = "car15"', 'type = "car16"')
    with pytest.raises(
        ParameterError, match=r"unknown vehicle type 'car16' \(did you mean 'car15'\?\)"
    ):
        load_vehicle(path)


def test_missing_file():
    with pytest.raises(ParameterError, match=r"parameter file not found: .*nowhere\.toml"):
        load_bridge("nowhere.toml")


def test_invalid_toml(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[meta\nname = 1")
    with pytest.raises(ParameterError, match=re.escape(str(path)) + ": not valid TOML"):
        load_bridge(path)


def test_value_object_message():
    """The value objects check themselves, with the message the style guide asks for."""
    with pytest.raises(
        ParameterError,
        match=r"^Suspension\.vertical_stiffness must be > 0 \[N/m\], got -2600000\.0$",
    ):
        Suspension(
            vertical_stiffness=-2.6e6,
            lateral_stiffness=1.0,
            vertical_damping=0.0,
            lateral_damping=0.0,
        )


def test_parameter_error_is_a_value_error():
    assert issubclass(ParameterError, ValueError)


def test_a_folder_of_a_bundled_name_does_not_hide_the_bundled_file(tmp_path, monkeypatch):
    """A results folder named like a scenario (``paper-n5/`` in the working folder) is not the
    scenario's file: the name still finds the bundled one; a folder of an unknown name is
    refused as a folder."""
    from railbridge.parameters.catalogue import resolve

    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper-n5").mkdir()
    assert resolve("scenarios", "paper-n5").name == "paper-n5.toml"
    (tmp_path / "my-run").mkdir()
    with pytest.raises(ParameterError, match=r"my-run is a folder, not a parameter file"):
        resolve("scenarios", "my-run")
