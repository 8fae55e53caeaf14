"""3D Kochin functions of the strip synthesis: seed 001 §6.2, (132)-(140).

The 3D singularity strengths along x are built from the 2D Kochin functions of every section:
source Q(x) (symmetric waves) and doublet M(x) (antisymmetric waves),

    Q = σ7 e^{iℓx} − (ωω0/g) [X1 σ1 + X3 σ3 − X5 (x − U/iω) σ3]          (134), (136), (138)
    M = μ7 e^{iℓx} − (ωω0/g) [X2 μ2 + X4 μ4 + X6 (x − U/iω) μ2]

with ℓ = −k0 cos β (4) and the motions X_j/ζa about O; the fixed body keeps the diffraction terms only.
Then C(k) = ∫ Q e^{ikx} dx, Ŝ(k) = ∫ M e^{ikx} dx (139), C'(k) = ∫ ixQ e^{ikx} dx, Ŝ'(k) likewise (150),
by the Simpson rule extended to e^{ikx} (:mod:`engine.farfield.simpson`): for the diffraction part the
rule interpolates σ7, μ7 and carries e^{i(k+ℓ)x} exactly.

Lengths: x is made non-dimensional by ``a`` (L/2, or the largest |x| if a station lies beyond L/2) and k
by 1/a, as in seed 001 (139); Q and M keep their dimensional values (dimensionless for the diffraction),
so the dimensional C(k) is ``a`` times the value returned here.
"""

from __future__ import annotations

import numpy as np

from ..errors import Problems
from .inputs import KochinInputs
from .simpson import SMALL_KH, Panels

METHODS = ("exact", "nsm")
MOTIONS = ("free", "fixed")


def length_scale(inputs: KochinInputs) -> float:
    """The half length ``a`` used to scale x to [−1, 1]: L/2 unless a station lies beyond it."""
    x = np.asarray(inputs.x, dtype=float)
    return float(max(0.5 * inputs.L, np.max(np.abs(x)) * (1.0 + 1e-12)))


def check_choice(method: str, motion: str) -> None:
    p = Problems()
    if method not in METHODS:
        p.add("method", method, f"one of {METHODS}")
    if motion not in MOTIONS:
        p.add("motion", motion, f"one of {MOTIONS}")
    p.raise_if_any()


def end_window(x, taper: float, span=None) -> np.ndarray:
    """(n_x,) window that is 1 except within ``taper`` (a length, m) of either end of ``span``,
    where it rises as sin² from 0 at the end: the tails' assumption Q(±1) = 0 of (162) then holds."""
    x = np.asarray(x, dtype=float)
    lo, hi = (x[0], x[-1]) if span is None else span
    d = np.minimum(x - lo, hi - x)
    return np.where(d < taper, np.sin(0.5 * np.pi * np.clip(d, 0.0, None) / taper) ** 2, 1.0)


def strength_parts(inputs: KochinInputs, method: str = "exact"):
    """The two parts of Q, M: the diffraction strengths σ7, μ7 *without* e^{iℓx} and the radiation part
    −(ωω0/g) Σ X_j (…) of the free body, each (n_cond, n_x) complex; and ℓ (n_cond,) in 1/m.

    Q = σ7 e^{iℓx} + Q_rad, M = μ7 e^{iℓx} + M_rad (134)-(138); keeping e^{iℓx} apart lets the Simpson
    rule carry it exactly (the 3D integral of σ7 e^{iℓx} e^{ikx} is that of σ7 at k + ℓ).
    """
    check_choice(method, "free")
    x = np.asarray(inputs.x, dtype=float)  # (n_x,) m
    ell = -inputs.k0 * np.cos(inputs.beta)  # (4)
    dif = inputs.kochin_dif_exact if method == "exact" else inputs.kochin_dif_nsm  # (n_cond, n_x, 2)
    X = inputs.motions_exact if method == "exact" else inputs.motions_nsm  # (n_cond, 6) about O
    omega = np.asarray(inputs.omega, dtype=float)
    fac = (omega * inputs.omega0 / inputs.g)[:, None]  # ωω0/g, (137)
    s1, m2, s3, m4 = (inputs.kochin_rad[..., j] for j in range(4))
    # ω = 0 (Note 1 (N.4)) is a failed condition, NaN throughout: its U/(iω) must not warn
    with np.errstate(divide="ignore", invalid="ignore"):
        lever = x[None, :] - (inputs.U / (1j * omega))[:, None]  # x − U/(iω), (134)
        q_rad = -fac * (X[:, 0:1] * s1 + X[:, 2:3] * s3 - X[:, 4:5] * lever * s3)  # (134), (138)
        m_rad = -fac * (X[:, 1:2] * m2 + X[:, 3:4] * m4 + X[:, 5:6] * lever * m2)
    return dif[..., 0], dif[..., 1], q_rad, m_rad, ell


