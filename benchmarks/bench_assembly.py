"""The fused influence assembly against the bare kernel, CPU time per kernel point (issue 14; benchmarks/profile.md).

    python3 benchmarks/bench_assembly.py

The classic Wigley of PDStrip's work (21 interior sections × 30 panels, 5 interior free-surface points),
170 encounter wavenumbers log-spaced over 0.05-5 1/m (the work's count of distinct K). Printed: wall and
CPU time of the compiled assembly on 1 and 2 threads, once into freshly allocated output arrays (their pages
touched for the first time) and once into the same arrays again; then e^u E1(u) alone on 4 M points. A kernel
point is one evaluation at a (frequency, section group, field point, node), starboard or mirrored.
"""

from __future__ import annotations

import os
import time

import numpy as np


def main():
    from seasheet import engine
    from seasheet.engine import native
    from seasheet.engine.bem2d import solver
    from seasheet.engine.bem2d.green import _ASYM, _SMALL, _TAYLOR, exp_e1

    if not native.available():
        raise SystemExit("the compiled kernels (engine/_native.c) are not built: this times their assembly")
    hull = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0, kxx=3.5, kyy=25.0, kzz=25.0)
    ps = hull.panels(30)
    prep = solver._Prepared(np.asarray(ps.y)[1:-1], np.asarray(ps.z)[1:-1], np.asarray(ps.nx)[1:-1], 5)
    K = np.geomspace(0.05, 5.0, 170)
    ns, P, N = prep.SR["sym"].shape
    rep, ptr, targets = prep.groups
    points = K.size * rep.size * P * (N + 1) * 2
    so = native.lib()

    def run(out, threads):
        args = (K, prep.Zs, prep.sgs, prep.Zm, prep.sgm, prep.Pf, prep.yn, prep.zn, prep.c, prep.s, prep.L0s, prep.L0m,
                prep.SR["sym"], prep.DR["sym"], prep.SR["anti"], prep.DR["anti"], rep, ptr, targets, *out,
                _TAYLOR, _SMALL, _ASYM)
        so.seasheet_assemble(*(native.ptr(a) for a in args), K.size, rep.size, ns, P, N, N, threads)

    print(f"load {os.getloadavg()[0]:.2f}; {points / 1e6:.2f} M kernel points")
    for threads in (1, 2):
        out = [np.empty((K.size, ns, P, N), complex) for _ in range(4)]
        for label in ("fresh arrays", "same arrays"):
            c, t = time.process_time(), time.perf_counter()
            run(out, threads)
            wall, cpu = time.perf_counter() - t, time.process_time() - c
            print(f"{threads} thread(s), {label}: {wall:.3f} s wall, {cpu:.3f} s CPU, {cpu / points * 1e9:.0f} ns CPU a point")
    u = -(np.random.default_rng(0).uniform(0.01, 20, 4_000_000) + 1j * np.random.default_rng(1).uniform(0, 20, 4_000_000))
    exp_e1(u[:100], parallel=False)
    c = time.process_time()
    exp_e1(u, parallel=False)
    print(f"bare kernel, 1 thread: {(time.process_time() - c) / u.size * 1e9:.0f} ns CPU a point")


if __name__ == "__main__":
    main()
