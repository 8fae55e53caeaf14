"""A plausible hull synthesised from principal particulars only (docs/hulls.md has the derivation).

Half-breadth y = b·w(ξ)·h(ζ) (ξ = x/a, ζ = z/d, a = L/2, b = B/2):

* waterline: w(ξ) = 1 − ξ^n_f forward (ξ ≥ 0), 1 − (−ξ)^n_a aft: each half has the area fraction
  A = n/(n+1) and the centroid ∫ξ w dξ = 1/2 − 1/(n+2) = 1/2 − (1−A)/(2−A). With A_f = Cw + δ,
  A_a = Cw − δ the waterplane coefficient is Cw for any δ, and δ is solved so that LCF/a =
  [M(A_f) − M(A_a)]/(2 Cw) (a monotone function of δ; brentq).
* sections: superellipses h(ζ) = (1 − ζ^p)^{1/p} (p = 1: a V, p = 2: an ellipse, p → ∞: a box with a
  sharp bilge) with area coefficient σ(p) = Γ(1+1/p)²/Γ(1+2/p) = Cb/Cw, so ∇ = Cb·L·B·d exactly.
  The sections are affine in the waterline breadth, so Cm = σ·w(0) and LCB = LCF (in the notes).

All hydrostatic integrals are closed forms (binomial sums and Beta functions). n_x comes from ∇F of
F = y/b − w(ξ)h(ζ) as for the Wigley hull (seed 001 (245)-(246) applied to this surface).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError, Problems
from ..model import Particulars
from .analytic import EtaShape, check_dims


def _special():
    """scipy.special, imported on first use (it costs about 0.25 s; a hull of another kind never needs it)."""
    from scipy import special

    return special


def _brentq(*args, **kwargs):
    """scipy.optimize.brentq, imported on first use (scipy.optimize costs about 0.5 s to import)."""
    from scipy import optimize

    return optimize.brentq(*args, **kwargs)


def _sigma(p: float) -> float:
    """Area coefficient of the superellipse quadrant (1 − ζ^p)^{1/p}."""
    return float(math.exp(2.0 * _special().gammaln(1.0 + 1.0 / p) - _special().gammaln(1.0 + 2.0 / p)))


def _half_moment(A: float) -> float:
    """∫₀¹ ξ(1 − ξⁿ) dξ with n = A/(1 − A)."""
    return 0.5 - (1.0 - A) / (2.0 - A)


P_MAX = 5000.0  # sharpest bilge used (σ(5000) ≈ 0.99967)
XI_M_MAX = 0.9  # furthest the maximum breadth may move from midship, as a fraction of L/2


class ParticularsShape(EtaShape):
    """y = b·w(ξ)·h(ζ) solved for Cb, Cw and LCF (see the module docstring)."""

    kind = "particulars"
    # return_index: numpy 2's plain unique checks for a masked array and so imports numpy.ma (15 ms at start-up)
    _FINE = np.unique(np.concatenate([np.linspace(0.0, 1.0, 2001), 1.0 - np.geomspace(1e-12, 1.0, 2001)]),
                      return_index=True)[0][::-1]

    def __init__(self, L, B, d, Cb, Cw, lcf=0.0, Cm=None):
        pre = Problems()
        check_dims(pre, L=L, B=B, d=d)
        for k, v in (("Cb", Cb), ("Cw", Cw), ("xf", lcf)):
            if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)):
                pre.add(k, v, "a finite number")
        pre.raise_if_any()
        super().__init__(L, B, d)
        self.Cb, self.Cw, self.lcf_target, self.Cm_input = float(Cb), float(Cw), float(lcf), Cm
        p = Problems()
        if not (0.5 < Cw < 1.0):
            p.add("Cw", Cw, "0.5 < Cw < 1 for the synthesis (each waterline half needs an area fraction ≥ 0.5)")
        sigma = Cb / Cw if Cw > 0 else math.nan
        if not (_sigma(0.5) <= sigma <= 1.0):
            p.add("Cb", Cb, f"Cb/Cw in [{_sigma(0.5):.3f}, 1] for the synthesis (Cw = {Cw})")
        p.raise_if_any()
        notes = []
        if sigma >= _sigma(P_MAX):
            self.p = P_MAX
            notes.append(f"Cb/Cw = {sigma:.5f}: sections are superellipses with p = {P_MAX:g} (σ = {_sigma(P_MAX):.5f})")
        else:
            self.p = float(math.exp(_brentq(lambda q: _sigma(math.exp(q)) - sigma, math.log(0.5),
                                            math.log(P_MAX), xtol=1e-14)))
        a = 0.5 * self.L
        dmax = min(Cw - 0.5, 1.0 - Cw) * (1.0 - 1e-9)

        def lcf_of(delta):
            return a * (_half_moment(Cw + delta) - _half_moment(Cw - delta)) / (2.0 * Cw)

        lo, hi = lcf_of(-dmax), lcf_of(dmax)
        self.xi_m = 0.0
        if lo <= lcf <= hi:  # fuller or finer ends, maximum breadth at midship
            delta = _brentq(lambda t: lcf_of(t) - lcf, -dmax, dmax, xtol=1e-15) if dmax > 0 else 0.0
            Af, Aa = Cw + delta, Cw - delta
            self.n_f, self.n_a = Af / (1.0 - Af), Aa / (1.0 - Aa)
        else:  # equal ends, the maximum breadth moved to ξ_m: LCF/a = ξ_m (1 − Cw)/(2 − Cw)
            self.n_f = self.n_a = Cw / (1.0 - Cw)
            self.xi_m = (lcf / a) * (2.0 - Cw) / (1.0 - Cw)
            if abs(self.xi_m) > XI_M_MAX:
                lim = XI_M_MAX * a * (1.0 - Cw) / (2.0 - Cw)
                raise InputError.single("xf", lcf, f"an LCF (xf + LCG) within ±{lim:.4g} m of midship for Cw = {Cw} "
                                                   "(a fuller waterplane cannot move its centre further)")
            notes.append(f"the maximum waterline breadth stands at x = {self.xi_m * a:.4g} m to reach the LCF")
        sig = _sigma(self.p)
        cm = sig * float(self._w(0.0))
        notes.append(f"synthesised from particulars: waterline exponents n_f = {self.n_f:.4g}, n_a = {self.n_a:.4g}; "
                     f"superellipse sections p = {self.p:.4g}; Cm = {cm:.4f}, LCB = LCF")
        if Cm is not None and math.isfinite(Cm) and abs(Cm - cm) > 0.01:
            notes.append(f"the input Cm = {Cm:.4g} is not reproduced (the synthesis gives Cm = {cm:.4f})")
        self.notes = tuple(notes)

    # η = w(ξ) h(ζ) and its derivatives; u ∈ [0, 1] runs from the maximum breadth (ξ_m) to each end
    def _split(self, xi):
        xi = np.asarray(xi, float)
        fwd = xi >= self.xi_m
        length = np.where(fwd, 1.0 - self.xi_m, 1.0 + self.xi_m)
        u = np.clip(np.abs(xi - self.xi_m) / length, 0.0, 1.0)
        n = np.where(fwd, self.n_f, self.n_a)
        return fwd, length, u, n

    def _w(self, xi):
        _, _, u, n = self._split(xi)
        return 1.0 - u**n

    def _dw(self, xi):
        fwd, length, u, n = self._split(xi)
        with np.errstate(divide="ignore", invalid="ignore"):
            du = np.where(u > 0, u ** (n - 1.0), np.where(n == 1.0, 1.0, 0.0))
        return np.where(fwd, -1.0, 1.0) * n * du / length

    def _h(self, zeta):
        zeta = np.clip(np.asarray(zeta, float), 0.0, 1.0)
        return np.clip(1.0 - zeta**self.p, 0.0, None) ** (1.0 / self.p)

    def _dh(self, zeta):
        zeta = np.clip(np.asarray(zeta, float), 0.0, 1.0)
        p = self.p
        with np.errstate(divide="ignore", invalid="ignore"):
            r = -(zeta ** (p - 1.0)) * np.clip(1.0 - zeta**p, 1e-300, None) ** (1.0 / p - 1.0)
        return r

    def eta(self, xi, zeta):
        return self._w(xi) * self._h(zeta)

    def eta_xi(self, xi, zeta):
        return self._dw(xi) * self._h(zeta)

    def eta_zeta(self, xi, zeta):
        return self._w(xi) * self._dh(zeta)

    def integrals(self):
        a, b, d, p = 0.5 * self.L, 0.5 * self.B, self.d, self.p

        def half(n, k, j):  # ∫₀¹ ξ^k (1 − ξⁿ)^j dξ, binomial sum
            return sum(math.comb(j, i) * (-1) ** i / (k + i * n + 1.0) for i in range(j + 1))

        def wint(k, j):  # ∫₋₁¹ ξ^k w^j dξ with ξ = ξ_m ± l u on each side
            m, lf, la = self.xi_m, 1.0 - self.xi_m, 1.0 + self.xi_m
            return sum(math.comb(k, i) * m ** (k - i) * (lf ** (i + 1) * half(self.n_f, i, j)
                                                         + (-1) ** i * la ** (i + 1) * half(self.n_a, i, j))
                       for i in range(k + 1))

        h0 = _sigma(p)  # ∫ h dζ
        h1 = _special().beta(2.0 / p, 1.0 / p + 1.0) / p  # ∫ ζ h dζ
        w0, w1, w2, w3 = wint(0, 1), wint(1, 1), wint(2, 1), wint(0, 3)
        return {"volume": 2.0 * a * b * d * w0 * h0, "lcb": a * w1 / w0, "ob": d * h1 / h0,
                "aw": 2.0 * a * b * w0, "lcf": a * w1 / w0, "it": (2.0 / 3.0) * a * b**3 * w3,
                "il_o": 2.0 * a**3 * b * w2, "am": 2.0 * b * d * h0 * float(self._w(0.0)), "bwl": self.B}

    def to_dict(self):
        return {"kind": self.kind, "particulars": {"L": self.L, "B": self.B, "d": self.d, "Cb": self.Cb,
                                                   "Cw": self.Cw, "lcf": self.lcf_target,
                                                   "Cm": self.Cm_input}}


def shape_from_particulars_dict(d: dict) -> ParticularsShape:
    """A ParticularsShape from its ``to_dict()`` form (project files); bad fields raise InputError."""
    p = Problems()
    vals = {}
    for k in ("L", "B", "d", "Cb", "Cw", "lcf"):
        v = d.get(k)
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)):
            p.add(f"hull.shape.particulars.{k}", v, "a finite number")
        vals[k] = v
    p.raise_if_any()
    cm = d.get("Cm")
    return ParticularsShape(vals["L"], vals["B"], vals["d"], vals["Cb"], vals["Cw"], lcf=vals["lcf"],
                            Cm=cm if isinstance(cm, (int, float)) else None)


def hull_from_particulars(particulars: Particulars, n_sections: int = 40, section_spacing: str = "uniform",
                          rho=None, name: str = "from particulars"):
    """A hull synthesised from its particulars alone (L, B, d, Cb, Cw, xf, LCG; mass properties as given).

    Parameters
    ----------
    particulars : Particulars
        The principal particulars and mass properties.
    n_sections : int, default 40
        Section intervals along the length (even: Simpson's rule).
    section_spacing : {'uniform', 'cosine'}, default 'uniform'
        Station spacing along the length.
    rho : float, optional
        Water density, kg/m³ (None: ``engine.constants.RHO``).
    name : str, default "from particulars"
        The hull's name.

    Returns
    -------
    Hull
        On a synthesised shape with the given L, B, d, Cb, Cw, Cm and LCF; its defaults in ``notes``.

    Raises
    ------
    engine.InputError
        If ``particulars`` is not an ``engine.Particulars`` or does not validate.

    Notes
    -----
    LCF = xf + LCG. The vertical position of G is taken from KG if finite, else OG, else GM (a
    Particulars record carries all three; GM then changes with the synthesised BM, noted). Missing radii
    of gyration and GM take the :class:`engine.Hull` defaults (recorded in ``notes``). How the shape
    is synthesised is described in docs/hulls.md.

    Examples
    --------
    >>> from seasheet import engine
    >>> p = engine.Particulars(L=175.0, B=25.4, d=9.5, Cb=0.572, Cw=0.706, KG=9.55)
    >>> round(engine.hull_from_particulars(p).particulars.Cb, 3)
    0.572
    """
    from .hull import Hull

    if not isinstance(particulars, Particulars):
        raise InputError.single("particulars", type(particulars).__name__, "an engine.Particulars record")
    P = particulars.validate()
    shape = ParticularsShape(P.L, P.B, P.d, P.Cb, P.Cw, lcf=P.xf + P.LCG, Cm=P.Cm)

    def opt(v):
        return None if (v is None or (isinstance(v, float) and math.isnan(v))) else v

    vertical = {}
    for k in ("KG", "OG", "GM"):
        if opt(getattr(P, k)) is not None:
            vertical[k] = getattr(P, k)
            break
    hull = Hull(shape, name=name, rho=rho, LCG=P.LCG, kxx=opt(P.kxx), kyy=opt(P.kyy), kzz=opt(P.kzz),
                n_sections=n_sections, section_spacing=section_spacing, **vertical)
    if "GM" not in vertical and opt(P.GM) is not None and abs(hull.particulars.GM - P.GM) > 1e-4 * P.d:
        hull = Hull(shape, name=name, rho=rho, LCG=P.LCG, kxx=opt(P.kxx), kyy=opt(P.kyy), kzz=opt(P.kzz),
                    n_sections=n_sections, section_spacing=section_spacing,
                    notes=[f"GM = {hull.particulars.GM:.4g} m from the synthesised geometry with "
                           f"{next(iter(vertical))} as given (the input GM was {P.GM:.4g} m)"], **vertical)
    return hull
