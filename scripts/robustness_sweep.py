"""Robustness sweep of the public API on hulls, speeds and headings no issue shows (issue 10).

Runs engine.solve_strip on every hull of docs/robustness.md over Fn 0-0.4, β 0-345° by 15° and
λ/L 0.2-5, and prints what looks wrong: exceptions, NaN without a `.failures` reason, port/starboard
mirror asymmetry, negative damping or asymmetric added mass at U = 0, long-wave heave RAO, head-sea
sway/yaw, negative head-sea added resistance; then fine-λ smoothness, convergence in n_sections and
n_panels, and Froude scaling. The figures go to docs/robustness.md.

    python3 scripts/robustness_sweep.py [--quick] [--part all|hulls|smooth|conv|scale|batch]
"""

from __future__ import annotations

import argparse
import sys
import time
import traceback
import warnings
from pathlib import Path

import numpy as np

from seasheet import engine

S175 = Path(__file__).resolve().parents[1] / ".." / "shared" / "data" / "s175_offsets.csv"
SIGN = np.array([1, -1, 1, -1, 1, -1])  # port/starboard mirror: sway, roll, yaw flip


def hulls(n_sections):
    """name -> Hull, each with n_sections intervals."""
    out = {}
    for name in engine.example_hulls():
        out[f"example:{name}"] = engine.example_hull(name).with_sections(n_sections)
    # Journée's Wigley I-IV (THEORY.md "Hulls used in the checks"): L 3 m, d 0.1875 m, c2 0.2
    for tag, B, alpha in (("I", 0.3, 1.0), ("II", 0.6, 1.0), ("III", 0.3, 0.0), ("IV", 0.6, 0.0)):
        out[f"wigley-{tag}"] = engine.wigley_hull(3.0, B, 0.1875, c2=0.2, alpha=alpha, n_sections=n_sections,
                                                  kyy=0.75, kzz=0.75)
    out["wigley-classic"] = engine.wigley_hull(2.0, 0.2, 0.125, c2=0.0, alpha=0.0, n_sections=n_sections)
    out["box"] = engine.box_hull(10.0, 2.0, 0.5, n_sections=n_sections)
    # source: ../shared/data/README.md mass properties of the S-175 geometry
    out["s175-csv"] = engine.load_hull(S175, x_positive="aft", KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0,
                                       n_sections=n_sections)
    for cb in (0.5, 0.6, 0.7, 0.85):
        cw = min(0.98, 0.3 + 0.75 * cb) if cb < 0.85 else 0.93
        p = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=cb, Cw=cw, KG=6.0, kxx=5.25, kyy=25.0, kzz=25.0)
        out[f"particulars Cb {cb}"] = engine.hull_from_particulars(p, n_sections=n_sections)
    return out


def steady(r):
    return {m: getattr(r, m)() for m in ("added_resistance", "sway_force", "yaw_moment")}


