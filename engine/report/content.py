"""What a report contains: labelled series with units, gathered once from the results.

The Excel workbook, the JSON file and the CSV file are all written from one :class:`ReportContent`,
so the three carry the same numbers. Both results are read through their labelled datasets
(``to_xarray()``, the names of :mod:`engine.variables`), and units come from that one table.

Every series has the leading dimensions (n_speed, n_heading, n_wavelength) of ``engine.Conditions``.
"""

from __future__ import annotations

import datetime as _dt
import math
import warnings
from dataclasses import dataclass, field, is_dataclass

import numpy as np

from .. import constants
from ..errors import InputError, RangeWarning
from ..variables import DOF
from ..variables import unit as var_unit

DOF_NAMES = DOF
_ROT = (False, False, False, True, True, True)

STRIP_EXCITING_METHODS = ("exact", "nsm", "stf")
STRIP_STEADY_METHODS = ("exact", "nsm")
STRIP_MOTIONS = ("free", "fixed")
FORMULA_AR_METHODS = ("stawave2", "liu2020")

METHOD_LABEL = {"exact": "EXACT", "nsm": "NSM", "stf": "STF", "stawave2": "STAwave-2",
                "liu2020": "Liu & Papanikolaou 2020", "fk": "Froude-Krylov"}

CONVENTIONS = (
    ("Units", "SI: m, s, kg, N; angles in degrees where a header says deg, rotations in rad."),
    ("Axes", "Seed 001: x forward, y starboard, z down; origin O at midship on the still waterline."),
    ("About", "Forces, moments, added mass, damping and motions are about the centre of gravity G."),
    ("Time factor", "exp(+iωt); complex amplitudes are per unit incident-wave amplitude ζa."),
    ("Phase", "Relative to the incident-wave factor ζa·exp(iωt) at O (the elevation measured positive "
              "downward, +z), in degrees; a positive phase leads."),
    ("Headings", "β = 180° head seas, 90° waves from port travelling to starboard, 0° following seas."),
    ("Frequencies", "ω0 wave frequency, ωe = ω0 − k0·U·cos β encounter frequency (signed: negative where "
                    "the ship overtakes the waves, seed 001 Note 1), k0 = ω0²/g = 2π/λ."),
    ("DOF order", "1 surge, 2 sway, 3 heave, 4 roll, 5 pitch, 6 yaw."),
    ("Normalisations", "Motions: translations X/ζa (m/m), rotations X/ζa (rad/m) and X/(k0·ζa) (-). "
                       "Exciting forces per ζa (N/m, N·m/m). Steady forces per ζa² (N/m², N·m/m²); "
                       "added resistance also as R/(ρ·g·ζa²·B²/L) (-)."),
    ("Steady forces", "Added resistance positive opposing forward motion (toward −x); steady sway force "
                      "positive toward +y (starboard); steady yaw moment positive about +z (bow to starboard)."),
    ("Scattering", "E3S, E5S are the scattering (diffraction) parts; the strip values beside them are the "
                   "exciting force minus the Froude-Krylov force."),
    ("Missing values", "An empty cell (JSON null, empty CSV field) is a condition that was not solved; the "
                       "Notes list the reason."),
)


@dataclass(frozen=True)
class Series:
    """One result quantity over all conditions, with its label and unit."""

    key: str            # stable id, e.g. "strip.exciting.exact.F3"; JSON/CSV/Excel key
    family: str         # "radiation" | "exciting" | "motions" | "steady"
    source: str         # "formula" | "strip"
    symbol: str         # "A33", "F3", "X5", "R_AW", ...
    method: str         # "" or "exact" / "nsm" / "stf" / "fk" / "stawave2" / "liu2020"
    unit: str           # SI unit of the values
    doc: str            # one line for headers and tooltips
    values: np.ndarray  # (n_speed, n_heading, n_wavelength), float or complex
    motion: str = ""    # "" or "free" / "fixed" (steady forces)
    dof: int | None = None  # 0..5 where the quantity belongs to one DOF

    @property
    def is_complex(self) -> bool:
        """True for complex amplitudes (written as amplitude and phase)."""
        return np.iscomplexobj(self.values)


