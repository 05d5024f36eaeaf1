"""Work of the results folder split between this process and a fork of it.

The ``railbridge`` command draws half of a run's figures in a child process forked from its own,
while it draws the other half and writes the data files: on two cores the figures take about half
the time. The figure module is imported before the fork, so the child need not import it.

Only where that is safe and asked for. On Linux a fork of a process with other threads (the BLAS
library's pool) is safe: OpenBLAS shuts its threads down around a fork; macOS's system libraries
are not fork-safe. Only for the command's own process (:func:`railbridge.cli.console`), never by
default in a library call, whose process may hold threads of its own (a notebook's, a server's).

The child inherits the parent's memory copy-on-write. The collector's objects are frozen across
the fork (:func:`gc.freeze`, unless the caller froze its own) so that the child's collections do
not touch, and so copy, the parent's pages. The child sends its results, or its exception with
its traceback as a note, back through a pipe. It ends with :func:`os._exit` whatever happens: its
own output flushed, no exit handlers of the parent, none of the parent's code after the fork. An
exception in the parent kills the child before it propagates, so that nothing writes into a
folder that is being removed.
"""

from __future__ import annotations

import contextlib
import gc
import os
import pickle
import signal
import sys
import traceback
import warnings
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["can_fork", "in_two_processes"]


def can_fork() -> bool:
    """Whether :func:`in_two_processes` may fork here (Linux, ``os.fork`` available)."""
    return sys.platform.startswith("linux") and hasattr(os, "fork")


def in_two_processes(
    here: Sequence[Callable[[], Any]],
    there: Sequence[Callable[[], Any]],
    *,
    fork: bool,
) -> tuple[list[Any], list[Any]]:
    """Run the jobs ``here`` in this process and the jobs ``there`` in a forked child meanwhile
    (with ``fork`` and where :func:`can_fork`); else all of them here, ``there`` after ``here``.

    Returns
    -------
    (list, list)
        The results of ``here`` and of ``there``, each in order; ``there``'s must pickle.

    Raises
    ------
    Exception
        The first job's exception: here's as raised, there's as the child raised it (an
        ``OSError`` keeps its errno and file name; the child's traceback in a note). A
        ``RuntimeError`` names it when it cannot be carried over (an exception that does not
        pickle and unpickle), or when the child ended without its whole answer (killed).
    """
    if not (fork and there and can_fork()):
        return [job() for job in here], [job() for job in there]
    sys.stdout.flush()
    sys.stderr.flush()
    reading, writing = os.pipe()
    child = _fork(reading, writing)
    if child is None:  # no fork possible (a process limit): all here
        return [job() for job in here], [job() for job in there]
    if child == 0:  # pragma: no cover - runs in the child, which ends here whatever happens
        try:
            os.close(reading)
            _child(there, writing)
        finally:
            os._exit(1)
    os.close(writing)
    done_here, message, status = _here_then_wait(here, child, reading)
    return done_here, _childs_results(message, status)


def _fork(reading: int, writing: int) -> int | None:
    """Fork, the collector's objects frozen across it: the child's process id in the parent, 0 in
    the child, None (the pipe's ends ``reading`` and ``writing`` closed) if no fork is possible."""
    # the child's collections leave the parent's objects (and pages) alone; a caller's own
    # freeze is kept as it is
    freezing = gc.get_freeze_count() == 0
    if freezing:
        gc.freeze()
    try:
        with warnings.catch_warnings():
            # Python 3.12+ warns of any fork of a process with other threads; the command's
            # are the BLAS library's pool, which shuts down around a fork, and the child only
            # draws and writes its files before os._exit
            warnings.simplefilter("ignore", DeprecationWarning)
            child = os.fork()
    except OSError:
        if freezing:
            gc.unfreeze()
        os.close(reading)
        os.close(writing)
        return None
    if child != 0 and freezing:
        gc.unfreeze()
    return child


def _here_then_wait(
    here: Sequence[Callable[[], Any]], child: int, reading: int
) -> tuple[list[Any], bytes, int]:
    """Run the jobs ``here`` while the child works, then read its whole message from the pipe's
    end ``reading`` (closed after) and wait for it to end; return the results here, the message
    and the child's wait status. On any exception the child is killed first."""
    try:
        done_here = [job() for job in here]
        message = _read_all(reading)
        _, status = os.waitpid(child, 0)
    except BaseException:
        with contextlib.suppress(ProcessLookupError, ChildProcessError):
            os.kill(child, signal.SIGKILL)
            os.waitpid(child, 0)
        raise
    finally:
        os.close(reading)
    return done_here, message, status


def _childs_results(message: bytes, status: int) -> list[Any]:
    """The child's results from its ``message``, or its exception raised here.

    Raises
    ------
    Exception
        The child's exception, as it sent it.
    RuntimeError
        If the message is empty or cut short (the child was killed; its wait ``status`` named).
    """
    try:
        kind, value = pickle.loads(message)
    except Exception as error:  # nothing, or a message cut short: the child was killed
        raise RuntimeError(
            f"the figure process ended without its results ({_ending(status)})"
        ) from error
    if kind == "error":
        raise value
    return value


def _ending(status: int) -> str:
    """How a child ended, from its wait status."""
    code = os.waitstatus_to_exitcode(status)
    if code < 0:
        return f"killed by {signal.Signals(-code).name}"
    return f"exit status {code}"


def _child(jobs: Sequence[Callable[[], Any]], writing: int) -> None:  # pragma: no cover
    status = 0
    try:
        message = pickle.dumps(("done", [job() for job in jobs]))
    except BaseException as error:  # noqa: BLE001 - every failure goes back to the parent
        status = 1
        message = _error_message(error)
    try:
        view = memoryview(message)
        while view:
            view = view[os.write(writing, view) :]
    except OSError:
        status = 1
    finally:
        for stream in (sys.stdout, sys.stderr):  # what the jobs printed, once
            with contextlib.suppress(Exception):
                stream.flush()
        os._exit(status)


def _error_message(error: BaseException) -> bytes:
    """The child's exception for the parent, with the child's traceback as a note: itself when it
    pickles and unpickles, else a ``RuntimeError`` naming it."""
    trace = "".join(traceback.format_exception(error))
    with contextlib.suppress(Exception):
        error.add_note(f"in the figure process:\n{trace}")
    try:
        message = pickle.dumps(("error", error))
        pickle.loads(message)
        return message
    except BaseException:  # noqa: BLE001 - any failure to carry it over: its text
        text = RuntimeError(f"{type(error).__name__}: {error}\nin the figure process:\n{trace}")
        return pickle.dumps(("error", text))


def _read_all(descriptor: int) -> bytes:
    parts = []
    while chunk := os.read(descriptor, 1 << 16):
        parts.append(chunk)
    return b"".join(parts)
