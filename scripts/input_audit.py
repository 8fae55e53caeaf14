"""Input and output safety audit (issue 13): replay every hostile or careless attempt, print the totals.

Each attempt builds its own input in a temporary folder (nothing is read from outside the repository
but the S-175 offsets in resources/), runs the ``seasheet`` command of *this* repository in a child
process (address space capped at 3 GiB, 120 s each) and is judged one of:

* **clear error**: refused with the documented exit code (2 input, 3 file, 4 cancelled) and a
  ``seasheet:`` message naming what the attempt expects (the field, the option, the hint);
* **handled**: a valid extreme (or a warning case) that ran, with the note it deserves;
* **traceback**: a Python traceback, exit code 1, a crash, or the resource cap hit;
* **silent**: accepted without a word (or refused without naming the cause);
* **data loss**: a file lost, replaced or left half-written, rows dropped, output cut off.

    python3 scripts/input_audit.py [--jobs N] [--only TEXT] [--verbose]

The target (issue 13): 0 traceback, 0 silent, 0 data loss.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import contextlib
import csv
import io
import json
import os
import re
import resource
import select
import shutil
import signal
import stat
import subprocess
import sys
import tempfile
import threading
import time
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
S175 = REPO / "resources" / "s175_offsets.csv"
CATEGORIES = ("clear error", "handled", "traceback", "silent", "data loss")
MEMORY_CAP = 3 << 30
TIMEOUT_S = 120

# The child imports the seasheet package from this repository, whatever is installed (an editable
# install's finder is dropped so it cannot redirect seasheet.* to another checkout).
BOOT = r"""
import importlib.util, json, os, sys
repo, argv, hook = sys.argv[1], json.loads(sys.argv[2]), sys.argv[3]
sys.meta_path = [f for f in sys.meta_path if not getattr(f, "__module__", "").startswith("__editable__")]
spec = importlib.util.spec_from_file_location("seasheet", os.path.join(repo, "seasheet", "__init__.py"),
                                              submodule_search_locations=[os.path.join(repo, "seasheet"), repo])
pkg = importlib.util.module_from_spec(spec)
sys.modules["seasheet"] = pkg
spec.loader.exec_module(pkg)
if hook.startswith("signal-at-fsync:"):  # the signal arrives while the output file is being written
    import signal
    sig, real = getattr(signal, hook.split(":")[1]), os.fsync
    def fsync(fd, _sent=[]):
        if not _sent:
            _sent.append(1)
            os.kill(os.getpid(), sig)
        return real(fd)
    os.fsync = fsync
if hook == "python":
    exec(argv[0])
    sys.exit(0)
