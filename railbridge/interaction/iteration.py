"""A scenario's train coupled to its FE or modal bridge by iteration.

The cars run on the deck's motion under their wheels, the deck takes the cars' new loads, and
the two are repeated until the deck's motion under the wheels stops changing (a fixed point,
accelerated by Anderson mixing). Used by ``[passage] interaction = "coupled"``. The fixed point
is compared with the monolithic Exudyn solution
(:func:`railbridge.interaction.crossing.coupled_crossing`) in the verification manual.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..arguments import integer, number
from ..bridge.beam import BeamModel
from ..errors import ParameterError, SimulationError
from ..vehicles.linear import input_positions, linear_vehicle
from ..vehicles.train import Train
from ..vehicles.train_run import TrainRun
from .deck import element_weights

__all__ = [
    "Coupling",
    "couple_train",
    "coupled_train_run",
    "deck_motion",
]


# --------------------------------------------------------------------------------------------
# A scenario's train on its bridge (FE or modal), by iteration
# --------------------------------------------------------------------------------------------

COUPLING_TOLERANCE = 1e-4
"""The iteration of :func:`couple_train` has converged when the deck's motion under the wheels
changes by less than this fraction of its largest value from one iteration to the next [-].
Measured on the paper's n = 5 case (modal bridge), against the iteration run on to 1e-7: at
1e-4 (6 iterations) every Table 4 maximum and the deck and carbody accelerations within 5e-5 of
it; at 1e-3 (4 iterations) within 1e-4; the coupling changes them by 0.15-12 %."""

MAXIMUM_ITERATIONS = 30
"""Bridge solves :func:`couple_train` makes at most after the uncoupled one [-]."""

ANDERSON_MEMORY = 5
"""Iterates that Anderson's acceleration of :func:`couple_train` combines [-]."""

NODAL_COMPONENTS = ("uy", "uz", "rx", "ry", "rz")
"""The deck's nodal DOFs from which the motion under a wheel is interpolated."""


@dataclass(frozen=True)
class Coupling:
    """A train's coupled passage, found by iteration.

    Parameters
    ----------
    train_run : TrainRun
        The cars on the deflecting deck: one run per car, each the car's rigid-deck run (rails
        and notches, in Exudyn) plus its linear response to the deck's motion under its wheels.
    response : BridgeResponse or ModalResponse
        The bridge's response to those cars' loads.
    uncoupled : TrainRun
        The cars on the rigid deck (the paper's method, the iteration's start).
    deck_motion : numpy.ndarray
        (n_t, n_inputs, n_cars) the deck's motion under each wheel input (the cars' linear
        model's ``inputs``) at the bridge's steps, with which ``train_run`` ran [m].
    residuals : tuple of float
        The iteration's relative changes of the deck's motion under the wheels, one per bridge
        solve after the uncoupled one; the last is below the tolerance [-].
    tolerance : float
        [-].
    coarse_residuals : tuple of float
        The same on the coarse bridge the iteration began on (the modal bridge beside the FE
        one), one per coarse solve after its uncoupled one; empty without one.
    """

    train_run: TrainRun
    response: Any
    uncoupled: TrainRun
    deck_motion: np.ndarray
    residuals: tuple[float, ...]
    tolerance: float
    coarse_residuals: tuple[float, ...] = ()

    @property
    def iterations(self) -> int:
        """Bridge solves after the uncoupled one [-] (on a coarse bridge: ``coarse_iterations``)."""
        return len(self.residuals)

    @property
    def coarse_iterations(self) -> int:
        """Solves on the coarse bridge after its uncoupled one [-]."""
        return len(self.coarse_residuals)

    def unloading(self) -> dict[str, dict[str, float | bool]]:
        """Each wheel's largest unloading Delta Q / Q_0 over the train (the car where it is
        largest), its car, time and track position, and whether its contact force would have
        become tensile; the keys are the wheel names."""
        out: dict[str, dict[str, float | bool]] = {}
        wheels = {w.name: w for w in self.train_run.train.vehicle.wheels()}
        for car, run in enumerate(self.train_run.runs, start=1):
            for k, name in enumerate(run.wheel_names):
                static = float(run.static_vertical_force[k])
                index = int(np.argmin(run.vertical_force[:, k]))
                unloading = (static - float(run.vertical_force[index, k])) / static
                if name in out and out[name]["max_unloading"] >= unloading:
                    continue
                out[name] = {
                    "car": car,
                    "static_wheel_load_N": static,
                    "max_unloading": unloading,
                    "time_s": float(run.time[index]),
                    "car_position_m": float(run.position[index]),
                    "wheel_position_m": float(run.position[index] + wheels[name].position[0]),
                    "tensile": bool(run.vertical_force[index, k] < 0.0),
                }
        return out


