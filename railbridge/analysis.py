"""The full chain of a scenario: cars on the rigid deck, their loads over the bridge, the results
judged against the code.

Orchestration only (the physics lives in the modules it calls), each stage taking what the one
before produced and never reaching back:

1. :func:`railbridge.vehicles.train_run.run_train`: every distinct car excitation on the rigid
   deck;
2. :func:`railbridge.loads.load_models.passage_loads`: the cars' loads as
   :class:`~railbridge.loads.moving_loads.MovingLoads` on the bridge's time grid, in the
   scenario's load model (and, when asked, the other one);
3. :func:`railbridge.bridge.passage.solve_passage` (or the modal passage): the deck's response;
4. :func:`railbridge.bridge.sections.quantity_histories`: the reported histories
   (:mod:`railbridge.quantities`), envelopes along the span, the peak deck acceleration;
5. :func:`railbridge.assessment.assess_passage`: the quasi-static design, the dynamic
   amplification and the design checks.

With ``[passage] interaction = "coupled"`` stages 1-4 run once uncoupled (the paper's method),
and then the cars ride on the deflecting deck: :func:`railbridge.interaction.iteration.couple_train`
iterates stages 2-3 on the deck's motion under the wheels until it converges; the run keeps
both passages and compares them (:meth:`ScenarioRun.interaction_difference`).

The deck's beam, modes and the vehicle's modes are computed once per bridge and vehicle in a
process (:func:`railbridge.bridge.beam_model`, :func:`railbridge.bridge.beam_modes`,
:func:`railbridge.vehicles.modes.vehicle_modes` keep them), so the runs of a study reuse them.

Bridge time step: unless the scenario fixes it, the largest multiple of the cars' step that puts
twenty steps on a period of the highest bridge frequency of interest, max(30 Hz, 1.5 f_1, f_3)
(EN 1990 A2.4.4.2.1).
"""

from __future__ import annotations

import dataclasses
import logging
import time as clock
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .arguments import choice
from .assessment.assess import Assessment, assess_passage
from .bridge.beam import BeamModel, beam_model
from .bridge.chain import ChainResponse, solve_chain_passage
from .bridge.damping import RayleighDamping, bridge_rayleigh
from .bridge.imported import ImportedBridge, ImportedModes
from .bridge.imported_passage import (
    ImportedResponse,
    file_histories,
    imported_histories,
    solve_imported_passage,
)
from .bridge.modal_passage import ModalResponse, solve_modal_passage
from .bridge.modes import BeamModes, beam_modes, resolving_step
from .bridge.parameters import Bridge
from .bridge.passage import BridgeResponse, solve_passage
from .bridge.sections import SECTION_FORCES, Readings, quantity_histories, quantity_readings
from .budget import check_budget
from .codes.en1990 import en1990_acceleration_frequency
from .errors import ParameterError, RailbridgeWarning
from .interaction.iteration import Coupling, couple_train
from .loads.load_models import load_points, passage_loads
from .loads.moving_loads import MovingLoads
from .quantities import ALL_HISTORIES, TABLE4, DeckAcceleration, units_of
from .results import Result, file_hash
from .results import envelopes as envelopes_of
from .scenario import BRIDGE_MODELS, Scenario, check_interaction
from .signals import low_pass
from .vehicles.modes import VehicleModes, vehicle_modes
from .vehicles.train_run import TrainRun, run_train
from .version import __version__

__all__ = [
    "Passage",
    "ScenarioRun",
    "assess",
    "bridge_time_step",
    "carbody_acceleration",
    "deck_modes",
    "run_scenario",
]

logger = logging.getLogger(__name__)

MINIMUM_PASSAGE_STEPS = 100
"""A bridge step leaving fewer steps than this for the passage is refused (a misplaced unit)."""
NUMBER_OF_BRIDGE_MODES = 10
"""The deck's lowest modes a run computes (damping, time step, cutoff, the report) [-]."""
ENVELOPE_FIELDS = (
    ("vertical bending moment", "N m"),
    ("horizontal bending moment", "N m"),
    ("torsion moment", "N m"),
    ("vertical shear force", "N"),
    ("vertical displacement", "m"),
    ("vertical acceleration", "m/s^2"),
)
"""The envelopes along the span a result holds (at the nodes), with their units."""
ENVELOPE_FORCES = ("My", "Mz", "T", "Vz")
"""The section forces of the first four envelopes, in their order."""

Progress = Callable[[str], None]


def bridge_time_step(modes: BeamModes, car_step: float) -> float:
    """The bridge's step: a multiple of the cars' step resolving the deck's frequencies of
    interest (see the module docstring) [s].

    Parameters
    ----------
    modes : BeamModes or ImportedModes
        The deck's lowest modes (at least its first three vertical bending ones), or a modes
        file's.
    car_step : float
        The cars' time step [s].
    """
    return resolving_step(counting_frequency(modes), car_step)


