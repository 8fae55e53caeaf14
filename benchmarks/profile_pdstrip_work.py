"""Where the time goes on PDStrip's own Wigley work, from process start to the last steady force (issue 14).

    python3 benchmarks/profile_pdstrip_work.py [--runs 5] [--wavelengths 12] [--grid N] [--json FILE]
    python3 benchmarks/profile_pdstrip_work.py --merge FILE.json ...    (pool saved runs into one table)

The work (issue 14, PDStrip's own Wigley input in SeaSheet's terms): the classic Wigley
``wigley_hull(100, 10, 6.25, c2=0, alpha=0, n_sections=22, KG=4, kxx=3.5, kyy=25, kzz=25)``, Fn 0 and
5/√(9.81·100), headings 0-180° by 15°, 12 wavelengths λ/L 0.3-3 (312 conditions); ``solve_strip`` and then
``added_resistance("exact", "free")`` (that far-field combination; all four together before round four).
``--wavelengths 48`` uses 48 values log-spaced over the same span; ``--grid N`` passes
``StripOptions(frequency_grid=N)`` (where the tree has it).

Each run is a fresh ``python -c``-like child process that does the work twice: the first time from a
cold start (imports, numba cache loads, first calls), the second warm. Its time is split by wrapping the
engine's stage functions with timers (exclusive times: a stage's children are subtracted from it); an
import anywhere counts as "imports", a numba dispatcher's first-call compile or cache load as "numba
load". What no timer covers inside the work is "Python overhead". The parent measures the child's
whole wall time; "interpreter start and exit" is what the child cannot see of it.
Medians and minima over ``--runs`` children; the load average is printed beside them. SeaSheet's modules are
byte-compiled first, as in benchmarks/bench_pdstrip.py (``--no-compile`` skips it).
"""

from __future__ import annotations

import argparse
import builtins
import json
import math
import os
import statistics
import subprocess
import sys
import time

T_START = time.perf_counter()

ROWS = [
    ("imports", "imports (numpy, numba, scipy, the engine; lazy ones too)"),
    ("numba", "numba: first-call cache load / compile"),
    ("hull", "hull, panels, section quadrature (prepare)"),
    ("rankine", "Rankine parts and K-independent geometry (per PanelSet)"),
    ("assembly", "wave-part assembly (compiled kernel)"),
    ("solve", "2D solves (numpy.linalg.solve)"),
    ("kochin", "2D Kochin functions and diffraction right-hand sides"),
    ("forces", "sectional forces (Q, Froude-Krylov, EXACT/NSM/STF)"),
    ("grid", "grid mode: solution operators at the grid K and their interpolation (assembly above)"),
    ("synthesis", "synthesis and labelling (3D coefficients, motions, result)"),
    ("ff_nodes", "far field: k-nodes and Fourier tails"),
    ("ff_kochin", "far field: 3D Kochin functions"),
    ("ff_rest", "far field: the rest (brackets, notes)"),
    ("python", "Python overhead (untimed inside the work)"),
]

# (category, module, attribute[, class]); missing ones are skipped so the script runs on older trees
PATCHES = [
    ("hull", "seasheet.engine.pipeline", "prepare", None),
    ("rankine", "seasheet.engine.bem2d.solver", "__init__", "_Prepared"),
    ("assembly", "seasheet.engine.bem2d.solver", "assemble_fused", None),
    ("solve", "seasheet.engine.bem2d.solver", "_solve", None),
    ("kochin", "seasheet.engine.bem2d.solver", "radiation_kochin", None),
    ("kochin", "seasheet.engine.bem2d.solver", "diffraction_kochin", None),
    ("kochin", "seasheet.engine.bem2d.solver", "diffraction_sources", None),
    ("kochin", "seasheet.engine.bem2d.solver", "nsm_kochin", None),
    ("forces", "seasheet.engine.strip.radiation", "section_coefficients", None),
    ("forces", "seasheet.engine.strip.exciting", "_wave_panel_integrals", None),
    ("forces", "seasheet.engine.strip.exciting", "froude_krylov", None),
    ("forces", "seasheet.engine.strip.exciting", "froude_krylov_n1_closed", None),
    ("forces", "seasheet.engine.strip.exciting", "froude_krylov_n1_sections", None),
    ("forces", "seasheet.engine.strip.exciting", "scattering_exact", None),
    ("forces", "seasheet.engine.strip.exciting", "scattering_nsm", None),
    ("forces", "seasheet.engine.strip.exciting", "scattering_stf", None),
    ("forces", "seasheet.engine.strip.sections", "section_forces", None),
    ("grid", "seasheet.engine.bem2d.solver", "_grid_operators", None),
    ("grid", "seasheet.engine.bem2d.grid", "interpolate", None),
    ("synthesis", "seasheet.engine.pipeline", "synthesise", None),
    ("synthesis", "seasheet.engine.pipeline", "assemble", None),
    ("ff_rest", "seasheet.engine.farfield.steady", "_compute", None),
    ("ff_rest", "seasheet.engine.farfield.steady", "_evaluate", None),
    ("ff_nodes", "seasheet.engine.farfield.steady", "_layout", None),
    ("ff_nodes", "seasheet.engine.farfield.steady", "_tails", None),
    ("ff_kochin", "seasheet.engine.farfield.kochin3d", "evaluate", "KochinEvaluator"),
]


