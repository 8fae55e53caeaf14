"""The seaway equation sheet's test cases, reference beside measured (the table in docs/seaway.md).

    python3 scripts/seaway_cases.py

References: the project's seaway equation sheet (SEAWAY.md §7, scipy quad with g = 9.81; S1 the pywafo
doctest). The unit tests (tests/test_seaway_*.py) assert the same values with their tolerances.
"""

from __future__ import annotations

import math

import numpy as np

from seasheet.engine.seaway import encounter, events, spectra, statistics
from seasheet.engine.seaway.analysis import seaway
from seasheet.engine.seaway.operability import percent_operable
from seasheet.engine.seaway.scatter import ScatterDiagram
from seasheet.engine.seaway.spectrum import Spectrum
from seasheet.engine.seaway.spreading import cos2s_constant, cosn_constant
from seasheet.engine.seaway.transfers import from_arrays

G = 9.81


def main():
    J1 = Spectrum.jonswap(4.0, 10.0, 3.3, normalisation="goda")
    b = Spectrum.ittc(6.5, Tp=10.0)
    pm = Spectrum.ittc(4.0, Tp=10.0)
    omega = np.linspace(0.05, 3.0, 60)
    rao = np.zeros((1, 1, omega.size, 6), complex)
    rao[..., 2] = 1.0
    head = seaway(from_arrays(omega, [180.0], [10.0], rao, L=100.0, g=G, n_omega=3000), J1)
    v = events.ochi_threshold_velocity(100.0, G)
    p_slam = events.probability(3.0, 2.25, 1.0, v)
    p_dw = events.probability(4.0, 2.25)
    w6 = np.linspace(0.01, 6.0, 6000)
    R = 5000 * np.exp(-(((w6 - 0.8) / 0.15) ** 2))
    rao6 = np.zeros((1, 1, w6.size, 6), complex)
    ar2 = seaway(from_arrays(w6, [180.0], [0.0], rao6, {"added_resistance": R[None, None]}, L=100.0, g=G,
                             n_omega=6000), J1).mean_added_resistance[0, 0]
    w12 = np.linspace(0.01, 12.0, 6000)  # the ω⁻⁵ tail beyond 6 rad/s holds 0.3 N of AR1
    ar1 = seaway(from_arrays(w12, [180.0], [0.0], rao6, {"added_resistance": np.full((1, 1, w12.size), 1000.0)},
                             L=100.0, g=G, n_omega=6000), Spectrum.ittc(4.0, Tp=10.0)).mean_added_resistance[0, 0]
    sc = ScatterDiagram.example()
    from scipy import integrate

    f = lambda we: float(encounter.encounter_spectrum(np.array(we), J1.density, 5.0, 0.0, G)[()])  # noqa: E731
    e2 = integrate.quad(f, 0, 0.4905, limit=400)[0] + integrate.quad(f, 0.4905, 20, limit=400)[0]
    w3 = encounter.wave_frequencies(np.array(0.2), 10.0, 0.0, G).ravel()
    rows = [
        ("S1", "Bretschneider Hs 6.5, Tp 10: S(1), S(2), S(3)", "1.69350993, 0.06352698, 0.00844783",
         ", ".join(f"{x:.8f}" for x in b.density(np.array([1.0, 2.0, 3.0])))),
        ("S2", "PM Hs 4, Tp 10: m0; T1; Tz; S(ωp)", "1.000000; 7.7177; 7.1037; 2.27993",
         f"{pm.moment(0):.6f}; {pm.T1_s:.4f}; {pm.Tz_s:.4f}; {float(pm.density(2 * math.pi / 10)):.5f}"),
        ("J1", "JONSWAP Goda: m0; m1; m2; T1; Tz; S(ωp)", "1.002416; 0.754903; 0.654817; 8.3433; 7.7740; 4.94571",
         f"{J1.moment(0):.6f}; {J1.moment(1):.6f}; {J1.moment(2):.6f}; {J1.T1_s:.4f}; {J1.Tz_s:.4f}; "
         f"{float(J1.density(2 * math.pi / 10)):.5f}"),
        ("J1t", "J1 on [0.05, 3]: m0; m2; m4", "1.000837; 0.626381; 0.756910",
         f"{J1.moment(0, 0.05, 3):.6f}; {J1.moment(2, 0.05, 3):.6f}; {J1.moment(4, 0.05, 3):.6f}"),
        ("J2", "JONSWAP exact C(3.3)", "0.655760", f"{spectra.jonswap_normalisation(3.3):.6f}"),
        ("J3", "DNV γ, Hs 8.1, Tp 12.7", "1.8558", f"{float(spectra.dnv_gamma(8.1, 12.7)):.4f}"),
        ("m0", "m0 = Hs²/16, JONSWAP exact γ 3.3, Hs 3", "0.5625", f"{Spectrum.jonswap(3, 9).moment(0):.6f}"),
        ("OH1", "Ochi-Hubble: m0; S(0.6); S(1.0)", "0.812500; 2.49573; 0.58875",
         "{:.6f}; {:.5f}; {:.5f}".format(Spectrum.ochi_hubble(((3, .6, 3), (2, 1, 2))).moment(0),
                                         *Spectrum.ochi_hubble(((3, .6, 3), (2, 1, 2))).density(np.array([.6, 1.])))),
        ("D1", "cos-2s s = 2; cos-n n = 2", "0.424413; 0.636620", f"{cos2s_constant(2):.6f}; {cosn_constant(2):.6f}"),
        ("E1", "head seas U 10: m0e; m2e; Tze (ω route)", "1.000837; 2.673874; 3.8441",
         f"{head.moment('heave', 0)[0, 0]:.6f}; {head.moment('heave', 2)[0, 0]:.6f}; "
         f"{head.zero_crossing_period('heave')[0, 0]:.4f}"),
        ("E2", "following U 5: ∫S_e dω_e over 3 branches", "1.002372", f"{e2:.6f}"),
        ("E3", "U 10, μ 0, ω_e 0.2: ω1, ω2, ω3", "0.27981, 0.70119, 1.15140", ", ".join(f"{x:.5f}" for x in w3)),
        ("R1", "m0 2.25, m2 1: 2√m0; 4√m0; Tz", "3.0; 6.0; 9.4248",
         f"{statistics.significant_amplitude(2.25):.1f}; {statistics.significant_double_amplitude(2.25):.1f}; "
         f"{statistics.zero_crossing_period(2.25, 1.0):.4f}"),
        ("R2", "R1 in 3 h: N; a_mp", "1145.92; 5.6301",
         f"{statistics.cycles(10800, 2.25, 1):.2f}; {statistics.most_probable_maximum(2.25, 1, 10800):.4f}"),
        ("SL1", "slamming: v_th; P; per hour", "2.9128; 1.9453e-3; 0.7431",
         f"{v:.4f}; {p_slam:.4e}; {events.per_hour(p_slam, 2.25, 1.0):.4f}"),
        ("SL2", "slamming Hs_lim, P 0.03", "5.3369",
         f"{events.hs_limit_probability(events.exponent_unit(3.0, 2.25 / 16, 1 / 16, v), 0.03):.4f}"),
        ("W1", "deck wetness: P; per hour", "2.8566e-2; 10.911", f"{p_dw:.4e}; {events.per_hour(p_dw, 2.25, 1.0):.3f}"),
        ("AR1", "R/ζa² 1000 const, Hs 4", "2000.0 N", f"{ar1:.1f} N"),
        ("AR2", "R/ζa² 5000 exp[−((ω−0.8)/0.15)²], J1", "3740.14 N", f"{ar2:.2f} N"),
        ("O1", "IACS table, Hs_lim 4 m", "68.5639 %", f"{percent_operable(np.full(18, 4.0), sc):.4f} %"),
        ("O2", "IACS table, Hs_lim 0.5 Tz", "78.2804 %", f"{percent_operable(0.5 * sc.periods_s, sc):.4f} %"),
    ]
    print("| case | quantity | reference | measured |\n|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
