"""Responses in a sea state (engine/seaway/statistics.py, events.py, responses.py, analysis.py, encounter.py).

Reference values: ../shared/SEAWAY.md section 7 (R1-R3, SL1, SL2, W1, E1-E3, AR1, AR2; scipy quad, g = 9.81).
Identities: quasi-static limits, a point at G, the ω route against the ω_e route, a random-phase simulation.
"""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.seaway import encounter, events, statistics
from seasheet.engine.seaway.analysis import seaway
from seasheet.engine.seaway.points import Point
from seasheet.engine.seaway.responses import transfer_functions
from seasheet.engine.seaway.spectrum import Spectrum
from seasheet.engine.seaway.spreading import Spreading
from seasheet.engine.seaway.transfers import _interp_series, from_arrays, from_strip

G = 9.81  # the sheet's reference values use g = 9.81 (SEAWAY.md §0)
J1 = Spectrum.jonswap(4.0, 10.0, 3.3, normalisation="goda")


def _unit_heave(omega, headings=(0.0, 90.0, 180.0), speeds=(0.0,), n_omega=3000, steady=None, L=100.0):
    rao = np.zeros((len(speeds), len(headings), omega.size, 6), complex)
    rao[..., 2] = 1.0
    return from_arrays(omega, headings, speeds, rao, steady, L=L, g=G, n_omega=n_omega)


def test_R1_R2_R3_statistics():
    # source: SEAWAY.md §7 R1, R2, R3 (eqs 20-24)
    m0, m2 = 2.25, 1.0
    assert statistics.significant_amplitude(m0) == pytest.approx(3.0)
    assert statistics.significant_double_amplitude(m0) == pytest.approx(6.0)
    assert statistics.zero_crossing_period(m0, m2) == pytest.approx(9.4248, rel=1e-5)
    assert statistics.exceedance(3.0, m0) == pytest.approx(math.exp(-2), rel=1e-12)
    assert statistics.cycles(3 * 3600, m0, m2) == pytest.approx(1145.92, rel=1e-5)
    assert statistics.most_probable_maximum(m0, m2, 3 * 3600) == pytest.approx(5.6301, rel=1e-5)
    for n, ref in ((100, 3.0349), (1000, 3.7169), (1e4, 4.2919)):
        assert math.sqrt(2 * math.log(n)) == pytest.approx(ref, rel=1e-4)
        assert statistics.most_probable_maximum(1.0, 1.0, n * 2 * math.pi) == pytest.approx(ref, rel=1e-4)


def test_SL1_SL2_W1_events():
    # source: SEAWAY.md §7 SL1, SL2, W1 (eqs 31, 32, 40)
    v = events.ochi_threshold_velocity(100.0, G)
    assert v == pytest.approx(2.9128, rel=1e-4)
    p = events.probability(3.0, 2.25, 1.0, v)
    assert p == pytest.approx(1.9453e-3, rel=1e-4)
    assert events.per_hour(p, 2.25, 1.0) == pytest.approx(0.7431, rel=1e-4)
    E1 = events.exponent_unit(3.0, 2.25 / 16, 1.0 / 16, v)
    assert events.hs_limit_probability(E1, 0.03) == pytest.approx(5.3369, rel=1e-4)
    pw = events.probability(4.0, 2.25)
    assert pw == pytest.approx(2.8566e-2, rel=1e-4)
    assert events.per_hour(pw, 2.25, 1.0) == pytest.approx(10.911, rel=1e-4)
    # the rate criterion (41) inverts the rate
    hs = events.hs_limit_rate(E1, 2.25 / 16, 1.0 / 16, 0.7431)
    assert float(hs) == pytest.approx(4.0, rel=1e-4)


