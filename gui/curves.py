"""What each plot shows: series pulled from a FormulaResult or a StripResult, units, seed normalisations.

Pure numpy (no Qt), so it is tested without a window. Every result array has the leading dimensions
(n_speed, n_heading, n_wavelength) (shared/API.md); a series takes one speed ``i`` and heading ``j``.
DOF index: 0 surge, 1 sway, 2 heave, 3 roll, 4 pitch, 5 yaw.

Normalisations at the "seed non-dimensional" switch:
- A33, A55, B33, B55: seed 000's K·A33/(ρBL), K·A55/(ρBL³), K·B33/(ρBLω_e), K·B55/(ρBL³ω_e) with
  K = ω_e²/g (seed 000 (2.7)-(2.8), (3.9)-(3.10), Figs. 2.5, 3.4); the couplings A35, A53 by K/(ρBL²)
  and B35, B53 by K/(ρBL²ω_e), by analogy (the seed gives no form for them);
- heave force E/(ρ g ζ_a B L), pitch moment E/(ρ g ζ_a B L²) (seed 000 (4.10)-(4.11), (4.15));
- motions: translations X/ζ_a, rotations X/(k0 ζ_a) (seed 001 Fig. 6);
- steady forces: R/(ρ g ζ_a² B²/L), Y/(ρ g ζ_a² B²/L), N/(ρ g ζ_a² L B) (seed 001 (243)).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field

import numpy as np

from .bridge import nondim_factor, variables

DOF = variables.DOF
CHECK_POINTS = (0.5, 0.7, 1.0, 1.5)  # seed 000 Figs. 2.5, 3.4, 4.1, 4.2


@dataclass(frozen=True)
class Context:
    """What the normalisations and x-axes need for one speed and heading."""

    L: float
    B: float
    rho: float
    g: float
    froude: float
    heading_deg: float


def wave_numbers(ctx: Context, wavelength_ratios) -> np.ndarray:
    """k0 = 2π/λ, deep water (seed 001 (1))."""
    return 2.0 * np.pi / (np.asarray(wavelength_ratios, dtype=float) * ctx.L)


def omegas(ctx: Context, wavelength_ratios) -> tuple[np.ndarray, np.ndarray]:
    """(ω0, ω): wave and encounter frequency, ω = |ω0 − k0 U cos β| (seed 001 (5); β = 180° head seas)."""
    k0 = wave_numbers(ctx, wavelength_ratios)
    w0 = np.sqrt(ctx.g * k0)
    U = ctx.froude * math.sqrt(ctx.g * ctx.L)
    we = np.abs(w0 - k0 * U * math.cos(math.radians(ctx.heading_deg)))
    return w0, we


def x_values(axis: str, ctx: Context, wavelength_ratios) -> np.ndarray:
    if axis == "lambda":
        return np.asarray(wavelength_ratios, dtype=float)
    w0, we = omegas(ctx, wavelength_ratios)
    if axis == "period":
        return 2.0 * np.pi / w0
    return w0 if axis == "omega" else we


X_LABELS = {"lambda": ("λ/L", ""), "omega": ("ω0 (wave)", "rad/s"), "omega_e": ("ω (encounter)", "rad/s"),
            "period": ("T (wave period)", "s")}


# ---------------------------------------------------------------- normalisations

# plot quantity -> key of engine.variables.nondim_factor (the one table of the seed forms)
_ND_KEY = {"A33": "KA33", "A55": "KA55", "A35": "KA35", "B33": "KB33", "B55": "KB55", "B35": "KB35",
           "F": "F", "M": "M", "T": "T", "R": "R", "D": "R'", "N": "N'"}
# plot quantity -> the seed symbol whose unit and non-dimensional form it shows (engine.variables.SYMBOLS)
_SYMBOL = {"A33": "A33", "A55": "A55", "A35": "A35", "B33": "B33", "B55": "B55", "B35": "B35",
           "F": "E3", "M": "E5", "T": "X3", "R": "X5", "D": "R_AW"}


def _nd_factor(quantity: str, ctx: Context, wavelength_ratios) -> np.ndarray | float:
    """Multiply the SI value by this to get the seed's non-dimensional form."""
    _w0, we = omegas(ctx, wavelength_ratios)
    return nondim_factor(_ND_KEY[quantity], L=ctx.L, B=ctx.B, rho=ctx.rho, g=ctx.g,
                         k0=wave_numbers(ctx, wavelength_ratios), omega_e=we)


