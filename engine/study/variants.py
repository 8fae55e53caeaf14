"""The variants of a study and the hull of each.

:func:`make_variants` lists them (grid: every combination, first parameter slowest; lhs: a seeded
``scipy.stats.qmc.LatinHypercube`` scaled to the ranges; table: one per row). :func:`build_hull` makes
one variant's hull: from the base particulars with the variant's values (``hull_from_particulars``), or
the base hull scaled in L, B and d (engine/study/scaled.py). Dimensions are resolved in order: L, then
B (or L/B), then d (or B/d). Mass properties scale with the variant unless a parameter sets them
(KG, OG or GM with d; k_xx with B; k_yy, k_zz and LCG with L).
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Variant:
    """One variant: its index in the study and its parameter values ((name, value), ...)."""

    index: int
    parameters: tuple

    def get(self, name, default=None):
        return dict(self.parameters).get(name, default)


def make_variants(spec) -> list[Variant]:
    """The variants of ``spec`` (a validated engine.StudySpec), indexed 0..n-1 in a fixed order."""
    v = spec.variants
    names = v.names
    if v.kind == "grid":
        rows = itertools.product(*[vals for _, vals in v.parameters])
    elif v.kind == "table":
        rows = zip(*[vals for _, vals in v.parameters])
    else:
        from scipy.stats import qmc

        unit = qmc.LatinHypercube(d=len(names), rng=np.random.default_rng(v.seed)).random(v.n)
        lo = np.array([r[0] for _, r in v.parameters], float)
        hi = np.array([r[1] for _, r in v.parameters], float)
        rows = (tuple(float(x) for x in row) for row in qmc.scale(unit, lo, hi))
    return [Variant(i, tuple((n, float(x)) for n, x in zip(names, row))) for i, row in enumerate(rows)]


def _dimensions(L0, B0, d0, params: dict):
    """(L, B, d) of a variant: L, then B or L/B, then d or B/d; the base's where not set."""
    L = params.get("L", L0)
    B = L / params["L/B"] if "L/B" in params else params.get("B", B0)
    d = B / params["B/d"] if "B/d" in params else params.get("d", d0)
    return float(L), float(B), float(d)


def _base_hull(spec):
    from ..hull import example_hull, load_hull

    b = spec.base
    if b.kind == "example":
        return example_hull(b.example)
    return load_hull(b.path, **dict(b.load))


def _mass(params: dict, given: dict, sL: float, sB: float, sd: float) -> dict:
    """The variant's mass keywords: the base's scaled, the parameters' as given."""
    out = {}
    vertical = [k for k in ("KG", "GM") if k in params]
    if vertical:
        out[vertical[0]] = params[vertical[0]]
    else:
        for k, s in (("KG", sd), ("OG", sd), ("GM", sB)):
            v = given.get(k)
            if v is not None and math.isfinite(v):
                out[k] = v * s
                break
    for k, s in (("kxx", sB), ("kyy", sL), ("kzz", sL)):
        if k in params:
            out[k] = params[k]
        elif given.get(k) is not None and math.isfinite(given[k]):
            out[k] = given[k] * s
    if given.get("LCG") is not None and math.isfinite(given["LCG"]):
        out["LCG"] = given["LCG"] * sL
    return out


def build_hull(spec, variant: Variant):
    """The hull of one variant (raises engine.InputError when the variant cannot be made)."""
    from ..hull import hull_from_particulars
    from ..model import Particulars

    params = dict(variant.parameters)
    name = f"{spec.name} variant {variant.index}"
    b = spec.base
    if b.kind == "particulars":
        P = b.particulars
        L, B, d = _dimensions(P.L, P.B, P.d, params)
        sL, sB, sd = L / P.L, B / P.B, d / P.d
        mass = _mass(params, P.as_dict(), sL, sB, sd)
        vals = {"L": L, "B": B, "d": d, "Cb": params.get("Cb", P.Cb), "Cw": params.get("Cw", P.Cw), "Cm": P.Cm,
                "xf": params.get("xf", P.xf * sL), "LCG": mass.pop("LCG", P.LCG)}
        if "LCB/L" in params:  # LCB = LCF (the synthesis) = LCG: level trim
            vals["LCG"], vals["xf"] = params["LCB/L"] * L, 0.0
        for k in ("KG", "OG", "GM", "GML", "kxx", "kyy", "kzz"):
            vals[k] = mass.get(k, math.nan)
        return hull_from_particulars(Particulars(**vals), n_sections=b.n_sections, name=name)
    from ..hull.hull import Hull
    from .scaled import ScaledShape

    base = _base_hull(spec)
    L0, B0, d0 = base.shape.L, base.shape.B, base.shape.d
    L, B, d = _dimensions(L0, B0, d0, params)
    sL, sB, sd = L / L0, B / B0, d / d0
    given = base.mass_properties()
    mass = _mass(params, {k: given.get(k) for k in ("KG", "kxx", "kyy", "kzz", "LCG")}, sL, sB, sd)
    return Hull(ScaledShape(base.shape, sL, sB, sd), name=name, rho=base.rho, n_sections=b.n_sections,
                section_spacing=base.section_spacing, **mass)


def variant_particulars(hull) -> dict:
    """{name: value} of a variant hull as the study's table shows it (its particulars, ∇, L/B, B/d, LCB/L)."""
    P = hull.particulars
    hs = hull.hydrostatics()
    out = {k: float(getattr(P, k)) for k in ("L", "B", "d", "Cb", "Cw", "Cm", "KG", "GM", "LCG", "kxx", "kyy", "kzz")}
    out.update({"volume": float(hs.volume), "L/B": P.L / P.B, "B/d": P.B / P.d, "LCB/L": float(hs.lcb) / P.L})
    return out


PARTICULAR_UNITS = {"L": "m", "B": "m", "d": "m", "Cb": "-", "Cw": "-", "Cm": "-", "KG": "m", "GM": "m", "LCG": "m",
                    "kxx": "m", "kyy": "m", "kzz": "m", "volume": "m³", "L/B": "-", "B/d": "-", "LCB/L": "-"}
"""Units of :func:`variant_particulars`' entries."""

