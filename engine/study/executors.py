"""Where the variants run: every option is a ``concurrent.futures.Executor``, so the study has one code path.

* :class:`InProcess`: runs each call at ``submit`` in the caller's thread (debugging, tests, one core);
* :func:`local_pool`: a process pool, one worker per core (the default); workers start by
  ``forkserver`` on Linux and ``spawn`` elsewhere, so a GUI's threads are never forked;
* :func:`dask_executor`: a Dask distributed ``Client(address).get_executor()``, the optional extra
  ``seasheet[cluster]`` (dask + distributed); only the scheduler's address is needed.

:func:`executor_for` gives one of them as a context manager that shuts down what it started.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
from concurrent.futures import Executor, Future, ProcessPoolExecutor

from ..errors import InputError


class InProcess(Executor):
    """An Executor that runs each call at submit, in the calling thread (its Future is already done)."""

    _max_workers = 1

    def submit(self, fn, /, *args, **kwargs):
        f = Future()
        try:
            f.set_result(fn(*args, **kwargs))
        except BaseException as exc:  # noqa: BLE001 - delivered through the Future as a pool would
            f.set_exception(exc)
        return f


def cpu_count() -> int:
    """Cores this process may use (the affinity mask where there is one)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def single_threaded() -> None:
    """A pool worker's start: its compiled kernels run on one thread (engine.native.one_thread), since
    the pool's processes are the parallelism; two workers of two threads each on two cores would only
    contend (benchmarks/study.md)."""
    from ..native import one_thread

    one_thread()


def local_pool(workers: int | None = None, *, threads_per_worker: int | None = 1) -> ProcessPoolExecutor:
    """A process pool of ``workers`` processes (None: one per core), each running its kernels on
    ``threads_per_worker`` threads (None: the kernels' default, every core)."""
    n = cpu_count() if workers is None else workers
    if not (isinstance(n, int) and not isinstance(n, bool) and 1 <= n <= 1024):
        raise InputError.single("workers", workers, "a whole number of worker processes from 1 to 1024")
    if threads_per_worker not in (None, 1):
        raise InputError.single("threads_per_worker", threads_per_worker, "1 or None (the kernels' default)")
    method = "forkserver" if sys.platform.startswith("linux") else "spawn"
    return ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context(method),
                               initializer=single_threaded if threads_per_worker == 1 else None)


def dask_client(address: str):
    """A ``distributed.Client`` connected to the scheduler at ``address`` (needs ``seasheet[cluster]``)."""
    try:
        from distributed import Client
    except ImportError:
        raise InputError.single("scheduler", address, "a Dask scheduler needs the optional extra: "
                                "pip install 'seasheet[cluster]' (dask and distributed)") from None
    try:
        return Client(address, timeout="20s")
    except (OSError, TimeoutError) as exc:
        raise InputError.single("scheduler", address, f"the address of a running Dask scheduler ({exc})") from None


def dask_executor(client):
    """The Executor of a ``distributed.Client`` (``client.get_executor()``): the same code path as a pool."""
    return client.get_executor()


@contextlib.contextmanager
def executor_for(kind: str = "pool", *, workers: int | None = None, scheduler: str | None = None):
    """An executor of ``kind`` ('inprocess', 'pool' or 'dask' at ``scheduler``) that is shut down after use."""
    if kind == "inprocess":
        yield InProcess()
    elif kind == "pool":
        pool = local_pool(workers)
        try:
            yield pool
        finally:
            pool.shutdown(wait=True, cancel_futures=True)
    elif kind == "dask":
        if not scheduler:
            raise InputError.single("scheduler", scheduler, "the address of a Dask scheduler (tcp://host:8786)")
        client = dask_client(scheduler)
        try:
            yield dask_executor(client)
        finally:
            client.close()
    else:
        raise InputError.single("executor", kind, "'inprocess', 'pool' or 'dask'")


def capacity(executor) -> int:
    """How many calls the executor runs at once (a pool's workers, a Dask cluster's threads; else 4)."""
    n = getattr(executor, "_max_workers", None)
    if isinstance(n, int) and n > 0:
        return n
    client = getattr(executor, "_client", None)
    if client is not None:
        try:
            return max(1, sum(client.nthreads().values()))
        except Exception:  # noqa: BLE001 - a cluster that does not answer: a modest default
            return 4
    return 4
