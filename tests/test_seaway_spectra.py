"""Wave spectra and spreading (engine/seaway/spectra.py, spectrum.py, spreading.py) against SEAWAY.md §7.

Reference values: ../shared/SEAWAY.md section 7 and ../shared/data/seaway/test_cases.csv ("computed here"
by scipy quad with g = 9.81 unless stated; S1 from the pywafo doctest, wafo-project/pywafo@3380ebd9
src/wafo/spectrum/models.py); JONSWAP normalisation from ../shared/data/seaway/jonswap_normalisation.csv.
"""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.seaway import spectra
from seasheet.engine.seaway.spectrum import Spectrum
from seasheet.engine.seaway.spreading import Spreading, circle_weights, cos2s_constant, cosn_constant, heading_weights


def test_S1_pywafo_bretschneider_doctest():
    # source: pywafo Bretschneider(Hm0=6.5, Tp=10)((0,1,2,3)) doctest (SEAWAY.md §6, S1)
    s = Spectrum.ittc(6.5, Tp=10).density(np.array([0.0, 1.0, 2.0, 3.0]))
    np.testing.assert_allclose(s, [0.0, 1.69350993, 0.06352698, 0.00844783], rtol=1e-6, atol=1e-12)


def test_S2_periods_and_peak():
    # source: SEAWAY.md §7 S2 (computed by quad)
    s = Spectrum.ittc(4.0, Tp=10.0)
    assert s.moment(0) == pytest.approx(1.0, rel=1e-6)
    assert s.T1_s == pytest.approx(7.7177, rel=1e-4)
    assert s.Tz_s == pytest.approx(7.1037, rel=1e-4)
    assert float(s.density(2 * math.pi / 10)) == pytest.approx(2.27993, rel=1e-5)


def test_S3_constants_of_the_T1_and_Tz_forms():
    # source: SEAWAY.md §7 S3: A = 172.79 Hs²/T1⁴, B = 691.17/T1⁴; A = 124.03 Hs²/Tz⁴, B = 496.10/Tz⁴
    w = np.linspace(0.2, 3.0, 50)
    for kw, A, B in ((dict(T1=8.0), 172.79 / 8**4, 691.17 / 8**4), (dict(Tz=7.0), 124.03 / 7**4, 496.10 / 7**4)):
        np.testing.assert_allclose(Spectrum.ittc(2.0, **kw).density(w), spectra.two_parameter(w, 4 * A, B), rtol=2e-4)


@pytest.mark.parametrize("spec", [
    Spectrum.ittc(3.0, Tp=9.0), Spectrum.ittc(3.0, Tz=7.0), Spectrum.ittc(3.0, T1=8.0),
    Spectrum.jonswap(3.0, 9.0, 1.0), Spectrum.jonswap(3.0, 9.0, 3.3), Spectrum.jonswap(3.0, 9.0, 7.0),
    Spectrum.jonswap(5.0, Tz=8.0, gamma=2.0), Spectrum.pierson_moskowitz(4.0),
    Spectrum.ochi_hubble(((3.0, 0.6, 3.0), (2.0, 1.0, 2.0))), Spectrum.ochi_hubble(Hs=4.0),
], ids=lambda s: s.describe())
def test_m0_is_Hs_squared_over_16_for_every_spectrum(spec):
    # identity: Hs = 4√m0 (SEAWAY.md §0); JONSWAP normalised exactly (5)
    assert spec.moment(0) == pytest.approx(spec.Hs_m**2 / 16, rel=1e-8)


def test_table_spectrum_m0_and_periods():
    w = np.linspace(0.2, 3.0, 2001)
    ref = Spectrum.ittc(2.0, Tp=8.0)
    t = Spectrum.from_table(w, ref.density(w))
    assert t.moment(0) == pytest.approx(t.Hs_m**2 / 16, rel=1e-12)
    assert t.moment(0) == pytest.approx(ref.moment(0, 0.2, 3.0), rel=1e-5)  # trapezoid on 2001 points
    assert t.Tp_s == pytest.approx(8.0, rel=2e-3)


