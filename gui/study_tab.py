"""The Study tab: parameter ranges, a design-space study run in the worker, trends of formula against strip.

The study (engine/study, docs/study.md) is a seeded Latin hypercube over the ranges ticked, around the
window's current particulars. It runs in gui/worker.py's thread (the engine's generator through
gui/bridge.py, cancel between yields); the variants themselves run on a local process pool or in this
process. Two plots: the quantity against a parameter (formula ▲, strip ●) and strip against formula
(the diagonal is agreement), both coloured by a parameter. Clicking a point shows that variant, and
"Open in window" makes its hull the window's.
"""

from __future__ import annotations

import math

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from . import bridge
from .worker import RunController

RANGES = {"Cb": (0.55, 0.75, True), "L/B": (5.5, 7.5, True), "B/d": (2.4, 3.2, False), "Cw": (0.72, 0.86, False),
          "LCB/L": (-0.02, 0.02, False)}
"""Parameter: (low, high, ticked by default)."""

WHERE = {"local pool (one worker per core)": "pool", "this process": "inprocess"}
_CMAP = pg.colormap.get("viridis")


def _numbers(text: str) -> list[float]:
    return [float(t) for t in text.replace(";", ",").replace(" ", ",").split(",") if t.strip()]


class StudyTab(QWidget):
    """The tab (see the module docstring). ``base()`` gives the particulars dict the variants start from;
    ``open_hull(hull, name)`` shows a variant's hull in the window."""

    finished = Signal(object)  # the StudyResult
    opened = Signal(int)  # a variant's index, when its point is clicked

    def __init__(self, base=None, open_hull=None, parent=None):
        super().__init__(parent)
        self._base, self._open_hull = base, open_hull
        self.result = None
        self.selected: int | None = None
        self.controller = RunController(self)
        self.controller.progress.connect(self._on_progress)
        self.controller.finished.connect(self._on_finished)
        self.controller.cancelled.connect(lambda: self._end("cancelled"))
        self.controller.failed.connect(lambda msg: self._end(f"failed: {msg}"))
        controls = QScrollArea()  # the tab never sets the window's minimum size (1280 × 720 must fit)
        inner = self._build_controls()
        controls.setWidget(inner)
        controls.setWidgetResizable(True)
        controls.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        controls.setMinimumWidth(250)
        controls.setMaximumWidth(380)
        left = QWidget()
        lv = QVBoxLayout(left)
        lv.setContentsMargins(0, 0, 0, 0)
        lv.addLayout(self._build_run_row())  # Run, progress and status stay in view above the scrolled inputs
        lv.addWidget(controls, 1)
        left.setMaximumWidth(380)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(left, 0)
        lay.addWidget(self._build_plots(), 1)

    # ------------------------------------------------------------------ controls
    def _build_controls(self) -> QWidget:
        box = QWidget()
        v = QVBoxLayout(box)
        grid = QGridLayout()
        grid.addWidget(QLabel("vary"), 0, 0)
        grid.addWidget(QLabel("low"), 0, 1)
        grid.addWidget(QLabel("high"), 0, 2)
        self.vary: dict[str, tuple[QCheckBox, QDoubleSpinBox, QDoubleSpinBox]] = {}
        for r, (name, (lo, hi, on)) in enumerate(RANGES.items(), start=1):
            cb = QCheckBox(name)
            cb.setChecked(on)
            spins = []
            for val in (lo, hi):
                s = QDoubleSpinBox()
                s.setDecimals(3)
                s.setRange(-1.0, 100.0)
                s.setSingleStep(0.01)
                s.setValue(val)
                s.setMaximumWidth(70)  # the controls' column must show low and high at 1280 × 720
                spins.append(s)
            grid.addWidget(cb, r, 0)
            grid.addWidget(spins[0], r, 1)
            grid.addWidget(spins[1], r, 2)
            self.vary[name] = (cb, spins[0], spins[1])
        grid.setColumnStretch(3, 1)  # the three columns at their own widths, so 'high' stays in view
        v.addLayout(grid)
        form = QFormLayout()
        self.n_variants = QSpinBox()
        self.n_variants.setRange(1, 5000)
        self.n_variants.setValue(20)
        self.seed = QSpinBox()
        self.seed.setRange(0, 10**6)
        self.seed.setValue(1)
        self.froude = QLineEdit("0.1, 0.2")
        self.headings = QLineEdit("180")
        self.wavelengths = QLineEdit("0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.7, 2.0")
        self.wavelengths.setCursorPosition(0)  # the list's start in view, not its end
        self.hs = QDoubleSpinBox()
        self.hs.setRange(0.1, 20.0)
        self.hs.setValue(3.0)
        self.tp = QDoubleSpinBox()
        self.tp.setRange(1.0, 30.0)
        self.tp.setValue(10.0)
        self.n_panels = QSpinBox()
        self.n_panels.setRange(4, 400)
        self.n_panels.setValue(16)
        self.n_sections = QSpinBox()
        self.n_sections.setRange(2, 400)
        self.n_sections.setSingleStep(2)
        self.n_sections.setValue(24)
        self.where = QComboBox()
        self.where.addItems(list(WHERE))
        for label, w, tip in (("variants (LHS)", self.n_variants, "number of variants of a seeded Latin hypercube"),
                              ("seed", self.seed, "the same seed gives the same variants"),
                              ("Froude numbers", self.froude, "comma separated"),
                              ("headings, deg", self.headings, "180 head seas"),
                              ("λ/L", self.wavelengths, "the RAO peaks are searched on these"),
                              ("Hs, m", self.hs, "sea state of the mean added resistance (ITTC/Bretschneider, engine.seaway)"),
                              ("Tp, s", self.tp, "peak period of that sea state"),
                              ("panels / half section", self.n_panels, "strip options"),
                              ("section intervals", self.n_sections, "even"),
                              ("run on", self.where, "the variants' executor")):
            w.setToolTip(tip)
            form.addRow(label, w)
        v.addLayout(form)
        v.addStretch(1)
        return box

    def _build_run_row(self) -> QVBoxLayout:
        v = QVBoxLayout()
        row = QHBoxLayout()
        self.run_button = QPushButton("▶ Run study")
        self.run_button.clicked.connect(self.run)
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.controller.cancel)
        row.addWidget(self.run_button)
        row.addWidget(self.cancel_button)
        v.addLayout(row)
        self.bar = QProgressBar()
        self.bar.setRange(0, 1000)
        v.addWidget(self.bar)
        self.status = QLabel("set the ranges and run: the variants start from the window's particulars")
        self.status.setWordWrap(True)
        v.addWidget(self.status)
        return v

    def _build_plots(self) -> QWidget:
        box = QWidget()
        v = QVBoxLayout(box)
        row = QHBoxLayout()
        self.quantity = QComboBox()
        self.x_param = QComboBox()
        self.colour = QComboBox()
        self.condition = QComboBox()
        for label, w in (("quantity", self.quantity), ("against", self.x_param), ("colour by", self.colour),
                         ("at", self.condition)):
            row.addWidget(QLabel(label))
            row.addWidget(w, 1)
            w.setSizeAdjustPolicy(QComboBox.AdjustToMinimumContentsLengthWithIcon)
            w.setMinimumContentsLength(4)
            w.currentIndexChanged.connect(self.redraw)
        v.addLayout(row)
        self.plots = pg.GraphicsLayoutWidget()
        self.plots.setMinimumSize(200, 150)
        self.trend = self.plots.addPlot(0, 0)
        self.versus = self.plots.addPlot(0, 1)
        self.versus.setLabel("bottom", "formula")
        self.versus.setLabel("left", "strip")
        for p in (self.trend, self.versus):
            p.showGrid(x=True, y=True, alpha=0.3)
        self.trend.addLegend(offset=(10, 10))
        self.formula_points = pg.ScatterPlotItem(symbol="t", size=9, name="formula ▲")
        self.strip_points = pg.ScatterPlotItem(symbol="o", size=9, name="strip ●")
        self.versus_points = pg.ScatterPlotItem(symbol="o", size=9)
        self.diagonal = pg.PlotCurveItem(pen=pg.mkPen((150, 150, 150), style=Qt.DashLine))
        self.trend.addItem(self.formula_points)
        self.trend.addItem(self.strip_points)
        self.versus.addItem(self.diagonal)
        self.versus.addItem(self.versus_points)
        for item in (self.formula_points, self.strip_points, self.versus_points):
            item.sigClicked.connect(self._on_clicked)
        for p in (self.trend, self.versus):
            for side in ("bottom", "left"):
                p.getAxis(side).enableAutoSIPrefix(False)  # Cb as 0.55, not 550 (×0.001)
        v.addWidget(self.plots, 1)
        below = QHBoxLayout()  # the clicked variant, beside the plots it was clicked on
        self.detail = QLabel("click a point to see its variant")
        self.detail.setWordWrap(True)
        self.detail.setTextInteractionFlags(Qt.TextSelectableByMouse)
        below.addWidget(self.detail, 1)
        self.open_button = QPushButton("Open this variant in the window")
        self.open_button.setEnabled(False)
        self.open_button.clicked.connect(self.open_selected)
        below.addWidget(self.open_button, 0, Qt.AlignTop)
        v.addLayout(below)
        return box

    def showEvent(self, event):
        self.fit_cb_range()
        super().showEvent(event)

    def fit_cb_range(self):
        """Keep the default Cb range below the window's Cw when Cw is not varied: Cb ≥ Cw is an impossible
        hull (hull_from_particulars refuses it), so a first run of the defaults would record failures. A high
        Cb the user typed (not the default) is left as it is."""
        base = self._base() if self._base is not None else {}
        cw = base.get("Cw") if isinstance(base, dict) else None
        _, lo, hi = self.vary["Cb"]
        default_hi = RANGES["Cb"][1]
        if not (isinstance(cw, (int, float)) and math.isfinite(cw)) or self.vary["Cw"][0].isChecked():
            return
        if getattr(self, "_cb_hi_fitted", None) not in (None, hi.value()) and hi.value() != default_hi:
            return  # typed by the user
        fit = min(default_hi, math.floor((cw - 0.01) * 100.0) / 100.0)
        if fit > lo.value():
            hi.setValue(fit)
            self._cb_hi_fitted = hi.value()

    # ------------------------------------------------------------------ the run
    def spec_dict(self) -> dict:
        """The study's JSON form from the controls and the window's particulars."""
        base = dict(self._base() if self._base is not None else {})
        base = {k: v for k, v in base.items() if isinstance(v, (int, float)) and math.isfinite(v)}
        params = {name: [lo.value(), hi.value()] for name, (cb, lo, hi) in self.vary.items() if cb.isChecked()}
        wl = _numbers(self.wavelengths.text())
        return {"name": "GUI study",
                "variants": {"kind": "lhs", "n": self.n_variants.value(), "seed": self.seed.value(), "parameters": params},
                "base": {"kind": "particulars", "particulars": base, "n_sections": self.n_sections.value()},
                "conditions": {"froude": _numbers(self.froude.text()), "headings_deg": _numbers(self.headings.text()),
                               "wavelength_ratios": wl},
                "strip_options": {"n_panels": self.n_panels.value()},
                "outputs": {"coefficients": {"wavelength_ratios": [1.0]}, "rao_peaks": {},
                            "seastate": {"Hs_m": [self.hs.value()], "Tp_s": [self.tp.value()]},
                            "operability": {"scatter": "example"}}}

    def run(self) -> bool:
        """Start the study in the worker; False (with the reason shown) when the inputs do not validate."""
        if self.controller.running():
            return False
        try:
            spec = bridge.study_spec(self.spec_dict())
        except (bridge.InputError, ValueError) as exc:
            self.status.setText(f"study: {exc}")
            return False
        where = WHERE[self.where.currentText()]
        self.run_button.setEnabled(False)
        self.cancel_button.setEnabled(True)
        self.bar.setValue(0)
        self.status.setText(f"running {spec.n_variants} variant(s)…")
        self.controller.start([lambda: bridge.iter_study(spec, where)])
        return True

    def _on_progress(self, frac: float, text: str):
        self.bar.setValue(int(round(1000 * frac)))
        self.status.setText(text)

    def _on_finished(self, results):
        self.set_result(results[0])
        self._end(self.result.summary())
        self.finished.emit(self.result)

    def _end(self, text: str):
        self.run_button.setEnabled(True)
        self.cancel_button.setEnabled(False)
        self.status.setText(text)

    def shutdown(self, timeout_ms: int = 30000) -> bool:
        return self.controller.shutdown(timeout_ms)

    # ------------------------------------------------------------------ plots
    def set_result(self, result):
        """Show a study's result (the selectors are filled from its quantities and parameters)."""
        self.result = result
        self._quantities = bridge.study_quantities(result)
        params = list(result.spec.variants.names) + ["L", "B", "d", "Cb", "Cw", "volume"]
        c = result.spec.conditions
        for combo, items in ((self.quantity, [q[0] for q in self._quantities]),
                             (self.x_param, list(dict.fromkeys(params))), (self.colour, list(dict.fromkeys(params))),
                             (self.condition, [f"Fn {f:g}, β {b:g}°" for f in c.froude for b in c.headings_deg])):
            combo.blockSignals(True)
            combo.clear()
            combo.addItems(items)
            combo.blockSignals(False)
        if self.colour.count() > 1:
            self.colour.setCurrentIndex(1)
        self.redraw()

    def _axis_values(self, name: str) -> np.ndarray:
        r = self.result
        return r.parameter(name) if name in r.spec.variants.names else r.hull_value(name)

    def redraw(self, *_):
        r = self.result
        if r is None or self.quantity.currentIndex() < 0:
            return
        label, unit, values = self._quantities[self.quantity.currentIndex()]
        nh = len(r.spec.conditions.headings_deg)
        k = max(self.condition.currentIndex(), 0)
        i, j = divmod(k, nh)
        f, s = values[:, 0, i, j], values[:, 1, i, j]
        x = self._axis_values(self.x_param.currentText())
        col = self._axis_values(self.colour.currentText())
        brushes = self._brushes(col)
        idx = np.arange(len(r))
        for item, y in ((self.formula_points, f), (self.strip_points, s)):
            ok = np.isfinite(x) & np.isfinite(y)
            item.setData(x=x[ok], y=y[ok], data=idx[ok], brush=[brushes[n] for n in idx[ok]])
        ok = np.isfinite(f) & np.isfinite(s)
        self.versus_points.setData(x=f[ok], y=s[ok], data=idx[ok], brush=[brushes[n] for n in idx[ok]])
        if ok.any():
            lo, hi = float(min(f[ok].min(), s[ok].min())), float(max(f[ok].max(), s[ok].max()))
            self.diagonal.setData([lo, hi], [lo, hi])
        else:
            self.diagonal.setData([], [])
        self.trend.setLabel("bottom", self.x_param.currentText())
        self.trend.setLabel("left", f"{label} ({unit})")
        self.trend.setTitle(f"{label}: colour by {self.colour.currentText()}")
        self.versus.setTitle(f"strip against formula ({unit})")

    @staticmethod
    def _brushes(values: np.ndarray) -> list:
        v = np.asarray(values, float)
        ok = np.isfinite(v)
        lo, hi = (float(v[ok].min()), float(v[ok].max())) if ok.any() else (0.0, 1.0)
        t = np.where(ok, (v - lo) / (hi - lo) if hi > lo else 0.5, 0.5)
        return [pg.mkBrush(_CMAP.map(float(x), mode="qcolor")) for x in t]

    def _on_clicked(self, _item, points, *_):
        if len(points):
            self.select(int(points[0].data()))

    def select(self, index: int):
        """Show variant ``index`` (what clicking its point does)."""
        r = self.result
        self.selected = index
        v, res = r.variants[index], r.results[index]
        lines = [f"variant {index}: " + ", ".join(f"{k} = {x:.4g}" for k, x in v.parameters)]
        lines.append(f"status: {res.status if res else 'not run'}" + (f" ({res.reason})" if res and res.reason else ""))
        if self.quantity.currentIndex() >= 0:
            label, unit, values = self._quantities[self.quantity.currentIndex()]
            f, s = values[index, 0].ravel()[0], values[index, 1].ravel()[0]
            lines.append(f"{label}: formula {f:.4g}, strip {s:.4g} {unit}")
        self.detail.setText("\n".join(lines))
        self.open_button.setEnabled(res is not None and res.status == "ok" and self._open_hull is not None)
        self.opened.emit(index)

    def open_selected(self):
        """Make the selected variant's hull the window's."""
        if self.selected is None or self._open_hull is None:
            return
        hull = self.result.hull(self.selected)
        self._open_hull(hull, f"study variant {self.selected}")
