"""The window's interop actions: import a mesh (STL/OBJ) or PDStrip geometry; export WAMIT and OrcaFlex files.

Reading and slicing a mesh, and writing the export files, run off the GUI thread (gui/worker.py), as
File → Import offsets does (gui/import_job.py). The options dialog is injectable
(``window.ask_mesh_options = lambda path: {...}`` returns the keywords of ``engine.load_hull`` or None to
cancel), as ``ask_path`` is, so tests never block on a modal window. The conventions of each export are
the engine's (docs/interop.md); the engine is reached through :mod:`gui.bridge`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from PySide6.QtCore import QObject, Signal
from PySide6.QtWidgets import QComboBox, QDialog, QDialogButtonBox, QDoubleSpinBox, QFormLayout, QSpinBox

from . import bridge
from .import_job import SECTION_PANELS
from .input_panel import CONDITION_FIELDS
from .worker import RunController

AXES = ("+x", "-x", "+y", "-y", "+z", "-z")
UNITS = ("m", "mm", "cm", "km", "in", "ft")


class MeshOptionsDialog(QDialog):
    """Draught, axes, units, stations and length of a mesh; draught and length of a PDStrip file."""

    def __init__(self, path, parent=None):
        super().__init__(parent)
        self.mesh = Path(path).suffix.lower() in (".stl", ".obj")
        self.setWindowTitle(f"Import {Path(path).name}")
        form = QFormLayout(self)
        self.draft = QDoubleSpinBox(decimals=4, minimum=0.0, maximum=1e4)
        self.draft.setSpecialValueText("the mesh's z = 0" if self.mesh else "the sections' top")
        self.draft.setToolTip("draught above the lowest point, m (level trim)")
        form.addRow("Draught (m)", self.draft)
        self.length = QDoubleSpinBox(decimals=3, minimum=0.0, maximum=1e4)
        self.length.setSpecialValueText("the wetted length" if self.mesh else "the stations' extent")
        form.addRow("Length L (m)", self.length)
        if self.mesh:
            self.forward, self.up, self.units = QComboBox(), QComboBox(), QComboBox()
            self.forward.addItems(AXES)
            self.up.addItems(AXES)
            self.up.setCurrentText("+z")
            self.units.addItems(UNITS)
            self.stations = QSpinBox(minimum=5, maximum=2000, value=51)
            form.addRow("Forward axis (toward the bow)", self.forward)
            form.addRow("Up axis", self.up)
            form.addRow("Mesh units", self.units)
            form.addRow("Stations to slice", self.stations)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def options(self) -> dict:
        """The keywords of engine.load_hull the fields give (defaults left out)."""
        kw = {}
        if self.draft.value() > 0:
            kw["draft"] = self.draft.value()
        if self.length.value() > 0:
            kw["L"] = self.length.value()
        if self.mesh:
            kw.update(forward_axis=self.forward.currentText(), up_axis=self.up.currentText(),
                      mesh_units=self.units.currentText(), stations=self.stations.value())
        return kw


def default_ask_mesh_options(parent, path) -> dict | None:
    dialog = MeshOptionsDialog(path, parent)
    return dialog.options() if dialog.exec() == QDialog.Accepted else None


@dataclass(frozen=True)
class ImportedMesh:
    """A mesh or PDStrip geometry file read into a hull, with the sections the window draws, for the GUI thread."""

    path: str       # the file, absolute
    hull: object    # engine hull from engine.load_hull
    kind: str       # 'mesh' (.stl, .obj) or 'pdstrip'
    options: dict   # the keywords given to engine.load_hull


def read_mesh(path, **kw) -> ImportedMesh:
    """Read and slice a mesh (or read a PDStrip file) as engine.load_hull does, in the thread that calls it,
    and build the sections the window then draws (the hull keeps them). Raises engine.InputError or OSError."""
    hull = bridge.load_hull(path, **kw)
    for n in SECTION_PANELS:  # Hull.panels builds once per panel count and keeps the result
        try:
            hull.panels(n)
        except bridge.InputError:
            pass  # the window says so when it draws them
    kind = "mesh" if Path(path).suffix.lower() in (".stl", ".obj") else "pdstrip"
    return ImportedMesh(str(Path(path).absolute()), hull, kind, dict(kw))


def _mesh_job(path, kw):
    """Worker thread: one progress step, then the file read and sliced (:func:`read_mesh`)."""
    yield bridge.Progress(0, 1, f"reading {Path(path).name}")
    return read_mesh(path, **kw)


def _export_job(kind, result, path, name):
    """Worker thread: the WAMIT or OrcaFlex files written (each atomically, by the engine)."""
    yield bridge.Progress(0, 1, f"writing {Path(path).name}")
    if kind == "wamit":
        return [Path(o) for o in bridge.write_wamit(result, path, name=name)]
    return [Path(bridge.write_orcaflex(result, path, name=name))]


class InteropSignals(QObject):
    """``exported(paths)`` when an export's files are written; ``export_stopped()`` when it has ended either way."""

    exported = Signal(object)
    export_stopped = Signal()


