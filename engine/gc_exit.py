"""At interpreter exit: one full collection, then what survives is frozen out of the collector's sight (issue 14).

Importing numba and loading one cached kernel leave about 120 000 objects that the cyclic garbage collector
tracks (type registries, typing templates, LLVM wrappers) and that live until the process ends. The
interpreter's finalisation runs full collections, and each walks all of them: a fresh process doing
PDStrip's Wigley work spent 0.41-0.45 s in its exit (benchmarks/profile.md, "Round three").

Without numba the exit still walked the run's objects: PDStrip's work with the compiled C kernels spent
0.06-0.09 s between its last statement and the end of the process, 0.03 s with the handler (0.02 s is the
floor of ``os._exit``; benchmarks/profile.md, "Round four").

``register()`` is called by the modules that import numba and by every strip run (engine.pipeline.prepare).
Its handler runs after every atexit handler
registered later (atexit is last in, first out), i.e. after the program's own: ``gc.collect()`` finalises
the garbage cycles there are (their ``__del__`` methods run as they would have), then ``gc.freeze()``
moves the survivors, objects still reachable at exit, to the permanent generation, which the final
collections skip. Those objects are still freed by reference counting as the modules are torn down; one
that is only freed through a reference cycle is then left to the operating system, which Python allows
for objects alive at exit (its reference manual, ``object.__del__``). Nothing runs before exit, so a
running program, its threads and numba's compiles are never touched.
"""

from __future__ import annotations

import atexit
import gc

_registered = False


def collect_then_freeze() -> None:
    """Collect the garbage cycles, then freeze the survivors (the handler; safe to call more than once)."""
    gc.collect()
    gc.freeze()


def register() -> None:
    """Register ``collect_then_freeze`` with atexit, once per process."""
    global _registered
    if not _registered:
        atexit.register(collect_then_freeze)
        _registered = True
