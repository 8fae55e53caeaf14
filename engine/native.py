"""The compiled kernels built ahead of time (engine/_native.c, issue 14), or None: which implementation runs.

When the optional extension ``seasheet.engine._native`` was built at install (setup.py; a C compiler with
OpenMP), the Green-function kernel, the fused influence assembly, the far field's stacked products, the grid
mode's interpolation and the formula RAO's 2 × 2 solve run from it, and numba is never imported: a fresh
process then skips numba's import, its first cache load and the scipy.linalg import numba makes for its BLAS
check (benchmarks/profile.md, "Round three"), and a fresh install has no 20 s first compile.
Without it, the numba kernels of the same modules run, with the same results (tests/test_native.py holds
both to the same bits). ``SEASHEET_KERNELS=numba`` in the environment asks for numba even when the extension
is there.

The kernels are called through ctypes with C-contiguous float64, complex128 and int64 buffers; every wrapper
here checks nothing: its callers pass arrays they made.
"""

from __future__ import annotations

import ctypes
import os
import threading

_LIB = None
_TRIED = False
_OPENMP = None
_LOCAL = threading.local()

_d = ctypes.c_double
_i = ctypes.c_int64
_p = ctypes.c_void_p


def lib():
    """The loaded kernels (a ctypes library), or None: numba's kernels are used then."""
    global _LIB, _TRIED
    if not _TRIED:
        _TRIED = True
        if os.environ.get("SEASHEET_KERNELS", "").strip().lower() != "numba":
            _LIB = _load()
    return _LIB


def _load():
    try:
        from . import _native
    except ImportError:
        return None
    try:
        so = ctypes.CDLL(_native.__file__)
    except OSError:  # pragma: no cover - a broken build
        return None
    so.seasheet_exp_e1.argtypes = [_p, _p, _i, _p, _p, _p, _i]
    so.seasheet_exp_e1.restype = None
    so.seasheet_assemble.argtypes = [_p] * 26 + [_i] * 7
    so.seasheet_assemble.restype = ctypes.c_int
    so.seasheet_stacked_matmul.argtypes = [_p, _p, _p, _i, _i, _i, _i]
    so.seasheet_stacked_matmul.restype = None
    so.seasheet_kochin_ends.argtypes = [_p] * 4 + [_i] * 5 + [_d]
    so.seasheet_kochin_ends.restype = ctypes.c_int
    so.seasheet_weighted_sum.argtypes = [_p, _p, _p, _p, _i, _i]
    so.seasheet_weighted_sum.restype = None
    so.seasheet_solve2.argtypes = [_p, _d, _d] + [_p] * 6 + [_d] * 4 + [_p] * 4 + [_i]
    so.seasheet_solve2.restype = _i
    so.seasheet_has_openmp.restype = ctypes.c_int
    return so


def available() -> bool:
    """True when the compiled kernels are in use."""
    return lib() is not None


def ptr(a) -> int:
    """The data address of a C-contiguous numpy array."""
    return a.ctypes.data


def max_threads() -> int:
    """Threads the calling thread's compiled loops may use: ``set_threads`` of this thread, else the machine's
    cores (or NUMBA_NUM_THREADS / OMP_NUM_THREADS when set, as numba would take them); 1 without OpenMP."""
    n = getattr(_LOCAL, "threads", None)
    if n is None:
        for name in ("NUMBA_NUM_THREADS", "OMP_NUM_THREADS"):
            v = os.environ.get(name, "").strip()
            if v.isdigit() and int(v) > 0:
                n = int(v)
                break
        else:
            n = os.cpu_count() or 1
    return n if _openmp() else 1


def _openmp() -> bool:
    """True when the compiled kernels are in use and were built with OpenMP (asked once)."""
    global _OPENMP
    if _OPENMP is None:
        so = lib()
        _OPENMP = bool(so is not None and so.seasheet_has_openmp())
    return _OPENMP


def spare_core() -> bool:
    """True when the calling thread may use a second thread: at least two kernel threads allowed (max_threads,
    or numba's count where its kernels run) and a machine that is not already busy. The one rule the threaded
    assembly, the solves' and the far field's helper thread follow.

    On a loaded machine (1-minute load average at or above the CPU count) a threaded kernel waits for
    descheduled threads and its idle workers spin against the main thread: measured 0.85-0.99 s wall
    against 0.32 s single-threaded for the assembly benchmark at load 5 on 2 CPUs (benchmarks/bem2d.md).
    """
    if available():
        if max_threads() < 2:
            return False
    else:
        import numba

        if numba.get_num_threads() < 2:
            return False
    try:
        return os.getloadavg()[0] < (os.cpu_count() or 1) - 0.5
    except (AttributeError, OSError):  # no load average (Windows): assume a free machine
        return True


def set_threads(n: int) -> None:
    """The calling thread's compiled loops use at most ``n`` threads (as numba.set_num_threads, per thread)."""
    _LOCAL.threads = max(1, int(n))


def one_thread() -> None:
    """The calling thread's compiled loops on one thread, whichever kernels run (a study's worker: the workers
    are the parallelism). numba is set too when it is the one in use; it is not imported for this otherwise."""
    set_threads(1)
    if not available():
        import numba

        numba.set_num_threads(1)


_HELPER = []


def helper_thread():
    """One helper thread for numpy work split in two when a core is free (the 2D solves, the far field's batches):
    started on first use; numpy's matmul, solve and ufuncs and these kernels release the GIL while they run."""
    if not _HELPER:
        from concurrent.futures import ThreadPoolExecutor

        _HELPER.append(ThreadPoolExecutor(1, thread_name_prefix="seasheet-helper"))
    return _HELPER[0]
