"""The offsets tables: points per section, and stations × waterlines (the layouts engine.load_hull reads).

Cells keep the text as typed, so copy gives back what was pasted; conversions between the two layouts
say where they are exact and where they interpolate.
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import QAbstractTableModel, QModelIndex, Qt, Signal
from PySide6.QtGui import QBrush

from .models import (
    _BACKGROUND,
    _DISPLAY,
    _EDIT,
    _GRID_ROLES,
    _HEAD_BRUSH,
    _RIGHT,
    _TOOLTIP,
    INVALID,
    _role,
    parse_float,
)

_NO_PARENT = QModelIndex()  # the default parent of the Qt model calls (a module-level singleton)


class OffsetsModel(QAbstractTableModel):
    """Offsets as a spreadsheet: one row per point, columns station | x | y | z.

    x forward from midship (m), y half-breadth (m), z height above the base line (m), as in
    shared/data/s175_offsets.csv but with x forward. Rows of one station share its number.
    A pasted block of a *grid* (first row: blank or 'x', then waterline heights z; then rows of
    x followed by half-breadths) is converted to points.
    """

    edited = Signal()
    COLS = (("station", "-"), ("x", "m"), ("y", "m"), ("z", "m"))
    TIPS = ("station number (points of one section share it)", "x, forward from midship",
            "half-breadth at this point", "height above the base line")

    def __init__(self, parent=None):
        super().__init__(parent)
        self._rows: list[list[float]] = []
        self._bad: set[tuple[int, int]] = set()
        self._bad_text: dict[tuple[int, int], str] = {}
        self._typed: dict[tuple[int, int], str] = {}  # cells as typed or pasted (copy gives them back)

    def set_points(self, station, x, y, z):
        self.beginResetModel()
        self._rows = [[float(s), float(a), float(b), float(c)] for s, a, b, c in zip(station, x, y, z)]
        self._bad = set()
        self._typed = {}
        self.endResetModel()

    def points(self) -> np.ndarray:
        """(n, 4) station, x, y, z (rows with a bad cell dropped)."""
        good = [r for k, r in enumerate(self._rows) if not any((k, c) in self._bad for c in range(4))]
        return np.array(good, dtype=float).reshape(-1, 4)

    def problems(self) -> list[str]:
        msgs = []
        for (r, c) in sorted(self._bad):
            msgs.append(f"offsets row {r + 1}, {self.COLS[c][0]}: not a number")
        a = self.points()
        if len(a):
            if (a[:, 2] < 0).any():
                msgs.append("offsets: a half-breadth y is negative (y ≥ 0 is allowed)")
            if len(np.unique(a[:, 1])) < 3:
                msgs.append("offsets: at least 3 stations are needed")
        return msgs

    def sections(self):
        """[(x, y (n,), z (n,))] per station, ascending x, points in the table's order (keel to waterline)."""
        a = self.points()
        out = []
        for s in np.unique(a[:, 0]) if len(a) else []:
            p = a[a[:, 0] == s]
            out.append((float(p[0, 1]), p[:, 2], p[:, 3]))
        out.sort(key=lambda t: t[0])
        return out

    def rowCount(self, parent=_NO_PARENT):
        return 0 if parent.isValid() else len(self._rows)

    def columnCount(self, parent=_NO_PARENT):
        return 0 if parent.isValid() else 4

    def headerData(self, section, orientation, role=Qt.DisplayRole):
        if orientation == Qt.Horizontal:
            if role == Qt.DisplayRole:
                name, unit = self.COLS[section]
                return f"{name} [{unit}]" if unit != "-" else name
            if role == Qt.ToolTipRole:
                return self.TIPS[section]
        elif role == Qt.DisplayRole:
            return str(section + 1)
        return None

    def flags(self, index):
        return Qt.ItemIsEnabled | Qt.ItemIsSelectable | Qt.ItemIsEditable

    def data(self, index, role=Qt.DisplayRole):
        if not index.isValid():
            return None
        role = _role(role)
        if role not in _GRID_ROLES:
            return None
        r, c = index.row(), index.column()
        v = self._rows[r][c]
        if role == _DISPLAY or role == _EDIT:
            if (r, c) in self._bad or not math.isfinite(v):
                return self._bad_text.get((r, c), "")
            if (r, c) in self._typed:
                return self._typed[(r, c)]
            return f"{v:g}" if c == 0 else f"{v:.6g}"
        if role == _BACKGROUND and (r, c) in self._bad:
            return QBrush(INVALID)
        if role == _TOOLTIP:
            return "✗ not a number" if (r, c) in self._bad else self.TIPS[c]
        return None

    def _set_cell(self, r, c, text):
        try:
            self._rows[r][c] = parse_float(text)
            if not math.isfinite(self._rows[r][c]):
                raise ValueError
            self._bad.discard((r, c))
            self._typed[(r, c)] = str(text).strip()
        except ValueError:
            self._rows[r][c] = math.nan
            self._bad.add((r, c))
            self._bad_text[(r, c)] = str(text)

    def setData(self, index, value, role=Qt.EditRole):
        if role != Qt.EditRole:
            return False
        self._set_cell(index.row(), index.column(), value)
        self.dataChanged.emit(index, index)
        self.edited.emit()
        return True

    def paste_block(self, row: int, col: int, block: list[list[str]]) -> int:
        """Paste TSV at (row, col); rows are appended as needed. A grid block is converted to points."""
        grid = _grid_to_points(block)
        self.beginResetModel()
        if grid is not None:
            self._rows, self._bad, self._typed = grid, set(), {}
        else:
            for k, cells in enumerate(block):
                r = row + k
                while r >= len(self._rows):
                    self._rows.append([math.nan] * 4)
                for m, text in enumerate(cells):
                    if col + m < 4:
                        self._set_cell(r, col + m, text)
        self.endResetModel()
        self.edited.emit()
        return len(block)


