"""The manual's two sections on the passage of EN 1991-2's dynamic check
(:mod:`railbridge.codes.dynamic_check`): HSLM-A1 on the paper's deck and HSLM-B on a short span,
each against the closed-form modes' superposition integrated exactly (one module: the same
comparison for two trains)."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from ..bridge.beam import BeamModel, beam_model
from ..bridge.damping import RayleighDamping
from ..bridge.files import load_bridge
from ..bridge.parameters import Bridge
from ..bridge.simple_span import SimpleSpan, point_load_deflection
from ..codes.dynamic_check import STEPS_PER_PERIOD, TIME_AFTER, check_damping, train_sweep
from ..loads.axle_trains import AxleTrain, hslm_a, hslm_b
from .check import Check, Curves, Section, relative_check
from .hslm import HSLM_PASSAGE_TOLERANCE
from .oracles.modal_superposition import exact_modal_superposition

__all__ = [
    "EN1991_SECTION",
    "HSLM_B_EXAMPLE",
    "HSLM_B_SECTION",
    "en1991_checks",
    "hslm_b_checks",
    "short_span_bridge",
]

HSLM_B_EXAMPLE = (10, 3.0)
"""The HSLM-B of the verification (N [-], d [m]): an example, not the standard's figure's
values for the span."""


def _sweep(
    bridge: Bridge,
    model: BeamModel,
    train: AxleTrain,
    speeds: np.ndarray,
    rayleigh: RayleighDamping,
    counting: float,
) -> Any:
    """The check's sweep of ``train`` over ``speeds`` [m/s], read at mid-span."""
    span = bridge.geometry.span_length
    return train_sweep(
        (
            model,
            train,
            speeds,
            rayleigh,
            counting,
            bridge.geometry.track_eccentricity,
            np.array([]),
            [span / 2],
        )
    )


def _exact_passage_rows(
    bridge: Bridge,
    model: BeamModel,
    damping: tuple[Any, float, float, float],
    train: AxleTrain,
    speeds: np.ndarray,
    where: str,
) -> tuple[Any, list[Check]]:
    """The check's sweep of ``train`` over ``speeds`` on a simply supported beam deck, and its
    peak mid-span deflection and acceleration at each speed against the closed-form modes'
    superposition integrated exactly with the same Rayleigh damping (``damping``: the check's
    Rayleigh coefficients, n_0, the counting frequency and the ratio)."""
    rayleigh, first, counting, ratio = damping
    sweep = _sweep(bridge, model, train, speeds, rayleigh, counting)
    simple = SimpleSpan(bridge.geometry.span_length, first, bridge.section.mass_per_length, ratio)
    step = 1.0 / (STEPS_PER_PERIOD * counting) / 3
    coefficients = (rayleigh.alpha, rayleigh.beta)
    checks = []
    for index, speed in enumerate(speeds):
        displacement, _ = exact_modal_superposition(
            simple, train, speed, 9, step, coefficients, TIME_AFTER
        )
        _, acceleration = exact_modal_superposition(
            simple, train, speed, 3, step, coefficients, TIME_AFTER
        )
        label = f"{train.name} at {speed * 3.6:.0f} km/h {where}"
        checks.append(
            relative_check(
                f"{label}: peak mid-span deflection",
                float(sweep.displacement[index]),
                float(np.max(np.abs(displacement))),
                "m",
                HSLM_PASSAGE_TOLERANCE,
            )
        )
        checks.append(
            relative_check(
                f"{label}: peak mid-span acceleration (modes to {counting:.3g} Hz)",
                float(sweep.midspan_acceleration[index]),
                float(np.max(np.abs(acceleration))),
                "m/s^2",
                HSLM_PASSAGE_TOLERANCE,
            )
        )
    return sweep, checks


