"""Froude-Krylov heave force and pitch moment under seed 000's assumptions (derived: docs/formulas.md).

Seed 000 quotes its FK closed forms from an earlier report we do not have; these are re-derived with
the assumptions its scattering force (4.7)-(4.11) uses: the Smith factor at the equivalent draught
d·C_vp and the beam-wise factor (2/k̄_w)·sin(k̄_w/2), over one of two waterline breadth distributions
centred at the LCF: the rectangle (4.9) of area B·L·C_w ((F5), (F6)), or the power-law waterline (2.4)
that seed 000 uses for A33 and A55 ((F7)-(F12), the default of ``solve_formulas``). Frame: seed 000
(x from G forward, z up, per unit upward elevation at G).
"""

from __future__ import annotations

import functools

import numpy as np
from scipy.special import roots_jacobi

# The waterline breadth distributions of the FK forms (solve_formulas' ``waterplane``).
WATERPLANES = ("power-law", "rectangle")


def _sin_over(t):
    """sin(t)/t with the value 1 at t = 0."""
    t = np.asarray(t, dtype=float)
    zero = t == 0.0
    return np.where(zero, 1.0, np.sin(t) / np.where(zero, 1.0, t))


def beam_factor(kw):
    """(2/k̄_w)·sin(k̄_w/2), k̄_w = kB sin β: the beam-wise integral of the wave, seed 000 (4.6); 1 at 0."""
    return _sin_over(0.5 * np.asarray(kw, dtype=float))


def rect_heave_integral(kl, Cw):
    """∫ B̄_w^Rec e^{−i k̄_l x̄} dx̄ about the LCF = (2/k̄_l)·sin(C_w k̄_l/2): seed 000 (4.10), docs (F3)."""
    return Cw * _sin_over(0.5 * Cw * np.asarray(kl, dtype=float))


def _j1(t):
    """Spherical Bessel j1(t) = (sin t − t cos t)/t², with its series near 0 (no cancellation)."""
    t = np.asarray(t, dtype=float)
    small = np.abs(t) < 1e-2
    ts = np.where(small, 1.0, t)
    big = (np.sin(ts) - ts * np.cos(ts)) / ts**2
    t2 = t * t
    series = t * (1.0 / 3.0 - t2 / 30.0 + t2 * t2 / 840.0)
    return np.where(small, series, big)


def rect_pitch_bracket(kl, Cw, xf_bar):
    """P = (1/k̄_l){(2/k̄_l + 2i x̄_f) sin(C_w k̄_l/2) − C_w cos(C_w k̄_l/2)}: the bracket of seed 000 (4.11).

    Written as (C_w²/2)·j1(C_w k̄_l/2) + i x̄_f C_w·sinc so that k̄_l → 0 is exact (docs (F4));
    ∫ x̄ B̄_w^Rec e^{−i k̄_l x̄} dx̄ = −i·P·e^{−i k̄_l x̄_f}.
    """
    kl = np.asarray(kl, dtype=float)
    t = 0.5 * Cw * kl
    return 0.5 * Cw**2 * _j1(t) + 1j * xf_bar * rect_heave_integral(kl, Cw)


# Power-law waterline (2.4) about the LCF, ξ = (x − LCF)/L: B̄_w = 1 − (2|ξ|)^n, n = C_w/(1 − C_w).
# Its moments need I_n(a) = ∫_0^1 u^n e^{iau} du (docs (F8)), by Gauss-Jacobi quadrature with the weight
# u^n: exact for polynomials of degree 2N − 1 in u, so for the entire e^{iau} the error falls roughly like
# (|a|/4)^{2N}/(2N)!; N = 40 + |a|max/2 keeps it near 1e-15 (tests/test_formulas_fk_power_law.py against
# mpmath: |a| up to 60, n from 0.6 to 999). For n > JACOBI_MAX_N (C_w > 0.998) the nodes' normalisation
# overflows and the convergent series (F9) is used instead (no cancellation while |a| < n).
JACOBI_MAX_N = 500.0
JACOBI_MIN_NODES = 40