def check_hull(name, hull, cond, opts):
    """Lines of findings for one hull over the big sweep."""
    lines = []
    t0 = time.perf_counter()
    with warnings.catch_warnings(record=True) as wrec:
        warnings.simplefilter("always")
        r = engine.solve_strip(hull, cond, opts)
        t_strip = time.perf_counter() - t0
        st = steady(r)
    t_all = time.perf_counter() - t0
    failed = np.zeros(cond.shape, bool)
    for idx, _reason in r.failures:
        failed[tuple(idx)] = True
    rao = r.rao("exact")
    exc = r.exciting("exact")
    heads = np.asarray(cond.headings_deg)
    stats = {"t_strip": t_strip, "t_all": t_all, "failures": len(r.failures),
             "warnings": sorted({f"{w.category.__name__}: {str(w.message)[:90]}" for w in wrec})}
    # NaN without a reason
    for key, arr in (("rao", np.isnan(rao).any(-1)), ("exciting", np.isnan(exc).any(-1)),
                     *((k, np.isnan(v)) for k, v in st.items())):
        bad = arr & ~failed
        if bad.any():
            ii = np.argwhere(bad)
            lines.append(f"NaN without a failure reason in {key}: {bad.sum()} conditions, e.g. Fn "
                         f"{cond.froude[ii[0][0]]} β {heads[ii[0][1]]} λ/L {cond.wavelength_ratios[ii[0][2]]:.3g}")
    stats["nan_steady"] = int(np.isnan(st["added_resistance"]).sum())
    # mirror symmetry β <-> 360 - β
    jm = {j: int(np.flatnonzero(np.isclose(heads, (360 - b) % 360))[0]) for j, b in enumerate(heads)
          if np.any(np.isclose(heads, (360 - b) % 360))}
    a, b = list(jm), list(jm.values())
    scale = np.nanmax(np.abs(rao), axis=(0, 1, 2))
    err = np.nanmax(np.abs(rao[:, a] - rao[:, b] * SIGN) / np.where(scale > 0, scale, 1))
    stats["mirror_rao"] = err
    if err > 1e-8:
        lines.append(f"mirror asymmetry of the RAOs: {err:.2e} of each DOF's maximum")
    for k, sgn in (("added_resistance", 1), ("sway_force", -1), ("yaw_moment", -1)):
        v = st[k]
        s = np.nanmax(np.abs(v)) or 1.0
        e = np.nanmax(np.abs(v[:, a] - sgn * v[:, b])) / s
        stats[f"mirror_{k}"] = e
        if e > 1e-8:
            lines.append(f"mirror asymmetry of {k}: {e:.2e} of its maximum")
    # U = 0: added mass symmetric, damping diagonal >= 0
    i0 = [i for i, f in enumerate(cond.froude) if f == 0.0]
    if i0:
        A = r.added_mass[i0[0]]
        Bm = r.damping[i0[0]]
        asym = np.nanmax(np.abs(A - np.swapaxes(A, -1, -2))) / np.nanmax(np.abs(A))
        stats["A_asym_U0"] = asym
        if asym > 1e-3:  # collocation BEM: symmetric to discretisation error only
            lines.append(f"added mass not symmetric at U = 0: {asym:.2e}")
        bsym = np.nanmax(np.abs(Bm - np.swapaxes(Bm, -1, -2))) / np.nanmax(np.abs(Bm))
        stats["B_asym_U0"] = bsym
        if bsym > 1e-3:
            lines.append(f"damping not symmetric at U = 0: {bsym:.2e}")
        dg = np.diagonal(Bm, axis1=-2, axis2=-1)  # (n_heading, n_wl, 6)
        dscale = np.nanmax(np.abs(dg), axis=(0, 1))
        neg = (dg < -1e-6 * np.where(dscale > 0, dscale, 1)).any(axis=(0, 1))
        stats["B_diag_min_rel_U0"] = np.nanmin(dg / np.where(dscale > 0, dscale, 1))
        if neg.any():
            lines.append(f"negative damping diagonal at U = 0 in DOFs {np.flatnonzero(neg).tolist()}")
    # long waves: heave RAO -> 1 (largest λ/L), pitch/(k0) -> |cos β|
    k_long = int(np.argmax(cond.wavelength_ratios))
    h3 = np.abs(rao[..., k_long, 2])
    stats["heave_long_range"] = (float(np.nanmin(h3)), float(np.nanmax(h3)))
    # head seas: sway, yaw zero; added resistance >= 0 (free, exact)
    j180 = np.flatnonzero(np.isclose(heads, 180.0))
    if j180.size:
        j = j180[0]
        for k in ("sway_force", "yaw_moment"):
            s = np.nanmax(np.abs(st[k])) or 1.0
            v = np.nanmax(np.abs(st[k][:, j])) / s
            stats[f"head_{k}"] = v
            if v > 1e-8:
                lines.append(f"head seas {k} not zero: {v:.2e} of its maximum")
        lat = np.nanmax(np.abs(rao[:, j][..., [1, 3, 5]]))
        stats["head_lateral_rao"] = lat
        if lat > 1e-8:
            lines.append(f"head seas lateral RAO not zero: {lat:.2e}")
        ar = st["added_resistance"][:, j]
        lam = np.asarray(cond.wavelength_ratios)
        typ = (lam >= 0.5) & (lam <= 2.0)
        amin = np.nanmin(ar[:, typ])
        stats["head_ar_min_typ"] = amin
        stats["head_ar_max"] = np.nanmax(ar)
        if amin < -1e-3 * np.nanmax(np.abs(ar)):
            ii = np.argwhere(ar[:, typ] == amin)[0]
            lines.append(f"negative head-sea added resistance {amin:.4g} N/m² at Fn {cond.froude[ii[0]]} "
                         f"λ/L {lam[typ][ii[1]]:.3g} (max {np.nanmax(ar):.4g})")
    if not np.all(np.isfinite(r.restoring)):
        lines.append("restoring not finite")
    return lines, stats


