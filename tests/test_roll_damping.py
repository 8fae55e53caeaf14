"""Viscous roll damping (issue 15, docs/roll.md): Ikeda's components, the simplified method, linearisation.

Reference values: ROLL.md §4 (the project's equation sheet) test cases TC-SI-1 (rolldecay-estimators'
test of the simplified method), TC-E-1 (Ikeda 1978b Table 1, digitised), TC-V1 and TC-P1 (the sheet's
own evaluation of its equations, "Self": regression values, not external validation).
"""

from __future__ import annotations

import math
import types

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.roll import bilge_keel, eddy, friction, geometry, lift, linearise, nondim, wave
from seasheet.engine.roll.decay import decay_of_run, simulate
from seasheet.engine.roll.simplified import simplified

G_RDE = 9.81  # the value the reference implementations use (ROLL.md §0)


# ----------------------------------------------------------------------------- simplified method

def _tc_si_1(**kw):
    L, B, d = 300.0, 50.0, 12.5
    w = 0.6 / math.sqrt(B / (2 * G_RDE))
    args = dict(l_keel=0.2 * L, b_keel=0.025 * B, nu=1.14e-6, g=G_RDE)
    args.update(kw)
    return simplified(L, B, d, 0.65, 0.98, -0.2 * d, w, math.radians(10.0), **args)


def test_simplified_example_tc_si_1():
    # source: ROLL.md TC-SI-1 = rolldecay-estimators tests/test_simplified_ikeda.py (B̂44, 7 decimals asserted
    # there); the components from ROLL.md's table
    r = _tc_si_1()
    assert float(r.total) == pytest.approx(0.010156148773301035, rel=1e-8)
    assert float(r.friction) == pytest.approx(1.48798e-5, rel=1e-4)
    assert float(r.wave) == pytest.approx(3.493536e-3, rel=1e-6)
    assert float(r.eddy) == pytest.approx(9.95030e-4, rel=1e-5)
    assert float(r.bilge_keel) == pytest.approx(5.652703e-3, rel=1e-6)
    assert r.notes == ()


def test_simplified_sweep_and_no_keels():
    # source: ROLL.md TC-SI-1 'Self sweeps' (same ship)
    L, B, d = 300.0, 50.0, 12.5
    for wh, ref in ((0.2, 2.2265e-3), (0.4, 4.9472e-3), (0.8, 1.66159e-2), (1.0, 2.13849e-2)):
        r = simplified(L, B, d, 0.65, 0.98, -2.5, wh / math.sqrt(B / (2 * G_RDE)), math.radians(10), 60.0, 1.25,
                       nu=1.14e-6, g=G_RDE)
        assert float(r.total) == pytest.approx(ref, rel=1e-4)
    assert float(_tc_si_1(l_keel=0.0, b_keel=0.0).total) == pytest.approx(4.5034e-3, rel=1e-4)
    assert float(_tc_si_1(l_keel=0.0, b_keel=0.0).bilge_keel) == 0.0


def test_simplified_out_of_range_warns():
    L, B, d = 300.0, 50.0, 25.0  # B/d = 2 < 2.5
    with pytest.warns(engine.RangeWarning, match="B/d"):
        r = simplified(L, B, d, 0.65, 0.98, -2.5, 0.3, 0.1)
    assert any("B/d" in n for n in r.notes)


# ----------------------------------------------------------------------------- Ikeda components

def test_eddy_of_rectangle_tc_e_1():
    # source: ROLL.md TC-E-1, Ikeda (1978b) Table 1 as digitised (B̂*_E = 0.042), tolerance ±10 % (digitised)
    B, d, L, vol, rho = 0.28, 0.112, 0.8, 0.02509, 1000.0
    w = 1.0 / math.sqrt(B / (2 * G_RDE))
    be = eddy.sectional_eddy(rho, B, d, 1.0, 0.0, 0.0, w, 0.175) * L
    b_star = float(nondim.b_hat(be, rho, vol, B, G_RDE)) * 3 * math.pi / 8
    assert b_star == pytest.approx(0.042, rel=0.10)


