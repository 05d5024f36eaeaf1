"""Closed-form oracle: the design-code formulas, clause by clause, and the checks built on them.

Sources: former ABNT NBR 7187 (the paper's Eq. 3: phi = 1.321 at 36 m); AREMA Manual for Railway
Engineering, chapters 15 and 8 (the paper names AREMA's 1.228 for its 36 m span); EN 1991-2:2003,
6.4.4, 6.4.5.2, 6.4.6.5 and Annex C; EN 1990:2002/A1:2005 Annex A2. The values at 36 m are worked
by hand from each clause's formula (AREMA 1.228 and 1.207, Phi_2 1.068, Phi_3 1.102, the
frequency limits 2.826 and 6.494 Hz of Figure 6.10), quoted to three decimals.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from railbridge.codes.arema import FOOT, arema_concrete_impact, arema_steel_impact
from railbridge.codes.en1990 import (
    check_carbody_acceleration,
    check_deck_acceleration,
    check_deflection,
    comfort_level,
    design_checks,
    en1990_comfort_levels,
    en1990_deck_acceleration_limit,
    en1990_deflection_limit,
)
from railbridge.codes.en1991 import (
    en1991_annex_c_phi2,
    en1991_frequency_limits,
    en1991_phi2,
    en1991_phi3,
    en1991_phi_dynamic,
    en1991_real_train_phi,
)
from railbridge.codes.impact import code_coefficients
from railbridge.codes.nbr7187 import nbr7187_impact_coefficient, nbr7187_lateral_force
from railbridge.errors import ParameterError

SPAN = 36.0
"""The paper's span [m]."""
QUOTED_DECIMALS = 3
"""Decimals the published coefficients are quoted to [-]."""
FREQUENCY_DECIMALS = 3
"""Decimals the frequency limits are worked to by hand [Hz]."""
ROUND_OFF = 1e-12
"""Relative tolerance of identities that hold to round-off [-]."""

NBR_MINIMUM_SPAN = (60.0 / (2.0 * 2.25)) ** 2
"""Where d phi / d l = 0: -30 / sqrt(l) + 2.25 = 0, sqrt(l) = 60 / 4.5, l = 177.8 m."""
HEAVIEST_AXLE = 149.3e3
"""The paper's car: a quarter of 597.1 kN (g = 10 m/s^2) [N]."""


# --------------------------------------------------------------------------------------------
# NBR 7187
# --------------------------------------------------------------------------------------------


def test_nbr7187_impact_at_the_paper_span():
    assert round(nbr7187_impact_coefficient(SPAN), QUOTED_DECIMALS) == pytest.approx(1.321)


def test_nbr7187_floor_is_the_formula_minimum():
    """0.001 (1600 - 60 x 13.33 + 2.25 x 177.8) = 0.001 (1600 - 800 + 400) = 1.2 exactly."""
    assert NBR_MINIMUM_SPAN == pytest.approx(177.78, abs=0.01)
    np.testing.assert_allclose(nbr7187_impact_coefficient(NBR_MINIMUM_SPAN), 1.2, rtol=ROUND_OFF)
    for span in (NBR_MINIMUM_SPAN - 20.0, NBR_MINIMUM_SPAN + 20.0):
        assert nbr7187_impact_coefficient(span) > 1.2


def test_nbr7187_lateral_force_is_a_fifth_of_the_heaviest_axle():
    np.testing.assert_allclose(nbr7187_lateral_force(HEAVIEST_AXLE), 29.86e3, rtol=ROUND_OFF)


def test_nbr7187_lateral_force_rejects_a_non_positive_load():
    with pytest.raises(ParameterError, match=r"heaviest_axle_load must be > 0 \[N\], got -1"):
        nbr7187_lateral_force(-1.0)


# --------------------------------------------------------------------------------------------
# AREMA
# --------------------------------------------------------------------------------------------


def test_arema_steel_impact_at_the_paper_span():
    """36 m = 118.11 ft: 16 + 600 / 88.11 = 22.81 %, the paper's 1.228."""
    assert round(arema_steel_impact(SPAN), QUOTED_DECIMALS) == pytest.approx(1.228)


