"""The far field's stacked complex products a[i] @ b[i], compiled (numba, cache=True, one thread).

numpy's einsum loop for these small products ((24 × 12) @ (12 × n_k) per condition) ran at about 10 ns a
complex multiply-add, and OpenBLAS's threaded matmul stalled on the shared machine (benchmarks/farfield.md);
this plain triple loop sums over j in order, one thread, at about 2 ns (benchmarks/profile.md). It loads
only when the far field runs.
"""

from __future__ import annotations

import numba as nb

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
