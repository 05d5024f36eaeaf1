"""The bridge passage against closed forms: Frýba's moving force and static influence lines.

Sources: L. Frýba, *Vibration of Solids and Structures under Moving Loads*, 3rd ed., Thomas
Telford, 1999, chapter 1 (a constant force crossing a simply supported beam, modal series);
S. P. Timoshenko and J. M. Gere, *Mechanics of Materials*, 1972, appendix G (static influence
lines of a simply supported beam); statics of a shaft with its twist held at both ends (a
torque T at x is shared as T (L - x) / L at the start and T x / L at the end).

The deck is the paper's 36 m box girder as 72 Euler-Bernoulli elements (the ``model`` fixture).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from railbridge.bridge import bridge_rayleigh, rayleigh_damping_ratio
from railbridge.bridge.passage import solve_passage
from railbridge.bridge.sections import Readings, displacement_at, read, section_forces
from railbridge.closed_form import (
    bending_frequency,
    midspan_deflection_point_load,
    moving_force_deflection,
    moving_force_static_deflection,
)
from railbridge.errors import ParameterError
from railbridge.loads.moving_loads import MovingLoads, axis_loads, nodal_loads
from railbridge.results import envelopes, maxima

FORCE = 597.1e3
"""The paper's car weight as one force [N]."""

ECCENTRICITY = 2.4
"""The paper's track axis, left of the deck axis [m]."""

DYNAMIC_TIME_STEP = 1e-3
"""Step of the Frýba comparisons [s]: about 90 steps per period of the first mode (3.32 Hz)."""

FREE_VIBRATION = 0.5
"""Time compared after the force has left the span [s]."""

NUMBER_OF_MODES = 40
"""Terms of Frýba's series: converged far below the tolerances (terms fall as j^-4)."""

FRYBA_TOLERANCE = 0.01
"""Largest mid-span deflection error over the history, relative to the peak [-] (1 %: the
accuracy required of the FE passage against Frýba's series, room for the discretisation in space
and time; measured at most 0.11 %: 72 elements and a 1 ms step)."""

QUASI_STATIC_SPEED = 0.25
"""Speed of the slow crossing [m/s]: V / V_cr = 0.001, so the dynamic part is about 0.1 %."""

QUASI_STATIC_TIME_STEP = 0.02
"""Step of the slow crossing [s]: 7 200 steps; the first mode is not excited."""

STATIC_TOLERANCE = 0.005
"""Influence-line tolerance relative to the largest value of the line [-] (0.5 %: the accuracy
required of the static influence lines, room for the dynamic part of a crossing that is slow but
not static; measured at most 0.1 %, the dynamic part at V / V_cr = 0.001)."""

REST_ACCELERATION_TOLERANCE = 1e-4
"""Largest acceleration of the deck at rest under its weight [m/s^2, rad/s^2]: round-off of the
static start (measured 2e-6), far below the 0.57 m/s^2 of the paper's passages."""

REACTION_ROUND_OFF = 1e-9
"""Relative tolerance of reactions against statics at rest [-] (round-off of the solve)."""

NODE_SCHEME_BOUND = 0.05
"""Loose bound on the node scheme's deflection error relative to the peak [-] (measured 1.0 % at
20 m/s, undamped: the load jumps from node to node every 25 ms)."""

ORDER_RANGE = (1.7, 2.3)
"""Accepted observed convergence order in the time step (Newmark average acceleration: 2)."""

UNIT_TOLERANCE = 1e-9
"""Relative tolerance of the nodal-load balances (round-off) [-]."""


def _bending_stiffness(bridge) -> float:
    return bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia


def _crossing(model, bridge, speed, time_step, *, damped, scheme="consistent"):
    """Mid-span deflection of the FE deck and of Frýba's series for one force, no weight."""
    span_length = bridge.geometry.span_length
    time = np.arange(0.0, span_length / speed + FREE_VIBRATION + time_step / 2, time_step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [FORCE])
    damping = bridge_rayleigh(bridge) if damped else None
    response = solve_passage(model, moving, time_step, damping=damping, scheme=scheme)
    midspan = model.number_of_nodes // 2 + 1
    deflection = response.history(midspan, "uz")
    stiffness = _bending_stiffness(bridge)
    mass = bridge.section.mass_per_length
    if damped:
        modes = np.arange(1, NUMBER_OF_MODES + 1)
        frequencies = bending_frequency(1, span_length, stiffness, mass) * modes**2
        ratio = rayleigh_damping_ratio(*damping, frequencies)
    else:
        ratio = 0.0
    reference = moving_force_deflection(
        span_length / 2, time, -FORCE, speed, span_length, stiffness, mass, ratio, NUMBER_OF_MODES
    )
    return deflection, reference


