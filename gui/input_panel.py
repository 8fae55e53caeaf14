"""The window's input side: record tables, offsets editor, body plan, and the one input record.

The cells become one ``engine.RunInputs`` (:meth:`InputPanel.inputs`): the engine validates it and names
each problem once; the panel shows those problems on the cells. Editing KG, OG, GM or GM_L moves the
other three (``engine.follow_mass``), so every view and both sides read one mass set.
"""

from __future__ import annotations

import math
import time

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QComboBox,
    QHBoxLayout,
    QLabel,
    QSplitter,
    QStackedWidget,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from . import bridge
from .models import RecordModel
from .offsets_models import GridOffsetsModel, OffsetsModel, grid_to_points, points_to_grid
from .widgets import BodyPlan, SheetView

PARTICULAR_FIELDS = ("L", "B", "d", "Cb", "Cw", "Cm", "xf")
MASS_FIELDS = ("KG", "OG", "LCG", "GM", "GML", "kxx", "kyy", "kzz")
CONDITION_FIELDS = ("froude", "headings_deg", "wavelength_ratios")


def _fields(record_type, names):
    info = bridge.record_fields(record_type)
    return [(n, info.get(n, ("", ""))[0], info.get(n, ("", ""))[1]) for n in names]


class InputPanel:
    """Mixin of the window: the input tables (particulars, mass, conditions, strip options), the offsets
    editor (points or grid) with its body plan, the one input record (engine.RunInputs) and its problems."""

    def _build_inputs(self) -> QSplitter:
        """The models and the left-hand splitter of tables, problems, offsets and body plan."""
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

        left = QSplitter(Qt.Vertical)
        self.input_tabs = QTabWidget()
        self.v_part, self.v_mass = SheetView(self.m_part), SheetView(self.m_mass)
        self.v_cond, self.v_opt = SheetView(self.m_cond), SheetView(self.m_opt)
        for name, v in (("Particulars", self.v_part), ("Mass", self.v_mass), ("Conditions", self.v_cond),
                        ("Strip options", self.v_opt)):
            # the names' column fits its longest name (a fixed 80 px cut "headings_deg" to "headings_…")
            v.setColumnWidth(0, max(80, v.sizeHintForColumn(0)))
            v.setColumnWidth(1, 55)
            v.setColumnWidth(2, 110)
            self.input_tabs.addTab(v, name)
        left.addWidget(self.input_tabs)
        self._fit_input_tabs()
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
            "the two layouts SeaSheet reads from CSV or Excel files: one row per point (station, x, y, z), or a grid of "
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
        left.setCollapsible(0, False)  # the tables keep every row in view; the offsets and body plan give way
        left.setSizes([self.input_tabs.minimumHeight(), 36, 300, 264])

        return left

    def _fit_input_tabs(self):
        """The input tabs tall enough for every row of their tallest table (the Mass tab's 8 rows:
        a fixed 200 px hid half of kzz's row), so no input row needs scrolling."""
        need = 0
        for v in (self.v_part, self.v_mass, self.v_cond, self.v_opt):
            rows = sum(v.rowHeight(r) if v.rowHeight(r) else v.verticalHeader().defaultSectionSize()
                       for r in range(v.model().rowCount()))
            need = max(need, rows + v.horizontalHeader().sizeHint().height() + 2 * v.frameWidth())
        bar = self.input_tabs.tabBar().sizeHint().height()
        self.input_tabs.setMinimumHeight(need + bar + 8)  # 8: the tab pane's frame and margins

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
        fields = None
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
                fields = bridge.hydrostatics_fields(self.hull)
            except Exception:  # noqa: BLE001
                hydro = None
            if hydro:  # the Hull tab shows G where the Mass tab puts it (the hull's own KG 9.27 stayed there)
                hydro.update({k: vals_m[k] for k in ("KG", "OG", "LCG", "GM", "GML")
                              if k in hydro and math.isfinite(vals_m.get(k, math.nan))})
        self.m_part.set_geometry(geo)
        self.m_mass.set_geometry(geo)
        self.hull_view.set_hull(panels, hydro, fields)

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
                                       rho=vc.get("rho", math.nan), n_sections=nsec, extrapolation=self.extrapolation,
                                       bilge_keels=getattr(self, "bilge_keels", "hull"))  # gui/roll_panel.py
        except bridge.InputError as exc:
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
        if name in bridge.VERTICAL + ("LCG", "*"):
            self._refresh_geometry()  # before the flags below: they compare with the geometry of this mass set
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
        if name in ("froude", "headings_deg", "*"):
            self._fill_selectors()
        if name in ("d", "*"):
            self._redraw_body_plan()
        self._schedule_formulas()

    def _fill_selectors(self):
        vc, _ = self.m_cond.values()
        for combo, key, fmt in ((self.speed, "froude", "{:g}"), (self.heading, "headings_deg", "{:g}°")):
            vals = vc.get(key)
            if not vals:
                continue
            cur = combo.currentData()
            if [combo.itemData(i) for i in range(combo.count())] == [float(v) for v in vals]:
                continue  # the same choices (a new hull keeps the conditions): no refill, no toolbar re-layout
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
        except (bridge.InputError, ValueError) as exc:
            self.say(f"offsets → hull: {exc}")
            return
        self.hull = hull
        self.hull_source = {"kind": "offsets", "name": getattr(hull, "name", "offsets")}
        self.strip_parts, self.strip = [], None
        self._refresh_geometry()
        self._on_edited("")
        self.say("hull rebuilt from the offsets table")

    def hull_from_particulars(self):
        """Replace the geometry by one synthesised from the particulars typed (the tables stay as typed)."""
        record, _problems = self.inputs()
        if record is None:
            self.say("synthesize: fix the red cells first")
            return None
        try:
            hull = bridge.hull_from_particulars(record.particulars, n_sections=record.n_sections, rho=record.rho)
        except bridge.InputError as exc:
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
        self.say("hull synthesised from the particulars: " +
                 "; ".join(getattr(hull, "notes", ())[:2]))
        return hull