def test_J1_jonswap_goda_moments():
    # source: SEAWAY.md §7 J1 (Goda C, 0 < ω < ∞)
    s = Spectrum.jonswap(4.0, 10.0, 3.3, normalisation="goda")
    assert s.moment(0) == pytest.approx(1.002416, rel=1e-5)
    assert s.moment(1) == pytest.approx(0.754903, rel=1e-5)
    assert s.moment(2) == pytest.approx(0.654817, rel=1e-4)
    assert s.T1_s == pytest.approx(8.3433, rel=1e-4)
    assert s.Tz_s == pytest.approx(7.7740, rel=1e-4)
    assert float(s.density(2 * math.pi / 10)) == pytest.approx(4.94571, rel=1e-5)


def test_J1t_truncated_moments_and_m4_cutoff():
    # source: SEAWAY.md §7 J1t: on [0.05, 3] rad/s; m4 = 0.550/0.757/1.018 for cut-off 2/3/5 (diverges)
    s = Spectrum.jonswap(4.0, 10.0, 3.3, normalisation="goda")
    m = {n: s.moment(n, 0.05, 3.0) for n in (0, 1, 2, 4)}
    assert m[0] == pytest.approx(1.000837, rel=1e-5)
    assert m[1] == pytest.approx(0.748585, rel=1e-5)
    assert m[2] == pytest.approx(0.626381, rel=1e-4)
    assert m[4] == pytest.approx(0.756910, rel=1e-4)
    assert 2 * math.pi * math.sqrt(m[0] / m[2]) == pytest.approx(7.9422, rel=1e-4)
    assert 2 * math.pi * math.sqrt(m[2] / m[4]) == pytest.approx(5.7158, rel=1e-4)
    assert [round(s.moment(4, 0.05, c), 3) for c in (2.0, 5.0)] == [0.550, 1.018]
    with pytest.raises(engine.InputError) as e:
        s.moment(4)
    assert e.value.problems[0].field == "omega_max"


def test_J2_exact_normalisation_and_table():
    # source: SEAWAY.md J2 (C = 0.655760) and data/seaway/jonswap_normalisation.csv (C_exact, C_Goda)
    assert spectra.jonswap_normalisation(3.3) == pytest.approx(0.655760, rel=1e-5)
    for gamma, exact, goda in ((1.0, 1.0, 1.0), (2.0, 0.80281, 0.80107), (5.0, 0.53809, 0.53809),
                               (7.0, 0.44940, 0.44152)):
        assert spectra.jonswap_normalisation(gamma) == pytest.approx(exact, abs=6e-6)
        assert float(spectra.goda_normalisation(gamma)) == pytest.approx(goda, abs=6e-6)


def test_jonswap_period_ratios():
    # source: data/seaway/jonswap_normalisation.csv Tp/Tz, Tp/T1 exact at γ = 3.3: 1.2863, 1.1986
    s = Spectrum.jonswap(2.0, 10.0, 3.3)
    assert 10.0 / s.Tz_s == pytest.approx(1.2863, abs=1e-4)
    assert 10.0 / s.T1_s == pytest.approx(1.1986, abs=1e-4)
    assert Spectrum.jonswap(2.0, Tz=s.Tz_s, gamma=3.3).Tp_s == pytest.approx(10.0, rel=1e-9)


def test_J3_dnv_gamma():
    # source: SEAWAY.md §7 J3
    assert float(spectra.dnv_gamma(8.1, 12.7)) == pytest.approx(1.8558, rel=1e-4)


def test_J4_ittc1984_jonswap():
    # source: SEAWAY.md §7 J4 (155/944 constants already hold the γ 3.3 normalisation)
    from scipy import integrate

    f = lambda w, n: w**n * float(spectra.ittc1984_jonswap(w, 4.0, 8.0))  # noqa: E731
    m0, m1 = (integrate.quad(f, 0.05, 2, args=(n,), limit=200, points=[0.75])[0]
              + integrate.quad(f, 2, np.inf, args=(n,), limit=200)[0] for n in (0, 1))
    assert 4 * math.sqrt(m0) == pytest.approx(4.0023, rel=1e-4)
    assert 2 * math.pi * m0 / m1 == pytest.approx(8.0022, rel=1e-4)


def test_OH1_ochi_hubble():
    # source: SEAWAY.md §7 OH1
    s = Spectrum.ochi_hubble(((3.0, 0.6, 3.0), (2.0, 1.0, 2.0)))
    assert s.moment(0) == pytest.approx(0.8125, rel=1e-6)
    np.testing.assert_allclose(s.density(np.array([0.6, 1.0])), [2.49573, 0.58875], rtol=1e-5)


