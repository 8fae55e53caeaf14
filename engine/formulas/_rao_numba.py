"""The numba version of the formula RAO's 2 × 2 solve (rao.py), used when engine/_native.c is not built.
The same operations as that C (tests/test_native.py)."""

from __future__ import annotations

from numba import njit

from ..gc_exit import register as _register_exit_collect

_register_exit_collect()  # numba's long-lived objects: a cheap exit (gc_exit.py)


@njit(cache=True)
def _solve2(w, mass, inertia, A33, A55, B33, B55, A35, B35, C33, C35, C53, C55, E3, E5, x3, x5):  # pragma: no cover
    # all 1D of length n (flattened grid); one pass, no temporaries (benchmarks/formulas.md)
    for i in range(w.size):
        w2 = w[i] * w[i]
        z33 = complex(C33 - w2 * (mass + A33[i]), w[i] * B33[i])
        z55 = complex(C55 - w2 * (inertia + A55[i]), w[i] * B55[i])
        r35 = complex(-w2 * A35[i], w[i] * B35[i])  # radiation coupling, symmetric (A53 = A35, B53 = B35)
        z35 = C35 + r35
        z53 = C53 + r35
        det = z33 * z55 - z35 * z53
        x3[i] = (E3[i] * z55 - z35 * E5[i]) / det
        x5[i] = (z33 * E5[i] - z53 * E3[i]) / det
