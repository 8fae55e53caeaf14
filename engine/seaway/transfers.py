"""Transfer functions on a fine wave-frequency grid, from either side (strip or formulas).

:class:`Transfers` holds what the statistics need from a run: the 6-DOF RAOs about O (complex, per unit
wave amplitude, engine axes: x forward, y starboard, z down; heave + down, pitch + bow up; phase at O),
the steady forces per ζa², the speeds, and the headings mirrored to the full circle
(:func:`engine.seaway.spreading.mirrored_headings`; sway, roll, yaw and the steady sway force and yaw
moment change sign in the mirror, the rest do not).

The run's wavelengths fix its wave frequencies; the RAOs are interpolated linearly (real and imaginary
parts) in ω onto ``n_omega`` equal steps over the run's range [ω_min, ω_max], skipping conditions left NaN.
The statistics integrate over that range only (the cut-off of every moment, m4 included); the
share of the wave spectrum outside it is reported as the coverage (SEAWAY.md §1.6: the moments of
RAO-filtered responses converge, those of the wave spectrum do not). The encounter frequency on the
grid is exact, ω_e = ω − ω²U cos β/g (SEAWAY.md (15), seed 001 (3)), signed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError
from .spreading import mirrored_headings

MIRROR_SIGN = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])
"""DOF signs of the mirror image y → −y (surge, heave, pitch even; sway, roll, yaw odd)."""
STEADY_NAMES = ("added_resistance", "sway_force", "yaw_moment")
STEADY_MIRROR = {"added_resistance": 1.0, "sway_force": -1.0, "yaw_moment": -1.0}
N_OMEGA = 240


@dataclass(frozen=True, eq=False)
class Transfers:
    """RAOs about O and steady forces per ζa² on (speed, heading on the circle, ω fine); see the module docstring.

    Arrays: ``rao_o`` (n_speed, n_ext, n_omega, 6) complex; ``steady[name]`` (n_speed, n_ext, n_omega) N/m²
    or N·m/m²; ``omega`` (n_omega,) rad/s; ``headings_ext_deg`` (n_ext,) with the run's own first.
    """

    side: str
    """'strip' or 'formula' (which side of the comparison)."""
    omega: np.ndarray
    headings_deg: np.ndarray
    """(n_heading,) the run's headings, the main directions of the statistics."""
    headings_ext_deg: np.ndarray
    speed_m_s: np.ndarray
    froude: np.ndarray
    rao_o: np.ndarray
    steady: dict
    available: tuple
    """Per DOF: True where the side computes it (the formulas give heave and pitch only)."""
    L: float
    B: float
    d: float
    G_o: tuple
    """(x, y, z) of G from O in engine axes, m (LCG, 0, OG)."""
    g: float
    rho: float
    label: str = ""
    notes: tuple = field(default_factory=tuple)

    @property
    def omega_e(self) -> np.ndarray:
        """(n_speed, n_ext, n_omega) signed encounter frequency, rad/s, SEAWAY.md (15)."""
        U = self.speed_m_s[:, None, None]
        cb = np.cos(np.radians(self.headings_ext_deg))[None, :, None]
        w = self.omega[None, None, :]
        return w - w**2 * U * cb / self.g

    @property
    def weights(self) -> np.ndarray:
        """(n_omega,) trapezoidal weights of the ω grid, rad/s."""
        w = self.omega
        q = np.zeros_like(w)
        dw = np.diff(w)
        q[:-1] += 0.5 * dw
        q[1:] += 0.5 * dw
        return q

    @property
    def k0(self) -> np.ndarray:
        """(n_omega,) deep-water wave number ω²/g, rad/m."""
        return self.omega**2 / self.g

    @property
    def shape(self) -> tuple:
        """(n_speed, n_heading): the shape of every statistic."""
        return (self.speed_m_s.size, self.headings_deg.size)


def _fine_grid(omega_run, n_omega):
    w = np.asarray(omega_run, float)
    return np.linspace(float(np.nanmin(w)), float(np.nanmax(w)), int(n_omega))


