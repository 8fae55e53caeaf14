"""Tabs of pyqtgraph plots: built once, updated with setData (STYLE.md habit 8).

Within a tab every plot shares the x-axis (linked views); a vertical cross-hair follows the mouse in
all of them and a read-out line lists every visible curve at the cursor. Clicking a legend entry
toggles its series (pyqtgraph's legend samples do this). Each plot exports PNG/SVG/CSV from its
context menu (pyqtgraph's "Export…") and through :meth:`PlotTab.export`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyqtgraph as pg
import pyqtgraph.exporters  # noqa: F401 - registers the PNG/SVG/CSV exporters
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QGridLayout, QLabel, QVBoxLayout, QWidget

COLORS = ("#1f5fbf", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b")
STYLES = {"solid": Qt.SolidLine, "dash": Qt.DashLine, "dot": Qt.DotLine, "dashdot": Qt.DashDotLine,
          "dashdotdot": Qt.DashDotDotLine}

pg.setConfigOptions(antialias=True, background="w", foreground="k")


def link_x_by_value(plots):
    """Every plot shows the x range of the one last changed (auto-range, pan, zoom), value for value.

    pyqtgraph's ``setXLink`` lines linked views up on screen instead: in a grid, a plot whose view box is
    a few pixels narrower than the first's (another y-axis width, another column) showed another λ/L
    range (0.43-1.54 beside 0.43-1.57), and one below a wider axis started 0.1 later."""
    plots = list(plots)
    busy = []

    def follow(source, rng):
        if busy:
            return
        busy.append(1)
        try:
            for p in plots:
                if p.getViewBox() is not source and tuple(p.getViewBox().viewRange()[0]) != tuple(rng):
                    p.getViewBox().setXRange(rng[0], rng[1], padding=0)
        finally:
            busy.clear()

    for p in plots[1:]:
        p.getViewBox().enableAutoRange(x=False)  # the first plot's auto-range sets the x range of all
    for p in plots:
        p.getViewBox().sigXRangeChanged.connect(follow)


class _LazyPlots:
    """Plots built on first use (drawing, or reading ``plots``/``curves``), so a window only pays for the
    tabs it shows: a pyqtgraph PlotWidget costs about 20 ms to construct. Subclasses fill ``_plots`` and
    ``_curves`` in ``_build``."""

    _built = False

    @property
    def built(self) -> bool:
        return self._built

    @property
    def plots(self) -> dict:
        self.ensure_built()
        return self._plots

    @property
    def curves(self) -> dict:
        self.ensure_built()
        return self._curves

    def showEvent(self, event):
        self.ensure_built()
        super().showEvent(event)

    def ensure_built(self):
        if self._built:
            return
        self._built = True
        self._build()


class PlotTab(_LazyPlots, QWidget):
    """A grid of plots for one tab of ``curves.TABS``.

    The plots are built on first use (drawing, or reading ``plots``/``curves``/``widgets``), so a
    window only pays for the tabs it shows: a pyqtgraph PlotWidget costs about 20 ms to construct.
    """

    def __init__(self, name: str, specs, columns: int = 2, parent=None):
        super().__init__(parent)
        self.name = name
        self.specs = tuple(specs)
        self._columns = columns
        self._plots: dict[str, pg.PlotItem] = {}
        self._curves: dict[tuple[str, str], pg.PlotDataItem] = {}
        self._widgets: dict[str, pg.PlotWidget] = {}
        self._lines: list[pg.InfiniteLine] = []
        self._data: dict[tuple[str, str], tuple[np.ndarray, np.ndarray]] = {}
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        self._grid = QGridLayout()
        lay.addLayout(self._grid, 1)
        self.readout = QLabel(" ")
        self.readout.setTextInteractionFlags(Qt.TextSelectableByMouse)
        self.readout.setWordWrap(True)
        lay.addWidget(self.readout)

    @property
    def widgets(self) -> dict:
        self.ensure_built()
        return self._widgets

    def _build(self):
        for n, spec in enumerate(self.specs):
            w = pg.PlotWidget()
            w.setMinimumSize(160, 120)
            p = w.getPlotItem()
            p.showGrid(x=True, y=True, alpha=0.25)
            p.addLegend(offset=(-5, 5), labelTextSize="8pt", verSpacing=-6,
                        brush=pg.mkBrush(255, 255, 255, 140), pen=pg.mkPen("#ccc"))
            p.setTitle(spec.title, size="9pt")
            for s in spec.series:
                wide = s.side in ("strip", "3d")
                pen = pg.mkPen(COLORS[s.color % len(COLORS)], width=2 if wide else 1.6, style=STYLES[s.style])
                self._curves[(spec.key, s.label)] = p.plot([], [], pen=pen, name=s.label)
            line = pg.InfiniteLine(angle=90, movable=False, pen=pg.mkPen("#888", width=1, style=Qt.DashLine))
            line.setVisible(False)
            p.addItem(line, ignoreBounds=True)
            self._lines.append(line)
            self._plots[spec.key] = p
            self._widgets[spec.key] = w
            w.scene().sigMouseMoved.connect(lambda pos, p=p: self._mouse_moved(p, pos))
            self._grid.addWidget(w, n // self._columns, n % self._columns)
        link_x_by_value(self._plots.values())

    # ---------------------------------------------------------------- data
    def set_axes(self, xlabel: str, xunit: str, ylabels: dict[str, tuple[str, str]]):
        state = (xlabel, xunit, tuple(sorted(ylabels.items())))
        if state == getattr(self, "_axes_state", None):
            return  # axis labels are costly to re-lay out; only touch them when they change
        self._axes_state = state
        for key, p in self.plots.items():
            p.setLabel("bottom", xlabel, units=None if not xunit else xunit)
            lab, unit = ylabels.get(key, ("", ""))
            p.setLabel("left", lab, units=None)

    def set_series(self, key: str, label: str, x, y):
        """Update one curve (empty arrays hide it); NaN gaps are left as gaps."""
        c = self.curves[(key, label)]
        if x is None or y is None or len(x) == 0:
            c.setData([], [])
            self._data.pop((key, label), None)
            return
        x = np.asarray(x, dtype=float)
        y = np.asarray(y, dtype=float)
        c.setData(x, y, connect="finite")
        self._data[(key, label)] = (x, y)

    def settle(self):
        """Apply the pending auto-range now, on this thread, rather than in the paint: pyqtgraph
        auto-ranges a view while painting it, and the axis change then asks for a second (and third)
        paint of every plot. Settled before the paint, a data change costs one."""
        for p in self._plots.values():
            vb = p.getViewBox()
            if getattr(vb, "_autoRangeNeedsUpdate", False):
                vb.updateAutoRange()
            vb.updateMatrix()  # the view transform too (else applied in the paint, asking for another)

    def set_zero(self, key: str, zero: bool):
        """``zero``: every curve drawn is exactly 0 (by symmetry): the y-axis spans ±1 of the plot's unit
        instead of whatever range the last non-zero curves left; otherwise the y-axis auto-ranges again."""
        zeros = self.__dict__.setdefault("_zero", set())
        vb = self.plots[key].getViewBox()
        if zero:
            zeros.add(key)
            if tuple(vb.viewRange()[1]) != (-1.0, 1.0):
                vb.setYRange(-1.0, 1.0, padding=0)
        elif key in zeros:
            zeros.discard(key)
            vb.enableAutoRange(y=True)

    def set_note(self, key: str, note: str, tip: str = ""):
        """A short note after the plot's title (a title wider than its plot is cut), and the whole
        explanation ``tip`` (default: the note) in the plot's tooltip."""
        notes = self.__dict__.setdefault("_notes", {})
        if notes.get(key) == note and self.widgets[key].toolTip() == (tip or note):
            return
        notes[key] = note
        spec = next(s for s in self.specs if s.key == key)
        color = "#b45309" if note.startswith("⚠") else "#888"  # a warning stands out from a plain note
        title = spec.title if not note else f"{spec.title} <span style='color:{color}'>({note})</span>"
        self.plots[key].setTitle(title, size="9pt")
        self.widgets[key].setToolTip(tip or note)

    def data(self, key: str, label: str):
        return self._data.get((key, label))

    def autorange(self):
        for p in self.plots.values():
            p.enableAutoRange()

    # ---------------------------------------------------------------- cross-hair
    def _mouse_moved(self, plot: pg.PlotItem, pos):
        if not plot.sceneBoundingRect().contains(pos):
            return
        x = plot.vb.mapSceneToView(pos).x()
        self.show_crosshair(x)

    def show_crosshair(self, x: float):
        for line in self._lines:
            line.setPos(x)
            line.setVisible(True)
        self.readout.setText(self.read_at(x))

    def read_at(self, x: float) -> str:
        """'x = … | key: label value, …' for every visible curve at x."""
        parts = [f"x = {x:.4g}"]
        for spec in self.specs:
            vals = []
            for s in spec.series:
                d = self._data.get((spec.key, s.label))
                if d is None or not self.curves[(spec.key, s.label)].isVisible():
                    continue
                xs, ys = d
                ok = np.isfinite(xs) & np.isfinite(ys)
                if ok.sum() < 1:
                    continue
                xs, ys = xs[ok], ys[ok]
                order = np.argsort(xs)
                xs, ys = xs[order], ys[order]
                if x < xs[0] or x > xs[-1]:
                    continue
                vals.append(f"{s.label} {np.interp(x, xs, ys):.4g}")
            if vals:
                parts.append(f"{spec.key}: " + ", ".join(vals))
        return "  |  ".join(parts)

    # ---------------------------------------------------------------- export
    def export(self, key: str, path) -> Path:
        """Export one plot to PNG, SVG or CSV (by the file's extension)."""
        path = Path(path)
        item = self.plots[key]
        ext = path.suffix.lower()
        if ext == ".png":
            ex = pg.exporters.ImageExporter(item)
            ex.parameters()["width"] = max(400, int(self.widgets[key].width() * 2))
        elif ext == ".svg":
            return self._export_svg(key, path)
        elif ext == ".csv":
            ex = pg.exporters.CSVExporter(item)
        else:
            raise ValueError(f"export to .png, .svg or .csv, not {ext!r}")
        ex.export(str(path))
        return path


    def _export_svg(self, key: str, path: Path) -> Path:
        title = next(s.title for s in self.specs if s.key == key)
        return write_svg(self.plots[key], path, title)


