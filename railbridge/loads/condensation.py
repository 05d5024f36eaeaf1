"""Condensation of a vehicle's wheel-rail contact forces into five loads (pure numpy).

Sign convention (also in the documentation, Theory: conventions): global axes, x forward along
the track, y to the left, z up.
The condensed loads are the resultant of the forces the **wheels exert on the rails** (minus the
rail's force on the wheels), reduced to a reference point, by default the vehicle's centre of
gravity:

- bounce force  F_z = sum f_z (negative: downward; -W for a vehicle at rest) [N]
- sway force    F_y = sum f_y (positive to the left) [N]
- roll moment   M_x = sum (dy f_z - dz f_y) [N m]
- pitch moment  M_y = sum (dz f_x - dx f_z) = -sum dx f_z (no longitudinal contact force) [N m]
- yaw moment    M_z = sum (dx f_y - dy f_x) = sum dx f_y [N m]

with (dx, dy, dz) the wheel contact point minus the reference point. Applying the five loads at
the reference point is statically equivalent to the wheel forces: same resultant force, same
moment about any point.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError

__all__ = ["CONDENSED_LOADS", "condense", "expand_resultant"]

CONDENSED_LOADS = ("bounce force", "sway force", "roll moment", "pitch moment", "yaw moment")
"""Names of the five condensed loads, in the order of :func:`condense`'s columns."""


def condense(
    vertical_force: np.ndarray,
    lateral_force: np.ndarray,
    wheel_positions: Sequence[Sequence[float]],
    reference_point: Sequence[float],
) -> np.ndarray:
    """The five condensed loads from the rail's forces on the wheels.

    Parameters
    ----------
    vertical_force : numpy.ndarray
        Upward force of the rail on each wheel, shape (n_times, n_wheels) or (n_wheels,) [N].
    lateral_force : numpy.ndarray
        Force of the rail on each wheel to the left (+y), same shape [N].
    wheel_positions : sequence of (x, y, z)
        Contact point of each wheel in the vehicle frame [m].
    reference_point : (x, y, z)
        Point the loads are reduced to, in the vehicle frame (the centre of gravity) [m].

    Returns
    -------
    numpy.ndarray
        Shape (n_times, 5) (or (5,)): bounce force [N], sway force [N], roll, pitch and yaw
        moments [N m], in the order of :data:`CONDENSED_LOADS`, as exerted on the track.
    """
    vertical = np.asarray(vertical_force, dtype=float)
    lateral = np.asarray(lateral_force, dtype=float)
    positions = np.asarray(wheel_positions, dtype=float)
    reference = np.asarray(reference_point, dtype=float)
    if vertical.shape != lateral.shape:
        raise ParameterError(
            f"vertical_force and lateral_force must have one shape, got {vertical.shape} "
            f"and {lateral.shape}"
        )
    if positions.ndim != 2 or positions.shape[1] != 3 or positions.shape[0] != vertical.shape[-1]:
        raise ParameterError(
            f"wheel_positions must be {vertical.shape[-1]} points (x, y, z) [m], "
            f"got shape {positions.shape}"
        )
    if reference.shape != (3,):
        raise ParameterError(f"reference_point must be (x, y, z) [m], got {reference_point!r}")
    fz = -vertical  # forces on the track
    fy = -lateral
    dx, dy, dz = (positions - reference).T
    return np.stack(
        [
            fz.sum(axis=-1),
            fy.sum(axis=-1),
            (fz * dy - fy * dz).sum(axis=-1),
            -(fz * dx).sum(axis=-1),
            (fy * dx).sum(axis=-1),
        ],
        axis=-1,
    )


def expand_resultant(
    loads: np.ndarray, point: Sequence[float], reference_point: Sequence[float]
) -> np.ndarray:
    """Force and moment of condensed loads about another point.

    Parameters
    ----------
    loads : numpy.ndarray
        (..., 5) condensed loads at ``reference_point`` (order of :data:`CONDENSED_LOADS`).
    point : (x, y, z)
        The new point [m].
    reference_point : (x, y, z)
        Where the loads act [m].

    Returns
    -------
    numpy.ndarray
        (..., 6): force (0, F_y, F_z) and moment (M_x, M_y, M_z) about ``point``.
    """
    loads = np.asarray(loads, dtype=float)
    lever = np.asarray(reference_point, dtype=float) - np.asarray(point, dtype=float)
    force = np.stack([np.zeros_like(loads[..., 0]), loads[..., 1], loads[..., 0]], axis=-1)
    moment = loads[..., 2:5] + np.cross(lever, force)
    return np.concatenate([force, moment], axis=-1)
