"""
The deck's modes
================

The lowest modes of the paper's 36 m box girder as railbridge's 3D beam computes them, each
named by its dominant family of degrees of freedom. The bending and torsion frequencies are
compared with the closed forms of a simply supported prismatic beam (Blevins, *Formulas for
Natural Frequency and Mode Shape*, 1979, tables 8-1a and 8-19): f_k = (k² π / 2 L²) √(E I / m)
in bending and f_k = (k / 2 L) √(G I_t / I_r) in torsion. The paper's Table 3 gives 3.307 Hz
for its shell model's first bending mode (railbridge's beam: 3.319 Hz, +0.37 %).
"""

import matplotlib.pyplot as plt
import numpy as np

from railbridge import load_bridge
from railbridge.bridge import beam_model, beam_modes
from railbridge.closed_form import bending_frequency, torsional_frequency

bridge = load_bridge("box-girder-36m")
model = beam_model(bridge)
modes = beam_modes(model, 8)
section, material = bridge.section, bridge.material
span = bridge.geometry.span_length
x = np.array(bridge.geometry.node_positions)

closed = {
    "vertical bending 1": bending_frequency(
        1,
        span,
        material.elastic_modulus * section.vertical_bending_inertia,
        section.mass_per_length,
    ),
    "lateral bending 1": bending_frequency(
        1,
        span,
        material.elastic_modulus * section.lateral_bending_inertia,
        section.mass_per_length,
    ),
    "torsion 1": torsional_frequency(
        1,
        span,
        material.shear_modulus * section.torsion_constant,
        section.torsional_mass_inertia,
    ),
}
for name, frequency in zip(modes.names, modes.frequencies, strict=True):
    reference = closed.get(name)
    against = f"   closed form {reference:7.3f} Hz" if reference else ""
    print(f"{name:22s} {frequency:7.3f} Hz{against}")

# %%
# The shapes along the span: the vertical displacement of the bending modes, the lateral one
# of the lateral modes, the twist of the torsion modes (each scaled to a peak of 1).

dof_of = {"vertical": "uz", "lateral": "uy", "torsion": "rx", "axial": "ux"}
fig, ax = plt.subplots(figsize=(8, 4))
for k, name in enumerate(modes.names[:5]):
    dof = dof_of[name.split()[0]]
    shape = np.array([modes.shapes[model.dof(node, dof), k] for node in range(1, x.size + 1)])
    ax.plot(x, shape / np.max(np.abs(shape)), label=f"{name}: {modes.frequencies[k]:.2f} Hz")
ax.set_xlabel("x along the span [m]")
ax.set_ylabel("shape (peak 1)")
ax.legend(fontsize="small")
fig.tight_layout()