def source_strengths(inputs: KochinInputs, method: str = "exact", motion: str = "free"):
    """Q, M: (n_cond, n_x) complex, seed 001 (134)-(140) with the motions of ``method`` about O."""
    check_choice(method, motion)
    s7, m7, q_rad, m_rad, ell = strength_parts(inputs, method)
    phase = np.exp(1j * ell[:, None] * np.asarray(inputs.x, dtype=float)[None, :])  # e^{iℓx} (136)
    Q, M = s7 * phase, m7 * phase
    if motion == "free":
        Q, M = Q + q_rad, M + m_rad
    return Q, M


class KochinEvaluator:
    """C, Ŝ, C', Ŝ' at any non-dimensional k for stacks of (Q, M) on fixed stations (vectorised)."""

    def __init__(self, x_nd):
        self.x = np.asarray(x_nd, dtype=float)
        self.panels = Panels(self.x)

    def coefficients(self, Q, M):
        """Panel coefficients of [Q, M, ixQ, ixM]: (…, 4, P, 3)."""
        ix = 1j * self.x
        y = np.stack([Q, M, ix * Q, ix * M], axis=-2)  # (…, 4, n_x)
        return self.panels.coefficients(y)

    def switch(self, coef):
        """The panel-end jumps D of ``coef`` (n_cond, …, 4, n_b, 3) (:meth:`Panels.jumps`) and k_sw (n_cond,):
        below k_sw :meth:`evaluate` uses the per-panel moments; coef (n_cond, …, 4, P, 3).

        The panel-end form's round-off is ≈ 2e-16 (Σ|D2|/|k|³ + Σ|D1|/k²) against the result's scale
        Σ|c0|·H; k_sw keeps it below ~1e-13, taken over every function in ``coef``.
        """
        cf = coef.reshape(coef.shape[0], -1, self.panels.H.size, 3)  # (n, F, P, 3)
        D = self.panels.jumps(cf)
        return D.reshape(coef.shape[:-2] + D.shape[-2:]), self._switch(cf, D)

    def _switch(self, cf, D):
        pan = self.panels
        scale = np.einsum("nfp,p->nf", np.abs(cf[..., 0]), pan.H).max(axis=1)  # (n,)
        d2 = np.abs(D[..., 2]).sum(axis=-1).max(axis=1)
        d1 = np.abs(D[..., 1]).sum(axis=-1).max(axis=1)
        with np.errstate(divide="ignore", invalid="ignore"):
            k_sw = np.maximum((2.2e-3 * d2 / scale) ** (1 / 3), (2.2e-3 * d1 / scale) ** 0.5)  # 2.2e-16 / 1e-13
        return np.where(np.isfinite(k_sw), np.minimum(k_sw, SMALL_KH / pan.H.min()), SMALL_KH / pan.H.min())

    def evaluate(self, coef, k, k_sw=None, jumps=None):
        """[C, Ŝ, C', Ŝ'] at k: coef (n_cond, …, 4, P, 3), k (n_cond, n_k) → (n_cond, …, 4, n_k).

        The panel-end form of :meth:`Panels.jumps` (one exponential per panel end and a matrix product)
        is used except at |k| < k_sw, where its 1/k³ terms would cancel to more than ~1e-13 of the
        result: there the per-panel moments with their Taylor branch (A.12)-(A.16). ``k_sw`` (n_cond,):
        :meth:`switch` of a larger set of coefficients that this is a part of (None: of ``coef``), so that
        a part evaluates to the same bits as it does within the whole; ``jumps``: :meth:`switch`'s D of
        ``coef`` itself (they do not depend on k), or None to compute them.
        """
        pan = self.panels
        n, n_k = k.shape
        lead = coef.shape[1:-2]  # (…, 4)
        cf = coef.reshape(n, -1, pan.H.size, 3)  # (n, F, P, 3)
        F = cf.shape[1]
        D = pan.jumps(cf) if jumps is None else jumps.reshape(n, F, -1, 3)  # (n, F, n_b, 3)
        if k_sw is None:
            k_sw = self._switch(cf, D)
        small = np.abs(k) < k_sw[:, None]  # (n, n_k)
        ks = np.where(small, 1.0, k)
        Dt = np.ascontiguousarray(np.moveaxis(D, 3, 1)).reshape(n, 3 * F, pan.boundaries.size)  # (n, 3F, n_b)
        out = _panel_end_sums(Dt, np.ascontiguousarray(ks, dtype=float), pan.boundaries)  # (n, F, n_k)
        ci, qi = np.nonzero(small)  # the small-|k| nodes: their condition and node
        if ci.size:
            mom = pan.moments(k[ci, qi]).reshape(ci.size, -1, 1)  # (n_small, P·3, 1)
            res = _stacked_matmul(cf.reshape(n, F, -1)[ci], mom)  # (n_small, F, 1)
            out[ci, :, qi] = res[..., 0]
        return out.reshape((n,) + lead + (n_k,))


