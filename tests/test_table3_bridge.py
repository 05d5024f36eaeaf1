"""The beam deck against the paper's Table 3 (bridge modes of its shell model).

Source: the paper's Table 3 as stored in ``models/published/paper-table3.toml``: mode 1,
bending, 3.307 Hz; mode 9, torsion, 18.16 Hz (the rows carrying a ``beam_mode``). The paper says
its beam model matches the shell model's first bending mode closely and not the higher shell
modes, so only these two are compared. The effect of the three rotary-inertia readings of Table 2
(none, rho I, the paper's Ir_y) is checked too.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge.bridge import exudyn_beam_modes
from railbridge.parameters import load_published

BENDING_TOLERANCE = 1e-2
"""1 %: a beam against a shell model; the paper reports the first bending mode matches closely."""

TORSION_TOLERANCE = 2e-2
"""2 %: the Saint-Venant beam ignores warping and distortion of the box, which a shell keeps."""

SECTION_READING_TOLERANCE = 5e-3
"""0.5 %: rho I of a 36 m span with a 0.9 m radius of gyration changes f1 by about (pi r / L)^2."""

TABLE_READING_CEILING = 3.0
"""[Hz]: the paper's Ir_y used as rotary inertia (131 times rho I) pulls f1 well below 3.307 Hz."""

EIGENSOLVER_TOLERANCE = 1e-8
"""Relative round-off of the dense eigen solver on 431 free DOFs [-]."""

NUMBER_OF_MODES = 12
"""Holds the first vertical bending and the first torsion mode in every reading [-]."""

PAPER_BENDING_MASS_INERTIA = 1134090.97
"""The paper's Ir_y, Table 2 [kg m^2/m]: the bridge file leaves it out (no run uses it), the
"table" reading takes it."""


@pytest.fixture(scope="module")
def table3():
    """Table 3's bridge rows that a beam has, keyed by the beam's mode name [Hz]."""
    rows = load_published("paper-table3")["bridge"]
    return {row["beam_mode"]: row for row in rows if "beam_mode" in row}


@pytest.fixture(scope="module")
def modes_by_reading(bridge):
    section = dataclasses.replace(bridge.section, bending_mass_inertia=PAPER_BENDING_MASS_INERTIA)
    with_table = dataclasses.replace(bridge, section=section)
    return {
        reading: exudyn_beam_modes(
            with_table if reading == "table" else bridge, NUMBER_OF_MODES, rotary_inertia=reading
        )
        for reading in ("none", "section", "table")
    }


def test_table3_rows_compared(table3):
    assert (table3["vertical bending 1"]["mode"], table3["torsion 1"]["mode"]) == (1, 9)


def test_first_vertical_bending_matches_table3_mode1(modes_by_reading, table3):
    modes = modes_by_reading["none"]
    assert modes.names[0] == "vertical bending 1"
    np.testing.assert_allclose(
        modes.frequency("vertical bending 1"),
        table3["vertical bending 1"]["frequency"],
        rtol=BENDING_TOLERANCE,
    )


def test_first_torsion_matches_table3_mode9(modes_by_reading, table3):
    np.testing.assert_allclose(
        modes_by_reading["none"].frequency("torsion 1"),
        table3["torsion 1"]["frequency"],
        rtol=TORSION_TOLERANCE,
    )


def test_rotary_inertia_readings(modes_by_reading):
    """rho I barely moves f1; the paper's Ir_y as rotary inertia moves it far from Table 3."""
    none = modes_by_reading["none"].frequency("vertical bending 1")
    section = modes_by_reading["section"].frequency("vertical bending 1")
    table = modes_by_reading["table"].frequency("vertical bending 1")
    np.testing.assert_allclose(section, none, rtol=SECTION_READING_TOLERANCE)
    assert section < none
    assert table < TABLE_READING_CEILING
    # torsion does not depend on the bending rotary inertia
    np.testing.assert_allclose(
        modes_by_reading["table"].frequency("torsion 1"),
        modes_by_reading["none"].frequency("torsion 1"),
        rtol=EIGENSOLVER_TOLERANCE,
    )


def test_modes_below_a_cutoff_are_the_lowest_modes():
    """The modal bridge's basis (``beam_modes_below``: LAPACK's eigenvalues in (0, omega_c^2])
    against the same beam's lowest modes by index (``beam_modes``) and against a full dense
    eigen-analysis written here (scipy's divide and conquer driver, all 431 pairs): the same
    count under the cutoff, each eigenvalue omega^2 within a few eps lambda_max of the others
    (a backward-stable dense solver's accuracy: 1e-6 relative on the lowest mode here, where
    eps lambda_max / lambda_1 = 1.3e-6), each shape the same up to its sign."""
    import scipy.linalg

    from railbridge.bridge import beam_model, beam_modes, beam_modes_below, load_bridge
    from railbridge.errors import ParameterError

    model = beam_model(load_bridge("box-girder-36m"))
    cutoff = 120.0
    below = beam_modes_below(model, cutoff)
    free = model.free_dofs
    stiffness = model.stiffness_matrix[free][:, free].toarray()
    mass = model.mass_matrix[free][:, free].toarray()
    everything = scipy.linalg.eigh(stiffness, mass, eigvals_only=True)
    count = int(np.sum(everything <= (2 * np.pi * cutoff) ** 2))
    assert below.frequencies.size == count > 10
    accuracy = 8 * np.finfo(float).eps * everything.max()
    squared = (2 * np.pi * below.frequencies) ** 2
    np.testing.assert_allclose(squared, everything[:count], rtol=0.0, atol=accuracy)
    by_index = beam_modes(model, count)
    np.testing.assert_allclose(
        squared, (2 * np.pi * by_index.frequencies) ** 2, rtol=0.0, atol=accuracy
    )
    overlap = np.einsum("ij,ij->j", below.shapes, model.mass_matrix @ by_index.shapes)
    np.testing.assert_allclose(np.abs(overlap), 1.0, atol=1e-6)
    assert below.names == by_index.names
    with pytest.raises(ParameterError, match=r"cutoff_frequency 1.0 Hz keeps no mode"):
        beam_modes_below(model, 1.0)
    # refused before the cache (which needs a hashable key), by name and unit
    for bad in (np.array(700.0), [700.0], "700", -1.0, float("nan")):
        with pytest.raises(ParameterError, match=r"cutoff_frequency must be .*\[Hz\]"):
            beam_modes_below(model, bad)
    # a cutoff whose square would overflow a float keeps every mode
    assert beam_modes_below(model, 1e200).frequencies.size == everything.size
