"""What a study keeps per variant: pluggable outputs, each computed on both sides (formula and strip).

An output is a small frozen record with a ``name`` (its key in the spec's ``outputs``), and:

* ``check(problems, spec)``: add a problem naming the field for anything wrong;
* ``extra_wavelengths()``: λ/L the run must include (the coefficients' own);
* ``variables(spec)``: ``{variable: (dims, shape, long_name, units)}``, dims after ``variant``;
* ``compute(ctx)``: ``{variable: array}`` for one variant (:class:`Context`), NaN where a side is not run.

Every variable has a leading ``side`` dimension ("formula", "strip"). Names, units and long names come
from :mod:`engine.variables` where the quantity is one of its variables. :data:`OUTPUTS` registers them.
``seastate`` and ``operability`` go through ``engine.seaway`` (issue 16): the sea state's statistics of
each side are computed once per variant and shared (:attr:`Context.cache`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, Problems
from ..variables import SYMBOLS, unit

SIDES = ("formula", "strip")

# coefficient name -> (strip getter, formula getter, engine.variables name, influenced_dof, dof)
_DOF = {"heave": 2, "pitch": 4}


def _strip_value(r, name):
    i, j = {"3": 2, "5": 4}[name[1]], {"3": 2, "5": 4}[name[-1]]
    if name[0] == "A":
        return r.added_mass[..., i, j]
    if name[0] == "B":
        return r.damping[..., i, j]
    if name[0] == "E":
        return np.abs(r.exciting("exact")[..., i])
    return np.abs(r.rao("exact")[..., j])


def _formula_value(f, name):
    if name[0] in "AB":
        v = getattr(f, name)
        return np.full(f.shape, np.nan) if v is None else np.broadcast_to(np.asarray(v, float), f.shape)
    if name[0] == "E":
        return np.abs(np.broadcast_to(getattr(f, name), f.shape))
    return np.abs(np.broadcast_to(f.rao_heave if name == "X3" else f.rao_pitch, f.shape))


COEFFICIENTS = {
    "A33": "added_mass", "A55": "added_mass", "A35": "added_mass", "B33": "damping", "B55": "damping",
    "B35": "damping", "E3": "exciting", "E5": "exciting", "X3": "rao", "X5": "rao",
}
"""Coefficient names a study may keep (seed symbols of engine.variables.SYMBOLS); E and X are amplitudes."""


def _coef_label(name):
    s = SYMBOLS[name]
    dofs = [_DOF[s.sel[k]] for k in ("influenced_dof", "dof") if k in s.sel]
    var = COEFFICIENTS[name]
    if var in ("added_mass", "damping"):
        u = unit(var, dofs[0], dofs[1])
    elif var == "exciting":
        u = unit(var, dofs[0])
    else:
        u = unit(var, None, dofs[0])
    amp = " amplitude" if var in ("exciting", "rao") else ""
    return s.long_name + amp, u


@dataclass(frozen=True)
class Context:
    """One variant's runs, as an output's ``compute`` reads them."""

    spec: object
    hull: object
    formula: object  # engine.FormulaResult or None
    strip: object  # engine.StripResult or None
    notes: list
    cache: dict = field(default_factory=dict)  # {(side, key): a SeawayResult, ...} shared by the outputs

    @property
    def wavelength_ratios(self) -> np.ndarray:
        return np.asarray(self.spec.wavelength_ratios, float)

    @property
    def omega(self) -> np.ndarray:
        """(n_wavelength,) wave frequency ω0 = √(2πg/λ), rad/s."""
        r = self.strip if self.strip is not None else self.formula
        return np.asarray(r.omega, float)

    def shape(self) -> tuple:
        c = self.spec.run_conditions
        return (len(c.froude), len(c.headings_deg), len(c.wavelength_ratios))

    def sides(self, strip_fn, formula_fn) -> np.ndarray:
        """(2, ...) of formula_fn(formula) and strip_fn(strip), NaN for a side not run."""
        out = []
        for res, fn in ((self.formula, formula_fn), (self.strip, strip_fn)):
            out.append(None if res is None else np.asarray(fn(res), float))
        like = next(o for o in out if o is not None)
        return np.stack([np.full(like.shape, np.nan) if o is None else o for o in out])


def _grid_dims(spec):
    c = spec.conditions
    return ("side", "froude", "heading_deg"), (2, len(c.froude), len(c.headings_deg))


def _numbers(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x) for x in v)


@dataclass(frozen=True)
class Coefficients:
    """Coefficients at chosen λ/L: added mass, damping, exciting-force and RAO amplitudes (heave, pitch).

    Parameters
    ----------
    wavelength_ratios : tuple of float
        The λ/L they are kept at (added to the run's wavelengths).
    names : tuple of str
        Among :data:`COEFFICIENTS`; the strip side's E and X use its 'exact' exciting force.
    """

    wavelength_ratios: tuple = (1.0,)
    names: tuple = ("A33", "B33", "A55", "B55", "E3", "E5")
    name = "coefficients"

    def check(self, p: Problems, spec, f="outputs.coefficients"):
        if not _numbers(self.wavelength_ratios) or any(w <= 0 for w in self.wavelength_ratios):
            p.add(f"{f}.wavelength_ratios", self.wavelength_ratios, "λ/L values > 0")
        bad = [n for n in self.names if n not in COEFFICIENTS] if isinstance(self.names, tuple) else [self.names]
        if bad or not self.names:
            p.add(f"{f}.names", list(bad) or [], "names among " + ", ".join(COEFFICIENTS))

    def extra_wavelengths(self):
        return tuple(self.wavelength_ratios)

    def to_dict(self):
        return {"wavelength_ratios": list(self.wavelength_ratios), "names": list(self.names)}

    def variables(self, spec):
        dims, shape = _grid_dims(spec)
        wl = tuple(sorted(set(self.wavelength_ratios)))
        out = {}
        for n in self.names:
            ln, u = _coef_label(n)
            out[n] = (dims + ("wavelength_ratio",), shape + (len(wl),), ln, u)
        return out

    def compute(self, ctx: Context):
        wl = ctx.wavelength_ratios
        k = np.array([int(np.flatnonzero(wl == w)[0]) for w in sorted(set(self.wavelength_ratios))])
        return {n: ctx.sides(lambda r: _strip_value(r, n), lambda f: _formula_value(f, n))[..., k] for n in self.names}


@dataclass(frozen=True)
class RaoPeaks:
    """The largest RAO amplitude over the run's λ/L and the λ/L where it stands (heave, pitch).

    A peak at the first or last λ/L is the grid's edge, not necessarily a resonance (docs/study.md).
    """

    dofs: tuple = ("heave", "pitch")
    name = "rao_peaks"

    def check(self, p: Problems, spec, f="outputs.rao_peaks"):
        if not self.dofs or any(d not in _DOF for d in self.dofs):
            p.add(f"{f}.dofs", list(self.dofs), "one or both of 'heave', 'pitch' (the DOFs both sides give)")

    def extra_wavelengths(self):
        return ()

    def to_dict(self):
        return {"dofs": list(self.dofs)}

    def variables(self, spec):
        dims, shape = _grid_dims(spec)
        out = {}
        for d in self.dofs:
            out[f"{d}_rao_peak"] = (dims, shape, f"Largest {d} RAO amplitude over λ/L", unit("rao", None, _DOF[d]))
            out[f"{d}_rao_peak_wavelength_ratio"] = (dims, shape, f"λ/L of the largest {d} RAO amplitude", "-")
        return out

    def compute(self, ctx: Context):
        wl = ctx.wavelength_ratios
        out = {}
        for d in self.dofs:
            amp = ctx.sides(lambda r: np.abs(r.rao("exact")[..., _DOF[d]]),
                            lambda f: np.abs(np.broadcast_to(f.rao_heave if d == "heave" else f.rao_pitch, f.shape)))
            ok = np.isfinite(amp).any(axis=-1)
            i = np.argmax(np.where(np.isfinite(amp), amp, -np.inf), axis=-1)
            peak = np.take_along_axis(amp, i[..., None], -1)[..., 0]
            out[f"{d}_rao_peak"] = np.where(ok, peak, np.nan)
            out[f"{d}_rao_peak_wavelength_ratio"] = np.where(ok, wl[i], np.nan)
        return out


FORMULA_RESISTANCE = ("stawave2", "liu2020")


@dataclass(frozen=True)
class SeaState:
    """Mean added resistance in long-crested sea states, by ``engine.seaway`` (docs/seaway.md, (34)).

    Parameters
    ----------
    Hs_m : tuple of float
        Significant wave heights, m (one per sea state).
    Tp_s : tuple of float
        Peak periods, s, paired with ``Hs_m`` (or give ``T1_s``, the mean periods).
    T1_s : tuple of float
        Mean periods T_1, s, instead of ``Tp_s``.
    formula_method : {'stawave2', 'liu2020'}
        The formula side's empirical added resistance; the strip side's is the 'exact' free ship's.

    The spectrum is ``engine.Spectrum.ittc`` (ITTC/Bretschneider) and the sum ``engine.seaway``'s: the
    RAOs and R_AW/ζa² on its fine ω grid over the run's frequency range.
    """

    Hs_m: tuple = (3.0,)
    Tp_s: tuple | None = (10.0,)
    T1_s: tuple | None = None
    formula_method: str = "stawave2"
    name = "seastate"

    def __post_init__(self):
        for k in ("Hs_m", "Tp_s", "T1_s"):
            v = getattr(self, k)
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                object.__setattr__(self, k, (v,))
            elif isinstance(v, list):
                object.__setattr__(self, k, tuple(v))

    @property
    def periods(self) -> tuple:
        return self.Tp_s if self.Tp_s is not None else self.T1_s

    def check(self, p: Problems, spec, f="outputs.seastate"):
        if not _numbers(self.Hs_m) or any(h <= 0 for h in self.Hs_m):
            p.add(f"{f}.Hs_m", self.Hs_m, "significant wave heights > 0 m")
        if (self.Tp_s is None) == (self.T1_s is None):
            p.add(f"{f}.Tp_s", self.Tp_s, "the peak periods Tp_s or the mean periods T1_s (one of the two)")
        else:
            key = "Tp_s" if self.Tp_s is not None else "T1_s"
            per = self.periods
            if not _numbers(per) or any(t <= 0 for t in per):
                p.add(f"{f}.{key}", per, "periods > 0 s")
            elif _numbers(self.Hs_m) and len(per) != len(self.Hs_m):
                p.add(f"{f}.{key}", per, f"one period per wave height ({len(self.Hs_m)})")
        if self.formula_method not in FORMULA_RESISTANCE:
            p.add(f"{f}.formula_method", self.formula_method, "'stawave2' or 'liu2020'")

    def extra_wavelengths(self):
        return ()

    def to_dict(self):
        d = {"Hs_m": list(self.Hs_m), "formula_method": self.formula_method}
        d["Tp_s" if self.Tp_s is not None else "T1_s"] = list(self.periods)
        return d

    def spectra(self):
        """One ``engine.Spectrum.ittc`` per sea state."""
        from ..seaway import Spectrum

        if self.Tp_s is not None:
            return [Spectrum.ittc(h, Tp=t) for h, t in zip(self.Hs_m, self.Tp_s)]
        return [Spectrum.ittc(h, T1=t) for h, t in zip(self.Hs_m, self.T1_s)]

    def variables(self, spec):
        dims, shape = _grid_dims(spec)
        n = len(self.Hs_m)
        return {"mean_added_resistance": (dims + ("seastate",), shape + (n,),
                                          "Mean added resistance in the sea state, 2∫S·R_AW/ζa² dω (+ opposing "
                                          "forward motion)", "N"),
                "seastate_energy_fraction": (("seastate",), (n,),
                                             "Fraction of the spectrum's m0 within the run's wave frequencies", "-")}

    def seaways(self, ctx: Context, run):
        """engine.seaway of ``run`` in each sea state: the first computed, the others by ``with_spectrum``."""
        from ..seaway import seaway

        key = (id(run), "seastate")
        if key not in ctx.cache:
            spectra = self.spectra()
            first = seaway(run, spectra[0], ar_method=self.formula_method)
            ctx.cache[key] = [first] + [first.with_spectrum(s) for s in spectra[1:]]
            ctx.cache[(id(run), "seaway")] = first
            for r in ctx.cache[key]:
                ctx.notes.extend(n for n in r.notes if n not in ctx.notes and not n.startswith("sea state:"))
        return ctx.cache[key]

    def compute(self, ctx: Context):
        means = ctx.sides(lambda r: np.stack([w.mean_added_resistance for w in self.seaways(ctx, r)], -1),
                          lambda f: np.stack([w.mean_added_resistance for w in self.seaways(ctx, f)], -1))
        run = ctx.strip if ctx.strip is not None else ctx.formula
        fractions = np.asarray([w.coverage for w in self.seaways(ctx, run)], float)
        return {"mean_added_resistance": means, "seastate_energy_fraction": fractions}


CRITERIA = ("nordforsk_merchant",)
_SCATTERS: dict = {}  # {scatter option: ScatterDiagram} of this process


@dataclass(frozen=True)
class Operability:
    """Percentage operability over a scatter diagram, by ``engine.operability`` (docs/seaway.md (38)-(42)).

    Parameters
    ----------
    scatter : str
        'example' (``engine.ScatterDiagram.example()``, the IACS Rec. 34 North Atlantic table, transcribed,
        unverified) or the path of a CSV/XLSX scatter diagram (``engine.ScatterDiagram.read``; a relative
        path is relative to the current folder when the study runs).
    criteria : {'nordforsk_merchant'}
        The criteria, evaluated for each variant's own L, B and d (``engine.seaway.nordforsk_merchant``).
    rule : {'centre', 'upper'}
        The cell rule of ``engine.operability``.

    Long-crested, ITTC/Bretschneider in the scatter's period kind; a criterion a side cannot evaluate (roll
    and lateral acceleration on the formula side) is left out on that side (engine.operability's notes).
    """

    scatter: str = "example"
    criteria: str = "nordforsk_merchant"
    rule: str = "centre"
    name = "operability"

    def check(self, p: Problems, spec, f="outputs.operability"):
        if not isinstance(self.scatter, str) or not self.scatter:
            p.add(f"{f}.scatter", self.scatter, "'example' or the path of a CSV/XLSX scatter diagram")
        if self.criteria not in CRITERIA:
            p.add(f"{f}.criteria", self.criteria, "'nordforsk_merchant'")
        if self.rule not in ("centre", "upper"):
            p.add(f"{f}.rule", self.rule, "'centre' or 'upper'")

    def extra_wavelengths(self):
        return ()

    def to_dict(self):
        return {"scatter": self.scatter, "criteria": self.criteria, "rule": self.rule}

    def diagram(self):
        """The scatter diagram, read once per process (every variant of a worker shares it)."""
        from ..seaway import ScatterDiagram

        if self.scatter not in _SCATTERS:
            _SCATTERS[self.scatter] = (ScatterDiagram.example() if self.scatter == "example"
                                       else ScatterDiagram.read(self.scatter))
        return _SCATTERS[self.scatter]

    def criteria_for(self, hull):
        from ..seaway import nordforsk_merchant

        P = hull.particulars
        return nordforsk_merchant(P.L, P.B, P.d)

    def variables(self, spec):
        dims, shape = _grid_dims(spec)
        return {"operability": (dims, shape, "Percentage operability over the scatter diagram (NORDFORSK 1987 "
                                "criteria, long-crested)", "%")}

    def compute(self, ctx: Context):
        from ..seaway import operability

        scatter, crit = self.diagram(), self.criteria_for(ctx.hull)

        def one(run):
            # a side's seaway statistics (the seastate output's) bring their transfers: not built twice
            src = ctx.cache.get((id(run), "seaway"), run)
            op = operability(src, scatter, crit, rule=self.rule)
            ctx.notes.extend(n for n in op.notes if n not in ctx.notes)
            return op.percent

        return {"operability": ctx.sides(one, one)}


OUTPUTS = {cls.name: cls for cls in (Coefficients, RaoPeaks, SeaState, Operability)}
"""{name: output record type}: the outputs a spec may ask for (pluggable: add a record with the same methods)."""

LATER: dict = {}


def default_outputs() -> tuple:
    """Coefficients at λ/L = 1, the heave and pitch RAO peaks and the mean added resistance at H_s 3 m, T_p 10 s."""
    return (Coefficients(), RaoPeaks(), SeaState())


def outputs_from(outs) -> tuple:
    """Output records from a dict {name: options} (the JSON form) or an iterable of records."""
    p = Problems()
    records = []
    if isinstance(outs, dict):
        for name, opts in outs.items():
            if name in LATER:
                p.add(f"outputs.{name}", opts, LATER[name])
                continue
            if name not in OUTPUTS:
                p.add(f"outputs.{name}", opts, "an output among " + ", ".join(OUTPUTS))
                continue
            if not isinstance(opts, dict):
                p.add(f"outputs.{name}", opts, "an object of the output's options (may be {})")
                continue
            cls = OUTPUTS[name]
            try:
                conv = {k: tuple(v) if isinstance(v, list) else v for k, v in opts.items()}
                records.append(cls(**conv))
            except TypeError:
                known = [k for k in cls.__dataclass_fields__]
                p.add(f"outputs.{name}", sorted(opts), "options among " + ", ".join(known))
    else:
        for o in outs:
            if type(o) not in OUTPUTS.values():
                p.add("outputs", type(o).__name__, "output records (Coefficients, RaoPeaks, SeaState, Operability) or a dict")
            else:
                records.append(o)
    names = [r.name for r in records]
    if len(set(names)) != len(names):
        p.add("outputs", names, "each output once")
    if not records and not p:
        p.add("outputs", outs, "at least one output")
    if p:
        raise InputError(p.items)
    return tuple(records)


def all_variables(spec) -> dict:
    """{variable: (dims, shape, long_name, units)} of every output of ``spec``, in order."""
    out = {}
    for o in spec.outputs:
        out.update(o.variables(spec))
    return out

