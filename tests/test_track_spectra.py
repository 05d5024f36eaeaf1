"""Random track irregularities against independent numbers.

The oracles: the spectra's formulas and tables as published (Hamid and Yang 1981 / Garg and
Dukkipati 1984 for the FRA classes, Zhai 2020 for the German spectra), written out again in
:mod:`railbridge.verification.oracles.spectra` (the manual's) apart from the code and integrated by
``scipy.integrate.quad`` on Omega (the code integrates on log Omega and samples by
inverse FFT); Welch's PSD estimate of a long sample (``scipy.signal.welch``) per octave band;
the rails' composition identities; the same seed, the same sample.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from railbridge.errors import ParameterError
from railbridge.track.spectra import (
    COMPONENTS,
    band_variance,
    csv_spectrum,
    estimated_psd,
    sample_track,
    spectrum,
)

BAND = (1.0, 150.0)


def published_fra(track_class, component, omega):
    from railbridge.verification.oracles.spectra import published_fra as published

    return published(track_class, component, omega)


def published_german_low(component, omega):
    from railbridge.verification.oracles.spectra import published_german

    return published_german("low", component, omega)


def quadrature(density, band=BAND):
    from railbridge.verification.oracles.spectra import band_quadrature

    return band_quadrature(density, band)


@pytest.mark.parametrize("component", COMPONENTS)
@pytest.mark.parametrize("name", ["fra-5", "fra-6", "german-low"])
def test_the_rms_of_samples_is_the_band_integral_of_the_published_spectrum(name, component):
    if name.startswith("fra"):
        expected = quadrature(lambda o: published_fra(int(name[4:]), component, o))
    else:
        expected = quadrature(lambda o: published_german_low(component, o))
    chosen = spectrum(name)
    assert band_variance(chosen, component, BAND) == pytest.approx(expected, rel=1e-6)
    squares = [
        np.mean(
            sample_track(chosen, band=BAND, length=1000.0, seed=seed).components[component] ** 2
        )
        for seed in range(8)
    ]
    assert math.sqrt(np.mean(squares)) == pytest.approx(math.sqrt(expected), rel=0.02)
    # over a window shorter than the sample the mean square varies from seed to seed; its mean
    # still approaches the band's variance
    windows = [
        np.mean(
            sample_track(chosen, band=BAND, length=1000.0, seed=seed).components[component][:8000]
            ** 2
        )
        for seed in range(40)
    ]
    assert np.mean(windows) == pytest.approx(expected, rel=0.1)


@pytest.mark.parametrize("name", ["fra-5", "german-high"])
def test_the_welch_estimate_of_a_long_sample_follows_the_spectrum_per_octave(name):
    chosen = spectrum(name)
    sample = sample_track(chosen, band=BAND, length=30_000.0, seed=7)
    for component in COMPONENTS:
        omega, density = estimated_psd(sample, component)
        low = 2 * math.pi / BAND[1]
        while 2 * low <= 2 * math.pi / BAND[0]:
            octave = (omega >= low) & (omega < 2 * low)
            estimate = np.trapezoid(density[octave], omega[octave])
            target = np.trapezoid(chosen(component, omega[octave]), omega[octave])
            assert estimate == pytest.approx(target, rel=0.1), (component, low)
            low *= 2


def test_the_same_seed_gives_the_same_sample_and_the_rails_compose_as_documented():
    chosen = spectrum("german-low")
    one = sample_track(chosen, band=BAND, length=500.0, seed=3)
    again = sample_track(chosen, band=BAND, length=500.0, seed=3)
    other = sample_track(chosen, band=BAND, length=500.0, seed=4)
    for component in COMPONENTS:
        np.testing.assert_array_equal(one.components[component], again.components[component])
        assert not np.allclose(one.components[component], other.components[component])
    rails = one.rails()
    c = one.components
    np.testing.assert_allclose(
        rails[("left", "vertical")] - rails[("right", "vertical")], c["cross level"], atol=1e-15
    )
    np.testing.assert_allclose(
        (rails[("left", "vertical")] + rails[("right", "vertical")]) / 2,
        c["vertical profile"],
        atol=1e-15,
    )
    np.testing.assert_allclose(
        rails[("left", "lateral")] - rails[("right", "lateral")], c["gauge"], atol=1e-15
    )
    np.testing.assert_allclose(
        (rails[("left", "lateral")] + rails[("right", "lateral")]) / 2, c["alignment"], atol=1e-15
    )


def test_a_user_spectrum_from_csv_in_other_units(tmp_path):
    # FRA class 5 written in cycles per metre and mm^2/(1/m): the same variances
    omega = np.geomspace(2 * math.pi / 200, 2 * math.pi / 0.5, 400)
    cycles = omega / (2 * math.pi)
    lines = ["frequency [1/m],vertical profile [mm^2/(1/m)],alignment [m^2/(rad/m)]"]
    for o, f in zip(omega, cycles, strict=True):
        per_cycle_mm2 = published_fra(5, "vertical profile", o) * 2 * math.pi * 1e6
        lines.append(f"{f:.17g},{per_cycle_mm2:.17g},{published_fra(5, 'alignment', o):.17g}")
    path = tmp_path / "fra5.csv"
    path.write_text("\n".join(lines) + "\n")
    user = csv_spectrum(path)
    for component in ("vertical profile", "alignment"):
        expected = quadrature(lambda o, c=component: published_fra(5, c, o))
        assert band_variance(user, component, BAND) == pytest.approx(expected, rel=1e-3)
    assert band_variance(user, "gauge", BAND) == 0.0


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("frequency [Hz],vertical profile [m^2/(rad/m)]\n1,1\n2,1\n", "first column"),
        ("frequency [1/m],vertical profile\n1,1\n2,1\n", "needs a unit"),
        ("frequency [1/m],vertical [m^2/(rad/m)]\n1,1\n2,1\n", "unknown column"),
        ("frequency [1/m],vertical profile [m^2/(rad/m)]\n2,1\n1,1\n", "increasing"),
        ("frequency [1/m],vertical profile [m^2/(rad/m)]\n1,-1\n2,1\n", "negative"),
        ("frequency [1/m],vertical profile [m^2/(rad/m)]\n1,nan\n2,1\n", "finite"),
    ],
)
def test_bad_spectrum_files_are_refused(tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ParameterError, match=message):
        csv_spectrum(path)


def test_bad_sampling_input_is_refused():
    chosen = spectrum("fra-5")
    with pytest.raises(ParameterError, match="band"):
        sample_track(chosen, band=(150.0, 1.0), length=1000.0, seed=1)
    with pytest.raises(ParameterError, match="length"):
        sample_track(chosen, band=BAND, length=100.0, seed=1)
    with pytest.raises(ParameterError, match="seed"):
        sample_track(chosen, band=BAND, length=1000.0, seed=-1)
    with pytest.raises(ParameterError, match="FRA track class must be 1 to 6"):
        spectrum("fra-7")
    with pytest.raises(ParameterError, match="unknown track spectrum"):
        spectrum("british")
    with pytest.raises(ParameterError, match="covers"):
        sample_track(chosen, band=BAND, length=200.0, seed=1).at("left", "vertical", [500.0])


def test_a_random_track_in_an_irregularity_file_adds_to_its_undulations(tmp_path):
    from railbridge.track.irregularities import load_irregularities

    path = tmp_path / "mixed.toml"
    path.write_text(
        """
