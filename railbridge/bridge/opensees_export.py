"""An OpenSeesPy model's deck modes as a railbridge modes file (:mod:`railbridge.bridge.imported`).

The user builds the model in OpenSeesPy as usual, with nodes along the track line; this reads the
eigen-analysis (``ops.eigen``) and each mode's uy, uz and rx at those nodes
(``ops.nodeEigenvector``), and writes the modes file. OpenSees normalises its eigenvectors to
unit modal mass (phi^T M phi = 1; the generalised-eigenvalue solvers), so the modal masses are
1. Needs ``openseespy`` (``pip install 'railbridge[opensees]'``; on Linux it needs the system's
BLAS and LAPACK libraries).

A mode's section forces and reactions are those of its shape: every node of the model set to the
mode's eigenvector (``ops.setNodeDisp``), the elements' end forces in global axes
(``ops.eleResponse(tag, "globalForce")``) and the support reactions (``ops.reactions``,
``ops.nodeReaction``) read from it. The influence lines are linear static analyses of a unit
vertical force, lateral force and torque on each node along the track (``ops.analyze`` with a
``Plain`` pattern, removed after each), the same results read; a model with load patterns of its
own is refused for them (they would enter every analysis).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ParameterError
from .imported import FORCE_KEYS, ImportedModes, write_modes

__all__ = ["build_opensees_beam", "export_opensees_modes"]

OPENSEES_DOFS = {"uy": 2, "uz": 3, "rx": 4}
"""The OpenSees DOF numbers (1-based, 3D, six per node) the modes file takes."""


def export_opensees_modes(
    ops: Any,
    node_tags: list[int],
    number_of_modes: int,
    *,
    name: str,
    source: str = "OpenSeesPy model",
    span_length: float | None = None,
    path: str | Path | None = None,
    solver: str = "-genBandArpack",
    sections: dict[str, tuple[int, str]] | None = None,
    reactions: dict[str, tuple[int, str]] | None = None,
    influence_lines: bool = True,
) -> ImportedModes:
    """Run the eigen-analysis of the current OpenSeesPy model and take its modes along the
    track, with the section forces and reactions the user names, per mode and (by default)
    their influence lines (how: the module docstring).

    Parameters
    ----------
    ops : module
        ``openseespy.opensees``, with the model built (3D, six DOFs per node).
    node_tags : list of int
        The nodes along the track line, in the direction of travel; their x coordinates (from
        the first one) are the stations.
    number_of_modes : int
        [-].
    name, source : str
        For the file's meta.
    span_length : float, optional
        [m]; the stations' extent by default.
    path : str or Path, optional
        Where to write the modes file.
    solver : str
        ``ops.eigen``'s solver.
    sections : dict of str to (int, str), optional
        Each named section as (element tag, ``"end"`` or ``"start"``): the section at that end
        of the element, its six forces in railbridge's convention (the force and moment the
        part of the deck beyond the section exerts on the part before it, global axes:
        :mod:`railbridge.bridge.sections`): the element's end forces at its end node, or minus
        those at its start node. Name the reported sections by position (the quarter span,
        mid-span, ...): a quantity is read from the section at its position.
    reactions : dict of str to (int, str), optional
        Each named reaction as (node tag, DOF ``"ux"`` ... ``"rz"``), the force of the support
        on the deck. Name them as railbridge does (``"start uz"``, ``"end uy"``, ``"start
        rx"``, ...) to have them reported as the Table 4 reactions.
    influence_lines : bool
        Also write the influence lines of the sections and reactions.

    Returns
    -------
    ImportedModes
        The modes file's content (mass-normalised shapes: unit modal masses).

    Raises
    ------
    ParameterError
        Fewer than two nodes, a bad number of modes, section end or reaction DOF, a model not
        held against rigid-body motion, load patterns of its own with the influence lines.
    """
    sections, reactions = _checked_request(node_tags, number_of_modes, sections, reactions)
    eigenvalues = _eigenvalues(ops, solver, number_of_modes)
    x = np.array([ops.nodeCoord(tag)[0] for tag in node_tags], dtype=float)
    stations, shapes = x - x[0], _track_shapes(ops, node_tags, number_of_modes)
    lines_wanted = influence_lines and bool(sections or reactions)
    per_mode, lines = _named_results(
        ops, sections, reactions, node_tags, number_of_modes, lines_wanted
    )
    x_of = _section_positions(ops, sections, x[0])
    if influence_lines and sections:
        stations, shapes, lines = _with_jumps(stations, shapes, lines, sections, x_of)
    modes = ImportedModes(
        name=name,
        source=source,
        span_length=float(stations[-1] if span_length is None else span_length),
        **_modal_fields(stations, eigenvalues, shapes),
        **_named_fields(per_mode, sections, reactions, x_of, lines),
    )
    if path is not None:
        write_modes(modes, path)
    return modes


def _checked_request(
    node_tags: list[int],
    number_of_modes: int,
    sections: dict[str, tuple[int, str]] | None,
    reactions: dict[str, tuple[int, str]] | None,
) -> tuple[dict[str, tuple[int, str]], dict[str, tuple[int, str]]]:
    """Refuse fewer than two nodes, a number of modes that is not a positive integer, a
    section's end other than ``"start"`` or ``"end"``, a reaction's unknown DOF; return the
    named sections and reactions (empty when not given)."""
    if not node_tags or len(node_tags) < 2:
        raise ParameterError("node_tags must name at least two nodes along the track")
    if (
        isinstance(number_of_modes, bool)
        or not isinstance(number_of_modes, int)
        or number_of_modes < 1
    ):
        raise ParameterError(
            f"number_of_modes must be an integer >= 1 [-], got {number_of_modes!r}"
        )
    sections = dict(sections or {})
    reactions = dict(reactions or {})
    for label, (_, end) in sections.items():
        if end not in ("start", "end"):
            raise ParameterError(
                f"sections[{label!r}]: the end must be 'start' or 'end', got {end!r}"
            )
    for label, (_, dof) in reactions.items():
        if dof not in ALL_DOFS:
            raise ParameterError(
                f"reactions[{label!r}]: the DOF must be one of {', '.join(ALL_DOFS)}, got {dof!r}"
            )
    return sections, reactions


def _eigenvalues(ops: Any, solver: str, number_of_modes: int) -> np.ndarray:
    """The model's lowest eigenvalues omega^2 [1/s^2] (``ops.eigen``), all positive."""
    eigenvalues = np.asarray(ops.eigen(solver, number_of_modes), dtype=float)
    if np.any(eigenvalues <= 0):
        raise ParameterError(
            f"the OpenSees model has a non-positive eigenvalue ({eigenvalues.min():g}): is it "
            "held against rigid-body motion?"
        )
    return eigenvalues


def _track_shapes(ops: Any, node_tags: list[int], number_of_modes: int) -> dict[str, np.ndarray]:
    """Each mode's uy, uz and rx at the nodes along the track, (nodes, modes) per DOF
    [mass-normalised: m/sqrt(kg), rad/sqrt(kg)]."""
    return {
        dof: np.array(
            [
                [ops.nodeEigenvector(tag, mode + 1, number) for mode in range(number_of_modes)]
                for tag in node_tags
            ]
        )
        for dof, number in OPENSEES_DOFS.items()
    }


def _check_no_patterns(ops: Any) -> None:
    """Refuse a model with load patterns of its own (they would enter the unit-load analyses)."""
    if list(ops.getPatterns()):
        raise ParameterError(
            "the OpenSees model has load patterns "
            f"({', '.join(str(tag) for tag in ops.getPatterns())}): the influence lines' unit-load "
            "analyses would include them; remove them (ops.remove('loadPattern', tag)) or give "
            "influence_lines=False"
        )


def _named_results(
    ops: Any,
    sections: dict[str, tuple[int, str]],
    reactions: dict[str, tuple[int, str]],
    node_tags: list[int],
    number_of_modes: int,
    influence_lines: bool,
) -> tuple[list[dict[str, float]], dict[str, dict[str, np.ndarray]]]:
    """The named results of each mode's shape (every node set to its eigenvector, the model left
    at rest after) and, with ``influence_lines``, their influence lines at the nodes along the
    track by kind of unit load (a vertical force, a lateral force, a torque) [per N, per N m];
    a model with load patterns of its own is then refused."""
    if influence_lines:
        _check_no_patterns(ops)
    per_mode = [
        _results(
            ops, sections, reactions, lambda tag, dof, m=mode: ops.nodeEigenvector(tag, m, dof)
        )
        for mode in range(1, number_of_modes + 1)
    ]
    _rest(ops)
    lines: dict[str, dict[str, np.ndarray]] = {"vertical": {}, "lateral": {}, "torque": {}}
    if influence_lines:
        for kind, dof in (("vertical", 3), ("lateral", 2), ("torque", 4)):
            rows = [_unit_load_results(ops, sections, reactions, tag, dof) for tag in node_tags]
            lines[kind] = {key: np.array([row[key] for row in rows]) for key in rows[0]}
    return per_mode, lines


def _modal_fields(
    stations: np.ndarray, eigenvalues: np.ndarray, shapes: dict[str, np.ndarray]
) -> dict[str, Any]:
    """The :class:`ImportedModes` fields of the modes: the stations [m], the frequencies [Hz]
    of the eigenvalues [1/s^2], unit modal masses [kg] (OpenSees's mass-normalised shapes), no
    damping, the shapes."""
    return {
        "stations": stations,
        "frequencies": np.sqrt(eigenvalues) / (2.0 * math.pi),
        "modal_masses": np.ones(eigenvalues.size),
        "damping_ratios": None,
        "vertical": shapes["uz"],
        "lateral": shapes["uy"],
        "rotation": shapes["rx"],
    }


def _named_fields(
    per_mode: list[dict[str, float]],
    sections: dict[str, tuple[int, str]],
    reactions: dict[str, tuple[int, str]],
    x_of: dict[str, float],
    lines: dict[str, dict[str, np.ndarray]],
) -> dict[str, Any]:
    """The :class:`ImportedModes` fields of the named results: each section's x along the track
    [m] and six forces per mode [N, N m], each reaction per mode [N, N m], the influence lines."""
    keys = [FORCE_KEYS[force] for force in FORCES]
    return {
        "sections": {
            label: (
                x_of[label],
                {k: np.array([row[f"{label} {k}"] for row in per_mode]) for k in keys},
            )
            for label in sections
        },
        "reactions": {label: np.array([row[label] for row in per_mode]) for label in reactions},
        "influence": lines["vertical"],
        "lateral_influence": lines["lateral"],
        "torque_influence": lines["torque"],
    }


ALL_DOFS = ("ux", "uy", "uz", "rx", "ry", "rz")
FORCES = ("N", "Vy", "Vz", "T", "My", "Mz")
JUMPS = {"vertical": "Vz_N", "lateral": "Vy_N", "torque": "T_N_m"}
"""The section force whose influence line jumps under each kind of unit load."""


def _with_jumps(
    stations: np.ndarray,
    shapes: dict[str, np.ndarray],
    lines: dict[str, dict[str, np.ndarray]],
    sections: dict[str, tuple[int, str]],
    x_of: dict[str, float],
) -> tuple[np.ndarray, dict[str, np.ndarray], dict[str, dict[str, np.ndarray]]]:
    """The stations with one more just inside each section's element
    (:data:`railbridge.bridge.imported_passage.SECTION_SIDE_OFFSET` from the section's node).

    There a section force's influence line takes its jump. A unit load of the force's direction
    on the element at the node changes the element's end force by one: the end's force,
    K u - f, loses it (-1 at an element's end, +1 at its start in railbridge's sign). Every other
    line, and the shapes, are continuous: read linearly from the nodes."""
    from .imported_passage import SECTION_SIDE_OFFSET

    inside = {
        label: x_of[label] + (SECTION_SIDE_OFFSET if end == "start" else -SECTION_SIDE_OFFSET)
        for label, (_, end) in sections.items()
    }
    extra = np.array(sorted(set(inside.values()) - set(stations.tolist())), dtype=float)
    new = np.union1d(stations, extra)
    at_node = np.isin(new, stations)

    def spread(values: np.ndarray) -> np.ndarray:
        out = np.empty((new.size, *values.shape[1:]))
        out[at_node] = values
        flat = values.reshape(values.shape[0], -1)
        out[~at_node] = np.array(
            [np.interp(extra, stations, column) for column in flat.T]
        ).T.reshape(extra.size, *values.shape[1:])
        return out

    shapes = {dof: spread(values) for dof, values in shapes.items()}
    out: dict[str, dict[str, np.ndarray]] = {}
    for kind, named in lines.items():
        out[kind] = {key: spread(values) for key, values in named.items()}
        for label, (_, end) in sections.items():
            key = f"{label} {JUMPS[kind]}"
            if key in out[kind]:
                k = int(np.flatnonzero(np.isclose(new, inside[label], rtol=0, atol=1e-12))[0])
                out[kind][key][k] += 1.0 if end == "start" else -1.0
    return new, shapes, out


def _read(ops: Any, sections: dict[str, tuple[int, str]], reactions: dict[str, tuple[int, str]]):
    """The named section forces (railbridge's convention) and reactions of the current state."""
    out: dict[str, float] = {}
    for label, (element, end) in sections.items():
        forces = np.asarray(ops.eleResponse(element, "globalForce"), dtype=float)
        values = forces[6:12] if end == "end" else -forces[0:6]
        for force, value in zip(FORCES, values, strict=True):
            out[f"{label} {FORCE_KEYS[force]}"] = float(value)
    if reactions:
        ops.reactions()
        for label, (node, dof) in reactions.items():
            out[label] = float(ops.nodeReaction(node, ALL_DOFS.index(dof) + 1))
    return out


def _results(ops: Any, sections: Any, reactions: Any, displacement: Any) -> dict[str, float]:
    """The named results with every node displaced by ``displacement(tag, dof)``."""
    for tag in ops.getNodeTags():
        for dof in range(1, len(ops.nodeDisp(tag)) + 1):
            ops.setNodeDisp(tag, dof, float(displacement(tag, dof)), "-commit")
    return _read(ops, sections, reactions)


def _rest(ops: Any) -> None:
    """Every node back to zero displacement."""
    for tag in ops.getNodeTags():
        for dof in range(1, len(ops.nodeDisp(tag)) + 1):
            ops.setNodeDisp(tag, dof, 0.0, "-commit")


PATTERN = 987_654
"""The tag of the influence lines' temporary load pattern and time series."""


def _unit_load_results(
    ops: Any, sections: Any, reactions: Any, node: int, dof: int
) -> dict[str, float]:
    """The named results of a unit load on ``node``'s ``dof`` (1-based), by a linear static
    analysis."""
    ops.timeSeries("Constant", PATTERN)
    ops.pattern("Plain", PATTERN, PATTERN)
    load = [0.0] * len(ops.nodeDisp(node))
    load[dof - 1] = 1.0
    ops.load(node, *load)
    ops.wipeAnalysis()
    ops.constraints("Plain")
    ops.numberer("RCM")
    ops.system("BandGeneral")
    ops.test("NormDispIncr", 1e-12, 10)
    ops.algorithm("Linear")
    ops.integrator("LoadControl", 1.0)
    ops.analysis("Static")
    if ops.analyze(1) != 0:
        raise ParameterError(f"the OpenSees static analysis of a unit load on node {node} failed")
    out = _read(ops, sections, reactions)
    ops.remove("loadPattern", PATTERN)
    ops.remove("timeSeries", PATTERN)
    ops.setTime(0.0)
    ops.wipeAnalysis()
    _rest(ops)
    return out


def _section_positions(ops: Any, sections: Any, origin: float) -> dict[str, float]:
    """Each named section's x along the track (of the element's end node) [m]."""
    out = {}
    for label, (element, end) in sections.items():
        nodes = ops.eleNodes(element)
        out[label] = float(ops.nodeCoord(nodes[1] if end == "end" else nodes[0])[0] - origin)
    return out


def build_opensees_beam(ops: Any, bridge: Any, model: Any) -> list[int]:
    """A railbridge bridge's deck as an OpenSeesPy model (the oracle of the tests and of the
    benchmark: another FE code's elements and solvers): one ``elasticBeamColumn`` per element of
    ``model`` with a consistent mass, held as railbridge holds it (every held DOF of the model:
    the end bearings and any piers), local z along global z (Iy the vertical bending). Wipes
    the current model first; returns the node tags along the track."""
    ops.wipe()
    ops.model("basic", "-ndm", 3, "-ndf", 6)
    positions = model.node_positions
    for number, x in enumerate(positions, start=1):
        ops.node(number, float(x), 0.0, 0.0)
    # every held DOF of the model (end bearings and piers), node by node
    held: dict[int, list[int]] = {}
    for dof in np.asarray(model.constrained_dofs, dtype=int):
        node, local = divmod(int(dof), 6)
        held.setdefault(node, [0] * 6)[local] = 1
    for node, flags in sorted(held.items()):
        ops.fix(node + 1, *flags)
    ops.geomTransf("Linear", 1, 0.0, 0.0, 1.0)
    section, material = bridge.section, bridge.material
    shear_modulus = material.elastic_modulus / (2.0 * (1.0 + material.poisson_ratio))
    for element in range(len(positions) - 1):
        ops.element(
            "elasticBeamColumn",
            element + 1,
            element + 1,
            element + 2,
            section.area,
            material.elastic_modulus,
            shear_modulus,
            section.torsion_constant,
            section.vertical_bending_inertia,
            section.lateral_bending_inertia,
            1,
            "-mass",
            section.mass_per_length,
            "-cMass",
        )
    return list(range(1, len(positions) + 1))
