"""Where the seaway shows outside the GUI: CLI options, JSON/CSV exports and the Excel sheets
(engine/seaway/cli.py, report.py, excel.py)."""

import csv
import io
import json
import warnings

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import cli
from seasheet.engine.seaway.report import build_report, csv_text, json_text


def _run(capsys, *argv):
    code = cli.main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


BASE = ("run", "--example", "modified-wigley", "--method", "formulas", "--froude", "0.1", "0.2",
        "--headings", "90", "135", "180", "--wl-range", "0.3", "3", "10", "--no-progress")


def test_cli_sea_state_and_scatter_to_json(capsys):
    code, out, err = _run(capsys, *BASE, "--sea-state", "0.05", "1.2", "--period-kind", "Tz", "--spectrum", "ittc",
                          "--scatter", "example", "--seaway-json", "-", "-q")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["format"] == "seasheet-seaway" and doc["sea_state"]["kind"] == "bretschneider"
    assert doc["sea_state"]["Tp_s"] == pytest.approx(1.2 * 1.40772, rel=1e-4)  # Tp = 1.40772 Tz (SEAWAY.md (3))
    ops = [v for v in doc["values"] if v["quantity"] == "operability"]
    assert len(ops) == 6 and all(v["unit"] == "%" and 0 <= v["value"] <= 100 for v in ops)
    units = {v["response"]: v["unit"] for v in doc["values"] if v["quantity"] == "rms"}
    assert units["heave"] == "m" and units["vertical_acceleration@FP"] == "m/s²"
    assert any("not yet verified" in n for n in doc["notes"])


def test_cli_bad_seaway_options_name_the_option(capsys):
    code, _, err = _run(capsys, *BASE, "--sea-state", "0", "100")
    assert code == cli.EXIT_INPUT and "--sea-state HS_M" in err and "--sea-state PERIOD_S" in err
    code, _, err = _run(capsys, *BASE, "--sea-state", "1", "8", "--spreading", "cos-n:x")
    assert code == cli.EXIT_INPUT and "--spreading" in err
    code, _, err = _run(capsys, *BASE, "--scatter", "no-such-file.csv")
    assert code == cli.EXIT_INPUT and "--scatter" in err


def test_cli_scatter_file_error_names_the_cell(capsys, tmp_path):
    f = tmp_path / "waves.csv"
    f.write_text("Hs_m\\Tz_s,5.5,6.5\n0.5,1,2\n1.5,x,-1\n", encoding="utf-8")
    code, _, err = _run(capsys, *BASE, "--scatter", str(f))
    assert code == cli.EXIT_INPUT and "waves.csv cell B3" in err and "waves.csv cell C3" in err


@pytest.fixture(scope="module")
def report():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.1], headings_deg=[0, 90, 180], wavelength_ratios=np.linspace(0.3, 3, 10))
    strip = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        form = engine.solve_formulas(hull.particulars, cond)
    sc = engine.ScatterDiagram.example()
    small = engine.ScatterDiagram(sc.hs_m * 0.01, sc.periods_s * 0.1, sc.counts, "Tz", label="model scale")
    rep = build_report(engine.Spectrum.jonswap(0.05, 1.5), strip=strip, formula=form, scatter=small)
    return hull, cond, strip, form, rep


def test_csv_and_json_exports(report):
    *_, rep = report
    rows = list(csv.reader(io.StringIO(csv_text(rep))))
    assert rows[0] == ["side", "quantity", "response", "unit", "froude", "heading_deg", "period_s", "value"]
    assert {r[0] for r in rows[1:]} == {"formula", "strip"}
    assert any(r[1] == "mean_added_resistance" and r[3] == "N" for r in rows[1:])
    doc = json.loads(json_text(rep))
    assert {v["quantity"] for v in doc["values"]} >= {"rms", "operability", "limiting_hs", "mean_yaw_moment"}


def test_excel_sheets_and_polar_chart(report, tmp_path):
    from openpyxl import load_workbook

    from seasheet.engine import report as rp

    hull, cond, strip, form, rep = report
    content = rp.build_content(hull, cond, formula=form, strip=strip)
    import dataclasses

    path = rp.write_excel(tmp_path / "r.xlsx", dataclasses.replace(content, seaway=rep))
    wb = load_workbook(path)
    assert wb.sheetnames[-4:] == ["Sea states", "Point responses", "Operability", "Operability polar"]
    assert len(wb["Operability polar"]._charts) == 1
    heads = [c.value for c in wb["Point responses"][12]] if wb["Point responses"].max_row > 12 else []
    texts = [c.value for row in wb["Point responses"].iter_rows(max_row=14) for c in row if isinstance(c.value, str)]
    assert "strip RMS" in texts and "formula RMS" in texts, heads
    # the polar order: head seas (180°) first, then clockwise round the circle
    col = [r[0].value for r in wb["Operability polar"].iter_rows(min_row=5, max_row=8)]
    assert col == ["180", "270", "0", "90"]
