"""The beam deck against closed forms for a simply supported beam.

Oracles: Blevins, *Formulas for Natural Frequency and Mode Shape* (1979), tables 8-1 and 8-1a
(bending, torsion and axial frequencies); Timoshenko and Gere, *Mechanics of Materials* (1972),
appendix G (P L^3 / 48 E I, uniform-load reactions); Clough and Penzien, *Dynamics of
Structures* (1993), eq. 12-32 (Rayleigh damping). Checked for both the numpy modal analysis and
the Exudyn system, on the paper's Table 2 deck (72 elements of 0.5 m).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge import closed_form
from railbridge.bridge import (
    BeamModes,
    beam_modes,
    bridge_rayleigh,
    exudyn_beam_modes,
    rayleigh_coefficients,
    rayleigh_damping_ratio,
    solve_static,
)
from railbridge.constants import STANDARD_GRAVITY

FREQUENCY_TOLERANCE = 5e-3
"""0.5 %: 72 consistent-mass elements converge to about 1e-4 on the first modes; this leaves
room for the discretisation error of the higher modes checked."""

STATIC_TOLERANCE = 5e-3
"""0.5 %: cubic Hermite elements are exact at the nodes for point loads, so the FE result should
match to round-off; the tolerance only guards the 0.5 % required of the beam's statics."""

EQUILIBRIUM_TOLERANCE = 1e-8
"""Relative: reactions balance the applied loads to the static solver's Newton tolerance."""

SOLVER_AGREEMENT_TOLERANCE = 1e-6
"""Relative: two solvers on the same matrices. The stiffness spans EA/L ~ 2e11 N/m to the
bending terms of the softest modes (omega^2 ~ 4e2 1/s^2), so the lowest eigenvalues and the
static solution carry round-off of about 1e-7 relative in either solver."""

RAYLEIGH_TOLERANCE = 1e-12
"""Relative: the two-frequency fit is exact up to round-off."""

NUMBER_OF_MODES = 20
"""Enough to hold the first 3 vertical, 2 lateral and 2 torsion modes (they are within 12)."""

GRAVITY = STANDARD_GRAVITY
"""[m/s^2]."""

POINT_LOAD = 1.0e6
"""Mid-span point load [N], of the order of a car's weight."""

MIDSPAN_NODE = 37
"""Node at mid-span for 72 elements (1-based) [-]."""


@pytest.fixture(scope="module")
def numpy_modes(model):
    return beam_modes(model, NUMBER_OF_MODES)


@pytest.fixture(scope="module")
def exudyn_modes(model):
    return exudyn_beam_modes(model, NUMBER_OF_MODES)


def _closed_form_frequency(bridge, family: str, mode_number: int) -> float:
    material, section = bridge.material, bridge.section
    span_length = bridge.geometry.span_length
    if family == "vertical bending":
        return closed_form.bending_frequency(
            mode_number,
            span_length,
            material.elastic_modulus * section.vertical_bending_inertia,
            section.mass_per_length,
        )
    if family == "lateral bending":
        return closed_form.bending_frequency(
            mode_number,
            span_length,
            material.elastic_modulus * section.lateral_bending_inertia,
            section.mass_per_length,
        )
    if family == "torsion":
        return closed_form.torsional_frequency(
            mode_number,
            span_length,
            material.shear_modulus * section.torsion_constant,
            section.torsional_mass_inertia,
        )
    return closed_form.axial_frequency(
        mode_number,
        span_length,
        material.elastic_modulus * section.area,
        section.mass_per_length,
    )


MODES_CHECKED = [
    ("vertical bending", 1),
    ("vertical bending", 2),
    ("vertical bending", 3),
    ("lateral bending", 1),
    ("lateral bending", 2),
    ("torsion", 1),
    ("torsion", 2),
    ("axial", 1),
]


