"""The Validation tab (issue 17, docs/3d.md "Validation gallery"): tank measurements as points beside the
formula, strip and 3D curves, for the example hulls with published tank data (Wigley I and II, Journée 1992).

The gallery (``engine.validation.gallery``: formula and strip at each measured Fn) is computed in a
:class:`gui.worker.RunController` of the tab's own when the tab is shown with such a hull open; the 3D
curve is the window's 3D result of that hull (▶ Run 3D panel) at head seas, Fn 0: a zero-speed
reference, not compared with the points, which were measured at speed. Nothing is fitted to the points.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtWidgets import QGridLayout, QLabel, QVBoxLayout, QWidget

from . import bridge
from .plots import COLORS, STYLES
from .worker import RunController

FN_STYLES = ("solid", "dash", "dot")  # per Froude number, as docs/gallery_wigley_I.png
FN_SYMBOLS = ("o", "t", "s")
METHOD_COLORS = {"strip": COLORS[0], "formula": COLORS[4], "3d": COLORS[5], "tank": "#000000"}
QUANTITIES = (("heave", "heave |z_a|/ζ_a", 1), ("pitch", "pitch θ_a/(2πζ_a/L)", 2))


class ValidationTab(QWidget):
    """Heave and pitch in head seas over λ/L: points the tank, lines formula, strip and 3D."""

    wavelength_ratios = None  # the gallery's λ/L (None: the engine's 0.4-2.4 in 41 steps); tests set fewer

    def __init__(self, window, parent=None):
        super().__init__(parent)
        self.window = window
        self.gallery = None
        self.items: dict[tuple[str, str], pg.PlotDataItem] = {}
        self._run = RunController(self)
        self._run.finished.connect(self._on_finished)
        self._run.failed.connect(lambda m: self.info.setText(f"gallery failed: {m}"))
        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        self.info = QLabel("")
        self.info.setWordWrap(True)
        lay.addWidget(self.info)
        grid = QGridLayout()
        lay.addLayout(grid, 1)
        self.plots: dict[str, pg.PlotItem] = {}
        for n, (key, title, _col) in enumerate(QUANTITIES):
            w = pg.PlotWidget()
            p = w.getPlotItem()
            p.showGrid(x=True, y=True, alpha=0.25)
            p.setTitle(title, size="9pt")
            p.setLabel("bottom", "λ/L")
            # top left, two columns: the curves peak near λ/L 1-1.6 and the tank's long-wave points lie right
            p.addLegend(offset=(5, 5), labelTextSize="8pt", verSpacing=-6, colCount=2,
                        brush=pg.mkBrush(255, 255, 255, 160), pen=pg.mkPen("#ccc"))
            self.plots[key] = p
            grid.addWidget(w, 0, n)
        self.deviations = QLabel("")
        self.deviations.setWordWrap(True)
        lay.addWidget(self.deviations)

    def hull_name(self) -> str | None:
        """The open example's name when it has tank data, else None."""
        src = getattr(self.window, "hull_source", {}) or {}
        name = src.get("name") if src.get("kind") == "example" else None
        return name if name in bridge.validation_hulls() else None

    def showEvent(self, event):
        super().showEvent(event)
        self.refresh()

    def refresh(self):
        """Compute the gallery of the open hull (in the worker) if not done yet, else draw it."""
        name = self.hull_name()
        if name is None:
            self.info.setText("Tank data: open Hull → Example: wigley-I or wigley-II (Journée 1992, head seas) "
                              "to see the measurements beside formula, strip and 3D.")
            self._clear()
            return
        if self.gallery is not None and self.gallery.hull == name:
            self.draw()
            return
        if self._run.running():
            return  # the finished gallery refreshes again if the hull changed meanwhile
        wl = self.wavelength_ratios
        self.info.setText(f"computing the gallery of {name} (formula and strip at the tank's Froude numbers)…")

        def job():
            yield bridge.Progress(0, 1, "gallery")
            return bridge.validation_gallery(name, wavelength_ratios=wl, with_3d=False)

        self._run.start([job])

    def _on_finished(self, results):
        self.gallery = results[-1]
        self.window.gallery = self.gallery  # for the Excel report's Validation sheet
        if self.hull_name() != self.gallery.hull:
            self.refresh()
            return
        self.draw()

    def shutdown(self, timeout_ms: int = 60000) -> bool:
        return self._run.shutdown(timeout_ms)

    def _clear(self):
        for p in self.plots.values():
            p.clear()
            if p.legend is not None:
                p.legend.clear()
        self.items.clear()
        self.deviations.setText("")

    def panel3d_curve(self):
        """(λ/L, heave, pitch) of the window's 3D result of this hull in head seas, or None."""
        w = self.window
        r = getattr(w, "panel3d", None)
        if (r is None or getattr(w, "panel3d_hull_name", None) != self.gallery.hull
                or getattr(w, "panel3d_base", None) is not getattr(w, "hull", None)):
            return None
        j = np.flatnonzero(np.isclose(np.asarray(r.headings_deg, float), 180.0))
        if not len(j):
            return None
        x = r.rao()[0, int(j[0])]
        return (np.asarray(r.wavelength_ratios, float), np.abs(x[:, 2]),
                bridge.pitch_per_2pi_zeta_over_L(x[:, 4], float(r.L)))

    def draw(self):
        """Points and curves of the gallery (rebuilt: a gallery changes rarely)."""
        self._clear()
        g = self.gallery
        for k, fn in enumerate(g.froude):
            st, sym = FN_STYLES[k % len(FN_STYLES)], FN_SYMBOLS[k % len(FN_SYMBOLS)]
            for method in ("formula", "strip"):
                c = g.curves.get((method, fn))
                if c is None:
                    continue
                pen = pg.mkPen(METHOD_COLORS[method], width=2 if method == "strip" else 1.6, style=STYLES[st])
                for key, _t, col in QUANTITIES:
                    label = f"{method} Fn {fn:g}"
                    self.items[(key, label)] = self.plots[key].plot(c[0], c[col], pen=pen, name=label)
            wl, *vals = g.measured[fn]
            for key, _t, col in QUANTITIES:
                label = f"tank Fn {fn:g}"
                self.items[(key, label)] = self.plots[key].plot(
                    wl, vals[col - 1], pen=None, symbol=sym, symbolSize=7, symbolPen=pg.mkPen("#000"),
                    symbolBrush=pg.mkBrush(0, 0, 0, 60 + 60 * k), name=label)
        c3 = self.panel3d_curve()
        if c3 is not None:
            pen = pg.mkPen(METHOD_COLORS["3d"], width=2, style=STYLES["dashdotdot"])
            for key, _t, col in QUANTITIES:
                self.items[(key, "3D Fn 0")] = self.plots[key].plot(c3[0], c3[col], pen=pen, name="3D Fn 0")
        self.info.setText(f"{g.hull}: Journée (1992), TU Delft report 0909, head seas: points the tank; orange the "
                          "formulas, blue the strip (solid, dashed, dotted: Fn " + ", ".join(f"{f:g}" for f in g.froude)
                          + "); brown the 3D at Fn 0 (zero-speed reference, not comparable with the points"
                          + ("" if c3 is not None else "; ▶ Run 3D panel to draw it") + ").")
        lines = []
        for method in ("formula", "strip"):
            for fn, (_wl, dh, dp) in g.deviations(method).items():
                lines.append(f"{method} Fn {fn:g}: heave {np.nanmedian(np.abs(dh)):.0f} %, "
                             f"pitch {np.nanmedian(np.abs(dp)):.0f} %")
        self.deviations.setText("Median |computed − measured|/measured at the measured λ/L: " + "; ".join(lines))
