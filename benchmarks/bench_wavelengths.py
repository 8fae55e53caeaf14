"""48 wavelengths against 12 on PDStrip's Wigley work, warm, in one process (issue 14's scaling targets).

    python3 benchmarks/bench_wavelengths.py [--repeat 5] [--grid 40]

The work is benchmarks/profile_pdstrip_work.py's: the classic Wigley (22 sections, 30 panels), Fn 0 and
5/√(9.81·100), headings 0-180° by 15°, ``solve_strip`` and then ``added_resistance("exact", "free")``. Three
variants alternate ``--repeat`` times after one untimed run of each: the 12 wavelengths λ/L 0.3-3 of PDStrip's
input (direct), 48 wavelengths log-spaced over the same span (direct), and the 48 with
``StripOptions(frequency_grid=N)``. Printed: the median and minimum wall time of each, their ratio to the
12-wavelength direct run, and the load average around the runs. The targets: 48 direct at most 3×, the
grid mode at most 1.5×.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from seasheet import engine

LAM12 = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0]


def work(lam, grid=0):
    hull = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0, kxx=3.5, kyy=25.0,
                              kzz=25.0)
    cond = engine.Conditions(froude=[0.0, 5.0 / np.sqrt(9.81 * 100.0)], headings_deg=np.arange(0.0, 181.0, 15.0),
                             wavelength_ratios=lam)
    res = engine.solve_strip(hull, cond, engine.StripOptions(frequency_grid=grid) if grid else None)
    return res.added_resistance("exact", "free")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--grid", type=int, default=40, help="frequency_grid of the grid-mode variant")
    args = ap.parse_args(argv)
    lam48 = np.geomspace(0.3, 3.0, 48)
    variants = {"12 direct": (LAM12, 0), "48 direct": (lam48, 0), f"48 grid {args.grid}": (lam48, args.grid)}
    for lam, grid in variants.values():  # untimed: imports, first calls, caches of the process
        work(lam, grid)
    times = {name: [] for name in variants}
    loads = [os.getloadavg()[0]]
    for _ in range(args.repeat):
        for name, (lam, grid) in variants.items():
            t = time.perf_counter()
            work(lam, grid)
            times[name].append(time.perf_counter() - t)
        loads.append(os.getloadavg()[0])
    base = statistics.median(times["12 direct"])
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {args.repeat} alternating warm runs each; "
          f"load average {min(loads):.2f}-{max(loads):.2f}")
    for name, ts in times.items():
        print(f"{name}: median {statistics.median(ts):.3f} s, min {min(ts):.3f} s, "
              f"ratio to 12 direct {statistics.median(ts) / base:.2f} (minima {min(ts) / min(times['12 direct']):.2f})")


if __name__ == "__main__":
    main()