@dataclass(frozen=True)
class Comparison:
    """Formula against strip for one quantity (real: a coefficient, an amplitude or a non-dimensional value)."""

    symbol: str
    title: str
    unit: str
    formula: np.ndarray | None  # (n_speed, n_heading, n_wavelength)
    strip: np.ndarray | None
    formula_label: str = "formula"
    strip_label: str = "strip"
    extra: tuple = ()  # further (label, values) series, e.g. a second empirical method

    def deviation_pct(self) -> np.ndarray | None:
        """100·(formula − strip)/|strip|; NaN where the strip value is zero or missing."""
        if self.formula is None or self.strip is None:
            return None
        with np.errstate(divide="ignore", invalid="ignore"):
            dev = 100.0 * (self.formula - self.strip) / np.abs(self.strip)
        return np.where(np.isfinite(dev), dev, np.nan)


@dataclass
class ReportContent:
    """Everything the three writers need, gathered once."""

    title: str
    hull_name: str
    hull_source: str
    program_version: str
    created_utc: _dt.datetime
    particulars: list          # [(name, value, unit, doc)]
    hydrostatics: list         # [(name, value, unit)]
    rho: float
    g: float
    froude: np.ndarray         # (n_speed,)
    headings_deg: np.ndarray   # (n_heading,)
    wavelength_ratios: np.ndarray  # (n_wavelength,)
    L: float
    B: float
    omega0: np.ndarray         # (n_wavelength,) rad/s
    omega_e: np.ndarray        # (n_speed, n_heading, n_wavelength) rad/s
    methods: list              # [(name, description)]
    series: list = field(default_factory=list)       # [Series]
    comparisons: list = field(default_factory=list)  # [Comparison]
    restoring: np.ndarray | None = None               # (6, 6) strip restoring about G
    notes: list = field(default_factory=list)        # [str]
    failures: list = field(default_factory=list)     # [(condition text, reason)]
    command: str = ""
    options: list = field(default_factory=list)      # [(name, value)]
    has_formula: bool = False
    has_strip: bool = False
    roll: dict | None = None  # the Roll damping sheet's data (engine/report/roll_sheet.py), or None
    extras: dict = field(default_factory=dict)  # {name: table} of optional columns (the 3D: engine/report/panel3d.py)
    seaway: object = None                            # engine.seaway.report.SeawayReport (docs/seaway.md)

    @property
    def shape(self) -> tuple[int, int, int]:
        """(n_speed, n_heading, n_wavelength)."""
        return len(self.froude), len(self.headings_deg), len(self.wavelength_ratios)

    @property
    def k0(self) -> np.ndarray:
        """(n_wavelength,) incident wavenumbers k0 = 2π/λ, 1/m."""
        return 2.0 * math.pi / (self.wavelength_ratios * self.L)

    def nondim_scale(self, name: str):
        """engine.compare's factor to the non-dimensional form of ``name`` ('rao_heave', 'rao_pitch' (1/k0),
        'added_resistance' (L/(ρgB²))), broadcasting against (n_speed, n_heading, n_wavelength)."""
        plain_scale = _pairing()[2]
        return plain_scale(name, L=self.L, B=self.B, rho=self.rho, g=self.g, k0=self.k0[None, None, :])

    @property
    def speeds_m_s(self) -> np.ndarray:
        """(n_speed,) ship speeds U = Fn·√(gL), m/s."""
        return self.froude * math.sqrt(self.g * self.L)

    def family(self, name: str) -> list:
        """The series of one family ('radiation', 'exciting', 'motions', 'steady'), in order."""
        return [s for s in self.series if s.family == name]

    def get(self, key: str) -> Series:
        """The series with this key (KeyError when absent)."""
        for s in self.series:
            if s.key == key:
                return s
        raise KeyError(key)

    def condition_rows(self):
        """Yield (i_speed, i_heading, i_wavelength) in row order: speed, then heading, then λ/L."""
        ns, nh, nw = self.shape
        for i in range(ns):
            for j in range(nh):
                for k in range(nw):
                    yield i, j, k


# --------------------------------------------------------------------------------------------- units

