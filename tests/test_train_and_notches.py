"""Closed form and bookkeeping: wheel notches repeat every revolution; a train's cars share runs.

- A notch of length b on a wheel of circumference A, first striking the rail at track position B,
  strikes at B + k A (Eq. 2 of the paper): one force peak per revolution, at the period A / V in
  time, each within the notch's span [B + k A, B + k A + b] of the wheel's position (plus the
  response delay of the suspension, a few steps).
- Cars that meet the same irregularities (the same notches on the same wheels) share one
  simulation; car c, offset_c behind the first, reads it at its own position.
"""

from __future__ import annotations

import dataclasses
import warnings

import numpy as np
import pytest

from railbridge import RailbridgeWarning
from railbridge.parameters import Meta
from railbridge.scenario import load_scenario
from railbridge.track.irregularities import IrregularitySet, Notch, load_irregularities
from railbridge.vehicles import RunOptions, choose_time_step, run_on_rigid_deck
from railbridge.vehicles.train_run import run_train

SPEED = 20.0
STEADY_START = 1e-3
"""Agreement of two runs begun at different places, relative to each load's amplitude."""
CIRCUMFERENCE = 2.639
FIRST_IMPACT = 1.0
NOTCH_LENGTH = 0.05
DEPTH = 7.4e-4


def notch_only(cars=()):
    notch = Notch(
        circumference=CIRCUMFERENCE,
        first_impact=FIRST_IMPACT,
        depth=DEPTH,
        length=NOTCH_LENGTH,
        cars=cars,
        wheels=("axle 1 left",),
    )
    return IrregularitySet(meta=Meta("notch", "test"), undulations=(), notches=(notch,))


