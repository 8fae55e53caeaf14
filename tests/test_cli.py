"""``seasheet run`` (and the older subcommands): options, defaults, outputs, progress and exit codes."""

from __future__ import annotations

import json
import subprocess
import sys
import warnings

import numpy as np
import openpyxl
import pytest
from test_report_excel import XLSX_REL, FakeStrip, _columns

from seasheet import engine
from seasheet.engine import cli, report
from seasheet.engine.model import Progress

SMALL_STRIP = ["--sections", "20", "--panels", "12"]


def _run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _formulas(hull, cond):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        return engine.solve_formulas(hull.particulars, cond, rho=hull.rho)


# ------------------------------------------------------------------------------------------ help

def test_help_explains_every_option_with_units(capsys):
    with pytest.raises(SystemExit) as ex:
        cli.main(["run", "--help"])
    assert ex.value.code == 0
    text = capsys.readouterr().out
    parser = cli._parser()
    run = parser._subparsers._group_actions[0].choices["run"]
    for action in run._actions:
        if action.option_strings and action.dest != "help":
            assert action.help, action.option_strings
            assert action.option_strings[-1] in text
    for unit_text in (", m\n", "kg/m³", "degrees", "dimensionless", "λ/L"):
        assert unit_text in text, unit_text
    for code in range(6):
        assert f"\n  {code}  " in text  # every exit code explained
    assert str(cli.DEFAULT_WL_RANGE[2]) in text and "0.15" in text


def test_older_subcommands_still_work(capsys):
    code, out, _ = _run(capsys, "examples")
    assert code == 0 and "modified-wigley" in out.split()
    code, out, _ = _run(capsys, "hydrostatics", "--example", "modified-wigley")
    vol = engine.example_hull("modified-wigley").hydrostatics().volume
    assert code == 0 and f"{vol:.6g}" in out


# ------------------------------------------------------------------------------- formulas only

def test_defaults_and_csv_to_stdout(capsys):
    code, out, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "formulas", "--csv", "-", "-q")
    assert code == 0 and err == ""
    rows = report.read_csv(out)
    wl = sorted({float(r["wavelength_ratio"]) for r in rows})
    # the designer's defaults: Fn 0.15, head seas, λ/L 0.3-3.0 in 28 steps
    assert {float(r["froude"]) for r in rows} == {0.15}
    assert {float(r["heading_deg"]) for r in rows} == {180.0}
    assert len(wl) == 28 and wl[0] == 0.3 and wl[-1] == 3.0 and np.allclose(np.diff(wl), 0.1)
    # numbers equal the engine's, computed here independently
    hull = engine.example_hull("modified-wigley")
    fr = _formulas(hull, engine.Conditions(froude=0.15, headings_deg=180, wavelength_ratios=wl))
    a33 = [float(r["value"]) for r in rows if r["key"] == "formula.radiation.A33"]
    assert np.array_equal(a33, fr.A33[0, 0])
    e5 = [complex(float(r["real"]), float(r["imag"])) for r in rows if r["key"] == "formula.exciting.E5S"]
    assert np.array_equal(e5, fr.E5S[0, 0])
    assert not any(r["source"] == "strip" for r in rows)


def test_project_file_supplies_conditions(tmp_path, capsys):
    hull = engine.example_hull("modified-wigley")
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[150.0], wavelength_ratios=[0.8, 1.2])
    proj = tmp_path / "p.json"
    engine.save_project(engine.hull.Project(hull=hull, conditions=cond), proj)
    out = tmp_path / "r.json"
    code, _, err = _run(capsys, "run", "--project", str(proj), "--method", "formulas", "--json", str(out),
                        "--headings", "120", "--title", "Trial 7", "-q")
    assert code == 0, err
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["title"] == "Trial 7"
    assert doc["conditions"]["froude"] == [0.0, 0.2]          # from the project
    assert doc["conditions"]["headings_deg"] == [120.0]       # the command line overrides
    assert doc["conditions"]["wavelength_ratios"] == [0.8, 1.2]
    assert doc["hull"]["source"] == f"project {proj}"