def _mat_unit(kind: str, j: int, k: int) -> str:
    """Unit of the (j, k) term of a 6×6 matrix; kind 'A' added mass, 'B' damping, 'C' restoring."""
    return var_unit({"A": "added_mass", "B": "damping", "C": "restoring"}[kind], j, k)


def force_unit(dof: int) -> str:
    """Unit of an exciting force (N/m) or moment (N·m/m) of DOF 0..5 per unit wave amplitude."""
    return var_unit("exciting", influenced_dof=dof)


def motion_unit(dof: int) -> str:
    """Unit of a motion RAO of DOF 0..5: m/m or rad/m."""
    return var_unit("rao", dof=dof)


def force_symbol(dof: int) -> str:
    """F1..F3 for forces, M4..M6 for moments."""
    return f"M{dof + 1}" if _ROT[dof] else f"F{dof + 1}"


# ----------------------------------------------------------------------------------------- gathering

def _arr(values, shape, complex_ok=True) -> np.ndarray:
    a = np.asarray(values)
    if not complex_ok:
        a = a.real
    a = a.astype(complex if np.iscomplexobj(a) else float)
    return np.array(np.broadcast_to(a, shape))


def _call(notes: list, what: str, fn, *args, **kw):
    """Call ``fn``; on failure record why in ``notes`` and return None. Warnings go to notes too."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            out = fn(*args, **kw)
        except Exception as exc:  # noqa: BLE001 - one family failing must not lose the rest of the report
            notes.append(f"{what}: not available ({type(exc).__name__}: {_first_line(exc)})")
            out = None
    for w in caught:
        text = _first_line(w.message)
        if not issubclass(w.category, RangeWarning):
            text = f"{w.category.__name__}: {text}"
        if not any(text in n for n in notes):
            notes.append(f"{what}: {text}")
    return out


def _first_line(obj) -> str:
    text = str(obj).strip()
    return text.splitlines()[0] if text else type(obj).__name__


def _nonzero(a: np.ndarray, scale: float | None = None) -> bool:
    """True when some finite value exceeds round-off: 1e-9 of ``scale`` (default: the array's own max)."""
    fin = np.abs(np.asarray(a)[np.isfinite(a)])
    if fin.size == 0:
        return False
    peak = float(fin.max())
    ref = peak if scale is None else float(scale)
    return peak > 0.0 and peak > 1e-9 * ref


def _scale(blocks) -> float:
    vals = [np.abs(np.asarray(b)[np.isfinite(b)]) for b in blocks]
    vals = [v.max() for v in vals if v.size]
    return float(max(vals)) if vals else 0.0


def _particulars_of(hull):
    if hull is None:
        return None
    return getattr(hull, "particulars", hull)


def _rows_particulars(part) -> list:
    from ..model import Particulars, field_info

    if part is None:
        return []
    info = field_info(Particulars) if isinstance(part, Particulars) else {}
    values = part.as_dict() if hasattr(part, "as_dict") else dict(vars(part))
    rows = []
    for name, value in values.items():
        unit, doc = info.get(name, ("", ""))
        rows.append((name, _num(value), unit, doc))
    return rows


def _rows_hydrostatics(hull, notes, skip=()) -> list:
    """Hydrostatics rows, leaving out what the particulars already show (``skip``)."""
    fn = getattr(hull, "hydrostatics", None)
    if fn is None:
        return []
    hs = _call(notes, "hydrostatics", fn)
    if hs is None:
        return []
    from ..model import field_info

    d = hs.as_dict() if hasattr(hs, "as_dict") else dict(vars(hs))
    units = field_info(type(hs)) if is_dataclass(hs) else {}  # the record's own units (engine.field_info)
    rows = []
    for name, value in d.items():
        if name in skip or name == "rho":
            continue
        if isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, bool):
            rows.append((name, float(value), units.get(name, ("", ""))[0]))
    return rows


def _num(v):
    if isinstance(v, (bool, np.bool_)):
        return bool(v)
    if isinstance(v, (int, float, np.floating, np.integer)):
        return float(v)
    return v


