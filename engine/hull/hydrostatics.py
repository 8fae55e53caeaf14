"""Hydrostatics from a shape's integrals, and the one place mass properties are resolved.

Axes: x forward from midship, z down from the waterline. KB = d − OB, BM = I_T/∇, BM_L = I_L/∇ with
I_L about the centre of flotation; GM = KB + BM − KG, GM_L = KB + BM_L − KG.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from ..errors import Problems
from ..model import _f


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatics at the design waterline (SI; x from midship + forward).

    A frozen record returned by ``Hull.hydrostatics()``; ``engine.field_info(engine.Hydrostatics)``
    gives each field's unit and description.

    Parameters
    ----------
    L, B, d : float
        Length between perpendiculars, maximum waterline breadth, draught at midship, m.
    volume : float
        Displaced volume ∇, m³.
    waterplane_area : float
        Waterplane area A_W, m².
    midship_area : float
        Submerged midship-section area A_M, m².
    lcb, lcf : float
        Longitudinal centres of buoyancy and of flotation from midship, m, + forward.
    ob : float
        Depth of the centre of buoyancy below the waterline, m (seed 001 (247) OB).
    kb : float
        Height of the centre of buoyancy above the keel (d − OB), m.
    bm : float
        Transverse metacentric radius I_T/∇, m.
    bml : float
        Longitudinal metacentric radius I_L/∇ (I_L about the centre of flotation), m.
    i_t : float
        Waterplane second moment about the centre line, m⁴.
    i_l : float
        Waterplane second moment about the transverse axis through the centre of flotation, m⁴.
    Cb, Cw, Cm, Cp : float
        Block ∇/(L B d), waterplane A_W/(L B), midship A_M/(B d) and prismatic ∇/(A_M L) coefficients, -.
    rho : float
        Water density, kg/m³.
    mass : float
        Displacement mass ρ∇, kg.
    KG : float
        Height of G above the keel, m.
    OG : float
        Depth of G below the waterline, m.
    LCG : float
        Longitudinal position of G from midship, m, + forward.
    GM, GML : float
        Transverse and longitudinal metacentric heights, m.

    Notes
    -----
    KB = d − OB, BM = I_T/∇, BM_L = I_L/∇ with I_L about the centre of flotation; GM = KB + BM − KG,
    GM_L = KB + BM_L − KG.

    Examples
    --------
    >>> from seasheet import engine
    >>> round(engine.example_hull("box").hydrostatics().volume, 6)  # 10 m × 2 m × 0.5 m
    10.0
    """

    L: float = _f("m", "Length between perpendiculars")
    B: float = _f("m", "Maximum waterline breadth")
    d: float = _f("m", "Draught at midship")
    volume: float = _f("m³", "Displaced volume ∇")
    waterplane_area: float = _f("m²", "Waterplane area A_W")
    midship_area: float = _f("m²", "Submerged midship-section area A_M")
    lcb: float = _f("m", "Longitudinal centre of buoyancy from midship, + forward")
    lcf: float = _f("m", "Longitudinal centre of flotation from midship, + forward")
    ob: float = _f("m", "Depth of the centre of buoyancy below the waterline (seed 001 (247) OB)")
    kb: float = _f("m", "Height of the centre of buoyancy above the keel (d − OB)")
    bm: float = _f("m", "Transverse metacentric radius I_T/∇")
    bml: float = _f("m", "Longitudinal metacentric radius I_L/∇ (I_L about the centre of flotation)")
    i_t: float = _f("m⁴", "Waterplane second moment about the centre line")
    i_l: float = _f("m⁴", "Waterplane second moment about the transverse axis through the centre of flotation")
    Cb: float = _f("-", "Block coefficient ∇/(L B d)")
    Cw: float = _f("-", "Waterplane-area coefficient A_W/(L B)")
    Cm: float = _f("-", "Midship-section coefficient A_M/(B d)")
    Cp: float = _f("-", "Prismatic coefficient ∇/(A_M L)")
    rho: float = _f("kg/m³", "Water density")
    mass: float = _f("kg", "Displacement mass ρ∇")
    KG: float = _f("m", "Height of G above the keel")
    OG: float = _f("m", "Depth of G below the waterline")
    LCG: float = _f("m", "Longitudinal position of G from midship, + forward")
    GM: float = _f("m", "Transverse metacentric height")
    GML: float = _f("m", "Longitudinal metacentric height")

    def as_dict(self) -> dict[str, float]:
        """{field name: value}, the record as a plain dict."""
        return asdict(self)


def geometric(shape) -> dict:
    """Hydrostatic figures of a shape (no mass): the geometric part of the record."""
    ig = {k: float(v) for k, v in shape.integrals().items()}
    L, d = float(shape.L), float(shape.d)
    for k in ("lcb", "lcf"):  # quadrature round-off of a fore-aft symmetric hull
        if abs(ig[k]) < 1e-12 * L:
            ig[k] = 0.0
    V, aw, B = ig["volume"], ig["aw"], ig["bwl"]
    i_l = ig["il_o"] - aw * ig["lcf"] ** 2
    return {
        "L": L, "B": B, "d": d, "volume": V, "waterplane_area": aw, "midship_area": ig["am"],
        "lcb": ig["lcb"], "lcf": ig["lcf"], "ob": ig["ob"], "kb": d - ig["ob"],
        "bm": ig["it"] / V, "bml": i_l / V, "i_t": ig["it"], "i_l": i_l,
        "Cb": V / (L * B * d), "Cw": aw / (L * B), "Cm": ig["am"] / (B * d), "Cp": V / (ig["am"] * L),
    }


def resolve_vertical_g(geo: dict, KG=None, OG=None, GM=None, problems: Problems | None = None):
    """(KG, OG, GM, GML) from exactly one of KG, OG, GM; consistent duplicates are accepted.

    Two given values that disagree by more than 1e-4·d are a problem naming both.
    """
    p = problems if problems is not None else Problems()
    d, kb, bm, bml = geo["d"], geo["kb"], geo["bm"], geo["bml"]
    given = {}
    for name, v in (("KG", KG), ("OG", OG), ("GM", GM)):
        if v is None or (isinstance(v, float) and math.isnan(v)):
            continue
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)):
            p.add(name, v, "a finite height in m")
            continue
        given[name] = float(v)
    # every given value expressed as KG
    as_kg = {"KG": lambda v: v, "OG": lambda v: d - v, "GM": lambda v: kb + bm - v}
    kgs = {n: as_kg[n](v) for n, v in given.items()}
    if not kgs:
        p.add("KG", None, "one of KG, OG or GM (the vertical position of G)")
        if problems is None:
            p.raise_if_any()
        return (math.nan,) * 4
    names = list(kgs)
    ref = kgs[names[0]]
    for n in names[1:]:
        if abs(kgs[n] - ref) > 1e-4 * d:
            p.add(f"{names[0]}, {n}", (given[names[0]], given[n]),
                  f"consistent values: {names[0]} = {given[names[0]]} m means {n} = "
                  f"{ {'KG': ref, 'OG': d - ref, 'GM': kb + bm - ref}[n]:.6g} m; give only one")
    if problems is None:
        p.raise_if_any()
    KGv = float(ref)
    return KGv, d - KGv, kb + bm - KGv, kb + bml - KGv
