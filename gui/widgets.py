"""Small widgets: the spreadsheet view (TSV copy/paste), the body plan, the hull views, the
formula-vs-strip table, the conventions dialog, and the event-loop block meter."""

from __future__ import annotations

import math
import time

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QObject, Qt, QTimer
from PySide6.QtGui import QBrush, QColor, QGuiApplication, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView,
    QDialog,
    QDialogButtonBox,
    QHBoxLayout,
    QHeaderView,
    QTableView,
    QTableWidget,
    QTableWidgetItem,
    QTextBrowser,
    QVBoxLayout,
    QWidget,
)

from . import bridge, curves
from .models import tsv_block


class SheetView(QTableView):
    """A table view that copies the selection as TSV and pastes TSV at the current cell."""

    def __init__(self, model, parent=None):
        super().__init__(parent)
        self.setModel(model)
        self.setSelectionMode(QAbstractItemView.ContiguousSelection)
        self.setAlternatingRowColors(True)
        self.verticalHeader().setDefaultSectionSize(20)
        self.horizontalHeader().setStretchLastSection(True)
        self.setEditTriggers(QAbstractItemView.DoubleClicked | QAbstractItemView.EditKeyPressed
                             | QAbstractItemView.AnyKeyPressed | QAbstractItemView.SelectedClicked)

    def keyPressEvent(self, event):
        if event.matches(QKeySequence.Copy):
            self.copy_selection()
            return
        if event.matches(QKeySequence.Paste):
            self.paste()
            return
        super().keyPressEvent(event)

    def selection_tsv(self) -> str:
        idx = self.selectedIndexes()
        if not idx:
            return ""
        rows = sorted({i.row() for i in idx})
        cols = sorted({i.column() for i in idx})
        m = self.model()
        lines = []
        for r in rows:
            lines.append("\t".join(str(m.data(m.index(r, c), Qt.EditRole) or "") for c in cols))
        return "\n".join(lines) + "\n"

    def copy_selection(self):
        QGuiApplication.clipboard().setText(self.selection_tsv())

    def paste(self, text: str | None = None) -> int:
        if text is None:
            text = QGuiApplication.clipboard().text()
        block = tsv_block(text)
        if not block:
            return 0
        cur = self.currentIndex()
        row, col = (cur.row(), cur.column()) if cur.isValid() else (0, 0)
        return self.model().paste_block(max(row, 0), max(col, 0), block)


class BodyPlan(pg.PlotWidget):
    """Body plan: fore-body sections on the right (+y), aft-body on the left (−y), height above base up."""

    def __init__(self, parent=None):
        super().__init__(parent)
        p = self.getPlotItem()
        p.setTitle("body plan", size="9pt")
        p.setAspectLocked(True)
        p.showGrid(x=True, y=True, alpha=0.2)
        p.setLabel("bottom", "y", units="m")
        p.setLabel("left", "z above base", units="m")
        self._fwd = p.plot([], [], pen=pg.mkPen("#1f5fbf", width=1.2), connect="finite")
        self._aft = p.plot([], [], pen=pg.mkPen("#d62728", width=1.2), connect="finite")
        self._wl = p.plot([], [], pen=pg.mkPen("#2ca02c", width=1, style=Qt.DashLine))

    def set_sections(self, sections, draft: float | None = None):
        """sections: [(x, y (n,), z (n,))] with z height above base."""
        fy, fz, ay, az = [], [], [], []
        ymax = 0.0
        for x, y, z in sections:
            tgt_y, tgt_z, sgn = (fy, fz, 1.0) if x >= 0 else (ay, az, -1.0)
            tgt_y.extend(list(sgn * np.asarray(y)) + [np.nan])
            tgt_z.extend(list(np.asarray(z)) + [np.nan])
            if len(y):
                ymax = max(ymax, float(np.nanmax(y)))
        self._fwd.setData(np.array(fy, float), np.array(fz, float), connect="finite")
        self._aft.setData(np.array(ay, float), np.array(az, float), connect="finite")
        if draft is not None and math.isfinite(draft) and ymax > 0:
            self._wl.setData([-1.1 * ymax, 1.1 * ymax], [draft, draft])
        else:
            self._wl.setData([], [])

    def curve_data(self):
        return self._fwd.getData(), self._aft.getData()


