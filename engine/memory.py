"""glibc's allocator asked to keep large freed blocks for reuse (issue 14): fewer page faults in a run.

A strip run allocates and frees arrays of tens of MB chunk by chunk (the influence matrices, the solver's
right-hand sides, the far field's node arrays). By default glibc maps blocks above a moving threshold
(128 kB to 32 MB) straight from the system and returns them on free, and trims the heap's free top, so the
next chunk's arrays are new pages, faulted in on first touch. On this project's machine a page fault costs
about 6 µs, and PDStrip's Wigley work in a fresh process spent 0.28-0.33 s of system time in about 50 000 of
them. With the mmap threshold at 256 MB and the trim threshold at 512 MB the freed memory stays in the
process for the next array: 38 000 faults, 0.20-0.28 s, and the run about 0.1 s faster
(benchmarks/profile.md, "Round four"). The price is that the process keeps its peak heap until it exits
(about 200 MB for that work).

Only glibc on Linux; elsewhere, and with ``SEASHEET_MALLOC=default`` in the environment, nothing is changed.
Applied once per process, by the first strip run (engine.pipeline.prepare).
"""

from __future__ import annotations

import ctypes
import os
import sys

M_TRIM_THRESHOLD = -1  # glibc's <malloc.h> parameter numbers
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD = 256 << 20
TRIM_THRESHOLD = 512 << 20
_STATE = {"applied": None}


def keep_freed_memory() -> bool:
    """Set glibc's thresholds once per process; True when they are set (now or before), False when left alone."""
    if _STATE["applied"] is None:
        _STATE["applied"] = _apply()
    return _STATE["applied"]


def _apply() -> bool:
    if not sys.platform.startswith("linux") or os.environ.get("SEASHEET_MALLOC", "").strip().lower() == "default":
        return False
    try:
        libc = ctypes.CDLL(None)
        libc.gnu_get_libc_version  # noqa: B018 - glibc only (musl has no such parameters)
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