def test_pm_wind_form_is_the_hs_form():
    # identity: the PM wind form with Hs = 0.21 U²/g ... checked through A = α g², A = Hs² B/4 (eq. 2)
    s = Spectrum.pierson_moskowitz(4.0)
    g = engine.constants.G
    A = spectra.PM_ALPHA * g**2
    B = 4 * A / 4.0**2
    wind = (spectra.PM_BETA * g**4 / B) ** 0.25
    w = np.linspace(0.3, 2, 20)
    np.testing.assert_allclose(s.density(w), spectra.pierson_moskowitz_wind(w, wind, g), rtol=1e-10)


def test_D1_spreading_constants_and_integrals():
    # source: SEAWAY.md §1.4 / §7 D1 (constants verified ∫D = 1 there)
    from scipy import integrate

    for s, c in ((1, 0.318310), (2, 0.424413), (5, 0.646725), (10, 0.903278), (15, 1.101689)):
        assert cos2s_constant(s) == pytest.approx(c, rel=1e-6)
        assert integrate.quad(lambda t: float(Spreading.cos2s(s).density(t)), -math.pi, math.pi)[0] == \
            pytest.approx(1.0, rel=1e-9)
    for n, c in ((2, 2 / math.pi), (4, 0.848826), (6, 1.018592)):
        assert cosn_constant(n) == pytest.approx(c, rel=1e-6)
        assert integrate.quad(lambda t: float(Spreading.cosn(n).density(t)), -math.pi / 2, math.pi / 2)[0] == \
            pytest.approx(1.0, rel=1e-9)


def test_discrete_spreading_is_renormalised_on_the_run_headings():
    # SEAWAY.md §1.4 discretisation rule: Σ D Δθ = 1 exactly on the discrete grid
    from seasheet.engine.seaway.spreading import mirrored_headings

    ext, _, _ = mirrored_headings(np.arange(0, 181, 15.0))
    assert ext.size == 24
    assert circle_weights(ext).sum() == pytest.approx(2 * math.pi)
    W, cov = heading_weights(np.arange(0, 181, 15.0), ext, Spreading.cosn(2))
    np.testing.assert_allclose(W.sum(axis=1), 1.0, rtol=1e-12)
    np.testing.assert_allclose(cov, 1.0, atol=1e-12)  # trapezoid of cos² on 15° steps is exact
    W2, cov2 = heading_weights(np.arange(0, 181, 30.0), mirrored_headings(np.arange(0, 181, 30.0))[0],
                               Spreading.cos2s(10))
    np.testing.assert_allclose(W2.sum(axis=1), 1.0, rtol=1e-12)
    assert np.all(np.abs(cov2 - 1) < 0.01)


def test_bad_sea_state_input_names_every_field():
    with pytest.raises(engine.InputError) as e:
        Spectrum.ittc(0.0, Tp=100.0)
    assert {p.field for p in e.value.problems} == {"Hs", "Tp"}
    with pytest.raises(engine.InputError) as e:
        Spectrum.jonswap(-1.0, 5.0, gamma=0.5, sigma_a=0.0)
    assert {p.field for p in e.value.problems} == {"Hs", "gamma", "sigma_a"}
    with pytest.raises(engine.InputError) as e:
        Spectrum.ittc(2.0, Tz=7.0, Tp=9.0)
    assert e.value.problems[0].field == "T1/Tz/Tp"
    with pytest.raises(engine.InputError) as e:
        Spectrum.from_table([0.5, 0.4, 1.0], [1.0, -2.0, 0.0])
    assert {p.field for p in e.value.problems} == {"omega[1]", "density[1]"}
    with pytest.raises(engine.InputError):
        Spreading("cos-n", -1)


def test_public_names():
    s = engine.Spectrum.ittc(2.0, Tz=7.0)
    assert s.Tz_s == pytest.approx(7.0, rel=1e-9)
    assert engine.Spectrum.jonswap(2.0, 9.0).gamma == 3.3
    assert engine.Spectrum.pierson_moskowitz(4.0).Tp_s == pytest.approx(10.0, rel=1e-3)
