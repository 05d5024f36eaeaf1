"""The verification manual: railbridge against references independent of it.

Each check computes a number with railbridge and compares it with one it does not compute:

- a closed form (Blevins' frequencies, the statics of a beam, Frýba's moving-force series);
- a published table (the paper's Tables 3 and 4);
- a second method (an independent linear model in numpy, the modal bridge against the
  finite-element one, the fast car run against the fine-step reference).

``scripts/verification.py`` runs them all and writes ``docs/VERIFICATION.md`` with each number,
its tolerance and whether it passes; the tests in ``tests/`` assert the same comparisons one by
one. Each tolerance is stated with its reason, never fitted to the results.

The package holds one module per section of the manual, each with its ``Section`` and its check
functions, named for what it checks (two sections share a module where they make the same
comparison: DER and LIR in ``simplified``, the EN 1991-2 check's passage and HSLM-B in
``dynamic_check``):

- ``deck``, ``fryba``, ``table3``, ``car_response``, ``second_methods``, ``time_stepping``,
  ``filters``, ``hslm``, ``simplified``, ``continuous_beam``, ``dynamic_check``, ``lm71``,
  ``interaction`` (with ``coupled_scenario``, which the section on imported modes also uses),
  ``quasi_static``, ``random_track``, ``imported`` (with ``imported_chain``);
- :mod:`railbridge.verification.registry`: ``SECTIONS`` in the manual's order and
  ``run_sections``; :mod:`railbridge.verification.check`: a check, a section, the two ways a
  check is built; ``bridges``: the decks the checks run on;
- :mod:`railbridge.verification.oracles`: the independent references, apart from the checks.

The registry's names are exported here, imported on first use (the sections run the whole
chain, Exudyn included; the oracles import without it).
"""

from __future__ import annotations

from ..lazy import lazy_attributes

_LAZY = {
    "SECTIONS": "registry",
    "run_sections": "registry",
    "Check": "check",
    "Section": "check",
}
"""The registry's names and the module each lives in."""

__getattr__ = lazy_attributes(__name__, _LAZY)

__all__ = ["SECTIONS", "Check", "Section", "run_sections"]
