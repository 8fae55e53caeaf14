"""The study specification: a frozen record, and the same as JSON (docs/study.md has the schema).

A study is: the variants (a grid, a seeded Latin hypercube or a table of parameter values), the base
every variant is made from (particulars synthesised by ``hull_from_particulars``, or a loaded hull
scaled in L, B and d), the conditions and strip options every variant is run at, the methods
(formulas and/or strip) and the outputs wanted (engine/study/outputs.py). ``StudySpec.from_dict``
reads the JSON form, ``to_dict`` writes it; both validate, and every problem names its field
(``variants.parameters.Cb``, ``outputs.seastate.Hs_m``) as :class:`engine.InputError` promises.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

from ..errors import InputError, Problems
from ..model import Conditions, Particulars, StripOptions

VARIANT_KINDS = ("grid", "lhs", "table")
BASE_KINDS = ("particulars", "hull", "example")
METHODS = ("formulas", "strip")

# parameters a variant may set, with their units; ratios set a dimension from the one before it
DIMENSIONS = ("L", "B", "d", "L/B", "B/d")
SHAPE_PARAMETERS = ("Cb", "Cw", "xf", "LCB/L")
MASS_PARAMETERS = ("KG", "GM", "kxx", "kyy", "kzz")
PARAMETER_UNITS = {"L": "m", "B": "m", "d": "m", "L/B": "-", "B/d": "-", "Cb": "-", "Cw": "-", "xf": "m",
                   "LCB/L": "-", "KG": "m", "GM": "m", "kxx": "m", "kyy": "m", "kzz": "m"}
"""Every parameter name a study may vary, with its unit. ``LCB/L`` sets LCB = LCF = LCG (level trim)."""

MAX_VARIANTS = 100_000


def parameter_key(name: str) -> str:
    """The dataset/NetCDF name of a parameter: ``L/B`` -> ``L_over_B`` (a NetCDF name has no '/')."""
    return name.replace("/", "_over_")


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _tuple(v):
    if isinstance(v, (list, tuple)):
        return tuple(v)
    return (v,)


@dataclass(frozen=True)
class Variants:
    """How the variants are made.

    Parameters
    ----------
    kind : {'grid', 'lhs', 'table'}
        'grid': every combination of the values (first parameter slowest); 'lhs': ``n`` points of a
        Latin hypercube (scipy.stats.qmc, seeded by ``seed``) in the ranges; 'table': one variant per row.
    parameters : tuple of (name, tuple of float)
        Per parameter (:data:`PARAMETER_UNITS`): its values (grid), its (low, high) range (lhs) or its
        column (table, all columns of one length).
    n : int
        Number of Latin-hypercube points (lhs only).
    seed : int
        Seed of the Latin hypercube (lhs only): the same seed gives the same variants.
    """

    kind: str = "grid"
    parameters: tuple = ()
    n: int = 0
    seed: int = 0

    def __post_init__(self):
        params = self.parameters
        if isinstance(params, dict):
            params = tuple(params.items())
        object.__setattr__(self, "parameters", tuple((str(k), _tuple(v)) for k, v in params))

    @property
    def names(self) -> tuple:
        """The parameter names, in the order given."""
        return tuple(k for k, _ in self.parameters)

    def check(self, p: Problems, base_kind: str, f: str = "variants") -> None:
        """Add a problem naming the field for everything wrong (see :meth:`StudySpec.validate`)."""
        if self.kind not in VARIANT_KINDS:
            p.add(f"{f}.kind", self.kind, "'grid', 'lhs' or 'table'")
            return
        if not self.parameters:
            p.add(f"{f}.parameters", {}, "at least one parameter with its values")
        allowed = DIMENSIONS + MASS_PARAMETERS + (SHAPE_PARAMETERS if base_kind == "particulars" else ())
        names = self.names
        for name, values in self.parameters:
            pf = f"{f}.parameters.{name}"
            if name not in allowed:
                p.add(pf, name, "a parameter among " + ", ".join(allowed)
                      + ("" if base_kind == "particulars" else " (a loaded hull is scaled in L, B, d only)"))
                continue
            if not values or not all(_number(v) for v in values):
                p.add(pf, list(values), "finite numbers")
                continue
            if self.kind == "lhs" and (len(values) != 2 or not values[0] < values[1]):
                p.add(pf, list(values), "a range [low, high] with low < high")
            if self.kind != "lhs" and name not in ("xf", "LCB/L") and any(v <= 0 for v in values):
                p.add(pf, list(values), "values > 0")
        for a, b in (("B", "L/B"), ("d", "B/d")):
            if a in names and b in names:
                p.add(f"{f}.parameters", f"{a} and {b}", f"one of {a} and {b} (both set {a})")
        if "KG" in names and "GM" in names:
            p.add(f"{f}.parameters", "KG and GM", "one of KG and GM (both set the height of G)")
        if "LCB/L" in names and "xf" in names:
            p.add(f"{f}.parameters", "LCB/L and xf", "one of LCB/L and xf (both set the LCF)")
        if len(set(names)) != len(names):
            p.add(f"{f}.parameters", list(names), "each parameter once")
        if self.kind == "lhs":
            if not (isinstance(self.n, int) and not isinstance(self.n, bool) and 1 <= self.n <= MAX_VARIANTS):
                p.add(f"{f}.n", self.n, f"a whole number of variants from 1 to {MAX_VARIANTS}")
            if not (isinstance(self.seed, int) and not isinstance(self.seed, bool) and self.seed >= 0):
                p.add(f"{f}.seed", self.seed, "a whole number ≥ 0 (the same seed gives the same variants)")
        elif self.kind == "table":
            lengths = {len(v) for _, v in self.parameters}
            if len(lengths) > 1:
                p.add(f"{f}.parameters", {k: len(v) for k, v in self.parameters}, "columns of one length (one row a variant)")
        else:
            count = math.prod(len(v) for _, v in self.parameters) if self.parameters else 0
            if count > MAX_VARIANTS:
                p.add(f"{f}.parameters", count, f"at most {MAX_VARIANTS} combinations")

    def to_dict(self) -> dict:
        d = {"kind": self.kind, "parameters": {k: list(v) for k, v in self.parameters}}
        if self.kind == "lhs":
            d.update(n=self.n, seed=self.seed)
        return d


@dataclass(frozen=True)
class Base:
    """What every variant is made from.

    Parameters
    ----------
    kind : {'particulars', 'hull', 'example'}
        'particulars': a hull synthesised by ``engine.hull_from_particulars`` from ``particulars`` with
        the variant's values; 'hull': the hull file at ``path`` (``engine.load_hull`` with ``load``)
        scaled in L, B and d; 'example': the example hull ``example`` scaled likewise.
    particulars : engine.Particulars
        The base particulars (kind 'particulars').
    path : str
        The hull file (kind 'hull'); relative to the spec file's folder when read by ``load_study``.
    load : tuple of (keyword, value)
        Keywords for ``engine.load_hull`` (x_positive, draft, KG, ...), kind 'hull'.
    example : str
        An ``engine.example_hulls()`` name (kind 'example').
    n_sections : int
        Section intervals along the length of every variant (even), default 40.

    Notes
    -----
    Mass properties scale with the variant: KG (or OG, GM) with d, k_xx with B, k_yy, k_zz and LCG with L,
    unless a parameter sets them; GM_L is recomputed from the geometry.
    """

    kind: str = "particulars"
    particulars: Particulars | None = None
    path: str | None = None
    load: tuple = ()
    example: str | None = None
    n_sections: int = 40

    def __post_init__(self):
        if isinstance(self.particulars, dict):
            object.__setattr__(self, "particulars", _particulars(self.particulars))
        if isinstance(self.load, dict):
            object.__setattr__(self, "load", tuple(sorted(self.load.items())))

    def check(self, p: Problems, f: str = "base") -> None:
        if self.kind not in BASE_KINDS:
            p.add(f"{f}.kind", self.kind, "'particulars', 'hull' or 'example'")
            return
        if self.kind == "particulars":
            if not isinstance(self.particulars, Particulars):
                p.add(f"{f}.particulars", self.particulars, "the base particulars (L, B, d, Cb, Cw, ...)")
            else:
                try:
                    self.particulars.validate()
                except InputError as exc:
                    for pr in exc.problems:
                        p.add(f"{f}.particulars.{pr.field}", pr.value, pr.allowed)
        elif self.kind == "hull" and not (isinstance(self.path, str) and self.path.strip()):
            p.add(f"{f}.path", self.path, "the hull file to scale (.json, .csv, .xlsx)")
        elif self.kind == "example":
            from ..hull import example_hulls

            if self.example not in example_hulls():
                p.add(f"{f}.example", self.example, "one of " + ", ".join(example_hulls()))
        ns = self.n_sections
        if not (isinstance(ns, int) and not isinstance(ns, bool) and 2 <= ns <= 2000 and ns % 2 == 0):
            p.add(f"{f}.n_sections", ns, "an even whole number of section intervals from 2 to 2000")

    def to_dict(self) -> dict:
        d = {"kind": self.kind, "n_sections": self.n_sections}
        if self.kind == "particulars" and isinstance(self.particulars, Particulars):
            d["particulars"] = {k: v for k, v in self.particulars.as_dict().items()
                                if not (isinstance(v, float) and math.isnan(v))}
        if self.kind == "hull":
            d.update(path=self.path, load=dict(self.load))
        if self.kind == "example":
            d["example"] = self.example
        return d


def _rows_to_columns(v: dict) -> dict:
    """A table given as ``rows`` (a list of {parameter: value}) as ``parameters`` columns."""
    if "rows" not in v:
        return v
    rows = v["rows"]
    if not (isinstance(rows, list) and rows and all(isinstance(r, dict) for r in rows)):
        raise InputError.single("variants.rows", rows, "a list of rows, each {parameter: value}")
    names = list(dict.fromkeys(k for r in rows for k in r))
    missing = [i for i, r in enumerate(rows) if set(r) != set(names)]
    if missing:
        raise InputError.single("variants.rows", missing[:10], "rows that each give every parameter: " + ", ".join(names))
    out = {k: w for k, w in v.items() if k != "rows"}
    out["parameters"] = {k: [r[k] for r in rows] for k in names}
    return out


def _particulars(d: dict):
    names = {f.name for f in fields(Particulars)}
    unknown = set(d) - names
    if unknown:
        raise InputError([(f"base.particulars.{k}", d[k], "a field of engine.Particulars: " + ", ".join(sorted(names)))
                          for k in sorted(unknown)])
    return Particulars(**{k: (math.nan if v is None else v) for k, v in d.items()})


STUDY_FREQUENCY_GRID = 48
"""A study's default ``StripOptions.frequency_grid`` (issue 14: the grid mode where dense grids pay). At 48 the
grid mode's largest deviation from the direct solution, relative to each quantity's peak over the modified Wigley
and S-175 sweeps of docs/strip.md ("Frequency grid"), is 8.7e-5 for the RAOs, 5.2e-5 for the added resistance,
3.4e-4 for the exciting forces and 4.4e-4 for the damping."""


@dataclass(frozen=True)
class StudySpec:
    """A design-space study: variants × conditions, formula and strip side by side (docs/study.md).

    Parameters
    ----------
    variants : Variants or dict
        How the variants are made.
    base : Base or dict
        What every variant is made from.
    conditions : engine.Conditions or dict
        Speeds × headings × wavelengths of every variant (the coefficient λ/L are added to the wavelengths).
    methods : tuple of {'formulas', 'strip'}
        The sides to compute; a side left out is NaN in the result.
    outputs : tuple of output records, or dict
        What is kept per variant (engine/study/outputs.py: 'coefficients', 'rao_peaks', 'seastate').
    strip_options : engine.StripOptions or dict
        The strip run's numerical options. The default, and a dict's missing fields, are engine.StripOptions'
        defaults except ``frequency_grid=STUDY_FREQUENCY_GRID`` (48): a study's dense grids solve the 2D
        sections at 48 wavenumbers and interpolate (within 5e-4 of each quantity's peak, docs/strip.md,
        "Frequency grid"); a run with at most 48 distinct encounter frequencies is solved directly, and
        ``{"frequency_grid": 0}`` asks for the direct solution everywhere.
    name : str
        The study's name, as reports show it.

    Raises
    ------
    engine.InputError
        Every problem found, each naming its field (``variants.parameters.Cb``, ``outputs.seastate.Hs_m``).

    Examples
    --------
    >>> from seasheet import engine
    >>> spec = engine.StudySpec(variants={"kind": "grid", "parameters": {"Cb": [0.55, 0.65]}},
    ...                         base={"particulars": {"L": 100, "B": 15, "d": 6, "Cb": 0.6, "Cw": 0.75}},
    ...                         conditions={"froude": 0.1, "wavelength_ratios": [0.8, 1.0, 1.2]})
    >>> spec.n_variants
    2
    """

    variants: Variants = field(default_factory=Variants)
    base: Base = field(default_factory=Base)
    conditions: Conditions = field(default_factory=Conditions)
    methods: tuple = METHODS
    outputs: tuple = None
    strip_options: StripOptions = field(default_factory=lambda: StripOptions(frequency_grid=STUDY_FREQUENCY_GRID))
    name: str = "study"

    def __post_init__(self):
        from .outputs import default_outputs, outputs_from

        p = Problems()
        conv = {}
        for key, kind in (("variants", Variants), ("base", Base)):
            v = getattr(self, key)
            if isinstance(v, dict):
                try:
                    conv[key] = kind(**(_rows_to_columns(v) if key == "variants" else v))
                except InputError as exc:
                    p.items.extend(exc.problems)
                except TypeError as exc:
                    p.add(key, sorted(v), f"the fields of a study's {key} ({exc})")
        for key, kind in (("conditions", Conditions), ("strip_options", StripOptions)):
            v = getattr(self, key)
            if isinstance(v, dict):
                try:
                    conv[key] = kind(**({"frequency_grid": STUDY_FREQUENCY_GRID, **v} if key == "strip_options" else v))
                except InputError as exc:
                    for pr in exc.problems:
                        p.add(f"{key}.{pr.field}", pr.value, pr.allowed)
                except TypeError as exc:
                    p.add(key, sorted(v), f"the fields of engine.{kind.__name__} ({exc})")
        outs = self.outputs
        if outs is None:
            outs = default_outputs()
        try:
            conv["outputs"] = outputs_from(outs)
        except InputError as exc:
            p.items.extend(exc.problems)
        methods = tuple(self.methods) if isinstance(self.methods, (list, tuple)) else (self.methods,)
        conv["methods"] = methods
        conv.setdefault("outputs", ())  # the outputs' own problems are already in p
        failed = {pr.field.split(".")[0] for pr in p.items}  # reported once, not again as the wrong type
        for k, v in conv.items():
            object.__setattr__(self, k, v)
        p.items.extend(self._problems(skip=failed).items)
        p.raise_if_any()

    def validate(self) -> StudySpec:
        """Check the whole spec; every problem names its field. Returns ``self``."""
        self._problems().raise_if_any()
        return self

    def _problems(self, skip=frozenset()) -> Problems:
        p = Problems()
        if "variants" not in skip and not isinstance(self.variants, Variants):
            p.add("variants", self.variants, "a grid, lhs or table of parameters")
        if "base" not in skip and not isinstance(self.base, Base):
            p.add("base", self.base, "the base of the variants (particulars, hull or example)")
        if isinstance(self.variants, Variants) and isinstance(self.base, Base):
            self.base.check(p)
            self.variants.check(p, self.base.kind)
        if "conditions" not in skip and not isinstance(self.conditions, Conditions):
            p.add("conditions", self.conditions, "an engine.Conditions (froude, headings_deg, wavelength_ratios)")
        if "strip_options" not in skip and not isinstance(self.strip_options, StripOptions):
            p.add("strip_options", self.strip_options, "an engine.StripOptions")
        if not self.methods or any(m not in METHODS for m in self.methods) or len(set(self.methods)) != len(self.methods):
            p.add("methods", list(self.methods), "one or both of 'formulas', 'strip', each once")
        if not isinstance(self.name, str):
            p.add("name", self.name, "a text")
        for out in self.outputs:
            out.check(p, self)
        return p

    # --- what follows from the spec ----------------------------------------------------------------
    @property
    def n_variants(self) -> int:
        """How many variants the study has."""
        v = self.variants
        if v.kind == "lhs":
            return v.n
        if v.kind == "table":
            return len(v.parameters[0][1])
        return math.prod(len(vals) for _, vals in v.parameters)

    @property
    def wavelength_ratios(self) -> tuple:
        """The run's λ/L: the conditions' and every output's extra ones, sorted."""
        extra = [w for out in self.outputs for w in out.extra_wavelengths()]
        return tuple(sorted(set(self.conditions.wavelength_ratios) | set(extra)))

    @property
    def run_conditions(self) -> Conditions:
        """The conditions every variant is run at (:attr:`wavelength_ratios` as the wavelengths)."""
        return replace(self.conditions, wavelength_ratios=self.wavelength_ratios)

    def output(self, name: str):
        """The output record called ``name``, or None."""
        return next((o for o in self.outputs if o.name == name), None)

    # --- JSON --------------------------------------------------------------------------------------
    def to_dict(self) -> dict:
        """The JSON form (:meth:`from_dict` reads it back to an equal spec)."""
        c = self.conditions
        return {"name": self.name, "variants": self.variants.to_dict(), "base": self.base.to_dict(),
                "conditions": {"froude": list(c.froude), "headings_deg": list(c.headings_deg),
                               "wavelength_ratios": list(c.wavelength_ratios)},
                "methods": list(self.methods),
                "strip_options": {f.name: getattr(self.strip_options, f.name) for f in fields(self.strip_options)},
                "outputs": {o.name: o.to_dict() for o in self.outputs}}

    @classmethod
    def from_dict(cls, d: dict) -> StudySpec:
        """A spec from its JSON form; unknown keys are errors naming them."""
        if not isinstance(d, dict):
            raise InputError.single("spec", type(d).__name__, "a JSON object (see docs/study.md)")
        allowed = {f.name for f in fields(cls)}
        unknown = sorted(set(d) - allowed)
        if unknown:
            raise InputError([(k, d[k], "a study field: " + ", ".join(sorted(allowed))) for k in unknown])
        return cls(**d)

    def to_json(self) -> str:
        """The JSON text of :meth:`to_dict`."""
        return json.dumps(self.to_dict(), indent=2, ensure_ascii=False, allow_nan=False)

    def fingerprint(self) -> str:
        """A hash of the spec's JSON form: saved partial results resume only under the same study."""
        return hashlib.sha256(json.dumps(self.to_dict(), sort_keys=True).encode()).hexdigest()[:16]


def load_study(path) -> StudySpec:
    """A :class:`StudySpec` from a JSON file; a base hull ``path`` is taken relative to the file's folder.

    Parameters
    ----------
    path : str or path-like
        The study file (JSON, docs/study.md).

    Returns
    -------
    StudySpec
        The validated spec.

    Raises
    ------
    engine.InputError
        If the file cannot be read as JSON (field ``path``) or the spec does not validate (each field named).
    """
    path = Path(os.path.expanduser(str(path)))
    try:
        d = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError.single("path", str(path), f"a readable study file ({exc})") from None
    except json.JSONDecodeError as exc:
        raise InputError.single("path", str(path), f"a JSON study file (line {exc.lineno}: {exc.msg})") from None
    base = d.get("base") if isinstance(d, dict) else None
    if isinstance(base, dict) and isinstance(base.get("path"), str) and not os.path.isabs(base["path"]):
        d = dict(d, base=dict(base, path=str((path.parent / base["path"]).resolve())))
    return StudySpec.from_dict(d)