def test_wave_speed_factor_table_tc_v1():
    # source: ROLL.md TC-V1 (the sheet's evaluation of its Eq. 14)
    for (w, U, d), ref in (((0.5, 0, 6), 1.00044), ((0.5, 2, 6), 1.18269), ((0.5, 5, 6), 6.44620),
                           ((0.5, 10, 6), 5.31610), ((0.3, 5, 9.5), 3.73211), ((0.314, 8, 9.5), 11.9104)):
        assert float(wave.speed_factor(w, U, d, G_RDE)) == pytest.approx(ref, rel=2e-5)


def test_friction_identity():
    # source: ROLL.md (11): (4/3π)·1.328·√(2π/3.22) = 0.7873 and 0.014/1.328·0.512^0.386 = 0.00814, so Kato's
    # closed form equals Eq. (11) with the turbulent term to the rounding of those constants (TC-P1: 0.1 %)
    rho, nu, L, Cb, OG = 1025.0, 1.14e-6, 100.0, 0.98, -1.0
    S = 2588.0
    rf = friction.mean_radius(S, L, Cb, OG)
    assert rf == pytest.approx(9.114201, rel=1e-6)  # TC-P1
    for w, phi in ((0.5, math.radians(10)), (0.3, 0.05), (1.2, 0.3)):
        eq11 = friction.friction(rho, S, rf, w, phi, 0.0, L, nu)
        closed = friction.friction_closed_form(rho, S, rf, w, phi, nu)
        assert float(eq11) == pytest.approx(float(closed), rel=2e-3)
    assert float(friction.friction(rho, S, rf, 0.5, math.radians(10), 0.0, L, nu)) == pytest.approx(3.60971e5, rel=1e-5)
    lam = [float(friction.friction(rho, S, rf, 0.5, p, 0.0, L, nu, laminar=True)) for p in (0.05, 0.2)]
    assert lam[0] == pytest.approx(lam[1], rel=1e-12)  # laminar Kato: independent of φ_a


def test_prismatic_components_tc_p1():
    # source: ROLL.md TC-P1 (Self: the sheet's Eqs. 6-30 as written)
    L, B, d, s, OG, phi, w, rho = 100.0, 16.0, 6.0, 0.98, -1.0, math.radians(10), 0.5, 1025.0
    R = float(geometry.bilge_radius(B, d, s))
    assert R == pytest.approx(2.11504, rel=1e-5)
    assert float(eddy.sectional_eddy(rho, B, d, s, R, OG, w, phi)) * L == pytest.approx(2.52568e6, rel=1e-5)
    bn, bh = bilge_keel.sectional_bilge_keel(rho, B, d, s, R, OG, 0.4, w, phi)
    assert float(bn) * 25 == pytest.approx(2.93452e6, rel=1e-5)
    assert float(bh) * 25 == pytest.approx(5.91683e6, rel=1e-5)
    assert float(lift.lift(rho, L, B, d, s, OG, 5.0)) == pytest.approx(7.42568e6, rel=1e-5)
    assert float(eddy.speed_factor(w, 5.0, L)) == pytest.approx(0.137931, rel=1e-5)


def _semicircle_sections(radius=1.0, n=40):
    t = np.linspace(0, 0.5 * math.pi, n + 1)
    y, z = radius * np.sin(t), radius * np.cos(t)  # keel -> waterline
    panels = types.SimpleNamespace(y=np.tile(y, (3, 1)), z=np.tile(z, (3, 1)))
    ds = np.hypot(np.diff(y), np.diff(z))
    sec = types.SimpleNamespace(x=np.array([-1.0, 0.0, 1.0]), wx=np.array([1 / 3, 4 / 3, 1 / 3]),
                                area=np.full(3, 2 * np.trapezoid(y, -z)), ds=np.tile(ds, (3, 1)))
    return panels, sec


