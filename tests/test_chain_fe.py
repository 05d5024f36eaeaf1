"""A chain of simply supported decks in the FE model (railbridge.bridge.chain), against
independent references.

Oracles: the statics of a simply supported beam (a force crawling over the chain: each deck's
bearings carry P (L - a) / L and P a / L while the force is on it, nothing while it is on the
other deck; the mid-span deflection P L^3 / 48 E I when it is there); the modal chain (the
decks' merged modes with the static correction, a second method) on the paper's train.
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.bridge import load_bridge
from railbridge.bridge.chain import solve_chain_passage
from railbridge.loads.moving_loads import MovingLoads

FORCE = 1e5
"""The crawling force [N]."""


def test_a_crawling_force_loads_each_deck_as_a_simple_beam():
    chain = load_bridge("chain-2x18m")
    decks = chain.chain_decks
    assert len(decks) == 2
    speed, step = 0.1, 0.05  # slow: the vibration a moving force starts is ~V / (2 n0 L) ~ 1e-4
    time = np.arange(0.0, 36.0 / speed + step / 2, step)
    loads = MovingLoads.constant_forces(time, speed, [0.0], [FORCE])
    response = solve_chain_passage(decks, loads, step, scheme="consistent")
    histories = response.named_histories()
    where = speed * time
    for k, offset in enumerate((0.0, 18.0), start=1):
        a = where - offset
        on = (a > 0.5) & (a < 17.5)
        start = histories[f"reaction span {k} start uz"][0]
        end = histories[f"reaction span {k} end uz"][0]
        statics = {"start": FORCE * (18.0 - a[on]) / 18.0, "end": FORCE * a[on] / 18.0}
        for side, values in (("start", start), ("end", end)):
            np.testing.assert_allclose(values[on], statics[side], rtol=0, atol=2e-4 * FORCE)
        # before the force reaches the deck nothing acts on it; after it has left, the free
        # vibration it left (of relative order V / (n0 L), 1e-4 here)
        before, after = a < 0.0, a > 18.5
        if np.any(before):
            assert np.max(np.abs(start[before])) <= 1e-9 * FORCE
            assert np.max(np.abs(end[before])) <= 1e-9 * FORCE
        if np.any(after):
            assert np.max(np.abs(start[after])) <= 1e-4 * FORCE
            assert np.max(np.abs(end[after])) <= 1e-4 * FORCE
        deck = decks[k - 1]
        stiffness = deck.material.elastic_modulus * deck.section.vertical_bending_inertia
        middle = int(np.argmin(np.abs(a - 9.0)))
        deflection = response.displacement(offset + 9.0)[middle]
        assert deflection == pytest.approx(-FORCE * 18.0**3 / (48 * stiffness), rel=1e-4)


def test_a_point_off_the_chain_is_refused():
    from railbridge.errors import ParameterError

    chain = load_bridge("chain-2x18m")
    loads = MovingLoads.constant_forces(np.arange(0.0, 1.0, 0.01), 50.0, [0.0], [FORCE])
    response = solve_chain_passage(chain.chain_decks, loads, 0.01)
    with pytest.raises(ParameterError, match="off the chain"):
        response.displacement(40.0)
    with pytest.raises(ParameterError, match="at least two decks"):
        solve_chain_passage(chain.chain_decks[:1], loads, 0.01)


@pytest.mark.slow
def test_the_chain_runs_in_the_fe_model_beside_its_modes():
    # the paper's scenario on chain-2x18m, each deck's beam in Exudyn against the chain's merged
    # modes (the verification manual's rows): every deck's moments, deflections and the deck
    # acceleration within 1 %; the bearings' reactions (and the shear at a bearing) differ more,
    # for the reason the manual states (CHAIN_RUN_KNOWN). Slow: the default suite checks the same
    # rows in the regenerated manual (tests/test_verification_manual.py)
    from railbridge.verification.imported_chain import (
        CHAIN_RUN_KNOWN,
        CHAIN_RUN_TOLERANCE,
        chain_run_checks,
    )

    checks = chain_run_checks()
    assert len(checks) == 15
    for check in checks:
        assert check.tolerance == CHAIN_RUN_TOLERANCE
        if any(f"{end}, modes" in check.name for end in CHAIN_RUN_KNOWN):
            assert check.passed or check.known, check.name
        else:
            assert check.passed, (check.name, check.error)


def test_the_fe_chain_in_a_scenario(tmp_path):
    import dataclasses

    from railbridge.analysis import run_scenario
    from railbridge.errors import ParameterError
    from railbridge.scenario import load_scenario

    base = load_scenario("paper-n5")
    scenario = dataclasses.replace(base, bridge=load_bridge("chain-2x18m"))
    assert scenario.passage.bridge_model == "fe"  # a single run's default: the reference
    coupled = dataclasses.replace(scenario.passage, interaction="coupled")
    with pytest.raises(ParameterError, match="coupled' on a chain of decks"):
        run_scenario(dataclasses.replace(scenario, passage=coupled))
    run = run_scenario(scenario)
    assert run.result.metadata["bridge_model"] == "fe (a chain of decks: each deck's beam)"
    histories = run.result.histories
    # statics at a bearing: the section force just after it is the bearing's reaction
    for k in (1, 2):
        shear = np.max(np.abs(histories[f"span {k} start Vz"]))
        reaction = np.max(np.abs(histories[f"reaction span {k} start uz"]))
        assert shear == pytest.approx(reaction, rel=2e-3)
    # the deflection check takes each deck's middle against its own span
    check = next(c for c in run.assessment.checks if "deflection" in c.name)
    peak = max(np.max(np.abs(run.response.displacement(x))) for x in (9.0, 27.0))
    assert check.value == pytest.approx(peak, rel=1e-12)