def _units() -> dict:
    """{plot quantity: (SI unit, non-dimensional label)} from engine.variables (units and seed forms)."""
    out = {}
    for q, name in _SYMBOL.items():
        sym = variables.SYMBOLS[name]
        si = variables.unit(sym.variable, sym.sel.get("influenced_dof"), sym.sel.get("dof"))
        label = sym.nondim_label if q.startswith(("A", "B")) else "/" + sym.nondim_label.split("/", 1)[1]
        out[q] = (si, label)
    out["N"] = (variables.unit("yaw_moment"), "/(ρgζ_a²LB)")  # seed 001 (243)
    return out


UNITS = _units()
"""{plot quantity: (SI unit, non-dimensional label)}, read from engine.variables."""


def normalise(values, quantity: str, ctx: Context, wavelength_ratios, nondim: bool):
    if not nondim:
        return values
    return values * _nd_factor(quantity, ctx, wavelength_ratios)


def complex_part(values, mode: str) -> np.ndarray:
    """A complex curve as 'abs', 'phase' (degrees), 'real' or 'imag'."""
    v = np.asarray(values)
    if not np.iscomplexobj(v):
        return v.astype(float)
    if mode == "abs":
        return np.abs(v)
    if mode == "phase":
        return np.degrees(np.angle(v))
    if mode == "real":
        return v.real
    return v.imag


# ---------------------------------------------------------------- series

_DATASETS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def dataset_of(result):
    """The labelled arrays of a result (``result.labelled()``, what its ``to_xarray()`` holds, without
    building an xarray Dataset), made once per result object: results are immutable, so the plots read
    one set however often they redraw."""
    try:
        return _DATASETS[result]
    except KeyError:
        ds = _DATASETS[result] = result.labelled()
        return ds


@dataclass(frozen=True)
class Series:
    """One curve: ``variable`` of the result's labelled dataset at the selection ``sel`` (engine.variables)."""

    label: str
    side: str  # "formula" or "strip"
    variable: str
    sel: tuple = ()  # ((dimension, label), ...)
    style: str = "solid"  # "solid" | "dash" | "dot" | "dashdot"
    color: int = 0

    def values(self, ds) -> np.ndarray:
        """(n_speed, n_heading, n_wavelength) of this curve in a result's labelled arrays."""
        return ds.sel(self.variable, **dict(self.sel))


@dataclass(frozen=True)
class PlotSpec:
    key: str
    title: str
    quantity: str
    series: tuple = field(default_factory=tuple)
    complex_: bool = False


STRIP, FORM = "strip", "formula"


def _s(label, side, variable, style="solid", color=0, **sel):
    return Series(label, side, variable, tuple(sel.items()), style, color)


def _pair(variable, i, j, formula=True):
    sel = dict(influenced_dof=DOF[i], dof=DOF[j])
    out = (_s("strip", STRIP, variable, "solid", 0, **sel),)
    return out + ((_s("formula", FORM, variable, "dash", 1, **sel),) if formula else ())


def _methods(variable, k):
    return tuple(_s(f"strip {m.upper()}", STRIP, variable, st, c, exciting_method=m, influenced_dof=DOF[k])
                 for m, st, c in (("exact", "solid", 0), ("nsm", "dashdot", 2), ("stf", "dot", 3)))


def _force(key, title, variable, k, q):
    return PlotSpec(key, title, q, _methods(variable, k) + (_s("formula", FORM, variable, "dash", 1,
                                                               influenced_dof=DOF[k]),), True)


def _fk(key, title, k, q):
    sel = dict(influenced_dof=DOF[k])
    return PlotSpec(key, title, q, (_s("strip", STRIP, "froude_krylov", "solid", 0, **sel),
                                    _s("formula", FORM, "froude_krylov", "dash", 1, **sel)), True)


def _rao(key, title, k, q, formula=False):
    series = (_s("strip EXACT", STRIP, "rao", "solid", 0, exciting_method="exact", dof=DOF[k]),)
    if formula:
        series += (_s("strip NSM", STRIP, "rao", "dashdot", 2, exciting_method="nsm", dof=DOF[k]),
                   _s("formula", FORM, "rao", "dash", 1, dof=DOF[k]))
    return PlotSpec(key, title, q, series, True)


def _steady(name, label, m, mo, style, color):
    return _s(label, STRIP, name, style, color, exciting_method=m, motion=mo)


