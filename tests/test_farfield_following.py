"""Steady forces at a negative encounter frequency (seed 001 Note 1 region III: the ship overtakes the waves).

The engine maps ω < 0 to the same flow at |ω| with conjugated amplitudes and heading β + π and then runs
seed 001's (146)-(148) unchanged (docs/farfield.md, "Negative encounter frequency"). The reference here does
not use that mapping: it integrates the momentum-flux integrals written directly at the signed ω,

    R̄/(ρgζa²) = (1/4πk0) ∫_{κ(k) > |k|} sgn(ω + kU) (|C|² + |S|²) κ (k − k0 cos β)/√(κ² − k²) dk,  etc.,

with the wave ranges found from the numerical roots of κ² − k² (a quartic) and the sign of each range from
ω + kU at its midpoint (the radiation condition: a wave with ω + kU < 0 leaves toward the other side), the
Kochin functions by Gauss quadrature of the analytic Q(x), M(x) of (134)-(138) at the signed ω, the
H-term of (148) at k = k0 cos β. Adaptive quadrature, no subtraction, no Fourier tails.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad_vec

from seasheet import engine
from seasheet.engine.farfield import FarFieldOptions, KochinInputs, steady_forces

L, B, G = 2.0, 0.3, 9.81
A = L / 2
NX = 121
X = np.linspace(-A, A, NX)
GX, GW = np.polynomial.legendre.leggauss(300)
W = (1 - GX**2) ** 3


def s7f(x):
    return (1 - x**2) ** 3 * (1.0 + 0.5 * x + 0.3j * x**2)


def m7f(x):
    return (1 - x**2) ** 3 * (0.4 - 0.7j * x + 0.2 * x**3)


def radf(x):  # [σ1, μ2, σ3, μ4]: smooth, closed ends
    w = (1 - x**2) ** 3
    return np.stack([w * (0.2 + 0.1j * x), w * (0.5 - 0.3j), w * (1.0 + 0.4j * x * x), w * (0.1 + 0.2j * x)], -1)


MOTIONS = np.array([0.3 - 0.2j, 0.7 + 0.1j, 1.1 - 0.4j, 0.2 + 0.5j, 0.4 - 0.3j, -0.2 + 0.6j])  # per m, about O


def make(U, omega0, beta, free=True):
    k0 = omega0**2 / G
    omega = omega0 - k0 * U * math.cos(beta)
    xn = X / A
    dif = np.stack([s7f(xn), m7f(xn)], -1)[None] + 0j
    X6 = (MOTIONS if free else np.zeros(6, complex))[None]
    a1 = lambda v: np.array([v], float)  # noqa: E731
    return KochinInputs(x=X, L=L, B=B, g=G, U=a1(U), omega0=a1(omega0), omega=a1(omega), beta=a1(beta),
                        kochin_rad=radf(xn)[None], kochin_dif_exact=dif, kochin_dif_nsm=0.5 * dif,
                        motions_exact=X6, motions_nsm=X6, failed=np.zeros(1, bool))


def wave_ranges(K, tau, eps, omega, U_a):
    """[(lo, hi, sign)] where κ(k) > |k| (non-dimensional k·a), sign = sgn(ω + kU), from the quartic's roots;
    ``U_a`` = U/a."""
    p = np.polymul([eps, 2 * tau, K], [eps, 2 * tau, K]) - np.array([0, 0, 1, 0, 0])  # κ² − k²
    r = np.sort(np.roots(p)[np.abs(np.roots(p).imag) < 1e-9].real)
    edges = np.concatenate([[-np.inf], r, [np.inf]])
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        mid = (lo + hi) / 2 if np.isfinite(lo + hi) else (hi - 1.0 if np.isinf(lo) else lo + 1.0)
        kap = K + 2 * tau * mid + eps * mid * mid
        if kap > abs(mid):
            out.append((lo, hi, math.copysign(1.0, omega + mid * U_a)))
    return out, np.roots(p)


def brute(U, omega0, beta, free=True, flip=None, span=150.0):
    """R̄, Ȳ, N̄ / (ρgζa²) at the signed ω; ``flip`` (index) reverses one range's sign (a wrong rule)."""
    k0d = omega0**2 / G
    om = omega0 - k0d * U * math.cos(beta)
    k0 = k0d * A
    K, tau, eps = om**2 / G * A, U * om / G, U**2 / (G * A)
    cb, sb = k0 * math.cos(beta), k0 * math.sin(beta)
    ell = -cb  # ℓ·a (4)
    xs = GX  # x/a
    f = om * omega0 / G  # ωω0/g (137), signed
    lever = xs * A - U / (1j * om)  # x − U/iω (134), signed ω
    s1, m2, s3, m4 = radf(xs).T
    X1, X2, X3, X4, X5, X6 = MOTIONS if free else np.zeros(6)
    qr = -f * (X1 * s1 + X3 * s3 - X5 * lever * s3)  # (134), (138)
    mr = -f * (X2 * m2 + X4 * m4 + X6 * lever * m2)
    q7, m7 = s7f(xs), m7f(xs)

    def kochin(k):  # C, Ŝ, C′, Ŝ′ per a (dimensional C = a·C here; C′ = a²·…)
        e7 = np.exp(1j * (k + ell) * xs) * GW
        er = np.exp(1j * k * xs) * GW
        q = e7 * q7 + er * qr
        m = e7 * m7 + er * mr
        return q.sum(), m.sum(), (1j * xs * q).sum(), (1j * xs * m).sum()

    def F(k):
        C, S, Cp, Sp = kochin(k)
        kap = K + 2 * tau * k + eps * k * k
        s2 = kap * kap - k * k
        sym = (abs(C) ** 2 + s2 / kap**2 * abs(S) ** 2) * kap  # (|C|² + |S|²) κ, S = √(1 − k²/κ²) Ŝ
        # numerators over √(κ² − k²): (146), (147) with Im{2CS*}κ = Im{2CŜ*}(κ²−k²)/√, (148) likewise
        return np.array([sym * (k - cb), 2 * np.imag(C * np.conj(S)) * s2 - sym * sb,
                         np.real(Cp * np.conj(S) - Sp * np.conj(C)) * s2])

    ranges, roots = wave_ranges(K, tau, eps, om, U / A)

    def rest(k, skip):  # √|Π_{j∉skip}(k − r_j)|·ε: κ² − k² = ε² Π_j (k − r_j)
        others = [r for j, r in enumerate(roots) if j not in skip]
        return eps * math.sqrt(abs(np.prod([k - r for r in others]).real))

    def idx(v):
        return int(np.argmin(np.abs(roots - v)))

    tot = np.zeros(3)
    for n, (lo, hi, sgn) in enumerate(ranges):
        sgn = -sgn if flip == n else sgn
        if np.isfinite(lo) and np.isfinite(hi):
            mid, half, skip = 0.5 * (lo + hi), 0.5 * (hi - lo), (idx(lo), idx(hi))

            def fin(th):
                k = mid + half * math.sin(th)
                return F(k) / rest(k, skip)  # dk/√(κ²−k²) = dθ/(ε√|rest|)
            tot += sgn * quad_vec(fin, -math.pi / 2, math.pi / 2, epsabs=1e-12, epsrel=1e-11, limit=4000)[0]
        else:
            b, d = (hi, -1.0) if np.isinf(lo) else (lo, 1.0)
            skip = (idx(b),)

            def semi(t):
                k = b + d * t * t
                return 2 * F(k) / rest(k, skip)  # dk/√ = 2 dt/(ε√|rest|)
            tot += sgn * quad_vec(semi, 0.0, math.sqrt(span), epsabs=1e-12, epsrel=1e-11, limit=4000)[0]
    C, S, Cp, Sp = kochin(cb)
    H, Hp = C + 1j * math.sin(beta) * S, Cp + 1j * math.sin(beta) * Sp  # (151)
    R = A * tot[0] / (4 * math.pi * k0)
    Y = -A * tot[1] / (4 * math.pi * k0)
    N = A**2 * (tot[2] / (4 * math.pi * k0) - 0.5 * math.sin(beta) * np.real(Hp + U * omega0 / G / k0 * H))  # τ + k0cosβ/K0 = Uω0/g
    return np.array([R, Y, N]), ranges


