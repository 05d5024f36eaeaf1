"""The bridge's parameter file: material, section, geometry, supports and damping of the deck.

``models/bridges/*.toml`` (the paper's Table 2 deck is ``box-girder-36m``) holds one table per
class below; :func:`load_beam` reads it into a frozen :class:`Bridge` (any bridge file, a beam, a
deck of imported modes or a chain of decks: :func:`railbridge.bridge.files.load_bridge`). SI
units.

A file needs only what the physics needs: ``[meta] name``, ``[material]``, ``[section]``
(without ``bending_mass_inertia``), ``[geometry] span_length`` and ``[damping] damping_ratio``.
The rest has defaults: one simply supported span on the bearings of :class:`Supports`, the
track on the deck's axis, elements of :data:`DEFAULT_ELEMENT_LENGTH`, Rayleigh damping at the
beam's modes 1 and 5. A key given where it has no effect gives an
:class:`~railbridge.errors.UnusedParameterWarning`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ..arguments import choice as check_choice
from ..errors import ParameterError
from ..parameters.catalogue import read_toml
from ..parameters.schema import (
    Meta,
    Parameters,
    build_document,
    choice_field,
    quantity_field,
    warn_unused,
)

__all__ = [
    "DEFAULT_ELEMENTS_PER_SPAN",
    "DEFAULT_ELEMENT_LENGTH",
    "DOF_NAMES",
    "Bridge",
    "BridgeDamping",
    "BridgeGeometry",
    "BridgeSection",
    "Material",
    "Supports",
    "load_beam",
    "unused_across_tables",
]

DOF_NAMES = ("ux", "uy", "uz", "rx", "ry", "rz")
"""The six nodal degrees of freedom of the beam: translations and rotations about x, y, z."""


@dataclass(frozen=True, slots=True)
class Material(Parameters):
    """Isotropic linear-elastic material.

    Parameters
    ----------
    elastic_modulus : float
        Young's modulus E [N/m^2].
    poisson_ratio : float
        Poisson's ratio nu [-]; the shear modulus is E / (2 (1 + nu)).
    """

    elastic_modulus: float = quantity_field("N/m^2", bounds=(1e6, 1e13), usual=(5e9, 2.5e11))
    poisson_ratio: float = quantity_field("-", "fraction", bounds=(0.0, 0.5), usual=(0.1, 0.35))

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + nu)) [N/m^2]."""
        return self.elastic_modulus / (2.0 * (1.0 + self.poisson_ratio))


@dataclass(frozen=True, slots=True)
class BridgeSection(Parameters):
    """Cross-section of the deck (beam axis x along the span, y lateral, z vertical).

    Parameters
    ----------
    area : float
        Cross-section area A [m^2].
    vertical_bending_inertia : float
        Second moment of area for bending in the vertical plane (about the lateral axis y), the
        paper's I_x [m^4].
    lateral_bending_inertia : float
        Second moment of area for bending in the horizontal plane (about the vertical axis z), the
        paper's I_y [m^4].
    torsion_constant : float
        Saint-Venant torsion constant I_t [m^4].
    mass_per_length : float
        Mass per unit length m [kg/m].
    torsional_mass_inertia : float
        Polar mass moment of inertia per length, for torsion, the paper's Ir_x [kg m^2/m].
    bending_mass_inertia : float, optional
        Mass moment of inertia per length about the lateral axis, the paper's Ir_y [kg m^2/m].
        Used only by the rotary-inertia reading ``"table"`` (``railbridge modes
        --rotary-inertia table``, :meth:`railbridge.bridge.beam.BeamModel.from_bridge`); every
        run and check assembles the Euler-Bernoulli beam without it. Not given by default.
    """

    area: float = quantity_field("m^2", bounds=(1e-4, 1e3), usual=(0.01, 100.0))
    vertical_bending_inertia: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    lateral_bending_inertia: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    torsion_constant: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    mass_per_length: float = quantity_field("kg/m", bounds=(1.0, 1e7), usual=(100.0, 1e6))
    torsional_mass_inertia: float = quantity_field(
        "kg m^2/m", bounds=(1e-3, 1e10), usual=(1.0, 1e8)
    )
    bending_mass_inertia: float | None = quantity_field(
        "kg m^2/m", default=None, bounds=(1e-3, 1e10), usual=(1.0, 1e8)
    )

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        if "bending_mass_inertia" not in given:
            return {}
        return {
            "bending_mass_inertia": "the deck is assembled as an Euler-Bernoulli beam without "
            "bending rotary inertia in every run and check; only the rotary-inertia reading "
            "'table' uses it (railbridge modes --rotary-inertia table)"
        }

    @property
    def density(self) -> float:
        """Equivalent material density m / A [kg/m^3]."""
        return self.mass_per_length / self.area