class Clock:
    """Exclusive times per category: a timed call's time minus its timed children."""

    def __init__(self):
        self.acc = {}
        self.stack = []

    def wrap(self, cat, fn):
        clock = self

        def timed(*a, **k):
            t = time.perf_counter()
            clock.stack.append(0.0)
            try:
                return fn(*a, **k)
            finally:
                dt = time.perf_counter() - t
                inner = clock.stack.pop()
                clock.acc[cat] = clock.acc.get(cat, 0.0) + dt - inner
                if clock.stack:
                    clock.stack[-1] += dt

        timed.__wrapped__ = fn
        return timed


def _child(args):
    clock = Clock()
    real_import = builtins.__import__
    patched_numba = []

    def timed_import(name, *a, **k):
        if name in sys.modules and not clock.stack or (clock.stack and clock.stack[-1] is None):
            return real_import(name, *a, **k)
        out = imp(name, *a, **k)
        hook_numba()
        return out

    imp = clock.wrap("imports", real_import)

    def hook_numba():
        if patched_numba or "numba.core.dispatcher" not in sys.modules:
            return
        dispatcher = sys.modules["numba.core.dispatcher"]
        if not hasattr(dispatcher, "Dispatcher"):  # still importing
            return

        dispatcher.Dispatcher._compile_for_args = clock.wrap("numba", dispatcher.Dispatcher._compile_for_args)
        patched_numba.append(True)

    builtins.__import__ = timed_import
    t0 = time.perf_counter()
    import numpy as np

    from seasheet import engine

    hook_numba()

    def patch():
        import importlib

        for cat, mod, attr, cls in PATCHES:
            try:
                m = importlib.import_module(mod)
            except ImportError:
                continue
            owner = getattr(m, cls, None) if cls else m
            if owner is None or not hasattr(owner, attr) or hasattr(getattr(owner, attr), "__wrapped__"):
                continue
            setattr(owner, attr, clock.wrap(cat, getattr(owner, attr)))

    lam = [0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0]
    if args.wavelengths != 12:
        lam = np.geomspace(0.3, 3.0, args.wavelengths)
    opts = None
    if args.grid:
        opts = engine.StripOptions(frequency_grid=args.grid)

    def work():
        hull = clock.wrap("hull", engine.wigley_hull)(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0,
                                                        kxx=3.5, kyy=25.0, kzz=25.0)
        cond = engine.Conditions(froude=[0.0, 5.0 / np.sqrt(9.81 * 100.0)], headings_deg=np.arange(0.0, 181.0, 15.0),
                                 wavelength_ratios=lam)
        res = engine.solve_strip(hull, cond, opts)
        hook_numba()
        return res.added_resistance("exact", "free")

    out = {}
    for label in ("fresh", "warm"):
        if label == "fresh":
            # the engine's lazily imported modules are patched as they appear: import them first, untimed
            # (their import time is then counted in the imports row through the import hook)
            t = time.perf_counter()
            clock.stack.append(None)
            try:
                for mod in {p[1] for p in PATCHES}:
                    try:
                        __import__(mod)
                    except ImportError:
                        pass
            finally:
                clock.stack.pop()
            pre = time.perf_counter() - t
            clock.acc["imports"] = clock.acc.get("imports", 0.0) + pre
            patch()
        clock.acc = {} if label == "warm" else clock.acc
        t = time.perf_counter()
        r = work()
        dt = time.perf_counter() - t
        if label == "fresh":
            dt += t - t0  # from the first import
        known = sum(clock.acc.values())
        times = dict(clock.acc)
        times["python"] = max(dt - known, 0.0)
        times["total"] = dt
        out[label] = times
        out[f"{label}_check"] = float(np.nansum(np.abs(r)))
    out["before_work"] = t0 - T_START
    out["elapsed"] = time.perf_counter() - T_START  # the child's whole clock (both passes)
    print("RESULT " + json.dumps(out))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--wavelengths", type=int, default=12)
    ap.add_argument("--grid", type=int, default=0)
    ap.add_argument("--child", action="store_true")
    ap.add_argument("--json", help="also write the raw runs to this file")
    ap.add_argument("--merge", nargs="+", metavar="JSON", help="print the table of saved --json files and exit")
    ap.add_argument("--no-compile", action="store_true", help="do not byte-compile SeaSheet's modules first")
    args = ap.parse_args(argv)
    if args.merge:
        merge(args.merge)
        return
    if args.child:
        _child(args)
        return
    if not args.no_compile:  # as pip leaves an install (benchmarks/bench_pdstrip.py says why)
        from bench_pdstrip import COMPILE

        subprocess.run([sys.executable, "-c", COMPILE], check=True)
    cmd = [sys.executable, os.path.abspath(__file__), "--child", "--wavelengths", str(args.wavelengths),
           "--grid", str(args.grid)]
    runs, loads = [], []
    for _ in range(args.runs):
        loads.append(os.getloadavg()[0])
        t = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True, check=True)
        wall = time.perf_counter() - t
        line = [ln for ln in p.stdout.splitlines() if ln.startswith("RESULT ")][-1]
        d = json.loads(line[7:])
        # the process as `python -c` doing the work once: its wall time without the warm pass
        d["wall"] = wall - d["warm"]["total"]
        d["fresh"]["interp"] = wall - d["elapsed"] + d["before_work"]
        runs.append(d)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"runs": runs, "loads": loads}, f)
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}  {args.runs} fresh processes, "
          f"{args.wavelengths} wavelengths, grid {args.grid or 'off (direct)'}; load average "
          f"{min(loads):.2f}-{max(loads):.2f}; check sum {runs[0]['fresh_check']:.6e}")
    table(runs)


