"""The manual's section on a beam continuous over two spans: its first two frequencies against a
pinned and a clamped-pinned span, its reactions against the three-moment equation."""

from __future__ import annotations

import math

import numpy as np

from ..bridge.beam import beam_model
from ..bridge.files import load_bridge
from ..bridge.modes import beam_modes
from .check import Check, Curves, Section, relative_check
from .oracles.continuous_beam import CLAMPED_PINNED_ROOT, three_moment_reactions

__all__ = ["MULTI_SPAN_TOLERANCE", "SECTION", "continuous_beam_checks"]

MULTI_SPAN_TOLERANCE = 0.005
"""Frequencies of the continuous beam [-]: the deck model's target, 0.5 % (the reactions:
round-off, 1e-9)."""
SPAN = 18.0
"""Each span of box-girder-2x18m [m]."""


def continuous_beam_checks() -> tuple[list[Check], Curves]:
    """box-girder-2x18m: its first two vertical bending frequencies, then the reactions under
    500 kN at 6 m."""
    bridge = load_bridge("box-girder-2x18m")
    model = beam_model(bridge)
    section, length = bridge.section, SPAN
    stiffness = bridge.material.elastic_modulus * section.vertical_bending_inertia
    speed = math.sqrt(stiffness / section.mass_per_length) / (2 * math.pi)
    vertical = beam_modes(model, 12).family("vertical bending")
    checks = [
        relative_check(
            "two equal spans: vertical bending 1 (antisymmetric: a pinned span)",
            vertical[0],
            (math.pi / length) ** 2 * speed,
            "Hz",
            MULTI_SPAN_TOLERANCE,
        ),
        relative_check(
            "two equal spans: vertical bending 2 (symmetric: a clamped-pinned span)",
            vertical[1],
            (CLAMPED_PINNED_ROOT / length) ** 2 * speed,
            "Hz",
            MULTI_SPAN_TOLERANCE,
        ),
    ]
    force, position = 500e3, 6.0
    node = int(np.argmin(np.abs(model.node_positions - position))) + 1
    loads = np.zeros(model.number_of_dofs)
    loads[model.dof(node, "uz")] = -force
    reactions = model.reactions(model.static_solution(loads), loads)
    expected = three_moment_reactions(force, position, length, length)
    for name, value in zip(("start uz", "pier 1 uz", "end uz"), expected, strict=True):
        checks.append(
            relative_check(
                f"500 kN at 6 m: reaction {name} (three-moment equation)",
                reactions[name],
                value,
                "N",
                1e-9,
            )
        )
    return checks, {}


SECTION = Section(
    "A beam continuous over two spans",
    "The paper's section on two 18 m spans (models/bridges/box-girder-2x18m.toml): its "
    "first two vertical bending frequencies against a pinned and a clamped-pinned span "
    "(Blevins, Formulas for Natural Frequency and Mode Shape, 1979, table 8-1), its static "
    "reactions against Clapeyron's three-moment equation.",
    continuous_beam_checks,
    "0.5 % on the frequencies: the deck model's target, as for one span; round-off (1e-9) on the "
    "reactions",
)
"""The manual's section."""
