"""The fast rigid-deck run against the direct fine-step run (the reference), and its parts against
closed forms.

The fast run (the default) steps finely only around each notch impact and coarsely elsewhere
(``stepping = "variable"``) and gives Exudyn the rail undulations as symbolic functions of time
(``rail_input = "symbolic"``). The reference is the direct Exudyn run with the notch's fine step
everywhere and the undulations tabulated step by step (``stepping = "fixed"``,
``rail_input = "table"``): what the package did before. Both are Exudyn runs of the same car;
they share the model, not the stepping nor the way the rails reach the solver.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge.scenario import load_scenario
from railbridge.simulation import held_rates
from railbridge.vehicles import RunOptions, run_on_rigid_deck, run_train
from railbridge.vehicles.base import WheelSpec
from railbridge.vehicles.rigid_deck import notch_window_grid, on_fine_grid

CONTACT_FORCE_TOLERANCE = 0.005
"""0.5 %: the fast run stands in for the fine-step one only if the contact forces it hands the
bridge stay this close to the reference's, peak-normalised (the largest dynamic contact force of
the run), notch peaks included."""
CARBODY_ACCELERATION_TOLERANCE = 0.005
"""The carbody's vertical and lateral accelerations (what ride comfort reads) within 0.5 % of the
reference, each normalised by its own peak. (Its yaw acceleration, 0.006 rad/s^2 at peak with
per-wheel sampling, differs by 0.6 % of that peak: 4e-5 rad/s^2.)"""
ROUND_OFF = 1e-9
"""Symbolic and tabulated rails: the same numbers but for round-off, relative to the peak."""
PRESCRIBED_WHEELS_TOLERANCE = 1e-4
"""Prescribed against constrained wheels, relative to the peak: two discretisations of the same
wheel velocity, fifty times inside the fast run's own 0.5 % against the reference."""


def train_runs(name: str, **options):
    """The fast and the reference run of a paper scenario's train (its first distinct run)."""
    scenario = load_scenario(name)
    base = dataclasses.replace(scenario.vehicle_run, **options)
    common = dict(
        speed=scenario.conditions.speed,
        span_length=scenario.bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
    )
    fast = run_train(scenario.train, scenario.irregularities, options=base, **common)
    reference = run_train(
        scenario.train,
        scenario.irregularities,
        options=dataclasses.replace(base, stepping="fixed", rail_input="table"),
        **common,
    )
    return fast.runs[0], reference.runs[0]


def peak_normalised(fast, reference) -> float:
    """Largest contact-force difference over the largest dynamic contact force [-]."""
    dynamic = np.hstack(
        [reference.vertical_force - reference.static_vertical_force, reference.lateral_force]
    )
    difference = np.hstack(
        [
            fast.vertical_force - reference.vertical_force,
            fast.lateral_force - reference.lateral_force,
        ]
    )
    return float(np.abs(difference).max() / np.abs(dynamic).max())


@pytest.mark.parametrize(
    ("name", "options"),
    [
        ("paper-n5", {}),
        ("paper-n11.7", {}),
        ("paper-n5", {"sampling": "wheel"}),
    ],
)
def test_fast_run_matches_the_fine_step_run(name, options):
    fast, reference = train_runs(name, **options)
    assert fast.metadata["stepping"] == "variable"
    assert reference.metadata["stepping"] == "fixed"
    # the point of it: far fewer Exudyn steps
    assert fast.metadata["steps"] < 0.3 * reference.metadata["steps"]
    np.testing.assert_array_equal(fast.time, reference.time)
    assert peak_normalised(fast, reference) < CONTACT_FORCE_TOLERANCE
    # the notch peaks themselves: the largest wheel force, at the same step
    assert np.argmax(fast.vertical_force[:, 0]) == np.argmax(reference.vertical_force[:, 0])
    for i, (body, dof) in enumerate(reference.dofs):
        if body != "carbody" or dof not in ("y", "z"):
            continue
        peak = np.abs(reference.acceleration[:, i]).max()
        difference = np.abs(fast.acceleration[:, i] - reference.acceleration[:, i]).max()
        assert difference < CARBODY_ACCELERATION_TOLERANCE * peak


