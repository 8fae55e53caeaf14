"""The SeaSheet main window: inputs as spreadsheets on the left, formula and strip curves on the right.

Talks to the engine only through :mod:`gui.bridge` (engine's public names). Formula curves are
recomputed on every valid edit (coalesced to one recompute per event-loop turn); strip runs go to a
worker thread (:mod:`gui.worker`) and fill in part by part. Dialogs are injectable (``confirm``,
``ask_path``) so tests never block on a modal window; settings go to the QSettings object given.
"""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
from PySide6.QtCore import QByteArray, QSettings, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QComboBox,
    QFileDialog,
    QHBoxLayout,
    QLabel,
    QMainWindow,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QSplitter,
    QStackedWidget,
    QTabWidget,
    QToolBar,
    QVBoxLayout,
    QWidget,
)

from seasheet import engine

from . import bridge, curves, files
from .models import GridOffsetsModel, OffsetsModel, RecordModel, grid_to_points, points_to_grid
from .plots import PlotTab, SectionsTab
from .stacked import combine
from .widgets import BlockMeter, BodyPlan, CompareTable, ConventionsDialog, HullView, SheetView
from .worker import RunController

PARTICULAR_FIELDS = ("L", "B", "d", "Cb", "Cw", "Cm", "xf")
MASS_FIELDS = ("KG", "OG", "LCG", "GM", "GML", "kxx", "kyy", "kzz")
CONDITION_FIELDS = ("froude", "headings_deg", "wavelength_ratios")
DEFAULT_CONDITIONS = {"froude": (0.0, 0.15), "headings_deg": (180.0, 135.0), "wavelength_ratios": "0.3:3:28"}
N_FORMULA = 121
MAX_RECENT = 8


def _fields(record_type, names):
    info = bridge.record_fields(record_type)
    return [(n, info.get(n, ("", ""))[0], info.get(n, ("", ""))[1]) for n in names]


def default_confirm(parent, question: str) -> str:
    """'save', 'discard' or 'cancel' from a message box."""
    box = QMessageBox(QMessageBox.Warning, "SeaSheet", question,
                      QMessageBox.Save | QMessageBox.Discard | QMessageBox.Cancel, parent)
    r = box.exec()
    return {QMessageBox.Save: "save", QMessageBox.Discard: "discard"}.get(r, "cancel")


def default_ask_path(parent, kind: str, title: str, filt: str) -> str | None:
    if kind == "open":
        path, _ = QFileDialog.getOpenFileName(parent, title, "", filt)
    else:
        path, _ = QFileDialog.getSaveFileName(parent, title, "", filt)
    return path or None