@pytest.mark.parametrize("solver", ["numpy", "exudyn"])
@pytest.mark.parametrize(("family", "mode_number"), MODES_CHECKED)
def test_frequency_matches_closed_form(
    bridge, numpy_modes, exudyn_modes, solver, family, mode_number
):
    modes: BeamModes = numpy_modes if solver == "numpy" else exudyn_modes
    expected = _closed_form_frequency(bridge, family, mode_number)
    np.testing.assert_allclose(
        modes.frequency(f"{family} {mode_number}"), expected, rtol=FREQUENCY_TOLERANCE
    )


def test_closed_form_sanity_values(bridge):
    """The closed-form frequencies of the Table 2 deck, worked by hand: vertical and lateral
    bending (pi / 2 L^2) sqrt(E I / m), torsion (1 / 2 L) sqrt(G I_t / Ir_x) with G = E / 2.4."""
    np.testing.assert_allclose(
        _closed_form_frequency(bridge, "vertical bending", 1), 3.320, rtol=1e-3
    )
    np.testing.assert_allclose(
        _closed_form_frequency(bridge, "lateral bending", 1), 9.51, rtol=1e-3
    )
    np.testing.assert_allclose(_closed_form_frequency(bridge, "torsion", 1), 18.04, rtol=1e-3)
    np.testing.assert_allclose(_closed_form_frequency(bridge, "axial", 1), 21.6, rtol=5e-3)


def test_exudyn_modes_match_numpy_modes(numpy_modes, exudyn_modes):
    """Same matrices, two eigen solvers: same frequencies, names and (up to sign) shapes."""
    assert exudyn_modes.names == numpy_modes.names
    np.testing.assert_allclose(
        exudyn_modes.frequencies, numpy_modes.frequencies, rtol=SOLVER_AGREEMENT_TOLERANCE
    )
    first_exudyn, first_numpy = exudyn_modes.shapes[:, 0], numpy_modes.shapes[:, 0]
    sign = np.sign(first_exudyn @ first_numpy)
    np.testing.assert_allclose(
        sign * first_exudyn,
        first_numpy,
        atol=SOLVER_AGREEMENT_TOLERANCE * np.abs(first_numpy).max(),
    )


def test_mode_shapes_are_mass_normalised(model, numpy_modes):
    shapes = numpy_modes.shapes
    np.testing.assert_allclose(
        shapes.T @ (model.mass_matrix @ shapes),
        np.eye(NUMBER_OF_MODES),
        atol=SOLVER_AGREEMENT_TOLERANCE,
    )
    assert np.all(shapes[model.constrained_dofs] == 0.0)


def test_global_matrices_are_the_element_blocks_summed_without_stored_zeros(model):
    """The global K and M against the element blocks added node by node in a plain loop, and no
    zero stored: Exudyn's FE passage multiplies and factorises every stored entry at every step
    (three-quarters of a straight beam's element entries are zeros)."""
    size = model.node_positions.size * 6
    for global_matrix, blocks in (
        (model.stiffness_matrix, model.element_stiffness),
        (model.mass_matrix, model.element_mass),
    ):
        dense = np.zeros((size, size))
        for element, block in enumerate(blocks):
            first = 6 * element
            dense[first : first + 12, first : first + 12] += block
        np.testing.assert_array_equal(global_matrix.toarray(), dense)
        assert global_matrix.nnz == np.count_nonzero(dense)
        assert np.all(global_matrix.data != 0.0)


@pytest.mark.parametrize(
    ("load_dof", "inertia_name"),
    [("uz", "vertical_bending_inertia"), ("uy", "lateral_bending_inertia")],
)
def test_midspan_point_load_deflection(bridge, model, load_dof, inertia_name):
    force = np.zeros(model.number_of_dofs)
    force[model.dof(MIDSPAN_NODE, load_dof)] = -POINT_LOAD
    solution = solve_static(model, force)
    bending_stiffness = bridge.material.elastic_modulus * getattr(bridge.section, inertia_name)
    expected = closed_form.midspan_deflection_point_load(
        -POINT_LOAD, bridge.geometry.span_length, bending_stiffness
    )
    np.testing.assert_allclose(
        solution.displacement[model.dof(MIDSPAN_NODE, load_dof)], expected, rtol=STATIC_TOLERANCE
    )
    np.testing.assert_allclose(
        solution.displacement,
        model.static_solution(force),
        rtol=0,
        atol=SOLVER_AGREEMENT_TOLERANCE * abs(expected),
    )


