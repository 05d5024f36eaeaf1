"""The track's geometry under the wheels: irregularities of the rails and the wheels.

- :mod:`~railbridge.track.irregularities`: harmonic rail undulations and wheel notches (the
  paper's Eqs. 1 and 2), random tracks and measured profiles, and their files
  (:func:`load_irregularities`);
- :mod:`~railbridge.track.spectra`: the standard spectra of random track irregularities (FRA
  classes, the German spectra, a spectrum from a CSV file) and samples drawn from them.
"""

from __future__ import annotations

from .irregularities import (
    IrregularitySet,
    MeasuredProfile,
    Notch,
    RandomTrack,
    Undulation,
    harmonic_undulation,
    load_irregularities,
    shift_phases,
    wheel_notch,
)
from .spectra import TrackSample, TrackSpectrum, sample_track, spectrum

__all__ = [
    "IrregularitySet",
    "MeasuredProfile",
    "Notch",
    "RandomTrack",
    "TrackSample",
    "TrackSpectrum",
    "Undulation",
    "harmonic_undulation",
    "load_irregularities",
    "sample_track",
    "shift_phases",
    "spectrum",
    "wheel_notch",
]