SPAN_SUM_TOLERANCE = 1e-9
"""Relative tolerance [-] of the spans' sum against ``span_length``: round-off of the file's
decimals."""

MINIMUM_ELEMENTS_PER_SPAN = 2
"""Elements each span needs at least [-] (a node at its middle)."""

DEFAULT_ELEMENT_LENGTH = 0.5
"""Longest element of a deck whose file gives no ``number_of_elements`` [m]: the paper's beam
model's (72 elements on its 36 m span)."""

DEFAULT_ELEMENTS_PER_SPAN = 12
"""Fewest elements on the shortest span of a deck whose file gives no ``number_of_elements``
[-]. That is four on each half wave of the third bending mode, the highest mode that EN 1990
A2.4.4.2.1's counting frequency max(30 Hz, 1.5 n_0, n_3) always takes in. Its frequency is then
within 0.1 % of the exact beam's (``tests/test_parameter_files_start_easy.py``)."""


@dataclass(frozen=True, slots=True)
class BridgeGeometry(Parameters):
    """Span(s) and discretisation.

    Parameters
    ----------
    span_length : float
        Length of the deck between its end bearings L [m]: the span of a simply supported deck,
        the sum of the spans of a continuous one.
    number_of_elements : int, optional
        Number of beam elements along the deck [-], shared among the spans in proportion to their
        lengths (the largest remainders rounded up), so that every support is a node. Not given:
        elements of at most 0.5 m (:data:`DEFAULT_ELEMENT_LENGTH`, the paper's beam) and at
        least 12 on the shortest span (:data:`DEFAULT_ELEMENTS_PER_SPAN`).
    track_eccentricity : float
        Lateral distance of the track axis from the deck axis, positive to the left (+y) [m];
        0 by default (the track on the deck's axis).
    spans : tuple of float, optional
        The spans of a beam continuous over intermediate supports, from the start [m]; their
        sum must be ``span_length``. Not given: one span.
    """

    span_length: float = quantity_field("m", bounds=(1.0, 2000.0), usual=(5.0, 300.0))
    number_of_elements: int | None = quantity_field(
        "-", default=None, bounds=(1, 20000), usual=(4, 2000)
    )
    track_eccentricity: float = quantity_field(
        "m", "any", default=0.0, bounds=(-50.0, 50.0), usual=(-10.0, 10.0)
    )
    spans: tuple[float, ...] | None = quantity_field(
        "m", default=None, bounds=(1.0, 2000.0), usual=(5.0, 300.0)
    )

    def _check(self) -> None:
        if self.spans is not None and len(self.spans) < 1:
            raise ParameterError("BridgeGeometry.spans must list at least one span [m], got []")
        if self.number_of_elements is None:
            object.__setattr__(self, "number_of_elements", default_number_of_elements(self))
        if not isinstance(self.number_of_elements, int):
            raise ParameterError(
                "BridgeGeometry.number_of_elements must be an integer [-], "
                f"got {self.number_of_elements!r}"
            )
        if self.spans is None:
            return
        total = sum(self.spans)
        if abs(total - self.span_length) > SPAN_SUM_TOLERANCE * self.span_length:
            raise ParameterError(
                f"BridgeGeometry.spans must add up to span_length = {self.span_length:g} m, "
                f"got {list(self.spans)} (sum {total:g} m)"
            )
        fewest = min(self.elements_per_span)
        if fewest < MINIMUM_ELEMENTS_PER_SPAN:
            raise ParameterError(
                f"BridgeGeometry.number_of_elements = {self.number_of_elements} leaves a span of "
                f"{min(self.spans):g} m with {fewest} element(s); each span needs at least "
                f"{MINIMUM_ELEMENTS_PER_SPAN} [-]"
            )

    @property
    def span_lengths(self) -> tuple[float, ...]:
        """Each span's length, from the start [m] (one for a simply supported deck)."""
        return (float(self.span_length),) if self.spans is None else tuple(self.spans)

    @property
    def number_of_spans(self) -> int:
        """Number of spans [-]."""
        return len(self.span_lengths)

    @property
    def continuous_spans(self) -> bool:
        """Several spans continuous over piers (a beam's spans always are)."""
        return self.number_of_spans > 1

    @property
    def support_positions(self) -> tuple[float, ...]:
        """x of every support, the start bearing first and the end bearing last [m]."""
        positions = [0.0]
        for length in self.span_lengths:
            positions.append(positions[-1] + length)
        positions[-1] = float(self.span_length)  # exactly, not the sum's round-off
        return tuple(positions)

    @property
    def elements_per_span(self) -> tuple[int, ...]:
        """Elements of each span [-]: ``number_of_elements`` shared in proportion to the spans,
        the largest remainders rounded up (so they add up)."""
        lengths = self.span_lengths
        exact = [self.number_of_elements * length / self.span_length for length in lengths]
        counts = [int(value) for value in exact]
        order = sorted(range(len(lengths)), key=lambda i: exact[i] - counts[i], reverse=True)
        for i in order[: self.number_of_elements - sum(counts)]:
            counts[i] += 1
        return tuple(counts)

    @property
    def node_positions(self) -> tuple[float, ...]:
        """x of every node [m]: each span divided evenly."""
        supports = self.support_positions
        positions = [0.0]
        for k, count in enumerate(self.elements_per_span):
            start, end = supports[k], supports[k + 1]
            positions += [start + (end - start) * i / count for i in range(1, count)] + [end]
        return tuple(positions)

    @property
    def element_length(self) -> float:
        """Length of one element [m] (of the first span when the spans' elements differ)."""
        return self.span_lengths[0] / self.elements_per_span[0]

    @property
    def number_of_nodes(self) -> int:
        """Number of beam nodes [-]."""
        return self.number_of_elements + 1


