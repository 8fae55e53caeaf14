"""Viscous roll damping in the user-facing runs (issue 15): the CLI's default and options, the report sheet."""

from __future__ import annotations

import json

import numpy as np
import openpyxl
import pytest

from seasheet import engine
from seasheet.engine import cli
from seasheet.engine.report import excel

SMALL = ["run", "--example", "modified-wigley", "--sections", "20", "--panels", "10", "--method", "strip",
         "--wavelengths", "1.0", "2.0", "--headings", "90", "--froude", "0"]


def _run(capsys, *argv):
    code = cli.main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def _roll(doc):
    res = {r["key"]: r for r in doc["results"]}
    r = res["strip.motions.exact.X4"]
    return np.array(r["real"], float) + 1j * np.array(r["imag"], float)


def test_cli_defaults_to_ikeda_and_none_is_undamped(capsys, tmp_path):
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(0.0, 90.0, [1.0, 2.0])
    code, _, err = _run(capsys, *SMALL, "--json", str(tmp_path / "a.json"))
    assert code in (0, 5), err
    ik = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10, roll_damping="ikeda"))
    np.testing.assert_allclose(_roll(json.loads((tmp_path / "a.json").read_text())), ik.rao()[..., 3], rtol=1e-12)
    code, _, err = _run(capsys, *SMALL, "--roll-damping", "none", "--json", str(tmp_path / "b.json"))
    assert code in (0, 5), err
    none = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))
    np.testing.assert_allclose(_roll(json.loads((tmp_path / "b.json").read_text())), none.rao()[..., 3], rtol=1e-12)


def test_cli_keels_and_amplitudes(capsys, tmp_path):
    code, _, err = _run(capsys, *SMALL, "--bilge-keels", "0.5,0.01", "--roll-amplitude", "5",
                        "--xlsx", str(tmp_path / "k.xlsx"))
    assert code in (0, 5), err
    ws = openpyxl.load_workbook(tmp_path / "k.xlsx")["Roll damping"]
    cols = {ws.cell(excel.KEY_ROW, j).value: j for j in range(1, ws.max_column + 1)}
    amp = ws.cell(excel.FIRST_DATA_ROW, cols["roll.amplitude"]).value
    bkn = ws.cell(excel.FIRST_DATA_ROW, cols["roll.B44.bilge_keel_normal"]).value
    assert amp == pytest.approx(5.0) and bkn > 0
    code, _, err = _run(capsys, *SMALL, "--bilge-keels", "0.5,x")
    assert code != 0 and "--bilge-keels" in err
    code, _, err = _run(capsys, *SMALL, "--bilge-keels", "5.0,0.01")  # longer than the hull
    assert code != 0 and "bilge_keels.x_center" in err
    code, _, err = _run(capsys, *SMALL, "--roll-amplitude", "-3")
    assert code != 0 and "--roll-amplitude" in err


def test_report_sheet_matches_the_result(tmp_path):
    hull = engine.example_hull("modified-wigley").with_sections(20).with_bilge_keels(engine.BilgeKeels(0.5, 0.01))
    cond = engine.Conditions([0.0, 0.2], [90.0, 135.0], [1.0, 2.0, 3.0])
    s = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=8, roll_damping="ikeda"))
    path = engine.write_excel(tmp_path / "r.xlsx", hull=hull, conditions=cond, strip=s)
    ws = openpyxl.load_workbook(path)["Roll damping"]
    cols = {ws.cell(excel.KEY_ROW, j).value: j for j in range(1, ws.max_column + 1)}
    for key, want in (("roll.B44.eddy", s.roll_damping.components.eddy),
                      ("roll.B44.wave", s.damping[..., 3, 3].ravel() - s.roll_damping.components.viscous),
                      ("roll.rao.without", np.degrees(np.abs(s.roll_damping.rao_roll(0.0))).ravel())):
        got = [ws.cell(excel.FIRST_DATA_ROW + i, cols[key]).value for i in range(want.size)]
        np.testing.assert_allclose(got, want, rtol=1e-9)
    assert any("roll decay" in str(ws.cell(excel.GROUP_ROW, j).value) for j in range(1, ws.max_column + 1))
    plain = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=8))
    ws = openpyxl.load_workbook(engine.write_excel(tmp_path / "p.xlsx", hull=hull, conditions=cond, strip=plain))[
        "Roll damping"]
    assert "no viscous roll damping" in ws["A2"].value


def test_cli_roll_options_over_a_project_s():
    def opts(*extra, project=None):
        args = cli._parser().parse_args(["run", "--example", "box", *extra])
        return cli._options(args, project)

    assert opts().roll_damping == "ikeda" and opts().roll_amplitude_deg == 10.0  # the user-facing default
    assert opts("--roll-damping", "0").roll_damping == "none"  # a number: the linear fraction, as before
    saved = engine.StripOptions(roll_damping=0.05)
    o = opts("--roll-damping", "0.1", project=saved)
    assert (o.roll_damping, o.roll_damping_ratio) == (0.1, 0.1)
    o = opts("--roll-damping", "simplified", "--wave-amplitude", "1.5", project=saved)
    assert (o.roll_damping, o.wave_amplitude_m, o.roll_damping_ratio) == ("simplified", 1.5, 0.05)
    assert opts(project=engine.StripOptions(roll_damping="none", roll_damping_ratio=0.02)).roll_damping == "none"
