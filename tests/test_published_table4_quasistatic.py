"""Published-table oracle: the quasi-static column of the paper's Table 4; closed forms beside it.

Source: the paper (*Characterization of track geometric imperfections leading to maximal dynamic
amplification of internal forces in railway bridges*), section 3 and Table 4, first column, as
stored in ``models/published/paper-table4.toml`` (its ``[meta]`` states the two slips of the
printed table it mends): torsion at quarter span -1 677 kN m, horizontal and vertical bending
moments at mid-span -269 and -25 196 kN m, mid-span displacement -38.35 mm, Y reactions 41 kN,
Z reactions 3 095 kN, all with the deck's own weight.

Assumptions of the reproduction (none fitted to the table):

- gravity g = 10 m/s^2: with it the deck's weight m g L / 2 = 2 010.6 kN and a car's weight
  597.1 kN give the published reactions and moments to 0.01 %;
- the former NBR 7187: impact coefficient phi = 1.321 (36 m) on the vertical loads; lateral force
  20 % of the heaviest static axle (149.3 kN) per car, not multiplied by phi;
- the paper's condensed load model: each car's loads at its centre of gravity, at the track's
  eccentricity 2.4 m, applied on the beam axis (load height 0, the paper's "unifilar" model);
- the lateral force acts at the top of the rail, where NBR 7187 puts it; condensed at the centre
  of gravity, as the paper condenses every wheel force, it brings the roll moment z_cg F_y with
  z_cg = 1.214 m, the car's centre of gravity above the wheel-rail contact (from the vehicle
  model's Table 1 geometry). Pointed to the right (-y) it adds its torque to the cars' eccentric
  weight: the most unfavourable direction for the torsion row. With the lateral force on the
  beam axis (h = 0) the torsion is -1 656 kN m (-1.2 %); with the top-of-rail height -1 688 kN m
  (+0.7 %);
- torsion read just before the quarter-span node (``side="left"``), where the car standing over
  the node counts on the far side of the cut, as in the paper's named position.

Signs: the nosing force acts either way and the paper does not say which; Table 4's -269 kN m
(Mz < 0 needs F_y > 0 in our convention) and +41 kN (Y reactions > 0 need F_y < 0) do not fit one
direction, so the horizontal moment and the Y reactions are compared by magnitude; every other row
by its signed value.

Rows that resist: the mid-span displacement, -38.97 mm against -38.35 mm (+1.6 %), within 2 % but
not 1 %. The bending moments and the reactions are statically determinate and match to 0.01 %, so
span, loads and positions are right; the deflection of the paper's named position (two cars at
29.5 m and 7.0 m) is 29.16 mm (own weight) + 9.81 mm (cars), while -38.35 mm is what one car over
mid-span gives (29.16 + 9.15 = 38.31 mm, -0.1 %): the paper's value looks taken at the bending
moment's position, or from a stiffer deck.
"""

from __future__ import annotations

import dataclasses
import math
import subprocess
import sys

import numpy as np
import pytest

from railbridge.assessment.quasistatic import (
    PAPER_CRITICAL_POSITIONS,
    compare_with_codes,
    dynamic_amplification,
    quasi_static_analysis,
    static_train_response,
)
from railbridge.codes.nbr7187 import (
    NBR7187_LATERAL_FRACTION,
    nbr7187_impact_coefficient,
    nbr7187_lateral_force,
)
from railbridge.errors import ParameterError
from railbridge.quantities import TABLE4_QUANTITIES
from railbridge.vehicles.assembly import static_wheel_loads

PAPER_GRAVITY = 10.0
"""The gravity the paper's numbers are reproduced with [m/s^2] (see the module docstring)."""

TABLE4_QUASI_STATIC = {
    "torsion moment quarter span": -1677e3,
    "horizontal bending moment midspan": -269e3,
    "vertical bending moment midspan": -25196e3,
    "vertical displacement midspan": -38.35e-3,
    "Y reaction node 1": 41e3,
    "Y reaction node 2": 41e3,
    "Z reaction node 1": 3095e3,
    "Z reaction node 2": 3095e3,
}
"""Table 4, quasi-static column [N m, m, N] (as in ``models/published/paper-table4.toml``)."""

