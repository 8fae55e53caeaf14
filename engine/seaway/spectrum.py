"""The sea-state record :class:`Spectrum`: one wave spectrum with its parameters (API.md "Seaway").

A frozen record; its classmethods validate and name every bad field (engine.InputError). ``density(ω)``
evaluates the pure functions of :mod:`engine.seaway.spectra`; ``moment(n)`` integrates it (scipy quad),
with a stated cut-off where the ω⁻⁵ tail makes m4 diverge (SEAWAY.md §1.6).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from ..errors import InputError, Problems
from . import spectra

KINDS = ("bretschneider", "jonswap", "pierson_moskowitz", "ochi_hubble", "table")
PERIODS = ("Tp", "T1", "Tz")
HS_RANGE_M = (1e-6, 30.0)
PERIOD_RANGE_S = (0.1, 60.0)  # s: model basins to swell


def _check_number(p: Problems, name, value, lo, hi, unit):
    try:
        v = float(value)
    except (TypeError, ValueError):
        p.add(name, value, f"a number in ({lo:g}, {hi:g}] {unit}")
        return math.nan
    if not (math.isfinite(v) and lo < v <= hi):
        p.add(name, value, f"a number in ({lo:g}, {hi:g}] {unit}")
        return math.nan
    return v


@lru_cache(maxsize=256)
def _shape_ratios(kind, gamma, sigma_a, sigma_b):
    """(T1/Tp, Tz/Tp) of a shape that scales with Tp (Bretschneider, JONSWAP), by quadrature in x = ω/ωp
    (exact ones (3) for Bretschneider)."""
    if kind != "jonswap" or gamma == 1.0:
        return spectra.T1_OVER_TP, spectra.TZ_OVER_TP
    from scipy import integrate  # on first use (engine/seaway/spectra.py says why)

    def s(x):
        return float(spectra.jonswap(x, 4.0, 2.0 * math.pi, gamma, sigma_a, sigma_b, "goda"))
    m = [sum(integrate.quad(lambda x, n=n: x**n * s(x), a, b, epsabs=0, epsrel=1e-11, limit=200)[0]
             for a, b in ((1e-3, 1.0), (1.0, 3.0), (3.0, np.inf))) for n in (0, 1, 2)]
    return m[0] / m[1], math.sqrt(m[0] / m[2])  # T1/Tp = (2π m0/m1)/(2π), Tz/Tp likewise (21)


@dataclass(frozen=True)
class Spectrum:
    """One-sided wave spectrum S(ω), m²·s/rad, ω in rad/s; build it with a classmethod.

    ``kind`` is one of :data:`KINDS`; ``Hs_m`` the significant wave height 4√m0 (m) and ``Tp_s`` the peak
    period (s) of the shapes that scale with it; ``gamma``, ``sigma_a``, ``sigma_b`` and ``normalisation``
    are JONSWAP's; ``components`` Ochi-Hubble's ((Hs_j, ωm_j, λ_j), ...); ``table`` a user table
    (ω rad/s, S m²·s/rad), linear between its points and 0 outside them.
    """

    kind: str
    Hs_m: float
    Tp_s: float = math.nan
    gamma: float = 1.0
    sigma_a: float = 0.07
    sigma_b: float = 0.09
    normalisation: str = "exact"
    components: tuple = ()
    table: tuple = ()
    label: str = ""

    # --- construction ---------------------------------------------------------------------------
    @classmethod
    def _period(cls, p: Problems, T1=None, Tz=None, Tp=None, ratios=(spectra.T1_OVER_TP, spectra.TZ_OVER_TP)):
        given = [(n, v) for n, v in (("T1", T1), ("Tz", Tz), ("Tp", Tp)) if v is not None]
        if len(given) != 1:
            p.add("T1/Tz/Tp", [n for n, _ in given] or None, "exactly one of T1, Tz, Tp (s)")
            return math.nan
        name, v = given[0]
        v = _check_number(p, name, v, *PERIOD_RANGE_S, "s")
        return v if name == "Tp" else v / (ratios[0] if name == "T1" else ratios[1])

    @classmethod
    def ittc(cls, Hs, *, T1=None, Tz=None, Tp=None) -> Spectrum:
        """ITTC/Bretschneider two-parameter spectrum, SEAWAY.md (1), from Hs (m) and one of T1, Tz, Tp (s).

        T1 and Tz go to Tp by the exact ratios (3): Tp = 1.29572 T1 = 1.40772 Tz."""
        p = Problems()
        hs = _check_number(p, "Hs", Hs, *HS_RANGE_M, "m")
        tp = cls._period(p, T1, Tz, Tp)
        p.raise_if_any()
        return cls("bretschneider", hs, tp, label="ITTC/Bretschneider")

    bretschneider = ittc

    @classmethod
    def jonswap(cls, Hs, Tp=None, gamma=3.3, *, sigma_a=0.07, sigma_b=0.09, normalisation="exact",
                T1=None, Tz=None) -> Spectrum:
        """JONSWAP, SEAWAY.md (4)-(6): Hs (m), Tp (or T1, Tz) s, γ in [1, 10], σa, σb in (0, 0.5];
        ``normalisation`` 'exact' (4√m0 = Hs by quadrature) or 'goda' (C = 1 − 0.287 ln γ)."""
        p = Problems()
        hs = _check_number(p, "Hs", Hs, *HS_RANGE_M, "m")
        g = _check_number(p, "gamma", gamma, 0.999999, 10.0, "(peak enhancement γ ≥ 1)")
        sa = _check_number(p, "sigma_a", sigma_a, 0.0, 0.5, "")
        sb = _check_number(p, "sigma_b", sigma_b, 0.0, 0.5, "")
        if normalisation not in ("exact", "goda"):
            p.add("normalisation", normalisation, "'exact' or 'goda'")
        g = max(g, 1.0) if math.isfinite(g) else 3.3  # the period check below still runs with a bad γ or σ
        ok = all(math.isfinite(v) for v in (sa, sb))
        tp = cls._period(p, T1, Tz, Tp, _shape_ratios("jonswap", g, sa, sb) if ok else _shape_ratios("jonswap", g,
                                                                                                   0.07, 0.09))
        p.raise_if_any()
        return cls("jonswap", hs, tp, g, sa, sb, normalisation, label="JONSWAP")

    @classmethod
    def pierson_moskowitz(cls, Hs, Tp=None, *, g=None) -> Spectrum:
        """Pierson-Moskowitz: fully developed (Tp from Hs, :func:`engine.seaway.spectra.pm_peak_period`,
        ≈ 10.0 s at Hs 4 m) unless ``Tp`` is given; then it is the Bretschneider shape (1)."""
        from ..constants import resolve

        _, gg = resolve(None, g)
        p = Problems()
        hs = _check_number(p, "Hs", Hs, *HS_RANGE_M, "m")
        tp = _check_number(p, "Tp", Tp, *PERIOD_RANGE_S, "s") if Tp is not None else math.nan
        p.raise_if_any()
        if Tp is None:
            tp = spectra.pm_peak_period(hs, gg)
        return cls("pierson_moskowitz", hs, tp, label="Pierson-Moskowitz")

    @classmethod
    def ochi_hubble(cls, components=None, *, Hs=None) -> Spectrum:
        """Ochi-Hubble, SEAWAY.md (12): ``components`` ((Hs_j m, ωm_j rad/s, λ_j), (…)), or ``Hs`` alone for
        Ochi's most-probable parameter family (UNVERIFIED, SEAWAY.md §1.3 [U])."""
        p = Problems()
        if components is None:
            hs = _check_number(p, "Hs", Hs, *HS_RANGE_M, "m")
            p.raise_if_any()
            comps = spectra.ochi_hubble_most_probable(hs)
            label = "Ochi-Hubble most probable (parameters unverified)"
        else:
            comps = []
            for j, c in enumerate(components):
                try:
                    h, w, lam = c
                except (TypeError, ValueError):
                    p.add(f"components[{j}]", c, "(Hs_j m, ωm_j rad/s, λ_j)")
                    continue
                comps.append((_check_number(p, f"components[{j}].Hs", h, *HS_RANGE_M, "m"),
                              _check_number(p, f"components[{j}].omega_m", w, 0.05, 10.0, "rad/s"),
                              _check_number(p, f"components[{j}].lambda", lam, 0.1, 20.0, "")))
            if not comps:
                p.add("components", components, "at least one (Hs_j, ωm_j, λ_j)")
            p.raise_if_any()
            label = "Ochi-Hubble"
        hs = math.sqrt(sum(c[0] ** 2 for c in comps))
        main = max(comps, key=lambda c: c[0])
        return cls("ochi_hubble", hs, 2.0 * math.pi / main[1], components=tuple(map(tuple, comps)), label=label)

    @classmethod
    def from_table(cls, omega, density, label="user table") -> Spectrum:
        """A user spectrum: ``omega`` (rad/s, increasing, > 0) and ``density`` (m²·s/rad, ≥ 0) of equal length."""
        p = Problems()
        try:
            w = np.asarray(omega, float).ravel()
            s = np.asarray(density, float).ravel()
        except (TypeError, ValueError):
            raise InputError.single("omega/density", (omega, density), "two lists of numbers") from None
        if w.size < 2 or w.size != s.size:
            p.add("omega/density", (w.size, s.size), "two lists of equal length ≥ 2")
        else:
            for i in np.flatnonzero(~np.isfinite(w) | (w <= 0)):
                p.add(f"omega[{i}]", float(w[i]), "a finite frequency > 0 rad/s")
            for i in np.flatnonzero(np.diff(w) <= 0):
                p.add(f"omega[{i + 1}]", float(w[i + 1]), "greater than the frequency before it (increasing)")
            for i in np.flatnonzero(~np.isfinite(s) | (s < 0)):
                p.add(f"density[{i}]", float(s[i]), "a finite spectral density ≥ 0 m²·s/rad")
        p.raise_if_any()
        m0 = float(np.trapezoid(s, w))
        if not m0 > 0:
            raise InputError.single("density", "all zero", "a spectrum with some energy (m0 > 0)")
        i = int(np.argmax(s))
        return cls("table", 4.0 * math.sqrt(m0), 2.0 * math.pi / w[i], table=(tuple(w), tuple(s)), label=label)

    # --- evaluation -----------------------------------------------------------------------------
    def density(self, omega) -> np.ndarray:
        """S(ω), m²·s/rad, at ``omega`` (rad/s, any shape)."""
        k = self.kind
        if k in ("bretschneider", "pierson_moskowitz"):
            return spectra.bretschneider(omega, self.Hs_m, self.Tp_s)
        if k == "jonswap":
            return spectra.jonswap(omega, self.Hs_m, self.Tp_s, self.gamma, self.sigma_a, self.sigma_b,
                                   self.normalisation)
        if k == "ochi_hubble":
            return spectra.ochi_hubble(omega, self.components)
        w, s = (np.asarray(a) for a in self.table)
        return np.interp(np.asarray(omega, float), w, s, left=0.0, right=0.0)

    def moment(self, n, omega_min=0.0, omega_max=None) -> float:
        """m_n = ∫ ωⁿ S dω, m²(rad/s)ⁿ, over [omega_min, omega_max] rad/s (SEAWAY.md §0, §1.6).

        ``omega_max`` None is ∞ for n < 4; n ≥ 4 diverges for an ω⁻⁵ tail, so it needs a cut-off
        (engine.InputError otherwise). A table integrates by the trapezoidal rule over its points."""
        if self.kind == "table":
            w, s = (np.asarray(a) for a in self.table)
            hi = w[-1] if omega_max is None else min(omega_max, w[-1])
            grid = np.unique(np.clip(np.concatenate([w, [omega_min, hi]]), omega_min, hi))
            return float(np.trapezoid(grid**n * self.density(grid), grid))
        if omega_max is None:
            if n >= 4:
                raise InputError.single("omega_max", None, f"a cut-off frequency (rad/s): m{n} diverges for the "
                                        "ω⁻⁵ tail (SEAWAY.md §1.6)")
            omega_max = np.inf
        wp = 2.0 * math.pi / self.Tp_s
        peaks = sorted({wp} | {c[1] for c in self.components})
        edges = [omega_min] + [b for b in (0.5 * peaks[0], *peaks, 1.5 * peaks[-1], 4.0 * peaks[-1])
                               if omega_min < b < omega_max] + [omega_max]
        from scipy import integrate  # on first use (engine/seaway/spectra.py says why)

        f = lambda w: w**n * float(self.density(w))  # noqa: E731
        return float(sum(integrate.quad(f, a, b, epsabs=0, epsrel=1e-11, limit=200)[0]
                         for a, b in zip(edges[:-1], edges[1:], strict=True) if b > a))

    @property
    def Tz_s(self) -> float:
        """Mean zero-up-crossing period 2π√(m0/m2), s (SEAWAY.md (21))."""
        return 2.0 * math.pi * math.sqrt(self.moment(0) / self.moment(2))

    @property
    def T1_s(self) -> float:
        """Mean (centroid) period 2π m0/m1, s (SEAWAY.md (21))."""
        return 2.0 * math.pi * self.moment(0) / self.moment(1)

    def scaled(self, Hs) -> Spectrum:
        """The same shape with significant wave height ``Hs`` (m): S scales with Hs²."""
        p = Problems()
        hs = _check_number(p, "Hs", Hs, *HS_RANGE_M, "m")
        p.raise_if_any()
        f = hs / self.Hs_m
        if self.kind == "ochi_hubble":
            return replace(self, Hs_m=hs, components=tuple((c[0] * f, c[1], c[2]) for c in self.components))
        if self.kind == "table":
            return replace(self, Hs_m=hs, table=(self.table[0], tuple(np.asarray(self.table[1]) * f * f)))
        return replace(self, Hs_m=hs)

    def with_period(self, period_s, kind="Tp") -> Spectrum:
        """The same shape with its Tp, T1 or Tz (``kind``) set to ``period_s`` (s); Bretschneider,
        Pierson-Moskowitz (then Bretschneider in (Hs, Tp)) and JONSWAP only (their shape scales with Tp)."""
        p = Problems()
        if kind not in PERIODS:
            p.add("kind", kind, "'Tp', 'T1' or 'Tz'")
        if self.kind not in ("bretschneider", "pierson_moskowitz", "jonswap"):
            p.add("spectrum", self.kind, "a Bretschneider, Pierson-Moskowitz or JONSWAP spectrum")
        t = _check_number(p, kind, period_s, *PERIOD_RANGE_S, "s")
        p.raise_if_any()
        r1, rz = _shape_ratios(self.kind, self.gamma, self.sigma_a, self.sigma_b)
        tp = t if kind == "Tp" else t / (r1 if kind == "T1" else rz)
        return replace(self, Tp_s=tp, kind="bretschneider" if self.kind == "pierson_moskowitz" else self.kind)

    def period_ratio(self, kind) -> float:
        """T1/Tp or Tz/Tp (``kind`` 'T1', 'Tz') of this shape (1.0 for 'Tp')."""
        if kind == "Tp":
            return 1.0
        r1, rz = _shape_ratios(self.kind, self.gamma, self.sigma_a, self.sigma_b)
        return r1 if kind == "T1" else rz

    def describe(self) -> str:
        """One line: kind, Hs, Tp (and γ)."""
        extra = f", γ {self.gamma:g} ({self.normalisation})" if self.kind == "jonswap" else ""
        return f"{self.label or self.kind}: Hs {self.Hs_m:g} m, Tp {self.Tp_s:.4g} s{extra}"
