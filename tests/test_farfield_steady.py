"""Wave-induced steady forces, seed 001 (146)-(151), against brute-force k-integration.

Synthetic Kochin inputs: smooth source and doublet distributions Q, M vanishing at the ends (the
assumption of the tails (162)), for which the semi-infinite integrals of (146)-(148) converge, so they
can be integrated directly (adaptive quadrature, endpoint roots removed by k = b ± t²) without the
seed's subtraction (160) and Fourier tails (168)-(203): an independent check of both.
"""

import dataclasses
import math

import numpy as np
import pytest
from scipy.integrate import quad_vec

from seasheet.engine import InputError
from seasheet.engine.farfield import FarFieldOptions, KochinInputs, steady_forces
from seasheet.engine.farfield.kochin3d import kochin_functions, source_strengths
from seasheet.engine.farfield.simpson import simpson_exp
from seasheet.engine.farfield.steady import steady_forces_all

L, B, G = 2.0, 0.3, 9.81
A = L / 2
NX = 121
X = np.linspace(-A, A, NX)
GX, GW = np.polynomial.legendre.leggauss(300)


def Qf(xn):
    return (1 - xn**2) ** 3 * (1.0 + 0.5 * xn + 0.3j * xn**2)


def Mf(xn):
    return (1 - xn**2) ** 3 * (0.4 - 0.7j * xn + 0.2 * xn**3)


def make(U, omega0, beta, qf=Qf, mf=Mf, rad=None, motions=None, failed=None):
    U, omega0, beta = (np.atleast_1d(np.asarray(v, float)) for v in (U, omega0, beta))
    n = max(U.size, omega0.size, beta.size)
    U, omega0, beta = (np.broadcast_to(v, (n,)).copy() for v in (U, omega0, beta))
    k0 = omega0**2 / G
    omega = omega0 - k0 * U * np.cos(beta)
    # σ7 = Qf, μ7 = Mf (the inputs carry them without e^{iℓx}): Q = Qf e^{iℓx}, M = Mf e^{iℓx}
    dif = np.stack([np.broadcast_to(qf(X / A), (n, NX)), np.broadcast_to(mf(X / A), (n, NX))], axis=-1) + 0j
    return KochinInputs(
        x=X, L=L, B=B, g=G, U=U, omega0=omega0, omega=omega, beta=beta,
        kochin_rad=np.zeros((n, NX, 4), complex) if rad is None else rad,
        kochin_dif_exact=dif, kochin_dif_nsm=0.5 * dif,
        motions_exact=np.zeros((n, 6), complex) if motions is None else motions,
        motions_nsm=np.zeros((n, 6), complex) if motions is None else motions,
        failed=np.zeros(n, bool) if failed is None else failed)


def brute(U, omega0, beta, span=150.0):
    """(146)-(148) by adaptive quadrature of the full integrands; returns R̄, Ȳ, N̄ / (ρ g ζa²)."""
    k0 = omega0**2 / G * A
    om = omega0 - omega0**2 / G * U * math.cos(beta)
    K, tau, eps = om**2 / G * A, U * om / G, U**2 / (G * A)
    cb, sb = k0 * math.cos(beta), k0 * math.sin(beta)

    ell = -k0 * math.cos(beta)  # ℓ·a (4)

    def kochin(k):
        e = np.exp(1j * (k + ell) * GX) * GW  # Q e^{ikx} = σ7 e^{i(k+ℓ)x}
        q, m = Qf(GX), Mf(GX)
        return e @ q, e @ m, e @ (1j * GX * q), e @ (1j * GX * m)

    def F(k):  # the numerators of (146)-(148) times √(κ²−k²)⁻¹ are formed by the callers
        C, S, Cp, Sp = kochin(k)
        kap = K + 2 * tau * k + eps * k * k
        s2 = kap * kap - k * k
        sym = (abs(C) ** 2 + s2 / kap**2 * abs(S) ** 2) * kap
        return np.array([sym * (k - cb), 2 * np.imag(C * np.conj(S)) * s2 - sym * sb,
                         np.real(Cp * np.conj(S) - Sp * np.conj(C)) * s2]), kap

    def semi(b, direction, sign):
        def f(t):
            k = b + direction * t * t
            v, kap = F(k)
            s = math.sqrt(max(kap * kap - k * k, 1e-300))
            return sign * 2 * t * v / s
        return quad_vec(f, 0.0, math.sqrt(span), epsabs=1e-12, epsrel=1e-11, limit=4000)[0]

    tot = np.zeros(3)
    if eps == 0:
        k2, k3, k1, k4 = -K, K, -math.inf, math.inf
    else:
        s1 = math.sqrt(1 + 4 * tau)
        k1, k2 = -(1 + 2 * tau + s1) / (2 * eps), -2 * K / (1 + 2 * tau + s1)
        tot += semi(k1, -1.0, -1.0)
    if eps == 0 or tau < 0.25:
        if eps > 0:
            s4 = math.sqrt(1 - 4 * tau)
            k3, k4 = 2 * K / (1 - 2 * tau + s4), (1 - 2 * tau + s4) / (2 * eps)
            tot += semi(k4, 1.0, 1.0)

        def fin(th):
            k = 0.5 * (k3 + k2) + 0.5 * (k3 - k2) * math.sin(th)
            v, kap = F(k)
            rest = math.sqrt((1.0 if eps == 0 else eps * (k - k1)) * (1.0 if eps == 0 else eps * (k4 - k)))
            return v / rest
        tot += quad_vec(fin, -math.pi / 2, math.pi / 2, epsabs=1e-12, epsrel=1e-11, limit=4000)[0]
    else:
        tot += semi(k2, 1.0, 1.0)
    C, S, Cp, Sp = kochin(cb)
    H, Hp = C + 1j * math.sin(beta) * S, Cp + 1j * math.sin(beta) * Sp  # (151)
    R = A * tot[0] / (4 * math.pi * k0)
    Y = -A * tot[1] / (4 * math.pi * k0)
    N = A**2 * (tot[2] / (4 * math.pi * k0) - 0.5 * math.sin(beta) * np.real(Hp + (tau + cb * eps) / k0 * H))
    return np.array([R, Y, N])