def _relative_error(deflection, reference) -> float:
    return float(np.max(np.abs(deflection - reference)) / np.max(np.abs(reference)))


@pytest.mark.parametrize("damped", [False, True], ids=["undamped", "damped"])
@pytest.mark.parametrize("speed", [20.0, 80.0, 130.0])
def test_midspan_deflection_matches_fryba(model, bridge, speed, damped):
    deflection, reference = _crossing(model, bridge, speed, DYNAMIC_TIME_STEP, damped=damped)
    np.testing.assert_allclose(
        deflection, reference, rtol=0, atol=FRYBA_TOLERANCE * np.max(np.abs(reference))
    )


def test_resonance_region_amplifies_more_than_one_and_a_half(model, bridge):
    speed = 130.0  # V / V_cr = 0.54 with V_cr = 2 f1 L = 239 m/s
    deflection, _ = _crossing(model, bridge, speed, DYNAMIC_TIME_STEP, damped=False)
    static = midspan_deflection_point_load(
        -FORCE, bridge.geometry.span_length, _bending_stiffness(bridge)
    )
    assert np.min(deflection) / static > 1.5


def test_time_step_convergence_order_is_two(model, bridge):
    speed = 80.0
    errors = [
        _relative_error(*_crossing(model, bridge, speed, step, damped=True))
        for step in (2e-3, 1e-3)
    ]
    order = math.log2(errors[0] / errors[1])
    assert ORDER_RANGE[0] < order < ORDER_RANGE[1], f"observed order {order:.2f}"


def test_node_scheme_is_farther_from_fryba_than_consistent(model, bridge):
    speed = 20.0
    consistent = _relative_error(
        *_crossing(model, bridge, speed, DYNAMIC_TIME_STEP, damped=False, scheme="consistent")
    )
    node = _relative_error(
        *_crossing(model, bridge, speed, DYNAMIC_TIME_STEP, damped=False, scheme="node")
    )
    assert node < NODE_SCHEME_BOUND
    assert consistent < node


@pytest.fixture(scope="module")
def slow_crossing(model, bridge, gravity):
    """An eccentric force crossing at walking pace, with the self weight and damping."""
    span_length = bridge.geometry.span_length
    time = np.arange(
        0.0, span_length / QUASI_STATIC_SPEED + QUASI_STATIC_TIME_STEP / 2, QUASI_STATIC_TIME_STEP
    )
    moving = MovingLoads.constant_forces(
        time, QUASI_STATIC_SPEED, [0.0], [FORCE], eccentricity=ECCENTRICITY
    )
    damping = bridge_rayleigh(bridge)
    response = solve_passage(
        model, moving, QUASI_STATIC_TIME_STEP, damping=damping, gravity=gravity
    )
    weight = model.static_solution(model.self_weight_vector(gravity))
    return moving, response, weight, damping


def test_slow_crossing_midspan_deflection_is_the_influence_line(slow_crossing, model, bridge):
    moving, response, weight, _ = slow_crossing
    span_length = bridge.geometry.span_length
    deflection = displacement_at(model, response.displacement - weight, span_length / 2)[:, 0]
    reference = moving_force_static_deflection(
        span_length / 2, moving.position[:, 0], -FORCE, span_length, _bending_stiffness(bridge)
    )
    np.testing.assert_allclose(
        deflection, reference, rtol=0, atol=STATIC_TOLERANCE * np.max(np.abs(reference))
    )


