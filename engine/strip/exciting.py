"""Wave exciting forces about O by three methods computed together, seed 001 (64)-(82).

``E_j = E_j^FK + E_j^SC`` (64). Froude-Krylov (65)-(68) integrates the incident wave exactly on each
panel (Gauss-Legendre, the integrals (42)-(44)) and keeps the z·n1 term of n5 = z n1 − x n3 (68) so the
long-wave pitch moment matches the restoring moment (87). The scattering part
``E_j^SC/(ρ g ζ_a) = (ω/ω0) ∫ e^{iℓx} S_j(x) dx`` (70) takes ``S_j`` from

- ``"exact"``: the direct diffraction potential φ7 (71);
- ``"nsm"``: φ7 ≈ k0 c_β e^{−k0 z_s}(i cosβ φ1 + i sinβ φ2 + φ3) (72)-(76), with c_β of (27) and
  z_s = A/B: Fig. 6's "CONVENTIONAL NSM" column;
- ``"stf"``: Green's theorem, ``S_j = ∫ φ_j⁻ ∂φ7/∂n ds`` (79)-(82).

Per unit wave amplitude, dimensional (N/m, N·m/m); arrays lead with the flattened conditions n_c.
"""

from __future__ import annotations

import numpy as np

from .encounter import u_over_iomega
from .sections import SectionData

METHODS = ("exact", "nsm", "stf")


def _wave_panel_integrals(sec: SectionData, k0: np.ndarray, beta: np.ndarray):
    """Panel integrals of the incident wave's even/odd parts, seed 001 (42)-(44), (81).

    Returns dict of (n_c, n_sec, N) real arrays: fC = ∫ e^{−k0 z} cos(k0 y sinβ) ds, fS (sin), and the
    first moments hC, hS (× z) and gS (× y).
    """
    kz = k0[:, None, None, None]
    ky = (k0 * np.sin(beta))[:, None, None, None]
    e0 = np.exp(-kz * sec.zq) * sec.wq  # (n_c, n_sec, N, q)
    c, s = np.cos(ky * sec.yq), np.sin(ky * sec.yq)
    eC, eS = e0 * c, e0 * s
    return {
        "fC": eC.sum(-1), "fS": eS.sum(-1),
        "hC": (eC * sec.zq).sum(-1), "hS": (eS * sec.zq).sum(-1), "gS": (eS * sec.yq).sum(-1),
    }


def distinct_waves(k0: np.ndarray, beta: np.ndarray):
    """The incident waves as the panel integrals see them, (k0, k0 sin β), once each: (first (n_u,), inv (n_c,)).

    Speeds share a wave, and so do headings β and 180° − β where sin β has the same bits; rows are compared
    bit for bit, so each condition gets exactly the values of its own evaluation.
    """
    k0 = np.asarray(k0, dtype=float)
    rows = np.ascontiguousarray(np.stack([k0, k0 * np.sin(beta)], axis=1)).view(np.int64)
    _, first, inv = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    return first, np.asarray(inv).ravel()


def wave_integrals_by_condition(sec: SectionData, k0: np.ndarray, beta: np.ndarray):
    """:func:`_wave_panel_integrals` of every condition, each distinct wave once (:func:`distinct_waves`):
    a function of condition indices returning their dict of (n, n_sec, N) arrays."""
    first, inv = distinct_waves(k0, beta)
    w = _wave_panel_integrals(sec, np.asarray(k0, dtype=float)[first], np.asarray(beta, dtype=float)[first])
    return lambda idx: {key: v[inv[idx]] for key, v in w.items()}


def _along_x(S: np.ndarray, sec: SectionData, k0: np.ndarray, beta: np.ndarray) -> np.ndarray:
    """``∫ e^{iℓx} S_j(x) dx`` by Simpson's rule, ℓ = −k0 cosβ (4). S: (n_c, n_sec, n_j) -> (n_c, n_j)."""
    ell = -k0 * np.cos(beta)
    ph = np.exp(1j * ell[:, None] * sec.x[None, :]) * sec.wx[None, :]  # (n_c, n_sec)
    return np.einsum("cs,csj->cj", ph, S)


def _n1_parts(sec: SectionData, w) -> np.ndarray:
    """Per-section n1 terms of (68): surge n1, the z·n1 of pitch, the −y·n1 of yaw; (n_c, n_sec, 3)."""
    return np.stack([2.0 * np.sum(sec.nx * w["fC"], -1), 2.0 * np.sum(sec.nx * w["hC"], -1),
                     2j * np.sum(sec.nx * w["gS"], -1)], -1)


