"""The manual's section on the deck against closed forms: the beam's frequencies (both
eigen-solvers) against Blevins', its statics against the beam formulas."""

from __future__ import annotations

import numpy as np

from ..bridge.beam import BeamModel
from ..bridge.exudyn_model import exudyn_beam_modes, solve_static
from ..bridge.modes import beam_modes
from ..bridge.parameters import Bridge
from ..closed_form import bending_frequency, midspan_deflection_point_load, torsional_frequency
from ..constants import STANDARD_GRAVITY
from .bridges import paper_bridge
from .check import Check, Curves, Section, relative_check

__all__ = ["FREQUENCY_TOLERANCE", "POINT_LOAD", "SECTION", "STATIC_TOLERANCE", "deck_checks"]

FREQUENCY_TOLERANCE = 5e-3
"""Beam frequencies against the closed forms: the deck model's target, 0.5 %."""
STATIC_TOLERANCE = 5e-3
"""Statics against the closed forms: the deck model's target, 0.5 %."""
POINT_LOAD = 1.0e6
"""Mid-span point load of the static check [N]."""


def _frequency_checks(bridge: Bridge, model: BeamModel) -> list[Check]:
    """The beam's first frequencies of each family, by both eigen-solvers, against Blevins'."""
    span = bridge.geometry.span_length
    material, section = bridge.material, bridge.section
    vertical = material.elastic_modulus * section.vertical_bending_inertia
    lateral = material.elastic_modulus * section.lateral_bending_inertia
    torsion = material.shear_modulus * section.torsion_constant
    mass, inertia = section.mass_per_length, section.torsional_mass_inertia
    expected = (
        ("vertical bending 1", bending_frequency(1, span, vertical, mass)),
        ("vertical bending 2", bending_frequency(2, span, vertical, mass)),
        ("vertical bending 3", bending_frequency(3, span, vertical, mass)),
        ("lateral bending 1", bending_frequency(1, span, lateral, mass)),
        ("lateral bending 2", bending_frequency(2, span, lateral, mass)),
        ("torsion 1", torsional_frequency(1, span, torsion, inertia)),
        ("torsion 2", torsional_frequency(2, span, torsion, inertia)),
    )
    checks = []
    for solver, modes in (
        ("numpy", beam_modes(model, 20)),
        ("Exudyn", exudyn_beam_modes(model, 20)),
    ):
        for name, frequency in expected:
            checks.append(
                relative_check(
                    f"{name} ({solver} eigen-solver)",
                    modes.frequency(name),
                    frequency,
                    "Hz",
                    FREQUENCY_TOLERANCE,
                )
            )
    return checks


def _static_checks(bridge: Bridge, model: BeamModel) -> list[Check]:
    """The mid-span deflection under a point load against P L^3 / 48 E I; the self-weight's
    reactions against m g L / 2."""
    span = bridge.geometry.span_length
    vertical = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    loads = np.zeros(model.number_of_dofs)
    midspan = model.number_of_nodes // 2 + 1
    loads[model.dof(midspan, "uz")] = -POINT_LOAD
    solution = solve_static(model, loads)
    checks = [
        relative_check(
            "mid-span deflection under a point load, P L^3 / 48 E I",
            solution.displacement[model.dof(midspan, "uz")],
            midspan_deflection_point_load(-POINT_LOAD, span, vertical),
            "m",
            STATIC_TOLERANCE,
        )
    ]
    weight = solve_static(model, gravity=STANDARD_GRAVITY)
    half = bridge.section.mass_per_length * STANDARD_GRAVITY * span / 2
    for end in ("start", "end"):
        checks.append(
            relative_check(
                f"self-weight reaction at the {end}, m g L / 2",
                weight.reactions[f"{end} uz"],
                half,
                "N",
                STATIC_TOLERANCE,
            )
        )
    return checks


def deck_checks() -> tuple[list[Check], Curves]:
    """The paper's deck against the closed forms: frequencies, then statics."""
    bridge, model = paper_bridge()
    return _frequency_checks(bridge, model) + _static_checks(bridge, model), {}


SECTION = Section(
    "The deck against closed forms",
    "Blevins, Formulas for Natural Frequency and Mode Shape, 1979, tables 8-1a and 8-19 "
    "(pinned-pinned bending, torsion held at both ends); Timoshenko and Gere, Mechanics of "
    "Materials, 1972, appendix G (P L^3 / 48 E I); statics (m g L / 2). The paper's 36 m "
    "box girder as 72 Euler-Bernoulli elements, both eigen-solvers.",
    deck_checks,
    "0.5 % on frequencies and statics: the deck model's target (the closed forms are exact for "
    "the Euler-Bernoulli beam that the 72 elements discretise)",
)
"""The manual's section."""
