"""What a passage's response offers, whatever the bridge model: one API for the deck's response.

Four responses implement it:

- the FE beam's (:class:`railbridge.bridge.passage.BridgeResponse`);
- its modes' (:class:`railbridge.bridge.modal_passage.ModalResponse`);
- a modes file's (:class:`railbridge.bridge.imported_passage.ImportedResponse`);
- a chain of FE decks' (:class:`railbridge.bridge.chain.ChainResponse`).

Every one of them answers :class:`DeckResponse`. :class:`BeamResponse` adds what the two
responses of our own beam answer besides: any linear reading of the beam, a DOF's history, the
full fields.

Both are :class:`typing.Protocol` classes, checkable with ``isinstance``: a response satisfies
them by having the members, not by inheriting. :class:`BeamReadout` is the one implementation of
:class:`DeckResponse`'s members for the two beam responses, from their ``read``.

Positions x are along the track from the deck's first bearing [m]; the displacements are those
the model holds: with the deck's own weight where the model carries it (our beam under gravity),
the train's part on a modes file (its modes do not hold the self weight).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Protocol, runtime_checkable

import numpy as np

from . import sections
from .imported import reaction_unit
from .sections import Readings

__all__ = ["BeamReadout", "BeamResponse", "DeckResponse", "one_or_many"]


@runtime_checkable
class DeckResponse(Protocol):
    """The deck's response to a passage, on any bridge model."""

    @property
    def time(self) -> np.ndarray:
        """(n_t,) the output times [s]."""

    @property
    def time_step(self) -> float:
        """The integration step [s]."""

    @property
    def metadata(self) -> dict[str, Any]:
        """How it was solved (solver, settings, versions): provenance only."""

    def displacement_at(
        self, x: float | Sequence[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The deck axis' displacement ``component`` (``"uz"`` vertical, ``"uy"`` lateral) at
        track position(s) x [m]: (n_t,) for one x, (n_t, n_x) for several [m]."""

    def acceleration_at(
        self, x: float | Sequence[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The same for the acceleration [m/s^2], unfiltered."""

    def along(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The deck's vertical motion at its stations along the track: (x (n_s,) [m],
        displacement (n_t, n_s) [m], acceleration (n_t, n_s) [m/s^2], unfiltered)."""

    def quantity_histories(
        self, quantities: Sequence[Any], *, acceleration_cutoff: float
    ) -> dict[str, np.ndarray]:
        """The histories of the reported quantities (:mod:`railbridge.quantities`) that the
        model carries, by name; the counted accelerations low-pass filtered at
        ``acceleration_cutoff`` [Hz]. A quantity the model does not carry is left out."""

    def named_histories(self) -> dict[str, tuple[np.ndarray, str]]:
        """The results the model names itself (a modes file's sections and reactions, a chain's
        decks', the beam's bearings), each history with its unit."""


@runtime_checkable
class BeamResponse(DeckResponse, Protocol):
    """The response of our own beam (FE or modal): any linear reading of it besides."""

    @property
    def model(self) -> Any:
        """The :class:`railbridge.bridge.beam.BeamModel` solved."""

    @property
    def reactions(self) -> dict[str, np.ndarray]:
        """(n_t,) the force of each bearing on the deck, by name [N, N m]."""

    @property
    def displacement(self) -> np.ndarray:
        """(n_t, n_dofs) the displacement field [m, rad]."""

    @property
    def velocity(self) -> np.ndarray:
        """(n_t, n_dofs) the velocity field [m/s, rad/s]."""

    @property
    def acceleration(self) -> np.ndarray:
        """(n_t, n_dofs) the acceleration field [m/s^2, rad/s^2]."""

    def read(self, readings: Any) -> np.ndarray:
        """The readings (:class:`railbridge.bridge.sections.Readings`: section forces,
        displacements, reactions, ...) at the output times, (n_t, n_readings)."""

    def history(self, node: int, name: str, quantity: str = "displacement") -> np.ndarray:
        """(n_t,) the history of DOF ``name`` (``"uz"``, ...) at 1-based ``node``: its
        ``"displacement"``, ``"velocity"`` or ``"acceleration"`` [m, rad (per s, per s^2)]."""


def one_or_many(x: float | Sequence[float] | np.ndarray, values: np.ndarray) -> np.ndarray:
    """The (n_t, n_x) readings at positions x as :meth:`DeckResponse.displacement_at` returns
    them: (n_t,) when x is one position."""
    return values[:, 0] if np.ndim(x) == 0 else values


class BeamReadout:
    """:class:`DeckResponse`'s members for a response of our beam, all read through its
    ``read(readings)``, ``model``, ``reactions`` and ``time_step`` (a mixin of
    :class:`~railbridge.bridge.passage.BridgeResponse` and
    :class:`~railbridge.bridge.modal_passage.ModalResponse`)."""

    model: Any
    time_step: float
    reactions: dict[str, np.ndarray]
    read: Any

    def displacement_at(
        self, x: float | Sequence[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The axis' displacement ``component`` (``"ux"``, ``"uy"``, ``"uz"``, ``"rx"``) at
        x [m]: (n_t,) for one x, (n_t, n_x) for several [m, rad]."""
        return one_or_many(x, self.read(Readings.displacements(self.model, x, component)))

    def acceleration_at(
        self, x: float | Sequence[float] | np.ndarray, component: str = "uz"
    ) -> np.ndarray:
        """The axis' acceleration ``component`` at x [m/s^2, rad/s^2], unfiltered."""
        return one_or_many(x, self.read(Readings.accelerations(self.model, x, component)))

    def along(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(the nodes' x (n_s,) [m], vertical displacement (n_t, n_s) [m], vertical
        acceleration (n_t, n_s) [m/s^2]), in one reading."""
        x = self.model.node_positions
        parts = [Readings.displacements(self.model, x, "uz"), Readings.accelerations(self.model, x)]
        values = self.read(Readings.join(parts))
        return x, values[:, : x.size], values[:, x.size :]

    def quantity_histories(
        self, quantities: Sequence[Any], *, acceleration_cutoff: float
    ) -> dict[str, np.ndarray]:
        """Every reported quantity (the beam carries them all), by name [SI]."""
        values = self.read(sections.quantity_readings(self.model, quantities))
        return sections.quantity_histories(
            values, quantities, time_step=self.time_step, acceleration_cutoff=acceleration_cutoff
        )

    def named_histories(self) -> dict[str, tuple[np.ndarray, str]]:
        """The bearings' reactions, ``"reaction start uz"``, ..., with their units."""
        return {
            f"reaction {name}": (values, reaction_unit(name))
            for name, values in self.reactions.items()
        }