def _interp_series(w_run, values, w_fine):
    """Interpolate (…, n_w) along the last axis onto w_fine, per series skipping NaN (complex: re, im).
    NaN outside a series' finite points (no extrapolation), and for a series with fewer than two."""
    order = np.argsort(w_run)
    w_run = np.asarray(w_run, float)[order]
    v = np.asarray(values)[..., order]
    flat = v.reshape(-1, v.shape[-1])
    out = np.full((flat.shape[0], w_fine.size), np.nan, dtype=flat.dtype)
    for i, row in enumerate(flat):
        ok = np.isfinite(row)
        if ok.sum() < 2:
            continue
        if np.iscomplexobj(row):
            out[i] = (np.interp(w_fine, w_run[ok], row[ok].real, left=np.nan, right=np.nan)
                      + 1j * np.interp(w_fine, w_run[ok], row[ok].imag, left=np.nan, right=np.nan))
        else:
            out[i] = np.interp(w_fine, w_run[ok], row[ok], left=np.nan, right=np.nan)
    return out.reshape(v.shape[:-1] + (w_fine.size,))


def _extend(a, src, mirrored, sign):
    """(n_s, n_h, …) on the run's headings -> (n_s, n_ext, …) with the mirrored headings' signs."""
    out = a[:, src]
    s = np.where(mirrored, 1.0, 0.0)[(None, slice(None)) + (None,) * (a.ndim - 2)]
    return out * (1.0 - s) + out * s * sign


def _build(side, omega_run, headings, speed, froude, rao_o_run, steady_run, available, L, B, d, G_o, g, rho,
           n_omega, label, notes):
    ext, src, mir = mirrored_headings(headings)
    w = _fine_grid(omega_run, n_omega)
    rao = np.moveaxis(_interp_series(omega_run, np.moveaxis(rao_o_run, -1, -2), w), -2, -1)  # (n_s, n_h, n_w, 6)
    rao = _extend(rao, src, mir, MIRROR_SIGN)
    steady = {n: _extend(_interp_series(omega_run, v, w), src, mir, STEADY_MIRROR[n]) for n, v in steady_run.items()}
    notes = list(notes) + [
        f"{side}: RAOs and steady forces interpolated linearly in ω onto {w.size} points over the run's range "
        f"{w[0]:.4g}-{w[-1]:.4g} rad/s, the integration range (cut-off) of every moment; headings mirrored "
        "to the full circle (port-starboard symmetric hull)"]
    return Transfers(side, w, np.asarray(headings, float), ext, np.asarray(speed, float), np.asarray(froude, float),
                     rao, steady, tuple(bool(a) for a in available), float(L), float(B), float(d), tuple(G_o),
                     float(g), float(rho), label, tuple(notes))


def from_strip(result, method="exact", motion="free", n_omega=N_OMEGA, steady_options=None, steady=True) -> Transfers:
    """The :class:`Transfers` of an ``engine.StripResult``: ``method`` 'exact', 'nsm' or 'stf' for the RAOs;
    the steady forces of the far field ('exact' or 'nsm', free body; STF uses EXACT's, it has none of its own).

    A hull of a StripResult is port-starboard symmetric (strip sections are half contours). ``steady`` False
    leaves the steady forces NaN (operability needs none, and the far field is the costly part)."""
    p = result.particulars
    rao_o = result.rao(method, about="O")
    sm = method if method in ("exact", "nsm") else "exact"
    notes = [f"strip: RAOs from the {method.upper()} exciting forces; steady forces {sm.upper()}, {motion} body"]
    if steady:
        st = result.steady(sm, motion, steady_options)
        steady = {n: getattr(st, n) for n in STEADY_NAMES}
        notes += list(st.notes)
    else:
        steady = {n: np.full(result.shape, np.nan) for n in STEADY_NAMES}
    OG = p.OG if p is not None and math.isfinite(p.OG) else 0.0
    LCG = p.LCG if p is not None else 0.0
    d = p.d if p is not None else math.nan
    return _build("strip", result.omega, result.headings_deg, result.speed, result.froude, rao_o, steady,
                  (True,) * 6, result.L, result.B, d, (LCG, 0.0, OG), result.g, result.rho, n_omega,
                  f"strip ({method.upper()})", notes)


