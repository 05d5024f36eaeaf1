"""
A car on the rigid deck over rail undulations
=============================================

The paper's 15-DOF car (Table 3's model, ``xia-passenger-car``) runs at 20 m/s over the rail
undulations of its n = 5 case, n half waves over the 36 m span (λ = 2 L / n = 14.4 m), on a
rigid deck, in Exudyn; its wheel forces are condensed into the five loads at its centre of
gravity. The bounce force oscillates at the excitation frequency V / λ = n V / (2 L) =
1.39 Hz, near the car's bounce mode (1.334 Hz in Table 3); the notches of the file add the
short impacts. These are the loads behind the paper's Figures 9 and 10 (``python
scripts/contact_forces.py`` draws them over the whole train's passage).
"""

import matplotlib.pyplot as plt
import numpy as np

from railbridge import load_scenario
from railbridge.vehicles.rigid_deck import run_on_rigid_deck

case = load_scenario("paper-n5")
span = case.bridge.geometry.span_length
speed = case.conditions.speed
run = run_on_rigid_deck(
    case.train.vehicle,
    case.irregularities,
    speed=speed,
    start=-5 * span,
    end=span,
    gravity=case.conditions.gravity,
    options=case.vehicle_run,
)
histories = run.histories()

# %%
# The bounce force, and its spectrum against the excitation frequency:

weight = run.static_vertical_force.sum()
bounce = histories["bounce force"] + weight  # its dynamic part: at rest it is -W
half_waves = case.irregularities.undulations[0].half_waves
excitation = half_waves * speed / (2 * span)

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
ax1.plot(run.position, 1e-3 * bounce, lw=0.8)
ax1.set_xlabel("position of the car's centre [m]")
ax1.set_ylabel("bounce force + W, on the rails [kN]")
# the run steps finely only around the notches' impacts: resample on an even grid first
even = np.arange(run.time[0], run.time[-1], 0.01)
signal = np.interp(even, run.time, bounce)
signal -= signal.mean()
frequency = np.fft.rfftfreq(signal.size, 0.01)
ax2.plot(frequency, np.abs(np.fft.rfft(signal)) * 2 / signal.size / 1e3)
ax2.axvline(excitation, color="grey", ls="--", label=f"n V / 2L = {excitation:.2f} Hz")
ax2.set_xlim(0, 5)
peak = frequency[np.argmax(np.abs(np.fft.rfft(signal)))]
print(f"dominant frequency of the bounce force: {peak:.2f} Hz; n V / 2L = {excitation:.2f} Hz")
ax2.set_xlabel("frequency [Hz]")
ax2.set_ylabel("amplitude [kN]")
ax2.legend()
fig.tight_layout()