def test_semicircle_has_no_eddy_and_no_keels_no_keel_terms():
    panels, sec = _semicircle_sections()
    rs = geometry.roll_sections(panels, sec, OG=0.0)  # rolling about its centre: tangential motion only
    assert rs.circular.all()
    be = eddy.sectional_eddy(1025.0, rs.breadth, rs.draught, rs.sigma, rs.bilge_radius, 0.0, 2.0, 0.2, rs.circular)
    assert np.all(be == 0.0)
    rs_off = geometry.roll_sections(panels, sec, OG=-0.3)  # G above the centre: the section sways, eddy > 0
    assert not rs_off.circular.any()
    hull = engine.example_hull("modified-wigley").with_sections(20)
    r = engine.roll_damping(hull, [5.0, 7.0], 0.1, n_panels=10)
    assert np.all(r.bilge_keel_normal == 0) and np.all(r.bilge_keel_hull == 0) and np.all(r.lift == 0)
    assert np.all(r.eddy > 0) and np.all(r.friction > 0)
    rk = engine.roll_damping(hull.with_bilge_keels(engine.BilgeKeels(0.5, 0.01)), [5.0, 7.0], 0.1, n_panels=10)
    assert np.all(rk.bilge_keel_normal > 0) and np.all(rk.bilge_keel_hull > 0)
    np.testing.assert_allclose(rk.eddy, r.eddy, rtol=1e-12)


def test_forward_speed_raises_lift_and_friction_as_the_factors_say():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    w = np.array([5.0, 7.0])
    r0 = engine.roll_damping(hull, w, 0.1, froude=0.0, n_panels=10)
    r1 = engine.roll_damping(hull, w, 0.1, froude=0.1, n_panels=10)
    r2 = engine.roll_damping(hull, w, 0.1, froude=0.2, n_panels=10)
    U1, L = 0.1 * math.sqrt(engine.constants.G * 2.0), 2.0
    np.testing.assert_allclose(r1.friction / r0.friction, 1 + 4.1 * U1 / (w * L), rtol=1e-12)  # ROLL.md (12)
    np.testing.assert_allclose(r2.lift, 2 * r1.lift, rtol=1e-12)  # (15): linear in U
    assert np.all(r1.lift > 0)
    np.testing.assert_allclose(r1.eddy / r0.eddy, eddy.speed_factor(w, U1, L), rtol=1e-12)  # (28)


def test_wave_part_is_the_2d_solvers_b44_at_zero_speed():
    # a prismatic box: the strip's B44 about G is L × the 2D section's, moved from O to G (to_g.py)
    hull = engine.example_hull("box").with_sections(10)
    OG, L = float(hull.particulars.OG), float(hull.particulars.L)
    w = np.array([1.5, 3.0])
    r = engine.roll_damping(hull, w, 0.1, n_panels=12)
    ps = hull.panels(12)
    sec2d = engine.Section.from_points(ps.y[5], ps.z[5])
    b = engine.solve_section(sec2d, w).damping  # (n, 3, 3): sway, heave, roll about O
    b44g = b[:, 2, 2] + OG * (b[:, 0, 2] + b[:, 2, 0]) + OG**2 * b[:, 0, 0]
    np.testing.assert_allclose(r.wave, L * b44g, rtol=1e-6)


# ----------------------------------------------------------------------------- bad input

def test_bad_keels_and_arguments_name_the_field():
    with pytest.raises(engine.InputError) as e:
        engine.BilgeKeels(length=-1.0, breadth=-0.1)
    assert {p.field for p in e.value.problems} == {"bilge_keels.length", "bilge_keels.breadth"}
    hull = engine.example_hull("modified-wigley")
    with pytest.raises(engine.InputError) as e:
        hull.with_bilge_keels(engine.BilgeKeels(length=1.0, breadth=0.01, x_center=0.8))
    assert e.value.problems[0].field == "bilge_keels.x_center"
    with pytest.raises(engine.InputError) as e:
        hull.with_bilge_keels(engine.BilgeKeels(length=0.5, breadth=0.2))
    assert e.value.problems[0].field == "bilge_keels.breadth"
    with pytest.raises(engine.InputError) as e:
        engine.roll_damping(hull, -1.0, 0.1, method="x")
    assert {p.field for p in e.value.problems} == {"omega", "method"}
    with pytest.raises(engine.InputError) as e:
        engine.StripOptions(roll_damping="viscous", roll_amplitude_deg=0.0, wave_amplitude_m=-1.0)
    assert {p.field for p in e.value.problems} == {"roll_damping", "roll_amplitude_deg", "wave_amplitude_m"}


