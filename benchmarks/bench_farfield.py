"""Timing of the far field (issue 5 "Speed"): python3 benchmarks/bench_farfield.py [--repeat N]

Cases (the strip run itself is done once, outside the timing):
  wigley40    modified Wigley (Fig. 5), 60 sections × 30 panels, Fn 0.15, β 135°, 40 wavelengths
              λ/L 0.3-3: added resistance, sway force and yaw moment, EXACT and NSM, fixed and free
              (target: < 0.5 s on top of the motions)
  classic312  classic Wigley wigley_hull(100, 10, 6.25, c2=0, alpha=0, n_sections=22, KG=4, kxx=3.5,
              kyy=25, kzz=25), 30 panels, Fn 0 and 0.16, β 0-180° by 15°, 12 wavelengths λ/L 0.3-3
              (312 conditions): all steady forces (target: strip run + steady forces < 3 s)
  following40 modified Wigley as wigley40 but Fn 0.3, β 0° (following seas), 40 wavelengths λ/L 0.15-0.55:
              all below 2π Fn² ≈ 0.565, so all have ω < 0 (Note 1 region III, computed since issue 5's
              follow-up: the cost of the mapped conditions against wigley40)
  s175_40     S-175 (40 sections, open ends: the default end treatment "auto" takes the cut-off there),
              Fn 0.2, β 150°, 40 wavelengths λ/L 0.3-3
Each case is warmed up once, then the four (method, motion) sets are computed ``--repeat`` times from
the same strip result (the cache is cleared between runs); median, min and max wall times and the
process CPU time are printed, and the strip run's own wall time.

``--open-ends`` prints the open-end tables of docs/farfield.md (S-175 and box: seed 001's tails against
n_fourier, the cut-off, sections; a condition alone and in a sweep).

``--tables`` instead prints the tables of docs/farfield.md: the Fig. 9-type curves' key values, the
convergence in quadrature points / Fourier terms, the convergence in sections with each end treatment,
and the zero-speed short-wave values against Faltinsen's wall-reflection limit.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time

import numpy as np

from seasheet import engine
from seasheet.engine.farfield import steady as steady_mod


def _cases():
    mw = engine.example_hull("modified-wigley")
    cw = engine.wigley_hull(100, 10, 6.25, c2=0, alpha=0, n_sections=22, KG=4.0, kxx=3.5, kyy=25, kzz=25)
    return {
        "wigley40": (mw, engine.Conditions(froude=0.15, headings_deg=135.0,
                                            wavelength_ratios=np.linspace(0.3, 3.0, 40))),
        "classic312": (cw, engine.Conditions(froude=[0.0, 0.16], headings_deg=np.arange(0.0, 181.0, 15.0),
                                              wavelength_ratios=np.linspace(0.3, 3.0, 12))),
        "following40": (mw, engine.Conditions(froude=0.3, headings_deg=0.0,
                                               wavelength_ratios=np.linspace(0.15, 0.55, 40))),
        "s175_40": (engine.example_hull("s175"), engine.Conditions(froude=0.2, headings_deg=150.0,
                                                                    wavelength_ratios=np.linspace(0.3, 3.0, 40))),
    }


COMBOS = (("exact", "fixed"), ("exact", "free"), ("nsm", "fixed"), ("nsm", "free"))
NAMES = (("R'", "added_resistance"), ("Y'", "sway_force"), ("N'", "yaw_moment"))


def _nd(all_forces):
    return {c: {n: all_forces[c].nondim(n) for n, _ in NAMES} for c in COMBOS}


def tables():
    from scipy.integrate import quad

    from seasheet.engine.farfield import FarFieldOptions

    mw = engine.example_hull("modified-wigley")
    lam = np.round(np.arange(0.3, 3.0001, 0.05), 3)
    res = engine.solve_strip(mw, engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=lam))
    nd = _nd(steady_mod.steady_forces_all(res.kochin_inputs, res.rho))
    print("## Fig. 9-type curves: modified Wigley, Fn 0.15, β 135°, λ/L 0.3-3.0 by 0.05 (60 sections)\n")
    print("| component | method | motion | max at λ/L | max | min at λ/L | min | at λ/L 1.2 | 1.5 | 2.2 | 3.0 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    pick = [int(np.argmin(np.abs(lam - v))) for v in (1.2, 1.5, 2.2, 3.0)]
    for n, _ in NAMES:
        for c in COMBOS:
            v = nd[c][n]
            i, j = int(np.argmax(v)), int(np.argmin(v))
            print(f"| {n} | {c[0]} | {c[1]} | {lam[i]:.2f} | {v[i]:.4g} | {lam[j]:.2f} | {v[j]:.4g} | "
                  + " | ".join(f"{v[p]:.4g}" for p in pick) + " |")
    print("\nFull curves (R' = R̄/(ρgζa²B²/L), Y' likewise, N' = N̄/(ρgζa²LB)):\n")
    print("| λ/L | " + " | ".join(f"{n} {c[0]} {c[1]}" for n, _ in NAMES for c in COMBOS) + " |")
    print("|---" * (1 + 3 * len(COMBOS)) + "|")
    for i, v in enumerate(lam):
        print(f"| {v:.2f} | " + " | ".join(f"{nd[c][n][i]:.4g}" for n, _ in NAMES for c in COMBOS) + " |")

    # convergence in quadrature points and Fourier terms
    sel = [0, 4, 10, 18, 24, 38, 54]
    res2 = engine.solve_strip(mw, engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=lam[sel]))
    ki = res2.kochin_inputs
    ref_opts = FarFieldOptions(n_theta=64, theta_phase=0.5, n_fourier=1024, panel_dk=1.0, n_gauss_panel=8,
                               k_span=640.0)
    ref = _nd(steady_mod.steady_forces_all(ki, res2.rho, ref_opts))
    variants = [("defaults", FarFieldOptions()), ("n_theta 32", FarFieldOptions(n_theta=32)),
                ("theta_phase 1", FarFieldOptions(theta_phase=1.0)), ("n_fourier 64", FarFieldOptions(n_fourier=64)),
                ("n_fourier 128", FarFieldOptions(n_fourier=128)), ("n_fourier 512", FarFieldOptions(n_fourier=512)),
                ("n_gauss_panel 6", FarFieldOptions(n_gauss_panel=6)), ("panel_dk 1", FarFieldOptions(panel_dk=1.0)),
                ("k_span 80", FarFieldOptions(k_span=80.0)), ("k_span 320", FarFieldOptions(k_span=320.0))]
    print("\n## Convergence in quadrature points and Fourier terms (λ/L " + ", ".join(f"{lam[i]:g}" for i in sel)
          + "; all four combinations)\n")
    print("Largest deviation from the reference (n_theta 64, theta_phase 0.5, n_fourier 1024, panel_dk 1, "
          "n_gauss_panel 8, k_span 640), relative to the larger of |value| and 10 % of the curve's peak:\n")
    print("| settings | R' | Y' | N' |")
    print("|---|---|---|---|")
    for label, o in variants:
        v = _nd(steady_mod.steady_forces_all(ki, res2.rho, o))
        row = []
        for n, _ in NAMES:
            dev = max(float(np.max(np.abs(v[c][n] - ref[c][n]) / np.maximum(np.abs(ref[c][n]), 0.1 * np.abs(ref[c][n]).max())))
                      for c in COMBOS)
            row.append(f"{dev:.1e}")
        print(f"| {label} | " + " | ".join(row) + " |")

    # the finite range alone: zero speed, short waves (k3 − k2 = 2K is long there)
    lam0 = [0.15, 0.2, 0.3, 0.5, 1.0]
    res0 = engine.solve_strip(mw, engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0], wavelength_ratios=lam0))
    ref0 = _nd(steady_mod.steady_forces_all(res0.kochin_inputs, res0.rho, ref_opts))
    print("\n## Convergence at zero speed (only −K < k < K: the θ-panels), β 180° and 135°, λ/L "
          + ", ".join(f"{v:g}" for v in lam0) + "\n")
    print("| settings | R' | Y' | N' |")
    print("|---|---|---|---|")
    for label, o in [("defaults", FarFieldOptions()), ("theta_phase 6", FarFieldOptions(theta_phase=6.0)),
                     ("theta_phase 1.5", FarFieldOptions(theta_phase=1.5)), ("n_theta 4", FarFieldOptions(n_theta=4))]:
        v = _nd(steady_mod.steady_forces_all(res0.kochin_inputs, res0.rho, o))
        row = []
        for n, _ in NAMES:
            dev = max(float(np.max(np.abs(v[c][n] - ref0[c][n]) / np.maximum(np.abs(ref0[c][n]), 0.1 * np.abs(ref0[c][n]).max())))
                      for c in COMBOS)
            row.append(f"{dev:.1e}")
        print(f"| {label} | " + " | ".join(row) + " |")

    # convergence in sections
    print("\n## Convergence in the number of sections (modified Wigley, β 135°, R', EXACT)\n")
    print("| Fn | λ/L | motion | treatment | 30 | 60 | 120 | 240 | last doubling |")
    print("|---|---|---|---|---|---|---|---|---|")
    treat = [("none (default)", FarFieldOptions()), ("cutoff kL 40π", FarFieldOptions(end_treatment="cutoff")),
             ("cutoff kL 80π", FarFieldOptions(end_treatment="cutoff", cutoff_kL=80 * np.pi)),
             ("taper 0.05 L", FarFieldOptions(end_treatment="taper", taper_length=0.05)),
             ("taper 0.02 L", FarFieldOptions(end_treatment="taper", taper_length=0.02))]
    lams = [0.5, 0.8, 1.2]
    vals = {}
    for nsec in (30, 60, 120, 240):
        r = engine.solve_strip(mw.with_sections(nsec), engine.Conditions(froude=[0.0, 0.15], headings_deg=135.0,
                                                                         wavelength_ratios=lams))
        for label, o in treat:
            a = steady_mod.steady_forces_all(r.kochin_inputs, r.rho, o)
            for mo in ("fixed", "free"):
                vals[(nsec, label, mo)] = a[("exact", mo)].nondim("R'").reshape(2, len(lams))
    for fi, fn in enumerate((0.0, 0.15)):
        for li, lv in enumerate(lams):
            for mo in ("fixed", "free"):
                for label, _ in treat:
                    if fn == 0.0 and label.startswith("cutoff"):
                        continue  # identical to the default at U = 0 (no semi-infinite ranges)
                    v = [vals[(n, label, mo)][fi, li] for n in (30, 60, 120, 240)]
                    print(f"| {fn} | {lv} | {mo} | {label} | " + " | ".join(f"{x:.4f}" for x in v)
                          + f" | {100 * (v[-1] / v[-2] - 1):+.1f} % |")

    # zero speed, head seas, short waves: Faltinsen's wall-reflection limit
    def f(xi, ba=0.15):
        slope = ba * (-2 * xi * (1 + 0.2 * xi**2) + 0.4 * xi * (1 - xi**2))
        return (-slope) ** 3 / (1 + slope**2)
    limit = 2 * 0.5 * 1.0 * quad(f, 0, 1)[0] / (0.3**2 / 2.0)
    lam3 = [0.5, 0.4, 0.3, 0.25, 0.2, 0.15]
    print(f"\n## Zero speed, head seas, fixed body: R' toward the wall-reflection limit {limit:.4f}\n")
    print("| λ/L | " + " | ".join(f"{v}" for v in lam3) + " |")
    print("|---" * (1 + len(lam3)) + "|")
    for nsec in (60, 120):
        r = engine.solve_strip(mw.with_sections(nsec), engine.Conditions(froude=0.0, headings_deg=180.0,
                                                                         wavelength_ratios=lam3))
        a = steady_mod.steady_forces_all(r.kochin_inputs, r.rho)
        for m in ("exact", "nsm"):
            v = a[(m, "fixed")].nondim("R'")
            print(f"| {m.upper()} {nsec} sections | " + " | ".join(f"{x:.4f}" for x in v) + " |")


def open_ends():
    """Open ends: seed 001's tails ("none") against n_fourier, the default "auto" (cut-off there), sections."""
    from seasheet.engine.farfield import FarFieldOptions

    lams = [0.3, 0.5, 1.0, 1.5]
    treat = [("none, n_fourier 64", FarFieldOptions(end_treatment="none", n_fourier=64)),
             ("none, n_fourier 256", FarFieldOptions(end_treatment="none")),
             ("none, n_fourier 1024", FarFieldOptions(end_treatment="none", n_fourier=1024)),
             ("auto (default) = cutoff kL 40π", FarFieldOptions()),
             ("auto, n_fourier 1024", FarFieldOptions(n_fourier=1024)),
             ("cutoff kL 80π", FarFieldOptions(end_treatment="cutoff", cutoff_kL=80 * np.pi))]
    for name, secs in (("s175", (20, 40, 80)), ("box", (20, 40, 80))):
        hull = engine.example_hull(name)
        print(f"\n## Open ends: {name}, Fn 0.2, β 180°, R' EXACT (sections {secs})\n")
        print("| motion | treatment | sections | " + " | ".join(f"λ/L {v}" for v in lams) + " |")
        print("|---" * (3 + len(lams)) + "|")
        rows = {}
        for nsec in secs:
            r = engine.solve_strip(hull.with_sections(nsec), engine.Conditions(froude=0.2, headings_deg=180.0,
                                                                               wavelength_ratios=lams))
            for label, o in treat:
                a = steady_mod.steady_forces_all(r.kochin_inputs, r.rho, o)
                for mo in ("fixed", "free"):
                    rows[(mo, label, nsec)] = a[("exact", mo)].nondim("R'")
        for mo in ("fixed", "free"):
            for label, _ in treat:
                for nsec in secs:
                    print(f"| {mo} | {label} | {nsec} | " + " | ".join(f"{v:.4f}" for v in rows[(mo, label, nsec)]) + " |")
    opts = engine.StripOptions(n_panels=10)
    # the steady sway force: S-175, Fn 0.3, β 110°, λ/L 0.4 (the finding's condition), against the settings
    ys = [("none, n_fourier 64", FarFieldOptions(end_treatment="none", n_fourier=64)),
          ("none, n_fourier 256", FarFieldOptions(end_treatment="none")),
          ("none, n_fourier 1024", FarFieldOptions(end_treatment="none", n_fourier=1024))]
    ys += [(f"cutoff kL {c}π" + (" (auto, default)" if c == 40 else ""),
            FarFieldOptions(end_treatment="cutoff", cutoff_kL=c * np.pi)) for c in (20, 40, 80, 160)]
    secs = (12, 40, 80)
    print("\n## Open ends: S-175, Fn 0.3, β 110°, λ/L 0.4, Y' (10 panels per section)\n")
    print("| treatment | " + " | ".join(f"NSM fixed, {n} sections" for n in secs) + " | "
          + " | ".join(f"EXACT free, {n} sections" for n in secs) + " |")
    print("|---" * (1 + 2 * len(secs)) + "|")
    runs = [engine.solve_strip(engine.example_hull("s175").with_sections(n),
                               engine.Conditions(froude=0.3, headings_deg=110.0, wavelength_ratios=0.4), opts)
            for n in secs]
    for label, o in ys:
        a = [steady_mod.steady_forces_all(r.kochin_inputs, r.rho, o) for r in runs]
        v = [x[c].nondim("Y'")[0] for c in (("nsm", "fixed"), ("exact", "free")) for x in a]
        print(f"| {label} | " + " | ".join(f"{y:.3f}" for y in v) + " |")
    # the robustness study's convergence case (docs/robustness.md --part conv): S-175 offsets, Fn 0.2, β 150°
    from pathlib import Path

    csv = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "s175_offsets.csv"
    h0 = engine.load_hull(str(csv), x_positive="aft", KG=9.55, kxx=8.331, kyy=42, kzz=42)
    c = engine.Conditions(froude=0.2, headings_deg=150.0, wavelength_ratios=[0.5, 1.0])
    print("\n## S-175 offsets (load_hull), Fn 0.2, β 150°: R at λ/L 1.0 and Y at λ/L 0.5, N/m²\n")
    print("| sections × panels | auto R 1.0 | auto Y 0.5 | none R 1.0 | none Y 0.5 |")
    print("|---|---|---|---|---|")
    for ns, npn in ((20, 12), (40, 12), (80, 12), (40, 24), (40, 48)):
        r = engine.solve_strip(h0.with_sections(ns), c, engine.StripOptions(n_panels=npn))
        o = FarFieldOptions(end_treatment="none")
        v = (r.added_resistance()[0, 0, 1], r.sway_force()[0, 0, 0], r.added_resistance(options=o)[0, 0, 1],
             r.sway_force(options=o)[0, 0, 0])
        print(f"| {ns} × {npn} | " + " | ".join(f"{x:.0f}" for x in v) + " |")
    # a condition alone and in a sweep (docs/farfield.md, "Batch independence"; tests/test_farfield_batch.py):
    # S-175 and box, 12 sections × 10 panels
    sweep = engine.Conditions(froude=[0.0, 0.15, 0.3], headings_deg=[180.0, 110.0, 30.0],
                              wavelength_ratios=[0.4, 0.9, 1.7, 3.0])
    print("\n## A condition alone and in the 36-condition sweep (12 sections × 10 panels)\n")
    print("| hull | condition | quantity | treatment | alone | in the sweep |")
    print("|---|---|---|---|---|---|")
    for name, (fi, bi, li), fn, b, lam in (("s175", (2, 1, 0), 0.3, 110.0, 0.4), ("box", (1, 2, 2), 0.15, 30.0, 1.7)):
        hull = engine.example_hull(name).with_sections(12)
        one = engine.solve_strip(hull, engine.Conditions(froude=fn, headings_deg=b, wavelength_ratios=lam), opts)
        many = engine.solve_strip(hull, sweep, opts)
        for label, o in (("none", FarFieldOptions(end_treatment="none")), ("auto (default)", None)):
            for q, m, mo in (("yaw_moment", "exact", "free"), ("sway_force", "nsm", "fixed")):
                v1 = getattr(one, q)(m, mo, options=o)[0, 0, 0]
                v2 = getattr(many, q)(m, mo, options=o)[fi, bi, li]
                print(f"| {name} | Fn {fn}, β {b:g}°, λ/L {lam} | {q} ({m}, {mo}) | {label} | {v1:.6g} | {v2:.6g} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--tables", action="store_true", help="print the tables of docs/farfield.md instead")
    ap.add_argument("--open-ends", action="store_true", help="print the open-end tables of docs/farfield.md")
    args = ap.parse_args(argv)
    if args.tables:
        tables()
        return
    if args.open_ends:
        open_ends()
        return
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, {platform.processor() or platform.machine()}, "
          f"python {platform.python_version()}, numpy {np.__version__}")
    for name, (hull, cond) in _cases().items():
        t = time.perf_counter()
        res = engine.solve_strip(hull, cond)
        t_strip = time.perf_counter() - t
        ki = res.kochin_inputs
        steady_mod.steady_forces_all(ki, res.rho)  # warm-up
        times, cpu = [], []
        for _ in range(args.repeat):
            steady_mod._CACHE.pop(ki, None)
            t, c = time.perf_counter(), time.process_time()
            out = steady_mod.steady_forces_all(ki, res.rho)
            times.append(time.perf_counter() - t)
            cpu.append(time.process_time() - c)
        n = int(np.prod(cond.shape))
        nan = int(np.sum(np.isnan(out[("exact", "free")].added_resistance)))
        neg = int(np.sum(np.asarray(ki.omega) < 0))
        print(f"{name:11s} {n:4d} conditions ({neg} with ω < 0, {nan} NaN): steady forces median {statistics.median(times):.3f} s "
              f"(min {min(times):.3f}, max {max(times):.3f}; process CPU median {statistics.median(cpu):.3f} s); "
              f"strip run {t_strip:.3f} s")


if __name__ == "__main__":
    main()
