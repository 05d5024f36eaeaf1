"""The full chain of a scenario: cars on the rigid deck, their loads over the bridge, the results
judged against the code.

Orchestration only (the physics lives in the modules it calls). :func:`run_scenario` unpacks the
scenario once and hands each stage what it needs; a stage takes what the one before produced and
never reaches back:

1. ``_checked_extent``: what the run cannot do is refused (a fixed step leaving too few steps,
   the coupled interaction where it does not apply, a run over the memory budget:
   :func:`railbridge.budget.estimate_run`);
2. :func:`railbridge.vehicles.train_run.run_train`: every distinct car excitation on the rigid
   deck;
3. ``_deck``: the deck's beam, modes, damping and time step, gathered once for every passage;
4. :func:`railbridge.loads.load_models.passage_loads`: the cars' loads as
   :class:`~railbridge.loads.moving_loads.MovingLoads` on the bridge's time grid, in the
   scenario's load model (and, when asked, the other one);
5. :func:`railbridge.bridge.passage.solve_passage` (or the modal passage, a modes file's, a
   chain's): the deck's response, the same API on every bridge model
   (:class:`railbridge.bridge.response.DeckResponse`);
6. the reported histories (:mod:`railbridge.quantities`), envelopes along the span, the peak
   deck acceleration;
7. :func:`railbridge.assessment.assess.assess_passage`: the quasi-static design, the dynamic
   amplification and the design checks.

With ``[passage] interaction = "coupled"`` stages 2-6 run once uncoupled (the paper's method),
and then the cars ride on the deflecting deck: :func:`railbridge.interaction.iteration.couple_train`
iterates stages 4-5 on the deck's motion under the wheels until it converges; the run keeps
both passages and compares them (:meth:`ScenarioRun.interaction_difference`).

The deck's beam, modes and the vehicle's modes are computed once per bridge and vehicle in a
process (:func:`railbridge.bridge.beam_model`, :func:`railbridge.bridge.beam_modes`,
:func:`railbridge.vehicles.modes.vehicle_modes` keep them), so the runs of a study reuse them.

Bridge time step: unless the scenario fixes it, the largest multiple of the cars' step that puts
twenty steps on a period of the highest bridge frequency of interest, max(30 Hz, 1.5 f_1, f_3)
(EN 1990 A2.4.4.2.1).
"""

from __future__ import annotations

