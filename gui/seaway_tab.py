"""The Seaway tab: a sea state, its spectrum and response spectra, significant values over heading and
speed, the mean added resistance, an editable criteria table and the operability polar, formula and
strip side by side.

The tab keeps the engine's response sets (built once per strip result and point set); an edit of Hs,
the period or γ re-evaluates the spectrum and one contraction per side (``SeawayResult.with_spectrum``)
and pushes the curves with setData: the strip is never re-run. Criteria edits recompute operability
over the scatter from the same response sets. Polar convention (docs/seaway.md): 180° (head seas, waves
from ahead) at the top, 0° at the bottom, waves from port on the left, the mirrored starboard half on
the right; radius = operability in %.
"""

from __future__ import annotations

import time

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from . import bridge
from .plots import COLORS  # noqa: F401 - also applies the window's pyqtgraph style (white background)

SPECTRA = (("JONSWAP", "jonswap"), ("ITTC / Bretschneider", "ittc"), ("Pierson-Moskowitz", "pm"))
SPREADINGS = (("long-crested", ("long-crested", 2.0)), ("cos² (cos-n, n = 2)", ("cos-n", 2.0)),
              ("cos-2s, s = 10", ("cos-2s", 10.0)))
SIDE_PENS = {"strip": "#2F5597", "formula": "#C55A11"}
SPEED_STYLES = (Qt.SolidLine, Qt.DashLine, Qt.DotLine, Qt.DashDotLine)
CRITERIA_COLUMNS = ("on", "criterion", "response", "statistic", "limit", "unit")
ROLL_LINEARISATIONS = (("run's linearisation", "run"), ("stochastic in this sea state", "stochastic"))


