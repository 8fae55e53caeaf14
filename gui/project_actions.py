"""The window's project actions: examples, open/save, recent files, export (import: gui.import_job).

Nothing is lost: edits mark the title, and every action that would drop them asks first (``confirm``);
saves are atomic (:mod:`gui.files`). Dialogs are injectable (``confirm``, ``ask_path``).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
from PySide6.QtWidgets import QFileDialog, QMessageBox

from . import bridge, files
from .input_panel import CONDITION_FIELDS, MASS_FIELDS, PARTICULAR_FIELDS

MAX_RECENT = 8
DEFAULT_CONDITIONS = {"froude": (0.0, 0.15), "headings_deg": (180.0, 135.0), "wavelength_ratios": "0.3:3:28"}


class Question(str):
    """A question for ``confirm`` with its own answers: ``choices`` {answer: button label}, the last the
    escape answer. It is a str, so a confirm callback that only reads the text keeps working."""

    def __new__(cls, text: str, choices: dict[str, str]):
        q = super().__new__(cls, text)
        q.choices = dict(choices)
        return q


def default_confirm(parent, question: str) -> str:
    """'save', 'discard' or 'cancel' from a message box; a :class:`Question` offers its own choices."""
    choices = getattr(question, "choices", None)
    if choices:
        box = QMessageBox(QMessageBox.Warning, "SeaSheet", str(question), QMessageBox.NoButton, parent)
        roles = [QMessageBox.AcceptRole] + [QMessageBox.DestructiveRole] * (len(choices) - 2) + [QMessageBox.RejectRole]
        buttons = {box.addButton(label, role): key for (key, label), role in zip(choices.items(), roles)}
        box.exec()
        return buttons.get(box.clickedButton(), list(choices)[-1])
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


class ProjectActions:
    """Mixin of the window: examples, open/save (atomic), recent files, export reports,
    the dirty mark in the title and the confirm-before-discard question."""

    def load_example_checked(self, name: str):
        if self._may_discard():
            self.load_example(name)

    def load_example(self, name: str):
        """Open an example hull with the default conditions (the window is never empty)."""
        hull = bridge.example_hull(name)
        self._set_hull(hull, {"kind": "example", "name": name}, rho=hull.rho)
        self.path = None
        self.dirty = False
        self._update_title()

    def _set_hull(self, hull, source: dict, values: dict | None = None, conditions: dict | None = None,
                  options: dict | None = None, rho: float | None = None, offsets=None, offsets_grid=None):
        self._loading = True
        try:
            self.hull, self.hull_source = hull, source
            # the keels are the user's input (engine.RunInputs.bilge_keels): a new hull brings its own (a
            # project's) or none; a hull rebuilt from the tables (gui/input_panel.py) keeps the ones typed
            self.bilge_keels = getattr(hull, "bilge_keels", None)
            self.offsets_edited = offsets is not None or offsets_grid is not None
            if values is None and hull is not None:
                values = bridge.particulars_of(hull)
            values = values or {}
            self.m_part.set_values({k: values.get(k, math.nan) for k in PARTICULAR_FIELDS})
            self.m_mass.set_values({k: values.get(k, math.nan) for k in MASS_FIELDS})
            cond = dict(DEFAULT_CONDITIONS)
            cond.update(conditions or {})
            cond["rho"] = rho if rho is not None else (hull.rho if hull is not None else bridge.constants.RHO)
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
            self.say_run("new hull: the strip side needs a run (▶ Run strip, F5)")  # not the old run's status
        finally:
            self._loading = False
        self._refresh_geometry()
        self._on_edited("")
        self._fill_selectors()
        self._redraw_body_plan()
        # synchronously: the window is never empty, and the formula code (numba kernels included) is
        # loaded on this thread before any strip run can hold numba's compiler lock in the worker
        self.update_formulas()
        self._formula_timer.stop()  # the update _on_edited scheduled is this one: the curves are drawn once

    def _mark_dirty(self):
        if not self.dirty:
            self.dirty = True
            self._update_title()

    def _update_title(self):
        name = self.path.name if self.path else (self.hull_source.get("name") or "untitled")
        self.setWindowTitle(f"SeaSheet — {name}{' *' if self.dirty else ''}")

    def _state(self) -> dict:
        """The project document: engine.Project (hull with the mass properties typed, conditions,
        options) plus the tables as typed, so invalid cells are kept for the next session too."""
        record, _problems = self.inputs()
        if self.hull is None:
            raise files.ProjectError("no hull geometry to save (the hull module is not available)")
        hull = self.hull  # invalid cells: the hull as it is and default conditions; the typed text is kept in "gui"
        keels = getattr(self, "bilge_keels", None)
        if keels is not None and getattr(hull, "bilge_keels", None) != keels:
            try:
                hull = hull.with_bilge_keels(keels)
            except bridge.InputError:
                pass  # keels this hull cannot carry: the Roll damping tab says so, and they are not saved
        if record is not None:
            try:
                hull = record.hull_for(self.hull)
            except bridge.InputError:
                try:  # keels this hull cannot carry (a shorter hull rebuilt): the rest is saved, the keels not
                    hull = dataclasses.replace(record, bilge_keels=None).hull_for(self.hull)
                except bridge.InputError:
                    record = None
        project = bridge.Project()(hull=hull, conditions=record.conditions if record else bridge.Conditions()(),
                                   options=record.options if record else bridge.StripOptions()(),
                                   name=getattr(hull, "name", ""), seaway=self._seaway_entry())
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

    def _seaway_entry(self) -> dict:
        """The Seaway tab's project entry (criteria, sea state), {} without the tab."""
        tab = getattr(self, "seaway_tab", None)
        return tab.project_seaway() if tab is not None else {}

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
        # a project saved before roll damping was an option runs with the default, as in the CLI
        options, self.open_note = bridge.project_options(doc, project.options)
        self._set_hull(project.hull, src,
                       conditions={k: tuple(getattr(cond, k)) for k in CONDITION_FIELDS},
                       options={k: getattr(options, k) for k in bridge.record_fields(type(options))},
                       rho=project.hull.rho, offsets=gui.get("offsets"), offsets_grid=gui.get("offsets_grid"))
        t = gui.get("tables") or {}
        self._loading = True
        try:
            for m, key in ((self.m_part, "particulars"), (self.m_mass, "mass"), (self.m_cond, "conditions"),
                           (self.m_opt, "options")):
                texts = dict(t.get(key) or {})
                if key == "options" and self.open_note:  # the old tables' roll damping is the default's now
                    for k in ("roll_damping", "roll_amplitude_deg"):
                        texts.pop(k, None)
                m.set_texts(texts)
        finally:
            self._loading = False
        self._fill_selectors()
        view = gui.get("view") or {}
        for combo, k in ((self.speed, "froude"), (self.heading, "heading_deg")):
            if view.get(k) is not None:
                for i in range(combo.count()):
                    if abs(combo.itemData(i) - float(view[k])) < 1e-9:
                        combo.setCurrentIndex(i)
        if getattr(self, "seaway_tab", None) is not None:  # criteria and sea state (gui/seaway_tab.py)
            self.seaway_tab.load_project_seaway(project.seaway)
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
            note = getattr(self, "open_note", None)
            self.say(f"opened {Path(path).name}" + (f"; {note}" if note else ""))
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

    def export(self, kind: str, path) -> Path:
        """Export through engine.report; formula results are recomputed at the strip run's conditions."""
        record, _problems = self.inputs()
        cond = self.strip_conditions or (record.conditions if record is not None else None)
        if cond is None:
            raise bridge.InputError.single("conditions", None, "valid conditions (see the red cells)")
        formula = None
        if record is not None:
            record = self.formula_inputs(record)
            formula, _notes = bridge.solve_formulas(record.particulars, cond, rho=record.rho,
                                                    extrapolation=record.extrapolation)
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
        except (bridge.InputError, OSError) as exc:
            self.say(f"export: {exc}")
