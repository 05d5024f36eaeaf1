"""The filters of railbridge.signals (and the loads' moving average) against scipy's (a second
implementation).

railbridge.signals writes the recursive filter (the modal recurrence's), the Butterworth design
and the forward-backward filtering itself (to spare a run the import of scipy.signal: a second
and 43 MB with scipy 1.17); here scipy.signal's ``lfilter``, ``butter`` and ``sosfiltfilt``
(``padtype="even"``) are the oracle: the recursion from rest and from a state, the sections'
frequency response and the filtered signals to round-off, over orders, cutoffs and shapes; the
closed-form 3 dB point is in tests/test_dominant_frequency.py; scipy.ndimage's
``uniform_filter1d`` is the oracle of the loads' moving average (railbridge.loads.load_models).
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from railbridge.errors import ParameterError
from railbridge.signals import (
    LOW_PASS_ORDER,
    butterworth_sections,
    low_pass,
    recursive_filter,
    recursive_filter_rows,
    zero_phase,
)

signal = pytest.importorskip("scipy.signal")


@pytest.mark.parametrize(
    ("numerator", "denominator"),
    [
        ([1.0], [1.0, -0.9]),
        ([0.0, 0.3, 0.2], [1.0, -1.8, 0.85]),
        ([0.5, 0.1], [1.0, 0.2, -0.3, 0.1]),
    ],
)
def test_the_recursive_filter_is_lfilter(numerator, denominator):
    values = np.random.default_rng(5).standard_normal((500, 3))
    theirs = signal.lfilter(numerator, denominator, values, axis=0)
    np.testing.assert_allclose(
        recursive_filter(numerator, denominator, values), theirs, rtol=0, atol=1e-12
    )
    state = np.random.default_rng(6).standard_normal((len(denominator) - 1, 3))
    theirs, _ = signal.lfilter(numerator, denominator, values, axis=0, zi=state)
    np.testing.assert_allclose(
        recursive_filter(numerator, denominator, values, state), theirs, rtol=0, atol=1e-12
    )
    np.testing.assert_allclose(
        recursive_filter(numerator, denominator, values[:, 0]),
        signal.lfilter(numerator, denominator, values[:, 0]),
        rtol=0,
        atol=1e-12,
    )


def test_the_row_filters_are_lfilter_row_by_row():
    rng = np.random.default_rng(8)
    rows, n = 5, 400
    radius, angle = rng.uniform(0.9, 0.999, rows), rng.uniform(0.01, 1.0, rows)
    denominators = np.column_stack([np.ones(rows), -2 * radius * np.cos(angle), radius**2])
    numerators = rng.uniform(-0.3, 0.3, (2, rows, 3))
    values = rng.standard_normal((rows, n))
    ours = recursive_filter_rows(numerators, denominators, values)
    assert ours.shape == (2, rows, n)
    for r in range(2):
        for k in range(rows):
            theirs = signal.lfilter(numerators[r, k], denominators[k], values[k])
            np.testing.assert_allclose(
                ours[r, k], theirs, rtol=0, atol=1e-11 * np.abs(theirs).max()
            )
    np.testing.assert_array_equal(
        recursive_filter_rows(numerators[1], denominators, values), ours[1]
    )
    with pytest.raises(ParameterError, match="numerators and denominators"):
        recursive_filter_rows(numerators, denominators[:3], values)


@pytest.mark.parametrize("order", [2, 4, 6])
@pytest.mark.parametrize(
    ("cutoff", "sampling"), [(41.0, 666.7), (5.0, 1000.0), (90.0, 200.0), (30.0, 4000.0)]
)
def test_the_sections_are_scipys_butterworth_filter(order, cutoff, sampling):
    ours = butterworth_sections(order, cutoff, sampling)
    theirs = signal.butter(order, cutoff, fs=sampling, output="sos")
    _, h_ours = signal.sosfreqz(ours, worN=1024, fs=sampling)
    _, h_theirs = signal.sosfreqz(theirs, worN=1024, fs=sampling)
    np.testing.assert_allclose(h_ours, h_theirs, rtol=0, atol=1e-11)
    np.testing.assert_allclose(ours[:, 3], 1.0)


@pytest.mark.parametrize("shape", [(400,), (3000, 7), (1200, 3, 4)])
@pytest.mark.parametrize(("cutoff", "sampling"), [(41.0, 666.7), (5.0, 1000.0)])
def test_zero_phase_is_sosfiltfilt_with_even_extension(shape, cutoff, sampling):
    values = np.random.default_rng(7).standard_normal(shape).cumsum(axis=0)
    sections = butterworth_sections(LOW_PASS_ORDER, cutoff, sampling)
    ours = zero_phase(sections, values)
    theirs = signal.sosfiltfilt(
        signal.butter(LOW_PASS_ORDER, cutoff, fs=sampling, output="sos"),
        values,
        axis=0,
        padtype="even",
    )
    assert ours.shape == values.shape
    assert np.max(np.abs(ours - theirs)) <= 1e-11 * np.max(np.abs(theirs))


def test_low_pass_is_the_designed_sosfiltfilt():
    step, cutoff = 1.5e-3, 30.0
    values = np.random.default_rng(3).standard_normal((2000, 5))
    design = cutoff / (np.sqrt(2.0) - 1.0) ** (1.0 / (2 * LOW_PASS_ORDER))
    theirs = signal.sosfiltfilt(
        signal.butter(LOW_PASS_ORDER, design, fs=1 / step, output="sos"),
        values,
        axis=0,
        padtype="even",
    )
    np.testing.assert_allclose(low_pass(values, step, cutoff), theirs, rtol=0, atol=1e-12)


@pytest.mark.parametrize("window", [1, 2, 5, 6, 12])
def test_the_moving_average_is_scipy_ndimages_uniform_filter(window):
    """The cars' loads averaged over a bridge step (railbridge.loads.load_models.passage_loads)."""
    from scipy.ndimage import uniform_filter1d

    from railbridge.loads.load_models import moving_average

    values = np.random.default_rng(window).standard_normal(3001) * 1e5 + 6e4
    theirs = uniform_filter1d(values, size=window, mode="nearest")
    ours = moving_average(values, window)
    assert ours.shape == theirs.shape
    assert np.max(np.abs(ours - theirs)) <= 1e-13 * np.max(np.abs(theirs))
    # impulse-preserving: an isolated pulse keeps its sum
    pulse = np.zeros(100)
    pulse[50] = 1.0
    assert moving_average(pulse, window).sum() == pytest.approx(1.0, rel=1e-12)


def test_bad_filters_are_refused():
    with pytest.raises(ParameterError, match="denominator"):
        recursive_filter([1.0, 2.0, 3.0], [1.0, 0.5], np.ones(5))
    with pytest.raises(ParameterError, match="order"):
        butterworth_sections(3, 10.0, 100.0)
    with pytest.raises(ParameterError, match=r"cutoff_frequency.*Nyquist"):
        butterworth_sections(4, 60.0, 100.0)
    with pytest.raises(ParameterError, match="samples"):
        zero_phase(butterworth_sections(4, 10.0, 100.0), np.ones(10))


def test_a_run_imports_neither_scipy_signal_nor_ndimage_nor_optimize():
    code = (
        "import sys, dataclasses; from railbridge.analysis import run_scenario; "
        "from railbridge.scenario import load_scenario; import railbridge.study.sweep; "
        "s = load_scenario('paper-n5'); "
        "s = dataclasses.replace(s, passage=dataclasses.replace(s.passage, bridge_model='modal')); "
        "run_scenario(s, compare_load_models=True); "
        "print(sorted(m for m in ('scipy.signal', 'scipy.ndimage', 'scipy.optimize') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().splitlines()[-1] == "[]"
