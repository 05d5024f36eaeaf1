"""Rail undulations and wheel notches against their closed forms, and the irregularity files.

Oracles: the paper's section 2.2. Eq. 1, r(x) = A sin(2 pi x / lambda + Phi), has period
lambda = 2 l / n in x and amplitude A, and is zero outside [start, end] when they are given.
Eq. 2, the 1 - cos notch, has its maximum a at x = B + b/2 + k A, is zero outside the notch
intervals and before B, repeats every circumference A and has the area a b / 2 per notch. The
bundled paper files: l = 36 m (the span), the named n, one set of amplitudes for all three.
Every ParameterError case is checked with its message.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from railbridge.errors import ParameterError
from railbridge.parameters import Meta, catalogue, models_directory
from railbridge.track.irregularities import (
    IrregularitySet,
    Notch,
    Undulation,
    harmonic_undulation,
    load_irregularities,
    wheel_notch,
)

ROUNDING = 1e-12
"""Tolerance for values computed in closed form, only round-off apart [m]."""

QUADRATURE = 1e-6
"""Relative tolerance of the trapezoidal area of one notch on a fine grid (error ~ (h/b)^2)."""

AMPLITUDE = 3.0e-3  # m
LENGTH = 36.0  # m, the paper's span
HALF_WAVES = 5.0  # -
PHASE = 0.3  # rad

CIRCUMFERENCE = 2.64  # m, about pi x 0.84 m
FIRST_IMPACT = 1.0  # m
DEPTH = 0.7e-3  # m
NOTCH_LENGTH = 0.05  # m

PAPER_CASES = {"paper-n5": 5.0, "paper-n8.7": 8.7, "paper-n11.7": 11.7}
"""The paper's three cases (Table 4) and their numbers of half waves n."""

PAPER_SPAN = 36.0
"""The span of the paper's bridge, its length with irregularities l [m]."""

META = Meta(name="test", source="tests/test_irregularities.py")


def undulation(**changes) -> Undulation:
    """A vertical undulation on the left rail, with some fields changed."""
    fields = dict(
        rail="left",
        direction="vertical",
        amplitude=AMPLITUDE,
        length=LENGTH,
        half_waves=HALF_WAVES,
        phase=PHASE,
    )
    return Undulation(**{**fields, **changes})


def notch(**changes) -> Notch:
    """A notch on every wheel, with some fields changed."""
    fields = dict(
        circumference=CIRCUMFERENCE, first_impact=FIRST_IMPACT, depth=DEPTH, length=NOTCH_LENGTH
    )
    return Notch(**{**fields, **changes})


# --------------------------------------------------------------------------------------------
# Closed form: rail undulation (Eq. 1)
# --------------------------------------------------------------------------------------------


def test_undulation_is_the_sine_of_eq_1():
    x = np.linspace(-50.0, 80.0, 1001)
    wavelength = 2.0 * LENGTH / HALF_WAVES
    expected = AMPLITUDE * np.sin(2.0 * np.pi * x / wavelength + PHASE)
    np.testing.assert_allclose(
        harmonic_undulation(x, AMPLITUDE, LENGTH, HALF_WAVES, PHASE), expected, atol=ROUNDING
    )


def test_undulation_has_period_two_length_over_half_waves():
    item = undulation(half_waves=8.7)
    x = np.linspace(0.0, 20.0, 201)
    np.testing.assert_allclose(item.wavelength, 2.0 * LENGTH / 8.7)
    np.testing.assert_allclose(item(x + item.wavelength), item(x), atol=ROUNDING)
    np.testing.assert_allclose(item(x + item.wavelength / 2.0), -item(x), atol=ROUNDING)


def test_undulation_has_amplitude_a():
    item = undulation(phase=0.0)
    crests = item.wavelength / 4.0 + item.wavelength * np.arange(5)
    np.testing.assert_allclose(item(crests), AMPLITUDE, atol=ROUNDING)
    x = np.linspace(0.0, 100.0, 10001)
    assert np.max(np.abs(item(x))) <= AMPLITUDE


