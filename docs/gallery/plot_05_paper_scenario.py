"""
The paper's scenario from Python
================================

The paper's n = 5 case (``railbridge run paper-n5`` from the command line): eight cars at
20 m/s on the rigid deck over the undulations and notches of ``paper-n5``, their condensed loads
over the 36 m box girder (the FE beam). The mid-span bending moment's history beside the
paper's Table 4 maximum (n = 5: -24 913 kN m) and the quasi-static design's (NBR 7187's
impact coefficient on the static train, -25 196 kN m in the paper).
"""

import matplotlib.pyplot as plt

from railbridge import load_scenario, run_scenario

run = run_scenario(load_scenario("paper-n5"))
result = run.passage.result
moment = result.histories["vertical bending moment midspan"]

# %%
# The history over the train's position, the paper's maximum and the quasi-static design:

fig, ax = plt.subplots(figsize=(8, 4))
ax.plot(result.train_position, 1e-3 * moment, lw=0.8, label="railbridge (FE bridge)")
ax.axhline(-24913.0, color="C1", ls="--", label="paper, Table 4, n = 5")
ax.axhline(-25196.0, color="grey", ls=":", label="paper's quasi-static design")
ax.set_xlabel("position of the train's front [m]")
ax.set_ylabel("vertical bending moment at mid-span [kN m]")
ax.legend()
fig.tight_layout()

for name, maximum in run.passage.result.maxima().items():
    if name.startswith(("vertical", "torsion")):
        print(f"{name:36s} {maximum.value:14.1f} {result.units[name]}")
