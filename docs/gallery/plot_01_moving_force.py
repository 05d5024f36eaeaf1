"""
A force crossing the deck, against Frýba's series
=================================================

One vertical force of 597.1 kN (the weight of one of the paper's cars) crosses the paper's
36 m box girder at 20 m/s, undamped and without self weight. railbridge's finite-element passage
(72 Euler-Bernoulli elements, Newmark in Exudyn) is compared with the closed-form modal series
of Frýba, *Vibration of Solids and Structures under Moving Loads* (1999), chapter 1, Eq. (1.30):
the classical moving-force deflection of a simply supported beam, here with 40 terms.
The verification manual's section *The passage against Frýba's series* makes the same check.
"""

import matplotlib.pyplot as plt
import numpy as np

from railbridge import load_bridge
from railbridge.bridge import beam_model
from railbridge.bridge.passage import solve_passage
from railbridge.closed_form import midspan_deflection_point_load, moving_force_deflection
from railbridge.loads.moving_loads import MovingLoads

bridge = load_bridge("box-girder-36m")
model = beam_model(bridge)
span = bridge.geometry.span_length
bending_stiffness = bridge.material.elastic_modulus * bridge.section.vertical_bending_inertia
mass = bridge.section.mass_per_length

force, speed, step = 597.1e3, 20.0, 2e-3  # [N], [m/s], [s]
time = np.arange(0.0, span / speed + 1.0, step)
loads = MovingLoads.constant_forces(time, speed, [0.0], [force])
response = solve_passage(model, loads, step)
midspan = model.number_of_nodes // 2 + 1
deflection = response.history(midspan, "uz")

series = moving_force_deflection(
    span / 2, time, -force, speed, span, bending_stiffness, mass, 0.0, 40
)
static = midspan_deflection_point_load(-force, span, bending_stiffness)

# %%
# The two histories, and the static deflection under the force at mid-span (P L³ / 48 E I):

fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(response.time, 1e3 * deflection, label="railbridge: FE passage (Exudyn)")
ax.plot(time, 1e3 * series, "--", label="Frýba's series, 40 terms")
ax.axhline(1e3 * static, color="grey", lw=0.8, label="static, force at mid-span")
ax.axvline(span / speed, color="grey", lw=0.8, ls=":")
ax.set_xlabel("time since the force entered [s]")
ax.set_ylabel("mid-span deflection [mm]")
ax.legend()
fig.tight_layout()

peak, reference = deflection.min(), series.min()
print(
    f"peak deflection: railbridge {1e3 * peak:.3f} mm, Frýba {1e3 * reference:.3f} mm, "
    f"difference {abs(peak - reference) / abs(reference):.2%}"
)
