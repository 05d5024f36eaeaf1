"""The manual's section on a bridge from another FE program: imported modes against closed
forms, against our FE passage and against the coupled car's ODE; and the helpers that write our
beam as a deck of imported modes. The chain of decks made one deck of imported modes is in
:mod:`~railbridge.verification.imported_chain`."""

from __future__ import annotations

import dataclasses
import json
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis import run_scenario
from ..assessment.assess import static_response_for
from ..bridge.beam import BeamModel, beam_model
from ..bridge.damping import bridge_rayleigh, rayleigh_damping_ratio
from ..bridge.files import load_bridge
from ..bridge.imported import ImportedModes, load_modes, write_modes
from ..bridge.imported_passage import beam_modes_file, solve_imported_passage
from ..bridge.modes import beam_modes
from ..bridge.parameters import Bridge
from ..bridge.sections import Readings
from ..codes.dynamic_check import check_damping, imported_train_sweep, train_sweep
from ..loads.axle_trains import hslm_a_trains
from ..loads.moving_loads import MovingLoads
from ..quantities import TABLE4
from ..scenario import load_scenario
from ..scenario_run import ScenarioRun
from .bridges import paper_bridge
from .check import Check, Curves, Section, of_peak_check, relative_check
from .coupled_scenario import coupled_scenario, coupled_scenario_comparison
from .imported_chain import chain_checks, chain_run_checks
from .interaction import INTERACTION_TOLERANCE
from .oracles.modal_superposition import one_mode_moving_force

__all__ = [
    "IMPORTED_BRIDGE_FILE",
    "IMPORTED_SWEEP_TOLERANCE",
    "IMPORTED_TABLE4_TOLERANCE",
    "SECTION",
    "SHEAR_LINE_TOLERANCE",
    "TABLE4_SECTIONS",
    "imported_beam_bridge",
    "imported_bridge_checks",
    "imported_checks",
    "imported_mode_checks",
    "influence_line_checks",
    "train_part_maxima",
]

SHEAR_LINE_TOLERANCE = 1e-9
"""A modes file's shear and torque influence lines against the simple beam's statics, of the
unit load (round-off: the lines are piecewise linear, exact between the stations)."""
IMPORTED_TABLE4_TOLERANCE = 0.01
"""Each Table 4 maximum of the paper's scenario on a deck of imported modes against our FE
passage's train part, and its deck acceleration: 1 %, for 40 modes with the static correction
against the FE beam they were taken from."""
IMPORTED_SWEEP_TOLERANCE = 2e-3
"""The EN 1991-2 sweep on imported modes against our beam's, with the same damping mode by mode,
of the peak (measured 2.6e-4 and 1.6e-4)."""
TABLE4_SECTIONS = {"quarter span": 9.0, "midspan": 18.0, "start": 0.0}
"""The sections of the paper's Table 4 (and the first bearing's shears) on its 36 m deck [m]."""
IMPORTED_BRIDGE_FILE = """[meta]
name = "{name}"
source = "railbridge's own beam {beam!r}, written as a modes file"

[modes]
file = "{file}"
{damping}
[geometry]
track_eccentricity = {eccentricity!r}
{supports}"""
"""The bridge file naming a modes file that :func:`imported_beam_bridge` writes."""


def influence_line_checks() -> list[Check]:
    """Our beam's modes file (box-girder-18m) against the simply supported beam's statics.

    - The shear at the first bearing's section, (L - p) / L for a unit load at p; 1 just after
      the bearing, the line's jump, held by the station just inside the section's element;
    - the shear at mid-span either side of its jump, -p / L and (L - p) / L;
    - the torque at the start, (L - p) / L of a unit torque (a bar held against twist at both
      ends)."""
    bridge = load_bridge("box-girder-18m")
    model = beam_model(bridge)
    span = bridge.geometry.span_length
    modes = beam_modes_file(
        model,
        beam_modes(model, 6),
        name="box-girder-18m",
        source="railbridge",
        sections={"start": 0.0, "midspan": span / 2},
    )
    rows = (
        ("start Vz_N", "vertical", 0.1, (span - 0.1) / span, "shear at the start section"),
        ("start Vz_N", "vertical", 0.25, (span - 0.25) / span, "shear at the start section"),
        ("midspan Vz_N", "vertical", span / 2 - 0.25, -(span / 2 - 0.25) / span, "mid-span shear"),
        ("midspan Vz_N", "vertical", span / 2 + 0.25, (span / 2 - 0.25) / span, "mid-span shear"),
        ("start T_N_m", "torque", 0.25, (span - 0.25) / span, "torque at the start section"),
    )
    checks = []
    for name, kind, at, expected, what in rows:
        line = modes.influence_lines(kind)[name]
        measured = float(np.interp(at, modes.stations, line))
        checks.append(
            Check(
                f"modes file of box-girder-18m: {what}, unit {kind} load at {at:g} m, against "
                "the simple beam's statics",
                measured,
                expected,
                "-",
                abs(measured - expected),
                SHEAR_LINE_TOLERANCE,
                "absolute",
            )
        )
    return checks