import copy
import dataclasses
import logging
import time as clock
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from .arguments import choice
from .assessment.assess import Assessment, assess_passage
from .bridge.beam import BeamModel, beam_model
from .bridge.chain import solve_chain_passage
from .bridge.damping import RayleighDamping, bridge_rayleigh
from .bridge.imported import ImportedBridge, ImportedModes
from .bridge.imported_passage import solve_imported_passage
from .bridge.modal_passage import solve_modal_passage
from .bridge.modes import BeamModes, beam_modes, resolving_step
from .bridge.parameters import Bridge
from .bridge.passage import solve_passage
from .bridge.response import DeckResponse
from .bridge.sections import SECTION_FORCES, Readings, quantity_histories, quantity_readings
from .budget import check_estimate, estimate_run
from .codes.en1990 import en1990_acceleration_frequency
from .errors import ParameterError, RailbridgeWarning
from .interaction.iteration import Coupling, couple_train
from .loads.load_models import load_points, passage_loads
from .loads.moving_loads import MovingLoads
from .quantities import ALL_HISTORIES, TABLE4, DeckAcceleration, units_of
from .results import Result, file_hash
from .results import envelopes as envelopes_of
from .scenario import BRIDGE_MODELS, PassageOptions, Scenario, check_interaction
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
    response : DeckResponse or None
        The deck's full response (:mod:`railbridge.bridge.response`: the same API on every
        bridge model); None for the comparison passage: the response of the FE bridge holds a
        (steps x DOFs) history, 25 MB on the paper's case.
    result : Result
        The reported histories (:mod:`railbridge.quantities`), envelopes and provenance.
    deck_acceleration : DeckAcceleration or None
        The peak vertical deck acceleration over the span; None for the comparison passage on
        the FE or the modal beam (its Table 4 maxima are what is compared).
    """

    load_model: str
    moving_loads: MovingLoads | None
    response: DeckResponse | None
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
    def response(self) -> DeckResponse:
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


@dataclass(frozen=True)
class _Deck:
    """The deck every passage of a run is solved on, and how: handed whole to each passage
    stage, which takes what it needs from it.

    Parameters
    ----------
    bridge : Bridge or ImportedBridge
    beam : BeamModel or None
        Its beam; None for a deck of imported modes.
    modes : BeamModes or ImportedModes
        Its lowest modes, or the modes file's.
    damping : RayleighDamping or None
        Its Rayleigh damping; None for imported modes (damped mode by mode).
    options : PassageOptions
        The scenario's ``[passage]`` table (the bridge model, the load scheme, height, ...).
    gravity : float
        [m/s^2].
    step : float
        The bridge's time step [s].
    """

    bridge: Bridge | ImportedBridge
    beam: BeamModel | None
    modes: BeamModes | ImportedModes
    damping: RayleighDamping | None
    options: PassageOptions
    gravity: float
    step: float

    @property
    def chain_fe(self) -> bool:
        """Whether the deck is a chain of beam decks run in the FE model (each deck's beam,
        :mod:`railbridge.bridge.chain`); the modal model of a chain, and a chain holding a
        modes deck, run on the chain's merged modes."""
        return (
            isinstance(self.bridge, ImportedBridge)
            and bool(self.bridge.chain_decks)
            and self.options.bridge_model == "fe"
        )

    @property
    def model_name(self) -> str:
        """The bridge model its passages run on, in words (the results' metadata)."""
        if self.chain_fe:
            return "fe (a chain of decks: each deck's beam)"
        if isinstance(self.bridge, ImportedBridge):
            return "imported modes"
        return self.options.bridge_model

    def on(self, bridge_model: str) -> _Deck:
        """The same deck on another bridge model (``"fe"`` or ``"modal"``)."""
        return dataclasses.replace(
            self, options=dataclasses.replace(self.options, bridge_model=bridge_model)
        )


def _deck(
    bridge: Bridge | ImportedBridge, options: PassageOptions, gravity: float, car_step: float
) -> _Deck:
    """The deck's beam, modes, damping and time step (the options' step, else
    :func:`bridge_time_step` on the cars' step ``car_step`` [s])."""
    beam: BeamModel | None = None
    damping: RayleighDamping | None = None
    modes: BeamModes | ImportedModes
    if isinstance(bridge, ImportedBridge):
        modes = bridge.deck  # damped mode by mode (ImportedBridge.damping_ratios)
    else:
        beam = beam_model(bridge)
        modes = beam_modes(beam, NUMBER_OF_BRIDGE_MODES)
        damping = bridge_rayleigh(bridge, modes)
    step = options.time_step or bridge_time_step(modes, car_step)
    return _Deck(bridge, beam, modes, damping, options, gravity, step)


@dataclass(frozen=True)
class _Provenance:
    """What every passage's result metadata tells of the scenario, gathered once.

    Parameters
    ----------
    name : str
        The scenario's name.
    description : dict
        Its inputs as plain data (:meth:`railbridge.scenario.Scenario.describe`).
    file_sha256 : str or None
        Its file's SHA-256.
    """

    name: str
    description: dict[str, Any]
    file_sha256: str | None

    @classmethod
    def of(cls, scenario: Scenario) -> _Provenance:
        """The scenario's name, description and file hash."""
        path = scenario.path
        return cls(scenario.meta.name, scenario.describe(), file_hash(path) if path else None)

    def describe(self, options: PassageOptions) -> dict[str, Any]:
        """The scenario's description, with the ``[passage]`` options a passage ran with."""
        return {**copy.deepcopy(self.description), "passage": dataclasses.asdict(options)}


