"""Heave and pitch scattering forces by the relative-motion assumption: seed 000 section 4.

Frame: seed 000's (x from G forward, z up; per unit upward elevation at G; pitch positive bow down).
k = ω²/g wave number, K = ω_e²/g (seed 000's letters).
"""

from __future__ import annotations

import numpy as np

from .froude_krylov import beam_factor, waterplane_factors

# Where the corrections (4.12) were fitted (Figs. 4.1, 4.2; conclusion 3): λ/L.
FIT_RANGE_LAMBDA_L = (0.5, 1.5)


def f_scattering(lam_L):
    """(f_Re[ES3], f_Im[ES3], f_Re[ES5], f_Im[ES5]) = linear in λ/L: seed 000 (4.12)."""
    r = np.asarray(lam_L, dtype=float)
    return 0.48 * r + 0.53, 0.13 * r + 0.27, -0.08 * r + 0.36, 0.52 * r + 0.56


SCATTERING_LEVERS = ("heave", "printed")  # solve_formulas' ``scattering_lever``: docs/formulas.md (4.11')


def scattering(k, omega_ratio, beta, lam_L, L, B, d, Cb, Cw, xf, corrected=True, factors=None, hold=False,
               lever="printed"):
    """E3S/(ρgζ_aBL) (4.10) and E5S/(ρgζ_aBL²) (4.11) or (4.11'), any heading.

    omega_ratio = ω_e/ω with the SIGNED ω_e (negative in region III, seed 001 Note 1): in (4.5) the
    added-mass part iω_e·a33 changes sign with ω_e while the damping part b33 ∝ |ω_e| does not, so the
    π/8 terms take ω_e/ω and the others |ω_e|/ω (for ω_e > 0 both are (4.10), (4.11) as printed).
    All arrays broadcast: # k, omega_ratio, beta, lam_L: (n_speed, n_heading, n_wl).
    ``corrected=False`` sets every f of (4.12) to 1 (the bare relative-motion form (4.7), (4.8)).
    Notes: corrections fitted for λ/L 0.5-1.5 at 5 kt; ``hold`` evaluates them at the nearer end outside.
    ``lever="printed"``: (4.11) as printed, f_Re5 and f_Im5 on the whole bracket P = P_F + i x̄_f H, the
    lever term i x̄_f H included; ``"heave"``: (4.11'), f_Re5, f_Im5 on the moment about the LCF (P_F) and
    the lever term as the heave force (4.10) at the LCF, E5S = E5S_F − x̄_f·E3S (the same for x_f = 0).
    """
    k = np.asarray(k, dtype=float)
    if corrected:
        fr3, fi3, fr5, fi5 = f_scattering(np.clip(lam_L, *FIT_RANGE_LAMBDA_L) if hold else lam_L)
    else:
        fr3 = fi3 = fr5 = fi5 = 1.0
    c, h, pb = waterplane_factors(k, beta, L, B, d, Cb, Cw, xf) if factors is None else factors
    heave_lever = lever == "heave" and xf != 0.0
    if heave_lever:
        pb = pb - 1j * (xf / L) * h  # P_F: the rectangle's moment about the LCF, (C_w²/2)·j1 of (F3)
    pre = -k * B * c
    ratio = np.asarray(omega_ratio, dtype=float)
    if not np.any(ratio < 0):
        e3 = pre * (fr3 * np.pi / 8.0 - 1j * fi3) * h  # (4.10)
        e5 = pre * (1j * fi5 * np.pi / 8.0 + fr5) * pb  # (4.11)
        # ω_e/ω last: the rest lives on the (heading, wavelength) grid only
        e3, e5 = ratio * e3, ratio * e5
        return (e3, e5 - (xf / L) * e3) if heave_lever else (e3, e5)  # (4.11')
    # region III present: added-mass parts (π/8) with ω_e/ω, damping parts with |ω_e|/ω, from (4.5)
    aratio = np.abs(ratio)
    e3 = ratio * (pre * fr3 * np.pi / 8.0 * h) + aratio * (pre * (-1j * fi3) * h)  # (4.10)
    e5 = ratio * (pre * 1j * fi5 * np.pi / 8.0 * pb) + aratio * (pre * fr5 * pb)  # (4.11)
    return (e3, e5 - (xf / L) * e3) if heave_lever else (e3, e5)  # (4.11')


def scattering_beam_sea(k, KA33_rhoBL, KB33_rhoBLwe, B, d, Cvp):
    """Beam-sea heave scattering force E3S/(ρgζ_aBL) from A33 and B33: seed 000 (4.15).

    KA33_rhoBL = K·A33/(ρBL), KB33_rhoBLwe = K·B33/(ρBLω_e): from the formulas or from strip values.
    In beam seas ω_e = ω, so K = k. Notes: proposed for β = 90° only.
    """
    k = np.asarray(k, dtype=float)
    return beam_factor(k * B) * (
        -1.1 * np.exp(-k * d * Cvp) * KA33_rhoBL + 1j * np.exp(0.5 * k * d * Cvp**2) * KB33_rhoBLwe
    )


def scattering_beam_sea_uncorrected(k, KA33_rhoBL, KB33_rhoBLwe, B, d_e):
    """The relative-motion beam-sea form before fitting, seed 000 (4.14), with z_0 = −d_e."""
    k = np.asarray(k, dtype=float)
    return -np.exp(-k * d_e) * beam_factor(k * B) * (KA33_rhoBL - 1j * KB33_rhoBLwe)