def test_E1_head_seas_moments_in_wave_frequency_and_by_the_jacobian():
    # source: SEAWAY.md §7 E1: μ = 180°, U = 10 m/s, J1 on [0.05, 3]: m0e = 1.000837, m2e = 2.673874, Tze 3.8441
    r = seaway(_unit_heave(np.linspace(0.05, 3.0, 60), speeds=(10.0,)), J1)
    j = 2  # 180°
    assert r.moment("heave", 0)[0, j] == pytest.approx(1.000837, rel=1e-4)
    assert r.moment("heave", 2)[0, j] == pytest.approx(2.673874, rel=1e-4)
    assert r.zero_crossing_period("heave")[0, j] == pytest.approx(3.8441, rel=1e-4)
    # the ω_e-grid route with the Jacobian (16)
    from scipy import integrate

    c = 10.0 / G
    we_hi = 3.0 + c * 9.0
    f = lambda we, n: we**n * float(encounter.encounter_spectrum(np.array(we), J1.density, 10.0, math.pi, G)[()])  # noqa
    lo = 0.05 + c * 0.05**2
    assert integrate.quad(f, lo, we_hi, args=(2,), limit=400)[0] == pytest.approx(2.673874, rel=1e-4)


def test_E2_E3_following_sea_branches():
    # source: SEAWAY.md §7 E2 (U = 5, μ = 0: ω* = 0.98100, ω_e,max = 0.49050, ∫S_e = 1.002372 vs m0 1.002416) and E3
    from scipy import integrate

    U, c = 5.0, 5.0 / G
    assert 1 / (2 * c) == pytest.approx(0.98100, rel=1e-5)
    assert 1 / (4 * c) == pytest.approx(0.49050, rel=1e-5)
    w = encounter.wave_frequencies(np.array(0.2), 10.0, 0.0, G)
    np.testing.assert_allclose(w.ravel(), [0.27981, 0.70119, 1.15140], rtol=1e-5)
    f = lambda we: float(encounter.encounter_spectrum(np.array(we), J1.density, U, 0.0, G)[()])  # noqa: E731
    total = integrate.quad(f, 0, 0.4905, limit=400)[0] + integrate.quad(f, 0.4905, 20, limit=400)[0]
    assert total == pytest.approx(1.002372, rel=1e-3)
    assert J1.moment(0) == pytest.approx(1.002416, rel=1e-5)


def test_following_sea_mapping_against_brute_force_in_encounter_frequency():
    # identity: m_n by (18) in ω equals ∫|ω_e|ⁿ S_re(ω_e) dω_e summed over the three branches (16)-(17)
    from scipy import integrate

    U, wn = 6.0, 0.6
    omega = np.linspace(0.05, 3.0, 4001)

    def H(w):  # a heave-like transfer in encounter frequency (resonance at ω_e = 0.6)
        we = np.abs(w - w**2 * U / G)
        return 1.0 / (1.0 - (we / wn) ** 2 + 0.3j * we / wn)

    rao = np.zeros((1, 1, omega.size, 6), complex)
    rao[0, 0, :, 2] = H(omega)
    tr = from_arrays(omega, [0.0], [U], rao, L=100.0, g=G, n_omega=4001)
    r = seaway(tr, J1)
    c = U / G

    def integrand(we, n):
        ws = encounter.wave_frequencies(np.array(we), U, 0.0, G)
        tot = 0.0
        for w in np.atleast_1d(ws).ravel():
            if np.isfinite(w) and 0.05 <= w <= 3.0:
                tot += abs(H(np.array(w))) ** 2 * float(J1.density(w)) / abs(1 - 2 * c * w)
        return we**n * tot

    we_max = 1 / (4 * c)
    for n in (0, 2):
        brute = sum(integrate.quad(integrand, a, b, args=(n,), limit=400)[0]
                    for a, b in ((0.0, we_max), (we_max, 3.0 * (1 + 3.0 * c))))
        assert r.moment("heave", n)[0, 0] == pytest.approx(brute, rel=2e-3)  # singular branch point: 1e-3 class


def test_quasi_static_heave_rao_one_gives_hs():
    # quasi-static limit: heave RAO 1 at every frequency -> significant heave (4√m0) = Hs
    r = seaway(_unit_heave(np.linspace(0.05, 8.0, 80)), Spectrum.ittc(3.0, Tp=10.0))
    np.testing.assert_allclose(r.significant("heave"), 3.0, rtol=2e-4)
    assert r.coverage == pytest.approx(1.0, abs=4e-4)


@pytest.fixture(scope="module")
def wigley():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[0, 60, 120, 180], wavelength_ratios=np.linspace(0.4, 3, 14))
    return hull, cond, engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))