def _moving_loads(deck: _Deck, train_run: TrainRun, load_model: str) -> MovingLoads:
    """The cars' loads in ``load_model`` on the deck's time grid."""
    return passage_loads(
        train_run,
        span_length=deck.bridge.geometry.span_length,
        track_eccentricity=deck.bridge.geometry.track_eccentricity,
        load_model=load_model,
        load_height=deck.options.load_height,
        time_step=deck.step,
        time_after=deck.options.time_after,
    )


def _solve_bridge(deck: _Deck, moving: MovingLoads) -> DeckResponse:
    """The deck's response to the moving loads, on its bridge model."""
    options, bridge = deck.options, deck.bridge
    if deck.chain_fe:
        return solve_chain_passage(
            bridge.chain_decks, moving, deck.step, scheme=options.load_scheme
        )
    if isinstance(bridge, ImportedBridge):
        return solve_imported_passage(
            bridge.deck, moving, deck.step, damping_ratios=bridge.damping_ratios
        )
    common = {"scheme": options.load_scheme, "damping": deck.damping, "gravity": deck.gravity}
    if options.bridge_model == "modal":
        return solve_modal_passage(
            deck.beam,
            moving,
            deck.step,
            cutoff_frequency=options.cutoff_frequency,
            integrator=options.modal_integrator,
            **common,
        )
    return solve_passage(deck.beam, moving, deck.step, **common)


def span_deflections(
    bridge: Bridge | ImportedBridge,
    response: DeckResponse,
    *,
    single: bool = False,
) -> list[tuple[np.ndarray, float]] | None:
    """For a deck of several spans: each span's middle's vertical deflection, the train's part
    (less its value at the first step, when the train is off the deck), with the span's length
    [m]; None for one span (its mid-span history is Table 4's) unless ``single``."""
    supports = bridge.geometry.support_positions
    if len(supports) < 3 and not single:
        return None
    middles = [(a + b) / 2 for a, b in zip(supports[:-1], supports[1:], strict=True)]
    values = response.displacement_at(middles)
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
    deck: _Deck,
    provenance: _Provenance,
    train_run: TrainRun,
    moving: MovingLoads,
    response: DeckResponse,
    load_model: str,
    envelopes: bool,
    histories_only: bool = False,
) -> tuple[Result, DeckAcceleration | None]:
    """The reported histories, envelopes and provenance of a passage, and its deck acceleration;
    with ``histories_only`` (the comparison passage on the FE or the modal beam) the histories
    alone: no envelopes, and None for the deck acceleration along the span."""
    passage = _PassageRecord(deck, provenance, train_run, moving, response, load_model)
    if deck.beam is None:  # a modes file, or a chain of FE decks
        return _file_result(passage)
    return _beam_result(passage, envelopes and not histories_only, histories_only)


@dataclass(frozen=True)
class _PassageRecord:
    """A solved passage, what its result is made of."""

    deck: _Deck
    provenance: _Provenance
    train_run: TrainRun
    moving: MovingLoads
    response: DeckResponse
    load_model: str

    def metadata(self, cutoff: float) -> dict[str, object]:
        """The result's provenance: versions, the scenario, the steps, the solver's settings."""
        response, train_run = self.response, self.train_run
        return {
            "railbridge": __version__,
            "exudyn": response.metadata.get("exudyn_version"),
            "load_model": self.load_model,
            "bridge_model": self.deck.model_name,
            "scenario": self.provenance.describe(self.deck.options),
            "scenario_file_sha256": self.provenance.file_sha256,
            "bridge_time_step_s": response.time_step,
            "car_time_step_s": train_run.time_step,
            "car_simulations": train_run.number_of_simulations,
            "acceleration_cutoff_hz": cutoff,
            "solver": response.metadata,
            "train_position": "track position of the first car's centre [m]",
        }

    def result(
        self,
        histories: dict[str, np.ndarray],
        along: dict[str, np.ndarray],
        metadata: dict[str, object],
        units: dict[str, str] | None = None,
    ) -> Result:
        """The named result: the histories at the response's times, with the first car's
        centre along the track beside them."""
        front = load_points(self.train_run.train.vehicle, self.load_model, "centre").x[0]
        head = self.moving.position[:, 0] - front
        time = self.response.time
        units = {**units_of(ALL_HISTORIES), **(units or {})}
        return Result(
            time=time,
            train_position=head[: time.size] if head.size >= time.size else head,
            histories=histories,
            units={name: units[name] for name in histories},
            envelopes=along,
            metadata=metadata,
        )


