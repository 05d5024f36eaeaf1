"""Interaction-force frequencies beside the car's and the bridge's modes (pure numpy).

A resonance shows when the dominant frequency of an interaction force (f = V n / (2 l) for a rail
undulation) lies near a natural frequency of the car or of the bridge.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..loads.condensation import CONDENSED_LOADS
from ..signals import dominant_frequency

__all__ = ["interaction_frequencies", "nearest_mode", "passage_resonance"]


def nearest_mode(
    frequency: float, frequencies: Sequence[float], labels: Sequence[str]
) -> dict[str, Any]:
    """The mode whose frequency is nearest to ``frequency``.

    Parameters
    ----------
    frequency : float
        [Hz].
    frequencies, labels : sequence
        The modes' frequencies [Hz] and names.

    Returns
    -------
    dict
        ``mode`` (1-based), ``label``, ``frequency_hz`` and ``relative_distance``
        (frequency - mode's) / mode's [-].
    """
    values = np.asarray(frequencies, dtype=float)
    index = int(np.argmin(np.abs(values - frequency)))
    return {
        "mode": index + 1,
        "label": labels[index],
        "frequency_hz": float(values[index]),
        "relative_distance": float((frequency - values[index]) / values[index]),
    }


def interaction_frequencies(
    run: Any,
    vehicle_modes: Any,
    bridge_frequencies: Sequence[float] | None = None,
    bridge_labels: Sequence[str] | None = None,
) -> list[dict[str, Any]]:
    """Dominant frequency and amplitude of each condensed load and each wheel force of a run,
    with the nearest car mode (and bridge mode, when given).

    Parameters
    ----------
    run : VehicleRun
        A rigid-deck run (its recorded part is taken as the steady part).
    vehicle_modes : VehicleModes
        The car's modes.
    bridge_frequencies, bridge_labels : sequence, optional
        The bridge's natural frequencies [Hz] and their names.

    Returns
    -------
    list of dict
        One row per signal: its dominant frequency [Hz] and amplitude, the nearest modes.
    """
    signals = dict(zip(CONDENSED_LOADS, run.condensed_loads().T, strict=True))
    for i, name in enumerate(run.wheel_names):
        signals[f"{name} vertical force"] = run.vertical_force[:, i]
        signals[f"{name} lateral force"] = run.lateral_force[:, i]
    rows = []
    for name, signal in signals.items():
        frequency, amplitude, resolution = dominant_frequency(signal, run.time_step)
        row: dict[str, Any] = {
            "force": name,
            "dominant_hz": frequency,
            "amplitude": amplitude,
            "resolution_hz": resolution,
            "nearest_car_mode": nearest_mode(
                frequency, vehicle_modes.frequencies, vehicle_modes.labels
            ),
        }
        if bridge_frequencies is not None:
            labels = bridge_labels or [f"mode {i + 1}" for i in range(len(bridge_frequencies))]
            row["nearest_bridge_mode"] = nearest_mode(frequency, bridge_frequencies, labels)
        rows.append(row)
    return rows


PASSAGE_HARMONICS = 4
"""Harmonics k of the cars' passage frequency V / d considered."""


def passage_resonance(
    speed: float,
    car_spacing: float,
    bridge_frequencies: Sequence[float],
    bridge_labels: Sequence[str],
    harmonics: int = PASSAGE_HARMONICS,
) -> dict[str, Any]:
    """The harmonic k V / d of the regularly spaced cars' passage nearest to a bridge mode.

    Equal cars d apart load the deck periodically, at V / d and its harmonics, whatever the
    irregularities: the classical resonance of a train of moving loads (Frýba 1999, ch. 9; the
    critical speeds V = f d / k of EN 1991-2, 6.4.6.2).

    Parameters
    ----------
    speed : float
        Train speed [m/s].
    car_spacing : float
        Distance between consecutive cars [m].
    bridge_frequencies, bridge_labels : sequence
        The bridge's natural frequencies [Hz] and their names.
    harmonics : int
        Harmonics k = 1 .. harmonics considered [-].

    Returns
    -------
    dict
        The passage frequency V / d, the harmonic k and its frequency [Hz], the nearest mode
        (number, label, frequency [Hz]) and the relative distance [-].

    Raises
    ------
    ParameterError
        For a speed or a car spacing that is not positive.
    """
    if not speed > 0:
        raise ParameterError(f"speed must be > 0 [m/s], got {speed}")
    if not car_spacing > 0:
        raise ParameterError(f"car_spacing must be > 0 [m], got {car_spacing}")
    base = speed / car_spacing
    best: dict[str, Any] = {}
    for k in range(1, harmonics + 1):
        mode = nearest_mode(k * base, bridge_frequencies, bridge_labels)
        if not best or abs(mode["relative_distance"]) < abs(best["relative_distance"]):
            best = {
                "passage_frequency_hz": base,
                "harmonic": k,
                "harmonic_frequency_hz": k * base,
                "mode": mode["mode"],
                "label": mode["label"],
                "mode_frequency_hz": mode["frequency_hz"],
                "relative_distance": mode["relative_distance"],
            }
    return best
