"""Importing an offsets file off the GUI thread: the file is read and the hull built in a worker.

Reading the S-175 offsets (``engine.load_hull``: parse, fit, hydrostatics, twice when its header says x is
positive aft) and building the sections the window shows took 100-200 ms, and with the redraw that followed
the event loop stood still for 150-700 ms (issue 12 item 8; benchmarks/gui.md). :func:`read_offsets` does
all of that; the menu's import runs it in a :class:`gui.worker.RunController`, and the GUI thread only
takes the result (:meth:`ImportJob._take_import`): the question about a reversed hull, the tables, the
curves. ``MainWindow.import_offsets`` (scripts, tests) runs the same two steps in the calling thread.
File → Import mesh (gui/interop_actions.py) runs in the same worker, so one import goes at a time.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QObject, Signal

from . import bridge, files
from .input_panel import CONDITION_FIELDS
from .project_actions import Question
from .worker import RunController

AFT_HEADER_NOTE = "the file's header says x is positive aft"
"""The start of engine.load_hull's note when the file's own header says x is positive aft (the S-175)."""

SECTION_PANELS = (10, 20)
"""Panels per section of the views an import draws: the offsets table (10) and the Hull tab (20)."""


@dataclass(frozen=True)
class ImportedOffsets:
    """An offsets file read into a hull, with what the window shows of it, ready for the GUI thread."""

    path: str              # the file, absolute
    hull: object           # engine hull from engine.load_hull
    x_positive: str        # 'forward' or 'aft', as finally read
    reversed_note: str | None  # the hull's warning that it looks bow-to-stern reversed, or None
    grid: list | None      # the file's stations × waterlines cells as they are, or None (points layout)
    options: dict          # the keywords given to engine.load_hull besides x_positive


def read_offsets(path, x_positive: str = "forward", **kw) -> ImportedOffsets:
    """Read an offsets file (CSV/XLSX) as engine.load_hull does, in the thread that calls it.

    A file whose header says x is positive aft is read that way. The sections the window then draws (the
    offsets table's and the Hull tab's; the hull keeps them) are built here too, so the GUI thread only
    reads them. Raises engine.InputError or OSError.
    """
    hull = bridge.load_hull(path, x_positive=x_positive, **kw)
    if x_positive == "forward" and any(n.startswith(AFT_HEADER_NOTE) for n in getattr(hull, "notes", ())):
        x_positive = "aft"
        hull = bridge.load_hull(path, x_positive=x_positive, **kw)
    for n in SECTION_PANELS:  # Hull.panels builds once per panel count and keeps the result
        try:
            hull.panels(n)
        except bridge.InputError:
            pass  # the window says so when it draws them
    grid = files.grid_rows(path) if x_positive == "forward" and kw.get("x_origin", "midship") == "midship" else None
    return ImportedOffsets(str(Path(path).absolute()), hull, x_positive, bridge.reversed_note(hull), grid, dict(kw))


def _import_job(path, x_positive, kw):
    """Worker thread: one progress step, then the file read (:func:`read_offsets`)."""
    yield bridge.Progress(0, 1, f"reading {Path(path).name}")
    return read_offsets(path, x_positive, **kw)


class ImportSignals(QObject):
    """``imported(hull)`` once an imported hull is the window's; ``import_stopped()`` when a File → Import
    has ended either way (taken, cancelled at the reversal question, or failed)."""

    imported = Signal(object)
    import_stopped = Signal()


class ImportJob:
    """Mixin of the window: File → Import offsets reads the file in a worker (:func:`read_offsets`), and the
    GUI thread takes the hull it sends (:meth:`_take_import`)."""

    def _init_import(self):
        self._imp_run = RunController(self)
        self.import_signals = ImportSignals(self)
        self._imp_run.finished.connect(self._on_import_read)
        self._imp_label = "import offsets"  # what the status line calls the import going (offsets or mesh)
        self._imp_run.failed.connect(lambda m: self.say(f"{self._imp_label}: {m}"))
        self._imp_run.stopped.connect(self._import_maybe_done)
        self._imp_taking = False       # a result is being taken (the reversal question waits on the user)
        self._pending_reread = None    # (path, x_positive, options) to read again when this import ends

    def import_running(self) -> bool:
        return self._imp_run.running() or self._imp_taking

    def import_offsets_dialog(self):
        path = self.ask_path("open", "Import offsets", "Offsets (*.csv *.xlsx)")
        if path:
            self.start_import(path)

    def start_import(self, path, x_positive: str = "forward", **kw) -> bool:
        """Read ``path`` in the worker; its hull replaces the window's when it arrives (``import_signals``).
        False while another import is going."""
        if self.import_running():
            self.say("an import is already going")
            return False
        self.say(f"importing {Path(path).name} …")
        self._imp_label = "import offsets"
        self._imp_run.start([lambda: _import_job(path, x_positive, kw)])
        return True

    def import_offsets(self, path, x_positive: str = "forward", **kw):
        """Load an offsets file (CSV/XLSX) as the hull in the calling thread, keeping the conditions typed;
        the hull, or None when the user cancels at the reversal question. Raises engine.InputError, OSError."""
        return self._take_import(read_offsets(path, x_positive, **kw),
                                 reread=lambda imp, xp: read_offsets(imp.path, xp, **imp.options))

    def _on_import_read(self, results):
        self._imp_taking = True
        try:
            if isinstance(results[0], ImportedOffsets):
                self._take_import(results[0], reread=self._reread_later)
            else:  # a mesh or PDStrip geometry (gui/interop_actions.py)
                self._take_mesh(results[0])
        except bridge.InputError as exc:  # the hull refuses the window's conditions
            self.say(f"{self._imp_label}: {exc}")
        finally:
            self._imp_taking = False
        self._import_maybe_done()

    def _reread_later(self, imp: ImportedOffsets, x_positive: str):
        """The other direction, read in the worker once this import has ended (None: nothing to take now)."""
        self._pending_reread = (imp.path, x_positive, imp.options)
        return None

    def _import_maybe_done(self):
        if self.import_running():
            return
        pending, self._pending_reread = self._pending_reread, None
        if pending is not None:
            self.start_import(pending[0], pending[1], **pending[2])
        else:
            self.import_signals.import_stopped.emit()

    def _take_import(self, imp: ImportedOffsets, reread):
        """GUI thread: the hull read becomes the window's. A likely reversed hull (a bulb at the stern, a
        transom at the bow) is asked about first; ``reread(imp, x_positive)`` reads the other direction
        (an ImportedOffsets to take now, or None when it will arrive later)."""
        name = Path(imp.path).name
        if imp.reversed_note:
            flipped = "aft" if imp.x_positive == "forward" else "forward"
            answer = self.confirm(Question(
                f"{name}: {imp.reversed_note}.\n\nRead it with x positive {flipped} instead?",
                {"reverse": f"Read x positive {flipped}", "keep": "Keep as read", "cancel": "Cancel import"}))
            if answer == "cancel":
                self.say(f"import of {name} cancelled")
                return None
            if answer == "reverse":
                imp = reread(imp, flipped)
                if imp is None:
                    self.say(f"reading {name} with x positive {flipped} …")
                    return None
        vc, _ = self.m_cond.values()
        conds = {k: vc[k] for k in CONDITION_FIELDS if k in vc}
        hull = imp.hull
        self._set_hull(hull, {"kind": "file", "path": imp.path, "x_positive": imp.x_positive},
                       conditions=conds, rho=hull.rho)
        if imp.grid is not None:  # a stations × waterlines file: the grid view shows its cells as they are
            self._loading = True
            try:
                self.m_grid.set_block(imp.grid)
                self._show_offsets_view("grid")
            finally:
                self._loading = False
            self._redraw_body_plan()
        self._mark_dirty()
        self.say(f"imported {name}" + (" (stations × waterlines: shown as the file has it)" if imp.grid else ""))
        self.import_signals.imported.emit(hull)
        return hull
