"""The decks the checks run on."""

from __future__ import annotations

from ..bridge.beam import BeamModel, beam_model
from ..bridge.files import load_bridge
from ..bridge.parameters import Bridge

__all__ = ["paper_bridge"]


def paper_bridge() -> tuple[Bridge, BeamModel]:
    """The paper's 36 m box girder (``box-girder-36m``) and its beam model of 72 elements."""
    bridge = load_bridge("box-girder-36m")
    return bridge, beam_model(bridge)
