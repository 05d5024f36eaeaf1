"""Work split between the process and a fork of it (:mod:`railbridge.output.forked`).

Oracles: the same jobs run in one process (the results and a results folder's files byte for
byte), and the child's own process id (the work was done elsewhere); the failures: a child's
exception raised in the parent with its kind and errno, a killed child reported, and the child
killed when the parent's part fails.
"""

from __future__ import annotations

import errno
import filecmp
import gc
import os
import signal
import threading
import time
from pathlib import Path

import pytest

from railbridge.analysis import run_scenario
from railbridge.output.forked import can_fork, in_two_processes
from railbridge.output.report import FORKED_FIGURES, write_results
from railbridge.scenario import load_scenario

QUICK = Path(__file__).parent / "data" / "study" / "scenarios" / "quick.toml"

forking = pytest.mark.skipif(not can_fork(), reason="forks on Linux only")


@forking
def test_the_jobs_there_run_in_another_process():
    here, there = in_two_processes(
        [os.getpid, lambda: 2 + 2], [os.getpid, lambda: "text"], fork=True
    )
    assert here == [os.getpid(), 4]
    assert there[0] != os.getpid() and there[1] == "text"


def test_without_fork_every_job_runs_here():
    here, there = in_two_processes([os.getpid], [os.getpid, lambda: 1], fork=False)
    assert here == [os.getpid()] and there == [os.getpid(), 1]


@forking
def test_a_childs_error_is_raised_in_the_parent_with_its_errno():
    def full():
        raise OSError(errno.ENOSPC, "No space left on device", "car_loads.png")

    with pytest.raises(OSError) as raised:
        in_two_processes([lambda: None], [full], fork=True)
    assert raised.value.errno == errno.ENOSPC and raised.value.filename == "car_loads.png"
    assert any("in the figure process" in note for note in raised.value.__notes__)


class _LockedError(Exception):
    """Does not pickle, under any pickling support (a lock among its arguments)."""

    def __init__(self, message):
        super().__init__(message, threading.Lock())

    def __str__(self):
        return self.args[0]


@forking
def test_an_exception_that_cannot_be_carried_over_arrives_as_its_text():
    def fail():
        raise _LockedError("car_loads.png: the axes are empty")

    with pytest.raises(RuntimeError, match="_LockedError: car_loads.png: the axes are empty"):
        in_two_processes([lambda: None], [fail], fork=True)


@forking
def test_a_child_killed_while_it_sends_its_results_is_reported(tmp_path):
    marker = tmp_path / "pid"

    def large():  # more than a pipe holds: the child waits on its write
        marker.write_text(str(os.getpid()))
        return bytes(10_000_000)

    def kill_it():
        deadline = time.monotonic() + 30
        while not marker.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(0.2)
        os.kill(int(marker.read_text()), signal.SIGKILL)

    with pytest.raises(RuntimeError, match="without its results .killed by SIGKILL"):
        in_two_processes([kill_it], [large], fork=True)


@forking
def test_a_callers_frozen_objects_stay_frozen():
    gc.freeze()
    try:
        frozen = gc.get_freeze_count()
        assert frozen > 0
        in_two_processes([lambda: None], [lambda: None], fork=True)
        assert gc.get_freeze_count() == frozen
    finally:
        gc.unfreeze()


@forking
def test_a_killed_child_is_reported():
    def killed():
        os.kill(os.getpid(), signal.SIGKILL)

    with pytest.raises(RuntimeError, match="without its results .killed by SIGKILL"):
        in_two_processes([lambda: None], [killed], fork=True)


@forking
def test_the_child_is_killed_when_the_parents_part_fails(tmp_path):
    marker = tmp_path / "pid"

    def slow():
        marker.write_text(str(os.getpid()))
        time.sleep(60)

    def fail():
        deadline = time.monotonic() + 30
        while not marker.exists() and time.monotonic() < deadline:
            time.sleep(0.01)
        raise ValueError("the parent's part failed")

    started = time.monotonic()
    with pytest.raises(ValueError, match="parent's part"):
        in_two_processes([fail], [slow], fork=True)
    assert time.monotonic() - started < 30
    child = int(marker.read_text())
    with pytest.raises(ProcessLookupError):  # killed and reaped: no such process
        os.kill(child, 0)


@forking
def test_a_forked_results_folder_is_the_same_byte_for_byte(tmp_path):
    run = run_scenario(load_scenario(QUICK), compare_load_models=False)
    serial = write_results(run, tmp_path / "serial")
    forked = write_results(run, tmp_path / "forked", fork=True)
    assert serial == forked
    assert set(FORKED_FIGURES) <= set(forked["figures"])
    names = sorted(p.name for p in (tmp_path / "serial").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "forked").iterdir())
    match, mismatch, errors = filecmp.cmpfiles(
        tmp_path / "serial", tmp_path / "forked", names, shallow=False
    )
    assert match == names and not mismatch and not errors


@forking
@pytest.mark.parametrize(
    ("module", "name"),
    [
        ("figures", "plot_vehicle_run"),  # the car's loads: drawn in the child
        ("report", "markdown_report"),  # the report: written in this process
    ],
)
def test_a_file_that_cannot_be_written_leaves_the_folder_as_it_was(
    tmp_path, monkeypatch, module, name
):
    from railbridge.output import figures, report

    run = run_scenario(load_scenario(QUICK), compare_load_models=False)
    output = tmp_path / "out"
    write_results(run, output)
    before = {p.name: p.read_bytes() for p in output.iterdir()}

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr({"figures": figures, "report": report}[module], name, full)
    with pytest.raises(OSError, match="No space left"):
        write_results(run, output, fork=True)
    assert {p.name: p.read_bytes() for p in output.iterdir()} == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