def test_undulation_is_zero_outside_start_end():
    start, end = 2.0, 30.0
    item = undulation(start=start, end=end)
    x = np.linspace(-10.0, 50.0, 601)
    outside = (x < start) | (x > end)
    np.testing.assert_array_equal(item(x)[outside], 0.0)
    inside = ~outside
    np.testing.assert_allclose(item(x)[inside], undulation()(x)[inside], atol=ROUNDING)


def test_undulation_keeps_the_shape_of_x():
    assert harmonic_undulation(np.zeros((3, 4)), AMPLITUDE, LENGTH, HALF_WAVES).shape == (3, 4)
    assert harmonic_undulation(1.0, AMPLITUDE, LENGTH, HALF_WAVES).shape == ()


# --------------------------------------------------------------------------------------------
# Closed form: wheel notch (Eq. 2)
# --------------------------------------------------------------------------------------------


def test_notch_has_its_maximum_at_the_middle_of_each_notch():
    k = np.arange(6)
    middles = FIRST_IMPACT + NOTCH_LENGTH / 2.0 + k * CIRCUMFERENCE
    np.testing.assert_allclose(
        wheel_notch(middles, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH),
        DEPTH,
        atol=ROUNDING,
    )
    x = np.linspace(-5.0, 20.0, 25001)
    assert np.max(wheel_notch(x, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH)) <= DEPTH


def test_notch_is_the_one_minus_cosine_of_eq_2():
    k = 3
    local = np.linspace(0.0, NOTCH_LENGTH, 51)
    x = FIRST_IMPACT + k * CIRCUMFERENCE + local
    expected = 0.5 * DEPTH * (1.0 - np.cos(2.0 * np.pi * local / NOTCH_LENGTH))
    np.testing.assert_allclose(
        wheel_notch(x, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH), expected, atol=ROUNDING
    )


def test_notch_is_zero_before_the_first_impact_and_between_notches():
    x = np.linspace(-10.0, 20.0, 30001)
    values = wheel_notch(x, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH)
    turn = np.mod(x - FIRST_IMPACT, CIRCUMFERENCE)
    outside = (x < FIRST_IMPACT) | (turn > NOTCH_LENGTH)
    np.testing.assert_array_equal(values[outside], 0.0)
    assert np.all(values >= 0.0)
    # a whole turn before the first impact is no impact (k >= 0 only)
    before = FIRST_IMPACT - CIRCUMFERENCE + NOTCH_LENGTH / 2.0
    assert wheel_notch(before, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH) == 0.0


def test_notch_repeats_every_circumference():
    x = FIRST_IMPACT + np.linspace(0.0, CIRCUMFERENCE, 2641)
    first = wheel_notch(x, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH)
    for k in (1, 2, 7):
        np.testing.assert_allclose(
            wheel_notch(x + k * CIRCUMFERENCE, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH),
            first,
            atol=ROUNDING,
        )


def test_notch_area_is_depth_times_length_over_two():
    x = np.linspace(FIRST_IMPACT, FIRST_IMPACT + NOTCH_LENGTH, 20001)
    values = wheel_notch(x, CIRCUMFERENCE, FIRST_IMPACT, DEPTH, NOTCH_LENGTH)
    area = np.sum(0.5 * (values[1:] + values[:-1]) * np.diff(x))
    np.testing.assert_allclose(area, DEPTH * NOTCH_LENGTH / 2.0, rtol=QUADRATURE)


# --------------------------------------------------------------------------------------------
# IrregularitySet
# --------------------------------------------------------------------------------------------


def test_rail_sums_the_matching_undulations():
    first = undulation()
    second = undulation(amplitude=1.0e-3, half_waves=11.7, phase=1.0)
    other_rail = undulation(rail="right")
    other_direction = undulation(direction="lateral")
    items = IrregularitySet(META, (first, second, other_rail, other_direction), ())
    x = np.linspace(-20.0, 60.0, 801)
    np.testing.assert_allclose(
        items.rail("left", "vertical", x), first(x) + second(x), atol=ROUNDING
    )
    np.testing.assert_allclose(items.rail("right", "vertical", x), other_rail(x), atol=ROUNDING)
    np.testing.assert_allclose(items.rail("left", "lateral", x), other_direction(x), atol=ROUNDING)
    np.testing.assert_array_equal(items.rail("right", "lateral", x), 0.0)