def _one_mode_check(folder: Path) -> Check:
    """One mode sin(pi x / L) in a modes file under a moving force against the undamped modal
    equation's closed form."""
    span, mass, frequency, force, speed = 10.0, 1000.0, 2.0, -1e4, 5.0
    stations = np.linspace(0.0, span, 401)
    document = {
        "format": "railbridge-modes-1",
        "meta": {"name": "one mode", "source": "the verification manual"},
        "span_length_m": span,
        "stations_m": stations.tolist(),
        "modes": [
            {
                "frequency_hz": frequency,
                "modal_mass_kg": mass,
                "damping_ratio": 0.0,
                "vertical_m": np.sin(np.pi * stations / span).tolist(),
            }
        ],
    }
    path = folder / "one.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    one = load_modes(path)
    step = 1e-4
    time = np.arange(0.0, span / speed, step)
    loads = np.zeros((time.size, 1, 5))
    loads[:, 0, 0] = force
    moving = MovingLoads(time, speed * time[:, None], np.zeros(1), np.zeros(1), loads)
    q = solve_imported_passage(one, moving, step).coordinates[:, 0]
    return of_peak_check(
        "one imported mode under a moving force: its modal coordinate against the closed form",
        q,
        one_mode_moving_force(time, force, speed, span, mass, frequency),
        "m",
        1e-3,
    )


def _own_modes_file(folder: Path) -> tuple[BeamModel, ImportedModes]:
    """The paper's beam's 40 modes written to a modes file and read back."""
    _, model = paper_bridge()
    own = beam_modes_file(
        model,
        beam_modes(model, 40),
        name="own",
        source="railbridge",
        sections={"midspan": 18.0},
    )
    return model, load_modes(write_modes(own, folder / "own.json"))


def _modes_file_passage_checks(model: BeamModel, own: ImportedModes) -> list[Check]:
    """The paper's n = 5 loads on the modes file against the FE passage: the mid-span
    deflection, moment and a reaction, the train's part."""
    run = run_scenario(load_scenario("paper-n5"))
    response = solve_imported_passage(
        own, run.moving_loads, run.response.time_step, damping=(run.damping.alpha, run.damping.beta)
    )
    section = run.section(18.0)
    reaction = run.response.read(Readings.reactions(model, ["start uz"]))[:, 0]
    label = "the paper's n = 5 loads on our beam's 40 modes through a modes file"
    checks = []
    for name, ours, theirs, unit in (
        ("mid-span deflection", response.displacement(18.0), section["uz"][:, 0], "m"),
        (
            "mid-span bending moment (with the static correction)",
            response.section_force("midspan", "My_N_m"),
            section["My"][:, 0],
            "N m",
        ),
        (
            "Z reaction node 1 (with the static correction)",
            response.reaction("start uz"),
            reaction,
            "N",
        ),
    ):
        checks.append(
            of_peak_check(
                f"{label}: {name}, the train's part, against the FE passage",
                ours,
                theirs - theirs[0],
                unit,
                0.01,
            )
        )
    return checks


def imported_mode_checks() -> list[Check]:
    """One imported mode under a moving force against the closed form; the paper's n = 5 loads
    on our beam's modes through a modes file against the FE passage (the deflection, and the
    moment and a reaction with the file's influence lines)."""
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        checks = [_one_mode_check(folder)]
        model, own = _own_modes_file(folder)
    return checks + _modes_file_passage_checks(model, own)