def _grid_to_points(block):
    """A stations × waterlines grid → point rows, or None when the block is not a grid.

    Grid: first row ['' or 'x', z1, z2, …]; following rows [x, y(z1), y(z2), …]; empty cells skipped.
    """
    if len(block) < 3 or len(block[0]) < 3:
        return None
    head = block[0][0].strip().lower()
    if head not in ("", "x", "x\\z", "x/z"):
        return None
    try:
        zs = [parse_float(t) for t in block[0][1:]]
    except ValueError:
        return None
    rows = []
    order = np.argsort(zs)
    for s, cells in enumerate(block[1:], start=1):
        try:
            x = parse_float(cells[0])
        except ValueError:
            return None
        pts = []
        for k in order:
            t = cells[k + 1] if k + 1 < len(cells) else ""
            if t.strip() != "":
                pts.append((parse_float(t), zs[k]))
        # close the section at the keel as the engine's grid reader does: a flat bottom gets (0, z_lowest),
        # a rising keel keeps only the last of its leading zero half-breadths
        nz = [i for i, (y, _) in enumerate(pts) if y > 0]
        if nz and nz[0] > 0:
            pts = pts[nz[0] - 1:]
        elif nz:
            pts = [(0.0, pts[0][1])] + pts
        rows.extend([float(s), x, y, z] for y, z in pts)
    return rows


