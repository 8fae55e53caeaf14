"""The Excel report: structure, units, charts, and every number read back equal to its source.

The writer is tested against results (FormulaResult, StripResult records) built from arbitrary numbers,
so each cell can be traced to one array element; the real engines are exercised end to end in
test_cli.py.
"""

from __future__ import annotations

import math
import types

import numpy as np
import openpyxl
import pytest

from seasheet import engine
from seasheet.engine import report
from seasheet.engine.formulas.result import FormulaResult
from seasheet.engine.report import excel
from seasheet.engine.results import ConditionGrid, SteadyResult, StripResult

# ------------------------------------------------------------------------------ stand-in results

class FakeFormula(FormulaResult):
    """A FormulaResult (API.md names) carrying arbitrary smooth numbers; its empirical added resistance is
    a stand-in too, so each cell traces to one array element."""

    @classmethod
    def make(cls, conditions, rng, particulars=None):
        shape = conditions.shape
        wl = np.linspace(0.3, 3.0, shape[2])[None, None, :]
        base = np.ones(shape)
        c = lambda scale: base * (rng.normal(size=shape) + 1j * rng.normal(size=shape)) * scale  # noqa: E731
        g = engine.constants.G
        omega = np.sqrt(g * 2 * np.pi / (np.asarray(conditions.wavelength_ratios) * 2.0))
        ar = {"stawave2": base * 100.0 * np.exp(-((wl - 1.0) ** 2)), "liu2020": base * 90.0 * np.exp(-wl)}
        return cls(particulars=particulars or engine.example_hull("modified-wigley").particulars,
                   conditions=conditions, rho=1000.0, g=g, omega=omega, omega_e=np.broadcast_to(omega, shape) * 1.1,
                   A33=base * (30.0 + 5.0 * np.cos(wl)), A55=base * (6.0 + np.sin(wl)),
                   B33=base * 40.0 * np.exp(-((wl - 0.6) ** 2)), B55=base * 9.0 * np.exp(-((wl - 0.7) ** 2)),
                   A35=base * 0.5 * np.sin(wl), B35=base * 0.7 * np.cos(wl),
                   E3S=c(50.0), E5S=c(10.0), E3FK=c(400.0), E5FK=c(80.0), E3S_beam=c(40.0),
                   rao_heave=base * (1.0 - np.exp(-wl)) * np.exp(0.3j),
                   rao_pitch=base * (2 * np.pi / (wl * 2.0)) * (1.0 - np.exp(-wl)) * np.exp(-1.2j),
                   restoring=types.SimpleNamespace(C33=4080.0, C35=-1.5, C53=-1.5, C55=3450.0),
                   mass=42.0, inertia55=10.5, kyy=0.5, notes=["Cb outside the fitted range (stand-in note)"],
                   assumptions=[], seed_frame={"stand-in added resistance": ar})

    def added_resistance_with_notes(self, method="stawave2", **kw):
        return self.seed_frame["stand-in added resistance"][method], ()