def imported_beam_bridge(
    folder: Any,
    bridge: Bridge,
    *,
    modes: int = 40,
    ratios: Any = None,
    sections: dict[str, float] | None = None,
    damping: str = "",
    eccentricity: float | None = None,
    supports: tuple[float, ...] = (),
) -> Path:
    """Our beam as a deck of imported modes: a modes file and a bridge file naming it.

    Parameters
    ----------
    folder : path-like
        Where ``deck.json`` and ``deck.toml`` are written.
    bridge : Bridge
        Our beam.
    modes : int
        Its lowest modes written
        (:func:`railbridge.bridge.imported_passage.beam_modes_file`).
    ratios : float or array-like or None
        Each mode's damping ratio (a number or one per mode); by default the beam's own Rayleigh
        damping at its frequency [-].
    sections : dict or None
        The sections of the file [m]; by default Table 4's (:data:`TABLE4_SECTIONS`).
    damping : str
        A line for the bridge file's ``[modes]`` table (``"damping_ratio = 0.02"``).
    eccentricity : float or None
        The track's eccentricity; by default the beam's [m].
    supports : tuple of float
        The bridge file's ``supports`` [m], none by default.

    Returns
    -------
    Path
        The bridge file.
    """
    folder = Path(folder)
    model = beam_model(bridge)
    own = beam_modes_file(
        model,
        beam_modes(model, modes),
        name=f"{bridge.meta.name} modes",
        source="railbridge",
        sections=TABLE4_SECTIONS if sections is None else sections,
    )
    document = own.as_data()
    if ratios is None:
        rayleigh = bridge_rayleigh(bridge, beam_modes(model, 10))
        ratios = rayleigh_damping_ratio(rayleigh.alpha, rayleigh.beta, own.frequencies)
    ratios = np.broadcast_to(np.asarray(ratios, dtype=float), own.frequencies.shape)
    for mode, ratio in zip(document["modes"], ratios, strict=True):
        mode["damping_ratio"] = float(ratio)
    (folder / "deck.json").write_text(json.dumps(document), encoding="utf-8")
    path = folder / "deck.toml"
    path.write_text(
        IMPORTED_BRIDGE_FILE.format(
            name=f"{bridge.meta.name}-modes",
            beam=bridge.meta.name,
            file="deck.json",
            damping=damping,
            eccentricity=(
                bridge.geometry.track_eccentricity if eccentricity is None else eccentricity
            ),
            supports=f"supports = {list(supports)!r}\n" if supports else "",
        ),
        encoding="utf-8",
    )
    return path


def train_part_maxima(run: ScenarioRun) -> dict[str, float]:
    """Each Table 4 maximum of a run on our beam, the train's part: the history less the deck's
    own weight (what a deck of imported modes reports), its value of largest magnitude."""
    self_weight = static_response_for(run.scenario).self_weight
    out = {}
    for item in TABLE4:
        history = run.result.histories[item.name] - self_weight[item.name]
        out[item.name] = float(history[np.argmax(np.abs(history))])
    return out


def _imported_scenario_checks() -> list[Check]:
    """The paper's n = 5 scenario on a bridge file naming our beam's modes file against our FE
    passage: each Table 4 maximum, the deck acceleration."""
    base = load_scenario("paper-n5")
    label = "the paper's n = 5 scenario on a bridge file naming our beam's modes file"
    with tempfile.TemporaryDirectory() as folder:
        imported = load_bridge(imported_beam_bridge(folder, base.bridge))
    run = run_scenario(dataclasses.replace(base, bridge=imported))
    fe = run_scenario(base)
    checks = []
    for item in TABLE4:
        checks.append(
            relative_check(
                f"{label}: {item.name} maximum against the FE passage's train part",
                run.result.maximum(item.name).value,
                train_part_maxima(fe)[item.name],
                item.unit,
                IMPORTED_TABLE4_TOLERANCE,
            )
        )
    checks.append(
        relative_check(
            f"{label}: deck acceleration (to 30 Hz) against the FE passage",
            run.passage.deck_acceleration.peak,
            fe.passage.deck_acceleration.peak,
            "m/s^2",
            IMPORTED_TABLE4_TOLERANCE,
        )
    )
    return checks