def omega0_for(lam_over_L):
    return math.sqrt(2 * math.pi / (lam_over_L * L) * G)


def omega0_for_tau(tau, U, beta):
    # τ = U(ω0 − ω0² U cosβ / g)/g solved for ω0 (N.3)
    w = tau * G / U
    return w * 2 / (1 + math.sqrt(1 - 4 * tau * math.cos(beta)))


CASES = [  # (U m/s, ω0 rad/s, β deg): regimes of (149)
    (0.0, omega0_for(1.0), 135.0),      # U = 0: only −K < k < K
    (0.3, omega0_for(1.0), 135.0),      # τ ≈ 0.19 < 1/4
    (0.9, omega0_for(1.2), 135.0),      # τ ≈ 0.62 > 1/4
    (1.2, omega0_for(1.0), 120.0),      # τ ≈ 0.91
    (0.6, omega0_for(0.8), 60.0),       # following-quartering seas, region I
    (0.9, omega0_for_tau(0.249, 0.9, math.radians(135)), 135.0),   # just below 1/4
    (0.9, omega0_for_tau(0.2499, 0.9, math.radians(135)), 135.0),
    (0.9, omega0_for_tau(0.2501, 0.9, math.radians(135)), 135.0),  # just above 1/4
    (0.9, omega0_for_tau(0.251, 0.9, math.radians(135)), 135.0),
]


@pytest.mark.parametrize("U,omega0,beta_deg", CASES)
def test_steady_forces_equal_brute_force(U, omega0, beta_deg):
    beta = math.radians(beta_deg)
    sf = steady_forces(make(U, omega0, beta), "exact", "fixed", rho=1 / G)  # ρg = 1
    got = np.array([sf.added_resistance[0], sf.sway_force[0], sf.yaw_moment[0]])
    ref = brute(U, omega0, beta)  # source: scipy quad_vec of (146)-(148), see brute()
    scale = np.abs(ref).max()
    # 2e-5: the stations' piecewise-quadratic Q (121 stations) against the analytic Q of brute()
    assert np.all(np.abs(got - ref) < 2e-5 * scale), (got, ref)


def test_zero_speed_is_the_limit_of_small_speed():
    om0, beta = omega0_for(1.0), math.radians(150)
    vals = [steady_forces(make(U, om0, beta), "exact", "fixed", rho=1 / G) for U in (0.0, 1e-4, 1e-2)]
    R = [v.added_resistance[0] for v in vals]
    assert abs(R[1] - R[0]) < 1e-4 * abs(R[0])
    assert abs(R[2] - R[0]) < 1e-2 * abs(R[0])
    assert abs(R[2] - R[0]) > abs(R[1] - R[0])


def test_head_seas_on_a_symmetric_distribution_give_no_sway_or_yaw():
    sf = steady_forces(make([0.0, 0.5], omega0_for(0.7), math.pi, mf=lambda x: 0 * x), "exact", "fixed")
    assert np.all(np.abs(sf.sway_force) <= 1e-12 * np.abs(sf.added_resistance))
    assert np.all(np.abs(sf.yaw_moment) <= 1e-12 * L * np.abs(sf.added_resistance))
    assert np.all(sf.added_resistance > 0)


