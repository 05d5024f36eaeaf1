"""Published table: the car's natural frequencies against Table 3 of the paper.

Source: the paper's Table 3 (car column), stored in models/published/paper-table3.toml (its
``[meta]`` states how its labels are read). The frequencies are computed by Exudyn on the
assembled car (wheel contact points held), in the paper's linear reading (modes about the unloaded
state).
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.parameters import load_published
from railbridge.vehicles.modes import vehicle_modes

TABLE3_TOLERANCE = 0.01
"""Each of the ten lowest car frequencies within 1 % of Table 3: the accuracy required to call the
car column reproduced, room for the reading of Table 1's distances (an assumption)."""


@pytest.fixture(scope="module")
def modes(car, gravity):
    return vehicle_modes(car, gravity=gravity)


@pytest.fixture(scope="module")
def table3():
    return load_published("paper-table3")["car"]


def test_car_has_fifteen_modes(modes):
    assert len(modes) == 15
    assert np.all(np.diff(modes.frequencies) >= 0)


def test_ten_lowest_frequencies_within_one_percent(modes, table3):
    paper = np.array([row["frequency"] for row in table3])
    np.testing.assert_allclose(modes.frequencies[: len(paper)], paper, rtol=TABLE3_TOLERANCE)


@pytest.mark.parametrize("mode", range(1, 11))
def test_mode_labels_match_table3(modes, table3, mode):
    row = table3[mode - 1]
    label = modes.labels[mode - 1]
    repeated = [
        i
        for i, f in enumerate(modes.frequencies)
        if abs(f - modes.frequencies[mode - 1]) <= 1e-6 * f
    ]

    def matches(name: str) -> bool:
        # "bogie bounce" (the paper's "bounce (bogies)") leaves the phase open
        return name == row["model_label"] or name.startswith(row["model_label"] + ", ")

    if len(repeated) > 1:
        # a repeated frequency: its modes may come in either order, so compare as a set
        labels = {modes.labels[i] for i in repeated}
        assert any(matches(other) for other in labels), (labels, row)
    else:
        assert matches(label), (label, row)