def _imported_coupled_checks() -> list[Check]:
    """Two cars coupled to our beam's imported modes against the independent coupled ODE."""
    scenario = coupled_scenario(2, 20.0, "modal")
    with tempfile.TemporaryDirectory() as folder:
        path = imported_beam_bridge(folder, scenario.bridge, ratios=0.0, eccentricity=0.0)
        deck = load_bridge(path)
    coupled = run_scenario(dataclasses.replace(scenario, bridge=deck))
    found = coupled_scenario_comparison(coupled, scenario.bridge)
    checks = []
    for name, unit in (("deflection", "m"), ("acceleration", "m/s^2")):
        ours, oracle = found[name]
        what = "mid-span deflection" if name == "deflection" else "first carbody's acceleration"
        checks.append(
            relative_check(
                f"two cars coupled to our beam's imported modes: peak {what} against the "
                "independent coupled ODE (solve_ivp)",
                float(np.max(np.abs(ours))),
                float(np.max(np.abs(oracle))),
                unit,
                INTERACTION_TOLERANCE,
            )
        )
    return checks


def _imported_sweep_checks() -> list[Check]:
    """The EN 1991-2 sweep of HSLM-A1 on our beam's imported modes against our beam's, with the
    same damping mode by mode."""
    bridge, model = paper_bridge()
    damping, _, counting = check_damping(model, 0.01)
    ratios = rayleigh_damping_ratio(damping.alpha, damping.beta, beam_modes(model, 40).frequencies)
    with tempfile.TemporaryDirectory() as folder:
        deck = load_bridge(imported_beam_bridge(folder, bridge, ratios=ratios))
    train, speeds = hslm_a_trains()[0], np.array([50.0, 60.0, 70.0])
    tail = (counting, bridge.geometry.track_eccentricity, np.array([]), [18.0])
    ours = imported_train_sweep((deck.deck, train, speeds, np.asarray(ratios), *tail))
    theirs = train_sweep((model, train, speeds, damping, *tail))
    return [
        of_peak_check(
            f"EN 1991-2 sweep of HSLM-A1 on our beam's imported modes, 180-252 km/h: peak "
            f"deck {name} against our beam's sweep (the same damping mode by mode)",
            getattr(ours, name),
            getattr(theirs, name),
            unit,
            IMPORTED_SWEEP_TOLERANCE,
        )
        for name, unit in (("acceleration", "m/s^2"), ("displacement", "m"))
    ]


def imported_bridge_checks() -> list[Check]:
    """The paper's n = 5 scenario on a bridge file naming our beam's modes file against our FE
    passage (each Table 4 maximum, the deck acceleration); two coupled cars on it against the
    independent ODE; the EN 1991-2 sweep of HSLM-A1 on it against our beam's."""
    return _imported_scenario_checks() + _imported_coupled_checks() + _imported_sweep_checks()


def imported_checks() -> tuple[list[Check], Curves]:
    """The imported modes, their influence lines, the bridge files naming them, the chain."""
    return (
        imported_mode_checks()
        + influence_line_checks()
        + imported_bridge_checks()
        + chain_checks()
        + chain_run_checks(),
        {},
    )


SECTION = Section(
    "A bridge from another FE program: imported modes",
    "The closed form of one mode under a moving force (the undamped modal equation's "
    "solution); railbridge's FE passage of the paper's n = 5 loads against the same loads on "
    "its beam's modes written to and read from a modes file (railbridge.bridge.imported); "
    "the whole scenario on a bridge file naming that modes file against the FE passage "
    "(Table 4, the deck acceleration), two cars coupled to it against the independent "
    "coupled ODE, and the EN 1991-2 sweep on it against our beam's; a chain of two simply "
    "supported decks made one deck of imported modes against our single span's FE passage, "
    "and in the paper's scenario against the chain's FE model (each deck's beam stepped in "
    "Exudyn); the shear and torque influence lines of our beam's modes file against the "
    "simple beam's statics (their jump at the section). The comparison with the "
    "paper's beam built in OpenSeesPy and exported (tests/test_imported_modes.py: "
    "frequencies 0.5 %, the influence lines 1e-6, every Table 4 maximum of the scenario "
    "1 %) needs the 'opensees' extra and is not in this manual.",
    imported_checks,
    "1 % on the deflection and on every Table 4 maximum: 40 modes with the static correction "
    "against the FE beam they were taken from; the other rows as each states",
)
"""The manual's section."""