class FakeStrip(StripResult):
    """A StripResult (API.md names) built from arbitrary numbers with one failed condition; its steady
    forces are stand-ins too."""

    def __init__(self, conditions, rng, failures=True):
        shape = conditions.shape
        grid = ConditionGrid.from_conditions(conditions, 2.0, engine.constants.G)
        cplx = lambda *tail: rng.normal(size=shape + tail) + 1j * rng.normal(size=shape + tail)  # noqa: E731
        arrays = dict(added_mass=rng.normal(size=shape + (6, 6)) * 20.0,
                      damping=rng.normal(size=shape + (6, 6)) * 30.0,
                      froude_krylov=cplx(6) * 300.0, froude_krylov_ends=np.zeros(shape + (6,), complex),
                      exciting=cplx(3, 6) * 300.0, rao=cplx(3, 6),
                      kochin=np.zeros(shape + (3, 4), complex), kochin7=np.zeros(shape + (3, 2), complex),
                      kochin7_nsm=np.zeros(shape + (3, 2), complex), failed=np.zeros(shape, bool))
        for name in ("added_mass", "damping", "froude_krylov", "froude_krylov_ends", "exciting", "rao"):
            arrays[name + "_o"] = arrays[name]
        bad = (0, 0, min(1, shape[2] - 1))
        for name in ("added_mass", "damping", "exciting", "rao"):
            arrays[name][bad] = np.nan
        restoring = np.zeros((6, 6))
        restoring[2, 2], restoring[2, 4], restoring[4, 4], restoring[3, 3] = 4080.0, -1.5, 3450.0, 16.0
        super().__init__(grid, arrays, restoring, dict(rho=1000.0, B=0.3, mass=42.0, volume=0.042,
                                                       waterplane_area=0.4, section_x=np.linspace(-1, 1, 3)),
                         failures=[(bad, "stand-in: ω at an irregular frequency")] if failures else [])
        self._stand_in = {(q, m, f): rng.normal(size=shape) * 50.0
                          for q in ("R", "Y", "N") for m in ("exact", "nsm") for f in ("free", "fixed")}

    def steady(self, method="exact", motion="free", options=None):
        v = {q: self._stand_in[(q, method, motion)] for q in ("R", "Y", "N")}
        return SteadyResult(v["R"], v["Y"], v["N"], method, motion)


def fake_content(n_speed=1, n_heading=2, n_wl=7, seed=1, formula=True, strip=True):
    rng = np.random.default_rng(seed)
    cond = engine.Conditions(froude=np.linspace(0.1, 0.2, n_speed), headings_deg=np.linspace(180, 135, n_heading),
                             wavelength_ratios=np.linspace(0.3, 3.0, n_wl))
    hull = engine.example_hull("modified-wigley")
    fr = FakeFormula.make(cond, rng, hull.particulars) if formula else None
    sr = FakeStrip(cond, rng) if strip else None
    c = report.build_content(hull, cond, formula=fr, strip=sr, hull_source="example 'modified-wigley'",
                             command="pytest")
    return c, fr, sr, cond


# ------------------------------------------------------------------------------------- read back

def _columns(ws):
    """{key: column index} from the hidden key row."""
    return {ws.cell(excel.KEY_ROW, j).value: j for j in range(1, ws.max_column + 1) if ws.cell(excel.KEY_ROW, j).value}


def _expected_cells(c, s):
    """(key suffix, flat expected values) for a series, as the workbook lays them out."""
    flat = np.array([s.values[idx] for idx in c.condition_rows()])
    if not s.is_complex:
        return [(s.key, flat)]
    return [(f"{s.key}:amplitude", np.abs(flat)), (f"{s.key}:phase_deg", np.degrees(np.angle(flat)))]


SHEET_OF = {"radiation": "Radiation", "exciting": "Exciting", "motions": "Motions", "steady": "Steady forces"}


# openpyxl writes numbers with 16 significant digits ("%.16g") and Excel itself keeps 15, so a cell
# equals its double to half a unit in the 16th digit: 1e-15 relative is the file format's precision.
XLSX_REL = 1e-15


def _check_column(ws, col, expected):
    for i, want in enumerate(expected):
        got = ws.cell(excel.FIRST_DATA_ROW + i, col).value
        if math.isfinite(want):
            assert isinstance(got, (int, float)) and got == pytest.approx(float(want), rel=XLSX_REL, abs=0), (
                ws.title, col, i, got, want)
        else:
            assert got is None, (ws.title, col, i, got)


