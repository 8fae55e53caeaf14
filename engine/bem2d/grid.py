"""Frequency-grid mode of the 2D solver: ``StripOptions(frequency_grid=N)`` (docs/strip.md, "Frequency grid").

The direct solver assembles and solves every section at every distinct encounter wavenumber K of a run.
In grid mode each section is solved once at N wavenumbers K_1 < … < K_N spaced evenly in log K over the
run's range, for its solution operator

    T(K_i) = A⁺ S    (A φ = S v of seed 001 (31); A⁺ the least-squares inverse with the interior
                      free-surface rows of ``irregular="remove"``, the plain inverse without them),

which maps any body condition v (the radiation modes' n_m, the diffraction sources of (24)) to the panel
potentials φ = T v. At a run's K the operator is interpolated by the 4-point Lagrange cubic in log K
through the nearest grid points, and φ = T(K) v is formed with the exact right-hand side of every entry;
everything after φ (the integrals ∫ φ n ds, the Kochin functions, the forces) is computed at the exact
K, k0 and β as in the direct mode. PDStrip likewise solves its sections at fixed frequencies (52) and
interpolates. The error against the direct solution is measured in docs/strip.md.
"""

from __future__ import annotations

import numpy as np

MIN_POINTS = 8
"""Fewest grid wavenumbers allowed (the cubic needs 4; fewer than 8 over a run's range is too coarse)."""
MAX_POINTS = 2000
"""Most grid wavenumbers allowed (the limit of a conditions axis, engine.limits)."""


def wavenumber_grid(K, n: int):
    """The N grid wavenumbers for a run's encounter wavenumbers K (any shape; the finite K > 0 count),
    evenly spaced in log K from the least to the greatest; None when the run has at most n distinct ones
    (then the direct solution is both exact and no dearer)."""
    K = np.asarray(K, dtype=float).ravel()
    K = K[np.isfinite(K) & (K > 0)]
    if n <= 0 or np.unique(K).size <= n:
        return None
    return np.geomspace(K.min(), K.max(), int(n))


def lagrange_weights(grid, K):
    """Stencils and weights of the 4-point Lagrange cubic in log K on the log-even ``grid``.

    grid: (n,) ascending, n ≥ 4; K: (m,) within [grid[0], grid[-1]] (clamped otherwise).
    Returns idx (m, 4) int, w (m, 4): f(K) ≈ Σ_q w[:, q] f(grid[idx[:, q]]); exact at the grid points.
    """
    lg = np.log(grid)
    n = lg.size
    h = (lg[-1] - lg[0]) / (n - 1)
    x = np.clip((np.log(np.asarray(K, dtype=float)) - lg[0]) / h, 0.0, n - 1.0)
    near = np.rint(x)
    x = np.where(np.abs(x - near) < 1e-9, near, x)  # a grid point itself takes exactly its own value
    i0 = np.clip(np.floor(x).astype(int) - 1, 0, n - 4)
    t = x - i0  # in [0, 3]
    w = np.stack([-(t - 1.0) * (t - 2.0) * (t - 3.0) / 6.0, t * (t - 2.0) * (t - 3.0) / 2.0,
                  -t * (t - 1.0) * (t - 3.0) / 2.0, t * (t - 1.0) * (t - 2.0) / 6.0], axis=-1)
    idx = i0[:, None] + np.arange(4)[None, :]
    return idx, w


def interpolate(ops, grid, K):
    """T(K) per symmetry class from the grid operators: {key: (m, ns, N, N)} for K (m,).

    One compiled pass per class, Σ_q w_q T(K_{idx_q}) summed in the order q = 0..3 for each element (the
    same sums, in the same order, as numpy's ``w0·T0 + w1·T1 + w2·T2 + w3·T3``, without its four gathered
    copies and temporaries, which made this the grid mode's costliest step; benchmarks/profile.md).
    """
    idx, w = lagrange_weights(grid, K)
    idx = np.ascontiguousarray(idx, dtype=np.int64)
    w = np.ascontiguousarray(w, dtype=float)
    from .. import native

    so = native.lib()
    out = {}
    for key, T in ops.items():  # T: (n, ns, N, N)
        T = np.ascontiguousarray(T, dtype=complex)
        acc = np.empty((idx.shape[0],) + T.shape[1:], dtype=complex)
        if so is not None:  # engine/_native.c: the same loop
            so.seasheet_weighted_sum(native.ptr(T), native.ptr(idx), native.ptr(w), native.ptr(acc), idx.shape[0],
                                     int(np.prod(T.shape[1:])))
        else:
            _kernel()(T, idx, w, acc)
        out[key] = acc
    return out


_KERNEL = []


def _kernel():
    """The compiled interpolation loop (numba, cache=True), built on first use (without engine/_native.c)."""
    if not _KERNEL:
        import numba as nb

        from ..gc_exit import register

        register()  # numba's long-lived objects: a cheap exit (gc_exit.py)

        @nb.njit(cache=True, nogil=True)
        def weighted_sum(T, idx, w, out):  # pragma: no cover - compiled
            # T (n, ns, P, Q) complex; idx, w (m, 4); out (m, ns, P, Q): out[a] = Σ_q w[a, q] T[idx[a, q]]
            m = idx.shape[0]
            ns, P, Q = T.shape[1], T.shape[2], T.shape[3]
            for a in range(m):
                i0, i1, i2, i3 = idx[a, 0], idx[a, 1], idx[a, 2], idx[a, 3]
                w0, w1, w2, w3 = w[a, 0], w[a, 1], w[a, 2], w[a, 3]
                for s in range(ns):
                    for i in range(P):
                        for j in range(Q):
                            t0, t1, t2, t3 = T[i0, s, i, j], T[i1, s, i, j], T[i2, s, i, j], T[i3, s, i, j]
                            re = w0 * t0.real + w1 * t1.real + w2 * t2.real + w3 * t3.real
                            im = w0 * t0.imag + w1 * t1.imag + w2 * t2.imag + w3 * t3.imag
                            out[a, s, i, j] = complex(re, im)

        _KERNEL.append(weighted_sum)
    return _KERNEL[0]
