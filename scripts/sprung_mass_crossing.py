"""One sprung mass crossing a simply supported beam, coupled: the classical interaction benchmark.

A point mass on a spring (and a dashpot, ``--damping``) over a massless wheel crosses a simply
supported Euler-Bernoulli beam at constant speed, entering in static equilibrium, the beam at rest
and undamped; the two are solved together in Exudyn
(:func:`railbridge.interaction.sprung_mass.sprung_mass_crossing`, the beam on its closed-form
modes), beside the moving force of the same weight. Gravity 9.80665 m/s^2. With ``--json`` the last
line is one JSON object::

    {"peak_midspan_deflection_m": ..., "position_at_peak_m": ...,
     "peak_vehicle_acceleration_m_s2": ..., "contact_force_min_N": ...,
     "contact_force_max_N": ..., "moving_force_peak_midspan_deflection_m": ...}

(deflections as positive magnitudes). Example, Yang and Yau's (1997) case:
``python scripts/sprung_mass_crossing.py --span 25 --elastic-modulus 2.87e9 --inertia 2.9
--mass-per-length 2303 --vehicle-mass 5750 --stiffness 1.595e6 --speed 27.78``.
"""

from __future__ import annotations

import argparse
import json
import sys

from railbridge.arguments import number
from railbridge.bridge.simple_span import SimpleSpan
from railbridge.errors import ParameterError
from railbridge.interaction.sprung_mass import MovingOscillator, sprung_mass_crossing


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--span", type=float, required=True, help="L [m]")
    parser.add_argument("--elastic-modulus", type=float, required=True, help="E [N/m^2]")
    parser.add_argument("--inertia", type=float, required=True, help="I [m^4]")
    parser.add_argument("--mass-per-length", type=float, required=True, help="m [kg/m]")
    parser.add_argument("--vehicle-mass", type=float, required=True, help="M [kg]")
    parser.add_argument("--stiffness", type=float, required=True, help="k [N/m]")
    parser.add_argument("--speed", type=float, required=True, help="V [m/s]")
    parser.add_argument("--damping", type=float, default=0.0, help="c [N s/m], default 0")
    parser.add_argument("--modes", type=int, default=10, help="beam modes kept, default 10")
    parser.add_argument("--json", action="store_true", help="print one JSON object last")
    args = parser.parse_args(argv)
    try:
        stiffness = number("--elastic-modulus", args.elastic_modulus, "N/m^2", "positive")
        stiffness *= number("--inertia", args.inertia, "m^4", "positive")
        beam = SimpleSpan.from_stiffness(args.span, stiffness, args.mass_per_length)
        vehicle = MovingOscillator(args.vehicle_mass, args.stiffness, args.damping)
        summary = sprung_mass_crossing(beam, vehicle, args.speed, modes=args.modes).summary()
    except ParameterError as error:
        print(f"sprung_mass_crossing: error: {error}", file=sys.stderr)
        return 2
    print(
        f"peak mid-span deflection {1e3 * summary['peak_midspan_deflection_m']:.4f} mm at "
        f"x = {summary['position_at_peak_m']:.2f} m (moving force: "
        f"{1e3 * summary['moving_force_peak_midspan_deflection_m']:.4f} mm); peak vehicle "
        f"acceleration {summary['peak_vehicle_acceleration_m_s2']:.4f} m/s^2; contact force "
        f"{summary['contact_force_min_N'] / 1e3:.2f} to "
        f"{summary['contact_force_max_N'] / 1e3:.2f} kN"
    )
    if args.json:
        print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
