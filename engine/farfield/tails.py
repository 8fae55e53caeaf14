"""Fourier-series (Glauert) tails of the far field's semi-infinite k-ranges: seed 001 (160)-(203), (234)-(242).

Beyond the numerically integrated span, each semi-infinite range is carried by the Fourier coefficients
c_n (234) of the singularity strengths Q, M along the hull in θ (x = cos θ), and the closed-form sums
(235)-(242) of the tail terms. steady.py calls these per condition and combination (its ``_tails``).
"""

from __future__ import annotations

import numpy as np


def _theta_interpolation(panels, M: int):
    """Q(cos θ_m), θ_m = mπ/M (m = 1…M−1), from station values (piecewise quadratic as the Simpson rule
    assumes; zero outside the stations) as a 3-point stencil: columns (M−1, 3), weights (M−1, 3), and the
    points cos θ_m. Q(cos θ_m) = Σ_c weights[m, c] Q[columns[m, c]] (the rows of a sparse (M−1, n_x) matrix)."""
    xq = np.cos(np.arange(1, M) * np.pi / M)
    x = panels.x
    p = np.clip(np.searchsorted(panels.hi, xq), 0, panels.H.size - 1)
    inside = (xq >= x[0]) & (xq <= x[-1])
    sig = (xq - panels.lo[p]) / panels.H[p]
    rows = np.einsum("qj,qji->qi", sig[:, None] ** np.arange(3)[None, :], panels.vinv[p])  # (M−1, 3)
    return panels.nodes[p], np.where(inside[:, None], rows, 0.0), xq


def fourier_coefficients(values_theta, xq, nu, n_terms):
    """c_n (234) for n = 1…n_terms: (2/π)∫₀^π Q(cos θ) e^{iν cos θ} sin nθ dθ by the DST-I.

    values_theta (…, M−1) at θ_m = mπ/M; nu broadcast against the leading axes.
    """
    M = values_theta.shape[-1] + 1
    g = values_theta * np.exp(1j * np.asarray(nu)[..., None] * xq)
    c = _dst1(g) / M
    return c[..., :n_terms]


def _dst1(x):
    """The DST-I along the last axis, y_k = 2 Σ_j x_j sin(π(j+1)(k+1)/(n+1)) (scipy.fft.dst type 1), by
    numpy's FFT of the odd extension [0, x, 0, −x reversed] (length 2(n+1)): y = i·FFT[1:n+1]. numpy's FFT
    keeps scipy (0.25 s to import) out of the run; the two agree to 4e-16 of the largest value."""
    z = np.zeros(x.shape[:-1] + (1,), dtype=complex)
    n = x.shape[-1]
    return 1j * np.fft.fft(np.concatenate([z, x, z, -x[..., ::-1]], axis=-1), axis=-1)[..., 1:n + 1]


def _shift(a, j):
    pad = np.zeros(a.shape[:-1] + (j,), dtype=a.dtype)
    return np.concatenate([a[..., j:], pad], axis=-1)


def _parity_revsum(t):
    """rev[..., i] = Σ_{m ≥ i, m ≡ i (mod 2)} t[..., m], padded with two zeros."""
    N = t.shape[-1]
    rev = np.zeros(t.shape[:-1] + (N + 2,), dtype=t.dtype)
    for p in (0, 1):
        seg = t[..., p::2]
        rev[..., p:N:2] = np.cumsum(seg[..., ::-1], axis=-1)[..., ::-1]
    return rev


