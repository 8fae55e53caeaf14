"""Very short waves (λ/L 1e-4 … 0.05) on the coarse modified Wigley, and the cost of the guarded panel integrals.

    python3 -W error benchmarks/bench_short_waves.py [--repeat 31] [--old PATH] [--batch]

1. Scan: every (Fn, β, λ/L) of the grid solved alone (12 sections, 10 panels): counts conditions with a
   non-finite RAO, exciting force or steady force (any warning is an error under ``-W error``).
2. ``panel_exp_integrals`` (seed 001 (42)-(44)) on the 60 × 30 modified Wigley at 40 K: median time; with
   ``--old PATH`` also a previous kochin.py (e.g. ``git show 4aa35c6~1:engine/bem2d/kochin.py``).
3. ``--batch``: peak memory of Fn 0, β 180° with λ/L 1e-4, 2e-4, 5e-4, 1e-3 in one run (far field).
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import resource
import subprocess
import sys
import time

import numpy as np

from seasheet import engine
from seasheet.engine.bem2d import kochin

LRS = [1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 3e-3, 5e-3, 1e-2, 2e-2, 5e-2]


def scan():
    h = engine.example_hull("modified-wigley").with_sections(12)
    o = engine.StripOptions(n_panels=10)
    bad, n, t = 0, 0, time.perf_counter()
    for fn in (0.0, 0.2, 0.35):
        for b in (180.0, 135.0, 90.0, 45.0, 0.0):
            for lr in LRS:
                r = engine.solve_strip(h, engine.Conditions(froude=fn, headings_deg=b, wavelength_ratios=lr), o)
                vals = [r.rao(), r.exciting("nsm"), r.exciting("stf")]
                vals += [f(m, mo) for f in (r.added_resistance, r.sway_force, r.yaw_moment)
                         for m in ("exact", "nsm") for mo in ("free", "fixed")]
                n += 1
                if r.failures or not all(np.all(np.isfinite(v)) for v in vals):
                    bad += 1
                    print("not finite:", fn, b, lr, r.failures)
    print(f"scan: {n} conditions (Fn 0/0.2/0.35 × β 180/135/90/45/0 × λ/L {LRS[0]:g}…{LRS[-1]:g}), "
          f"{bad} not finite, {time.perf_counter() - t:.1f} s")


def _time(mod, repeat):
    pn = engine.example_hull("modified-wigley").panels(30)
    y, z = np.asarray(pn.y), np.asarray(pn.z)
    K = np.linspace(0.5, 40.0, 40)[:, None, None]
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        mod.panel_exp_integrals(y[None], z[None], K, K)
        ts.append(time.perf_counter() - t)
    return np.median(ts), min(ts), max(ts), (K.size,) + y.shape


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=31)
    ap.add_argument("--old", default=None, help="path of an older kochin.py to time beside the current one")
    ap.add_argument("--batch", action="store_true")
    ap.add_argument("--_batch_child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a._batch_child:
        h = engine.example_hull("modified-wigley").with_sections(12)
        c = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=[1e-4, 2e-4, 5e-4, 1e-3])
        t = time.perf_counter()
        r = engine.solve_strip(h, c, engine.StripOptions(n_panels=10))
        R = r.added_resistance()
        print(f"batch Fn 0 β 180 λ/L 1e-4,2e-4,5e-4,1e-3: {time.perf_counter() - t:.1f} s, finite {np.isfinite(R).all()}, "
              f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss // 1024} MB")
        return
    print(f"machine: {os.uname().machine}, {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
    scan()
    mods = [("current", kochin)]
    if a.old:
        spec = importlib.util.spec_from_file_location("kochin_old", a.old)
        old = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(old)
        mods.insert(0, ("old", old))
    for _ in range(3):  # interleaved rounds: the CPU is shared
        for name, mod in mods:
            med, lo, hi, shape = _time(mod, a.repeat)
            print(f"panel_exp_integrals {name}: median {1e3 * med:.2f} ms (min {1e3 * lo:.2f}, max {1e3 * hi:.2f}) "
                  f"over {a.repeat} runs, shape {shape}")
    if a.batch:
        subprocess.run([sys.executable, "-W", "error", __file__, "--_batch_child"], check=False)


if __name__ == "__main__":
    main()