def part_hulls(quick):
    n_sec, n_pan = (12, 10) if quick else (20, 12)
    lam = np.geomspace(0.2, 5.0, 9 if quick else 25)
    cond = engine.Conditions(froude=[0.0, 0.1, 0.2, 0.3, 0.4], headings_deg=list(range(0, 360, 15)),
                             wavelength_ratios=lam)
    opts = engine.StripOptions(n_panels=n_pan)
    print(f"## hull sweep: n_sections {n_sec}, n_panels {n_pan}, shape {cond.shape}")
    for name, hull in hulls(n_sec).items():
        try:
            lines, stats = check_hull(name, hull, cond, opts)
        except Exception as exc:  # report, keep sweeping
            print(f"### {name}: EXCEPTION {type(exc).__name__}: {exc}")
            traceback.print_exc(limit=3)
            continue
        print(f"### {name}: strip {stats['t_strip']:.1f} s, with steady {stats['t_all']:.1f} s, "
              f"failures {stats['failures']}, NaN steady {stats['nan_steady']}")
        for k, v in stats.items():
            if k not in ("t_strip", "t_all", "failures", "nan_steady"):
                print(f"    {k}: {v}")
        for ln in lines:
            print(f"  - {ln}")
        sys.stdout.flush()


def part_smooth(quick):
    """Fine λ/L steps: largest jump of |RAO| and steady forces relative to the local curve."""
    lam = np.linspace(0.3, 3.0, 60 if quick else 271)
    opts = engine.StripOptions(n_panels=12)
    print(f"## smoothness on λ/L 0.3-3 in {lam.size} steps (20 sections, 12 panels)")
    cases = [("modified-wigley", fn, beta) for fn, beta in
             ((0.0, 180.0), (0.2, 180.0), (0.2, 135.0), (0.15, 135.0), (0.2, 90.0), (0.2, 45.0), (0.3, 15.0))]
    cases += [("box", 0.15, 135.0), ("s175", 0.15, 135.0), ("s175", 0.25, 180.0)]
    for hname, fn, beta in cases:
        hull = engine.example_hull(hname).with_sections(20)
        r = engine.solve_strip(hull, engine.Conditions(froude=fn, headings_deg=beta, wavelength_ratios=lam), opts)
        curves = {f"|rao{j}|": np.abs(r.rao()[0, 0, :, j]) for j in range(6)}
        for k in ("added_resistance", "sway_force", "yaw_moment"):
            curves[k] = getattr(r, k)()[0, 0]
        worst = []
        for k, y in curves.items():
            if not np.all(np.isfinite(y)):
                worst.append(f"{k}: {int(np.sum(~np.isfinite(y)))} non-finite")
                y = np.where(np.isfinite(y), y, np.nan)
            s = np.nanmax(np.abs(y))
            if not s > 1e-9:
                continue
            d2 = np.abs(y[2:] - 2 * y[1:-1] + y[:-2]) / s  # second difference over the curve's max
            i = int(np.nanargmax(d2))
            worst.append(f"{k} {np.nanmax(d2):.3f}@{lam[i + 1]:.3f}")
        print(f"{hname} Fn {fn} β {beta}: max |Δ²y|/max|y|: " + ", ".join(worst))
        sys.stdout.flush()


def part_conv(quick):
    """Convergence in n_sections and n_panels (β 150°): modified Wigley at Fn 0 and 0.2, S-175 at Fn 0.2."""
    lam = np.array([0.5, 1.0, 1.5, 2.5])
    grid = ((20, 12), (40, 12), (80, 12), (40, 24), (40, 48)) if not quick else ((20, 10), (40, 10))
    for hname, fn in (("modified-wigley", 0.2), ("modified-wigley", 0.0), ("s175", 0.2)):
        cond = engine.Conditions(froude=fn, headings_deg=150.0, wavelength_ratios=lam)
        print(f"## convergence, {hname}, Fn {fn}, β 150°, λ/L {lam.tolist()}")
        base = engine.example_hull(hname)
        for ns, npan in grid:
            r = engine.solve_strip(base.with_sections(ns), cond, engine.StripOptions(n_panels=npan))
            rao = np.abs(r.rao()[0, 0])
            k0 = 2 * np.pi / (lam * base.particulars.L)
            print(f"  sections {ns:3d} panels {npan:3d}: heave {np.round(rao[:, 2], 4).tolist()} "
                  f"pitch/k0 {np.round(rao[:, 4] / k0, 4).tolist()} roll/k0 {np.round(rao[:, 3] / k0, 3).tolist()} "
                  f"R {np.round(r.added_resistance()[0, 0], 3).tolist()} Y {np.round(r.sway_force()[0, 0], 3).tolist()}")
            sys.stdout.flush()