def test_every_number_reads_back_equal_to_its_source(tmp_path):
    c, fr, sr, cond = fake_content(n_speed=2, n_heading=2, n_wl=6)
    path = report.write_excel(tmp_path / "r.xlsx", c)
    wb = openpyxl.load_workbook(path)
    n_rows = int(np.prod(cond.shape))
    checked = 0
    for s in c.series:
        ws = wb[SHEET_OF[s.family]]
        cols = _columns(ws)
        for key, expected in _expected_cells(c, s):
            assert key in cols, key
            _check_column(ws, cols[key], expected)
            checked += 1
        assert ws.cell(excel.FIRST_DATA_ROW + n_rows, 6).value is None  # nothing below the table
    # condition columns on every table sheet
    rows = list(c.condition_rows())
    for name in ("Radiation", "Exciting", "Motions", "Steady forces", "Formula vs strip"):
        ws = wb[name]
        cols = _columns(ws)
        _check_column(ws, cols["condition.froude"], [cond.froude[r[0]] for r in rows])
        _check_column(ws, cols["condition.heading_deg"], [cond.headings_deg[r[1]] for r in rows])
        _check_column(ws, cols["condition.wavelength_ratio"], [cond.wavelength_ratios[r[2]] for r in rows])
        _check_column(ws, cols["condition.omega0_rad_s"], [sr.omega[r[2]] for r in rows])
        _check_column(ws, cols["condition.omega_e_rad_s"], [sr.omega_e[r] for r in rows])
    # the values come straight from the stand-ins (not only from the content object)
    cols = _columns(wb["Radiation"])
    _check_column(wb["Radiation"], cols["formula.radiation.A33"], [fr.A33[r] for r in rows])
    _check_column(wb["Radiation"], cols["strip.radiation.B35"], [sr.damping[r + (2, 4)] for r in rows])
    cols = _columns(wb["Exciting"])
    _check_column(wb["Exciting"], cols["strip.exciting.nsm.M4:phase_deg"],
                  [math.degrees(np.angle(sr.exciting("nsm")[r + (3,)])) for r in rows])
    cols = _columns(wb["Steady forces"])
    _check_column(wb["Steady forces"], cols["strip.steady.R_AW.nsm.fixed"],
                  [sr.added_resistance("nsm", "fixed")[r] for r in rows])
    _check_column(wb["Steady forces"], cols["formula.steady.R_AW.liu2020"],
                  [fr.added_resistance("liu2020")[r] for r in rows])
    assert checked > 100


def test_comparison_sheet_values_and_deviation(tmp_path):
    c, fr, sr, cond = fake_content()
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    ws = wb["Formula vs strip"]
    cols = _columns(ws)
    rows = list(c.condition_rows())
    k0 = 2 * np.pi / (np.asarray(cond.wavelength_ratios) * c.L)
    _check_column(ws, cols["compare.A55.formula"], [fr.A55[r] for r in rows])
    _check_column(ws, cols["compare.A55.strip"], [sr.added_mass[r + (4, 4)] for r in rows])
    # scattering from strip = total exciting force minus Froude-Krylov (THEORY.md; seed 001 (69))
    _check_column(ws, cols["compare.E3S.strip"],
                  [abs(sr.exciting("exact")[r + (2,)] - sr.froude_krylov[r + (2,)]) for r in rows])
    _check_column(ws, cols["compare.X5.formula"], [abs(fr.rao_pitch[r]) / k0[r[2]] for r in rows])
    scale = c.rho * c.g * c.B ** 2 / c.L
    _check_column(ws, cols["compare.R_AW.strip"], [sr.added_resistance("exact", "free")[r] / scale for r in rows])
    want = [100 * (fr.B33[r] - sr.damping[r + (2, 2)]) / abs(sr.damping[r + (2, 2)]) for r in rows]
    _check_column(ws, cols["compare.B33:deviation_pct"], want)


