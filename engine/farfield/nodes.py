"""The far field's k-quadrature nodes: the wave numbers of seed 001 (133), (149), (152) per condition, and the
Gauss nodes and weights of the finite range k2 < k < k3 and the semi-infinite ranges (steady.py integrates
over them; docs/farfield.md gives the layout and its convergence)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the options record lives with the forces it sets
    from .steady import FarFieldOptions

_N_CLUSTER = 10  # geometric panels on either side of a near-singular point (widths up to 2^9 ×)


@dataclass(frozen=True, eq=False)
class _Waves:
    """Per-condition non-dimensional wave numbers (k·a): all (n,)."""

    K: np.ndarray  # ω²a/g
    tau: np.ndarray  # Uω/g
    eps: np.ndarray  # 1/K0 = U²/(g a)
    k0: np.ndarray  # k0 a
    beta: np.ndarray

    def kappa(self, k):
        """κ(k) = K + 2τk + k²/K0 (133); k (n, n_k)."""
        return self.K[:, None] + 2.0 * self.tau[:, None] * k + self.eps[:, None] * k**2

    @property
    def s1(self):
        return np.sqrt(1.0 + 4.0 * self.tau)

    @property
    def s4(self):
        return np.sqrt(np.clip(1.0 - 4.0 * self.tau, 0.0, None))

    @property
    def k2(self):
        return -2.0 * self.K / (1.0 + 2.0 * self.tau + self.s1)  # (149)

    @property
    def k3(self):
        return 2.0 * self.K / (1.0 - 2.0 * self.tau + self.s4)  # (149), τ < 1/4

    @property
    def k1(self):
        with np.errstate(divide="ignore"):
            return -(1.0 + 2.0 * self.tau + self.s1) / (2.0 * self.eps)  # (149)

    @property
    def k4(self):
        with np.errstate(divide="ignore"):
            return (1.0 - 2.0 * self.tau + self.s4) / (2.0 * self.eps)  # (149), τ < 1/4


def _gauss(n):
    x, w = np.polynomial.legendre.leggauss(n)
    return x, w


def _semi_nodes(b, a, direction, other_sign, w: _Waves, opts: FarFieldOptions, focus=None, width=None, span=None):
    """Nodes on a semi-infinite range starting at the root b (other root a), seed 001 (157), (159).

    k = (a+b)/2 + direction·|b−a|/2·√(u²+1); ∫ F/√(κ²−k²) dk = ∫ F/√(ε(κ ± k)) du/√(u²+1)
    with κ + k (other_sign +1, range 4) or κ − k (−1, ranges 1 and 2) left in the root.
    Gauss panels of width ``panel_dk`` in k, plus a geometric cluster of panels around the k-distance
    ``focus`` (scale ``width``): where the remaining root nearly vanishes (τ close to 1/4 on range 2),
    or at the start of range 4 when k3 and k4 nearly merge (there u spans many decades in one panel).
    ``span`` (n,) replaces ``k_span`` per condition (the cut-off treatment).
    Returns k (n, n_semi), weights (n, n_semi) and √(κ²−k²) (n, n_semi).
    """
    n = b.size
    half = 0.5 * np.abs(b - a)  # (n,)
    span = np.full(n, opts.k_span) if span is None else np.clip(span, 0.0, None)
    # panel widths grow from panel_dk by 8 % a panel up to 1.5 panel_dk: the integrand decays like k⁻³
    widths = opts.panel_dk * np.minimum(1.08 ** np.arange(4096), 1.5)
    reach = np.concatenate([[0.0], np.cumsum(widths)])
    # each condition's own panel count (from its own span): its nodes do not depend on the batch;
    # conditions with fewer panels repeat their last edge (zero-width panels, weight 0)
    n_pan = np.maximum(1, np.searchsorted(reach, np.maximum(opts.k_span, span)))  # (n,)
    top = int(n_pan.max(initial=1))
    j = np.minimum(np.arange(top + 1)[None, :], n_pan[:, None])  # (n, top+1)
    unit = reach[j] / reach[n_pan][:, None]  # (n, top+1) in [0, 1]
    delta = unit * span[:, None]  # (n, top+1) k-distance of edges from b
    focus = np.zeros(n) if focus is None else focus
    width = np.full(n, opts.panel_dk) if width is None else np.clip(width, 1e-6, opts.panel_dk)
    steps = width[:, None] * 2.0 ** np.arange(_N_CLUSTER)  # (n, _N_CLUSTER)
    steps = np.minimum(steps, opts.panel_dk)
    cluster = np.concatenate([focus[:, None] - steps, focus[:, None] + steps, focus[:, None]], axis=1)
    delta = np.sort(np.clip(np.concatenate([delta, cluster], axis=1), 0.0, span[:, None]), axis=1)
    ue = np.sqrt((1.0 + delta / half[:, None]) ** 2 - 1.0)  # (n, edges)
    gx, gw = _gauss(opts.n_gauss_panel)
    lo, hi = ue[:, :-1, None], ue[:, 1:, None]
    u = (0.5 * (hi - lo) * gx + 0.5 * (hi + lo)).reshape(n, -1)  # (n, n_semi)
    wu = (0.5 * (hi - lo) * gw).reshape(n, -1)  # zero-width panels (repeated edges) weigh nothing
    r = np.sqrt(u**2 + 1.0)
    k = 0.5 * (a + b)[:, None] + direction * half[:, None] * r
    kap = w.kappa(k)
    other = w.eps[:, None] * (kap + other_sign * k)  # ε(κ ± k) > 0 on the range
    sq = np.sqrt(other)
    return k, wu / (r * sq), sq * half[:, None] * u


_GL_THETA = 6  # Gauss-Legendre points per θ-panel on k2 < k < k3
_THETA_LEVELS = 12  # graded θ-panels toward k3 where 1/√(k4 − k) nearly diverges (τ → 1/4−)


def _finite_nodes(w: _Waves, opts: FarFieldOptions):
    """θ-nodes on k2 < k < k3, seed 001 (158), (213)-(214): weights include 1/√((k−k1)(k4−k)/K0²).

    Composite Gauss-Legendre in θ ∈ (−π/2, π/2) (the seed leaves the θ-quadrature open): at least
    ``n_theta`` panels, and as many as keep the phase of the Kochin functions' oscillation (rate ≤ 2 in
    k·a, so ≤ (k3 − k2) in θ) below ``theta_phase`` radians per panel; toward θ = π/2 panels are graded
    down to the scale √(2 s4/(ε·half)) on which 1/√(k4 − k) varies when k4 − k3 is small (τ → 1/4−).
    """
    n = w.K.size
    k2, k3 = w.k2, w.k3
    half, mid = 0.5 * (k3 - k2), 0.5 * (k3 + k2)
    used = ((w.tau < 0.25) | (w.eps == 0.0)) & np.isfinite(k3 - k2)  # τ > 1/4 has no k3: slot unused
    need = np.where(used, np.ceil(np.where(used, k3 - k2, 0.0) * np.pi / opts.theta_phase), 0.0)
    n_pan = np.maximum(opts.n_theta, need).astype(int)  # (n,)
    top = int(n_pan.max())
    j = np.arange(top + 1)[None, :]
    edges = -0.5 * np.pi + np.pi * np.minimum(j, n_pan[:, None]) / n_pan[:, None]  # (n, top+1), repeats = 0 width
    dth = np.pi / n_pan  # (n,)
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = np.sqrt(2.0 * w.s4 / (w.eps * half))  # θ-scale of the near root at k3; inf at U = 0
    scale = np.where(np.isfinite(scale), scale, np.inf)
    steps = dth[:, None] * 2.0 ** -np.arange(1, _THETA_LEVELS + 1)[None, :]  # (n, levels)
    steps = np.where(steps > 0.25 * scale[:, None], steps, dth[:, None])  # only where the root is that close
    edges = np.sort(np.concatenate([edges, 0.5 * np.pi - steps], axis=1), axis=1)
    gx, gw = _gauss(_GL_THETA)
    lo, hi = edges[:, :-1, None], edges[:, 1:, None]
    th = (0.5 * (hi - lo) * gx + 0.5 * (hi + lo)).reshape(n, -1)  # (n, n_θ)
    wth = (0.5 * (hi - lo) * gw).reshape(n, -1)
    k = mid[:, None] + half[:, None] * np.sin(th)
    p1 = w.eps[:, None] * k + 0.5 * (1.0 + 2.0 * w.tau + w.s1)[:, None]  # ε(k − k1), → 1 as U → 0
    # ε(k4 − k) written as ε(k4 − k3) + ε(k3 − k) without cancellation near k3
    p4 = w.s4[:, None] + w.eps[:, None] * half[:, None] * (1.0 - np.sin(th))
    root = np.sqrt(np.abs(p1 * p4))  # p4 < 0 only for τ > 1/4, where these nodes are unused
    wt = wth / root
    s = half[:, None] * np.cos(th) * root  # √(κ² − k²)
    return k, wt, s


def _layout(w: _Waves, opts: FarFieldOptions, k_far: float = math.inf, cut=None):
    """All k-nodes of every condition: k, weight (sign of the range included), √(κ²−k²), subtracted?

    Slots: [finite range k2..k3 | range 1: −∞..k1 | range 4: k4..∞ (τ < 1/4) or 2: k2..∞ (τ > 1/4)];
    unused slots get weight 0. Also the tail wave numbers ν of slots 1 and 2 (NaN when no tail).
    Where ``cut`` (n,) bool (the cut-off treatment of that condition; default: ``end_treatment="cutoff"``)
    the semi-infinite ranges stop at |k| = k_c, carry the full integrand and no Fourier tail. A semi-infinite
    range that starts beyond ``k_far`` (U → 0, where
    k1 → −∞ and k4 → ∞) is dropped: the piecewise-quadratic Q has no content there.
    """
    if cut is None:
        cut = np.full(w.K.shape, opts.end_treatment == "cutoff")
    with np.errstate(all="ignore"):  # unused slots are computed on dummy values and then masked
        return _layout_unguarded(w, opts, k_far, np.asarray(cut, dtype=bool))


def _layout_unguarded(w: _Waves, opts: FarFieldOptions, k_far: float, cut):
    zero = w.eps == 0.0
    below = (w.tau < 0.25) | zero
    with np.errstate(divide="ignore"):
        far1 = zero | ((1.0 + 2.0 * w.tau + w.s1) / (2.0 * w.eps) > k_far)  # |k1| beyond k_far
        far4 = zero | (below & ((1.0 - 2.0 * w.tau + w.s4) / (2.0 * w.eps) > k_far))  # k4 beyond k_far
    kf, wf, sf = _finite_nodes(w, opts)
    wf = np.where(below[:, None], wf, 0.0)
    kf = np.where(below[:, None], kf, 0.0)
    sf = np.where(below[:, None], sf, 1.0)
    eps_safe = np.where(zero, 1.0, w.eps)
    ws = _Waves(w.K, w.tau, eps_safe, w.k0, w.beta)
    k1, k2 = ws.k1, ws.k2
    k3, k4 = ws.k3, ws.k4
    kc_a = opts.cutoff_kL / 2.0  # k_c·a with a = L/2 (the scale of these wave numbers)
    b = np.where(below, k4, k2)
    a = np.where(below, k3, k1)
    spanA = np.where(cut, kc_a + k1, opts.k_span)  # cut: |k| from |k1| up to k_c
    spanB = np.where(cut, kc_a - b, opts.k_span)
    kA, wA, sA = _semi_nodes(k1, k2, -1.0, -1.0, ws, opts, span=spanA)  # (153), (205)-(206)
    wA = -wA  # the range −∞..k1 enters with a minus sign (146)
    # on range 4 the two roots k3, k4 merge as τ → 1/4−: grade the panels from k4 on the scale k4 − k3
    kB4, wB4, sB4 = _semi_nodes(b, a, 1.0, 1.0, ws, opts, focus=np.zeros_like(b), width=0.5 * np.abs(b - a),
                                span=spanB)  # (155), (218)-(219)
    # on range 2, κ − k = ε[(k − kc)² + γ²] nearly vanishes at kc = (1 − 2τ)/(2ε) as τ → 1/4+
    kc = (1.0 - 2.0 * ws.tau) / (2.0 * ws.eps)
    gam = np.sqrt(np.clip(4.0 * ws.tau - 1.0, 0.0, None)) / (2.0 * ws.eps)
    kB2, wB2, sB2 = _semi_nodes(b, a, 1.0, -1.0, ws, opts, focus=np.clip(kc - b, 0.0, None), width=gam,
                                span=spanB)  # (156), (226)-(227)
    kB = np.where(below[:, None], kB4, kB2)
    wB = np.where(below[:, None], wB4, wB2)
    sB = np.where(below[:, None], sB4, sB2)
    zA, zB = far1[:, None], far4[:, None]
    wA, wB = np.where(zA, 0.0, np.nan_to_num(wA)), np.where(zB, 0.0, np.nan_to_num(wB))
    kA, kB = np.where(zA, 0.0, kA), np.where(zB, 0.0, kB)
    sA, sB = np.where(zA, 1.0, sA), np.where(zB, 1.0, sB)
    k = np.concatenate([kf, kA, kB], axis=1)
    wt = np.concatenate([wf, wA, wB], axis=1)
    s = np.concatenate([sf, sA, sB], axis=1)
    sub = np.concatenate([np.zeros(kf.shape, bool), np.repeat(~cut[:, None], kA.shape[1] + kB.shape[1], axis=1)],
                         axis=1)  # (n, n_k)
    nu = np.stack([np.where(far1 | cut, np.nan, k1), np.where(far4 | cut, np.nan, b)], axis=1)  # (n, 2)
    return k, wt, s, sub, nu