def deck_modes(bridge: Bridge | ImportedBridge) -> BeamModes | ImportedModes:
    """The deck's modes a run reports (frequencies, names): our beam's lowest
    :data:`NUMBER_OF_BRIDGE_MODES`, or a modes file's."""
    if isinstance(bridge, ImportedBridge):
        return bridge.deck
    return beam_modes(beam_model(bridge), NUMBER_OF_BRIDGE_MODES)


def counting_frequency(modes: BeamModes | ImportedModes) -> float:
    """EN 1990 A2.4.4.2.1(4)'s max(30 Hz, 1.5 f_1, f_3) of the deck's vertical bending modes:
    our beam's, or those of a modes file (:attr:`ImportedModes.counting_frequency`) [Hz]."""
    if isinstance(modes, ImportedModes):
        return modes.counting_frequency
    return en1990_acceleration_frequency(modes.family("vertical bending"))


@dataclass(frozen=True)
class Passage:
    """One load model's passage: the moving loads, the deck's response, the named results.

    Parameters
    ----------
    load_model : {"condensed", "wheels"}
    moving_loads : MovingLoads or None
        The loads; None for the comparison passage of the other load model
        (:attr:`ScenarioRun.alternative`), which keeps only its result.
    response : BridgeResponse or ModalResponse or None
        The deck's full response; None for the comparison passage: the response of the FE
        bridge holds a (steps x DOFs) history, 25 MB on the paper's case.
    result : Result
        The reported histories (:mod:`railbridge.quantities`), envelopes and provenance.
    deck_acceleration : DeckAcceleration or None
        The peak vertical deck acceleration over the span; None for the comparison passage on
        the FE or the modal beam (its Table 4 maxima are what is compared).
    """

    load_model: str
    moving_loads: MovingLoads | None
    response: BridgeResponse | ModalResponse | None
    result: Result
    deck_acceleration: DeckAcceleration | None


