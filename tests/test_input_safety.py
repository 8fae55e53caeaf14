"""Bad input and output safety (issue 13, items D1-D14): each repro of the issue, refused with a named
error or handled, never a traceback, a silent acceptance or lost data. scripts/input_audit.py replays
the whole audit; these are its cases that the test suite keeps."""

from __future__ import annotations

import json
import os
import shutil
import signal
import stat
import subprocess
import sys
import threading

import pytest

from seasheet import engine
from seasheet.engine import cli, limits, report
from seasheet.engine.hull.offsets import OffsetShape, s175_path


def _run(capsys, *argv):
    code = cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _box_project(tmp_path, **conditions) -> dict:
    doc = engine.Project(engine.example_hull("box")).to_dict()
    doc["conditions"].update(conditions)
    return doc


# ---------------------------------------------------------------- D6: strange project files

def test_d6_deeply_nested_project_is_a_named_error(tmp_path):
    # repro: 100,000 nested arrays made json.loads raise RecursionError (a traceback)
    text = json.dumps(_box_project(tmp_path))[:-1] + ', "deep": ' + "[" * 100_000 + "]" * 100_000 + "}"
    path = tmp_path / "deep.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(path)
    (field, value, allowed), = ei.value.problems
    assert field == "file" and value == str(path) and f"nested at most {limits.MAX_JSON_DEPTH} deep" in allowed


def test_d6_5000_digit_number_is_a_named_error(tmp_path, capsys):
    # repro: a 5,000-digit integer made int() raise ValueError past Python's 4,300-digit limit
    text = json.dumps(_box_project(tmp_path)).replace('"L": 10.0', '"L": ' + "7" * 5000)
    path = tmp_path / "long.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(path)
    assert f"at most {limits.MAX_NUMBER_CHARS} characters" in ei.value.problems[0].allowed
    code, _, err = _run(capsys, "run", "--project", str(path), "--method", "formulas")
    assert code == cli.EXIT_INPUT and "Traceback" not in err and "line 1" in err


def test_d6_gui_loader_refuses_the_same_files(tmp_path):
    from seasheet.gui import files

    path = tmp_path / "deep.json"
    path.write_text('{"format": "seasheet-project", "schema_version": 1, "x": ' + "[" * 50_000 + "]" * 50_000 + "}",
                    encoding="utf-8")
    with pytest.raises(files.ProjectError, match="nested at most"):
        files.load_project(path)
    path.write_text('{"format": "seasheet-project", "schema_version": 1, "x": ' + "1" * 5000 + "}", encoding="utf-8")
    with pytest.raises(files.ProjectError, match="numbers of at most"):
        files.load_project(path)


# ---------------------------------------------------------------- D13: one set of limits

def test_d13_project_file_size_is_limited(tmp_path):
    # repro: a 300 MB project was read whole; the limit is checked before reading
    path = tmp_path / "big.json"
    text = json.dumps(_box_project(tmp_path))
    path.write_text(text[:-1] + " " * (limits.MAX_PROJECT_BYTES - len(text) + 1) + "}", encoding="utf-8")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(path)
    assert "at most 32 MB" in ei.value.problems[0].allowed
    from seasheet.gui import files

    with pytest.raises(files.ProjectError, match="at most 32 MB"):
        files.load_project(path)


def test_d13_sweep_sizes_share_one_limit(tmp_path, capsys):
    # repro: --wl-range stopped at 2,000 values but --wavelengths and project files had no limit
    n = limits.MAX_VALUES_PER_AXIS
    engine.Conditions(wavelength_ratios=[0.5] * n)  # at the limit: accepted
    with pytest.raises(engine.InputError) as ei:
        engine.Conditions(wavelength_ratios=[0.5] * (n + 1))
    assert ei.value.problems[0].field == "wavelength_ratios" and f"at most {n}" in ei.value.problems[0].allowed
    with pytest.raises(engine.InputError):
        engine.Conditions(froude=[0.1] * 100, headings_deg=[180.0] * 100, wavelength_ratios=[1.0] * 100)
    path = tmp_path / "many.json"
    path.write_text(json.dumps(_box_project(tmp_path, wavelength_ratios=[0.5] * (n + 1))), encoding="utf-8")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(path)
    assert ei.value.problems[0].field == "wavelength_ratios"
    code, _, err = _run(capsys, "run", "--example", "box", "--method", "formulas", "--wavelengths",
                        *["0.5"] * (n + 1))
    assert code == cli.EXIT_INPUT and "--wavelengths" in err and f"at most {n}" in err