def _beam_readings(model: BeamModel, histories_only: bool, envelopes: bool) -> Readings:
    """Everything a passage on our beam reports, as one set of readings (one pass over the
    response): the reported histories, then (unless ``histories_only``) the acceleration at
    every node, then (with ``envelopes``) the envelopes' section forces and deflection."""
    nodes_x = model.node_positions
    parts = [quantity_readings(model, ALL_HISTORIES)]
    if not histories_only:
        parts.append(Readings.accelerations(model, nodes_x))
    if envelopes:
        parts += [
            Readings.sections(model, nodes_x, components=ENVELOPE_FORCES),
            Readings.displacements(model, nodes_x, "uz"),
        ]
    return Readings.join(parts)


def _beam_result(
    passage: _PassageRecord, envelopes: bool, histories_only: bool
) -> tuple[Result, DeckAcceleration | None]:
    """The passage on our beam (FE or modal): every reported history, and (unless
    ``histories_only``) the deck acceleration along the span, counted and not, and the
    envelopes (with ``envelopes``)."""
    deck, response = passage.deck, passage.response
    model = deck.beam
    cutoff = counting_frequency(deck.modes)
    values = response.read(_beam_readings(model, histories_only, envelopes))
    count, n = len(ALL_HISTORIES), model.node_positions.size
    histories = quantity_histories(
        values[:, :count], ALL_HISTORIES, time_step=response.time_step, acceleration_cutoff=cutoff
    )
    metadata = passage.metadata(cutoff)
    metadata["rayleigh"] = {"alpha_1_s": deck.damping.alpha, "beta_s": deck.damping.beta}
    along: dict[str, np.ndarray] = {"x": model.node_positions}
    if histories_only:
        return passage.result(histories, along, metadata), None
    unfiltered = values[:, count : count + n]
    counted = low_pass(unfiltered, response.time_step, cutoff)
    fields = {"vertical acceleration": counted}
    if envelopes:
        forces = values[:, count + n : count + n + len(ENVELOPE_FORCES) * n]
        for k, (name, _) in enumerate(ENVELOPE_FIELDS[: len(ENVELOPE_FORCES)]):
            fields[name] = forces[:, k :: len(ENVELOPE_FORCES)]
        fields["vertical displacement"] = values[:, count + n + len(ENVELOPE_FORCES) * n :]
    deck_acceleration = _along(along, fields, counted, unfiltered, cutoff)
    return passage.result(histories, along, metadata), deck_acceleration


