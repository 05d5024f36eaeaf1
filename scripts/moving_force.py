"""A constant force crossing the paper's bridge: the classical moving-force response.

Recreates the classical moving-force mid-span deflection history of a simply supported beam
(Frýba, *Vibration of Solids and Structures under Moving Loads*, 1999, chapter 1, Fig. 1.2: the
deflection under a force crossing at a given speed), here for the paper's 36 m box girder
(``box-girder-36m``, 72 elements) in Exudyn, beside Frýba's series. No figure or table of the
paper itself: it is the bridge solver's check on its own.

One vertical force P (default 597.1 kN, the weight of one of the paper's cars) enters the span at
t = 0 and crosses it at speed V (default 20 m/s), without self weight and undamped (``--damped``:
the paper's Rayleigh damping, and the same per-mode ratios in the series). The force acts on the
deck axis by default (``--eccentricity 0``), so that the closed form applies unchanged; in this
beam model torsion and vertical bending are uncoupled, so an eccentric force (the track axis is
2.4 m to the left) gives the same deflection of the axis plus a twist. Deflections are negative
downwards (z up). The history runs from the force's entry to one second after it leaves.

With ``--json`` the last line printed is one JSON object::

    {"speed": ..., "force": ..., "dt": ..., "eccentricity": ..., "damped": ...,
     "peak_midspan_deflection_m": ..., "static_midspan_deflection_m": ...,
     "fryba_peak_midspan_deflection_m": ..., "time": [...], "midspan_deflection_m": [...],
     "fryba_midspan_deflection_m": [...]}
"""

from __future__ import annotations

import argparse
import json
from typing import Any

import numpy as np

from railbridge import load_bridge
from railbridge.bridge import BeamModel, bridge_rayleigh, rayleigh_damping_ratio
from railbridge.bridge.passage import solve_passage
from railbridge.closed_form import (
    bending_frequency,
    midspan_deflection_point_load,
    moving_force_deflection,
)
from railbridge.loads.moving_loads import MovingLoads
from railbridge.results import maxima

BRIDGE = "box-girder-36m"
DEFAULT_FORCE = 597.1e3
"""P [N]."""
DEFAULT_SPEED = 20.0
"""V [m/s]."""
DEFAULT_TIME_STEP = 1e-3
"""Integration step [s]."""
QUICK_TIME_STEP = 2e-3
"""Integration step of the quick run [s] (still within 0.1 % of Frýba)."""
FREE_VIBRATION = 1.0
"""Time recorded after the force leaves the span [s]."""
NUMBER_OF_MODES = 40
"""Terms of Frýba's series [-]."""


def run(
    quick: bool = False,
    speed: float = DEFAULT_SPEED,
    force: float = DEFAULT_FORCE,
    dt: float | None = None,
    eccentricity: float = 0.0,
    damped: bool = False,
) -> dict[str, Any]:
    """Solve the crossing and return the mid-span histories (quick: a coarser step)."""
    time_step = dt if dt is not None else (QUICK_TIME_STEP if quick else DEFAULT_TIME_STEP)
    bridge = load_bridge(BRIDGE)
    model = BeamModel.from_bridge(bridge)
    span_length = bridge.geometry.span_length
    stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
    mass = bridge.section.mass_per_length
    time = np.arange(0.0, span_length / speed + FREE_VIBRATION + time_step / 2, time_step)
    moving = MovingLoads.constant_forces(time, speed, [0.0], [force], eccentricity=eccentricity)
    damping = bridge_rayleigh(bridge) if damped else None
    response = solve_passage(model, moving, time_step, damping=damping)
    midspan = model.number_of_nodes // 2 + 1
    deflection = response.history(midspan, "uz")
    if damped:
        frequencies = bending_frequency(1, span_length, stiffness, mass) * (
            np.arange(1, NUMBER_OF_MODES + 1) ** 2
        )
        ratio = rayleigh_damping_ratio(*damping, frequencies)
    else:
        ratio = 0.0
    reference = moving_force_deflection(
        span_length / 2, time, -force, speed, span_length, stiffness, mass, ratio, NUMBER_OF_MODES
    )
    return {
        "speed": speed,
        "force": force,
        "dt": time_step,
        "eccentricity": eccentricity,
        "damped": damped,
        "peak_midspan_deflection_m": float(maxima(response.time, deflection).value),
        "static_midspan_deflection_m": midspan_deflection_point_load(
            -force, span_length, stiffness
        ),
        "fryba_peak_midspan_deflection_m": float(maxima(time, reference).value),
        "time": response.time.tolist(),
        "midspan_deflection_m": deflection.tolist(),
        "fryba_midspan_deflection_m": reference.tolist(),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speed", type=float, default=DEFAULT_SPEED, help="V [m/s]")
    parser.add_argument("--force", type=float, default=DEFAULT_FORCE, help="P, downward [N]")
    parser.add_argument("--dt", type=float, default=DEFAULT_TIME_STEP, help="time step [s]")
    parser.add_argument(
        "--eccentricity", type=float, default=0.0, help="offset of the force, + left [m]"
    )
    parser.add_argument("--damped", action="store_true", help="the paper's Rayleigh damping")
    parser.add_argument("--json", action="store_true", help="print one JSON object last")
    args = parser.parse_args(argv)
    result = run(
        speed=args.speed,
        force=args.force,
        dt=args.dt,
        eccentricity=args.eccentricity,
        damped=args.damped,
    )
    peak, static = result["peak_midspan_deflection_m"], result["static_midspan_deflection_m"]
    print(f"force {args.force / 1e3:.1f} kN at {args.speed:g} m/s, step {args.dt:g} s")
    print(f"peak mid-span deflection   {peak * 1e3:9.3f} mm (Exudyn)")
    print(
        f"                           {result['fryba_peak_midspan_deflection_m'] * 1e3:9.3f} mm "
        "(Frýba)"
    )
    print(f"static P L^3 / 48 E I      {static * 1e3:9.3f} mm")
    print(f"dynamic amplification      {peak / static:9.3f}")
    if args.json:
        print(json.dumps(result))


if __name__ == "__main__":
    main()
