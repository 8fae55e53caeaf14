"""Keep numba's long-lived objects out of Python's cyclic garbage collector (issue 14).

Importing numba and loading one cached kernel create about 120 000 objects the collector tracks (type
registries, typing templates, LLVM wrappers) that live until the process ends. Every full collection
walks all of them (0.07-0.1 s each on the shared machine), and the interpreter's exit runs such
collections: a fresh process doing PDStrip's Wigley work spent 1.0-1.3 s in its exit at load 9, and
0.10-0.16 s once they were frozen (benchmarks/profile.md, "after round two").

``after_first_load(name)`` calls ``gc.freeze()`` (CPython's permanent generation) once per kernel name
and process, right after the call that loaded that kernel. Nothing is skipped at exit: atexit handlers
run and every object is still freed by its reference count; what the collector no longer looks at is
the set of objects alive at that moment, so one of those that later becomes part of an unreachable
reference cycle stays allocated (a one-time, bounded amount: what was alive at the first run).
"""

from __future__ import annotations

import gc

_DONE: set[str] = set()


def after_first_load(name: str) -> None:
    """Freeze the objects the collector tracks now, the first time ``name`` asks in this process."""
    if name in _DONE:
        return
    _DONE.add(name)
    gc.freeze()