def froude_krylov(sec: SectionData, k0, beta, rho: float, g: float, wave=None) -> np.ndarray:
    """Froude-Krylov force about O per unit wave amplitude, seed 001 (65)-(68): complex (n_c, 6)."""
    w = _wave_panel_integrals(sec, k0, beta) if wave is None else wave
    x = sec.x[None, :]
    n1 = _n1_parts(sec, w)
    F = np.zeros(w["fC"].shape[:2] + (6,), dtype=complex)  # (n_c, n_sec, 6)
    F[..., 0] = n1[..., 0]
    F[..., 2] = 2.0 * np.sum(sec.nz * w["fC"], -1)
    F[..., 4] = n1[..., 1] - x * F[..., 2]  # z n1 − x n3 (68)
    F[..., 1] = -2j * np.sum(sec.ny * w["fS"], -1)
    F[..., 3] = -2j * np.sum(sec.nz * w["gS"] - sec.ny * w["hS"], -1)  # y n3 − z n2
    F[..., 5] = x * F[..., 1] + n1[..., 2]  # x n2 − y n1
    return rho * g * _along_x(F, sec, k0, beta)


def froude_krylov_n1_sections(sec: SectionData, k0, beta, rho: float, g: float, wave=None) -> np.ndarray:
    """The n1 parts of the strip Froude-Krylov sum (68): surge, z·n1 of pitch, −y·n1 of yaw; (n_c, 3)."""
    w = _wave_panel_integrals(sec, k0, beta) if wave is None else wave
    return rho * g * _along_x(_n1_parts(sec, w), sec, k0, beta)


def _phi1(u: np.ndarray) -> np.ndarray:
    """(1 − e^{−u})/u, 1 at u = 0 (no cancellation)."""
    us = np.where(u > 0, u, 1.0)
    return np.where(u > 0, -np.expm1(-us) / us, 1.0)


def _phi2(u: np.ndarray) -> np.ndarray:
    """(1 − (1 + u) e^{−u})/u², by its series Σ (−1)ⁿ (n−1) u^{n−2}/n! below u = 0.05."""
    small = u < 0.05
    us = np.where(small, 0.05, u)
    direct = (-np.expm1(-us) - us * np.exp(-us)) / us**2
    series = 0.5 + u * (-1.0 / 3 + u * (1.0 / 8 + u * (-1.0 / 30 + u * (1.0 / 144 - u / 840))))
    return np.where(small, series, direct)


def froude_krylov_n1_closed(sec: SectionData, k0, beta, rho: float, g: float) -> np.ndarray:
    """The n1 parts of the Froude-Krylov force on the CLOSED body (sections and end walls): (n_c, 3).

    By Gauss's theorem on the hull volume V (n1 = 0 on the waterplane), with φ0 of (4):
    ∬_{S_B + walls} φ0 (n1, z n1, −y n1) dS = ∭_V ∂/∂x [φ0 (1, z, −y)] dV = iℓ ∫ e^{iℓx} ∬_{A(x)} φ0 (1, z, −y) dA dx,
    so surge → 0 and ∬ x n1 dS → ∇, ∬ x z n1 dS → ∇·OB as k0 → 0 exactly (the long-wave limits
    need these, seed 001 (87)). Each section area integral is turned into one over the panels by Gauss's
    theorem in the section plane, ∬_A ∂F/∂z dA = ∮ F n_z ds (F = 0 on the waterline, n_z = 0 on the
    centre plane), with F = z φ₁(k0 z) and z² φ₂(k0 z) (the z-antiderivatives of e^{−k0 z}, z e^{−k0 z}
    from z = 0), evaluated on the panels' Gauss points.
    """
    first, inv = distinct_waves(k0, beta)  # the area integrals A once per distinct (k0, k0 sin β)
    kz = k0[first][:, None, None, None]
    ky = (k0 * np.sin(beta))[first][:, None, None, None]
    z, y = sec.zq[None], sec.yq[None]  # (1, n_sec, N, q)
    u = kz * z  # (n_u, n_sec, N, q)
    w = 2.0 * sec.wq * sec.nz[..., None]  # both halves, n_z ds
    f1 = z * _phi1(u) * w
    f2 = z * z * _phi2(u) * w
    c, s = np.cos(ky * y), np.sin(ky * y)
    A = np.stack([(f1 * c).sum((-1, -2)), (f2 * c).sum((-1, -2)), 1j * (f1 * s * y).sum((-1, -2))], -1)[inv]
    ell = -k0 * np.cos(beta)
    ph = 1j * ell[:, None] * np.exp(1j * ell[:, None] * sec.x[None, :]) * sec.wx[None, :]  # (n_c, n_sec)
    return rho * g * np.einsum("cs,csj->cj", ph, A)


