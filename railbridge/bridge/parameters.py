"""The bridge's parameter file: material, section, geometry, supports and damping of the deck.

``models/bridges/*.toml`` (the paper's Table 2 deck is ``box-girder-36m``) holds one table per
class below; :func:`load_beam` reads it into a frozen :class:`Bridge` (any bridge file, a beam, a
deck of imported modes or a chain of decks: :func:`railbridge.bridge.files.load_bridge`). SI
units.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..arguments import choice as check_choice
from ..errors import ParameterError
from ..parameters.catalogue import read_toml
from ..parameters.schema import Meta, Parameters, build_document, choice_field, quantity_field

__all__ = [
    "DOF_NAMES",
    "Bridge",
    "BridgeDamping",
    "BridgeGeometry",
    "BridgeSection",
    "Material",
    "Supports",
    "load_beam",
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
    bending_mass_inertia : float
        Mass moment of inertia per length about the lateral axis, the paper's Ir_y [kg m^2/m].
        Not used by the Euler-Bernoulli beam by default: see :class:`railbridge.bridge.BeamModel`.
    """

    area: float = quantity_field("m^2", bounds=(1e-4, 1e3), usual=(0.01, 100.0))
    vertical_bending_inertia: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    lateral_bending_inertia: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    torsion_constant: float = quantity_field("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    mass_per_length: float = quantity_field("kg/m", bounds=(1.0, 1e7), usual=(100.0, 1e6))
    torsional_mass_inertia: float = quantity_field(
        "kg m^2/m", bounds=(1e-3, 1e10), usual=(1.0, 1e8)
    )
    bending_mass_inertia: float = quantity_field("kg m^2/m", bounds=(1e-3, 1e10), usual=(1.0, 1e8))

    @property
    def density(self) -> float:
        """Equivalent material density m / A [kg/m^3]."""
        return self.mass_per_length / self.area


SPAN_SUM_TOLERANCE = 1e-9
"""Relative tolerance [-] of the spans' sum against ``span_length``: round-off of the file's
decimals."""

MINIMUM_ELEMENTS_PER_SPAN = 2
"""Elements each span needs at least [-] (a node at its middle)."""


@dataclass(frozen=True, slots=True)
class BridgeGeometry(Parameters):
    """Span(s) and discretisation.

    Parameters
    ----------
    span_length : float
        Length of the deck between its end bearings L [m]: the span of a simply supported deck,
        the sum of the spans of a continuous one.
    number_of_elements : int
        Number of beam elements along the deck [-], shared among the spans in proportion to their
        lengths (the largest remainders rounded up), so that every support is a node.
    track_eccentricity : float
        Lateral distance of the track axis from the deck axis, positive to the left (+y) [m].
    spans : tuple of float, optional
        The spans of a beam continuous over intermediate supports, from the start [m]; their
        sum must be ``span_length``. None (the default): one span.
    """

    span_length: float = quantity_field("m", bounds=(1.0, 2000.0), usual=(5.0, 300.0))
    number_of_elements: int = quantity_field("-", bounds=(1, 20000), usual=(4, 2000))
    track_eccentricity: float = quantity_field(
        "m", "any", bounds=(-50.0, 50.0), usual=(-10.0, 10.0)
    )
    spans: tuple[float, ...] | None = quantity_field(
        "m", default=None, bounds=(1.0, 2000.0), usual=(5.0, 300.0)
    )

    def _check(self) -> None:
        if not isinstance(self.number_of_elements, int):
            raise ParameterError(
                "BridgeGeometry.number_of_elements must be an integer [-], "
                f"got {self.number_of_elements!r}"
            )
        if self.spans is None:
            return
        if len(self.spans) < 1:
            raise ParameterError("BridgeGeometry.spans must list at least one span [m], got []")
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


@dataclass(frozen=True, slots=True)
class Supports(Parameters):
    """Bearings: the nodal degrees of freedom held at the first and the last node, and at the
    intermediate supports of a continuous deck.

    Parameters
    ----------
    start : tuple of str
        DOFs held at node 1, from ``ux uy uz rx ry rz``.
    end : tuple of str
        DOFs held at the last node.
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
    frequencies : tuple of float
        The two reference frequencies [Hz] (the paper's 3.307 and 16.30 Hz, its modes 1 and 5),
        used when ``reference = "frequencies"``.
    modes : tuple of int
        The two mode numbers (1-based) of our own beam model, used when ``reference = "modes"``.
    reference : {"frequencies", "modes"}
        Which of the two the Rayleigh coefficients are fitted to.
    """

    damping_ratio: float = quantity_field("-", "fraction", usual=(0.002, 0.1))
    frequencies: tuple[float, ...] = quantity_field("Hz", bounds=(1e-3, 1e4), usual=(0.1, 1000.0))
    modes: tuple[int, ...] = quantity_field("-", default=(1, 5), bounds=(1, 1000))
    reference: str = choice_field(("frequencies", "modes"), default="frequencies")

    def _check(self) -> None:
        if len(self.frequencies) != 2 or self.frequencies[0] == self.frequencies[1]:
            raise ParameterError(
                f"BridgeDamping.frequencies must be two different frequencies [Hz], "
                f"got {self.frequencies!r}"
            )
        if len(self.modes) != 2 or not all(isinstance(m, int) for m in self.modes):
            raise ParameterError(
                f"BridgeDamping.modes must be two mode numbers [-], got {self.modes!r}"
            )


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
    damping : BridgeDamping
    """

    meta: Meta
    material: Material
    section: BridgeSection
    geometry: BridgeGeometry
    supports: Supports
    damping: BridgeDamping


def load_beam(path: Path, document: dict | None = None) -> Bridge:
    """A beam bridge file (its TOML document when already read); any bridge file:
    :func:`railbridge.bridge.files.load_bridge`."""
    return build_document(Bridge, read_toml(path) if document is None else document, path)
