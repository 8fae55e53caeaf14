"""The complex exponential integral kernel of the free-surface Green function, seed 001 (38)-(40).

Contract (the 2D solver relies on it):

    exp_e1(u) -> e^{u} E1(u)   for complex u, principal branch (cut along the negative real axis);
                               on the cut itself (Im u == 0, Re u < 0, either sign of zero) the mean
                               of the values just above and below (docs/bem2d.md, "Method"), i.e. the real
                               value −e^{u} Ei(−u); at u == 0 it returns inf + 0j (E1's log
                               singularity; the solver never asks it); NaN in -> NaN out; an infinite
                               u -> 0j (the limit 1/u).

The solver calls it with u = −K Z, Z = (z + ζ) + i|y − η| (Re u ≤ 0, Im u ≤ 0), but every complex u
is supported: Im u > 0 through f(conj u) = conj f(u).

Method (f(u) = e^u E1(u); m = max(|Re u|, |Im u|)):

* 1/8 <= m < 64 (almost every point the solver asks): Taylor series of degree 10 about the centre
  of a grid cell. Band L (2^L <= m < 2^{L+1}, L = -3 … 5) is covered by squares of side 2^L/8, so
  |u - u0| <= 0.084 |u0| and the error stays below about 4e-12 (at cell corners). The
  coefficients follow from f(u0) alone through f' = f - 1/u: c_n = (c_{n-1} + (-1)^n u0^{-n}) / n.
  f(u0) comes from the power series near the cut and the continued fraction elsewhere; the table
  (9 bands x 16 x 32 cells x 11, 0.8 MB) is built once at import in about 25 ms, every band at once.
  The centres lie in the lower half plane and the expansion of the lower-side function is analytic
  across the cut, so a point on the cut takes the real part: the mean of both sides.
* m < 1/8: f = e^u (-γ - log u) + Σ a_n u^n, where Σ a_n u^n = e^u Ein(u) has real coefficients
  from (n+1) a_{n+1} = a_n + 1/(n+1)!  (since (e^u Ein)' = e^u Ein + (e^u - 1)/u).
* m >= 64: asymptotic series f ~ Σ_{n<10} (-1)^n n!/u^{n+1} (DLMF 6.12.1; relative error < 4e-12,
  on the cut it gives the mean, the jump ±iπe^u being below 1e-26 there).

Accuracy: at most 4.1e-12 relative to mpmath over the whole plane (tests/test_green.py; target 1e-10).
Speed: about 23-25 ns per point single-threaded (CPU time), see benchmarks/green.md.

The kernels are the compiled C of engine/_native.c (built at install, engine/native.py) or, without it,
the numba functions of green_numba.py, compiled on the first call (cache=True: later processes load them
from seasheet.engine/bem2d/__pycache__); both give the same bits (tests/test_native.py). Both are
compiled without fastmath (the C also with -ffp-contract=off): with FMA contraction allowed, LLVM
contracted the threaded and the single-thread loops differently and their results differed in the last
bit on a fresh compile (so a value depended on its batch size); plain IEEE arithmetic makes every compiled
caller agree exactly, for about 10 % of the kernel's time (benchmarks/review_cleanup.md).
The table path is inlined; the rare branches are one out-of-line call with two float arguments
(their coefficients are compile-time constants), which keeps the hot loop lean. Arrays of at least
``PARALLEL_MIN`` points use the threaded kernel unless ``parallel=False``.

Compiled callers (the fused influence assembly) use the scalar routine: numba's
``green_numba._point(x, y, _TAYLOR, _SMALL, _ASYM)`` (inline="always"), or ``point`` in engine/_native.c,
which return the same value for one point.
"""

from __future__ import annotations

import math
import threading

import numpy as np

from .. import native
from ..errors import InputError

__all__ = ["exp_e1", "PARALLEL_MIN"]

EULER_GAMMA = float(np.euler_gamma)  # Euler's constant γ (mathematics, not physics)