# ---------------------------------------------------------------- D1: special targets

@pytest.fixture(scope="module")
def content():
    from test_report_excel import fake_content

    return fake_content(n_wl=4)[0]


@pytest.mark.skipif(not hasattr(os, "getuid") or os.getuid() != 0, reason="mknod needs root")
def test_d1_a_device_is_written_not_replaced(tmp_path, capsys):
    # repro: mknod n c 1 3; seasheet run --example box --method formulas --xlsx n
    dev = tmp_path / "n"
    os.mknod(dev, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    code, _, err = _run(capsys, "run", "--example", "box", "--method", "formulas", "--xlsx", str(dev), "-q")
    assert code == cli.EXIT_OK, err
    assert stat.S_ISCHR(os.lstat(dev).st_mode) and sorted(os.listdir(tmp_path)) == ["n"]


def test_d1_a_named_pipe_receives_the_export(tmp_path, content):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(fifo.read_bytes()), daemon=True)
    reader.start()
    report.write_json(fifo, content)
    reader.join(timeout=30)
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and sorted(os.listdir(tmp_path)) == ["pipe"]
    assert json.loads(got[0])["schema"] == "seasheet.results"


def test_d1_a_symlink_is_written_through(tmp_path, content):
    (tmp_path / "data").mkdir()
    real = tmp_path / "data" / "results.csv"
    real.write_text("old\n")
    link = tmp_path / "latest.csv"
    link.symlink_to(real)
    report.write_csv(link, content)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text(encoding="utf-8").startswith("# seasheet.results")
    assert sorted(os.listdir(tmp_path / "data")) == ["results.csv"]  # no temporary file left
    project = tmp_path / "p.json"
    project.symlink_to("data/p-real.json")  # a dangling link: its target is created
    engine.save_project(engine.example_hull("box"), project)
    assert project.is_symlink() and engine.load_project(project).hull.name == "box"


# ---------------------------------------------------------------- D10: SIGTERM, SIGHUP

_SIGNAL_AT_FSYNC = """
import os, signal, sys
from seasheet.engine import cli
real, sent = os.fsync, []
def fsync(fd):  # the signal arrives while the output file is being written
    if not sent:
        sent.append(1)
        os.kill(os.getpid(), getattr(signal, sys.argv[1]))
    return real(fd)
os.fsync = fsync
sys.exit(cli.main(sys.argv[2:]))
"""


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGHUP", "SIGINT"])
def test_d10_signal_during_a_write_cleans_up_and_exits_4(tmp_path, sig):
    # repro: SIGTERM or SIGHUP while the report was written left its .tmp file (Ctrl-C did not)
    out = tmp_path / "r.json"
    out.write_text("old\n")
    proc = subprocess.run([sys.executable, "-c", _SIGNAL_AT_FSYNC, sig, "run", "--example", "box", "--method",
                           "formulas", "--json", str(out)], capture_output=True, text=True, timeout=300,
                          preexec_fn=lambda: signal.signal(signal.SIGHUP, signal.SIG_DFL))
    assert proc.returncode == cli.EXIT_CANCELLED, proc.stderr
    assert "cancelled" in proc.stderr and "Traceback" not in proc.stderr
    assert sorted(os.listdir(tmp_path)) == ["r.json"] and out.read_text() == "old\n"


# ---------------------------------------------------------------- D3: stdout on a full disk

def _full_disk():
    import resource

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # writes past the limit fail with EFBIG, as ENOSPC on a full disk
    resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))


def test_d3_stdout_cut_off_is_exit_3(tmp_path):
    # repro: --csv - on a full disk was truncated at the limit with exit 0
    with open(tmp_path / "out.csv", "wb") as fh:
        proc = subprocess.run([sys.executable, "-m", "seasheet.engine.cli", "run", "--example", "box", "--method",
                               "formulas", "--csv", "-", "-q"], stdout=fh, stderr=subprocess.PIPE, text=True,
                              timeout=300, preexec_fn=_full_disk)
    assert (tmp_path / "out.csv").stat().st_size == 20_000  # the limit was hit
    assert proc.returncode == cli.EXIT_IO and "stdout" in proc.stderr and "Traceback" not in proc.stderr


