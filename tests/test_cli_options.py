"""The command line says what it does by default, and a cluster that does not answer is told fast.

Oracles: the parser itself (every option's default and choices, as argparse holds them, must be
in the text ``--help`` prints for that option); a local port where nothing listens (a socket
bound and closed: no scheduler can answer there), against the wall clock.
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import time

import pytest

from railbridge import cli
from railbridge.errors import ParameterError
from railbridge.study import executors

FLAGS = (
    argparse._StoreTrueAction,
    argparse._StoreFalseAction,
    argparse._HelpAction,
    argparse._VersionAction,
)
"""Options without a value (their default is their absence)."""

STUDY_COMMANDS = ("sweep", "worst", "monte-carlo", "resonance-map")
"""The subcommands that take ``--scheduler``."""


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    raise AssertionError("the parser has no subcommands")


def _option_help(parser: argparse.ArgumentParser, action: argparse.Action) -> str:
    """What ``--help`` prints for one option, its invocation and its help text, on one line (a
    wide formatter: no word broken at a hyphen)."""
    formatter = parser.formatter_class(prog=parser.prog, width=10_000)
    formatter.add_argument(action)
    return " ".join(formatter.format_help().split())


def _options():
    parser = cli._parser()
    for name, subparser in _subparsers(parser).items():
        for action in subparser._actions:
            if action.option_strings and not isinstance(action, FLAGS):
                yield name, subparser, action


def test_every_option_of_every_subcommand_states_its_default_and_its_choices():
    checked = 0
    for command, subparser, action in _options():
        text = _option_help(subparser, action)
        where = f"railbridge {command} {action.option_strings[0]}"
        if action.required:
            assert "required" in text, where
        else:
            assert "(default:" in text, f"{where}: no default in {text!r}"
        if action.default is not None and action.default is not argparse.SUPPRESS:
            assert str(action.default) in text, f"{where}: default {action.default!r} not said"
        for value in action.choices or ():
            assert str(value) in text, f"{where}: choice {value!r} not said"
        checked += 1
    assert checked >= 30  # the modes, run, study and check options


def test_check_names_its_bridge_types_tracks_and_damping_in_help(capsys):
    with pytest.raises(SystemExit):
        cli.main(["check", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "(default: 'prestressed concrete')" in text
    for kind in ("steel", "composite", "filler beam", "reinforced concrete"):
        assert f"'{kind}'" in text
    assert "--track {ballasted,direct}" in text and "(default: ballasted)" in text
    assert "--damping {table,file,RATIO}" in text and "(default: table)" in text
    assert "--processes N" in text and "(default: all cores" in text


def test_check_and_sweep_share_the_default_of_processes():
    parser = cli._parser()
    commands = _subparsers(parser)
    for name in ("check", *STUDY_COMMANDS):
        option = next(a for a in commands[name]._actions if "--processes" in a.option_strings)
        assert option.default is None  # resolved by one function for both
    assert executors.local_processes(None) == executors.default_processes()
    with pytest.raises(ParameterError, match=r"processes must be an integer >= 1"):
        executors.local_processes(0)


def test_the_help_states_the_scheduler_timeout_of_the_code():
    assert cli.SCHEDULER_TIMEOUT_HELP == f"{executors.SCHEDULER_TIMEOUT:g} s"


def test_a_bad_damping_option_is_refused_by_the_parser(capsys):
    assert cli._damping_option("table") == "table"
    assert cli._damping_option("file") == "file"
    assert cli._damping_option("0.02") == 0.02
    with pytest.raises(SystemExit) as exit_status:
        cli.main(["check", "box-girder-36m", "--line-speed-kmh", "200", "--damping", "tabel"])
    assert exit_status.value.code == 2
    assert "must be 'table', 'file' or a damping ratio" in capsys.readouterr().err


def _free_port() -> int:
    """A local port where nothing listens (bound, then closed)."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


QUICK_TIMEOUT = 0.5
"""The scheduler timeout of the in-process tests [s] (the command's own, 5 s, is measured once in
a subprocess below)."""


@pytest.mark.parametrize("command", STUDY_COMMANDS)
def test_a_scheduler_that_does_not_answer_is_a_clear_error(command, tmp_path, capsys, monkeypatch):
    pytest.importorskip("distributed")
    monkeypatch.setattr(executors, "SCHEDULER_TIMEOUT", QUICK_TIMEOUT)
    address = f"tcp://127.0.0.1:{_free_port()}"
    study = {
        "sweep": "paper-n-sweep",
        "worst": "paper-worst",
        "monte-carlo": "paper-fra6-monte-carlo",
        "resonance-map": "paper-speed-sweep",
    }[command]
    output = tmp_path / "out"
    start = time.perf_counter()
    status = cli.main([command, study, "--scheduler", address, "--output", str(output)])
    elapsed = time.perf_counter() - start
    err = capsys.readouterr().err
    assert status == cli.EXIT_BAD_INPUT
    assert f"scheduler '{address}': no Dask scheduler answered within 0.5 s" in err
    assert "dask scheduler" in err and "8786" in err and "cannot write" not in err
    assert elapsed < 10 * QUICK_TIMEOUT + 5.0, elapsed
    assert not output.exists() or not any(output.rglob("*.csv"))


def test_the_command_answers_within_its_timeout(tmp_path):
    pytest.importorskip("distributed")
    address = f"tcp://127.0.0.1:{_free_port()}"
    output = str(tmp_path / "out")
    start = time.perf_counter()
    result = subprocess.run(
        [sys.executable, "-m", "railbridge.cli", "sweep", "paper-n-sweep"]
        + ["--scheduler", address, "--output", output],
        capture_output=True,
        text=True,
        timeout=120,
    )
    elapsed = time.perf_counter() - start
    assert result.returncode == cli.EXIT_BAD_INPUT
    assert f"no Dask scheduler answered within {executors.SCHEDULER_TIMEOUT:g} s" in result.stderr
    # the timeout, the interpreter's start and the imports: well under Dask's own 30 s
    assert executors.SCHEDULER_TIMEOUT <= elapsed < executors.SCHEDULER_TIMEOUT + 10.0, elapsed
