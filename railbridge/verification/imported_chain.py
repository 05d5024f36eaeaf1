"""The chain of two simply supported decks (chain-2x18m) made one deck of imported modes: against
our FE passage on the single span, and in the paper's scenario against the chain's FE model. Part
of the manual's section on imported modes (:mod:`~railbridge.verification.imported`)."""

from __future__ import annotations

import dataclasses

import numpy as np

from ..analysis import run_scenario
from ..bridge.beam import beam_model
from ..bridge.damping import bridge_rayleigh
from ..bridge.files import load_bridge
from ..bridge.imported_passage import solve_imported_passage
from ..bridge.modes import beam_modes
from ..bridge.passage import solve_passage
from ..bridge.sections import Readings
from ..loads.moving_loads import MovingLoads
from ..scenario import load_scenario
from ..scenario_run import ScenarioRun
from .check import Check, of_peak_check, relative_check

__all__ = [
    "CHAIN_RUN_KNOWN",
    "CHAIN_RUN_TOLERANCE",
    "CHAIN_TOLERANCES",
    "chain_checks",
    "chain_run_checks",
]

CHAIN_TOLERANCES = {"moment": 0.01, "bearing": 0.01, "deflection": 0.002}
"""A chain's deck against the single span's FE passage, of the peak (measured 0.18 %, 0.40 %,
0.08 %)."""
CHAIN_RUN_TOLERANCE = 0.01
"""The chain's modes against its decks' FE beams in the paper's scenario, of the maxima."""
CHAIN_RUN_KNOWN = {
    "uz": (
        "a bearing's reaction converges slowly with the number of modes (the inertia of the "
        "mass next to the bearing, loaded by the notches' impacts): 2.4 % with 40 modes a "
        "deck, 1.7 % with 120"
    ),
    "start Vz": (
        "at a bearing the shear is the bearing's reaction (equal to 0.2 % in the FE chain): "
        "as the reaction, slow in the number of modes"
    ),
}
"""Known differences of the modal chain from the FE chain, by the end of the history's name."""
CHAIN_SPEED, CHAIN_STEP = 30.0, 1e-3
"""The four axle forces' speed [m/s] and the passages' step [s]."""
CHAIN_AXLES, CHAIN_FORCES = np.array([0.0, 2.5, 17.5, 20.0]), np.full(4, 1.5e5)
"""The axles behind the first [m] and their forces [N]."""


def _chain_forces(time: np.ndarray, entry: float) -> MovingLoads:
    """The four axle forces at 2.4 m from the deck's axis, the first entering at ``entry`` [m]."""
    return MovingLoads.constant_forces(
        time, CHAIN_SPEED, CHAIN_AXLES, CHAIN_FORCES, eccentricity=2.4, entry_position=entry
    )


def chain_checks() -> list[Check]:
    """chain-2x18m (box-girder-18m twice) as one deck of imported modes, four axles at 30 m/s.

    Each deck's mid-span moment, bearings and deflection under four constant axle forces, against
    our FE passage on the single 18 m span under the same forces (for deck 2, 18 m further back).
    The steps with an axle on the joint itself are left out: the two single-span passages put it
    on their bearing each, the chain on the first deck's."""
    chain = load_bridge("chain-2x18m")
    single = load_bridge("box-girder-18m")
    model = beam_model(single)
    damping = bridge_rayleigh(single, beam_modes(model, 10))
    step = CHAIN_STEP
    time = np.arange(int((36.0 + 20.0 + 10.0) / CHAIN_SPEED / step)) * step
    ours = solve_imported_passage(
        chain.deck, _chain_forces(time, 0.0), step, damping_ratios=chain.damping_ratios
    )
    readings = Readings.join(
        [
            Readings.sections(model, [9.0], components=("My",)),
            Readings.reactions(model, ["start uz", "end uz"]),
            Readings.displacements(model, [9.0], "uz"),
        ]
    )
    away = np.all(np.abs(_chain_forces(time, 0.0).position - 18.0) > 1e-3, axis=1)
    checks = []
    for span, entry in ((1, 0.0), (2, -18.0)):
        moving = _chain_forces(time, entry)
        fe = solve_passage(model, moving, step, damping=damping, gravity=0.0).read(readings)
        compared = (
            (
                "moment",
                "mid-span bending moment",
                ours.section_force(f"span {span} midspan", "My_N_m"),
                "N m",
            ),
            ("bearing", "first bearing's reaction", ours.reaction(f"span {span} start uz"), "N"),
            ("bearing", "second bearing's reaction", ours.reaction(f"span {span} end uz"), "N"),
            ("deflection", "mid-span deflection", ours.displacement(9.0 + 18.0 * (span - 1)), "m"),
        )
        for k, (label, what, theirs, unit) in enumerate(compared):
            checks.append(
                of_peak_check(
                    f"chain of two simply supported 18 m decks as imported modes, deck {span}: "
                    f"{what} against our FE passage on the single span",
                    theirs[away],
                    fe[away, k],
                    unit,
                    CHAIN_TOLERANCES[label],
                )
            )
    return checks