class SeawayTab(QWidget):
    """The Seaway tab (module docstring). ``set_strip(result)`` gives it a strip result; the formula side
    is solved on the same conditions from the result's particulars."""

    redrawn = Signal(float)  # milliseconds from the edit to the curves holding the new data

    def __init__(self, parent=None):
        super().__init__(parent)
        self.sw = bridge.seaway()
        self.strip = self.formula = None
        self.results = {}        # side -> SeawayResult
        self.operability = {}    # side -> OperabilityResult
        self.criteria = None
        self.scatter = self.sw.ScatterDiagram.example()
        self.last_redraw_ms = float("nan")
        self.pending = None      # a strip result not yet taken (the tab was hidden)
        self._building = False
        self._build()

    # --- layout ---------------------------------------------------------------------------------
    def _build(self):
        form = QFormLayout()
        self.kind = QComboBox()
        for lab, key in SPECTRA:
            self.kind.addItem(lab, key)
        self.hs = self._spin(0.001, 30.0, 3.0, 0.25, " m")  # model basins to storms
        self.period = self._spin(0.2, 40.0, 10.0, 0.5, " s")
        self.period_kind = QComboBox()
        for k in ("Tp", "Tz", "T1"):
            self.period_kind.addItem(k, k)
        self.gamma = self._spin(1.0, 10.0, 3.3, 0.1, "")
        self.spreading = QComboBox()
        for lab, key in SPREADINGS:
            self.spreading.addItem(lab, key)
        self.roll_lin = QComboBox()
        for lab, key in ROLL_LINEARISATIONS:
            self.roll_lin.addItem(lab, key)
        self.roll_lin.setToolTip("viscous roll damping in the sea state: as the strip run linearised it, or "
                                 "stochastically on the RMS roll velocity of this sea state (docs/seaway.md); "
                                 "operability always uses the run's")
        self.roll_label = QLabel("")
        self.roll_label.setWordWrap(True)
        self.response = QComboBox()
        self.speed = QComboBox()
        self.heading = QComboBox()
        prow = QHBoxLayout()
        prow.addWidget(self.period)
        prow.addWidget(self.period_kind)
        for lab, w in (("spectrum", self.kind), ("Hs", self.hs), ("period", prow), ("JONSWAP γ", self.gamma),
                       ("spreading", self.spreading), ("roll damping", self.roll_lin),
                       ("response", self.response), ("speed Fn", self.speed),
                       ("heading β", self.heading)):
            form.addRow(lab, w)
        self.hs.setToolTip("significant wave height Hs = 4√m0, m")
        self.period.setToolTip("period of the sea state, s: Tp (peak), Tz (zero up-crossing) or T1 (mean)")
        for w in (self.hs, self.period, self.gamma):
            w.valueChanged.connect(self.on_sea_state_edited)
        for w in (self.kind, self.period_kind, self.spreading, self.roll_lin):
            w.currentIndexChanged.connect(self.on_sea_state_edited)
        for w in (self.response, self.speed, self.heading):
            w.currentIndexChanged.connect(lambda *_: self.redraw(("spectra", "significant")))
        self.scatter_label = QLabel()
        self.scatter_label.setWordWrap(True)
        self.scatter_button = QPushButton("Load scatter diagram…")
        self.scatter_button.clicked.connect(self.load_scatter_dialog)
        self.table = QTableWidget(0, len(CRITERIA_COLUMNS))
        self.table.setHorizontalHeaderLabels(["on", "criterion", "response", "statistic", "limit", "unit"])
        self.table.verticalHeader().setVisible(False)
        self.table.itemChanged.connect(self._on_criteria_edited)
        self.note = QLabel("run the strip theory to see the seaway statistics")
        self.note.setWordWrap(True)
        left = QWidget()
        lv = QVBoxLayout(left)
        lv.addLayout(form)
        lv.addWidget(self.roll_label)
        lv.addWidget(self.scatter_label)
        lv.addWidget(self.scatter_button)
        lv.addWidget(QLabel("Criteria (NORDFORSK 1987 defaults, secondary sources: edit limit and 'on')"))
        lv.addWidget(self.table, 1)
        lv.addWidget(self.note)
        plots = QWidget()
        grid = QGridLayout(plots)
        self.p_spec = pg.PlotWidget(title="wave and response spectra")
        self.p_spec.setLabel("bottom", "wave frequency ω", units="rad/s")
        self.p_sig = pg.PlotWidget(title="significant value 4√m0 over heading")
        self.p_sig.setLabel("bottom", "heading β (deg, 180 head seas)")
        self.p_ar = pg.PlotWidget(title="mean added resistance over heading")
        self.p_ar.setLabel("bottom", "heading β (deg, 180 head seas)")
        self.p_ar.setLabel("left", "R̄_aw", units="N")
        self.p_polar = pg.PlotWidget(title="operability (%): 180° head seas at the top, port waves left")
        self.p_polar.setAspectLocked(True)
        self.p_polar.hideAxis("bottom")
        self.p_polar.hideAxis("left")
        for k, p in enumerate((self.p_spec, self.p_sig, self.p_ar, self.p_polar)):
            p.addLegend(offset=(5, 5))
            grid.addWidget(p, k // 2, k % 2)
        self._polar_grid()
        # ranges set once per redraw (autoRange below) instead of pyqtgraph's deferred auto-range, which
        # paints every plot twice per edit; the polar's range is fixed
        for p in (self.p_spec, self.p_sig, self.p_ar, self.p_polar):
            p.getViewBox().disableAutoRange()
        self.p_polar.setRange(xRange=(-118, 118), yRange=(-115, 115), padding=0)
        self._curves = {}
        split = QSplitter(Qt.Horizontal)
        split.addWidget(left)
        split.addWidget(plots)
        split.setSizes([360, 900])
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(split)
        self._show_scatter()

    @staticmethod
    def _spin(lo, hi, value, step, suffix):
        s = QDoubleSpinBox()
        s.setRange(lo, hi)
        s.setDecimals(3)
        s.setSingleStep(step)
        s.setValue(value)
        s.setSuffix(suffix)
        s.setKeyboardTracking(False)
        return s

    def _polar_grid(self):
        t = np.linspace(0, 2 * np.pi, 181)
        for r in (25, 50, 75, 100):
            self.p_polar.plot(r * np.sin(t), r * np.cos(t), pen=pg.mkPen("#bbbbbb", width=1))
            lab = pg.TextItem(f"{r} %", color="#888888", anchor=(0, 1))
            lab.setPos(0.26 * r, 0.966 * r)  # 15° right of the top, clear of the 180° label
            self.p_polar.addItem(lab)
        for deg, (x, y) in ((180, (0, 108)), (0, (0, -108)), (90, (-112, 0)), (270, (112, 0))):
            lab = pg.TextItem(f"{deg}°", color="#444444", anchor=(0.5, 0.5))
            lab.setPos(x, y)
            self.p_polar.addItem(lab)

    def _curve(self, plot, key, **kw):
        c = self._curves.get(key)
        if c is None:
            c = plot.plot([], [], **kw)
            self._curves[key] = c
        return c

    # --- inputs ---------------------------------------------------------------------------------
    def spectrum(self):
        """The Spectrum of the controls (engine.InputError for a bad combination)."""
        S = self.sw.Spectrum
        hs, t, pk = self.hs.value(), self.period.value(), self.period_kind.currentData()
        kind = self.kind.currentData()
        if kind == "jonswap":
            return S.jonswap(hs, gamma=self.gamma.value(), **{pk: t})
        if kind == "pm":
            return S.pierson_moskowitz(hs).with_period(t, pk)
        return S.ittc(hs, **{pk: t})

    def spreading_record(self):
        """The Spreading of the controls."""
        kind, e = self.spreading.currentData()
        return self.sw.Spreading(kind, e)

    # --- results --------------------------------------------------------------------------------
    def take_pending(self):
        """Take the strip result that arrived while the tab was hidden."""
        if self.pending is not None and self.pending is not self.strip:
            r, self.pending = self.pending, None
            try:
                self.set_strip(r)
            except bridge.InputError as exc:
                self.note.setText(f"seaway: {exc}")

    def set_strip(self, strip):
        """A new strip result: build both sides' response sets (once) and redraw."""
        self.strip = strip
        if strip is None:
            return
        p = strip.particulars
        cond = bridge.Conditions()(froude=tuple(strip.froude), headings_deg=tuple(strip.headings_deg),
                                   wavelength_ratios=tuple(strip.wavelength_ratios))
        self.formula, self.formula_notes = bridge.solve_formulas(p, cond, rho=strip.rho)
        if self.criteria is None:
            self.criteria = self.sw.nordforsk_merchant(p.L, p.B, p.d)
        self._building = True
        try:
            self._fill_selectors()
            self._fill_table()
        finally:
            self._building = False
        self._rebuild()

    def _fill_selectors(self):
        r = self.strip
        for combo, values, fmt in ((self.speed, r.froude, "{:g}"), (self.heading, r.headings_deg, "{:g}°")):
            keep = combo.currentData()
            combo.clear()
            for v in values:
                combo.addItem(fmt.format(v), float(v))
            i = combo.findData(keep) if keep is not None else -1
            combo.setCurrentIndex(i if i >= 0 else combo.count() - 1)

    def _fill_table(self):
        self.table.setRowCount(len(self.criteria.criteria))
        for i, c in enumerate(self.criteria.criteria):
            on = QTableWidgetItem()
            on.setFlags(Qt.ItemIsUserCheckable | Qt.ItemIsEnabled)
            on.setCheckState(Qt.Checked if c.enabled else Qt.Unchecked)
            self.table.setItem(i, 0, on)
            for j, v in enumerate((c.name, c.response, c.statistic, f"{c.limit:g}", c.unit), start=1):
                it = QTableWidgetItem(v)
                if j != 4:
                    it.setFlags(Qt.ItemIsEnabled | Qt.ItemIsSelectable)
                it.setToolTip(c.source)
                self.table.setItem(i, j, it)
        self.table.resizeColumnsToContents()

    def _on_criteria_edited(self, item):
        if self._building or self.criteria is None:
            return
        import dataclasses

        row = item.row()
        c = self.criteria.criteria[row]
        try:
            if item.column() == 4:
                new = dataclasses.replace(c, limit=float(item.text()))
            elif item.column() == 0:
                new = dataclasses.replace(c, enabled=item.checkState() == Qt.Checked)
            else:
                return
        except (ValueError, bridge.InputError) as exc:
            self.note.setText(f"criterion '{c.name}': {exc}")
            item.setBackground(pg.mkColor("#FFC7CE"))
            return
        item.setBackground(pg.mkColor("#FFFFFF"))
        crits = list(self.criteria.criteria)
        crits[row] = new
        self.criteria = dataclasses.replace(self.criteria, criteria=tuple(crits))
        self._operability()
        self.redraw(("polar",))

    def _rebuild(self):
        """Response sets of both sides (the costly part: once per strip result and point set)."""
        sp, spr = self.spectrum(), self.spreading_record()
        pts = self.criteria.points
        self.results = {"strip": self.sw.seaway(self.strip, sp, spreading=spr, points=pts,
                                                roll_linearisation=self.roll_lin.currentData())}
        self.results["formula"] = self.sw.seaway(self.formula, sp, spreading=spr, points=pts)
        keep = self.response.currentText()
        self._building = True
        try:
            self.response.clear()
            for n in self.results["strip"].names:
                self.response.addItem(n, n)
            i = self.response.findText(keep or "vertical_acceleration@bridge")
            self.response.setCurrentIndex(max(i, 0))
        finally:
            self._building = False
        self._operability()
        self.redraw()

    def _operability(self):
        """Operability of both sides, the strip side at the run's roll linearisation (the limiting Hs scales
        linearly; a stochastic result of the current sea state would make the polar follow Hs and Tp)."""
        out = {}
        for s, r in self.results.items():
            if getattr(r.roll_linearisation, "mode", "run") == "stochastic":
                r = self.sw.seaway(self.strip, r.spectrum, spreading=r.spreading, points=self.criteria.points)
            out[s] = self.sw.operability(r, self.scatter, self.criteria)
        self.operability = out

    def on_sea_state_edited(self, *_):
        """An edit of the sea state: new spectrum, one contraction per side, curves updated (no strip run)."""
        if self._building or not self.results:
            return
        t0 = time.perf_counter()
        try:
            sp = self.spectrum()
        except bridge.InputError as exc:
            self.note.setText(f"sea state: {exc}")
            return
        spr = self.spreading_record()
        mode = self.roll_lin.currentData()
        was = getattr(self.results["strip"].roll_linearisation, "mode", "run")
        if spr != self.results["strip"].spreading or (mode != was and self.strip.roll_damping is not None):
            kw = {"strip": {"roll_linearisation": mode}, "formula": {}}
            self.results = {s: self.sw.seaway(self.strip if s == "strip" else self.formula, sp, spreading=spr,
                                              points=self.criteria.points, **kw[s]) for s in ("strip", "formula")}
            self._operability()
            self.redraw()
        else:
            self.results = {s: r.with_spectrum(sp) for s, r in self.results.items()}
            self.redraw(("spectra", "significant"))
        self.last_redraw_ms = 1000.0 * (time.perf_counter() - t0)
        self.redrawn.emit(self.last_redraw_ms)

    # --- drawing --------------------------------------------------------------------------------
    def redraw(self, parts=("spectra", "significant", "polar")):
        """Push the statistics into the curves (setData only); ``parts`` the plots to update (an edit of
        the sea state leaves the operability polar as it is: it does not depend on Hs or Tp)."""
        if not self.results or self._building:
            return
        name = self.response.currentData() or self.results["strip"].names[0]
        i = max(self.speed.currentIndex(), 0)
        j = max(self.heading.currentIndex(), 0)
        s = self.results["strip"]
        unit = s.unit(name)
        if "spectra" in parts:
            w = s.omega
            self._curve(self.p_spec, "wave", pen=pg.mkPen("#555555", width=1),
                        name="S(ω) wave, m²·s/rad").setData(w, s.wave_density(), skipFiniteCheck=True)
            for side, r in self.results.items():
                rs = r.response_spectrum(name, i)[j]
                self._curve(self.p_spec, f"rs {side}", pen=pg.mkPen(SIDE_PENS[side], width=1),
                            name=f"{side}: response spectrum, ({unit})²·s/rad").setData(
                    w, np.nan_to_num(rs), skipFiniteCheck=True)
        if "significant" in parts:
            if getattr(self, "_sig_label", None) != (name, unit):
                self.p_sig.setLabel("left", f"4√m0 of {name}", units=unit)
                self._sig_label = (name, unit)
            hd = s.headings_deg
            for side, r in self.results.items():
                sig = np.nan_to_num(r.significant(name))
                ar = np.nan_to_num(r.mean_added_resistance)
                for k, fn in enumerate(s.froude):
                    pen = pg.mkPen(SIDE_PENS[side], width=1, style=SPEED_STYLES[k % len(SPEED_STYLES)])
                    self._curve(self.p_sig, f"sig {side} {k}", pen=pen, name=f"{side} Fn {fn:g}").setData(
                        hd, sig[k], skipFiniteCheck=True)
                    self._curve(self.p_ar, f"ar {side} {k}", pen=pen, name=f"{side} Fn {fn:g}").setData(
                        hd, ar[k], skipFiniteCheck=True)
        if "polar" in parts:
            for side, op in self.operability.items():
                ext_hd, src = polar_headings(op.headings_deg)
                b = np.radians(ext_hd)
                for k, fn in enumerate(op.froude):
                    r = op.percent[k, src]
                    x, y = -r * np.sin(b), -r * np.cos(b)
                    pen = pg.mkPen(SIDE_PENS[side], width=1, style=SPEED_STYLES[k % len(SPEED_STYLES)])
                    self._curve(self.p_polar, f"op {side} {k}", pen=pen, name=f"{side} Fn {fn:g}").setData(
                        np.append(x, x[0]), np.append(y, y[0]))
        for key, plots in (("spectra", (self.p_spec,)), ("significant", (self.p_sig, self.p_ar))):
            if key in parts:
                for p in plots:
                    p.getViewBox().autoRange(padding=0.04)
        rl = s.roll_linearisation
        self.roll_label.setText("" if rl is None else f"strip {rl.describe()}. At Fn {s.froude[i]:g}, β "
                                f"{s.headings_deg[j]:g}°, roll statistics: {rl.label(i, j)}")
        s_ar = s.mean_added_resistance[i, j]
        f_ar = self.results["formula"].mean_added_resistance[i, j]
        self.note.setText(f"{s.spectrum.describe()}; {s.spreading.describe()}. At Fn {s.froude[i]:g}, β "
                          f"{s.headings_deg[j]:g}°: mean added resistance strip {s_ar / 1e3:.4g} kN, formula "
                          f"{f_ar / 1e3:.4g} kN; {100 * s.coverage:.1f} % of the wave energy inside the run's "
                          "frequencies. Relative motion against the undisturbed wave (no swell-up).")

    # --- scatter and project ------------------------------------------------------------------
    def _show_scatter(self):
        s = self.scatter
        self.scatter_label.setText(f"scatter: {s.label or 'user file'} ({s.hs_m.size} Hs × {s.periods_s.size} "
                                   f"{s.period_kind})")

    def load_scatter(self, path):
        """Read a scatter diagram (.csv/.xlsx); a bad file leaves the current one and says which cell."""
        try:
            self.scatter = self.sw.ScatterDiagram.read(path)
        except bridge.InputError as exc:
            self.note.setText(f"scatter: {exc}")
            return False
        self._show_scatter()
        if self.results:
            self._operability()
            self.redraw()
        return True

    def load_scatter_dialog(self):
        path, _ = QFileDialog.getOpenFileName(self, "Scatter diagram", "", "Scatter diagram (*.csv *.xlsx)")
        if path:
            self.load_scatter(path)

    def project_seaway(self) -> dict:
        """The project file's ``seaway`` entry (criteria and sea state), {} before a strip run."""
        if self.criteria is None:
            return {}
        from_io = self.sw.project_io
        try:
            sp = self.spectrum()
        except bridge.InputError:
            sp = None
        return from_io.to_project_dict(self.criteria, sp, self.spreading_record())

    def load_project_seaway(self, d: dict):
        """Take the criteria and sea state of a project file's ``seaway`` entry."""
        if not d:
            return
        got = self.sw.project_io.from_project_dict(d)
        if got["criteria"] is not None:
            self.criteria = got["criteria"]
        sp = got["sea_state"]
        if sp is not None:
            self._building = True
            try:
                self.hs.setValue(sp.Hs_m)
                self.period_kind.setCurrentIndex(0)
                self.period.setValue(sp.Tp_s)
                if sp.kind == "jonswap":
                    self.kind.setCurrentIndex(0)
                    self.gamma.setValue(sp.gamma)
                else:
                    self.kind.setCurrentIndex(1)
            finally:
                self._building = False
        if self.strip is not None:
            self.set_strip(self.strip)

    def export_polar(self, path):
        """The operability polar as PNG (pyqtgraph's exporter)."""
        from pyqtgraph.exporters import ImageExporter

        ex = ImageExporter(self.p_polar.plotItem)
        ex.parameters()["width"] = 900
        ex.export(str(path))
        return path


def polar_headings(headings_deg):
    """Headings mirrored to the circle, ordered by angle, with the run heading each shows (closed curves)."""
    ext = list(headings_deg)
    src = list(range(len(ext)))
    for i, b in enumerate(headings_deg):
        m = (360.0 - b) % 360.0
        if not np.any(np.isclose(np.mod(ext, 360.0), m)):
            ext.append(m)
            src.append(i)
    ext, src = np.asarray(ext, float), np.asarray(src)
    order = np.argsort(ext)
    return ext[order], src[order]


def install(window) -> SeawayTab:
    """Add the Seaway tab to the window's plot tabs; it follows ``window.strip_updated`` and builds its
    response sets when it is shown (a hidden tab costs nothing after a strip run)."""
    tab = SeawayTab()
    window.seaway_tab = tab
    window.plot_tabs.addTab(tab, "Seaway")

    def follow():
        tab.pending = getattr(window, "strip", None)
        if window.plot_tabs.currentWidget() is tab:
            tab.take_pending()

    window.strip_updated.connect(follow)
    window.plot_tabs.currentChanged.connect(lambda *_: tab.take_pending()
                                            if window.plot_tabs.currentWidget() is tab else None)
    return tab
