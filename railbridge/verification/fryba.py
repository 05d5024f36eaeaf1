"""The manual's section on the passage against Frýba's series: a constant force crossing the
paper's deck, undamped and damped, and Newmark's convergence order."""

from __future__ import annotations

import math

import numpy as np

from ..bridge.beam import BeamModel
from ..bridge.damping import bridge_rayleigh, rayleigh_damping_ratio
from ..bridge.parameters import Bridge
from ..bridge.passage import solve_passage
from ..closed_form import bending_frequency, moving_force_deflection
from ..loads.moving_loads import MovingLoads
from .bridges import paper_bridge
from .check import Check, Curves, Section, of_peak_check

__all__ = [
    "FORCE",
    "FREE_VIBRATION",
    "FRYBA_MODES",
    "FRYBA_STEP",
    "FRYBA_TOLERANCE",
    "ORDER_TOLERANCE",
    "SECTION",
    "fryba_checks",
]

FORCE = 597.1e3
"""The paper's car weight as one force [N]."""
FRYBA_STEP = 1e-3
"""Time step of the moving-force runs [s]."""
FRYBA_MODES = 40
"""Terms of Frýba's series (they fall as j^-4)."""
FRYBA_TOLERANCE = 0.01
"""Mid-span deflection history against Frýba's series, relative to its peak: the passage's
target, 1 %."""
FREE_VIBRATION = 0.5
"""Time followed after the force has left the span [s]."""
ORDER_TOLERANCE = 0.2
"""Newmark's average acceleration is second order: the observed order within 2 +- 0.2."""


def _crossing(
    model: BeamModel, bridge: Bridge, speed: float, step: float, damped: bool
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The force's crossing at ``speed`` [m/s] by railbridge's passage and by Frýba's series:
    (time [s], railbridge's mid-span deflection [m], the series' [m])."""
    span = bridge.geometry.span_length
    time = np.arange(0.0, span / speed + FREE_VIBRATION + step / 2, step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [FORCE])
    damping = bridge_rayleigh(bridge) if damped else None
    response = solve_passage(model, moving, step, damping=damping)
    deflection = response.history(model.number_of_nodes // 2 + 1, "uz")
    stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    mass = bridge.section.mass_per_length
    ratio: float | np.ndarray = 0.0
    if damped:
        first = bending_frequency(1, span, stiffness, mass)
        ratio = rayleigh_damping_ratio(*damping, first * np.arange(1, FRYBA_MODES + 1) ** 2)
    reference = moving_force_deflection(
        span / 2, time, -FORCE, speed, span, stiffness, mass, ratio, FRYBA_MODES
    )
    return time, deflection, reference


def _order_check(model: BeamModel, bridge: Bridge) -> Check:
    """Newmark's observed order from the error against the series at 2 ms and 1 ms."""
    errors = []
    for step in (2e-3, 1e-3):
        _, deflection, reference = _crossing(model, bridge, 80.0, step, True)
        errors.append(np.max(np.abs(deflection - reference)) / np.max(np.abs(reference)))
    order = math.log2(errors[0] / errors[1])
    return Check(
        "Newmark's convergence order (80 m/s, damped, 2 ms and 1 ms)",
        order,
        2.0,
        "-",
        abs(order - 2.0),
        ORDER_TOLERANCE,
        "order",
    )


def fryba_checks() -> tuple[list[Check], Curves]:
    """Three speeds, undamped and damped, against the series; then the convergence order."""
    bridge, model = paper_bridge()
    checks, curves = [], {}
    for speed in (20.0, 80.0, 130.0):
        for damped in (False, True):
            time, deflection, reference = _crossing(model, bridge, speed, FRYBA_STEP, damped)
            label = f"{speed:.0f} m/s, {'Rayleigh damping' if damped else 'undamped'}"
            checks.append(
                of_peak_check(
                    f"mid-span deflection, {label}", deflection, reference, "m", FRYBA_TOLERANCE
                )
            )
            if damped:
                curves[f"railbridge {speed:.0f} m/s"] = (time * speed, deflection * 1e3)
                curves[f"Fryba {speed:.0f} m/s"] = (time * speed, reference * 1e3)
    checks.append(_order_check(model, bridge))
    return checks, curves


SECTION = Section(
    "The passage against Frýba's series",
    "Frýba, Vibration of Solids and Structures under Moving Loads, 3rd ed., 1999, chapter 1: "
    "a constant force (the paper's car weight, 597.1 kN) crossing the simply supported "
    "span, 40 terms, Rayleigh damping per mode where damped; 1 ms steps.",
    fryba_checks,
    "1 % of the peak over the whole history: the passage's target, for two solutions of the "
    "same beam that differ only by the 72 elements' discretisation, the series' 40 terms and "
    "Newmark's period error at 1 ms; Newmark's average acceleration is second order: the "
    "observed order within 2 +- 0.2",
    figure="position of the force [m]|mid-span deflection [mm]",
)
"""The manual's section."""
