"""The bridge deck: its parameters, the 3D beam, its modes and damping, the section results, the
passage in Exudyn.

The beam is pure numpy/scipy; the loads it carries are in :mod:`railbridge.loads`.

- :mod:`~railbridge.bridge.parameters`: a beam's bridge file (:class:`Bridge`);
- :mod:`~railbridge.bridge.files`: any bridge file (:func:`load_bridge`): a beam, a deck of
  imported modes (:mod:`~railbridge.bridge.imported`), a chain of simply supported decks;
- :mod:`~railbridge.bridge.beam`: element matrices and assembly (:class:`BeamModel`);
- :mod:`~railbridge.bridge.modes`: the deck's modes (:func:`beam_modes`);
- :mod:`~railbridge.bridge.damping`: Rayleigh damping;
- :mod:`~railbridge.bridge.sections`: section forces, displacements, the reported quantities;
- :mod:`~railbridge.bridge.exudyn_model`, :mod:`~railbridge.bridge.passage`,
  :mod:`~railbridge.bridge.modal_passage`: the deck in Exudyn, its FE and its modal passage
  (loaded on first use, so that the pure modules import without Exudyn).
"""

from ..lazy import lazy_attributes
from .beam import BeamModel, RotaryInertia, beam_model, element_matrices
from .damping import RayleighDamping, bridge_rayleigh, rayleigh_coefficients, rayleigh_damping_ratio
from .files import load_bridge
from .modes import BeamModes, beam_modes, beam_modes_below, classify_modes
from .parameters import (
    DOF_NAMES,
    Bridge,
    BridgeDamping,
    BridgeGeometry,
    BridgeSection,
    Material,
    Supports,
)
from .sections import Readings, displacement_at, quantity_histories, read, section_forces

_EXUDYN_NAMES = {
    "BridgeSystem": "exudyn_model",
    "StaticSolution": "exudyn_model",
    "build_bridge": "exudyn_model",
    "exudyn_beam_modes": "exudyn_model",
    "solve_static": "exudyn_model",
    "BridgeResponse": "passage",
    "solve_passage": "passage",
    "solve_modal_passage": "modal_passage",
    "ModalResponse": "modal_passage",
}
"""Names from the modules that import Exudyn, loaded on first use so that the pure beam and load
modules can be imported without it."""


__getattr__ = lazy_attributes(__name__, _EXUDYN_NAMES)


__all__ = [
    "DOF_NAMES",
    "BeamModel",
    "BeamModes",
    "Bridge",
    "BridgeDamping",
    "BridgeGeometry",
    "BridgeResponse",
    "BridgeSection",
    "BridgeSystem",
    "Material",
    "ModalResponse",
    "RayleighDamping",
    "RotaryInertia",
    "Readings",
    "StaticSolution",
    "Supports",
    "beam_model",
    "beam_modes",
    "beam_modes_below",
    "bridge_rayleigh",
    "build_bridge",
    "classify_modes",
    "displacement_at",
    "element_matrices",
    "exudyn_beam_modes",
    "load_bridge",
    "quantity_histories",
    "rayleigh_coefficients",
    "rayleigh_damping_ratio",
    "read",
    "section_forces",
    "solve_modal_passage",
    "solve_passage",
    "solve_static",
]