def build_content(hull=None, conditions=None, formula=None, strip=None, *, hull_name=None, hull_source="",
                  title=None, command="", options=None, notes=None, rho=None, g=None,
                  created_utc=None) -> ReportContent:
    """Gather a report from a hull (or Particulars), its conditions and the results present.

    ``formula`` is a FormulaResult (or None), ``strip`` a StripResult (or None). ``conditions`` may be
    omitted when ``strip`` carries ``froude``, ``headings_deg`` and ``wavelength_ratios``.
    """
    from ..version import __version__

    notes = list(notes or [])
    if formula is None and strip is None:
        raise InputError.single("results", None, "at least one of the formula and strip results")
    part = _particulars_of(hull)
    if conditions is None and strip is not None:
        from ..model import Conditions

        conditions = Conditions(froude=strip.froude, headings_deg=strip.headings_deg,
                                wavelength_ratios=strip.wavelength_ratios)
    if conditions is None:
        raise InputError.single("conditions", None, "the Conditions the results were computed for")
    fn = np.asarray(conditions.froude, float)
    beta = np.asarray(conditions.headings_deg, float)
    wl = np.asarray(conditions.wavelength_ratios, float)
    shape = (fn.size, beta.size, wl.size)
    bad = [(label, f"a result of shape {tuple(res.shape)}",
            f"a result for these conditions, shape (n_speed, n_heading, n_wavelength) = {shape}")
           for label, res in (("formula", formula), ("strip", strip)) if res is not None and tuple(res.shape) != shape]
    if bad:
        raise InputError(bad)

    first = strip if strip is not None else formula  # the strip run's values win when both are present
    rho_v, g_v = constants.resolve(rho if rho is not None else first.rho, g if g is not None else first.g)
    L = float(getattr(part, "L", math.nan))
    B = float(getattr(part, "B", math.nan))
    if not (math.isfinite(L) and L > 0):
        raise InputError.single("hull", hull, "a hull or Particulars with a length L > 0")
    omega0 = np.asarray(first.omega, float).reshape(wl.size)
    omega_e = _arr(first.omega_e, shape, complex_ok=False)

    name = hull_name or getattr(hull, "name", None) or "hull"
    prows = _rows_particulars(part)
    content = ReportContent(
        title=title or f"SeaSheet report: {name}",
        hull_name=str(name), hull_source=hull_source, program_version=__version__,
        created_utc=created_utc or _dt.datetime.now(_dt.UTC).replace(microsecond=0),
        particulars=prows,
        hydrostatics=_rows_hydrostatics(hull, notes, {r[0] for r in prows}) if hull is not part else [],
        rho=rho_v, g=g_v, froude=fn, headings_deg=beta, wavelength_ratios=wl, L=L, B=B,
        omega0=omega0, omega_e=omega_e, methods=[], notes=notes, command=command,
        options=list(options or []), has_formula=formula is not None, has_strip=strip is not None,
    )
    _add_notes(content.notes, "hull", getattr(hull, "notes", ()) if hull is not part else ())
    if formula is not None:
        content.methods.append(("Simplified formulas",
                                "Matsui, Shinomoto & Sugimoto (seed 000): A33, A55, B33, B55, E3S, E5S; "
                                "Froude-Krylov forces, restoring and the heave/pitch RAO derived under the same "
                                "assumptions; added resistance by STAwave-2 (ITTC 7.5-04-01-01.1) and "
                                "Liu & Papanikolaou (2020, Ocean Eng. 206)." + _waterplane_text(formula)))
        _gather_formula(content, formula, shape)
    if strip is not None:
        content.methods.append(("Strip theory",
                                "Kashiwagi's Improved New Strip Method (seed 001): 2D BEM with the free-surface "
                                "Green function on every section, direct diffraction, forward speed; exciting "
                                "forces by EXACT, NSM and STF; 6-DOF motions; Kochin functions and the steady "
                                "forces (added resistance, sway force, yaw moment)."))
        _gather_strip(content, strip, shape)
    _gather_comparisons(content, formula, strip)
    if strip is not None:  # issue 15: the viscous roll damping the run used
        from .roll_sheet import roll_content

        content.roll = roll_content(hull, strip)
    return content


