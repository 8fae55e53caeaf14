"""Steady forces of the modified Wigley hull from the strip run: the features seed 001 §8.3 describes
for Fig. 9 (Fn 0.15, β 135°), head-sea symmetry, the zero-speed short-wave limit, and convergence in
quadrature, Fourier terms and sections (the numbers are listed in docs/farfield.md)."""

import dataclasses

import numpy as np
import pytest
from scipy.integrate import quad

from seasheet import engine
from seasheet.engine.farfield import FarFieldOptions, kochin_functions
from seasheet.engine.farfield.steady import steady_forces_all

LAM = np.array([0.3, 0.4, 0.5, 0.6, 0.7, 0.75, 0.8, 0.85, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.8, 2.0, 2.2,
                2.5, 3.0])


@pytest.fixture(scope="module")
def fig9():
    hull = engine.example_hull("modified-wigley")
    res = engine.solve_strip(hull, engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=LAM))
    assert not res.failures
    return res


def subset(ki, sel):
    """The same far-field inputs for some conditions only."""
    per_cond = ("U", "omega0", "omega", "beta", "kochin_rad", "kochin_dif_exact", "kochin_dif_nsm",
                "motions_exact", "motions_nsm", "failed")
    return dataclasses.replace(ki, **{f: np.asarray(getattr(ki, f))[sel] for f in per_cond})


def rprime(res, method, motion):
    rg = res.rho * res.g
    return res.added_resistance(method, motion).ravel() / (rg * res.B**2 / res.L)


@pytest.mark.parametrize("method", ["exact", "nsm"])
def test_free_body_peak_and_roll_hump(fig9, method):
    # source: seed 001 §8.3 (Fig. 9): maximum near λ/L 0.8 (heave/pitch resonance shifted by β = 135°),
    # a sudden rise near λ/L 1.5 (roll resonance, no viscous roll damping)
    free = rprime(fig9, method, "free")
    assert 0.7 <= LAM[np.argmax(free)] <= 0.9
    assert free[LAM == 1.5][0] > free[LAM == 1.2][0]
    assert free[LAM == 1.5][0] > free[LAM == 1.4][0] and free[LAM == 1.5][0] > free[LAM == 1.6][0]


@pytest.mark.parametrize("method", ["exact", "nsm"])
def test_long_waves_free_body_vanishes_fixed_body_does_not(fig9, method):
    # source: seed 001 §8.3: for λ/L > 2 the free-body steady forces nearly vanish (diffraction and
    # radiation cancel), the fixed-body ones do not
    free, fixed = rprime(fig9, method, "free"), rprime(fig9, method, "fixed")
    long = LAM >= 2.2
    assert np.all(np.abs(free[long]) < 0.05 * free.max())
    assert np.all(fixed[long] > 3 * np.abs(free[long]))
    for name in ("sway_force", "yaw_moment"):
        f = np.abs(getattr(fig9, name)(method, "free").ravel())
        assert np.all(f[long] < 0.05 * f.max())


def test_exact_exceeds_nsm_in_short_waves(fig9):
    # source: seed 001 §8.3: large EXACT-NSM differences in short waves (the bow reflection of the
    # direct diffraction solution)
    ex, ns = rprime(fig9, "exact", "fixed"), rprime(fig9, "nsm", "fixed")
    short = LAM <= 0.5
    assert np.all(ex[short] > 1.5 * ns[short])


def test_sway_force_pushes_to_lee_and_is_largest_in_short_waves(fig9):
    # waves from port bow (β = 135°): the drift force is toward +y (starboard) for the fixed body
    y = fig9.sway_force("exact", "fixed").ravel()
    assert np.all(y[LAM <= 2.0] > 0)
    assert y[0] > y[-1]


def test_head_seas_symmetric_hull_has_no_sway_force_or_yaw_moment():
    hull = engine.example_hull("modified-wigley")
    res = engine.solve_strip(hull, engine.Conditions(froude=[0.0, 0.2], headings_deg=180.0,
                                                     wavelength_ratios=[0.4, 0.8, 1.5]))
    for method in ("exact", "nsm"):
        for motion in ("fixed", "free"):
            R = np.abs(res.added_resistance(method, motion))
            assert np.all(np.abs(res.sway_force(method, motion)) < 1e-9 * R.max())
            assert np.all(np.abs(res.yaw_moment(method, motion)) < 1e-9 * res.L * R.max())


def faltinsen_rprime(b_over_a, B, L):
    """Wall-reflection limit of Faltinsen et al. (1980, 13th ONR Symp.) for head seas at U = 0:
    R̄ = ½ρgζa² ∫ sin²θ n_x dl over the lit (fore) waterline, here for η = (1 − ξ²)(1 + 0.2ξ²) (244)."""
    def f(xi):
        slope = b_over_a * (-2 * xi * (1 + 0.2 * xi**2) + 0.4 * xi * (1 - xi**2))  # dy/dx of the waterline
        return (-slope) ** 3 / (1 + slope**2)
    a = L / 2
    return 2 * 0.5 * a * quad(f, 0.0, 1.0)[0] / (B**2 / L)  # both sides; R̄/(ρgζa² B²/L)


def test_zero_speed_short_waves_approach_the_wall_reflection_limit():
    hull = engine.example_hull("modified-wigley")
    lam = np.array([0.5, 0.4, 0.3, 0.25, 0.2, 0.15])
    res = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=lam))
    r = rprime(res, "exact", "fixed")
    limit = faltinsen_rprime(0.15, 0.3, 2.0)  # source: Faltinsen's formula, integrated by scipy quad
    assert 0.17 < limit < 0.175
    gap = r - limit
    assert np.all(gap > 0) and np.all(np.diff(gap) < 0)  # monotonically toward the limit from above
    assert gap[-1] < 0.5 * gap[0]