def test_arema_steel_branches_meet_at_80_feet():
    """40 - 3 x 80^2 / 1600 = 28 % = 16 + 600 / 50."""
    below = arema_steel_impact(80.0 * FOOT * (1.0 - 1e-9))
    np.testing.assert_allclose(below, 1.28, rtol=1e-8)
    np.testing.assert_allclose(arema_steel_impact(80.0 * FOOT), 1.28, rtol=ROUND_OFF)


def test_arema_concrete_impact():
    assert round(arema_concrete_impact(SPAN), QUOTED_DECIMALS) == pytest.approx(1.207)
    assert arema_concrete_impact(10.0 * FOOT) == pytest.approx(1.60)
    assert arema_concrete_impact(200.0 * FOOT) == pytest.approx(1.20)


# --------------------------------------------------------------------------------------------
# EN 1991-2
# --------------------------------------------------------------------------------------------


def test_en1991_phi2_phi3_at_the_paper_span():
    assert round(en1991_phi2(SPAN), QUOTED_DECIMALS) == pytest.approx(1.068)
    assert round(en1991_phi3(SPAN), QUOTED_DECIMALS) == pytest.approx(1.102)


def test_en1991_phi_bounds():
    assert en1991_phi2(1.0) == pytest.approx(1.67)
    assert en1991_phi3(1.0) == pytest.approx(2.00)
    assert en1991_phi2(10_000.0) == pytest.approx(1.00)
    assert en1991_phi3(10_000.0) == pytest.approx(1.00)


def test_en1991_phi2_rejects_a_length_below_the_formula_range():
    with pytest.raises(ParameterError, match=r"determinant_length must be > 0.04 \[m\]"):
        en1991_phi2(0.01)


def test_en1991_real_train_parts():
    speed, frequency = 20.0, 3.307
    factor = en1991_real_train_phi(speed, SPAN, frequency)
    ratio = speed / (2.0 * SPAN * frequency)
    np.testing.assert_allclose(factor.speed_ratio, ratio, rtol=ROUND_OFF)
    np.testing.assert_allclose(
        factor.dynamic_increment, ratio / (1.0 - ratio + ratio**4), rtol=ROUND_OFF
    )
    np.testing.assert_allclose(factor.speed_factor, speed / 22.0, rtol=ROUND_OFF)
    standard = en1991_real_train_phi(speed, SPAN, frequency, maintenance="standard")
    allowance = en1991_annex_c_phi2(speed, SPAN, frequency)
    np.testing.assert_allclose(allowance, factor.irregularity_increment / 2.0, rtol=ROUND_OFF)
    np.testing.assert_allclose(standard.factor - factor.factor, allowance, rtol=ROUND_OFF)


def test_en1991_real_train_ceiling_and_alpha():
    """K >= 0.76 gives phi' = 1.325 (the formula's value at 0.76); alpha = 1 above 22 m/s."""
    factor = en1991_real_train_phi(50.0, 10.0, 2.0)
    assert factor.speed_ratio >= 0.76
    assert factor.dynamic_increment == pytest.approx(1.325)
    assert factor.speed_factor == 1.0
    # continuity at K = 0.76: the formula's own value there is the plateau's (to its 3 decimals)
    below = en1991_real_train_phi(0.7599 * 2 * 10.0 * 2.0, 10.0, 2.0)
    assert below.speed_ratio < 0.76
    np.testing.assert_allclose(below.dynamic_increment, factor.dynamic_increment, atol=5e-4)


def test_en1991_real_train_rejects_a_speed_beyond_200_kmh():
    with pytest.raises(ParameterError, match=r"speed must be <= 55.56 \[m/s\] \(200 km/h"):
        en1991_real_train_phi(60.0, SPAN, 3.307)


def test_en1991_real_train_rejects_an_unknown_maintenance():
    with pytest.raises(
        ParameterError, match="maintenance must be one of 'careful', 'standard', got 'good'"
    ):
        en1991_real_train_phi(20.0, SPAN, 3.307, maintenance="good")  # type: ignore[arg-type]


