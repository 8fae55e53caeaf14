"""Re-running the strip theory on the same hull: the PanelSet (and with it the 2D solver's
K-independent parts, cached per PanelSet) is built once per hull and discretisation.

    python3 benchmarks/bench_rerun.py [--repeat 7]

"fresh hull" gives every run a new Hull object (hull.with_mass(): same geometry, empty cache), which
is what every run cost before Hull.panels kept its PanelSet; "same hull" re-runs on one Hull, as the
GUI does when the user edits conditions. Results: benchmarks/review_cleanup.md.
"""

from __future__ import annotations

import argparse
import time
import warnings

import numpy as np

from seasheet import engine


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    warnings.simplefilter("ignore", engine.RangeWarning)
    hull = engine.example_hull("modified-wigley")  # 60 section intervals
    cases = {"10 λ/L, 1 heading, 1 speed": engine.Conditions(0.2, 180.0, np.linspace(0.3, 3.0, 10)),
             "28 λ/L, 2 headings, 1 speed": engine.Conditions(0.2, [180.0, 135.0], np.linspace(0.3, 3.0, 28))}
    engine.solve_strip(hull, cases["10 λ/L, 1 heading, 1 speed"])  # compile / load the numba kernels
    print("| case | fresh hull (ms) | same hull (ms) |\n|---|---|---|")
    for name, cond in cases.items():
        ts = {"fresh": [], "same": []}
        for _ in range(args.repeat):  # the two modes interleaved, so load drift on a shared CPU hits both
            for mode in ("fresh", "same"):
                h = hull.with_mass() if mode == "fresh" else hull
                t0 = time.perf_counter()
                engine.solve_strip(h, cond)
                ts[mode].append(time.perf_counter() - t0)
        out = {m: 1e3 * float(np.median(v)) for m, v in ts.items()}
        print(f"| {name} | {out['fresh']:.0f} | {out['same']:.0f} |")
    ts = []
    for _ in range(args.repeat):
        h = hull.with_mass()
        t0 = time.perf_counter()
        h.panels(30)
        ts.append(time.perf_counter() - t0)
    print(f"\nHull.panels(30), first call on a hull: {1e3 * float(np.median(ts)):.1f} ms (later calls: the cached PanelSet)")


if __name__ == "__main__":
    main()