class GridOffsetsModel(QAbstractTableModel):
    """Offsets as stations × waterlines, the grid layout engine.load_hull reads (engine/hull/offsets.py).

    Row 0 holds the waterline heights z (m above base) after a label cell; every further row holds a
    station's x (m, forward from midship) and its half-breadths y (m) at those heights. Cells keep the
    text as typed, so copy gives back exactly what was pasted; blank cells above a station's data mean
    "no data above" (as in the file layout).
    """

    edited = Signal()
    LABEL = "x \\ z"

    def __init__(self, parent=None):
        super().__init__(parent)
        self._cells: list[list[str]] = [[self.LABEL, "", ""]]

    # -- access
    def block(self) -> list[list[str]]:
        """The grid as text rows (row 0: label and waterline heights)."""
        return [list(r) for r in self._cells]

    def set_block(self, block: list[list[str]]):
        width = max([len(r) for r in block] + [2])
        self.beginResetModel()
        self._cells = [[str(c).strip() for c in r] + [""] * (width - len(r)) for r in block] or [[self.LABEL, "", ""]]
        if not self._cells[0][0]:
            self._cells[0][0] = self.LABEL
        self.endResetModel()

    def set_grid(self, zs, xs, Y):
        """Fill from numbers: waterlines ``zs`` (n_z,), stations ``xs`` (n_x,), half-breadths ``Y`` (n_x, n_z), NaN blank."""
        rows = [[self.LABEL] + [f"{z:.6g}" for z in zs]]
        for x, ys in zip(xs, Y):
            rows.append([f"{x:.6g}"] + ["" if not math.isfinite(v) else ("0" if abs(v) < 1e-12 else f"{v:.6g}")
                                        for v in ys])
        self.set_block(rows)

    def sections(self):
        """[(x, y (n,), z (n,))] per station as the engine's grid reader closes them (keel first);
        rows with a cell that is not a number are left out (they are marked red)."""

        def ok(row):
            try:
                [parse_float(c) for c in row]
                return True
            except ValueError:
                return False

        rows = self._data_block()
        if not ok(rows[0][1:]):
            return []
        try:
            pts = _grid_to_points([rows[0]] + [r for r in rows[1:] if ok(r)])
        except ValueError:
            pts = None
        if not pts:
            return []
        a = np.array(pts, float)
        out = [(float(a[a[:, 0] == s][0, 1]), a[a[:, 0] == s][:, 2], a[a[:, 0] == s][:, 3]) for s in np.unique(a[:, 0])]
        out.sort(key=lambda t: t[0])
        return out

    def _data_block(self):
        """Header ('x', heights) and station rows, with empty rows and empty columns dropped."""
        rows = [["x"] + self._cells[0][1:]] + [r for r in self._cells[1:] if any(c.strip() for c in r)]
        keep = [0] + [k for k in range(1, len(rows[0])) if any(r[k].strip() for r in rows)]
        return [[r[k] for k in keep] for r in rows]

    def problems(self) -> list[str]:
        msgs = []
        zs = self._cells[0][1:]
        for k, t in enumerate(zs):
            if t.strip() == "":
                if any(len(r) > k + 1 and r[k + 1].strip() for r in self._cells[1:]):
                    msgs.append(f"grid waterline {k + 1}: half-breadths without a height z in the first row")
                continue
            try:
                parse_float(t)
            except ValueError:
                msgs.append(f"grid waterline {k + 1}: '{t}' is not a height z in m")
        for r, row in enumerate(self._cells[1:], start=1):
            for c, t in enumerate(row):
                if t.strip() == "":
                    continue
                try:
                    v = parse_float(t)
                except ValueError:
                    msgs.append(f"grid row {r + 1}, {'x' if c == 0 else f'z={zs[c - 1]}'}: '{t}' is not a number")
                    continue
                if c > 0 and v < 0:
                    msgs.append(f"grid row {r + 1}: a half-breadth y is negative (y ≥ 0 is allowed)")
        if not msgs and len(self.sections()) < 3:
            msgs.append("offsets grid: at least 3 stations and 2 waterlines are needed")
        return msgs

    def arrays(self):
        """``(x (n_x,), z (n_z,), y (n_x, n_z))`` of the grid, blank cells NaN (engine.Hull.from_offsets'
        ``grid``); empty columns and rows dropped. ValueError for a cell that is not a number."""
        rows = self._data_block()
        z = np.array([parse_float(c) for c in rows[0][1:]], float)
        x = np.array([parse_float(r[0]) for r in rows[1:]], float)
        y = np.array([[parse_float(c) for c in r[1:]] for r in rows[1:]], float).reshape(len(x), len(z))
        return x, z, y

    # -- Qt model
    def rowCount(self, parent=_NO_PARENT):
        return 0 if parent.isValid() else len(self._cells)

    def columnCount(self, parent=_NO_PARENT):
        return 0 if parent.isValid() else len(self._cells[0])

    def headerData(self, section, orientation, role=Qt.DisplayRole):
        if role == Qt.DisplayRole:
            if orientation == Qt.Horizontal:
                return "x [m]" if section == 0 else f"WL {section}"
            return "z [m]" if section == 0 else str(section)
        if role == Qt.ToolTipRole:
            if orientation == Qt.Horizontal:
                return ("station position x, forward from midship" if section == 0
                        else "half-breadth y (m) at this waterline; its height z is in the first row")
            return "waterline heights z above the base line (m)" if section == 0 else "one station"
        return None

    def flags(self, index):
        f = Qt.ItemIsEnabled | Qt.ItemIsSelectable
        if (index.row(), index.column()) != (0, 0):
            f |= Qt.ItemIsEditable
        return f

    def _bad(self, r, c) -> bool:
        t = self._cells[r][c]
        if (r, c) == (0, 0) or t.strip() == "":
            return False
        try:
            v = parse_float(t)
        except ValueError:
            return True
        return c > 0 and r > 0 and v < 0

    def data(self, index, role=Qt.DisplayRole):
        role = _role(role)
        if role not in _GRID_ROLES:
            return None
        r, c = index.row(), index.column()
        if role == _DISPLAY or role == _EDIT:
            return self._cells[r][c]
        if role == _BACKGROUND:
            if self._bad(r, c):
                return QBrush(INVALID)
            if r == 0 or c == 0:
                return _HEAD_BRUSH
            return None
        if role == _TOOLTIP:
            if self._bad(r, c):
                return "✗ not a number (or a negative half-breadth)"
            if r == 0:
                return "waterline height z above the base line (m)"
            return "station position x (m, forward from midship)" if c == 0 else "half-breadth y (m); blank: no data above"
        return _RIGHT  # alignment

    def setData(self, index, value, role=Qt.EditRole):
        if role != Qt.EditRole or (index.row(), index.column()) == (0, 0):
            return False
        self._cells[index.row()][index.column()] = str(value).strip()
        self.dataChanged.emit(index, index)
        self.edited.emit()
        return True

    def paste_block(self, row: int, col: int, block: list[list[str]]) -> int:
        """Paste TSV at (row, col), growing the grid as needed; a whole grid (its first cell a label or
        blank, then heights) pasted at the top-left replaces the table."""
        whole = (row, col) == (0, 0) and len(block) >= 2 and _is_label(block[0][0])
        self.beginResetModel()
        if whole:
            width = max(len(r) for r in block)
            self._cells = [[c.strip() for c in r] + [""] * (width - len(r)) for r in block]
            self._cells[0][0] = block[0][0].strip() or self.LABEL
        else:
            for k, cells in enumerate(block):
                r = row + k
                while r >= len(self._cells):
                    self._cells.append([""] * len(self._cells[0]))
                need = col + len(cells)
                if need > len(self._cells[0]):
                    for rr in self._cells:
                        rr.extend([""] * (need - len(rr)))
                for m, text in enumerate(cells):
                    if (r, col + m) != (0, 0):
                        self._cells[r][col + m] = text.strip()
        self.endResetModel()
        self.edited.emit()
        return len(block)


