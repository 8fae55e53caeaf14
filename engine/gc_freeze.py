"""Keep numba's long-lived objects out of Python's cyclic garbage collector (issue 14).

Importing numba and loading one cached kernel create about 120 000 objects the collector tracks (type
registries, typing templates, LLVM wrappers) that live until the process ends. Every full collection
walks all of them (0.07-0.1 s each on the shared machine), and the interpreter's exit runs such
collections: a fresh process doing PDStrip's Wigley work spent 1.0-1.3 s in its exit at load 9, and
0.10-0.16 s once they were frozen (benchmarks/profile.md, "after round two").

``first_load(name, kernel)`` wraps a kernel's call: the first time ``name`` comes in this process, the
collector is paused during the call when it loads from numba's cache (the load's objects are long-lived:
full collections walking them while they are built cost 0.15-0.2 s of the first run) and ``gc.freeze()``
(CPython's permanent generation) follows it; later calls pass straight through. Nothing is skipped at
exit: atexit handlers run and every object is still freed by its reference count; what the collector no
longer looks at is the set of objects alive at that moment, so one of those that later becomes part of
an unreachable reference cycle stays allocated (a one-time, bounded amount: what was alive at the first
run).
"""

from __future__ import annotations

import contextlib
import gc
import os

_DONE: set[str] = set()


def _cached(kernel) -> bool:
    """True when numba's on-disk cache has an index for ``kernel`` (its first call then loads, not compiles)."""
    try:
        return os.path.isfile(kernel._cache._cache_file._index_path)
    except AttributeError:  # pragma: no cover - another numba's cache layout
        return False


@contextlib.contextmanager
def first_load(name: str, kernel):
    """Around a call of the numba dispatcher ``kernel``: the first time ``name`` comes, no collection during
    it (only when it loads from the cache: a compile makes much short-lived garbage) and a freeze after."""
    if name in _DONE:
        yield
        return
    _DONE.add(name)
    pause = gc.isenabled() and not kernel.signatures and _cached(kernel)
    if pause:
        gc.disable()
    try:
        yield
    finally:
        if pause:
            gc.enable()
        gc.freeze()
