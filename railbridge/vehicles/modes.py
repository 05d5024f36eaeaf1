"""Natural frequencies and named mode shapes of a vehicle, by Exudyn on the assembled system.

The vehicle is built by :func:`railbridge.vehicles.assembly.build_vehicle` exactly as it runs (wheel
contact points held at their prescribed positions), and ``mbs.ComputeODE2Eigenvalues`` gives the
undamped modes of the held system. Each mode is then named from its modal kinetic energy per body
and DOF (:meth:`VehicleType.mode_label`). Exactly repeated frequencies (a car's two bogies pitching
on their own) leave the eigenvectors of the pair arbitrary; they are turned into the symmetric and
antisymmetric combinations of the vehicle's mirror pairs, antisymmetric ("opposite") first.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..arguments import integer
from .assembly import assembled_vehicle
from .base import VehicleType

__all__ = ["VehicleModes", "vehicle_modes"]

CACHED_MODES = 32
"""How many vehicles' modes a process keeps (they do not change between the runs of a study)."""

DEGENERATE_TOLERANCE = 1e-6
"""Relative frequency difference under which two modes count as one repeated frequency."""


@dataclass(frozen=True)
class VehicleModes:
    """Undamped modes of a vehicle.

    Parameters
    ----------
    frequencies : numpy.ndarray
        Natural frequencies, ascending [Hz].
    labels : tuple of str
        What motion dominates each mode.
    dofs : tuple of (str, str)
        The (body, dof) of each row of ``shapes``.
    shapes : numpy.ndarray
        Mode shapes, one column per mode, mass-normalised [m or rad per sqrt(kg)].
    energy : numpy.ndarray
        Share of each mode's kinetic energy in each (body, dof), columns summing to 1 [-].
    gravity_stiffness : bool
        The reading of gravity the modes belong to.
    """

    frequencies: np.ndarray
    labels: tuple[str, ...]
    dofs: tuple[tuple[str, str], ...]
    shapes: np.ndarray
    energy: np.ndarray
    gravity_stiffness: bool

    def __len__(self) -> int:
        return len(self.frequencies)

    def table(self) -> list[dict[str, object]]:
        """One row per mode: ``{"mode": 1-based, "frequency_hz": ..., "label": ...}``."""
        return [
            {"mode": i + 1, "frequency_hz": float(f), "label": label}
            for i, (f, label) in enumerate(zip(self.frequencies, self.labels, strict=True))
        ]


def _mass_diagonal(vehicle: VehicleType, dofs: tuple[tuple[str, str], ...]) -> np.ndarray:
    bodies = {b.name: b for b in vehicle.bodies()}
    inertia_index = {"rx": 0, "ry": 1, "rz": 2}
    return np.array(
        [
            bodies[b].mass if d in ("x", "y", "z") else bodies[b].inertia[inertia_index[d]]
            for b, d in dofs
        ]
    )


def _resolve_repeated(
    frequencies: np.ndarray,
    shapes: np.ndarray,
    mass: np.ndarray,
    dofs: tuple[tuple[str, str], ...],
    pairs: tuple[tuple[str, str], ...],
) -> np.ndarray:
    """Rotate each cluster of repeated modes into mirror-symmetric and antisymmetric shapes."""
    if not pairs:
        return shapes
    index = {dof: i for i, dof in enumerate(dofs)}
    swap = np.arange(len(dofs))
    for first, second in pairs:
        for (body, dof), i in index.items():
            if body == first:
                j = index[(second, dof)]
                swap[i], swap[j] = j, i
    shapes = shapes.copy()
    start = 0
    while start < len(frequencies):
        stop = start + 1
        while (
            stop < len(frequencies)
            and abs(frequencies[stop] - frequencies[start])
            <= DEGENERATE_TOLERANCE * frequencies[start]
        ):
            stop += 1
        if stop - start > 1:
            basis = shapes[:, start:stop]
            mirror = basis.T @ (mass[:, None] * basis[swap, :])
            values, vectors = np.linalg.eigh(0.5 * (mirror + mirror.T))
            shapes[:, start:stop] = basis @ vectors[:, np.argsort(values)]
        start = stop
    return shapes