def test_no_output_prints_a_table(capsys):
    code, out, _ = _run(capsys, "run", "--example", "box", "--method", "formulas", "--wavelengths", "0.5", "1",
                        "--headings", "180", "-q")
    assert code == 0
    assert "Fn 0.15, β 180°" in out and "A33 f" in out and out.count("\n") >= 4


# -------------------------------------------------------------------------- both, small strip

def test_both_methods_small_strip_every_output(tmp_path, capsys):
    argv = ["run", "--example", "modified-wigley", *SMALL_STRIP, "--wavelengths", "0.6", "1.0", "1.4",
            "--headings", "180", "135", "--froude", "0.15",
            "--xlsx", str(tmp_path / "r.xlsx"), "--json", str(tmp_path / "r.json"), "--csv", str(tmp_path / "r.csv")]
    code, out, err = _run(capsys, *argv)
    assert code in (0, 5), err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.csv", "r.json", "r.xlsx"]
    # the same run through the API
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=0.15, headings_deg=[180, 135], wavelength_ratios=[0.6, 1.0, 1.4])
    sr = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12))
    fr = _formulas(hull, cond)
    doc = json.loads((tmp_path / "r.json").read_text(encoding="utf-8"))
    res = {r["key"]: r for r in doc["results"]}
    got = np.array(res["strip.motions.exact.X5"]["real"], float) + 1j * np.array(res["strip.motions.exact.X5"]["imag"], float)
    assert np.array_equal(got, sr.rao("exact")[..., 4], equal_nan=True)
    assert np.array_equal(np.array(res["strip.radiation.B33"]["value"], float), sr.damping[..., 2, 2], equal_nan=True)
    assert np.array_equal(np.array(res["formula.radiation.B55"]["value"], float), fr.B55)
    # roll appears at β = 135°
    assert "strip.motions.exact.X4" in res
    # the workbook: strip heave force amplitude, against the API's result
    wb = openpyxl.load_workbook(tmp_path / "r.xlsx")
    ws = wb["Exciting"]
    col = _columns(ws)["strip.exciting.stf.F3:amplitude"]
    want = np.abs(sr.exciting("stf")[..., 2]).ravel()  # row order: speed, heading, λ/L
    for i, w in enumerate(want):
        assert ws.cell(report.excel.FIRST_DATA_ROW + i, col).value == pytest.approx(w, rel=XLSX_REL, abs=0)
    assert "seasheet run --example modified-wigley" in " ".join(
        str(v) for row in wb["Summary"].iter_rows(values_only=True) for v in row if v)
    assert "wrote " in err


# ---------------------------------------------------------------------------------- exit codes

def test_bad_output_paths_fail_before_computing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "solve_formulas", lambda *a, **k: pytest.fail("computed before checking paths"))
    (tmp_path / "afile").write_text("x")
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "formulas",
                        "--xlsx", str(tmp_path / "missing" / "r.xlsx"), "--json", str(tmp_path),
                        "--csv", str(tmp_path / "afile" / "r.csv"))
    assert code == cli.EXIT_INPUT == 2
    assert "--xlsx" in err and "does not exist" in err
    assert "--json" in err and "not an existing folder" in err
    assert "--csv" in err and "is a file" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]


@pytest.mark.parametrize("argv, field", [
    (["--froude", "-0.1"], "froude"),
    (["--wl-range", "0.3", "3.0", "0"], "--wl-range N"),
    (["--wl-range", "2", "1", "5"], "--wl-range START STOP"),
    (["--project", "no_such_file.json"], "--project"),
    (["--json", "-", "--csv", "-"], "--json/--csv"),
    (["--panels", "2"], "--panels"),
    (["--sections", "21"], "--sections"),
])
def test_invalid_input_names_the_field(capsys, argv, field):
    base = ["run", "--method", "formulas"] + ([] if "--project" in argv else ["--example", "modified-wigley"])
    code, _, err = _run(capsys, *base, *argv)
    assert code == cli.EXIT_INPUT
    assert field in err