class MainWindow(QMainWindow):
    """The window. ``settings``: a QSettings (tests pass one in a temporary folder)."""

    formulas_updated = Signal(float)  # milliseconds from the edit to the redrawn curves
    strip_updated = Signal()

    def __init__(self, settings: QSettings | None = None, confirm=None, ask_path=None, open_example=True,
                 parts: int | None = None, parent=None):
        super().__init__(parent)
        self.settings = settings if settings is not None else QSettings("SeaSheet", "SeaSheet")
        self.confirm = confirm or (lambda q: default_confirm(self, q))
        self.ask_path = ask_path or (lambda kind, title, filt: default_ask_path(self, kind, title, filt))
        self.parts = parts  # number of parts a strip run is split into (None: by size)
        self.hull = None
        self.hull_source: dict = {"kind": "none"}
        self.offsets_edited = False
        self.path: Path | None = None
        self.dirty = False
        self.formula = None          # (grid λ/L, FormulaResult, Context) for the chosen speed/heading
        self.formula_notes: list[str] = []
        self.strip_parts: list = []
        self.strip = None            # combined StripResult of the last run (or the parts so far)
        self.strip_conditions = None
        self.last_formula_ms = math.nan
        self.last_run_block_ms = math.nan
        self.last_run_seconds = math.nan
        self._edit_t0 = None
        self._loading = False
        self.offsets_note = ""
        self._cmp_cache = None
        self.extrapolation = "seed"
        self._run = RunController(self)
        self._meter = BlockMeter(5, self)
        self._run_t0 = 0.0
        self._new_parts: list = []
        self._run_cond = None
        self._formula_timer = QTimer(self)
        self._formula_timer.setSingleShot(True)
        self._formula_timer.setInterval(0)
        self._formula_timer.timeout.connect(self.update_formulas)
        self._offsets_timer = QTimer(self)
        self._offsets_timer.setSingleShot(True)
        self._offsets_timer.setInterval(250)
        self._offsets_timer.timeout.connect(self._offsets_to_hull)
        self._conventions = None
        self._sec_run = RunController(self)
        self._sec_key = None       # (hull id, ω, n_panels) of the sections shown
        self._sec_pending = False
        self._sections_timer = QTimer(self)
        self._sections_timer.setSingleShot(True)
        self._sections_timer.setInterval(150)
        self._sections_timer.timeout.connect(self.update_sections)
        self._build_ui()
        self._sec_run.finished.connect(self._on_sections_done)
        self._sec_run.failed.connect(lambda m: self.sections_tab.info.setText(f"sections failed: {m}"))
        self._sec_run.stopped.connect(self._on_sections_stopped)
        self.sections_tab.wavelength.currentIndexChanged.connect(lambda _i: self._schedule_sections())
        self.speed.currentIndexChanged.connect(lambda _i: self._schedule_sections())
        self.heading.currentIndexChanged.connect(lambda _i: self._schedule_sections())
        self._connect_run()
        self._restore_settings()
        if open_example:
            self.load_example("modified-wigley")
        self._update_title()

    # ================================================================ UI
    def _build_ui(self):
        self.setWindowTitle("SeaSheet")
        self.resize(1500, 920)
        P, C, O = bridge.Particulars(), bridge.Conditions(), bridge.StripOptions()
        self.m_part = RecordModel(_fields(P, PARTICULAR_FIELDS), geometry_column=True, parent=self)
        self.m_mass = RecordModel(_fields(P, MASS_FIELDS), geometry_column=True, parent=self)
        R = bridge.RunInputs
        self.m_cond = RecordModel(_fields(C, CONDITION_FIELDS) + _fields(R, ("rho",)),
                                  kinds={n: "list" for n in CONDITION_FIELDS}, parent=self)
        opt_info = bridge.record_fields(O)
        self._opt_defaults = bridge.record_defaults(O)  # every StripOptions field, new ones included
        kinds = {n: k for n, (k, _d) in self._opt_defaults.items()}
        self.m_opt = RecordModel([(n, u, d) for n, (u, d) in opt_info.items()] +
                                 _fields(R, ("n_sections",)),
                                 kinds={**kinds, "n_sections": "int"}, parent=self)
        self.m_off = OffsetsModel(self)
        self.m_grid = GridOffsetsModel(self)
        self.offsets_view = "points"  # which offsets table is the hull's source: 'points' or 'grid'
        for m in (self.m_part, self.m_mass, self.m_cond, self.m_opt):
            m.edited.connect(self._on_edited)
        self.m_off.edited.connect(self._on_offsets_edited)
        self.m_grid.edited.connect(self._on_offsets_edited)

        # --- left: inputs
        left = QSplitter(Qt.Vertical)
        self.input_tabs = QTabWidget()
        self.v_part, self.v_mass = SheetView(self.m_part), SheetView(self.m_mass)
        self.v_cond, self.v_opt = SheetView(self.m_cond), SheetView(self.m_opt)
        for name, v in (("Particulars", self.v_part), ("Mass", self.v_mass), ("Conditions", self.v_cond),
                        ("Strip options", self.v_opt)):
            v.setColumnWidth(0, 80)
            v.setColumnWidth(1, 55)
            v.setColumnWidth(2, 110)
            self.input_tabs.addTab(v, name)
        left.addWidget(self.input_tabs)
        self.problem_label = QLabel("")
        self.problem_label.setWordWrap(True)
        self.problem_label.setStyleSheet("color: #b00000;")
        left.addWidget(self.problem_label)
        off_box = QWidget()
        ol = QVBoxLayout(off_box)
        ol.setContentsMargins(0, 0, 0, 0)
        head = QHBoxLayout()
        self.offsets_label = QLabel("Offsets (paste from Excel, copy gives TSV)")
        head.addWidget(self.offsets_label, 1)
        self.offsets_switch = QComboBox()
        self.offsets_switch.addItem("points per section", "points")
        self.offsets_switch.addItem("stations × waterlines", "grid")
        self.offsets_switch.setToolTip(
            "the two layouts engine.load_hull reads: one row per point (station, x, y, z), or a grid of "
            "half-breadths with stations as rows and waterline heights as columns; switching converts the "
            "table (without loss where it can, and says so where it cannot)")
        self.offsets_switch.currentIndexChanged.connect(lambda _i: self.set_offsets_view(self.offsets_switch.currentData()))
        head.addWidget(self.offsets_switch)
        ol.addLayout(head)
        self.v_off = SheetView(self.m_off)
        self.v_grid = SheetView(self.m_grid)
        self.v_grid.horizontalHeader().setStretchLastSection(False)
        self.v_grid.horizontalHeader().setDefaultSectionSize(62)
        self.m_grid.modelReset.connect(self.v_grid.resizeColumnsToContents)  # a pasted grid shows whole numbers
        self.offsets_stack = QStackedWidget()
        self.offsets_stack.addWidget(self.v_off)
        self.offsets_stack.addWidget(self.v_grid)
        ol.addWidget(self.offsets_stack)
        left.addWidget(off_box)
        self.body_plan = BodyPlan()
        left.addWidget(self.body_plan)
        left.setSizes([200, 36, 300, 264])  # particulars need ~7 rows; the offsets more

        # --- right: plots and comparison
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
        self.plot_tabs.currentChanged.connect(self._on_tab_changed)
        right = QSplitter(Qt.Vertical)
        right.addWidget(self.plot_tabs)
        cmp_box = QWidget()
        cl = QVBoxLayout(cmp_box)
        cl.setContentsMargins(0, 0, 0, 0)
        self.compare_label = QLabel("Formula vs strip at this condition")
        cl.addWidget(self.compare_label)
        self.compare = CompareTable()
        cl.addWidget(self.compare)
        right.addWidget(cmp_box)
        right.setSizes([720, 130])  # the comparison table: header and 4 rows
        self.splitter = QSplitter(Qt.Horizontal)
        self.splitter.addWidget(left)
        self.splitter.addWidget(right)
        self.splitter.setSizes([430, 1070])
        self.setCentralWidget(self.splitter)
        self.left_splitter, self.right_splitter = left, right

        # --- actions, toolbars, menus
        self.actions: dict[str, QAction] = {}

        def act(key, text, slot, shortcut=None, tip=None):
            a = QAction(text, self)
            a.setObjectName(f"action_{key}")
            if shortcut:
                a.setShortcut(QKeySequence(shortcut))
            if tip:
                a.setToolTip(tip)
            a.triggered.connect(lambda _=False: slot())
            self.actions[key] = a
            return a

        act("new", "New", self.new_project, QKeySequence.New)
        act("open", "Open…", self.open_project_dialog, QKeySequence.Open)
        act("save", "Save", self.save, QKeySequence.Save)
        act("save_as", "Save as…", self.save_as_dialog, QKeySequence.SaveAs)
        act("import", "Import offsets…", self.import_offsets_dialog)
        act("run", "▶ Run strip", self.run_strip, "F5", "run strip theory for all conditions (F5)")
        act("cancel", "■ Cancel", self.cancel_strip, "Shift+F5", "stop the strip run at its next step")
        act("xlsx", "Export Excel…", lambda: self.export_dialog("xlsx"))
        act("json", "Export JSON…", lambda: self.export_dialog("json"))
        act("csv", "Export CSV…", lambda: self.export_dialog("csv"))
        act("plots", "Export plots of this tab…", self.export_plots_dialog)
        act("about", "Conventions and normalisations…", self.show_conventions, "F1")
        act("quit", "Quit", self.close, QKeySequence.Quit)
        self.actions["cancel"].setEnabled(False)

        tb = QToolBar("main")
        tb.setObjectName("toolbar_main")
        for k in ("new", "open", "save", "import", "run", "cancel", "xlsx"):
            tb.addAction(self.actions[k])
        self.addToolBar(tb)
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
        self.speed.currentIndexChanged.connect(self._schedule_formulas)
        self.heading.currentIndexChanged.connect(self._schedule_formulas)
        self.addToolBarBreak()
        self.addToolBar(tb2)

        mb = self.menuBar()
        fm = mb.addMenu("&File")
        for k in ("new", "open", "save", "save_as"):
            fm.addAction(self.actions[k])
        self.recent_menu = fm.addMenu("Recent files")
        fm.addSeparator()
        for k in ("import", "xlsx", "json", "csv", "plots"):
            fm.addAction(self.actions[k])
        fm.addSeparator()
        fm.addAction(self.actions["quit"])
        em = mb.addMenu("&Hull")
        for name in bridge.example_names():
            a = QAction(f"Example: {name}", self)
            a.triggered.connect(lambda _=False, n=name: self.load_example_checked(n))
            em.addAction(a)
        em.addSeparator()
        a = QAction("Synthesize the hull from the particulars", self)
        a.setToolTip("a plausible hull whose Cb, Cw and LCF reproduce the particulars (engine.hull_from_particulars), "
                     "so strip theory can run when only particulars are known")
        a.triggered.connect(lambda _=False: self.hull_from_particulars())
        em.addAction(a)
        self.actions["synthesize"] = a
        rm = mb.addMenu("&Run")
        rm.addAction(self.actions["run"])
        rm.addAction(self.actions["cancel"])
        hm = mb.addMenu("&Help")
        hm.addAction(self.actions["about"])

        # --- status bar
        sb = self.statusBar()
        self.status = QLabel("")
        self.progress = QProgressBar()
        self.progress.setRange(0, 1000)
        self.progress.setMinimumWidth(420)
        self.progress.setFormat("strip: idle")
        self.progress.setTextVisible(True)
        self.cancel_button = QPushButton("Cancel")
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel_strip)
        self.run_status = QLabel("strip: not run")
        sb.addWidget(self.status, 1)
        sb.addPermanentWidget(self.run_status)
        sb.addPermanentWidget(self.progress)
        sb.addPermanentWidget(self.cancel_button)

    def _connect_run(self):
        r = self._run
        r.begun.connect(self._on_run_begun)
        r.progress.connect(self._on_run_progress)
        r.partial.connect(self._on_run_partial)
        r.finished.connect(self._on_run_finished)
        r.cancelled.connect(self._on_run_cancelled)
        r.failed.connect(self._on_run_failed)
        r.stopped.connect(self._on_run_stopped)

    def say(self, text: str):
        """The general status line (formula notes, files); long notes are cut, whole in the tooltip."""
        self.status.setText(text if len(text) <= 110 else text[:107] + "…")
        self.status.setToolTip(text)

    def say_run(self, text: str):
        """The strip run's status (beside the progress bar)."""
        self.run_status.setText(text if len(text) < 90 else text[:87] + "…")
        self.run_status.setToolTip(text)

    # ================================================================ hulls and tables
    def load_example_checked(self, name: str):
        if self._may_discard():
            self.load_example(name)

    def load_example(self, name: str):
        """Open an example hull with the default conditions (the window is never empty)."""
        try:
            hull = bridge.example_hull(name)
        except (bridge.Unavailable, engine.InputError) as exc:
            hull = None
            self.say(f"example hull: {exc}; showing seed 001 Fig. 5's particulars")
        self._set_hull(hull, {"kind": "example", "name": name},
                       values=None if hull is not None else bridge.FIG5_PARTICULARS,
                       rho=hull.rho if hull is not None else engine.constants.RHO_FRESH)
        self.path = None
        self.dirty = False
        self._update_title()

    def _set_hull(self, hull, source: dict, values: dict | None = None, conditions: dict | None = None,
                  options: dict | None = None, rho: float | None = None, offsets=None, offsets_grid=None):
        self._loading = True
        try:
            self.hull, self.hull_source = hull, source
            self.offsets_edited = offsets is not None or offsets_grid is not None
            if values is None and hull is not None:
                values = bridge.particulars_of(hull)
            values = values or {}
            self.m_part.set_values({k: values.get(k, math.nan) for k in PARTICULAR_FIELDS})
            self.m_mass.set_values({k: values.get(k, math.nan) for k in MASS_FIELDS})
            cond = dict(DEFAULT_CONDITIONS)
            cond.update(conditions or {})
            cond["rho"] = rho if rho is not None else (hull.rho if hull is not None else engine.constants.RHO)
            self.m_cond.set_texts({k: v for k, v in cond.items() if isinstance(v, str)})  # ranges as typed
            self.m_cond.set_values({k: v for k, v in cond.items() if not isinstance(v, str)})
            opts = {n: d for n, (_k, d) in self._opt_defaults.items() if d is not None}
            opts["n_sections"] = getattr(hull, "n_sections", 60)
            opts.update(options or {})
            self.m_opt.set_values(opts)
            if offsets_grid is not None:
                self.m_grid.set_block([[str(c) for c in r] for r in offsets_grid])
                self._show_offsets_view("grid")
            elif offsets is not None:
                a = np.asarray(offsets, float).reshape(-1, 4)
                self.m_off.set_points(a[:, 0], a[:, 1], a[:, 2], a[:, 3])
                self._show_offsets_view("points")
            else:
                self._offsets_from_hull()
            self.strip_parts, self.strip, self.strip_conditions = [], None, None
            self._sec_key = None
        finally:
            self._loading = False
        self._refresh_geometry()
        self._on_edited("")
        self._fill_selectors()
        self._redraw_body_plan()
        # synchronously: the window is never empty, and the formula code (numba kernels included) is
        # loaded on this thread before any strip run can hold numba's compiler lock in the worker
        self.update_formulas()

    def _offsets_from_hull(self, n_panels: int = 10):
        if self.hull is None:
            self.m_off.set_points([], [], [], [])
            return
        try:
            ps = self.hull.panels(n_panels)
        except Exception as exc:  # noqa: BLE001 - an engine piece still landing
            self.say(f"hull sections: {exc}")
            self.m_off.set_points([], [], [], [])
            return
        n_sec, n1 = ps.y.shape
        dmax = float(np.nanmax(ps.z))
        st = np.repeat(np.arange(n_sec), n1)
        x = np.repeat(ps.x, n1)
        y = ps.y.reshape(-1)
        z = dmax - ps.z.reshape(-1)  # height above base
        self.m_off.set_points(st, x, y, z)
        if self.offsets_view == "grid":  # the grid view stays: the hull's sections interpolated onto waterlines
            zs, xs, Y, notes, ok = points_to_grid(self.m_off.sections())
            if ok:
                self.m_grid.set_grid(zs, xs, Y)
            else:
                self._show_offsets_view("points")
            self.offsets_note = "; ".join(notes)
            self.offsets_label.setToolTip(self.offsets_note)

    def _show_offsets_view(self, view: str):
        self.offsets_view = view
        self.offsets_stack.setCurrentIndex(1 if view == "grid" else 0)
        self._sync_offsets_switch()

    def _refresh_geometry(self):
        vals_m, _ = self.m_mass.values()
        if self.hull is None:
            geo, panels, hydro = {}, None, None
        else:
            geo = bridge.geometry_particulars(self.hull, KG=vals_m.get("KG", math.nan), LCG=vals_m.get("LCG", math.nan))
            try:
                panels = self.hull.panels(20)
            except Exception:  # noqa: BLE001
                panels = None
            try:
                hydro = bridge.hydrostatics_of(self.hull)
            except Exception:  # noqa: BLE001
                hydro = None
        self.m_part.set_geometry(geo)
        self.m_mass.set_geometry(geo)
        self.hull_view.set_hull(panels, hydro)

    def _redraw_body_plan(self):
        vals, _ = self.m_part.values()
        self.body_plan.set_sections(self.offsets_sections(), vals.get("d"))

    def offsets_sections(self):
        """[(x, y, z above base)] of the offsets table in use (points or grid)."""
        return self.m_grid.sections() if self.offsets_view == "grid" else self.m_off.sections()

    def set_offsets_view(self, view: str) -> bool:
        """Show the offsets as 'points' or 'grid', converting the table; False (view unchanged, reason
        in the status line) when the data cannot be converted."""
        if view not in ("points", "grid"):
            raise ValueError(view)
        if view == self.offsets_view:
            self._sync_offsets_switch()
            return True
        if view == "grid":
            zs, xs, Y, notes, ok = points_to_grid(self.m_off.sections())
            if ok:
                self.m_grid.set_grid(zs, xs, Y)
        else:
            pts, notes = grid_to_points(self.m_grid.block())
            ok = bool(pts)
            if ok:
                a = np.asarray(pts, float)
                self.m_off.set_points(a[:, 0], a[:, 1], a[:, 2], a[:, 3])
        self.offsets_note = "; ".join(notes)
        if ok:
            self.offsets_view = view
            self.offsets_stack.setCurrentIndex(1 if view == "grid" else 0)
            self._redraw_body_plan()
        self._sync_offsets_switch()
        self.say(("offsets: " if ok else "offsets view unchanged: ") + self.offsets_note)
        self.offsets_label.setToolTip(self.offsets_note)
        return ok

    def _sync_offsets_switch(self):
        i = 1 if self.offsets_view == "grid" else 0
        if self.offsets_switch.currentIndex() != i:
            self.offsets_switch.blockSignals(True)
            self.offsets_switch.setCurrentIndex(i)
            self.offsets_switch.blockSignals(False)

    # ================================================================ validation
    def inputs(self):
        """``(engine.RunInputs | None, problems {field: message})``: the cells as the engine's one record.

        A cell that is not a number is named here (and reaches the engine as unset); every other rule is
        the engine's (RunInputs.build), which names each problem once, at its cause. None while any
        cell is red."""
        vp, pp = self.m_part.values()
        vm, pm = self.m_mass.values()
        vc, pc = self.m_cond.values()
        vo, po = self.m_opt.values()
        problems = {**pp, **pm, **pc, **po}
        unset = dict.fromkeys(problems)
        part = {**vp, **vm, **{k: None for k in unset if k in PARTICULAR_FIELDS + MASS_FIELDS}}
        opts = {**vo, **{k: None for k in unset if k in self.m_opt.names()}}
        nsec = opts.pop("n_sections", None)
        try:
            record = bridge.run_inputs(part, {k: vc.get(k) for k in CONDITION_FIELDS}, opts,
                                       rho=vc.get("rho", math.nan), n_sections=nsec, extrapolation=self.extrapolation)
        except engine.InputError as exc:
            record = None
            for pr in exc.problems:
                for f in str(pr.field).split(","):
                    problems.setdefault(f.strip(), f"{pr.value!r}: allowed {pr.allowed}")
        return (None if problems else record), problems

    def formula_inputs(self, record):
        """The record with the mass set the strip run uses on this hull (engine.RunInputs.on_hull)."""
        return bridge.on_hull(record, self.hull)

    def _follow_mass(self, name: str):
        """KG, OG, GM or GM_L edited: the other three follow (engine.follow_mass on this hull)."""
        vm, pm = self.m_mass.values()
        if name in pm:
            return
        d = self.m_part.values()[0].get("d")
        follow = bridge.follow_mass(name, vm.get(name, math.nan), hull=self.hull, d=d)
        follow.pop(name, None)
        if follow:
            self.m_mass.set_values(follow)

    def _on_edited(self, name: str):
        if self._loading:
            return
        self._edit_t0 = time.perf_counter()
        if name in bridge.VERTICAL:
            self._follow_mass(name)
        _record, problems = self.inputs()
        for m in (self.m_part, self.m_mass, self.m_cond, self.m_opt):
            m.set_problems(problems)
        if problems:
            self.problem_label.setText("✗ " + "\n✗ ".join(f"{k}: {v}" for k, v in problems.items()))
        else:
            flagged = self.m_part.flagged() + self.m_mass.flagged()
            self.problem_label.setText(
                ("⚠ differs from the geometry by more than 0.5 %: " + ", ".join(flagged)) if flagged else "")
        style = "color: #b00000;" if problems else "color: #8a5a00;"
        if self.problem_label.styleSheet() != style:  # a style sheet set re-polishes and repaints the label
            self.problem_label.setStyleSheet(style)
        if name:
            self._mark_dirty()
        if name in bridge.VERTICAL + ("LCG", "*"):
            self._refresh_geometry()
        if name in ("froude", "headings_deg", "*"):
            self._fill_selectors()
        if name in ("d", "*"):
            self._redraw_body_plan()
        self._schedule_formulas()

    def _schedule_formulas(self, *_):
        if self._edit_t0 is None:
            self._edit_t0 = time.perf_counter()
        self._formula_timer.start()

    def _fill_selectors(self):
        vc, _ = self.m_cond.values()
        for combo, key, fmt in ((self.speed, "froude", "{:g}"), (self.heading, "headings_deg", "{:g}°")):
            vals = vc.get(key)
            if not vals:
                continue
            cur = combo.currentData()
            combo.blockSignals(True)
            combo.clear()
            for v in vals:
                combo.addItem(fmt.format(v), float(v))
            k = 0
            if cur is not None:
                near = [i for i, v in enumerate(vals) if abs(v - cur) < 1e-9]
                k = near[0] if near else 0
            elif key == "froude" and len(vals) > 1:
                k = 1  # the first non-zero speed shows forward-speed effects at first start
            elif key == "headings_deg":
                k = next((i for i, v in enumerate(vals) if abs(v - 135.0) < 1e-9), 0)
            combo.setCurrentIndex(k)
            combo.blockSignals(False)

    def _mark_dirty(self):
        if not self.dirty:
            self.dirty = True
            self._update_title()

    def _update_title(self):
        name = self.path.name if self.path else (self.hull_source.get("name") or "untitled")
        self.setWindowTitle(f"SeaSheet — {name}{' *' if self.dirty else ''}")

    # ================================================================ formulas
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
        ctx = curves.Context(L=part.L, B=part.B, rho=record.rho, g=engine.constants.G, froude=fn, heading_deg=beta)
        try:
            fres, notes = bridge.solve_formulas(part, bridge.Conditions()(froude=fn, headings_deg=beta,
                                                                          wavelength_ratios=grid), rho=record.rho,
                                                extrapolation=record.extrapolation)
            self.formula, self.formula_notes = (grid, fres, ctx), notes
            msg = None
        except bridge.Unavailable as exc:
            self.formula, self.formula_notes = None, []
            msg = f"formulas: {exc}"
        except engine.InputError as exc:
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

    # ================================================================ drawing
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
        rho = float(getattr(r, "rho", engine.constants.RHO))
        g = float(getattr(r, "g", engine.constants.G))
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

    # ---------------------------------------------------------------- sections tab
    def _schedule_sections(self):
        if self.plot_tabs.currentWidget() is self.sections_tab:
            self._sections_timer.start()

    def sections_request(self):
        """(key, hull, ω, n_panels) for the Sections tab, or None with the reason shown."""
        if self.hull is None:
            self.sections_tab.info.setText("no hull geometry")
            return None
        record, _problems = self.inputs()
        if record is None:
            self.sections_tab.info.setText("sections wait for valid inputs (red cells)")
            return None
        fn, beta = self.selected()
        part = record.particulars
        ctx = curves.Context(L=part.L, B=part.B, rho=record.rho, g=engine.constants.G, froude=fn, heading_deg=beta)
        lam = self.sections_tab.lam()
        omega = float(curves.omegas(ctx, [lam])[1][0])
        n = record.options.n_panels
        if not (omega > 1e-6):
            self.sections_tab.set_data(None, None, None, f"λ/L {lam:g}: encounter frequency ω = 0 at Fn {fn:g}, β {beta:g}°")
            return None
        return (id(self.hull), round(omega, 12), n, record.rho), self.hull, omega, n, record.rho

    def update_sections(self):
        req = self.sections_request()
        if req is None:
            return
        key, hull, omega, n, rho = req
        if key == self._sec_key:
            return
        if self._sec_run.running():
            self._sec_pending = True
            self._sec_run.cancel()
            return
        if not bridge.available("solve_section"):
            self.sections_tab.info.setText("engine.solve_section is not available yet")
            return
        self._sec_key = key
        self.sections_tab.info.setText(f"computing the sections at ω = {omega:.4g} rad/s …")
        self._sec_run.start([lambda: self._sections_job(hull, omega, n, rho)])

    @staticmethod
    def _sections_job(hull, omega, n, rho):
        """Worker thread: every live section's 2D coefficients at ω (engine.solve_section)."""
        ps = hull.panels(n)
        live = [i for i in range(ps.n_sections) if not ps.degenerate[i]]
        A = np.full((len(live), 3, 3), np.nan)
        B = np.full((len(live), 3, 3), np.nan)
        S = engine.Section
        for k, i in enumerate(live):
            r = engine.solve_section(S.from_points(ps.y[i], ps.z[i]), omega, rho=rho)
            A[k], B[k] = np.asarray(r.added_mass), np.asarray(r.damping)
            if k % 8 == 7:
                yield engine.Progress(k + 1, len(live), "2D sections")
        return np.asarray(ps.x)[live], A, B, omega

    def _on_sections_done(self, results):
        x, A, B, omega = results[0]
        self.sections_tab.set_data(x, A, B, f"ω = {omega:.4g} rad/s (encounter), {len(x)} sections, "
                                            f"coefficients per unit length about each section's O")

    def _on_sections_stopped(self):
        if self._sec_pending:
            self._sec_pending = False
            self._sec_key = None
            self.update_sections()

    def shutdown_workers(self, timeout_ms: int = 60000) -> bool:
        """Stop the strip run and the sections job and wait for their threads."""
        a = self._run.shutdown(timeout_ms)
        b = self._sec_run.shutdown(timeout_ms)
        return a and b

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
                has_f = has_s = False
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
                        else:
                            y = None
                    tab.set_series(spec.key, s.label, x, y)
                notes = []
                if any(s.side == curves.FORM for s in spec.series) and not has_f:
                    notes.append("formula: not available yet" if self.formula is None else "formula: n/a")
                if any(s.side == curves.STRIP for s in spec.series) and not has_s:
                    notes.append(self._strip_note())
                tab.set_note(spec.key, "; ".join(notes))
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
        except (bridge.Unavailable, engine.InputError, ValueError) as exc:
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
        src = ("engine.compare of this run" if cmp is not None else "formula only: run strip (F5) for the deviations")
        self.compare_label.setText(f"Formula vs strip at Fn {fn:g}, β {beta:g}°: (formula − strip)/|strip| "
                                   f"({src}; values in the tooltips; R_AW: Liu 2020 vs strip EXACT free)")

    # ================================================================ offsets
    def _on_offsets_edited(self):
        if self._loading:
            return
        self.offsets_edited = True
        self._mark_dirty()
        self._redraw_body_plan()
        self._offsets_timer.start()

    def offsets_problems(self) -> list[str]:
        return self.m_grid.problems() if self.offsets_view == "grid" else self.m_off.problems()

    def _offsets_to_hull(self):
        """Rebuild the hull from the edited offsets in memory (engine.Hull.from_offsets: the file readers' path)."""
        probs = self.offsets_problems()
        if probs:
            self.problem_label.setText("✗ " + "\n✗ ".join(probs))
            return
        record, _problems = self.inputs()
        draft = self.m_part.values()[0].get("d")
        kw = record.mass() if record is not None else {"rho": getattr(self.hull, "rho", None)}
        try:
            if self.offsets_view == "grid":
                data = {"grid": self.m_grid.arrays()}
            else:
                data = {"sections": self.m_off.sections()}
            hull = bridge.hull_from_offsets(**data, draft=draft, name="edited offsets", **kw)
        except (bridge.Unavailable, engine.InputError, ValueError) as exc:
            self.say(f"offsets → hull: {exc}")
            return
        self.hull = hull
        self.hull_source = {"kind": "offsets", "name": getattr(hull, "name", "offsets")}
        self.strip_parts, self.strip = [], None
        self._refresh_geometry()
        self._on_edited("")
        self.say("hull rebuilt from the offsets table")

    def import_offsets(self, path, x_positive: str = "forward", **kw):
        """Load an offsets file (CSV/XLSX) as the hull, keeping the conditions typed."""
        vc, _ = self.m_cond.values()
        hull = bridge.load_hull(path, x_positive=x_positive, **kw)
        if x_positive == "forward" and any("positive aft" in n for n in getattr(hull, "notes", ())):
            # the file's own header says x is positive aft (the S-175 layout): read it that way
            x_positive = "aft"
            hull = bridge.load_hull(path, x_positive=x_positive, **kw)
        conds = {k: vc[k] for k in CONDITION_FIELDS if k in vc}
        self._set_hull(hull, {"kind": "file", "path": str(Path(path).absolute()), "x_positive": x_positive},
                       conditions=conds, rho=hull.rho)
        grid = files.grid_rows(path) if x_positive == "forward" and kw.get("x_origin", "midship") == "midship" else None
        if grid is not None:  # a stations × waterlines file: the grid view shows its cells as they are
            self._loading = True
            try:
                self.m_grid.set_block(grid)
                self._show_offsets_view("grid")
            finally:
                self._loading = False
            self._redraw_body_plan()
        self._mark_dirty()
        self.say(f"imported {Path(path).name}" + (" (stations × waterlines: shown as the file has it)" if grid else ""))
        return hull

    def hull_from_particulars(self):
        """Replace the geometry by one synthesised from the particulars typed (the tables stay as typed)."""
        record, _problems = self.inputs()
        if record is None:
            self.say("synthesize: fix the red cells first")
            return None
        try:
            hull = bridge.hull_from_particulars(record.particulars, n_sections=record.n_sections, rho=record.rho)
        except (bridge.Unavailable, engine.InputError) as exc:
            self.say(f"synthesize: {exc}")
            return None
        self.hull = hull
        self.hull_source = {"kind": "particulars", "name": getattr(hull, "name", "from particulars")}
        self.offsets_edited = False
        self.strip_parts, self.strip, self._sec_key = [], None, None
        self._loading = True
        try:
            self._offsets_from_hull()
        finally:
            self._loading = False
        self._refresh_geometry()
        self._on_edited("")
        self._redraw_body_plan()
        self._mark_dirty()
        self.say("hull synthesised from the particulars (engine.hull_from_particulars): " +
                 "; ".join(getattr(hull, "notes", ())[:2]))
        return hull

    def import_offsets_dialog(self):
        path = self.ask_path("open", "Import offsets", "Offsets (*.csv *.xlsx)")
        if not path:
            return
        try:
            self.import_offsets(path)
        except (bridge.Unavailable, engine.InputError, OSError) as exc:
            self.say(f"import offsets: {exc}")

    # ================================================================ strip runs
    def strip_jobs(self, hull, cond, opts, n_parts: int):
        wl = np.asarray(cond.wavelength_ratios, float)
        chunks = [c for c in np.array_split(wl, n_parts) if len(c)]
        C = bridge.Conditions()
        return [lambda ch=ch: self._strip_part(hull, C(froude=cond.froude, headings_deg=cond.headings_deg,
                                                        wavelength_ratios=tuple(ch)), opts)
                for ch in chunks]

    @staticmethod
    def _strip_part(hull, cond, opts):
        """One part of a run (runs in the worker thread): the engine's generator, then the steady
        forces and other lazily computed quantities, so the GUI thread never computes them."""
        result = yield from bridge.iter_strip(hull, cond, opts)
        yield engine.Progress(1, 1, "steady forces")
        result.gui_missing = bridge.prepare_strip(result)
        return result

    def run_strip(self) -> bool:
        """Start a strip run for every condition of the table; False (with the reason shown) if it cannot."""
        if self._run.running():
            self.say_run("a strip run is already going")
            return False
        record, _problems = self.inputs()
        if record is None:
            self.say_run("strip: fix the red cells first")
            return False
        if self.hull is None:
            self.say_run("strip: no hull geometry (the hull module is not available yet)")
            return False
        if not bridge.strip_available():
            self.say_run("strip: engine.iter_strip is not available yet")
            return False
        cond, opts = record.conditions, record.options
        try:
            hull = record.hull_for(self.hull)
        except engine.InputError as exc:  # mass properties the hull refuses (LCG beyond L/2, …)
            problems = {pr.field: f"{pr.value!r}: allowed {pr.allowed}" for pr in exc.problems}
            for m in (self.m_mass, self.m_opt, self.m_cond):
                m.set_problems(problems)
            self.problem_label.setText("✗ " + "\n✗ ".join(f"{k}: {v}" for k, v in problems.items()))
            self.say_run("strip: the hull refuses these inputs (red cells)")
            return False
        n_wl = len(cond.wavelength_ratios)
        # parts let curves fill in; each costs a redraw on this thread and a setup in the engine, so at most 3
        n_parts = self.parts if self.parts is not None else max(1, min(3, n_wl // 8))
        self._new_parts = []  # the previous results stay on screen until the first part arrives
        self._run_cond = cond
        self._run_hull = hull
        self._run_t0 = time.perf_counter()
        self._meter.start()
        self._run.start(self.strip_jobs(hull, cond, opts, max(1, n_parts)))
        self.actions["run"].setEnabled(False)
        self.actions["cancel"].setEnabled(True)
        self.cancel_button.setEnabled(True)
        self.say_run("strip run started")
        return True

    def cancel_strip(self):
        if self._run.running():
            self._run.cancel()
            self.say_run("cancelling the strip run at its next step…")

    def _on_run_begun(self, n):
        self.progress.setValue(0)
        self.progress.setFormat(f"strip: starting ({n} part{'s' if n > 1 else ''})")
        self.redraw()  # the plots' notes say "running"

    def _on_run_progress(self, frac, text):
        self.progress.setValue(int(1000 * frac))
        self.progress.setFormat(f"strip: {text}  %p%  {time.perf_counter() - self._run_t0:.1f} s")

    def _on_run_partial(self, k, result):
        self._new_parts.append(result)
        self.strip_parts = list(self._new_parts)
        self.strip = combine(self.strip_parts)
        self.strip_conditions = self._run_cond
        self.redraw()
        self.strip_updated.emit()

    def _on_run_finished(self, results):
        drawn = len(results) == len(self._new_parts)  # every part already arrived (and was drawn)
        self.strip_parts = list(results)
        if not drawn:
            self.strip = combine(self.strip_parts)
        self.last_run_seconds = time.perf_counter() - self._run_t0
        fails = list(getattr(self.strip, "failures", []) or [])
        self.say_run(f"strip run finished in {self.last_run_seconds:.1f} s"
                 + (f"; {len(fails)} condition(s) failed (NaN): {fails[0][1]}" if fails else ""))
        if not drawn:
            self.redraw()
        self.strip_updated.emit()

    def _on_run_cancelled(self):
        self.say_run("strip run cancelled" + ("; the parts finished are shown" if self._new_parts else
                                              "; the previous results stay on screen"))

    def _on_run_failed(self, message):
        self.say_run(f"strip run failed: {message}" + ("" if self._new_parts else "; the previous results stay on screen"))

    def _on_run_stopped(self):
        self.last_run_block_ms = self._meter.stop()
        self.actions["run"].setEnabled(True)
        self.actions["cancel"].setEnabled(False)
        self.cancel_button.setEnabled(False)
        self.progress.setFormat(f"strip: idle (longest GUI block {self.last_run_block_ms:.0f} ms)")
        if not self._new_parts:
            self.redraw()  # no part arrived: the plots' notes go back from "running"

    def run_controller(self) -> RunController:
        return self._run

    # ================================================================ files
    def _state(self) -> dict:
        """The project document: engine.Project (hull with the mass properties typed, conditions,
        options) plus the tables as typed, so invalid cells are kept for the next session too."""
        record, _problems = self.inputs()
        if self.hull is None:
            raise files.ProjectError("no hull geometry to save (the hull module is not available)")
        hull = self.hull  # invalid cells: the hull as it is and default conditions; the typed text is kept in "gui"
        if record is not None:
            try:
                hull = record.hull_for(self.hull)
            except engine.InputError:
                record = None
        project = bridge.Project()(hull=hull, conditions=record.conditions if record else bridge.Conditions()(),
                                   options=record.options if record else bridge.StripOptions()(),
                                   name=getattr(hull, "name", ""))
        fn, beta = self.selected()
        gui = {
            "hull_source": dict(self.hull_source),
            "tables": {"particulars": {n: self.m_part.text(n) for n in self.m_part.names()},
                       "mass": {n: self.m_mass.text(n) for n in self.m_mass.names()},
                       "conditions": {n: self.m_cond.text(n) for n in self.m_cond.names()},
                       "options": {n: self.m_opt.text(n) for n in self.m_opt.names()}},
            "offsets": self.m_off.points().tolist() if self.offsets_edited and self.offsets_view == "points" else None,
            "offsets_grid": self.m_grid.block() if self.offsets_edited and self.offsets_view == "grid" else None,
            "view": {"froude": fn, "heading_deg": beta},
        }
        return files.project_doc(project, gui)

    def save_project(self, path) -> Path:
        """Save atomically; a name without '.json' gets it (engine.load_hull reads projects by that suffix)."""
        path = Path(path)
        if path.suffix.lower() != ".json":
            path = path.with_name(path.name + ".json")
        p = files.save_project(path, self._state())
        self.path = p
        self.dirty = False
        self._add_recent(p)
        self._update_title()
        self.say(f"saved {p.name}")
        return p

    def save(self) -> bool:
        if self.path is None:
            return self.save_as_dialog()
        try:
            self.save_project(self.path)
            return True
        except (files.ProjectError, OSError) as exc:
            self.say(f"save: {exc}")
            return False

    def save_as_dialog(self) -> bool:
        path = self.ask_path("save", "Save project as", "SeaSheet project (*.json)")
        if not path:
            return False
        try:
            self.save_project(path)
            return True
        except (files.ProjectError, OSError) as exc:
            self.say(f"save: {exc}")
            return False

    def open_project(self, path):
        """Open a project file; a bad file raises files.ProjectError and changes nothing."""
        doc, project = files.load_project(path)
        gui = doc.get("gui") or {}
        src = gui.get("hull_source") or {"kind": "project", "path": str(Path(path).absolute())}
        cond = project.conditions
        self._set_hull(project.hull, src,
                       conditions={k: tuple(getattr(cond, k)) for k in CONDITION_FIELDS},
                       options={k: getattr(project.options, k) for k in bridge.record_fields(type(project.options))},
                       rho=project.hull.rho, offsets=gui.get("offsets"), offsets_grid=gui.get("offsets_grid"))
        t = gui.get("tables") or {}
        self._loading = True
        try:
            for m, key in ((self.m_part, "particulars"), (self.m_mass, "mass"), (self.m_cond, "conditions"),
                           (self.m_opt, "options")):
                m.set_texts(t.get(key) or {})
        finally:
            self._loading = False
        self._fill_selectors()
        view = gui.get("view") or {}
        for combo, k in ((self.speed, "froude"), (self.heading, "heading_deg")):
            if view.get(k) is not None:
                for i in range(combo.count()):
                    if abs(combo.itemData(i) - float(view[k])) < 1e-9:
                        combo.setCurrentIndex(i)
        self._refresh_geometry()
        self._on_edited("")
        self.update_formulas()
        self._redraw_body_plan()
        self.path = Path(path).absolute()
        self.dirty = False
        self._add_recent(self.path)
        self._update_title()
        return doc

    def open_project_dialog(self):
        if not self._may_discard():
            return
        path = self.ask_path("open", "Open project", "SeaSheet project (*.json)")
        if path:
            self._open_reporting(path)

    def _open_reporting(self, path):
        try:
            self.open_project(path)
            self.say(f"opened {Path(path).name}")
        except (files.ProjectError, OSError) as exc:
            self.say(f"open: {exc}")

    def new_project(self):
        if self._may_discard():
            self.load_example("modified-wigley")
            self.say("new project from the example hull")

    def _may_discard(self) -> bool:
        """True when there is nothing unsaved or the user agrees (saving first if asked)."""
        if not self.dirty:
            return True
        answer = self.confirm("The project has unsaved changes. Save them first?")
        if answer == "save":
            return self.save()
        return answer == "discard"

    # --- recent files
    def recent_files(self) -> list[str]:
        v = self.settings.value("recent", [])
        if isinstance(v, str):
            v = [v]
        return [str(p) for p in (v or [])]

    def _add_recent(self, path):
        rec = [str(Path(path).absolute())] + [p for p in self.recent_files() if p != str(Path(path).absolute())]
        self.settings.setValue("recent", rec[:MAX_RECENT])
        self._fill_recent_menu()

    def _fill_recent_menu(self):
        self.recent_menu.clear()
        for p in self.recent_files():
            a = self.recent_menu.addAction(p)
            a.triggered.connect(lambda _=False, p=p: self._may_discard() and self._open_reporting(p))
        self.recent_menu.setEnabled(bool(self.recent_files()))

    # --- export
    def export(self, kind: str, path) -> Path:
        """Export through engine.report; formula results are recomputed at the strip run's conditions."""
        record, _problems = self.inputs()
        cond = self.strip_conditions or (record.conditions if record is not None else None)
        if cond is None:
            raise engine.InputError.single("conditions", None, "valid conditions (see the red cells)")
        formula = None
        if record is not None:
            record = self.formula_inputs(record)
            try:
                formula, _notes = bridge.solve_formulas(record.particulars, cond, rho=record.rho,
                                                        extrapolation=record.extrapolation)
            except bridge.Unavailable:
                formula = None
        hull = getattr(self, "_run_hull", None) if self.strip is not None else None
        hull = hull or self.hull or (record.particulars if record is not None else None)
        src = self.hull_source
        out = bridge.export_report(kind, path, hull=hull, conditions=cond, strip=self.strip, formula=formula,
                                   hull_source=str(src.get("path") or src.get("name") or src.get("kind", "")),
                                   command="SeaSheet GUI")
        self.say(f"exported {Path(path).name}")
        return Path(out) if out else Path(path)

    def export_dialog(self, kind: str):
        filt = {"xlsx": "Excel workbook (*.xlsx)", "json": "JSON (*.json)", "csv": "CSV (*.csv)"}[kind]
        path = self.ask_path("save", f"Export {kind.upper()}", filt)
        if not path:
            return
        try:
            self.export(kind, path)
        except (bridge.Unavailable, engine.InputError, OSError) as exc:
            self.say(f"export: {exc}")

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

    # ================================================================ help, settings, close
    def conventions_dialog(self) -> ConventionsDialog:
        if self._conventions is None:
            self._conventions = ConventionsDialog(self)
        return self._conventions

    def show_conventions(self):
        d = self.conventions_dialog()
        d.show()
        d.activateWindow()
        return d

    def _restore_settings(self):
        s = self.settings
        g = s.value("window/geometry")
        if isinstance(g, QByteArray) and not g.isEmpty():
            self.restoreGeometry(g)
        st = s.value("window/state")
        if isinstance(st, QByteArray) and not st.isEmpty():
            self.restoreState(st)
        for key, sp in (("window/splitter", self.splitter), ("window/left", self.left_splitter),
                        ("window/right", self.right_splitter)):
            v = s.value(key)
            if isinstance(v, QByteArray) and not v.isEmpty():
                sp.restoreState(v)
        for key, combo in (("view/x_axis", self.x_axis), ("view/units", self.units), ("view/complex", self.cplx)):
            v = s.value(key)
            if v is not None:
                i = combo.findText(str(v))
                if i >= 0:
                    combo.setCurrentIndex(i)
        ex = s.value("formulas/extrapolation")
        if ex in bridge.EXTRAPOLATIONS:
            self.set_extrapolation(str(ex))
        tab = s.value("view/tab")
        if tab is not None:
            try:
                self.plot_tabs.setCurrentIndex(int(tab))
            except (TypeError, ValueError):
                pass
        self._fill_recent_menu()

    def save_settings(self):
        s = self.settings
        s.setValue("window/geometry", self.saveGeometry())
        s.setValue("window/state", self.saveState())
        s.setValue("window/splitter", self.splitter.saveState())
        s.setValue("window/left", self.left_splitter.saveState())
        s.setValue("window/right", self.right_splitter.saveState())
        s.setValue("view/x_axis", self.x_axis.currentText())
        s.setValue("view/units", self.units.currentText())
        s.setValue("view/complex", self.cplx.currentText())
        s.setValue("view/tab", self.plot_tabs.currentIndex())
        s.sync()

    def closeEvent(self, event):
        if not self._may_discard():
            event.ignore()
            return
        self.save_settings()
        if self._run.running():
            self.say("stopping the strip run…")
        self._sections_timer.stop()
        self.shutdown_workers(60000)
        self._formula_timer.stop()
        self._offsets_timer.stop()
        event.accept()
