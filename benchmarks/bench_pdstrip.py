"""SeaSheet against PDStrip on PDStrip's own Wigley work, fresh processes, alternating (issue 14).

    gfortran -O3 -march=native -o pdstrip ../shared/peers/pdstrip/pdstrip.f90     # its own command, once
    python3 benchmarks/bench_pdstrip.py --pdstrip ./pdstrip --input ../shared/peers/pdstrip/wigley [--repeat 5]
        [--python OTHER_TREE/.venv/bin/python --label-other before]

PDStrip runs in a scratch copy of the input folder (it reads pdstrip.inp and geomet.out and writes its
listings there). SeaSheet runs the same work (issue 14, from the notes that came with PDStrip's source: "the same work in
SeaSheet") as one ``python -c`` process: import, the classic Wigley, ``solve_strip`` over 2 speeds × 13
headings × 12 wavelengths and ``added_resistance("exact", "free")`` (that far-field combination; until issue 14's fourth round all
four were computed together). The runs alternate (PDStrip, SeaSheet[, the other tree]) ``--repeat`` times; printed:
the wall time of each whole process (median, min), the child's own time from its first import to its last
steady force, the process's CPU time (user + sys, all threads: steadier than wall time on a shared machine),
and the load average before each run. ``--python`` adds a second interpreter (another
checkout's venv) to the rotation, so a before/after pair shares the machine's state.

Before timing, each interpreter's SeaSheet is byte-compiled (``compileall`` on its package folders), as
``pip install`` leaves a regular install; an editable install under ``PYTHONDONTWRITEBYTECODE=1`` (this
machine's environment) otherwise compiles every engine module from source in every process, 0.15-0.2 s of
the run (benchmarks/profile.md, "Round four"). ``--no-compile`` skips this step.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

WORK = """
import time; t0 = time.perf_counter()
import numpy as np
from seasheet import engine
hull = engine.wigley_hull(100.0, 10.0, 6.25, c2=0.0, alpha=0.0, n_sections=22, KG=4.0, kxx=3.5, kyy=25.0, kzz=25.0)
cond = engine.Conditions(froude=[0.0, 5.0 / np.sqrt(9.81 * 100.0)], headings_deg=np.arange(0.0, 181.0, 15.0),
                         wavelength_ratios=[0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0])
r = engine.solve_strip(hull, cond)
R = r.added_resistance("exact", "free")
print("INNER", time.perf_counter() - t0, float(np.nansum(R)))
"""


def _run(cmd, cwd=None):
    load = os.getloadavg()[0]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - t
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    if p.returncode != 0:
        raise SystemExit(f"{cmd[0]} failed ({p.returncode}): {p.stderr[-2000:]}")
    inner = None
    for line in p.stdout.splitlines():
        if line.startswith("INNER "):
            inner = float(line.split()[1])
    return wall, inner, load, cpu


COMPILE = """
import compileall, sys
import seasheet, seasheet.engine
ok = all(compileall.compile_dir(p, quiet=1) for p in list(seasheet.__path__) + list(seasheet.engine.__path__))
sys.exit(0 if ok else 1)
"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pdstrip", required=True, help="the PDStrip executable (built -O3 -march=native)")
    ap.add_argument("--input", required=True, help="PDStrip's Wigley input folder (pdstrip.inp, geomet.out)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--python", default=None, help="a second interpreter (another checkout) to alternate with")
    ap.add_argument("--label-other", default="other")
    ap.add_argument("--no-compile", action="store_true", help="do not byte-compile SeaSheet's modules first")
    args = ap.parse_args(argv)
    exe = os.path.abspath(args.pdstrip)
    scratch = tempfile.mkdtemp(prefix="pdstrip-")
    try:
        for name in os.listdir(args.input):
            shutil.copy(os.path.join(args.input, name), scratch)
            os.chmod(os.path.join(scratch, name), 0o644)
        sides = [("PDStrip", [exe, "pdstrip.inp"], scratch), ("SeaSheet", [sys.executable, "-c", WORK], None)]
        if args.python:
            sides.append((f"SeaSheet {args.label_other}", [args.python, "-c", WORK], None))
        if not args.no_compile:
            for _, cmd, _ in sides[1:]:
                subprocess.run([cmd[0], "-c", COMPILE], check=True)
        res = {name: [] for name, _, _ in sides}
        for _ in range(args.repeat):
            for name, cmd, cwd in sides:
                res[name].append(_run(cmd, cwd))
        print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {args.repeat} alternating runs each; "
              f"PDStrip {exe}; SeaSheet {'as found' if args.no_compile else 'byte-compiled first'}")
        print("| program | wall median | wall min | first import → last steady force (median, min) | CPU (user+sys) "
              "median | load average |")
        print("|---|---|---|---|---|---|")
        for name, runs in res.items():
            w = [r[0] for r in runs]
            inner = [r[1] for r in runs if r[1] is not None]
            ld = [r[2] for r in runs]
            inn = f"{statistics.median(inner):.3f} s, {min(inner):.3f} s" if inner else "-"
            cpu = statistics.median(r[3] for r in runs)
            print(f"| {name} | {statistics.median(w):.3f} s | {min(w):.3f} s | {inn} | {cpu:.3f} s | "
                  f"{min(ld):.2f}-{max(ld):.2f} |")
        pd = statistics.median(r[0] for r in res["PDStrip"])
        for name, runs in res.items():
            if name != "PDStrip":
                pc = statistics.median(r[3] for r in res["PDStrip"]) / statistics.median(r[3] for r in runs)
                print(f"ratio PDStrip / {name}: wall medians {pd / statistics.median(r[0] for r in runs):.2f}, "
                      f"wall minima {min(r[0] for r in res['PDStrip']) / min(r[0] for r in runs):.2f}, CPU medians {pc:.2f}")
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