def _chain_runs() -> dict[str, ScenarioRun]:
    """The paper's n = 5 scenario on chain-2x18m, its FE and its modal model."""
    base = load_scenario("paper-n5")
    runs = {}
    for model in ("fe", "modal"):
        passage = dataclasses.replace(base.passage, bridge_model=model)
        scenario = dataclasses.replace(base, bridge=load_bridge("chain-2x18m"), passage=passage)
        runs[model] = run_scenario(scenario, envelopes=False)
    return runs


def chain_run_checks() -> list[Check]:
    """The paper's n = 5 scenario on chain-2x18m: its modal model against its FE model.

    The modal model has the decks' 40 modes each, merged, with the static correction; the FE
    model steps each deck's beam in Exudyn (:mod:`railbridge.bridge.chain`). Compared: the maxima
    of each deck's moments at mid-span and quarter span, the mid-span deflections, the bearings'
    reactions, the start section's shear and torque, and the deck acceleration."""
    runs = _chain_runs()
    fe, modal = (runs[m].result.histories for m in ("fe", "modal"))
    names = [
        f"span {k} {what}"
        for k in (1, 2)
        for what in ("midspan My", "quarter span My", "start Vz", "start T")
    ] + [f"reaction span {k} {end} uz" for k in (1, 2) for end in ("start", "end")]
    label = "chain-2x18m, the paper's n = 5 scenario"
    checks = []
    for name in names:
        check = relative_check(
            f"{label}: largest {name}, modes against the decks' FE beams",
            float(np.max(np.abs(modal[name]))),
            float(np.max(np.abs(fe[name]))),
            "N m" if name.endswith(("My", "T")) else "N",
            CHAIN_RUN_TOLERANCE,
        )
        known = next((text for end, text in CHAIN_RUN_KNOWN.items() if name.endswith(end)), "")
        checks.append(dataclasses.replace(check, known=known if not check.passed else ""))
    for k, x in ((1, 9.0), (2, 27.0)):
        checks.append(
            relative_check(
                f"{label}: deck {k}'s peak mid-span deflection, modes against the decks' FE beams",
                float(np.max(np.abs(runs["modal"].response.displacement(x)))),
                float(np.max(np.abs(runs["fe"].response.displacement(x)))),
                "m",
                CHAIN_RUN_TOLERANCE,
            )
        )
    checks.append(
        relative_check(
            f"{label}: peak deck acceleration (to "
            f"{runs['fe'].passage.deck_acceleration.cutoff_frequency:.4g} Hz), modes against "
            "the decks' FE beams",
            runs["modal"].passage.deck_acceleration.peak,
            runs["fe"].passage.deck_acceleration.peak,
            "m/s^2",
            CHAIN_RUN_TOLERANCE,
        )
    )
    return checks
