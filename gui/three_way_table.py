"""The three-way table of the 3D column (issue 17): formula vs 3D and strip vs 3D at the check points.

One row per check point λ/L, one column per quantity of engine/report/panel3d.py's table; a cell reads
"f +5 | s −18 %": (formula − 3D)/|3D| and (strip − 3D)/|3D|, coloured by the strip's band (the engine's
one set of bands), the three values in its tooltip.
"""

from __future__ import annotations

import math

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtGui import QBrush
from PySide6.QtWidgets import QAbstractItemView, QHeaderView, QTableWidget, QTableWidgetItem

from . import bridge
from .widgets import deviation_color


def _dev(other: float, panel: float) -> float:
    return (other - panel) / abs(panel) if math.isfinite(other) and math.isfinite(panel) and panel != 0 else math.nan


def _pct(d: float) -> str:
    return f"{100 * d:+.0f}" if math.isfinite(d) else "—"


class ThreeWayTable(QTableWidget):
    """Formula vs 3D and strip vs 3D (Fn 0) at the check points; ``cells[(row, col)]`` holds
    (formula, strip, 3D, formula deviation, strip deviation)."""

    def __init__(self, symbols, points, parent=None):
        super().__init__(len(points), len(symbols), parent)
        self.symbols, self.points = tuple(symbols), tuple(points)
        self.setHorizontalHeaderLabels(list(self.symbols))
        self.setVerticalHeaderLabels([f"λ/L {p:g}" for p in self.points])
        self.horizontalHeader().setSectionResizeMode(QHeaderView.Stretch)
        self.setEditTriggers(QAbstractItemView.NoEditTriggers)
        self.verticalHeader().setDefaultSectionSize(20)
        self.setToolTip("f: (formula − 3D)/|3D|, s: (strip − 3D)/|3D| in %, at Fn 0; colour: the strip's band; "
                        f"the values in each cell's tooltip; {bridge.deviation_legend()}")
        self.setMinimumHeight(self.horizontalHeader().sizeHint().height() + 2 * self.frameWidth()
                              + sum(self.verticalHeader().sectionSize(r) for r in range(self.rowCount())))
        self.cells: dict[tuple[int, int], tuple[float, ...]] = {}

    def set_values(self, table: dict):
        """table: {symbol: (formula (n_points,), strip (n_points,), 3D (n_points,))}."""
        nan = np.full(len(self.points), np.nan)
        for c, sym in enumerate(self.symbols):
            f, s, p = (np.asarray(v, float) for v in table.get(sym, (nan, nan, nan)))
            for r in range(len(self.points)):
                fv, sv, pv = float(f[r]), float(s[r]), float(p[r])
                df, ds = _dev(fv, pv), _dev(sv, pv)
                self.cells[(r, c)] = (fv, sv, pv, df, ds)
                item = self.item(r, c)
                if item is None:
                    item = QTableWidgetItem()
                    item.setTextAlignment(Qt.AlignCenter)
                    self.setItem(r, c, item)
                item.setText(f"f {_pct(df)} | s {_pct(ds)} %" if math.isfinite(pv) else "—")
                item.setToolTip(f"{sym} at λ/L {self.points[r]:g}: formula {fv:.4g}, strip {sv:.4g}, 3D {pv:.4g}")
                item.setBackground(QBrush(deviation_color(ds)))