FINE = FarFieldOptions(n_theta=64, theta_phase=0.5, n_fourier=1024, panel_dk=1.0, n_gauss_panel=8, k_span=640.0)
"""The reference settings of docs/farfield.md's convergence table."""


def omega0_region3(u, U, beta):
    """ω0 with ω0 U cos β/g = u (> 1: region III, ω = ω0(1 − u) < 0)."""
    return u * G / (U * math.cos(beta))


CASES = [  # (U m/s, u = ω0 U cosβ/g, β deg)
    (1.2, 1.05, 0.0),    # τ = u(1 − u) = −0.05: κ = −k has real roots, ranges (−∞,k1) (k2,k3) (k4,∞)
    (1.2, 1.15, 0.0),    # τ = −0.17
    (1.0, 1.5, 0.0),     # τ = −0.75 < −1/4: ranges (−∞,k3) (k4,∞) only
    (1.5, 1.08, 30.0),   # quartering, τ = −0.10
    (1.5, 2.0, 45.0),    # τ = −2.8
    (2.0, 1.3, 60.0),    # τ = −0.78
]


@pytest.mark.parametrize("U,u,beta_deg", CASES)
@pytest.mark.parametrize("free", [False, True])
def test_negative_omega_equals_direct_quadrature(U, u, beta_deg, free):
    beta = math.radians(beta_deg)
    om0 = omega0_region3(u, U, beta)
    inp = make(U, om0, beta, free)
    assert inp.omega[0] < 0
    ref, ranges = brute(U, om0, beta, free)  # source: scipy quad_vec of the signed-ω integrals, brute()
    scale = np.abs(ref).max()
    sf = steady_forces(inp, "exact", "free", rho=1 / G, options=FINE)  # ρg = 1
    got = np.array([sf.added_resistance[0], sf.sway_force[0], sf.yaw_moment[0]])
    # 2e-5: the 121 stations' piecewise-quadratic Q, M against the analytic ones of brute() (as in
    # tests/test_farfield_steady.py for ω > 0)
    assert np.all(np.abs(got - ref) < 2e-5 * scale), (got, ref)
    sf = steady_forces(inp, "exact", "free", rho=1 / G)
    got = np.array([sf.added_resistance[0], sf.sway_force[0], sf.yaw_moment[0]])
    # 3e-4: the default k-quadrature is held to 3 significant figures (docs/farfield.md convergence table;
    # here up to 9e-5 where ω is small and U/iω makes the radiation strengths large)
    assert np.all(np.abs(got - ref) < 3e-4 * scale), (got, ref)
    assert any("region III" in n for n in sf.notes)