def table(runs):
    """Print the stage table (medians and minima over the runs)."""
    print("| stage | fresh median | fresh min | warm median | warm min |")
    print("|---|---|---|---|---|")

    def cell(side, key):
        v = [r[side].get(key, 0.0) for r in runs]
        return f"{statistics.median(v):.3f} | {min(v):.3f}"

    print(f"| interpreter start and exit (outside the child's clock) | {cell('fresh', 'interp')} | - | - |")
    for key, name in ROWS:
        print(f"| {name} | {cell('fresh', key)} | {cell('warm', key)} |")
    print(f"| **work total (first import to last steady force)** | {cell('fresh', 'total')} | {cell('warm', 'total')} |")
    w = [r["wall"] for r in runs]
    print(f"| **whole process (wall, as `python -c`)** | {statistics.median(w):.3f} | {min(w):.3f} | - | - |")


def merge(paths):
    """The table of several saved ``--json`` files together (runs pooled), with their load averages."""
    runs, loads = [], []
    for path in paths:
        with open(path) as f:
            d = json.load(f)
        runs += d["runs"] if isinstance(d, dict) else d
        loads += d["loads"] if isinstance(d, dict) else [math.nan]
    loads = [v for v in loads if v == v] or [math.nan]
    print(f"# {len(runs)} fresh processes from {len(paths)} files; load average {min(loads):.2f}-{max(loads):.2f} "
          f"(median {statistics.median(loads):.2f}); check sum {runs[0]['fresh_check']:.6e}")
    table(runs)


if __name__ == "__main__":
    main()