TABS: dict[str, tuple[PlotSpec, ...]] = {
    "Coefficients": (
        PlotSpec("A33", "A33", "A33", _pair("added_mass", 2, 2)),
        PlotSpec("B33", "B33", "B33", _pair("damping", 2, 2)),
        PlotSpec("A55", "A55", "A55", _pair("added_mass", 4, 4)),
        PlotSpec("B55", "B55", "B55", _pair("damping", 4, 4)),
    ),
    "Forces": (
        _force("E3S", "E3S heave scattering", "scattering", 2, "F"),
        _force("E5S", "E5S pitch scattering", "scattering", 4, "M"),
        _fk("E3FK", "Froude-Krylov heave", 2, "F"),
        _fk("E5FK", "Froude-Krylov pitch", 4, "M"),
        _force("E3", "total heave force", "exciting", 2, "F"),
        _force("E5", "total pitch moment", "exciting", 4, "M"),
    ),
    "Motions": (
        _rao("heave", "heave RAO", 2, "T", formula=True),
        _rao("pitch", "pitch RAO", 4, "R", formula=True),
        _rao("surge", "surge RAO", 0, "T"),
        _rao("sway", "sway RAO", 1, "T"),
        _rao("roll", "roll RAO", 3, "R"),
        _rao("yaw", "yaw RAO", 5, "R"),
    ),
    "Coupling": (
        PlotSpec("A35", "A35 heave-pitch", "A35", _pair("added_mass", 2, 4)),
        PlotSpec("A53", "A53 pitch-heave", "A35", _pair("added_mass", 4, 2, formula=False)),
        PlotSpec("B35", "B35 heave-pitch", "B35", _pair("damping", 2, 4)),
        PlotSpec("B53", "B53 pitch-heave", "B35", _pair("damping", 4, 2, formula=False)),
    ),
    "Steady forces": (
        PlotSpec("RAW", "added resistance", "D", (
            _steady("added_resistance", "strip EXACT free", "exact", "free", "solid", 0),
            _steady("added_resistance", "strip NSM free", "nsm", "free", "dashdot", 2),
            _steady("added_resistance", "strip EXACT fixed", "exact", "fixed", "dot", 0),
            _steady("added_resistance", "strip NSM fixed", "nsm", "fixed", "dot", 2),
            _s("STAwave-2", FORM, "formula_added_resistance", "dash", 1, resistance_method="stawave2"),
            _s("Liu 2020", FORM, "formula_added_resistance", "dash", 4, resistance_method="liu2020"))),
        PlotSpec("SWAY", "steady sway force", "D", (
            _steady("sway_force", "strip EXACT free", "exact", "free", "solid", 0),
            _steady("sway_force", "strip EXACT fixed", "exact", "fixed", "dot", 0))),
        PlotSpec("YAW", "steady yaw moment", "N", (
            _steady("yaw_moment", "strip EXACT free", "exact", "free", "solid", 0),
            _steady("yaw_moment", "strip EXACT fixed", "exact", "fixed", "dot", 0))),
    ),
}


_FORMULA_AR: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _formula_values(series: Series, fres):
    """(values, notes) of one formula curve: the labelled arrays without the empirical added resistance
    (made once per result), and that resistance only when a curve asks for it (made once per method)."""
    if series.variable != "formula_added_resistance":
        if fres not in _DATASETS:
            _DATASETS[fres] = fres.labelled(added_resistance=False)
        ds = _DATASETS[fres]
        return series.values(ds), ds.attrs.get("notes", ())
    method = dict(series.sel)["resistance_method"]
    per = _FORMULA_AR.setdefault(fres, {})
    if method not in per:
        per[method] = fres.added_resistance_with_notes(method)
    return per[method]


def formula_series(series: Series, fres, n: int, notes: list | None = None):
    """The formula curve (n,) from the formula result's labelled arrays; the notes that come with them
    (the formulas' and the empirical added resistance's range notes) are appended to ``notes``."""
    values, extra = _formula_values(series, fres)
    if notes is not None:
        for t in extra:
            if t not in notes:
                notes.append(t)
    return _flat(values, n)


def strip_series(series: Series, sres, i: int, j: int):
    """The strip curve at speed ``i`` and heading ``j`` from the strip result's dataset."""
    return np.asarray(series.values(dataset_of(sres))[i, j]).reshape(-1)


def _flat(value, n: int | None = None) -> np.ndarray:
    a = np.asarray(value)
    if n is not None and a.size == n:
        return a.reshape(-1)
    return a[0, 0] if a.ndim >= 3 else a.reshape(-1)