# --- branch layout (see the module docstring) ---------------------------------------------------
_LOG2Q = 3
_Q = 2**_LOG2Q  # cells per 2^L along each axis in band L
_DEG = 10  # Taylor degree about a cell centre
_LMIN = -3  # first band: 2^-3 <= m < 2^-2
_LMAX = 5  # last band: 2^5 <= m < 2^6
_NLEV = _LMAX - _LMIN + 1
_M_SMALL = 2.0**_LMIN  # below: power series about 0
_M_ASYM = 2.0 ** (_LMAX + 1)  # at and above: asymptotic series
_NSMALL = 12  # degree of the e^u Ein(u) series
_NASYM = 10  # terms of the asymptotic series

PARALLEL_MIN = 20_000  # arrays at least this long use the threaded kernel by default


# --- table construction (numpy, once at import) -------------------------------------------------
def _reference_values(u0, n_cf=200, n_series=400):
    """Accurate f(u0) for Im u0 < 0 (cell centres): series near the cut or small, else the CF.

    Power series E1 = −γ − log u + Ein(u), Ein(u) = −Σ (−u)^n/(n n!), where it loses at most a factor
    e^{|u| + Re u} <= e^5 to cancellation; elsewhere the even part of the continued fraction
    f = 1/(u+1− 1²/(u+3− 2²/(u+5− …))) evaluated bottom-up at a fixed depth. At the 3456 cell
    centres this agrees with mpmath to 1.9e-14 relative.
    """
    u0 = np.asarray(u0, dtype=complex)  # (n_centres,)
    out = np.empty_like(u0)
    ser = (np.abs(u0) <= 2.0) | (np.abs(u0) + u0.real <= 5.0)
    us = u0[ser]
    p = np.ones_like(us)
    ein = np.zeros_like(us)
    for n in range(1, n_series):
        p = p * (-us) / n
        ein -= p / n
    out[ser] = np.exp(us) * (-EULER_GAMMA - np.log(us) + ein)
    uc = u0[~ser]
    acc = np.zeros_like(uc)
    for k in range(n_cf, 0, -1):
        acc = k * k / (uc + (2 * k + 1) - acc)
    out[~ser] = 1.0 / (uc + 1.0 - acc)
    return out


def _build_taylor_table():
    """Taylor coefficients about every cell centre: (n_levels, 2Q rows, 4Q columns, DEG+1).

    The kernels read it flattened to (n_levels·2Q·4Q, DEG+1), row ((L − LMIN)·2Q + iy)·4Q + ix.

    Row iy, column ix of band L is the cell [−2S + ix·d, …) × [−2S + iy·d, …), S = 2^L, d = S/Q,
    covering −2S ≤ Re u < 2S, −2S ≤ Im u ≤ 0. Cells inside the band's inner square (m < S) are never
    used and hold NaN, so an indexing error cannot pass unnoticed.
    """
    coefs = np.full((_NLEV, 2 * _Q, 4 * _Q, _DEG + 1), np.nan + 0j)
    u0 = np.empty((_NLEV, 2 * _Q, 4 * _Q), dtype=complex)
    for li, L in enumerate(range(_LMIN, _LMAX + 1)):
        S = 2.0**L
        d = S / _Q
        cx = -2.0 * S + (np.arange(4 * _Q) + 0.5) * d
        cy = -2.0 * S + (np.arange(2 * _Q) + 0.5) * d
        u0[li] = cx[None, :] + 1j * cy[:, None]  # (2Q, 4Q)
    S = 2.0 ** np.arange(_LMIN, _LMAX + 1)[:, None, None]
    used = np.maximum(np.abs(u0.real), np.abs(u0.imag)) > S
    # every band's used centres in one array (54 -> 24 ms at import): the steps are elementwise, so each
    # centre gets the bits it got band by band (tests/test_green.py::test_table_is_the_band_by_band_table)
    uu = u0[used]
    e = _reference_values(uu)
    c = np.empty((uu.size, _DEG + 1), dtype=complex)
    c[:, 0] = e
    w = -1.0 / uu
    wn = np.ones_like(uu)
    for n in range(1, _DEG + 1):
        # c_n = e_n (−1/u0)^n with e_n = (1 − u0 e_{n−1}) / n, from f' = f − 1/u
        e = (1.0 - uu * e) / n
        wn = wn * w
        c[:, n] = e * wn
    coefs[used] = c
    return coefs