def _file_result(passage: _PassageRecord) -> tuple[Result, DeckAcceleration]:
    """The passage on a modes file or a chain of FE decks: the reported quantities the response
    carries, then every result it names (a file's sections and reactions, each deck's of a
    chain), the deck's displacement and acceleration along its stations (counted to the deck's
    counting frequency), the train's part."""
    response = passage.response
    cutoff = counting_frequency(passage.deck.modes)
    histories = response.quantity_histories(ALL_HISTORIES, acceleration_cutoff=cutoff)
    stations, displacement, unfiltered = response.along()
    counted = low_pass(unfiltered, response.time_step, cutoff)
    fields = {"vertical displacement": displacement, "vertical acceleration": counted}
    along: dict[str, np.ndarray] = {"x": stations}
    deck_acceleration = _along(along, fields, counted, unfiltered, cutoff)
    named = response.named_histories()
    metadata = passage.metadata(cutoff)
    key, about = _file_provenance(passage.deck, response, histories)
    metadata[key] = {**about, "file_results": list(named)}
    histories.update({name: values for name, (values, _) in named.items()})
    units = {name: unit for name, (_, unit) in named.items()}
    return passage.result(histories, along, metadata, units), deck_acceleration


def _file_provenance(
    deck: _Deck, response: DeckResponse, histories: dict[str, np.ndarray]
) -> tuple[str, dict[str, object]]:
    """The metadata's entry of a passage on a modes file (``"imported_modes"``) or a chain of FE
    decks (``"chain"``): where the modes or the decks come from, what is reported."""
    bridge = deck.bridge
    if deck.chain_fe:
        return "chain", {
            "method": response.metadata["method"],
            "decks": response.metadata["decks"],
            "histories": "the train's part (as the modal chain's)",
        }
    return "imported_modes", {
        "file": bridge.modes.file,
        "sha256": bridge.modes_sha256,
        "modes": bridge.deck.number_of_modes,
        "damping_ratios": bridge.damping_ratios.tolist(),
        "histories": "the train's part (the deck's own weight is not in the modes)",
        "not_carried": [item.name for item in ALL_HISTORIES if item.name not in histories],
    }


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


def _coupled_passage(
    deck: _Deck,
    provenance: _Provenance,
    train_run: TrainRun,
    uncoupled: Passage,
    envelopes: bool,
) -> tuple[Coupling, Passage]:
    """The cars on the deflecting deck, from the uncoupled passage (same load model, bridge
    model and steps): the iteration, then the coupled passage's result."""
    load_model = uncoupled.load_model
    loads: list[MovingLoads] = []

    def solve(run: TrainRun) -> DeckResponse:
        loads[:] = [_moving_loads(deck, run, load_model)]
        return _solve_bridge(deck, loads[0])

    coarse_solve = None
    if deck.options.bridge_model == "fe" and deck.beam is not None:
        # the iteration first converges on the modal bridge of the same beam (its solves are a
        # tenth of the FE one's), then goes on with the FE bridge from there
        def coarse_solve(run: TrainRun) -> DeckResponse:
            return _solve_bridge(deck.on("modal"), _moving_loads(deck, run, load_model))

    coupling = couple_train(
        train_run,
        uncoupled.response,
        solve,
        head=uncoupled.result.train_position,  # the first car's centre at the bridge's steps
        eccentricity=deck.bridge.geometry.track_eccentricity,
        height=deck.options.load_height,
        coarse_solve=coarse_solve,
    )
    record = (deck, provenance, coupling.train_run, loads[0], coupling.response, load_model)
    result, deck_acceleration = _result(*record, envelopes)
    _warn_tensile(provenance.name, coupling)
    result.metadata["interaction"] = {
        "method": "coupled, by iteration on the deck's motion under the wheels",
        "iterations": coupling.iterations,
        "residuals": list(coupling.residuals),
        "modal_bridge_iterations_first": coupling.coarse_iterations,
        "tolerance": coupling.tolerance,
    }
    passage = Passage(load_model, loads[0], coupling.response, result, deck_acceleration)
    return coupling, passage


def _warn_tensile(name: str, coupling: Coupling) -> None:
    """Warn of every wheel whose contact force the coupled passage would make tensile."""
    tensile = {k: v for k, v in coupling.unloading().items() if v["tensile"]}
    if tensile:
        warnings.warn(
            f"scenario {name!r}, coupled: the contact force would become tensile "
            "(contact is assumed never lost) at "
            + "; ".join(
                f"{wheel} of car {row['car']}, {row['time_s']:.3f} s into its run, track "
                f"position {row['wheel_position_m']:.2f} m"
                for wheel, row in tensile.items()
            ),
            RailbridgeWarning,
            stacklevel=5,
        )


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