def test_en1991_phi_dynamic():
    np.testing.assert_allclose(en1991_phi_dynamic(-1.1, -1.0), 0.1, rtol=ROUND_OFF)
    np.testing.assert_allclose(en1991_phi_dynamic([1.05, -2.4], [1.0, -2.0]), 0.2, rtol=ROUND_OFF)
    with pytest.raises(ParameterError, match="static_max must be finite and nonzero"):
        en1991_phi_dynamic(1.0, 0.0)


def test_en1991_frequency_limits_at_the_paper_span():
    """23.58 x 36^-0.592 = 2.826 Hz and 94.76 x 36^-0.748 = 6.494 Hz."""
    lower, upper = en1991_frequency_limits(SPAN)
    assert round(lower, FREQUENCY_DECIMALS) == pytest.approx(2.826)
    assert round(upper, FREQUENCY_DECIMALS) == pytest.approx(6.494)
    np.testing.assert_allclose(lower, 23.58 * SPAN**-0.592, rtol=ROUND_OFF)
    np.testing.assert_allclose(upper, 94.76 * SPAN**-0.748, rtol=ROUND_OFF)
    assert en1991_frequency_limits(10.0)[0] == pytest.approx(8.0)


@pytest.mark.parametrize("span", [3.0, 101.0])
def test_en1991_frequency_limits_reject_a_span_outside_fig_6_10(span):
    with pytest.raises(ParameterError, match=r"span_length must be in \[4, 100\] \[m\]"):
        en1991_frequency_limits(span)


# --------------------------------------------------------------------------------------------
# Every span-based function rejects a non-positive span
# --------------------------------------------------------------------------------------------

SPAN_FUNCTIONS = {
    "nbr7187_impact_coefficient": (nbr7187_impact_coefficient, "span_length"),
    "arema_steel_impact": (arema_steel_impact, "span_length"),
    "arema_concrete_impact": (arema_concrete_impact, "span_length"),
    "en1991_phi2": (en1991_phi2, "determinant_length"),
    "en1991_phi3": (en1991_phi3, "determinant_length"),
    "en1991_frequency_limits": (en1991_frequency_limits, "span_length"),
    "en1990_deflection_limit": (en1990_deflection_limit, "span_length"),
    "en1991_real_train_phi": (lambda s: en1991_real_train_phi(20.0, s, 3.3), "determinant_length"),
    "en1991_annex_c_phi2": (lambda s: en1991_annex_c_phi2(20.0, s, 3.3), "determinant_length"),
    "code_coefficients": (code_coefficients, "span_length"),
}


@pytest.mark.parametrize("value", [0.0, -36.0])
@pytest.mark.parametrize("name", list(SPAN_FUNCTIONS))
def test_every_function_rejects_a_non_positive_span(name, value):
    function, argument = SPAN_FUNCTIONS[name]
    with pytest.raises(ParameterError, match=rf"{argument} must be > 0 \[m\], got {value!r}"):
        function(value)


@pytest.mark.parametrize("value", [math.nan, "36"])
def test_a_span_must_be_a_finite_number(value):
    with pytest.raises(ParameterError, match=r"span_length must be (finite|a number) \[m\]"):
        nbr7187_impact_coefficient(value)


def test_code_coefficients_at_the_paper_span():
    coefficients = code_coefficients(SPAN, speed=20.0, first_frequency=3.307)
    assert coefficients["NBR 7187"] == pytest.approx(1.321)
    assert coefficients["EN 1991-2 Annex C"] == en1991_real_train_phi(20.0, SPAN, 3.307).factor
    with pytest.raises(ParameterError, match="speed and first_frequency must be given together"):
        code_coefficients(SPAN, speed=20.0)


# --------------------------------------------------------------------------------------------
# EN 1990 Annex A2 and the checks
# --------------------------------------------------------------------------------------------


def test_en1990_limits():
    assert en1990_deck_acceleration_limit("ballasted") == 3.5
    assert en1990_deck_acceleration_limit("direct") == 5.0
    assert en1990_comfort_levels() == {"very good": 1.0, "good": 1.3, "acceptable": 2.0}
    np.testing.assert_allclose(en1990_deflection_limit(SPAN), 0.06, rtol=ROUND_OFF)