def test_slow_crossing_midspan_moment(slow_crossing, model, bridge, gravity):
    moving, response, weight, damping = slow_crossing
    span_length = bridge.geometry.span_length
    sections = [span_length / 4, span_length / 2]
    forces = section_forces(
        model,
        response.displacement,
        sections,
        velocity=response.velocity,
        acceleration=response.acceleration,
        damping=damping,
        gravity=gravity,
        moving_loads=moving,
    )
    dead = section_forces(model, weight, sections, gravity=gravity)
    position = moving.position[:, 0]
    # sagging is negative: -P x / 2 for x <= L/2, -P (L - x) / 2 beyond
    reference = -FORCE * np.minimum(position, span_length - position) / 2
    np.testing.assert_allclose(
        forces["My"][:, 1] - dead["My"][0, 1],
        reference,
        rtol=0,
        atol=STATIC_TOLERANCE * FORCE * span_length / 4,
    )
    # torsion at quarter span: the torque -P e at x is held T (L - x)/L at the start and T x/L at
    # the end; on the section's +x face, -P e (L - x)/L with the load beyond it, +P e x/L before
    quarter = span_length / 4
    torque = FORCE * ECCENTRICITY
    reference_torsion = np.where(
        position >= quarter,
        -torque * (span_length - position) / span_length,
        torque * position / span_length,
    )
    away = np.abs(position - quarter) > model.node_positions[1] / 2  # the jump under the load
    np.testing.assert_allclose(
        forces["T"][away, 0], reference_torsion[away], rtol=0, atol=STATIC_TOLERANCE * torque
    )
    assert maxima(response.time, forces["T"][:, 0], "minimum").value < 0


def test_slow_crossing_moment_under_the_load(slow_crossing, model, bridge, gravity):
    moving, response, weight, _ = slow_crossing
    span_length = bridge.geometry.span_length
    nodes = np.arange(3, model.number_of_nodes - 1, 6)
    sections = model.node_positions[nodes - 1]
    rows = np.array([np.argmin(np.abs(moving.position[:, 0] - x)) for x in sections])
    forces = section_forces(model, response.displacement[rows], sections, gravity=gravity)
    dead = section_forces(model, weight, sections, gravity=gravity)
    position = moving.position[rows, 0]
    reference = -FORCE * position * (span_length - position) / span_length
    np.testing.assert_allclose(
        np.diag(forces["My"]) - dead["My"][0],
        reference,
        rtol=0,
        atol=STATIC_TOLERANCE * FORCE * span_length / 4,
    )


def test_slow_crossing_reactions_balance_load_and_weight(slow_crossing, bridge, gravity):
    moving, response, _, _ = slow_crossing
    span_length = bridge.geometry.span_length
    position = moving.position[:, 0]
    dead = bridge.section.mass_per_length * gravity * span_length / 2
    reactions = response.reactions
    tolerance = STATIC_TOLERANCE * FORCE
    np.testing.assert_allclose(
        reactions["start uz"],
        dead + FORCE * (span_length - position) / span_length,
        rtol=0,
        atol=tolerance,
    )
    np.testing.assert_allclose(
        reactions["end uz"], dead + FORCE * position / span_length, rtol=0, atol=tolerance
    )
    torque = FORCE * ECCENTRICITY
    np.testing.assert_allclose(
        reactions["start rx"],
        torque * (span_length - position) / span_length,
        rtol=0,
        atol=STATIC_TOLERANCE * torque,
    )
    np.testing.assert_allclose(
        reactions["end rx"], torque * position / span_length, rtol=0, atol=STATIC_TOLERANCE * torque
    )
    np.testing.assert_allclose(
        reactions["start uz"] + reactions["end uz"], 2 * dead + FORCE, rtol=STATIC_TOLERANCE
    )