def _waterplane_text(fr) -> str:
    """The formula Froude-Krylov waterline in one sentence (engine.solve_formulas' ``waterplane``), or ''."""
    wp = getattr(fr, "waterplane", None)
    if wp == "power-law":
        return (" Froude-Krylov force and moment on the power-law waterline (2.4), the moment scaled to the "
                "restoring's GM_L (waterplane 'power-law'); E3S, E5S on the rectangle (4.9).")
    if wp == "rectangle":
        return " Froude-Krylov force and moment on the rectangle (4.9) (waterplane 'rectangle')."
    return ""


def _gather_formula(c: ReportContent, fr, shape) -> None:
    """The formula side's series, read from its labelled dataset (FormulaResult.to_xarray)."""
    notes = c.notes
    ds = fr.to_xarray(added_resistance=False)
    am, dm = ds["added_mass"], ds["damping"]
    names = {"3": "heave", "5": "pitch"}
    # A53 = A35 and B53 = B35 on the formula side (docs/formulas.md (M4)): one column each
    coeffs = (("A33", "heave added mass"), ("A55", "pitch added mass moment of inertia"),
              ("A35", "heave-pitch added mass"), ("B33", "heave wave damping"), ("B55", "pitch wave damping"),
              ("B35", "heave-pitch damping"))
    for sym, doc in coeffs:
        var = am if sym[0] == "A" else dm
        i, j = DOF.index(names[sym[1]]), DOF.index(names[sym[2]])
        v = var.sel(influenced_dof=names[sym[1]], dof=names[sym[2]]).values
        c.series.append(Series(f"formula.radiation.{sym}", "radiation", "formula", sym, "",
                               _mat_unit(sym[0], i, j), f"{doc} (formula)", _arr(v, shape, complex_ok=False)))
    forces = (("E3FK", "froude_krylov", "fk", 2, "heave Froude-Krylov force"),
              ("E3S", "scattering", "", 2, "heave scattering force"),
              ("E5FK", "froude_krylov", "fk", 4, "pitch Froude-Krylov moment"),
              ("E5S", "scattering", "", 4, "pitch scattering moment"))
    for sym, var, method, dof, doc in forces:
        v = ds[var].sel(influenced_dof=DOF[dof]).values
        c.series.append(Series(f"formula.exciting.{sym}", "exciting", "formula", sym, method, force_unit(dof),
                               f"{doc} (formula)", _arr(v, shape), dof=dof))
    for sym, dof, doc in (("X3", 2, "heave RAO"), ("X5", 4, "pitch RAO")):
        v = ds["rao"].sel(dof=DOF[dof]).values
        c.series.append(Series(f"formula.motions.{sym}", "motions", "formula", sym, "", motion_unit(dof),
                               f"{doc} (formula)", _arr(v, shape), dof=dof))
    for m in FORMULA_AR_METHODS:
        v, extra = fr.added_resistance_with_notes(m)
        for text in extra:  # each note names its method (engine/formulas/empirical.py)
            if not any(text in n for n in notes):
                notes.append(f"formula: {text}")
        c.series.append(Series(f"formula.steady.R_AW.{m}", "steady", "formula", "R_AW", m, var_unit("added_resistance"),
                               f"added resistance, {METHOD_LABEL[m]} (empirical)", _arr(v, shape, False)))
    _add_notes(notes, "formula", fr.notes)
    _add_notes(notes, "formula assumption", fr.assumptions)


def _add_notes(notes: list, prefix: str, items) -> None:
    for n in items or ():
        if not any(str(n) in old for old in notes):
            notes.append(f"{prefix}: {n}")


