"""The chain hands each stage its pieces: below :func:`railbridge.analysis.run_scenario`'s own
stages no function receives the whole scenario.

Oracle: Python's profiler (:func:`sys.setprofile`) sees every call of a run of the paper's
n = 5 scenario, with its arguments; the test lists those handed a
:class:`~railbridge.scenario.Scenario`. Allowed: ``run_scenario`` and its stages in
:mod:`railbridge.analysis`, the scenario's own ``describe`` (its provenance) and the constructor
of the :class:`~railbridge.scenario_run.ScenarioRun` that keeps it.
"""

from __future__ import annotations

import sys

from railbridge.analysis import run_scenario
from railbridge.scenario import Scenario, load_scenario

ALLOWED = {
    ("railbridge.analysis", "run_scenario"),
    ("railbridge.analysis", "_checked_extent"),
    ("railbridge.analysis", "_rigid_deck_runs"),
    ("railbridge.analysis", "_provenance"),
    ("railbridge.analysis", "_assessed"),
    ("railbridge.scenario", "Scenario.describe"),
}
"""(module, function) of the calls that may receive the scenario."""


def _allowed(module: str, function: str) -> bool:
    # ScenarioRun's generated __init__ (its qualified name differs between Python versions)
    return (module, function) in ALLOWED or (
        module == "railbridge.scenario_run" and function.endswith("__init__")
    )


def test_no_stage_below_the_chain_receives_the_scenario():
    scenario = load_scenario("paper-n5")
    seen: set[tuple[str, str]] = set()

    def profile(frame, event, arg):
        if event != "call":
            return
        code = frame.f_code
        arguments = code.co_varnames[: code.co_argcount + code.co_kwonlyargcount]
        if any(isinstance(frame.f_locals.get(name), Scenario) for name in arguments):
            seen.add((frame.f_globals.get("__name__", "?"), code.co_qualname))

    sys.setprofile(profile)
    try:
        run = run_scenario(scenario)
    finally:
        sys.setprofile(None)
    assert run.scenario is scenario
    assert ("railbridge.analysis", "run_scenario") in seen  # the profiler saw the chain
    refused = sorted(call for call in seen if not _allowed(*call))
    assert not refused, refused
