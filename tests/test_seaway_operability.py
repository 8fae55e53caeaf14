"""Operability, criteria, scatter diagrams and the project file (engine/seaway/operability.py, criteria.py,
scatter.py, project_io.py).

Reference values: ../shared/SEAWAY.md §7 O1 (68.5639 %) and O2 (78.2804 %), eq. (42) on the IACS Rec. 34 table
as transcribed in ../shared/data/seaway/ (itself UNVERIFIED against the IACS original); SL2 for (40).
"""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.seaway.criteria import CriteriaSet, Criterion, nordforsk_merchant
from seasheet.engine.seaway.operability import operability, percent_operable
from seasheet.engine.seaway.points import Point
from seasheet.engine.seaway.scatter import ScatterDiagram, cell_name
from seasheet.engine.seaway.spectrum import Spectrum
from seasheet.engine.seaway.transfers import from_arrays

G = 9.81


def test_example_table_checks():
    # source: SEAWAY.md §5 internal checks: 306 cells sum to 100 000.0; mean Hs 3.407 m, mean Tz 8.862 s
    s = ScatterDiagram.example()
    assert s.counts.shape == (17, 18) and s.period_kind == "Tz"
    assert s.total == pytest.approx(100000.0, abs=1e-6)
    assert (s.probability.sum(axis=1) @ s.hs_m) == pytest.approx(3.407, abs=5e-4)
    assert (s.probability.sum(axis=0) @ s.periods_s) == pytest.approx(8.862, abs=5e-4)
    assert "not yet verified" in s.label and "IACS" in s.source


def test_O1_O2_operability_cell_centre_rule():
    # source: SEAWAY.md §7 O1, O2
    s = ScatterDiagram.example()
    assert percent_operable(np.full(18, 4.0), s) == pytest.approx(68.5639, rel=1e-6)
    assert percent_operable(0.5 * s.periods_s, s) == pytest.approx(78.2804, rel=1e-6)
    # the upper-edge rule is more conservative: Hs_i + 0.5 ≤ 4 keeps rows 0.5..3.5 -> same as centre ≤ 3.5
    assert percent_operable(np.full(18, 4.0), s, rule="upper") == pytest.approx(68.5639, rel=1e-6)
    assert percent_operable(np.full(18, 3.9), s, rule="upper") < percent_operable(np.full(18, 3.9), s)


def _heave_bow(omega, hd, speeds):
    rao = np.zeros((len(speeds), len(hd), omega.size, 6), complex)
    rao[..., 2] = 1.0
    return from_arrays(omega, hd, speeds, rao, L=100.0, g=G, n_omega=2000)


def test_limiting_hs_by_linear_scaling_and_operability_through_the_engine():
    # a ship that heaves with the wave (RAO 1) and a criterion on RMS heave: Hs_lim = c/σ1 = 4c (38); with
    # c = 1 m every Tz gives Hs_lim = 4 m (coverage ~1): the O1 case, through the whole chain
    tr = _heave_bow(np.linspace(0.02, 12.0, 400), [180.0], [0.0])
    crit = CriteriaSet((Criterion("heave", "heave", "rms", 1.0, "m"),))
    o = operability(tr, ScatterDiagram.example(), crit)
    np.testing.assert_allclose(o.limiting_hs_m[0, 0, 2:], 4.0, rtol=1e-3)  # Tz ≥ 3.5 s (Tz 1.5, 2.5: tail cut)
    assert float(o.percent[0, 0]) == pytest.approx(68.5639, rel=1e-6)
    assert float(np.asarray(o)[0, 0]) == float(o.percent[0, 0])


def test_SL2_slamming_limit_through_the_chain():
    # SEAWAY.md SL2: Hs_lim = √{[T²/(2m0,1) + v²/(2m2,1)]/(−ln P)} with the moments of the unit-Hs relative motion
    tr = _heave_bow(np.linspace(0.05, 3.0, 200), [90.0], [0.0])  # beam seas: relative motion = 0 for heave RAO 1
    rao = np.zeros((1, 1, 200, 6), complex)  # a fixed ship: relative motion = −wave
    tr = from_arrays(np.linspace(0.05, 3.0, 200), [180.0], [0.0], rao, L=100.0, g=G, n_omega=2000)
    pts = (Point("keel", 40.0, 0.0, 3.0),)
    crit = CriteriaSet((Criterion("slam", "slamming@keel", "probability", 0.03, "-"),), pts)
    sc = ScatterDiagram(np.array([1.0]), np.array([8.0]), np.array([[1.0]]), "Tz")
    o = operability(tr, sc, crit)
    r = engine.seaway(tr, Spectrum.ittc(1.0, Tz=8.0), points=pts)
    m0, m2 = r.moment("relative_motion@keel", 0)[0, 0], r.moment("relative_motion@keel", 2)[0, 0]
    v = 0.093 * math.sqrt(G * 100.0)
    assert float(o.limiting_hs_m[0, 0, 0]) == pytest.approx(math.sqrt((9 / (2 * m0) + v**2 / (2 * m2)) / -math.log(0.03)),
                                                           rel=1e-9)
    p, _ = r.with_spectrum(Spectrum.ittc(float(o.limiting_hs_m[0, 0, 0]), Tz=8.0)).slamming("keel")
    assert float(p[0, 0]) == pytest.approx(0.03, rel=1e-9)


