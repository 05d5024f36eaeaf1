"""One API for the deck's response on every bridge model (:mod:`railbridge.bridge.response`).

Oracle: a second method. The paper's n = 5 passage (its condensed loads on the 36 m box girder)
solved on the FE beam (Exudyn, 438 DOFs) and on the same beam's modes with the static correction
(:mod:`railbridge.bridge.modal_passage`), every result read through the common API: they agree
within the modal bridge's known truncation difference, :data:`MODAL_TOLERANCE` of each history's
peak (the verification manual's tolerance of the modal bridge); the unfiltered accelerations are
left out, the modes above the cutoff being what the modal bridge leaves out. The same beam
written as a modes file is read the same way, against the FE beam's train part. Every response
type satisfies the protocols.
"""

from __future__ import annotations

import numpy as np
import pytest

from railbridge.analysis import counting_frequency, run_scenario
from railbridge.bridge.chain import solve_chain_passage
from railbridge.bridge.files import load_bridge
from railbridge.bridge.imported_passage import beam_modes_file, solve_imported_passage
from railbridge.bridge.modal_passage import solve_modal_passage
from railbridge.bridge.modes import beam_modes
from railbridge.bridge.response import BeamResponse, DeckResponse
from railbridge.errors import ParameterError
from railbridge.loads.moving_loads import MovingLoads
from railbridge.quantities import ALL_HISTORIES, TABLE4
from railbridge.scenario import load_scenario
from railbridge.signals import low_pass
from railbridge.verification.second_methods import MODAL_TOLERANCE

IMPORTED_TOLERANCE = 0.005
"""The beam's 40 modes as a modes file against the FE beam, the mid-span deflection's train part
relative to its peak (tests/test_imported_modes.py's bound for the same file)."""
MIDSPAN = 18.0
"""The paper's mid-span [m]."""


def _relative(ours: np.ndarray, reference: np.ndarray) -> float:
    return float(np.max(np.abs(ours - reference)) / np.max(np.abs(reference)))


@pytest.fixture(scope="module")
def passage():
    run = run_scenario(load_scenario("paper-n5"), envelopes=False)
    fe = run.response
    modal = solve_modal_passage(
        run.beam, run.moving_loads, fe.time_step, damping=run.damping, gravity=10.0
    )
    return run, fe, modal


def test_every_response_type_satisfies_the_protocols(passage):
    run, fe, modal = passage
    file = beam_modes_file(run.beam, beam_modes(run.beam, 40), name="own", source="test")
    imported = solve_imported_passage(
        file, run.moving_loads, fe.time_step, damping=(run.damping.alpha, run.damping.beta)
    )
    chain = load_bridge("chain-2x18m")
    loads = MovingLoads.constant_forces(np.arange(0.0, 1.0, 0.01), 40.0, [0.0], [-1e5])
    chained = solve_chain_passage(chain.chain_decks, loads, 0.01)
    for response in (fe, modal, imported, chained):
        assert isinstance(response, DeckResponse), type(response).__name__
        stations, displacement, acceleration = response.along()
        assert displacement.shape == acceleration.shape == (response.time.size, stations.size)
        three = response.displacement_at([4.5, MIDSPAN, 27.0])
        assert three.shape == (response.time.size, 3)
        # several positions read at once: the same numbers to round-off
        np.testing.assert_allclose(three[:, 1], response.displacement_at(MIDSPAN), rtol=1e-12)
        assert response.acceleration_at(MIDSPAN).shape == response.time.shape
        assert response.time_step > 0 and isinstance(response.metadata, dict)
    for response in (fe, modal):
        assert isinstance(response, BeamResponse)
    for response in (imported, chained):
        assert not isinstance(response, BeamResponse)


def test_the_modal_response_reads_as_the_fe_one(passage):
    run, fe, modal = passage
    assert _relative(modal.displacement_at(MIDSPAN), fe.displacement_at(MIDSPAN)) < MODAL_TOLERANCE
    # a DOF's history is the same quantity as the axis read at its node
    node = int(np.argmin(np.abs(run.beam.node_positions - MIDSPAN))) + 1
    for response in (fe, modal):
        np.testing.assert_allclose(
            response.history(node, "uz"), response.displacement_at(MIDSPAN), rtol=1e-12
        )
    assert _relative(modal.history(node, "uz"), fe.history(node, "uz")) < MODAL_TOLERANCE
    cutoff = counting_frequency(run.bridge_modes)
    ours = modal.quantity_histories(ALL_HISTORIES, acceleration_cutoff=cutoff)
    reference = fe.quantity_histories(ALL_HISTORIES, acceleration_cutoff=cutoff)
    assert ours.keys() == reference.keys() == {item.name for item in ALL_HISTORIES}
    compared = 0
    for item in ALL_HISTORIES:
        if item.source == "acceleration" and not item.counted:
            continue  # the modes above the cutoff: what the modal bridge leaves out
        if np.max(np.abs(reference[item.name])) == 0.0:  # no longitudinal load: zero in both
            round_off = 1e-9 * np.max(np.abs(reference["Z reaction node 1"]))
            assert np.max(np.abs(ours[item.name])) < round_off, item.name
            continue
        assert _relative(ours[item.name], reference[item.name]) < MODAL_TOLERANCE, item.name
        compared += 1
    assert compared >= len(TABLE4)
    (x, displacement, acceleration), (x_fe, displacement_fe, acceleration_fe) = (
        modal.along(),
        fe.along(),
    )
    np.testing.assert_array_equal(x, x_fe)
    assert _relative(displacement, displacement_fe) < MODAL_TOLERANCE
    counted, counted_fe = (
        low_pass(a, fe.time_step, cutoff) for a in (acceleration, acceleration_fe)
    )
    assert _relative(counted, counted_fe) < MODAL_TOLERANCE
    named, named_fe = modal.named_histories(), fe.named_histories()
    assert named.keys() == named_fe.keys() and "reaction start uz" in named
    assert named["reaction start rx"][1] == "N m" and named["reaction end uz"][1] == "N"
    for name in ("reaction start uz", "reaction end uz", "reaction start uy"):
        assert _relative(named[name][0], named_fe[name][0]) < MODAL_TOLERANCE, name


def test_a_modes_file_of_the_beam_reads_as_the_fe_beam(passage):
    run, fe, _ = passage
    file = beam_modes_file(
        run.beam, beam_modes(run.beam, 40), name="own", source="test", sections={"mid": MIDSPAN}
    )
    imported = solve_imported_passage(
        file, run.moving_loads, fe.time_step, damping=(run.damping.alpha, run.damping.beta)
    )
    train_part = fe.displacement_at(MIDSPAN) - fe.displacement_at(MIDSPAN)[0]
    assert _relative(imported.displacement_at(MIDSPAN), train_part) < IMPORTED_TOLERANCE
    np.testing.assert_array_equal(imported.displacement_at(MIDSPAN), imported.displacement(MIDSPAN))
    assert "mid My" in imported.named_histories()
    with pytest.raises(ParameterError, match="component"):
        imported.displacement_at(MIDSPAN, "rx")