from seasheet.gui.launcher import main
sys.exit(main(argv))
"""


@dataclass
class Result:
    rc: int
    out: bytes
    err: str
    seconds: float
    extra: dict = field(default_factory=dict)


@dataclass
class Attempt:
    group: str
    name: str
    setup: object  # (tmp: Path) -> list of arguments after "seasheet" (or [code] with hook "python")
    expect: str = "error"  # "error": refused; "ok": runs; "note": runs and says so
    codes: tuple = (2,)
    mention: tuple = ()  # words the message must contain (case-insensitive)
    check: object = None  # (tmp, Result) -> a category that overrides, or None
    hook: str = ""
    stdout: str = "pipe"  # "pipe" | "fsize" | "devfull" | "broken"
    env: dict | None = None
    fifo: bool = False  # read tmp/target as a named pipe while the command runs


# ---------------------------------------------------------------------------------- hostile inputs

def s175_rows() -> tuple[list[str], list[list[str]]]:
    comments, rows = [], []
    for line in S175.read_text(encoding="utf-8").splitlines():
        (comments if line.startswith("#") else rows).append(line)
    return comments, [r.split(",") for r in rows]


def write_csv(path: Path, rows, comments=(), delimiter=",") -> Path:
    with open(path, "w", encoding="utf-8", newline="") as fh:
        for c in comments:
            fh.write(c + "\n")
        w = csv.writer(fh, delimiter=delimiter, lineterminator="\n")
        for r in rows:
            w.writerow(r)
    return path


def _num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return s


def write_xlsx(path: Path, rows, comments=(), formulas=False) -> Path:
    import openpyxl

    wb = openpyxl.Workbook()
    ws = wb.active
    for c in comments:
        ws.append([c])
    for i, r in enumerate(rows):
        cells = [_num(v) for v in r]
        if formulas and i > 0:  # y as a formula of a neighbouring cell: no cached value is stored
            cells[2] = f"={cells[2]}*1"
        ws.append(cells)
    wb.save(path)
    return path


def s175_xlsx(path: Path, **kw) -> Path:
    comments, rows = s175_rows()
    return write_xlsx(path, rows, comments, **kw)


def rewrite_zip_member(path: Path, member: str, edit) -> None:
    """Replace one member of a zip (XLSX) by ``edit(old_bytes)``."""
    src = path.read_bytes()
    out = io.BytesIO()
    with zipfile.ZipFile(io.BytesIO(src)) as zin, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as zout:
        names = zin.namelist()
        for name in names:
            data = zin.read(name)
            if name == member:
                data = edit(data)
            zout.writestr(name, data, compress_type=zipfile.ZIP_DEFLATED, compresslevel=9)
        if member not in names:
            zout.writestr(member, edit(b""), compress_type=zipfile.ZIP_DEFLATED, compresslevel=9)
    path.write_bytes(out.getvalue())


def s175_half_rows() -> int:
    """The sheet row of the last point of the station that ends nearest half the S-175 table."""
    comments, rows = s175_rows()
    first = len(comments) + 2  # sheet row of the first data row
    ends = [first - 1 + i for i in range(1, len(rows) - 1) if rows[i][0] != rows[i + 1][0]]
    return min(ends, key=lambda r: abs(r - (first + len(rows) / 2)))


def stale_dimension(path: Path, ref: str) -> Path:
    rewrite_zip_member(path, "xl/worksheets/sheet1.xml",
                       lambda b: re.sub(rb'<dimension ref="[^"]*"', f'<dimension ref="{ref}"'.encode(), b))
    return path


def shared_strings_bomb(path: Path, n_strings=200, size=1 << 20) -> Path:
    write_xlsx(path, [["station", "x", "y", "z"], ["a", 0, 0, 0]])
    blob = b"A" * size
    sst = (b'<?xml version="1.0" encoding="UTF-8"?><sst xmlns="http://schemas.openxmlformats.org/'
           b'spreadsheetml/2006/main" count="%d" uniqueCount="%d">' % (n_strings, n_strings)
           + b"".join(b"<si><t>" + blob + b"</t></si>" for _ in range(n_strings)) + b"</sst>")
    rewrite_zip_member(path, "xl/sharedStrings.xml", lambda _b: sst)
    # register the part, as Excel does, so that a reader loads it
    rewrite_zip_member(path, "[Content_Types].xml", lambda b: b.replace(
        b"</Types>", b'<Override PartName="/xl/sharedStrings.xml" ContentType="application/vnd.openxmlformats-'
                     b'officedocument.spreadsheetml.sharedStrings+xml"/></Types>'))
    rewrite_zip_member(path, "xl/_rels/workbook.xml.rels", lambda b: b.replace(
        b"</Relationships>", b'<Relationship Id="rIdSST" Type="http://schemas.openxmlformats.org/officeDocument/'
                             b'2006/relationships/sharedStrings" Target="sharedStrings.xml"/></Relationships>'))
    return path


def many_cells_xlsx(path: Path, n_rows=120_000, n_cols=10) -> Path:
    write_xlsx(path, [["x", 1, 2, 3]])
    row = b"".join(b"<c><v>1</v></c>" for _ in range(n_cols))
    sheet = (b'<?xml version="1.0" encoding="UTF-8"?><worksheet xmlns="http://schemas.openxmlformats.org/'
             b'spreadsheetml/2006/main"><dimension ref="A1:J1"/><sheetData>'
             + b"".join(b'<row r="%d">' % (i + 1) + row + b"</row>" for i in range(n_rows))
             + b"</sheetData></worksheet>")
    rewrite_zip_member(path, "xl/worksheets/sheet1.xml", lambda _b: sheet)
    return path


def s175_copy(tmp: Path, name="s175.csv") -> Path:
    p = tmp / name
    shutil.copyfile(S175, p)
    return p


def project_doc() -> dict:
    """A valid project document (the layout of engine/hull/project.py, schema 1): a 10 m box."""
    return {
        "format": "seasheet-project", "schema_version": 1, "name": "audit", "notes": "",
        "hull": {"name": "box", "shape": {"kind": "box", "L": 10.0, "B": 2.0, "d": 0.5},
                 "rho": 1025.0, "mass": {"KG": 0.5, "LCG": 0.0, "kxx": 0.7, "kyy": 2.5, "kzz": 2.5},
                 "n_sections": 20, "section_spacing": "uniform"},
        "conditions": {"froude": [0.1], "headings_deg": [180.0], "wavelength_ratios": [0.5, 1.0, 1.5]},
        "options": {}}


def write_project(tmp: Path, doc=None, text=None, name="p.json") -> Path:
    p = tmp / name
    p.write_text(text if text is not None else json.dumps(doc if doc is not None else project_doc()),
                 encoding="utf-8")
    return p


def nested_project(tmp: Path, depth=100_000) -> Path:
    text = json.dumps(project_doc())[:-1] + ', "deep": ' + "[" * depth + "]" * depth + "}"
    return write_project(tmp, text=text)


def long_number_project(tmp: Path, digits=5000, frac=False) -> Path:
    doc = project_doc()
    doc["hull"]["shape"]["L"] = 12345.0
    number = "1" * digits + (".5" if frac else "")
    return write_project(tmp, text=json.dumps(doc).replace("12345.0", number))


def big_project(tmp: Path, mb=40) -> Path:
    return write_project(tmp, text=json.dumps(project_doc())[:-1] + " " * (mb << 20) + "}")


def grid(tmp: Path, rows, name="g.csv", comments=("# Lpp=10 m, T=1 m",)) -> Path:
    return write_csv(tmp / name, rows, comments)


def wigley_grid_rows(n=9, zero=False):
    zs = [0.0, 0.5, 1.0, 1.5]
    rows = [["x"] + zs]
    for k in range(n):
        x = -5.0 + 10.0 * k / (n - 1)
        rows.append([x] + [0.0 if zero else round((1 - (x / 5) ** 2) * (0.5 + z / 3), 4) for z in zs])
    return rows


def many_points(tmp: Path, n=50_000) -> Path:
    import math

    rows = [["station", "x", "y", "z"]]
    for st, x in (("1", -5.0), ("2", 5.0)):
        for k in range(n):
            t = k / (n - 1)
            rows.append([st, x, round(math.sin(0.5 * math.pi * t), 9), round(2.0 * t, 9)])
    return write_csv(tmp / "dense.csv", rows, ("# Lpp=10 m, T=1 m",))


# ---------------------------------------------------------------------------------- checks

def no_tmp_left(tmp: Path) -> bool:
    return not [p for p in tmp.rglob("*") if p.name.endswith(".tmp")]


def xlsx_formulas(path: Path) -> list[str]:
    import openpyxl

    wb = openpyxl.load_workbook(path)
    return [f"{ws.title}!{c.coordinate}" for ws in wb.worksheets for row in ws.iter_rows() for c in row
            if c.data_type == "f"]


def check_volume(expected_m3, rel=0.02):
    def check(tmp, res):
        m = re.search(r"volume\s+([0-9.e+]+)", res.out.decode(errors="replace"))
        if res.rc == 0 and m and abs(float(m.group(1)) / expected_m3 - 1) > rel:
            res.extra["why"] = f"volume {float(m.group(1)):.6g} m³, expected {expected_m3:.6g} m³"
            return "data loss"
        return None
    return check


def check_special(kind):
    def check(tmp, res):
        p = tmp / "target"
        mode = os.lstat(p).st_mode
        ok = {"chr": stat.S_ISCHR, "fifo": stat.S_ISFIFO, "link": stat.S_ISLNK}[kind](mode)
        if not ok:
            res.extra["why"] = f"the {kind} was replaced by a regular file"
            return "data loss"
        if kind == "link" and res.rc == 0 and not (tmp / "real.json").read_text().startswith("{\n \"schema\""):
            res.extra["why"] = "the symlink's target was not written"
            return "data loss"
        if kind == "fifo" and res.rc == 0 and not res.extra.get("fifo", b"").startswith(b"{"):
            res.extra["why"] = "nothing arrived through the pipe"
            return "data loss"
        return None
    return check


def check_cleanup(tmp, res):
    if not no_tmp_left(tmp):
        res.extra["why"] = "a temporary file was left behind"
        return "data loss"
    if (tmp / "out.json").read_text() != "old\n":
        res.extra["why"] = "the previous output was changed"
        return "data loss"
    return None


def check_stdout_cut(tmp, res):
    if res.rc == 0:
        res.extra["why"] = "stdout was cut off but the exit code was 0"
        return "data loss"
    return None


def check_no_formula(path_name):
    def check(tmp, res):
        p = tmp / path_name
        if res.rc == 0 and p.exists():
            live = xlsx_formulas(p)
            if live:
                res.extra["why"] = f"user text written as a live formula at {live[0]}"
                return "silent"
        return None
    return check


# ---------------------------------------------------------------------------------- the attempts

F = ["--method", "formulas"]
SMALL = ["--method", "strip", "--sections", "10", "--panels", "8", "--wavelengths", "1.0"]
GUI_LOAD = ("import sys\nfrom seasheet.gui import files\ntry:\n    files.load_project({path!r})\n"
            "except files.ProjectError as exc:\n    print('GUI: ProjectError:', exc, file=sys.stderr)\n    sys.exit(2)\n")


def run_ex(*extra):
    return lambda tmp: ["run", "--example", "box", *F, *extra]


def attempts() -> list[Attempt]:
    A = Attempt
    out = []
    # ---- command-line values
    cli = [
        ("--froude nan", ["--froude", "nan"], ("froude",)),
        ("--froude -1", ["--froude", "-1"], ("froude",)),
        ("--froude inf", ["--froude", "inf"], ("froude",)),
        ("--headings nan", ["--headings", "nan"], ("heading",)),
        ("--wavelengths 0", ["--wavelengths", "0"], ("wavelength",)),
        ("--wavelengths -1", ["--wavelengths", "-1"], ("wavelength",)),
        ("--wl-range reversed", ["--wl-range", "1", "0.5", "10"], ("--wl-range",)),
        ("--wl-range N 0", ["--wl-range", "0.5", "1", "0"], ("--wl-range",)),
        ("--wl-range N 1e6", ["--wl-range", "0.5", "1", "1e6"], ("--wl-range",)),
        ("--wl-range N 2.5", ["--wl-range", "0.5", "1", "2.5"], ("--wl-range",)),
        ("--sections 0", ["--sections", "0"], ("sections",)),
        ("--sections -4", ["--sections", "-4"], ("sections",)),
        ("--panels 0 (strip)", ["--panels", "0", *SMALL[:4], "--wavelengths", "1"], ("panels",)),
        ("--panels text", ["--panels", "many"], ("--panels",)),
        ("--roll-damping -1", ["--roll-damping", "-1", *SMALL], ("roll",)),
        ("--KG nan", ["--KG", "nan"], ("KG",)),
        ("--rho 0", ["--rho", "0"], ("rho",)),
        ("--rho -1000", ["--rho", "-1000"], ("rho",)),
        ("--method unknown", ["--method", "bem"], ("--method",)),
        ("--json and --csv both stdout", ["--json", "-", "--csv", "-"], ("stdout",)),
        ("--wavelengths 2001 values (D13)", ["--wavelengths"] + [str(0.3 + i * 1e-3) for i in range(2001)],
         ("--wavelengths", "2000")),
        ("--headings 2001 values (D13)", ["--headings"] + [str(i % 360) for i in range(2001)], ("--headings", "2000")),
        ("--sections 41 (D14: why even)", ["--sections", "41"], ("simpson", "40", "42")),
        ("--title with control characters (D5)", ["--title", "bad\x01title", "--xlsx", "r.xlsx"], ("--title",)),
    ]
    for name, extra, mention in cli:
        out.append(A("cli", name, run_ex(*extra), mention=mention))
    out += [
        A("cli", "--example '' (D8)", lambda tmp: ["run", "--example", "", *F], mention=("--example",)),
        A("cli", "--example unknown", lambda tmp: ["run", "--example", "titanic", *F], mention=("--example",)),
        A("cli", "no hull option", lambda tmp: ["run", *F], mention=("--example",)),
        A("cli", "unknown subcommand (D14)", lambda tmp: ["frobnicate"], mention=("unknown", "frobnicate"),
          env={"DISPLAY": "", "WAYLAND_DISPLAY": "", "QT_QPA_PLATFORM": ""}),
        A("cli", "hydrostatics --example '' (D8)", lambda tmp: ["hydrostatics", "--example", ""], mention=("example",)),
        A("cli", "KG -100 m on a 2 m model (D14)",
          lambda tmp: ["run", "--example", "modified-wigley", *F, "--KG", "-100", "--csv", "o.csv"],
          expect="note", mention=("KG",)),
        A("cli", "tiny --length (D14)",
          lambda tmp: ["run", "--hull", str(s175_copy(tmp)), "--x-positive", "aft", "--draft", "9.5", "--length",
                       "0.01", *F], mention=("--length",)),
    ]
    # D12: options that do not apply to --example / --project
    for opt, val in (("--draft", "1"), ("--length", "50"), ("--x-positive", "aft"), ("--x-origin", "ap")):
        out.append(A("cli", f"{opt} with --example (D12)", run_ex(opt, val), mention=(opt,)))
        out.append(A("cli", f"{opt} with --project (D12)",
                     lambda tmp, o=opt, v=val: ["run", "--project", str(write_project(tmp)), *F, o, v], mention=(opt,)))
    out.append(A("cli", "--draft with --hull project.json (D12)",
                 lambda tmp: ["run", "--hull", str(write_project(tmp)), *F, "--draft", "0.3"], mention=("--draft",)))
    # valid extremes
    ok = [
        ("Fn 0", ["--froude", "0"]),
        ("headings 0..360", ["--headings", "0", "90", "180", "270", "360"]),
        ("λ/L 0.05 and 20", ["--wavelengths", "0.05", "20"]),
        ("2000 wavelengths", ["--wl-range", "0.3", "3", "2000"]),
        ("one wavelength", ["--wavelengths", "1"]),
        ("title of 2000 characters", ["--title", "T" * 2000, "--xlsx", "r.xlsx"]),
        ("unicode title", ["--title", "Σχέδιο 船 🚢", "--xlsx", "r.xlsx"]),
        ("title '+1' (a string)", ["--title", "+1", "--xlsx", "r.xlsx"]),
    ]
    for name, extra in ok:
        out.append(A("cli", name, lambda tmp, e=extra: ["run", "--example", "box", *F, *e, "--csv", "o.csv"],
                     expect="ok"))
    out.append(A("cli", "small strip run", lambda tmp: ["run", "--example", "box", *SMALL, "--json", "o.json"],
                 expect="ok"))
    out.append(A("cli", "title '=1+1' (D9)", run_ex("--title", "=HYPERLINK(\"http://x\",\"y\")", "--xlsx", "r.xlsx"),
                 expect="ok", check=check_no_formula("r.xlsx")))
    for prefix in ("=", "@"):
        out.append(A("cli", f"hull name from a file '{prefix}…' (D9)",
                     lambda tmp, p=prefix: ["run", "--hull", str(s175_copy(tmp, f"{p}SUM(1,2).csv")), "--x-positive",
                                            "aft", *F, "--xlsx", "r.xlsx"],
                     expect="ok", check=check_no_formula("r.xlsx")))
    out.append(A("cli", "hull name with a control character (D5)",
                 lambda tmp: ["run", "--hull", str(s175_copy(tmp, "bell\x07.csv")), "--x-positive", "aft", *F,
                              "--xlsx", "r.xlsx"], expect="ok"))

    # ---- offsets files
    def hull(path_fn, *extra):
        return lambda tmp: ["hydrostatics", "--hull", str(path_fn(tmp)), *extra]

    offs = [
        ("empty file", lambda t: grid(t, [], comments=()), ("file",)),
        ("header only", lambda t: grid(t, [["x", 0, 1]]), ("station",)),
        ("NaN half-breadth", lambda t: grid(t, [["x", 0, 1], [-5, 0.1, "nan"], [5, 0.1, 1]]), ("z=1",)),
        ("negative half-breadth", lambda t: grid(t, [["x", 0, 1], [-5, 0.1, -1], [5, 0.1, 1]]), ("y",)),
        ("one station", lambda t: grid(t, [["x", 0, 1, 2], [0, 0.5, 1, 1]]), ("station",)),
        ("repeated station", lambda t: grid(t, [["x", 0, 1, 2], [0, 0.5, 1, 1], [0, 0.5, 1, 1]]), ("repeated",)),
        ("draft above the data", lambda t: grid(t, [["x", 0, 0.5], [-5, 0.5, 1], [5, 0.5, 1]]), ("draft",)),
        ("draft below every keel",
         lambda t: grid(t, [["x", 2, 3], [-5, 0, 1], [5, 0, 1]]), ("draft",)),
        ("text in x", lambda t: grid(t, [["x", 0, 1], ["bow", 0.1, 1], [5, 0.1, 1]]), ("x",)),
        ("binary garbage .csv", lambda t: (t / "g.csv").write_bytes(bytes(range(256)) * 10) and t / "g.csv",
         ("file",)),
        ("UTF-16 CSV", lambda t: (t / "g.csv").write_text("x,0,1\n-5,1,1\n5,1,1\n", encoding="utf-16") and t / "g.csv",
         ("file",)),
        ("unknown suffix", lambda t: (t / "g.txt").write_text("x,0,1\n") and t / "g.txt", ("file",)),
        ("not a zip .xlsx", lambda t: (t / "g.xlsx").write_bytes(b"PK\x03\x04junk") and t / "g.xlsx", ("file",)),
        ("ragged CSV rows", lambda t: grid(t, [["x", 0, 1, 2], [-5, 0.5, 1, 1, 1, 1], [5, 0.5, 1, 1]]), ("cells",)),
        ("points: open section",
         lambda t: write_csv(t / "p.csv", [["station", "x", "y", "z"], [1, -5, 0.5, 0], [1, -5, 1, 2], [2, 5, 0, 0],
                                            [2, 5, 1, 2]], ("# T=1 m",)), ("keel",)),
        ("points: self-crossing",
         lambda t: write_csv(t / "p.csv", [["station", "x", "y", "z"]] + [
             [s, x, y, z] for s, x in ((1, -5), (2, 5)) for y, z in ((0, 0), (1, 0.5), (1, 0.2), (0.5, 1), (2, 1.5))],
             ("# T=1.2 m",)), ("cross",)),
        ("semicolon CSV (D14)", lambda t: write_csv(t / "g.csv", wigley_grid_rows(), ("# Lpp=10 m, T=1 m",),
                                                     delimiter=";"), ("delimiter",)),
        ("XLSX with formulas (D14)", lambda t: s175_xlsx(t / "f.xlsx", formulas=True), ("formula",)),
        ("every section of zero area (D7)", lambda t: grid(t, wigley_grid_rows(zero=True)), ("g.csv",)),
        ("2 × 50,000 points per section (D4)", many_points, ("points",)),
        ("shared-strings bomb XLSX (D11)", lambda t: shared_strings_bomb(t / "bomb.xlsx"), ("decompressed",)),
        ("1.2 million cells XLSX (D11)", lambda t: many_cells_xlsx(t / "cells.xlsx"), ("cells",)),
    ]
    for name, fn, mention in offs:
        extra = ("--x-positive", "aft") if "xlsx" in name.lower() or "XLSX" in name else ()
        out.append(A("offsets", name, hull(fn, *extra), mention=mention))
    out += [
        A("offsets", "S-175 CSV", hull(s175_copy, "--x-positive", "aft"), expect="ok", check=check_volume(24047.5)),
        A("offsets", "S-175 XLSX", hull(lambda t: s175_xlsx(t / "s.xlsx"), "--x-positive", "aft"), expect="ok",
          check=check_volume(24047.5)),
        A("offsets", "S-175 CSV with BOM and CRLF",
          hull(lambda t: (t / "b.csv").write_bytes(b"\xef\xbb\xbf" + S175.read_bytes().replace(b"\n", b"\r\n"))
               and t / "b.csv", "--x-positive", "aft"), expect="ok", check=check_volume(24047.5)),
        A("offsets", "S-175 XLSX with a stale size header (D2)",
          hull(lambda t: stale_dimension(s175_xlsx(t / "s.xlsx"), f"A1:D{s175_half_rows()}"), "--x-positive", "aft"), expect="ok",
          check=check_volume(24047.5)),
        A("offsets", "S-175 XLSX with a stale size header hiding a column (D2)",
          hull(lambda t: stale_dimension(s175_xlsx(t / "s.xlsx"), "A1:C318"), "--x-positive", "aft"), expect="ok",
          check=check_volume(24047.5)),
        A("offsets", "S-175 with half its stations (D2)",
          hull(lambda t: write_csv(t / "h.csv", [r for r in s175_rows()[1] if r[0] == "station" or float(r[1]) > 0],
                                   s175_rows()[0]), "--x-positive", "aft"), mention=("L", "span")),
        A("offsets", "Wigley grid, 9 stations", hull(lambda t: grid(t, wigley_grid_rows())), expect="ok"),
    ]

    # ---- project files
    def proj(path_fn):
        return lambda tmp: ["run", "--project", str(path_fn(tmp)), *F]

    def doc_with(edit):
        def make(tmp):
            d = project_doc()
            edit(d)
            return write_project(tmp, d)
        return make

    projs = [
        ("truncated", lambda t: write_project(t, text=json.dumps(project_doc())[:100]), ("file",)),
        ("not JSON", lambda t: write_project(t, text="hello"), ("file",)),
        ("JSON array", lambda t: write_project(t, text="[1, 2]"), ("file",)),
        ("wrong format", doc_with(lambda d: d.update(format="other")), ("format",)),
        ("future schema", doc_with(lambda d: d.update(schema_version=99)), ("schema_version",)),
        ("negative length", doc_with(lambda d: d["hull"]["shape"].update(L=-1)), ("L",)),
        ("NaN length", lambda t: write_project(t, text=json.dumps(project_doc()).replace('"L": 10.0', '"L": NaN')),
         ("L",)),
        ("unknown option", doc_with(lambda d: d["options"].update(warp=9)), ("options.warp",)),
        ("froude as text", doc_with(lambda d: d["conditions"].update(froude="fast")), ("froude",)),
        ("mass missing", doc_with(lambda d: d["hull"].pop("mass")), ("mass",)),
        ("nested 100,000 deep (D6)", nested_project, ("nested",)),
        ("5,000-digit integer (D6)", long_number_project, ("digits",)),
        ("5,000-digit decimal (D6)", lambda t: long_number_project(t, frac=True), ("digits",)),
        ("1e400 (D6)", lambda t: write_project(t, text=json.dumps(project_doc()).replace('"L": 10.0', '"L": 1e400')),
         ("hull.shape.L",)),
        ("40 MB project (D13)", big_project, ("MB",)),
        ("100,000 wavelengths (D13)",
         doc_with(lambda d: d["conditions"].update(wavelength_ratios=[0.3 + 1e-5 * i for i in range(100_000)])),
         ("wavelength_ratios", "2000")),
        ("sections 41 (D14)", doc_with(lambda d: d["hull"].update(n_sections=41)), ("simpson",)),
    ]
    for name, fn, mention in projs:
        out.append(A("project", name, proj(fn), mention=mention))
    for name, fn, word in (("nested 100,000 deep in the GUI loader (D6)", nested_project, "nested"),
                           ("5,000-digit integer in the GUI loader (D6)", long_number_project, "digits"),
                           ("40 MB project in the GUI loader (D13)", big_project, "MB")):
        out.append(A("project", name, lambda tmp, f=fn: [GUI_LOAD.format(path=str(f(tmp)))], hook="python",
                     mention=("ProjectError", word)))
    out.append(A("project", "valid box project", proj(write_project), expect="ok"))
    out.append(A("project", "valid project in the GUI loader",
                 lambda tmp: [GUI_LOAD.format(path=str(write_project(tmp)))], hook="python", expect="ok"))

    # ---- outputs
    def special(kind):
        def setup(tmp):
            p = tmp / "target"
            if kind == "chr":
                os.mknod(p, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a copy of /dev/null
            elif kind == "fifo":
                os.mkfifo(p)
            else:
                (tmp / "real.json").write_text("old\n")
                os.symlink("real.json", p)
            return ["run", "--example", "box", *F, "--xlsx" if kind == "chr" else "--json", str(p)]
        return setup

    can_mknod = hasattr(os, "getuid") and os.getuid() == 0
    if can_mknod:
        out.append(A("output", "--xlsx a character device (D1)", special("chr"), expect="ok", check=check_special("chr")))
    out += [
        A("output", "--json a named pipe (D1)", special("fifo"), expect="ok", check=check_special("fifo"), fifo=True),
        A("output", "--json a symlink (D1)", special("link"), expect="ok", check=check_special("link")),
        A("output", "--csv - on a full disk (D3)", run_ex("--csv", "-"), codes=(3,), mention=("stdout",),
          stdout="fsize", check=check_stdout_cut),
        A("output", "--json - to /dev/full", run_ex("--json", "-"), codes=(3,), mention=("stdout",), stdout="devfull",
          check=check_stdout_cut),
        A("output", "--csv - into a closed pipe", run_ex("--csv", "-", "--wl-range", "0.3", "3", "400"), codes=(3,),
          mention=("stdout",),
          stdout="broken"),
        A("output", "folder does not exist", run_ex("--xlsx", "nowhere/r.xlsx"), mention=("--xlsx",)),
        A("output", "path is a folder", lambda tmp: ["run", "--example", "box", *F, "--json", str(tmp)],
          mention=("--json",)),
        A("output", "under a file", lambda tmp: (tmp / "f").write_text("x") and
          ["run", "--example", "box", *F, "--csv", str(tmp / "f" / "o.csv")], mention=("--csv",)),
        A("output", "--json and --csv the same file", run_ex("--json", "o", "--csv", "o"), mention=("--csv",)),
        A("output", "empty --xlsx path", run_ex("--xlsx", ""), mention=("--xlsx",)),
    ]
    for sig, code in (("SIGINT", 4), ("SIGTERM", 4), ("SIGHUP", 4)):
        out.append(A("output", f"{sig} while writing (D10)" if sig != "SIGINT" else "Ctrl-C while writing",
                     lambda tmp: (tmp / "out.json").write_text("old\n") and
                     ["run", "--example", "box", *F, "--json", str(tmp / "out.json")],
                     codes=(code,), mention=("cancelled",), hook=f"signal-at-fsync:{sig}", check=check_cleanup))
    return out


# ---------------------------------------------------------------------------------- running

def _limits():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP, MEMORY_CAP))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    for sig in (signal.SIGHUP, signal.SIGINT):  # as in a terminal, even when the audit runs under nohup or &
        signal.signal(sig, signal.SIG_DFL)
    os.setsid()


def _fsize_limits():
    _limits()
    resource.setrlimit(resource.RLIMIT_FSIZE, (20_000, 20_000))


def run_attempt(a: Attempt) -> tuple[Attempt, Result, str]:
    with tempfile.TemporaryDirectory(prefix="seasheet-audit-") as d:
        tmp = Path(d)
        args = a.setup(tmp)
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", PYTHONUNBUFFERED="")
        env.pop("PYTHONUNBUFFERED")
        for k, v in (a.env or {}).items():
            if v == "":
                env.pop(k, None)
            else:
                env[k] = v
        cmd = [sys.executable, "-c", BOOT, str(REPO), json.dumps(args), a.hook]
        extra = {}
        stdout_target = subprocess.PIPE
        pre = _limits
        fh = None
        if a.stdout == "fsize":
            fh = open(tmp / "stdout.txt", "wb")
            stdout_target, pre = fh, _fsize_limits
        elif a.stdout == "devfull":
            fh = open("/dev/full", "wb")
            stdout_target = fh
        reader = None
        if a.fifo:
            reader = _FifoReader(tmp / "target")
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=stdout_target, stderr=subprocess.PIPE,
                                stdin=subprocess.DEVNULL, preexec_fn=pre)
        if a.stdout == "broken":
            proc.stdout.read(100)
            proc.stdout.close()
        try:
            out, err = proc.communicate(timeout=TIMEOUT_S)
            rc = proc.returncode
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, err = proc.communicate()
            rc = -999
        seconds = time.perf_counter() - t0
        if fh is not None:
            fh.close()
        if reader is not None:
            extra["fifo"] = reader.finish()
        res = Result(rc, out or b"", (err or b"").decode(errors="replace"), seconds, extra)
        return a, res, judge(a, res, tmp)


class _FifoReader:
    """Reads a named pipe without blocking (so a writer that never comes cannot hang the audit)."""

    def __init__(self, path: Path):
        self.fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
        self.data = bytearray()
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self._loop, daemon=True)
        self.thread.start()

    def _loop(self):
        while not self.stop.is_set():
            select.select([self.fd], [], [], 0.05)
            with contextlib.suppress(BlockingIOError):
                chunk = os.read(self.fd, 1 << 16)
                if chunk:
                    self.data += chunk
                else:
                    time.sleep(0.02)

    def finish(self) -> bytes:
        self.stop.set()
        self.thread.join()
        with contextlib.suppress(BlockingIOError):
            while chunk := os.read(self.fd, 1 << 16):
                self.data += chunk
        os.close(self.fd)
        return bytes(self.data)


def judge(a: Attempt, res: Result, tmp: Path) -> str:
    err = res.err
    if "Traceback (most recent call last)" in err or res.rc == 1 or res.rc < 0 or "MemoryError" in err:
        res.extra.setdefault("why", {-999: "timed out"}.get(res.rc, err.strip().splitlines()[-1] if err.strip()
                                                               else f"exit {res.rc}"))
        return "traceback"
    if a.check is not None:
        override = a.check(tmp, res)
        if override:
            return override
    words_ok = all(w.lower() in err.lower() for w in a.mention)
    if a.expect == "error":
        if res.rc in a.codes and ("seasheet:" in err or "usage:" in err or "GUI:" in err) and words_ok:
            return "clear error"
        res.extra.setdefault("why", f"exit {res.rc}; " + (f"message lacks {a.mention}" if res.rc else "accepted"))
        return "silent"
    if a.expect == "note":
        if words_ok and res.rc in (0, 2, 5):
            return "handled" if res.rc != 2 else "clear error"
        res.extra.setdefault("why", f"exit {res.rc}; no note naming {a.mention}")
        return "silent"
    if res.rc in (0, 5):
        return "handled"
    if res.rc in (2, 3) and "seasheet:" in err:
        return "clear error"
    res.extra.setdefault("why", f"exit {res.rc}")
    return "silent"


def table(results) -> str:
    groups = []
    for a, _, _ in results:
        if a.group not in groups:
            groups.append(a.group)
    head = f"| {'group':<8} | tried | " + " | ".join(CATEGORIES) + " |"
    lines = [head, "|" + "|".join("-" * len(c) for c in head[1:-1].split("|")) + "|"]

    def row(name, items):
        counts = [sum(1 for _, _, c in items if c == cat) for cat in CATEGORIES]
        return (f"| {name:<8} | {len(items):>5} | "
                + " | ".join(f"{n:>{len(c)}}" for n, c in zip(counts, CATEGORIES)) + " |")

    for g in groups:
        lines.append(row(g, [r for r in results if r[0].group == g]))
    lines.append(row("total", results))
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--jobs", type=int, default=2, help="attempts run at once (default 2)")
    ap.add_argument("--only", default="", help="run only attempts whose name contains this text")
    ap.add_argument("--verbose", action="store_true", help="print every attempt, not only the failures")
    ap.add_argument("--stderr", action="store_true", help="print the message (stderr) of each attempt printed")
    args = ap.parse_args(argv)
    todo = [a for a in attempts() if args.only.lower() in f"{a.group} {a.name}".lower()]
    t0 = time.perf_counter()
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        results = list(pool.map(run_attempt, todo))
    bad = [r for r in results if r[2] in ("traceback", "silent", "data loss")]
    for a, res, cat in results:
        if args.verbose or cat in ("traceback", "silent", "data loss"):
            why = res.extra.get("why", "")
            print(f"{cat:<11} {a.group:<8} {a.name}  (exit {res.rc}, {res.seconds:.1f} s){': ' + why if why else ''}")
            if args.stderr:
                print("    " + "\n    ".join(res.err.strip().splitlines()[-8:]))
    print()
    print(table(results))
    print(f"\n{len(results)} attempts in {time.perf_counter() - t0:.0f} s; target: 0 traceback, 0 silent, 0 data loss")
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
