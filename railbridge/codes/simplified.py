"""The simplified methods of the resonance check of a simple span: DER and LIR.

DER (ERRI D214, EN 1991-2 Annex E) bounds the peak mid-span acceleration at resonance from the
train's aggressiveness spectrum; LIR (the residual vibrations of the axles that have left the
span, derived from the first mode) is the second reading. Both are estimates, checked against the
time integration of the first mode in the verification manual.
"""

from __future__ import annotations

import math

import numpy as np

from ..arguments import number
from ..bridge.simple_span import SimpleSpan
from ..loads.axle_trains import AxleTrain

__all__ = [
    "der_acceleration",
    "lir_acceleration",
]


def der_acceleration(span: SimpleSpan, train: AxleTrain, speed: float) -> float:
    """The DER estimate of the peak mid-span acceleration of a simple span's first mode [m/s^2].

    DER, the decomposition of the excitation at resonance (ERRI D214, EN 1991-2 Annex E)::

        a = 4 / (pi m) A(L / lambda) G(lambda),  lambda = V / n_0,
        A = |cos(pi L / lambda) / ((2 L / lambda)^2 - 1)|,
        G = max_k (1 - exp(-2 pi zeta x_k / lambda)) / (zeta x_k)
                  sqrt((sum_(i<=k) P_i cos(2 pi x_i / lambda))^2 + (sum_(i<=k) P_i sin(...))^2),

    x_i each axle's distance from the first (the factor tends to 2 pi / lambda at x = 0). The
    formula is as open implementations of ERRI D214's method write it, not read from the report.

    Parameters
    ----------
    span : SimpleSpan
    train : AxleTrain
    speed : float
        [m/s], > 0.

    Returns
    -------
    float
        The peak acceleration [m/s^2].

    Notes
    -----
    A screening estimate beside the time integration. Against the first mode's time integration
    at the resonant speeds of HSLM-A it was -2.5 to +4.7 % (mostly high) on two spans. It is zero
    where the span cancels the excitation (A = 0 at L / lambda = 1.5); the integration then gives
    a small peak from the train's entry and exit (tests/test_hslm.py).
    """
    speed = number("speed", speed, "m/s", "positive")
    wavelength = speed / span.first_frequency
    aggressiveness = _aggressiveness(span.span_length / wavelength)
    x, loads, zeta = train.positions, train.loads, span.damping_ratio
    angle = 2 * np.pi * x / wavelength
    cosine, sine = np.cumsum(loads * np.cos(angle)), np.cumsum(loads * np.sin(angle))
    safe = np.where(x > 0, x, 1.0)
    decay = np.where(
        x > 0,
        (1 - np.exp(-2 * np.pi * zeta * safe / wavelength)) / (zeta * safe),
        2 * np.pi / wavelength,
    )
    spectrum = float(np.max(decay * np.hypot(cosine, sine)))
    return 4.0 / (math.pi * span.mass_per_length) * aggressiveness * spectrum


def lir_acceleration(span: SimpleSpan, train: AxleTrain, speed: float) -> float:
    """The LIR estimate of the peak mid-span acceleration of a simple span's first mode [m/s^2].

    LIR, the residual influence line ("ligne d'influence résiduelle"; ERRI D214, EN 1991-2
    Annex E): the free vibrations each axle leaves behind once it has crossed, superposed with
    their phases and their decay::

        a = 8 / (m lambda) A(L / lambda) G(lambda),  lambda = V / n_0,
        A = |cos(pi L / lambda) / ((2 L / lambda)^2 - 1)|,
        G = max_k |sum_(i<=k) P_i exp(2 pi j x_i / lambda) exp(-2 pi zeta (x_k - x_i) / lambda)|.

    Parameters
    ----------
    span : SimpleSpan
    train : AxleTrain
    speed : float
        [m/s], > 0.

    Returns
    -------
    float
        The peak acceleration [m/s^2].

    Notes
    -----
    Derived here, not copied. One force P crossing the span at V drives the first mode,
    q'' + w^2 q = (2 P / (m L)) sin(pi V t / L) for 0 <= t <= L / V. It leaves the mode, undamped
    during the crossing, vibrating with the mid-span acceleration amplitude
    (4 P / (m L)) K |cos(w L / 2 V)| / |1 - K^2|, K = V / (2 L n_0) = lambda / (2 L), which is
    8 P A / (m lambda). The axles that have left (x_i, from the first) then add as phasors, each
    damped over the time (x_k - x_i) / V since it left.

    Axles still on the span are left out (their forced part): a screening estimate, like DER,
    whose G weights the axles as at resonance instead. Compared with the first mode's time
    integration in tests/test_hslm.py.
    """
    speed = number("speed", speed, "m/s", "positive")
    wavelength = speed / span.first_frequency
    aggressiveness = _aggressiveness(span.span_length / wavelength)
    x, loads, zeta = train.positions, train.loads, span.damping_ratio
    phasors = loads * np.exp((2j * np.pi + 2 * np.pi * zeta) * x / wavelength)
    # the decay to axle k, e^(-2 pi zeta x_k / lambda), factored out of the running sum (its
    # exponent at most 2 pi zeta x / lambda: a few hundred at the extremes, within range)
    spectrum = float(
        np.max(np.abs(np.cumsum(phasors)) * np.exp(-2 * np.pi * zeta * x / wavelength))
    )
    return 8.0 / (span.mass_per_length * wavelength) * aggressiveness * spectrum


def _aggressiveness(ratio: float) -> float:
    """A(L / lambda) = |cos(pi L / lambda) / ((2 L / lambda)^2 - 1)| (pi / 4 at L / lambda = 1/2,
    its limit)."""
    if abs(2 * ratio - 1) < 1e-9:
        return math.pi / 4
    return abs(math.cos(math.pi * ratio) / ((2 * ratio) ** 2 - 1))
