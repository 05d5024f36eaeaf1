"""Sweeps, their store and the resonance map, against single runs of the same scenarios.

Oracle: a sweep's row is :func:`railbridge.analysis.run_scenario` of the same scenario (another
method: the same function, called directly, in this process). The default tests use the cheap
stand-in scenario ``tests/data/study/scenarios/quick.toml`` (two sprung masses on a coarse mesh,
0.05 s a run); the paper's full scenarios are behind ``slow``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from railbridge.analysis import run_scenario
from railbridge.cli import main
from railbridge.errors import ParameterError, SimulationError
from railbridge.quantities import TABLE4_QUANTITIES
from railbridge.scenario import load_scenario
from railbridge.study import (
    ScenarioStore,
    SweepTable,
    apply,
    get_values,
    load_spec,
    resonance_map,
    scenario_key,
    study_spec,
    sweep,
)
from railbridge.study.sweep import evaluate, table_from_records

QUICK = Path(__file__).parent / "data" / "study" / "scenarios" / "quick.toml"
HALF_WAVES = "irregularities.undulation.*.half_waves"
SAME_COMPUTATION = 1e-12
"""Relative tolerance between a row and a direct run: the same arithmetic in another process
(bitwise equal in practice; a margin for a BLAS that splits its sums differently)."""
PROCESSES = 2


def _quick_spec(values=(4.0, 5.0), speeds=(20.0,), **extra):
    return study_spec(
        QUICK,
        name="quick",
        grid={HALF_WAVES: list(values), "conditions.speed": list(speeds)},
        **extra,
    )


def test_sweep_rows_equal_single_runs(tmp_path):
    spec = _quick_spec(values=(4.0, 5.0), speeds=(20.0, 25.0))
    table = sweep(spec, output=tmp_path, processes=PROCESSES, progress=False)
    assert len(table) == 4 and table.computed == 4 and not table.failed
    for row, point in zip(table.rows, spec.points(), strict=True):
        assert row[HALF_WAVES] == point[HALF_WAVES]
        result = run_scenario(spec.scenario(point)).result
        for name, maximum in result.maxima().items():
            np.testing.assert_allclose(row[f"{name} max"], maximum.value, rtol=SAME_COMPUTATION)
        for name, _unit in TABLE4_QUANTITIES:
            maximum = result.maximum(name)
            np.testing.assert_allclose(
                row[f"{name} largest"], maximum.largest, rtol=SAME_COMPUTATION
            )
            np.testing.assert_allclose(
                row[f"{name} smallest"], maximum.smallest, rtol=SAME_COMPUTATION
            )
        assert row["bounce force nearest car mode"] == "bounce"
        np.testing.assert_allclose(
            row["undulation[1] frequency"], point["conditions.speed"] * point[HALF_WAVES] / 72.0
        )
    for suffix in ("csv", "npz", "json"):
        assert (tmp_path / f"sweep.{suffix}").is_file()
    assert SweepTable.load(tmp_path) == table
    with np.load(tmp_path / "sweep.npz") as data:
        np.testing.assert_array_equal(data[HALF_WAVES], [4.0, 4.0, 5.0, 5.0])
    header = (tmp_path / "sweep.csv").read_text().splitlines()[0]
    assert "vertical bending moment midspan max [N m]" in header


def test_failed_grid_point_is_reported_and_the_others_complete(tmp_path):
    spec = _quick_spec(values=(5.0, -1.0, 4.0))
    table = sweep(spec, output=tmp_path, processes=PROCESSES, progress=False)
    statuses = [row["status"] for row in table.rows]
    assert statuses == ["done", "failed", "done"]
    assert "Undulation.half_waves must be > 0" in table.rows[1]["error"]
    assert (
        table.column("vertical bending moment midspan max")[1]
        != table.column("vertical bending moment midspan max")[1]
    )  # NaN
    assert "must be > 0" in (tmp_path / "sweep.csv").read_text()


def test_a_scenario_that_raises_in_the_run_is_recorded(monkeypatch):
    import railbridge.analysis

    def failing(scenario, **options):
        raise SimulationError("the solver diverged at t = 1.5 s")

    monkeypatch.setattr(railbridge.analysis, "run_scenario", failing)
    scenario = load_scenario(QUICK)
    record = evaluate({"key": scenario_key(scenario), "scenario": scenario})
    assert record["status"] == "failed"
    assert record["error"] == "SimulationError: the solver diverged at t = 1.5 s"


def test_interrupted_sweep_resumes_without_recomputing(tmp_path):
    spec = _quick_spec(values=(3.0, 4.0, 5.0, 6.0))
    stop_after = 2
    seen = []

    def interrupt(record):
        seen.append(record["key"])
        if len(seen) == stop_after:
            raise KeyboardInterrupt

    output = tmp_path / "interrupted"
    with pytest.raises(KeyboardInterrupt):
        sweep(spec, output=output, processes=1, progress=False, on_result=interrupt)
    assert not (output / "sweep.csv").exists()
    stored = ScenarioStore(output / "scenarios").keys()
    assert sorted(stored) == sorted(seen)
    assert not [p for p in (output / "scenarios").iterdir() if p.name.startswith(".")]
    again = []
    resumed = sweep(
        spec, output=output, processes=PROCESSES, progress=False, on_result=again.append
    )
    assert resumed.computed == len(again) == 4 - stop_after
    assert not set(r["key"] for r in again) & set(seen)
    whole = sweep(spec, output=tmp_path / "whole", processes=PROCESSES, progress=False)
    assert resumed == whole
    assert (output / "sweep.csv").read_text() == (tmp_path / "whole" / "sweep.csv").read_text()
    third = sweep(spec, output=output, processes=PROCESSES, progress=False)
    assert third.computed == 0 and third.cached == 4


def test_the_table_as_a_dataframe_equals_its_csv(tmp_path):
    """Two writers of one table: the pandas DataFrame and the CSV file read back by pandas."""
    pandas = pytest.importorskip("pandas")
    table = sweep(_quick_spec(values=(4.0, 5.0)), output=tmp_path, processes=1, progress=False)
    frame = table.to_dataframe()
    read = pandas.read_csv(tmp_path / "sweep.csv")
    assert len(frame) == len(read) == 2
    assert frame.attrs["units"]["vertical bending moment midspan max"] == "N m"
    for name in ("vertical bending moment midspan max", "Z reaction node 1 max"):
        np.testing.assert_allclose(
            frame[name].to_numpy(dtype=float),
            read[f"{name} [N m]" if "moment" in name else f"{name} [N]"].to_numpy(),
            rtol=1e-15,
        )


def test_progress_line_shows_done_total_and_time_left(tmp_path):
    lines = []
    sweep(_quick_spec(values=(4.0, 5.0)), output=tmp_path, processes=1, progress=lines.append)
    assert len(lines) == 2
    assert "2/2" in lines[-1] and "left" in lines[-1] and "elapsed" in lines[-1]


def test_duplicate_scenarios_are_computed_once(tmp_path):
    spec = study_spec(QUICK, entries=[{HALF_WAVES: 5.0}, {HALF_WAVES: 5}])
    table = sweep(spec, output=tmp_path, processes=1, progress=False)
    assert table.computed == 1 and len(table) == 2
    assert table.rows[0]["key"] == table.rows[1]["key"]


def test_key_follows_inputs_not_descriptions():
    base = load_scenario(QUICK)
    assert scenario_key(base) == scenario_key(load_scenario(QUICK))
    renamed = apply(base, {"bridge.meta.name": "another", "meta.source": "elsewhere"})
    assert renamed.bridge.meta.name == "another"
    assert scenario_key(renamed) == scenario_key(base)
    assert scenario_key(apply(base, {"conditions.speed": 21.0})) != scenario_key(base)
    assert scenario_key(apply(base, {"conditions.speed": 20})) == scenario_key(base)


def test_parameter_paths():
    base = load_scenario("paper-n5")
    assert get_values(base, HALF_WAVES) == [5.0] * 4
    changed = apply(
        base,
        {
            "irregularities.undulation[2].amplitude": 1e-3,
            "irregularities.notch[1].depth": 1e-3,
            "bridge.damping.damping_ratio": 0.02,
            "passage.load_scheme": "node",
            "train.vehicle.parameters.meta.name": "renamed",
        },
    )
    assert [u.amplitude for u in changed.irregularities.undulations] == [3e-3, 1e-3, 2e-3, 2e-3]
    assert changed.irregularities.notches[0].depth == 1e-3
    assert changed.bridge.damping.damping_ratio == 0.02
    assert changed.passage.load_scheme == "node"
    assert changed.path is None and base.path is not None
    with pytest.raises(ParameterError, match="did you mean 'half_waves'"):
        get_values(base, "irregularities.undulation.*.half_wave")
    with pytest.raises(ParameterError, match="did you mean 'conditions'"):
        apply(base, {"condition.speed": 20.0})
    with pytest.raises(ParameterError, match=r"has 1 component\(s\), no \[2\]"):
        apply(base, {"irregularities.notch[2].depth": 1e-3})
    with pytest.raises(ParameterError, match="must be one of"):
        apply(base, {"passage.load_scheme": "nodes"})
    with pytest.raises(ParameterError, match="BridgeDamping.damping_ratio must be in"):
        apply(base, {"bridge.damping.damping_ratio": 1.5})
    with pytest.raises(ParameterError, match="ends at a table"):
        apply(base, {"bridge.damping": 0.1})


def test_spec_files(tmp_path):
    for name in ("paper-n-sweep", "paper-speed-sweep", "paper-worst"):
        load_spec(name)
    spec = load_spec("paper-speed-sweep")
    np.testing.assert_allclose(spec.grid["conditions.speed"], np.arange(5.0, 121.0, 5.0))
    bad = tmp_path / "bad.toml"
    bad.write_text(
        '[meta]\nname = "bad"\nsource = "test"\n[base]\nscenario = "paper-n5"\n'
        '[grid]\n"conditions.sped" = [20.0]\n'
    )
    with pytest.raises(ParameterError, match="did you mean 'speed'"):
        load_spec(bad)
    bad.write_text('[meta]\nname = "bad"\nsource = "test"\n[base]\nscenario = "paper-n5"\n[grd]\n')
    with pytest.raises(ParameterError, match="did you mean 'grid'"):
        load_spec(bad)


def test_table_without_points_is_the_base(tmp_path):
    spec = study_spec(QUICK)
    assert spec.points() == [{}]
    records = [{"key": "k", "status": "failed", "error": "x"}]
    assert len(table_from_records(spec, spec.points(), records)) == 1


def test_cli_sweep(tmp_path, capsys):
    study = tmp_path / "study.toml"
    study.write_text(
        '[meta]\nname = "cli"\nsource = "test"\n'
        f'[base]\nscenario = "{QUICK.as_posix()}"\n'
        f'[grid]\n"{HALF_WAVES}" = [4.0, 5.0]\n'
    )
    status = main(
        [
            "sweep",
            str(study),
            "--output",
            str(tmp_path / "out"),
            "--processes",
            "1",
            "--no-progress",
        ]
    )
    assert status == 0
    assert "2 scenarios (2 computed" in capsys.readouterr().out
    assert (tmp_path / "out" / "sweep.csv").is_file()


def test_resonance_map(tmp_path):
    spec = study_spec(
        QUICK,
        name="quick-map",
        resonance_map={
            "quantity": "bounce force amplitude",
            "measure": "value",
            "half_waves": [3.0, 4.8, 6.0],
            "speeds": {"start": 15.0, "stop": 25.0, "number": 3},
        },
    )
    result = resonance_map(spec, output=tmp_path, processes=PROCESSES, progress=False)
    assert result.values_against_half_waves.shape == (3,)
    assert np.argmax(result.values_against_half_waves) == 1  # the bounce resonance, n = 4.8
    assert [m["half_waves"] for m in result.marked] == [5.0, 8.7, 11.7]
    bounce = dict(result.car_modes)["bounce"]
    np.testing.assert_allclose(result.half_waves_at(bounce), 2 * 36.0 * bounce / 20.0)
    for name in ("resonance_map_half_waves.png", "resonance_map_speed.png", "resonance_map.json"):
        assert (tmp_path / name).is_file()


@pytest.mark.slow
def test_paper_sweep_rows_equal_single_runs(tmp_path):
    spec = study_spec("paper-n5", grid={HALF_WAVES: [5.0, 8.7]})
    table = sweep(spec, output=tmp_path, processes=PROCESSES, progress=False)
    for row, point in zip(table.rows, spec.points(), strict=True):
        result = run_scenario(spec.scenario(point)).result
        for name, maximum in result.maxima().items():
            np.testing.assert_allclose(row[f"{name} max"], maximum.value, rtol=SAME_COMPUTATION)


def test_phase_shift_parameter_moves_every_undulation():
    """The virtual path shifts all undulations together
    (railbridge.track.irregularities.shift_phases)."""
    from railbridge.study.spec import PHASE_SHIFT_PATH, get_values
    from railbridge.track.irregularities import shift_phases

    base = load_scenario(QUICK)
    shifted = apply(base, {PHASE_SHIFT_PATH: 0.9})
    assert shifted.irregularities == shift_phases(base.irregularities, 0.9)
    assert get_values(base, PHASE_SHIFT_PATH) == [0.0]
    with pytest.raises(ParameterError, match=r"phase_shift' must be a number \[rad\]"):
        apply(base, {PHASE_SHIFT_PATH: "half a turn"})


def test_resonance_map_envelope_over_the_phase(tmp_path):
    """With phases = K each point is the largest magnitude over the K phase-shifted scenarios."""
    from railbridge.study.spec import PHASE_SHIFT_PATH

    options = {
        "quantity": "vertical bending moment midspan",
        "measure": "maximum",
        "half_waves": [3.0, 4.8],
        "speeds": [20.0],
    }
    one = resonance_map(
        study_spec(QUICK, name="quick-map-1", resonance_map=options),
        output=tmp_path / "one",
        processes=PROCESSES,
        progress=False,
        figures=False,
    )
    two = resonance_map(
        study_spec(QUICK, name="quick-map-2", resonance_map={**options, "phases": 2}),
        output=tmp_path / "two",
        processes=PROCESSES,
        progress=False,
        figures=False,
    )
    table = two.tables["half_waves"]
    column = "vertical bending moment midspan max"
    for value, envelope in zip(options["half_waves"], two.values_against_half_waves, strict=True):
        rows = [r for r in table.rows if r[HALF_WAVES] == value]
        assert sorted(r[PHASE_SHIFT_PATH] for r in rows) == pytest.approx([0.0, np.pi])
        np.testing.assert_allclose(envelope, max(abs(r[column]) for r in rows))
    assert np.all(two.values_against_half_waves >= one.values_against_half_waves - 1e-9)