def _stacked_matmul(a, b):
    """a[i] @ b[i] for each i, not by BLAS: on the shared, oversubscribed machine multi-threaded OpenBLAS
    took 1-400 ms (median 380 ms) for a product einsum does in a steady 15 ms (benchmarks/farfield.md); the
    compiled single-thread loop (engine/_native.c, else engine.farfield._matmul's numba) does it in about a
    fifth of einsum's time (benchmarks/profile.md), with einsum as the fallback where neither is there."""
    from .. import native

    a = np.ascontiguousarray(a, dtype=complex)
    b = np.ascontiguousarray(b, dtype=complex)
    out = np.empty((a.shape[0], a.shape[1], b.shape[2]), dtype=complex)
    so = native.lib()
    if so is not None:
        so.seasheet_stacked_matmul(native.ptr(a), native.ptr(b), native.ptr(out), a.shape[0], a.shape[1], a.shape[2],
                                   b.shape[2])
        return out
    try:
        from ._matmul import stacked_matmul
    except ImportError:  # pragma: no cover - no numba: numpy's einsum loop
        return np.einsum("nij,njk->nik", a, b)
    return stacked_matmul(a, b, out)


def _panel_end_sums(Dt, k, b):
    """Σ_j (−1)^j G_j/(ik)^{j+1} with G_j[f] = Σ_b Dt[:, jF + f, b] e^{ik b}: (n, F, n_k) for Dt (n, 3F, n_b), k (n, n_k).

    One compiled pass per node (engine/_native.c, else engine.farfield._matmul's numba: the same loop, the same
    bits), e^{ikb} by a running product on equally spaced ends; without either, numpy's exponential grid and
    products (the same sums, other round-off).
    """
    from .. import native

    n, R, nb = Dt.shape
    F, nk = R // 3, k.shape[1]
    d = np.diff(b)
    uniform = b.size > 2 and bool(np.allclose(d, d[0], rtol=1e-12, atol=0.0))
    out = np.empty((n, F, nk), dtype=complex)
    so = native.lib()
    if so is not None:
        if so.seasheet_kochin_ends(native.ptr(Dt), native.ptr(k), native.ptr(b), native.ptr(out), n, F, nb, nk,
                                   int(uniform), float(d[0])):
            raise MemoryError("the far field's Kochin sums could not allocate their work buffer")
        return out
    try:
        from ._matmul import kochin_ends
    except ImportError:  # pragma: no cover - no numba: numpy's grid and products
        G = _stacked_matmul(Dt, _exp_grid(k, b))  # (n, 3F, n_k)
        r = (1.0 / (1j * k))[:, None, :]  # 1/(ik): (n, 1, n_k)
        return ((G[:, 2 * F:] * r - G[:, F:2 * F]) * r + G[:, :F]) * r
    return kochin_ends(Dt, k, np.ascontiguousarray(b, dtype=float), out, uniform, float(d[0]))


def _exp_grid(k, b):
    """e^{ik b_j}: (n, n_b, n_k) for k (n, n_k); by a running product when the b_j are equally spaced."""
    d = np.diff(b)
    if b.size > 2 and np.allclose(d, d[0], rtol=1e-12, atol=0.0):
        E = np.empty((k.shape[0], b.size, k.shape[1]), dtype=complex)
        E[:, 0] = np.exp(1j * k * b[0])
        E[:, 1:] = np.exp(1j * k * d[0])[:, None, :]
        return np.cumprod(E, axis=1)  # rounding grows like n_b·eps: negligible for n_b ≲ 10^3
    return np.exp(1j * k[:, None, :] * b[None, :, None])


def kochin_functions(inputs: KochinInputs, k, method: str = "exact", motion: str = "free"):
    """Dimensional 3D Kochin functions (139), (150) at wave numbers k (1/m), for every condition.

    The diffraction part is Simpson's rule extended to e^{i(k+ℓ)x} on σ7, μ7 (the incident-wave phase
    carried exactly), the radiation part the same rule at k. Returns C, Ŝ, C', Ŝ', each (n_cond, n_k)
    complex: C, Ŝ in m, C', Ŝ' in m² (Ŝ without the factor √(1 − k²/κ²) of (139)).
    """
    check_choice(method, motion)
    a = length_scale(inputs)
    s7, m7, q_rad, m_rad, ell = strength_parts(inputs, method)
    ev = KochinEvaluator(np.asarray(inputs.x, dtype=float) / a)
    k = np.atleast_1d(np.asarray(k, dtype=float))
    knd = np.broadcast_to(k * a, (s7.shape[0], k.size))
    out = ev.evaluate(ev.coefficients(s7, m7), knd + (ell * a)[:, None])  # (n_cond, 4, n_k)
    if motion == "free":
        out = out + ev.evaluate(ev.coefficients(q_rad, m_rad), knd)
    return out[:, 0] * a, out[:, 1] * a, out[:, 2] * a**2, out[:, 3] * a**2