class HullView(QWidget):
    """Hull tab: sectional-area curve, waterline and the hydrostatics table."""

    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QHBoxLayout(self)
        plots = QWidget()
        pl = QVBoxLayout(plots)
        pl.setContentsMargins(0, 0, 0, 0)
        self.area = pg.PlotWidget(title="sectional area A(x)")
        self.area.setLabel("bottom", "x (forward from midship)", units="m")
        self.area.setLabel("left", "A", units="m²")
        # pyqtgraph's SI prefix scales the number, not the square: 0.0341 m² showed as "34 mm²"
        self.area.getAxis("left").enableAutoSIPrefix(False)
        self.wl = pg.PlotWidget(title="waterline half-breadth b(x)")
        self.wl.setLabel("bottom", "x (forward from midship)", units="m")
        self.wl.setLabel("left", "b", units="m")
        self.wl.setXLink(self.area)
        for w in (self.area, self.wl):
            w.showGrid(x=True, y=True, alpha=0.2)
        self._area = self.area.plot([], [], pen=pg.mkPen("#1f5fbf", width=2))
        self._wlc = self.wl.plot([], [], pen=pg.mkPen("#1f5fbf", width=2))
        pl.addWidget(self.area)
        pl.addWidget(self.wl)
        lay.addWidget(plots, 3)
        self.table = QTableWidget(0, 3)
        self.table.setHorizontalHeaderLabels(["hydrostatics (geometry)", "value", "unit"])
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.Stretch)
        self.table.horizontalHeader().setSectionResizeMode(2, QHeaderView.ResizeToContents)
        self.table.setEditTriggers(QAbstractItemView.NoEditTriggers)
        lay.addWidget(self.table, 2)

    def set_hull(self, panels, hydro: dict | None, fields: dict | None = None):
        """panels: the hull's PanelSet (or None); hydro: {name: value}; fields: {name: (unit, description)}
        (engine.field_info of the hydrostatics record): the unit column and each name's tooltip."""
        if panels is not None:
            self._area.setData(np.asarray(panels.x), np.asarray(panels.area))
            self._wlc.setData(np.asarray(panels.x), np.asarray(panels.half_breadth))
        else:
            self._area.setData([], [])
            self._wlc.setData([], [])
        hydro = hydro or {}
        self.table.setRowCount(len(hydro))
        fields = fields or {}
        for r, (k, v) in enumerate(hydro.items()):
            unit, doc = fields.get(k, ("", ""))
            name = QTableWidgetItem(k)
            name.setToolTip(doc)
            self.table.setItem(r, 0, name)
            self.table.setItem(r, 1, QTableWidgetItem(f"{v:.6g}" if isinstance(v, float) else str(v)))
            self.table.setItem(r, 2, QTableWidgetItem("" if unit == "-" else unit))


_BAND_COLOR = {"green": (200, 240, 200), "amber": (255, 240, 170), "red": (255, 190, 190),
               "unknown": (235, 235, 235)}


def deviation_color(dev: float) -> QColor:
    """The colour of the engine's deviation band (bridge.deviation_band): green, amber, red; grey when unknown."""
    return QColor(*_BAND_COLOR[bridge.deviation_band(dev)])


class CompareTable(QTableWidget):
    """Formula vs strip at λ/L 0.5, 0.7, 1.0, 1.5 (seed 000's check points), coloured by deviation."""

    def __init__(self, parent=None):
        super().__init__(len(curves.CHECK_POINTS), len(curves.COMPARE), parent)
        self.setHorizontalHeaderLabels([c[0] for c in curves.COMPARE])
        self.setVerticalHeaderLabels([f"λ/L {p:g}" for p in curves.CHECK_POINTS])
        self.horizontalHeader().setSectionResizeMode(QHeaderView.Stretch)
        self.setEditTriggers(QAbstractItemView.NoEditTriggers)
        self.verticalHeader().setDefaultSectionSize(20)
        self.setToolTip("deviation of the formula from strip, (formula − strip)/|strip|; the values are in each "
                        f"cell's tooltip; {bridge.deviation_legend()}")
        self.cells: dict[tuple[int, int], tuple[float, float, float]] = {}

    def set_values(self, table: dict[str, tuple[np.ndarray, np.ndarray]]):
        """table: {column: (formula values (4,), strip values (4,))}. Items are made once and updated in
        place, and only the cells whose numbers changed are touched (each touch repaints the cell)."""
        for c, (col, _key) in enumerate(curves.COMPARE):
            f, s = table.get(col, (np.full(4, np.nan), np.full(4, np.nan)))
            dev = curves.deviation(np.asarray(f, float), np.asarray(s, float))
            for r in range(len(curves.CHECK_POINTS)):
                fv, sv, dv = float(f[r]), float(s[r]), float(dev[r])
                old = self.cells.get((r, c))
                if old is not None and all(a == b or (a != a and b != b) for a, b in zip(old, (fv, sv, dv))):
                    continue
                self.cells[(r, c)] = (fv, sv, dv)
                if math.isfinite(dv):
                    text = f"{100 * dv:+.0f} %"
                elif math.isfinite(fv):
                    text = f"{fv:.3g} / —"
                else:
                    text = "—"
                item = self.item(r, c)
                if item is None:
                    item = QTableWidgetItem()
                    item.setTextAlignment(Qt.AlignCenter)
                    self.setItem(r, c, item)
                item.setText(text)
                item.setToolTip(f"formula {fv:.4g}, strip {sv:.4g}")
                item.setBackground(QBrush(deviation_color(dv)))