@pytest.mark.parametrize("U,u,beta_deg", [(1.2, 1.15, 0.0), (1.0, 1.5, 0.0)])
def test_the_check_detects_the_seed_signs(U, u, beta_deg):
    # At ω < 0 the range holding k = 0 has ω + kU < 0 and enters with a minus sign; the seed's ω > 0
    # layout gives it a plus. The engine must match the signed rule and not the flipped one.
    beta = math.radians(beta_deg)
    om0 = omega0_region3(u, U, beta)
    ref, ranges = brute(U, om0, beta)
    zero = [n for n, (lo, hi, _) in enumerate(ranges) if lo < 0 < hi]
    assert len(zero) == 1 and ranges[zero[0]][2] < 0
    wrong, _ = brute(U, om0, beta, flip=zero[0])
    sf = steady_forces(make(U, om0, beta), "exact", "free", rho=1 / G)
    got = np.array([sf.added_resistance[0], sf.sway_force[0], sf.yaw_moment[0]])
    scale = np.abs(ref).max()
    assert np.abs(wrong - ref).max() > 0.1 * scale  # the flip is not a small effect in these cases
    assert np.abs(got - wrong).max() > 0.1 * scale


def test_tau_minus_quarter_and_zero_omega_stay_nan():
    # τ = −1/4 is τ = 1/4 of the mapped flow (κ² = k² has a double root); ω = 0 is (N.4)
    U, beta = 1.2, 0.0
    u = (1 + math.sqrt(2)) / 2  # u(1 − u) = −1/4
    a = steady_forces(make(U, omega0_region3(u, U, beta), beta), rho=1 / G)
    assert np.isnan(a.added_resistance[0]) and any("1/4" in n for n in a.notes)
    z = make(U, omega0_region3(1.0, U, beta), beta)
    assert abs(z.omega[0]) < 1e-12
    z = KochinInputs(**{**z.__dict__, "omega": np.zeros(1)})
    b = steady_forces(z, rho=1 / G)
    assert np.isnan(b.added_resistance[0]) and any("ω = 0" in n for n in b.notes)