@pytest.mark.parametrize("sampling", ["car", "wheel"])
def test_symbolic_rails_equal_tabulated_rails(car, sampling):
    irregularities = load_scenario("paper-n5").irregularities
    common = dict(speed=20.0, start=-12.0, end=-6.0, gravity=10.0)
    runs = [
        run_on_rigid_deck(
            car,
            irregularities,
            options=RunOptions(
                sampling=sampling, rail_input=rail_input, stepping="fixed", wheels="constrained"
            ),
            **common,
        )
        for rail_input in ("symbolic", "table")
    ]
    peak = np.abs(runs[1].vertical_force).max()
    assert np.abs(runs[0].vertical_force - runs[1].vertical_force).max() < ROUND_OFF * peak
    assert np.abs(runs[0].lateral_force - runs[1].lateral_force).max() < ROUND_OFF * peak


@pytest.mark.parametrize(("name", "sampling"), [("paper-n5", "car"), ("paper-n11.7", "wheel")])
def test_prescribed_wheels_match_constrained_wheels(name, sampling):
    """The wheels as the moved ends of their springs (no nodes, the default) against wheel
    nodes held on the rail by constraints, the same fine step everywhere: one model, whose
    wheel velocity differs only in how it is discretised (the undulations' exact rate against
    Newmark's relation on the held node; the notch's rate that relation in both), so the
    contact forces within PRESCRIBED_WHEELS_TOLERANCE of the peak dynamic force and the
    carbody's accelerations within ten times that of their peaks.

    The bogies' accelerations differ more, and the difference is the constrained model's: the
    held node's velocity, 2 (u_n+1 - u_n) / h - v_n, keeps an alternating part from step to
    step (its start from a forward difference), which the wheel's dampers pass to the bogies
    as a sawtooth (up to 0.13 rad/s^2 in the rear bogie's roll at n = 11.7, against a peak of
    0.14) that the carbody's secondary suspension filters out; the prescribed wheel has none
    (checked before the first impact, where the bogies move with the undulations alone)."""
    scenario = load_scenario(name)
    common = dict(
        speed=scenario.conditions.speed,
        span_length=scenario.bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
    )
    base = dataclasses.replace(scenario.vehicle_run, sampling=sampling, stepping="fixed")
    prescribed, constrained = (
        run_train(
            scenario.train,
            scenario.irregularities,
            options=dataclasses.replace(base, wheels=wheels),
            **common,
        ).runs[0]
        for wheels in ("prescribed", "constrained")
    )
    assert prescribed.metadata["wheels"] == "prescribed"
    assert constrained.metadata["wheels"] == "constrained"
    assert peak_normalised(prescribed, constrained) < PRESCRIBED_WHEELS_TOLERANCE
    np.testing.assert_array_equal(
        prescribed.static_vertical_force, constrained.static_vertical_force
    )
    for i, (body, dof) in enumerate(constrained.dofs):
        a, b = prescribed.acceleration[:, i], constrained.acceleration[:, i]
        if body == "carbody" and dof in ("y", "z"):
            assert np.abs(a - b).max() <= 10 * PRESCRIBED_WHEELS_TOLERANCE * np.abs(b).max()

    def sawtooth(values):  # each step's departure from its neighbours' mean, largest
        return np.abs(values[1:-1] - 0.5 * (values[:-2] + values[2:])).max()

    # before the first impact (the first step whose force departs from its neighbours' mean by
    # 1 % of the peak dynamic force), the bogies' accelerations
    dynamic = constrained.vertical_force - constrained.static_vertical_force
    kink = np.abs(dynamic[1:-1] - 0.5 * (dynamic[:-2] + dynamic[2:])).max(axis=1)
    first = int(np.argmax(kink > 0.01 * np.abs(dynamic).max()))
    assert first > 100
    bogies = [i for i, (body, _) in enumerate(constrained.dofs) if body != "carbody"]
    assert sawtooth(prescribed.acceleration[:first, bogies]) < 0.01 * sawtooth(
        constrained.acceleration[:first, bogies]
    )