def test_d3_dev_full_names_stdout():
    with open("/dev/full", "wb") as fh:
        proc = subprocess.run([sys.executable, "-m", "seasheet.engine.cli", "run", "--example", "box", "--method",
                               "formulas", "--json", "-", "-q"], stdout=fh, stderr=subprocess.PIPE, text=True,
                              timeout=300)
    assert proc.returncode == cli.EXIT_IO and "could not write to stdout" in proc.stderr


# ---------------------------------------------------------------- D5, D9: user text in the workbook

def _cells(path):
    import openpyxl

    wb = openpyxl.load_workbook(path)
    return [c for ws in wb.worksheets for row in ws.iter_rows() for c in row if c.value is not None]


@pytest.mark.parametrize("title", ["=HYPERLINK(\"http://example.com\",\"click\")", "=1+1", "+1", "-2", "@SUM(A1)"])
def test_d9_user_text_is_never_a_formula(tmp_path, content, title):
    # repro: a title starting with '=' was written as a live formula
    import dataclasses

    path = report.write_excel(tmp_path / "r.xlsx", dataclasses.replace(content, title=title, hull_name=title))
    cells = _cells(path)
    assert not [c.coordinate for c in cells if c.data_type == "f"]
    assert sum(c.value == title for c in cells) >= 2  # kept as typed, as text


def test_d9_hull_name_from_a_file_name(tmp_path, capsys):
    src = tmp_path / "=SUM(1,2).csv"
    shutil.copyfile(s175_path(), src)
    code, _, err = _run(capsys, "run", "--hull", str(src), "--x-positive", "aft", "--method", "formulas",
                        "--xlsx", str(tmp_path / "r.xlsx"), "-q")
    assert code == cli.EXIT_OK, err
    cells = _cells(tmp_path / "r.xlsx")
    assert "=SUM(1,2)" in [c.value for c in cells] and not [c for c in cells if c.data_type == "f"]


def test_d5_control_characters_are_replaced_in_the_workbook(tmp_path, content):
    # repro: a control character in the title or hull name crashed openpyxl after the whole computation
    import dataclasses

    bad = dataclasses.replace(content, title="a\x01b", hull_name="bell\x07", notes=["note\x1b[0m"])
    path = report.write_excel(tmp_path / "r.xlsx", bad)
    values = [c.value for c in _cells(path)]
    assert "a\ufffdb" in values and "bell\ufffd" in values
    assert report.json_text(bad).count("a\\u0001b") == 1  # JSON keeps the text exactly (escaped)


def test_d5_control_characters_in_title_refused_before_computing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(engine, "solve_formulas", lambda *a, **k: pytest.fail("computed before validating"))
    code, _, err = _run(capsys, "run", "--example", "box", "--method", "formulas", "--title", "bad\x01title",
                        "--xlsx", str(tmp_path / "r.xlsx"))
    assert code == cli.EXIT_INPUT and "--title" in err and "control characters" in err
    assert os.listdir(tmp_path) == []


# ---------------------------------------------------------------- D8: an empty example name

@pytest.mark.parametrize("command", ["run", "hydrostatics"])
def test_d8_empty_example_name_is_a_named_error(capsys, command):
    # repro: seasheet run --example "" raised TypeError (a traceback)
    code, _, err = _run(capsys, command, "--example", "", *(["--method", "formulas"] if command == "run" else []))
    assert code == cli.EXIT_INPUT and "--example" in err and "modified-wigley" in err


# ---------------------------------------------------------------- D12: options that do not apply

@pytest.mark.parametrize("option, value", [("--draft", "1"), ("--length", "50"), ("--x-positive", "aft"),
                                           ("--x-origin", "ap")])
def test_d12_offsets_options_are_refused_with_an_example_or_project(tmp_path, capsys, option, value):
    # repro: these four were ignored without a word with --example or --project
    project = engine.save_project(engine.example_hull("box"), tmp_path / "p.json")
    for source in (["--example", "box"], ["--project", str(project)], ["--hull", str(project)]):
        code, _, err = _run(capsys, "run", *source, "--method", "formulas", option, value)
        assert code == cli.EXIT_INPUT and option in err and "offsets table" in err, (source, err)
    code, _, err = _run(capsys, "hydrostatics", "--example", "box", "--x-positive", "aft") if option == "--x-positive" \
        else (cli.EXIT_INPUT, "", "--x-positive offsets table")
    assert code == cli.EXIT_INPUT and "--x-positive" in err and "offsets table" in err


