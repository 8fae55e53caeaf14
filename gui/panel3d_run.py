"""The 3D run of the window (issue 17, docs/3d.md): the "3D panel (zero speed)" action, its long job,
the third curve and the three-way table.

The job is the engine's generator ``engine.iter_3d`` (its Capytaine solves in a child process, a
``Progress`` per frequency and every 0.2 s), run by a :class:`gui.worker.RunController` of its own in a
QThread: the GUI thread only receives signals. Cancel closes the generator, which ends the child; the
engine writes its cache entry whole after the last frequency, so a cancelled run leaves none. Without
Capytaine the action is shown disabled with the install command in its tooltip and the status line.
Only the Fn = 0 conditions are run: the 3D column is zero-speed (docs/3d.md, "Forward speed").
"""

from __future__ import annotations

import time

import numpy as np
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QLabel, QProgressBar, QToolBar

from . import bridge, curves
from .three_way_table import ThreeWayTable
from .worker import RunController


class Panel3DRun:
    """Mixin of the window: the 3D run (action, worker, progress, status), its curves and its table."""

    panel3d_spec = None  # engine.MeshSpec of the 3D mesh; None: the engine's default (tests set a small one)
    panel3d_cache_dir = None  # the engine's cache folder; None: its default ($SEASHEET_CACHE, …)

    def _init_panel3d(self):
        self.panel3d = None  # the PanelResult on screen
        self.panel3d_hull_name = None  # the example it was run on (the gallery draws it for that hull)
        self.panel3d_base = None  # the window's hull it was run on: another hull open hides it (stale)
        self._p3d_run = RunController(self)
        self._p3d_t0 = 0.0
        self._p3d_formula = None  # (key, {symbol: formula values at the check points})
        r = self._p3d_run
        r.progress.connect(self._on_p3d_progress)
        r.finished.connect(self._on_p3d_finished)
        r.cancelled.connect(lambda: self.say_3d("3D run cancelled; nothing was cached"))
        r.failed.connect(lambda m: self.say_3d(f"3D run failed: {m}"))
        r.stopped.connect(self._on_p3d_stopped)

    # ---------------------------------------------------------------- actions, status
    def _build_panel3d_ui(self):
        """The actions (Run menu, main toolbar) and the 3D progress bar and status (status bar)."""
        run = QAction("▶ Run 3D panel (zero speed)", self)
        run.setObjectName("action_run3d")
        run.triggered.connect(lambda _=False: self.run_3d())
        cancel = QAction("■ Cancel 3D", self)
        cancel.setObjectName("action_cancel3d")
        cancel.triggered.connect(lambda _=False: self.cancel_3d())
        cancel.setEnabled(False)
        self.actions["run3d"], self.actions["cancel3d"] = run, cancel
        menu = next((a.menu() for a in self.menuBar().actions() if a.text() == "&Run"), None)
        if menu is not None:
            menu.addSeparator()
            menu.addAction(run)
            menu.addAction(cancel)
        tb = self.findChild(QToolBar, "toolbar_main")
        if tb is not None:
            tb.addAction(run)
        sb = self.statusBar()
        self.p3d_status = QLabel("")
        self.p3d_progress = QProgressBar()
        self.p3d_progress.setRange(0, 1000)
        self.p3d_progress.setValue(0)
        self.p3d_progress.setFormat("3D: idle")
        self.p3d_progress.setMaximumWidth(200)
        sb.addPermanentWidget(self.p3d_status)
        sb.addPermanentWidget(self.p3d_progress)
        self.update_panel3d_availability()

    def update_panel3d_availability(self) -> bool:
        """Enable the 3D action when Capytaine is installed; else disabled, the install command in its
        tooltip and the 3D status. Returns the availability."""
        ok = bridge.panel3d_available()
        run = self.actions["run3d"]
        run.setEnabled(ok and not self._p3d_run.running())
        if ok:
            run.setToolTip("3D panel method (Capytaine) at zero speed for the Fn = 0 conditions of the table; "
                           "plotted as a third curve beside formula and strip (docs/3d.md)")
            self.say_3d("3D: ready (zero speed)")
        else:
            text = f"3D panel method not installed: {bridge.PANEL3D_INSTALL}"
            run.setToolTip(text)
            run.setStatusTip(text)
            self.say_3d(text)
        self.p3d_progress.setVisible(ok)
        return ok

    def say_3d(self, text: str):
        """The 3D run's status (status bar); long texts are cut, whole in the tooltip."""
        self.p3d_status.setText(text if len(text) < 60 else text[:57] + "…")
        self.p3d_status.setToolTip(text)

    # ---------------------------------------------------------------- the run
    def panel3d_conditions(self, cond):
        """The Fn = 0 conditions of a run: the table's headings and wavelengths at zero speed."""
        return bridge.Conditions()(froude=0.0, headings_deg=cond.headings_deg, wavelength_ratios=cond.wavelength_ratios)

    @staticmethod
    def _p3d_job(hull, cond, opts, spec, cache_dir):
        """The job (runs in the worker thread): the engine's 3D generator, then the labelled arrays."""
        result = yield from bridge.iter_3d(hull, cond, panels=spec, options=opts, cache_dir=cache_dir)
        yield bridge.Progress(1, 1, "3d: labels")
        bridge.prepare_strip(result)  # the labelled arrays made here, never on the GUI thread
        return result

    def run_3d(self) -> bool:
        """Start the 3D run at Fn = 0; False (with the reason shown) when it cannot start."""
        if not self.update_panel3d_availability():
            return False
        if self._p3d_run.running():
            self.say_3d("a 3D run is already going")
            return False
        record, _problems = self.inputs()
        if record is None or self.hull is None:
            self.say_3d("3D: fix the red cells first" if record is None else "3D: no hull geometry")
            return False
        try:
            hull = record.hull_for(self.hull)
        except bridge.InputError as exc:
            self.say_3d(f"3D: {exc}")
            return False
        cond = self.panel3d_conditions(record.conditions)
        fr = np.atleast_1d(np.asarray(record.conditions.froude, float))
        self._p3d_speed_note = ("" if np.all(fr == 0) else
                                "3D is zero-speed only: run at Fn 0 (the other speeds have no 3D curve)")
        self._p3d_base = self.hull
        self._p3d_hull_name = self.hull_source.get("name") if self.hull_source.get("kind") == "example" else None
        self._p3d_t0 = time.perf_counter()
        self._p3d_run.start([lambda: self._p3d_job(hull, cond, record.options, self.panel3d_spec,
                                                   self.panel3d_cache_dir)])
        self.actions["run3d"].setEnabled(False)
        self.actions["cancel3d"].setEnabled(True)
        self.say_3d("3D run started (Fn 0)" + (f"; {self._p3d_speed_note}" if self._p3d_speed_note else ""))
        return True

    def cancel_3d(self):
        if self._p3d_run.running():
            self._p3d_run.cancel()
            self.say_3d("cancelling the 3D run…")

    def shutdown_panel3d(self, timeout_ms: int = 60000) -> bool:
        """Stop the 3D run and the gallery job, and wait for their threads."""
        a = self._p3d_run.shutdown(timeout_ms)
        return self.validation_tab.shutdown(timeout_ms) and a

    def panel3d_controller(self) -> RunController:
        return self._p3d_run

    def _on_p3d_progress(self, frac, text):
        self.p3d_progress.setValue(int(1000 * frac))
        self.p3d_progress.setFormat(f"{text} {time.perf_counter() - self._p3d_t0:.0f} s")

    def _on_p3d_finished(self, results):
        self.panel3d = results[-1]
        self.panel3d_hull_name = self._p3d_hull_name
        self.panel3d_base = self._p3d_base
        self._p3d_formula = None
        fails = self.panel3d.failures
        cached = bool(self.panel3d.info.get("cached"))
        self.say_3d(f"3D ({self.panel3d.info['n_hull']}+{self.panel3d.info['n_lid']} panels per half) "
                    + ("from the cache" if cached else f"finished in {time.perf_counter() - self._p3d_t0:.0f} s")
                    + (f"; {len(fails)} failed: {fails[0][1]}" if fails else "")
                    + (f"; {self._p3d_speed_note}" if self._p3d_speed_note else ""))
        self.redraw()
        if hasattr(self, "validation_tab"):
            self.validation_tab.refresh()

    def _on_p3d_stopped(self):
        self.actions["run3d"].setEnabled(bridge.panel3d_available())
        self.actions["cancel3d"].setEnabled(False)
        self.p3d_progress.setFormat("3D: idle")

    # ---------------------------------------------------------------- the third curve
    def panel3d_heading(self) -> int | None:
        """Index of the chosen heading in the 3D result, or None."""
        if self.panel3d is None or self.hull is not self.panel3d_base:
            return None  # none, or run on another hull than the one open
        _fn, beta = self.selected()
        j = np.flatnonzero(np.isclose(np.asarray(self.panel3d.headings_deg, float), beta, atol=1e-9))
        return int(j[0]) if len(j) else None

    def panel3d_curve(self, s, spec, axis: str, nondim: bool, cmode: str):
        """(x, y) of the 3D curve of series ``s`` at the chosen heading, or (None, None): only at Fn 0."""
        fn, beta = self.selected()
        j = self.panel3d_heading()
        if j is None or fn != 0.0:
            return None, None
        r = self.panel3d
        wl = np.asarray(r.wavelength_ratios, float)
        ctx = curves.Context(L=float(r.L), B=float(r.B), rho=float(r.rho), g=float(r.g), froude=0.0, heading_deg=beta)
        y = curves.p3d_series(s, r, j)
        y = curves.normalise(y, spec.quantity, ctx, wl, nondim and not (spec.complex_ and cmode == "phase"))
        return curves.x_values(axis, ctx, wl), curves.complex_part(y, cmode)

    def panel3d_note(self, spec, has_3d: bool) -> str | None:
        """The plot's note about its 3D curve: why it is absent while a 3D result exists."""
        if (has_3d or self.panel3d is None or self.hull is not self.panel3d_base
                or not any(s.side == curves.P3D for s in spec.series)):
            return None
        fn, _beta = self.selected()
        if fn != 0.0:
            return "3D: zero speed only (Fn 0)"
        return "3D: not at this heading"

    # ---------------------------------------------------------------- the three-way table
    def _build_panel3d_table(self):
        self.three_way_label = QLabel("")
        self.three_way_label.setWordWrap(True)
        self.three_way = ThreeWayTable([q[0] for q in bridge.three_way_quantities()], curves.CHECK_POINTS)
        self.three_way_label.setVisible(False)
        self.three_way.setVisible(False)
        return self.three_way_label, self.three_way

    def _p3d_formula_values(self, beta: float) -> dict:
        """{symbol: formula values at the check points} at Fn 0 and heading ``beta`` (the particulars typed)."""
        record, _problems = self.inputs()
        if record is None:
            return {}
        record = self.formula_inputs(record)
        key = (id(self.panel3d), repr(record.particulars), record.rho, record.extrapolation, beta)
        if self._p3d_formula is not None and self._p3d_formula[0] == key:
            return self._p3d_formula[1]
        out = {}
        try:
            cond = bridge.Conditions()(froude=0.0, headings_deg=beta, wavelength_ratios=curves.CHECK_POINTS)
            fres, _n = bridge.solve_formulas(record.particulars, cond, rho=record.rho, extrapolation=record.extrapolation)
            for sym, _what, _unit, _get, fget in bridge.three_way_quantities():
                if fget is not None:
                    out[sym] = np.asarray(fget(fres), float)[0, 0]
        except (bridge.InputError, ValueError):
            out = {}
        self._p3d_formula = (key, out)
        return out

    def update_panel3d_table(self):
        """The formula-vs-3D and strip-vs-3D table at Fn 0 and the chosen heading (hidden without a 3D result)."""
        j = self.panel3d_heading()
        show = j is not None
        self.three_way.setVisible(show)
        self.three_way_label.setVisible(show)
        if not show:
            return
        r, (_fn, beta) = self.panel3d, self.selected()
        pts = curves.CHECK_POINTS
        wl3 = np.asarray(r.wavelength_ratios, float)
        strip, i0, js = self.strip, None, None
        if strip is not None:
            i = np.flatnonzero(np.atleast_1d(np.asarray(strip.froude, float)) == 0.0)
            jj = np.flatnonzero(np.isclose(np.atleast_1d(np.asarray(strip.headings_deg, float)), beta, atol=1e-9))
            if len(i) and len(jj):
                i0, js = int(i[0]), int(jj[0])
        formula = self._p3d_formula_values(beta)
        table = {}
        for sym, _what, _unit, get, _fget in bridge.three_way_quantities():
            p = curves.at_points(wl3, np.asarray(get(r), float)[0, j], pts)
            s = (curves.at_points(np.asarray(strip.wavelength_ratios, float), np.asarray(get(strip), float)[i0, js], pts)
                 if i0 is not None else np.full(len(pts), np.nan))
            table[sym] = (formula.get(sym, np.full(len(pts), np.nan)), s, p)
        self.three_way.set_values(table)
        self.three_way_label.setText(
            f"Formula vs 3D and strip vs 3D at Fn 0, β {beta:g}°: (formula − 3D)/|3D| | (strip − 3D)/|3D|"
            + ("" if i0 is not None else "; run strip with Fn 0 in the conditions for the strip column"))

    # ---------------------------------------------------------------- the Excel report
    def export(self, kind: str, path):
        """The report export (gui.project_actions), with the '3D panel' and 'Validation' sheets when
        there are a 3D result and a gallery."""
        with bridge.report_extras({"panel3d": self._p3d_report_table() if kind == "xlsx" else None,
                                   "gallery": self._gallery_for_report() if kind == "xlsx" else None}):
            return super().export(kind, path)

    def _gallery_for_report(self):
        g = getattr(self, "gallery", None)
        return g if g is not None and g.hull == self.validation_tab.hull_name() else None

    def _p3d_report_table(self):
        r = self.panel3d
        if r is None:
            return None
        record, _problems = self.inputs()
        formula = None
        if record is not None:
            record = self.formula_inputs(record)
            cond = bridge.Conditions()(froude=0.0, headings_deg=tuple(r.headings_deg),
                                       wavelength_ratios=tuple(r.wavelength_ratios))
            formula, _n = bridge.solve_formulas(record.particulars, cond, rho=record.rho,
                                                extrapolation=record.extrapolation)
        s = self.strip
        same = (s is not None and np.array_equal(np.asarray(s.headings_deg, float), np.asarray(r.headings_deg, float))
                and np.array_equal(np.asarray(s.wavelength_ratios, float), np.asarray(r.wavelength_ratios, float)))
        return bridge.three_way(r, strip=s if same else None, formula=formula)
