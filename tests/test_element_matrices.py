"""The space beam element's stiffness and consistent mass against the textbook's closed forms.

Oracle: J. S. Przemieniecki, *Theory of Matrix Structural Analysis*, McGraw-Hill, 1968: the
stiffness of the space beam element (section 5.6) and its consistent mass with rotary inertia
(section 11.4), written out here entry by entry in the local DOF order ``ux uy uz rx ry rz`` of
each node (ry = -dw/dx, rz = +dv/dx, as :mod:`railbridge.bridge.beam` states). Tolerance: the
round-off of a few products, 1e-14 of the largest entry.
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.bridge.beam import element_matrices

ROUND_OFF = 1e-14

L, E, G, A = 0.7, 3.1e10, 1.3e10, 4.2
I_VERTICAL, I_LATERAL, J = 3.5, 28.9, 6.7
M, IR_X, IR_Y = 11170.0, 39270.0, 1.13e6
ARGUMENTS = {
    "length": L,
    "elastic_modulus": E,
    "shear_modulus": G,
    "area": A,
    "vertical_bending_inertia": I_VERTICAL,
    "lateral_bending_inertia": I_LATERAL,
    "torsion_constant": J,
    "mass_per_length": M,
    "torsional_mass_inertia": IR_X,
    "bending_mass_inertia": IR_Y,
}


def _symmetric(entries: dict[tuple[int, int], float]) -> np.ndarray:
    matrix = np.zeros((12, 12))
    for (i, j), value in entries.items():
        matrix[i, j] = matrix[j, i] = value
    return matrix


def _stiffness() -> np.ndarray:
    """Przemieniecki's space beam stiffness (section 5.6)."""
    ez, ey = E * I_LATERAL, E * I_VERTICAL  # bending about z (lateral), about y (vertical)
    return _symmetric(
        {
            (0, 0): E * A / L, (0, 6): -E * A / L, (6, 6): E * A / L,
            (3, 3): G * J / L, (3, 9): -G * J / L, (9, 9): G * J / L,
            # x-y plane: uy 1, 7; rz 5, 11
            (1, 1): 12 * ez / L**3, (1, 5): 6 * ez / L**2, (1, 7): -12 * ez / L**3,
            (1, 11): 6 * ez / L**2, (5, 5): 4 * ez / L, (5, 7): -6 * ez / L**2,
            (5, 11): 2 * ez / L, (7, 7): 12 * ez / L**3, (7, 11): -6 * ez / L**2,
            (11, 11): 4 * ez / L,
            # x-z plane: uz 2, 8; ry 4, 10
            (2, 2): 12 * ey / L**3, (2, 4): -6 * ey / L**2, (2, 8): -12 * ey / L**3,
            (2, 10): -6 * ey / L**2, (4, 4): 4 * ey / L, (4, 8): 6 * ey / L**2,
            (4, 10): 2 * ey / L, (8, 8): 12 * ey / L**3, (8, 10): 6 * ey / L**2,
            (10, 10): 4 * ey / L,
        }
    )  # fmt: skip


def _mass(vertical_rotary: float, lateral_rotary: float) -> np.ndarray:
    """Przemieniecki's consistent mass (section 11.4), with the rotary inertia per length of
    each bending plane [kg m^2/m]."""
    t = M * L / 420  # translational
    rv, rl = vertical_rotary / (30 * L), lateral_rotary / (30 * L)
    return _symmetric(
        {
            (0, 0): M * L / 3, (0, 6): M * L / 6, (6, 6): M * L / 3,
            (3, 3): IR_X * L / 3, (3, 9): IR_X * L / 6, (9, 9): IR_X * L / 3,
            # x-y plane: uy 1, 7; rz 5, 11
            (1, 1): 156 * t + 36 * rl, (1, 5): 22 * L * t + 3 * L * rl,
            (1, 7): 54 * t - 36 * rl, (1, 11): -13 * L * t + 3 * L * rl,
            (5, 5): 4 * L**2 * t + 4 * L**2 * rl, (5, 7): 13 * L * t - 3 * L * rl,
            (5, 11): -3 * L**2 * t - L**2 * rl, (7, 7): 156 * t + 36 * rl,
            (7, 11): -22 * L * t - 3 * L * rl, (11, 11): 4 * L**2 * t + 4 * L**2 * rl,
            # x-z plane: uz 2, 8; ry 4, 10 (ry = -dw/dx flips the rotations' signs)
            (2, 2): 156 * t + 36 * rv, (2, 4): -(22 * L * t + 3 * L * rv),
            (2, 8): 54 * t - 36 * rv, (2, 10): 13 * L * t - 3 * L * rv,
            (4, 4): 4 * L**2 * t + 4 * L**2 * rv, (4, 8): -(13 * L * t - 3 * L * rv),
            (4, 10): -3 * L**2 * t - L**2 * rv, (8, 8): 156 * t + 36 * rv,
            (8, 10): 22 * L * t + 3 * L * rv, (10, 10): 4 * L**2 * t + 4 * L**2 * rv,
        }
    )  # fmt: skip


@pytest.mark.parametrize(
    ("reading", "vertical_rotary", "lateral_rotary"),
    [
        ("none", 0.0, 0.0),
        ("section", M / A * I_VERTICAL, M / A * I_LATERAL),
        ("table", IR_Y, M / A * I_LATERAL),
    ],
)
def test_element_matrices_are_the_closed_forms(reading, vertical_rotary, lateral_rotary):
    stiffness, mass = element_matrices(**ARGUMENTS, rotary_inertia=reading)
    expected_stiffness, expected_mass = _stiffness(), _mass(vertical_rotary, lateral_rotary)
    scale = np.abs(expected_stiffness).max()
    np.testing.assert_allclose(stiffness, expected_stiffness, rtol=0, atol=ROUND_OFF * scale)
    scale = np.abs(expected_mass).max()
    np.testing.assert_allclose(mass, expected_mass, rtol=0, atol=ROUND_OFF * scale)
    assert np.array_equal(stiffness == 0, expected_stiffness == 0)  # no coupling term stored
    assert np.array_equal(mass == 0, expected_mass == 0)
