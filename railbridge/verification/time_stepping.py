"""The manual's section on the modal bridge's time stepping: the recurrence's poles against the
trapezoidal rule's map of each mode's eigenvalue, and the recurrence against Exudyn's Newmark."""

from __future__ import annotations

import numpy as np

from ..analysis import run_scenario
from ..bridge.modal_passage import exudyn_newmark, modal_basis, newmark_filter, newmark_recurrence
from ..loads.moving_loads import ElementLoads
from ..scenario import load_scenario
from ..study.spec import apply
from .check import Check, Curves, Section, of_peak_check

__all__ = ["RECURRENCE_TOLERANCE", "SECTION", "recurrence_checks"]

RECURRENCE_TOLERANCE = 1e-9
"""Newmark's recurrence against Exudyn's Newmark and against the trapezoidal rule's poles
(round-off)."""


def _pole_check(omega: np.ndarray, damping: np.ndarray, step: float) -> Check:
    """The recurrence's poles against z = (1 + lambda h / 2) / (1 - lambda h / 2), the worst
    mode."""
    _, _, denominator = newmark_filter(omega, damping, step)
    zeta = damping / (2 * omega)
    lam = -zeta * omega + 1j * omega * np.sqrt(1 - zeta.astype(complex) ** 2)
    expected = (1 + lam * step / 2) / (1 - lam * step / 2)
    worst = max(
        float(np.min(np.abs(np.roots(denominator[m]) - expected[m])) / abs(expected[m]))
        for m in range(omega.size)
    )
    return Check(
        f"poles of the recurrence, the worst of {omega.size} modes",
        worst,
        0.0,
        "-",
        worst,
        RECURRENCE_TOLERANCE,
        "relative",
    )


def recurrence_checks() -> tuple[list[Check], Curves]:
    """The paper's n = 5 run on the modal bridge: its recurrence's poles, then its modal
    coordinates and velocities against Exudyn's Newmark on the same modal loads."""
    scenario = apply(load_scenario("paper-n5"), {"passage.bridge_model": "modal"})
    run = run_scenario(scenario, envelopes=False)
    response = run.passage.response
    basis = modal_basis(run.beam, scenario.passage.cutoff_frequency)
    alpha, beta = response.damping
    omega = basis.omega
    damping = alpha + beta * omega**2
    checks = [_pole_check(omega, damping, response.time_step)]
    loads = ElementLoads.of(run.beam, run.passage.moving_loads, "consistent").products(
        basis.modes.shapes.T
    )
    exudyn = exudyn_newmark(loads, omega, damping, response.time_step)
    ours = newmark_recurrence(loads, omega, damping, response.time_step)
    for index, label in ((0, "modal coordinates"), (1, "modal velocities")):
        reference = exudyn[index].ravel()
        checks.append(
            of_peak_check(
                f"recurrence against Exudyn's Newmark, paper n = 5: {label}",
                ours[index].ravel(),
                reference,
                "-",
                RECURRENCE_TOLERANCE,
            )
        )
    return checks, {}


SECTION = Section(
    "The modal bridge's time stepping",
    "Newmark's average acceleration is the trapezoidal rule: each continuous eigenvalue "
    "lambda of a mode maps to z = (1 + lambda h / 2) / (1 - lambda h / 2) (Hughes, The "
    "Finite Element Method, 1987, section 9.1), which the recurrence's poles must be; and "
    "Exudyn's Newmark on the same modal system, the paper's n = 5 loads.",
    recurrence_checks,
    "round-off (1e-9)",
)
"""The manual's section."""
