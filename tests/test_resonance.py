"""Closed form: the passage frequencies of equally spaced cars and the modes they meet.

Cars d apart at speed V load a point of the deck at V / d and its harmonics k V / d; the k-th
harmonic meets a mode of frequency f at the critical speed V = f d / k (Frýba, Vibration of
Solids and Structures under Moving Loads, 1999, ch. 9; EN 1991-2, 6.4.6.2).
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge import ParameterError
from railbridge.assessment.resonance import nearest_mode, passage_resonance

FREQUENCIES = (3.3193, 9.5078, 13.277)
LABELS = ("vertical bending 1", "lateral bending 1", "vertical bending 2")


@pytest.mark.parametrize("harmonic", [1, 2, 3])
def test_critical_speed_meets_the_mode(harmonic):
    spacing = 22.5
    speed = FREQUENCIES[0] * spacing / harmonic
    found = passage_resonance(speed, spacing, FREQUENCIES[:1], LABELS[:1], harmonics=harmonic)
    assert found["harmonic"] == harmonic
    np.testing.assert_allclose(found["harmonic_frequency_hz"], FREQUENCIES[0], rtol=1e-12)
    assert abs(found["relative_distance"]) < 1e-12
    np.testing.assert_allclose(found["passage_frequency_hz"], speed / spacing)


def test_nearest_mode():
    mode = nearest_mode(9.0, FREQUENCIES, LABELS)
    assert mode["mode"] == 2 and mode["label"] == "lateral bending 1"
    np.testing.assert_allclose(mode["relative_distance"], (9.0 - 9.5078) / 9.5078)


def test_bad_arguments():
    with pytest.raises(ParameterError, match=r"speed must be > 0 \[m/s\], got 0"):
        passage_resonance(0, 22.5, FREQUENCIES, LABELS)
    with pytest.raises(ParameterError, match=r"car_spacing must be > 0 \[m\], got -1"):
        passage_resonance(20.0, -1, FREQUENCIES, LABELS)
