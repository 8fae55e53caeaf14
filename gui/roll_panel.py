"""The Roll damping tab (issue 15; docs/roll.md): bilge keels, and what the viscous roll damping does.

Top: the hull's bilge keels (length of one keel, breadth, middle from midship), applied to the window's
hull (``Hull.with_bilge_keels``), so runs and saved projects carry them. Below, for the speed and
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


class RollPanel(QWidget):
    """The tab; ``window`` is the main window (its ``hull``, ``strip``, ``selected()``)."""

    def __init__(self, window):
        super().__init__()
        self._win = window
        window.run_controller().stopped.connect(self.refresh)  # a finished, failed or cancelled run
        lay = QVBoxLayout(self)
        row = QHBoxLayout()
        row.addWidget(QLabel("Bilge keels (pair):"))
        self.edits = {}
        for key, label, tip in (("length", "length m", "length of one keel along the hull, m"),
                                ("breadth", "breadth m", "breadth (height) of a keel, m"),
                                ("x_center", "middle x m", "middle of the keels from midship, + forward, m")):
            row.addWidget(QLabel(label))
            e = QLineEdit()
            e.setToolTip(tip)
            e.setMaximumWidth(80)
            self.edits[key] = e
            row.addWidget(e)
        self.apply_button = QPushButton("Apply to hull")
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
        self.info = QLabel("run the strip theory with roll_damping 'ikeda' or 'simplified' (Strip options)")
        self.info.setWordWrap(True)
        lay.addWidget(self.info)
        self.plots = pg.GraphicsLayoutWidget()
        lay.addWidget(self.plots, 1)
        self.p_rao = self.plots.addPlot(row=0, col=0, title="Roll RAO")
        self.p_rao.setLabel("bottom", "λ/L")
        self.p_rao.setLabel("left", "|roll| deg/m")
        self.p_rao.addLegend(offset=(-10, 10))
        self.c_with = self.p_rao.plot([], [], pen=pg.mkPen(COLORS[0], width=2), name="with viscous damping")
        self.c_without = self.p_rao.plot([], [], pen=pg.mkPen(COLORS[1], width=2, style=Qt.DashLine), name="wave damping only")
        self.p_comp = self.plots.addPlot(row=0, col=1, title="Damping by component (B̂)")
        self.p_comp.setLabel("bottom", "ω_e rad/s")
        self.p_comp.setLabel("left", "B̂44")
        self.p_comp.addLegend(offset=(10, 10))
        self.c_comp = {k: self.p_comp.plot([], [], pen=pg.mkPen(COLORS[n % len(COLORS)], width=2), name=k)
                       for n, k in enumerate(COMPONENT_ORDER)}
        self.c_total = self.p_comp.plot([], [], pen=pg.mkPen("k", width=2), name="total (Ikeda)")
        self.c_simpl = self.p_comp.plot([], [], pen=pg.mkPen("k", width=1, style=Qt.DashLine), name="simplified method")
        self.p_decay = self.plots.addPlot(row=1, col=0, colspan=2, title="Simulated roll decay (same damping model)")
        self.p_decay.setLabel("bottom", "t s")
        self.p_decay.setLabel("left", "roll deg")
        self.c_decay = self.p_decay.plot([], [], pen=pg.mkPen(COLORS[0], width=2))
        self.show_keels()

    # --- keels ------------------------------------------------------------------------------
    def show_keels(self):
        """Fill the fields from the window's hull."""
        k = getattr(self._win.hull, "bilge_keels", None) if self._win.hull is not None else None
        for key, e in self.edits.items():
            e.setText("" if k is None else f"{getattr(k, key):g}")
        self.keel_label.setText("no bilge keels" if k is None else
                                f"bilge keels {k.length:g} m × {k.breadth:g} m at x = {k.x_center:g} m")

    def apply_keels(self) -> bool:
        """Put the keels typed on the window's hull; False (the reason shown) when they are refused."""
        if self._win.hull is None:
            self.keel_label.setText("no hull to put keels on")
            return False
        try:
            vals = {k: float(e.text() or ("0" if k == "x_center" else "nan")) for k, e in self.edits.items()}
            self._win.hull = self._win.hull.with_bilge_keels(bridge.bilge_keels(**vals))
        except ValueError as exc:  # bridge.InputError is a ValueError: it names the field
            self.keel_label.setText(f"✗ {exc}")
            return False
        self.show_keels()
        self.keel_label.setText(self.keel_label.text() + " (applied: run again to see them)")
        return True

    def remove_keels(self):
        if self._win.hull is not None:
            self._win.hull = self._win.hull.with_bilge_keels(None)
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
            self.info.setText("no viscous roll damping in the shown run: set Strip options roll_damping to "
                              "'ikeda' or 'simplified' and run the strip theory")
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
        how = (f"iterated in regular waves of {view['wave_amplitude_m']:g} m: roll amplitude "
               f"{np.nanmin(amp):.3g}-{np.nanmax(amp):.3g}°" + ("" if view["converged"] else " (some did not converge)")
               if view["mode"] == "regular waves" else f"linearised at {float(np.nanmax(amp)):g}°")
        self.p_rao.setTitle(f"Roll RAO ({view['method']}, {how})")
        d = view["decay"]
        if d is None:
            self.c_decay.setData([], [])
            self.p_decay.setTitle("no roll decay: the roll natural frequency is outside the run's frequencies")
        else:
            self.c_decay.setData(d.t, np.degrees(d.roll))
            self.p_decay.setTitle(f"Simulated roll decay: ω_n {d.omega_n:.3g} rad/s, ζ(φ0) {d.zeta_initial:.3f}, "
                                  f"B1 {d.B1:.3g} N·m·s, B2 {d.B2:.3g} N·m·s²")
        self.info.setText(f"viscous roll damping: {view['method']}, {how}; the wave part is the strip's own B44")
