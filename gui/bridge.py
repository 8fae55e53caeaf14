"""The GUI's only door into the engine: every gui module reaches ``seasheet.engine`` through here.

Each name is the engine's public API (shared/API.md), called directly: no name is guessed and nothing is
substituted when a call fails. ``tests/test_architecture.py`` fails if any other gui module imports the
engine. Warnings of the engine (``engine.RangeWarning``) are captured and returned as notes instead of
escaping, because the window shows them in its status line. This module imports no Qt.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from seasheet import engine
from seasheet.engine import comparison, inputs, native, pipeline, variables

if not native.available():  # numba's kernels: their first load imports scipy.linalg; with the window, not in a run
    import scipy.linalg  # noqa: F401


def available(name: str) -> bool:
    """True when ``engine.<name>`` is a public name of the engine."""
    return name in engine.__all__


def call_collecting_warnings(fn, *args, **kwargs):
    """``(value, notes)``: run ``fn`` with warnings recorded as strings instead of raised."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        value = fn(*args, **kwargs)
    notes = []
    for w in caught:
        text = str(w.message)
        if text not in notes:
            notes.append(text)
    return value, notes


# ---------------------------------------------------------------- records and hulls

def record_fields(record_type) -> dict[str, tuple[str, str]]:
    """``{name: (unit, doc)}`` from ``engine.field_info``."""
    return engine.field_info(record_type)


def record_defaults(record_type) -> dict:
    """``{name: (kind, default)}`` of a record's fields, kind 'int' | 'float' | 'str' from its annotation."""
    import dataclasses

    out = {}
    for f in dataclasses.fields(record_type):
        t = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", "float")
        kind = t if t in ("int", "float", "str") else "float"
        default = f.default if f.default is not dataclasses.MISSING else None
        out[f.name] = (kind, default)
    return out


def Particulars():
    return engine.Particulars


def Conditions():
    return engine.Conditions


def StripOptions():
    return engine.StripOptions


def Project():
    return engine.Project


InputError = engine.InputError
Cancelled = engine.Cancelled
Progress = engine.Progress
constants = engine.constants
RunInputs = engine.RunInputs
VERTICAL = inputs.VERTICAL  # KG, OG, GM, GML: one of them edited, the others follow
project_options = inputs.project_options  # a project's strip options as the CLI takes them (old ones: Ikeda)


def run_inputs(particulars: dict, conditions: dict, options: dict, **kw):
    """engine.RunInputs.build: the window's cells as one record, or engine.InputError naming every problem."""
    return engine.RunInputs.build(particulars, conditions, options, **kw)


def on_hull(record, hull):
    """The record with the mass set of a run on ``hull`` (engine.RunInputs.on_hull); unchanged without a hull."""
    if record is None or hull is None:
        return record
    try:
        return record.on_hull(hull)
    except engine.InputError:  # the hull's own values do not fit the particulars typed: the record as typed
        return record


def follow_mass(name: str, value: float, *, hull=None, d=None) -> dict[str, float]:
    """engine.follow_mass: KG, OG, GM, GM_L from the one edited."""
    return engine.follow_mass(name, value, hull=hull, d=d)


def example_names() -> list[str]:
    return list(engine.example_hulls())


def example_hull(name: str):
    """The engine's example hull (engine.InputError for an unknown name)."""
    return engine.example_hull(name)


def hull_from_particulars(particulars, **kw):
    """engine.hull_from_particulars: a plausible hull whose Cb, Cw and LCF match the particulars."""
    return engine.hull_from_particulars(particulars, **kw)


def load_hull(path, **kw):
    return engine.load_hull(str(path), **kw)


def write_wamit(result, prefix, **kw):
    """engine.write_wamit: WAMIT-style .1/.3/.4 and the conventions sidecar (docs/interop.md)."""
    return engine.write_wamit(result, str(prefix), **kw)


def write_orcaflex(result, path, **kw):
    """engine.write_orcaflex: an OrcaFlex displacement RAO table (docs/interop.md)."""
    return engine.write_orcaflex(result, str(path), **kw)


def hull_from_offsets(**kw):
    """engine.Hull.from_offsets: a hull from offsets in memory (``sections`` or ``grid``), as load_hull reads them."""
    return engine.Hull.from_offsets(**kw)


def particulars_of(hull) -> dict[str, float]:
    """The hull's particulars as a plain dict (the names of engine.Particulars)."""
    p = hull.particulars
    d = p.as_dict() if hasattr(p, "as_dict") else dict(vars(p))
    return {k: float(v) for k, v in d.items() if isinstance(v, (int, float, np.floating))}