def test_notch_applies_only_to_the_listed_cars_and_wheels():
    listed = notch(cars=(2, 5), wheels=("axle 1 left",))
    everywhere = notch(depth=0.2e-3, first_impact=1.5)
    items = IrregularitySet(META, (), (listed, everywhere))
    x = np.linspace(0.0, 10.0, 10001)
    np.testing.assert_allclose(
        items.notch(2, "axle 1 left", x), listed(x) + everywhere(x), atol=ROUNDING
    )
    np.testing.assert_allclose(items.notch(5, "axle 1 left", x), listed(x) + everywhere(x))
    np.testing.assert_allclose(items.notch(1, "axle 1 left", x), everywhere(x), atol=ROUNDING)
    np.testing.assert_allclose(items.notch(2, "axle 1 right", x), everywhere(x), atol=ROUNDING)


def test_derived_properties():
    items = IrregularitySet(
        META,
        (undulation(), undulation(half_waves=11.7)),
        (notch(), notch(length=0.03)),
    )
    np.testing.assert_allclose(items.shortest_wavelength, 2.0 * LENGTH / 11.7)
    np.testing.assert_allclose(items.shortest_notch, 0.03)
    assert not items.is_empty
    empty = IrregularitySet(META)
    assert empty.is_empty
    assert empty.shortest_wavelength is None and empty.shortest_notch is None
    np.testing.assert_array_equal(empty.rail("left", "lateral", [0.0, 1.0]), 0.0)
    np.testing.assert_array_equal(empty.notch(1, "axle 1 left", [0.0, 1.0]), 0.0)


# --------------------------------------------------------------------------------------------
# The bundled files
# --------------------------------------------------------------------------------------------


def test_none_is_a_perfect_track():
    items = load_irregularities("none")
    assert items.is_empty
    assert items.meta.name == "none"


@pytest.mark.parametrize("name", PAPER_CASES)
def test_paper_files_have_the_span_and_their_half_waves(name):
    items = load_irregularities(name)
    assert items.meta.name == name
    assert {(u.rail, u.direction) for u in items.undulations} == {
        (rail, direction) for rail in ("left", "right") for direction in ("vertical", "lateral")
    }
    for item in items.undulations:
        np.testing.assert_allclose(item.length, PAPER_SPAN)
        np.testing.assert_allclose(item.half_waves, PAPER_CASES[name])
    np.testing.assert_allclose(items.shortest_wavelength, 2.0 * PAPER_SPAN / PAPER_CASES[name])
    assert items.notches
    for item in items.notches:
        assert 0.0 <= item.first_impact < PAPER_SPAN  # the first impact is on the bridge


def _amplitudes(name: str) -> tuple:
    items = load_irregularities(name)
    undulations = sorted((u.rail, u.direction, u.amplitude, u.phase) for u in items.undulations)
    notches = [
        (n.circumference, n.first_impact, n.depth, n.length, n.cars, n.wheels)
        for n in items.notches
    ]
    return tuple(undulations), tuple(notches)


def test_paper_files_share_one_set_of_amplitudes():
    reference = _amplitudes("paper-n5")
    for name in PAPER_CASES:
        assert _amplitudes(name) == reference, name


def test_catalogue_and_path_loading():
    assert set(PAPER_CASES) | {"none"} <= set(catalogue("irregularities"))
    path = models_directory() / "irregularities" / "paper-n8.7.toml"
    assert load_irregularities(path) == load_irregularities("paper-n8.7")


# --------------------------------------------------------------------------------------------
# Errors
# --------------------------------------------------------------------------------------------