BY_MAGNITUDE = {"horizontal bending moment midspan", "Y reaction node 1", "Y reaction node 2"}
"""Rows whose sign depends on the nosing force's unstated direction (module docstring)."""

TABLE_TOLERANCE = 0.02
"""Every row within 2 % [-]: the table's rounding (3-4 figures) plus the readings above."""
REPRODUCTION_TOLERANCE = 0.01
"""Most rows within 1 % [-]."""
ROUND_OFF = 1e-9
"""Relative tolerance of closed forms the beam statics reproduce exactly [-]."""

RESISTING_ROWS = {
    "vertical displacement midspan": (
        "measured -38.97 mm vs paper -38.35 mm (+1.6 %): because the paper's named position (cars "
        "at 29.5 m and 7.0 m) gives 29.16 + 9.81 mm in Euler-Bernoulli statics, while its value "
        "is what one car over mid-span gives (38.31 mm); the statically determinate rows match "
        "to 0.01 %"
    ),
}
"""Rows that miss the 1 % reproduction tolerance, with the measured value and the reason."""


def _one_car(train):
    return dataclasses.replace(
        train,
        composition=dataclasses.replace(train.composition, number_of_units=1, cars_per_unit=1),
    )


@pytest.fixture(scope="module")
def quasi_static(bridge, train):
    """The paper's quasi-static analysis (see the module docstring)."""
    return quasi_static_analysis(
        bridge,
        train,
        impact_coefficient=nbr7187_impact_coefficient(bridge.geometry.span_length),
        lateral_fraction=NBR7187_LATERAL_FRACTION,
        gravity=PAPER_GRAVITY,
        load_model="condensed",
        load_height=0.0,
        lateral_direction=-1,
    )


@pytest.fixture(scope="module")
def on_axis(bridge, train):
    """The same with the lateral force on the beam axis (no torque from it)."""
    return quasi_static_analysis(
        bridge,
        train,
        impact_coefficient=nbr7187_impact_coefficient(bridge.geometry.span_length),
        lateral_fraction=NBR7187_LATERAL_FRACTION,
        gravity=PAPER_GRAVITY,
        lateral_load_height=0.0,
        lateral_direction=-1,
    )


def _measured(result, name):
    value = result.extremes[name].value
    return abs(value) if name in BY_MAGNITUDE else value


def _published(name):
    value = TABLE4_QUASI_STATIC[name]
    return abs(value) if name in BY_MAGNITUDE else value


NAMES = [name for name, _ in TABLE4_QUANTITIES]


def test_the_table_lists_every_quantity():
    assert set(TABLE4_QUASI_STATIC) == set(NAMES) == set(PAPER_CRITICAL_POSITIONS)


def _imports_exudyn(module: str) -> bool:
    code = f"import sys, {module}; print('exudyn' in sys.modules)"
    output = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout
    return output.strip() == "True"


def test_the_code_modules_do_not_import_exudyn():
    assert not _imports_exudyn("railbridge.codes")
    assert not _imports_exudyn("railbridge.codes.en1990")


@pytest.mark.parametrize("name", NAMES)
def test_every_row_within_two_percent(quasi_static, name):
    np.testing.assert_allclose(
        _measured(quasi_static, name), _published(name), rtol=TABLE_TOLERANCE
    )


@pytest.mark.parametrize(
    "name",
    [
        pytest.param(
            name,
            marks=pytest.mark.xfail(strict=True, reason=RESISTING_ROWS[name]),
        )
        if name in RESISTING_ROWS
        else name
        for name in NAMES
    ],
)
def test_row_within_one_percent(quasi_static, name):
    np.testing.assert_allclose(
        _measured(quasi_static, name), _published(name), rtol=REPRODUCTION_TOLERANCE
    )