def test_a_point_at_G_has_Gs_motion(wigley):
    hull, _, strip = wigley
    p = hull.particulars
    tr = from_strip(strip)
    Gp = Point("G", p.LCG, 0.0, p.OG)
    H = transfer_functions(tr, [Gp])
    rao_g = _interp_series(strip.omega, np.moveaxis(strip.rao("exact", about="G"), -1, -2), tr.omega)  # (s, h, 6, w)
    nh = strip.headings_deg.size
    np.testing.assert_allclose(H["vertical_displacement@G"][:, :nh], rao_g[:, :, 2], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(H["lateral_displacement@G"][:, :nh], rao_g[:, :, 1], rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(H["heave"][:, :nh], rao_g[:, :, 2], rtol=1e-10, atol=1e-12)


def test_relative_motion_vanishes_for_a_ship_following_the_wave():
    # quasi-static: a point moving with the incident wave (heave = e^{-ik x cosβ} at x, no rotation) has no relative motion
    omega = np.linspace(0.2, 2, 30)
    rao = np.zeros((1, 1, 30, 6), complex)
    rao[0, 0, :, 2] = 1.0
    tr = from_arrays(omega, [90.0], [0.0], rao, L=100.0, g=G, n_omega=200)  # beam seas: the wave is uniform along x
    r = seaway(tr, Spectrum.ittc(2.0, Tp=8.0), points=[Point("P", 30.0, 0.0, 0.0)])
    assert r.rms("relative_motion@P")[0, 0] < 1e-12


def test_random_phase_simulation_matches_rms(wigley):
    # the RMS of a random-phase time series of a linear response (the vertical velocity at the bow, following
    # and head seas: signed ω_e) matches √m0 within its sampling error (estimated from 20 blocks)
    _, _, strip = wigley
    bow = Point("bow", 1.2, 0.0, 0.0)
    r = seaway(strip, Spectrum.jonswap(0.05, 1.6), points=[bow])
    tr, rng = r.transfers, np.random.default_rng(16)
    H = transfer_functions(tr, [bow])["vertical_displacement@bow"]
    q, S = tr.weights, r.wave_density()
    t = np.arange(0, 1500.0, 0.02)
    for i_s, j in ((1, 0), (1, 3)):
        amp = np.sqrt(2 * S * q) * np.abs(H[i_s, j])
        phase = np.angle(H[i_s, j]) + rng.uniform(0, 2 * np.pi, q.size)
        we = tr.omega_e[i_s, j]
        x = (amp[:, None] * np.cos(we[:, None] * t[None, :] + phase[:, None])).sum(axis=0)
        v = np.gradient(x, t)
        blocks = v[: v.size // 20 * 20].reshape(20, -1).var(axis=1)
        sigma2 = r.moment("vertical_velocity@bow", 0)[i_s, j]
        assert abs(blocks.mean() - sigma2) < 4 * blocks.std(ddof=1) / math.sqrt(20) + 1e-3 * sigma2


def test_AR1_AR2_mean_added_resistance():
    # source: SEAWAY.md §7 AR1 (constant 1000 N/m², Hs 4: 2000 N) and AR2 (5000 exp[-((ω-0.8)/0.15)²], J1: 3740.14 N)
    omega = np.linspace(0.01, 6.0, 6000)  # the transfers' grid itself (linear interpolation would bias AR2 by 2e-4)
    r1 = seaway(_unit_heave(omega, steady={"added_resistance": np.full((1, 3, 6000), 1000.0)}, n_omega=6000),
                Spectrum.ittc(4.0, Tp=10.0))
    np.testing.assert_allclose(r1.mean_added_resistance, 2000.0, rtol=2e-4)
    R = 5000 * np.exp(-(((omega - 0.8) / 0.15) ** 2))
    r2 = seaway(_unit_heave(omega, steady={"added_resistance": np.broadcast_to(R, (1, 3, 6000))}, n_omega=6000), J1)
    np.testing.assert_allclose(r2.mean_added_resistance, 3740.14, rtol=1e-4)
    np.testing.assert_allclose(r2.power_increase(eta_D=1.0), 0.0)  # speed 0: no power


def test_narrow_spectrum_mean_added_resistance_tends_to_the_regular_wave_value(wigley):
    # 2∫R S dω -> R(ωp)·2m0 as the spectrum narrows onto ωp (a node of the run's grid); the linear interpolation
    # between nodes has a kink there, so the error falls linearly with the width: halving it halves the error
    _, _, strip = wigley
    R = strip.added_resistance("exact", "free")
    wp = float(strip.omega[6])
    errors = []
    for width in (0.01, 0.005, 0.0025):
        w = np.linspace(wp * (1 - 6 * width), wp * (1 + 6 * width), 801)
        spec = Spectrum.from_table(w, np.exp(-0.5 * ((w - wp) / (width * wp)) ** 2))
        r = seaway(strip, spec, n_omega=8000)
        regular = R[:, :, 6] * 2 * spec.moment(0)  # ζa² = 2 m0 (SEAWAY.md (34))
        errors.append(np.abs(r.mean_added_resistance / regular - 1))
    assert np.all(errors[-1] < 0.04)
    np.testing.assert_allclose(errors[2] / errors[1], 0.5, atol=0.02)
    np.testing.assert_allclose(errors[1] / errors[0], 0.5, atol=0.02)


def test_short_crested_spreading_sums_over_headings():
    # heave RAO 1 everywhere: short-crested significant heave stays Hs; beam-only sway RAO gets spread
    omega = np.linspace(0.05, 8, 80)
    hd = np.arange(0, 181, 15.0)
    rao = np.zeros((1, hd.size, omega.size, 6), complex)
    rao[..., 2] = 1.0
    rao[..., 1] = np.sin(np.radians(hd))[None, :, None]  # sway ∝ sin β, odd in the mirror
    tr = from_arrays(omega, hd, [0.0], rao, L=100.0, g=G)
    r = seaway(tr, Spectrum.ittc(2.0, Tp=9.0), spreading=Spreading.cosn(2))
    np.testing.assert_allclose(r.significant("heave"), 2.0, rtol=5e-4)
    # sin² averaged with cos² spreading around β̄: (1 + sin²β̄)/2 -> ... E[sin²(β̄+θ)] = ½ - ¼ cos 2β̄ (n = 2)
    expect = 0.5 - 0.25 * np.cos(2 * np.radians(hd))
    np.testing.assert_allclose(r.moment("sway", 0)[0] / r.moment("heave", 0)[0], expect, rtol=1e-9)


def test_formula_side_goes_through_the_same_statistics(wigley):
    hull, cond, strip = wigley
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)
        form = engine.solve_formulas(hull.particulars, cond)
    sp = Spectrum.ittc(0.05, Tp=1.5)
    rf = seaway(form, sp, points=[Point("bow", 1.2)])
    assert np.all(np.isfinite(rf.significant("heave"))) and np.all(np.isnan(rf.rms("roll")))
    assert np.all(np.isnan(rf.rms("lateral_acceleration@bow")))
    assert np.all(np.isfinite(rf.mean_added_resistance[:, 1:]))


def test_engine_seaway_is_callable_and_bad_inputs_name_the_field(wigley):
    _, _, strip = wigley
    r = engine.seaway(strip, engine.Spectrum.ittc(0.05, Tp=1.5), points=[engine.SeawayPoint("bow", 1.2)])
    assert r.significant("vertical_acceleration@bow").shape == (2, 4)
    with pytest.raises(engine.InputError) as e:
        r.rms("nonsense@bow")
    assert e.value.problems[0].field == "response"
    with pytest.raises(engine.InputError) as e:
        engine.SeawayPoint("x", math.nan)
    assert e.value.problems[0].field == "point x.x"
    with pytest.raises(engine.InputError) as e:
        engine.seaway(strip, "JONSWAP")
    assert e.value.problems[0].field == "spectrum"


def test_labelled_dataset_carries_units(wigley):
    _, _, strip = wigley
    ds = seaway(strip, Spectrum.ittc(0.05, Tp=1.5), points=[Point("bow", 1.2)]).to_xarray()
    assert ds["seaway_rms"].attrs["units"] == "per response"
    assert ds["response_unit"].sel(response="vertical_acceleration@bow").item() == "m/s²"
    assert ds["mean_added_resistance"].attrs["units"] == "N"
    assert ds["seaway_significant"].sel(response="heave").shape == (2, 4)