def _is_label(text: str) -> bool:
    """The first cell of a grid: blank or a label (not a number)."""
    t = str(text).strip()
    if t == "":
        return True
    try:
        parse_float(t)
        return False
    except ValueError:
        return True


def grid_to_points(block) -> tuple[list[list[float]], list[str]]:
    """A grid's text rows → point rows (station, x, y, z) and notes: exact (the grid's own points, each
    section closed at the keel as the engine's reader closes it)."""
    head = ["x"] + list(block[0][1:])
    rows = [head] + [r for r in block[1:] if any(str(c).strip() for c in r)]
    try:
        pts = _grid_to_points(rows)
    except ValueError:
        pts = None
    if pts is None:
        return [], ["the grid has cells that are not numbers: fix the red cells before switching"]
    return pts, ["converted without loss: each station's points are its half-breadths at the waterlines"]


def points_to_grid(sections, n_levels: int = 21):
    """Sections [(x, y, z)] (z above base, keel first) → (zs, xs, Y (n_x, n_z), notes, ok).

    Exact when every section's heights are waterlines shared by all sections (each section rising from
    its keel without gaps between the common levels); otherwise the half-breadths are interpolated at
    ``n_levels`` waterlines from the lowest keel to the highest point, and the notes say how much a
    half-breadth moved. A section whose contour folds back in height (z not increasing) cannot be a grid
    row: ``ok`` is False and the notes name it.
    """
    clean = []
    bad = []
    for x, y, z in sections:
        y, z = np.asarray(y, float), np.asarray(z, float)
        if len(z) >= 2 and z[0] == z[1] and y[0] == 0.0:
            y, z = y[1:], z[1:]  # flat-bottom closure: the grid reader adds it back
        if len(z) >= 2 and np.any(np.diff(z) <= 0):
            bad.append(x)
        clean.append((x, y, z))
    if bad:
        return None, None, None, [f"cannot convert to a grid: the section{'s' if len(bad) > 1 else ''} at x = "
                                  + ", ".join(f"{x:g}" for x in bad[:5]) + " m fold back in height (z not increasing "
                                  "from the keel), which a stations × waterlines table cannot hold"], False
    levels = np.unique(np.concatenate([z for _, _, z in clean])) if clean else np.array([])
    exact = 2 <= len(levels) <= 60
    if exact:
        for _, y, z in clean:
            inside = levels[(levels >= z[0]) & (levels <= z[-1])]
            if len(inside) != len(z) or (y[0] != 0.0 and z[0] != levels[0]):
                exact = False
                break
    xs = np.array([x for x, _, _ in clean])
    if exact:
        zs = levels
    else:
        zs = np.linspace(min(z[0] for _, _, z in clean), max(z[-1] for _, _, z in clean), n_levels)
    Y = np.full((len(clean), len(zs)), np.nan)
    for i, (_, y, z) in enumerate(clean):
        below = zs < z[0] - 1e-12 * max(1.0, abs(z[0]))
        Y[i, below] = 0.0  # a rising keel: zero half-breadth below it
        within = (zs >= z[0] - 1e-12) & (zs <= z[-1] + 1e-12)
        Y[i, within] = np.interp(zs[within], z, y)
    if exact:
        return zs, xs, Y, ["converted without loss: every section's points lie on waterlines common to all"], True
    # how far the interpolated grid is from the points: read the grid back at the points' heights
    worst = 0.0
    for i, (_, y, z) in enumerate(clean):
        ok = np.isfinite(Y[i])
        back = np.interp(z, zs[ok], Y[i, ok])
        worst = max(worst, float(np.max(np.abs(back - y))) if len(y) else 0.0)
    return zs, xs, Y, [f"converted with interpolation at {len(zs)} waterlines (the points' heights differ between "
                       f"sections); largest change of a half-breadth: {worst:.3g} m"], True
