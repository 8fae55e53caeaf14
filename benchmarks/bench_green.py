"""Time the Green-function kernel exp_e1 (engine/bem2d/green.py) beside scipy.special.exp1.

    python3 benchmarks/bench_green.py [--n 1000000] [--runs 5] [--no-compile]

Point sets:
  (a) uniform over the quarter disc Re u <= 0, Im u <= 0, |u| <= 60;
  (b) the modified-Wigley run: L 2 m, B 0.3 m, d 0.125 m, hull seed 001 (244), 60 sections, 30 panels
      per half section, 40 wavelengths λ/L 0.3 … 3 at Fn 0.15, β 135°, K = ω²/g with
      ω = ω0 − k0 U cos β; u = −K Z over all (collocation midpoint, node) pairs, both the direct
      (|y − η|) and the image (|y + η|) side. The full set is timed, and a shuffled 10⁶ subset.
Reports the median of ``--runs`` runs per point for the single-thread and the threaded kernel, and
scipy's exp1 (times e^u) on a 10⁵ subset. The compile / cache-load time of the first call is timed in
fresh subprocesses (an empty NUMBA_CACHE_DIR, then the same directory again).
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time

import numba
import numpy as np
from scipy import special

from seasheet.engine.bem2d.green import exp_e1
from seasheet.engine.constants import G


def quarter_disc(n, rng, rmax=60.0):
    r = rmax * np.sqrt(rng.uniform(0.0, 1.0, n))
    th = rng.uniform(-np.pi, -np.pi / 2, n)
    return r * np.exp(1j * th)


def wigley_points(n_sec=60, n_pan=30, n_wave=40):
    """u = −K Z for the modified Wigley run; returns (n_wave, n_sec, n_pan, n_pan+1, 2) flattened."""
    L, B, d = 2.0, 0.3, 0.125
    b = B / 2
    xi = -1.0 + (np.arange(n_sec) + 0.5) * 2.0 / n_sec  # section stations ξ = 2x/L
    zeta = np.cos(0.5 * np.pi * np.arange(n_pan + 1) / n_pan)  # ζ = z/d, keel (1) to waterline (0)
    half = b * ((1 - zeta[None, :] ** 2) * (1 - xi[:, None] ** 2) * (1 + 0.2 * xi[:, None] ** 2)
                + zeta[None, :] ** 2 * (1 - zeta[None, :] ** 8) * (1 - xi[:, None] ** 2) ** 4)  # (244)
    y_n = half  # (n_sec, n_pan+1) node half-breadths
    z_n = np.broadcast_to(d * zeta, y_n.shape)  # node depths (z positive down)
    y_c = 0.5 * (y_n[:, 1:] + y_n[:, :-1])  # (n_sec, n_pan) collocation midpoints
    z_c = 0.5 * (z_n[:, 1:] + z_n[:, :-1])
    lam = np.linspace(0.3, 3.0, n_wave) * L
    k0 = 2 * np.pi / lam
    U = 0.15 * np.sqrt(G * L)
    omega = np.sqrt(G * k0) - k0 * U * np.cos(np.deg2rad(135.0))
    K = omega**2 / G  # (n_wave,)
    zz = z_c[:, :, None] + z_n[:, None, :]  # (n_sec, n_pan, n_pan+1)
    dy = np.abs(y_c[:, :, None] - y_n[:, None, :])
    sy = np.abs(y_c[:, :, None] + y_n[:, None, :])
    Z = np.stack([zz + 1j * dy, zz + 1j * sy], axis=-1)  # (n_sec, n_pan, n_pan+1, 2)
    return (-K[:, None, None, None, None] * Z[None]).ravel(), K


def median_time(fn, u, runs):
    """(median wall, min wall, median CPU time of this process) over ``runs`` calls, seconds."""
    ts, cs = [], []
    for _ in range(runs):
        c0 = time.process_time()
        t0 = time.perf_counter()
        fn(u)
        ts.append(time.perf_counter() - t0)
        cs.append(time.process_time() - c0)
    return float(np.median(ts)), float(np.min(ts)), float(np.median(cs))


def first_call_times():
    code = ("import time; t=time.perf_counter(); from seasheet.engine.bem2d.green import exp_e1; t1=time.perf_counter();"
            "exp_e1(-1-1j, parallel=False); t2=time.perf_counter(); exp_e1(-1-1j, parallel=True);"
            "t3=time.perf_counter(); print(t1-t, t2-t1, t3-t2)")
    out = {}
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        for label in ("cold (compile)", "warm (cache load)"):
            res = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
            out[label] = [float(x) for x in res.stdout.split()]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--no-compile", action="store_true", help="skip the first-call subprocess timing")
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  {platform.processor() or platform.machine()}"
          f"  cpus={os.cpu_count()}  numba {numba.__version__} threads={numba.get_num_threads()}"
          f" layer={numba.config.THREADING_LAYER}  numpy {np.__version__}")
    if not args.no_compile:
        for label, (imp, ser, par) in first_call_times().items():
            print(f"first call, {label}: import {imp * 1e3:.0f} ms, serial kernel {ser * 1e3:.0f} ms,"
                  f" threaded kernel {par * 1e3:.0f} ms")
    exp_e1(np.array([-1 - 1j]), parallel=False)
    exp_e1(np.array([-1 - 1j]), parallel=True)
    wig, K = wigley_points()
    sets = {
        "(a) quarter disc |u|<=60": quarter_disc(args.n, rng),
        "(b) Wigley, shuffled 1e6 subset": rng.permutation(wig)[: args.n],
        f"(b) Wigley, all {wig.size} points in solver order": wig,
    }
    print(f"Wigley: K {K.min():.3f} … {K.max():.2f} 1/m, |u| {np.abs(wig).min():.2e} … {np.abs(wig).max():.2f}")
    print("ns per point; wall = median [min] of the runs; cpu = median process CPU time (all threads)")
    print("| point set | n | serial wall | serial cpu | threaded wall | threaded cpu | scipy wall | scipy cpu |")
    print("|---|---|---|---|---|---|---|---|")
    for name, u in sets.items():
        n = u.size
        s = median_time(lambda v: exp_e1(v, parallel=False), u, args.runs)
        p = median_time(lambda v: exp_e1(v, parallel=True), u, args.runs)
        sub = u[:100_000]
        sc = median_time(lambda v: np.exp(v) * special.exp1(v), sub, 3)
        ns = 1e9 / n
        nsc = 1e9 / sub.size
        err = np.abs(exp_e1(sub) - np.exp(sub) * special.exp1(sub)) / np.abs(exp_e1(sub))
        print(f"| {name} | {n} | {s[0] * ns:.1f} [{s[1] * ns:.1f}] | {s[2] * ns:.1f} | {p[0] * ns:.1f} [{p[1] * ns:.1f}]"
              f" | {p[2] * ns:.1f} | {sc[0] * nsc:.0f} [{sc[1] * nsc:.0f}] | {sc[2] * nsc:.0f} |"
              f"  max rel. diff. to scipy {np.nanmax(err):.1e}")


if __name__ == "__main__":
    main()