def default_number_of_elements(geometry: BridgeGeometry) -> int:
    """The number of elements of a deck whose file gives none [-]: elements of at most
    :data:`DEFAULT_ELEMENT_LENGTH` and at least :data:`DEFAULT_ELEMENTS_PER_SPAN` on the shortest
    span (shared in proportion to the spans, so every span has at least that many)."""
    length = float(geometry.span_length)
    shortest = min(geometry.span_lengths)
    # round() first: 36 / 0.5 is 72, not 72.000...01
    by_length = math.ceil(round(length / DEFAULT_ELEMENT_LENGTH, 9))
    by_span = math.ceil(round(DEFAULT_ELEMENTS_PER_SPAN * length / shortest, 9))
    return max(by_length, by_span)


@dataclass(frozen=True, slots=True)
class Supports(Parameters):
    """Bearings: the nodal degrees of freedom held at the first and the last node, and at the
    intermediate supports of a continuous deck.

    The defaults are a simply supported deck (``models/bridges/box-girder-36m.toml``'s bearings):
    pinned at the start, sliding longitudinally at the end, the twist held at both, the bending
    rotations free.

    Parameters
    ----------
    start : tuple of str
        DOFs held at node 1, from ``ux uy uz rx ry rz``; by default ``ux uy uz rx``.
    end : tuple of str
        DOFs held at the last node; by default ``uy uz rx``.
    intermediate : tuple of str
        DOFs held at each intermediate support (``geometry.spans``), the deck's reactions named
        ``"pier 1 uz"``, ... from the start; by default vertical, lateral and twist, free
        longitudinally and in bending (sliding bearings on the piers).
    """

    start: tuple[str, ...] = ("ux", "uy", "uz", "rx")
    end: tuple[str, ...] = ("uy", "uz", "rx")
    intermediate: tuple[str, ...] = ("uy", "uz", "rx")

    def _check(self) -> None:
        for name in ("start", "end", "intermediate"):
            held = getattr(self, name)
            for dof in held:
                check_choice(f"Supports.{name} degree of freedom", dof, DOF_NAMES)
            if len(set(held)) != len(held):
                raise ParameterError(f"Supports.{name} names a DOF twice: {list(held)}")
        start, end = set(self.start), set(self.end)
        # a beam on two bearings moves as a rigid body unless each of its six rigid motions is
        # held: the axial translation and the twist at one end at least, each transverse
        # translation at both ends or with its bending rotation at one
        missing = [dof for dof in ("ux", "rx") if dof not in start | end]
        for translation, rotation in (("uy", "rz"), ("uz", "ry")):
            both = translation in start and translation in end
            clamped = any({translation, rotation} <= ends for ends in (start, end))
            if not (both or clamped):
                missing.append(
                    f"{translation} at both ends (or {translation} and {rotation} at one)"
                )
        if missing:
            raise ParameterError(
                f"Supports: the deck can move as a rigid body (start = {list(self.start)}, "
                f"end = {list(self.end)}); it needs {', '.join(missing)}"
            )


