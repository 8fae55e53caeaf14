"""Robustness of the public API on hulls, speeds and headings no issue shows (issue 10, item 3).

Fast checks only (coarse sections and panels); the full sweep is scripts/robustness_sweep.py with its
figures in docs/robustness.md. Each check is an exact symmetry or scaling law, so its tolerance is
round-off unless a comment says otherwise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from seasheet import engine

OPTS = engine.StripOptions(n_panels=10)
MIRROR = np.array([1, -1, 1, -1, 1, -1])  # port/starboard: sway, roll, yaw flip sign
FORE_AFT = np.array([-1, 1, 1, 1, -1, -1])  # bow/stern: surge, pitch, yaw flip sign


def _hulls():
    """The hull families of docs/robustness.md, coarse (12 sections)."""
    yield "modified-wigley", engine.example_hull("modified-wigley").with_sections(12)
    # Journée's Wigley II (B 0.6) and III (alpha 0), source: THEORY.md "Hulls used in the checks"
    yield "wigley-II", engine.wigley_hull(3.0, 0.6, 0.1875, c2=0.2, alpha=1.0, n_sections=12, kyy=0.75, kzz=0.75)
    yield "wigley-III", engine.wigley_hull(3.0, 0.3, 0.1875, c2=0.2, alpha=0.0, n_sections=12, kyy=0.75, kzz=0.75)
    yield "wigley-classic", engine.wigley_hull(2.0, 0.2, 0.125, c2=0.0, alpha=0.0, n_sections=12)
    yield "box", engine.box_hull(10.0, 2.0, 0.5, n_sections=12)
    yield "s175", engine.example_hull("s175").with_sections(12)
    for cb, cw in ((0.5, 0.68), (0.85, 0.93)):
        p = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=cb, Cw=cw, KG=6.0, kxx=5.25, kyy=25.0, kzz=25.0)
        yield f"particulars-Cb{cb}", engine.hull_from_particulars(p, n_sections=12)


HULLS = dict(_hulls())


@pytest.fixture(scope="module", params=list(HULLS))
def hull_run(request):
    hull = HULLS[request.param]
    cond = engine.Conditions(froude=[0.0, 0.25], headings_deg=[0.0, 90.0, 135.0, 180.0, 225.0, 270.0],
                             wavelength_ratios=[0.4, 1.0, 5.0])
    return request.param, hull, cond, engine.solve_strip(hull, cond, OPTS)


def test_every_hull_runs_finite_or_with_a_reason(hull_run):
    name, hull, cond, r = hull_run
    failed = np.zeros(cond.shape, bool)
    for idx, reason in r.failures:
        assert isinstance(reason, str) and reason
        failed[tuple(idx)] = True
    for arr in (r.rao(), r.exciting("exact"), r.exciting("nsm"), r.exciting("stf"), r.froude_krylov):
        assert np.all(np.isfinite(arr[~failed])), name
    assert np.all(np.isfinite(r.added_mass[~failed])) and np.all(np.isfinite(r.damping[~failed]))
    assert np.all(np.isfinite(r.restoring))


def test_port_starboard_mirror(hull_run):
    # β and 360° − β see mirror-image waves: sway, roll, yaw flip; steady sway force and yaw moment flip
    name, hull, cond, r = hull_run
    b = np.asarray(cond.headings_deg)
    j = [int(np.flatnonzero(np.isclose(b, (360.0 - x) % 360.0))[0]) for x in b]
    rao = r.rao()
    scale = np.abs(rao).max(axis=(0, 1, 2))
    np.testing.assert_allclose(rao[:, j] * MIRROR, rao, atol=1e-9 * scale.max(), err_msg=name)
    ex = r.exciting("exact")
    np.testing.assert_allclose(ex[:, j] * MIRROR, ex, atol=1e-9 * np.abs(ex).max(), err_msg=name)
    for fun, sign in ((r.added_resistance, 1), (r.sway_force, -1), (r.yaw_moment, -1)):
        v = fun()
        ok = np.isfinite(v) & np.isfinite(v[:, j])
        s = np.nanmax(np.abs(v))
        np.testing.assert_allclose((sign * v[:, j])[ok], v[ok], atol=1e-9 * s, err_msg=f"{name} {fun.__name__}")


def test_zero_speed_damping_and_symmetry(hull_run):
    name, hull, cond, r = hull_run
    A, B = r.added_mass[0], r.damping[0]  # Fn = 0
    # constant-panel collocation is symmetric only to discretisation error (sweep: ≤ 4e-4 at 10-12 panels)
    np.testing.assert_allclose(A, np.swapaxes(A, -1, -2), atol=1e-3 * np.abs(A).max(), err_msg=name)
    np.testing.assert_allclose(B, np.swapaxes(B, -1, -2), atol=1e-3 * np.abs(B).max(), err_msg=name)
    assert np.all(np.diagonal(B, axis1=-2, axis2=-1) >= -1e-9 * np.abs(B).max()), name


def test_long_waves_and_head_seas(hull_run):
    name, hull, cond, r = hull_run
    rao = r.rao()
    # source: THEORY.md identities: heave RAO → 1 in long waves. λ/L = 5 is not infinite and in following
    # seas at speed the encounter frequency drops (ω/ω0 ≈ 0.7 here), so up to 10 % off; the sweep finds
    # 0.90-1.06 over Fn 0-0.4 and all headings
    np.testing.assert_allclose(np.abs(rao[..., 2, 2]), 1.0, atol=0.1, err_msg=name)
    j = cond.headings_deg.index(180.0)
    np.testing.assert_allclose(rao[:, j][..., [1, 3, 5]], 0.0, atol=1e-9)
    s = np.nanmax(np.abs(r.added_resistance()))
    np.testing.assert_allclose(r.sway_force()[:, j], 0.0, atol=1e-9 * s)
    np.testing.assert_allclose(r.yaw_moment()[:, j], 0.0, atol=1e-9 * s * hull.particulars.L)
    assert np.all(r.added_resistance("exact", "free")[:, j, :2] > 0), name  # λ/L 0.4 and 1.0


def test_negative_and_wrapped_headings_are_the_same_waves():
    hull = HULLS["s175"]
    c = engine.Conditions(froude=0.2, headings_deg=[-45.0, 315.0, 0.0, 360.0, -180.0, 180.0],
                          wavelength_ratios=[0.7, 1.3])
    r = engine.solve_strip(hull, c, OPTS)
    rao = r.rao()
    for a, b in ((0, 1), (2, 3), (4, 5)):
        np.testing.assert_allclose(rao[:, a], rao[:, b], rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(r.added_resistance()[:, a], r.added_resistance()[:, b], rtol=1e-9)


def test_fore_aft_symmetric_hull_at_zero_speed():
    # the modified Wigley is symmetric in x: at U = 0 heading β equals 180° − β with surge, pitch, yaw
    # flipped; the added resistance flips sign, the sway force keeps it, the yaw moment flips
    hull = HULLS["modified-wigley"]
    b = np.array([0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0])
    r = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=b, wavelength_ratios=[0.4, 1.0, 2.0]),
                           OPTS)
    rao = r.rao()
    np.testing.assert_allclose(rao[:, ::-1] * FORE_AFT, rao, atol=1e-12 * np.abs(rao).max())
    for mo in ("free", "fixed"):
        R, Y, N = r.added_resistance("exact", mo), r.sway_force("exact", mo), r.yaw_moment("exact", mo)
        np.testing.assert_allclose(-R[:, ::-1], R, atol=1e-9 * np.abs(R).max())
        np.testing.assert_allclose(Y[:, ::-1], Y, atol=1e-9 * np.abs(Y).max())
        np.testing.assert_allclose(-N[:, ::-1], N, atol=1e-9 * np.abs(N).max())


def test_froude_scaling_model_and_ship_agree():
    # a 2 m model and a 200 m ship of one form at equal Fn, β, λ/L: every non-dimensional result is equal
    lam = np.array([0.5, 1.0, 2.0])
    c = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0], wavelength_ratios=lam)
    nd = []
    for s in (1.0, 100.0):
        h = engine.wigley_hull(2.0 * s, 0.3 * s, 0.125 * s, n_sections=12)
        r = engine.solve_strip(h, c, OPTS)
        L, B, vol = h.particulars.L, h.particulars.B, h.hydrostatics().volume
        k0 = 2 * np.pi / (lam * L)
        rg = r.rho * r.g
        rao = r.rao()
        nd.append({
            "rao_t": rao[..., :3], "rao_r": rao[..., 3:] / k0[:, None],
            "exc": r.exciting("exact") / (rg * r.waterplane_area * np.array([1, 1, 1, B / 2, L, L])),
            "A33": r.added_mass[..., 2, 2] / (r.rho * vol),
            "B33": r.damping[..., 2, 2] / (r.rho * vol * np.sqrt(r.g / L)),
            "A55": r.added_mass[..., 4, 4] / (r.rho * vol * L**2),
            "R": r.added_resistance() / (rg * B**2 / L), "Y": r.sway_force() / (rg * B**2 / L),
            "N": r.yaw_moment() / (rg * B**2), "omega_e": r.omega_e * np.sqrt(L / r.g)})
    for k in nd[0]:
        a, b = nd[0][k], nd[1][k]
        np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-12 * np.abs(a).max(), err_msg=k)


def test_discretisation_convergence_of_motions():
    # doubling sections or panels moves heave and pitch RAOs by well under 1 % (sweep: ≤ 0.2 %)
    base = engine.example_hull("modified-wigley")
    c = engine.Conditions(froude=0.2, headings_deg=150.0, wavelength_ratios=[0.8, 1.2, 2.0])
    runs = {}
    for ns, npan in ((12, 10), (24, 10), (12, 20)):
        r = engine.solve_strip(base.with_sections(ns), c, engine.StripOptions(n_panels=npan))
        runs[ns, npan] = np.abs(r.rao()[0, 0][:, [2, 4]])
    ref = runs[12, 10]
    for key in ((24, 10), (12, 20)):
        np.testing.assert_allclose(runs[key], ref, rtol=0.01, err_msg=str(key))


def test_smooth_on_fine_wavelength_steps():
    # no jumps across the irregular-frequency switch or the τ = 1/4 change of ranges: second differences
    # on Δ(λ/L) = 0.02 stay small against each curve's maximum (sweep: ≤ 0.03 away from resonances)
    hull = HULLS["modified-wigley"]
    lam = np.linspace(0.3, 1.5, 61)
    r = engine.solve_strip(hull, engine.Conditions(froude=0.2, headings_deg=180.0, wavelength_ratios=lam), OPTS)
    curves = [np.abs(r.rao()[0, 0, :, 2]), np.abs(r.rao()[0, 0, :, 4]), r.added_resistance()[0, 0]]
    for y in curves:
        assert np.all(np.isfinite(y))
        d2 = np.abs(y[2:] - 2 * y[1:-1] + y[:-2]) / np.abs(y).max()
        assert d2.max() < 0.05, (lam[1 + int(np.argmax(d2))], d2.max())


def test_zero_encounter_frequency_is_a_named_failure():
    # ω = ω0 − k0 U cos β = 0 at λ/L = 2π Fn² cos²β (seed 001 (N.4)); listed in .failures, not a crash
    hull = HULLS["modified-wigley"]
    lam = 2 * math.pi * 0.2**2
    r = engine.solve_strip(hull, engine.Conditions(froude=0.2, headings_deg=0.0, wavelength_ratios=[lam, 1.0]), OPTS)
    for i, reason in r.failures:
        assert isinstance(i, tuple) and len(i) == 3 and all(isinstance(v, int) for v in i)
        assert isinstance(reason, str) and reason
    idx = [i for i, _ in r.failures]
    assert (0, 0, 0) in idx and (0, 0, 1) not in idx
    assert np.all(np.isfinite(r.rao()[0, 0, 1]))


def test_following_seas_steady_forces_finite_or_listed():
    # following seas at speed: ω ≤ 0 (Note 1 region III) at λ/L 0.2-0.5 and τ = 1/4 exactly; API.md:
    # `.failures` lists every condition the motions leave NaN, and each SteadyResult those its forces leave NaN
    hull = HULLS["modified-wigley"]
    tau_quarter = 8 * math.pi * 0.3**2  # following seas: τ = Uω/g = 1/4 exactly at λ/L = 8π Fn²
    c = engine.Conditions(froude=0.3, headings_deg=[0.0, 30.0], wavelength_ratios=[0.2, 0.3, 0.5, 1.0, tau_quarter])
    r = engine.solve_strip(hull, c, OPTS)
    values = [fun() for fun in (r.added_resistance, r.sway_force, r.yaw_moment)]
    failed = np.zeros(c.shape, bool)
    for i, reason in r.failures + list(r.steady().failures):
        assert isinstance(reason, str) and reason
        failed[tuple(i)] = True
    # τ = 1/4 exactly is singular in (146)-(148): NaN and listed, or a finite limit
    assert failed[0, 0, 4] or all(np.isfinite(v[0, 0, 4]) for v in values)
    for v in values:
        assert np.all(np.isfinite(v[~failed]))
    assert np.all(np.isfinite(r.rao()))  # the motions are solved there


def test_hull_section_spacing_is_kept():
    base = engine.example_hull("modified-wigley")
    c = engine.Conditions(froude=0.2, headings_deg=150.0, wavelength_ratios=[0.5, 1.0])
    ru = engine.solve_strip(base.with_sections(12), c)
    rc = engine.solve_strip(base.with_sections(12, "cosine"), c)
    assert np.abs(rc.rao() - ru.rao()).max() > 1e-6


def test_box_froude_krylov_heave_and_restoring_closed_forms():
    # independent closed forms for a box L × B × d (bottom only carries heave):
    # F3 = ρ g e^{−k0 d} ∫∫ e^{i k0 (x cos β − y sin β)} dx dy = ρ g L B e^{−k0 d} sinc(k0 L cosβ/2) sinc(k0 B sinβ/2),
    # real and positive (z down) in long waves with seed 001's phase reference (elevation positive down);
    # C33 = ρ g A_W, C44 = ρ g ∇ GM, C55 = ρ g ∇ GM_L, seed 001 (83)-(88)
    L, B, d = 10.0, 2.0, 0.5
    h = engine.box_hull(L, B, d, n_sections=40)
    lam = np.array([0.3, 0.7, 1.5, 20.0])
    beta = np.array([180.0, 135.0, 90.0])
    r = engine.solve_strip(h, engine.Conditions(froude=0.0, headings_deg=beta, wavelength_ratios=lam), OPTS)
    k = 2 * np.pi / (lam * L)
    cb, sb = np.cos(np.radians(beta))[:, None], np.sin(np.radians(beta))[:, None]
    rg = r.rho * r.g
    f3 = rg * L * B * np.exp(-k * d) * np.sinc(k * L * cb / (2 * np.pi)) * np.sinc(k * B * sb / (2 * np.pi))
    # 40 Simpson intervals integrate e^{ik0x} to ~1e-5 of ρ g A_W at λ/L 0.3
    np.testing.assert_allclose(r.froude_krylov[0, :, :, 2], f3, atol=5e-5 * rg * L * B)
    hs, P = h.hydrostatics(), h.particulars
    C = r.restoring
    assert C[2, 2] == pytest.approx(rg * hs.waterplane_area, rel=1e-9)
    assert C[3, 3] == pytest.approx(rg * hs.volume * P.GM, rel=1e-9)
    assert C[4, 4] == pytest.approx(rg * hs.volume * P.GML, rel=1e-9)
    assert r.mass == pytest.approx(r.rho * hs.volume, rel=1e-12)


def _about_o(mat, P):
    """(…, 6, 6) coefficients about G back to O (midship, waterline): T⁻ᵀ A_G T⁻¹, seed 001 (89)-(110).

    Motions about G map to O as ξ_O = ξ_G − θ × r_G with r_G = (LCG, 0, OG) (z down): T = I + N, N² = 0.
    """
    N = np.zeros((6, 6))
    N[0, 4], N[1, 3], N[1, 5], N[2, 4] = -P.OG, P.OG, -P.LCG, P.LCG
    Ti = np.eye(6) - N
    return Ti.T @ mat @ Ti


def test_zero_speed_strip_sums_from_solve_section():
    # independent strip synthesis at U = 0: the public 2D solver on each of the hull's own sections,
    # Simpson over x (seed 001 (141) for even spacing), the O-based sums of strip theory:
    # A33 = ∫a33, A35 = −∫x a33, A55 = ∫x² a33, A22 = ∫a22, A24 = ∫a24, A44 = ∫a44, A26 = ∫x a22,
    # A66 = ∫x² a22, A46 = ∫x a42; compared with solve_strip's about-G matrices moved back to O
    from scipy.integrate import simpson

    hull = HULLS["s175"]  # not fore-aft symmetric: A35, A26, A46 are not zero
    P = hull.particulars
    ps = hull.panels(OPTS.n_panels)
    w0 = np.array([0.4, 0.6])
    lam = 2 * np.pi * engine.constants.G / w0**2 / P.L
    r = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=150.0, wavelength_ratios=lam), OPTS)
    a = np.zeros((ps.n_sections, 2, 3, 3))  # (n_sec, n_freq, 3, 3): sway, heave, roll about O
    b = np.zeros_like(a)
    for i in np.flatnonzero(~ps.degenerate):
        sr = engine.solve_section(engine.Section.from_points(ps.y[i], ps.z[i]), r.omega, rho=r.rho, g=r.g)
        a[i], b[i] = sr.added_mass, sr.damping
    x = ps.x[:, None]
    for two_d, three_d in ((a, r.added_mass), (b, r.damping)):
        mo = _about_o(three_d[0, 0], P)  # (n_freq, 6, 6)

        def integ(f):
            return simpson(f, x=ps.x, axis=0)

        ref = {(2, 2): integ(two_d[:, :, 1, 1]), (2, 4): -integ(x * two_d[:, :, 1, 1]),
               (4, 4): integ(x**2 * two_d[:, :, 1, 1]), (1, 1): integ(two_d[:, :, 0, 0]),
               (1, 3): integ(two_d[:, :, 0, 2]), (3, 3): integ(two_d[:, :, 2, 2]),
               (1, 5): integ(x * two_d[:, :, 0, 0]), (5, 5): integ(x**2 * two_d[:, :, 0, 0]),
               (3, 5): integ(x * two_d[:, :, 2, 0])}
        for (j, k), v in ref.items():
            np.testing.assert_allclose(mo[:, j, k], v, rtol=1e-9, atol=1e-9 * np.abs(v).max(), err_msg=f"{j}{k}")


def test_motion_equation_from_public_arrays():
    # the RAOs solve [−ω²(M + A) + iωB + C] X = F (time factor e^{iωt}, ω the encounter frequency,
    # everything about G, M = diag(m, m, m, m kxx², m kyy², m kzz²)), seed 001 (111)-(115)
    for name in ("s175", "wigley-II"):
        hull = HULLS[name]
        P = hull.particulars
        c = engine.Conditions(froude=[0.0, 0.2], headings_deg=[150.0, 60.0], wavelength_ratios=[0.6, 1.0, 2.0])
        r = engine.solve_strip(hull, c, OPTS)
        m = r.mass
        M = np.diag([m, m, m, m * P.kxx**2, m * P.kyy**2, m * P.kzz**2])
        w = r.omega_e[..., None, None]
        Z = -w**2 * (M + r.added_mass) + 1j * w * r.damping + r.restoring
        for meth in ("exact", "nsm", "stf"):
            X = np.linalg.solve(Z, r.exciting(meth)[..., None])[..., 0]
            np.testing.assert_allclose(r.rao(meth), X, atol=1e-10 * np.abs(X).max(), err_msg=f"{name} {meth}")


def test_froude_krylov_force_does_not_depend_on_speed():
    # the incident-wave pressure seen by the advancing hull, −ρ(iω − U∂/∂x)Φ0 = −ρ iω0 Φ0 (seed 001 (64)),
    # depends on ω0 and k0 only: at fixed λ/L and β the FK force is the same at every Fn (following seas too)
    hull = HULLS["s175"]
    c = engine.Conditions(froude=[0.0, 0.15, 0.3], headings_deg=[180.0, 120.0, 60.0, 0.0], wavelength_ratios=[0.4, 1.0])
    r = engine.solve_strip(hull, c, OPTS)
    fk = r.froude_krylov
    np.testing.assert_allclose(fk, np.broadcast_to(fk[:1], fk.shape), rtol=1e-12, atol=1e-12 * np.abs(fk).max())


def test_long_wave_limits_with_phases():
    # λ/L 1000, U = 0: the ship follows the water (API.md phase reference: elevation positive down at O):
    # heave → 1, pitch/k0 → i cos β, sway → i sin β, roll/k0 → −i sin β; yaw has no restoring and follows
    # only as its inertia allows: yaw/k0 → sin β cos β (ρ∫x²A dx + A66)/(m k_zz² + A66)
    from scipy.integrate import simpson

    hull = HULLS["modified-wigley"]
    beta = np.array([180.0, 135.0, 90.0])
    lam = 1000.0
    r = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=beta, wavelength_ratios=lam), OPTS)
    k0 = 2 * np.pi / (lam * hull.particulars.L)
    x = r.rao()[0, :, 0]
    sb, cb = np.sin(np.radians(beta)), np.cos(np.radians(beta))
    np.testing.assert_allclose(x[:, 2], 1.0, atol=1e-3)
    np.testing.assert_allclose(x[:, 4] / k0, 1j * cb, atol=0.03)  # 12 sections × 10 panels
    np.testing.assert_allclose(x[:, 1], 1j * sb, atol=0.01)
    np.testing.assert_allclose(x[:, 3] / k0, -1j * sb, atol=0.03)
    ps = hull.panels(OPTS.n_panels)
    jw = r.rho * simpson(ps.area * ps.x**2, x=ps.x)
    a66 = r.added_mass[0, :, 0, 5, 5]
    yaw = sb * cb * (jw + a66) / (r.mass * hull.particulars.kzz**2 + a66)
    np.testing.assert_allclose(x[:, 5] / k0, yaw, atol=0.005)  # measured 0.001 (y² terms, finite λ)


def _batch_vs_alone(hull):
    """Steady forces at (Fn 0.3, β 110°, λ/L 0.4) solved alone and beside a head-sea condition."""
    c1 = engine.Conditions(froude=0.3, headings_deg=110.0, wavelength_ratios=0.4)
    c2 = engine.Conditions(froude=0.3, headings_deg=[110.0, 180.0], wavelength_ratios=0.4)
    r1, r2 = engine.solve_strip(hull, c1, OPTS), engine.solve_strip(hull, c2, OPTS)
    out = []
    for f in ("added_resistance", "sway_force", "yaw_moment"):
        for m, mo in (("exact", "free"), ("nsm", "fixed")):
            out.append((f"{f} {m} {mo}", getattr(r1, f)(m, mo)[0, 0, 0], getattr(r2, f)(m, mo)[0, 0, 0]))
    np.testing.assert_allclose(r2.rao()[0, 0, 0], r1.rao()[0, 0, 0], rtol=1e-12)
    return out


def test_steady_forces_do_not_depend_on_the_other_conditions_closed_hull():
    # a condition's value must not depend on its neighbours in the sweep (the far field's shared k layout
    # moves the Wigley's values by ≤ 1e-4, quadrature level)
    for name, alone, beside in _batch_vs_alone(HULLS["modified-wigley"]):
        assert beside == pytest.approx(alone, rel=1e-3), name


def test_steady_forces_do_not_depend_on_the_other_conditions_open_hull():
    for name, alone, beside in _batch_vs_alone(HULLS["s175"]):
        assert beside == pytest.approx(alone, rel=1e-2), name  # 1 %: what a quadrature change may move


@pytest.mark.parametrize("tag, B, alpha, cb", [("I", 0.3, 1.0, 0.5607), ("II", 0.6, 1.0, 0.5607),
                                               ("III", 0.3, 0.0, 0.4622), ("IV", 0.6, 0.0, 0.4622)])
def test_journee_wigley_hydrostatics(tag, B, alpha, cb):
    # source: THEORY.md "Hulls used in the checks" (Journée, TU Delft report 0909, 1992): L 3 m, d 0.1875 m,
    # c2 0.2; Cb 0.5607 (I, II) / 0.4622 (III, IV), Cw 0.6933 for all
    hs = engine.wigley_hull(3.0, B, 0.1875, c2=0.2, alpha=alpha, n_sections=20).hydrostatics()
    assert hs.Cb == pytest.approx(cb, abs=5e-5) and hs.Cw == pytest.approx(0.6933, abs=5e-5), tag
    assert hs.volume == pytest.approx(cb * 3.0 * B * 0.1875, rel=2e-4)


def test_extreme_but_valid_wavelengths_run_clean():
    # λ/L from 0.05 to 1e4 at Fn 0 and 0.3, head/beam/following seas: no warning (pytest turns any into an
    # error), every NaN listed; in very long waves the ship follows the water (heave → 1, R → 0)
    hull = HULLS["modified-wigley"]
    c = engine.Conditions(froude=[0.0, 0.3], headings_deg=[180.0, 90.0, 0.0], wavelength_ratios=[0.05, 0.1, 10.0, 1e4])
    r = engine.solve_strip(hull, c, OPTS)
    steady = [f() for f in (r.added_resistance, r.sway_force, r.yaw_moment)]
    failed = np.zeros(c.shape, bool)
    for i, _ in r.failures:
        failed[i] = True
    assert np.all(np.isfinite(r.rao()[~failed]))
    for v in steady:
        assert np.all(np.isfinite(v[~failed]))
    np.testing.assert_allclose(np.abs(r.rao()[..., -1, 2]), 1.0, atol=1e-3)
    R = r.added_resistance()
    assert np.nanmax(np.abs(R[..., -1])) < 1e-6 * np.nanmax(np.abs(R))


def test_timman_newman_on_a_fore_aft_symmetric_hull():
    # Timman-Newman A_jk(U) = A_kj(−U) (seed 001 (57)-(60)) and fore-aft symmetry A_jk(−U) = s_j s_k A_jk(U)
    # (s = −1 for surge, pitch, yaw) give A_jk(U) = s_j s_k A_kj(U) at U > 0 on the modified Wigley, about G
    # (G on x = 0); the speed terms make A and B far from symmetric (38 %, 56 % here), this must hold to the
    # collocation BEM's 2D asymmetry (measured 1e-4)
    hull = HULLS["modified-wigley"]
    r = engine.solve_strip(hull, engine.Conditions(froude=[0.2, 0.35], headings_deg=150.0,
                                                   wavelength_ratios=[0.6, 1.2, 2.5]), OPTS)
    S = np.outer(FORE_AFT, FORE_AFT)
    for M in (r.added_mass, r.damping):
        np.testing.assert_allclose(M, S * np.swapaxes(M, -1, -2), atol=1e-3 * np.abs(M).max())
        assert np.abs(M - np.swapaxes(M, -1, -2)).max() > 0.1 * np.abs(M).max()  # the check is not empty


def test_about_g_and_about_o_are_one_rigid_body_transfer():
    # API.md: results about G; G at (LCG, 0, OG) from O (z down). Motions ξ_O = T ξ_G and forces F_G = Tᵀ F_O
    # with T = I + N (_about_o): the S-175 has both LCG and OG ≠ 0
    hull = HULLS["s175"]
    P = hull.particulars
    assert P.LCG != 0.0 and P.OG != 0.0
    r = engine.solve_strip(hull, engine.Conditions(froude=0.2, headings_deg=[150.0, 60.0], wavelength_ratios=[0.6, 1.2]),
                           OPTS)
    N = np.zeros((6, 6))
    N[0, 4], N[1, 3], N[1, 5], N[2, 4] = -P.OG, P.OG, -P.LCG, P.LCG
    T = np.eye(6) + N
    for m in ("exact", "nsm", "stf"):
        fg = r.exciting(m)
        np.testing.assert_allclose(fg, r.exciting(m, about="O") @ T, atol=1e-12 * np.abs(fg).max())
        xg = r.rao(m)
        np.testing.assert_allclose(r.rao(m, about="O"), xg @ T.T, atol=1e-12 * np.abs(xg).max())


def test_panel_exp_integrals_short_waves_underflow_cleanly():
    # seed 001 (42)-(44) at K·ζ up to ~3e3 (λ/L 1e-4 on the 2 m Wigley): the node factor e^{−Kζ}
    # underflows and (e^{wD} − 1)/(wD) overflowed, 0·∞ → NaN and RuntimeWarnings. Reference: the closed
    # forms f = D e^{c0} φ1(wD), g = D e^{c0} (η0 φ1 + Δη φ2), h likewise, evaluated in mpmath (dps 30)
    import mpmath as mp

    from seasheet.engine.bem2d.kochin import panel_exp_integrals

    mp.mp.dps = 30
    y = np.array([[0.0, 0.02, 0.05, 0.15, 0.15]])
    z = np.array([[0.125, 0.1, 0.02, 0.0, 0.0]])  # keel → waterline (z down), last panel of length 0
    for K in (10.0, 1e3, 3.1e4):
        f, g, h = panel_exp_integrals(y, z, K, K)
        assert np.all(np.isfinite(f)) and np.all(np.isfinite(g)) and np.all(np.isfinite(h))
        for j in range(y.shape[1] - 1):
            y0, z0, dy, dz = (mp.mpf(float(v)) for v in (y[0, j], z[0, j], y[0, j + 1] - y[0, j], z[0, j + 1] - z[0, j]))
            D = mp.sqrt(dy**2 + dz**2)
            x = -K * dz + 1j * K * dy
            c0 = mp.exp(-K * z0 + 1j * K * y0)
            p1 = (mp.exp(x) - 1) / x if x != 0 else mp.mpf(1)
            p2 = (mp.exp(x) * (x - 1) + 1) / x**2 if x != 0 else mp.mpf(0.5)
            ref = [complex(D * c0 * p1), complex(D * c0 * (y0 * p1 + dy * p2)), complex(D * c0 * (z0 * p1 + dz * p2))]
            scale = float(D) * max(abs(complex(mp.exp(-K * z0))), abs(complex(mp.exp(-K * (z0 + dz)))), 1e-300)
            for got, want in zip((f[0, j], g[0, j], h[0, j]), ref):
                assert abs(got - want) <= 1e-12 * scale + 1e-300, (K, j, got, want)


def test_very_short_waves_run_clean():
    # λ/L down to 1e-4 (brief of issues 2/3: expm1 overflowed in the Kochin panel integrals at λ/L ≤ 0.003
    # and the far field then failed): no warning (pytest makes any an error), every value finite
    hull = HULLS["modified-wigley"]
    c = engine.Conditions(froude=0.2, headings_deg=[180.0, 90.0, 0.0], wavelength_ratios=[1e-4, 1e-3, 3e-3, 0.05])
    r = engine.solve_strip(hull, c, OPTS)
    assert r.failures == []
    assert np.all(np.isfinite(r.rao()))
    for m in ("exact", "nsm"):
        for f in (r.added_resistance, r.sway_force, r.yaw_moment):
            # λ/L 1e-4 is below the far field's LAMBDA_MIN (its k-quadrature would need ~0.6 GB a condition
            # at U = 0): NaN with a listed reason; every other value finite
            for v in (f(m), f(m, "fixed")):
                assert np.all(np.isfinite(v[..., 1:])) and np.all(np.isnan(v[..., 0]))
    steady_failures = r.steady("nsm", "fixed").failures
    short = [reason for index, reason in steady_failures if index[2] == 0]
    assert len(short) == 3 and all("λ/L below" in reason for reason in short)
    assert all(index[2] == 0 for index, _ in steady_failures) and r.failures == []
    r0 = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=90.0, wavelength_ratios=1e-3), OPTS)
    assert r0.failures == [] and np.isfinite(r0.sway_force()).all() and np.isfinite(r0.added_resistance()).all()
