"""The inputs of a run as one record: particulars with the mass set, ρ, conditions, options, sections.

:class:`RunInputs` is what the window edits (and what a script can build the same way). Its rules live
here, not in the GUI: :meth:`RunInputs.build` takes plain values (the cells of a table), validates all of
them together and raises one :class:`engine.InputError` listing every problem as (field, value, allowed).
One cause gets one error: a rule that relates two fields (xf and LCG within ±L/2, Cw ≥ Cb) runs only
when the fields it reads are valid themselves, so an invalid L is reported once, on L.

The mass set is one: :meth:`RunInputs.hull_for` gives the strip run's hull these mass properties, and
:func:`follow_mass` derives OG, GM and GM_L from the one vertical value edited (KG, OG, GM or GM_L), so
the formula side (which reads ``particulars``) and the strip side use the same numbers.

The bilge keels are the user's input too (:attr:`RunInputs.bilge_keels`): a hull rebuilt from edited
offsets or particulars has none of its own, and :meth:`RunInputs.hull_for` puts them back on it.
:func:`project_options` is the one rule for a project saved before ``roll_damping`` existed (the GUI's
File → Open and the CLI's ``--project`` both use it).
"""

from __future__ import annotations

import math
from dataclasses import MISSING, dataclass, fields, replace

from . import constants
from .errors import InputError, Problem, Problems
from .hull.keels import BilgeKeels
from .hull.validate import check_n_sections, finite_number
from .model import Conditions, Particulars, StripOptions, _f

RHO_RANGE = (500.0, 1100.0)
"""Water densities accepted, kg/m³: fresh 1000 and sea 1025 lie inside; the range catches a density typed
in other units (1.025 t/m³) or a slip of a digit."""

EXTRAPOLATIONS = ("seed", "hold")
"""engine.solve_formulas' extrapolation outside the fitted ranges: as printed, or held at the range ends."""

REQUIRED = tuple(f.name for f in fields(Particulars) if f.default is MISSING)  # L, B, d, Cb, Cw
VERTICAL = ("KG", "OG", "GM", "GML")
"""The vertical position of G, four ways; one of them given fixes the others on a hull."""


def _is_unset(v) -> bool:
    return v is None or (isinstance(v, float) and math.isnan(v))


def _particulars(values: dict, p: Problems) -> Particulars:
    """Particulars from plain values; unset optional ones take their defaults, problems go to ``p``."""
    names = {f.name for f in fields(Particulars)}
    kw, bad = {}, set()
    for k, v in values.items():
        if k not in names:
            p.add(k, v, f"a field of Particulars ({', '.join(sorted(names))})")
        elif _is_unset(v):
            continue
        elif not finite_number(v) and not (isinstance(v, float) and math.isinf(v)):
            p.add(k, v, "a number")
            bad.add(k)
        else:
            kw[k] = float(v)
    for k in REQUIRED:
        if k not in kw and k not in bad:
            p.add(k, None, "a value (required)")
            bad.add(k)
    part = Particulars(**{**{k: math.nan for k in REQUIRED}, **{k: v for k, v in kw.items() if k not in bad}})
    try:
        part.validate()
    except InputError as exc:
        p.items.extend(pr for pr in exc.problems if pr.field not in bad)  # one cause, one error
    return part


def _record(kind, values: dict, p: Problems):
    """``kind(**values)`` with its InputError and unknown keywords collected into ``p``; None if invalid."""
    names = {f.name for f in fields(kind)}
    unknown = [k for k in values if k not in names]
    for k in unknown:
        p.add(k, values[k], f"a field of {kind.__name__} ({', '.join(sorted(names))})")
    try:
        return kind(**{k: v for k, v in values.items() if k in names})
    except InputError as exc:
        p.items.extend(exc.problems)
    return None


def _check(part: Particulars, rho, n_sections, extrapolation, p: Problems) -> None:
    """The rules of the record itself (beyond those of its parts)."""
    lo, hi = RHO_RANGE
    if not (finite_number(rho) and lo <= rho <= hi):
        p.add("rho", rho, f"a water density in [{lo:g}, {hi:g}] kg/m³ (fresh water 1000, sea water 1025)")
    check_n_sections(p, n_sections)
    if extrapolation not in EXTRAPOLATIONS:
        p.add("extrapolation", extrapolation, "'seed' (the corrections as printed) or 'hold' (held at the range ends)")
    L, lcg = part.L, part.LCG
    if finite_number(L) and L > 0 and finite_number(lcg) and abs(lcg) > 0.5 * L:
        p.add("LCG", lcg, f"a distance from midship within ±L/2 = ±{0.5 * L:g} m")
    elif isinstance(lcg, float) and math.isinf(lcg):
        p.add("LCG", lcg, "a finite distance from midship in m")