def test_en1990_deck_acceleration_rejects_an_unknown_track():
    with pytest.raises(ParameterError, match="track must be one of 'ballasted', 'direct'"):
        en1990_deck_acceleration_limit("slab")  # type: ignore[arg-type]


def test_deck_acceleration_check():
    """The paper's peak mid-span acceleration, 0.57 m/s^2, passes on any track."""
    check = check_deck_acceleration(0.57, "direct")
    assert check.passed and check.limit == 5.0 and check.clause == "EN 1990 A2.4.4.2.1"
    assert not check_deck_acceleration(-4.0, "ballasted").passed
    assert check_deck_acceleration(-4.0, "direct").passed


def test_deflection_check():
    check = check_deflection(-0.00981, SPAN)
    assert check.passed and check.value == pytest.approx(0.00981)
    assert not check_deflection(0.07, SPAN).passed


def test_carbody_comfort():
    assert comfort_level(0.8) == "very good"
    assert comfort_level(-1.2) == "good"
    assert comfort_level(1.9) == "acceptable"
    assert comfort_level(2.5) is None
    assert not check_carbody_acceleration(1.2, "very good").passed
    assert check_carbody_acceleration(1.2, "good").passed
    with pytest.raises(ParameterError, match="level must be one of 'very good', 'good'"):
        check_carbody_acceleration(1.2, "excellent")


def test_design_checks_of_a_run():
    weight = -0.02916
    deflection_history = weight + np.array([0, -1, -9, -3, 0]) * 1e-3
    common = {
        "deck_acceleration": 0.57,
        "deflection": deflection_history,
        "self_weight_deflection": weight,
        "span_length": SPAN,
    }
    deck, deflection, carbody = design_checks(carbody_acceleration=0.4, **common)
    assert deck.value == 0.57 and deck.passed
    np.testing.assert_allclose(deflection.value, 9e-3, rtol=1e-9)
    assert carbody.passed and carbody.applies
    with pytest.raises(ParameterError, match=r"deflection must be a history \(n_t,\) \[m\]"):
        design_checks(carbody_acceleration=0.4, **{**common, "deflection": np.zeros((2, 2))})


def test_a_check_that_cannot_apply_says_so():
    """Without a carbody (no passengers) the comfort check is returned as not applicable."""
    *_, carbody = design_checks(
        deck_acceleration=0.57,
        deflection=np.zeros(3),
        self_weight_deflection=0.0,
        span_length=SPAN,
        carbody_acceleration=None,
        no_carbody_reason="no body of vehicle 'wagon' has the role 'carbody'",
    )
    assert not carbody.applies and carbody.passed is None and carbody.value is None
    assert carbody.note == "not applicable: no body of vehicle 'wagon' has the role 'carbody'"


def test_en1991_dynamic_irregularity_allowance_is_annex_c_at_alpha_one():
    # eq. (C.3) written out here: phi'' = (1 / 100) [56 exp(-(L/10)^2) + 50 (L n0 / 80 - 1)
    # exp(-(L/20)^2)] with alpha = 1; at 36 m and 3.32 Hz, and where it is clipped at 0
    from railbridge.codes.en1991 import en1991_dynamic_irregularity_allowance

    for length, frequency in ((36.0, 3.3193), (10.0, 12.0), (20.0, 2.0)):
        phi = 0.01 * (
            56.0 * math.exp(-((length / 10.0) ** 2))
            + 50.0 * (length * frequency / 80.0 - 1.0) * math.exp(-((length / 20.0) ** 2))
        )
        expected = max(phi, 0.0) / 2.0
        assert en1991_dynamic_irregularity_allowance(length, frequency) == pytest.approx(
            expected, rel=ROUND_OFF, abs=1e-15
        )
    # the same as Annex C's allowance at a speed above 22 m/s (alpha = 1)
    assert en1991_dynamic_irregularity_allowance(SPAN, 3.307) == pytest.approx(
        en1991_annex_c_phi2(50.0, SPAN, 3.307), rel=ROUND_OFF
    )
