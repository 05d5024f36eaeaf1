"""One sample of a random track drawn from a standard spectrum, with its RMS against the band's.

The four components (vertical profile, alignment, cross level, gauge) by spectral representation
over the wavelength band (:func:`railbridge.track.spectra.sample_track`); NAME is ``fra-1`` ...
``fra-6`` (US FRA track classes), ``german-low``, ``german-high``, or a CSV file of a user
spectrum. Writes a figure of the sample and its Welch PSD against the target
(``--output``, default ``results/track-irregularity.png``). With ``--json`` the last line is one
JSON object::

    {"spectrum": ..., "band_m": [LMIN, LMAX], "seed": ..., "vertical_profile_rms_m": ...,
     "alignment_rms_m": ..., "expected_vertical_profile_rms_m": ...,
     "expected_alignment_rms_m": ...}

(the expected values: the square root of the PSD's integral over the band). Example:
``python scripts/track_irregularity.py --spectrum fra-5 --band 1:150 --length 2000 --seed 1``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

from railbridge.errors import ParameterError
from railbridge.track.spectra import band_variance, sample_track, spectrum


def _band(text: str) -> tuple[float, float]:
    shortest, _, longest = text.partition(":")
    try:
        return float(shortest), float(longest)
    except ValueError as error:
        raise ParameterError(
            f"--band must be LMIN:LMAX in metres (for example 1:150) [m], got {text!r}"
        ) from error


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spectrum", required=True, help="fra-1 ... fra-6, german-low, ...")
    parser.add_argument("--band", default="1:150", help="LMIN:LMAX wavelengths [m]")
    parser.add_argument("--length", type=float, required=True, help="of the sample [m]")
    parser.add_argument("--seed", type=int, required=True, help="of the sample (>= 0)")
    parser.add_argument("--output", default="results/track-irregularity.png", help="figure")
    parser.add_argument("--json", action="store_true", help="print one JSON object last")
    args = parser.parse_args(argv)
    try:
        band = _band(args.band)
        chosen = spectrum(args.spectrum)
        sample = sample_track(chosen, band=band, length=args.length, seed=args.seed)
        expected = {
            name: math.sqrt(band_variance(chosen, name, band))
            for name in ("vertical profile", "alignment")
        }
    except ParameterError as error:
        print(f"track_irregularity: error: {error}", file=sys.stderr)
        return 2
    from railbridge.output.figures import plot_track_sample

    Path(args.output).parent.mkdir(parents=True, exist_ok=True)
    figure = plot_track_sample(sample, chosen, args.output)
    rms = {name: float(np.sqrt(np.mean(sample.components[name] ** 2))) for name in expected}
    summary = {
        "spectrum": chosen.name,
        "band_m": list(band),
        "seed": args.seed,
        "vertical_profile_rms_m": rms["vertical profile"],
        "alignment_rms_m": rms["alignment"],
        "expected_vertical_profile_rms_m": expected["vertical profile"],
        "expected_alignment_rms_m": expected["alignment"],
    }
    vertical, alignment = (1e3 * rms[n] for n in ("vertical profile", "alignment"))
    band_vertical, band_alignment = (1e3 * expected[n] for n in ("vertical profile", "alignment"))
    print(
        f"{chosen.name}, {band[0]:g}-{band[1]:g} m, seed {args.seed}, {args.length:g} m: "
        f"vertical profile RMS {vertical:.3f} mm (band {band_vertical:.3f} mm), alignment "
        f"{alignment:.3f} mm (band {band_alignment:.3f} mm); figure {figure}"
    )
    if args.json:
        print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
