"""Benchmark of the batched 2D solver (issue 3 "Speed").

The modified Wigley of seed 001 Fig. 5 (engine.example_hull("modified-wigley"), 60 sections, 30
panels per half section), 40 wavelengths λ/L = 0.3 … 3, one heading (β = 135°) and one speed
(Fn = 0.15): radiation (modes 1-4) and direct diffraction for every section and frequency, with the
irregular-frequency removal on (the default). Prints the median of repeated runs and a breakdown.

    python3 benchmarks/bench_bem2d.py [--repeat 7] [--threads N] [--froude 0.15] [--headings 135]
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np


def case(froude=0.15, headings_deg=(135.0,)):
    from seasheet import engine

    hull = engine.example_hull("modified-wigley")
    panels = hull.panels(30)
    L, g = hull.particulars.L, engine.constants.G
    lam = np.linspace(0.3, 3.0, 40) * L
    k0 = np.tile(2 * np.pi / lam, len(headings_deg))
    beta = np.repeat(np.radians(np.asarray(headings_deg, dtype=float)), lam.size)
    U = froude * np.sqrt(g * L)
    omega = np.sqrt(g * k0) - k0 * U * np.cos(beta)  # seed 001 (3)
    return panels, omega**2 / g, k0, beta


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--threads", type=int, default=None, help="numba threads (default: all)")
    ap.add_argument("--froude", type=float, default=0.15)
    ap.add_argument("--headings", type=float, nargs="+", default=[135.0], help="headings, deg")
    args = ap.parse_args(argv)
    import numba

    if args.threads:
        numba.set_num_threads(args.threads)
    from seasheet.engine.bem2d import solve_batch
    from seasheet.engine.bem2d import solver as S

    panels, K, k0, beta = case(args.froude, args.headings)
    t0 = time.perf_counter()
    solve_batch(panels, K, k0=k0, beta=beta)  # compile / load the numba cache
    first = time.perf_counter() - t0
    wall, cpu_t = [], []
    for _ in range(args.repeat):
        S._PREPARED.clear()  # time the whole job, geometry and Rankine parts included
        c0, t0 = time.process_time(), time.perf_counter()
        sol = solve_batch(panels, K, k0=k0, beta=beta)
        wall.append(time.perf_counter() - t0)
        cpu_t.append(time.process_time() - c0)
    # breakdown (process CPU time, medians of repeats): assembly of the wave part, solves, Kochin
    live = ~panels.degenerate
    M = S.default_fs_points(panels.n_panels)
    prep = S._Prepared(panels.y[live], panels.z[live], panels.nx[live], M)
    reg = prep.without_fs_rows()
    Ku = np.unique(K)  # entries with equal K share their matrices
    need = np.any(Ku[:, None] > S.FS_RAMP[0] * prep.irregular_bound[None, :], axis=1)

    def cpu(f, n=args.repeat):
        ts = []
        for _ in range(n):
            c0 = time.process_time()
            out = f()
            ts.append(time.process_time() - c0)
        return float(np.median(ts)), out

    t_prep, _ = cpu(lambda: S._Prepared(panels.y[live], panels.z[live], panels.nx[live], M))
    t_asm, mats = cpu(lambda: (prep.matrices(Ku[need]), reg.matrices(Ku[~need])))
    t_tot, _ = cpu(lambda: (S._PREPARED.clear(), solve_batch(panels, K, k0=k0, beta=beta)))
    n_unique = prep.groups[0].size  # sections with identical nodes are assembled once
    n_pts = 2 * n_unique * (panels.n_panels + 1) * (need.sum() * (panels.n_panels + M) + (~need).sum() * panels.n_panels)
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, "
          f"numba threads {numba.get_num_threads()}, load average {os.getloadavg()[0]:.2f}")
    print(f"Fn = {args.froude}, headings {args.headings} deg; {np.unique(K).size} distinct K")
    print(f"case: {panels.n_sections} stations ({live.sum()} non-degenerate, {n_unique} distinct) x {panels.n_panels} panels, "
          f"{K.size} entries, radiation + diffraction; {need.sum()} distinct K with free-surface rows (M = {M})")
    print(f"first call (incl. numba cache load): {first:.3f} s")
    print(f"solve_batch wall: median {np.median(wall):.3f} s, min {np.min(wall):.3f} s, max {np.max(wall):.3f} s "
          f"over {args.repeat} runs; process CPU median {np.median(cpu_t):.3f} s")
    print(f"CPU breakdown (medians): geometry + Rankine {t_prep:.3f} s, wave-part assembly {t_asm:.3f} s "
          f"({n_pts / 1e6:.2f} M kernel points, {t_asm / n_pts * 1e9:.0f} ns CPU/point), "
          f"solves + Kochin + forces {t_tot - t_prep - t_asm:.3f} s (total {t_tot:.3f} s)")
    assert not sol.failed.any()


if __name__ == "__main__":
    main()