CONVENTIONS_HTML = """
<h3>SeaSheet conventions</h3>
<ul>
<li><b>Units</b>: SI (m, s, kg, N, rad); degrees only where a name says so (headings β).</li>
<li><b>Axes</b> (seed 001): x forward, y starboard, z down; origin O at midship on the still waterline.
Forces, moments, added mass, damping and motions are about the centre of gravity G.</li>
<li><b>Time factor</b> e<sup>+iωt</sup>; complex amplitudes per unit wave amplitude ζ<sub>a</sub>, phase
relative to the incident wave ζ<sub>a</sub>e<sup>iωt</sup> at O (elevation positive downward).</li>
<li><b>Headings</b>: β = 180° head seas, 90° waves from port travelling to starboard.</li>
<li><b>Frequencies</b> (seed 001's letters): ω<sub>0</sub> wave, ω encounter (ω<sub>e</sub> in the x-axis
switch), k<sub>0</sub> = ω<sub>0</sub>²/g, K = ω²/g. Seed 000 swaps the letters; SeaSheet converts.</li>
<li><b>DOF order</b>: surge, sway, heave, roll, pitch, yaw.</li>
<li><b>Steady forces</b>: added resistance positive opposing forward motion; sway force positive to
starboard (+y); yaw moment positive about +z (bow to starboard).</li>
</ul>
<h3>Seed non-dimensional forms (units switch)</h3>
<ul>
<li>A33: K·A33/(ρBL), A55: K·A55/(ρBL³), B33: K·B33/(ρBLω<sub>e</sub>), B55: K·B55/(ρBL³ω<sub>e</sub>),
K = ω<sub>e</sub>²/g (seed 000 Figs. 2.5, 3.4); couplings A35, A53 by K/(ρBL²), B35, B53 by
K/(ρBL²ω<sub>e</sub>), by analogy (the seed gives no form).</li>
<li>Heave forces E/(ρgζ<sub>a</sub>BL), pitch moments E/(ρgζ<sub>a</sub>BL²) (seed 000 (4.10)-(4.11)).</li>
<li>Motions: translations X/ζ<sub>a</sub>, rotations X/(k<sub>0</sub>ζ<sub>a</sub>) (seed 001 Fig. 6).</li>
<li>Added resistance and sway force /(ρgζ<sub>a</sub>²B²/L), yaw moment /(ρgζ<sub>a</sub>²LB) (seed 001 (243)).</li>
</ul>
<h3>Methods</h3>
<p><b>Strip</b>: Kashiwagi's Improved New Strip Method (seed 001): 2D BEM per section, direct diffraction,
forward speed, EXACT / NSM / STF exciting forces, Kochin functions and steady forces.
<b>Formula</b>: Matsui, Shinomoto &amp; Sugimoto (seed 000) for A33, A55, B33, B55, E3S, E5S, completed with
Froude-Krylov, restoring, a formula RAO and empirical added resistance (STAwave-2; Liu &amp; Papanikolaou 2020).</p>
<p>Comparison table: <code>engine.compare</code> of the strip run and the formulas at its conditions (the
numbers the report and the API give), at λ/L 0.5, 0.7, 1.0, 1.5 for the chosen speed and heading;
deviation (|formula| − |strip|)/|strip|; {legend}. R_AW: the formula side's
Liu &amp; Papanikolaou (2020) against strip EXACT, free body.</p>
<p><b>Formula extrapolation</b> (toolbar): outside the fitted ranges of seed 000's corrections (2π/(KL) and
λ/L in 0.5-1.5), <i>seed</i> evaluates (2.9), (2.10), (3.11), (4.12) as printed; <i>hold</i> holds each
correction at its nearer range end, which keeps the long-wave limits. Identical inside the ranges.</p>
<h3>Offsets</h3>
<p>Two layouts, as <code>engine.load_hull</code> reads them: <i>points per section</i> (station, x, y, z) or
<i>stations × waterlines</i> (first row: waterline heights z above base; each row: x and the half-breadths).
x forward from midship, z above the base line, m. Switching converts the table: grid → points is exact;
points → grid is exact when all sections' points lie on common waterlines, else interpolated (the status
line says by how much), and impossible for a contour that folds back in height.</p>
""".replace("{legend}", bridge.deviation_legend())


class ConventionsDialog(QDialog):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.setWindowTitle("About SeaSheet: conventions and normalisations")
        lay = QVBoxLayout(self)
        self.text = QTextBrowser()
        self.text.setHtml(CONVENTIONS_HTML)
        lay.addWidget(self.text)
        bb = QDialogButtonBox(QDialogButtonBox.Close)
        bb.rejected.connect(self.close)
        lay.addWidget(bb)
        self.resize(640, 560)


class BlockMeter(QObject):
    """Measures the longest gap between ticks of a fast GUI-thread timer: how long the event loop was blocked."""

    def __init__(self, interval_ms: int = 5, parent=None):
        super().__init__(parent)
        self._timer = QTimer(self)
        self._timer.setInterval(interval_ms)
        self._timer.timeout.connect(self._tick)
        self._last = None
        self.max_gap_ms = 0.0
        self.ticks = 0

    def start(self):
        self.max_gap_ms, self.ticks = 0.0, 0
        self._last = time.perf_counter()
        self._timer.start()

    def stop(self) -> float:
        self._tick()
        self._timer.stop()
        return self.max_gap_ms

    def _tick(self):
        now = time.perf_counter()
        if self._last is not None:
            self.max_gap_ms = max(self.max_gap_ms, 1000.0 * (now - self._last))
        self._last = now
        self.ticks += 1