def test_keels_in_the_project_file(tmp_path):
    hull = engine.example_hull("modified-wigley").with_bilge_keels(engine.BilgeKeels(0.5, 0.01, 0.1))
    path = engine.save_project(engine.Project(hull=hull, options=engine.StripOptions(roll_damping="ikeda")),
                               tmp_path / "p.json")
    back = engine.load_project(path)
    assert back.hull.bilge_keels == hull.bilge_keels and back.options.roll_damping == "ikeda"
    naked = engine.load_project(engine.save_project(engine.example_hull("box"), tmp_path / "b.json"))
    assert naked.hull.bilge_keels is None and "bilge_keels" not in naked.hull.to_dict()


# ----------------------------------------------------------------------------- strip runs and linearisation

@pytest.fixture(scope="module")
def wigley():
    return engine.example_hull("modified-wigley").with_sections(20)


COND = engine.Conditions(froude=[0.0, 0.2], headings_deg=[90.0, 135.0], wavelength_ratios=np.linspace(1.0, 4.0, 12))


def test_none_is_unchanged_and_ikeda_adds_only_the_viscous_part(wigley):
    base = engine.solve_strip(wigley, COND, engine.StripOptions(n_panels=8))
    same = engine.solve_strip(wigley, COND, engine.StripOptions(n_panels=8, roll_damping="none"))
    np.testing.assert_array_equal(base.rao(), same.rao())
    assert base.roll_damping is None
    ik = engine.solve_strip(wigley, COND, engine.StripOptions(n_panels=8, roll_damping="ikeda"))
    rd = ik.roll_damping
    np.testing.assert_allclose(rd.grid("wave"), base.damping[..., 3, 3], rtol=1e-12)  # the strip's own
    np.testing.assert_allclose(ik.damping[..., 3, 3], base.damping[..., 3, 3] + rd.grid("viscous"), rtol=1e-12)
    np.testing.assert_allclose(rd.rao_roll(0.0), base.rao()[..., 3], rtol=1e-9)  # without viscous damping
    np.testing.assert_allclose(rd.rao_roll(), ik.rao()[..., 3], rtol=1e-9)
    assert np.allclose(rd.roll_amplitude, math.radians(10.0))
    peak0, peak1 = np.max(np.abs(base.rao()[..., 3])), np.max(np.abs(ik.rao()[..., 3]))
    assert np.isfinite(peak1) and peak1 < peak0
    assert any("roll_damping='ikeda'" in n for n in ik.notes)
    assert not any("without viscous roll damping" in n for n in ik.notes)


def test_regular_wave_iteration_is_consistent(wigley):
    zeta = 0.01
    r = engine.solve_strip(wigley, COND, engine.StripOptions(n_panels=8, roll_damping="ikeda", wave_amplitude_m=zeta))
    rd = r.roll_damping
    assert rd.mode == "regular waves" and rd.converged.all() and rd.iterations.max() < 20
    phi = zeta * np.abs(r.rao()[..., 3]).ravel()
    live = phi > 10 * linearise.PHI_MIN
    np.testing.assert_allclose(rd.roll_amplitude[live], phi[live], rtol=3 * linearise.TOL)


def test_iteration_reports_its_failures():
    # a map that never settles within two evaluations is reported, not hidden
    fp = linearise.consistent(lambda x: 1.0 / x, 3, x_min=1e-3, max_iter=2)
    assert not fp.converged.any() and np.all(fp.iterations == 2)
    fp = linearise.consistent(lambda x: 1.0 / x, 3, x_min=1e-3)
    np.testing.assert_allclose(fp.x, 1.0, rtol=1e-4)
    assert fp.converged.all() and fp.iterations.max() < 20