class _Passages:
    """The passages of one run on one deck: the scenario's own load model, the other one and
    the comparison's bridge model, the scenario's own loads built once per car run.

    Parameters
    ----------
    deck : _Deck
    provenance : _Provenance
    note : _Notes
    compared_on : {"fe", "modal"}
        The bridge model of the load models' comparison.
    """

    def __init__(
        self, deck: _Deck, provenance: _Provenance, note: _Notes, compared_on: str
    ) -> None:
        self.deck, self.provenance, self.note = deck, provenance, note
        self.load_model = deck.options.load_model
        self.other = "wheels" if self.load_model == "condensed" else "condensed"
        self.compared = deck.on(compared_on)
        # the scenario's own load model again when the comparison's bridge model is another one
        # (a deck of imported modes runs on them in either; a chain of beam decks does not)
        self.rerun = compared_on != deck.options.bridge_model and (
            deck.beam is not None or deck.chain_fe or self.compared.chain_fe
        )
        self.own_loads: list[tuple[TrainRun, MovingLoads]] = []

    def loads(self, run: TrainRun, model: str) -> MovingLoads:
        """A load model's loads of a run; the scenario's own computed once a run: its passage
        on the comparison's bridge model and its own passage take the same (bridge models
        do not change a passage's loads)."""
        if model != self.load_model:
            return _moving_loads(self.deck, run, model)
        for known, loads in self.own_loads:
            if known is run:
                return loads
        loads = _moving_loads(self.deck, run, model)
        self.own_loads.append((run, loads))
        return loads

    def passage(
        self, deck: _Deck, run: TrainRun, load_model: str, *, envelopes: bool, kept: bool
    ) -> Passage:
        """One load model's passage on ``deck``: the loads, the deck's response, the result;
        without ``kept`` (a comparison) its histories alone, the response not kept."""
        moving = self.loads(run, load_model)
        self.note(
            f"bridge passage: {moving.number_of_times - 1} steps of {deck.step:.3g} s, "
            f"{moving.number_of_loads} moving loads ({load_model}, "
            f"{deck.options.load_scheme}) ..."
        )
        response = _solve_bridge(deck, moving)
        # the comparison passage is read for its histories only: no deck acceleration along
        # the span either
        record = (deck, self.provenance, run, moving, response, load_model)
        result, deck_acceleration = _result(*record, envelopes, histories_only=not kept)
        return Passage(load_model, moving, response if kept else None, result, deck_acceleration)

    def main(self, run: TrainRun, envelopes: bool) -> Passage:
        """The scenario's own passage (its response kept)."""
        passage = self.passage(self.deck, run, self.load_model, envelopes=envelopes, kept=True)
        self.own_loads.clear()  # the passage holds them
        self.note("  done", timed=True)
        return passage

    def comparison(self, run: TrainRun, model: str) -> Passage:
        """A load model's passage on the comparison's bridge model, its result alone (the loads
        are the largest part of it: 23 MB for the paper's wheels)."""
        which = "other " if model == self.other else ""
        self.note(f"the {which}load model ({model}, {self.compared.options.bridge_model}) ...")
        passage = self.passage(self.compared, run, model, envelopes=False, kept=False)
        self.note("  done", timed=True)
        return dataclasses.replace(passage, moving_loads=None)

    def comparisons(self, run: TrainRun) -> tuple[Passage, Passage | None]:
        """The other load model's passage, and the scenario's own on the comparison's bridge
        model when that is another one (``ScenarioRun.alternative``, ``comparison_base``)."""
        other = self.comparison(run, self.other)
        return other, self.comparison(run, self.load_model) if self.rerun else None