def from_formulas(result, ar_method="liu2020", n_omega=N_OMEGA) -> Transfers:
    """The :class:`Transfers` of an ``engine.FormulaResult``: heave and pitch (seed 000's RAOs, about G, moved
    to O by X_O = Rᵀ X_G, seed 001 (90)); the added resistance of the empirical ``ar_method``
    ('stawave2', 'liu2020'); no sway, roll, yaw or steady sway force and yaw moment (NaN)."""
    p = result.particulars
    shape = result.shape
    rao_g = np.zeros(shape + (6,), complex)
    rao_g[..., 2] = np.broadcast_to(result.rao_heave, shape)
    rao_g[..., 4] = np.broadcast_to(result.rao_pitch, shape)
    rao_o = rao_g.copy()
    rao_o[..., 2] = rao_g[..., 2] + p.LCG * rao_g[..., 4]  # X_O[2] = X_G[2] + l_x X_G[4], seed 001 (90)
    ar, ar_notes = result.added_resistance_with_notes(ar_method)
    nan = np.full(shape, np.nan)
    steady = {"added_resistance": ar, "sway_force": nan, "yaw_moment": nan}
    U = result.froude * math.sqrt(result.g * p.L)
    OG = p.OG if math.isfinite(p.OG) else 0.0
    notes = [f"formula: heave and pitch RAOs of seed 000 (no sway, roll, yaw: lateral and roll statistics are "
             f"not available on this side; vertical motions at a point omit y·roll); added resistance {ar_method}"]
    notes += list(ar_notes)
    return _build("formula", result.omega, result.headings_deg, U, result.froude, rao_o, steady,
                  (False, False, True, False, True, False), p.L, p.B, p.d, (p.LCG, 0.0, OG), result.g, result.rho,
                  n_omega, f"formula (seed 000, AR {ar_method})", notes)


def transfers_of(result, **kw) -> Transfers:
    """:class:`Transfers` of a StripResult, a FormulaResult, or a Transfers (returned as it is)."""
    if isinstance(result, Transfers):
        return result
    if hasattr(result, "kochin_inputs"):
        return from_strip(result, **{k: v for k, v in kw.items() if k in ("method", "motion", "n_omega", "steady")})
    if hasattr(result, "rao_heave"):
        return from_formulas(result, **{k: v for k, v in kw.items() if k in ("ar_method", "n_omega")})
    raise InputError.single("result", type(result).__name__,
                            "an engine.StripResult, engine.FormulaResult or engine.seaway Transfers")


def from_arrays(omega, headings_deg, speed_m_s, rao_o, steady=None, *, L, B=1.0, d=1.0, G_o=(0.0, 0.0, 0.0),
                g=None, rho=None, available=(True,) * 6, n_omega=N_OMEGA, side="strip", label="arrays") -> Transfers:
    """:class:`Transfers` from plain arrays: RAOs about O ``rao_o`` (n_speed, n_heading, n_w, 6) on wave
    frequencies ``omega`` (n_w,), headings 0…180° (mirrored here), speeds (m/s); ``steady`` {name: (n_speed,
    n_heading, n_w)} per ζa² (zeros when None). For other codes' RAOs and for tests."""
    from ..constants import resolve

    rho, g = resolve(rho, g)
    rao_o = np.asarray(rao_o, complex)
    shape = rao_o.shape[:3]
    steady = {n: np.asarray((steady or {}).get(n, np.zeros(shape)), float) for n in STEADY_NAMES}
    speed = np.asarray(speed_m_s, float)
    froude = speed / math.sqrt(g * L)
    return _build(side, np.asarray(omega, float), headings_deg, speed, froude, rao_o, steady, available, L, B, d,
                  G_o, g, rho, n_omega, label, ())