def test_wheels_fall_back_to_constraints_where_they_must(car):
    """The table input and the preloaded reading keep the constrained wheels."""
    irregularities = load_scenario("paper-n5").irregularities
    common = dict(speed=20.0, start=-12.0, end=-10.0, gravity=10.0)
    for options in (
        RunOptions(rail_input="table"),
        RunOptions(gravity_stiffness=True),
        RunOptions(wheels="constrained"),
    ):
        run = run_on_rigid_deck(car, irregularities, options=options, **common)
        assert run.metadata["wheels"] == "constrained"
    run = run_on_rigid_deck(car, irregularities, options=RunOptions(), **common)
    assert run.metadata["wheels"] == "prescribed"

    @dataclasses.dataclass(frozen=True)
    class SpareWheelCar(type(car)):
        """A ninth wheel that no spring reaches: only a node can say it carries nothing."""

        def wheels(self):
            return super().wheels() + (WheelSpec("spare", (0.0, 0.0, 0.0), "left", 5),)

        def suspensions(self):
            return tuple(s for s in super().suspensions() if s.lower != "spare")

    spare = run_on_rigid_deck(
        SpareWheelCar(parameters=car.parameters), irregularities, options=RunOptions(), **common
    )
    assert spare.metadata["wheels"] == "constrained"
    np.testing.assert_allclose(spare.vertical_force[:, :-1], run.vertical_force, rtol=1e-4)
    assert np.all(spare.vertical_force[:, -1] == 0.0)


def test_preloaded_run_has_no_sawtooth(car):
    """Regression: Exudyn's static settling called the pre-step function with its pseudo-time,
    which set the offsets of a later step; the run then started out of equilibrium and its wheel
    forces alternated by up to +-0.66 MN from step to step. The step-to-step change must now be
    that of the linear reading (the same car and track, no static settling)."""
    irregularities = load_scenario("paper-n5").irregularities
    common = dict(speed=20.0, start=-12.0, end=-4.0, gravity=10.0)
    changes = []
    for preloaded in (True, False):
        run = run_on_rigid_deck(
            car, irregularities, options=RunOptions(gravity_stiffness=preloaded), **common
        )
        before_notch = run.position < -9.0
        changes.append(np.abs(np.diff(run.vertical_force[before_notch], axis=0)).max())
    assert changes[0] < 2.0 * changes[1]


def test_fine_grid_interpolation_is_exact_for_cubics():
    """Between coarse steps the histories come from a cubic through four visited steps of the
    same coarse stretch: exact for any cubic polynomial, and never reaching across a window."""
    on_notch = np.zeros(201, dtype=bool)
    on_notch[[60, 61, 62, 140]] = True
    grid = notch_window_grid(on_notch, multiple=8, after=5)
    assert grid[0] == 0 and grid[-1] == 200
    window = np.arange(58, 68)
    assert np.isin(window, grid).all()  # two steps before the pulse, five after
    assert (np.diff(grid) <= 8).all()
    steps = np.arange(201, dtype=float)
    cubic = 2.0 - 0.3 * steps + 0.01 * steps**2 - 4e-5 * steps**3
    values = np.column_stack([cubic, -cubic])
    out = on_fine_grid(grid, values[grid], 200)
    np.testing.assert_allclose(out, values, rtol=0, atol=1e-11 * np.abs(cubic).max())
    # a pulse inside a window leaves the coarse stretches untouched
    spiked = values.copy()
    spiked[61] += 1e6
    out = on_fine_grid(grid, spiked[grid], 200)
    outside = ~np.isin(np.arange(201), window)
    np.testing.assert_allclose(out[outside], values[outside], atol=1e-11 * np.abs(cubic).max())


def test_held_rates_are_newmarks_relation_step_by_step():
    """The alternating-sign sum against v_j+1 = 2 (u_j+1 - u_j) / h_j - v_j in a loop, on a
    variable grid; and a 1 - cos dip sampled whole leaves no rate after it."""
    rng = np.random.default_rng(3)
    grid = np.cumsum(np.concatenate(([0], rng.integers(1, 6, size=60))))
    values = rng.normal(size=grid.size)
    rates = held_rates(values, grid, 2.5e-4, 0.7)
    expected = [0.7]
    for j in range(grid.size - 1):
        h = 2.5e-4 * (grid[j + 1] - grid[j])
        expected.append(2.0 * (values[j + 1] - values[j]) / h - expected[-1])
    np.testing.assert_allclose(rates, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())
    steps = np.arange(40)
    dip = np.where(steps <= 10, 0.5 * (1.0 - np.cos(2.0 * np.pi * steps / 10)), 0.0)
    after = held_rates(dip, steps, 1.0, 0.0)[11:]
    assert np.abs(after).max() < 1e-12
