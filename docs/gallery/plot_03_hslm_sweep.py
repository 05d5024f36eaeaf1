"""
The HSLM-A trains over a simple span
====================================

EN 1991-2's ten HSLM-A trains cross a 20 m simply supported span (first frequency 5 Hz,
15 t/m, 1 % damping) at speeds from 144 to 420 km/h: the peak mid-span acceleration of each
train at each speed (its modes up to the counting frequency with the static correction of the
rest, :mod:`railbridge.bridge.simple_span`). Beside it, at each train's first resonant speed
V = n₀ d (d: the train's coach length), the DER estimate of EN 1991-2 Annex E (ERRI D214's
decomposition of the excitation at resonance), a closed form of the first mode: the
verification manual's section *DER, the simplified method, against the time integration*.
The same sweep is ``python scripts/hslm_sweep.py --span 20 --frequency 5 --mass-per-length
15000 --damping 0.01 --speeds-kmh 144:420:1``.
"""

import matplotlib.pyplot as plt
import numpy as np

from railbridge.bridge.simple_span import SimpleSpan, simple_span_passage
from railbridge.codes.simplified import der_acceleration
from railbridge.loads.axle_trains import hslm_a_trains

span = SimpleSpan(
    span_length=20.0, first_frequency=5.0, mass_per_length=15000.0, damping_ratio=0.01
)
speeds_kmh = np.arange(144.0, 421.0, 4.0)
trains = hslm_a_trains()

fig, ax = plt.subplots(figsize=(8, 4.5))
for train in trains:
    peaks = [
        np.max(np.abs(simple_span_passage(span, train, v / 3.6).acceleration)) for v in speeds_kmh
    ]
    (line,) = ax.plot(speeds_kmh, peaks, lw=1, label=train.name)
    resonance = float(train.resonant_speeds(span.first_frequency, (1,))[0])
    if speeds_kmh[0] <= 3.6 * resonance <= speeds_kmh[-1]:
        ax.plot(
            3.6 * resonance,
            der_acceleration(span, train, resonance),
            "o",
            color=line.get_color(),
            ms=5,
        )
ax.axhline(3.5, color="grey", ls="--", lw=0.8)
ax.text(146, 3.6, "EN 1990 A2.4.4.2.1: 3.5 m/s² (ballasted track)", fontsize="small")
ax.set_xlabel("speed [km/h]")
ax.set_ylabel("peak mid-span acceleration [m/s²]")
ax.set_title("lines: time integration; dots: DER at the first resonance")
ax.legend(ncol=5, fontsize="x-small")
fig.tight_layout()