def _small_series_coefficients():
    """a_0 … a_NSMALL of e^u Ein(u) = Σ a_n u^n: a_0 = 0, (n+1) a_{n+1} = a_n + 1/(n+1)!."""
    a = np.zeros(_NSMALL + 1)
    fact = 1.0
    for n in range(_NSMALL):
        fact *= n + 1
        a[n + 1] = (a[n] + 1.0 / fact) / (n + 1)
    return a


def _cached_taylor_table():
    """:func:`_build_taylor_table`, kept between processes in this package's ``__pycache__`` (issue 14).

    The file is named by a hash of this module's source and numpy's version, so any change to either builds
    the table anew; it is written to a temporary name and renamed, and a missing, unreadable or unwritable
    file only means building it (24 ms, against 1 ms to load). np.save and np.load keep every bit
    (tests/test_green.py::test_the_cached_table_is_the_built_table).
    """
    import hashlib
    import os
    from pathlib import Path

    here = Path(__file__)
    try:
        tag = hashlib.sha1(here.read_bytes() + np.__version__.encode()).hexdigest()[:16]
    except OSError:
        return _build_taylor_table()
    path = here.parent / "__pycache__" / f"green-taylor-{tag}.npy"
    shape = (_NLEV, 2 * _Q, 4 * _Q, _DEG + 1)
    try:
        table = np.load(path, allow_pickle=False)
        if table.shape == shape and table.dtype == np.complex128:
            return table
    except (OSError, ValueError):
        pass
    table = _build_taylor_table()
    try:
        path.parent.mkdir(exist_ok=True)
        tmp = path.with_name(f"{path.stem}.{os.getpid()}.tmp.npy")
        np.save(tmp, table)
        os.replace(tmp, path)
    except OSError:
        pass
    return table


_TAYLOR = _cached_taylor_table().reshape(-1, _DEG + 1)  # (n_levels * 2Q * 4Q, DEG+1)
_SMALL = _small_series_coefficients()
_ASYM = np.array([(-1.0) ** n * math.factorial(n) for n in range(_NASYM)])


_PARALLEL_LOCK = threading.Lock()  # one threaded launch at a time; a concurrent caller runs serially


def exp_e1(u, *, parallel=None):
    """e^u E1(u) for a scalar or an array of any shape (principal branch, mean on the cut).

    Returns complex128 of u's shape (a numpy complex scalar for scalar input). ``parallel``: None
    (threaded when u has at least PARALLEL_MIN points), True or False.
    """
    arr = np.asarray(u)
    if arr.dtype.kind not in "biufc":
        shown = u if arr.ndim == 0 else f"array of dtype {arr.dtype}, shape {arr.shape}"
        raise InputError.single("u", shown, "a real or complex number or numeric array")
    shape = arr.shape
    flat = np.ascontiguousarray(arr, dtype=np.complex128).reshape(-1)
    out = np.empty_like(flat)
    use_par = flat.size >= PARALLEL_MIN if parallel is None else bool(parallel)
    so = native.lib()
    if so is not None:
        threads = native.max_threads() if use_par else 1
        so.seasheet_exp_e1(native.ptr(flat), native.ptr(out), flat.size, native.ptr(_TAYLOR), native.ptr(_SMALL),
                           native.ptr(_ASYM), threads)
    else:
        from . import green_numba as nbk

        if use_par and _PARALLEL_LOCK.acquire(blocking=False):
            try:
                nbk._kernel_parallel(flat, out, _TAYLOR, _SMALL, _ASYM)
            finally:
                _PARALLEL_LOCK.release()
        else:
            nbk._kernel_serial(flat, out, _TAYLOR, _SMALL, _ASYM)
    out = out.reshape(shape)
    return out[()] if out.ndim == 0 else out


_NUMBA_NAMES = ("_f64_bits", "_bits_f64", "_table_point", "_rest_point", "_point", "_kernel_serial", "_kernel_parallel")


def __getattr__(name):
    """The numba kernels (green_numba.py) under their old names here, loaded only when asked for."""
    if name in _NUMBA_NAMES:
        from . import green_numba

        return getattr(green_numba, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
