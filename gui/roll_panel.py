"""The Roll damping tab (issue 15; docs/roll.md): bilge keels, and what the viscous roll damping does.

Top: the bilge keels (length of one keel, breadth, middle from midship). They are the user's input
(``window.bilge_keels``, engine.RunInputs.bilge_keels), not the hull's: every hull the window runs or
saves gets them (``RunInputs.hull_for``), a hull rebuilt from edited offsets or particulars included. Below, for the speed and
heading chosen in the view toolbar: the roll RAO with and without the viscous damping (labelled with
the amplitude it was linearised at), the damping by component against the encounter frequency as B̂
(the simplified method's B̂ beside Ikeda's total), and a simulated roll-decay curve from the same model.
Plots are built once and updated with setData; drawn when the tab is shown and when a run stops.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QHBoxLayout, QLabel, QLineEdit, QPushButton, QVBoxLayout, QWidget

from . import bridge
from .plots import COLORS

COMPONENT_ORDER = ("friction", "eddy", "lift", "wave", "bilge_keel_normal", "bilge_keel_hull")
FIELD_NAMES = {"length": "keel length", "breadth": "keel breadth", "x_center": "keels' middle x"}
FIELD_HELP = {"length": "length of one keel along the hull, m, > 0",
              "breadth": "breadth (height) of a keel normal to the hull, m, > 0 and below B/2 and d",
              "x_center": "middle of the keels from midship, m, + forward; empty: 0, at midship"}
BAD_STYLE = "background: #ffd6d6;"
SHORT_LABELS = {"friction": "friction", "eddy": "eddy", "lift": "hull lift", "wave": "wave (strip theory)",
                "bilge_keel_normal": "bilge keels: normal force", "bilge_keel_hull": "bilge keels: hull pressure"}
METHOD_NAMES = {"ikeda": "Ikeda's method", "simplified": "the simplified Ikeda method"}


def keel_text(k) -> str:
    """The keels in words."""
    if k is None:
        return "no bilge keels"
    return f"a pair of bilge keels, each {k.length:g} m long and {k.breadth:g} m broad, middle at x = {k.x_center:g} m"


class RollPanel(QWidget):
    """The tab; ``window`` is the main window (its ``hull``, ``strip``, ``selected()``)."""

    def __init__(self, window):
        super().__init__()
        self._win = window
        window.run_controller().stopped.connect(self.refresh)  # a finished, failed or cancelled run
        lay = QVBoxLayout(self)
        row = QHBoxLayout()
        title = QLabel("<b>Bilge keels</b> (a pair, port and starboard):")
        title.setToolTip("Bilge keels damp roll; only Ikeda's method (roll_damping 'ikeda') counts them")
        row.addWidget(title)
        self.edits = {}
        for key, label in (("length", "length"), ("breadth", "breadth"), ("x_center", "middle at x")):
            row.addWidget(QLabel(label))
            e = QLineEdit()
            e.setToolTip(FIELD_HELP[key])
            e.setPlaceholderText("0 (midship)" if key == "x_center" else "none")
            e.setMaximumWidth(90)
            e.returnPressed.connect(self.apply_keels)
            self.edits[key] = e
            row.addWidget(e)
            row.addWidget(QLabel("m"))
        self.apply_button = QPushButton("Apply")
        self.apply_button.setToolTip("use these keels in the next strip run and in the saved project")
        self.apply_button.clicked.connect(self.apply_keels)
        self.remove_button = QPushButton("No keels")
        self.remove_button.clicked.connect(self.remove_keels)
        row.addWidget(self.apply_button)
        row.addWidget(self.remove_button)
        row.addStretch(1)
        lay.addLayout(row)
        self.keel_label = QLabel("")
        self.keel_label.setWordWrap(True)
        lay.addWidget(self.keel_label)
        self.info = QLabel("")
        self.info.setWordWrap(True)
        lay.addWidget(self.info)
        self.plots = pg.GraphicsLayoutWidget()
        lay.addWidget(self.plots, 1)
        self.p_rao = self.plots.addPlot(row=0, col=0, title="Roll RAO")
        self.p_rao.setLabel("bottom", "wavelength / ship length λ/L")
        self.p_rao.setLabel("left", "roll / ζa", units="deg/m")  # ζa the wave amplitude (the info line says so)
        self.p_rao.addLegend(offset=(10, 10))  # top left: the curves are low there, the peak is in the middle
        self.c_with = self.p_rao.plot([], [], pen=pg.mkPen(COLORS[0], width=2), name="with viscous damping")
        self.c_without = self.p_rao.plot([], [], pen=pg.mkPen(COLORS[1], width=2, style=Qt.DashLine), name="wave damping only")
        self.p_comp = self.plots.addPlot(row=0, col=1, title="Roll damping by component")
        self.p_comp.setLabel("bottom", "encounter frequency ω_e", units="rad/s")
        self.p_comp.setLabel("left", "B44·√(B/2g)/(ρ∇B²)")  # B̂44, ROLL.md (1): one scale for every ship
        self.c_comp = {k: self.p_comp.plot([], [], pen=pg.mkPen(COLORS[n % len(COLORS)], width=2))
                       for n, k in enumerate(COMPONENT_ORDER)}
        self.c_total = self.p_comp.plot([], [], pen=pg.mkPen("k", width=2))
        self.c_simpl = self.p_comp.plot([], [], pen=pg.mkPen("k", width=1, style=Qt.DashLine))
        # the legend beside the plot, not over its curves (eight entries hid half of them at 1280 × 720)
        self.comp_legend = pg.LegendItem(colCount=1, labelTextSize="8pt")
        self.plots.addItem(self.comp_legend, row=0, col=2)
        for k, c in self.c_comp.items():
            self.comp_legend.addItem(c, SHORT_LABELS[k])
        self.comp_legend.addItem(self.c_total, "total (Ikeda)")
        self.comp_legend.addItem(self.c_simpl, "simplified method")
        self.p_decay = self.plots.addPlot(row=1, col=0, colspan=3, title="Simulated roll decay (same damping model)")
        self.p_decay.setLabel("bottom", "time", units="s")
        self.p_decay.setLabel("left", "roll", units="deg")
        self.c_decay = self.p_decay.plot([], [], pen=pg.mkPen(COLORS[0], width=2))
        self.plots.ci.layout.setRowStretchFactor(0, 3)  # the RAO and the components taller than the decay:
        self.plots.ci.layout.setRowStretchFactor(1, 2)  # their axis labels stay whole at 1280 × 720
        for p in (self.p_rao, self.p_comp, self.p_decay):
            for ax in ("left", "bottom"):
                p.getAxis(ax).enableAutoSIPrefix(False)  # deg and rad/s as they are, never "k deg" or "m rad/s"
        self.show_keels()

    # --- keels ------------------------------------------------------------------------------
    def show_keels(self):
        """Fill the fields from the window's keels (the user's input: ``window.bilge_keels``)."""
        k = getattr(self._win, "bilge_keels", None)
        for key, e in self.edits.items():
            e.setText("" if k is None else f"{getattr(k, key):g}")
            e.setStyleSheet("")
        self.keel_label.setStyleSheet("")
        self.keel_label.setText(keel_text(k))
        if k is not None and self._win.hull is not None:
            try:
                self._win.hull.with_bilge_keels(k)
            except bridge.InputError as exc:  # a hull rebuilt shorter or narrower since they were typed
                self.keel_label.setStyleSheet("color: #8a5a00;")
                self.keel_label.setText(f"⚠ {keel_text(k)}: they do not fit the hull as it is now "
                                        f"({exc.problems[0].allowed}); runs refuse them and saves leave them out "
                                        "until they are changed")

    def _refuse(self, key: str | None, text: str) -> bool:
        for k, e in self.edits.items():
            e.setStyleSheet(BAD_STYLE if k == key else "")
        self.keel_label.setStyleSheet("color: #b00000;")
        self.keel_label.setText(f"✗ {text}")
        return False

    def apply_keels(self) -> bool:
        """The keels typed become the window's (they go on every hull it runs, saves or rebuilds); False,
        with the reason shown beside the field, when they are refused."""
        vals = {}
        for key, e in self.edits.items():
            text = e.text().strip().replace(",", ".")
            if not text and key == "x_center":
                text = "0"
            try:
                vals[key] = float(text)
            except ValueError:
                return self._refuse(key, f"{FIELD_NAMES[key]}: "
                                    + (f"'{e.text()}' is not a number" if text else "a value is needed")
                                    + f" ({FIELD_HELP[key]})")
        try:
            k = bridge.bilge_keels(**vals)
            if self._win.hull is not None:
                self._win.hull.with_bilge_keels(k)  # keels the hull can carry (within its ends, below B/2, d)
        except bridge.InputError as exc:
            pr = exc.problems[0]
            key = str(pr.field).removeprefix("bilge_keels.")
            return self._refuse(key if key in self.edits else None,
                                f"{FIELD_NAMES.get(key, key)} {pr.value:g} m: allowed {pr.allowed}"
                                if isinstance(pr.value, float) else str(exc))
        changed = getattr(self._win, "bilge_keels", None) != k
        self._win.bilge_keels = k
        self.show_keels()
        if changed:
            self._win._mark_dirty()
            self.keel_label.setText(self.keel_label.text() + " — run the strip theory again (F5) to see them")
        if self._win.m_opt.text("roll_damping").strip().lower() != "ikeda":
            self.keel_label.setText(self.keel_label.text() + " (only roll_damping 'ikeda' counts bilge keels)")
        return True

    def remove_keels(self):
        if getattr(self._win, "bilge_keels", None) is not None:
            self._win.bilge_keels = None
            self._win._mark_dirty()
        self.show_keels()

    # --- drawing -----------------------------------------------------------------------------
    def showEvent(self, event):
        self.show_keels()
        self.refresh()
        super().showEvent(event)

    def refresh(self, *_):
        """Draw the last strip result at the view's speed and heading."""
        if self._win.plot_tabs.currentWidget() is not self:
            return  # drawn when shown (showEvent)
        r = self._win.strip
        idx = self._win._strip_index() if getattr(r, "roll_damping", None) is not None else None
        view = bridge.roll_view(r, *idx) if idx is not None else None
        if view is None:
            for c in [self.c_with, self.c_without, self.c_total, self.c_simpl, self.c_decay, *self.c_comp.values()]:
                c.setData([], [])
            self.p_rao.setTitle("Roll RAO")
            self.p_decay.setTitle("Simulated roll decay (same damping model)")
            self.info.setText("The shown run has no viscous roll damping: set roll_damping to 'ikeda' or "
                              "'simplified' on the Strip options tab and run the strip theory (F5)."
                              if r is not None else "Run the strip theory (▶ Run strip, F5) to see the roll damping.")
            return
        wl, we = view["wavelength_ratios"], view["omega_e"]
        self.c_with.setData(wl, np.degrees(view["with"]))
        self.c_without.setData(wl, np.degrees(view["without"]))
        order = np.argsort(we)
        for k, c in self.c_comp.items():
            c.setData(we[order], np.asarray(view["b_hat"][k])[order])
        self.c_total.setData(we[order], np.asarray(view["b_hat"]["total"])[order])
        self.c_simpl.setData(we[order], np.asarray(view["simplified"])[order])
        amp = view["amplitude_deg"]
        method = METHOD_NAMES.get(view["method"], str(view["method"]))
        how = (f"iterated in regular waves of {view['wave_amplitude_m']:g} m amplitude: roll amplitude "
               f"{np.nanmin(amp):.3g}-{np.nanmax(amp):.3g}°" + ("" if view["converged"] else " (some did not converge)")
               if view["mode"] == "regular waves" else f"linearised at a roll amplitude of {float(np.nanmax(amp)):g}°")
        short = {"ikeda": "Ikeda", "simplified": "simplified Ikeda"}.get(view["method"], str(view["method"]))
        self.p_rao.setTitle(f"Roll RAO ({short}, {how.replace('a roll amplitude of ', '')})")
        d = view["decay"]
        if d is None:
            self.c_decay.setData([], [])
            self.p_decay.setTitle("no roll decay: the roll natural frequency is outside the run's frequencies")
        else:
            self.c_decay.setData(d.t, np.degrees(d.roll))
            self.p_decay.setTitle(f"Simulated roll decay from {float(np.degrees(d.roll[0])):g}°: natural frequency "
                                  f"{d.omega_n:.3g} rad/s, damping {d.zeta_initial:.3f} of critical at the start")
        keels = getattr(self._win, "bilge_keels", None)
        self.info.setText(f"Viscous roll damping by {method} (friction, eddies, lift"
                          + (", bilge keels" if keels is not None and view["method"] == "ikeda" else "")
                          + f") added to the strip theory's wave damping, {how}. The roll RAO is the roll "
                          "amplitude per metre of wave amplitude ζa.")
