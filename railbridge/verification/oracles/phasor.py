"""A steady-state phasor fitted to a sampled signal by least squares."""

from __future__ import annotations

import numpy as np

__all__ = ["fitted_phasor"]


def fitted_phasor(time: np.ndarray, signal: np.ndarray, frequency: float) -> complex:
    """The complex amplitude F of signal = c0 + Im(F exp(i w t)), by least squares.

    Parameters
    ----------
    time : numpy.ndarray
        Sample times [s].
    signal : numpy.ndarray
        The samples [any unit].
    frequency : float
        The harmonic's frequency, w = 2 pi f [Hz].

    Returns
    -------
    complex
        F [the signal's unit].
    """
    w = 2 * np.pi * frequency
    basis = np.column_stack([np.ones_like(time), np.cos(w * time), np.sin(w * time)])
    (_, cosine, sine), *_ = np.linalg.lstsq(basis, signal, rcond=None)
    return complex(sine, cosine)