def part_scale(quick):
    """Froude scaling: a 2 m model and a 200 m ship of the same form give the same non-dimensional results."""
    lam = np.array([0.5, 1.0, 2.0])
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0], wavelength_ratios=lam)
    opts = engine.StripOptions(n_panels=12)
    out = {}
    for s in (1.0, 100.0):
        h = engine.wigley_hull(2.0 * s, 0.3 * s, 0.125 * s, n_sections=20, rho=1025.0)
        r = engine.solve_strip(h, cond, opts)
        L, B = h.particulars.L, h.particulars.B
        k0 = 2 * np.pi / (lam * L)
        rao = r.rao()
        nd = np.concatenate([np.abs(rao[..., :3]), np.abs(rao[..., 3:]) / k0[:, None]], axis=-1)
        rg = 1025.0 * 9.80665
        ex = r.exciting("exact")
        awl = r.waterplane_area
        eps = np.array([1, 1, 1, B / 2, L, L])
        out[s] = {"rao": nd, "phase": np.angle(rao), "exc": np.abs(ex) / (rg * awl * eps),
                  "AR": r.added_resistance() / (rg * B**2 / L), "Y": r.sway_force() / (rg * B**2 / L),
                  "N": r.yaw_moment() / (rg * B**2),
                  "A33": r.added_mass[..., 2, 2] / (1025.0 * h.hydrostatics().volume),
                  "B33": r.damping[..., 2, 2] / (1025.0 * h.hydrostatics().volume * np.sqrt(9.80665 / L))}
    print("## Froude scaling 2 m vs 200 m Wigley (c2 0.2, alpha 1): max relative difference of non-dimensional values")
    for k in out[1.0]:
        a, b = out[1.0][k], out[100.0][k]
        s = np.nanmax(np.abs(a)) or 1.0
        print(f"  {k}: {np.nanmax(np.abs(a - b)) / s:.2e}")


def part_batch(quick):
    """A condition solved alone and inside a sweep: steady forces must agree (RAOs do to round-off)."""
    F, Bt, Lm = [0.0, 0.15, 0.3], [180.0, 110.0, 30.0], [0.4, 0.9, 1.7, 3.0]
    opts = engine.StripOptions(n_panels=10)
    print("## batch vs single runs, 12 sections, 10 panels: largest relative difference")
    for name in ("modified-wigley", "box", "s175"):
        hull = engine.example_hull(name).with_sections(12)
        r = engine.solve_strip(hull, engine.Conditions(froude=F, headings_deg=Bt, wavelength_ratios=Lm), opts)
        funcs = {"rao": lambda x: x.rao(), "R exact free": lambda x: x.added_resistance(),
                 "Y nsm fixed": lambda x: x.sway_force("nsm", "fixed"), "N exact free": lambda x: x.yaw_moment()}
        big = {k: f(r) for k, f in funcs.items()}
        worst = {k: (0.0, "") for k in funcs}
        for i, f in enumerate(F):
            for j, b in enumerate(Bt):
                for k, lam in enumerate(Lm):
                    s1 = engine.solve_strip(hull, engine.Conditions(froude=f, headings_deg=b, wavelength_ratios=lam), opts)
                    for key, fn in funcs.items():
                        a, one = big[key][i, j, k], fn(s1)[0, 0, 0]
                        if not np.all(np.isfinite(a)) or np.max(np.abs(one)) < 1e-6 * np.nanmax(np.abs(big[key])):
                            continue  # NaN (listed) or round-off (head-sea Y, N)
                        rel = float(np.max(np.abs(a - one)) / max(np.max(np.abs(one)), 1e-300))
                        if rel > worst[key][0]:
                            worst[key] = (rel, f"Fn {f} β {b} λ/L {lam}")
        print(f"  {name}: " + "; ".join(f"{k} {v[0]:.2e} ({v[1]})" for k, v in worst.items()))
        sys.stdout.flush()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--part", default="all", choices=["all", "hulls", "smooth", "conv", "scale", "batch"])
    a = ap.parse_args()
    warnings.simplefilter("default")
    t0 = time.time()
    print(f"# robustness sweep {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    for part in (["scale", "conv", "smooth", "batch", "hulls"] if a.part == "all" else [a.part]):
        globals()[f"part_{part}"](a.quick)
    print(f"# total {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