class InteropActions:
    """Mixin of the window: Import mesh / PDStrip geometry, Export WAMIT, Export OrcaFlex.

    The import runs in the window's import worker (gui/import_job.py: one import at a time, the GUI thread
    only takes the hull); the exports in a worker of their own (writing WAMIT files took 90-260 ms)."""

    def import_mesh(self, path, **kw):
        """Load a mesh (.stl, .obj) or a PDStrip geometry file (.out) as the hull in the calling thread,
        keeping the conditions typed (scripts, tests; the menu reads it in the worker: :meth:`start_mesh_import`).

        ``kw``: engine.load_hull's keywords (``draft``, ``L``, ``forward_axis``, ``up_axis``, ``mesh_units``,
        ``stations``). The hull's notes carry the mesh check (sliced against the mesh's own hydrostatics).
        """
        return self._take_mesh(read_mesh(path, **kw))

    def start_mesh_import(self, path, **kw) -> bool:
        """Read ``path`` in the import worker; its hull replaces the window's when it arrives
        (``import_signals``). False while another import is going."""
        if self.import_running():
            self.say("an import is already going")
            return False
        self.say(f"importing {Path(path).name} …")
        self._imp_label = "import mesh"
        self._imp_run.start([lambda: _mesh_job(path, kw)])
        return True

    def _take_mesh(self, imp: ImportedMesh):
        """GUI thread: the hull read becomes the window's (the conditions typed are kept)."""
        vc, _ = self.m_cond.values()
        hull = imp.hull
        conds = {k: vc[k] for k in CONDITION_FIELDS if k in vc}
        self._set_hull(hull, {"kind": imp.kind, "path": imp.path, **imp.options}, conditions=conds, rho=hull.rho)
        self._mark_dirty()
        check = next((n for n in hull.notes if n.startswith("mesh check")), "")
        self.say(f"imported {Path(imp.path).name}" + (f"; {check}" if check else ""))
        self.import_signals.imported.emit(hull)
        return hull

    def import_mesh_dialog(self):
        path = self.ask_path("open", "Import mesh or PDStrip geometry",
                             "Meshes and PDStrip geometry (*.stl *.obj *.out)")
        if not path:
            return
        ask = getattr(self, "ask_mesh_options", None) or (lambda p: default_ask_mesh_options(self, p))
        kw = ask(path)
        if kw is None:
            self.say(f"import of {Path(path).name} cancelled")
            return
        self.start_mesh_import(path, **kw)

    # --- exports -------------------------------------------------------------------------------
    def _export_controller(self) -> RunController:
        if getattr(self, "_exp_run", None) is None:
            self._exp_run = RunController(self)
            self._interop_signals = InteropSignals(self)
            self._exp_run.finished.connect(self._on_exported)
            self._exp_run.failed.connect(lambda m: self.say(f"export {self._exp_kind}: {m}"))
            self._exp_run.stopped.connect(self._interop_signals.export_stopped)
        return self._exp_run

    @property
    def interop_signals(self) -> InteropSignals:
        """The export worker's signals (made with it, on first use)."""
        self._export_controller()
        return self._interop_signals

    def _export_args(self, kind: str, path):
        if self.strip is None:
            raise bridge.InputError.single("strip", None, "a finished strip run (▶ Run strip) whose speeds "
                                           "include Fn = 0")
        hull = getattr(self, "_run_hull", None) or self.hull
        p = Path(path)
        if kind == "wamit" and p.suffix in (".1", ".3", ".4"):
            p = p.with_suffix("")  # a chosen .1/.3/.4 file names the prefix
        return kind, self.strip, p, getattr(hull, "name", "seasheet")

    def export_interop(self, kind: str, path) -> list[Path]:
        """Write the last strip run's zero-speed results in the calling thread: ``kind`` 'wamit' (``path`` a
        prefix; a .1/.3/.4 suffix is dropped) or 'orcaflex' (a YAML file). The menu writes in a worker
        (:meth:`start_export`)."""
        out = bridge.drive(_export_job(*self._export_args(kind, path)))[0]
        self.say(f"exported {', '.join(o.name for o in out)}")
        return out

    def start_export(self, kind: str, path) -> bool:
        """Write the files in the export worker (``interop_signals``); False (said) when there is no run to
        export or an export is going. The engine writes each file atomically."""
        run = self._export_controller()
        if run.running():
            self.say("an export is already going")
            return False
        try:
            args = self._export_args(kind, path)
        except bridge.InputError as exc:
            self.say(f"export {kind}: {exc}")
            return False
        self._exp_kind = kind
        self.say(f"exporting {args[2].name} …")
        run.start([lambda: _export_job(*args)])
        return True

    def _on_exported(self, results):
        out = results[0]
        self.say(f"exported {', '.join(o.name for o in out)}")
        self._interop_signals.exported.emit(out)

    def export_interop_dialog(self, kind: str):
        title, filt = {"wamit": ("Export WAMIT .1/.3/.4 (give the prefix)", "WAMIT numeric files (*.1 *.3 *.4)"),
                       "orcaflex": ("Export OrcaFlex RAOs", "OrcaFlex text data (*.yml)")}[kind]
        path = self.ask_path("save", title, filt)
        if path:
            self.start_export(kind, path)