@dataclass(frozen=True)
class ScenarioRun:
    """Everything a scenario run produced.

    Parameters
    ----------
    scenario : Scenario
    train_run : TrainRun
        The cars on the rigid deck (with ``interaction = "coupled"``: on the deflecting deck,
        one run per car; the rigid-deck ones are ``coupling.uncoupled``).
    beam : BeamModel or None
        The deck's beam; None for a deck of imported modes (:class:`~railbridge.bridge.
        imported.ImportedBridge`).
    bridge_modes : BeamModes or ImportedModes
        Its lowest modes, or the modes file's.
    damping : RayleighDamping or None
        Its Rayleigh damping; None for imported modes (damped mode by mode).
    vehicle_modes : VehicleModes
        The vehicle's modes (in the run's reading of gravity).
    carbody_acceleration : float or None
        Peak vertical acceleration of the cars' carbodies (the bodies with the role
        ``"carbody"``) [m/s^2]; None when no body has that role.
    passage : Passage
        The passage in the scenario's load model.
    assessment : Assessment
        Its quasi-static design, dynamic amplification and design checks.
    alternative : Passage or None
        The passage in the other load model (condensed or wheel by wheel), when asked: its
        result without envelopes, and not its response (memory); from the same car runs as
        ``passage``, on the comparison's bridge model (``run_scenario``'s
        ``comparison_bridge_model``).
    comparison_base : Passage or None
        When the comparison ran on another bridge model than ``passage``: the scenario's own load
        model on that bridge model (its result only), which ``alternative`` is compared with;
        None when the comparison's bridge model is the passage's own.
    uncoupled : Passage or None
        With ``interaction = "coupled"``: the paper's uncoupled passage (its result without the
        envelopes along the span, not its response), beside the coupled one in ``passage``.
    coupling : Coupling or None
        With ``interaction = "coupled"``: the iteration (its residuals), the cars' coupled and
        uncoupled runs; ``train_run`` is then the coupled one.
    uncoupled_carbody_acceleration : float or None
        The carbody acceleration of the uncoupled runs [m/s^2].
    """

    scenario: Scenario
    train_run: TrainRun
    beam: BeamModel | None
    bridge_modes: BeamModes | ImportedModes
    damping: RayleighDamping | None
    vehicle_modes: VehicleModes
    carbody_acceleration: float | None
    passage: Passage
    assessment: Assessment
    alternative: Passage | None = None
    comparison_base: Passage | None = None
    uncoupled: Passage | None = None
    coupling: Coupling | None = None
    uncoupled_carbody_acceleration: float | None = None

    @property
    def moving_loads(self) -> MovingLoads:
        """The moving loads of the scenario's load model."""
        return self.passage.moving_loads

    @property
    def response(self) -> BridgeResponse | ModalResponse:
        """The deck's response in the scenario's load model."""
        return self.passage.response

    @property
    def result(self) -> Result:
        """The named results in the scenario's load model."""
        return self.passage.result

    def section(self, x: float | list[float] | np.ndarray) -> dict[str, np.ndarray]:
        """Histories at any section(s) x along the span [m]: the six section forces (N, Vy, Vz,
        T, My, Mz [N, N m]) and the displacements, rotations and accelerations (``"ux"`` ...
        ``"rx"``, ``"uz acceleration"``), each (n_t, n_sections); sign conventions of
        :mod:`railbridge.bridge.sections`."""
        model = self.beam
        if model is None:
            raise ParameterError(
                "ScenarioRun.section reads our beam's sections: this run's deck is a modes file "
                "(read its results by name, run.result.histories, or run.response.section_force)"
            )
        sections = np.atleast_1d(np.asarray(x, dtype=float))
        parts = [Readings.sections(model, sections)]
        parts += [Readings.displacements(model, sections, c) for c in ("ux", "uy", "uz", "rx")]
        parts += [Readings.accelerations(model, sections, c) for c in ("uy", "uz")]
        values = self.response.read(Readings.join(parts))
        n = sections.size
        forces = values[:, : 6 * n].reshape(values.shape[0], n, 6)
        out = {name: forces[..., i] for i, name in enumerate(SECTION_FORCES)}
        names = ["ux", "uy", "uz", "rx", "uy acceleration", "uz acceleration"]
        for k, name in enumerate(names):
            out[name] = values[:, 6 * n + k * n : 6 * n + (k + 1) * n]
        return out

    def load_model_difference(self) -> dict[str, dict[str, float]]:
        """Each Table 4 maximum in both load models and their relative difference
        (alternative - scenario's) / |scenario's|, both on the comparison's bridge model
        (:attr:`comparison_bridge_model`)."""
        if self.alternative is None:
            return {}
        base = (self.comparison_base or self.passage).result
        out = {}
        for item in TABLE4:
            if item.name not in self.result.histories:  # not in an imported modes file
                continue
            main = base.maximum(item.name).value
            other = self.alternative.result.maximum(item.name).value
            out[item.name] = {
                self.passage.load_model: main,
                self.alternative.load_model: other,
                "relative_difference": (other - main) / abs(main) if main else float("nan"),
            }
        return out

    @property
    def comparison_bridge_model(self) -> str | None:
        """The bridge model the two load models were compared on (the ``bridge_model`` of the
        comparison's metadata); None without the comparison."""
        if self.alternative is None:
            return None
        return str(self.alternative.result.metadata["bridge_model"])

    def interaction_difference(self) -> dict[str, dict[str, float]]:
        """With the coupled interaction: each Table 4 maximum, the peak deck acceleration and
        the peak carbody acceleration, coupled and uncoupled, and their relative difference
        (|coupled| - |uncoupled|) / |uncoupled| (positive: the coupled one is larger); {}
        otherwise."""
        if self.uncoupled is None:
            return {}
        pairs = {
            item.name: (
                self.result.maximum(item.name).value,
                self.uncoupled.result.maximum(item.name).value,
            )
            for item in TABLE4
            if item.name in self.result.histories
        }
        pairs["deck acceleration"] = (
            self.passage.deck_acceleration.peak,
            self.uncoupled.deck_acceleration.peak,
        )
        if self.carbody_acceleration is not None:
            pairs["carbody acceleration"] = (
                self.carbody_acceleration,
                self.uncoupled_carbody_acceleration,
            )
        return {
            name: {
                "coupled": coupled,
                "uncoupled": uncoupled,
                "relative_difference": (abs(coupled) - abs(uncoupled)) / abs(uncoupled)
                if uncoupled
                else float("nan"),
            }
            for name, (coupled, uncoupled) in pairs.items()
        }


def chain_fe(scenario: Scenario) -> bool:
    """Whether a scenario's deck is a chain of beam decks run in the FE model
    (``bridge_model = "fe"``: each deck's beam, :mod:`railbridge.bridge.chain`); the modal model
    of a chain, and a chain holding a modes deck, run on the chain's merged modes."""
    bridge = scenario.bridge
    return (
        isinstance(bridge, ImportedBridge)
        and bool(bridge.chain_decks)
        and scenario.passage.bridge_model == "fe"
    )