def test_unknown_example_and_usage_errors(capsys):
    code, _, err = _run(capsys, "run", "--example", "no-such-hull")
    assert code == 2 and "no-such-hull" in err and "modified-wigley" in err
    with pytest.raises(SystemExit) as ex:  # argparse: no hull given
        cli.main(["run", "--xlsx", "r.xlsx"])
    assert ex.value.code == 2


def _fake_iter_strip(failures=True, cancel_at=None):
    def fake(hull, cond, options=None, rho=None, g=None):
        for i in range(3):
            if cancel_at == i:
                raise KeyboardInterrupt
            yield Progress(i, 3, "2D sections" if i < 2 else "synthesis")
        return FakeStrip(cond, np.random.default_rng(0), failures=failures)
    return fake


def test_cancel_leaves_no_output(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "iter_strip", _fake_iter_strip(cancel_at=1))
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "strip",
                        "--wavelengths", "1", "--xlsx", str(tmp_path / "r.xlsx"))
    assert code == cli.EXIT_CANCELLED == 4 and "cancelled" in err
    assert list(tmp_path.iterdir()) == []


def test_unsolved_conditions_exit_5_with_outputs(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "iter_strip", _fake_iter_strip(failures=True))
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "strip",
                        "--wavelengths", "0.5", "1", "--xlsx", str(tmp_path / "r.xlsx"))
    assert code == cli.EXIT_PARTIAL == 5
    assert "1 condition(s) could not be solved" in err and "λ/L 1" in err
    notes = [str(v) for row in openpyxl.load_workbook(tmp_path / "r.xlsx")["Notes"].iter_rows(values_only=True)
             for v in row if v]
    assert any("irregular frequency" in n for n in notes)


def test_progress_lines_when_asked(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "iter_strip", _fake_iter_strip(failures=False))
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "strip", "--wavelengths", "1",
                        "--json", str(tmp_path / "r.json"), "--progress")
    assert code == 0
    lines = [ln for ln in err.splitlines() if ln.startswith("strip:")]
    assert len(lines) == 3 and lines[0].startswith("strip: 2D sections 0/3 (0 %) ")
    assert lines[1].startswith("strip: synthesis 2/3 (67 %)")  # one line per stage, not per step
    assert lines[2].startswith("strip: steady forces (far field) and report")
    # not a terminal and not asked: silent
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "strip", "--wavelengths", "1",
                        "--json", str(tmp_path / "r.json"))
    assert code == 0 and "strip:" not in err


def test_tty_progress_overwrites_one_line():
    import io

    buf = io.StringIO()
    line = cli._ProgressLine(True, True, buf)
    line(1, 4, "2D sections")
    line(4, 4, "done")
    line.finish()
    text = buf.getvalue()
    assert text.count("\r") >= 3 and "\n" not in text and "1/4" in text and "▓" in text


