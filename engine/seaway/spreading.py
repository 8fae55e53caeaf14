"""Directional spreading D(θ), ∫D dθ = 1, and its quadrature over a strip run's headings (SEAWAY.md §1.4).

- cos-2s (Longuet-Higgins et al. 1963; Mitsuyasu 1975), SEAWAY.md (13):
  D = Γ(s+1)/(2√π Γ(s+½)) cos^{2s}((θ−θ̄)/2), |θ−θ̄| ≤ π.
- cos-n (DNV-RP-C205 form), SEAWAY.md (14): D = Γ(1+n/2)/(√π Γ(½+n/2)) cosⁿ(θ−θ̄), |θ−θ̄| ≤ π/2;
  n = 2 is the ITTC/IACS "cos²" spreading, D = (2/π) cos².

Quadrature (stated, as the sheet asks): the run's headings 0…180° are mirrored to the full circle
(a port-starboard symmetric hull: the response to heading −β is the mirror image of that to β); each
heading gets the trapezoidal weight of half its two neighbouring intervals on the circle, an interval
wider than 1.5 times the run's median step counts as a gap (no weight across it), and D is renormalised
so that Σ_k D(θ_k − θ̄) w_k = 1 exactly on that grid (the discretisation rule of SEAWAY.md §1.4). The
share of ∫D the grid misses before the renormalisation is reported as ``coverage``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError, Problems

KINDS = ("long-crested", "cos-2s", "cos-n")


def cos2s_constant(s):
    """Γ(s+1)/(2√π Γ(s+½)), the normalisation of (13) (s = 2: 0.424413)."""
    from scipy import special  # on first use (engine/seaway/spectra.py says why)

    return np.exp(special.gammaln(s + 1.0) - special.gammaln(s + 0.5)) / (2.0 * math.sqrt(math.pi))


def cosn_constant(n):
    """Γ(1+n/2)/(√π Γ(½+n/2)), the normalisation of (14) (n = 2: 2/π)."""
    from scipy import special  # on first use (engine/seaway/spectra.py says why)

    return np.exp(special.gammaln(1.0 + n / 2.0) - special.gammaln(0.5 + n / 2.0)) / math.sqrt(math.pi)


def cos2s(theta_rad, s):
    """D(θ) of (13), 1/rad; θ relative to the main direction."""
    t = np.asarray(theta_rad, float)
    return cos2s_constant(s) * np.abs(np.cos(t / 2.0)) ** (2.0 * s)


def cosn(theta_rad, n):
    """D(θ) of (14), 1/rad; 0 beyond ±π/2 of the main direction."""
    c = np.cos(np.asarray(theta_rad, float))
    return np.where(c > 0, cosn_constant(n) * np.abs(c) ** n, 0.0)


@dataclass(frozen=True)
class Spreading:
    """A spreading function: ``kind`` 'long-crested', 'cos-2s' (``exponent`` = s) or 'cos-n' (n)."""

    kind: str = "long-crested"
    exponent: float = 2.0

    def __post_init__(self):
        p = Problems()
        if self.kind not in KINDS:
            p.add("spreading.kind", self.kind, "one of " + ", ".join(KINDS))
        try:
            e = float(self.exponent)
            ok = math.isfinite(e) and 0.0 < e <= 100.0
        except (TypeError, ValueError):
            ok = False
        if not ok:
            p.add("spreading.exponent", self.exponent, "a number in (0, 100] (s of cos-2s, n of cos-n)")
        p.raise_if_any()

    @classmethod
    def cos2s(cls, s) -> Spreading:
        """cos-2s spreading with exponent s, (13)."""
        return cls("cos-2s", s)

    @classmethod
    def cosn(cls, n=2) -> Spreading:
        """cos-n spreading, (14); n = 2 the ITTC/IACS cos²."""
        return cls("cos-n", n)

    @property
    def long_crested(self) -> bool:
        """True for long-crested seas (no spreading)."""
        return self.kind == "long-crested"

    def density(self, theta_rad) -> np.ndarray:
        """D(θ), 1/rad, θ from the main direction."""
        if self.kind == "cos-2s":
            return cos2s(theta_rad, self.exponent)
        if self.kind == "cos-n":
            return cosn(theta_rad, self.exponent)
        raise InputError.single("spreading.kind", self.kind, "'cos-2s' or 'cos-n' for a density")

    def describe(self) -> str:
        """One line for notes and reports."""
        if self.long_crested:
            return "long-crested"
        sym = "s" if self.kind == "cos-2s" else "n"
        return f"short-crested, {self.kind} spreading, {sym} = {self.exponent:g} (trapezoidal over the run's headings)"


def mirrored_headings(headings_deg):
    """The run's headings (0…180°) and their mirror images 360° − β, without repeating 0° and 180°.

    Returns (headings_ext_deg (n_ext,), source index (n_ext,), mirrored (n_ext,) bool)."""
    h = np.asarray(headings_deg, float)
    ext, src, mir = list(h), list(range(h.size)), [False] * h.size
    for i, b in enumerate(h):
        m = (360.0 - b) % 360.0
        if not np.any(np.isclose(np.mod(np.asarray(ext), 360.0), m, atol=1e-9)):
            ext.append(m)
            src.append(i)
            mir.append(True)
    return np.asarray(ext), np.asarray(src), np.asarray(mir)


def circle_weights(headings_deg):
    """Trapezoidal weights (rad) of headings on the circle, with gaps wider than 1.5 × the median step
    left without weight (module docstring)."""
    th = np.radians(np.mod(np.asarray(headings_deg, float), 360.0))
    n = th.size
    if n == 1:
        return np.zeros(1)
    order = np.argsort(th)
    ts = th[order]
    gaps = np.diff(np.concatenate([ts, [ts[0] + 2.0 * math.pi]]))  # interval after each sorted heading
    step = float(np.median(gaps))
    use = np.where(gaps <= 1.5 * step + 1e-12, gaps, 0.0)
    w_sorted = 0.5 * (use + np.roll(use, 1))
    w = np.empty(n)
    w[order] = w_sorted
    return w


def heading_weights(main_deg, headings_ext_deg, spreading: Spreading):
    """W (n_main, n_ext): weight of each component heading for each main heading, Σ_k W = 1, and the
    coverage (n_main,) = Σ_k D w_k before the renormalisation (1 when the grid resolves D).

    Long-crested: W picks the main heading itself (coverage 1)."""
    main = np.asarray(main_deg, float)
    ext = np.asarray(headings_ext_deg, float)
    if spreading.long_crested:
        W = np.isclose(np.mod(main[:, None] - ext[None, :] + 180.0, 360.0) - 180.0, 0.0, atol=1e-9).astype(float)
        return W, np.ones(main.size)
    if ext.size < 3:
        raise InputError.single("spreading", spreading.describe(), "long-crested seas for a run with fewer than "
                                "two headings (short-crested seas need the headings around the main one)")
    w = circle_weights(ext)  # (n_ext,)
    dtheta = np.radians(ext[None, :] - main[:, None])  # (n_main, n_ext)
    D = spreading.density(dtheta) * w[None, :]
    coverage = D.sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        W = D / coverage[:, None]
    return W, coverage