@functools.lru_cache(maxsize=64)
def _jacobi_nodes(n: float, n_nodes: int):
    """(u, w): nodes on [0, 1] and weights with Σ w f(u) ≈ ∫_0^1 u^n f(u) du (Gauss-Jacobi, β = n)."""
    x, w = roots_jacobi(n_nodes, 0.0, n)
    return 0.5 * (1.0 + x), w / w.sum() / (n + 1.0)  # Σw = 2^{n+1}/(n+1): normalised, no 2^{-(n+1)}


def _series_moment(a, n, tol=1e-17, max_terms=2000):
    """I_n(a) = e^{ia}/(n+1)·Σ_m (−ia)^m/((n+2)⋯(n+m+1)): docs (F9), for large n (terms fall while |a| < n)."""
    a = np.asarray(a, dtype=float)
    term = np.ones(a.shape, complex)
    total = term.copy()
    for m in range(1, max_terms):
        term = term * (-1j * a) / (n + m + 1.0)
        total += term
        if np.all(np.abs(term) < tol):
            break
    return np.exp(1j * a) * total / (n + 1.0)


def power_law_moments(a, n):
    """(Re I_n(a), Im I_{n+1}(a)), I_n(a) = ∫_0^1 u^n e^{iau} du, a real (any shape): docs (F8), (F9).

    = (∫_0^1 u^n cos(au) du, ∫_0^1 u^{n+1} sin(au) du). Gauss-Jacobi quadrature with the weight u^n for
    n ≤ JACOBI_MAX_N (nodes: 40 + max|a|/2), the series (F9) above. # a: any shape; two real arrays of it.
    """
    a = np.asarray(a, dtype=float)
    n = float(n)
    if n > JACOBI_MAX_N:
        return _series_moment(a, n).real, _series_moment(a, n + 1.0).imag
    amax = float(np.max(np.abs(a))) if a.size else 0.0
    u, w = _jacobi_nodes(n, JACOBI_MIN_NODES + int(np.ceil(0.5 * amax)))
    au = a[..., None] * u  # (..., n_nodes)
    # einsum, not @: a BLAS call per grid costs more than the sums here
    return np.einsum("...j,j->...", np.cos(au), w), np.einsum("...j,j->...", np.sin(au), w * u)


def power_law_integrals(kl, Cw):
    """(H, M) of the power-law waterline (2.4) about the LCF, κ = k̄_l = kL cos β: docs (F7), (F10).

    H(κ) = ∫ B̄_w(ξ) e^{−iκξ} dξ = sinc(κ/2) − Re I_n(κ/2)           (real, even in κ)
    M(κ) = ∫ ξ B̄_w(ξ) sin(κξ) dξ = ½[j1(κ/2) − Im I_{n+1}(κ/2)]     (real, odd in κ)
    so that ∫ B̄_w e^{−iκξ} dξ = H and ∫ ξ B̄_w e^{−iκξ} dξ = −iM. C_w = 1 (a box) gives the rectangle's
    (F2), (F3) exactly. Long waves: H → C_w, M → κ·I_L/(BL³) with (R4)'s I_L.
    """
    kl = np.asarray(kl, dtype=float)
    if Cw >= 1.0:
        return rect_heave_integral(kl, 1.0), 0.5 * _j1(0.5 * kl)
    half = 0.5 * kl
    cos_n, sin_n1 = power_law_moments(half, Cw / (1.0 - Cw))
    return _sin_over(half) - cos_n, 0.5 * (_j1(half) - sin_n1)


def power_law_pitch_bracket(kl, Cw, xf_bar, moment_scale=1.0):
    """(H, P), P = s·M + i x̄_f H on the power-law waterline (2.4): docs (F11).

    With x̄ from G, ∫ x̄ B̄_w e^{−ik̄_l x̄} dx̄ = −iP·e^{−ik̄_l x̄_f} (unscaled, s = 1), as for the rectangle.

    ``moment_scale`` s multiplies the distribution's odd moment M (its second moment in long waves) so
    that it carries ∇·GM_L (docs (F13)); s = 1 is the waterline (2.4) itself.
    """
    h, m = power_law_integrals(kl, Cw)
    return h, moment_scale * m + 1j * xf_bar * h


