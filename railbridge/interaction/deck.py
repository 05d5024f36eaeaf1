"""A deck on its modes inside a coupled Exudyn system: the modes, and the items that carry them.

:class:`ModalDeck` holds the vertical modes a coupled run keeps (closed-form for a simple span,
:func:`closed_form_deck`; or a beam's, :func:`beam_deck`); :func:`add_modal_deck` puts them in an
Exudyn system as one ``NodeGenericODE2`` of modal coordinates. The solver settings of the coupled
steps are here too.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import exudyn as exu
import numpy as np
from exudyn.itemInterface import (
    NodeGenericODE2,
    ObjectGenericODE2,
)

from ..bridge.beam import BeamModel, hermite_shapes
from ..bridge.damping import RayleighDamping
from ..bridge.modal_passage import modal_basis
from ..bridge.simple_span import SimpleSpan

__all__ = [
    "ModalDeck",
    "beam_deck",
    "closed_form_deck",
]

NEWTON_TOLERANCES = (1e-10, 1e-10)
"""(relative, absolute) tolerances of the modified Newton iteration of a coupled step [-]: the
constraint's row moves each step, so the iteration (not one solve) closes each step."""

SPECTRAL_RADIUS = 1.0
"""Generalized-alpha's spectral radius at infinity [-]: 1 is the undamped trapezoidal rule's
accuracy (no numerical damping of the benchmark's undamped beam)."""

CONSTRAINT_SPECTRAL_RADIUS = 0.9
"""Spectral radius of :func:`coupled_crossing`, whose contact forces are the constraints'
Lagrange multipliers [-]. At 1 (the trapezoidal rule) an index-3 multiplier oscillates from step
to step. On the paper's car and bridge that put the contact force 11 % of its dynamic range from
the independent solution, the deflection and the carbody's acceleration within 1.4e-5 all the
same. At 0.9 it is 1.9 %, the deflection and acceleration as before."""

STEPS_PER_PERIOD = 100
"""Default steps per period of the highest mode kept and of the vehicle [-]."""


