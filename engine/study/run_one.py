"""One variant, start to end: its hull, the formulas and the strip run, and the outputs kept.

:func:`run_variant` is what every executor runs (in-process, a process pool, a Dask worker): a plain
function of picklable arguments returning a picklable :class:`VariantResult`. It never raises for a
variant that cannot be made or solved: the reason is recorded and the study goes on (STYLE.md habit 6).
Warnings (the formulas' RangeWarning) become the variant's notes.
"""

from __future__ import annotations

import os
import socket
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

OK, FAILED = "ok", "failed"


@dataclass(frozen=True)
class VariantResult:
    """What one variant gave: ``values`` {variable: array} (outputs.all_variables' shapes), or a reason.

    ``particulars`` the variant hull's figures (variants.variant_particulars); ``status`` 'ok' or
    'failed'; ``reason`` why it failed (or which side failed, for a variant still 'ok' on the other);
    ``notes`` the runs' warnings and notes; ``seconds`` the compute time; ``worker`` host:pid.
    """

    index: int
    status: str
    reason: str = ""
    values: dict = field(default_factory=dict)
    particulars: dict = field(default_factory=dict)
    notes: tuple = ()
    seconds: float = 0.0
    worker: str = ""

    def to_dict(self) -> dict:
        """JSON-ready (floats exact: JSON numbers are written with Python's shortest round-trip repr)."""
        return {"index": self.index, "status": self.status, "reason": self.reason,
                "values": {k: np.asarray(v, float).tolist() for k, v in self.values.items()},
                "particulars": self.particulars, "notes": list(self.notes), "seconds": self.seconds,
                "worker": self.worker}

    @classmethod
    def from_dict(cls, d: dict) -> VariantResult:
        return cls(int(d["index"]), str(d["status"]), str(d.get("reason", "")),
                   {k: np.asarray(v, float) for k, v in d.get("values", {}).items()},
                   {k: float(v) for k, v in d.get("particulars", {}).items()}, tuple(d.get("notes", ())),
                   float(d.get("seconds", 0.0)), str(d.get("worker", "")))


def _reason(exc: BaseException) -> str:
    from ..errors import InputError

    if isinstance(exc, InputError):
        return "; ".join(str(p) for p in exc.problems)
    return f"{type(exc).__name__}: {exc}"


def run_variant(spec, variant) -> VariantResult:
    """Run one variant of ``spec`` (an engine.StudySpec) and keep its outputs; never raises for the variant."""
    from ..formulas import solve_formulas
    from ..pipeline import solve_strip
    from .outputs import Context, all_variables
    from .variants import build_hull, variant_particulars

    t0 = time.perf_counter()
    worker = f"{socket.gethostname()}:{os.getpid()}"
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            hull = build_hull(spec, variant)
            figures = variant_particulars(hull)
        except Exception as exc:  # noqa: BLE001 - an impossible variant is recorded, not raised
            return VariantResult(variant.index, FAILED, _reason(exc), seconds=time.perf_counter() - t0, worker=worker)
        conditions = spec.run_conditions
        runs, failed = {}, []
        for side, fn in (("formulas", lambda: solve_formulas(hull.particulars, conditions, rho=hull.rho)),
                         ("strip", lambda: solve_strip(hull, conditions, spec.strip_options))):
            if side in spec.methods:
                try:
                    runs[side] = fn()
                except Exception as exc:  # noqa: BLE001 - one side failing leaves the other
                    failed.append(f"{side}: {_reason(exc)}")
        notes = []
        values = {}
        if runs:
            ctx = Context(spec, hull, runs.get("formulas"), runs.get("strip"), notes)
            try:
                for out in spec.outputs:
                    values.update(out.compute(ctx))
            except Exception as exc:  # noqa: BLE001
                failed.append(f"outputs: {_reason(exc)}")
                values = {}
        strip = runs.get("strip")
        if strip is not None and strip.failures:
            notes.append(f"strip: {len(strip.failures)} condition(s) left NaN, e.g. {strip.failures[0][1]}")
    for w in caught:
        text = str(w.message)
        if text not in notes:
            notes.append(text)
    status = OK if values else FAILED
    if not values:
        failed = failed or ["nothing computed"]
    else:
        shapes = {k: v[1] for k, v in all_variables(spec).items()}
        values = {k: np.asarray(v, float).reshape(shapes[k]) for k, v in values.items()}
    return VariantResult(variant.index, status, "; ".join(failed), values, figures, tuple(notes),
                         time.perf_counter() - t0, worker)


_MALLOC_SET = False


def roomy_malloc() -> bool:
    """Let glibc keep freed memory in this process (``mallopt``: trim threshold 64 MiB, mmap threshold 32 MiB),
    once per process; True if it was set. A Dask nanny starts its workers with ``MALLOC_TRIM_THRESHOLD_=65536``
    (its ``distributed.nanny.pre-spawn-environ``), which hands every large temporary array back to the
    system and faults it in again: a strip variant then took 1.6-2.5 times the CPU time it takes in a pool
    (benchmarks/study.md, "Dask"). Not glibc (macOS, Windows, musl): nothing is done."""
    global _MALLOC_SET
    if _MALLOC_SET:
        return True
    import ctypes
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL("libc.so.6")
        m_trim_threshold, m_mmap_threshold = -1, -3  # glibc malloc.h
        _MALLOC_SET = bool(libc.mallopt(m_mmap_threshold, 32 << 20)) and bool(libc.mallopt(m_trim_threshold, 64 << 20))
    except (OSError, AttributeError):
        return False
    return _MALLOC_SET


def run_variant_one_thread(spec, variant) -> VariantResult:
    """:func:`run_variant` for an executor whose workers are threads of a process of their own (a Dask
    worker): the calling thread's compiled kernels on one thread (engine.native.one_thread, which holds per
    thread as ``numba.set_num_threads`` does, so no pool initializer can do it there, and the parallel
    kernels' threads would compete with the other workers for the cores), and glibc's malloc keeps its
    freed memory (:func:`roomy_malloc`)."""
    from ..native import one_thread

    one_thread()
    roomy_malloc()
    return run_variant(spec, variant)