def waterplane_factors(k, beta, L, B, d, Cb, Cw, xf, waterplane="rectangle", moment_scale=1.0):
    """(c, H, P): c = e^{−kdC_vp − i k̄_l x̄_f}·(2/k̄_w) sin(k̄_w/2) (F1) and the waterline's H, P.

    ``waterplane="rectangle"``: H, P of the rectangle (4.9), (F2), (F3), shared by the FK forms (F5),
    (F6) and the scattering forms (4.10), (4.11); ``"power-law"``: H, P of the waterline (2.4), (F7),
    (F11), with the odd moment scaled by ``moment_scale`` (F13). # k, beta: broadcast together, e.g.
    (1, n_heading, n_wavelength).
    """
    k = np.asarray(k, dtype=float)
    kl = k * L * np.cos(beta)
    c = np.exp(-k * d * (Cb / Cw) - 1j * kl * (xf / L)) * beam_factor(k * B * np.sin(beta))
    if waterplane == "power-law":
        h, pb = power_law_pitch_bracket(kl, Cw, xf / L, moment_scale)
        return c, h, pb
    return c, rect_heave_integral(kl, Cw), rect_pitch_bracket(kl, Cw, xf / L)


def deficit_at_buoyancy(k, L, d, Cb, Cw, xf, x_bg, e3):
    """ΔE5FK/(ρgζ_aBL²) that moves the Smith factor's depth deficit from the LCF to the LCB: docs (F14).

    The Smith factor e^{−kdC_vp} of (F1) takes the heave force's depth deficit, ρgk∇ to first order in k,
    spread like the waterline and so centred at the LCF; the deficit is ρgk∫S(x)dx, centred at the LCB.
    To first order in kdC_vp the deficit is −kdC_vp·E3FK; moved from the lever x_f to x_BG it changes
    E5 = −∫x f3 dx by −kdC_vp·(x_f − x_BG)·E3FK. xf = LCF − LCG, x_bg = LCB − LCG (0 for a hull at rest),
    both in m; e3 = E3FK/(ρgζ_aBL) (any shape, broadcast with k). Seed 000's frame.
    """
    k = np.asarray(k, dtype=float)
    return -k * d * (Cb / Cw) * ((xf - x_bg) / L) * e3


def froude_krylov(k, beta, L, B, d, Cb, Cw, xf, factors=None, x_bg=None):
    """E3FK/(ρgζ_aBL) and E5FK/(ρgζ_aBL²) in seed 000's frame: docs/formulas.md (F5), (F6), (F12), (F14).

    ``factors`` from :func:`waterplane_factors` choose the waterline (the rectangle (4.9) when None).
    ``x_bg`` = LCB − LCG in m: when given, the depth deficit of the Smith factor acts at the LCB (F14);
    None gives the bare forms (F5), (F6), (F12), whose deficit acts at the LCF.

    k = ω²/g the wave number, beta the heading in rad (180° head), broadcast together,
    # k, beta: (n_speed, n_heading, n_wavelength). xf = LCF − LCG in m. No ω_e/ω factor: the FK
    pressure is exact in x (seed 001 (65)). Pitch: the bottom's −x·n3 part only (no z·n1 term).
    """
    c, h, pb = waterplane_factors(k, beta, L, B, d, Cb, Cw, xf) if factors is None else factors
    e3, e5 = c * h, 1j * c * pb  # (F5), (F6) or (F7), (F12)
    if x_bg is not None and xf != x_bg:
        e5 = e5 + deficit_at_buoyancy(k, L, d, Cb, Cw, xf, x_bg, e3)  # (F14)
    return e3, e5
