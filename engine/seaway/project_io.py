"""The seaway part of a project file: the criteria set and the sea state (additive key ``seaway``).

Layout: ``{"seaway": {"criteria": CriteriaSet.to_dict(), "sea_state": spectrum_to_dict(...),
"spreading": {"kind", "exponent"}, "scatter": "<file name or ''>"}}``; every key optional; a file without
``seaway`` loads as before (engine/hull/project.py).
"""

from __future__ import annotations

from ..errors import InputError, Problems
from .criteria import CriteriaSet
from .spectrum import Spectrum
from .spreading import Spreading

_KEYS = ("criteria", "sea_state", "spreading", "scatter")


def spectrum_to_dict(s: Spectrum) -> dict:
    """JSON-ready parameters of a spectrum."""
    d = {"kind": s.kind, "Hs_m": s.Hs_m, "Tp_s": s.Tp_s}
    if s.kind == "jonswap":
        d.update(gamma=s.gamma, sigma_a=s.sigma_a, sigma_b=s.sigma_b, normalisation=s.normalisation)
    if s.kind == "ochi_hubble":
        d["components"] = [list(c) for c in s.components]
    if s.kind == "table":
        d["omega_rad_s"], d["density_m2_s_rad"] = list(s.table[0]), list(s.table[1])
    return d


def spectrum_from_dict(d, where="seaway.sea_state") -> Spectrum:
    """The inverse of :func:`spectrum_to_dict` (validated by the Spectrum constructors)."""
    if not isinstance(d, dict):
        raise InputError.single(where, type(d).__name__, "an object with kind, Hs_m, Tp_s")
    kind = d.get("kind")
    try:
        if kind in ("bretschneider", "pierson_moskowitz"):
            return Spectrum.ittc(d.get("Hs_m"), Tp=d.get("Tp_s"))
        if kind == "jonswap":
            return Spectrum.jonswap(d.get("Hs_m"), d.get("Tp_s"), d.get("gamma", 3.3), sigma_a=d.get("sigma_a", 0.07),
                                    sigma_b=d.get("sigma_b", 0.09), normalisation=d.get("normalisation", "exact"))
        if kind == "ochi_hubble":
            return Spectrum.ochi_hubble(d.get("components"))
        if kind == "table":
            return Spectrum.from_table(d.get("omega_rad_s"), d.get("density_m2_s_rad"))
    except InputError as exc:
        raise InputError([(f"{where}.{p.field}", p.value, p.allowed) for p in exc.problems]) from None
    raise InputError.single(f"{where}.kind", kind, "one of bretschneider, jonswap, pierson_moskowitz, ochi_hubble, "
                            "table")


def to_project_dict(criteria=None, sea_state=None, spreading=None, scatter="") -> dict:
    """The ``seaway`` entry of a project file (only the parts given)."""
    out = {}
    if criteria is not None:
        out["criteria"] = criteria.to_dict()
    if sea_state is not None:
        out["sea_state"] = spectrum_to_dict(sea_state)
    if spreading is not None:
        out["spreading"] = {"kind": spreading.kind, "exponent": spreading.exponent}
    if scatter:
        out["scatter"] = str(scatter)
    return out


def from_project_dict(d) -> dict:
    """{'criteria': CriteriaSet | None, 'sea_state': Spectrum | None, 'spreading': Spreading | None,
    'scatter': str} of a project file's ``seaway`` entry; engine.InputError naming every defect."""
    if not isinstance(d, dict):
        raise InputError.single("seaway", type(d).__name__, "an object with criteria, sea_state, spreading, scatter")
    p = Problems()
    extra = sorted(set(d) - set(_KEYS))
    if extra:
        p.add(f"seaway.{extra[0]}", d[extra[0]], "one of " + ", ".join(_KEYS))
    out = {"criteria": None, "sea_state": None, "spreading": None, "scatter": str(d.get("scatter", ""))}
    for key, fn in (("criteria", CriteriaSet.from_dict), ("sea_state", spectrum_from_dict)):
        if key in d:
            try:
                out[key] = fn(d[key], f"seaway.{key}")
            except InputError as exc:
                p.items.extend(exc.problems)
    if "spreading" in d:
        s = d["spreading"]
        try:
            out["spreading"] = Spreading(s.get("kind"), s.get("exponent", 2.0)) if isinstance(s, dict) else None
            if out["spreading"] is None:
                p.add("seaway.spreading", s, "an object with kind, exponent")
        except InputError as exc:
            p.items.extend(exc.problems)
    p.raise_if_any()
    return out
