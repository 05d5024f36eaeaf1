"""A chain of simply supported decks in the FE model: each deck's own beam stepped in Exudyn.

The decks of a chain (``[chain] decks = [...]``, :func:`railbridge.bridge.files.chain_bridge`) share
no mode and no force: deck K carries the train's loads while they are on its stretch of track,
shifted by the spans before it. :func:`solve_chain_passage` runs the FE passage
(:func:`railbridge.bridge.passage.solve_passage`, each deck's Rayleigh damping) on every deck. It
reads the results the modal chain reports, under the same names: every deck's sections of
:data:`CHAIN_SECTIONS` (``"span 2 midspan My"``) and its bearings' reactions
(``"reaction span 2 start uz"``), the train's part without self weight. It is the reference of the
modal chain (``passage.bridge_model = "fe"`` on a chain bridge), as the FE beam is of the modal
beam.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..loads.moving_loads import LoadScheme, MovingLoads
from .beam import beam_model
from .damping import bridge_rayleigh
from .imported import FORCE_KEYS, key_unit, reaction_unit
from .modes import beam_modes
from .passage import BridgeResponse, solve_passage
from .response import one_or_many
from .sections import SECTION_FORCES, Readings

__all__ = ["CHAIN_SECTIONS", "ChainResponse", "solve_chain_passage"]

CHAIN_SECTIONS = {"quarter span": 0.25, "midspan": 0.5, "start": 0.0}
"""The sections of each beam deck of a chain, as fractions of its span."""


@dataclass(frozen=True)
class ChainResponse:
    """The FE passage over a chain of decks: each deck's response on the common time grid (a
    :class:`~.response.DeckResponse`).

    Parameters
    ----------
    responses : tuple of BridgeResponse
        Each deck's, in the track's order (the train's part: no self weight).
    offsets : numpy.ndarray
        (n_decks + 1,) where each deck starts along the track, and the chain's end [m].
    metadata : dict
        How it was solved (method, the decks' names, Exudyn's version).
    """

    responses: tuple[BridgeResponse, ...]
    offsets: np.ndarray
    metadata: dict[str, Any] = field(default_factory=dict)

    @property
    def time(self) -> np.ndarray:
        """(n_t,) [s]."""
        return self.responses[0].time

    @property
    def time_step(self) -> float:
        """[s]."""
        return self.responses[0].time_step

    def _deck_at(self, x: float) -> int:
        """The deck whose stretch holds track position x (at a joint: the deck before it)."""
        if not self.offsets[0] <= x <= self.offsets[-1]:
            raise ParameterError(f"x = {x:g} m is off the chain (0 to {self.offsets[-1]:g} m)")
        k = int(np.searchsorted(self.offsets, x, side="left")) - 1
        return min(max(k, 0), len(self.responses) - 1)

    def _on_deck(
        self, x: float | list[float] | np.ndarray, reading: str, component: str
    ) -> np.ndarray:
        """A beam reading (``"displacement_at"`` or ``"acceleration_at"``) at track
        position(s) x, each on its own deck, (n_t, n_x)."""
        columns = []
        for at in np.atleast_1d(np.asarray(x, dtype=float)):
            k = self._deck_at(float(at))
            local = float(at) - float(self.offsets[k])
            columns.append(getattr(self.responses[k], reading)([local], component)[:, 0])
        return np.column_stack(columns)

    def displacement(self, x: float) -> np.ndarray:
        """(n_t,) the vertical deflection at track position x [m], the train's part."""
        return self.displacement_at(float(x))

    def displacement_at(
        self, x: float | list[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The axis' displacement ``component`` at track position(s) x, each on its own deck:
        (n_t,) for one x, (n_t, n_x) for several [m], the train's part."""
        return one_or_many(x, self._on_deck(x, "displacement_at", component))

    def acceleration_at(
        self, x: float | list[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The axis' acceleration ``component`` at track position(s) x [m/s^2]."""
        return one_or_many(x, self._on_deck(x, "acceleration_at", component))

    def quantity_histories(
        self, quantities: Any, *, acceleration_cutoff: float
    ) -> dict[str, np.ndarray]:
        """None of the reported quantities: they are of one deck; a chain's results are its
        decks', by name (:meth:`named_histories`)."""
        return {}

    def named_histories(self) -> dict[str, tuple[np.ndarray, str]]:
        """Every deck's section forces and bearings' reactions, named as the modal chain's
        (:func:`railbridge.bridge.imported_passage.file_histories`), with their units."""
        out: dict[str, tuple[np.ndarray, str]] = {}
        for k, response in enumerate(self.responses, start=1):
            model = response.model
            span = float(model.node_positions[-1] - model.node_positions[0])
            names = list(CHAIN_SECTIONS)
            at = [CHAIN_SECTIONS[name] * span for name in names]
            values = response.read(Readings.sections(model, at))
            for s, name in enumerate(names):
                for c, force in enumerate(SECTION_FORCES):
                    column = values[:, s * len(SECTION_FORCES) + c]
                    out[f"span {k} {name} {force}"] = (column, key_unit(FORCE_KEYS[force]))
            for name, reaction in response.reactions.items():
                out[f"reaction span {k} {name}"] = (reaction, reaction_unit(name))
        return out

    def along(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(stations (n_s,) [m], vertical displacement (n_t, n_s) [m], vertical acceleration
        (n_t, n_s) [m/s^2]) at every deck's nodes, along the track (a joint's two ends both)."""
        parts = [response.along() for response in self.responses]
        offsets = self.offsets[:-1]
        return (
            np.concatenate([x + at for at, (x, _, _) in zip(offsets, parts, strict=True)]),
            np.concatenate([displacement for _, displacement, _ in parts], axis=1),
            np.concatenate([acceleration for _, _, acceleration in parts], axis=1),
        )


def solve_chain_passage(
    decks: tuple[Any, ...],
    loads: MovingLoads,
    time_step: float,
    *,
    scheme: LoadScheme = "consistent",
) -> ChainResponse:
    """The FE passage over a chain of simply supported decks (see the module docstring).

    Parameters
    ----------
    decks : tuple of Bridge
        The chain's decks in the track's order, each of one span.
    loads : MovingLoads
        The train's loads along the chain's track (0 at the first deck's first bearing).
    time_step : float
        The bridge's step [s].
    scheme : {"consistent", "node"}
        How the loads enter each deck's elements.
    """
    if len(decks) < 2:
        raise ParameterError(f"a chain needs at least two decks, got {len(decks)}")
    offsets = np.concatenate(([0.0], np.cumsum([deck.geometry.span_length for deck in decks])))
    responses = []
    for offset, deck in zip(offsets[:-1], decks, strict=True):
        if deck.geometry.number_of_spans != 1:
            raise ParameterError(
                f"deck {deck.meta.name!r} of the chain has {deck.geometry.number_of_spans} "
                "spans: a chain's decks are simply supported"
            )
        model = beam_model(deck)
        damping = bridge_rayleigh(deck, beam_modes(model, 10))
        shifted = replace(loads, position=loads.position - offset)
        responses.append(
            solve_passage(model, shifted, time_step, scheme=scheme, damping=damping, gravity=0.0)
        )
    metadata = {
        "method": "FE passage of each deck's beam (Exudyn, Newmark), the train's part",
        "decks": [deck.meta.name for deck in decks],
        "exudyn_version": responses[0].metadata.get("exudyn_version"),
    }
    return ChainResponse(tuple(responses), offsets, metadata)