# ---------------------------------------------------------------- comparison table

COMPARE = (  # (column of the comparison table, engine.compare's quantity name); complex ones shown as |·|
    ("A33", "A33"), ("A55", "A55"), ("B33", "B33"), ("B55", "B55"),
    ("|E3S|", "E3S"), ("|E5S|", "E5S"), ("|heave|", "rao_heave"), ("|pitch|", "rao_pitch"),
    ("R_AW", "added_resistance"),
)
COMPARE_AR = "liu2020"  # the formula side's empirical added resistance in the table (engine.compare's default)


def formula_side(fres, names, nondim: bool) -> dict:
    """{quantity: (n_speed, n_heading, n_wavelength)} of a FormulaResult as engine.compare pairs them
    (engine.comparison.formula_value and the seed forms of engine.variables), for the table before a
    strip run exists."""
    from .bridge import formula_value, plain_scale

    p = fres.particulars
    k0 = (np.asarray(fres.omega) ** 2 / fres.g)[None, None, :]
    out = {}
    for n in names:
        v = formula_value(fres, n, COMPARE_AR)
        if nondim:
            plain = n in ("rao_heave", "rao_pitch", "added_resistance")
            v = v * (plain_scale(n, L=p.L, B=p.B, rho=fres.rho, g=fres.g, k0=k0) if plain else fres.nondim_scale(n))
        out[n] = v
    return out


def spec(key: str) -> PlotSpec:
    for specs in TABS.values():
        for s in specs:
            if s.key == key:
                return s
    raise KeyError(key)


def at_points(x, y, points) -> np.ndarray:
    """Values of a curve y(x) at points, linear interpolation, NaN outside the data (vectorised)."""
    x = np.asarray(x, dtype=float).reshape(-1)
    y = np.asarray(y, dtype=float).reshape(-1)
    pts = np.asarray(points, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    out = np.full(len(pts), np.nan)
    if ok.sum() == 0:
        return out
    xs, ys = x[ok], y[ok]
    order = np.argsort(xs, kind="stable")
    xs, ys = xs[order], ys[order]
    hit = np.abs(xs[None, :] - pts[:, None]) <= 1e-9  # (n_points, n_x): a point on the data takes its value
    has = hit.any(axis=1)
    out[has] = ys[np.argmax(hit[has], axis=1)]
    inside = ~has & (pts >= xs[0]) & (pts <= xs[-1]) & (len(xs) > 1)
    out[inside] = np.interp(pts[inside], xs, ys)
    return out


def deviation(formula: np.ndarray, strip: np.ndarray) -> np.ndarray:
    """(formula − strip)/|strip|, NaN where strip is 0 or missing."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(strip) > 0, (formula - strip) / np.abs(strip), np.nan)


# ---------------------------------------------------------------- the 3D column (issue 17, docs/3d.md)

P3D = "3d"
P3D_LABEL = "3D (Fn 0)"
P3D_STYLE, P3D_COLOR = "dashdotdot", 5  # its own colour and line style beside strip and formula
_P3D_VARIABLES = ("added_mass", "damping", "froude_krylov", "scattering", "exciting", "rao", "added_resistance")


def _p3d_series(spec: PlotSpec) -> Series | None:
    """The 3D curve of a plot: the first strip curve whose variable and selection the 3D result carries
    (engine.PanelResult: exact exciting forces only, the free body only), or None."""
    for s in spec.series:
        sel = dict(s.sel)
        if (s.side == STRIP and s.variable in _P3D_VARIABLES and sel.get("exciting_method", "exact") == "exact"
                and sel.get("motion", "free") == "free"):
            return Series(P3D_LABEL, P3D, s.variable, s.sel, P3D_STYLE, P3D_COLOR)
    return None


def _add_p3d(tabs: dict) -> dict:
    out = {}
    for name, specs in tabs.items():
        new = []
        for sp in specs:
            s3 = _p3d_series(sp)
            new.append(sp if s3 is None else PlotSpec(sp.key, sp.title, sp.quantity, sp.series + (s3,), sp.complex_))
        out[name] = tuple(new)
    return out


TABS = _add_p3d(TABS)


def p3d_series(series: Series, panel, j: int):
    """The 3D curve at heading ``j`` (Fn 0, the result's only speed) from the 3D result's labelled arrays."""
    return np.asarray(series.values(dataset_of(panel))[0, j]).reshape(-1)