def test_headers_carry_units_and_panes_are_frozen(tmp_path):
    c, *_ = fake_content()
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    for name in ("Radiation", "Exciting", "Motions", "Steady forces", "Formula vs strip"):
        ws = wb[name]
        assert ws.freeze_panes == f"F{excel.FIRST_DATA_ROW}"
        assert ws.row_dimensions[excel.KEY_ROW].hidden
        for j in range(1, ws.max_column + 1):
            header = ws.cell(excel.HEADER_ROW, j).value
            key = ws.cell(excel.KEY_ROW, j).value
            if key and not key.startswith("restoring"):
                assert header and header.rstrip().endswith(")") and "(" in header, (name, header)
                if ws.cell(excel.FIRST_DATA_ROW, j).value is not None:
                    assert ws.cell(excel.FIRST_DATA_ROW, j).number_format != "General", (name, header)
    ws = wb["Radiation"]
    header = {ws.cell(excel.KEY_ROW, j).value: ws.cell(excel.HEADER_ROW, j).value for j in range(1, ws.max_column + 1)}
    assert header["formula.radiation.A55"] == "A55 (kg·m²)"
    assert header["strip.radiation.B35"] == "B35 (kg·m/s)"
    ws = wb["Exciting"]
    header = {ws.cell(excel.KEY_ROW, j).value: ws.cell(excel.HEADER_ROW, j).value for j in range(1, ws.max_column + 1)}
    assert header["strip.exciting.exact.M5:amplitude"] == "|M5| (N·m/m)"
    assert header["strip.exciting.exact.M5:phase_deg"] == "∠M5 (deg)"


def test_summary_states_inputs_conventions_version_and_date(tmp_path):
    c, *_ = fake_content()
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    assert wb.sheetnames == [name for name, _ in excel.SHEETS]
    ws = wb["Summary"]
    text = "\n".join(str(v) for row in ws.iter_rows(values_only=True) for v in row if v is not None)
    assert f"SeaSheet {engine.__version__}" in text
    assert c.created_utc.strftime("%Y-%m-%d %H:%M") in text
    for needle in ("x forward, y starboard, z down", "exp(+iωt)", "β = 180° head seas", "about the centre of gravity G",
                   "volume", "waterplane_area", "Strip theory", "Simplified formulas", "Froude number Fn"):
        assert needle in text, needle
    # the particulars are the hull's, with units
    rows = {r[0]: r[1:3] for r in ws.iter_rows(min_col=1, max_col=3, values_only=True) if r[0]}
    hull = engine.example_hull("modified-wigley")
    assert rows["L"] == (pytest.approx(hull.particulars.L, rel=XLSX_REL), "m")
    assert rows["GM"] == (pytest.approx(hull.particulars.GM, rel=XLSX_REL), "m")
    assert rows["volume"] == (pytest.approx(hull.hydrostatics().as_dict()["volume"], rel=XLSX_REL), "m³")


def test_native_scatter_charts_formula_and_strip_side_by_side(tmp_path):
    from openpyxl.chart import ScatterChart

    c, *_ = fake_content()
    path = report.write_excel(tmp_path / "r.xlsx", c)
    wb = excel.workbook(c)
    charts = wb["Charts"]._charts
    titles = [ch.title.tx.rich.p[0].r[0].t for ch in charts]
    for sym in ("A33", "A55", "B33", "B55", "E3S", "E5S", "Heave RAO", "Pitch RAO", "Added resistance"):
        assert any(sym in t for t in titles), (sym, titles)
    assert len(charts) == 9
    for ch in charts:
        assert isinstance(ch, ScatterChart)
        names = [s.tx.v for s in ch.series]
        assert any(n.startswith("formula") for n in names) and any(n.startswith("strip") for n in names), names
        # 2 headings -> every source once per heading
        assert len(names) == 2 * len({n.split(" Fn ")[0] for n in names})
        assert not ch.x_axis.delete and not ch.y_axis.delete
    # in the file: every series is a line without markers
    import zipfile

    with zipfile.ZipFile(path) as zf:
        xml = [zf.read(n).decode() for n in zf.namelist() if n.startswith("xl/charts/chart")]
    assert len(xml) == 9
    for x in xml:
        assert x.count("<ser>") == x.count('<symbol val="none" />') > 0
        assert '<scatterStyle val="line" />' in x