def _solve_bridge(
    scenario: Scenario,
    beam: BeamModel | None,
    moving: MovingLoads,
    step: float,
    damping: RayleighDamping | None,
) -> BridgeResponse | ModalResponse | ImportedResponse | ChainResponse:
    passage = scenario.passage
    if chain_fe(scenario):
        return solve_chain_passage(
            scenario.bridge.chain_decks, moving, step, scheme=passage.load_scheme
        )
    if isinstance(scenario.bridge, ImportedBridge):
        return solve_imported_passage(
            scenario.bridge.deck, moving, step, damping_ratios=scenario.bridge.damping_ratios
        )
    common = {
        "scheme": passage.load_scheme,
        "damping": damping,
        "gravity": scenario.conditions.gravity,
    }
    if passage.bridge_model == "modal":
        return solve_modal_passage(
            beam,
            moving,
            step,
            cutoff_frequency=passage.cutoff_frequency,
            integrator=passage.modal_integrator,
            **common,
        )
    return solve_passage(beam, moving, step, **common)


def span_deflections(
    bridge: Bridge | ImportedBridge,
    beam: BeamModel | None,
    response: BridgeResponse | ModalResponse | ImportedResponse,
    *,
    single: bool = False,
) -> list[tuple[np.ndarray, float]] | None:
    """For a deck of several spans: each span's middle's vertical deflection, the train's part
    (less its value at the first step, when the train is off the deck), with the span's length;
    None for one span (its mid-span history is Table 4's) unless ``single``."""
    supports = bridge.geometry.support_positions
    if len(supports) < 3 and not single:
        return None
    middles = [(a + b) / 2 for a, b in zip(supports[:-1], supports[1:], strict=True)]
    if isinstance(response, ImportedResponse | ChainResponse):
        histories = [response.displacement(x) for x in middles]
    else:
        values = response.read(Readings.displacements(beam, middles, "uz"))
        histories = [values[:, k] for k in range(len(middles))]
    lengths = [b - a for a, b in zip(supports[:-1], supports[1:], strict=True)]
    return [(h - h[0], length) for h, length in zip(histories, lengths, strict=True)]


def carbody_acceleration(train_run: TrainRun) -> float | None:
    """Peak vertical acceleration of the bodies with the role ``"carbody"`` over every car run
    [m/s^2]; None when the vehicle has no such body (or none moves vertically)."""
    vehicle = train_run.train.vehicle
    columns = [(body.name, "z") for body in vehicle.bodies_with_role("carbody")]
    peaks = [
        float(np.max(np.abs(run.acceleration[:, run.dofs.index(column)])))
        for run in train_run.runs
        for column in columns
        if column in run.dofs
    ]
    return max(peaks) if peaks else None


def _result(
    scenario: Scenario,
    train_run: TrainRun,
    moving: MovingLoads,
    response: BridgeResponse | ModalResponse,
    damping: RayleighDamping | None,
    modes: BeamModes | ImportedModes,
    load_model: str,
    envelopes: bool,
    histories_only: bool = False,
) -> tuple[Result, DeckAcceleration | None]:
    """The reported histories, envelopes and provenance of a passage, and its deck acceleration;
    with ``histories_only`` (the comparison passage on the FE or the modal beam) the histories
    alone: no envelopes, and None for the deck acceleration along the span."""
    if isinstance(response, ImportedResponse):
        return _imported_result(scenario, train_run, moving, response, load_model)
    if isinstance(response, ChainResponse):
        return _chain_result(scenario, train_run, moving, response, load_model)
    model = response.model
    cutoff = counting_frequency(modes)
    nodes_x = model.node_positions
    n = nodes_x.size
    parts = [quantity_readings(model, ALL_HISTORIES)]
    if not histories_only:
        parts.append(Readings.accelerations(model, nodes_x))
    envelopes = envelopes and not histories_only
    if envelopes:
        parts += [
            Readings.sections(model, nodes_x, components=ENVELOPE_FORCES),
            Readings.displacements(model, nodes_x, "uz"),
        ]
    values = response.read(Readings.join(parts))  # one pass over the response for all of them
    count = len(ALL_HISTORIES)
    histories = quantity_histories(
        values[:, :count], ALL_HISTORIES, time_step=response.time_step, acceleration_cutoff=cutoff
    )
    metadata = _metadata(scenario, train_run, response, load_model, cutoff)
    metadata["rayleigh"] = {"alpha_1_s": damping.alpha, "beta_s": damping.beta}
    along: dict[str, np.ndarray] = {"x": nodes_x}
    if histories_only:
        named = _named_result(train_run, moving, response, load_model, histories, along, metadata)
        return named, None
    unfiltered = values[:, count : count + n]
    counted = low_pass(unfiltered, response.time_step, cutoff)
    fields = {"vertical acceleration": counted}
    if envelopes:
        forces = values[:, count + n : count + n + len(ENVELOPE_FORCES) * n]
        for k, (name, _) in enumerate(ENVELOPE_FIELDS[: len(ENVELOPE_FORCES)]):
            fields[name] = forces[:, k :: len(ENVELOPE_FORCES)]
        fields["vertical displacement"] = values[:, count + n + len(ENVELOPE_FORCES) * n :]
    deck = _along(along, fields, counted, unfiltered, cutoff)
    return _named_result(train_run, moving, response, load_model, histories, along, metadata), deck