def _gather_strip(c: ReportContent, sr, shape) -> None:
    """The strip side's series, read from its labelled dataset (StripResult.to_xarray); the steady forces'
    notes and failures come beside them (StripResult.steady)."""
    notes = c.notes
    ds = sr.to_xarray(steady=True)
    for kind, attr, doc in (("A", "added_mass", "added mass"), ("B", "damping", "damping")):
        m = ds[attr].values  # (..., influenced_dof, dof)
        mscale = _scale([m])
        order = [(2, 2), (2, 4), (4, 2), (4, 4), (0, 0), (0, 2), (0, 4), (2, 0), (4, 0),
                 (1, 1), (1, 3), (1, 5), (3, 1), (3, 3), (3, 5), (5, 1), (5, 3), (5, 5)]
        for j, k in order:
            v = _arr(m[..., j, k], shape, complex_ok=False)
            if (j, k) in ((2, 2), (4, 4)) or _nonzero(v, mscale):
                sym = f"{kind}{j + 1}{k + 1}"
                c.series.append(Series(f"strip.radiation.{sym}", "radiation", "strip", sym, "", _mat_unit(kind, j, k),
                                       f"{doc} {j + 1}{k + 1} (strip, about G)", v))
    c.restoring = ds["restoring"].values.astype(float).reshape(6, 6)

    exc = {m: ds["exciting"].sel(exciting_method=m).values for m in STRIP_EXCITING_METHODS}
    blocks = [("fk", ds["froude_krylov"].values)] + list(exc.items())
    keep = _keep_dofs([b for _, b in blocks])
    for m, arr in blocks:
        for dof in keep:
            sym = force_symbol(dof)
            what = "Froude-Krylov" if m == "fk" else f"exciting, {METHOD_LABEL[m]}"
            c.series.append(Series(f"strip.exciting.{m}.{sym}", "exciting", "strip", sym, m, force_unit(dof),
                                   f"{DOF_NAMES[dof]} {what} (strip, about G)", _arr(arr[..., dof], shape), dof=dof))
    _note_dropped(c, keep, "exciting forces")

    raos = {m: ds["rao"].sel(exciting_method=m).values for m in STRIP_EXCITING_METHODS}
    keep = _keep_dofs(list(raos.values()))
    for m, arr in raos.items():
        for dof in keep:
            sym = f"X{dof + 1}"
            c.series.append(Series(f"strip.motions.{m}.{sym}", "motions", "strip", sym, m, motion_unit(dof),
                                   f"{DOF_NAMES[dof]} RAO from {METHOD_LABEL[m]} forces (strip, about G)",
                                   _arr(arr[..., dof], shape), dof=dof))
    _note_dropped(c, keep, "motions")

    steady_scale = {}
    for attr, sym, doc in (("added_resistance", "R_AW", "added resistance"),
                           ("sway_force", "Y", "steady sway force"),
                           ("yaw_moment", "N", "steady yaw moment")):
        for m in STRIP_STEADY_METHODS:
            for motion in STRIP_MOTIONS:
                v = _arr(ds[attr].sel(exciting_method=m, motion=motion).values, shape, complex_ok=False)
                if attr != "added_resistance" and not _nonzero(v, steady_scale.get("R_AW")):
                    continue  # zero everywhere (head or following seas on a symmetric hull)
                if attr == "added_resistance":
                    steady_scale["R_AW"] = max(steady_scale.get("R_AW", 0.0), _scale([v]))
                c.series.append(Series(f"strip.steady.{sym}.{m}.{motion}", "steady", "strip", sym, m, var_unit(attr),
                                       f"{doc}, {METHOD_LABEL[m]}, {motion} body (strip)", v, motion=motion))

    steady = [sr.steady(m, motion) for m in STRIP_STEADY_METHODS for motion in STRIP_MOTIONS]
    listed = {i for i, _ in sr.failures}
    failures = list(sr.failures)
    for st in steady:
        for i, reason in st.failures:
            if i not in listed:
                listed.add(i)
                failures.append((i, reason))
    for idx, reason in sorted(failures, key=lambda f: f[0]):
        c.failures.append((_condition_text(c, idx), str(reason)))
    strip_notes = list(sr.notes)
    for st in steady:
        strip_notes += [n for n in st.notes if n not in strip_notes]
    _add_notes(notes, "strip", strip_notes)


def _keep_dofs(blocks) -> list:
    """DOFs with a value above round-off in any block (sway, roll, yaw vanish in head seas).

    Forces and moments differ in unit, so each DOF is judged against the same DOF's peak over all
    blocks and against the block's heave or pitch peak scaled by L (not known here: use the peak).
    """
    keep = []
    for dof in range(6):
        same_kind = [3, 4, 5] if dof >= 3 else [0, 1, 2]
        ref = _scale([np.asarray(b)[..., same_kind] for b in blocks])
        if dof in (2, 4) or any(_nonzero(np.asarray(b)[..., dof], ref) for b in blocks):
            keep.append(dof)
    return keep