def write_svg(item, path, title: str = "SeaSheet plot") -> Path:
    """SVG of a plot item through Qt's own generator: pyqtgraph 0.14's SVGExporter fails on the path
    syntax Qt 6.12 writes ("not enough values to unpack"), so SeaSheet renders the scene itself."""
    from PySide6.QtCore import QRectF, QSize
    from PySide6.QtGui import QPainter
    from PySide6.QtSvg import QSvgGenerator

    src = item.sceneBoundingRect()
    gen = QSvgGenerator()
    gen.setFileName(str(path))
    gen.setSize(QSize(int(src.width()), int(src.height())))
    gen.setViewBox(QRectF(0, 0, src.width(), src.height()))
    gen.setTitle(title)
    gen.setDescription("SeaSheet plot")
    painter = QPainter(gen)
    try:
        item.scene().render(painter, QRectF(0, 0, src.width(), src.height()), src)
    finally:
        painter.end()
    return Path(path)


class QtSVGExporter(pg.exporters.Exporter):
    """The plots' context menu "Export…" entry for SVG that works with Qt 6.12 (see :func:`write_svg`)."""

    Name = "SVG (SeaSheet, Qt generator)"
    allowCopy = False

    def __init__(self, item):
        super().__init__(item)

    def parameters(self):
        return None

    def export(self, fileName=None, toBytes=False, copy=False):
        if fileName is None:
            self.fileSaveDialog(filter=["*.svg"])
            return None
        item = self.item if hasattr(self.item, "sceneBoundingRect") else self.item.getPlotItem()
        return write_svg(item, fileName)