def _n_sums(c, s, nu):
    """N0, N1, N2 of (240)-(242) for coefficients c (of Q or M) against s."""
    N = c.shape[-1]
    n = np.arange(1, N + 1)
    sc = np.conj(s)
    d2 = _shift(c, 2) * sc - c * np.conj(_shift(s, 2))
    e = n * _shift(c, 1) * sc + (n + 1) * c * np.conj(_shift(s, 1))
    rev = _parity_revsum(n * sc)  # index m−1 ↔ m
    # Σ_ℓ {(n+2ℓ) s*_{n+2ℓ} + (n+2ℓ−2) s*_{n+2ℓ−2}}: m = n+2, n+4, … (index n+1) and m = n, n+2, … (index n−1)
    b = rev[..., n + 1] + rev[..., n - 1]
    nu = np.asarray(nu)[..., None]
    f = -np.pi**2 / 8.0
    N0 = f * np.real(np.sum(d2, -1))
    N1 = f * np.real(np.sum(nu * d2 - 2j * e, -1))
    N2 = f * np.real(np.sum(nu**2 * d2 - 4j * nu * e - 4.0 * n * c * b, -1))
    return N0, N1, N2


def tail_sums(c, s, nu):
    """The analytic tail terms at ν, seed 001 (235)-(242), without the δ-function parts that cancel
    between the two semi-infinite ranges (163), (167).

    c, s: (…, N) Fourier coefficients (234) of Q and M at ν. Returns a dict of (…) arrays:
    R, T (235), Rh, Th (236), Y0, Y1, Y2 (237)-(239), dN0, dN1, dN2 (N_n − Ñ_n, (240)-(242)).
    """
    N = c.shape[-1]
    n = np.arange(1, N + 1)
    nu_ = np.asarray(nu)[..., None]
    h = np.pi**2 / 2.0
    imc = np.imag(c * np.conj(_shift(c, 1)))
    ims = np.imag(s * np.conj(_shift(s, 1)))
    out = {
        "R": h * np.sum(n * np.abs(c) ** 2 + nu_ * imc, -1),
        "T": h * np.sum(imc, -1),
        "Rh": h * np.sum(n * np.abs(s) ** 2 + nu_ * ims, -1),
        "Th": h * np.sum(ims, -1),
    }
    sc = np.conj(s)
    d1 = _shift(c, 1) * sc - c * np.conj(_shift(s, 1))
    rev = _parity_revsum(n * sc)
    A = rev[..., n]  # Σ_ℓ (n+2ℓ−1) s*_{n+2ℓ−1}: m = n+1, n+3, … ↔ index n
    q = np.pi**2 / 4.0
    out["Y0"] = q * np.real(np.sum(d1, -1))
    out["Y1"] = q * np.real(np.sum(nu_ * d1 - 2j * n * c * sc, -1))
    out["Y2"] = q * np.real(np.sum(nu_**2 * d1 - 4j * nu_ * n * c * sc - 4.0 * n * c * A, -1))
    n_cs = _n_sums(c, s, nu)
    n_sc = _n_sums(s, c, nu)
    for j in range(3):
        out[f"dN{j}"] = n_cs[j] - n_sc[j]
    return out


_TAIL_KEYS = ("R", "T", "Rh", "Th", "Y0", "Y1", "Y2", "dN0", "dN1", "dN2")


def tail_terms(n_fourier: int, nu) -> np.ndarray:
    """Fourier terms of a tail at ν: ``n_fourier`` + ⌈|ν|⌉ (e^{iν cos θ} in (234) needs about |ν| more)."""
    nu = np.abs(np.asarray(nu, dtype=float))
    return np.where(np.isfinite(nu), n_fourier + np.ceil(np.where(np.isfinite(nu), nu, 0.0)), 0).astype(int)


def tail_grid(n_terms) -> np.ndarray:
    """θ grid size M of (234) for a condition whose largest tail has ``n_terms`` terms: the least
    M ≥ 2·n_terms + 1 on the ladder {8, 10, 12, 14}·2^j (a condition's own setting; the few distinct
    values let a batch be grouped by grid)."""
    need = 2 * np.asarray(n_terms, dtype=float) + 1.0
    j = np.floor(np.log2(np.maximum(need, 8.0) / 8.0))
    out = np.full(need.shape, np.inf)
    for jj in (j - 1, j, j + 1):
        for m in (8, 10, 12, 14):
            cand = m * 2.0**jj
            out = np.where((cand >= need) & (cand < out), cand, out)
    return out.astype(int)