# --------------------------------------------------------------------------------------------
# Any vehicle type on a deck's modes
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class ModalDeck:
    """A deck on its modes, as the coupled crossing needs it: per mode its circular frequency,
    modal mass and modal damping, and its shapes at the nodes along the track, from which the
    vertical displacement of a rail point at (x, y) is interpolated.

    Parameters
    ----------
    span_length : float
        [m]; the track leaves the deck at 0 and at the span length.
    omega, modal_mass, modal_damping : numpy.ndarray
        (modes,) [rad/s], [kg], [kg/s] (the diagonal damping c_j).
    nodes : numpy.ndarray
        (n_nodes,) x of the nodes [m].
    vertical, slope, twist : numpy.ndarray
        (n_nodes, modes) each mode's uz [m], its ry (= -dw/dx) [rad] and its rx [rad] at the
        nodes: uz by Hermite cubics (uz and ry), the twist linear, y rx added at lateral offset y.
    """

    span_length: float
    omega: np.ndarray
    modal_mass: np.ndarray
    modal_damping: np.ndarray
    nodes: np.ndarray
    vertical: np.ndarray
    slope: np.ndarray
    twist: np.ndarray

    @property
    def number_of_modes(self) -> int:
        return int(self.omega.size)

    def rows(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(n_points, modes): each mode's vertical displacement at the rail points (x, y) (zero
        off the deck)."""
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        element, xi, (n1, n2, n3, n4) = element_weights(self.nodes, x)
        a, b = element, element + 1
        # w = N1 uz_a - N2 ry_a + N3 uz_b - N4 ry_b (ry = -dw/dx), the twist linear
        vertical = (
            n1[:, None] * self.vertical[a]
            - n2[:, None] * self.slope[a]
            + n3[:, None] * self.vertical[b]
            - n4[:, None] * self.slope[b]
        )
        twist = (1 - xi)[:, None] * self.twist[a] + xi[:, None] * self.twist[b]
        on = (x >= 0.0) & (x <= self.span_length)
        return np.where(on[:, None], vertical + y[:, None] * twist, 0.0)


def closed_form_deck(beam: SimpleSpan, modes: int, nodes: int = 201) -> ModalDeck:
    """The simply supported beam's closed-form modes, sin(j pi x / L), as a modal deck.

    The shapes are sampled at ``nodes`` points with their slopes, so that the Hermite
    interpolation between them is of fourth order.

    Parameters
    ----------
    beam : SimpleSpan
    modes : int
        How many bending modes [-].
    nodes : int
        Sample points along the span [-].

    Returns
    -------
    ModalDeck
    """
    x = np.linspace(0.0, beam.span_length, nodes)
    omega = beam.angular_frequencies(modes)
    j = np.arange(1, modes + 1) * math.pi / beam.span_length
    masses = np.full(modes, beam.modal_mass)
    return ModalDeck(
        span_length=beam.span_length,
        omega=omega,
        modal_mass=masses,
        modal_damping=2.0 * beam.damping_ratio * omega * masses,
        nodes=x,
        vertical=np.sin(np.outer(x, j)),
        slope=-(j * np.cos(np.outer(x, j))),
        twist=np.zeros((nodes, modes)),
    )


def beam_deck(
    model: BeamModel,
    *,
    cutoff_frequency: float,
    damping: RayleighDamping | tuple[float, float] | None = None,
    families: tuple[str, ...] | None = ("vertical bending", "torsion"),
) -> ModalDeck:
    """A railbridge beam's mass-normalised modes up to the cutoff, as a modal deck.

    Parameters
    ----------
    model : BeamModel
    cutoff_frequency : float
        Highest mode kept [Hz].
    damping : RayleighDamping or (alpha, beta), optional
        Rayleigh damping, alpha + beta omega^2 per mode; None: undamped.
    families : tuple of str or None
        The mode families kept; by default the vertical ones and the twist that an eccentric
        track feels. None: every mode.

    Returns
    -------
    ModalDeck
    """
    basis = modal_basis(model, float(cutoff_frequency), families)
    shapes = basis.modes.shapes
    omega = basis.omega
    alpha, beta = damping if damping is not None else (0.0, 0.0)
    per_node = shapes.reshape(model.number_of_nodes, 6, -1)
    return ModalDeck(
        span_length=float(model.node_positions[-1]),
        omega=omega,
        modal_mass=np.ones(omega.size),
        modal_damping=alpha + beta * omega**2,
        nodes=np.asarray(model.node_positions, dtype=float),
        vertical=per_node[:, 2, :],
        slope=per_node[:, 4, :],
        twist=per_node[:, 3, :],
    )


def add_node(mbs: Any, size: int) -> int:
    """A ``NodeGenericODE2`` of ``size`` coordinates, at zero and at rest."""
    zeros = [0.0] * size
    return mbs.AddNode(
        NodeGenericODE2(
            numberOfODE2Coordinates=size,
            referenceCoordinates=zeros,
            initialCoordinates=zeros,
            initialCoordinates_t=zeros,
        )
    )


def add_modal_deck(mbs: Any, masses: np.ndarray, stiffness: np.ndarray, damping: np.ndarray) -> int:
    """The deck's modal coordinates: one node, its diagonal mass, stiffness and damping."""
    node = add_node(mbs, masses.size)
    mbs.AddObject(
        ObjectGenericODE2(
            nodeNumbers=[node],
            massMatrix=exu.MatrixContainer(np.diag(masses)),
            stiffnessMatrix=exu.MatrixContainer(np.diag(stiffness)),
            dampingMatrix=exu.MatrixContainer(np.diag(damping)),
        )
    )
    return node


def element_weights(
    nodes: np.ndarray, x: np.ndarray
) -> tuple[np.ndarray, np.ndarray, tuple[np.ndarray, ...]]:
    """The element of each point x among the nodes, its local xi in [0, 1] and the four Hermite
    weights (N1, N2, N3, N4) of w = N1 w_a + N2 w'_a + N3 w_b + N4 w'_b (N2, N4 with the
    element's length)."""
    element = np.clip(np.searchsorted(nodes, x, side="right") - 1, 0, nodes.size - 2)
    length = nodes[element + 1] - nodes[element]
    xi = np.clip((x - nodes[element]) / length, 0.0, 1.0)
    return element, xi, hermite_shapes(xi, length)
