"""Scatter diagrams: occurrences of (Hs, period) cells, read from CSV or XLSX (SEAWAY.md §4.3, §5).

Layout (the one of ``resources/iacs_rec34_north_atlantic_Hs_Tz.csv``): lines starting with '#' are
comments (kept as the source text); the first other row is the header, its first cell naming the axes
(``Hs_m\\Tz_s``: the period kind 'Tz', 'Tp' or 'T1' is read from it, 'Tz' when it names none) and the
rest the period bin centres (s); each following row is an Hs bin centre (m) and its counts (any unit of
occurrence: per 100 000, per 1000, hours). A last column or row named ``row_sum``/``col_sum``/``sum``/
``total`` is skipped. Empty count cells are 0. Every defect raises engine.InputError naming the cell
as a spreadsheet does (``C7``: column C, row 7 of the file, comment lines counted) and what is allowed.
"""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError, Problems

_SUMS = ("row_sum", "col_sum", "sum", "total", "sums", "totals")
EXAMPLE = "iacs_rec34_north_atlantic_Hs_Tz.csv"
EXAMPLE_LABEL = ("IACS Rec. 34 North Atlantic (Hs, Tz), transcribed, not yet verified against the IACS original")


def cell_name(row, col) -> str:
    """Spreadsheet name of 1-based (row, col): (7, 3) -> 'C7'."""
    letters = ""
    c = col
    while c > 0:
        c, r = divmod(c - 1, 26)
        letters = chr(65 + r) + letters
    return f"{letters}{row}"


def _number(v):
    if v is None:
        return None
    if isinstance(v, bool):
        raise ValueError
    if isinstance(v, (int, float)):
        return float(v)
    s = str(v).strip()
    if s == "":
        return None
    return float(s)


