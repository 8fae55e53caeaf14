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
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

DOF = ("surge", "sway", "heave", "roll", "pitch", "yaw")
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

def _nd_factor(quantity: str, ctx: Context, wavelength_ratios) -> np.ndarray | float:
    """Multiply the SI value by this to get the seed's non-dimensional form."""
    rho, g, L, B = ctx.rho, ctx.g, ctx.L, ctx.B
    w0, we = omegas(ctx, wavelength_ratios)
    K = we ** 2 / g
    k0 = wave_numbers(ctx, wavelength_ratios)
    with np.errstate(divide="ignore", invalid="ignore"):
        return {
            "A33": K / (rho * B * L),
            "A55": K / (rho * B * L ** 3),
            "A35": K / (rho * B * L ** 2),         # coupling: by analogy (seed 000 gives no form)
            "B35": K / (rho * B * L ** 2 * we),
            "B33": K / (rho * B * L * we),
            "B55": K / (rho * B * L ** 3 * we),
            "F": 1.0 / (rho * g * B * L),          # forces per ζ_a
            "M": 1.0 / (rho * g * B * L ** 2),     # moments per ζ_a
            "T": 1.0,                              # translations per ζ_a
            "R": 1.0 / k0,                         # rotations per k0 ζ_a
            "D": L / (rho * g * B ** 2),           # steady force per ζ_a²
            "N": 1.0 / (rho * g * L * B),          # steady moment per ζ_a²
        }[quantity]


UNITS = {"A33": ("kg", "K·A33/ρBL"), "A55": ("kg·m²", "K·A55/ρBL³"), "A35": ("kg·m", "K·A/ρBL²"),
         "B35": ("kg·m/s", "K·B/ρBL²ω"), "B33": ("kg/s", "K·B33/ρBLω"),
         "B55": ("kg·m²/s", "K·B55/ρBL³ω"), "F": ("N/m", "/ρgζBL"), "M": ("N·m/m", "/ρgζBL²"),
         "T": ("m/m", "/ζ"), "R": ("rad/m", "/k0ζ"), "D": ("N/m²", "/ρgζ²B²/L"), "N": ("N·m/m²", "/ρgζ²LB")}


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

def _flat(value, n: int | None = None) -> np.ndarray:
    a = np.asarray(value)
    if n is not None and a.size == n:
        return a.reshape(-1)
    return a[0, 0] if a.ndim >= 3 else a.reshape(-1)


def _s(attr):
    return lambda r, i, j: np.asarray(getattr(r, attr))[i, j]


def _mat(attr, a, b):
    return lambda r, i, j: np.asarray(getattr(r, attr))[i, j, :, a, b]


def _exc(method, k):
    return lambda r, i, j: np.asarray(r.exciting(method))[i, j, :, k]


def _scat(method, k):
    return lambda r, i, j: np.asarray(r.exciting(method))[i, j, :, k] - np.asarray(r.froude_krylov)[i, j, :, k]


def _fk(k):
    return lambda r, i, j: np.asarray(r.froude_krylov)[i, j, :, k]


def _rao(method, k):
    return lambda r, i, j: np.asarray(r.rao(method))[i, j, :, k]


def _steady(name, method, motion):
    return lambda r, i, j: np.asarray(getattr(r, name)(method=method, motion=motion))[i, j]


def _f(attr):
    return lambda f: np.asarray(getattr(f, attr))


def _f_ar(method):
    return lambda f: np.asarray(f.added_resistance(method))


@dataclass(frozen=True)
class Series:
    label: str
    side: str  # "formula" or "strip"
    get: Callable
    style: str = "solid"  # "solid" | "dash" | "dot" | "dashdot"
    color: int = 0


@dataclass(frozen=True)
class PlotSpec:
    key: str
    title: str
    quantity: str
    series: tuple = field(default_factory=tuple)
    complex_: bool = False


STRIP, FORM = "strip", "formula"


def _coeff(key, attr_s, a, b, q, fattr):
    return PlotSpec(key, key, q, (Series("strip", STRIP, _mat(attr_s, a, b), "solid", 0),
                                  Series("formula", FORM, _f(fattr), "dash", 1)))


def _methods(get, k):
    return tuple(Series(f"strip {m.upper()}", STRIP, get(m, k), st, c)
                 for m, st, c in (("exact", "solid", 0), ("nsm", "dashdot", 2), ("stf", "dot", 3)))


