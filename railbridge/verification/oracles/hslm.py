"""HSLM-A's published axle data, written out apart from :mod:`railbridge.loads.axle_trains`."""

from __future__ import annotations

__all__ = ["CALDINTAV_A1_HEAD", "CALDINTAV_A1_TAIL", "HSLM_LENGTHS", "HSLM_WEIGHTS_KN"]

CALDINTAV_A1_HEAD = [0.0, 3.0, 14.0, 17.0, 20.525, 22.525, 35.7625, 37.7625, 53.7625]
CALDINTAV_A1_TAIL = [361.7625, 375.0, 377.0, 380.525, 383.525, 394.525, 397.525]
"""HSLM-A1's first and last axles [m]: UPM's caldintav v3.0, ``trains/a01.def`` (an open
implementation of EN 1991-2 with full axle lists)."""
HSLM_LENGTHS = {
    1: 397.525,
    2: 398.525,
    3: 397.525,
    4: 394.525,
    5: 389.525,
    6: 382.525,
    7: 397.525,
    8: 387.525,
    9: 375.525,
    10: 388.525,
}
"""First to last axle of HSLM-A1 ... A10 [m], from the axle lists of UPM's caldintav v3.0 and of
SincBridgeDynamics.jl (two open implementations of EN 1991-2 with full axle lists)."""
HSLM_WEIGHTS_KN = {
    1: 8500,
    2: 9600,
    3: 8280,
    4: 8360,
    5: 7140,
    6: 7200,
    7: 7600,
    8: 7220,
    9: 7560,
    10: 7560,
}
"""Total weights of HSLM-A1 ... A10 [kN], (2 N + 14) P from EN 1991-2 Table 6.3."""
