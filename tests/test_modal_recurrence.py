"""The modal bridge's Newmark recurrence against closed forms and against Exudyn.

Oracles:

- Newmark's average acceleration is the trapezoidal rule: on q'' + c q' + k q = 0 each
  continuous eigenvalue lambda maps to z = (1 + lambda h / 2) / (1 - lambda h / 2) (Hughes, The
  Finite Element Method, 1987, section 9.1; for c = 0 the known period elongation
  theta = 2 atan(omega h / 2)): the recurrence's poles must be these;
- an explicit loop over the steps with Newmark's predictor-corrector update, written here;
- Exudyn's Newmark on the same modal system (railbridge's other integrator), on the paper's
  n = 5 passage.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from railbridge.bridge.modal_passage import exudyn_newmark, newmark_filter, newmark_recurrence

STEP = 1.5e-3
OMEGA = 2 * np.pi * np.array([3.3, 18.0, 120.0, 690.0])
DAMPING = 1.0364 + 4.870e-4 * OMEGA**2  # the paper's Rayleigh damping, c = alpha + beta omega^2
ROUND_OFF = 1e-9


def _newmark_loop(loads, omega, damping, h):
    """Newmark (beta 1/4, gamma 1/2) step by step, from the static state of the first loads."""
    k, c = omega**2, damping
    q = np.empty_like(loads)
    v = np.zeros_like(loads)
    a = np.zeros_like(loads)
    q[0] = loads[0] / k
    for n in range(loads.shape[0] - 1):
        q_star = q[n] + h * v[n] + h**2 / 4 * a[n]
        v_star = v[n] + h / 2 * a[n]
        a[n + 1] = (loads[n + 1] - c * v_star - k * q_star) / (1 + c * h / 2 + k * h**2 / 4)
        q[n + 1] = q_star + h**2 / 4 * a[n + 1]
        v[n + 1] = v_star + h / 2 * a[n + 1]
    return q, v, a


@pytest.mark.parametrize("damped", [False, True])
def test_the_poles_are_the_trapezoidal_rules(damped):
    damping = DAMPING if damped else 0.0 * OMEGA
    _, _, denominator = newmark_filter(OMEGA, damping, STEP)
    zeta = damping / (2 * OMEGA)
    lam = -zeta * OMEGA + 1j * OMEGA * np.sqrt(1 - zeta.astype(complex) ** 2)
    expected = (1 + lam * STEP / 2) / (1 - lam * STEP / 2)
    for mode in range(OMEGA.size):
        roots = np.roots(denominator[mode])
        assert np.min(np.abs(roots - expected[mode])) < 1e-12
        assert np.min(np.abs(roots - np.conj(expected[mode]))) < 1e-12
    if not damped:
        angle = np.abs(np.angle(expected))
        np.testing.assert_allclose(angle, 2 * np.arctan(OMEGA * STEP / 2), rtol=1e-12)


def test_the_recurrence_equals_newmarks_loop():
    rng = np.random.default_rng(7)
    loads = np.cumsum(rng.normal(size=(2000, OMEGA.size)), axis=0) * OMEGA**2 * 1e-3
    expected = _newmark_loop(loads, OMEGA, DAMPING, STEP)
    for ours, theirs in zip(newmark_recurrence(loads, OMEGA, DAMPING, STEP), expected, strict=True):
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=ROUND_OFF * np.abs(theirs).max())


def test_the_recurrence_equals_exudyn_on_the_paper_passage():
    from railbridge.analysis import run_scenario
    from railbridge.bridge.modal_passage import modal_basis
    from railbridge.loads.moving_loads import ElementLoads
    from railbridge.scenario import load_scenario

    scenario = load_scenario("paper-n5")
    scenario = dataclasses.replace(
        scenario, passage=dataclasses.replace(scenario.passage, bridge_model="modal")
    )
    run = run_scenario(scenario, envelopes=False)
    response = run.passage.response
    basis = modal_basis(run.beam, scenario.passage.cutoff_frequency)
    loads = ElementLoads.of(run.beam, run.passage.moving_loads, "consistent").products(
        basis.modes.shapes.T
    )
    alpha, beta = response.damping
    damping = alpha + beta * basis.omega**2
    exudyn = exudyn_newmark(loads, basis.omega, damping, response.time_step)
    ours = newmark_recurrence(loads, basis.omega, damping, response.time_step)
    # q and q' to round-off; q'' here from the equation of motion, Exudyn's from Newmark's
    # relations on its q (their round-off grows as 4 / h^2)
    for index, tolerance in ((0, ROUND_OFF), (1, ROUND_OFF), (2, 1e-5)):
        scale = np.abs(exudyn[index]).max()
        np.testing.assert_allclose(ours[index], exudyn[index], rtol=0, atol=tolerance * scale)
