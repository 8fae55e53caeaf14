"""The study's one driver loop: variants to an executor, results back, each saved as it comes.

:func:`iter_study` is a generator (STYLE.md habit 7) yielding ``engine.Progress(done, total, stage)``
and returning the :class:`~engine.study.result.StudyResult`; :func:`run_study` drives it with a
``progress(done, total, stage)`` callback whose False cancels (``engine.Cancelled``), as ``solve_strip``.
At most a few calls per worker are in flight, so a cancel stops quickly and nothing waits in a queue
that a kill would lose. Closing the generator cancels what is queued; what is saved stays for a resume.
"""

from __future__ import annotations

import time
from concurrent.futures import FIRST_COMPLETED, CancelledError, ProcessPoolExecutor, wait

from ..errors import Cancelled, InputError
from ..model import Progress
from . import run_one
from .executors import InProcess, capacity, executor_for
from .run_one import FAILED, VariantResult
from .spec import StudySpec
from .store import Store
from .variants import make_variants

TICK_S = 0.25
"""Longest time between two yields while variants run (how quickly a cancel is seen)."""


def _executor_failure(index: int, exc: BaseException) -> VariantResult:
    """A failure of the executor, not the variant: recorded but not saved, so a resume retries it."""
    return VariantResult(index, FAILED, f"executor: {type(exc).__name__}: {exc}", worker="executor")


def iter_study(spec, executor=None, *, out=None, in_flight: int | None = None):
    """Run a study, yielding progress; returns its :class:`StudyResult` (``StopIteration.value``).

    Parameters
    ----------
    spec : engine.StudySpec or dict
        The study (a dict is its JSON form).
    executor : concurrent.futures.Executor, optional
        Where the variants run: ``executors.InProcess()``, a process pool, a Dask ``Client.get_executor()``;
        None: a local process pool with one worker per core, shut down at the end.
    out : path, optional
        The folder of the partial results (engine/study/store.py): saved variants are not computed again.
    in_flight : int, optional
        Calls submitted at once (default twice the executor's workers).
    """
    from .result import StudyResult

    if isinstance(spec, dict):
        spec = StudySpec.from_dict(spec)
    if not isinstance(spec, StudySpec):
        raise InputError.single("spec", type(spec).__name__, "an engine.StudySpec or its JSON form")
    variants = make_variants(spec)
    store = Store(out, spec) if out is not None else None
    results = store.open() if store is not None else {}
    resumed = len(results)
    total = len(variants)
    yield Progress(resumed, total, f"resumed {resumed} saved variant(s)" if resumed else "starting")
    todo = [v for v in variants if v.index not in results]
    t0 = time.perf_counter()
    with (executor_for("pool") if executor is None else _borrowed(executor)) as ex:
        limit = in_flight or 2 * capacity(ex)
        pending = {}
        queue = list(reversed(todo))
        # a pool set its workers' kernel threads at their start; any other executor's worker threads (Dask's)
        # set theirs in the call (the kernels' thread count is per thread): run_one.run_variant_one_thread
        own = isinstance(ex, (InProcess, ProcessPoolExecutor))
        try:
            while queue or pending:
                while queue and len(pending) < limit:
                    v = queue.pop()
                    try:  # looked up at call time: the module's function (tests count calls through it)
                        fn = run_one.run_variant if own else run_one.run_variant_one_thread
                        pending[ex.submit(fn, spec, v)] = v.index
                    except Exception as exc:  # noqa: BLE001 - a broken pool refuses work: each variant says so
                        results[v.index] = _executor_failure(v.index, exc)
                        yield Progress(len(results), total, f"variant {v.index} failed")
                        continue
                    if isinstance(ex, InProcess):
                        break  # it ran at submit: report it before starting the next
                finished, _ = wait(list(pending), timeout=TICK_S, return_when=FIRST_COMPLETED)
                for fut in finished:
                    index = pending.pop(fut)
                    try:
                        r = fut.result()
                    except (CancelledError, Exception) as exc:  # noqa: BLE001 - a dead worker fails one variant
                        results[index] = _executor_failure(index, exc)
                    else:
                        results[index] = r
                        if store is not None:
                            store.save(r)
                    r = results[index]
                    stage = f"variant {index} " + ("ok" if r.status != FAILED else "failed")
                    yield Progress(len(results), total, stage)
                if not finished:
                    yield Progress(len(results), total, "running")
        finally:
            for fut in pending:
                fut.cancel()
    notes = list(store.skipped) if store is not None else []
    elapsed = time.perf_counter() - t0
    yield Progress(total, total, "done")
    return StudyResult(spec, variants, results, resumed=resumed, computed=total - resumed, seconds=elapsed, notes=notes)


class _borrowed:
    """The caller's executor as a context manager that leaves it running."""

    def __init__(self, ex):
        self.ex = ex

    def __enter__(self):
        return self.ex

    def __exit__(self, *exc):
        return False


def run_study(spec, executor=None, *, out=None, progress=None, in_flight: int | None = None):
    """Run a study to the end: :func:`iter_study` with an optional ``progress(done, total, stage)`` callback.

    Parameters
    ----------
    spec : engine.StudySpec or dict
        The study (a dict is its JSON form, docs/study.md).
    executor : concurrent.futures.Executor, optional
        Where the variants run (``engine.study.InProcess()``, a process pool, a Dask
        ``Client.get_executor()``); None: a local process pool, one worker per core.
    out : path, optional
        The folder of the partial results: saved variants are read back, not computed again.
    progress : callable, optional
        ``progress(done, total, stage)`` after each variant (and at least every 0.25 s); False cancels.
    in_flight : int, optional
        Calls submitted at once (default twice the executor's workers).

    Returns
    -------
    engine.study.result.StudyResult
        One labelled result over the ``variant`` dimension (``to_xarray``, ``to_netcdf``, ``to_csv``).

    Raises
    ------
    engine.Cancelled
        When ``progress`` returns False; the variants saved under ``out`` stay for a resume.
    engine.InputError
        When the spec does not validate (each field named) or ``out`` holds another study.

    Examples
    --------
    >>> from seasheet import engine
    >>> from seasheet.engine.study import InProcess
    >>> spec = engine.StudySpec(variants={"parameters": {"Cb": [0.55, 0.65]}},
    ...                         base={"particulars": {"L": 100, "B": 15, "d": 6, "Cb": 0.6, "Cw": 0.75}},
    ...                         conditions={"froude": 0.1, "wavelength_ratios": [0.8, 1.0, 1.2]},
    ...                         methods=["formulas"])
    >>> engine.run_study(spec, InProcess()).to_xarray().sizes["variant"]
    2
    """
    gen = iter_study(spec, executor, out=out, in_flight=in_flight)
    try:
        while True:
            p = next(gen)
            if progress is not None and progress(p.done, p.total, p.stage) is False:
                gen.close()
                raise Cancelled("study cancelled")
    except StopIteration as stop:
        return stop.value
