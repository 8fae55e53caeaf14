"""Roll RAOs with and without viscous roll damping, for docs/roll.md (issue 15).

    QT_QPA_PLATFORM=offscreen python3 scripts/roll_pictures.py

Writes docs/roll_s175.png (the S-175 with bilge keels L/4 × 0.4 m, Fn 0-0.3 × β 30-150°) and
docs/roll_wigley.png (the modified Wigley of seed 001 Fig. 5, Fn 0 and 0.2 × β 90° and 135°), each
panel showing |roll|/(k0 ζ_a) against λ/L: wave damping only (dashed) and with Ikeda's viscous damping
at a fixed 10° (solid), and, for the S-175, iterated in regular waves of 1 m amplitude (dotted). It
prints the peaks as a table.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np


def run(hull, cond, **kw):
    from seasheet import engine

    return engine.solve_strip(hull, cond, engine.StripOptions(**kw))


def picture(path, title, res, labels, fn, betas):
    import pyqtgraph as pg
    import pyqtgraph.exporters

    pg.setConfigOptions(antialias=True, background="w", foreground="k")
    win = pg.GraphicsLayoutWidget()
    win.setFixedSize(max(330 * len(betas), 1000), 250 * len(fn) + 60)
    key = "; ".join(f"<span style='color:{c}'>{s} {lab}</span>" for lab, c, s in
                    zip(labels, ("#d62728", "#1f5fbf", "#2ca02c"), ("dashed", "solid", "dotted")))
    win.addLabel(f"<b>{title}</b> (log scale):<br>{key}", row=0, col=0, colspan=len(betas))
    base = res[0]
    k0 = 2 * np.pi / (base.wavelength_ratios * base.L)
    styles = [pg.mkPen("#d62728", width=2, style=pg.QtCore.Qt.DashLine), pg.mkPen("#1f5fbf", width=2),
              pg.mkPen("#2ca02c", width=2, style=pg.QtCore.Qt.DotLine)]
    for i, f in enumerate(fn):
        for j, b in enumerate(betas):
            p = win.addPlot(row=i + 1, col=j, title=f"Fn {f:g}, β {b:g}°")
            p.setLogMode(y=True)
            for r, lab, pen in zip(res, labels, styles):
                y = np.abs(r.rao()[i, j, :, 3]) / k0
                p.plot(r.wavelength_ratios, y, pen=pen, name=lab)
            p.setLabel("bottom", "λ/L")
            p.setLabel("left", "|φ|/(k0 ζa)")
    win.show()
    for _ in range(3):
        pg.QtWidgets.QApplication.processEvents()
    ex = pg.exporters.ImageExporter(win.scene())
    ex.parameters()["width"] = int(win.width())
    ex.export(str(path))


def table(name, res, labels, fn, betas):
    print(f"\n{name}: roll peak |φ|/(k0 ζa) (and deg/m) over λ/L")
    base = res[0]
    k0 = 2 * np.pi / (base.wavelength_ratios * base.L)
    print("| Fn | β | " + " | ".join(labels) + " |")
    print("|---|---|" + "---|" * len(labels))
    for i, f in enumerate(fn):
        for j, b in enumerate(betas):
            cells = []
            for r in res:
                a = np.abs(r.rao()[i, j, :, 3])
                cells.append(f"{np.nanmax(a / k0):.3g} ({np.degrees(np.nanmax(a)):.3g})")
            print(f"| {f:g} | {b:g} | " + " | ".join(cells) + " |")


def main():
    from PySide6.QtWidgets import QApplication

    from seasheet import engine

    app = QApplication.instance() or QApplication(sys.argv)  # noqa: F841 - pyqtgraph needs it
    warnings.simplefilter("ignore", engine.RangeWarning)
    docs = Path(__file__).resolve().parents[1] / "docs"
    s175 = engine.example_hull("s175")
    s175k = s175.with_bilge_keels(engine.BilgeKeels(s175.particulars.L / 4, 0.4))
    fn, betas = [0.0, 0.1, 0.2, 0.3], [30.0, 60.0, 90.0, 120.0, 150.0]
    cond = engine.Conditions(fn, betas, np.linspace(0.4, 4.0, 40))
    res = [run(s175k, cond), run(s175k, cond, roll_damping="ikeda"),
           run(s175k, cond, roll_damping="ikeda", wave_amplitude_m=1.0)]
    labels = ["wave damping only", "Ikeda, φa 10°", "Ikeda, ζa 1 m"]
    picture(docs / "roll_s175.png", "S-175 with bilge keels (L/4 × 0.4 m): roll RAO", res, labels, fn, betas)
    table("S-175 (bilge keels L/4 × 0.4 m)", res, labels, fn, betas)
    table("S-175 naked", [run(s175, cond), run(s175, cond, roll_damping="ikeda")], labels[:2], fn, betas)
    mw = engine.example_hull("modified-wigley")
    fn, betas = [0.0, 0.2], [90.0, 135.0]
    cond = engine.Conditions(fn, betas, np.linspace(0.5, 3.0, 60))
    res = [run(mw, cond), run(mw, cond, roll_damping="ikeda"), run(mw, cond, roll_damping="ikeda", wave_amplitude_m=0.01)]
    labels = ["wave damping only", "Ikeda, φa 10°", "Ikeda, ζa 0.01 m"]
    picture(docs / "roll_wigley.png", "Modified Wigley (seed 001 Fig. 5, no keels): roll RAO", res, labels, fn, betas)
    table("modified Wigley", res, labels, fn, betas)


if __name__ == "__main__":
    main()
