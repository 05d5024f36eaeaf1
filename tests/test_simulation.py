"""Exudyn's Newmark as railbridge drives it, against Newmark's recurrence written out in numpy.

A two-degree-of-freedom system under a load with a short pulse, stepped on a variable grid (coarse,
fine over the pulse, coarse again, with the odd steps between): the displacements Exudyn returns
through :func:`railbridge.simulation.solve_newmark` and :func:`read_sensor` must be those of the
average-acceleration recurrence, step by step. The recurrence is the textbook one (Newmark 1959),
independent of Exudyn. Also: the input schedule sets a value only where it changes.
"""

from __future__ import annotations

import numpy as np
import pytest
from exudyn.itemInterface import NodeGenericODE2, ObjectGenericODE2

from railbridge.simulation import (
    add_node_sensor,
    input_schedule,
    new_system,
    newmark_rates,
    newmark_settings,
    read_sensor,
    solve_newmark,
    step_segments,
)

MASS = np.diag([2.0, 1.0])
STIFFNESS = np.array([[300.0, -100.0], [-100.0, 100.0]])
DAMPING = 0.02 * STIFFNESS
STEP = 1e-3
STEPS = 1000


def load(t: np.ndarray) -> np.ndarray:
    """(n, 2): a harmonic force on the second mass and a 10 ms pulse at 0.3 s [N]."""
    t = np.asarray(t, dtype=float)
    second = 10.0 * np.sin(7.0 * t) + np.where((t >= 0.3) & (t <= 0.31), 50.0, 0.0)
    return np.column_stack([np.zeros_like(t), second])


def recurrence(times: np.ndarray) -> np.ndarray:
    """Average-acceleration Newmark from rest, step by step over ``times`` [m]."""
    u, v = np.zeros(2), np.zeros(2)
    forces = load(times)
    a = np.linalg.solve(MASS, forces[0] - STIFFNESS @ u)
    out = [u.copy()]
    for n in range(1, times.size):
        h = times[n] - times[n - 1]
        effective = STIFFNESS + 2.0 / h * DAMPING + 4.0 / h**2 * MASS
        right = forces[n] + MASS @ (4.0 / h**2 * u + 4.0 / h * v + a) + DAMPING @ (2.0 / h * u + v)
        new = np.linalg.solve(effective, right)
        v_new = 2.0 / h * (new - u) - v
        a = 4.0 / h**2 * (new - u) - 4.0 / h * v - a
        u, v = new, v_new
        out.append(u.copy())
    return np.array(out)


def generic_system(mass, stiffness, damping=None, *, initial=None, initial_rates=None):
    """A new Exudyn system with one ``NodeGenericODE2`` and its ``ObjectGenericODE2``;
    returns (system, node, body)."""
    count = len(mass)
    system = new_system()
    node = system.mbs.AddNode(
        NodeGenericODE2(
            numberOfODE2Coordinates=count,
            referenceCoordinates=[0.0] * count,
            initialCoordinates=list(initial or [0.0] * count),
            initialCoordinates_t=list(initial_rates or [0.0] * count),
        )
    )
    matrices = {"massMatrix": mass, "stiffnessMatrix": stiffness}
    if damping is not None:
        matrices["dampingMatrix"] = damping
    body = system.mbs.AddObject(
        ObjectGenericODE2(nodeNumbers=[node], forceVector=[0.0] * count, **matrices)
    )
    return system, node, body


