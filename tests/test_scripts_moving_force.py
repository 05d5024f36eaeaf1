"""The moving-force script runs end to end and its peak is Frýba's.

Oracle: L. Frýba, *Vibration of Solids and Structures under Moving Loads*, 3rd ed., 1999,
chapter 1 (a constant force crossing a simply supported beam), evaluated here from the bridge
file's data, not taken from the script's own output.
"""

from __future__ import annotations

import json

import numpy as np

from railbridge.closed_form import moving_force_deflection

PEAK_TOLERANCE = 0.01
"""1 % on the peak mid-span deflection, the accuracy required of the FE passage against Frýba's
series (measured 0.01 % with the quick 2 ms step)."""

NUMBER_OF_MODES = 20
"""Terms of the reference series (the deflection converges as j^-4)."""

KEYS = {
    "speed",
    "force",
    "dt",
    "peak_midspan_deflection_m",
    "static_midspan_deflection_m",
    "time",
    "midspan_deflection_m",
}


def test_moving_force_quick_matches_fryba(bridge, load_script):
    result = load_script("moving_force").run(quick=True)
    assert KEYS <= set(result)
    json.dumps(result)  # serialisable
    span_length = bridge.geometry.span_length
    time = np.asarray(result["time"])
    assert time[0] == 0.0
    np.testing.assert_allclose(time[-1], span_length / result["speed"] + 1.0, atol=result["dt"])
    assert len(result["midspan_deflection_m"]) == time.size
    reference = moving_force_deflection(
        span_length / 2,
        time,
        -result["force"],
        result["speed"],
        span_length,
        bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia,
        bridge.section.mass_per_length,
        0.0,
        NUMBER_OF_MODES,
    )
    peak = reference[np.argmax(np.abs(reference))]
    assert peak < 0  # downwards, z up
    np.testing.assert_allclose(result["peak_midspan_deflection_m"], peak, rtol=PEAK_TOLERANCE)
    assert result["static_midspan_deflection_m"] < 0


def test_moving_force_json_is_last_line(capsys, load_script):
    load_script("moving_force").main(["--json", "--dt", "0.004", "--speed", "40"])
    last = capsys.readouterr().out.strip().splitlines()[-1]
    data = json.loads(last)
    assert KEYS <= set(data)
    assert data["speed"] == 40.0 and data["dt"] == 0.004