def test_one_peak_per_revolution_at_the_expected_positions(car, gravity):
    run = run_on_rigid_deck(
        car, notch_only(), speed=SPEED, start=-9.05, end=-9.05 + 12.0, gravity=gravity
    )
    front = car.wheels()[0]
    assert front.name == "axle 1 left"
    wheel_position = run.position + front.position[0]
    dynamic = run.vertical_force[:, 0] - run.static_vertical_force[0]
    # the notch first unloads the wheel (it drops into the flat): its largest force is the impact
    threshold = 0.5 * np.max(dynamic)
    above = dynamic > threshold
    starts = np.flatnonzero(above[1:] & ~above[:-1]) + 1
    peaks = [s + int(np.argmax(dynamic[s : s + 200])) for s in starts]
    expected = FIRST_IMPACT + CIRCUMFERENCE * np.arange(len(peaks))
    assert len(peaks) == int((wheel_position[-1] - FIRST_IMPACT) // CIRCUMFERENCE) + 1
    spacing = np.diff(wheel_position[peaks])
    np.testing.assert_allclose(spacing, CIRCUMFERENCE, atol=2 * run.time_step * SPEED)
    np.testing.assert_allclose(
        np.diff(run.time[peaks]), CIRCUMFERENCE / SPEED, atol=2 * run.time_step
    )
    offsets = wheel_position[peaks] - expected
    assert np.all(offsets >= 0) and np.all(offsets <= NOTCH_LENGTH + 10 * run.time_step * SPEED)
    # no other wheel feels a notch of its own: the right wheel of axle 1 only through the bogie
    assert np.max(np.abs(run.vertical_force[:, 1] - run.static_vertical_force[1])) < 0.2 * np.max(
        np.abs(dynamic)
    )


def test_default_step_resolves_the_notch():
    step = choose_time_step(SPEED, highest_frequency=25.0, shortest_notch=NOTCH_LENGTH)
    assert NOTCH_LENGTH / SPEED >= 10 * step


def test_coarse_step_warns():
    with pytest.warns(RailbridgeWarning, match=r"steps on the shortest notch"):
        choose_time_step(SPEED, highest_frequency=25.0, shortest_notch=NOTCH_LENGTH, time_step=1e-3)
    with pytest.warns(RailbridgeWarning, match=r"period of the highest mode \(25 Hz\)"):
        choose_time_step(SPEED, highest_frequency=25.0, time_step=5e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        choose_time_step(SPEED, highest_frequency=25.0, shortest_notch=NOTCH_LENGTH, time_step=1e-4)


def test_cars_with_equal_excitation_share_one_run(train, bridge, gravity):
    scenario = load_scenario("paper-n5")
    result = run_train(
        train,
        scenario.irregularities,
        speed=SPEED,
        span_length=bridge.geometry.span_length,
        gravity=gravity,
        options=RunOptions(sampling="car"),
    )
    assert result.number_of_simulations == 1
    positions = np.linspace(0.0, bridge.geometry.span_length, 7)
    np.testing.assert_array_equal(
        result.condensed_loads(1, positions), result.condensed_loads(8, positions)
    )


def test_a_car_with_its_own_notch_gets_its_own_run(train, bridge, gravity):
    irregularities = dataclasses.replace(
        load_irregularities("paper-n5"), notches=notch_only(cars=(3,)).notches
    )
    result = run_train(
        train,
        irregularities,
        speed=SPEED,
        span_length=bridge.geometry.span_length,
        gravity=gravity,
        # the same steps in both runs (the variable step's windows are where car 3's notch is)
        options=RunOptions(stepping="fixed"),
    )
    assert result.number_of_simulations == 2
    assert result.car_runs == (0, 0, 1, 0, 0, 0, 0, 0)
    first = result.car_run(1)
    third = result.car_run(3)
    # car 3 differs from car 1 only through its notch: the wheel-1 vertical force differs, and
    # the same sampled positions with the notch far away agree
    difference = np.abs(third.vertical_force[:, 0] - first.vertical_force[:, 0])
    assert difference.max() > 1e3
    before_notch = third.position + car_front(train) < FIRST_IMPACT
    np.testing.assert_allclose(
        third.vertical_force[before_notch], first.vertical_force[before_notch]
    )
    # car c's history by time: its position is the first car's minus its offset
    first_position = np.array([40.0, 60.0])
    np.testing.assert_allclose(
        result.car_position(3, first_position), first_position - 2 * train.vehicle.length
    )


def car_front(train):
    return max(w.position[0] for w in train.vehicle.wheels())


def test_a_shorter_run_for_the_condensed_model_gives_the_same_loads(train, bridge, gravity):
    """Started in the steady state, a car's loads at a position do not depend on where the run
    began: the condensed model's shorter run (centre of gravity on the span) equals the longer one
    (any wheel on the span) where both exist, to the accuracy of the steady start (the exact
    steady state differs from Newmark's discrete one by O((w h)^2): measured 4.6e-4 of the
    amplitude against the frequency response in tests/test_rigid_deck.py)."""
    scenario = load_scenario("paper-n5")
    common = {"speed": SPEED, "span_length": bridge.geometry.span_length}
    common.update(gravity=gravity, options=RunOptions(sampling="car"))
    wheels = run_train(train, scenario.irregularities, extent="wheels", **common)
    centre = run_train(train, scenario.irregularities, extent="centre", **common)
    assert centre.runs[0].position.size < wheels.runs[0].position.size
    positions = np.linspace(0.0, bridge.geometry.span_length, 37)
    short = centre.condensed_loads(1, positions)
    long = wheels.condensed_loads(1, positions)
    static = long.mean(axis=0)
    for column in range(short.shape[1]):
        amplitude = np.max(np.abs(long[:, column] - static[column]))
        np.testing.assert_allclose(short[:, column], long[:, column], atol=STEADY_START * amplitude)


NOTCH_CONVERGENCE = 0.01
"""Halving the default step moves the notch's peak force by less than this (measured 0.9 %)."""


def test_the_default_step_resolves_the_notch_force(car, gravity):
    peaks = []
    for factor in (1.0, 0.5):
        step = factor * choose_time_step(SPEED, highest_frequency=25.0, shortest_notch=NOTCH_LENGTH)
        run = run_on_rigid_deck(
            car,
            notch_only(),
            speed=SPEED,
            start=-9.05,
            end=-9.05 + 6.0,
            gravity=gravity,
            options=RunOptions(time_step=step),
        )
        peaks.append(np.max(run.vertical_force[:, 0]))
    assert abs(peaks[1] - peaks[0]) <= NOTCH_CONVERGENCE * peaks[1], peaks


def test_a_notch_on_an_unknown_wheel_or_car_is_refused(car, train, gravity):
    from railbridge import ParameterError

    misspelt = dataclasses.replace(
        notch_only(),
        notches=(dataclasses.replace(notch_only().notches[0], wheels=("axle 1 lefft",)),),
    )
    with pytest.raises(
        ParameterError,
        match=r"notch\[1\] names wheel 'axle 1 lefft' \(did you mean 'axle 1 left'\?\)",
    ):
        run_on_rigid_deck(car, misspelt, speed=SPEED, start=0.0, end=1.0, gravity=gravity)
    ninth = notch_only(cars=(9,))
    with pytest.raises(
        ParameterError, match=r"notch\[1\] names car 9, but the train has cars 1 to 8"
    ):
        run_train(train, ninth, speed=SPEED, span_length=36.0, gravity=gravity)