# ---- on the strip run: classic Wigley (fore-aft symmetric) in following and quartering seas ----

@pytest.fixture(scope="module")
def wigley_run():
    hull = engine.wigley_hull(2.0, 0.2, 0.125, c2=0.0, alpha=0.0, n_sections=30)
    cond = engine.Conditions(froude=0.3, headings_deg=[0.0, 30.0, -30.0], wavelength_ratios=[0.2, 0.3, 1.0])
    return engine.solve_strip(hull, cond)


def test_strip_run_region_iii_steady_forces(wigley_run):
    r = wigley_run
    assert np.all(r.omega_e[0, :2, :2] < 0) and np.all(r.omega_e[0, :, 2] > 0)  # region III at λ/L 0.2, 0.3
    for m in ("exact", "nsm"):
        for mo in ("free", "fixed"):
            R, Y, N = r.added_resistance(m, mo), r.sway_force(m, mo), r.yaw_moment(m, mo)
            assert np.all(np.isfinite(R)) and np.all(np.isfinite(Y)) and np.all(np.isfinite(N))
            # β = 0 on a port-starboard symmetric hull: no sway force or yaw moment (exact symmetry)
            assert np.all(np.abs(Y[0, 0]) <= 1e-9 * np.abs(R[0, 0]).max())
            assert np.all(np.abs(N[0, 0]) <= 1e-9 * L * np.abs(R[0, 0]).max())
            # waves from the other side (β → −β): R̄ stays, Ȳ and N̄ change sign, in region III too
            s = np.abs(R[0, 1]).max()
            assert np.allclose(R[0, 2], R[0, 1], rtol=0, atol=1e-8 * s)
            assert np.allclose(Y[0, 2], -Y[0, 1], rtol=0, atol=1e-8 * s)
            assert np.allclose(N[0, 2], -N[0, 1], rtol=0, atol=1e-8 * s * L)
    assert not any("steady forces only" in why for _, why in r.failures)
    st = r.steady("exact", "free")
    assert not st.failures and any("region III" in n for n in st.notes)  # the far field's notes, beside the values