def hydrostatics_of(hull) -> dict[str, float]:
    hs = hull.hydrostatics()
    d = hs.as_dict() if hasattr(hs, "as_dict") else dict(vars(hs))
    return {k: float(v) for k, v in d.items() if isinstance(v, (int, float, np.floating))}


def hydrostatics_fields(hull) -> dict[str, tuple[str, str]]:
    """``{name: (unit, description)}`` of the hull's hydrostatics record (engine.field_info)."""
    return engine.field_info(type(hull.hydrostatics()))


def geometry_particulars(hull, KG: float = math.nan, LCG: float = math.nan) -> dict[str, float]:
    """Particulars as the geometry gives them (the table's 'geometry' column): L, B, d, Cb, Cw, Cm,
    xf = LCF − LCG, and with the entered KG (else the hull's) OG = d − KG, GM = KB + BM − KG,
    GM_L = KB + BM_L − KG."""
    try:
        hs = hydrostatics_of(hull)
    except Exception:  # noqa: BLE001 - a half-landed hull module: show no geometry column
        return {}
    out = {k: hs[k] for k in ("L", "B", "d", "Cb", "Cw", "Cm") if k in hs}
    lcg = LCG if math.isfinite(LCG) else hs.get("LCG", 0.0)
    if "lcf" in hs:
        out["xf"] = hs["lcf"] - lcg
    kg = KG if math.isfinite(KG) else hs.get("KG", math.nan)
    if math.isfinite(kg) and all(k in hs for k in ("kb", "bm", "bml", "d")):
        out["OG"] = hs["d"] - kg
        out["GM"] = hs["kb"] + hs["bm"] - kg
        out["GML"] = hs["kb"] + hs["bml"] - kg
    return out


def hull_with(hull, values: dict[str, float], rho=None):
    """``(hull, applied)``: the hull with the mass properties entered (KG, else OG; LCG, kxx, kyy, kzz)
    and density, through ``Hull.with_mass``; the hull unchanged and False when that is missing."""
    mass = {k: values[k] for k in ("KG", "LCG", "kxx", "kyy", "kzz")
            if k in values and math.isfinite(values[k])}
    if "KG" not in mass and math.isfinite(values.get("OG", math.nan)):
        mass["OG"] = values["OG"]
    if rho is not None and math.isfinite(rho):
        mass["rho"] = rho
    fn = getattr(hull, "with_mass", None)
    if fn is None:
        return hull, False
    return fn(**mass), True


# ---------------------------------------------------------------- formulas

EXTRAPOLATIONS = ("seed", "hold")


def solve_formulas(particulars, conditions, rho=None, extrapolation="seed"):
    """``(FormulaResult, notes)``; RangeWarnings become notes. ``extrapolation``: engine.solve_formulas'
    'seed' (the corrections as printed outside their fitted ranges) or 'hold' (held at the range ends)."""
    return call_collecting_warnings(engine.solve_formulas, particulars, conditions, rho=rho, extrapolation=extrapolation)


def compare(hull, conditions, strip, formulas):
    """``(engine.compare(...), notes)`` of results already computed (nothing is solved twice)."""
    return call_collecting_warnings(engine.compare, hull, conditions, strip=strip, formulas=formulas)


# ---------------------------------------------------------------- strip

def iter_strip(hull, conditions, options, rho=None):
    """The engine's strip generator (``Progress`` yields, ``StripResult`` as StopIteration.value)."""
    return engine.iter_strip(hull, conditions, options, rho=rho)


# the one table of names, units and seed forms, and engine.compare's pairing, for the plots (gui.curves)
nondim_factor = variables.nondim_factor
formula_value = comparison.formula_value
def reversed_note(hull) -> str | None:
    """The hull's warning that it looks bow-to-stern reversed (engine/hull/offsets.py), or None."""
    from seasheet.engine.hull.offsets import reversed_note as note

    return note(hull)


# the roll plot's warning while a run has no viscous roll damping (its full text: the run's notes)
ROLL_UNDAMPED_SHORT = "⚠ no viscous roll damping"
ROLL_UNDAMPED_TIP = ("⚠ no viscous roll damping (Strip options: roll_damping_ratio = 0): only wave radiation "
                     "damps roll, so the roll RAO near its resonance is far too large")


def roll_undamped(result) -> bool:
    """True when a strip result carries the engine's undamped-roll note (engine/strip/motions.py)."""
    from seasheet.engine.strip.motions import ROLL_UNDAMPED_NOTE

    return result is not None and ROLL_UNDAMPED_NOTE in (getattr(result, "notes", None) or ())


deviation_band = comparison.deviation_band  # 'green' | 'amber' | 'red' | 'unknown': the one set of bands
deviation_legend = comparison.deviation_legend
plain_scale = comparison.plain_scale
# the engine's one loop over a run's generator (progress, cancel), for the worker (gui.worker)
drive = pipeline.drive