@dataclass(frozen=True)
class RunInputs:
    """Everything a run reads from its user: particulars and mass set, ρ, conditions, options, sections.

    Build it with :meth:`build` from plain values (every problem is collected), or from records; the
    constructor validates the record's own rules and the particulars.
    """

    particulars: Particulars = _f("", "Principal particulars and the mass set (engine.Particulars)")
    conditions: Conditions = _f("", "Speeds × headings × wavelengths (engine.Conditions)")
    options: StripOptions = _f("", "Numerical options of the strip run (engine.StripOptions)",
                               default_factory=StripOptions)
    rho: float = _f("kg/m³", "Water density (1000 fresh water, 1025 sea water)", constants.RHO)
    n_sections: int = _f("-", "Section intervals along the length (even: Simpson's rule takes them in pairs; "
                         "the hull's NX)", 60)
    extrapolation: str = _f("-", "Formula corrections outside their fitted ranges: 'seed' (as printed) or "
                            "'hold' (held at the range ends)", "seed")
    bilge_keels: object = _f("", "The pair of bilge keels the run's hull gets: an engine.BilgeKeels, None (no "
                             "keels) or 'hull' (the hull's own, the default)", "hull")

    def __post_init__(self):
        p = Problems()
        if not isinstance(self.particulars, Particulars):
            p.add("particulars", self.particulars, "an engine.Particulars")
        else:
            try:
                self.particulars.validate()
            except InputError as exc:
                p.items.extend(exc.problems)
            _check(self.particulars, self.rho, self.n_sections, self.extrapolation, p)
        if not isinstance(self.conditions, Conditions):
            p.add("conditions", self.conditions, "an engine.Conditions")
        if not isinstance(self.options, StripOptions):
            p.add("options", self.options, "an engine.StripOptions")
        if not (self.bilge_keels is None or isinstance(self.bilge_keels, BilgeKeels)
                or (isinstance(self.bilge_keels, str) and self.bilge_keels == "hull")):
            p.add("bilge_keels", self.bilge_keels, "an engine.BilgeKeels, None (no keels) or 'hull' (the hull's own)")
        p.raise_if_any()
        object.__setattr__(self, "rho", float(self.rho))
        object.__setattr__(self, "n_sections", int(self.n_sections))

    @classmethod
    def build(cls, particulars: dict, conditions: dict, options: dict | None = None, *, rho=None,
              n_sections=60, extrapolation="seed", bilge_keels="hull") -> RunInputs:
        """The record from plain values, or one :class:`engine.InputError` naming every problem.

        ``particulars``: {name: number} of :class:`engine.Particulars` (L, B, d, Cb, Cw required; None or
        NaN means unset); ``conditions`` and ``options``: keywords of :class:`engine.Conditions` and
        :class:`engine.StripOptions`; ``rho=None`` is the default of :mod:`engine.constants`;
        ``bilge_keels``: an engine.BilgeKeels, None or 'hull' (:attr:`bilge_keels`).
        """
        p = Problems()
        part = _particulars(dict(particulars), p)
        cond = _record(Conditions, dict(conditions), p)
        opts = _record(StripOptions, dict(options or {}), p)
        rho = constants.RHO if rho is None else rho
        _check(part, rho, n_sections, extrapolation, p)
        p.raise_if_any()
        return cls(particulars=part, conditions=cond, options=opts, rho=rho, n_sections=n_sections,
                   extrapolation=extrapolation, bilge_keels=bilge_keels)

    def mass(self) -> dict[str, float]:
        """The keywords of ``Hull.with_mass`` for this mass set: KG (else OG, else GM), LCG, k_xx, k_yy,
        k_zz where set, and ``rho``."""
        p = self.particulars
        out = {}
        vert = self.vertical()
        if vert is not None:
            out["KG" if vert[0] == "GML" else vert[0]] = vert[1]  # GM_L: converted in hull_for
        out.update({k: getattr(p, k) for k in ("LCG", "kxx", "kyy", "kzz") if math.isfinite(getattr(p, k))})
        out["rho"] = self.rho
        return out

    def vertical(self) -> tuple[str, float] | None:
        """The vertical position of G as given: (name, value) of the first set of KG, OG, GM, GM_L."""
        for k in VERTICAL:
            v = getattr(self.particulars, k)
            if math.isfinite(v):
                return k, v
        return None

    def on_hull(self, hull) -> RunInputs:
        """This record with the mass set the strip run on ``hull`` uses (:meth:`hull_for`): OG, GM and
        GM_L follow the vertical value given (:func:`follow_mass`), and LCG, k_xx, k_yy, k_zz left unset
        are the hull's. The formulas given this record's particulars read the strip run's numbers."""
        m = hull.mass_properties()
        name, value = self.vertical() or ("KG", m["KG"])
        if name == "GML":  # the hull takes KG, OG or GM: GM_L is converted through its hydrostatics
            name, value = "KG", follow_mass("GML", value, hull=hull)["KG"]
        mass = follow_mass(name, value, hull=hull)
        p = self.particulars
        mass.update({k: getattr(p, k) if math.isfinite(getattr(p, k)) else m[k] for k in ("LCG", "kxx", "kyy", "kzz")})
        return replace(self, particulars=replace(p, **mass))

    def hull_for(self, hull):
        """The hull a run uses: ``hull`` with this mass set and ρ, these :attr:`bilge_keels` (unless
        'hull'), and :attr:`n_sections` intervals (spaced by ``options.section_spacing``) when its own
        count differs. Raises engine.InputError for keels the hull cannot carry (beyond its ends)."""
        mass = self.mass()
        vert = self.vertical()
        if vert is not None and vert[0] == "GML":
            mass["KG"] = follow_mass("GML", vert[1], hull=hull)["KG"]
        out = hull.with_mass(**mass)
        if not isinstance(self.bilge_keels, str) and getattr(out, "bilge_keels", None) != self.bilge_keels:
            out = out.with_bilge_keels(self.bilge_keels)
        if self.n_sections != out.n_sections:
            out = out.with_sections(self.n_sections, self.options.section_spacing)
        return out


