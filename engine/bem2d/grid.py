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
    """T(K) per symmetry class from the grid operators: {key: (m, ns, N, N)} for K (m,)."""
    idx, w = lagrange_weights(grid, K)
    out = {}
    for key, T in ops.items():  # T: (n, ns, N, N)
        acc = w[:, 0, None, None, None] * T[idx[:, 0]]
        for q in range(1, 4):
            acc += w[:, q, None, None, None] * T[idx[:, q]]
        out[key] = acc
    return out