def test_stochastic_linearisation_of_one_dof():
    # a 1-DOF roll with quadratic damping: the converged σ_φ̇ equals the integral with its own damping
    w = np.linspace(0.2, 2.0, 400)
    S = 0.5 * np.exp(-(((w - 0.7) / 0.15) ** 2))  # m²·s/rad
    I, C, F, B2 = 1.0e8, 5.0e7, 2.0e7, 3.0e8  # kg m², N m/rad, N m/m, N m s²

    def damping(phi):
        return 8.0 / (3.0 * math.pi) * w * phi * B2

    def response(b):
        return np.abs(F / (C - w**2 * I + 1j * w * b))

    r = linearise.stochastic(w, S, damping, response)
    assert r.converged and r.iterations < 20
    expect = math.sqrt(8.0 / math.pi) * r.sigma_roll_velocity * B2  # B_eq = √(8/π) σ_φ̇ B2
    np.testing.assert_allclose(r.b44, expect, rtol=1e-9)
    sig = math.sqrt(np.trapezoid(w**2 * response(r.b44) ** 2 * S, w))
    assert sig == pytest.approx(r.sigma_roll_velocity, rel=3 * linearise.TOL)


def test_decay_linear_matches_the_exponential_envelope():
    I, C, B1 = 2.0, 8.0, 0.4  # ω_n = 2, ζ = B1/(2 ω_n I) = 0.05
    d = simulate(I, C, B1, 0.0, 0.2, cycles=4, steps_per_period=200)
    peaks = d.roll[::200]  # one natural period apart (the period is the undamped one: 0.1 % off)
    zeta = 0.05
    expect = 0.2 * np.exp(-zeta * 2.0 * d.t[::200])
    np.testing.assert_allclose(peaks, expect, rtol=5e-3)


def test_decay_of_a_run(wigley):
    r = engine.solve_strip(wigley, engine.Conditions(0.0, 90.0, np.linspace(0.6, 6, 30)),
                           engine.StripOptions(n_panels=8, roll_damping="ikeda"))
    d = decay_of_run(r)
    assert d is not None and d.B1 > 0 and d.B2 > 0
    assert abs(d.roll[-1]) < abs(d.roll[0])
    assert 0.0 < d.zeta_initial < 0.5


def test_simplified_in_a_strip_run_keeps_the_strip_wave_part():
    hull = engine.example_hull("s175").with_sections(20)
    c = engine.Conditions(0.0, 90.0, [1.5, 2.5])
    base = engine.solve_strip(hull, c, engine.StripOptions(n_panels=8))
    with pytest.warns(engine.RangeWarning, match="omega_hat"):  # the shortest wave: ω̂ > 1 is extrapolated
        s = engine.solve_strip(hull, engine.Conditions(0.0, 90.0, [0.3, 1.5, 2.5]),
                               engine.StripOptions(n_panels=8, roll_damping="simplified"))
    np.testing.assert_allclose(s.roll_damping.grid("wave")[..., 1:], base.damping[..., 3, 3], rtol=1e-12)
    assert np.all(s.roll_damping.grid("bilge_keel_hull") == 0)


def test_runs_split_by_wavelength_join_their_roll_damping(wigley):
    opts = engine.StripOptions(n_panels=8, roll_damping="ikeda", wave_amplitude_m=0.01)
    whole = engine.solve_strip(wigley, COND, opts)
    wl = COND.wavelength_ratios
    parts = [engine.solve_strip(wigley, engine.Conditions(COND.froude, COND.headings_deg, wl[a:b]), opts)
             for a, b in ((0, 5), (5, 12))]
    joined = engine.concat_results(parts)
    for name in ("eddy", "wave", "viscous"):
        np.testing.assert_allclose(joined.roll_damping.grid(name), whole.roll_damping.grid(name), rtol=1e-12)
    np.testing.assert_allclose(joined.roll_damping.rao_roll(0.0), whole.roll_damping.rao_roll(0.0), rtol=1e-12)
    np.testing.assert_allclose(joined.roll_damping.roll_amplitude, whole.roll_damping.roll_amplitude, rtol=1e-12)
