"""The manual's section on HSLM-A and the simple span: the trains' geometry against published
axle lists, the simple span's passage against an exact modal superposition."""

from __future__ import annotations

import numpy as np

from ..bridge.simple_span import SimpleSpan, simple_span_passage
from ..loads.axle_trains import hslm_a, hslm_a_trains
from .check import Check, Curves, Section, relative_check
from .oracles.hslm import CALDINTAV_A1_HEAD, CALDINTAV_A1_TAIL, HSLM_LENGTHS, HSLM_WEIGHTS_KN
from .oracles.modal_superposition import exact_modal_superposition

__all__ = ["HSLM_PASSAGE_TOLERANCE", "HSLM_SPAN", "SECTION", "hslm_checks"]

HSLM_PASSAGE_TOLERANCE = 0.005
"""The simple span's passage against the exact modal superposition: 0.5 %, for two integrations
of the same modal equations (Newmark's recurrence at the passage's step, the exact one)."""
HSLM_SPAN = SimpleSpan(
    span_length=20.0, first_frequency=5.0, mass_per_length=15_000.0, damping_ratio=0.01
)
"""The span of the HSLM checks: 20 m, 5 Hz, 15 t/m, 1 %."""


def _geometry_checks() -> list[Check]:
    """HSLM-A1's axles against caldintav's list; every HSLM-A train's length and weight."""
    a1 = hslm_a(1).positions
    listed = np.array(CALDINTAV_A1_HEAD + CALDINTAV_A1_TAIL)
    ours = np.concatenate([a1[: len(CALDINTAV_A1_HEAD)], a1[-len(CALDINTAV_A1_TAIL) :]])
    deviation = float(np.max(np.abs(ours - listed)))
    checks = [
        Check(
            "HSLM-A1 axles against caldintav's list",
            deviation,
            0.0,
            "m",
            deviation,
            1e-9,
            "absolute",
        )
    ]
    for number, train in enumerate(hslm_a_trains(), start=1):
        checks.append(
            relative_check(
                f"HSLM-A{number}: first to last axle",
                train.length,
                HSLM_LENGTHS[number],
                "m",
                1e-12,
            )
        )
        checks.append(
            relative_check(
                f"HSLM-A{number}: total weight",
                train.total_load,
                HSLM_WEIGHTS_KN[number] * 1e3,
                "N",
                1e-12,
            )
        )
    return checks


def _passage_checks() -> tuple[list[Check], Curves]:
    """Three trains' passages at 3 modes against the exact superposition at a five times shorter
    step: the peak mid-span displacement and acceleration; HSLM-A4's resonance as the figure."""
    checks, curves = [], {}
    for number, speed in ((1, 90.0), (4, 105.0), (9, 70.0)):
        train = hslm_a(number)
        response = simple_span_passage(HSLM_SPAN, train, speed, modes=3)
        displacement, acceleration = exact_modal_superposition(
            HSLM_SPAN, train, speed, 3, response.time[1] / 5
        )
        label = f"HSLM-A{number} at {speed * 3.6:.0f} km/h, 3 modes"
        for name, ours, reference in (
            ("displacement", response.displacement, displacement),
            ("acceleration", response.acceleration, acceleration),
        ):
            checks.append(
                relative_check(
                    f"{label}: peak mid-span {name}",
                    float(np.max(np.abs(ours))),
                    float(np.max(np.abs(reference))),
                    "m" if name == "displacement" else "m/s^2",
                    HSLM_PASSAGE_TOLERANCE,
                )
            )
        if number == 4:
            fine = np.arange(displacement.size) * response.time[1] / 5
            curves["railbridge HSLM-A4, 378 km/h (resonance)"] = (
                response.time,
                response.acceleration,
            )
            curves["exact modal superposition"] = (fine, acceleration)
    return checks, curves


def hslm_checks() -> tuple[list[Check], Curves]:
    """The trains' geometry, then the simple span's passages."""
    checks = _geometry_checks()
    passages, curves = _passage_checks()
    return checks + passages, curves


SECTION = Section(
    "HSLM-A and the simple span",
    "HSLM-A1 ... A10 (EN 1991-2:2003 6.4.6.1.1, Fig. 6.12, Table 6.3) against the axle lists "
    "of UPM's caldintav and SincBridgeDynamics.jl (lengths, weights, A1's axles); the simple "
    "span's moving-force passage (Newmark's recurrence on the closed-form modes) against a "
    "modal superposition integrated exactly (matrix exponential, loads linear over a step "
    "five times shorter), 20 m, 5 Hz, 15 t/m, 1 %.",
    hslm_checks,
    "0.5 % on displacement and acceleration: two integrations of the same modes and loads, "
    "apart by their time discretisation only; the geometry to round-off",
    figure="time [s]|mid-span acceleration [m/s^2]",
)
"""The manual's section."""
