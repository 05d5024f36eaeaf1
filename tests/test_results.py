"""Results save and load unchanged, and their maxima are those of the data (closed form).

Oracle: histories made here of known shape (a sine whose extreme, time and position are known).
"""

from __future__ import annotations

import csv
import io

import numpy as np
import pytest

from railbridge import ParameterError
from railbridge.results import Result


@pytest.fixture()
def result():
    time = np.linspace(0.0, 2.0, 201)
    position = -10.0 + 20.0 * time
    return Result(
        time=time,
        train_position=position,
        histories={"moment": -3.0 * np.sin(np.pi * time / 2.0), "force": 1.0 + time},
        units={"moment": "N m", "force": "N"},
        envelopes={"x": np.array([0.0, 1.0]), "moment max": np.array([0.0, 1.0])},
        metadata={"case": "test", "version": "0"},
    )


def test_maximum_keeps_sign_time_and_position(result):
    m = result.maximum("moment")
    assert m.value == pytest.approx(-3.0)
    assert m.time == pytest.approx(1.0)
    assert m.train_position == pytest.approx(10.0)
    assert m.smallest == pytest.approx(-3.0) and m.largest == pytest.approx(0.0, abs=1e-12)


def test_save_and_load_round_trip(result, tmp_path):
    result.save(tmp_path)
    loaded = Result.load(tmp_path)
    np.testing.assert_array_equal(loaded.time, result.time)
    for name in result.histories:
        np.testing.assert_array_equal(loaded.histories[name], result.histories[name])
    np.testing.assert_array_equal(loaded.envelopes["moment max"], result.envelopes["moment max"])
    assert loaded.units == result.units and loaded.metadata == result.metadata
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")], "temporary file left"


def test_csv_has_units_and_all_rows(result, tmp_path):
    result.save(tmp_path)
    with (tmp_path / "histories.csv").open() as stream:
        rows = list(csv.reader(stream))
    assert rows[0] == ["time [s]", "train position [m]", "moment [N m]", "force [N]"]
    assert len(rows) == 1 + result.time.size
    np.testing.assert_allclose(float(rows[-1][3]), result.histories["force"][-1])
    # every value read back to its nine significant digits
    table = np.array(rows[1:], dtype=float)
    columns = [result.time, result.train_position, *result.histories.values()]
    np.testing.assert_allclose(table, np.column_stack(columns), rtol=5e-9, atol=0.0)
    # the text csv.writer itself writes of the same numbers, row by row
    expected = io.StringIO()
    writer = csv.writer(expected)
    writer.writerow(rows[0])
    for values in np.column_stack(columns):
        writer.writerow([f"{v:.9g}" for v in values])
    assert result.csv_text() == expected.getvalue()


def test_bad_history_shape_and_missing_files(tmp_path):
    with pytest.raises(ParameterError, match=r"history 'x' must have the shape of time"):
        Result(
            time=np.zeros(3),
            train_position=np.zeros(3),
            histories={"x": np.zeros(2)},
            units={"x": "m"},
        )
    with pytest.raises(ParameterError, match=r"no result\.npz \(not a saved result\)"):
        Result.load(tmp_path)
