"""Signal processing of time histories (numpy, LAPACK through scipy.linalg): dominant frequency,
low-pass filter."""

from __future__ import annotations

import numpy as np

from .errors import ParameterError

__all__ = [
    "butterworth_sections",
    "dominant_frequency",
    "low_pass",
    "recursive_filter",
    "recursive_filter_rows",
    "zero_phase",
]

ZERO_PADDING = 8
"""The FFT is taken over this many times the signal's length, to locate the peak finely."""


def dominant_frequency(
    signal: np.ndarray, time_step: float, *, minimum_frequency: float = 0.0
) -> tuple[float, float, float]:
    """Frequency of the largest spectral peak of a signal (mean removed, Hann window).

    Parameters
    ----------
    signal : numpy.ndarray
        Uniformly sampled signal (the steady part of a history) [any unit].
    time_step : float
        Sampling step [s].
    minimum_frequency : float
        Peaks below this frequency are ignored [Hz].

    Returns
    -------
    tuple of float
        (frequency [Hz], its single-sided amplitude [signal unit], resolution 1 / T [Hz]).
    """
    values = np.asarray(signal, dtype=float)
    if values.ndim != 1 or values.size < 4:
        raise ParameterError(
            f"signal must be one-dimensional with >= 4 samples, got {values.shape}"
        )
    if not time_step > 0:
        raise ParameterError(f"time_step must be > 0 [s], got {time_step}")
    if not minimum_frequency >= 0:
        raise ParameterError(f"minimum_frequency must be >= 0 [Hz], got {minimum_frequency}")
    window = np.hanning(values.size)
    centred = (values - values.mean()) * window
    size = ZERO_PADDING * values.size
    spectrum = np.abs(np.fft.rfft(centred, n=size)) * 2.0 / window.sum()
    frequencies = np.fft.rfftfreq(size, time_step)
    spectrum[frequencies < minimum_frequency] = 0.0
    peak = int(np.argmax(spectrum))
    return float(frequencies[peak]), float(spectrum[peak]), 1.0 / (values.size * time_step)


LOW_PASS_ORDER = 4
"""Order of the Butterworth low-pass filter (applied forwards and backwards: zero phase)."""

PAD_TAPS = 3
"""The ends are extended by this many times the filter's taps (2 per section and one), as
``scipy.signal.sosfiltfilt`` does by default."""