TABS: dict[str, tuple[PlotSpec, ...]] = {
    "Coefficients": (
        _coeff("A33", "added_mass", 2, 2, "A33", "A33"),
        _coeff("B33", "damping", 2, 2, "B33", "B33"),
        _coeff("A55", "added_mass", 4, 4, "A55", "A55"),
        _coeff("B55", "damping", 4, 4, "B55", "B55"),
    ),
    "Forces": (
        PlotSpec("E3S", "E3S heave scattering", "F", _methods(_scat, 2) + (Series("formula", FORM, _f("E3S"), "dash", 1),), True),
        PlotSpec("E5S", "E5S pitch scattering", "M", _methods(_scat, 4) + (Series("formula", FORM, _f("E5S"), "dash", 1),), True),
        PlotSpec("E3FK", "Froude-Krylov heave", "F", (Series("strip", STRIP, _fk(2), "solid", 0),
                                                      Series("formula", FORM, _f("E3FK"), "dash", 1)), True),
        PlotSpec("E5FK", "Froude-Krylov pitch", "M", (Series("strip", STRIP, _fk(4), "solid", 0),
                                                      Series("formula", FORM, _f("E5FK"), "dash", 1)), True),
        PlotSpec("E3", "total heave force", "F", _methods(_exc, 2) + (Series("formula", FORM, _f("E3"), "dash", 1),), True),
        PlotSpec("E5", "total pitch moment", "M", _methods(_exc, 4) + (Series("formula", FORM, _f("E5"), "dash", 1),), True),
    ),
    "Motions": (
        PlotSpec("heave", "heave RAO", "T", (Series("strip EXACT", STRIP, _rao("exact", 2), "solid", 0),
                                          Series("strip NSM", STRIP, _rao("nsm", 2), "dashdot", 2),
                                          Series("formula", FORM, _f("rao_heave"), "dash", 1)), True),
        PlotSpec("pitch", "pitch RAO", "R", (Series("strip EXACT", STRIP, _rao("exact", 4), "solid", 0),
                                          Series("strip NSM", STRIP, _rao("nsm", 4), "dashdot", 2),
                                          Series("formula", FORM, _f("rao_pitch"), "dash", 1)), True),
        PlotSpec("surge", "surge RAO", "T", (Series("strip EXACT", STRIP, _rao("exact", 0), "solid", 0),), True),
        PlotSpec("sway", "sway RAO", "T", (Series("strip EXACT", STRIP, _rao("exact", 1), "solid", 0),), True),
        PlotSpec("roll", "roll RAO", "R", (Series("strip EXACT", STRIP, _rao("exact", 3), "solid", 0),), True),
        PlotSpec("yaw", "yaw RAO", "R", (Series("strip EXACT", STRIP, _rao("exact", 5), "solid", 0),), True),
    ),
    "Coupling": (
        PlotSpec("A35", "A35 heave-pitch", "A35", (Series("strip", STRIP, _mat("added_mass", 2, 4), "solid", 0),
                                                    Series("formula", FORM, _f("A35"), "dash", 1))),
        PlotSpec("A53", "A53 pitch-heave", "A35", (Series("strip", STRIP, _mat("added_mass", 4, 2), "solid", 0),)),
        PlotSpec("B35", "B35 heave-pitch", "B35", (Series("strip", STRIP, _mat("damping", 2, 4), "solid", 0),
                                                    Series("formula", FORM, _f("B35"), "dash", 1))),
        PlotSpec("B53", "B53 pitch-heave", "B35", (Series("strip", STRIP, _mat("damping", 4, 2), "solid", 0),)),
    ),
    "Steady forces": (
        PlotSpec("RAW", "added resistance", "D", (
            Series("strip EXACT free", STRIP, _steady("added_resistance", "exact", "free"), "solid", 0),
            Series("strip NSM free", STRIP, _steady("added_resistance", "nsm", "free"), "dashdot", 2),
            Series("strip EXACT fixed", STRIP, _steady("added_resistance", "exact", "fixed"), "dot", 0),
            Series("strip NSM fixed", STRIP, _steady("added_resistance", "nsm", "fixed"), "dot", 2),
            Series("STAwave-2", FORM, _f_ar("stawave2"), "dash", 1),
            Series("Liu 2020", FORM, _f_ar("liu2020"), "dash", 4))),
        PlotSpec("SWAY", "steady sway force", "D", (
            Series("strip EXACT free", STRIP, _steady("sway_force", "exact", "free"), "solid", 0),
            Series("strip EXACT fixed", STRIP, _steady("sway_force", "exact", "fixed"), "dot", 0))),
        PlotSpec("YAW", "steady yaw moment", "N", (
            Series("strip EXACT free", STRIP, _steady("yaw_moment", "exact", "free"), "solid", 0),
            Series("strip EXACT fixed", STRIP, _steady("yaw_moment", "exact", "fixed"), "dot", 0))),
    ),
}


def formula_series(series: Series, fres, n: int, notes: list | None = None):
    """The formula curve (n,) or None when the result lacks it; warnings (engine.RangeWarning of a
    lazily evaluated quantity) are appended to ``notes`` instead of raised."""
    import warnings

    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            y = _flat(series.get(fres), n)
        if notes is not None:
            for w in caught:
                t = str(w.message)
                if t not in notes:
                    notes.append(t)
        return y
    except Exception:  # noqa: BLE001 - a quantity the formula side does not carry (yet)
        return None


def strip_series(series: Series, sres, i: int, j: int):
    try:
        return np.asarray(series.get(sres, i, j)).reshape(-1)
    except Exception:  # noqa: BLE001 - a quantity the strip side does not carry (yet)
        return None


# ---------------------------------------------------------------- comparison table

COMPARE = (  # (column of the comparison table, engine.compare's quantity name); complex ones shown as |·|
    ("A33", "A33"), ("A55", "A55"), ("B33", "B33"), ("B55", "B55"),
    ("|E3S|", "E3S"), ("|E5S|", "E5S"), ("|heave|", "rao_heave"), ("|pitch|", "rao_pitch"),
    ("R_AW", "added_resistance"),
)
COMPARE_AR = "liu2020"  # the formula side's empirical added resistance in the table (engine.compare's default)


def formula_side(fres, names, nondim: bool) -> dict:
    """{quantity: (n_speed, n_heading, n_wavelength)} of a FormulaResult as engine.compare pairs them
    (same names, same seed 000 non-dimensional forms), for the table before a strip run exists."""
    p, rho, g = fres.particulars, fres.rho, fres.g
    out = {}
    for n in names:
        v = np.asarray(fres.added_resistance(COMPARE_AR) if n == "added_resistance" else getattr(fres, n))
        if nondim:
            if n == "rao_heave":
                sc = 1.0
            elif n == "rao_pitch":
                sc = 1.0 / (np.asarray(fres.omega) ** 2 / g)[None, None, :]
            elif n == "added_resistance":
                sc = p.L / (rho * g * p.B ** 2)
            else:
                sc = fres.nondim_scale(n)
            v = v * sc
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