def _checked_extent(
    scenario: Scenario, compare_load_models: bool, comparison_bridge_model: str | None
) -> str:
    """Refuse what the run cannot do (a bad comparison model, a fixed step leaving too few
    steps, the coupled interaction where it does not apply, a run over the memory budget);
    return what the cars' runs must cover (:func:`railbridge.vehicles.train_run.run_train`'s
    ``extent``)."""
    where = f"scenario {scenario.meta.name!r}"
    options = scenario.passage
    if comparison_bridge_model is not None:
        choice("comparison_bridge_model", comparison_bridge_model, BRIDGE_MODELS)
    span = scenario.bridge.geometry.span_length
    _check_time_step(options.time_step, (scenario.train.length + span) / scenario.conditions.speed)
    check_interaction(options, scenario.vehicle_run, where=where)
    coupled = options.interaction == "coupled"
    chain = isinstance(scenario.bridge, ImportedBridge) and bool(scenario.bridge.chain_decks)
    if coupled and chain and options.bridge_model == "fe":
        raise ParameterError(
            f"{where}: [passage] interaction = 'coupled' on a chain of decks runs on the "
            "chain's modes: set bridge_model = 'modal' (the FE model of a chain is uncoupled "
            "only)"
        )
    # the coupled cars feel the deck under every wheel: their runs cover the wheels' positions
    narrow = options.load_model == "condensed" and not compare_load_models and not coupled
    extent = "centre" if narrow else "wheels"
    budget = estimate_run(
        scenario.train,
        scenario.irregularities,
        scenario.bridge,
        speed=scenario.conditions.speed,
        vehicle_run=scenario.vehicle_run,
        passage=options,
        extent=extent,
    )
    check_estimate(budget, where=where)
    return extent


def _check_time_step(fixed_step: float | None, passage_time: float) -> None:
    """Refuse a fixed bridge step [s] leaving fewer than :data:`MINIMUM_PASSAGE_STEPS` for the
    passage of ``passage_time`` [s]."""
    if fixed_step is not None and fixed_step > passage_time / MINIMUM_PASSAGE_STEPS:
        raise ParameterError(
            f"passage.time_step = {fixed_step:g} s leaves fewer than {MINIMUM_PASSAGE_STEPS} "
            f"steps for the {passage_time:.3g} s passage [s]"
        )


def _couple(
    passages: _Passages, train_run: TrainRun, passage: Passage, envelopes: bool
) -> tuple[Coupling, Passage, Passage, float | None]:
    """The cars on the deflecting deck from the uncoupled passage: (the coupling, the coupled
    passage, the uncoupled one without its response, the uncoupled cars' carbody
    acceleration [m/s^2])."""
    note = passages.note
    note("the cars on the deflecting deck (coupled, by iteration) ...")
    uncoupled_carbody = carbody_acceleration(train_run)
    coupling, coupled = _coupled_passage(
        passages.deck, passages.provenance, train_run, passage, envelopes
    )
    residual = coupling.residuals[-1]
    note(f"  converged in {coupling.iterations} iterations ({residual:.1e})", timed=True)
    return coupling, coupled, dataclasses.replace(passage, response=None), uncoupled_carbody


@dataclass(frozen=True)
class _Passed:
    """What a run's passages gave (the fields of :class:`ScenarioRun` of the same names)."""

    train_run: TrainRun
    passage: Passage
    alternative: Passage | None = None
    comparison_base: Passage | None = None
    uncoupled: Passage | None = None
    coupling: Coupling | None = None
    uncoupled_carbody_acceleration: float | None = None