def test_nordforsk_defaults_and_formula_side_skips_what_it_lacks():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.1], headings_deg=[0, 90, 180], wavelength_ratios=np.linspace(0.4, 3, 12))
    strip = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        form = engine.solve_formulas(hull.particulars, cond)
    p = hull.particulars
    crit = nordforsk_merchant(p.L, p.B, p.d)
    assert crit.criteria[0].limit == 0.275 and crit.criteria[4].limit == 0.03  # L ≤ 100 m ends of the ranges
    assert nordforsk_merchant(175.0, 25.4, 9.5).criteria[0].limit == pytest.approx(0.275 - 75 / 230 * 0.225, abs=1e-4)
    sc = ScatterDiagram.example()
    small = ScatterDiagram(sc.hs_m * 0.01, sc.periods_s * 0.1, sc.counts, "Tz")  # model scale (L = 2 m)
    os_ = operability(strip, small, crit)
    of = operability(form, small, crit)
    assert os_.percent.shape == (1, 3) and np.all((os_.percent >= 0) & (os_.percent <= 100))
    assert any("not evaluated" in n and "roll" in n.lower() for n in of.notes)
    assert np.all(np.isfinite(of.percent))
    assert os_.overall_percent.shape == (1,)


def test_scatter_errors_name_the_cell(tmp_path):
    text = "# SOURCE: a test\nHs_m\\Tz_s,5.5,6.5\n0.5,1,2\n1.5,abc,-3\n"
    with pytest.raises(engine.InputError) as e:
        ScatterDiagram.from_csv_text(text, origin="t.csv")
    fields = [p.field for p in e.value.problems]
    assert fields == ["t.csv cell B4", "t.csv cell C4"]  # row 4 of the file (comment counted), columns B, C
    assert "not text" in e.value.problems[0].allowed and "negative" in e.value.problems[1].allowed
    assert cell_name(7, 28) == "AB7"
    with pytest.raises(engine.InputError) as e:
        ScatterDiagram.from_csv_text("Hs_m\\Tp_s,5.5,x\n0,1,2\n")
    assert {p.field for p in e.value.problems} == {"scatter cell C1", "scatter cell A2"}
    # XLSX: the same layout, the same cell names
    from openpyxl import Workbook

    wb = Workbook()
    ws = wb.active
    for row in (["# a comment"], ["Hs_m\\Tp_s", 6.5, 7.5, "row_sum"], [1.0, 3, 4, 7], [2.0, 1, "bad", 1]):
        ws.append(row)
    wb.save(tmp_path / "s.xlsx")
    with pytest.raises(engine.InputError) as e:
        ScatterDiagram.read(tmp_path / "s.xlsx")
    assert [p.field for p in e.value.problems] == ["s.xlsx cell C4"]
    ws["C4"] = 0
    wb.save(tmp_path / "s.xlsx")
    s = ScatterDiagram.read(tmp_path / "s.xlsx")
    assert s.period_kind == "Tp" and s.counts.tolist() == [[3, 4], [1, 0]]


def test_criteria_errors_name_the_field():
    with pytest.raises(engine.InputError) as e:
        Criterion("x", "slamming@P", "rms", 2.0, "furlongs")
    assert {p.field for p in e.value.problems} == {"criterion 'x'.statistic", "criterion 'x'.unit"}
    with pytest.raises(engine.InputError) as e:
        CriteriaSet((Criterion("w", "deck_wetness@FP", "probability", 0.05, "-"),), ())
    assert e.value.problems[0].field == "criterion 'w'.response"


def test_project_file_keeps_the_criteria_and_old_files_still_load(tmp_path):
    from seasheet.engine.seaway.project_io import from_project_dict, to_project_dict

    hull = engine.example_hull("box")
    old = engine.save_project(hull, tmp_path / "old.json")
    assert "seaway" not in old.read_text() and engine.load_project(old).seaway == {}
    crit = nordforsk_merchant(100.0, 15.0, 5.0).with_limit("RMS roll", 4.0)
    sea = to_project_dict(crit, Spectrum.jonswap(3.0, 10.0, 2.0), engine.Spreading.cosn(2), "waves.csv")
    path = engine.save_project(engine.Project(hull=hull, seaway=sea), tmp_path / "new.json")
    back = from_project_dict(engine.load_project(path).seaway)
    assert back["criteria"] == crit
    assert back["sea_state"] == Spectrum.jonswap(3.0, 10.0, 2.0)
    assert back["spreading"] == engine.Spreading.cosn(2) and back["scatter"] == "waves.csv"
    bad = dict(sea, criteria=dict(sea["criteria"], criteria=[dict(sea["criteria"]["criteria"][0], limit=-1)]))
    import json

    doc = json.loads(path.read_text())
    doc["seaway"] = bad
    path.write_text(json.dumps(doc))
    with pytest.raises(engine.InputError) as e:
        engine.load_project(path)
    assert e.value.problems[0].field.endswith(".limit")