def test_quadrature_and_fourier_convergence_three_figures(fig9):
    # the defaults against 4× the quadrature points, Fourier terms and span (table in docs/farfield.md)
    ki = subset(fig9.kochin_inputs, [0, 2, 6, 11, 14, 20])
    base = steady_forces_all(ki, fig9.rho)
    fine = steady_forces_all(ki, fig9.rho, FarFieldOptions(n_theta=256, n_fourier=1024, panel_dk=1.0,
                                                            n_gauss_panel=6, k_span=480.0))
    for key in base:
        for name in ("added_resistance", "sway_force", "yaw_moment"):
            a, b = getattr(base[key], name), getattr(fine[key], name)
            peak = np.abs(b).max()
            assert np.all(np.abs(a - b) < 5e-4 * np.maximum(np.abs(b), 0.1 * peak)), (key, name)


@pytest.mark.slow
def test_section_convergence_default_grows_cutoff_converges():
    # docs/farfield.md: with Q(±1) ≠ 0 in the limit (bow reflection) the default keeps growing with the
    # number of sections at U > 0 (≈ +15 % per doubling, fixed body, λ/L 0.5, Fn 0.15, β 135°) while it
    # converges at U = 0; the cut-off treatment converges at U > 0 too
    hull = engine.example_hull("modified-wigley")
    out = {}
    for n in (30, 60, 120, 240):
        res = engine.solve_strip(hull.with_sections(n), engine.Conditions(froude=[0.0, 0.15], headings_deg=135.0,
                                                                          wavelength_ratios=0.5))
        ki = res.kochin_inputs
        d = steady_forces_all(ki, res.rho)[("exact", "fixed")].added_resistance
        c = steady_forces_all(ki, res.rho, FarFieldOptions(end_treatment="cutoff"))[("exact", "fixed")].added_resistance
        out[n] = (d[0], d[1], c[1])
    u0 = np.array([out[n][0] for n in (30, 60, 120, 240)])
    dflt = np.array([out[n][1] for n in (30, 60, 120, 240)])
    cut = np.array([out[n][2] for n in (30, 60, 120, 240)])
    steps0 = np.abs(np.diff(u0)) / u0[1:]
    assert steps0[-1] < 0.02 and steps0[-1] < steps0[0]  # converging at U = 0
    growth = dflt[1:] / dflt[:-1] - 1
    assert np.all((growth > 0.08) & (growth < 0.25))  # keeps growing at U > 0
    assert abs(cut[-1] / cut[-2] - 1) < 0.005  # the cut-off converges


def test_zero_speed_energy_balance_of_the_fixed_body_in_beam_seas():
    # Energy conservation (optical theorem) at U = 0 in this normalisation: the scattered-wave energy
    # (1/4π)∫(|C|² + |S|²) K/√(K² − k²) dk equals ½ Im H(k0, β) (151). Strip theory conserves it only
    # approximately in 3D (2D diffraction per section); in beam seas it holds within a few per cent
    # (0.483, 0.524, 0.498 × Im H at λ/L 0.5, 1, 2), in head seas to about 20 % (docs/farfield.md).
    hull = engine.example_hull("modified-wigley")
    res = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=90.0, wavelength_ratios=[0.5, 1.0, 2.0]))
    ki = res.kochin_inputs
    th = np.linspace(0.0, np.pi, 4001)[1:-1]
    for i in range(ki.omega.size):
        K, k0, beta = ki.omega[i] ** 2 / ki.g, ki.k0[i], ki.beta[i]
        k = K * np.cos(th)
        C, S, _, _ = kochin_functions(ki, k, "exact", "fixed")
        Sf = np.sqrt(K**2 - k**2) / K * S[i]
        E = np.trapezoid((np.abs(C[i]) ** 2 + np.abs(Sf) ** 2) * K, th) / (4 * np.pi)
        Ch, Sh, _, _ = kochin_functions(ki, np.array([k0 * np.cos(beta)]), "exact", "fixed")
        H = Ch[i, 0] + 1j * np.sin(beta) * Sh[i, 0]
        assert abs(E / (0.5 * H.imag) - 1) < 0.06


def test_zero_speed_short_waves_theta_rule_is_resolved():
    # at U = 0 only −K < k < K counts and 2K·a is long in short waves (λ/L 0.2: 31): the θ-panels must
    # follow the Kochin functions' oscillation. Reference: the independent brute force of
    # docs/farfield_check.md (cubic splines, adaptive quadrature): R' 0.350 (β 180°), 0.467 (β 135°);
    # 1 %: spline against Simpson interpolation of the same 61 stations (≤ 0.4 % at U = 0 there)
    hull = engine.example_hull("modified-wigley")
    res = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0], wavelength_ratios=0.2))
    ki = res.kochin_inputs
    scale = res.rho * res.g * res.B**2 / res.L
    a = steady_forces_all(ki, res.rho)[("exact", "fixed")].added_resistance / scale
    b = steady_forces_all(ki, res.rho, FarFieldOptions(theta_phase=0.5))[("exact", "fixed")].added_resistance / scale
    assert np.allclose(a, b, rtol=1e-8)
    assert a == pytest.approx([0.350, 0.467], rel=0.01)
