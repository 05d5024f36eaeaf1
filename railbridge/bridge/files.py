"""Bridge files of every kind, by what their tables say:

- a **beam** (``[material]``, ``[section]``, ``[geometry]``, ``[supports]``, ``[damping]``):
  :class:`railbridge.bridge.parameters.Bridge`, railbridge's own 3D beam (simply supported or
  continuous over piers);
- a **deck of imported modes** (``[modes] file = ...``): :class:`railbridge.bridge.imported.
  ImportedBridge` from a modes file another FE program (or our exporter) wrote;
- a **chain of simply supported decks** (``[chain] decks = [...]``): separate decks one after the
  other, each a beam file or a modes bridge file, each on its own bearings; made one deck of
  imported modes (:func:`railbridge.bridge.imported_passage.chain_modes`), every deck's results
  named ``"span K ..."``.

:func:`load_bridge` reads any of them (a bridge file's catalogue name or path).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..parameters.catalogue import read_toml, resolve
from ..parameters.schema import Meta, Parameters, build_table, quantity_field, warn_unused
from .chain import CHAIN_SECTIONS
from .imported import (
    ImportedBridge,
    ImportedGeometry,
    ModesSource,
    check_tables,
    load_imported_bridge,
)
from .parameters import Bridge, load_beam

__all__ = ["ChainSource", "chain_bridge", "load_bridge"]

CHAIN_TABLES = ("meta", "chain", "geometry")


def load_bridge(name_or_path: str | Path) -> Bridge | ImportedBridge:
    """Load a bridge file: a beam, a deck of imported modes or a chain of decks.

    Parameters
    ----------
    name_or_path : str or Path
        A name in ``models/bridges/`` (``"box-girder-36m"``) or a TOML file. A ``[modes]`` table
        makes it a deck of imported modes, a ``[chain]`` table a chain (see the module
        docstring).

    Returns
    -------
    Bridge or ImportedBridge

    Raises
    ------
    ParameterError
        Naming the file, the table, the key and the value (with its unit and range).
    """
    path = resolve("bridges", name_or_path)
    document = read_toml(path)
    if "modes" in document:
        return load_imported_bridge(path, document)
    if "chain" in document:
        return _load_chain(path, document)
    return load_beam(path, document)


@dataclass(frozen=True, slots=True)
class ChainSource(Parameters):
    """The ``[chain]`` table of a bridge file: simply supported decks one after the other.

    Parameters
    ----------
    decks : tuple of str
        Each deck's bridge file, in the direction of travel (paths relative to this file, or
        catalogue names): a simply supported beam or a modes bridge file.
    modes_per_deck : int
        The lowest modes of each beam deck kept [-] (a modes file's decks keep theirs); 40 by
        default.
    damping_ratio : float or None
        One damping ratio for every mode [-]; None: each beam deck's own Rayleigh damping at
        each of its modes' frequencies, each modes deck's own ratios.
    """

    decks: tuple[str, ...]
    modes_per_deck: int = quantity_field("-", default=40, bounds=(1, 2000))
    damping_ratio: float | None = quantity_field("-", "fraction", default=None, usual=(0.002, 0.1))

    def _check(self) -> None:
        if len(self.decks) < 2:
            raise ParameterError(
                f"ChainSource.decks must name at least two decks, got {list(self.decks)}"
            )


def chain_bridge(
    decks: list[Bridge | ImportedBridge],
    *,
    meta: Meta,
    source: ChainSource,
    track_eccentricity: float = 0.0,
    path: Path | None = None,
) -> ImportedBridge:
    """A chain of simply supported decks as one deck of imported modes, bearings at every joint.

    A beam deck gives its ``source.modes_per_deck`` lowest modes, with the sections of
    :data:`CHAIN_SECTIONS` and its bearings' reactions; a modes deck is taken as it is. Each mode
    is damped by its deck's own damping (a beam's Rayleigh at the mode's frequency) or by
    ``source.damping_ratio``."""
    from .beam import beam_model
    from .damping import bridge_rayleigh, rayleigh_damping_ratio
    from .imported_passage import beam_modes_file, chain_modes
    from .modes import beam_modes

    parts, identity = [], []
    for k, deck in enumerate(decks, start=1):
        if deck.geometry.number_of_spans != 1:
            raise ParameterError(
                f"deck {k} ({deck.meta.name!r}) of the chain has "
                f"{deck.geometry.number_of_spans} spans: a chain's decks are simply supported"
            )
        if isinstance(deck, ImportedBridge):
            modes = deck.deck
            ratios = deck.damping_ratios
            identity.append(repr((deck.modes, deck.geometry, deck.modes_sha256)))
        else:
            model = beam_model(deck)
            span = deck.geometry.span_length
            modes = beam_modes_file(
                model,
                beam_modes(model, source.modes_per_deck),
                name=deck.meta.name,
                source=deck.meta.source,
                sections={name: fraction * span for name, fraction in CHAIN_SECTIONS.items()},
            )
            rayleigh = bridge_rayleigh(deck, beam_modes(model, 10))
            ratios = rayleigh_damping_ratio(rayleigh.alpha, rayleigh.beta, modes.frequencies)
            identity.append(repr(deck))
        if source.damping_ratio is not None:
            ratios = np.full(modes.number_of_modes, source.damping_ratio)
        parts.append(dataclasses.replace(modes, damping_ratios=np.asarray(ratios, dtype=float)))
    chain = chain_modes(parts, name=meta.name, source=meta.source)
    supports = [0.0]
    for part in parts:
        supports.append(supports[-1] + part.span_length)
    key = json.dumps([identity, repr(source)], sort_keys=True)
    return ImportedBridge(
        meta=meta,
        modes=ModesSource(file="(a chain of decks)", damping_ratio=None),
        geometry=ImportedGeometry(
            track_eccentricity=track_eccentricity,
            supports=tuple(supports),
            span_length=chain.span_length,
            continuous=False,
        ),
        modes_sha256=hashlib.sha256(key.encode("utf-8")).hexdigest(),
        deck=chain,
        path=path,
        chain_decks=tuple(decks) if all(isinstance(d, Bridge) for d in decks) else (),
    )


def _load_chain(path: Path, document: dict[str, Any]) -> ImportedBridge:
    check_tables(path, document, CHAIN_TABLES, ("meta", "chain"), "a chain of decks")
    meta = build_table(Meta, document["meta"], path, "meta")
    source = build_table(ChainSource, document["chain"], path, "chain")
    raw_geometry = document.get("geometry", {})
    geometry = build_table(ImportedGeometry, raw_geometry, path, "geometry")
    if geometry.supports or geometry.span_length is not None or not geometry.continuous:
        raise ParameterError(
            f"{path}: [geometry] of a chain takes track_eccentricity only: its supports, "
            "length and continuity are its decks'"
        )
    from ..parameters.catalogue import resolve_reference

    decks = []
    for k, name in enumerate(source.decks, start=1):
        reference = resolve_reference("bridges", name, path, f"[chain] decks[{k}]")
        try:
            decks.append(load_bridge(reference))
        except ParameterError as error:
            raise ParameterError(f"{path}: [chain] decks[{k}] = {name!r}: {error}") from error
    if "modes_per_deck" in document["chain"] and not any(isinstance(d, Bridge) for d in decks):
        warn_unused(
            path,
            "chain",
            "modes_per_deck",
            document["chain"]["modes_per_deck"],
            "-",
            "every deck is a modes bridge file, which keeps its own modes",
        )
    eccentricities = {float(deck.geometry.track_eccentricity) for deck in decks}
    if isinstance(raw_geometry, dict) and "track_eccentricity" in raw_geometry:
        eccentricity = geometry.track_eccentricity
    elif len(eccentricities) == 1:
        eccentricity = eccentricities.pop()  # the decks' own
    else:
        raise ParameterError(
            f"{path}: the chain's decks have different track eccentricities "
            f"({', '.join(f'{e:g}' for e in sorted(eccentricities))} m): give the chain's in "
            "[geometry] track_eccentricity [m]"
        )
    try:
        return chain_bridge(
            decks,
            meta=meta,
            source=source,
            track_eccentricity=eccentricity,
            path=path,
        )
    except ParameterError as error:
        raise ParameterError(f"{path}: [chain]: {error}") from error
