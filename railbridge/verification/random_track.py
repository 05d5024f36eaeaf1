"""The manual's section on random track irregularities: samples of the FRA and German spectra
against the published spectra, by their RMS over the band and by Welch's estimate per octave."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from ..track.spectra import COMPONENTS, DEFAULT_BAND, estimated_psd, sample_track, spectrum
from .check import Check, Curves, Section, relative_check
from .oracles.spectra import band_quadrature, published_fra, published_german

__all__ = ["SECTION", "TRACK_RMS_TOLERANCE", "TRACK_WELCH_TOLERANCE", "track_checks"]

TRACK_RMS_TOLERANCE = 0.02
"""The RMS of samples, averaged over seeds, against the band's integral: 2 %. A sample holds
the band's variance by construction, so that what the rows can find (a formula, a unit, the
one-sidedness, the cm^2 factor) is off by a factor, not by a percent."""
TRACK_WELCH_TOLERANCE = 0.1
"""The Welch estimate of a long sample per octave band against the published PSD: 10 %, room
for the estimate's statistical scatter in an octave of one 30 km sample."""

Published = Callable[[str, Any], Any]
"""A published PSD of (component, Omega [rad/m])."""


def _rms_checks(name: str, chosen: Any, published: Published) -> list[Check]:
    """Each component's RMS over 8 samples of 1 km against the published PSD's band integral."""
    samples = [sample_track(chosen, band=DEFAULT_BAND, length=1000.0, seed=s) for s in range(8)]
    checks = []
    for component in COMPONENTS:
        expected = math.sqrt(
            band_quadrature(lambda o, c=component, p=published: p(c, o), DEFAULT_BAND)
        )
        measured = math.sqrt(np.mean([np.mean(s.components[component] ** 2) for s in samples]))
        checks.append(
            relative_check(
                f"{name}, {component}, 1-150 m: RMS of 8 samples of 1 km against the published "
                "PSD's band integral (quad)",
                measured,
                expected,
                "m",
                TRACK_RMS_TOLERANCE,
            )
        )
    return checks


def _welch_check(name: str, chosen: Any, published: Published) -> Check:
    """Welch's PSD of a 30 km sample integrated per octave against the published PSD's, the
    largest difference over the components and octaves."""
    long = sample_track(chosen, band=DEFAULT_BAND, length=30_000.0, seed=7)
    worst = (0.0, 0.0, 0.0, "")
    for component in COMPONENTS:
        omega, density = estimated_psd(long, component)
        low = 2 * math.pi / DEFAULT_BAND[1]
        while 2 * low <= 2 * math.pi / DEFAULT_BAND[0]:
            octave = (omega >= low) & (omega < 2 * low)
            estimate = float(np.trapezoid(density[octave], omega[octave]))
            target = float(np.trapezoid(published(component, omega[octave]), omega[octave]))
            if abs(estimate / target - 1) > worst[0]:
                worst = (
                    abs(estimate / target - 1),
                    estimate,
                    target,
                    f"{component}, {low:.3g} rad/m",
                )
            low *= 2
    return Check(
        f"{name}: Welch PSD of a 30 km sample per octave band against the published PSD "
        f"(largest difference: {worst[3]})",
        worst[1],
        worst[2],
        "m^2",
        worst[0],
        TRACK_WELCH_TOLERANCE,
        "relative",
    )


def track_checks() -> tuple[list[Check], Curves]:
    """FRA class 5 and German high interference: the RMS rows, then the Welch row, each."""
    checks = []
    cases: tuple[tuple[str, Published], ...] = (
        ("fra-5", lambda c, o: published_fra(5, c, o)),
        ("german-high", lambda c, o: published_german("high", c, o)),
    )
    for name, published in cases:
        chosen = spectrum(name)
        checks += _rms_checks(name, chosen, published)
        checks.append(_welch_check(name, chosen, published))
    return checks, {}


SECTION = Section(
    "Random track irregularities",
    "The FRA class 5 spectra (Hamid and Yang, TRR 838, 1981; Garg and Dukkipati, Dynamics of "
    "Railway Vehicle Systems, 1984) and the German high-interference spectra (Zhai, "
    "Vehicle-Track Coupled Dynamics, 2020, Table 3.2) as published, written out apart from "
    "railbridge.track.spectra and integrated over the band by scipy's quad; Welch's "
    "estimate (scipy.signal.welch) of a long sample per octave band. (A whole sample's mean "
    "square is its harmonics' variances, which add up to the band's by construction: the "
    "RMS rows check the spectra's formulas, units, one-sidedness and the cm^2 factor; the "
    "Welch rows the sample's phases and its distribution over the frequencies.)",
    track_checks,
    "2 % on the RMS: a sample holds the band's variance by construction, so that an error in "
    "a formula, a unit, the one-sidedness or the cm^2 factor is off by a factor, not by a "
    "percent; 10 % per octave: room for the statistical scatter of Welch's estimate in an "
    "octave of one 30 km sample",
)
"""The manual's section."""
