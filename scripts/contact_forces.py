"""The paper's loads on a rigid deck: one car's wheel forces and its five condensed loads.

Recreates the interaction forces behind the paper's Figures 9 and 10 (section 2.4): the car runs
at constant speed over the irregular rails of one irregularity set (default n = 5, the paper's
scenario file ``paper-n5``: its speed and sampling), and the script plots the eight wheels'
vertical and lateral forces and the five loads condensed at the car's centre of gravity, and
prints the dominant frequency of each interaction force beside the car's modes. With ``--json``
the last line is one JSON object::

    {"V": ..., "n": ..., "bounce_force_dominant_hz": ..., "car_bounce_mode_hz": ...,
     "bounce_force_amplitude_N": ..., "static_weight_N": ...}
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path
from typing import Any

from railbridge.assessment.resonance import interaction_frequencies
from railbridge.output.figures import plot_vehicle_run
from railbridge.scenario import load_scenario
from railbridge.track.irregularities import load_irregularities
from railbridge.vehicles import run_on_rigid_deck
from railbridge.vehicles.modes import vehicle_modes


def run(
    quick: bool = False,
    scenario: str = "paper-n5",
    irregularities: str | None = None,
    sampling: str | None = None,
    output: str | Path = "results/contact_forces",
) -> dict[str, Any]:
    """Run car 1 of the scenario's train over its irregularities; plot; return the summary.

    The car runs over the whole passage of the paper's train (its centre from one train length
    before the bridge to the end of the span: about 11 s at 20 m/s); ``quick`` runs one span.
    """
    case = load_scenario(scenario)
    irregularity = load_irregularities(irregularities) if irregularities else case.irregularities
    car = case.train.vehicle
    span = case.bridge.geometry.span_length
    start = -span if quick else -case.train.length
    options = case.vehicle_run
    if sampling is not None:
        options = dataclasses.replace(options, sampling=sampling)
    speed = case.conditions.speed
    result = run_on_rigid_deck(
        car,
        irregularity,
        speed=speed,
        start=start,
        end=span,
        gravity=case.conditions.gravity,
        options=options,
    )
    modes = vehicle_modes(car, gravity=case.conditions.gravity)
    rows = interaction_frequencies(result, modes)
    bounce = next(row for row in rows if row["force"] == "bounce force")
    half_waves = sorted({u.half_waves for u in irregularity.undulations})
    figure = plot_vehicle_run(
        result,
        Path(output) / "contact_forces.png",
        title=f"{car.name} at {speed:g} m/s over {irregularity.meta.name} "
        f"(sampling: {options.sampling})",
    )
    bounce_mode = modes.frequencies[modes.labels.index("bounce")]
    return {
        "V": speed,
        "n": half_waves[0] if len(half_waves) == 1 else half_waves,
        "sampling": options.sampling,
        "bounce_force_dominant_hz": bounce["dominant_hz"],
        "car_bounce_mode_hz": float(bounce_mode),
        "bounce_force_amplitude_N": bounce["amplitude"],
        "static_weight_N": float(result.static_vertical_force.sum()),
        "time_step_s": result.time_step,
        "steps": result.metadata["steps"],
        "interaction_frequencies": rows,
        "figure": str(figure),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="paper-n5", help="scenario name or path")
    parser.add_argument("--irregularities", help="irregularity set overriding the scenario's")
    parser.add_argument("--sampling", choices=("wheel", "car"), help="override the scenario's")
    parser.add_argument("--output", default="results/contact_forces", help="folder for the figure")
    parser.add_argument("--quick", action="store_true", help="one span instead of the passage")
    parser.add_argument("--json", action="store_true", help="print one JSON object last")
    args = parser.parse_args(argv)
    summary = run(args.quick, args.scenario, args.irregularities, args.sampling, args.output)
    print(
        f"V = {summary['V']} m/s, n = {summary['n']}, sampling = {summary['sampling']}, "
        f"step {summary['time_step_s']:.3g} s ({summary['steps']} steps)"
    )
    print(f"static weight {summary['static_weight_N'] / 1e3:.1f} kN")
    print(f"{'interaction force':<28} {'f [Hz]':>7} {'amplitude':>11}  nearest car mode")
    for row in summary["interaction_frequencies"]:
        mode = row["nearest_car_mode"]
        print(
            f"{row['force']:<28} {row['dominant_hz']:7.3f} {row['amplitude']:11.4g}  "
            f"{mode['mode']}: {mode['label']} {mode['frequency_hz']:.3f} Hz "
            f"({100 * mode['relative_distance']:+.1f} %)"
        )
    print(f"Figure: {summary['figure']}")
    if args.json:
        keys = (
            "V",
            "n",
            "bounce_force_dominant_hz",
            "car_bounce_mode_hz",
            "bounce_force_amplitude_N",
            "static_weight_N",
        )
        print(json.dumps({key: summary[key] for key in keys}))


if __name__ == "__main__":
    main()