[meta]
name = "mixed"
source = "test"

[[undulation]]
rail = "left"
direction = "vertical"
amplitude = 1e-3
length = 36.0
half_waves = 5.0

[[random]]
spectrum = "german-low"
seed = 2
band = [2.0, 100.0]
start = -100.0
length = 400.0
"""
    )
    mixed = load_irregularities(path)
    x = np.linspace(-50.0, 250.0, 777)
    sample = sample_track(
        spectrum("german-low"), band=(2.0, 100.0), length=400.0, seed=2, start=-100.0
    )
    harmonic = 1e-3 * np.sin(2 * math.pi * x / 14.4)
    np.testing.assert_allclose(
        mixed.rail("left", "vertical", x), harmonic + sample.at("left", "vertical", x), atol=1e-15
    )
    np.testing.assert_allclose(mixed.rail("right", "lateral", x), sample.at("right", "lateral", x))
    assert mixed.shortest_wavelength == 2.0 and mixed.tabulated


def test_a_measured_profile_is_read_and_interpolated(tmp_path):
    from railbridge.track.irregularities import load_irregularities

    (tmp_path / "measured.csv").write_text(
        "x [m],left vertical [mm],right vertical [mm],left lateral [mm],right lateral [mm]\n"
        "0,0,0,0,0\n10,2,-2,1,0\n20,0,0,0,3\n"
    )
    (tmp_path / "profile.toml").write_text(
        '[meta]\nname = "measured"\nsource = "test"\n\n[[profile]]\nfile = "measured.csv"\n'
    )
    measured = load_irregularities(tmp_path / "profile.toml")
    assert measured.rail("left", "vertical", [5.0])[0] == pytest.approx(1e-3)
    assert measured.rail("right", "lateral", [15.0])[0] == pytest.approx(1.5e-3)
    with pytest.raises(ParameterError, match="covers"):
        measured.rail("left", "vertical", [25.0])
    (tmp_path / "measured.csv").write_text("x [m],left vertical [in]\n0,0\n1,1\n")
    from railbridge.track.irregularities import _measured_profile

    _measured_profile.cache_clear()
    with pytest.raises(ParameterError, match="left vertical"):
        load_irregularities(tmp_path / "profile.toml")


def test_a_scenario_on_a_random_track_through_the_whole_chain():
    import dataclasses

    from railbridge.analysis import run_scenario
    from railbridge.scenario import load_scenario
    from railbridge.study.spec import apply
    from railbridge.track.irregularities import load_irregularities

    base = load_scenario("paper-n5")
    case = dataclasses.replace(
        base,
        irregularities=load_irregularities("fra-6-random"),
        passage=dataclasses.replace(base.passage, bridge_model="modal"),
    )
    run = run_scenario(case)
    # the car's step resolves the band's shortest wavelength (1 m at 20 m/s)
    assert run.train_run.time_step <= 1.0 / 20.0 / 10
    other = run_scenario(apply(case, {"irregularities.random[1].seed": 2}))
    name = "vertical bending moment midspan"
    first, second = run.result.maximum(name).value, other.result.maximum(name).value
    assert np.isfinite(first) and first != second
    # the rails reach Exudyn as a table, whatever rail_input says: the same run either way
    table = run_scenario(
        dataclasses.replace(
            case, vehicle_run=dataclasses.replace(case.vehicle_run, rail_input="table")
        )
    )
    assert table.result.maximum(name).value == pytest.approx(first, rel=1e-9)


def test_the_script_prints_its_sample_as_json(load_script, capsys, tmp_path):
    figure = tmp_path / "track.png"
    code = load_script("track_irregularity").main(
        [
            "--spectrum",
            "fra-5",
            "--band",
            "1:150",
            "--length",
            "1000",
            "--seed",
            "1",
            "--json",
            "--output",
            str(figure),
        ]
    )
    assert code == 0 and figure.is_file()
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["spectrum"] == "fra-5" and summary["band_m"] == [1.0, 150.0]
    expected = math.sqrt(quadrature(lambda o: published_fra(5, "vertical profile", o)))
    assert summary["expected_vertical_profile_rms_m"] == pytest.approx(expected, rel=1e-6)
    assert summary["vertical_profile_rms_m"] == pytest.approx(expected, rel=0.02)
    code = load_script("track_irregularity").main(
        ["--spectrum", "fra-9", "--length", "1000", "--seed", "1"]
    )
    assert code == 2