@dataclass(frozen=True, slots=True)
class BridgeDamping(Parameters):
    """Rayleigh damping: the same damping ratio at two frequencies.

    Parameters
    ----------
    damping_ratio : float
        Modal damping ratio zeta at the two reference frequencies [-].
    frequencies : tuple of float, optional
        The two reference frequencies [Hz] (the paper's 3.307 and 16.30 Hz, its modes 1 and 5),
        used when ``reference = "frequencies"``.
    modes : tuple of int
        The two mode numbers (1-based) of our own beam model, used when ``reference = "modes"``;
        by default 1 and 5 (``railbridge modes --bridge FILE`` lists them).
    reference : {"frequencies", "modes"}, optional
        Which of the two the Rayleigh coefficients are fitted to; by default ``"frequencies"``
        when they are given, else ``"modes"``.
    """

    damping_ratio: float = quantity_field("-", "fraction", usual=(0.002, 0.1))
    frequencies: tuple[float, ...] | None = quantity_field(
        "Hz", default=None, bounds=(1e-3, 1e4), usual=(0.1, 1000.0)
    )
    modes: tuple[int, ...] = quantity_field("-", default=(1, 5), bounds=(1, 1000))
    reference: str | None = choice_field(("frequencies", "modes"), default=None)

    def _check(self) -> None:
        if self.reference is None:
            chosen = "modes" if self.frequencies is None else "frequencies"
            object.__setattr__(self, "reference", chosen)
        if self.frequencies is None:
            if self.reference == "frequencies":
                raise ParameterError(
                    "BridgeDamping.frequencies must be given with reference = 'frequencies': "
                    "the two frequencies [Hz] the damping ratio is fitted at"
                )
        elif len(self.frequencies) != 2 or self.frequencies[0] == self.frequencies[1]:
            raise ParameterError(
                f"BridgeDamping.frequencies must be two different frequencies [Hz], "
                f"got {self.frequencies!r}"
            )
        if len(self.modes) != 2 or not all(isinstance(m, int) for m in self.modes):
            raise ParameterError(
                f"BridgeDamping.modes must be two mode numbers [-], got {self.modes!r}"
            )

    def _unused(self, given: frozenset[str]) -> dict[str, str]:
        if self.reference == "modes" and "frequencies" in given:
            return {
                "frequencies": "reference = 'modes' fits the Rayleigh damping at the beam's modes "
                f"{list(self.modes)} (the frequencies are used with reference = 'frequencies')"
            }
        if self.reference == "frequencies" and "modes" in given:
            return {
                "modes": "reference = 'frequencies' fits the Rayleigh damping at the frequencies "
                f"{list(self.frequencies or ())} Hz (the modes are used with reference = 'modes')"
            }
        return {}


@dataclass(frozen=True, slots=True)
class Bridge:
    """A beam bridge: simply supported (the paper's Table 2 deck) or continuous over
    intermediate supports (``geometry.spans``).

    Parameters
    ----------
    meta : Meta
    material : Material
    section : BridgeSection
    geometry : BridgeGeometry
    supports : Supports
        The bearings; by default those of a simply supported deck.
    damping : BridgeDamping
    """

    meta: Meta
    material: Material
    section: BridgeSection
    geometry: BridgeGeometry
    supports: Supports = field(default_factory=Supports, kw_only=True)
    damping: BridgeDamping


def load_beam(path: Path, document: dict | None = None) -> Bridge:
    """A beam bridge file (its TOML document when already read); any bridge file:
    :func:`railbridge.bridge.files.load_bridge`.

    Warns
    -----
    UnusedParameterWarning
        For a key given without effect: ``[section] bending_mass_inertia``, the ``[damping]``
        frequencies or modes that ``reference`` leaves aside, ``[supports] intermediate`` on
        one span.
    """
    document = read_toml(path) if document is None else document
    bridge = build_document(Bridge, document, path)
    for (table, key), reason in unused_across_tables(bridge, document).items():
        warn_unused(path, table, key, document[table][key], "", reason)
    return bridge


def unused_across_tables(
    bridge: Bridge, document: Mapping[str, Iterable[str]]
) -> dict[tuple[str, str], str]:
    """The keys a beam bridge file gives that another of its tables leaves without effect
    (``[supports] intermediate`` on one span), each with why; a table's own are its class's.

    Parameters
    ----------
    bridge : Bridge
        The bridge loaded from ``document``.
    document : mapping
        Each table's keys (the file's tables).
    """
    if "intermediate" in document.get("supports", ()) and bridge.geometry.number_of_spans == 1:
        reason = "the deck has one span (no [geometry] spans), so no intermediate support"
        return {("supports", "intermediate"): reason}
    return {}
