"""Where a study's scenarios run: a pool of local processes, or a Dask distributed cluster.

Both take the same top-level function and its argument, and yield results as they finish; the
function is pure (its result depends only on its argument), so a table does not depend on where
its rows were computed. The local pool starts its processes with ``spawn`` (no fork of a process
that may hold threads). Dask is an optional extra (``pip install 'railbridge[distributed]'``),
imported only when a scheduler address is given.
"""

from __future__ import annotations

import atexit
import contextlib
import gc
import multiprocessing
import os
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor, as_completed
from typing import Any, Protocol

from ..errors import ParameterError

__all__ = ["DaskPool", "LocalPool", "Pool", "open_pool"]

START_METHOD = "spawn"
"""How the local pool starts its processes."""

WORKER_ENVIRONMENT = {"OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
"""One BLAS thread per worker process: the pool's processes already use every core, and two
processes with the default BLAS threads ran the paper's scenario at 2.9 s each against 1.5 s
alone (1.5 s each with one thread), measured on this 2-core machine."""


class Pool(Protocol):
    """What a study needs of an executor."""

    description: str

    def submit(self, function: Callable[[Any], Any], argument: Any, key: str) -> Any:
        """Start ``function(argument)``; ``key`` names the task (unique in the study)."""

    def completed(self, handles: Sequence[Any]) -> Iterator[tuple[Any, Any, BaseException | None]]:
        """Yield (handle, result, error) as tasks finish; error is None on success."""

    def cancel(self, handles: Sequence[Any]) -> None:
        """Cancel the tasks not started yet."""


PARENT_POLL = 0.5
"""How often a worker looks whether the process that started it is still there [s]."""


def watch_parent(parent: int) -> None:
    """In a pool worker: end the worker when its parent is gone (killed, say), instead of
    computing on for nobody. A daemon thread polls the parent's process id."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL)
        os._exit(EXIT_ORPHANED)

    threading.Thread(target=watch, name="railbridge-parent-watch", daemon=True).start()


EXIT_ORPHANED = 3
"""Exit status of a worker whose parent died."""


def start_worker(parent: int) -> None:
    """A local pool worker's initializer: :func:`watch_parent`, and the worker's objects frozen
    (:func:`gc.freeze`) when it exits, so that the interpreter's final collections do not trace
    them all (as the ``railbridge`` command's own exit, :func:`railbridge.cli.console`): the
    pool's shutdown waits for its workers to end, measured on a sweep of 12 paper scenarios
    on 2 processes 0.11-0.14 s, 0.02-0.03 s frozen. Objects left in reference cycles are not
    finalized at the exit; a worker's results have been sent back before it ends."""
    watch_parent(parent)
    atexit.register(gc.freeze)


def default_processes() -> int:
    """All cores: ``os.cpu_count()`` (1 if unknown)."""
    return os.cpu_count() or 1


class LocalPool:
    """A :class:`concurrent.futures.ProcessPoolExecutor` of ``processes`` processes."""

    def __init__(self, processes: int) -> None:
        self.processes = processes
        self.description = f"{processes} local process(es)"
        # spawned workers inherit the environment when they start (on submit): it must name one
        # BLAS thread before they import numpy, and is restored when the pool closes
        self._saved_environment = {name: os.environ.get(name) for name in WORKER_ENVIRONMENT}
        os.environ.update(WORKER_ENVIRONMENT)
        self._executor = ProcessPoolExecutor(
            max_workers=processes,
            mp_context=multiprocessing.get_context(START_METHOD),
            initializer=start_worker,
            initargs=(os.getpid(),),
        )

    def submit(self, function: Callable[[Any], Any], argument: Any, key: str) -> Future:
        return self._executor.submit(function, argument)

    def completed(
        self, handles: Sequence[Future]
    ) -> Iterator[tuple[Any, Any, BaseException | None]]:
        for future in as_completed(handles):
            error = future.exception()
            yield future, None if error else future.result(), error

    def cancel(self, handles: Sequence[Future]) -> None:
        for future in handles:
            future.cancel()

    def close(self, *, wait: bool) -> None:
        self._executor.shutdown(wait=wait, cancel_futures=True)
        for name, value in self._saved_environment.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value


class DaskPool:
    """A Dask ``distributed.Client`` connected to a scheduler (or given one)."""

    def __init__(self, scheduler: Any) -> None:
        try:
            import distributed
        except ImportError as error:  # pragma: no cover - depends on the installation
            raise ParameterError(
                "scheduler needs Dask: pip install 'railbridge[distributed]' "
                f"(the packages dask and distributed); {error}"
            ) from error
        self._distributed = distributed
        if isinstance(scheduler, distributed.Client):
            self.client = scheduler
            self._owned = False
        elif isinstance(scheduler, str) and scheduler:
            self.client = distributed.Client(scheduler)
            self._owned = True
        else:
            raise ParameterError(
                f"scheduler must be an address ('tcp://host:8786') or a distributed.Client, "
                f"got {scheduler!r}"
            )
        self.description = f"Dask scheduler {self.client.scheduler.address}"

    def submit(self, function: Callable[[Any], Any], argument: Any, key: str) -> Any:
        return self.client.submit(function, argument, key=f"railbridge-{key}", pure=False)

    def completed(self, handles: Sequence[Any]) -> Iterator[tuple[Any, Any, BaseException | None]]:
        for future in self._distributed.as_completed(handles):
            error = future.exception()
            yield future, None if error else future.result(), error

    def cancel(self, handles: Sequence[Any]) -> None:
        if handles:
            self.client.cancel(list(handles))

    def close(self, *, wait: bool) -> None:
        if self._owned:
            self.client.close()


@contextlib.contextmanager
def open_pool(processes: int | None = None, scheduler: Any = None) -> Iterator[Any]:
    """The local pool (``processes``, all cores by default) or, with ``scheduler``, Dask.

    Parameters
    ----------
    processes : int, optional
        Local processes [-], >= 1; ``os.cpu_count()`` when None. Ignored with a scheduler.
    scheduler : str or distributed.Client, optional
        A Dask scheduler address or client.

    On an exception (a ``KeyboardInterrupt`` too) the pool is closed without waiting for the
    running tasks; the tasks not started are cancelled.
    """
    if scheduler is not None:
        pool: LocalPool | DaskPool = DaskPool(scheduler)
    else:
        count = default_processes() if processes is None else processes
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise ParameterError(f"processes must be an integer >= 1 [-], got {processes!r}")
        pool = LocalPool(count)
    finished = False
    try:
        yield pool
        finished = True
    finally:
        pool.close(wait=finished)