def deck_motion(
    response: Any,
    train: Train,
    head: np.ndarray,
    *,
    eccentricity: float,
    height: float,
) -> np.ndarray:
    """The deck's motion under every wheel of a train, (n_t, n_inputs, n_cars) [m].

    Per car and input of its linear model
    (:attr:`railbridge.vehicles.linear.LinearVehicle.inputs`, (wheel, "y" | "z")), at the
    response's steps. It is the displacement of the rail point at the wheel's track position x,
    lateral position y (the track's eccentricity + the wheel's y) and ``height`` above the beam
    axis, where the loads act. It comes from the nodes' DOFs (Hermite cubics for uz and uy, the
    twist linear): vertical uz + y rx, lateral uy - height rx; zero off the deck.

    The motion is that since t = 0, when the deck is at rest under its own weight: its
    self-weight deflection is there before the train comes, and the rails are laid on it.

    Parameters
    ----------
    response : BridgeResponse or ModalResponse
        The bridge's passage.
    train : Train
    head : numpy.ndarray
        (n_t,) track position of the first car's centre at each step [m].
    eccentricity : float
        Of the track axis from the deck axis, + left [m].
    height : float
        Of the rails above the beam axis [m].
    """
    return DeckSampler(response.model, train, head, eccentricity=eccentricity, height=height)(
        response
    )


class DeckSampler:
    """:func:`deck_motion` for the responses of one bridge, train and time grid: the Hermite
    weights of every wheel input at every step, built once, as one sparse matrix from the
    nodes' DOF histories (uy, uz, rx, ry, rz, step by step) to the motion under the wheels.

    Parameters
    ----------
    model : BeamModel
        The bridge's beam (its nodes).
    train, head, eccentricity, height
        As for :func:`deck_motion`.
    """

    def __init__(
        self,
        model: BeamModel,
        train: Train,
        head: np.ndarray,
        *,
        eccentricity: float,
        height: float,
    ) -> None:
        from scipy.sparse import csr_matrix

        from ..bridge.sections import Readings

        self.readings = Readings.nodal(model, NODAL_COMPONENTS)
        nodes = np.asarray(model.node_positions, dtype=float)
        x, wheel_y, vertical = input_positions(train, head, eccentricity)
        self.shape = x.shape
        rows = np.flatnonzero((x >= nodes[0]) & (x <= nodes[-1]))
        t, point, car = np.unravel_index(rows, x.shape)
        x = x.ravel()[rows]
        element, xi, (n1, n2, n3, n4) = element_weights(nodes, x)
        vertical = vertical[point]
        y = wheel_y[point]
        # vertical: uz (slope -ry) + y rx; lateral: uy (slope +rz) - height rx; rx linear
        translation = np.where(vertical, 1, 0)  # uz, else uy, in NODAL_COMPONENTS
        rotation = np.where(vertical, 3, 4)  # ry, else rz
        sign = np.where(vertical, -1.0, 1.0)
        lever = np.where(vertical, y, -height)
        per_node = len(NODAL_COMPONENTS)
        base = t * (nodes.size * per_node)
        a, b = base + element * per_node, base + (element + 1) * per_node
        columns = np.stack(
            [a + translation, a + rotation, b + translation, b + rotation, a + 2, b + 2], axis=1
        )
        weights = np.stack([n1, sign * n2, n3, sign * n4, lever * (1 - xi), lever * xi], axis=1)
        self.matrix = csr_matrix(
            (weights.ravel(), columns.ravel(), np.arange(0, 6 * rows.size + 1, 6)),
            shape=(rows.size, self.shape[0] * nodes.size * per_node),
        )
        self.rows = rows

    def __call__(self, response: Any) -> np.ndarray:
        """(n_t, n_inputs, n_cars) the deck's motion under the wheels in ``response`` [m]."""
        values = response.read(self.readings)
        values = values - values[:1]
        out = np.zeros(int(np.prod(self.shape)))
        out[self.rows] = self.matrix @ values.ravel()
        return out.reshape(self.shape)


