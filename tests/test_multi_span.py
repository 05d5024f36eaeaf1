"""Beams continuous over intermediate supports against closed forms.

Sources: the natural frequencies of a uniform Euler-Bernoulli beam, pinned-pinned (lambda L = pi)
and clamped-pinned (lambda L = 3.926602), R. D. Blevins, *Formulas for Natural Frequency and Mode
Shape*, 1979, table 8-1: a beam continuous over two equal spans vibrates in its antisymmetric
mode as one pinned span and in its symmetric mode as a span clamped at the pier; Clapeyron's
three-moment equation (S. P. Timoshenko and D. H. Young, *Theory of Structures*, 1965, 10.3)
for the reactions of a two-span beam: a force P at a from the start of span 1 gives the pier
moment M_B = -P a (L1^2 - a^2) / (2 L1 (L1 + L2)); a uniform load q on two equal spans the
reactions 3/8, 10/8 and 3/8 q L. EN 1991-2 Table 6.2, case 5.2: L_Phi = k L_m.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from railbridge.bridge import BeamModel, beam_modes, load_bridge
from railbridge.bridge.modal_passage import solve_modal_passage
from railbridge.bridge.passage import solve_passage
from railbridge.bridge.sections import Readings
from railbridge.codes.en1991 import en1991_determinant_length
from railbridge.errors import ParameterError
from railbridge.loads.moving_loads import MovingLoads
from railbridge.verification.oracles.continuous_beam import three_moment_reactions

CLAMPED_PINNED = 3.926602312
"""lambda L of the first mode of a clamped-pinned beam (Blevins, table 8-1) [-]."""

FREQUENCY_TOLERANCE = 0.005
"""Relative tolerance of the frequencies [-] (measured below 1e-5 with 0.5 m elements)."""

STATIC_TOLERANCE = 1e-9
"""Relative tolerance of the static reactions [-]: the Hermite element is exact for end loads
and its consistent loads, so only round-off remains."""

QUASI_STATIC_TOLERANCE = 0.005
"""A slow crossing's pier reaction against the three-moment influence line, relative to the
peak reaction [-] (the dynamic part at V / V_cr = 0.001)."""


def deck(spans, elements=72):
    bridge = load_bridge("box-girder-36m")
    geometry = dataclasses.replace(
        bridge.geometry,
        span_length=float(sum(spans)),
        spans=tuple(spans),
        number_of_elements=elements,
    )
    return dataclasses.replace(bridge, geometry=geometry)


def bending_frequency(bridge, length, root):
    section = bridge.section
    stiffness = bridge.material.elastic_modulus * section.vertical_bending_inertia
    return (root / length) ** 2 * math.sqrt(stiffness / section.mass_per_length) / (2 * math.pi)


def test_two_equal_spans_vibrate_as_a_pinned_and_a_clamped_pinned_span():
    bridge = deck((18.0, 18.0))
    model = BeamModel.from_bridge(bridge)
    vertical = beam_modes(model, 12).family("vertical bending")
    assert vertical[0] == pytest.approx(
        bending_frequency(bridge, 18.0, math.pi), rel=FREQUENCY_TOLERANCE
    )
    assert vertical[1] == pytest.approx(
        bending_frequency(bridge, 18.0, CLAMPED_PINNED), rel=FREQUENCY_TOLERANCE
    )


def test_every_support_is_a_node_and_holds_its_dofs():
    bridge = deck((16.0, 20.0, 12.0), elements=96)
    model = BeamModel.from_bridge(bridge)
    assert bridge.geometry.elements_per_span == (32, 40, 24)
    for x in (0.0, 16.0, 36.0, 48.0):
        assert np.min(np.abs(model.node_positions - x)) < 1e-12
    assert "pier 1 uz" in model.constrained_names and "pier 2 uz" in model.constrained_names
    assert "pier 3 uz" not in model.constrained_names
    assert model.constrained_names[0] == "start ux" and model.constrained_names[-1] == "end rx"


@pytest.mark.parametrize("a", [4.0, 8.0, 13.5])
def test_static_reactions_follow_the_three_moment_equation(a):
    first, second, force = 16.0, 20.0, 500e3
    model = BeamModel.from_bridge(deck((first, second)))
    node = int(np.argmin(np.abs(model.node_positions - a))) + 1
    loads = np.zeros(model.number_of_dofs)
    loads[model.dof(node, "uz")] = -force
    reactions = model.reactions(model.static_solution(loads), loads)
    expected = three_moment_reactions(force, a, first, second)
    for name, value in zip(("start uz", "pier 1 uz", "end uz"), expected, strict=True):
        assert reactions[name] == pytest.approx(value, rel=STATIC_TOLERANCE, abs=1e-6), name


def test_self_weight_reactions_of_two_equal_spans(gravity):
    bridge = deck((18.0, 18.0))
    model = BeamModel.from_bridge(bridge)
    weight = model.self_weight_vector(gravity)
    reactions = model.reactions(model.static_solution(weight), weight)
    q, length = bridge.section.mass_per_length * gravity, 18.0
    assert reactions["start uz"] == pytest.approx(3 / 8 * q * length, rel=STATIC_TOLERANCE)
    assert reactions["pier 1 uz"] == pytest.approx(10 / 8 * q * length, rel=STATIC_TOLERANCE)
    assert reactions["end uz"] == pytest.approx(3 / 8 * q * length, rel=STATIC_TOLERANCE)


@pytest.mark.parametrize("bridge_model", ["fe", "modal"])
def test_a_slow_crossing_gives_the_pier_reactions_influence_line(bridge_model):
    first, second, force, speed = 16.0, 20.0, 500e3, 0.25
    model = BeamModel.from_bridge(deck((first, second)))
    step = 0.02
    time = np.arange(0.0, (first + second) / speed + 1e-9, step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [force])
    if bridge_model == "fe":
        response = solve_passage(model, moving, step)
    else:
        response = solve_modal_passage(model, moving, step)
    values = response.read(Readings.reactions(model, ["start uz", "pier 1 uz", "end uz"]))
    x = speed * time
    on_first = (x > 0.0) & (x < first)
    expected = np.array([three_moment_reactions(force, a, first, second) for a in x[on_first]])
    # the same force on span 2: the mirror image (a measured from the end over span 2)
    on_second = (x > first) & (x < first + second)
    mirrored = np.array(
        [three_moment_reactions(force, first + second - a, second, first) for a in x[on_second]]
    )[:, ::-1]
    for columns, rows, reference in (
        (slice(None), on_first, expected),
        (slice(None), on_second, mirrored),
    ):
        difference = np.max(np.abs(values[rows][:, columns] - reference))
        assert difference < QUASI_STATIC_TOLERANCE * force


def test_determinant_length_of_continuous_beams():
    assert en1991_determinant_length([36.0]) == 36.0
    assert en1991_determinant_length([18.0, 18.0]) == pytest.approx(1.2 * 18.0)
    assert en1991_determinant_length([10.0, 30.0]) == 30.0  # at least the longest span
    assert en1991_determinant_length([20.0] * 3) == pytest.approx(1.3 * 20.0)
    assert en1991_determinant_length([20.0] * 6) == pytest.approx(1.5 * 20.0)


def test_bad_spans_are_refused():
    bridge = load_bridge("box-girder-36m")
    with pytest.raises(ParameterError, match=r"spans must add up to span_length = 36 m"):
        dataclasses.replace(bridge.geometry, spans=(18.0, 17.0))
    with pytest.raises(ParameterError, match=r"each span needs at least 2"):
        dataclasses.replace(bridge.geometry, spans=(34.0, 2.0), number_of_elements=4)
    with pytest.raises(ParameterError, match="Supports.intermediate degree of freedom"):
        dataclasses.replace(bridge.supports, intermediate=("uz", "wz"))


def test_the_check_reads_every_span_and_uses_the_continuous_determinant_length():
    from railbridge.codes.dynamic_check import check_bridge
    from railbridge.loads.axle_trains import AxleTrain

    bridge = load_bridge("box-girder-2x18m")
    force = 200e3
    one = AxleTrain("one axle", np.array([0.0]), np.array([force]))
    check = check_bridge(bridge, 300 / 3.6, speed_step=20 / 3.6, trains=[one], damping_ratio="file")
    assert check.phi2 == pytest.approx(1.44 / (math.sqrt(1.2 * 18.0) - 0.2) + 0.82)
    assert check.required[0]
    sweep = check.sweeps[0]
    assert sweep.span_displacements.shape == (sweep.speeds.size, 2)
    # each span's largest static deflection at its middle: the FE beam's static solution under
    # the force at every node (the influence line's peak), not the check's modal flexibility
    model = BeamModel.from_bridge(bridge)
    peaks = np.zeros(2)
    for node in range(2, model.number_of_nodes):
        loads = np.zeros(model.number_of_dofs)
        loads[model.dof(node, "uz")] = -force
        solution = model.static_solution(loads)
        for span, x in enumerate((9.0, 27.0)):
            middle = int(np.argmin(np.abs(model.node_positions - x))) + 1
            peaks[span] = max(peaks[span], -solution[model.dof(middle, "uz")])
    np.testing.assert_allclose(sweep.span_static, peaks, rtol=1e-3)
    assert sweep.phi_dynamic == pytest.approx(
        np.max(np.max(sweep.span_displacements, axis=0) / sweep.span_static) - 1.0
    )