def test_waves_from_the_other_side_mirror_sway_and_yaw():
    # a symmetric hull in waves from starboard (β → −β): M changes sign; R̄ stays, Ȳ and N̄ change sign
    om0, U = omega0_for(0.9), 0.5
    a = steady_forces(make(U, om0, math.radians(135)), "exact", "fixed")
    b = steady_forces(make(U, om0, math.radians(-135), mf=lambda x: -Mf(x)), "exact", "fixed")
    assert np.allclose(b.added_resistance, a.added_resistance, rtol=1e-12)
    assert np.allclose(b.sway_force, -a.sway_force, rtol=1e-12)
    assert np.allclose(b.yaw_moment, -a.yaw_moment, rtol=1e-12)


def test_free_body_superposes_radiation_with_the_motions():
    # (138): C = C7 − (ωω0/g) Σ X_j C_j with Q5 = −(x − U/iω) σ3 and M6 = (x − U/iω) μ2 (134)
    rng = np.random.default_rng(7)
    rad = (rng.normal(size=(1, NX, 4)) + 1j * rng.normal(size=(1, NX, 4))) * (1 - (X / A) ** 2)[None, :, None]
    X6 = rng.normal(size=(1, 6)) + 1j * rng.normal(size=(1, 6))
    U, om0, beta = 0.6, omega0_for(1.1), math.radians(150)
    inp = make(U, om0, beta, rad=rad, motions=X6)
    Q, M = source_strengths(inp, "exact", "free")
    Q7, M7 = source_strengths(inp, "exact", "fixed")
    om = inp.omega[0]
    f = om * om0 / G
    lever = X - U / (1j * om)
    s1, m2, s3, m4 = rad[0].T
    x1, x2, x3, x4, x5, x6 = X6[0]
    assert np.allclose(Q[0], Q7[0] - f * (x1 * s1 + x3 * s3 + x5 * (-lever * s3)), atol=1e-13)
    assert np.allclose(M[0], M7[0] - f * (x2 * m2 + x4 * m4 + x6 * (lever * m2)), atol=1e-13)
    # (139), (150): the 3D Kochin functions are the Simpson-e^{ikx} integrals of these strengths, the
    # diffraction part as σ7 under e^{i(k+ℓ)x} (the incident-wave phase carried exactly)
    k = np.array([-3.0, 0.5, 7.0])
    C, S, Cp, Sp = kochin_functions(inp, k, "exact", "free")
    ell = -inp.k0[0] * math.cos(beta)
    s7, m7 = inp.kochin_dif_exact[0, :, 0], inp.kochin_dif_exact[0, :, 1]
    qr, mr = Q[0] - Q7[0], M[0] - M7[0]
    xn, ka, kd = X / A, k * A, (k + ell) * A
    assert np.allclose(C[0], A * (simpson_exp(xn, s7, kd) + simpson_exp(xn, qr, ka)), rtol=1e-12)
    assert np.allclose(S[0], A * (simpson_exp(xn, m7, kd) + simpson_exp(xn, mr, ka)), rtol=1e-12)
    assert np.allclose(Cp[0], A**2 * (simpson_exp(xn, 1j * xn * s7, kd) + simpson_exp(xn, 1j * xn * qr, ka)), rtol=1e-12)
    assert np.allclose(Sp[0], A**2 * (simpson_exp(xn, 1j * xn * m7, kd) + simpson_exp(xn, 1j * xn * mr, ka)), rtol=1e-12)
    # and close to the rule applied to Q, M themselves (the seed's literal (139)): the stations resolve e^{iℓx}
    assert np.allclose(C[0], A * simpson_exp(xn, Q[0], ka), rtol=1e-5)


def test_fixed_equals_free_without_motions_and_methods_are_separate():
    inp = make([0.0, 0.7], omega0_for(0.8), math.radians(135))
    allf = steady_forces_all(inp, rho=1025.0)
    for m in ("exact", "nsm"):
        assert np.allclose(allf[(m, "free")].added_resistance, allf[(m, "fixed")].added_resistance, rtol=1e-13)
    # the NSM diffraction of make() is half the EXACT one: quadratic forces scale by 1/4
    assert np.allclose(allf[("nsm", "fixed")].added_resistance, 0.25 * allf[("exact", "fixed")].added_resistance,
                       rtol=1e-12)


def test_nondimensional_forms_243():
    sf = steady_forces(make(0.5, omega0_for(1.0), math.radians(135)), rho=1000.0)
    rg = 1000.0 * G
    assert np.allclose(sf.nondim("R'"), sf.added_resistance / (rg * B**2 / L))
    assert np.allclose(sf.nondim("Y'"), sf.sway_force / (rg * B**2 / L))
    assert np.allclose(sf.nondim("N'"), sf.yaw_moment / (rg * L * B))
    with pytest.raises(InputError):
        sf.nondim("X'")