def _froude_krylov_n1_closed_fan(vol, wx: np.ndarray, k0, beta, rho: float, g: float) -> np.ndarray:
    """:func:`froude_krylov_n1_closed` by a fan quadrature of the section areas (check, tests)."""
    kz = k0[:, None, None]
    ky = (k0 * np.sin(beta))[:, None, None]
    e0 = 2.0 * np.exp(-kz * vol.zq[None]) * vol.wq[None]  # (n_c, n_sec, n_q), both halves
    c, s = e0 * np.cos(ky * vol.yq[None]), e0 * np.sin(ky * vol.yq[None])
    A = np.stack([c.sum(-1), (c * vol.zq[None]).sum(-1), 1j * (s * vol.yq[None]).sum(-1)], -1)
    ell = -k0 * np.cos(beta)
    ph = 1j * ell[:, None] * np.exp(1j * ell[:, None] * vol.x[None, :]) * wx[None, :]
    return rho * g * np.einsum("cs,csj->cj", ph, A)


def _finish(S13, S24, sec, k0, beta, omega, omega0, U, rho, g, ends=None):
    """Assemble S_j (n_c, n_sec, 6) from the 1,3 and 2,4 parts with n5⁻, n6⁻ of (53); integrate (70).

    ends: None (seed 001: closed ends) or (station indices, outward signs) of immersed end sections,
    whose end terms of the integration by parts in (69) are added (see :func:`end_term_scattering`).
    """
    s = u_over_iomega(U, omega)  # (n_c,)
    xp = sec.x[None, :] + s[:, None]  # x + U/iω
    S = np.zeros(S13.shape[:2] + (6,), dtype=complex)
    S[..., 0], S[..., 2] = S13[..., 0], S13[..., 1]
    S[..., 1], S[..., 3] = S24[..., 0], S24[..., 1]
    S[..., 4] = -xp * S13[..., 1]
    S[..., 5] = xp * S24[..., 0]
    E = _along_x(S, sec, k0, beta)
    if ends is not None and len(ends[0]):
        E = E + end_term_scattering(S13, S24, sec, k0, beta, s, *ends)
    return rho * g * (omega / omega0)[:, None] * E


def end_term_scattering(S13, S24, sec, k0, beta, s, index, sign) -> np.ndarray:
    """End terms of the integration by parts in seed 001 (69) at immersed end sections: (n_c, 6).

    ∬ n_j (1 − (U/iω)∂/∂x) φ7 dS = ∬ φ7 n_j⁻ dS − (U/iω) [e^{iℓx} ∫ φ7 n_j ds]_{x_A}^{x_F}, with
    n5 = −x n3, n6 = +x n2 at the end station (seed 001 (16)); the bracket is Σ_ends sign·(…), sign
    the outward n_x of the end (−1 aft, +1 forward). It vanishes where the end section has no area.
    Returns the bracket term per ρ g (ω/ω0), to be added to ∫ e^{iℓx} S_j dx.
    """
    index = np.asarray(index, int)
    xe = sec.x[index]  # (n_end,)
    St = np.zeros(S13.shape[:1] + (index.size, 6), dtype=complex)  # (n_c, n_end, 6)
    St[..., 0], St[..., 2] = S13[:, index, 0], S13[:, index, 1]
    St[..., 1], St[..., 3] = S24[:, index, 0], S24[:, index, 1]
    St[..., 4] = -xe * S13[:, index, 1]
    St[..., 5] = xe * S24[:, index, 0]
    ph = np.exp(1j * (-k0 * np.cos(beta))[:, None] * xe[None, :]) * np.asarray(sign, float)[None, :]
    return -s[:, None] * np.einsum("ce,cej->cj", ph, St)


def scattering_exact(sec, phi7c, phi7s, k0, beta, omega, omega0, U, rho, g, ends=None):
    """Scattering force from the direct diffraction solution, seed 001 (69)-(71): (n_c, 6).

    phi7c, phi7s: (n_c, n_sec, N) even/odd parts of φ7 (23)-(24) on the starboard panels.
    """
    S13 = 2.0 * np.stack([np.sum(phi7c * sec.nx * sec.ds, -1), np.sum(phi7c * sec.nz * sec.ds, -1)], -1)
    S24 = 2.0 * np.stack([np.sum(phi7s * sec.ny * sec.ds, -1), np.sum(phi7s * sec.n4 * sec.ds, -1)], -1)
    return _finish(S13, S24, sec, k0, beta, omega, omega0, U, rho, g, ends)