def test_absent_families_are_said_not_crashed(tmp_path):
    c, *_ = fake_content(strip=False)
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "f.xlsx", c))
    for name in ("Radiation", "Exciting", "Motions", "Steady forces", "Formula vs strip"):
        assert "strip results were not computed" in wb[name]["A2"].value, name
    assert not any(k and k.startswith("strip.") for k in _columns(wb["Radiation"]))
    c2, *_ = fake_content(formula=False)
    wb2 = openpyxl.load_workbook(report.write_excel(tmp_path / "s.xlsx", c2))
    text = [str(v) for row in wb2["Notes"].iter_rows(values_only=True) for v in row if v]
    assert any("irregular frequency" in n for n in text)  # the stand-in failure is listed
    assert "formula results were not computed" in str(wb2["Formula vs strip"]["A2"].value)
    with pytest.raises(engine.InputError):
        report.build_content(engine.example_hull("modified-wigley"), engine.Conditions(), formula=None, strip=None)


def test_number_format_tracks_magnitude():
    assert excel.number_format([31.234]) == "#,##0.00"
    assert excel.number_format([0.5]) == "#,##0.0000"
    assert excel.number_format([12345.0]) == "#,##0"
    assert excel.number_format([2.5e7]) == "0.000E+00"
    assert excel.number_format([np.nan]) == "0.000"


def test_key_results_at_the_check_points(tmp_path):
    c, fr, sr, cond = fake_content(n_speed=1, n_heading=2, n_wl=28)  # λ/L 0.3..3.0 by 0.1
    ks = excel.check_indices(c.wavelength_ratios)
    assert [round(c.wavelength_ratios[k], 6) for k in ks] == [0.5, 0.7, 1.0, 1.5]  # seed 000's check points
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    ws = wb["Key results"]
    rows = {ws.cell(r, 1).value: r for r in range(1, ws.max_row + 1) if ws.cell(r, 1).value}
    block2 = [r for name, r in rows.items() if name and name.startswith("Fn 0.1") and "β 135°" in name][0]
    r_a33 = [r for r in range(block2, ws.max_row + 1) if ws.cell(r, 1).value == "Heave added mass A33"][0]
    for n, k in enumerate(ks):
        f, s, dev = (ws.cell(r_a33, 3 + 3 * n + m).value for m in range(3))
        assert f == pytest.approx(fr.A33[0, 1, k], rel=XLSX_REL, abs=0)
        assert s == pytest.approx(sr.added_mass[0, 1, k, 2, 2], rel=XLSX_REL, abs=0)
        assert dev == pytest.approx(100 * (f - s) / abs(s), rel=1e-12)
    assert ws.cell(r_a33, 2).value == "kg"
    assert excel.check_indices([0.25, 2.0, 4.0]) == [0, 1, 2]  # no check point on the grid: spread


def test_results_for_other_conditions_are_refused():
    c, fr, sr, cond = fake_content(n_wl=5)
    other = engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=[1.0, 2.0])
    with pytest.raises(engine.InputError) as err:
        report.build_content(engine.example_hull("modified-wigley"), other, strip=sr)
    assert err.value.problems[0].field == "strip" and "(1, 1, 2)" in err.value.problems[0].allowed


def test_particulars_only_formula_report(tmp_path):
    """The GUI may hand bare Particulars (no geometry): the Summary says so, the formulas are reported."""
    rng = np.random.default_rng(3)
    part = engine.example_hull("modified-wigley").particulars
    cond = engine.Conditions(froude=0.2, headings_deg=180, wavelength_ratios=[0.5, 1.0])
    fr = FakeFormula.make(cond, rng, part)
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "p.xlsx", hull=part, conditions=cond, formula=fr))
    text = [str(v) for row in wb["Summary"].iter_rows(values_only=True) for v in row if v is not None]
    assert "particulars only: no geometry" in text
    cols = _columns(wb["Radiation"])
    _check_column(wb["Radiation"], cols["formula.radiation.B33"], fr.B33.ravel())