def paper_variant(tmp_path: Path, old: str, new: str) -> Path:
    """A copy of paper-n5.toml with one piece of text changed."""
    text = (models_directory() / "irregularities" / "paper-n5.toml").read_text()
    assert old in text, old
    path = tmp_path / "variant.toml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"length": 0.0}, r"Undulation\.length must be > 0 \[m\], got 0\.0"),
        ({"length": -36.0}, r"Undulation\.length must be > 0 \[m\], got -36\.0"),
        ({"half_waves": 0.0}, r"Undulation\.half_waves must be > 0 \[-\], got 0\.0"),
        ({"half_waves": -5.0}, r"Undulation\.half_waves must be > 0 \[-\], got -5\.0"),
        ({"amplitude": -1e-3}, r"Undulation\.amplitude must be >= 0 \[m\], got -0\.001"),
        (
            {"rail": "lft"},
            r"Undulation\.rail must be one of 'left', 'right', got 'lft' \(did you mean 'left'\?\)",
        ),
        (
            {"direction": "vert"},
            r"Undulation\.direction must be one of 'vertical', 'lateral', got 'vert'",
        ),
        ({"start": 5.0, "end": 5.0}, r"Undulation\.start must be < end = 5\.0 \[m\], got 5\.0"),
    ],
)
def test_bad_undulation(changes, match):
    with pytest.raises(ParameterError, match=match):
        undulation(**changes)


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"circumference": 0.0}, r"Notch\.circumference must be > 0 \[m\], got 0\.0"),
        ({"circumference": -2.64}, r"Notch\.circumference must be > 0 \[m\], got -2\.64"),
        ({"length": 3.0}, r"Notch\.length must be <= circumference = 2\.64 \[m\], got 3\.0"),
        ({"length": 0.0}, r"Notch\.length must be > 0 \[m\], got 0\.0"),
        ({"depth": -1e-4}, r"Notch\.depth must be >= 0 \[m\], got -0\.0001"),
        ({"cars": (0,)}, r"Notch\.cars must be car numbers >= 1"),
        ({"wheels": ("",)}, r"Notch\.wheels must be wheel names"),
    ],
)
def test_bad_notch(changes, match):
    with pytest.raises(ParameterError, match=match):
        notch(**changes)


@pytest.mark.parametrize(
    ("arguments", "match"),
    [
        ((AMPLITUDE, 0.0, HALF_WAVES), r"harmonic_undulation: length must be > 0 \[m\], got 0\.0"),
        ((AMPLITUDE, LENGTH, -1.0), r"harmonic_undulation: half_waves must be > 0 \[-\]"),
        ((-AMPLITUDE, LENGTH, HALF_WAVES), r"harmonic_undulation: amplitude must be >= 0 \[m\]"),
    ],
)
def test_bad_undulation_arguments(arguments, match):
    with pytest.raises(ParameterError, match=match):
        harmonic_undulation([0.0, 1.0], *arguments)


def test_bad_undulation_interval_and_positions():
    with pytest.raises(ParameterError, match=r"harmonic_undulation: start must be < end = 1\.0"):
        harmonic_undulation(0.0, AMPLITUDE, LENGTH, HALF_WAVES, start=2.0, end=1.0)
    with pytest.raises(ParameterError, match=r"harmonic_undulation: x must be finite \[m\]"):
        harmonic_undulation([0.0, np.nan], AMPLITUDE, LENGTH, HALF_WAVES)


@pytest.mark.parametrize(
    ("arguments", "match"),
    [
        ((0.0, FIRST_IMPACT, DEPTH, NOTCH_LENGTH), r"wheel_notch: circumference must be > 0 \[m\]"),
        ((CIRCUMFERENCE, FIRST_IMPACT, -DEPTH, NOTCH_LENGTH), r"wheel_notch: depth must be >= 0"),
        ((CIRCUMFERENCE, FIRST_IMPACT, DEPTH, 0.0), r"wheel_notch: length must be > 0 \[m\]"),
        (
            (CIRCUMFERENCE, FIRST_IMPACT, DEPTH, 3.0),
            r"wheel_notch: length must be <= circumference = 2\.64 \[m\], got 3\.0",
        ),
        ((CIRCUMFERENCE, np.inf, DEPTH, NOTCH_LENGTH), r"wheel_notch: first_impact must be finite"),
    ],
)
def test_bad_notch_arguments(arguments, match):
    with pytest.raises(ParameterError, match=match):
        wheel_notch([0.0, 1.0], *arguments)


