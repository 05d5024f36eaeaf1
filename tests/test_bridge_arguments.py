"""Argument checks of the bridge model and the closed forms.

Every public function of :mod:`railbridge.bridge` and :mod:`railbridge.closed_form` checks its
arguments at the top and raises :class:`railbridge.errors.ParameterError` naming the argument,
the value and the unit (the project's rule for bad input).
"""

from __future__ import annotations

import dataclasses

import exudyn as exu
import numpy as np
import pytest

from railbridge import closed_form
from railbridge.bridge import (
    BeamModel,
    beam_modes,
    bridge_rayleigh,
    build_bridge,
    element_matrices,
    exudyn_beam_modes,
    load_bridge,
    rayleigh_coefficients,
    rayleigh_damping_ratio,
    solve_static,
)
from railbridge.errors import ParameterError

ELEMENT_ARGUMENTS = {
    "length": 0.5,
    "elastic_modulus": 2.38e10,
    "shear_modulus": 2.38e10 / 2.4,
    "area": 4.56,
    "vertical_bending_inertia": 3.52,
    "lateral_bending_inertia": 28.88,
    "torsion_constant": 6.68,
    "mass_per_length": 11169.84,
    "torsional_mass_inertia": 39273.16,
}


@pytest.mark.parametrize(
    ("name", "value", "message"),
    [
        ("length", 0.0, r"length must be > 0 \[m\], got 0.0"),
        ("elastic_modulus", -1.0, r"elastic_modulus must be > 0 \[N/m\^2\], got -1.0"),
        ("area", float("nan"), r"area must be finite \[m\^2\], got nan"),
        ("mass_per_length", "heavy", r"mass_per_length must be a number \[kg/m\]"),
        ("bending_mass_inertia", -5.0, r"bending_mass_inertia must be >= 0 \[kg m\^2/m\]"),
        ("rotary_inertia", "full", r"rotary_inertia must be one of .*got 'full'"),
    ],
)
def test_element_matrices_arguments(name, value, message):
    with pytest.raises(ParameterError, match=message):
        element_matrices(**{**ELEMENT_ARGUMENTS, name: value})


def test_element_matrices_table_reading_needs_bending_mass_inertia():
    with pytest.raises(ParameterError, match=r"bending_mass_inertia must be > 0 .*'table'"):
        element_matrices(**ELEMENT_ARGUMENTS, rotary_inertia="table")


def test_element_matrices_symmetric_and_rigid_body_free():
    stiffness, mass = element_matrices(
        **ELEMENT_ARGUMENTS, bending_mass_inertia=1.0e6, rotary_inertia="table"
    )
    np.testing.assert_allclose(stiffness, stiffness.T, rtol=0, atol=1e-6)
    np.testing.assert_allclose(mass, mass.T, rtol=0, atol=1e-9)
    # a rigid rotation about y: uz = -x ry (ry = -dw/dx), about z: uy = x rz; no strain energy
    length = ELEMENT_ARGUMENTS["length"]
    rotation_y = np.zeros(12)
    rotation_y[[4, 10]] = 1.0
    rotation_y[8] = -length
    rotation_z = np.zeros(12)
    rotation_z[[5, 11]] = 1.0
    rotation_z[7] = length
    scale = np.abs(stiffness).max()
    np.testing.assert_allclose(stiffness @ rotation_y, 0.0, atol=1e-12 * scale)
    np.testing.assert_allclose(stiffness @ rotation_z, 0.0, atol=1e-12 * scale)


def test_from_bridge_arguments(bridge):
    with pytest.raises(ParameterError, match="bridge must be a railbridge Bridge, got str"):
        BeamModel.from_bridge("box-girder-36m")
    with pytest.raises(ParameterError, match="rotary_inertia must be one of"):
        BeamModel.from_bridge(bridge, rotary_inertia="Timoshenko")


def test_dof_arguments(model):
    assert model.dof(1, "ux") == 0
    assert model.dof(37, "uz") == 6 * 36 + 2
    with pytest.raises(ParameterError, match=r"node must be in 1..73 \[-\], got 0"):
        model.dof(0, "uz")
    with pytest.raises(ParameterError, match=r"node must be an integer \[-\], got 1.5"):
        model.dof(1.5, "uz")
    with pytest.raises(
        ParameterError, match="name must be one of 'ux', 'uy', 'uz', 'rx', 'ry', 'rz', got 'w'"
    ):
        model.dof(2, "w")


def test_model_vector_arguments(model):
    with pytest.raises(ParameterError, match=r"force_vector must have shape \(438,\) \[N\]"):
        model.static_solution(np.zeros(3))
    with pytest.raises(ParameterError, match=r"displacement must be finite \[m\]"):
        model.reactions(np.full(438, np.nan), np.zeros(438))
    with pytest.raises(ParameterError, match=r"gravity must be >= 0 \[m/s\^2\], got -9.81"):
        model.self_weight_vector(-9.81)