def _along(
    along: dict[str, np.ndarray],
    fields: dict[str, np.ndarray],
    counted: np.ndarray,
    unfiltered: np.ndarray,
    cutoff: float,
) -> DeckAcceleration:
    """Each field's envelope along the span into ``along``; the deck's peak acceleration, counted
    to ``cutoff`` and not."""
    for name, _ in ENVELOPE_FIELDS:
        if name in fields:
            envelope = envelopes_of(fields[name])
            along[f"{name} max"] = envelope.maximum
            along[f"{name} min"] = envelope.minimum
    return DeckAcceleration(
        peak=float(np.max(np.abs(counted))),
        peak_unfiltered=float(np.max(np.abs(unfiltered))),
        cutoff_frequency=cutoff,
    )


def _metadata(
    scenario: Scenario,
    train_run: TrainRun,
    response: BridgeResponse | ModalResponse | ImportedResponse,
    load_model: str,
    cutoff: float,
) -> dict[str, object]:
    return {
        "railbridge": __version__,
        "exudyn": response.metadata.get("exudyn_version"),
        "load_model": load_model,
        "bridge_model": (
            "fe (a chain of decks: each deck's beam)"
            if isinstance(response, ChainResponse)
            else "imported modes"
            if isinstance(scenario.bridge, ImportedBridge)
            else scenario.passage.bridge_model
        ),
        "scenario": scenario.describe(),
        "scenario_file_sha256": file_hash(scenario.path) if scenario.path else None,
        "bridge_time_step_s": response.time_step,
        "car_time_step_s": train_run.time_step,
        "car_simulations": train_run.number_of_simulations,
        "acceleration_cutoff_hz": cutoff,
        "solver": response.metadata,
        "train_position": "track position of the first car's centre [m]",
    }


def _named_result(
    train_run: TrainRun,
    moving: MovingLoads,
    response: BridgeResponse | ModalResponse | ImportedResponse,
    load_model: str,
    histories: dict[str, np.ndarray],
    along: dict[str, np.ndarray],
    metadata: dict[str, object],
    units: dict[str, str] | None = None,
) -> Result:
    front = load_points(train_run.train.vehicle, load_model, "centre").x[0]
    head = moving.position[:, 0] - front
    units = {**units_of(ALL_HISTORIES), **(units or {})}
    return Result(
        time=response.time,
        train_position=head[: response.time.size] if head.size >= response.time.size else head,
        histories=histories,
        units={name: units[name] for name in histories},
        envelopes=along,
        metadata=metadata,
    )


def _imported_result(
    scenario: Scenario,
    train_run: TrainRun,
    moving: MovingLoads,
    response: ImportedResponse,
    load_model: str,
) -> tuple[Result, DeckAcceleration]:
    """The passage on imported modes: the histories the modes file carries, the deck's
    displacement and acceleration along its stations (the file's line), the train's part."""
    modes = response.modes
    cutoff = modes.counting_frequency
    histories = imported_histories(response, ALL_HISTORIES, acceleration_cutoff=cutoff)
    stations = modes.stations[(modes.stations >= 0.0) & (modes.stations <= modes.span_length)]
    shapes = modes.shape("vertical", stations)
    unfiltered = response.accelerations @ shapes.T
    counted = low_pass(unfiltered, response.time_step, cutoff)
    fields = {
        "vertical displacement": response.coordinates @ shapes.T,
        "vertical acceleration": counted,
    }
    along: dict[str, np.ndarray] = {"x": stations}
    deck = _along(along, fields, counted, unfiltered, cutoff)
    metadata = _metadata(scenario, train_run, response, load_model, cutoff)
    bridge = scenario.bridge
    metadata["imported_modes"] = {
        "file": bridge.modes.file,
        "sha256": bridge.modes_sha256,
        "modes": modes.number_of_modes,
        "damping_ratios": bridge.damping_ratios.tolist(),
        "histories": "the train's part (the deck's own weight is not in the modes)",
        "not_carried": [item.name for item in ALL_HISTORIES if item.name not in histories],
    }
    # and every section force and reaction the file names, under its own name
    extra = file_histories(response)
    metadata["imported_modes"]["file_results"] = list(extra)
    histories.update({name: values for name, (values, _) in extra.items()})
    units = {name: unit for name, (_, unit) in extra.items()}
    result = _named_result(
        train_run, moving, response, load_model, histories, along, metadata, units
    )
    return result, deck