def coupled_train_run(
    uncoupled: TrainRun, motion: np.ndarray, head: np.ndarray, time_step: float
) -> TrainRun:
    """The cars on the deflecting deck: each car's rigid-deck run plus its linear model's
    response to the deck's motion under its wheels (superposition: the paper's linear car).

    The increments, on the bridge's steps, are interpolated at each run's car positions (held at
    their last value beyond the bridge's window).

    Parameters
    ----------
    uncoupled : TrainRun
        The cars on the rigid deck (the linear reading of gravity).
    motion : numpy.ndarray
        (n_t, n_inputs, n_cars) from :func:`deck_motion`, zero at the first step [m].
    head : numpy.ndarray
        (n_t,) the first car's centre at those steps [m].
    time_step : float
        [s] between them.

    Returns
    -------
    TrainRun
    """
    train = uncoupled.train
    linear = linear_vehicle(train.vehicle)
    # each car from just before the deck moves under it, over the same length (the last car's
    # from then to the end): the cars' linear model runs them side by side
    moving = np.any(motion != 0.0, axis=1)
    first = np.maximum(np.argmax(moving, axis=0) - 1, 0) * np.any(moving, axis=0)
    length = motion.shape[0] - int(np.max(first))
    window = np.stack([motion[f : f + length, :, car] for car, f in enumerate(first)], axis=2)
    response = linear.time_response(time_step, window)
    runs = []
    for car in range(1, train.number_of_cars + 1):
        f = int(first[car - 1])
        at = uncoupled.car_position(car, head[f : f + length])
        parts = [response[key][:, :, car - 1] for key in ("contact", "q", "acceleration")]
        runs.append(_car_on_deck(uncoupled.car_run(car), car, linear, np.hstack(parts), at))
    return TrainRun(
        train=train,
        speed=uncoupled.speed,
        runs=tuple(runs),
        car_runs=tuple(range(train.number_of_cars)),
    )


def _car_on_deck(run: Any, car: int, linear: Any, increments: np.ndarray, at: np.ndarray) -> Any:
    """Car ``car``'s rigid-deck run plus its linear response to the deck's motion:
    ``increments`` (n_t, inputs + DOFs + DOFs) the contact forces, displacements and
    accelerations with its centre at ``at`` (n_t,) [m], read at the run's positions."""
    contact, q, acceleration = np.hsplit(
        _on_positions(increments, at, run),
        np.cumsum([len(linear.inputs), len(linear.dofs)]),
    )
    wheel_index = {name: k for k, name in enumerate(run.wheel_names)}
    vertical, lateral = run.vertical_force.copy(), run.lateral_force.copy()
    for j, (name, axis) in enumerate(linear.inputs):
        target = vertical if axis == "z" else lateral
        target[:, wheel_index[name]] += contact[:, j]
    columns = [linear.dofs.index(dof) for dof in run.dofs]
    return dataclasses.replace(
        run,
        car_number=car,
        vertical_force=vertical,
        lateral_force=lateral,
        displacement=run.displacement + q[:, columns],
        acceleration=run.acceleration + acceleration[:, columns],
        metadata={**run.metadata, "interaction": "coupled"},
    )


