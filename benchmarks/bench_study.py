"""Design-space study timings (issue 18; results in benchmarks/study.md).

    .venv/bin/python benchmarks/bench_study.py            # all three measurements
    .venv/bin/python benchmarks/bench_study.py --only full

1. full: 200 variants (a seeded Latin hypercube in Cb, L/B, B/d) × 2 speeds × 1 heading × 12 λ/L, strip
   (40 sections, 30 panels: the defaults) and formulas, on a local pool of 2 workers; target < 60 s.
2. speedup: the first 40 of those variants on 1 and on 2 local workers.
3. dask: the overhead per variant of a Dask LocalCluster (2 worker processes, 1 thread each) against the
   local pool, on a formulas-only study (so the work per variant is ~1 ms and the difference is the
   scheduling) and on the 40 strip variants.

Each timing is wall clock including the pool's start (forkserver, import, numba cache load); the
machine is shared, so each line carries ``/proc/loadavg`` read just before it.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
import warnings


def loadavg() -> str:
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "n/a"


def spec(n=200, methods=("formulas", "strip")):
    from seasheet import engine

    wl = [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4, 1.7, 2.0]
    return engine.StudySpec(
        name=f"bench {n}",
        variants={"kind": "lhs", "n": n, "seed": 18, "parameters": {"Cb": [0.55, 0.75], "L/B": [5.5, 7.5],
                                                                   "B/d": [2.4, 3.2]}},
        base={"particulars": {"L": 150.0, "B": 23.0, "d": 8.5, "Cb": 0.65, "Cw": 0.8, "KG": 9.0}, "n_sections": 40},
        conditions={"froude": [0.1, 0.2], "headings_deg": [180.0], "wavelength_ratios": wl},
        methods=list(methods),
        outputs={"coefficients": {"wavelength_ratios": [1.0]}, "rao_peaks": {},
                 "seastate": {"Hs_m": [3.0], "Tp_s": [10.0]}, "operability": {"scatter": "example"}})


def subset(s, n):
    v = dataclasses.replace(s.variants, n=n)
    return dataclasses.replace(s, variants=v, name=f"{s.name} first {n}")


def timed(label, fn, workers=2):
    """One row: wall, Σ compute inside the workers, and the rest per variant, (workers·wall − Σ)/n."""
    la = loadavg()
    t = time.perf_counter()
    r = fn()
    dt = time.perf_counter() - t
    busy = sum(x.seconds for x in r.results if x is not None)
    rest = (workers * dt - busy) / len(r) * 1e3
    print(f"| {label} | {dt:.1f} s | {busy:.1f} s | {rest:.0f} ms | {len(r)} | {len(r.failures)} | {la} |", flush=True)
    return dt, r


def on_pool(s, workers):
    from seasheet.engine.study import local_pool, run_study

    pool = local_pool(workers)
    try:
        return run_study(s, pool)
    finally:
        pool.shutdown()


def on_dask(s, workers):
    import distributed

    from seasheet.engine.study import dask_executor, run_study

    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        return run_study(s, dask_executor(client))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", choices=("full", "speedup", "dask"))
    a = ap.parse_args()
    warnings.simplefilter("ignore")
    full = spec()
    print("| run | wall | Σ compute in workers | rest per variant | variants | failed | load average (1, 5, 15 min) before |")
    print("|---|---|---|---|---|---|---|")
    if a.only in (None, "full"):
        dt, r = timed("200 variants, strip + formulas, pool of 2", lambda: on_pool(full, 2))
        per = sorted(x.seconds for x in r.results if x is not None)
        print(f"\ncompute per variant (in the worker): median {per[len(per) // 2]:.2f} s, max {per[-1]:.2f} s; "
              f"sum {sum(per):.1f} s over {dt:.1f} s wall\n")
    if a.only in (None, "speedup"):
        s40 = subset(full, 40)
        t1, _ = timed("40 variants, pool of 1", lambda: on_pool(s40, 1), workers=1)
        t2, _ = timed("40 variants, pool of 2", lambda: on_pool(s40, 2))
        print(f"\nspeed-up 1 -> 2 workers: {t1 / t2:.2f}\n")
    if a.only in (None, "dask"):
        f200 = spec(200, methods=("formulas",))
        tp, _ = timed("200 variants, formulas only, pool of 2", lambda: on_pool(f200, 2))
        td, _ = timed("200 variants, formulas only, Dask LocalCluster 2 processes", lambda: on_dask(f200, 2))
        s40 = subset(full, 40)
        sp, _ = timed("40 variants, strip + formulas, pool of 2", lambda: on_pool(s40, 2))
        sd, _ = timed("40 variants, strip + formulas, Dask LocalCluster 2 processes", lambda: on_dask(s40, 2))
        print(f"\nDask overhead per variant: formulas only {(td - tp) / 200 * 1e3:.1f} ms; "
              f"strip + formulas {(sd - sp) / 40 * 1e3:.1f} ms (start-up of each included)\n")


if __name__ == "__main__":
    main()