def _run_passages(
    passages: _Passages, train_run: TrainRun, *, coupled: bool, compare: bool, envelopes: bool
) -> _Passed:
    """The scenario's passage (and with ``coupled`` the cars then riding on the deflecting
    deck), and with ``compare`` the load models' comparison (of the coupled cars' loads when
    coupled)."""
    # first: the comparisons' temporaries are freed before the main passage's response is made
    early = compare and not coupled
    alternative, comparison_base = passages.comparisons(train_run) if early else (None, None)
    # coupled, this first (uncoupled) passage is reported by its maxima: no envelopes for it
    passage = passages.main(train_run, envelopes and not coupled)
    if not coupled:
        return _Passed(train_run, passage, alternative, comparison_base)
    coupling, coupled_passage, uncoupled, carbody = _couple(passages, train_run, passage, envelopes)
    if compare:  # the coupled cars' loads
        alternative, comparison_base = passages.comparisons(coupling.train_run)
    return _Passed(
        coupling.train_run,
        coupled_passage,
        alternative,
        comparison_base,
        uncoupled,
        coupling,
        carbody,
    )


def _rigid_deck_runs(scenario: Scenario, extent: str, note: _Notes) -> TrainRun:
    """The cars on the rigid deck (:func:`railbridge.vehicles.train_run.run_train`)."""
    note(f"cars on the rigid deck: {scenario.train.number_of_cars} cars ...")
    train_run = run_train(
        scenario.train,
        scenario.irregularities,
        speed=scenario.conditions.speed,
        span_length=scenario.bridge.geometry.span_length,
        gravity=scenario.conditions.gravity,
        options=scenario.vehicle_run,
        extent=extent,
    )
    steps = f"{train_run.number_of_simulations} simulation(s), step {train_run.time_step:.3g} s"
    note(f"  {steps}", timed=True)
    return train_run


def _assessed(scenario: Scenario, deck: _Deck, passed: _Passed, note: _Notes) -> ScenarioRun:
    """The run's assessment (:func:`railbridge.assessment.assess.assess_passage`), and the run."""
    passage = passed.passage
    carbody = carbody_acceleration(passed.train_run)
    assessment = assess_passage(
        scenario,
        passage.result.histories,
        deck_acceleration=passage.deck_acceleration,
        carbody_acceleration=carbody,
        span_deflections=span_deflections(deck.bridge, passage.response),
    )
    note("assessment done", timed=True)
    car_modes = vehicle_modes(
        scenario.train.vehicle,
        gravity=scenario.conditions.gravity,
        gravity_stiffness=scenario.vehicle_run.gravity_stiffness,
    )
    fields = {field.name: getattr(passed, field.name) for field in dataclasses.fields(passed)}
    return ScenarioRun(
        scenario=scenario,
        beam=deck.beam,
        bridge_modes=deck.modes,
        damping=deck.damping,
        vehicle_modes=car_modes,
        carbody_acceleration=carbody,
        assessment=assessment,
        **fields,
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
        The bridge model of that comparison; None: the scenario's own. On another one than the
        scenario's, both load models run on it (:attr:`ScenarioRun.comparison_base`), so that
        their difference is the load model's alone. An imported deck runs on its modes.
    envelopes : bool
        Compute the envelopes along the span of the section forces and the deflection (the
        deck acceleration's always: its peak is checked); studies leave them out.

    Raises
    ------
    ParameterError
        A scenario the run cannot do (:func:`_checked_extent`).
    """
    note = _Notes(progress)
    extent = _checked_extent(scenario, compare_load_models, comparison_bridge_model)
    train_run = _rigid_deck_runs(scenario, extent, note)
    options = scenario.passage
    deck = _deck(scenario.bridge, options, scenario.conditions.gravity, train_run.time_step)
    compared_on = comparison_bridge_model or options.bridge_model
    passages = _Passages(deck, _Provenance.of(scenario), note, compared_on)
    passed = _run_passages(
        passages,
        train_run,
        coupled=options.interaction == "coupled",
        compare=compare_load_models,
        envelopes=envelopes,
    )
    return _assessed(scenario, deck, passed, note)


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
