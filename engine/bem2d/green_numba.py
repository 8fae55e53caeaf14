"""The numba kernels of e^u E1(u) (green.py gives the method, the tables and the contract): used when the
compiled C of engine/_native.c is not built (engine/native.py). The same operations as that C, so both give
the same bits (tests/test_native.py).
"""

from __future__ import annotations

import math

import numba as nb
from numba.core import types
from numba.extending import intrinsic

from ..gc_exit import register as _register_exit_collect
from .green import _ASYM, _DEG, _LMIN, _LOG2Q, _M_ASYM, _M_SMALL, _NASYM, _NSMALL, _Q, _SMALL, EULER_GAMMA

_register_exit_collect()  # numba's long-lived objects: a cheap exit (gc_exit.py)


@intrinsic
def _f64_bits(typingctx, x):
    """The IEEE-754 bits of a float64 as int64 (a bit cast, no conversion)."""
    sig = types.int64(types.float64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.int64))

    return sig, codegen


@intrinsic
def _bits_f64(typingctx, x):
    """The float64 whose IEEE-754 bits are the int64 x (a bit cast)."""
    sig = types.float64(types.int64)

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], context.get_value_type(types.float64))

    return sig, codegen


@nb.njit(cache=True, inline="always")
def _table_point(x, y, taylor):
    """f(x + iy) from the cell Taylor table when 1/8 <= m < 64, else NaN + NaN j (a sentinel)."""
    yl = -abs(y)  # lower half plane; Im u > 0 by conjugation below
    ax = abs(x)
    ay = -yl
    m = ax if ax > ay else ay
    if not (m >= _M_SMALL and m < _M_ASYM):  # also NaN
        return complex(math.nan, math.nan)
    e = ((_f64_bits(m) >> 52) & 0x7FF) - 1023  # band: 2^e <= m < 2^(e+1)
    s2 = _bits_f64((e + 1024) << 52)  # 2S = 2^(e+1)
    inv = _bits_f64((1023 + _LOG2Q - e) << 52)  # 1/d = Q/S
    d = _bits_f64((1023 - _LOG2Q + e) << 52)  # d = S/Q
    # a point on a cell edge takes the cell on the far side from the inner square m < S
    # (x + 2S and y + 2S are exact there, Sterbenz), so the cell is always a used one
    if x < 0.0:
        ix = int(math.ceil((x + s2) * inv)) - 1
    else:
        ix = int((x + s2) * inv)
    iy = int(math.ceil((yl + s2) * inv)) - 1
    if ix > 4 * _Q - 1:
        ix = 4 * _Q - 1
    if iy < 0:
        iy = 0
    hr = x + s2 - (ix + 0.5) * d
    hi = yl + s2 - (iy + 0.5) * d
    h = complex(hr, hi)
    row = ((e - _LMIN) * 2 * _Q + iy) * 4 * _Q + ix
    r = taylor[row, _DEG]  # taylor: (n_cells, DEG+1)
    for n in range(_DEG - 1, -1, -1):
        r = r * h + taylor[row, n]
    ri = r.imag
    if y == 0.0:
        ri = 0.0  # real axis: real function; on the cut the mean of both sides
    elif y > 0.0:
        ri = -ri  # f(conj u) = conj f(u)
    return complex(r.real, ri)


@nb.njit(cache=True, nogil=True)
def _rest_point(x, y):
    """f(x + iy) off the table: power series (m < 1/8), asymptotic series (m >= 64), 0, inf, NaN.

    Called out of line with two floats only; the series coefficients are compile-time constants, so
    the caller's hot loop keeps its registers (passing the arrays cost 10 ns per point).
    """
    small = _SMALL
    asym = _ASYM
    if x != x or y != y:
        return complex(math.nan, math.nan)
    conj = y > 0.0
    if conj:
        y = -y
    ax = abs(x)
    ay = abs(y)
    m = ax if ax > ay else ay
    if m < _M_SMALL:
        if m == 0.0:
            return complex(math.inf, 0.0)
        # f = e^u (−γ − log u) + u Σ a_{n+1} u^n
        gr = small[_NSMALL]
        gi = 0.0
        for n in range(_NSMALL - 1, -1, -1):
            gr, gi = gr * x - gi * y + small[n], gr * y + gi * x
        ex = math.exp(x)
        er = ex * math.cos(y)
        ei = ex * math.sin(y)
        lr = -EULER_GAMMA - math.log(math.hypot(x, y))
        li = -math.atan2(y, x)
        rr = er * lr - ei * li + gr
        ri = er * li + ei * lr + gi
    elif m == math.inf:
        return 0j
    elif m >= _M_ASYM:
        # w = 1/u with scaling (|u|^2 would overflow beyond 1e154); f ~ Σ (−1)^n n! w^{n+1}
        sc = 1.0 / m
        xs = x * sc
        ys = y * sc
        q = sc / (xs * xs + ys * ys)
        wr = xs * q
        wi = -ys * q
        rr = asym[_NASYM - 1]
        ri = 0.0
        for n in range(_NASYM - 2, -1, -1):
            rr, ri = rr * wr - ri * wi + asym[n], rr * wi + ri * wr
        rr, ri = rr * wr - ri * wi, rr * wi + ri * wr
    else:
        return complex(math.nan, math.nan)  # the table's range: never asked here
    if y == 0.0:
        ri = 0.0  # real axis: real function; on the cut the mean of both sides
    if conj:
        ri = -ri
    return complex(rr, ri)


@nb.njit(cache=True, inline="always")
def _point(x, y, taylor, small, asym):
    """f(x + iy) for one point, for compiled callers: ``_point(x, y, _TAYLOR, _SMALL, _ASYM)``.

    ``small`` and ``asym`` are accepted for those callers; the rare branches use the module's
    constants (the same arrays).
    """
    v = _table_point(x, y, taylor)
    if v.real == v.real:
        return v
    return _rest_point(x, y)


@nb.njit(cache=True, nogil=True)
def _kernel_serial(u, out, taylor, small, asym):
    # u, out: (n,) complex128
    for i in range(u.size):
        out[i] = _point(u[i].real, u[i].imag, taylor, small, asym)


@nb.njit(cache=True, nogil=True, parallel=True)
def _kernel_parallel(u, out, taylor, small, asym):
    # u, out: (n,) complex128
    for i in nb.prange(u.size):
        out[i] = _point(u[i].real, u[i].imag, taylor, small, asym)


