"""Errors and warnings of railbridge.

Every failure raises one of these; nothing returns a status code.
"""

from __future__ import annotations

__all__ = [
    "ParameterError",
    "RailbridgeError",
    "RailbridgeWarning",
    "SimulationError",
    "UnusedParameterWarning",
]


class RailbridgeError(Exception):
    """Base class of every error railbridge raises."""


class ParameterError(RailbridgeError, ValueError):
    """A parameter (file, table, key or argument) is missing, unknown or out of range.

    The message names the place (file, table, key or class and field), the value and its unit.
    """


class SimulationError(RailbridgeError, RuntimeError):
    """A solve failed, or a call came in the wrong order."""


class RailbridgeWarning(UserWarning):
    """A modelling caveat: a time step too coarse for a notch, a speed near resonance, ..."""


class UnusedParameterWarning(RailbridgeWarning):
    """A parameter file gives a key that has no effect where it stands (a Rayleigh damping's
    frequencies when it is fitted to the beam's modes, say): the message names the file, the
    table, the key and why it is unused."""
