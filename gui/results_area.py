"""The window's result side: plot tabs, comparison table, live formula curves, view selectors.

Formula curves are recomputed on every valid edit (coalesced to one recompute per event-loop turn); only
the visible tab is drawn, the others when shown. The table shows ``engine.compare``'s numbers.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QComboBox, QLabel, QSizePolicy, QSplitter, QTabWidget, QToolBar, QVBoxLayout, QWidget

from . import bridge, curves
from .plots import PlotTab, SectionsTab
from .study_tab import StudyTab
from .widgets import CompareTable, HullView

N_FORMULA = 121


class ResultsArea:
    """Mixin of the window: the plot tabs and the formula-vs-strip table, the formula curves (live), the
    view selectors (x-axis, units, complex part, speed, heading, formula extrapolation)."""

    def _build_results(self) -> QSplitter:
        """The plot tabs (one per curves.TABS entry, Sections, Hull) over the comparison table."""
        self.plot_tabs = QTabWidget()
        self.tabs: dict[str, PlotTab] = {}
        for name, specs in curves.TABS.items():
            tab = PlotTab(name, specs, columns=3 if len(specs) > 4 else 2)
            self.tabs[name] = tab
            self.plot_tabs.addTab(tab, name)
        self.sections_tab = SectionsTab()
        self.plot_tabs.addTab(self.sections_tab, "Sections")
        self.hull_view = HullView()
        self.plot_tabs.addTab(self.hull_view, "Hull")
        from .roll_panel import RollPanel  # issue 15: viscous roll damping (docs/roll.md)

        self.roll_panel = RollPanel(self)
        self.plot_tabs.addTab(self.roll_panel, "Roll damping")
        from .validation_tab import ValidationTab  # issue 17: the validation gallery (docs/3d.md)

        self.validation_tab = ValidationTab(self)
        self.plot_tabs.addTab(self.validation_tab, "Validation")
        self._opt_defaults["roll_damping"] = ("str", bridge.roll_user_default())  # user-facing default: Ikeda
        from .seaway_tab import install  # the Seaway tab (gui/seaway_tab.py)

        install(self)
        self.study_tab = StudyTab(base=lambda: bridge.particulars_of(self.hull) if self.hull is not None else {},
                                  open_hull=lambda h, name: self._set_hull(h, {"kind": "particulars", "name": name}, rho=h.rho))
        self.plot_tabs.addTab(self.study_tab, "Study")  # design-space studies (gui/study_tab.py, docs/study.md)
        self.plot_tabs.currentChanged.connect(self._on_tab_changed)
        right = QSplitter(Qt.Vertical)
        right.addWidget(self.plot_tabs)
        cmp_box = QWidget()
        cl = QVBoxLayout(cmp_box)
        cl.setContentsMargins(0, 0, 0, 0)
        self.compare_label = QLabel("Formula vs strip at this condition")
        self.compare_label.setWordWrap(True)  # a long title wraps instead of setting the window's width
        self.compare_label.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)
        self.compare_label.setToolTip("R_AW: the formula side's added resistance is Liu & Papanikolaou (2020), the "
                                      "strip side's the EXACT method with the ship free to move (not held fixed)")
        cl.addWidget(self.compare_label)
        self.compare = CompareTable()
        # the header and all 4 rows in view (at 1280 × 720 the table showed 2 and a scroll bar)
        t = self.compare
        t.setMinimumHeight(t.horizontalHeader().sizeHint().height() + 2 * t.frameWidth()
                           + sum(t.verticalHeader().sectionSize(r) for r in range(t.rowCount())))
        cl.addWidget(self.compare)
        for wdg in self._build_panel3d_table():  # formula vs 3D, strip vs 3D (gui/panel3d_run.py)
            cl.addWidget(wdg)
        right.addWidget(cmp_box)
        right.setCollapsible(1, False)
        right.setSizes([720, 130])
        return right

    def _build_view_toolbar(self):
        """The view toolbar: x-axis, units, complex part, speed and heading, formula extrapolation."""
        tb2 = QToolBar("view")
        tb2.setObjectName("toolbar_view")
        self.x_axis = QComboBox()
        for key, (lab, _u) in curves.X_LABELS.items():
            self.x_axis.addItem(lab, key)
        self.units = QComboBox()
        self.units.addItem("SI", False)
        self.units.addItem("seed non-dimensional", True)
        self.cplx = QComboBox()
        for lab, key in (("|amplitude|", "abs"), ("phase °", "phase"), ("real", "real"), ("imaginary", "imag")):
            self.cplx.addItem(lab, key)
        self.speed = QComboBox()
        self.heading = QComboBox()
        for lab, w in (("x-axis:", self.x_axis), ("units:", self.units), ("complex:", self.cplx),
                       ("speed Fn:", self.speed), ("heading β:", self.heading)):
            tb2.addWidget(QLabel(f" {lab} "))
            tb2.addWidget(w)
            w.currentIndexChanged.connect(self._on_view_changed)
        self.extrap = QComboBox()
        self.extrap.addItem("seed (as printed)", "seed")
        self.extrap.addItem("hold at range ends", "hold")
        self.extrap.setToolTip(
            "Formula extrapolation outside the fitted ranges of seed 000's corrections (2π/(KL) and λ/L 0.5-1.5):\n"
            "• seed: the correction polynomials (2.9), (2.10), (3.11), (4.12) evaluated as printed, as the paper "
            "does; far outside the range they can drift (e.g. the heave RAO no longer tends to 1 in long waves).\n"
            "• hold: each correction held at the value of its nearer range end, which keeps the long-wave limits.\n"
            "Both are identical inside the ranges, and both note when an input is outside them.")
        lab = QLabel(" formula extrapolation: ")
        lab.setToolTip(self.extrap.toolTip())
        tb2.addWidget(lab)
        tb2.addWidget(self.extrap)
        self.extrap.currentIndexChanged.connect(lambda _i: self.set_extrapolation(self.extrap.currentData()))
        self.waterplane_label = QLabel(" FK: power-law (2.4)")  # engine.solve_formulas' default waterplane
        self.waterplane_label.setToolTip(
            "The formula side's Froude-Krylov force and moment are integrated over seed 000's power-law waterline "
            "(2.4),\nthe one its A33 and A55 use, with the moment scaled to the restoring's GM_L, so the formula "
            "pitch RAO\ntends to k cos β in long waves (docs/formulas.md section 4; `seasheet run --waterplane "
            "rectangle`\ngives seed 000's rectangle (4.9)). E3S and E5S keep the rectangle (4.9) as printed.")
        tb2.addWidget(self.waterplane_label)
        self.speed.currentIndexChanged.connect(self._schedule_formulas)
        self.heading.currentIndexChanged.connect(self._schedule_formulas)
        self.addToolBarBreak()
        self.addToolBar(tb2)


    def _schedule_formulas(self, *_):
        if self._edit_t0 is None:
            self._edit_t0 = time.perf_counter()
        self._formula_timer.start()

    def selected(self) -> tuple[float, float]:
        fn = self.speed.currentData()
        beta = self.heading.currentData()
        return (0.0 if fn is None else float(fn)), (180.0 if beta is None else float(beta))

    def formula_grid(self, cond) -> np.ndarray:
        wl = np.asarray(cond.wavelength_ratios, float)
        lo, hi = float(wl.min()), float(wl.max())
        if hi - lo < 1e-6:
            lo, hi = 0.3, 3.0
        return np.unique(np.concatenate([np.linspace(lo, hi, N_FORMULA), curves.CHECK_POINTS]))

    def update_formulas(self):
        """Recompute the formula curves for the chosen speed and heading and redraw."""
        record, _problems = self.inputs()
        if record is None:
            self.say("formula curves wait for valid inputs (red cells)")
            self._edit_t0 = None
            return
        record = self.formula_inputs(record)
        part = record.particulars
        fn, beta = self.selected()
        grid = self.formula_grid(record.conditions)
        ctx = curves.Context(L=part.L, B=part.B, rho=record.rho, g=bridge.constants.G, froude=fn, heading_deg=beta)
        try:
            fres, notes = bridge.solve_formulas(part, bridge.Conditions()(froude=fn, headings_deg=beta,
                                                                          wavelength_ratios=grid), rho=record.rho,
                                                extrapolation=record.extrapolation)
            self.formula, self.formula_notes = (grid, fres, ctx), notes
            msg = None
        except bridge.InputError as exc:
            self.formula, self.formula_notes = None, []
            msg = f"formulas: {exc}"
        self.redraw()
        if self._edit_t0 is not None:
            self.last_formula_ms = 1000.0 * (time.perf_counter() - self._edit_t0)
            self._edit_t0 = None
        if msg is None:  # the notes of lazily evaluated quantities arrive while drawing
            n = self.formula_notes
            msg = (f"formulas ({len(n)} note{'s' if len(n) > 1 else ''}): " + "; ".join(n)) if n else "formula curves up to date"
        self.say(msg)
        self.formulas_updated.emit(self.last_formula_ms)

    def set_extrapolation(self, mode: str):
        """'seed' or 'hold' (engine.solve_formulas' extrapolation); remembered in the settings."""
        if mode not in bridge.EXTRAPOLATIONS:
            raise ValueError(mode)
        i = self.extrap.findData(mode)
        if self.extrap.currentIndex() != i:
            self.extrap.blockSignals(True)
            self.extrap.setCurrentIndex(i)
            self.extrap.blockSignals(False)
        if mode == self.extrapolation:
            return
        self.extrapolation = mode
        self.settings.setValue("formulas/extrapolation", mode)
        if not self._loading:
            self._schedule_formulas()

    def view(self):
        return self.x_axis.currentData(), bool(self.units.currentData()), self.cplx.currentData()

    def _on_view_changed(self, *_):
        if not self._loading:
            self.redraw()

    def _strip_index(self):
        """(i, j) of the chosen speed and heading in the strip result, or None."""
        r = self.strip
        if r is None:
            return None
        fn, beta = self.selected()
        fr = np.atleast_1d(np.asarray(r.froude, float))
        hd = np.atleast_1d(np.asarray(r.headings_deg, float))
        i = np.flatnonzero(np.isclose(fr, fn, atol=1e-9))
        j = np.flatnonzero(np.isclose(hd, beta, atol=1e-9))
        if not len(i) or not len(j):
            return None
        return int(i[0]), int(j[0])

    def _strip_ctx(self, fn, beta):
        r = self.strip
        try:
            pp = bridge.particulars_of(self.hull)
            L, B = pp["L"], pp["B"]
        except Exception:  # noqa: BLE001 - no hull: the particulars typed
            record = self.inputs()[0]
            L, B = (record.particulars.L, record.particulars.B) if record is not None else (1.0, 1.0)
        rho = float(getattr(r, "rho", bridge.constants.RHO))
        g = float(getattr(r, "g", bridge.constants.G))
        return curves.Context(L=L, B=B, rho=rho, g=g, froude=fn, heading_deg=beta)

    def strip_x(self, axis, i, j, ctx):
        r = self.strip
        wl = np.asarray(r.wavelength_ratios, float).reshape(-1)
        if axis == "lambda":
            return wl
        if axis == "omega":
            return np.asarray(r.omega, float).reshape(-1)
        if axis == "period":
            return 2.0 * np.pi / np.asarray(r.omega, float).reshape(-1)
        return np.abs(np.asarray(r.omega_e, float)[i, j].reshape(-1))

    def redraw(self, all_tabs: bool = False):
        """Push the cached formula and strip results into the curves (setData only).

        Only the visible tab is drawn; the others are marked stale and drawn when shown, so an edit
        costs one tab's curves (``all_tabs=True`` draws every tab, for exports and tests)."""
        current = self.plot_tabs.currentWidget()
        names = [n for n, t in self.tabs.items() if all_tabs or t is current]
        self._stale = set(self.tabs) - set(names)
        self._draw_tabs(names)
        self._update_compare(self.view()[1])

    def _on_tab_changed(self, _index):
        if self.plot_tabs.currentWidget() is self.sections_tab:
            self._schedule_sections()
        tab = self.plot_tabs.currentWidget()
        name = next((n for n, t in self.tabs.items() if t is tab), None)
        if name is not None and name in getattr(self, "_stale", set()):
            self._stale.discard(name)
            self._draw_tabs([name])

    def _draw_tabs(self, names):
        axis, nondim, cmode = self.view()
        xlab, xunit = curves.X_LABELS[axis]
        fn, beta = self.selected()
        sidx = self._strip_index()
        fx = None
        if self.formula is not None:
            grid, fres, fctx = self.formula
            fx = curves.x_values(axis, fctx, grid)
        sctx = self._strip_ctx(fn, beta) if sidx is not None else None
        sx = self.strip_x(axis, *sidx, sctx) if sidx is not None else None
        swl = np.asarray(self.strip.wavelength_ratios, float).reshape(-1) if sidx is not None else None
        for tab in (self.tabs[n] for n in names):
            ylabels = {}
            for spec in tab.specs:
                unit_si, unit_nd = curves.UNITS[spec.quantity]
                part = {"abs": "|·|", "phase": "phase °", "real": "Re", "imag": "Im"}[cmode] if spec.complex_ else ""
                ylabels[spec.key] = (f"{part} {unit_nd if nondim else unit_si}".strip(), "")
                has_f = has_s = has_3d = False
                zero_s = True  # every strip curve drawn is exactly 0 (sway, roll, yaw in head seas: by symmetry)
                for s in spec.series:
                    x = y = None
                    if s.side == curves.FORM and fx is not None:
                        y = curves.formula_series(s, self.formula[1], len(fx), self.formula_notes)
                        if y is not None:
                            plain = nondim and not (spec.complex_ and cmode == "phase")
                            y = curves.normalise(y, spec.quantity, self.formula[2], self.formula[0], plain)
                            y = curves.complex_part(y, cmode)
                            x = fx
                            has_f = has_f or bool(np.isfinite(y).any())
                    elif s.side == curves.STRIP and sidx is not None:
                        y = curves.strip_series(s, self.strip, *sidx)
                        if y is not None and len(y) == len(sx):
                            y = curves.normalise(y, spec.quantity, sctx, swl, nondim and not (spec.complex_ and cmode == "phase"))
                            y = curves.complex_part(y, cmode)
                            x = sx
                            has_s = has_s or bool(np.isfinite(y).any())
                            zero_s = zero_s and bool(np.all(y[np.isfinite(y)] == 0))
                        else:
                            y = None
                    elif s.side == curves.P3D:  # the 3D column at Fn 0 (gui/panel3d_run.py)
                        x, y = self.panel3d_curve(s, spec, axis, nondim, cmode)
                        has_3d = has_3d or (y is not None and bool(np.isfinite(y).any()))
                    tab.set_series(spec.key, s.label, x, y)
                notes, tips = [], []  # short notes for the title, their explanations for the tooltip
                if any(s.side == curves.FORM for s in spec.series) and not has_f:
                    notes.append("formula: not available yet" if self.formula is None else "formula: n/a")
                    tips.append("formula: the closed-form side gives no curve for this quantity" if self.formula
                                is not None else "formula: waiting for valid inputs")
                if any(s.side == curves.STRIP for s in spec.series) and not has_s:
                    notes.append(self._strip_note())
                    tips.append(notes[-1])
                elif has_s and zero_s:
                    notes.append("strip: 0 by symmetry")
                    tips.append("strip: exactly 0 by symmetry in head or following seas on a port-starboard "
                                "symmetric hull")
                if spec.key == "roll" and has_s and not zero_s and bridge.roll_undamped(self.strip):
                    notes.insert(0, bridge.ROLL_UNDAMPED_SHORT)
                    tips.insert(0, bridge.ROLL_UNDAMPED_TIP)
                if (n3 := self.panel3d_note(spec, has_3d)) is not None:
                    notes.append(n3)
                    tips.append(n3 + ": " + bridge.panel3d_zero_speed_note())
                tab.set_note(spec.key, "; ".join(notes), "\n".join(tips))
                tab.set_zero(spec.key, has_s and zero_s and not has_f)
            tab.set_axes(xlab, xunit, ylabels)
            tab.settle()

    def _strip_note(self) -> str:
        if self._run.running():
            return "strip: running…"
        if self.strip is not None:
            return "strip: not in this run's speeds/headings"
        return "strip: press ▶ Run (F5)" if bridge.strip_available() else "strip: not available yet"

    def comparison(self):
        """``engine.compare`` of the strip result on screen and the formulas at its conditions (the
        particulars typed, the chosen extrapolation), or None without a strip result. Cached: the
        formulas are solved once per strip result and input state, the strip never again."""
        if self.strip is None:
            return None
        record, _problems = self.inputs()
        if record is None:
            return None
        record = self.formula_inputs(record)
        part = record.particulars
        key = (id(self.strip), repr(part), record.rho, record.extrapolation)
        if self._cmp_cache is not None and self._cmp_cache[0] == key:
            return self._cmp_cache[1]
        r = self.strip
        cond = bridge.Conditions()(froude=tuple(np.atleast_1d(r.froude)), headings_deg=tuple(np.atleast_1d(r.headings_deg)),
                                   wavelength_ratios=tuple(np.atleast_1d(r.wavelength_ratios)))
        try:
            fres, _n = bridge.solve_formulas(part, cond, rho=record.rho, extrapolation=record.extrapolation)
            cmp, _n = bridge.compare(getattr(self, "_run_hull", None) or self.hull, cond, strip=r, formulas=fres)
        except (bridge.InputError, ValueError) as exc:
            self.compare_label.setToolTip(f"comparison: {exc}")
            cmp = None
        self._cmp_cache = (key, cmp)
        return cmp

    def _update_compare(self, nondim: bool):
        """The formula-vs-strip table from ``engine.compare`` (the numbers the report and the API give),
        at the check points for the chosen speed and heading; formula values only before a run."""
        n_pts = len(curves.CHECK_POINTS)
        names = [q for _c, q in curves.COMPARE]
        table = {col: (np.full(n_pts, np.nan), np.full(n_pts, np.nan)) for col, _q in curves.COMPARE}
        fn, beta = self.selected()
        sidx = self._strip_index()
        cmp = self.comparison() if sidx is not None else None
        if cmp is not None:
            i, j = sidx
            wl = np.asarray(cmp.conditions.wavelength_ratios, float)
            for col, q in curves.COMPARE:
                Q = cmp[q]
                f, st = (Q.formula_nd, Q.strip_nd) if nondim else (Q.formula, Q.strip)
                table[col] = (curves.at_points(wl, np.abs(np.asarray(f)[i, j]), curves.CHECK_POINTS),
                              curves.at_points(wl, np.abs(np.asarray(st)[i, j]), curves.CHECK_POINTS))
        elif self.formula is not None:
            grid, fres, _ctx = self.formula
            try:
                side, _notes = bridge.call_collecting_warnings(curves.formula_side, fres, names, nondim)
            except Exception:  # noqa: BLE001 - a quantity the formula side does not carry (yet)
                side = {}
            for col, q in curves.COMPARE:
                if q in side:
                    table[col] = (curves.at_points(grid, np.abs(np.asarray(side[q]).reshape(-1)), curves.CHECK_POINTS),
                                  table[col][1])
        self.compare.set_values(table)
        if cmp is not None:
            self.compare_label.setText(f"Formula vs strip at Fn {fn:g}, β {beta:g}°: deviation (formula − strip)/|strip| "
                                       "of this run (both values in each cell's tooltip)")
        else:
            self.compare_label.setText(f"Formula vs strip at Fn {fn:g}, β {beta:g}°: formula values only; "
                                       "run strip (▶ Run strip, F5) for the deviations")
        self.update_panel3d_table()

    def export_plots(self, folder, ext: str = ".png") -> list[Path]:
        tab = self.plot_tabs.currentWidget()
        if not isinstance(tab, PlotTab):
            tab = self.tabs["Coefficients"]
        out = []
        for key in tab.plots:
            out.append(tab.export(key, Path(folder) / f"{tab.name.replace(' ', '_')}_{key}{ext}"))
        return out

    def export_plots_dialog(self):
        path = self.ask_path("save", "Export plots (the extension chooses PNG or SVG)", "PNG (*.png);;SVG (*.svg)")
        if path:
            p = Path(path)
            try:
                out = self.export_plots(p.parent, p.suffix or ".png")
                self.say(f"exported {len(out)} plots to {p.parent}")
            except (OSError, ValueError) as exc:
                self.say(f"export plots: {exc}")
