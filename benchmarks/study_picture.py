"""Draw docs/study_trends.png: a study's trends, formula against strip (pyqtgraph offscreen, no matplotlib).

    seasheet study docs/study_example.json --out study-example          # 15 variants: Cb × L/B, Fn 0.1, 0.2
    QT_QPA_PLATFORM=offscreen .venv/bin/python benchmarks/study_picture.py study-example/study.nc docs/study_trends.png

Four panels at Fn = 0.2, head seas: the heave RAO peak and the mean added resistance (H_s 3 m, T_p 10 s)
against Cb (one line per L/B) and against L/B (one line per Cb); formula dashed with triangles, strip
solid with circles; colour by the other parameter.
"""

from __future__ import annotations

import sys

import numpy as np


def main(nc_path: str, png_path: str, froude: float = 0.2) -> None:
    import pyqtgraph as pg
    from pyqtgraph.exporters import ImageExporter
    from PySide6.QtWidgets import QApplication

    from seasheet import engine

    app = QApplication.instance() or QApplication([])
    pg.setConfigOptions(antialias=True, background="w", foreground="k")
    ds = engine.read_netcdf(nc_path).sel(froude=froude, heading_deg=180.0)
    cb, lb = ds["Cb"].values, ds["L_over_B"].values
    quantities = (("heave_rao_peak", "heave RAO peak (m/m)", ds["heave_rao_peak"].values),
                  ("mean_added_resistance", "mean added resistance (kN)", ds["mean_added_resistance"].values[..., 0] / 1e3))
    win = pg.GraphicsLayoutWidget()
    win.resize(1400, 900)
    cmap = pg.colormap.get("viridis")
    for row, (_name, label, v) in enumerate(quantities):
        for col, (x, group, xlab, glab) in enumerate(((cb, lb, "Cb", "L/B"), (lb, cb, "L/B", "Cb"))):
            p = win.addPlot(row, col)
            p.showGrid(x=True, y=True, alpha=0.25)
            p.setLabel("bottom", xlab)
            for ax in ("bottom", "left"):
                p.getAxis(ax).enableAutoSIPrefix(False)
            p.setLabel("left", label)
            p.setTitle(f"{label} against {xlab} (Fn {froude:g}, head seas; colour: {glab})")
            legend = p.addLegend(offset=(8, 8), brush=pg.mkBrush(255, 255, 255, 210), pen=pg.mkPen(180, 180, 180))
            groups = np.unique(group)
            for k, g in enumerate(groups):
                colour = cmap.map(k / max(len(groups) - 1, 1), mode="qcolor")
                m = group == g
                order = np.argsort(x[m])
                for side, style, symbol, tag in ((0, pg.QtCore.Qt.DashLine, "t", "formula"),
                                                 (1, pg.QtCore.Qt.SolidLine, "o", "strip")):
                    y = v[m, side][order]
                    p.plot(x[m][order], y, pen=pg.mkPen(colour, width=2, style=style), symbol=symbol, symbolSize=8,
                           symbolBrush=colour, symbolPen=colour, name=f"{tag} {glab} {g:g}" if k in (0, len(groups) - 1) else None)
            legend.setColumnCount(2)
    win.show()
    for _ in range(3):
        app.processEvents()
    ex = ImageExporter(win.scene())
    ex.parameters()["width"] = 1400
    ex.export(png_path)
    win.close()
    print(f"wrote {png_path}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