def test_bad_method_arguments():
    items = load_irregularities("paper-n5")
    with pytest.raises(
        ParameterError,
        match=r"rail must be one of 'left', 'right', got 'rigth' \(did you mean 'right'\?\)",
    ):
        items.rail("rigth", "vertical", 0.0)
    with pytest.raises(ParameterError, match=r"direction must be one of 'vertical', 'lateral'"):
        items.rail("left", "horizontal", 0.0)
    with pytest.raises(ParameterError, match=r"car must be a number >= 1 \[-\], got 0"):
        items.notch(0, "axle 1 left", 0.0)


def test_unknown_key_suggests(tmp_path):
    path = paper_variant(tmp_path, "half_waves = 5.0", "half_wave = 5.0")
    with pytest.raises(
        ParameterError,
        match=r"\[undulation\[1\]\] unknown key 'half_wave' \(did you mean 'half_waves'\?\)",
    ):
        load_irregularities(path)


def test_unknown_table_suggests(tmp_path):
    path = paper_variant(tmp_path, "[[notch]]", "[[notches]]")
    with pytest.raises(
        ParameterError, match=r"unknown table \[notches\] \(did you mean 'notch'\?\)"
    ):
        load_irregularities(path)


def test_bad_rail_name_in_a_file(tmp_path):
    path = paper_variant(tmp_path, 'rail = "right"', 'rail = "rigth"')
    with pytest.raises(
        ParameterError, match=r"\[undulation\[2\]\] rail = 'rigth'.*did you mean 'right'"
    ):
        load_irregularities(path)


def test_file_errors_name_the_entry(tmp_path):
    path = paper_variant(tmp_path, "length = 0.05", "length = 3.0")
    with pytest.raises(
        ParameterError,
        match=r"variant\.toml: \[notch\[1\]\] length = 3\.0: Notch\.length must be <= "
        r"circumference",
    ):
        load_irregularities(path)
    path = paper_variant(tmp_path, "depth = 7.4e-4", "depth = -7.4e-4")
    with pytest.raises(
        ParameterError, match=r"\[notch\[1\]\] depth = -0\.00074: Notch\.depth must"
    ):
        load_irregularities(path)
    path = paper_variant(tmp_path, "half_waves = 5.0", "half_waves = 0.0")
    with pytest.raises(ParameterError, match=r"\[undulation\[1\]\] half_waves = 0\.0"):
        load_irregularities(path)


def test_missing_key_and_unknown_name(tmp_path):
    path = paper_variant(tmp_path, "depth = 7.4e-4", "")
    with pytest.raises(ParameterError, match=r"\[notch\[1\]\] missing key 'depth' \[m\]"):
        load_irregularities(path)
    with pytest.raises(ParameterError, match=r"named 'paper-n6' \(did you mean 'paper-n5'\?\)"):
        load_irregularities("paper-n6")


def test_shift_phases_moves_every_undulation_along_the_track():
    """Closed form: A sin(2 pi x / lambda + phi + d) = A sin(2 pi (x + s) / lambda + phi),
    s = d lambda / (2 pi)."""
    from railbridge.track.irregularities import shift_phases

    base = load_irregularities("paper-n5")
    shift = 0.7
    shifted = shift_phases(base, shift)
    x = np.linspace(-20.0, 60.0, 401)
    wavelength = base.undulations[0].wavelength
    for rail in ("left", "right"):
        for direction in ("vertical", "lateral"):
            np.testing.assert_allclose(
                shifted.rail(rail, direction, x),
                base.rail(rail, direction, x + shift * wavelength / (2 * np.pi)),
                atol=1e-15,
            )
    assert shifted.notches == base.notches
    with pytest.raises(ParameterError, match=r"shift must be finite \[rad\], got nan"):
        shift_phases(base, float("nan"))
