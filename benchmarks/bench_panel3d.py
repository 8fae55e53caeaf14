"""Timing and peak memory of the 3D column (issue 17 "Speed"): benchmarks/panel3d.md.

    nice -n 10 .venv/bin/python benchmarks/bench_panel3d.py            # the S-175 case
    nice -n 10 .venv/bin/python benchmarks/bench_panel3d.py --memory   # peak memory against the panel count

Case s175: the S-175 at the default mesh (engine.panel3d.DEFAULT_SPEC), Fn 0, head seas, 20 wavelengths
λ/L 0.3-3, radiation (6 DOFs) and diffraction, solved as SeaSheet runs it (engine.solve_3d: its own
process, no cache). Peak memory is the solver process's maximum resident set (getrusage of the children).
--memory: one frequency in this process per mesh (S-175 at scaled default meshes), peak RSS minus the
RSS before the solve, per n² (n = panels of the half mesh, hull + lid): the constant behind
engine.panel3d.mesh.memory_estimate.
"""

import argparse
import resource
import time

import numpy as np

from seasheet import engine
from seasheet.engine.panel3d import DEFAULT_SPEC, build_mesh


def case_s175():
    hull = engine.example_hull("s175")
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=np.linspace(0.3, 3.0, 20))
    mesh = build_mesh(hull, DEFAULT_SPEC)
    t = time.perf_counter()
    r = engine.solve_3d(hull, cond, cache=False)
    dt = time.perf_counter() - t
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024  # kB -> MB (Linux)
    print(f"s175 default mesh ({mesh.n_hull} hull + {mesh.n_lid} lid panels per half), 20 wavelengths, head seas: "
          f"{dt:.1f} s, solver process peak {peak:.0f} MB; failures {len(r.failures)}")


def case_memory(factors=(0.5, 1.0, 1.5)):
    from seasheet.engine.panel3d.solve import capytaine_body, make_solver, solve_frequency

    hull = engine.example_hull("s175")
    p = hull.particulars
    for f in factors:
        spec = DEFAULT_SPEC.scaled(f)
        m = build_mesh(hull, spec)
        body, solver = capytaine_body(m, (p.LCG, 0.0, p.OG)), make_solver()
        before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        t = time.perf_counter()
        solve_frequency(body, solver, 0.6, [np.pi], hull.rho, 9.80665)
        dt = time.perf_counter() - t
        after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
        print(f"n = {m.n_panels:5d} ({spec.n_length} × {spec.n_girth}, lid {spec.n_lid}): peak {after / 1024:.0f} MB, "
              f"{(after - before) * 1024 / m.n_panels**2:.0f} bytes per n², one frequency {dt:.1f} s")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("--memory", action="store_true")
    a = ap.parse_args()
    case_memory() if a.memory else case_s175()