def _note_dropped(c: ReportContent, keep, what: str) -> None:
    dropped = [DOF_NAMES[d] for d in range(6) if d not in keep]
    if dropped:
        c.notes.append(f"strip {what}: {', '.join(dropped)} are zero at every condition (symmetric hull in "
                       f"head or following seas) and are not tabulated")


def _condition_text(c: ReportContent, idx) -> str:
    idx = tuple(int(i) for i in np.atleast_1d(idx))
    parts = []
    labels = (("Fn", c.froude, ""), ("β", c.headings_deg, "°"), ("λ/L", c.wavelength_ratios, ""))
    for (lab, arr, unit), i in zip(labels, idx):
        parts.append(f"{lab} {arr[i]:g}{unit}")
    return ", ".join(parts) if parts else str(idx)


def _paired(fn, *args):
    """``fn(*args)`` or None when that side is absent or failed (its family's note is already written)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return fn(*args)
        except Exception:  # noqa: BLE001 - the gathering pass recorded why
            return None


def _pairing():
    """(formula_value, strip_value, plain_scale) of engine.compare: its one definition of the pairs."""
    from ..comparison import formula_value, plain_scale, strip_value

    return formula_value, strip_value, plain_scale


def _gather_comparisons(c: ReportContent, fr, sr) -> None:
    """The quantities charted formula beside strip (amplitudes and non-dimensional forms).

    Both sides are read through engine.compare's pairing (``formula_value``, ``strip_value``,
    ``plain_scale``), the one definition of what the formula value is compared against.
    """
    formula_value, strip_value, _ = _pairing()

    def sides(name, ar_method="liu2020"):
        f = None if fr is None else _paired(formula_value, fr, name, ar_method)
        s = None if sr is None else _paired(strip_value, sr, name, "exact")
        return (None if f is None else _arr(f, c.shape), None if s is None else _arr(s, c.shape))

    scale = {n: c.nondim_scale(n) for n in ("rao_pitch", "added_resistance")}
    for sym, unit, title in (("A33", "kg", "Heave added mass A33"), ("A55", "kg·m²", "Pitch added mass A55"),
                             ("B33", "kg/s", "Heave damping B33"), ("B55", "kg·m²/s", "Pitch damping B55")):
        f, s = sides(sym)
        if f is not None or s is not None:
            c.comparisons.append(Comparison(sym, title, unit, None if f is None else f.real,
                                            None if s is None else s.real, strip_label="strip"))
    for sym, dof, title in (("E3S", 2, "Heave scattering force |E3S|"), ("E5S", 4, "Pitch scattering moment |E5S|")):
        f, s = sides(sym)
        if f is not None or s is not None:
            c.comparisons.append(Comparison(sym, title, force_unit(dof), None if f is None else np.abs(f),
                                            None if s is None else np.abs(s), strip_label="strip EXACT − FK"))
    for sym, name, unit, title in (("X3", "rao_heave", "m/m", "Heave RAO |X3|/ζa"),
                                   ("X5", "rao_pitch", "-", "Pitch RAO |X5|/(k0·ζa)")):
        f, s = sides(name)
        sc = scale.get(name, 1.0)
        if f is not None or s is not None:
            c.comparisons.append(Comparison(sym, title, unit, None if f is None else np.abs(f) * sc,
                                            None if s is None else np.abs(s) * sc, strip_label="strip EXACT"))
    sc = scale["added_resistance"]   # R/(ρ g ζa² B²/L)
    fs = [(m, sides("added_resistance", m)[0]) for m in FORMULA_AR_METHODS] if fr is not None else []
    fs = [(m, v.real * sc) for m, v in fs if v is not None]
    s = None if sr is None else sides("added_resistance")[1]
    if fs or s is not None:
        first = fs[0] if fs else (None, None)
        c.comparisons.append(Comparison(
            "R_AW", "Added resistance R_AW/(ρ·g·ζa²·B²/L)", "-", first[1], None if s is None else s.real * sc,
            formula_label=f"formula {METHOD_LABEL[first[0]]}" if first[0] else "formula",
            strip_label="strip EXACT free",
            extra=tuple((f"formula {METHOD_LABEL[m]}", v) for m, v in fs[1:])))
