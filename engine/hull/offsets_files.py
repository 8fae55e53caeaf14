"""Offset tables read from CSV and XLSX files, and their cells parsed in the two layouts of offsets.py (points
per section, or stations × waterlines) into sections of (y, z) points above the base, with the ``Lpp=``,
``B=``, ``T=`` metadata of the comment lines; every bad cell named (row, column) in one InputError."""

from __future__ import annotations

import csv
import math
import re
from pathlib import Path

import numpy as np

from .. import limits
from ..errors import InputError, Problems

_META = {"L": re.compile(r"\bL(?:pp|bp)?\s*=\s*([0-9]+(?:\.[0-9]*)?)", re.I),
         "B": re.compile(r"\bB\s*=\s*([0-9]+(?:\.[0-9]*)?)"),
         "T": re.compile(r"\b(?:T|draft|draught)\s*=\s*([0-9]+(?:\.[0-9]*)?)", re.I)}


def read_rows(path: Path) -> tuple[list[list], list[str]]:
    """Cells of a CSV or XLSX table (first sheet) and its comment lines (starting with ``#``).

    Every row is read whatever an XLSX's stored size header says; the file size, an XLSX's
    decompressed size and the number of cells are limited (``engine/limits.py``).
    """
    suffix = path.suffix.lower()
    if suffix == ".csv":
        return _read_csv(path)
    if suffix in (".xlsx", ".xlsm"):
        return _read_xlsx(path)
    raise InputError.single("file", str(path), "a .json project, a .csv or an .xlsx offsets table")


def _too_many_cells(path, n):
    return InputError.single("file", str(path), f"a table of at most {limits.MAX_TABLE_CELLS:,} cells "
                                                f"(engine/limits.py); this one has more than {n:,}")