def en1991_checks() -> tuple[list[Check], Curves]:
    """The EN 1991-2 check's passage on the paper's deck (its FE beam's modes to 700 Hz, the
    static correction, the modes to the counting frequency for the acceleration) against the
    exactly integrated superposition of the closed-form modes, with the same Rayleigh damping;
    its static deflection against the point-load formula."""
    bridge = load_bridge("box-girder-36m")
    model = beam_model(bridge)
    damping, first, counting = check_damping(model, 0.01)
    train = hslm_a(1)
    speeds = np.array([50.0, 59.75, 80.0])  # 59.75 m/s: the resonance n_0 D = 3.32 x 18
    sweep, checks = _exact_passage_rows(
        bridge, model, (damping, first, counting, 0.01), train, speeds, "on the paper's deck"
    )
    span = bridge.geometry.span_length
    stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    heads = np.linspace(0.0, span + train.length, 20_000)
    where = heads[:, None] - train.positions[None, :]
    loads = np.where((where >= 0) & (where <= span), train.loads, 0.0)
    static = float(np.max(point_load_deflection(span / 2, where, loads, span, stiffness)))
    checks.append(
        relative_check(
            "HSLM-A1's largest static mid-span deflection, P b x (L^2 - b^2 - x^2) / 6 L E I",
            sweep.static_displacement,
            static,
            "m",
            HSLM_PASSAGE_TOLERANCE,
        )
    )
    return checks, {}


def short_span_bridge(span: float = 6.0) -> Bridge:
    """The 18 m box girder's material on a short slab-like span (I = 0.05 m^4, 10 t/m: about
    15 Hz at 6 m), 0.5 m elements: a simply supported span under 7 m, which EN 1991-2 Table 6.4
    checks with HSLM-B. Not a published bridge.

    Parameters
    ----------
    span : float
        [m].
    """
    bridge = load_bridge("box-girder-18m")
    geometry = dataclasses.replace(
        bridge.geometry, span_length=span, number_of_elements=round(span / 0.5)
    )
    section = dataclasses.replace(
        bridge.section, vertical_bending_inertia=0.05, mass_per_length=10_000.0
    )
    return dataclasses.replace(bridge, geometry=geometry, section=section)


def hslm_b_checks() -> tuple[list[Check], Curves]:
    """HSLM-B through the check's passage on a 6 m span (:func:`short_span_bridge`, 2 %
    damping), at its resonance n_0 d and 1.4 times it, against the closed-form simply supported
    modes' superposition integrated exactly with the same Rayleigh damping."""
    bridge = short_span_bridge()
    model = beam_model(bridge)
    ratio = 0.02
    damping, first, counting = check_damping(model, ratio)
    count, spacing = HSLM_B_EXAMPLE
    speeds = np.array([first * spacing, 1.4 * first * spacing])
    _, checks = _exact_passage_rows(
        bridge,
        model,
        (damping, first, counting, ratio),
        hslm_b(count, spacing),
        speeds,
        f"on a {bridge.geometry.span_length:g} m span",
    )
    return checks, {}


PASSAGE_TOLERANCE_NOTE = (
    "0.5 %: the target for the check's passage, which differs from the exact integration of "
    "the closed-form modes by the FE beam's modes, the static correction and Newmark's "
    "recurrence"
)
"""The two sections' tolerance text."""

EN1991_SECTION = Section(
    "The EN 1991-2 check's passage",
    "The paper's 36 m deck in the check of railbridge.codes.dynamic_check (its beam's modes, "
    "the static "
    "correction, the modes up to the counting frequency for the acceleration, 60 steps a "
    "period of it) against the closed-form simply supported modes' superposition integrated "
    "exactly, with the same Rayleigh damping (1 % at n_0 and at 30 Hz); the static "
    "deflection against Timoshenko and Gere's point-load formula.",
    en1991_checks,
    PASSAGE_TOLERANCE_NOTE,
)
"""The manual's section on HSLM-A1 on the paper's deck."""

HSLM_B_SECTION = Section(
    "HSLM-B on a short span",
    "HSLM-B (EN 1991-2 6.4.6.1.1(2): N forces of 170 kN, d apart; here N = 10, d = 3 m, an "
    "example: the standard's figure of N and d against the span is not carried) through the "
    "check's passage on a 6 m span of about 15 Hz, at its resonance n_0 d and 1.4 times it, "
    "against the closed-form modes' superposition integrated exactly with the same Rayleigh "
    "damping (2 %).",
    hslm_b_checks,
    PASSAGE_TOLERANCE_NOTE,
)
"""The manual's section on HSLM-B."""