@pytest.mark.parametrize("name", NAMES)
def test_extremes_at_the_paper_positions(quasi_static, name):
    """The value at the paper's named position is the extreme (the displacement's maximum is
    reached equally at 29.0/6.5 m, the mirror image of 29.5/7.0 m)."""
    centres = PAPER_CRITICAL_POSITIONS[name]
    assert quasi_static.centres_on_span(centres[0]) == pytest.approx(centres)
    np.testing.assert_allclose(
        quasi_static.value_at(name, centres[0]), quasi_static.extremes[name].value, rtol=ROUND_OFF
    )


def test_the_lateral_lever_changes_only_the_torsion(quasi_static, on_axis, bridge, train):
    """On the axis the torsion is the cars' eccentric weight alone: with the cars at 31.5 m and
    9.0 m, T(9^-) = phi W e [(36 - 31.5) + (36 - 9)] / 36 = 7/8 phi W e."""
    for name in NAMES:
        if name != "torsion moment quarter span":
            np.testing.assert_allclose(
                on_axis.extremes[name].value, quasi_static.extremes[name].value, rtol=ROUND_OFF
            )
    span = bridge.geometry.span_length
    weight = train.vehicle.total_mass * PAPER_GRAVITY
    phi = nbr7187_impact_coefficient(span)
    eccentricity = bridge.geometry.track_eccentricity
    expected = -phi * weight * eccentricity * ((span - 31.5) + (span - 9.0)) / span
    np.testing.assert_allclose(
        on_axis.extremes["torsion moment quarter span"].value, expected, rtol=ROUND_OFF
    )
    lateral = nbr7187_lateral_force(weight / 4.0)
    lever = train.vehicle.centre_of_gravity[2]
    np.testing.assert_allclose(
        quasi_static.extremes["torsion moment quarter span"].value,
        expected - lever * lateral * 7.0 / 8.0,
        rtol=ROUND_OFF,
    )


def test_closed_forms_of_the_column(quasi_static, bridge, train):
    """Z reaction m g L/2 + phi W (1 + 13.5/36); moment -(q L^2/8 + phi W L/4); Y reaction
    0.2 P_axle (1 + 13.5/36); horizontal moment 0.2 P_axle L/4."""
    span = bridge.geometry.span_length
    q = bridge.section.mass_per_length * PAPER_GRAVITY
    weight = train.vehicle.total_mass * PAPER_GRAVITY
    phi = nbr7187_impact_coefficient(span)
    lateral = NBR7187_LATERAL_FRACTION * weight / 4.0
    share = 1.0 + (span - train.vehicle.length) / span
    expected = {
        "Z reaction node 1": q * span / 2.0 + phi * weight * share,
        "vertical bending moment midspan": -(q * span**2 / 8.0 + phi * weight * span / 4.0),
        "Y reaction node 1": lateral * share,
        "horizontal bending moment midspan": lateral * span / 4.0,
    }
    for name, value in expected.items():
        np.testing.assert_allclose(quasi_static.extremes[name].value, value, rtol=ROUND_OFF)


# --------------------------------------------------------------------------------------------
# A car standing still: closed forms
# --------------------------------------------------------------------------------------------


def _midspan_influence(x, span):
    """Influence line of the mid-span moment of a simply supported beam [m]."""
    return np.where(x <= span / 2.0, x / 2.0, (span - x) / 2.0)


@pytest.mark.parametrize("centre", [18.0, 14.5])
def test_wheel_model_moment_is_the_influence_line_sum(bridge, train, centre):
    """M(L/2) = sum P_i eta(x_i), eta the mid-span influence line (sagging: My < 0)."""
    one_car = _one_car(train)
    span = bridge.geometry.span_length
    response = static_train_response(bridge, one_car, gravity=PAPER_GRAVITY, load_model="wheels")
    vehicle = one_car.vehicle
    static = static_wheel_loads(vehicle, gravity=PAPER_GRAVITY)
    loads = np.array([static[wheel.name] for wheel in vehicle.wheels()])
    x = centre + np.array([w.position[0] for w in vehicle.wheels()]) - vehicle.centre_of_gravity[0]
    expected = -np.sum(loads * _midspan_influence(x, span))
    np.testing.assert_allclose(
        response.value_at("vertical bending moment midspan", centre), expected, rtol=ROUND_OFF
    )


