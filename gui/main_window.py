"""The SeaSheet main window: inputs as spreadsheets on the left, formula and strip curves on the right.

The window is assembled from its pieces, one module each: :mod:`gui.input_panel` (tables, offsets, the
input record), :mod:`gui.results_area` (plots, comparison, live formulas), :mod:`gui.strip_run` (the
strip run and its status), :mod:`gui.sections_job` (the Sections tab's job), :mod:`gui.import_job`
(import offsets, the file read in a worker), :mod:`gui.project_actions` (open, save, recent, export) and
:mod:`gui.interop_actions` (meshes in, WAMIT and OrcaFlex out). This module builds the actions and menus,
keeps the settings and closes cleanly. The engine is reached only through :mod:`gui.bridge`. Dialogs are
injectable (``confirm``, ``ask_path``) so tests never block on a modal window; settings go to the
QSettings object given.
"""

from __future__ import annotations

import math
from pathlib import Path

from PySide6.QtCore import QByteArray, QSettings, Qt, QTimer, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMainWindow, QSplitter, QToolBar

from . import bridge
from .import_job import ImportJob
from .input_panel import InputPanel
from .interop_actions import InteropActions
from .panel3d_run import Panel3DRun
from .project_actions import ProjectActions, default_ask_path, default_confirm
from .results_area import ResultsArea
from .sections_job import SectionsJob
from .strip_run import StripRun
from .widgets import ConventionsDialog


class MainWindow(InputPanel, ResultsArea, Panel3DRun, StripRun, SectionsJob, ImportJob, ProjectActions, InteropActions,
                 QMainWindow):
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
        self._init_run()
        self._init_panel3d()  # the 3D column (gui/panel3d_run.py, issue 17)
        self._formula_timer = QTimer(self)
        self._formula_timer.setSingleShot(True)
        self._formula_timer.setInterval(0)
        self._formula_timer.timeout.connect(self.update_formulas)
        self._offsets_timer = QTimer(self)
        self._offsets_timer.setSingleShot(True)
        self._offsets_timer.setInterval(250)
        self._offsets_timer.timeout.connect(self._offsets_to_hull)
        self._conventions = None
        self._init_sections()
        self._init_import()
        self._build_ui()
        self._connect_sections()
        self._connect_run()
        self._restore_settings()
        if open_example:
            self.load_example("modified-wigley")
        self._update_title()

    def _build_ui(self):
        self.setWindowTitle("SeaSheet")
        # 1500 × 920 where the screen has room, else the screen's free area (a 1366 × 768 laptop, 1280 × 720)
        screen = self.screen().availableGeometry() if self.screen() is not None else None
        self.resize(1500 if screen is None else min(1500, screen.width()),
                    920 if screen is None else min(920, screen.height()))
        left, right = self._build_inputs(), self._build_results()
        self.splitter = QSplitter(Qt.Horizontal)
        self.splitter.addWidget(left)
        self.splitter.addWidget(right)
        self.splitter.setSizes([430, 1070])
        self.setCentralWidget(self.splitter)
        self.left_splitter, self.right_splitter = left, right
        self._build_actions()
        self._build_view_toolbar()
        self._build_menus()
        self._build_status()
        self._build_panel3d_ui()

    def _build_actions(self):
        """The actions (with shortcuts) and the main toolbar."""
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
        act("import_mesh", "Import mesh (STL/OBJ) or PDStrip geometry…", self.import_mesh_dialog)
        act("run", "▶ Run strip", self.run_strip, "F5", "run strip theory for all conditions (F5)")
        act("cancel", "■ Cancel", self.cancel_strip, "Shift+F5", "stop the strip run at its next step")
        act("xlsx", "Export Excel…", lambda: self.export_dialog("xlsx"))
        act("json", "Export JSON…", lambda: self.export_dialog("json"))
        act("csv", "Export CSV…", lambda: self.export_dialog("csv"))
        act("plots", "Export plots of this tab…", self.export_plots_dialog)
        act("wamit", "Export WAMIT .1/.3/.4…", lambda: self.export_interop_dialog("wamit"),
            tip="zero-speed strip results in WAMIT's numeric formats (docs/interop.md)")
        act("orcaflex", "Export OrcaFlex RAOs…", lambda: self.export_interop_dialog("orcaflex"),
            tip="zero-speed RAOs as an OrcaFlex vessel-type table (docs/interop.md)")
        act("about", "Conventions and normalisations…", self.show_conventions, "F1")
        act("quit", "Quit", self.close, QKeySequence.Quit)
        self.actions["cancel"].setEnabled(False)

        tb = QToolBar("main")
        tb.setObjectName("toolbar_main")
        for k in ("new", "open", "save", "import", "run", "cancel", "xlsx"):
            tb.addAction(self.actions[k])
        self.addToolBar(tb)

    def _build_menus(self):
        mb = self.menuBar()
        fm = mb.addMenu("&File")
        for k in ("new", "open", "save", "save_as"):
            fm.addAction(self.actions[k])
        self.recent_menu = fm.addMenu("Recent files")
        fm.addSeparator()
        for k in ("import", "import_mesh", "xlsx", "json", "csv", "plots", "wamit", "orcaflex"):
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
        a.setToolTip("a plausible hull whose Cb, Cw and LCF reproduce the particulars, "
                     "so strip theory can run when only particulars are known")
        a.triggered.connect(lambda _=False: self.hull_from_particulars())
        em.addAction(a)
        self.actions["synthesize"] = a
        rm = mb.addMenu("&Run")
        rm.addAction(self.actions["run"])
        rm.addAction(self.actions["cancel"])
        hm = mb.addMenu("&Help")
        hm.addAction(self.actions["about"])


    def say(self, text: str):
        """The general status line (formula notes, files); long notes are cut, whole in the tooltip."""
        self.status.setText(text if len(text) <= 110 else text[:107] + "…")
        self.status.setToolTip(text)

    def shutdown_workers(self, timeout_ms: int = 60000) -> bool:
        """Stop the strip run, the sections job, an import, a study and a 3D run, and wait for their threads."""
        a = self._run.shutdown(timeout_ms)
        b = self._sec_run.shutdown(timeout_ms)
        c = self._imp_run.shutdown(timeout_ms)
        d = self.study_tab.shutdown(timeout_ms)  # the Study tab's run (gui/study_tab.py)
        e = self.shutdown_panel3d(timeout_ms)  # the 3D run (gui/panel3d_run.py)
        f = self._exp_run.shutdown(timeout_ms) if getattr(self, "_exp_run", None) is not None else True  # exports
        return a and b and c and d and e and f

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