LEGACY_ROLL_NOTE = ("this project was saved before roll damping was an option: it now runs with the default, "
                    "Ikeda's viscous roll damping linearised at {amp:g}° (set roll_damping to 'none' for the "
                    "wave damping alone, as before)")
"""What the GUI and the CLI say, once, when :func:`project_options` gives an old project the default."""


def project_options(doc: dict, options: StripOptions) -> tuple[StripOptions, str | None]:
    """The strip options a user-facing run (GUI, CLI) takes from a project file, and a note or None.

    ``doc`` is the file as parsed, ``options`` what engine.load_project read from it. A file whose
    options have no ``roll_damping`` (saved before issue 15) and no linear ``roll_damping_ratio`` gets
    the user-facing default, Ikeda at 10° (engine/roll/options.py, docs/roll.md), with
    :data:`LEGACY_ROLL_NOTE`; a file that names its roll damping, 'none' included, keeps it.
    """
    from .roll.options import USER_DEFAULT, USER_DEFAULT_AMPLITUDE_DEG

    saved = doc.get("options") if isinstance(doc, dict) else None
    if isinstance(saved, dict) and "roll_damping" not in saved and options.roll_damping_ratio == 0:
        amp = saved.get("roll_amplitude_deg", USER_DEFAULT_AMPLITUDE_DEG)
        opts = replace(options, roll_damping=USER_DEFAULT, roll_amplitude_deg=amp)
        return opts, LEGACY_ROLL_NOTE.format(amp=opts.roll_amplitude_deg)
    return options, None


def follow_mass(name: str, value: float, *, hull=None, d=None) -> dict[str, float]:
    """KG, OG, GM and GM_L that follow from one of them (``name`` in :data:`VERTICAL`) set to ``value``.

    With a ``hull``: GM = KB + BM − KG and GM_L = KB + BM_L − KG from its hydrostatics, OG = d − KG.
    Without one: only KG and OG (from the draught ``d``). An unset or invalid value gives {}.
    """
    if name not in VERTICAL:
        raise InputError([Problem("name", name, f"one of {', '.join(VERTICAL)}")])
    if not finite_number(value):
        return {}
    if hull is None:
        if not (finite_number(d) and name in ("KG", "OG")):
            return {}
        kg = value if name == "KG" else d - value
        return {"KG": kg, "OG": d - kg}
    hs = hull.hydrostatics()
    d, kb, bm, bml = hs.d, hs.kb, hs.bm, hs.bml
    kg = {"KG": value, "OG": d - value, "GM": kb + bm - value, "GML": kb + bml - value}[name]
    return {"KG": kg, "OG": d - kg, "GM": kb + bm - kg, "GML": kb + bml - kg}