def test_modal_analysis_arguments(model):
    with pytest.raises(ParameterError, match=r"number_of_modes must be > 0 \[-\], got 0"):
        beam_modes(model, 0)
    with pytest.raises(ParameterError, match=r"number_of_modes must be an integer \[-\], got 2.0"):
        beam_modes(model, 2.0)
    with pytest.raises(ParameterError, match=r"number_of_modes must be <= 431"):
        beam_modes(model, 432)
    with pytest.raises(ParameterError, match="model must be a BeamModel, got Bridge"):
        beam_modes(load_bridge("box-girder-36m"), 3)


def test_mode_lookup_arguments(model):
    modes = beam_modes(model, 3)
    with pytest.raises(
        ParameterError, match=r"name must be one of the computed modes .*'torsion 1'"
    ):
        modes.frequency("torsion 1")
    with pytest.raises(ParameterError, match="family must be one of .*got 'bending'"):
        modes.family("bending")


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        ((-0.01, 3.0, 16.0), r"damping_ratio must be >= 0 \[-\], got -0.01"),
        ((1.0, 3.0, 16.0), r"damping_ratio must be < 1 \[-\], got 1.0"),
        ((0.03, 0.0, 16.0), r"frequency_1 must be > 0 \[Hz\], got 0.0"),
        ((0.03, 3.0, float("inf")), r"frequency_2 must be finite \[Hz\], got inf"),
        ((0.03, 3.0, 3.0), r"frequency_2 must differ from frequency_1 \[Hz\], got 3.0"),
    ],
)
def test_rayleigh_coefficients_arguments(arguments, message):
    with pytest.raises(ParameterError, match=message):
        rayleigh_coefficients(*arguments)


def test_rayleigh_damping_ratio_arguments():
    with pytest.raises(ParameterError, match=r"frequency must be > 0 \[Hz\]"):
        rayleigh_damping_ratio(1.0, 1e-3, np.array([1.0, 0.0]))
    with pytest.raises(ParameterError, match=r"alpha must be >= 0 \[1/s\], got -1.0"):
        rayleigh_damping_ratio(-1.0, 1e-3, 1.0)


def test_bridge_rayleigh_arguments(bridge, model):
    by_modes = dataclasses.replace(
        bridge, damping=dataclasses.replace(bridge.damping, reference="modes")
    )
    with pytest.raises(ParameterError, match="modes must be a BeamModes .*got NoneType"):
        bridge_rayleigh(by_modes)
    with pytest.raises(ParameterError, match=r"bridge.damping.modes must be in 1..3"):
        bridge_rayleigh(by_modes, beam_modes(model, 3))
    with pytest.raises(ParameterError, match="bridge must be a railbridge Bridge"):
        bridge_rayleigh(None)


def test_exudyn_function_arguments(bridge, model):
    with pytest.raises(ParameterError, match=r"number_of_modes must be > 0 \[-\], got 0"):
        exudyn_beam_modes(bridge, 0)
    with pytest.raises(ParameterError, match="bridge_or_model must be a Bridge or a BeamModel"):
        exudyn_beam_modes("box-girder-36m", 3)
    with pytest.raises(ParameterError, match=r"gravity must be >= 0 \[m/s\^2\], got -1.0"):
        solve_static(model, gravity=-1.0)
    with pytest.raises(ParameterError, match=r"force_vector must have shape \(438,\) \[N\]"):
        solve_static(model, np.zeros(6))
    mbs = exu.SystemContainer().AddSystem()
    with pytest.raises(ParameterError, match=r"damping beta must be >= 0 \[s\], got -1.0"):
        build_bridge(mbs, model, damping=(0.1, -1.0))
    with pytest.raises(ParameterError, match="mbs must be an exudyn MainSystem, got NoneType"):
        build_bridge(None, model)


@pytest.mark.parametrize(
    ("function", "arguments", "message"),
    [
        (
            closed_form.bending_frequency,
            (0, 36.0, 1e11, 1e4),
            r"mode_number must be >= 1 \[-\], got 0",
        ),
        (closed_form.bending_frequency, (1, -36.0, 1e11, 1e4), r"span_length must be > 0 \[m\]"),
        (
            closed_form.torsional_frequency,
            (1, 36.0, 1e11, 0.0),
            r"torsional_mass_inertia must be > 0",
        ),
        (
            closed_form.axial_frequency,
            (1.0, 36.0, 1e11, 1e4),
            r"mode_number must be an integer \[-\]",
        ),
        (
            closed_form.midspan_deflection_point_load,
            (1e6, 36.0, 0.0),
            r"bending_stiffness must be > 0 \[N m\^2\]",
        ),
        (
            closed_form.midspan_deflection_point_load,
            (float("nan"), 36.0, 1e11),
            r"force must be finite \[N\]",
        ),
        (closed_form.uniform_load_reactions, (1e5, 0.0), r"span_length must be > 0 \[m\], got 0.0"),
    ],
)
def test_closed_form_arguments(function, arguments, message):
    with pytest.raises(ParameterError, match=message):
        function(*arguments)