def exudyn_run(grid: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    system, node, body = generic_system(MASS, STIFFNESS, DAMPING)
    mbs = system.mbs
    sensor = add_node_sensor(mbs, node, "displacement")
    forces = load(np.arange(STEPS + 1) * STEP)
    solve_newmark(
        mbs,
        newmark_settings(STEP, STEPS, sparse=False),
        time_step=STEP,
        number_of_steps=STEPS,
        inputs=[(body, "forceVector", forces.tolist())],
        what="two masses",
        grid=grid,
    )
    return read_sensor(
        mbs, sensor, time_step=STEP, number_of_steps=STEPS, what="two masses", grid=grid
    )


def test_variable_grid_follows_newmarks_recurrence():
    coarse = np.arange(0, 291, 10)
    fine = np.arange(291, 322)
    grid = np.unique(np.concatenate([coarse, fine, np.arange(322, 1000, 10), [1000]]))
    assert len(step_segments(grid)) > 3  # coarse, odd, fine, odd, coarse
    steps, displacement = exudyn_run(grid)
    np.testing.assert_array_equal(steps, grid)
    expected = recurrence(grid * STEP)
    assert np.abs(displacement - expected).max() < 1e-9 * np.abs(expected).max()


def test_every_step_grid_equals_the_plain_run():
    steps, plain = exudyn_run(None)
    expected = recurrence(steps * STEP)
    assert np.abs(plain - expected).max() < 1e-9 * np.abs(expected).max()
    _, driven = exudyn_run(np.arange(STEPS + 1))
    np.testing.assert_allclose(driven, plain, rtol=0, atol=1e-12 * np.abs(plain).max())


def test_inputs_are_set_only_where_they_change():
    grid = np.arange(11)
    constant = np.zeros(11)
    pulse = np.zeros(11)
    pulse[4:6] = 1.0
    ramp = np.linspace(0.0, 1.0, 11)
    dense, sparse = input_schedule(
        [(1, "offset", constant), (2, "offset", pulse), (3, "offset", ramp)], grid
    )
    assert [item for item, _, _ in dense] == [3]
    assert sparse == {4: [(2, "offset", 1.0)], 6: [(2, "offset", 0.0)]}


def test_vector_inputs_are_set_only_where_a_row_changes():
    """A (steps, 3) offset (a spring's, with prescribed wheels) is set as its row where the row
    changes, on the visited steps only; one changing at most steps is set before every step."""
    grid = np.array([0, 2, 4, 5, 6, 8, 10])
    notch = np.zeros((11, 3))
    notch[5] = [0.0, 0.0, -1.0]
    notch[6] = [0.0, 0.0, -0.5]
    moving = np.column_stack([np.zeros(11), np.zeros(11), np.arange(11.0)])
    dense, sparse = input_schedule([(7, "offset", notch), (8, "offset", moving)], grid)
    assert [item for item, _, _ in dense] == [8]
    assert dense[0][2][3] == [0.0, 0.0, 3.0]
    assert sparse == {
        5: [(7, "offset", [0.0, 0.0, -1.0])],
        6: [(7, "offset", [0.0, 0.0, -0.5])],
        8: [(7, "offset", [0.0, 0.0, 0.0])],
    }


def test_rates_from_displacements_equal_exudyns():
    """Newmark's relations applied to Exudyn's displacements give Exudyn's own velocities and
    accelerations (what lets the FE passage store its displacements only)."""
    system, node, body = generic_system(
        MASS, STIFFNESS, DAMPING, initial=[0.01, 0.0], initial_rates=[0.0, 0.3]
    )
    mbs = system.mbs
    outputs = ("displacement", "velocity", "acceleration")
    sensors = {output: add_node_sensor(mbs, node, output) for output in outputs}
    solve_newmark(
        mbs,
        newmark_settings(STEP, STEPS, sparse=False),
        time_step=STEP,
        number_of_steps=STEPS,
        inputs=[(body, "forceVector", load(np.arange(STEPS + 1) * STEP).tolist())],
        what="two masses",
    )
    u, v, a = (
        read_sensor(mbs, sensors[o], time_step=STEP, number_of_steps=STEPS, what="x")[1]
        for o in outputs
    )
    velocity, acceleration = newmark_rates(u, STEP, v[0], a[0])
    assert np.abs(velocity - v).max() < 1e-10 * np.abs(v).max()
    # 4 / h^2 times the displacements' round-off, summed over the run
    assert np.abs(acceleration - a).max() < 1e-7 * np.abs(a).max()


def test_a_singular_system_fails_with_our_message_and_no_banner(capfd):
    from railbridge.errors import SimulationError

    # no mass, no stiffness: Newmark's matrix is zero
    system, _, body = generic_system([[0.0]], [[0.0]])
    mbs = system.mbs
    mbs.SetObjectParameter(body, "forceVector", [1.0])
    with pytest.raises(SimulationError, match=r"a free mass failed: .*singular"):
        solve_newmark(
            mbs,
            newmark_settings(STEP, 10, sparse=False),
            time_step=STEP,
            number_of_steps=10,
            what="a free mass",
        )
    printed = capfd.readouterr()
    assert "SOLVER FAILED" not in printed.out + printed.err