def test_d12_help_says_where_the_offsets_options_apply(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "with --example or --project they are refused" in text


# ---------------------------------------------------------------- offsets tables: D2, D4, D7, D11, D14

def _s175_rows():
    lines = s175_path().read_text(encoding="utf-8").splitlines()
    comments = [ln for ln in lines if ln.startswith("#")]
    return comments, [ln.split(",") for ln in lines if not ln.startswith("#")]


def _s175_xlsx(path, formulas=False):
    import openpyxl

    comments, rows = _s175_rows()
    wb = openpyxl.Workbook()
    ws = wb.active
    for c in comments:
        ws.append([c])
    for i, r in enumerate(rows):
        cells = [r[0]] + [float(v) for v in r[1:]] if i else r
        if formulas and i:
            cells[2] = f"={cells[2]}*1"  # openpyxl stores no cached result, as a sheet never recalculated
        ws.append(cells)
    wb.save(path)
    return path


def _rewrite(path, member, edit):
    import io
    import zipfile

    out = io.BytesIO()
    with zipfile.ZipFile(path) as zin, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zout:
        names = zin.namelist()
        for name in names:
            data = zin.read(name)
            zout.writestr(name, edit(data) if name == member else data)
        if member not in names:  # a part openpyxl did not write (it writes strings inline)
            zout.writestr(member, edit(b""))
    path.write_bytes(out.getvalue())


def test_d2_stale_xlsx_size_header_does_not_hide_rows(tmp_path):
    # repro: <dimension ref="A1:D164"/> hid the stations after row 164: volume 9,259 m³ instead of 24,048 m³
    import re

    path = _s175_xlsx(tmp_path / "s175.xlsx")
    _rewrite(path, "xl/worksheets/sheet1.xml", lambda b: re.sub(rb'<dimension ref="[^"]*"', b'<dimension ref="A1:C164"', b))
    hull = engine.load_hull(path, draft=9.5, x_positive="aft")
    want = engine.load_hull(s175_path(), draft=9.5, x_positive="aft").hydrostatics().volume  # the CSV, 24,048 m³
    assert hull.hydrostatics().volume == pytest.approx(want, rel=1e-12)


def test_d2_stations_span_short_of_lpp_is_an_error(tmp_path):
    comments, rows = _s175_rows()
    half = tmp_path / "half.csv"  # the aft half of the stations, Lpp=175 still in the header
    half.write_text("\n".join(comments + [",".join(r) for r in rows if r[0] == "station" or float(r[1]) > 0]) + "\n")
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(half, draft=9.5, x_positive="aft")
    (field, value, allowed), = ei.value.problems
    assert field == "L" and value == 175.0 and "span" in allowed and "89.16" in allowed


def test_d14_tiny_length_names_length(capsys):
    # repro: --length 0.01 on the S-175 was reported as Cb/Cw errors
    code, _, err = _run(capsys, "run", "--hull", str(s175_path()), "--x-positive", "aft", "--length", "0.01",
                        "--method", "formulas")
    assert code == cli.EXIT_INPUT and "--length" in err and "span" in err and "Cb" not in err


def test_d4_dense_sections_are_capped_quickly(tmp_path):
    # repro: 2 stations × 50,000 points made the self-crossing check allocate 9.3 GiB
    import numpy as np

    n = limits.MAX_POINTS_PER_SECTION + 1
    t = np.linspace(0.0, 1.0, n)
    sections = [(str(k), x, np.sin(0.5 * np.pi * t), 2.0 * t) for k, x in ((1, -5.0), (2, 5.0))]
    with pytest.raises(engine.InputError) as ei:
        OffsetShape(sections, 1.0, 10.0)
    assert {p.field for p in ei.value.problems} == {"station 1", "station 2"}
    assert f"at most {limits.MAX_POINTS_PER_SECTION} points" in ei.value.problems[0].allowed


def test_d4_self_crossing_check_is_chunked():
    # at the cap, the check runs in bounded memory (pairs in blocks) and still finds a crossing
    import tracemalloc

    import numpy as np

    from seasheet.engine.hull.validate import self_intersects

    n = limits.MAX_POINTS_PER_SECTION
    t = np.linspace(0.0, 1.0, n)
    y, z = np.sin(0.5 * np.pi * t), 2.0 * t
    tracemalloc.start()  # numpy reports its buffers to tracemalloc
    try:
        assert self_intersects(y, z) is None
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 100 * 2**20  # all 12.5 million pairs at once took over 1 GB
    y2, z2 = y.copy(), z.copy()
    y2[n - 10], z2[n - 10] = 0.5, 0.0  # a spike back to the bottom crosses the early segments
    i, j = self_intersects(y2, z2)
    assert j >= n - 11 and i < j - 1


def test_d7_sections_of_zero_area_name_the_file(tmp_path):
    # repro: every half-breadth 0 divided by zero in the hydrostatics
    path = tmp_path / "flat.csv"
    path.write_text("# Lpp=10 m, T=1 m\nx,0,0.5,1,1.5\n" + "".join(f"{x},0,0,0,0\n" for x in (-5, 0, 5)))
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(path)
    (field, value, allowed), = ei.value.problems
    assert field == "file" and value == "flat.csv" and "zero area" in allowed


def test_d11_xlsx_decompressed_size_is_limited(tmp_path):
    # repro: a 4.7 MB workbook of shared strings took 2.5 GB and 40 s
    path = _s175_xlsx(tmp_path / "bomb.xlsx")
    blob = b"<si><t>" + b"A" * (1 << 20) + b"</t></si>"
    n = limits.MAX_XLSX_UNPACKED_BYTES // len(blob) + 2
    _rewrite(path, "xl/sharedStrings.xml", lambda b: b'<sst xmlns="http://schemas.openxmlformats.org/spreadsheetml/'
             b'2006/main">' + blob * n + b"</sst>")
    assert path.stat().st_size < 2**20  # small on disk
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(path, draft=9.5, x_positive="aft")
    assert "decompressed" in ei.value.problems[0].allowed and "64 MB" in ei.value.problems[0].allowed


def test_d11_cell_count_and_csv_size_are_limited(tmp_path):
    path = tmp_path / "cells.csv"
    row = ",".join(["1"] * 100) + "\n"
    path.write_text("x" + row[1:] + row * (limits.MAX_TABLE_CELLS // 100 + 1))
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(path, draft=1.0, L=10.0)
    assert f"at most {limits.MAX_TABLE_CELLS:,} cells" in ei.value.problems[0].allowed
    big = tmp_path / "big.csv"
    with open(big, "wb") as fh:
        fh.truncate(limits.MAX_TABLE_BYTES + 1)
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(big, draft=1.0, L=10.0)
    assert "at most 32 MB" in ei.value.problems[0].allowed


def test_d14_formula_cells_say_how_to_fix(tmp_path):
    path = _s175_xlsx(tmp_path / "f.xlsx", formulas=True)
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(path, draft=9.5, x_positive="aft")
    (field, value, allowed), = ei.value.problems
    assert field == "file" and "formula" in allowed and "paste" in allowed.lower()


@pytest.mark.parametrize("sep", [";", "\t"])
def test_d14_semicolon_csv_gets_a_delimiter_hint(tmp_path, sep):
    path = tmp_path / "semi.csv"
    path.write_text("# T=1 m\n" + "\n".join(sep.join(r) for r in
                                         [["x", "0", "0.5", "1.5"], ["-5", "0.5", "1", "1"], ["5", "0.5", "1", "1"]]))
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(path, L=10.0)
    assert "delimiter" in ei.value.problems[0].allowed and repr(sep)[1:-1] in ei.value.problems[0].allowed


# ---------------------------------------------------------------- D14: smaller gaps in the CLI

def test_d14_kg_below_the_keel_gives_a_note(capsys):
    hull = engine.example_hull("modified-wigley").with_mass(KG=-100.0)
    assert any("KG = -100 m" in n and "below the keel" in n for n in hull.notes)
    ok = engine.example_hull("modified-wigley")
    assert not any("below the keel" in n for n in ok.notes)


def test_d14_odd_sections_say_why_and_the_nearest_counts(capsys):
    with pytest.raises(engine.InputError) as ei:
        engine.example_hull("box").with_sections(41)
    allowed = ei.value.problems[0].allowed
    assert "Simpson" in allowed and "in pairs" in allowed and "40 or 42" in allowed
    code, _, err = _run(capsys, "run", "--example", "box", "--method", "formulas", "--sections", "41")
    assert code == cli.EXIT_INPUT and "--sections" in err and "40 or 42" in err


def test_d14_unknown_subcommand_says_so(capsys, monkeypatch):
    from seasheet.gui import launcher

    for var in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"):
        monkeypatch.delenv(var, raising=False)
    assert launcher.main(["frobnicate"]) == 2
    err = capsys.readouterr().err
    assert "unknown subcommand 'frobnicate'" in err and "run, hydrostatics, examples" in err
    assert "no display" not in err