def butterworth_sections(
    order: int, cutoff_frequency: float, sampling_frequency: float
) -> np.ndarray:
    """A digital Butterworth low-pass filter as second-order sections (the analog prototype's
    poles, the cutoff prewarped, the bilinear transform: Oppenheim and Schafer, Discrete-Time
    Signal Processing, 3rd ed., 2010, 7.2-7.3), each section of unit gain at 0 Hz.

    Parameters
    ----------
    order : int
        Filter order, even [-].
    cutoff_frequency : float
        3 dB frequency of the filter (one pass) [Hz], below the Nyquist frequency.
    sampling_frequency : float
        [Hz].

    Returns
    -------
    numpy.ndarray
        (order / 2, 6): each row b0 b1 b2 a0 a1 a2 (``scipy.signal.butter(..., output="sos")``'s
        layout and filter, its gain spread over the sections).
    """
    if order < 2 or order % 2:
        raise ParameterError(f"order must be an even integer >= 2 [-], got {order}")
    nyquist = 0.5 * sampling_frequency
    if not 0.0 < cutoff_frequency < nyquist:
        raise ParameterError(
            f"cutoff_frequency must be in (0, {nyquist:g}) [Hz] (the Nyquist frequency), got "
            f"{cutoff_frequency}"
        )
    warped = 2.0 * sampling_frequency * np.tan(np.pi * cutoff_frequency / sampling_frequency)
    sections = np.empty((order // 2, 6))
    for k in range(order // 2):
        analog = warped * np.exp(1j * np.pi * (2 * k + order + 1) / (2 * order))
        pole = (2.0 * sampling_frequency + analog) / (2.0 * sampling_frequency - analog)
        a = np.array([1.0, -2.0 * pole.real, abs(pole) ** 2])
        sections[k] = [*(a.sum() / 4.0 * np.array([1.0, 2.0, 1.0])), *a]  # zeros at z = -1
    return sections


def _section_state(section: np.ndarray) -> np.ndarray:
    """The transposed direct form's state of a second-order section in the steady state of a
    unit input (``scipy.signal.lfilter_zi``'s)."""
    b, a = section[:3], section[3:]
    return np.linalg.solve(np.array([[1.0 + a[1], -1.0], [a[2], 1.0]]), b[1:] - a[1:] * b[0])


def recursive_filter(
    numerator: np.ndarray,
    denominator: np.ndarray,
    values: np.ndarray,
    state: np.ndarray | None = None,
) -> np.ndarray:
    """A linear recursive (IIR) filter along axis 0 (``scipy.signal.lfilter``'s, a0 = 1): the
    numerator in numpy, the denominator's recursion as LAPACK's banded triangular solve (dtbtrs:
    forward substitution, no pivoting, in C).

    Parameters
    ----------
    numerator, denominator : numpy.ndarray
        b and a, a[0] = 1, len(b) <= len(a).
    values : numpy.ndarray
        (n,) or (n, m) input.
    state : numpy.ndarray, optional
        (len(a) - 1,) or (len(a) - 1, m) the transposed direct form's initial state
        (``lfilter``'s ``zi``); zero (from rest) by default.
    """
    b = np.asarray(numerator, dtype=float)
    a = np.asarray(denominator, dtype=float)
    if a.ndim != 1 or a[0] != 1.0 or b.ndim != 1 or b.size > a.size:
        raise ParameterError(
            f"denominator must start with 1 and be at least as long as the numerator, got "
            f"b = {b}, a = {a}"
        )
    x = np.asarray(values, dtype=float)
    columns = x.reshape(x.shape[0], -1)
    n, order = columns.shape[0], a.size - 1
    forcing = b[0] * columns
    for k in range(1, min(b.size, n)):
        forcing[k:] += b[k] * columns[:-k]
    if state is not None:
        initial = np.asarray(state, dtype=float).reshape(order, -1)[: min(order, n)]
        forcing[: initial.shape[0]] += initial
    # the columns as right-hand sides of one row's recursion
    out = _recursion(a[np.newaxis], forcing.T[:, np.newaxis])
    return out[:, 0].T.reshape(x.shape)


def recursive_filter_rows(
    numerators: np.ndarray, denominators: np.ndarray, values: np.ndarray
) -> np.ndarray:
    """One linear recursive filter a row, from rest, along axis 1, in one banded triangular solve.

    Row k of ``values`` goes through (``numerators[..., k, :]``, ``denominators[k]``), as
    :func:`recursive_filter` (``lfilter``) row by row. The rows follow one another in the solve,
    not coupled, one right-hand side a set of numerators. So the per-call cost is paid once for
    all rows: the modal recurrence's modes, its displacements' and velocities' numerators.

    Parameters
    ----------
    numerators : numpy.ndarray
        (m, len(b)), or (r, m, len(b)) for r outputs of the same denominators.
    denominators : numpy.ndarray
        (m, len(a)), every a[0] = 1, len(b) <= len(a).
    values : numpy.ndarray
        (m, n) input, time along axis 1.

    Returns
    -------
    numpy.ndarray
        (m, n), or (r, m, n).
    """
    b = np.asarray(numerators, dtype=float)
    a = np.asarray(denominators, dtype=float)
    x = np.asarray(values, dtype=float)
    single = b.ndim == 2
    b = b[np.newaxis] if single else b
    rows, n = x.shape
    if (
        a.ndim != 2
        or b.ndim != 3
        or a.shape[0] != rows
        or b.shape[1] != rows
        or b.shape[2] > a.shape[1]
        or np.any(a[:, 0] != 1.0)
    ):
        raise ParameterError(
            f"numerators and denominators must be ([r,] {rows}, k) and ({rows}, k) arrays, "
            f"every denominator starting with 1 and at least as long as its numerator, got "
            f"{b.shape} and {a.shape}"
        )
    forcing = np.empty((b.shape[0], rows, n))
    for r in range(b.shape[0]):
        forcing[r] = b[r, :, :1] * x
        for k in range(1, min(b.shape[2], n)):
            forcing[r, :, k:] += b[r, :, k : k + 1] * x[:, :-k]
    out = _recursion(a, forcing)
    return out[0] if single else out


def _recursion(denominators: np.ndarray, forcing: np.ndarray) -> np.ndarray:
    """y with sum_k a_k y[i - k] = forcing[i] along the last axis, row by row, from rest (the
    rows not coupled), as one banded lower-triangular solve (LAPACK's dtbtrs: forward
    substitution, no pivoting, in C).

    Parameters
    ----------
    denominators : numpy.ndarray
        (rows, order + 1) each row's a, a[0] = 1.
    forcing : numpy.ndarray
        (r, rows, n): r right-hand sides of the same recursions.
    """
    from scipy.linalg.lapack import dtbtrs

    r, rows, n = forcing.shape
    order = denominators.shape[1] - 1
    band = np.zeros((rows, n, order + 1))
    for k in range(order + 1):
        # A(i + k, i) = a_k within a row: none across the end of a row into the next
        band[:, : n - k, k] = denominators[:, k : k + 1]
    # both in LAPACK's (column-major) layout as transposed views: no copy on the way in
    out, info = dtbtrs(
        band.reshape(rows * n, order + 1).T, forcing.reshape(r, rows * n).T, uplo="L"
    )
    if info != 0:  # pragma: no cover - a unit diagonal is never singular
        raise ParameterError(f"the filter's recursion failed (LAPACK dtbtrs info {info})")
    return out.T.reshape(r, rows, n)


def zero_phase(sections: np.ndarray, signal: np.ndarray) -> np.ndarray:
    """A filter of second-order sections forwards and backwards along axis 0 (zero phase,
    the gain squared), the ends extended by even reflection over ``PAD_TAPS`` times the taps,
    each pass from the steady state of its first sample (``scipy.signal.sosfiltfilt``'s method,
    with ``padtype="even"``; the test compares the two to round-off).

    Parameters
    ----------
    sections : numpy.ndarray
        (n_sections, 6) b0 b1 b2 a0 a1 a2, a0 = 1, every b2 and a2 non-zero.
    signal : numpy.ndarray
        Uniformly sampled signal(s), time along axis 0, longer than the extension.
    """
    values = np.asarray(signal, dtype=float)
    shape = values.shape
    columns = values.reshape(shape[0], -1)
    pad = PAD_TAPS * (2 * sections.shape[0] + 1)
    if shape[0] <= pad:
        raise ParameterError(
            f"signal must have more than {pad} samples along axis 0 to be filtered, got {shape[0]}"
        )
    extended = np.concatenate([columns[pad:0:-1], columns, columns[-2 : -pad - 2 : -1]], axis=0)
    states = [_section_state(section) for section in sections]
    gains = np.cumprod([1.0] + [s[:3].sum() / s[3:].sum() for s in sections[:-1]])
    for _ in ("forwards", "backwards"):
        first = extended[0]
        for section, state, gain in zip(sections, states, gains, strict=True):
            extended = recursive_filter(
                section[:3], section[3:], extended, gain * state[:, None] * first
            )
        extended = extended[::-1]
    return extended[pad:-pad].reshape(shape)


def low_pass(signal: np.ndarray, time_step: float, cutoff_frequency: float) -> np.ndarray:
    """Zero-phase Butterworth low-pass filter along the first axis.

    Used for deck accelerations, which EN 1990 A2.4.4.2.1 counts up to max(30 Hz, 1.5 f_1, f_3).

    Parameters
    ----------
    signal : numpy.ndarray
        Uniformly sampled signal(s), time along axis 0.
    time_step : float
        Sampling step [s].
    cutoff_frequency : float
        Frequency where the filtered signal is 3 dB down [Hz] (the forward-backward pass squares
        the filter's gain, so the filter is designed at cutoff / (sqrt(2) - 1)^(1 / 2N), N its
        order); at or above the Nyquist frequency the signal is returned unchanged.

    The ends are extended by mirroring (even extension): a passage's records start and end near
    rest, and an odd extension (scipy's default) would turn a last sample's numerical noise (the
    period-2 oscillation of a Newmark solution's stiffest modes) into a step, and the step into
    a spurious transient at the end of the filtered record.

    The filter is ``scipy.signal.butter`` and ``sosfiltfilt``'s (:func:`butterworth_sections`,
    :func:`zero_phase`; the tests compare them to round-off), written here because importing
    ``scipy.signal`` (scipy 1.17) takes a second and 43 MB, a sixth of a ``railbridge run``'s
    time and memory, for these two functions.
    """
    values = np.asarray(signal, dtype=float)
    if not time_step > 0:
        raise ParameterError(f"time_step must be > 0 [s], got {time_step}")
    if not cutoff_frequency > 0:
        raise ParameterError(f"cutoff_frequency must be > 0 [Hz], got {cutoff_frequency}")
    nyquist = 0.5 / time_step
    if cutoff_frequency >= nyquist:
        return values.copy()
    design = cutoff_frequency / (np.sqrt(2.0) - 1.0) ** (1.0 / (2 * LOW_PASS_ORDER))
    if design >= nyquist:
        return values.copy()
    return zero_phase(butterworth_sections(LOW_PASS_ORDER, design, 1.0 / time_step), values)
