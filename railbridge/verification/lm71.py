"""The manual's section on the static checks under Load Model 71
(:func:`railbridge.codes.lm71.lm71_check`): the paper's deck against the closed-form influence
lines with LM71 placed by brute force, and the worst arrangement on a line of both signs."""

from __future__ import annotations

import math

import numpy as np

from ..bridge.files import load_bridge
from ..codes.lm71 import lm71_check, lm71_extreme
from .check import Check, Curves, Section, relative_check
from .oracles.lm71 import (
    lm71_brute_force,
    midspan_deflection_line,
    phi3_written_out,
    torsion_rotation_line,
)

__all__ = ["LM71_TOLERANCE", "RAIL_SPACING", "SECTION", "TWIST_BASE", "lm71_checks"]

LM71_TOLERANCE = 2e-3
"""The static checks under LM71 against the closed forms: 0.2 %, what the check's placing of
the group in 0.1 m steps may miss of the brute force's 1 cm steps."""
TWIST_BASE = 3.0
"""The length over which EN 1990 A2.4.4.2.2 measures the deck's twist [m]."""
RAIL_SPACING = 1.5
"""The rails' spacing across which A2.4.4.2.2 (Figure A2.2) measures the twist: the twist is
the rotations' difference times it [m]."""


def _largest_twist(span: float, torsion: float, eccentricity: float) -> float:
    """The largest twist over 3 m at either end of a bar held against twist at both ends under
    LM71 by brute force, either sign [m]."""

    def rotation(x: float, a: float) -> float:
        return torsion_rotation_line(x, a, span, torsion, eccentricity)

    return max(
        abs(
            lm71_brute_force(
                lambda a, x0=x0: RAIL_SPACING * (rotation(x0 + TWIST_BASE, a) - rotation(x0, a)),
                span,
                s,
            )
        )
        for x0 in (0.0, span - TWIST_BASE)
        for s in (1.0, -1.0)
    )


def _both_signs_checks() -> list[Check]:
    """LM71's worst arrangement by the check's search on a sine of one period over 40 m against
    the brute force, the largest and the least effect."""
    stations = np.linspace(0.0, 40.0, 401)

    def sine(x: float) -> float:
        return math.sin(2 * math.pi * x / 40.0) * 1e-9

    largest, least = lm71_extreme(stations, np.array([[sine(x) for x in stations]]), step=0.01)
    return [
        relative_check(
            f"LM71's worst arrangement on a line of both signs: the {what} effect against the "
            "brute force",
            float(found[0]),
            lm71_brute_force(sine, 40.0, sign),
            "-",
            LM71_TOLERANCE,
        )
        for what, found, sign in (("largest", largest, 1.0), ("least", least, -1.0))
    ]


def lm71_checks() -> tuple[list[Check], Curves]:
    """The static checks under LM71 on the paper's deck against the closed forms and the brute
    force: the mid-span deflection (the simply supported Euler-Bernoulli influence line), the
    twist over 3 m (a bar held against twist at both ends) and the worst arrangement on a line
    of both signs."""
    bridge = load_bridge("box-girder-36m")
    span, eccentricity = bridge.geometry.span_length, bridge.geometry.track_eccentricity
    bending = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    torsion = bridge.material.shear_modulus * bridge.section.torsion_constant
    check = lm71_check(bridge, 300 / 3.6)
    phi = phi3_written_out(span)
    twist = _largest_twist(span, torsion, eccentricity)
    label = "LM71 x Phi3 on the paper's 36 m deck"
    checks = [
        relative_check(
            f"{label}: mid-span deflection against the closed-form influence line",
            check.deflections[0],
            lm71_brute_force(lambda a: midspan_deflection_line(a, span, bending), span) * phi,
            "m",
            LM71_TOLERANCE,
        ),
        relative_check(
            f"{label}: twist over 3 m against the closed-form torsion of the deck",
            check.twist,
            twist * phi,
            "m",
            LM71_TOLERANCE,
        ),
    ]
    return checks + _both_signs_checks(), {}


SECTION = Section(
    "The static checks under Load Model 71",
    "EN 1990 A2.4.4.2's deflection and twist under LM71 x Phi (railbridge.codes.lm71: "
    "influence "
    "lines, the distributed load where it adds) on the paper's deck against the simply "
    "supported Euler-Bernoulli beam's closed-form influence line and the closed-form torsion "
    "of a bar held against twist at both ends, LM71's worst arrangement found by brute force "
    "(the group at 1 cm steps, the distributed load by quad); Phi3 written out from eq. 6.5.",
    lm71_checks,
    "0.2 %: what the check's search, the group moved in 0.1 m steps, may miss of the largest "
    "effect that the brute force finds at 1 cm steps",
)
"""The manual's section."""