@functools.lru_cache(maxsize=CACHED_MODES)
def vehicle_modes(
    vehicle: VehicleType,
    *,
    gravity: float,
    gravity_stiffness: bool = False,
    number_of_modes: int | None = None,
) -> VehicleModes:
    """Natural frequencies and named modes of a vehicle, by Exudyn.

    Parameters
    ----------
    vehicle : VehicleType
        The vehicle.
    gravity : float
        Gravitational acceleration [m/s^2].
    gravity_stiffness : bool
        False: modes about the unloaded reference state (the paper's linear model, Table 3);
        True: modes about the static equilibrium under gravity, with the preload's geometric
        stiffness.
    number_of_modes : int, optional
        How many of the lowest modes to return; all by default.

    Returns
    -------
    VehicleModes
        Computed once per vehicle, reading and process (kept, read-only).
    """
    if number_of_modes is not None:
        integer("number_of_modes", number_of_modes, minimum=1)
    dofs, frequencies, shapes = _held_modes(vehicle, gravity, gravity_stiffness)
    mass = _mass_diagonal(vehicle, dofs)
    shapes = _resolve_repeated(frequencies, shapes, mass, dofs, vehicle.mirror_pairs)
    energy = mass[:, None] * shapes**2
    energy /= energy.sum(axis=0, keepdims=True)
    labels = _labels(vehicle, dofs, shapes, energy)
    count = len(frequencies) if number_of_modes is None else min(number_of_modes, len(frequencies))
    arrays = [np.array(a) for a in (frequencies[:count], shapes[:, :count], energy[:, :count])]
    for array in arrays:
        array.setflags(write=False)
    return VehicleModes(
        frequencies=arrays[0],
        labels=tuple(labels[:count]),
        dofs=dofs,
        shapes=arrays[1],
        energy=arrays[2],
        gravity_stiffness=gravity_stiffness,
    )


def _held_modes(
    vehicle: VehicleType, gravity: float, gravity_stiffness: bool
) -> tuple[tuple[tuple[str, str], ...], np.ndarray, np.ndarray]:
    """Exudyn's undamped modes of the assembled vehicle, its wheels and held body DOFs held:
    (the free body DOFs, the frequencies [Hz], the shapes on those DOFs)."""
    exudyn_system, system = assembled_vehicle(
        vehicle, gravity=gravity, gravity_stiffness=gravity_stiffness, settled=gravity_stiffness
    )
    mbs = exudyn_system.mbs
    held = system.held_coordinates(mbs)
    values, vectors = mbs.ComputeODE2Eigenvalues(
        constrainedCoordinates=held,
        ignoreAlgebraicEquations=True,
        numberOfEigenvalues=vehicle.number_of_dofs,
    )
    coordinates = system.body_coordinates(mbs)
    dofs = tuple(coordinates)
    rows = np.array([coordinates[d] for d in dofs])
    frequencies = np.sqrt(np.abs(np.asarray(values))) / (2.0 * np.pi)
    return dofs, frequencies, np.asarray(vectors)[rows, :]


def _labels(
    vehicle: VehicleType,
    dofs: tuple[tuple[str, str], ...],
    shapes: np.ndarray,
    energy: np.ndarray,
) -> list[str]:
    """Each mode's name from its kinetic energy and shape per body and DOF
    (:meth:`VehicleType.mode_label`)."""
    labels = []
    for k in range(shapes.shape[1]):
        by_body: dict[str, dict[str, float]] = {}
        shape_by_body: dict[str, dict[str, float]] = {}
        for i, (body, dof) in enumerate(dofs):
            by_body.setdefault(body, {})[dof] = float(energy[i, k])
            shape_by_body.setdefault(body, {})[dof] = float(shapes[i, k])
        labels.append(vehicle.mode_label(by_body, shape_by_body))
    return labels