def test_failed_conditions_are_nan_and_region_iii_is_computed():
    inp = make([0.5, 0.5, 0.5], omega0_for(1.0), math.radians(135), failed=np.array([False, True, False]))
    inp.kochin_dif_exact[1] = np.nan  # what the strip run leaves for a failed condition
    sf = steady_forces(inp)
    assert np.isfinite(sf.added_resistance[0]) and np.isnan(sf.added_resistance[1])
    assert any("failed" in n for n in sf.notes)
    # region III of Note 1: a signed ω < 0 (the ship overtakes the waves) is computed (checked against
    # direct quadrature at the signed ω in tests/test_farfield_following.py)
    om0 = 2.0
    Uiii = 2 * G / om0  # U cos 0 > c = g/ω0
    sf3 = steady_forces(make(Uiii, om0, 0.0))
    assert np.isfinite(sf3.added_resistance[0]) and any("region III" in n for n in sf3.notes)


def test_bad_choices_raise_input_error():
    inp = make(0.5, omega0_for(1.0), math.radians(135))
    with pytest.raises(InputError) as e:
        steady_forces(inp, method="stf", motion="moving")
    assert {p.field for p in e.value.problems} == {"method", "motion"}
    with pytest.raises(InputError) as e:
        steady_forces(inp, options=FarFieldOptions(n_theta=2, end_treatment="smooth", k_span=-1.0))
    assert {p.field for p in e.value.problems} == {"n_theta", "end_treatment", "k_span"}
    with pytest.raises(InputError) as e:
        steady_forces(inp, rho=-1.0)
    assert e.value.problems[0].field == "rho"


def test_cutoff_far_out_agrees_with_the_fourier_tails():
    # smooth Q: integrating the full integrand up to a far cut-off equals subtraction + analytic tails
    inp = make([0.3, 0.9], omega0_for(1.0), math.radians(135))
    a = steady_forces(inp, "exact", "fixed")
    b = steady_forces(inp, "exact", "fixed", options=FarFieldOptions(end_treatment="cutoff", cutoff_kL=2 * 300.0))
    for f in ("added_resistance", "sway_force", "yaw_moment"):
        va, vb = getattr(a, f), getattr(b, f)
        assert np.allclose(va, vb, rtol=0, atol=2e-5 * np.abs(va).max())


def test_moving_the_body_along_x_transfers_the_yaw_moment():
    # The same body x0 further forward in the same waves (U = 0): R̄ and Ȳ unchanged, and from (148)
    # with C′ → C′ + ix0C, Ŝ′ → Ŝ′ + ix0Ŝ (150), H′ → H′ + ix0H (151):
    #   ΔN̄ = x0 [Ȳ + T2 + ½ sin β Im H],   T2 = −(sin β/4π) ∫ (|C|² + |S|²) κ/√(κ² − k²) dk,
    # which is x0·Ȳ when energy is conserved (T2 = −½ sin β Im H, the optical theorem); the synthetic
    # Q, M do not conserve it, so the full expression is checked. Also exercises a = max|x| > L/2.
    om0, beta, x0 = omega0_for(0.9), math.radians(135), 0.3
    base = make(0.0, om0, beta)
    shifted = dataclasses.replace(base, x=base.x + x0)  # σ7, μ7 per section unchanged; e^{iℓx} at the new x
    a = steady_forces(base, "exact", "fixed", rho=1 / G)  # ρg = 1
    b = steady_forces(shifted, "exact", "fixed", rho=1 / G)
    K = k0 = om0**2 / G
    th = np.linspace(0, np.pi, 20001)
    k = K * np.cos(th)
    C, S, _, _ = kochin_functions(base, k, "exact", "fixed")
    Sf = np.abs(np.sin(th)) * S[0]  # √(κ² − k²)/κ Ŝ at U = 0
    T2 = -math.sin(beta) / (4 * math.pi) * np.trapezoid((np.abs(C[0]) ** 2 + np.abs(Sf) ** 2) * K, th)
    Ch, Sh, _, _ = kochin_functions(base, np.array([k0 * math.cos(beta)]), "exact", "fixed")
    H = Ch[0, 0] + 1j * math.sin(beta) * Sh[0, 0]
    scale = np.abs([a.added_resistance, a.sway_force]).max()
    assert np.allclose(b.added_resistance, a.added_resistance, rtol=0, atol=1e-9 * scale)
    assert np.allclose(b.sway_force, a.sway_force, rtol=0, atol=1e-9 * scale)
    expected = a.yaw_moment + x0 * (a.sway_force + T2 + 0.5 * math.sin(beta) * H.imag)
    assert np.allclose(b.yaw_moment, expected, rtol=0, atol=1e-6 * scale * L)
    assert abs(b.yaw_moment[0] - a.yaw_moment[0]) > 0.01 * x0 * scale  # the transfer is not trivially zero