def combine_strip(parts):
    """One StripResult from the parts of a run split along the wavelengths (engine.concat_results), or
    None when no part has finished; one part is returned as it is."""
    parts = [p for p in parts if p is not None]
    return engine.concat_results(parts) if parts else None




def prepare_strip(result) -> None:
    """Build the result's labelled arrays (the steady forces of every method and motion included) here,
    in the worker thread, so the GUI thread only reads them (gui.curves.dataset_of caches them per
    result; the result itself is not touched). numpy's floating-point warnings are silenced for this step
    only (np.errstate is per thread); an error propagates, so the run reports it as failed.
    """
    from .curves import dataset_of

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        dataset_of(result)


def strip_available() -> bool:
    return available("iter_strip")


# ---------------------------------------------------------------- project files and report

def report_module():
    """``engine.report`` (the writers and atomic writing)."""
    from seasheet.engine import report

    return report


def _report_fn(kind: str):
    """The engine's writer of a report kind: engine.write_excel, write_json or write_csv."""
    try:
        return {"xlsx": engine.write_excel, "json": engine.write_json, "csv": engine.write_csv}[kind]
    except KeyError:
        raise engine.InputError.single("kind", kind, "'xlsx', 'json' or 'csv'") from None


def export_report(kind: str, path, *, hull=None, conditions=None, strip=None, formula=None, **extra):
    """Write the report of the given kind ('xlsx', 'json', 'csv') through engine.report.

    The writers take ``(path, hull=, conditions=, formula=, strip=, …)`` (engine.report.build_content's
    keywords); formula and strip results must be for the same ``conditions``.
    """
    if _REPORT_EXTRAS and kind == "xlsx":  # the 3D and gallery sheets (report_extras, below)
        content = report_module().build_content(hull=hull, conditions=conditions, formula=formula, strip=strip, **extra)
        content.extras.update(_REPORT_EXTRAS)
        return engine.write_excel(str(path), content)
    return _report_fn(kind)(str(path), hull=hull, conditions=conditions, formula=formula, strip=strip, **extra)


# ---------------------------------------------------------------- one section, project files, command line

def section_coefficients(y, z, omega, rho=None):
    """``(added_mass, damping)`` (3, 3) of one half contour (engine.Section.from_points, engine.solve_section)."""
    r = engine.solve_section(engine.Section.from_points(y, z), omega, rho=rho)
    return np.asarray(r.added_mass), np.asarray(r.damping)


def load_project(path):
    """engine.load_project."""
    return engine.load_project(path)


def read_project_json(path):
    """engine.limits.read_json: a project file's JSON within the engine's limits, or engine.InputError."""
    from seasheet.engine import limits

    return limits.read_json(path, "file", "a SeaSheet project file")


def atomic_write_text(path, text: str, field: str = "path"):
    """engine.report.atomic_write_text: temporary file beside the target, fsync, rename."""
    return report_module().atomic_write_text(path, text, field=field)


def cli_main(argv) -> int:
    """The engine's command line (``seasheet run``, ``hydrostatics``, …), without Qt."""
    from seasheet.engine import cli

    return cli.main(argv)


# --- viscous roll damping (issue 15; gui/roll_panel.py) ---------------------------------------------------

def bilge_keels(length, breadth, x_center=0.0):
    """An engine.BilgeKeels (InputError naming the field when invalid)."""
    return engine.BilgeKeels(length, breadth, x_center)


def roll_view(result, i: int, j: int, phi0_deg: float = 10.0) -> dict | None:
    """What the Roll damping tab draws at speed i and heading j of a strip result with viscous roll damping
    (None without one): ω_e, λ/L, roll RAO with and without (rad/m), B̂ per component and of the simplified
    method beside them, and the decay curve from the same model (engine/roll)."""
    from seasheet.engine.roll.components import COMPONENTS, LABELS
    from seasheet.engine.roll.decay import decay_of_run
    from seasheet.engine.roll.simplified import simplified

    rd = getattr(result, "roll_damping", None)
    if rd is None:
        return None
    c = rd.components
    bh = {k: c.b_hat(k).reshape(rd.shape)[i, j] for k in COMPONENTS + ("total",)}
    p = result.particulars
    w = np.abs(np.asarray(result.omega_e, float)[i, j])
    amp = rd.roll_amplitude.reshape(rd.shape)[i, j]
    s = simplified(p.L, p.B, p.d, p.Cb, p.Cm, p.OG, w, amp, g=result.g, warn=False)
    try:
        decay = decay_of_run(result, i, j, phi0_deg)
    except (ValueError, FloatingPointError):
        decay = None
    return {"omega_e": w, "wavelength_ratios": np.asarray(result.wavelength_ratios, float),
            "with": np.abs(rd.rao_roll()[i, j]), "without": np.abs(rd.rao_roll(0.0)[i, j]), "b_hat": bh,
            "labels": LABELS, "simplified": s.total, "amplitude_deg": np.degrees(amp), "method": rd.method,
            "mode": rd.mode, "wave_amplitude_m": rd.wave_amplitude_m, "decay": decay,
            "converged": bool(np.all(rd.converged.reshape(rd.shape)[i, j]))}