def test_console_script_routes_run(tmp_path):
    """The installed entry point (seasheet.gui.launcher) hands `run` to engine.cli without touching Qt."""
    out = tmp_path / "r.json"
    code = ("import sys; from seasheet.gui.launcher import main; rc = main(['run', '--example', 'box', '--method', "
            f"'formulas', '--wavelengths', '1', '--json', {str(out)!r}, '-q']); "
            "print(rc, any(m.startswith('PySide6') for m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.stdout.split() == ["0", "False"], proc.stderr
    assert json.loads(out.read_text(encoding="utf-8"))["hull"]["name"] == "box"


# ---------------------------------------------------------------- issue 12 item 11: smaller friction

def test_extrapolation_switch_reaches_the_formulas(capsys):
    # the GUI's toolbar switch, on the command line: the numbers are engine.solve_formulas(extrapolation=...)'s
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    assert "--extrapolation {seed,hold}" in capsys.readouterr().out
    wl = [0.3, 1.0, 3.0]  # λ/L 0.3 and 3 lie outside (4.12)'s fitted range 0.5-1.5, 1.0 inside
    got = {}
    for mode in ("seed", "hold"):
        code, out, _ = _run(capsys, "run", "--example", "box", "--method", "formulas", "--wavelengths", *map(str, wl),
                            "--extrapolation", mode, "--csv", "-", "-q")
        assert code == 0
        rows = report.read_csv(out)
        got[mode] = np.array([complex(float(r["real"]), float(r["imag"])) for r in rows
                              if r["key"] == "formula.exciting.E3S"])
        hull = engine.example_hull("box")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", engine.RangeWarning)
            want = engine.solve_formulas(hull.particulars, engine.Conditions(froude=cli.DEFAULT_FROUDE, headings_deg=180,
                                                                             wavelength_ratios=wl),
                                         rho=hull.rho, extrapolation=mode).E3S[0, 0]
        assert np.array_equal(got[mode], want)
    assert got["seed"][1] == got["hold"][1] and got["seed"][0] != got["hold"][0]  # same inside, not outside
    with pytest.raises(SystemExit) as ex:  # argparse names the option and the choices
        cli.main(["run", "--example", "box", "--method", "formulas", "--extrapolation", "clip"])
    assert ex.value.code == 2 and "--extrapolation: invalid choice: 'clip'" in capsys.readouterr().err


def test_help_s175_example_uses_the_data_mass_properties(capsys):
    # source: ../shared/data/README.md (KG 9.55 m, k_yy 42.0 m), the same as the s175 example hull
    hull = engine.example_hull("s175")
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    text = capsys.readouterr().out
    line = next(ln for ln in text.splitlines() if "s175_offsets.csv" in ln)
    assert f"--KG {hull.hydrostatics().KG:g}" in line and f"--kyy {hull.particulars.kyy:g}" in line
    assert "Matsui" in text and "Kashiwagi" in text  # seed 000 and seed 001 named


def test_hydrostatics_output_carries_units(capsys):
    code, out, _ = _run(capsys, "hydrostatics", "--example", "s175")
    assert code == 0
    units = {k: u for k, (u, _) in engine.field_info(engine.Hydrostatics).items()}
    lines = {ln.split()[0]: ln.split()[1:] for ln in out.splitlines()[1:]}
    assert set(lines) == set(units)
    for k, unit in units.items():
        if unit == "-":
            assert len(lines[k]) == 1, k  # a pure number: no unit
        else:
            assert lines[k][1:] == [unit], k
    assert lines["volume"][1] == "m³" and lines["mass"][1] == "kg" and lines["KG"] == ["9.55", "m"]


@pytest.mark.parametrize("cold", [True, False])
def test_compiling_line_only_when_the_cache_is_cold(tmp_path, capsys, monkeypatch, cold):
    from seasheet.engine.bem2d import influence

    monkeypatch.setattr(engine, "iter_strip", _fake_iter_strip(failures=False))
    monkeypatch.setattr(influence, "solver_cache_cold", lambda: cold)
    code, _, err = _run(capsys, "run", "--example", "modified-wigley", "--method", "strip", "--wavelengths", "1",
                        "--json", str(tmp_path / "r.json"))
    assert code == 0
    assert err.splitlines().count(cli.COMPILING) == (1 if cold else 0)
    assert cli.COMPILING == "compiling the solver (first run only, about 20 s)"


def test_solver_cache_cold_reads_numba_cache(tmp_path):
    from seasheet.engine.bem2d import influence

    # this process has compiled the assembly kernel (a small solve), so it is warm here
    engine.solve_strip(engine.example_hull("box").with_sections(4), engine.Conditions(0.0, 180.0, 1.0),
                       engine.StripOptions(n_panels=6))
    assert influence.solver_cache_cold() is False
    # a process running numba's kernels (engine/native.py) whose numba cache is an empty folder has nothing
    # to load: cold; with the kernels compiled at install (engine/_native.c) there is never a compile
    from seasheet.engine import native

    code = "from seasheet.engine.bem2d import influence; print(influence.solver_cache_cold())"
    for kernels, cold in (("numba", "True"), ("", "False" if native.available() else "True")):
        env = dict(__import__("os").environ, NUMBA_CACHE_DIR=str(tmp_path), SEASHEET_KERNELS=kernels)
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout
        assert out.strip() == cold, kernels


def test_reversed_hull_warns_on_stderr(capsys):
    # issue 12 item 9: the S-175 table read without --x-positive aft (its header says positive aft)
    from pathlib import Path

    path = str(Path(__file__).resolve().parents[1] / "resources" / "s175_offsets.csv")
    code, _, err = _run(capsys, "run", "--hull", path, "--method", "formulas", "--wavelengths", "1")
    assert code == 0
    first = err.splitlines()[0]
    assert first.startswith("seasheet: WARNING: this hull looks reversed") and "--x-positive aft" in first
    code, _, err = _run(capsys, "hydrostatics", "--hull", path)
    assert code == 0 and "WARNING: this hull looks reversed" in err
    code, _, err = _run(capsys, "run", "--hull", path, "--x-positive", "aft", "--method", "formulas",
                        "--wavelengths", "1")
    assert code == 0 and "reversed" not in err


# ---------------------------------------------------------------- issue 20: the formula FK waterline

def test_waterplane_switch_reaches_the_formulas_and_the_report(capsys, tmp_path):
    # --waterplane is engine.solve_formulas(waterplane=...): the E5FK rows equal its values; the report's
    # methods line names the waterline used
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    assert "--waterplane {power-law,rectangle}" in capsys.readouterr().out
    wl = [0.8, 2.0]
    hull = engine.example_hull("modified-wigley")
    got = {}
    for mode in ("power-law", "rectangle"):
        path = tmp_path / f"{mode}.json"
        code, out, _ = _run(capsys, "run", "--example", "modified-wigley", "--method", "formulas", "--wavelengths",
                            *map(str, wl), "--waterplane", mode, "--json", str(path), "--csv", "-", "-q")
        assert code == 0
        assert f"waterplane '{mode}'" in path.read_text()
        rows = report.read_csv(out)
        got[mode] = np.array([complex(float(r["real"]), float(r["imag"])) for r in rows
                              if r["key"] == "formula.exciting.E5FK"])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", engine.RangeWarning)
            want = engine.solve_formulas(hull.particulars, engine.Conditions(froude=cli.DEFAULT_FROUDE, headings_deg=180,
                                                                             wavelength_ratios=wl),
                                         rho=hull.rho, waterplane=mode).E5FK[0, 0]
        np.testing.assert_allclose(got[mode], want, rtol=1e-12)
    assert not np.allclose(got["power-law"], got["rectangle"], rtol=1e-3)
    with pytest.raises(SystemExit) as ex:
        cli.main(["run", "--example", "box", "--method", "formulas", "--waterplane", "ellipse"])
    assert ex.value.code == 2 and "--waterplane: invalid choice: 'ellipse'" in capsys.readouterr().err


# ---------------------------------------------------------------- issue 14: the frequency grid on the command line

def test_frequency_grid_option_and_the_seaway_default(capsys):
    # --frequency-grid N is StripOptions.frequency_grid; with a seaway option and no project the default is 48
    # (engine/cli_inputs.py SEAWAY_FREQUENCY_GRID), otherwise the engine's 0 (direct)
    from seasheet.engine import cli_inputs

    def opts(*argv):
        args = cli._parser().parse_args(["run", "--example", "box", *argv])
        return cli_inputs._options(args, None)

    assert opts().frequency_grid == 0
    assert opts("--frequency-grid", "32").frequency_grid == 32
    assert opts("--sea-state", "3", "10").frequency_grid == cli_inputs.SEAWAY_FREQUENCY_GRID == 48
    assert opts("--sea-state", "3", "10", "--frequency-grid", "0").frequency_grid == 0
    project = engine.StripOptions(n_panels=12)  # a project's own options are kept
    args = cli._parser().parse_args(["run", "--example", "box", "--scatter", "example"])
    assert cli_inputs._options(args, project).frequency_grid == 0
    code, _, err = _run(capsys, "run", "--example", "box", "--frequency-grid", "5", "-q")
    assert code == cli.EXIT_INPUT and "--frequency-grid" in err and "8 to 2000" in err