def _chain_result(
    scenario: Scenario,
    train_run: TrainRun,
    moving: MovingLoads,
    response: ChainResponse,
    load_model: str,
) -> tuple[Result, DeckAcceleration]:
    """The FE passage over a chain of decks: every deck's sections and bearings under the modal
    chain's names, the deck's displacement and acceleration at every deck's nodes (counted to
    the chain's counting frequency), the train's part."""
    cutoff = scenario.bridge.deck.counting_frequency
    stations, displacement, unfiltered = response.along()
    counted = low_pass(unfiltered, response.time_step, cutoff)
    fields = {"vertical displacement": displacement, "vertical acceleration": counted}
    along: dict[str, np.ndarray] = {"x": stations}
    deck = _along(along, fields, counted, unfiltered, cutoff)
    metadata = _metadata(scenario, train_run, response, load_model, cutoff)
    named = response.histories()
    metadata["chain"] = {
        "method": response.metadata["method"],
        "decks": response.metadata["decks"],
        "histories": "the train's part (as the modal chain's)",
        "file_results": list(named),
    }
    histories = {name: values for name, (values, _) in named.items()}
    units = {name: unit for name, (_, unit) in named.items()}
    result = _named_result(
        train_run, moving, response, load_model, histories, along, metadata, units
    )
    return result, deck


def _moving_loads(
    scenario: Scenario, train_run: TrainRun, load_model: str, step: float
) -> MovingLoads:
    passage = scenario.passage
    return passage_loads(
        train_run,
        span_length=scenario.bridge.geometry.span_length,
        track_eccentricity=scenario.bridge.geometry.track_eccentricity,
        load_model=load_model,
        load_height=passage.load_height,
        time_step=step,
        time_after=passage.time_after,
    )


def _passage(
    scenario: Scenario,
    train_run: TrainRun,
    beam: BeamModel | None,
    modes: BeamModes | ImportedModes,
    damping: RayleighDamping | None,
    step: float,
    load_model: str,
    note: _Notes,
    envelopes: bool,
    keep_response: bool = True,
    moving: MovingLoads | None = None,
) -> Passage:
    if moving is None:
        moving = _moving_loads(scenario, train_run, load_model, step)
    note(
        f"bridge passage: {moving.number_of_times - 1} steps of {step:.3g} s, "
        f"{moving.number_of_loads} moving loads ({load_model}, "
        f"{scenario.passage.load_scheme}) ..."
    )
    response = _solve_bridge(scenario, beam, moving, step, damping)
    # the comparison passage (no response kept) is read for its histories only: no deck
    # acceleration along the span either
    result, deck = _result(
        scenario,
        train_run,
        moving,
        response,
        damping,
        modes,
        load_model,
        envelopes,
        histories_only=not keep_response,
    )
    return Passage(load_model, moving, response if keep_response else None, result, deck)


def _coupled_passage(
    scenario: Scenario,
    train_run: TrainRun,
    uncoupled: Passage,
    beam: BeamModel | None,
    modes: BeamModes | ImportedModes,
    damping: RayleighDamping | None,
    step: float,
    envelopes: bool,
) -> tuple[Coupling, Passage]:
    """The cars on the deflecting deck, from the uncoupled passage (same load model, bridge
    model and steps)."""
    load_model = uncoupled.load_model
    loads: list[MovingLoads] = []

    def solve(run: TrainRun) -> BridgeResponse | ModalResponse:
        loads[:] = [_moving_loads(scenario, run, load_model, step)]
        return _solve_bridge(scenario, beam, loads[0], step, damping)

    coarse_solve = None
    if scenario.passage.bridge_model == "fe" and beam is not None:
        # the iteration first converges on the modal bridge of the same beam (its solves are a
        # tenth of the FE one's), then goes on with the FE bridge from there
        modal = dataclasses.replace(
            scenario, passage=dataclasses.replace(scenario.passage, bridge_model="modal")
        )

        def coarse_solve(run: TrainRun) -> BridgeResponse | ModalResponse:
            moving = _moving_loads(scenario, run, load_model, step)
            return _solve_bridge(modal, beam, moving, step, damping)

    geometry = scenario.bridge.geometry
    coupling = couple_train(
        train_run,
        uncoupled.response,
        solve,
        head=uncoupled.result.train_position,  # the first car's centre at the bridge's steps
        eccentricity=geometry.track_eccentricity,
        height=scenario.passage.load_height,
        coarse_solve=coarse_solve,
    )
    result, deck = _result(
        scenario,
        coupling.train_run,
        loads[0],
        coupling.response,
        damping,
        modes,
        load_model,
        envelopes,
    )
    tensile = {k: v for k, v in coupling.unloading().items() if v["tensile"]}
    if tensile:
        warnings.warn(
            f"scenario {scenario.meta.name!r}, coupled: the contact force would become tensile "
            "(contact is assumed never lost) at "
            + "; ".join(
                f"{name} of car {row['car']}, {row['time_s']:.3f} s into its run, track "
                f"position {row['wheel_position_m']:.2f} m"
                for name, row in tensile.items()
            ),
            RailbridgeWarning,
            stacklevel=3,
        )
    result.metadata["interaction"] = {
        "method": "coupled, by iteration on the deck's motion under the wheels",
        "iterations": coupling.iterations,
        "residuals": list(coupling.residuals),
        "modal_bridge_iterations_first": coupling.coarse_iterations,
        "tolerance": coupling.tolerance,
    }
    return coupling, Passage(load_model, loads[0], coupling.response, result, deck)


