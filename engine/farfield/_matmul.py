"""The far field's stacked complex products a[i] @ b[i] and its panel-end sums, compiled (numba, cache=True,
one thread); engine/_native.c has the same loops (tests/test_native.py).

numpy's einsum loop for these small products ((24 × 12) @ (12 × n_k) per condition) ran at about 10 ns a
complex multiply-add, and OpenBLAS's threaded matmul stalled on the shared machine (benchmarks/farfield.md);
this plain triple loop sums over j in order, one thread, at about 2 ns (benchmarks/profile.md). It loads
only when the far field runs.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..gc_exit import register as _register_exit_collect

_register_exit_collect()  # numba's long-lived objects: a cheap exit (gc_exit.py)


@nb.njit(cache=True, nogil=True)
def stacked_matmul(a, b, out):
    """out[i] = a[i] @ b[i]: a (n, R, B), b (n, B, K), out (n, R, K), all complex128 and C-contiguous."""
    n, R, B = a.shape
    K = b.shape[2]
    for i in range(n):
        for r in range(R):
            for q in range(K):
                out[i, r, q] = 0j
        for j in range(B):
            for r in range(R):
                arj = a[i, r, j]
                for q in range(K):
                    out[i, r, q] += arj * b[i, j, q]
    return out


@nb.njit(cache=True, nogil=True)
def kochin_ends(Dt, k, b, out, uniform, d):
    """KochinEvaluator.evaluate's panel-end form (engine/_native.c seasheet_kochin_ends, the same loop):
    out[i, f, q] = ((G2 r − G1) r + G0) r, r = (0, −1/k), G_c[f] = Σ_j Dt[i, cF + f, j] e^{ik b_j}."""
    n, R, nb = Dt.shape
    F = R // 3
    nk = k.shape[1]
    E = np.empty(nb, dtype=np.complex128)
    G = np.empty(R, dtype=np.complex128)
    for i in range(n):
        for q in range(nk):
            kk = k[i, q]
            if uniform:
                E[0] = complex(math.cos(kk * b[0]), math.sin(kk * b[0]))
                st = complex(math.cos(kk * d), math.sin(kk * d))
                for j in range(1, nb):
                    E[j] = E[j - 1] * st
            else:
                for j in range(nb):
                    E[j] = complex(math.cos(kk * b[j]), math.sin(kk * b[j]))
            for r in range(R):
                acc = 0j
                for j in range(nb):
                    acc = acc + Dt[i, r, j] * E[j]
                G[r] = acc
            rr = complex(0.0, -1.0 / kk)
            for f in range(F):
                o = G[2 * F + f] * rr - G[F + f]
                o = (o * rr + G[f]) * rr
                out[i, f, q] = o
    return out