def _read_csv(path: Path):
    rows, comments = [], []
    limits.check_file_size(path, limits.MAX_TABLE_BYTES, "a CSV offsets table")
    try:
        text = path.read_text(encoding="utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError.single("file", str(path), f"a UTF-8 text table ({exc.reason})") from None
    cells = 0
    for line in text.splitlines():
        if line.lstrip().startswith("#"):
            comments.append(line.lstrip()[1:].strip())
        elif line.strip():
            try:
                row = next(csv.reader([line]))
            except csv.Error as exc:
                raise InputError.single("file", str(path), f"a CSV table ({exc})") from None
            if not rows:
                _delimiter_hint(path, row)
            cells += len(row)
            if cells > limits.MAX_TABLE_CELLS:
                raise _too_many_cells(path, limits.MAX_TABLE_CELLS)
            rows.append(row)
    return rows, comments


def _delimiter_hint(path, header) -> None:
    """A header of one cell holding ';' or a tab: the table uses another delimiter than the comma."""
    if len(header) != 1:
        return
    for sep, name in ((";", "semicolons"), ("\t", "tabs")):
        if header[0].count(sep) >= 2:
            raise InputError.single("file", str(path), f"a comma-separated table: the header row is split by "
                                    f"{name} ({sep!r}), not commas; save the table as CSV with the comma as "
                                    "delimiter and the point as decimal mark (Excel in a decimal-comma locale "
                                    "writes ';')")


def _read_xlsx(path: Path):
    import zipfile

    import openpyxl

    try:  # the decompressed size, before openpyxl inflates anything (a small file can unpack to GBs)
        with zipfile.ZipFile(path) as zf:
            unpacked = sum(i.file_size for i in zf.infolist())
    except (zipfile.BadZipFile, OSError, ValueError) as exc:
        raise InputError.single("file", str(path), f"a readable XLSX workbook ({type(exc).__name__})") from None
    if unpacked > limits.MAX_XLSX_UNPACKED_BYTES:
        raise InputError.single("file", str(path), f"an XLSX workbook of at most {limits.mib(limits.MAX_XLSX_UNPACKED_BYTES)} "
                                f"decompressed (engine/limits.py); this one unpacks to {limits.mib(unpacked)}")
    rows, comments, formulas = [], [], []
    # openpyxl raises many kinds of exception on a damaged workbook (zip, XML, key errors): any of
    # them means "not a readable workbook"
    try:
        wb = openpyxl.load_workbook(path, read_only=True, data_only=True)
        wf = openpyxl.load_workbook(path, read_only=True, data_only=False)  # to tell a formula from a blank
    except Exception as exc:  # noqa: BLE001
        raise InputError.single("file", str(path), f"a readable XLSX workbook ({type(exc).__name__})") from None
    try:
        ws, fs = wb.worksheets[0], wf.worksheets[0]
        ws.reset_dimensions()  # a stale <dimension> would end the rows (or columns) early
        fs.reset_dimensions()
        cells = 0
        for r, (vals, forms) in enumerate(zip(ws.iter_rows(values_only=True), fs.iter_rows(values_only=True)), 1):
            cells += len(vals)
            if cells > limits.MAX_TABLE_CELLS:
                raise _too_many_cells(path, limits.MAX_TABLE_CELLS)
            for c, (v, f) in enumerate(zip(vals, forms), 1):
                if v is None and isinstance(f, str) and f.startswith("="):
                    formulas.append(f"{openpyxl.utils.get_column_letter(c)}{r}")
            cells_ = ["" if v is None else v for v in vals]
            while cells_ and cells_[-1] == "":
                cells_.pop()
            if not cells_:
                continue
            if isinstance(cells_[0], str) and cells_[0].lstrip().startswith("#"):
                comments.append(" ".join(str(c) for c in cells_).lstrip()[1:].strip())
            else:
                rows.append(cells_)
    except InputError:
        raise
    except Exception as exc:  # noqa: BLE001
        raise InputError.single("file", str(path), f"a readable XLSX worksheet ({type(exc).__name__})") from None
    finally:
        wb.close()
        wf.close()
    if formulas:
        raise InputError.single("file", str(path), f"values, not formulas without a saved result: {len(formulas)} "
                                f"cell(s) hold formulas that were never calculated (first {formulas[0]}); open "
                                "the workbook in Excel or LibreOffice and save it so the results are stored, or "
                                "copy the cells and paste them as values (Paste Special > Values)")
    return rows, comments


def _num(v) -> float:
    if isinstance(v, bool):
        return math.nan
    if isinstance(v, (int, float)):
        return float(v)
    try:
        return float(str(v).strip())
    except ValueError:
        return math.nan


def _column(header, *names):
    for i, h in enumerate(header):
        h = str(h).strip().lower()
        for n in names:
            if h == n or h.startswith(n + "_") or h.startswith(n + " ") or h.startswith(n + "("):
                return i
    return None


def parse_table(rows, p: Problems):
    """Sections (label, x_file, y, z) and the layout name from table rows; problems go to ``p``."""
    if not rows:
        p.add("file", "empty", "a table with a header row and data rows")
        return "empty", []
    header = rows[0]
    ix, iy, iz = _column(header, "x"), _column(header, "y"), _column(header, "z")
    ist = _column(header, "station", "st")
    if ix is not None and iy is not None and iz is not None:
        return "points", _parse_points(rows[1:], ix, iy, iz, ist, p)
    return "grid", _parse_grid(rows, p)


def _parse_points(rows, ix, iy, iz, ist, p):
    blocks: list[list] = []  # [label, x, [y], [z]]
    seen = set()
    for r, row in enumerate(rows, start=2):
        need = max(ix, iy, iz, ist if ist is not None else 0)
        if len(row) <= need:
            p.add(f"row {r}", list(row), f"{need + 1} columns (station, x, y, z)")
            continue
        x, y, z = _num(row[ix]), _num(row[iy]), _num(row[iz])
        label = str(row[ist]).strip() if ist is not None else None
        if not math.isfinite(x):
            p.add(f"row {r}: x", row[ix], "a finite station position in m")
            continue
        if label is None:
            label = f"x={x:g}"
        if not blocks or blocks[-1][0] != label:
            if label in seen:
                p.add(f"station {label}", f"row {r}", "each station's points in one block (a station is repeated)")
                continue
            seen.add(label)
            blocks.append([label, x, [], []])
        elif x != blocks[-1][1]:
            p.add(f"station {label}: x", x, f"one x per station (it started at {blocks[-1][1]})")
            continue
        blocks[-1][2].append(y)
        blocks[-1][3].append(z)
    return [(lab, x, np.array(ys), np.array(zs)) for lab, x, ys, zs in blocks]


def _parse_grid(rows, p):
    header = rows[0]
    zs = np.array([_num(v) for v in header[1:]])
    if zs.size < 2 or not np.all(np.isfinite(zs)):
        bad = [v for v in header[1:] if not math.isfinite(_num(v))]
        p.add("header", bad if bad else list(header), "waterline heights z (m above base) after the first cell, at least 2; "
              "or columns named x, y, z for a points table")
        return []
    order = np.argsort(zs)
    if np.any(np.diff(zs[order]) == 0):
        p.add("header", zs.tolist(), "distinct waterline heights")
        return []
    zs = zs[order]
    out = []
    for r, row in enumerate(rows[1:], start=2):
        x = _num(row[0]) if row else math.nan
        if not math.isfinite(x):
            p.add(f"row {r}: x", row[0] if row else None, "a finite station position in m")
            continue
        cells = list(row[1:]) + [""] * (len(zs) - len(row) + 1)
        if len(cells) > len(zs):
            p.add(f"row {r}", len(row), f"at most {len(zs) + 1} cells (x and one half-breadth per waterline)")
            continue
        cells = [cells[k] for k in order]
        vals = np.array([math.nan if (c == "" or c is None) else _num(c) for c in cells])
        blank = np.array([c == "" or c is None for c in cells])
        # trailing blanks (in height order) mean "no data above"; blanks below data are errors
        last = len(vals) - 1
        while last >= 0 and blank[last]:
            last -= 1
        if last < 1:
            p.add(f"row {r}", list(row), "half-breadths at two or more waterlines")
            continue
        y, z = vals[: last + 1], zs[: last + 1]
        if not np.all(np.isfinite(y)):
            k = int(np.argmax(~np.isfinite(y)))
            p.add(f"row {r}: z={z[k]:g}", cells[k], "a half-breadth in m (blank only above the data)")
            continue
        # rising keel: drop leading zero half-breadths but the last; flat bottom: close to y = 0
        nz = np.nonzero(y > 0)[0]
        if nz.size == 0:
            out.append((f"x={x:g}", x, y, z))  # a zero-breadth (stem) station
            continue
        k0 = int(nz[0])
        if k0 > 0:
            y, z = y[k0 - 1:], z[k0 - 1:]
        else:
            y, z = np.append(0.0, y), np.append(z[0], z)
        out.append((f"x={x:g}", x, y, z))
    return out


def comment_metadata(comments) -> dict:
    """``L``, ``B``, ``T`` (m) from the ``Lpp=…``, ``B=…``, ``T=…`` of the comment lines, the first of each."""
    meta = {}
    for line in comments:
        for k, rx in _META.items():
            m = rx.search(line)
            if m and k not in meta:
                meta[k] = float(m.group(1))
    return meta