def test_comparisons_follow_engine_compare_pairing():
    """The report's formula-vs-strip pairs are engine.compare's (one definition), and building them
    leaves engine.compare the public function (a plain submodule import would bind the module)."""
    import subprocess
    import sys

    code = ("import numpy as np\nfrom seasheet import engine\n"
            "from seasheet.engine import report\n"
            "h = engine.example_hull('modified-wigley')\n"
            "c = engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=[0.5, 1.0])\n"
            "import warnings; warnings.simplefilter('ignore', engine.RangeWarning)\n"
            "fr = engine.solve_formulas(h.particulars, c)\n"
            "rc = report.build_content(h, c, formula=fr)\n"
            "assert callable(engine.compare), engine.compare\n"
            "x5 = [k for k in rc.comparisons if k.symbol == 'X5'][0]\n"
            "from seasheet.engine.comparison import plain_scale\n"
            "k0 = fr.omega ** 2 / fr.g\n"
            "np.testing.assert_allclose(x5.formula, np.abs(fr.rao_pitch) * plain_scale('rao_pitch', L=h.particulars.L,"
            " B=h.particulars.B, rho=fr.rho, g=fr.g, k0=k0), rtol=1e-12)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]


def test_nondimensional_columns(tmp_path):
    """R_AW/(ρgζa²B²/L) on the steady sheet and |X5|/k0 on the motions sheet, k0 = 2π/λ."""
    c, fr, sr, cond = fake_content()
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    rows = list(c.condition_rows())
    k0 = 2 * np.pi / (np.asarray(cond.wavelength_ratios) * c.L)
    scale = c.rho * c.g * c.B ** 2 / c.L
    ws = wb["Steady forces"]
    _check_column(ws, _columns(ws)["strip.steady.R_AW.nsm.fixed:nondim"],
                  [sr.added_resistance("nsm", "fixed")[r] / scale for r in rows])
    _check_column(ws, _columns(ws)["formula.steady.R_AW.stawave2:nondim"],
                  [fr.added_resistance("stawave2")[r] / scale for r in rows])
    ws = wb["Motions"]
    _check_column(ws, _columns(ws)["strip.motions.exact.X5:amplitude_k0"],
                  [abs(sr.rao("exact")[r + (4,)]) / k0[r[2]] for r in rows])
    _check_column(ws, _columns(ws)["formula.motions.X5:amplitude_k0"], [abs(fr.rao_pitch[r]) / k0[r[2]] for r in rows])


def _band_operands(ws) -> set[float]:
    """Every number the deviation colour rules of ``ws`` compare against (percent)."""
    import re

    nums = set()
    for cf in ws.conditional_formatting:
        for rule in cf.rules:
            for f in rule.formula or ():
                bare = re.sub(r"\$?[A-Z]+\$?\d+", "", f)  # drop the cell references (X6)
                nums |= {abs(float(x)) for x in re.findall(r"\d+(?:\.\d+)?", bare)}
    return nums


@pytest.mark.parametrize("bands", [None, (0.2, 0.5)])
def test_deviation_colours_and_legends_follow_the_engine_bands(tmp_path, monkeypatch, bands):
    # issue 12 item 5: the workbook's colour rules and legends read engine.comparison.DEVIATION_BANDS, so
    # changing the one definition changes both (None: the shipped bands)
    from seasheet.engine import comparison

    if bands is not None:
        monkeypatch.setattr(comparison, "DEVIATION_BANDS", bands)
    green, amber = comparison.DEVIATION_BANDS
    c, *_ = fake_content()
    wb = openpyxl.load_workbook(report.write_excel(tmp_path / "r.xlsx", c))
    legend = comparison.deviation_legend()
    assert legend == f"green within ±{100 * green:g} %, amber ±{100 * green:g}-{100 * amber:g} %, red beyond"
    for sheet in ("Formula vs strip", "Key results"):
        ws = wb[sheet]
        assert _band_operands(ws) == {100 * green, 100 * amber}, sheet
        assert legend.lower() in str(ws.cell(2, 1).value).lower(), sheet