def test_condensed_model_moment_is_weight_times_quarter_span(bridge, train):
    one_car = _one_car(train)
    span = bridge.geometry.span_length
    response = static_train_response(bridge, one_car, gravity=PAPER_GRAVITY)
    weight = one_car.vehicle.total_mass * PAPER_GRAVITY
    np.testing.assert_allclose(
        response.value_at("vertical bending moment midspan", span / 2.0),
        -weight * span / 4.0,
        rtol=ROUND_OFF,
    )
    assert response.includes_self_weight is False


# --------------------------------------------------------------------------------------------
# Dynamic amplification
# --------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def static_response(bridge, train):
    return static_train_response(bridge, train, gravity=PAPER_GRAVITY)


def test_static_equals_dynamic_gives_one(static_response):
    """A 'dynamic' history that is the static one (with the self weight) amplifies by 1; the
    lateral quantities, zero under vertical static loads, have no ratio."""
    dynamic = {
        name: values + static_response.self_weight[name]
        for name, values in static_response.histories.items()
    }
    amplification = dynamic_amplification(dynamic, static_response, static_response.self_weight)
    for name, value in amplification.items():
        if name in BY_MAGNITUDE:
            assert math.isnan(value), name
        else:
            np.testing.assert_allclose(value, 1.0, rtol=ROUND_OFF, err_msg=name)


def test_a_scaled_response_amplifies_by_its_scale(static_response):
    scale = 1.1
    dynamic = {
        name: scale * values + static_response.self_weight[name]
        for name, values in static_response.histories.items()
    }
    maxima = {name: abs(e.value) for name, e in static_response.extremes.items()}
    amplification = dynamic_amplification(dynamic, maxima, static_response.self_weight)
    np.testing.assert_allclose(amplification["vertical bending moment midspan"], scale)
    rows = compare_with_codes(amplification, 36.0)
    bending = [r for r in rows if r.quantity == "vertical bending moment midspan"]
    assert {r.code: r.covered for r in bending}["NBR 7187"] is True
    assert {r.code: r.covered for r in bending}["EN 1991-2 Phi2"] is False
    assert all(r.covered is None for r in rows if r.quantity == "Y reaction node 1")


def test_amplification_refuses_a_reference_with_the_self_weight(quasi_static):
    with pytest.raises(ParameterError, match="static_maxima must be the train's response alone"):
        dynamic_amplification(quasi_static.histories, quasi_static, quasi_static.self_weight)


# --------------------------------------------------------------------------------------------
# Arguments
# --------------------------------------------------------------------------------------------

VALID = {"impact_coefficient": 1.321, "lateral_fraction": 0.2, "gravity": PAPER_GRAVITY}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"impact_coefficient": 0.9}, r"impact_coefficient must be >= 1 \[-\], got 0.9"),
        ({"lateral_fraction": 1.5}, r"lateral_fraction must be in \[0, 1\) \[-\], got 1.5"),
        ({"gravity": -10.0}, r"gravity must be >= 0 \[m/s\^2\], got -10.0"),
        ({"position_step": 1.0}, r"position_step must be in \(0, 0.5\] \[m\], got 1.0"),
        (
            {"load_model": "wheel"},
            r"load_model must be one of 'condensed', 'wheels', got 'wheel' "
            r"\(did you mean 'wheels'\?\)",
        ),
        ({"scheme": "lumped"}, "scheme must be one of 'consistent', 'node', got 'lumped'"),
        ({"lateral_direction": 0}, "lateral_direction must be one of 1, -1, got 0"),
    ],
)
def test_quasi_static_analysis_rejects_bad_arguments(bridge, train, change, message):
    with pytest.raises(ParameterError, match=message):
        quasi_static_analysis(bridge, train, **{**VALID, **change})


def test_value_at_rejects_a_position_off_the_grid(quasi_static):
    with pytest.raises(ParameterError, match="first_car_position must lie within"):
        quasi_static.value_at("vertical bending moment midspan", 1e4)
    with pytest.raises(ParameterError, match="no quantity named 'moment'"):
        quasi_static.value_at("moment", 18.0)
