"""Parity study: seed 000's formulas against the strip engine over a set of hulls.

In the style of seed 000 Figs. 2.5, 3.4, 4.1, 4.2: each quantity in seed 000's non-dimensional form,
formula against strip, at λ/L 0.5, 0.7, 1.0, 1.5; RMS deviation per quantity and hull.
Radiation (A, B) at Fn 0 as in Figs. 2.5 and 3.4; scattering and FK at Fn 0 and 0.15 (Figs. 4.1, 4.2
use 5 kt); heads 180° and 135°, plus 90° for the beam-sea E3S (4.15) of Fig. 4.3.

Run:  python3 scripts/parity_study.py [--out docs/parity.md] [--sections 40]
Takes one to three minutes on two shared cores; not part of the tests.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import math
import platform
import time
import warnings

import numpy as np

from seasheet import engine

LAMBDAS = [0.5, 0.7, 1.0, 1.5]
QUANTITIES = ("A33", "A55", "B33", "B55", "E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch")
WATERPLANE_QUANTITIES = ("E3FK", "E5FK", "rao_heave", "rao_pitch")  # what issue 20's FK waterline changes
LONG_LAMBDAS = [2.0, 3.0, 5.0, 10.0]
LEVER_QUANTITIES = ("E5FK", "E5S", "rao_heave", "rao_pitch")  # what the lever completions of issue 20 change


def hulls(n_sections):
    out = {}
    out["modified Wigley (seed 001 Fig. 5)"] = engine.example_hull("modified-wigley").with_sections(n_sections)
    # Journée (1992) TU Delft report 0909 Wigley I-IV as THEORY.md lists them: c2 = 0.2, L 3 m, d 0.1875 m
    for name, B, alpha in (("Wigley I", 0.3, 1.0), ("Wigley II", 0.6, 1.0), ("Wigley III", 0.3, 0.0),
                           ("Wigley IV", 0.6, 0.0)):
        out[name] = engine.wigley_hull(3.0, B, 0.1875, c2=0.2, alpha=alpha, n_sections=n_sections, kyy=0.75,
                                       rho=engine.constants.RHO_FRESH, name=name)
    out["box 10 x 2 x 0.5 m"] = engine.box_hull(10.0, 2.0, 0.5, n_sections=n_sections, OG=0.25, kyy=2.5)
    out["S-175 (ITTC offsets)"] = engine.example_hull("s175")
    for cb, cw in ((0.5, 0.68), (0.6, 0.74), (0.7, 0.8), (0.85, 0.9)):
        p = engine.Particulars(L=150.0, B=24.0, d=9.0, Cb=cb, Cw=cw, xf=0.0, LCG=0.0, OG=0.0, kyy=0.25 * 150.0)
        out[f"synthesized Cb {cb:.2f} Cw {cw:.2f}"] = engine.hull_from_particulars(
            p, n_sections=n_sections, name=f"synth Cb {cb}")
    return out


def own_waterline_scattering(hull, cmp):
    """Diagnostic: (4.10), (4.11) with the hull's own waterline B̄_w(x̄)² in place of the rectangle (4.9).

    Everything else as printed (the corrections (4.12), d_e = d·C_vp, ω_e/ω): the integrals of (4.7),
    (4.8), ∫B̄_w² e^{−ik̄_l x̄} dx̄ and −∫x̄ B̄_w² e^{−ik̄_l x̄} dx̄ with x̄ from G, by Simpson's rule over the
    stations. Returns E3S/(ρgζ_aBL), E5S/(ρgζ_aBL²) in the engine convention on the comparison grid.
    """
    from scipy.integrate import simpson

    from seasheet.engine.formulas.froude_krylov import beam_factor
    from seasheet.engine.formulas.scattering import f_scattering

    p = hull.particulars
    f = cmp.formulas
    ps = hull.panels(12)
    xb = (ps.x - p.LCG) / p.L  # (n_stations,) from G
    bw2 = (2.0 * np.abs(ps.y[:, -1]) / p.B) ** 2  # waterline breadth², B̄_w²
    lam = np.asarray(f.wavelength_ratios)
    k = 2 * np.pi / (lam * p.L)  # (n_wl,)
    beta = np.deg2rad(f.headings_deg)  # (n_heading,)
    kl = k[None, :] * p.L * np.cos(beta)[:, None]  # (n_heading, n_wl)
    ph = np.exp(-1j * kl[..., None] * xb)  # (n_heading, n_wl, n_stations)
    i0 = simpson(bw2 * ph, x=xb, axis=-1)
    i1 = simpson(xb * bw2 * ph, x=xb, axis=-1)
    c0 = np.exp(-k * p.d * p.Cb / p.Cw) * beam_factor(k[None, :] * p.B * np.sin(beta)[:, None])
    fr3, fi3, fr5, fi5 = f_scattering(lam)
    pre = -(f.omega_e / f.omega) * k * p.B * c0  # (n_speed, n_heading, n_wl)
    e3 = pre * (fr3 * np.pi / 8 - 1j * fi3) * i0  # (4.7) last line with (4.12), seed frame
    e5 = pre * (1j * fi5 * np.pi / 8 + fr5) * (1j * i1)  # (4.11) with −iP·e^{−ik̄_l x̄_f} → ∫x̄B̄_w²e^{−ik̄_l x̄}dx̄
    conv = np.exp(-1j * k * p.LCG * np.cos(beta)[:, None])  # (C2)
    return e3 * conv, e5 * conv


def lever_kwargs(p):
    """The four combinations of issue 20's lever completions (docs/formulas.md (F14), (4.11')) by name."""
    lcf = p.LCG + p.xf  # lcb at the LCF: the depth deficit where the bare (F12) puts it
    return {"neither": dict(scattering_lever="printed", lcb=lcf), "(F14) only": dict(scattering_lever="printed"),
            "(4.11') only": dict(lcb=lcf), "both (default)": {}}


def lever_variants(hull, conds, cmp, mask):
    """Issue 20: relative RMS against strip of LEVER_QUANTITIES with and without the lever completions."""
    out = {}
    for label, kw in lever_kwargs(hull.particulars).items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            c = engine.compare(hull, conds, strip=cmp.strip, formulas=engine.solve_formulas(
                hull.particulars, conds, rho=hull.rho, **kw))
        out[label] = {q: (c[q].rms(mask), c[q].rms_relative(mask)) for q in LEVER_QUANTITIES}
    return out


def lever_section(rows, n_sections):
    """Issue 20: the hulls with x_f ≠ 0, with and without E5S's lever (4.11') and the deficit at the LCB (F14)."""
    out = ["## Issue 20: the lever completions (x_f ≠ 0), before and after", "",
           "Hulls of the set with the LCF away from G (x_f ≠ 0). Formulas with the defaults (waterplane 'power-law') "
           "and the four combinations of the two completions of docs/formulas.md section 6: the Froude-Krylov "
           "depth deficit at the LCB (F14) (off: `lcb` at the LCF, where (F12) puts it) and E5S's heave force at "
           "the LCF with the heave corrections (4.11') (off: `scattering_lever=\"printed\"`, (4.11) as printed). "
           "Same strip results and points as the first table; cells: RMS deviation (relative RMS).", "",
           "| hull | variant | " + " | ".join(LEVER_QUANTITIES) + " |",
           "|---|---|" + "---|" * len(LEVER_QUANTITIES)]
    heads = [180.0, 150.0, 135.0, 120.0]
    lams = LONG_LAMBDAS + [40.0]
    long_rows = []
    hs = hulls(n_sections)
    for name, _p, r in rows:
        if "levers" not in r:
            continue
        for label, vals in r["levers"].items():
            out.append(f"| {name} | {label} | " + " | ".join(f"{a:.3g} ({rel:.0%})" for a, rel in vals.values()) + " |")
        h = hs[name]
        c = engine.Conditions(froude=0.0, headings_deg=heads, wavelength_ratios=lams)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            s = engine.solve_strip(h, c)
        k = 2 * np.pi / (np.array(lams) * h.particulars.L)
        cb = np.cos(np.radians(heads))[:, None]
        cols = [("strip", s.rao()[0, :, :, 2], s.rao()[0, :, :, 4])]
        for label, kw in lever_kwargs(h.particulars).items():
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                f = engine.solve_formulas(h, c, extrapolation="hold", **kw)
            cols.append((label, f.rao_heave[0], f.rao_pitch[0]))
        for li, lam in enumerate(lams):
            cells = []
            for _label, x3, x5 in cols:
                e3 = np.abs(x3[:, li] - 1.0).max()
                e5 = (np.abs(x5[:, li] / k[li] - 1j * cb[:, 0]) / np.abs(cb[:, 0])).max()
                cells.append(f"{e3:.2%}, {e5:.2%}")
            long_rows.append(f"| {name} | {lam:g} | " + " | ".join(cells) + " |")
        labels = [lab for lab, _x3, _x5 in cols]
    out += ["", "Quasi-static limits, the check of issue 20 (Fn 0, β 120-180°, extrapolation 'hold'): max over β of "
            "abs(X3 − 1) and abs(X5/(kζ_a) − i cos β)/abs(cos β), engine frame (phase at O). A remainder of order k "
            "halves when λ/L doubles; an order-k term of the moment that does not vanish relative to X5 ~ k stays.", "",
            "| hull | λ/L | " + " | ".join(f"{lab}: X3, X5" for lab in labels) + " |",
            "|---|---|" + "---|" * len(labels)] + long_rows + [""]
    return out


def _rel_rms(fnd, snd, mask):
    dev = np.abs(fnd - snd)[mask]
    ref = np.abs(snd)[mask]
    ok = np.isfinite(dev) & np.isfinite(ref)
    return float(np.sqrt(np.mean(dev[ok] ** 2)) / np.sqrt(np.mean(ref[ok] ** 2)))


def run(n_sections):
    conds = engine.Conditions(froude=[0.0, 0.15], headings_deg=[180.0, 135.0, 90.0], wavelength_ratios=LAMBDAS)
    rows, tables, timing = [], {}, {}
    for name, hull in hulls(n_sections).items():
        t0 = time.perf_counter()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            cmp = engine.compare(hull, conds)
        timing[name] = time.perf_counter() - t0
        # issue 20: the same strip result against the formulas with seed 000's rectangle (4.9) FK ("before")
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            rect = engine.compare(hull, conds, strip=cmp.strip, formulas=engine.solve_formulas(
                hull.particulars, conds, rho=hull.rho, waterplane="rectangle"))
        fn0 = np.zeros(cmp["A33"].formula.shape, bool)
        fn0[0] = True
        not_beam = np.zeros_like(fn0)
        not_beam[:, :2] = True
        beam = ~not_beam
        r = {}
        for q in ("A33", "A55", "B33", "B55"):
            r[q] = cmp[q].rms(fn0 & not_beam), cmp[q].rms_relative(fn0 & not_beam)
        for q in ("E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch"):
            r[q] = cmp[q].rms(not_beam), cmp[q].rms_relative(not_beam)
        r["E3S_beam"] = cmp["E3S_beam"].rms(beam), cmp["E3S_beam"].rms_relative(beam)
        r["before"] = {q: (rect[q].rms(not_beam), rect[q].rms_relative(not_beam)) for q in WATERPLANE_QUANTITIES}
        r["fk_moment_scale"] = cmp.formulas.fk_moment_scale
        if hull.particulars.xf != 0.0:
            r["levers"] = lever_variants(hull, conds, cmp, not_beam)
        # empirical added resistance (formula side) against the strip's free-body EXACT value, at speed
        head = np.zeros_like(fn0)
        head[1, 0] = True  # Fn 0.15, β 180°
        oblique = np.zeros_like(fn0)
        oblique[1, :2] = True  # Fn 0.15, β 180° and 135°
        r["R_AW liu2020"] = cmp["added_resistance"].rms(oblique), cmp["added_resistance"].rms_relative(oblique)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sta = engine.compare(hull, conds, strip=cmp.strip, formulas=cmp.formulas, ar_method="stawave2")
        r["R_AW stawave2"] = sta["added_resistance"].rms(head), sta["added_resistance"].rms_relative(head)
        # the formula E3S at beam seas against strip, beside (4.15)
        r["E3S@90"] = cmp["E3S"].rms(beam), cmp["E3S"].rms_relative(beam)
        # where the scattering deviation comes from: speed (Fn 0 alone) and the rectangle (4.9)
        e3w, e5w = own_waterline_scattering(hull, cmp)
        diag = {}
        for q, own in (("E3S", e3w), ("E5S", e5w)):
            fnd, snd = cmp[q].formula_nd, cmp[q].strip_nd
            diag[q] = (_rel_rms(fnd, snd, fn0 & not_beam), _rel_rms(own, snd, fn0 & not_beam),
                       _rel_rms(fnd, snd, ~fn0 & not_beam), _rel_rms(own, snd, ~fn0 & not_beam))
        r["diag"] = diag
        p = hull.particulars
        rows.append((name, p, r))
        if name.startswith("modified Wigley"):
            tables["wigley"] = cmp
        print(f"{name:38s} {timing[name]:6.1f} s", flush=True)
    return conds, rows, tables, timing


def fmt_c(v):
    return f"{v.real:.4g}{v.imag:+.4g}i" if np.iscomplexobj(v) else f"{float(v):.4g}"


def long_waves(n_sections):
    """Issue 20: |X3| and |X5|/k, formula (both waterplanes, both extrapolations) against strip, λ/L 2-10."""
    lams = np.array(LONG_LAMBDAS)
    c = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=lams)
    out = ["## Long waves: the formula RAO against strip (outside the fitted ranges)", "",
           f"Fn 0, β 180°, λ/L {', '.join(f'{v:g}' for v in lams)}; strip with the default StripOptions and the "
           f"hulls of the table above ({n_sections} sections). Magnitudes abs(X3)/ζ_a and abs(X5)/(kζ_a) (both → 1 in long "
           "waves). Formula columns: FK waterline 'rectangle' (4.9) or 'power-law' (2.4) (the default since issue "
           "20), each with extrapolation 'seed' (the corrections as printed, the default) or 'hold' (held at the ends "
           "of their fitted ranges, docs/formulas.md section 8).", "",
           "| hull | quantity | λ/L | strip | rectangle, seed | rectangle, hold | power-law, seed | power-law, hold |",
           "|---|---|---|---|---|---|---|---|"]
    hs = hulls(n_sections)
    for name in ("modified Wigley (seed 001 Fig. 5)", "S-175 (ITTC offsets)", "synthesized Cb 0.70 Cw 0.80",
                 "box 10 x 2 x 0.5 m"):
        h = hs[name]
        s = engine.solve_strip(h, c)
        k = 2 * np.pi / (lams * h.particulars.L)
        cols = [(np.abs(s.rao()[0, 0, :, 2]), np.abs(s.rao()[0, 0, :, 4]) / k)]
        for wp in ("rectangle", "power-law"):
            for ex in ("seed", "hold"):
                with warnings.catch_warnings():
                    warnings.simplefilter("ignore")
                    f = engine.solve_formulas(h, c, extrapolation=ex, waterplane=wp)
                cols.append((np.abs(f.rao_heave[0, 0]), np.abs(f.rao_pitch[0, 0]) / k))
        for qi, q in enumerate(("abs(X3)/ζ_a", "abs(X5)/(kζ_a)")):
            for li, lam in enumerate(lams):
                out.append(f"| {name} | {q} | {lam:g} | " + " | ".join(f"{col[qi][li]:.3f}" for col in cols) + " |")
    return out + [""]


def waterplane_section(rows):
    """Issue 20: E3FK, E5FK and the RAOs with the rectangle (4.9) FK (before) and the power-law (2.4) (after)."""
    out = ["## Issue 20: the Froude-Krylov waterline, before and after", "",
           "The same strip results and points as the first table (β 180° and 135°, Fn 0 and 0.15, λ/L 0.5-1.5); "
           "formulas with `waterplane=\"rectangle\"` (seed 000's (4.9), the first version: before) and the default "
           "`waterplane=\"power-law\"` (the waterline (2.4) with the moment scaled by s = ∇·GM_L/I_L, "
           "docs/formulas.md (F7)-(F13): after). E3S and E5S are the same in both (the rectangle (4.9) as printed). "
           "Cells: RMS deviation (relative RMS).", "",
           "| hull | s | " + " | ".join(f"{q} before | {q} after" for q in WATERPLANE_QUANTITIES) + " |",
           "|---|---|" + "---|---|" * len(WATERPLANE_QUANTITIES)]
    med_b = {q: [] for q in WATERPLANE_QUANTITIES}
    med_a = {q: [] for q in WATERPLANE_QUANTITIES}
    for name, _p, r in rows:
        cells = []
        for q in WATERPLANE_QUANTITIES:
            (ab, rb), (aa, ra) = r["before"][q], r[q]
            med_b[q].append(rb)
            med_a[q].append(ra)
            cells += [f"{ab:.3g} ({rb:.0%})", f"{aa:.3g} ({ra:.0%})"]
        out.append(f"| {name} | {r['fk_moment_scale']:.3f} | " + " | ".join(cells) + " |")
    out.append("| median relative RMS | | " + " | ".join(
        f"{float(np.median(med_b[q])):.0%} | {float(np.median(med_a[q])):.0%}" for q in WATERPLANE_QUANTITIES) + " |")
    out += ["", "Pooled RMS of the non-dimensional deviations over all hulls and points, before → after: "
            + "; ".join(f"{q} {float(np.sqrt(np.mean(np.square([r['before'][q][0] for _, _, r in rows])))):.3g} → "
                        f"{float(np.sqrt(np.mean(np.square([r[q][0] for _, _, r in rows])))):.3g}"
                        for q in WATERPLANE_QUANTITIES) + ".", ""]
    return out


def review(rows, tables):
    """The review of issue 6 (second pass): which deviations are the formulas' own, with this run's numbers."""
    byname = {name: r for name, _, r in rows}
    med = {q: [float(np.median([r["diag"][q][j] for _, _, r in rows])) for j in range(4)] for q in ("E3S", "E5S")}
    rel = {q: {name: r[q][1] for name, r in byname.items()} for q in ("A33", "A55", "B55")}
    out = ["## Review of the largest deviations (issue 6, second pass)", "",
           "Every closed form was re-derived from seed 000 and checked against the code equation by equation "
           "(letters k = ω²/g and K = ω_e²/g, lengths, C_vp and d_e = d·C_vp^n, the f-corrections' arguments, "
           "(4.12) in the wave's λ/L, the phase e^{−ik̄_l x̄_f} at G, the frame conversion (C2)); no transcription, "
           "sign, phase-reference, heading or frame error was found. Against the strip engine in long waves "
           "(λ/L 2-4, box and Wigley, 12 panels) the signs and phases of E3FK, E5FK, E3S, E5S and the RAOs agree; "
           "the box FK agrees to round-off, also with G off midship (which checks (C2)). The RAO magnitudes do not "
           "agree there: beyond the fitted range f_A33 (2.9) grows like (2π/KL)², so ω_e²A33 grows like 1/K and the "
           "formula heave RAO of the box reaches 1.69 at λ/L 4 (strip 0.92, the long-wave limit 1); this is "
           "extrapolation of the seed's fit (RangeWarning), not a transcription error. One defect was found "
           "and fixed in the derived RAO (below). The deviations that remain are the formulas' own:", "",
           f"- **E5S** (median {float(np.median([r['E5S'][1] for r in byname.values()])):.0%}). Seed 000 itself says "
           "its pitch scattering formula is the least accurate of its components (text after (4.12), conclusion 5: "
           "'pitch accuracy is somewhat lower', scattering is 'the bottleneck'). Three causes, measured in the "
           f"table above: (i) speed: at Fn 0 the median is {med['E5S'][0]:.0%}, at Fn 0.15 {med['E5S'][2]:.0%}; "
           "seed 000 keeps only ω_e/ω of the speed (fitted at 5 kt, Fn ≈ 0.06), whereas the strip moment carries "
           "the U/(iω) terms of seed 001 (which reproduces Fig. 6 at Fn 0.15); (ii) the rectangle (4.9): with the "
           f"hull's own waterline in (4.8) the Fn 0 median falls to {med['E5S'][1]:.0%}; the rectangle of length "
           "C_w·L has sharp ends, so its moment integral is 1.3-1.4 times the real waterline's at λ/L 1-1.5 "
           "(modified Wigley: 0.105 against 0.074 at λ/L 1); (iii) the fitted f_Im[ES5] = 0.52λ/L + 0.56 (1.08 at "
           "λ/L 1) scales the added-mass part; strip theory's sectional added mass on these fine hulls is about "
           "0.7 of the π/8·B_w² that (4.6) assumes, hence the imaginary part (the added-mass part: with "
           "∫x̄B̄_w²e^{−ik̄_l x̄}dx̄ = −iP the roles of real and imaginary parts swap between (4.10) and (4.11)) "
           "is about twice the strip value, of which the rectangle is a factor 1.4. The formula (4.11) as printed "
           "follows from the first line of (4.8), E5 = −∫x̄ f3 dx̄ (the middle and last lines of (4.8) carry "
           "a factor −i and a sign of typesetting); the f of (4.12) are attached as printed, f_Re to the "
           "damping (real) term and f_Im to the added-mass (imaginary) term, which matches the pattern of "
           "(4.10) (added-mass part ≈ 1, damping part ≈ 0.3-0.4). The 'about twice' is therefore genuine, not a "
           "missed factor.",
           f"- **E3S** (median {float(np.median([r['E3S'][1] for r in byname.values()])):.0%}): the same causes; "
           f"Fn 0 {med['E3S'][0]:.0%} ({med['E3S'][1]:.0%} with the own waterline), Fn 0.15 {med['E3S'][2]:.0%}. "
           "The rectangle puts a zero of E3S at λ/L = C_w in head seas (0.69 for the Wigleys, inside the fitted "
           "range), which strip theory does not have.",
           "- **A33, A55** (medians "
           f"{float(np.median(list(rel['A33'].values()))):.0%}, {float(np.median(list(rel['A55'].values()))):.0%}): "
           "(2.7)-(2.10) know the hull only through C_w and d/L (the section shape enters only via d/L, as the "
           "seed states after (2.10)); Wigley I and III have the same C_w, d/L and therefore the same formula "
           f"A33, while strip theory gives III thinner sections: {rel['A33']['Wigley I']:.0%} against "
           f"{rel['A33']['Wigley III']:.0%}. The full hulls the formulas were fitted for do best (box "
           f"{rel['A33']['box 10 x 2 x 0.5 m']:.0%}, synthesized C_b 0.85 "
           f"{rel['A33']['synthesized Cb 0.85 Cw 0.90']:.0%}, S-175 {rel['A33']['S-175 (ITTC offsets)']:.0%}). "
           "Seed 000 fits against a 3D panel code, strip theory has no 3D end effects; the seed's scatter "
           "(Fig. 2.5) is not legible in our copy, so 'practical accuracy' cannot be quantified further. No "
           "transcription error: (2.9), (2.10) are checked by hand in tests/test_formulas_radiation.py.",
           "- **B55** at λ/L 1.5 is about half the strip value: f_B55 (3.11) = 0.55 there, seed 000's 3D "
           "correction (pitch damping falls below strip theory's in long waves); genuine.",
           "",
           "The fix: the formula RAO now carries the heave-pitch radiation coupling A35 = A53 = −x_f·A33, "
           "B35 = B53 = −x_f·B33 (docs/formulas.md (M4)). The first version kept the restoring coupling "
           "C35 = −ρgA_W x_f and the LCF-centred exciting moments but set A35 = B35 = 0, so the heave inertia "
           "and damping acted at G. Only the S-175 of this set has x_f ≠ 0 (−4.36 m): its RAO deviations went "
           "from rao_heave 0.256 (42 %) and rao_pitch 0.219 (39 %) before the fix (run of 08:30 UTC) to 0.21 (34 %) "
           "and 0.163 (29 %) with the same strip results (the hulls with x_f = 0 are unchanged by it). The strip "
           "engine's immersed-end terms (end_terms 'include', its default since commit 84c9a5d) have since moved "
           "the box and S-175 columns slightly; the table is with them. The signed encounter frequency (region "
           "III, docs/formulas.md (C1)) does not touch this study's points (none is in region III), and the study "
           "uses the default extrapolation='seed' (the corrections as printed). On a box with G "
           "0.1 L forward of midship the heave RAO deviation from strip at λ/L 1.5-2 fell from 0.41-0.51 to "
           "0.10-0.11 (tests/test_formulas_rao.py).", ""]
    return out


def write(out, conds, rows, tables, timing, n_sections, elapsed):
    cols = ("A33", "A55", "B33", "B55", "E3S", "E5S", "E3FK", "E5FK", "rao_heave", "rao_pitch", "E3S_beam", "E3S@90",
            "R_AW stawave2", "R_AW liu2020")
    lines = [
        "# Parity study: seed 000's formulas against the strip engine",
        "",
        f"Recorded {_dt.datetime.now(_dt.UTC):%Y-%m-%d %H:%M} UTC by `python3 scripts/parity_study.py` "
        f"(Python {platform.python_version()}, numpy {np.__version__}, {platform.machine()}, 2 shared cores; "
        f"{elapsed:.0f} s in all). Strip: `engine.solve_strip`, default StripOptions (end_terms 'include': immersed "
        f"end walls and transom terms), {n_sections} sections for the "
        "analytic and synthesized hulls (the S-175 keeps its offsets' stations); formulas: `engine.solve_formulas` "
        "on each hull's `particulars` with its defaults (extrapolation 'seed', waterplane 'power-law' since "
        "issue 20; the section 'Issue 20' below has the rectangle (4.9) beside it).",
        "",
        "Conventions: SI, engine axes, about G, per unit wave amplitude. Deviations are taken in seed 000's "
        "non-dimensional forms: K·A33/(ρBL), K·A55/(ρBL³), K·B33/(ρBLω_e), K·B55/(ρBL³ω_e), E3/(ρgζ_aBL), "
        "E5/(ρgζ_aBL²); heave RAO X3/ζ_a, pitch X5/(k0ζ_a). Each cell: RMS of |formula − strip| over the points "
        "(RMS relative to the RMS strip magnitude in brackets).",
        "",
        "Points: λ/L 0.5, 0.7, 1.0, 1.5. A and B: Fn 0, β 180° and 135° (seed 000 Figs. 2.5, 3.4 are at 0 kt). "
        "E, FK and RAO: Fn 0 and 0.15, β 180° and 135° (Figs. 4.1, 4.2 use 5 kt). "
        "E3S_beam: (4.15) fed by the strip A33, B33 against the strip E3S at β 90°, Fn 0 and 0.15 (Fig. 4.3); "
        "E3S@90: the all-heading formula (4.10) at β 90° against strip. "
        "R_AW: the empirical added resistance R_AW/(ρgζ_a²B²/L) against the strip's free-body EXACT value "
        "(seed 001 (146)-(151)) at Fn 0.15: STAwave-2 at β 180°, Liu & Papanikolaou (2020) at β 180° and 135° "
        "(outside their stated ranges for the model-scale hulls, L < 75 m: indicative only).",
        "",
        "| hull | Cb | Cw | " + " | ".join(cols) + " |",
        "|---|---|---|" + "---|" * len(cols),
    ]
    allr = {c: [] for c in cols}
    for name, p, r in rows:
        cells = []
        for c in cols:
            a, rel = r[c]
            allr[c].append(rel)
            cells.append(f"{a:.3g} ({rel:.0%})" if math.isfinite(a) else "-")
        lines.append(f"| {name} | {p.Cb:.3f} | {p.Cw:.3f} | " + " | ".join(cells) + " |")
    med = {c: float(np.nanmedian(allr[c])) for c in cols}
    lines.append("| median relative RMS | | | " + " | ".join(f"{med[c]:.0%}" for c in cols) + " |")
    order = sorted(med, key=med.get)
    lines += ["", "Quantities from best to worst by the median relative RMS over the hulls: "
              + ", ".join(f"{c} {med[c]:.0%}" for c in order) + "."]
    lines += [""] + waterplane_section(rows)
    lines += lever_section(rows, n_sections)
    lines += ["### Where the scattering deviation comes from", "",
              "Relative RMS of E3S and E5S (β 180° and 135°) split by speed, for the formula as printed and for "
              "the same formula with the hull's own waterline B̄_w(x̄)² integrated in (4.7), (4.8) instead of the "
              "rectangle (4.9) (`own_waterline_scattering` in the script; the (4.12) corrections, d_e and ω_e/ω "
              "unchanged). Seed 000 fitted (4.12) at 5 kt (Fn ≈ 0.06 for its ships); Fn 0.15 is well beyond "
              "its low-Froude assumption, and the strip's speed terms (seed 001 (64)-(82)) are not in the formula.",
              "",
              "| hull | E3S Fn 0 | E3S Fn 0 own waterline | E3S Fn 0.15 | E3S Fn 0.15 own waterline "
              "| E5S Fn 0 | E5S Fn 0 own waterline | E5S Fn 0.15 | E5S Fn 0.15 own waterline |",
              "|---|---|---|---|---|---|---|---|---|"]
    dcols = {q: [[] for _ in range(4)] for q in ("E3S", "E5S")}
    for name, _p, r in rows:
        cells = []
        for q in ("E3S", "E5S"):
            for j, v in enumerate(r["diag"][q]):
                dcols[q][j].append(v)
                cells.append(f"{v:.0%}")
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines.append("| median | " + " | ".join(f"{float(np.median(dcols[q][j])):.0%}" for q in ("E3S", "E5S")
                                           for j in range(4)) + " |")
    lines += ["", "Strip + formula time per hull (s): " + ", ".join(f"{k} {v:.1f}" for k, v in timing.items()), ""]
    cmp = tables.get("wigley")
    if cmp is not None:
        lines += ["## Modified Wigley, Fn 0.15, β 180°: formula and strip side by side", ""]
        names = ("A33", "A55", "B33", "B55", "E3S", "E5S")
        lines.append("| λ/L | " + " | ".join(f"{n} formula | {n} strip" for n in names) + " |")
        lines.append("|---|" + "---|" * (2 * len(names)))
        for iw, lam in enumerate(LAMBDAS):
            cells = []
            for n in names:
                q = cmp[n]
                cells += [fmt_c(q.formula[1, 0, iw]), fmt_c(q.strip[1, 0, iw])]
            lines.append(f"| {lam:g} | " + " | ".join(cells) + " |")
        lines += ["", "Units: A33 kg, A55 kg·m², B33 kg/s, B55 kg·m²/s, E3S N/m, E5S N·m/m (per metre of wave "
                  "amplitude), ρ = 1000 kg/m³ (Fig. 5 model), engine convention (phase at O, z down).", ""]
        lines.append("Non-dimensional (seed 000's forms), same points:")
        lines.append("")
        lines.append("| λ/L | " + " | ".join(f"{cmp[n].nondim_label} formula | strip" for n in names) + " |")
        lines.append("|---|" + "---|" * (2 * len(names)))
        for iw, lam in enumerate(LAMBDAS):
            cells = []
            for n in names:
                q = cmp[n]
                cells += [fmt_c(q.formula_nd[1, 0, iw]), fmt_c(q.strip_nd[1, 0, iw])]
            lines.append(f"| {lam:g} | " + " | ".join(cells) + " |")
        lines.append("")
        lines.append("Formula-side notes for this hull: " + "; ".join(cmp.notes[:6]))
        lines.append("")
        lines += long_waves(n_sections)
        lines += review(rows, tables)
    with open(out, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines))
    print(f"wrote {out}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="docs/parity.md")
    ap.add_argument("--sections", type=int, default=40)
    args = ap.parse_args()
    t0 = time.perf_counter()
    conds, rows, tables, timing = run(args.sections)
    write(args.out, conds, rows, tables, timing, args.sections, time.perf_counter() - t0)


if __name__ == "__main__":
    main()