def couple_train(
    uncoupled: TrainRun,
    response: Any,
    solve: Callable[[TrainRun], Any],
    *,
    head: np.ndarray,
    eccentricity: float,
    height: float,
    tolerance: float = COUPLING_TOLERANCE,
    maximum_iterations: int = MAXIMUM_ITERATIONS,
    coarse_solve: Callable[[TrainRun], Any] | None = None,
) -> Coupling:
    """The train's passage coupled to the deck, by fixed-point iteration from the uncoupled one.

    The iteration is on the deck's motion under the wheels, with Anderson's acceleration. Each
    iteration feeds the deck's motion under every wheel (:func:`deck_motion`) into the cars'
    linear model (:func:`coupled_train_run`) and their loads onto the bridge (``solve``). It
    stops when the motion changes by less than ``tolerance`` of its largest value: the coupled
    solution of the two discretised models, the wheels held on the deflected rails.

    Parameters
    ----------
    uncoupled : TrainRun
        The cars on the rigid deck, in the linear reading of gravity, covering every position
        where a wheel is on the deck.
    response : DeckResponse
        The bridge's response to their loads (the uncoupled passage).
    solve : callable
        A train run to the bridge's response to its loads, on the same steps.
    head : numpy.ndarray
        (n_t,) the first car's centre at the response's steps [m].
    eccentricity, height : float
        The track's eccentricity and the rails' height above the beam axis [m].
    tolerance, maximum_iterations : float, int
        The relative change that ends it [-], the bridge solves it may make [-].
    coarse_solve : callable, optional
        A cheaper solver of the same bridge on the same steps (the modal bridge beside the FE
        one): the iteration converges on it first, then goes on with ``solve``.

    Returns
    -------
    Coupling

    Raises
    ------
    ParameterError
        Cars in the preloaded reading of gravity (the coupling superposes their linear model).
    SimulationError
        If the iteration has not converged after ``maximum_iterations`` solves.
    """
    tolerance = number("tolerance", tolerance, "-", "positive")
    integer("maximum_iterations", maximum_iterations, minimum=1)
    if uncoupled.runs[0].options.gravity_stiffness:
        raise ParameterError(
            "the coupled passage superposes the cars' linear model: it needs "
            "vehicle_run.gravity_stiffness = false (the paper's linear reading), got true"
        )
    sample = _sampler(response, uncoupled.train, head, eccentricity, height)
    iterate = functools.partial(
        _fixed_point,
        uncoupled,
        sample,
        head=head,
        step=float(response.time_step),
        tolerance=tolerance,
        maximum_iterations=maximum_iterations,
    )
    motion, run, response, residuals, coarse = _converged(
        iterate, solve, coarse_solve, uncoupled, response, sample.shape
    )
    return Coupling(run, response, uncoupled, motion, residuals, tolerance, coarse)


def _converged(
    iterate: Callable[..., tuple[np.ndarray, TrainRun, Any, list[float]]],
    solve: Callable[[TrainRun], Any],
    coarse_solve: Callable[[TrainRun], Any] | None,
    uncoupled: TrainRun,
    response: Any,
    shape: tuple[int, ...],
) -> tuple[np.ndarray, TrainRun, Any, tuple[float, ...], tuple[float, ...]]:
    """The iteration from the uncoupled passage (first on the coarse bridge when there is one):
    (the motion under the wheels, the cars' run, the bridge's response, the residuals of
    ``solve``'s bridge, those of the coarse one), the uncoupled starts' trivial residuals
    left out."""
    motion = np.zeros(shape)
    coarse_residuals: list[float] = []
    run = uncoupled
    if coarse_solve is not None:
        # to the coarse bridge's fixed point from its uncoupled passage, then the bridge's own
        # iteration from there (its first residual is the coarse fixed point's on this bridge)
        motion, run, _, coarse_residuals = iterate(
            coarse_solve, motion, uncoupled, coarse_solve(uncoupled)
        )
        response = solve(run)
    motion, run, response, residuals = iterate(solve, motion, run, response)
    if coarse_solve is None:
        residuals = residuals[1:]  # the uncoupled start's trivial 1
    return motion, run, response, tuple(residuals), tuple(coarse_residuals[1:])


