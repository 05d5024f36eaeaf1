"""Modes of the deck: the undamped eigenpairs of the assembled beam, named by their motion.

Pure numpy/scipy: the dense generalized symmetric eigenproblem on the free DOFs
(:func:`beam_modes`); :func:`railbridge.bridge.exudyn_model.exudyn_beam_modes` solves the same
problem in Exudyn (a second method, compared in the tests). Each mode is named after the DOF
family holding most of its modal kinetic energy (``"vertical bending 1"``, ``"torsion 1"``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse

from ..arguments import choice, integer, number
from ..errors import ParameterError
from .beam import DOFS_PER_NODE, BeamModel
from .parameters import DOF_NAMES

MODAL_CUTOFF_FREQUENCY = 700.0
"""Highest mode the modal bridge keeps by default [Hz] (73 modes of the paper's 438-DOF deck),
with the static correction of the rest.

Chosen by the agreement with the FE bridge on the paper's three cases at the default step, the
largest peak-normalised difference on a Table 4 history. It was 1.64 % with 100 Hz (15 modes;
Y reaction at node 1), 0.50 % with 500 Hz and 0.37 % with 700 Hz. On the deck acceleration
counted to 30 Hz it was 0.49 %, 0.21 % and 0.17 %. scripts/benchmark.py reports it as
modal_vs_fe_max_relative_difference."""
STEPS_PER_BRIDGE_PERIOD = 20
"""Steps per period of the highest deck frequency of interest [-]."""


def resolving_step(highest_frequency: float, base_step: float) -> float:
    """The largest multiple of ``base_step`` (the cars' step) that puts
    :data:`STEPS_PER_BRIDGE_PERIOD` steps on a period of ``highest_frequency`` (at least one
    ``base_step``) [s]."""
    multiple = max(
        1, int(np.floor(1.0 / (STEPS_PER_BRIDGE_PERIOD * highest_frequency) / base_step))
    )
    return multiple * base_step


MODAL_INTEGRATORS = ("recurrence", "exudyn")
"""How the modal bridge steps its modal equations, both Newmark's average acceleration: its exact
recurrence per mode in numpy, or Exudyn (:mod:`railbridge.bridge.modal_passage`)."""

__all__ = [
    "MODE_FAMILIES",
    "BeamModes",
    "beam_modes",
    "beam_modes_below",
    "check_number_of_modes",
    "classify_modes",
    "modes_from_eigenpairs",
]

CACHED_MODES = 32
"""How many (beam, number of modes) modal analyses a process keeps."""

MODE_FAMILIES: dict[str, tuple[str, ...]] = {
    "axial": ("ux",),
    "lateral bending": ("uy", "rz"),
    "vertical bending": ("uz", "ry"),
    "torsion": ("rx",),
}
"""DOF families used to name a mode by its modal kinetic energy."""


@dataclass(frozen=True, slots=True)
class BeamModes:
    """Undamped modes of the beam.

    Parameters
    ----------
    frequencies : numpy.ndarray
        Natural frequencies, ascending [Hz].
    shapes : numpy.ndarray
        Mass-normalised mode shapes in columns, full global vectors with zeros at the
        constrained DOFs, shape (number of DOFs, number of modes) [m/sqrt(kg), rad/sqrt(kg m^2)].
    names : tuple of str
        Name of each mode from its dominant DOF family by modal kinetic energy:
        ``"vertical bending k"``, ``"lateral bending k"``, ``"torsion k"``, ``"axial k"``.
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    names: tuple[str, ...]

    @property
    def number_of_modes(self) -> int:
        """Number of modes [-]."""
        return int(self.frequencies.size)

    def frequency(self, name: str) -> float:
        """Frequency of the mode called ``name`` (``"torsion 1"``) [Hz]."""
        if name not in self.names:
            raise ParameterError(
                f"name must be one of the computed modes ({', '.join(self.names)}), got {name!r}"
            )
        return float(self.frequencies[self.names.index(name)])

    def family(self, family: str) -> np.ndarray:
        """Frequencies of one family (``"vertical bending"``, ...), ascending [Hz]."""
        choice("family", family, MODE_FAMILIES)
        return np.array(
            [
                f
                for f, n in zip(self.frequencies, self.names, strict=True)
                if n.rsplit(" ", 1)[0] == family
            ]
        )


def classify_modes(mass_matrix: scipy.sparse.spmatrix, shapes: np.ndarray) -> tuple[str, ...]:
    """Name each mode after the DOF family holding most of its modal kinetic energy.

    Parameters
    ----------
    mass_matrix : scipy.sparse matrix
        Global mass matrix [kg, kg m, kg m^2].
    shapes : numpy.ndarray
        Mode shapes in columns, full global vectors.

    Returns
    -------
    tuple of str
        ``"<family> k"`` per mode, k counting within the family from 1.
    """
    shapes = np.asarray(shapes, dtype=float)
    size = shapes.shape[0]
    if mass_matrix.shape != (size, size):
        raise ParameterError(
            f"mass_matrix must be {size}x{size} to match shapes, got {mass_matrix.shape}"
        )
    dof_family = np.arange(size) % DOFS_PER_NODE
    energies = []
    mass = scipy.sparse.csr_matrix(mass_matrix)
    for dof_names in MODE_FAMILIES.values():
        mask = np.isin(dof_family, [DOF_NAMES.index(n) for n in dof_names]).astype(float)
        part = shapes * mask[:, None]
        energies.append(np.einsum("ij,ij->j", part, mass @ part))
    dominant = np.argmax(np.array(energies), axis=0)
    families = list(MODE_FAMILIES)
    counts = dict.fromkeys(families, 0)
    names = []
    for index in dominant:
        family = families[index]
        counts[family] += 1
        names.append(f"{family} {counts[family]}")
    return tuple(names)


def check_number_of_modes(number_of_modes: int, available: int) -> int:
    """A number of modes in 1 ... ``available`` (the free DOFs) [-]."""
    integer("number_of_modes", number_of_modes)
    if number_of_modes <= 0:
        raise ParameterError(f"number_of_modes must be > 0 [-], got {number_of_modes!r}")
    if number_of_modes > available:
        raise ParameterError(
            f"number_of_modes must be <= {available} (free DOFs) [-], got {number_of_modes!r}"
        )
    return int(number_of_modes)


def modes_from_eigenpairs(
    model: BeamModel, eigenvalues: np.ndarray, free_shapes: np.ndarray
) -> BeamModes:
    """Build :class:`BeamModes` from eigenpairs on the free DOFs.

    Parameters
    ----------
    model : BeamModel
        The beam the eigenpairs belong to.
    eigenvalues : numpy.ndarray
        Squared circular frequencies omega^2 [1/s^2], any order.
    free_shapes : numpy.ndarray
        Eigenvectors in columns, either on the free DOFs or full global vectors.

    Returns
    -------
    BeamModes
        Sorted by frequency, shapes mass-normalised and expanded to the full DOF set.
    """
    eigenvalues = np.asarray(eigenvalues, dtype=float)
    free_shapes = np.asarray(free_shapes, dtype=float)
    order = np.argsort(eigenvalues)
    eigenvalues, free_shapes = eigenvalues[order], free_shapes[:, order]
    if free_shapes.shape[0] == model.number_of_dofs:
        shapes = free_shapes.copy()
        shapes[model.constrained_dofs] = 0.0
    else:
        shapes = np.zeros((model.number_of_dofs, eigenvalues.size))
        shapes[model.free_dofs] = free_shapes
    modal_mass = np.einsum("ij,ij->j", shapes, model.mass_matrix @ shapes)
    shapes = shapes / np.sqrt(modal_mass)
    frequencies = np.sqrt(np.abs(eigenvalues)) / (2.0 * np.pi)
    return BeamModes(
        frequencies=_read_only(frequencies),
        shapes=_read_only(shapes),
        names=classify_modes(model.mass_matrix, shapes),
    )


@functools.lru_cache(maxsize=CACHED_MODES)
def beam_modes(model: BeamModel, number_of_modes: int) -> BeamModes:
    """The lowest undamped modes of the beam (dense generalized symmetric eigenproblem).

    Kept per beam (by identity: :func:`railbridge.bridge.beam.beam_model` gives one beam per
    bridge) and number of modes, so that the runs of a study compute them once.

    Parameters
    ----------
    model : BeamModel
        The assembled beam.
    number_of_modes : int
        How many of the lowest modes to return [-].

    Returns
    -------
    BeamModes
        Frequencies [Hz], mass-normalised shapes and names.
    """
    if not isinstance(model, BeamModel):
        raise ParameterError(f"model must be a BeamModel, got {type(model).__name__}")
    check_number_of_modes(number_of_modes, model.free_dofs.size)
    return _dense_modes(model, subset_by_index=[0, int(number_of_modes) - 1])


def _dense_modes(model: BeamModel, **subset: list[float]) -> BeamModes:
    """The modes of the beam's dense generalized symmetric eigenproblem on its free DOFs, the
    subset of eigenpairs as ``scipy.linalg.eigh`` takes it (``subset_by_index`` or
    ``subset_by_value``); none if the subset holds none."""
    free = model.free_dofs
    stiffness = model.stiffness_matrix[free][:, free].toarray()
    mass = model.mass_matrix[free][:, free].toarray()
    eigenvalues, vectors = scipy.linalg.eigh(stiffness, mass, **subset)
    return modes_from_eigenpairs(model, eigenvalues, vectors)


def beam_modes_below(model: BeamModel, cutoff_frequency: float) -> BeamModes:
    """Every undamped mode of the beam up to ``cutoff_frequency`` [Hz], and none above.

    LAPACK computes the eigenvalues of at most (2 pi f_c)^2 alone (``subset_by_value``), with
    their vectors: for the paper's deck and 700 Hz, 73 of 431. They are the same eigenpairs as
    :func:`beam_modes`' lowest ones to the dense solver's accuracy, each omega^2 within a few
    eps lambda_max (tests/test_table3_bridge.py). A shape's sign is LAPACK's either way, and a
    cutoff within that accuracy of a mode's frequency may keep it or not. Kept per beam (by
    identity) and cutoff, the cutoff checked first.

    Parameters
    ----------
    model : BeamModel
    cutoff_frequency : float
        [Hz], > 0.

    Returns
    -------
    BeamModes

    Raises
    ------
    ParameterError
        If the cutoff is not a positive number of hertz, or keeps no mode (the message gives
        the lowest frequency).
    """
    if not isinstance(model, BeamModel):
        raise ParameterError(f"model must be a BeamModel, got {type(model).__name__}")
    return _beam_modes_below(model, number("cutoff_frequency", cutoff_frequency, "Hz", "positive"))


@functools.lru_cache(maxsize=CACHED_MODES)
def _beam_modes_below(model: BeamModel, cutoff_frequency: float) -> BeamModes:
    circular = 2.0 * math.pi * cutoff_frequency
    # a float's square overflows (an error, not inf) above 1.3e154 rad/s: every mode then
    upper = circular * circular if circular < HIGHEST_CIRCULAR_CUTOFF else math.inf
    modes = _dense_modes(model, subset_by_value=[-math.inf, upper])
    if modes.frequencies.size == 0:
        lowest = beam_modes(model, 1).frequencies[0]
        raise ParameterError(
            f"cutoff_frequency {cutoff_frequency} Hz keeps no mode (the lowest is {lowest:.6g} Hz)"
        )
    return modes


HIGHEST_CIRCULAR_CUTOFF = 1e150
"""[rad/s]: a cutoff above it keeps every mode (its square would overflow a float)."""


def _read_only(array: np.ndarray) -> np.ndarray:
    array = np.array(array)
    array.setflags(write=False)
    return array