def test_self_weight_alone_keeps_the_deck_at_rest(model, bridge, gravity):
    steps, time_step = 500, 2e-3
    loads = np.zeros((steps + 1, model.number_of_dofs))
    response = solve_passage(
        model, loads, time_step, damping=bridge_rayleigh(bridge), gravity=gravity, output_every=5
    )
    assert response.time.shape == (steps // 5 + 1,)
    np.testing.assert_allclose(response.time, time_step * np.arange(0, steps + 1, 5), atol=1e-12)
    assert np.max(np.abs(response.acceleration)) < REST_ACCELERATION_TOLERANCE
    # the bearings push the deck up by half its weight each (pins the sign of the dynamic
    # constraint force)
    dead = bridge.section.mass_per_length * gravity * bridge.geometry.span_length / 2
    for name in ("start uz", "end uz"):
        np.testing.assert_allclose(response.reactions[name], dead, rtol=REACTION_ROUND_OFF)
    static = model.static_solution(model.self_weight_vector(gravity))
    np.testing.assert_allclose(
        response.displacement[-1], static, rtol=0, atol=REACTION_ROUND_OFF * np.max(np.abs(static))
    )


def test_solve_passage_rejects_bad_arguments(model):
    loads = np.zeros((3, model.number_of_dofs))
    with pytest.raises(ParameterError, match="time_step must be > 0"):
        solve_passage(model, loads, -1.0)
    with pytest.raises(ParameterError, match="loads must have shape"):
        solve_passage(model, loads[:, :5], 1e-3)
    with pytest.raises(ParameterError, match="output_every must be >= 1"):
        solve_passage(model, loads, 1e-3, output_every=0)
    moving = MovingLoads.constant_forces([0.0, 0.01], 10.0, [0.0], [1.0])
    with pytest.raises(ParameterError, match="uniform grid of step"):
        solve_passage(model, moving, 1e-3)


# --- nodal loads --------------------------------------------------------------------------


def _one_load(position, loads, eccentricity=0.0, height=0.0):
    return MovingLoads(
        time=np.arange(len(position), dtype=float),
        position=np.asarray(position, dtype=float)[:, np.newaxis],
        eccentricity=np.array([eccentricity]),
        height=np.array([height]),
        loads=np.broadcast_to(np.asarray(loads, dtype=float), (len(position), 1, 5)),
    )


@pytest.mark.parametrize("scheme", ["consistent", "node"])
def test_nodal_loads_keep_the_resultant(model, scheme):
    span_length = float(model.node_positions[-1])
    position = np.array([0.0, 0.13, 7.77, 18.0, 18.25, 30.4, span_length])
    loads = np.array([-2.0e5, 3.0e4, 1.5e4, -7.0e4, 2.5e4])  # Fz, Fy, Mx, My, Mz
    eccentricity, height = 2.4, 1.1
    moving = _one_load(position, loads, eccentricity, height)
    nodal = nodal_loads(model, moving, scheme)
    x = model.node_positions
    fy, fz = nodal[:, 1::6], nodal[:, 2::6]
    mx, my, mz = nodal[:, 3::6], nodal[:, 4::6], nodal[:, 5::6]
    scale = np.max(np.abs(loads)) * span_length
    np.testing.assert_allclose(fz.sum(axis=1), loads[0], rtol=UNIT_TOLERANCE)
    np.testing.assert_allclose(fy.sum(axis=1), loads[1], rtol=UNIT_TOLERANCE)
    torsion = loads[2] + eccentricity * loads[0] - height * loads[1]
    np.testing.assert_allclose(mx.sum(axis=1), torsion, rtol=UNIT_TOLERANCE)
    if scheme == "consistent":
        # moments about the origin (r x F with r = (x, 0, 0)): My = -x Fz, Mz = x Fy
        np.testing.assert_allclose(
            (-x * fz + my).sum(axis=1),
            -position * loads[0] + loads[3],
            rtol=0,
            atol=UNIT_TOLERANCE * scale,
        )
        np.testing.assert_allclose(
            (x * fy + mz).sum(axis=1),
            position * loads[1] + loads[4],
            rtol=0,
            atol=UNIT_TOLERANCE * scale,
        )


def test_nodal_loads_are_zero_off_the_span(model):
    span_length = float(model.node_positions[-1])
    moving = _one_load([-0.01, -5.0, span_length + 0.01], [-1e5, 1e4, 1e3, 1e3, 1e3], 2.4, 1.0)
    for scheme in ("consistent", "node"):
        assert not np.any(nodal_loads(model, moving, scheme))


def test_node_scheme_takes_the_nearest_node(model):
    element_length = float(model.node_positions[1])
    moving = _one_load(
        [3.0 + 0.4 * element_length, 3.0 + 0.5 * element_length, 3.0 + 0.6 * element_length],
        [-1e5, 0, 0, 0, 0],
    )
    nodal = nodal_loads(model, moving, "node")
    node = round(3.0 / element_length) + 1
    expected = [node, node + 1, node + 1]  # a tie goes to the node ahead
    for row, number in enumerate(expected):
        assert nodal[row, model.dof(number, "uz")] == pytest.approx(-1e5)


def test_torsion_transfer_sign(model):
    # a downward force on the left of the axis twists the deck negatively about x: r x F with
    # r = (0, e, h), F = (0, Fy, Fz) gives M_x = e Fz - h Fy
    moving = _one_load([10.0], [-1.0e5, 2.0e4, 3.0e3, 0, 0], eccentricity=2.0, height=0.5)
    assert axis_loads(moving)[0, 0, 3] == pytest.approx(3.0e3 + 2.0 * -1.0e5 - 0.5 * 2.0e4)


def test_moving_loads_rejects_bad_shapes():
    with pytest.raises(ParameterError, match=r"MovingLoads.loads must have shape \(2, 1, 5\)"):
        MovingLoads(
            time=[0.0, 1.0],
            position=[[0.0], [1.0]],
            eccentricity=[0.0],
            height=[0.0],
            loads=np.zeros((2, 1, 4)),
        )
    with pytest.raises(ParameterError, match="MovingLoads.eccentricity must have shape"):
        MovingLoads(
            time=[0.0, 1.0],
            position=[[0.0], [1.0]],
            eccentricity=[0.0, 1.0],
            height=[0.0],
            loads=np.zeros((2, 1, 5)),
        )
    with pytest.raises(ParameterError, match="axle_offsets must be >= 0"):
        MovingLoads.constant_forces([0.0, 1.0], 10.0, [-1.0], [1e5])


def test_output_times_include_start_and_last_step(model):
    steps, time_step, every = 100, 1e-3, 7
    loads = np.zeros((steps + 1, model.number_of_dofs))
    response = solve_passage(model, loads, time_step, output_every=every, start_time=-0.05)
    expected = -0.05 + time_step * np.append(np.arange(0, steps + 1, every), steps)
    np.testing.assert_allclose(response.time, expected, rtol=0, atol=1e-12)
    assert response.displacement.shape == (expected.size, model.number_of_dofs)


def test_self_weight_section_forces_sign(model, bridge, gravity):
    # Timoshenko and Gere, appendix G, case 1: M = q x (L - x) / 2, shown negative (sagging)
    span_length = bridge.geometry.span_length
    load = bridge.section.mass_per_length * gravity
    weight = model.static_solution(model.self_weight_vector(gravity))
    sections = np.array([0.0, span_length / 4, span_length / 2, span_length])
    forces = section_forces(model, weight, sections, gravity=gravity)
    np.testing.assert_allclose(
        forces["My"][0],
        -load * sections * (span_length - sections) / 2,
        rtol=0,
        atol=UNIT_TOLERANCE * load * span_length**2,
    )
    # shear on the +x face: -R at the start (the left part is pushed up by its bearing)
    np.testing.assert_allclose(
        forces["Vz"][0],
        -load * (span_length / 2 - sections),
        rtol=0,
        atol=UNIT_TOLERANCE * load * span_length,
    )


def test_maxima_and_envelopes():
    time = np.array([0.0, 1.0, 2.0, 3.0])
    history = np.array([[1.0, 0.5], [-3.0, 2.0], [2.0, -1.0], [0.0, 1.5]])
    extreme = maxima(time, history)
    np.testing.assert_array_equal(extreme.value, [-3.0, 2.0])
    np.testing.assert_array_equal(extreme.time, [1.0, 1.0])
    envelope = envelopes(history)
    np.testing.assert_array_equal(envelope.maximum, [2.0, 2.0])
    np.testing.assert_array_equal(envelope.minimum, [-3.0, -1.0])
    with pytest.raises(ParameterError, match="kind must be"):
        maxima(time, history, "largest")


def test_rates_derived_from_the_displacements_are_exudyns(model, bridge, gravity):
    # every step stored: the velocities and accelerations follow from Newmark's relations on the
    # displacements; every second step stored: Exudyn stores all three. The two must agree at
    # the common steps, as must every reading taken through either route (the section forces
    # and reactions, whose damping and inertia terms are then derived per reading)
    moving = MovingLoads.constant_forces(
        np.arange(0.0, 0.6 + 1e-9, 2e-3),
        60.0,
        [0.0, 2.5],
        [FORCE, FORCE],
        eccentricity=ECCENTRICITY,
    )
    common = {"damping": bridge_rayleigh(bridge), "gravity": gravity}
    every = solve_passage(model, moving, 2e-3, **common)
    second = solve_passage(model, moving, 2e-3, output_every=2, **common)
    for name in ("displacement", "velocity", "acceleration"):
        derived, stored = getattr(every, name)[::2], getattr(second, name)
        scale = np.max(np.abs(stored))
        np.testing.assert_allclose(derived, stored, rtol=0, atol=1e-7 * scale, err_msg=name)
    for name, values in every.reactions.items():
        np.testing.assert_allclose(
            values[::2], second.reactions[name], rtol=0, atol=1e-7 * np.max(np.abs(values))
        )
    sections = np.array([0.0, 9.0, 18.0, 36.0])
    readings = Readings.join(
        [Readings.sections(model, sections), Readings.accelerations(model, sections)]
    )
    through_fields = every.read(readings)
    full = read(
        readings,
        every.displacement,
        velocity=every.velocity,
        acceleration=every.acceleration,
        damping=every.damping,
        gravity=every.gravity,
        element_loads=every.element_loads,
    )
    # peak-normalised: the section forces against the largest of them, the accelerations
    # against theirs
    count = 6 * sections.size
    scale = np.empty(full.shape[1])
    scale[:count] = np.max(np.abs(full[:, :count]))
    scale[count:] = np.max(np.abs(full[:, count:]))
    assert np.max(np.abs(through_fields - full) / scale) < 1e-9


def test_readings_product_on_their_dofs_is_the_dense_product(model):
    """A history's readings are computed on the DOFs each block of them uses (``_product``):
    against the dense product u @ R^T written here, for the envelopes' kind of readings (the
    section forces along the span, both sides), the bearings and the Table 4 kind (a few
    readings spread over the span), on a random displacement history; round-off apart."""
    from railbridge.bridge.sections import _product

    x = np.linspace(0.0, 36.0, 40)
    parts = [
        Readings.sections(model, x, "left"),
        Readings.reactions(model),
        Readings.sections(model, [9.0, 18.0], "right"),
        Readings.displacements(model, [4.5, 18.0, 31.5], "uz"),
    ]
    rng = np.random.default_rng(7)
    u = rng.normal(size=(300, model.number_of_dofs))
    for readings in (*parts, Readings.join(parts)):
        for rows in (readings.stiffness, readings.mass):
            dense = u @ rows.T
            scale = max(np.abs(dense).max(), 1e-300)
            np.testing.assert_allclose(_product(u, rows), dense, rtol=0.0, atol=1e-12 * scale)
    assert np.all(_product(u, np.zeros((3, model.number_of_dofs))) == 0.0)


@pytest.mark.parametrize("scheme", ["consistent", "node"])
def test_each_steps_force_vector_is_the_nodal_loads_on_the_free_dofs(model, scheme):
    """The force vector the FE passage sets at each step (``_FreeRows``, from the loads' sparse
    nodal history mapped to the free DOFs once) against the dense nodal loads
    (:func:`nodal_loads`) plus the base force, taken on the free DOFs: every step, exactly;
    two loads on one element at some steps, one at a bearing node at others."""
    from railbridge.bridge.passage import _ElementLoads, _FreeRows
    from railbridge.loads.moving_loads import ElementLoads

    span_length = float(model.node_positions[-1])
    steps = 9
    position = np.column_stack(
        [np.linspace(-1.0, span_length + 1.0, steps), np.linspace(0.2, span_length, steps)]
    )
    moving = MovingLoads(
        time=np.arange(steps, dtype=float),
        position=position,
        eccentricity=np.array([2.4, -1.2]),
        height=np.array([1.1, 0.0]),
        loads=np.broadcast_to([-2.0e5, 3.0e4, 1.5e4, -7.0e4, 2.5e4], (steps, 2, 5)),
    )
    base = np.random.default_rng(3).normal(size=model.number_of_dofs)
    free = model.free_dofs
    rows = _FreeRows(_ElementLoads(ElementLoads.of(model, moving, scheme)), base, free)
    dense = nodal_loads(model, moving, scheme)
    for step in range(steps):
        np.testing.assert_array_equal(rows[step], (base + dense[step])[free])
