"""The static checks under Load Model 71 (:mod:`railbridge.codes.lm71`) against closed forms.

Oracles, independent of the production path (in :mod:`railbridge.verification.oracles.lm71`):
the simply supported Euler-Bernoulli beam's mid-span deflection influence line a (3 L^2 - 4 a^2)
/ (48 E I) and the torsion of a bar held against twist at both ends (a torque T at a turns x by
T x (L - a) / (G J L) before it, T a (L - x) / (G J L) after it); LM71's worst arrangement found
by brute force (the group of four forces at 1 cm steps, the distributed load integrated by quad
where it adds); Phi_3 from EN 1991-2 eq. (6.5) written out.
"""

from __future__ import annotations

import pytest

from railbridge.bridge import load_bridge
from railbridge.codes.lm71 import lm71_check, twist_limit
from railbridge.errors import ParameterError


def test_the_deflection_and_twist_under_lm71_against_the_closed_forms():
    # the manual's checks: the mid-span deflection (measured 1.2e-4), the twist over 3 m
    # (4.5e-4), the worst arrangement on a line of both signs (1.0e-3), against the closed-form
    # influence lines and LM71 placed by brute force (verification.oracles.lm71.lm71_brute_force)
    from railbridge.verification.lm71 import lm71_checks
    from railbridge.verification.oracles.lm71 import phi3_written_out

    checks, _ = lm71_checks()
    assert len(checks) == 4
    for check in checks:
        assert check.passed, (check.name, check.error, check.tolerance)
    bridge = load_bridge("box-girder-36m")
    result = lm71_check(bridge, 300 / 3.6)
    assert result.phis[0] == pytest.approx(phi3_written_out(36.0), rel=1e-12)
    assert result.deflection_limits == (36.0 / 600,)
    assert result.twist_limit == 1.5e-3
    assert result.summary()["deflection"]["passes"] is True


def test_the_twist_limits_and_bad_inputs():
    assert twist_limit(100 / 3.6) == 4.5e-3
    assert twist_limit(120 / 3.6) == 4.5e-3
    assert twist_limit(200 / 3.6) == 3.0e-3
    assert twist_limit(201 / 3.6) == 1.5e-3
    bridge = load_bridge("box-girder-36m")
    with pytest.raises(ParameterError, match="alpha"):
        lm71_check(bridge, 80.0, alpha=2.0)
    with pytest.raises(ParameterError, match="maintenance"):
        lm71_check(bridge, 80.0, maintenance="poor")


def test_a_chain_and_its_single_span_have_the_same_static_checks():
    # each deck of the chain is the single span: the same deflection and Phi (each span its own
    # determinant length); the chain's from its imported modes' static sum (measured 1e-5 on the
    # deflection, 1 % on the twist: the rotation's sum converges as 1 / n^2)
    single = lm71_check(load_bridge("box-girder-18m"), 250 / 3.6)
    chain = lm71_check(load_bridge("chain-2x18m"), 250 / 3.6)
    assert chain.phis == (single.phis[0],) * 2
    for deflection in chain.deflections:
        assert deflection == pytest.approx(single.deflections[0], rel=1e-3)
    assert chain.twist == pytest.approx(single.twist, rel=0.02)
    assert chain.lateral_frequency == pytest.approx(single.lateral_frequency, rel=1e-6)