def roll_user_default() -> str:
    """The roll damping user-facing runs start with ('ikeda', docs/roll.md)."""
    from seasheet.engine.roll.options import USER_DEFAULT

    return USER_DEFAULT
# ---------------------------------------------------------------- seaway (gui/seaway_tab.py)

def seaway():
    """The engine's seaway package (spectra, statistics at points, operability; docs/seaway.md)."""
    return engine.seaway
# ---------------------------------------------------------------- design-space studies (docs/study.md)

def study_spec(d: dict):
    """``engine.StudySpec`` from its JSON form (raises engine.InputError naming each field)."""
    return engine.StudySpec.from_dict(d)


def iter_study(spec, where: str = "pool", scheduler: str | None = None):
    """The study as a generator of progress returning its result, on the executor ``where`` ('pool',
    'inprocess', 'dask' at ``scheduler``), which is shut down when the generator ends or is closed."""
    from seasheet.engine import study

    with study.executor_for(where, scheduler=scheduler) as ex:
        return (yield from study.iter_study(spec, ex))


def study_quantities(result) -> list:
    """[(label, unit, values (n_variant, 2 sides, n_speed, n_heading))] of a study's scalar outputs."""
    from seasheet.engine.study import excel

    return excel.quantities(result)


# --- the 3D column and the validation gallery (issue 17; gui/panel3d_run.py, gui/validation_tab.py) -------

PANEL3D_INSTALL = "pip install 'seasheet[3d]'"
"""The command that installs the optional 3D column (Capytaine), as the GUI shows it."""


def panel3d_available() -> bool:
    """True when Capytaine is installed (engine.panel3d.available: checked without importing it)."""
    from seasheet.engine import panel3d

    return panel3d.available()


def panel3d_zero_speed_note() -> str:
    """The engine's note that the 3D column is zero-speed only (engine/panel3d/run.py)."""
    from seasheet.engine.panel3d.run import ZERO_SPEED_NOTE

    return ZERO_SPEED_NOTE


def iter_3d(hull, conditions, **kw):
    """engine.iter_3d: the 3D run's generator (its solves in a child process; Progress per frequency)."""
    return engine.iter_3d(hull, conditions, **kw)


def mesh_spec(**kw):
    """engine.MeshSpec (the 3D mesh's panel counts)."""
    return engine.MeshSpec(**kw)


def three_way_quantities():
    """(symbol, what, unit, 3D/strip accessor, formula accessor or None) of the three-way table
    (engine/report/panel3d.py)."""
    from seasheet.engine.report import panel3d

    return panel3d.QUANTITIES


def three_way(panel, strip=None, formula=None):
    """engine.report.panel3d.three_way: the formula / strip / 3D table at Fn = 0 for the report."""
    from seasheet.engine.report import panel3d

    return panel3d.three_way(panel, strip=strip, formula=formula)


def validation_hulls() -> dict:
    """{example name: tank-table label} of the hulls with tank data (engine.validation.HULLS)."""
    from seasheet.engine import validation

    return dict(validation.HULLS)


def validation_gallery(name: str, **kw):
    """engine.validation.gallery: tank points and formula / strip curves of a validation hull."""
    from seasheet.engine import validation

    return validation.gallery(name, **kw)


def pitch_per_2pi_zeta_over_L(rao_pitch, L):
    """engine.validation.pitch_per_2pi_zeta_over_L: the tank table's pitch form θ/(2πζ/L)."""
    from seasheet.engine import validation

    return validation.pitch_per_2pi_zeta_over_L(rao_pitch, L)


_REPORT_EXTRAS: dict = {}


class report_extras:
    """``with bridge.report_extras({"panel3d": table, "gallery": g}):`` the Excel reports written inside
    carry these tables (ReportContent.extras: the '3D panel' and 'Validation' sheets)."""

    def __init__(self, extras: dict):
        self._extras = {k: v for k, v in extras.items() if v is not None}

    def __enter__(self):
        _REPORT_EXTRAS.update(self._extras)
        return self

    def __exit__(self, *exc):
        _REPORT_EXTRAS.clear()
        return False
