"""The bridge's parameter file: material, section, geometry, supports and damping of the deck.

``models/bridges/*.toml`` (the paper's Table 2 deck is ``box-girder-36m``) holds one table per
class below; :func:`load_bridge` reads it into a frozen :class:`Bridge`. SI units.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..arguments import choice as check_choice
from ..errors import ParameterError
from ..parameters import Meta, Parameters, build_document, choice, quantity, read_toml, resolve

__all__ = [
    "DOF_NAMES",
    "Bridge",
    "BridgeDamping",
    "BridgeGeometry",
    "BridgeSection",
    "Material",
    "Supports",
    "load_bridge",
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

    elastic_modulus: float = quantity("N/m^2", bounds=(1e6, 1e13), usual=(5e9, 2.5e11))
    poisson_ratio: float = quantity("-", "fraction", bounds=(0.0, 0.5), usual=(0.1, 0.35))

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

    area: float = quantity("m^2", bounds=(1e-4, 1e3), usual=(0.01, 100.0))
    vertical_bending_inertia: float = quantity("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    lateral_bending_inertia: float = quantity("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    torsion_constant: float = quantity("m^4", bounds=(1e-8, 1e5), usual=(1e-4, 1e4))
    mass_per_length: float = quantity("kg/m", bounds=(1.0, 1e7), usual=(100.0, 1e6))
    torsional_mass_inertia: float = quantity("kg m^2/m", bounds=(1e-3, 1e10), usual=(1.0, 1e8))
    bending_mass_inertia: float = quantity("kg m^2/m", bounds=(1e-3, 1e10), usual=(1.0, 1e8))

    @property
    def density(self) -> float:
        """Equivalent material density m / A [kg/m^3]."""
        return self.mass_per_length / self.area


@dataclass(frozen=True, slots=True)
class BridgeGeometry(Parameters):
    """Span and discretisation.

    Parameters
    ----------
    span_length : float
        Distance between the bearings L [m].
    number_of_elements : int
        Number of beam elements along the span [-].
    track_eccentricity : float
        Lateral distance of the track axis from the deck axis, positive to the left (+y) [m].
    """

    span_length: float = quantity("m", bounds=(1.0, 2000.0), usual=(5.0, 300.0))
    number_of_elements: int = quantity("-", bounds=(1, 20000), usual=(4, 2000))
    track_eccentricity: float = quantity("m", "any", bounds=(-50.0, 50.0), usual=(-10.0, 10.0))

    def _check(self) -> None:
        if not isinstance(self.number_of_elements, int):
            raise ParameterError(
                "BridgeGeometry.number_of_elements must be an integer [-], "
                f"got {self.number_of_elements!r}"
            )

    @property
    def element_length(self) -> float:
        """Length of one element [m]."""
        return self.span_length / self.number_of_elements

    @property
    def number_of_nodes(self) -> int:
        """Number of beam nodes [-]."""
        return self.number_of_elements + 1


@dataclass(frozen=True, slots=True)
class Supports(Parameters):
    """Bearings: the nodal degrees of freedom held at the first and the last node.

    Parameters
    ----------
    start : tuple of str
        DOFs held at node 1, from ``ux uy uz rx ry rz``.
    end : tuple of str
        DOFs held at the last node.
    """

    start: tuple[str, ...] = ("ux", "uy", "uz", "rx")
    end: tuple[str, ...] = ("uy", "uz", "rx")

    def _check(self) -> None:
        for name in ("start", "end"):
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

    damping_ratio: float = quantity("-", "fraction", usual=(0.002, 0.1))
    frequencies: tuple[float, ...] = quantity("Hz", bounds=(1e-3, 1e4), usual=(0.1, 1000.0))
    modes: tuple[int, ...] = quantity("-", default=(1, 5), bounds=(1, 1000))
    reference: str = choice(("frequencies", "modes"), default="frequencies")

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
    """A simply supported beam bridge: the paper's Table 2 deck.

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


def load_bridge(name_or_path: str | Path) -> Bridge:
    """Load a bridge file by catalogue name (``"box-girder-36m"``) or by path."""
    path = resolve("bridges", name_or_path)
    return build_document(Bridge, read_toml(path), path)