QtSVGExporter.register()


class SectionsTab(_LazyPlots, QWidget):
    """2D coefficients of every section at one encounter frequency, along the length (seed 001 §3):
    a22, a33, a44 and b22, b33, b44 per unit length, about O of each section (engine.solve_section)."""

    KEYS = (("a22", 0, 0, "added mass", "kg/m"), ("a33", 1, 1, "added mass", "kg/m"),
            ("a44", 2, 2, "added mass", "kg·m"), ("b22", 0, 0, "damping", "kg/(m·s)"),
            ("b33", 1, 1, "damping", "kg/(m·s)"), ("b44", 2, 2, "damping", "kg·m/s"))

    def __init__(self, parent=None):
        super().__init__(parent)
        from PySide6.QtWidgets import QComboBox, QHBoxLayout

        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        top = QHBoxLayout()
        top.addWidget(QLabel("wavelength λ/L:"))
        self.wavelength = QComboBox()
        for v in (0.5, 0.7, 1.0, 1.2, 1.5, 2.0):
            self.wavelength.addItem(f"{v:g}", v)
        self.wavelength.setCurrentIndex(2)
        top.addWidget(self.wavelength)
        self.info = QLabel("")
        top.addWidget(self.info, 1)
        lay.addLayout(top)
        self._grid = QGridLayout()
        lay.addLayout(self._grid, 1)
        self._plots: dict[str, pg.PlotItem] = {}
        self._curves: dict[str, pg.PlotDataItem] = {}

    def _build(self):
        """The six plots, x-linked (built on first use, see _LazyPlots)."""
        for n, (key, _a, _b, kind, unit) in enumerate(self.KEYS):
            w = pg.PlotWidget()
            p = w.getPlotItem()
            p.setTitle(f"{key} ({kind} per unit length)", size="9pt")
            p.showGrid(x=True, y=True, alpha=0.25)
            p.setLabel("bottom", "x (forward from midship)", units="m")
            p.setLabel("left", unit)
            self._curves[key] = p.plot([], [], pen=pg.mkPen(COLORS[0], width=2), symbol="o", symbolSize=3)
            self._plots[key] = p
            self._grid.addWidget(w, n // 3, n % 3)
        link_x_by_value(self._plots.values())

    def lam(self) -> float:
        return float(self.wavelength.currentData())

    def set_data(self, x, A, B, note: str = ""):
        """x (n_sec,), A and B (n_sec, 3, 3) over sway, heave, roll; None clears."""
        for key, a, b, kind, _u in self.KEYS:
            if x is None:
                self.curves[key].setData([], [])
                continue
            M = A if kind == "added mass" else B
            self.curves[key].setData(np.asarray(x, float), np.asarray(M, float)[:, a, b])
        self.info.setText(note)

    def data(self, key):
        return self.curves[key].getData()