def nsm_factor(sec: SectionData, k0, beta) -> np.ndarray:
    """``k0 c_β e^{−k0 z_s}`` of seed 001 (26)-(27), (n_c, n_sec): the 2D solver's NSM factor on these sections."""
    from ..bem2d.kochin import nsm_factor as factor  # the one definition (also behind kochin7_nsm)

    return factor(k0, beta, sec.b, sec.area)


def scattering_nsm(sec, P, k0, beta, omega, omega0, U, rho, g, ends=None):
    """Scattering force of the NSM approximation, seed 001 (72)-(76): (n_c, 6).

    P: (n_c, n_sec, 4, 4) = ∫ φ_k n_j ds over the whole contour (= −Q/ρ of radiation.py).
    """
    f = nsm_factor(sec, k0, beta)
    c1, c2 = (1j * np.cos(beta))[:, None], (1j * np.sin(beta))[:, None]  # c3 = 1 (73)
    S13 = np.stack([f * (c1 * P[..., 0, 0] + P[..., 0, 2]), f * (c1 * P[..., 2, 0] + P[..., 2, 2])], -1)
    S24 = np.stack([f * c2 * P[..., 1, 1], f * c2 * P[..., 3, 1]], -1)
    return _finish(S13, S24, sec, k0, beta, omega, omega0, U, rho, g, ends)


def scattering_stf(sec, phi, k0, beta, omega, omega0, U, rho, g, wave=None, ends=None):
    """Scattering force by the STF method, seed 001 (77)-(82): (n_c, 6).

    phi: (n_c, n_sec, 4, N) radiation potentials; ∂φ7/∂n of (24) is integrated on each panel.
    """
    w = _wave_panel_integrals(sec, k0, beta) if wave is None else wave
    sb = np.sin(beta)[:, None, None]
    nzt = sec.nz[None] + 1j * sec.nx[None] * np.cos(beta)[:, None, None]  # ñ_z (22)
    k = k0[:, None, None]
    dC = k * (sec.ny * sb * w["fS"] + nzt * w["fC"])  # ∫ ∂φ7^C/∂n ds per panel (24), (82)
    dS = 1j * k * (sec.ny * sb * w["fC"] - nzt * w["fS"])
    S13 = 2.0 * np.stack([np.sum(phi[:, :, 0] * dC, -1), np.sum(phi[:, :, 2] * dC, -1)], -1)
    S24 = 2.0 * np.stack([np.sum(phi[:, :, 1] * dS, -1), np.sum(phi[:, :, 3] * dS, -1)], -1)
    return _finish(S13, S24, sec, k0, beta, omega, omega0, U, rho, g, ends)


def froude_krylov_end_walls(walls, k0, beta, rho: float, g: float) -> np.ndarray:
    """Froude-Krylov force on flat immersed end walls (not part of seed 001's strip sum): (n_c, 6).

    On a wall with outward n = (σ, 0, 0): n1 = σ, n5 = z σ, n6 = −y σ, the others zero, so with
    φ0 of (4) E1 = ρg σ e^{iℓx}∬e^{−k0z}cos(k0 y sinβ) dA, E5 the same with z, E6 = iρg σ e^{iℓx}∬ y
    e^{−k0z} sin(k0 y sinβ) dA. Added to the strip FK it gives the closed-body FK (long-wave surge → 0
    in beam seas, pitch consistent with GM_L at a transom).
    """
    out = np.zeros((k0.size, 6), dtype=complex)
    if walls.x.size == 0:
        return out
    kz = k0[:, None, None]
    ky = (k0 * np.sin(beta))[:, None, None]
    e0 = np.exp(-kz * walls.zq[None]) * walls.wq[None]  # (n_c, n_end, n_q)
    c = 2.0 * e0 * np.cos(ky * walls.yq[None])  # both halves: even integrands doubled
    s = 2.0 * e0 * np.sin(ky * walls.yq[None])
    ph = np.exp(1j * (-k0 * np.cos(beta))[:, None] * walls.x[None, :]) * walls.sign[None, :]  # (n_c, n_end)
    out[:, 0] = np.sum(ph * c.sum(-1), -1)
    out[:, 4] = np.sum(ph * (c * walls.zq[None]).sum(-1), -1)
    out[:, 5] = 1j * np.sum(ph * (s * walls.yq[None]).sum(-1), -1)
    return rho * g * out