@dataclass(frozen=True, eq=False)
class ScatterDiagram:
    """Occurrences ``counts`` (n_Hs, n_T) of Hs bin centres ``hs_m`` (n_Hs,) and period bin centres
    ``periods_s`` (n_T,) of kind ``period_kind`` ('Tz', 'Tp', 'T1'); ``source`` the file's comment lines."""

    hs_m: np.ndarray
    periods_s: np.ndarray
    counts: np.ndarray
    period_kind: str = "Tz"
    source: str = ""
    label: str = ""

    @property
    def total(self) -> float:
        """Σ counts."""
        return float(self.counts.sum())

    @property
    def probability(self) -> np.ndarray:
        """(n_Hs, n_T) counts / total."""
        return self.counts / self.total

    @property
    def hs_step_m(self) -> np.ndarray:
        """(n_Hs,) bin widths, m (from the centres' spacing; the one step for a single row: 1 m)."""
        h = self.hs_m
        if h.size == 1:
            return np.ones(1)
        e = np.concatenate([[h[0] - 0.5 * (h[1] - h[0])], 0.5 * (h[1:] + h[:-1]), [h[-1] + 0.5 * (h[-1] - h[-2])]])
        return np.diff(e)

    @classmethod
    def from_rows(cls, rows, source_lines=(), origin="scatter", first_row=1) -> ScatterDiagram:
        """Build from rows of cell values (the layout of the module docstring); ``first_row`` the file row of
        ``rows[0]``, for the cell names."""
        p = Problems()
        rows = [list(r) for r in rows]
        while rows and all(_blank(v) for v in rows[-1]):
            rows.pop()
        if len(rows) < 2:
            raise InputError.single(origin, f"{len(rows)} row(s)", "a header row of periods and at least one Hs row")
        head = rows[0]
        while head and _blank(head[-1]):
            head.pop()
        corner = str(head[0] or "")
        kind = next((k for k in ("Tp", "T1", "Tz") if k.lower() in corner.lower()), "Tz")
        cols = []
        for j, v in enumerate(head[1:], start=2):
            if isinstance(v, str) and v.strip().lower() in _SUMS:
                break
            try:
                t = _number(v)
            except ValueError:
                t = None
                p.add(f"{origin} cell {cell_name(first_row, j)}", v, f"a period bin centre in s ({kind})")
                continue
            if t is None or not (0.1 < t <= 60.0):
                p.add(f"{origin} cell {cell_name(first_row, j)}", v, f"a period bin centre in s, > 0.1 and ≤ 60 ({kind})")
            cols.append((j, t))
        hs, counts = [], []
        for i, r in enumerate(rows[1:], start=first_row + 1):
            if not r or all(_blank(v) for v in r):
                continue
            if isinstance(r[0], str) and r[0].strip().lower() in _SUMS:
                continue
            try:
                h = _number(r[0])
            except ValueError:
                h = None
            if h is None or not (0.0 < h <= 30.0):
                p.add(f"{origin} cell {cell_name(i, 1)}", r[0], "a significant wave height bin centre in m, > 0 and ≤ 30")
            line = []
            for j, _ in cols:
                v = r[j - 1] if j - 1 < len(r) else None
                try:
                    c = _number(v)
                except ValueError:
                    p.add(f"{origin} cell {cell_name(i, j)}", v, "a count (a number ≥ 0, or empty for 0), not text")
                    c = math.nan
                if c is None:
                    c = 0.0
                elif not math.isfinite(c) or c < 0:
                    if math.isfinite(c) or not isinstance(v, str):
                        p.add(f"{origin} cell {cell_name(i, j)}", v, "a count ≥ 0 (occurrences cannot be negative)")
                line.append(c)
            hs.append(h)
            counts.append(line)
        if not cols:
            p.add(f"{origin} row {first_row}", head, "period bin centres after the first cell")
        p.raise_if_any()
        hs_a, t_a, c_a = np.asarray(hs, float), np.asarray([t for _, t in cols], float), np.asarray(counts, float)
        for name, a, unit in (("Hs", hs_a, "m"), (kind, t_a, "s")):
            if a.size > 1 and np.any(np.diff(a) <= 0):
                p.add(f"{origin} {name} bin centres", a.tolist(), f"increasing values in {unit}")
        if c_a.size and not c_a.sum() > 0:
            p.add(f"{origin} counts", "all zero", "at least one occurrence")
        p.raise_if_any()
        return cls(hs_a, t_a, c_a, kind, "\n".join(source_lines), "")

    @classmethod
    def from_csv(cls, path) -> ScatterDiagram:
        """Read a CSV file (module docstring); engine.InputError naming the cell for a defect."""
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8-sig")
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError.single("scatter file", str(path), f"a readable UTF-8 CSV file ({exc})") from None
        return cls.from_csv_text(text, origin=path.name)

    @classmethod
    def from_csv_text(cls, text, origin="scatter") -> ScatterDiagram:
        """Parse CSV text (module docstring)."""
        lines = text.splitlines()
        source = [ln.lstrip("#").strip() for ln in lines if ln.lstrip().startswith("#")]
        first = next((i for i, ln in enumerate(lines) if ln.strip() and not ln.lstrip().startswith("#")), None)
        if first is None:
            raise InputError.single(origin, "no data rows", "a header row of periods and Hs rows")
        body = [ln for ln in lines[first:]]
        rows = list(csv.reader(io.StringIO("\n".join(body))))
        return cls.from_rows(rows, source, origin, first_row=first + 1)

    @classmethod
    def from_xlsx(cls, path, sheet=None) -> ScatterDiagram:
        """Read the first (or the named) sheet of an XLSX workbook in the same layout."""
        from openpyxl import load_workbook

        path = Path(path)
        try:
            wb = load_workbook(path, read_only=True, data_only=True)
        except Exception as exc:  # openpyxl raises several kinds for a bad file
            raise InputError.single("scatter file", str(path), f"a readable .xlsx workbook ({exc})") from None
        try:
            ws = wb[sheet] if sheet else wb.worksheets[0]
        except KeyError:
            raise InputError.single("sheet", sheet, "one of " + ", ".join(wb.sheetnames)) from None
        all_rows = [list(r) for r in ws.iter_rows(values_only=True)]
        wb.close()
        source = [str(r[0]).lstrip("#").strip() for r in all_rows if r and isinstance(r[0], str)
                  and r[0].lstrip().startswith("#")]
        first = next((i for i, r in enumerate(all_rows) if r and not _blank(r[0])
                      and not (isinstance(r[0], str) and r[0].lstrip().startswith("#"))), None)
        if first is None:
            raise InputError.single(path.name, "no data rows", "a header row of periods and Hs rows")
        return cls.from_rows(all_rows[first:], source, path.name, first_row=first + 1)

    @classmethod
    def read(cls, path) -> ScatterDiagram:
        """CSV or XLSX by the file's suffix."""
        suffix = Path(path).suffix.lower()
        if suffix in (".xlsx", ".xlsm"):
            return cls.from_xlsx(path)
        if suffix in (".csv", ".txt"):
            return cls.from_csv(path)
        raise InputError.single("scatter file", str(path), "a .csv or .xlsx file")

    @classmethod
    def example(cls) -> ScatterDiagram:
        """The IACS Rec. 34 North Atlantic table shipped in resources/, TRANSCRIBED, NOT YET VERIFIED against
        the IACS original (its source lines say so)."""
        from importlib import resources

        text = resources.files("seasheet.resources").joinpath(EXAMPLE).read_text(encoding="utf-8")
        s = cls.from_csv_text(text, origin=EXAMPLE)
        return cls(s.hs_m, s.periods_s, s.counts, s.period_kind, s.source, EXAMPLE_LABEL)


def _blank(v) -> bool:
    return v is None or (isinstance(v, str) and v.strip() == "")
