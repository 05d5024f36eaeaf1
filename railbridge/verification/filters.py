"""The manual's section on the filters against scipy.signal: railbridge.signals' Butterworth
low-pass and recursive filter against scipy's, and the low-pass's 3 dB point."""

from __future__ import annotations

import numpy as np
from scipy import signal

from ..signals import LOW_PASS_ORDER, butterworth_sections, low_pass, recursive_filter
from .check import Check, Curves, Section, of_peak_check, relative_check

__all__ = ["FILTER_TOLERANCE", "SECTION", "THREE_DB_TOLERANCE", "filter_checks"]

FILTER_TOLERANCE = 1e-10
"""railbridge.signals' filters against scipy.signal's (round-off of the two implementations)."""

THREE_DB_TOLERANCE = 0.01
"""A sine at the low-pass filter's cutoff against 1 / sqrt(2) of its amplitude (the filter's
ripple over the sampled record)."""

STEP, CUTOFF = 1.5e-3, 30.0
"""The paper's bridge step [s] and EN 1990's counting frequency [Hz]."""


def _design_check(design: float) -> tuple[Check, np.ndarray]:
    """The Butterworth sections' frequency response against scipy.signal.butter's; scipy's
    sections."""
    ours = butterworth_sections(LOW_PASS_ORDER, design, 1.0 / STEP)
    theirs = signal.butter(LOW_PASS_ORDER, design, fs=1.0 / STEP, output="sos")
    _, h_ours = signal.sosfreqz(ours, worN=2048, fs=1.0 / STEP)
    _, h_theirs = signal.sosfreqz(theirs, worN=2048, fs=1.0 / STEP)
    error = float(np.max(np.abs(h_ours - h_theirs)))
    check = Check(
        "Butterworth sections' frequency response against scipy.signal.butter's (2048 "
        "frequencies to Nyquist)",
        float(np.max(np.abs(h_ours))),
        float(np.max(np.abs(h_theirs))),
        "-",
        error,
        FILTER_TOLERANCE,
        "absolute",
    )
    return check, theirs


def filter_checks() -> tuple[list[Check], Curves]:
    """The deck acceleration's low-pass filter and the modal recurrence's recursive filter
    against scipy.signal (``butter``, ``sosfiltfilt`` with even extension, ``lfilter``), and the
    closed-form 3 dB point."""
    design = CUTOFF / (np.sqrt(2.0) - 1.0) ** (1.0 / (2 * LOW_PASS_ORDER))
    first, theirs = _design_check(design)
    checks = [first]
    values = np.random.default_rng(11).standard_normal((7000, 4)).cumsum(axis=0)
    filtered = signal.sosfiltfilt(theirs, values, axis=0, padtype="even")
    checks.append(
        of_peak_check(
            "low-pass of a random walk (7000 steps, 4 columns) against scipy.signal.sosfiltfilt",
            low_pass(values, STEP, CUTOFF).ravel(),
            filtered.ravel(),
            "-",
            FILTER_TOLERANCE,
        )
    )
    numerator, denominator = [0.0, 0.3, 0.2], [1.0, -1.8, 0.85]  # a lightly damped mode
    checks.append(
        of_peak_check(
            "recursive filter (the modal recurrence's) against scipy.signal.lfilter",
            recursive_filter(numerator, denominator, values[:, 0]),
            signal.lfilter(numerator, denominator, values[:, 0]),
            "-",
            FILTER_TOLERANCE,
        )
    )
    time = np.arange(0.0, 20.0, 1e-3)
    middle = slice(time.size // 4, 3 * time.size // 4)
    at_cutoff = low_pass(np.sin(2 * np.pi * CUTOFF * time), 1e-3, CUTOFF)
    checks.append(
        relative_check(
            "low-pass: a sine at the cutoff keeps 1 / sqrt(2) of its amplitude",
            float(np.max(np.abs(at_cutoff[middle]))),
            1.0 / np.sqrt(2.0),
            "-",
            THREE_DB_TOLERANCE,
        )
    )
    return checks, {}


SECTION = Section(
    "The filters against scipy.signal",
    "scipy.signal's butter, sosfiltfilt (padtype='even') and lfilter, a second "
    "implementation of railbridge.signals' Butterworth low-pass of the deck acceleration "
    "(EN 1990 A2.4.4.2.1's counting frequency, 30 Hz at the paper's 1.5 ms step) and of the "
    "recursive filter of the modal bridge's Newmark recurrence (railbridge writes them to "
    "spare a run scipy.signal's import); the closed form: a Butterworth filter run forwards "
    "and backwards is 3 dB down at the cutoff it is designed for.",
    filter_checks,
    "round-off of two implementations (1e-10); 1 % on the 3 dB point (the record's ripple)",
)
"""The manual's section."""