class _Notes:
    """A run's progress lines, with the wall time since it started: to the logger and to an
    optional callable."""

    def __init__(self, progress: Progress | None) -> None:
        self.progress = progress
        self.started = clock.perf_counter()

    def __call__(self, message: str, *, timed: bool = False) -> None:
        if timed:
            message = f"{message}, {clock.perf_counter() - self.started:.2f} s"
        logger.info(message)
        if self.progress is not None:
            self.progress(message)


def _check_time_step(scenario: Scenario) -> None:
    span = scenario.bridge.geometry.span_length
    passage_time = (scenario.train.length + span) / scenario.conditions.speed
    fixed_step = scenario.passage.time_step
    if fixed_step is not None and fixed_step > passage_time / MINIMUM_PASSAGE_STEPS:
        raise ParameterError(
            f"passage.time_step = {fixed_step:g} s leaves fewer than {MINIMUM_PASSAGE_STEPS} "
            f"steps for the {passage_time:.3g} s passage [s]"
        )


def run_scenario(
    scenario: Scenario,
    *,
    progress: Progress | None = None,
    compare_load_models: bool = False,
    comparison_bridge_model: str | None = None,
    envelopes: bool = True,
) -> ScenarioRun:
    """Run a scenario end to end: the cars, the passage, the results, the assessment.

    Parameters
    ----------
    scenario : Scenario
        From :func:`railbridge.scenario.load_scenario`.
    progress : callable, optional
        Also receives each stage's progress line (they go to the ``railbridge.analysis``
        logger in any case).
    compare_load_models : bool
        Also solve the bridge under the other load model (condensed or wheel by wheel), from the
        same car runs, for :meth:`ScenarioRun.load_model_difference`.
    comparison_bridge_model : {"fe", "modal"} or None
        The bridge model of that comparison; None: the scenario's own (``passage.bridge_model``).
        On another one than the scenario's, both load models run on it (the scenario's own
        again, :attr:`ScenarioRun.comparison_base`), so that their difference is the load
        model's alone. ``"modal"`` beside an FE run: the beam's modes to the cutoff with the
        static correction (on the paper's three scenarios, every maximum of both load models
        within 0.11 % of the FE bridge's peak, the relative differences within 0.1 percentage
        points: tests/test_load_model_comparison.py), in a fifth of the FE passage's time. An
        imported deck runs on its modes whatever the choice.
    envelopes : bool
        Compute the envelopes of the section forces and the deflection along the span (the
        deck acceleration's is always computed: its peak is checked); studies leave them out.
    """
    note = _Notes(progress)
    if comparison_bridge_model is not None:
        choice("comparison_bridge_model", comparison_bridge_model, BRIDGE_MODELS)
    _check_time_step(scenario)
    check_interaction(
        scenario.passage, scenario.vehicle_run, where=f"scenario {scenario.meta.name!r}"
    )
    if chain_fe(scenario) and scenario.passage.interaction == "coupled":
        raise ParameterError(
            f"scenario {scenario.meta.name!r}: [passage] interaction = 'coupled' on a chain of "
            "decks runs on the chain's modes: set bridge_model = 'modal' (the FE model of a "
            "chain is uncoupled only)"
        )
    bridge = scenario.bridge
    load_model = scenario.passage.load_model
    coupled = scenario.passage.interaction == "coupled"
    # the coupled cars feel the deck under every wheel: their runs cover the wheels' positions
    narrow = load_model == "condensed" and not compare_load_models and not coupled
    extent = "centre" if narrow else "wheels"
    check_budget(scenario, where=f"scenario {scenario.meta.name!r}", extent=extent)
    note(f"cars on the rigid deck: {scenario.train.number_of_cars} cars ...")
    train_run = run_train(
        scenario.train,
        scenario.irregularities,
        speed=scenario.conditions.speed,
        span_length=bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
        options=scenario.vehicle_run,
        extent=extent,
    )
    note(
        f"  {train_run.number_of_simulations} simulation(s), step {train_run.time_step:.3g} s",
        timed=True,
    )
    beam: BeamModel | None = None
    damping: RayleighDamping | None = None
    modes: BeamModes | ImportedModes
    if isinstance(bridge, ImportedBridge):
        modes = bridge.deck  # damped mode by mode (ImportedBridge.damping_ratios)
    else:
        beam = beam_model(bridge)
        modes = beam_modes(beam, NUMBER_OF_BRIDGE_MODES)
        damping = bridge_rayleigh(bridge, modes)
    step = scenario.passage.time_step or bridge_time_step(modes, train_run.time_step)
    other = "wheels" if load_model == "condensed" else "condensed"
    compared_on = comparison_bridge_model or scenario.passage.bridge_model
    comparison_scenario = dataclasses.replace(
        scenario, passage=dataclasses.replace(scenario.passage, bridge_model=compared_on)
    )
    # the scenario's own load model again when the comparison's bridge model is another one
    # (a deck of imported modes runs on them in either; a chain of beam decks does not)
    rerun = compared_on != scenario.passage.bridge_model and (
        beam is not None or chain_fe(scenario) or chain_fe(comparison_scenario)
    )

    own_loads: list[tuple[TrainRun, MovingLoads]] = []

    def moving_loads(run: TrainRun, model: str) -> MovingLoads:
        """A load model's loads of a run; the scenario's own computed once a run: its passage
        on the comparison's bridge model and its own passage take the same (bridge models
        do not change a passage's loads)."""
        if model != load_model:
            return _moving_loads(scenario, run, model, step)
        for known, loads in own_loads:
            if known is run:
                return loads
        loads = _moving_loads(scenario, run, model, step)
        own_loads.append((run, loads))
        return loads

    def comparison(run: TrainRun, model: str) -> Passage:
        note(f"the {'other ' if model == other else ''}load model ({model}, {compared_on}) ...")
        passage = _passage(
            comparison_scenario,
            run,
            beam,
            modes,
            damping,
            step,
            model,
            note,
            False,
            False,
            moving=moving_loads(run, model),
        )
        note("  done", timed=True)
        # its result alone: the loads are the largest part of it (23 MB for the paper's wheels)
        return dataclasses.replace(passage, moving_loads=None)

    def comparisons(run: TrainRun) -> tuple[Passage, Passage | None]:
        """The other load model's passage, and the scenario's own on the comparison's bridge
        model when that is another one (``ScenarioRun.alternative``, ``comparison_base``)."""
        return comparison(run, other), comparison(run, load_model) if rerun else None

    alternative = comparison_base = None
    if compare_load_models and not coupled:
        # first: its temporaries (the other load model's loads, the deck's fields) are freed
        # before the main passage's response, which the run keeps, is made
        alternative, comparison_base = comparisons(train_run)
    # coupled, this first (uncoupled) passage is reported by its maxima: no envelopes for it
    passage = _passage(
        scenario,
        train_run,
        beam,
        modes,
        damping,
        step,
        load_model,
        note,
        envelopes and not coupled,
        moving=moving_loads(train_run, load_model),
    )
    own_loads.clear()  # the passage holds them
    note("  done", timed=True)
    uncoupled = coupling = uncoupled_carbody = None
    if coupled:
        note("the cars on the deflecting deck (coupled, by iteration) ...")
        uncoupled_carbody = carbody_acceleration(train_run)
        coupling, coupled_passage = _coupled_passage(
            scenario, train_run, passage, beam, modes, damping, step, envelopes
        )
        uncoupled = dataclasses.replace(passage, response=None)
        passage, train_run = coupled_passage, coupling.train_run
        residual = coupling.residuals[-1]
        note(f"  converged in {coupling.iterations} iterations ({residual:.1e})", timed=True)
    if compare_load_models and coupled:  # the coupled cars' loads
        alternative, comparison_base = comparisons(train_run)
    carbody = carbody_acceleration(train_run)
    assessment = assess_passage(
        scenario,
        passage.result.histories,
        deck_acceleration=passage.deck_acceleration,
        carbody_acceleration=carbody,
        span_deflections=span_deflections(bridge, beam, passage.response),
    )
    note("assessment done", timed=True)
    return ScenarioRun(
        scenario=scenario,
        train_run=train_run,
        beam=beam,
        bridge_modes=modes,
        damping=damping,
        vehicle_modes=vehicle_modes(
            scenario.train.vehicle,
            gravity=scenario.conditions.gravity,
            gravity_stiffness=scenario.vehicle_run.gravity_stiffness,
        ),
        carbody_acceleration=carbody,
        passage=passage,
        assessment=assessment,
        alternative=alternative,
        comparison_base=comparison_base,
        uncoupled=uncoupled,
        coupling=coupling,
        uncoupled_carbody_acceleration=uncoupled_carbody,
    )


def assess(run: ScenarioRun) -> Assessment:
    """A run's assessment against its code (deprecated: :func:`run_scenario` computes it, read
    ``run.assessment``)."""
    warnings.warn(
        "railbridge.assess(run) is deprecated and will be removed after 0.2: run_scenario "
        "computes the assessment, read run.assessment",
        DeprecationWarning,
        stacklevel=2,
    )
    return run.assessment
