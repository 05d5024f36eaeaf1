"""Closed form and the paper's claims: the interaction force's dominant frequency is V n / (2 l).

- A pure sine's dominant frequency and amplitude are its own (within the FFT resolution 1 / T).
- The paper (section 3): at V = 20 m/s on l = 36 m, the vertical interaction force has the
  frequency V n / (2 l): 1.39 Hz for n = 5 (near the car's bounce mode, 1.334 Hz) and 3.25 Hz
  for n = 11.7; at equal amplitude, the n = 5 force exceeds the n = 8.7 one (resonance with the
  car's bounce mode). Checked on each wheel of the front axle with the bundled paper files (their
  notches included), over the positions where the car is on the bridge, for both samplings of
  the rail.
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.signals import dominant_frequency
from railbridge.track.irregularities import load_irregularities
from railbridge.vehicles import RunOptions, run_on_rigid_deck

SPEED = 20.0
SPAN = 36.0


def test_sine_dominant_frequency():
    step = 1e-3
    time = np.arange(0, 10, step)
    frequency, amplitude, resolution = dominant_frequency(
        3.0 + 2.0 * np.sin(2 * np.pi * 1.7 * time), step
    )
    assert abs(frequency - 1.7) <= resolution
    np.testing.assert_allclose(amplitude, 2.0, rtol=0.01)


FRONT_WHEELS = (0, 1)
"""Columns of the two wheels of the front axle."""


@pytest.fixture(scope="module", params=["wheel", "car"])
def wheel_forces(request, car, gravity):
    out = {}
    front = max(w.position[0] for w in car.wheels())
    for n in (5.0, 8.7, 11.7):
        run = run_on_rigid_deck(
            car,
            load_irregularities(f"paper-n{n:g}"),
            speed=SPEED,
            start=-front,
            end=SPAN + front,
            gravity=gravity,
            options=RunOptions(sampling=request.param),
        )
        out[n] = (run.vertical_force[:, FRONT_WHEELS], run.time_step)
    return out


@pytest.mark.parametrize("n", [5.0, 11.7])
def test_vertical_force_frequency_is_v_n_over_2l(wheel_forces, n):
    forces, step = wheel_forces[n]
    for force in forces.T:
        frequency, _, resolution = dominant_frequency(force, step)
        assert abs(frequency - SPEED * n / (2 * SPAN)) <= resolution


def test_n5_force_exceeds_n8_7(wheel_forces):
    for column in range(len(FRONT_WHEELS)):
        amplitudes = {
            n: dominant_frequency(f[:, column], s)[1] for n, (f, s) in wheel_forces.items()
        }
        assert amplitudes[5.0] > amplitudes[8.7]


def test_low_pass_is_three_db_down_at_its_cutoff():
    """Closed form: a sine at the cutoff keeps 1/sqrt(2) of its amplitude; far below, all."""
    from railbridge.signals import low_pass

    step = 1e-3
    time = np.arange(0, 20, step)
    middle = slice(len(time) // 4, 3 * len(time) // 4)
    at_cutoff = low_pass(np.sin(2 * np.pi * 30.0 * time), step, 30.0)
    np.testing.assert_allclose(np.max(np.abs(at_cutoff[middle])), 1 / np.sqrt(2), rtol=0.01)
    below = low_pass(np.sin(2 * np.pi * 3.0 * time), step, 30.0)
    np.testing.assert_allclose(np.max(np.abs(below[middle])), 1.0, rtol=1e-3)