def _sampler(
    response: Any, train: Train, head: np.ndarray, eccentricity: float, height: float
) -> Any:
    """The deck's motion under the train's wheels in responses like ``response``: a modes
    file's sampler (:meth:`railbridge.bridge.imported_passage.ImportedResponse.sampler`), else
    a :class:`DeckSampler` of the beam."""
    if hasattr(response, "sampler"):  # a deck of imported modes
        return response.sampler(train, head, eccentricity=eccentricity, height=height)
    return DeckSampler(response.model, train, head, eccentricity=eccentricity, height=height)


def _fixed_point(
    uncoupled: TrainRun,
    sample: Any,
    solve: Callable[[TrainRun], Any],
    motion: np.ndarray,
    run: TrainRun,
    response: Any,
    *,
    head: np.ndarray,
    step: float,
    tolerance: float,
    maximum_iterations: int,
) -> tuple[np.ndarray, TrainRun, Any, list[float]]:
    """From an iterate (the motion under the wheels, the cars run with it and the bridge's
    response to their loads) to the fixed point: (motion, the cars' run, the response, the
    relative change of the motion at each bridge response, the start's first)."""
    residuals: list[float] = []
    images: list[np.ndarray] = []  # G(w_k), the deck's motion the cars' loads give
    changes: list[np.ndarray] = []  # G(w_k) - w_k
    for _ in range(maximum_iterations + 1):
        image = sample(response)
        change = image - motion
        scale = float(np.max(np.abs(image)))
        residuals.append(float(np.max(np.abs(change))) / scale if scale > 0 else 0.0)
        # the uncoupled start's motion (zero) is not an iterate: its residual is 1
        started = len(residuals) > 1 or bool(np.any(motion))
        if residuals[-1] <= tolerance and started or scale == 0.0:
            return motion, run, response, residuals
        images.append(image.ravel()[sample.rows])
        changes.append(change.ravel()[sample.rows])
        motion = np.zeros(image.size)
        motion[sample.rows] = _anderson(images, changes)
        motion = motion.reshape(image.shape)
        del images[: -ANDERSON_MEMORY - 1], changes[: -ANDERSON_MEMORY - 1]
        run = coupled_train_run(uncoupled, motion, head, step)
        response = solve(run)
    raise SimulationError(
        f"the coupled passage did not converge: the deck's motion under the wheels still "
        f"changed by {residuals[-1]:.3g} of its largest value after {maximum_iterations} "
        f"iterations (tolerance {tolerance:g}) [-]"
    )


def _on_positions(values: np.ndarray, at: np.ndarray, run: Any) -> np.ndarray:
    """(n_t, k) values at the car positions ``at`` (increasing) to (n_positions, k) at the
    run's positions, linearly (zero before the first, the last held after)."""
    index = np.clip(np.searchsorted(at, run.position, side="right") - 1, 0, at.size - 2)
    weight = np.clip((run.position - at[index]) / (at[index + 1] - at[index]), 0.0, 1.0)
    out = (1.0 - weight)[:, None] * values[index] + weight[:, None] * values[index + 1]
    out[run.position < at[0]] = 0.0
    return out


def _anderson(images: list[np.ndarray], changes: list[np.ndarray]) -> np.ndarray:
    """The next iterate of w = G(w) by Anderson's acceleration (D. G. Anderson, J. ACM 12,
    1965; H. F. Walker and P. Ni, SIAM J. Numer. Anal. 49, 2011): from the last images
    g_k = G(w_k) and changes f_k = g_k - w_k, g_k - dG gamma with gamma minimising
    |f_k - dF gamma| over the differences of consecutive ones (a plain step g_k at first). For
    an affine G, as here (the cars and the deck are linear), it is GMRES in disguise."""
    if len(images) == 1:
        return images[0]
    d_changes = np.diff(np.array(changes), axis=0).T
    d_images = np.diff(np.array(images), axis=0).T
    gamma = np.linalg.lstsq(d_changes, changes[-1], rcond=None)[0]
    return images[-1] - d_images @ gamma