def test_self_weight_reactions(bridge, model):
    solution = solve_static(model, gravity=GRAVITY)
    weight_per_length = bridge.section.mass_per_length * GRAVITY
    start, end = closed_form.uniform_load_reactions(weight_per_length, bridge.geometry.span_length)
    np.testing.assert_allclose(solution.reactions["start uz"], start, rtol=STATIC_TOLERANCE)
    np.testing.assert_allclose(solution.reactions["end uz"], end, rtol=STATIC_TOLERANCE)
    total_weight = weight_per_length * bridge.geometry.span_length
    np.testing.assert_allclose(
        solution.reactions["start uz"] + solution.reactions["end uz"],
        total_weight,
        rtol=EQUILIBRIUM_TOLERANCE,
    )
    numpy_reactions = model.reactions(
        model.static_solution(model.self_weight_vector(GRAVITY)), model.self_weight_vector(GRAVITY)
    )
    for name, value in numpy_reactions.items():
        np.testing.assert_allclose(
            solution.reactions[name], value, rtol=0, atol=EQUILIBRIUM_TOLERANCE * total_weight
        )


def test_eccentric_load_torsion_reactions(bridge, model):
    """A downward load P at y = e (left of the axis) is a torque -P e about x; the bearings
    answer with +P e in total, and carry P in z."""
    eccentricity = bridge.geometry.track_eccentricity
    force = np.zeros(model.number_of_dofs)
    force[model.dof(MIDSPAN_NODE, "uz")] = -POINT_LOAD
    force[model.dof(MIDSPAN_NODE, "rx")] = -POINT_LOAD * eccentricity
    reactions = solve_static(model, force).reactions
    np.testing.assert_allclose(
        reactions["start rx"] + reactions["end rx"],
        POINT_LOAD * eccentricity,
        rtol=EQUILIBRIUM_TOLERANCE,
    )
    np.testing.assert_allclose(
        reactions["start uz"] + reactions["end uz"], POINT_LOAD, rtol=EQUILIBRIUM_TOLERANCE
    )


def test_rayleigh_damping_exact_at_both_frequencies_and_below_between(bridge):
    damping = bridge.damping
    frequency_1, frequency_2 = damping.frequencies
    alpha, beta = rayleigh_coefficients(damping.damping_ratio, frequency_1, frequency_2)
    np.testing.assert_allclose(
        rayleigh_damping_ratio(alpha, beta, np.array([frequency_1, frequency_2])),
        damping.damping_ratio,
        rtol=RAYLEIGH_TOLERANCE,
    )
    between = np.linspace(frequency_1, frequency_2, 12)[1:-1]
    assert np.all(rayleigh_damping_ratio(alpha, beta, between) < damping.damping_ratio)
    outside = np.array([0.5 * frequency_1, 2.0 * frequency_2])
    assert np.all(rayleigh_damping_ratio(alpha, beta, outside) > damping.damping_ratio)
    np.testing.assert_allclose(bridge_rayleigh(bridge), (alpha, beta), rtol=RAYLEIGH_TOLERANCE)


def test_bridge_rayleigh_from_model_modes(bridge, numpy_modes):
    by_modes = dataclasses.replace(
        bridge, damping=dataclasses.replace(bridge.damping, reference="modes")
    )
    first, second = bridge.damping.modes
    expected = rayleigh_coefficients(
        bridge.damping.damping_ratio,
        numpy_modes.frequencies[first - 1],
        numpy_modes.frequencies[second - 1],
    )
    np.testing.assert_allclose(
        bridge_rayleigh(by_modes, numpy_modes), expected, rtol=RAYLEIGH_TOLERANCE
    )