def test_strip_result_passes_far_field_options(wigley_run):
    r = wigley_run
    base = r.added_resistance("exact", "fixed")
    assert r.added_resistance("exact", "fixed", options=FarFieldOptions()) is not None
    np.testing.assert_array_equal(r.added_resistance("exact", "fixed", options=FarFieldOptions()), base)
    cut = FarFieldOptions(end_treatment="cutoff", cutoff_kL=20 * math.pi)
    Rc, Yc, Nc = (f("exact", "fixed", options=cut) for f in (r.added_resistance, r.sway_force, r.yaw_moment))
    # the same as calling the far field directly with those options
    direct = steady_forces(r.kochin_inputs, "exact", "fixed", r.rho, options=cut)
    np.testing.assert_array_equal(Rc, direct.added_resistance.reshape(r.shape))
    # sway force and yaw moment as well, except in head/following seas (β = 0° here), where they are 0 by
    # symmetry and the quadrature's round-off (below 1e-9 of R) is not reported
    head = np.abs(np.sin(np.radians(r.headings_deg))) < 1e-12
    np.testing.assert_array_equal(Yc[:, ~head], direct.sway_force.reshape(r.shape)[:, ~head])
    np.testing.assert_array_equal(Nc[:, ~head], direct.yaw_moment.reshape(r.shape)[:, ~head])
    assert np.all(Yc[:, head] == 0) and np.all(Nc[:, head] == 0)
    assert np.all(np.abs(direct.sway_force.reshape(r.shape)[:, head]) <= 1e-9 * np.abs(Rc).max())
    # and different from the default at U > 0 (the cut-off drops the short longitudinal waves)
    assert np.abs(Rc - base).max() > 1e-4 * np.abs(base).max()
    assert any("cutoff" in n for n in r.steady("exact", "fixed", options=cut).notes)
    assert not any("cutoff" in n for n in r.notes)  # reading a steady force leaves the result as it was
    with pytest.raises(engine.InputError) as e:
        r.added_resistance("exact", "fixed", options={"end_treatment": "cutoff"})
    assert e.value.problems[0].field == "options"
    with pytest.raises(engine.InputError):
        r.yaw_moment(options=FarFieldOptions(end_treatment="smooth"))


def test_fixed_body_curves_join_across_omega_zero():
    # The fixed body has no 1/ω (no radiation, no motions) and at ω = 0 the ranges reduce to |k| > g/U²
    # on both sides, so R̄, Ȳ, N̄ of region II (ω → 0+) and region III (ω → 0−) must meet: the gap between
    # λ/L = λc(1 ± δ) (λc = 2π Fn² cos²β, where ω = 0) closes like δ. This runs the whole chain (strip
    # side: 2D solutions conjugated from |ω| and β + π; far field: the mapping) on a real hull.
    hull = engine.wigley_hull(2.0, 0.2, 0.125, c2=0.0, alpha=0.0, n_sections=30)
    Fn, beta = 0.3, 30.0
    lc = 2 * math.pi * Fn**2 * math.cos(math.radians(beta)) ** 2
    d = np.array([0.02, 0.01, 0.005])
    r = engine.solve_strip(hull, engine.Conditions(froude=Fn, headings_deg=beta,
                                                   wavelength_ratios=np.concatenate([lc * (1 - d), lc * (1 + d)])))
    assert np.all(r.omega_e[0, 0, :3] < 0) and np.all(r.omega_e[0, 0, 3:] > 0)
    for m in ("exact", "nsm"):
        for f in (r.added_resistance, r.sway_force, r.yaw_moment):
            v = f(m, "fixed")[0, 0]
            gap = np.abs(v[:3] - v[3:])
            # measured (30 sections): the gap halves with δ to within 2 % (R' exact: 3.5e-3, 1.7e-3, 0.85e-3)
            assert np.all(gap[1:] < 0.6 * gap[:-1]), (m, gap)
            assert gap[-1] < 0.03 * np.abs(v).max(), (m, gap, v)


def test_fixed_body_resistance_positive_when_overtaking_short_waves(wigley_run):
    # Plausibility, not an identity: in region III (U cos β > c > c_g) the wave energy reaches the ship from
    # ahead in the ship's frame, and the short waves are reflected at the bow: the fixed body's added
    # resistance is positive (a mapping that only replaced ω by |ω| gives −0.40 and −0.83 here, β 0°)
    r = wigley_run
    for m in ("exact", "nsm"):
        R = r.added_resistance(m, "fixed")[0, :2, :2]  # β 0°, 30°; λ/L 0.2, 0.3 (all ω < 0)
        assert np.all(R > 0), (m, R)
