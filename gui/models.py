"""Spreadsheet models over the engine's input records (the offsets tables are in :mod:`gui.offsets_models`).

Cells hold the text the user typed; parsing and validation happen outside (the main window builds the
engine record and hands every ``engine.InputError`` problem back with :meth:`set_problems`), so an
invalid cell turns red with its reason as tooltip and nothing invalid reaches the engine.
Copy gives TSV; paste takes TSV (what Excel puts on the clipboard).
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QModelIndex, Qt, Signal
from PySide6.QtGui import QBrush, QColor

INVALID = QColor(255, 200, 200)
DIFFERS = QColor(255, 235, 180)
AGREES = QColor(215, 245, 215)
GEOM_TOL = 0.005  # relative difference at which a particular is flagged against the geometry (0.5 %)
# item roles as ints: a PySide enum comparison costs microseconds, and Qt asks for many roles of every
# painted cell (resizeColumnsToContents of a 60 × 20 grid asks ~20 000 times)
_DISPLAY, _EDIT, _BACKGROUND, _TOOLTIP, _ALIGN = (int(r.value) for r in (
    Qt.DisplayRole, Qt.EditRole, Qt.BackgroundRole, Qt.ToolTipRole, Qt.TextAlignmentRole))
_GRID_ROLES = frozenset((_DISPLAY, _EDIT, _BACKGROUND, _TOOLTIP, _ALIGN))
_HEAD_BRUSH = QBrush(QColor(232, 238, 248))
_RIGHT = Qt.AlignRight | Qt.AlignVCenter


def _role(role) -> int:
    return int(role.value) if hasattr(role, "value") else int(role)


def parse_float(text: str) -> float:
    """A number as typed (decimal comma accepted); '' is NaN (unset)."""
    t = str(text).strip()
    if t.count(",") == 1 and "." not in t:
        t = t.replace(",", ".")
    if t == "" or t.lower() == "nan":
        return math.nan
    return float(t)


def parse_list(text: str) -> tuple[float, ...]:
    """'0.15', '0, 0.15 0.25' or 'start:stop:count' (count points, ends included)."""
    t = str(text).strip()
    if ":" in t:
        parts = [p.strip() for p in t.split(":")]
        if len(parts) != 3:
            raise ValueError("a range is start:stop:count")
        a, b, n = float(parts[0]), float(parts[1]), int(float(parts[2]))
        if n < 1 or n > 2000:
            raise ValueError("a range has 1 to 2000 points")
        return tuple(float(v) for v in np.linspace(a, b, n))
    items = [p for p in t.replace(";", " ").replace(",", " ").split() if p]
    if not items:
        raise ValueError("at least one value")
    return tuple(float(p) for p in items)


def format_list(values) -> str:
    v = [float(x) for x in values]
    if len(v) > 3:
        d = np.diff(v)
        if np.allclose(d, d[0], rtol=1e-6, atol=1e-12):
            return f"{v[0]:g}:{v[-1]:g}:{len(v)}"
    return ", ".join(f"{x:g}" for x in v)


def _fmt(v) -> str:
    if isinstance(v, float):
        if math.isnan(v):
            return ""
        return "0" if abs(v) < 1e-12 else f"{v:.6g}"
    return str(v)


class RecordModel(QAbstractTableModel):
    """Rows are fields of an engine record: quantity | unit | value | geometry (optional).

    ``fields``: list of (name, unit, doc). ``kinds``: {name: 'float' | 'list' | 'int' | 'str'}.
    """

    edited = Signal(str)  # field name

    COLS = ("quantity", "unit", "value", "geometry")

    def __init__(self, fields, kinds=None, geometry_column=False, parent=None):
        super().__init__(parent)
        self._fields = list(fields)
        self._kinds = dict(kinds or {})
        self._text = {name: "" for name, _, _ in self._fields}
        self._problems: dict[str, str] = {}
        self._geometry: dict[str, float] = {}
        self._geom_col = geometry_column
        self._parsed = None  # values() of the current texts: data() asks for them on every painted cell

    # -- access
    def names(self) -> list[str]:
        return [f[0] for f in self._fields]

    def text(self, name: str) -> str:
        return self._text[name]

    def set_values(self, values: dict, emit=False):
        for name in self.names():
            if name in values:
                v = values[name]
                self._text[name] = format_list(v) if isinstance(v, (tuple, list)) else _fmt(v)
        self._parsed = None
        self.dataChanged.emit(self.index(0, 2), self.index(self.rowCount() - 1, 2))
        if emit:
            self.edited.emit("")

    def set_texts(self, texts: dict):
        """Cells as typed (a project file's tables); unknown names are ignored."""
        for name, text in texts.items():
            if name in self._text:
                self._text[name] = str(text)
        self._parsed = None
        self.dataChanged.emit(self.index(0, 0), self.index(self.rowCount() - 1, self.columnCount() - 1))

    def values(self) -> tuple[dict, dict]:
        """(parsed values, parse problems {name: message}); unset floats are NaN (dropped)."""
        if self._parsed is None:
            self._parsed = self._parse()
        return dict(self._parsed[0]), dict(self._parsed[1])

    def _parse(self) -> tuple[dict, dict]:
        out, problems = {}, {}
        for name in self.names():
            kind = self._kinds.get(name, "float")
            t = self._text[name]
            try:
                if kind == "float":
                    v = parse_float(t)
                    if not math.isnan(v):
                        out[name] = v
                elif kind == "list":
                    out[name] = parse_list(t)
                elif kind == "int":
                    out[name] = int(parse_float(t))
                else:
                    out[name] = t.strip()
            except (ValueError, OverflowError) as exc:
                problems[name] = f"'{t}' is not {'a list of numbers' if kind == 'list' else 'a number'} ({exc})"
        return out, problems

    def set_problems(self, problems: dict[str, str]):
        new = {k: v for k, v in problems.items() if k in self._text}
        if new == self._problems:
            return  # unchanged: no repaint of the whole table
        self._problems = new
        self.dataChanged.emit(self.index(0, 0), self.index(self.rowCount() - 1, self.columnCount() - 1))

    def problems(self) -> dict[str, str]:
        return dict(self._problems)

    def set_geometry(self, geometry: dict[str, float]):
        if dict(geometry) == self._geometry:
            return
        self._geometry = dict(geometry)
        if self._geom_col:
            self.dataChanged.emit(self.index(0, 3), self.index(self.rowCount() - 1, 3))

    def flagged(self) -> list[str]:
        """Fields whose entered value differs from the geometry by more than GEOM_TOL."""
        vals, _ = self.values()
        out = []
        for name in self.names():
            g, v = self._geometry.get(name), vals.get(name)
            if g is not None and v is not None and math.isfinite(g) and not self._agrees(v, g, name):
                out.append(name)
        return out

    def _agrees(self, v, g, name) -> bool:
        scale = abs(g) if name not in ("xf",) else max(abs(g), 1e-3 * self._geometry.get("L", 1.0))
        return abs(v - g) <= GEOM_TOL * max(scale, 1e-12)

    # -- Qt model
    def rowCount(self, parent=QModelIndex()):
        return 0 if parent.isValid() else len(self._fields)

    def columnCount(self, parent=QModelIndex()):
        return 0 if parent.isValid() else (4 if self._geom_col else 3)

    def headerData(self, section, orientation, role=Qt.DisplayRole):
        if role == Qt.DisplayRole:
            if orientation == Qt.Horizontal:
                return self.COLS[section]
            return None
        return None

    def flags(self, index):
        f = Qt.ItemIsEnabled | Qt.ItemIsSelectable
        if index.column() == 2:
            f |= Qt.ItemIsEditable
        return f

    def data(self, index, role=Qt.DisplayRole):
        if not index.isValid():
            return None
        role = _role(role)
        if role not in _GRID_ROLES:
            return None
        name, unit, doc = self._fields[index.row()]
        col = index.column()
        if role == _DISPLAY or role == _EDIT:
            if col == 0:
                return name
            if col == 1:
                return unit
            if col == 2:
                return self._text[name]
            g = self._geometry.get(name)
            if g is None or not math.isfinite(g):
                return ""
            vals, _ = self.values()
            v = vals.get(name)
            if v is None:
                return f"{g:.5g}"
            if self._agrees(v, g, name):
                return f"{g:.5g}  ✓"
            rel = (v - g) / abs(g) if abs(g) > 0 else math.inf
            return f"{g:.5g}  Δ {100 * rel:+.1f} %" if math.isfinite(rel) else f"{g:.5g}  Δ"
        if role == _TOOLTIP:
            tip = f"{name} [{unit}]: {doc}"
            if name in self._problems:
                tip += f"\n✗ {self._problems[name]}"
            if col == 3 and name in self._geometry:
                tip += "\nvalue from the hull geometry (hydrostatics); flagged when it differs by more than 0.5 %"
            return tip
        if role == _BACKGROUND:
            if col == 2 and name in self._problems:
                return QBrush(INVALID)
            if col == 3 and name in self._geometry and math.isfinite(self._geometry[name]):
                vals, _ = self.values()
                v = vals.get(name)
                if v is not None:
                    return QBrush(AGREES if self._agrees(v, self._geometry[name], name) else DIFFERS)
        if role == _ALIGN and col >= 2:
            return Qt.AlignRight | Qt.AlignVCenter
        return None

    def setData(self, index, value, role=Qt.EditRole):
        if role != Qt.EditRole or index.column() != 2:
            return False
        name = self._fields[index.row()][0]
        text = str(value)
        if self._text[name] == text:
            return False
        self._text[name] = text
        self._parsed = None
        self.dataChanged.emit(index, self.index(index.row(), self.columnCount() - 1))
        self.edited.emit(name)
        return True

    # -- spreadsheet helpers (used by SheetView)
    def paste_block(self, row: int, col: int, block: list[list[str]]) -> int:
        """Paste a TSV block into the value column from ``row``; a 2-column block (name, value) matches names."""
        n = 0
        names = self.names()
        for k, cells in enumerate(block):
            if len(cells) >= 2 and cells[0].strip() in names:
                r, text = names.index(cells[0].strip()), cells[-1]
            else:
                r, text = row + k, cells[min(len(cells) - 1, max(0, 2 - col))] if col < 2 else cells[0]
            if 0 <= r < len(names):
                self._text[names[r]] = text.strip()
                self._parsed = None
                n += 1
        if n:
            self.dataChanged.emit(self.index(0, 0), self.index(self.rowCount() - 1, self.columnCount() - 1))
            self.edited.emit("*")  # several fields at once
        return n


def tsv_block(text: str) -> list[list[str]]:
    """Clipboard text (Excel TSV) → rows of cells; trailing empty line dropped."""
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    return [ln.split("\t") for ln in lines]
