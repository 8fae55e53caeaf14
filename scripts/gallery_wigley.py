"""The validation gallery's plots and deviation table (docs/3d.md, "Validation gallery").

    QT_QPA_PLATFORM=offscreen nice -n 10 .venv/bin/python scripts/gallery_wigley.py

For Wigley I and II (Journée 1992, head seas): heave |z|/ζ and pitch θ/(2πζ/L) against λ/L, the tank's
points per Froude number beside the formula and strip curves at that Fn and the 3D curve at Fn = 0 (the 3D
column is zero-speed: a reference, not a prediction at the tank's speed). Writes docs/gallery_wigley_I.png
and docs/gallery_wigley_II.png and prints the median |deviation| from the measurements.
"""

from pathlib import Path

import numpy as np

from seasheet.engine.validation import gallery

DOCS = Path(__file__).resolve().parents[1] / "docs"
FN_STYLE = {0.2: ("o", 9), 0.3: ("t", 9), 0.4: ("s", 8)}
LINE = {0.2: 1, 0.3: 2, 0.4: 3}  # Qt pen styles: solid, dash, dot


def plot(g, path):
    import pyqtgraph as pg
    from pyqtgraph.exporters import ImageExporter
    from PySide6 import QtCore, QtWidgets

    _app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([])
    pg.setConfigOptions(background="w", foreground="k", antialias=True)
    win = pg.GraphicsLayoutWidget()
    win.resize(1300, 560)
    colours = {"formula": "#C55A11", "strip": "#2F5597", "3d": "#2E7D32"}
    for col, (title, idx) in enumerate((("heave |z|/ζ", 1), ("pitch θ/(2πζ/L)", 2))):
        p = win.addPlot(row=0, col=col, title=f"{g.hull}, head seas: {title}")
        p.setLabel("bottom", "λ/L")
        p.showGrid(x=True, y=True, alpha=0.3)
        leg = p.addLegend(offset=(-10, 10))
        for (method, fn), c in sorted(g.curves.items(), key=lambda kv: (kv[0][0], kv[0][1])):
            style = QtCore.Qt.PenStyle.DashDotLine if method == "3d" else QtCore.Qt.PenStyle(LINE.get(fn, 1))
            pen = pg.mkPen(colours[method], width=2.5 if method == "3d" else 2, style=style)
            label = "3D, Fn 0 (zero-speed reference)" if method == "3d" else f"{method}, Fn {fn:g}"
            p.plot(c[0], c[idx], pen=pen, name=label)
        for fn, m in g.measured.items():
            sym, size = FN_STYLE.get(fn, ("d", 9))
            p.plot(m[0], m[idx], pen=None, symbol=sym, symbolSize=size, symbolBrush="k", symbolPen="k",
                   name=f"tank (Journée 1992), Fn {fn:g}")
        leg.setBrush(pg.mkBrush(255, 255, 255, 220))
    win.show()
    QtWidgets.QApplication.processEvents()
    ImageExporter(win.scene()).export(str(path))


def main():
    rows = []
    for name in ("wigley-I", "wigley-II"):
        g = gallery(name)
        path = DOCS / f"gallery_{name.replace('-', '_')}.png"
        plot(g, path)
        print(f"wrote {path.name}")
        for method in ("formula", "strip"):
            for fn, (wl, dh, dp) in g.deviations(method).items():
                rows.append((name, method, fn, wl.size, np.nanmedian(np.abs(dh)), np.nanmedian(np.abs(dp))))
    print("\n| hull | method | Fn | points | median abs. heave deviation | median abs. pitch deviation |")
    print("|---|---|---|---|---|---|")
    for name, method, fn, n, h, p in rows:
        print(f"| {name} | {method} | {fn:g} | {n} | {h:.0f} % | {p:.0f} % |")


if __name__ == "__main__":
    main()
