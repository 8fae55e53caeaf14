"""The window's interop actions: import a mesh (STL/OBJ) or PDStrip geometry; export WAMIT and OrcaFlex files.

The options dialog is injectable (``window.ask_mesh_options = lambda path: {...}`` returns the keywords of
``engine.load_hull`` or None to cancel), as ``ask_path`` is, so tests never block on a modal window. The
conventions of each export are the engine's (docs/interop.md); the engine is reached through :mod:`gui.bridge`.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtWidgets import QComboBox, QDialog, QDialogButtonBox, QDoubleSpinBox, QFormLayout, QSpinBox

from . import bridge
from .input_panel import CONDITION_FIELDS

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


class InteropActions:
    """Mixin of the window: Import mesh / PDStrip geometry, Export WAMIT, Export OrcaFlex."""

    def import_mesh(self, path, **kw):
        """Load a mesh (.stl, .obj) or a PDStrip geometry file (.out) as the hull, keeping the conditions typed.

        ``kw``: engine.load_hull's keywords (``draft``, ``L``, ``forward_axis``, ``up_axis``, ``mesh_units``,
        ``stations``). The hull's notes carry the mesh check (sliced against the mesh's own hydrostatics).
        """
        vc, _ = self.m_cond.values()
        hull = bridge.load_hull(path, **kw)
        conds = {k: vc[k] for k in CONDITION_FIELDS if k in vc}
        kind = "mesh" if Path(path).suffix.lower() in (".stl", ".obj") else "pdstrip"
        self._set_hull(hull, {"kind": kind, "path": str(Path(path).absolute()), **kw}, conditions=conds, rho=hull.rho)
        self._mark_dirty()
        check = next((n for n in hull.notes if n.startswith("mesh check")), "")
        self.say(f"imported {Path(path).name}" + (f"; {check}" if check else ""))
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
        try:
            self.import_mesh(path, **kw)
        except (bridge.InputError, OSError) as exc:
            self.say(f"import mesh: {exc}")

    def export_interop(self, kind: str, path) -> list[Path]:
        """Write the last strip run's zero-speed results: ``kind`` 'wamit' (``path`` a prefix; a .1/.3/.4
        suffix is dropped) or 'orcaflex' (a YAML file)."""
        if self.strip is None:
            raise bridge.InputError.single("strip", None, "a finished strip run (▶ Run strip) whose speeds "
                                           "include Fn = 0")
        hull = getattr(self, "_run_hull", None) or self.hull
        name = getattr(hull, "name", "seasheet")
        if kind == "wamit":
            p = Path(path)
            prefix = p.with_suffix("") if p.suffix in (".1", ".3", ".4") else p
            out = bridge.write_wamit(self.strip, prefix, name=name)
        else:
            out = [bridge.write_orcaflex(self.strip, path, name=name)]
        self.say(f"exported {', '.join(Path(o).name for o in out)}")
        return [Path(o) for o in out]

    def export_interop_dialog(self, kind: str):
        title, filt = {"wamit": ("Export WAMIT .1/.3/.4 (give the prefix)", "WAMIT numeric files (*.1 *.3 *.4)"),
                       "orcaflex": ("Export OrcaFlex RAOs", "OrcaFlex text data (*.yml)")}[kind]
        path = self.ask_path("save", title, filt)
        if not path:
            return
        try:
            self.export_interop(kind, path)
        except (bridge.InputError, OSError) as exc:
            self.say(f"export {kind}: {exc}")
