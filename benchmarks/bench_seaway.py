"""Seaway timings (issue 16 "Speed") and the S-175 figures of docs/seaway.md.

    QT_QPA_PLATFORM=offscreen python3 benchmarks/bench_seaway.py [--repeat 7] [--picture docs/seaway_polar_s175.png]

1. One S-175 strip run (resources/s175.json hull; Fn 0.15, 0.20, 0.25 × β 0-180° by 15° × 40 λ/L from 0.2
   to 5, geometric; linear roll damping ``--roll-damping`` 0.05 of critical) with its steady forces (EXACT,
   free): timed once, not part of the targets.
2. Statistics after that run, target < 0.5 s: ``engine.operability`` over the 17 × 18 IACS Rec. 34 example
   table with every NORDFORSK criterion switched on (7 criteria, 5 points), from the StripResult (the
   transfers and response sets are built inside the timing), and ``engine.seaway`` in one sea state with
   the same points (statistics, events, mean steady forces). Median of ``--repeat``.
3. GUI: the Seaway tab holding that run; Hs and Tp typed alternately (the spin boxes' setValue):
   (a) until the curves hold the new data, target < 50 ms; (b) until the event loop has painted
   (three processEvents rounds), reported beside it.
4. The mean added resistance at Hs 3 m, Tp 10 s, head seas, both sides (JONSWAP γ 3.3 and ITTC), and the
   operability polar of both sides saved as a picture.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time
import warnings

import numpy as np

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--picture", default="docs/seaway_polar_s175.png")
    ap.add_argument("--roll-damping", type=float, default=0.05,
                    help="StripOptions.roll_damping_ratio of the run (default 0.05 of critical: without viscous roll "
                         "damping the roll criterion dominates the polar near roll resonance)")
    args = ap.parse_args(argv)

    from seasheet import engine
    from seasheet.engine.seaway import nordforsk_merchant

    hull = engine.example_hull("s175")
    cond = engine.Conditions(froude=[0.15, 0.20, 0.25], headings_deg=np.arange(0.0, 181.0, 15.0),
                             wavelength_ratios=np.geomspace(0.2, 5.0, 40))
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        strip = engine.solve_strip(hull, cond, engine.StripOptions(roll_damping_ratio=args.roll_damping))
        strip.steady("exact", "free")
        formula = engine.solve_formulas(hull.particulars, cond)
    t_strip = time.perf_counter() - t0
    p = hull.particulars
    crit = nordforsk_merchant(p.L, p.B, p.d)
    import dataclasses

    crit_all = dataclasses.replace(crit, criteria=tuple(dataclasses.replace(c, enabled=True) for c in crit.criteria))
    scatter = engine.ScatterDiagram.example()
    sea = engine.Spectrum.jonswap(3.0, 10.0, 3.3)

    def timed(fn):
        fn()
        ts = []
        for _ in range(args.repeat):
            t = time.perf_counter()
            fn()
            ts.append(time.perf_counter() - t)
        return statistics.median(ts), min(ts), max(ts)

    t_op = timed(lambda: engine.operability(strip, scatter, crit_all))
    t_sw = timed(lambda: engine.seaway(strip, sea, points=crit_all.points))
    t_both = timed(lambda: (engine.operability(strip, scatter, crit_all), engine.operability(formula, scatter, crit_all)))

    ar = {}
    for label, spec in (("JONSWAP γ 3.3", sea), ("ITTC/Bretschneider", engine.Spectrum.ittc(3.0, Tp=10.0))):
        s = engine.seaway(strip, spec)
        f = engine.seaway(formula, spec, ar_method="liu2020")
        f2 = engine.seaway(formula, spec, ar_method="stawave2")
        ar[label] = (s.mean_added_resistance[:, -1], f.mean_added_resistance[:, -1], f2.mean_added_resistance[:, -1],
                     s.power_increase(1.0)[:, -1], s.coverage)

    from PySide6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication([])
    from seasheet.gui.seaway_tab import SeawayTab

    tab = SeawayTab()
    tab.resize(1500, 900)
    tab.show()
    app.processEvents()
    tab.set_strip(strip)
    app.processEvents()
    data, painted = [], []
    edits = ((tab.hs, 3.5), (tab.period, 10.5), (tab.hs, 3.0), (tab.period, 10.0))  # every edit changes a value
    for k in range(4 * args.repeat + 1):
        w, v = edits[k % 4]
        t = time.perf_counter()
        w.setValue(v)
        t_data = time.perf_counter() - t
        for _ in range(3):
            app.processEvents()
        if k:  # the first edit warms the caches
            data.append(t_data)
            painted.append(time.perf_counter() - t)
    tab.hs.setValue(3.0)
    tab.period.setValue(10.0)
    app.processEvents()
    if args.picture:
        tab.export_polar(args.picture)

    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, Python "
          f"{platform.python_version()}")
    print(f"S-175 strip run (3 Fn × 13 β × 40 λ/L, roll damping ratio {args.roll_damping:g}) with steady forces and "
          f"formulas: {t_strip:.1f} s (once)")
    print("| step | median | min | max | target |\n|---|---|---|---|---|")
    for name, t, target in (("operability, strip, 17 × 18 scatter, 7 criteria", t_op, "< 0.5 s"),
                            ("seaway(), strip, one sea state, 5 points", t_sw, ""),
                            ("operability, both sides", t_both, "")):
        print(f"| {name} | {t[0]:.3f} s | {t[1]:.3f} s | {t[2]:.3f} s | {target} |")
    print(f"| GUI Hs/Tp edit: curves hold the new data | {1000 * statistics.median(data):.1f} ms | "
          f"{1000 * min(data):.1f} ms | {1000 * max(data):.1f} ms | < 50 ms |")
    print(f"| GUI Hs/Tp edit: painted | {1000 * statistics.median(painted):.1f} ms | {1000 * min(painted):.1f} ms | "
          f"{1000 * max(painted):.1f} ms | |")
    print("\nmean added resistance, Hs 3 m, Tp 10 s, head seas (β 180°), long-crested, kN (Fn 0.15 / 0.20 / 0.25):")
    for label, (s, f, f2, pw, cov) in ar.items():
        fmt = lambda a: " / ".join(f"{v / 1e3:.1f}" for v in a)  # noqa: E731
        print(f"  {label}: strip (far field EXACT, free) {fmt(s)}; formula Liu & Papanikolaou {fmt(f)}; "
              f"formula STAwave-2 {fmt(f2)}; strip R̄V (kW) {fmt(pw)}; {100 * cov:.1f} % of m0 in the run's range")
    op = engine.operability(strip, scatter, crit)
    of = engine.operability(formula, scatter, crit)
    print("\noperability (%), NORDFORSK defaults (propeller emergence off), IACS example, long-crested:")
    print("  β: " + " ".join(f"{b:5.0f}" for b in op.headings_deg))
    for i, fn in enumerate(op.froude):
        print(f"  strip Fn {fn:g}: " + " ".join(f"{v:5.1f}" for v in op.percent[i]))
        print(f"  formula Fn {fn:g}: " + " ".join(f"{v:5.1f}" for v in of.percent[i]))
    if args.picture:
        print(f"\npicture: {args.picture}")


if __name__ == "__main__":
    main()
