"""An independent brute-force check of the far field (issue 5): added resistance, steady sway force and
steady yaw moment of seed 001 (146)-(151), recomputed here from the strip run's hand-over
(``StripResult.kochin_inputs``) with nothing shared with ``engine.farfield``:

* sectional 2D Kochin functions interpolated by a cubic spline (not Simpson's quadratics), the 3D source
  and doublet strengths (134)-(138) formed on Gauss-Legendre nodes, the x-integrals (139), (150) by plain
  dense quadrature with e^{ikx} (no closed-form Simpson weights);
* the k-integrals (146)-(148) by adaptive Gauss-Kronrod quadrature (scipy ``quad_vec``), the square-root
  end-point singularities removed by k = k_e ± t², the semi-infinite ranges cut at |k| = K_MAX (no Fourier
  tails: see ``K_MAX``).

Then physics any correct implementation must satisfy: Faltinsen's short-wave wall-reflection limit of
the waterline, free → fixed in short waves, free → 0 in long waves, non-negative head-sea resistance of
the fixed body, the U → 0 limit (Maruo), and the sign conventions of API.md. Numbers: docs/farfield_check.md.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad, quad_vec
from scipy.interpolate import CubicSpline

from seasheet import engine

# -------------------------------------------------------------------------------------------------
# independent implementation (SI throughout: x in m, k in 1/m; C(k) in m, as seed 001 (179) notes)

N_GL = 24
"""Gauss-Legendre nodes per station interval for the x-integrals (139), (150): exact for the cubic
spline times e^{ikx} to ~1e-10 while k·h ≤ 13 (k ≤ K_MAX, h = L/60)."""
K_MAX = 400.0
"""Cut of the semi-infinite k-ranges, 1/m (k·a = 400 for the Fig. 5 model, 13 times the stations'
resolution π/h). The spline's Q, M vanish at the zero-breadth end stations with a finite slope, so
|C|² ~ k⁻⁴ and the integrand of (146) ~ k⁻³ beyond ~1/h: the part beyond K_MAX is 0.1-0.2 % of R̄ at
Fn 0.2 (measured against K_MAX = 1600; 200 loses 0.3-0.7 %; docs/farfield_check.md). At U = 0 only
−K < k < K counts and K_MAX plays no part."""
EPSREL = 1e-6


def _nodes(x_st):
    """Gauss-Legendre nodes and weights on every station interval: (n_int·N_GL,) each."""
    t, w = np.polynomial.legendre.leggauss(N_GL)
    a, b = x_st[:-1, None], x_st[1:, None]
    return (0.5 * (a + b) + 0.5 * (b - a) * t).ravel(), (0.5 * (b - a) * w).ravel()


def _pairwise_quadratic(x, y, xq):
    """Quadratic through stations (2j, 2j+1, 2j+2) on each pair of intervals, evaluated at xq."""
    j = np.clip(((np.searchsorted(x, xq) - 1) // 2) * 2, 0, len(x) - 3)
    x0, x1, x2, y0, y1, y2 = x[j], x[j + 1], x[j + 2], y[j], y[j + 1], y[j + 2]
    return (y0 * (xq - x1) * (xq - x2) / ((x0 - x1) * (x0 - x2)) + y1 * (xq - x0) * (xq - x2) / ((x1 - x0) * (x1 - x2))
            + y2 * (xq - x0) * (xq - x1) / ((x2 - x0) * (x2 - x1)))


class BruteForce:
    """Seed 001 (133)-(151) for one condition of a ``KochinInputs``, by dense quadrature."""

    def __init__(self, ki, i, method="exact", motion="free", interp="spline"):
        """``interp``: "spline" (default: cubic spline of each sectional σ, μ) or "quadratic" (quadratics
        over station pairs, the interpolant Simpson's rule (141)-(145) integrates; a diagnostic only).
        Either way e^{iℓx} and the levers x, x − U/(iω) are applied exactly on the nodes."""
        g = float(ki.g)
        self.g = g
        self.U, self.w0, self.w = float(ki.U[i]), float(ki.omega0[i]), float(ki.omega[i])
        self.beta = float(ki.beta[i])
        self.k0 = self.w0**2 / g
        self.K = self.w**2 / g
        self.tau = self.U * self.w / g  # seed 001 (10), (149)
        x_st = np.asarray(ki.x, float)
        xn, wn = _nodes(x_st)  # (n_nodes,)

        def spline(v):  # station values (n_sec,) -> values at the nodes (n_nodes,)
            if interp == "quadratic":
                return _pairwise_quadratic(x_st, v, xn)
            return CubicSpline(x_st, v.real)(xn) + 1j * CubicSpline(x_st, v.imag)(xn)

        dif = (ki.kochin_dif_exact if method == "exact" else ki.kochin_dif_nsm)[i]  # (n_sec, 2)
        ell = -self.k0 * np.cos(self.beta)  # seed 001 (4)
        phase = np.exp(1j * ell * xn)
        Q = spline(dif[:, 0]) * phase  # seed 001 (136): Q7 = σ7 e^{iℓx}
        M = spline(dif[:, 1]) * phase  # M7 = μ7 e^{iℓx}
        if motion == "free":
            X = (ki.motions_exact if method == "exact" else ki.motions_nsm)[i]  # (6,) about O
            s1, m2, s3, m4 = (spline(ki.kochin_rad[i, :, j]) for j in range(4))
            lever = xn - self.U / (1j * self.w)  # seed 001 (134): x − U/(iω)
            f = self.w * self.w0 / g  # seed 001 (137): φ_B = φ7 − (ωω0/g) Σ X_j φ_j
            Q = Q - f * (X[0] * s1 + X[2] * s3 + X[4] * (-lever * s3))  # (134), (138): Q5 = −(x − U/iω)σ3
            M = M - f * (X[1] * m2 + X[3] * m4 + X[5] * (lever * m2))  # M6 = +(x − U/iω)μ2
        self.xn = xn
        # rows: C, Ŝ, C', Ŝ' of (139), (150) as weights on e^{ikx}: (4, n_nodes)
        self.A = np.stack([Q * wn, M * wn, 1j * xn * Q * wn, 1j * xn * M * wn])

    def kochin(self, k):
        """[C, Ŝ, C', Ŝ'](k), seed 001 (139), (150): (4, n_k)."""
        return self.A @ np.exp(1j * np.outer(self.xn, np.atleast_1d(k)))

    def kappa(self, k):
        return (self.w + k * self.U) ** 2 / self.g  # seed 001 (133)

    def numerators(self, k):
        """G(k) with integrand G/√(κ²−k²) for [R̄, −Ȳ, N̄ (integral part)]/(ρgζ²), (146)-(148): (3, n_k)."""
        C, S, Cp, Sp = self.kochin(k)
        kap = self.kappa(k)
        D2 = np.maximum(kap**2 - k**2, 0.0)
        # |C|²κ + |S|²κ with S = √(1 − k²/κ²) Ŝ (139): |S|²κ = |Ŝ|² (κ² − k²)/κ
        E = np.abs(C) ** 2 * kap + np.abs(S) ** 2 * D2 / kap
        cb, sb = np.cos(self.beta), np.sin(self.beta)
        gR = E * (k - self.k0 * cb) / (4 * np.pi * self.k0)
        # Im{2CS*}κ = Im{2CŜ*}√(κ²−k²) (κ > 0); second line of (147)
        gY = (np.imag(2 * C * np.conj(S)) * D2 / self.k0 - sb * E) / (4 * np.pi)
        gN = np.real(Cp * np.conj(S) - Sp * np.conj(C)) * D2 / (4 * np.pi * self.k0)
        return np.array([gR, gY, gN])

    def ranges(self):
        """[(k_lo, k_hi, sign, singular_lo, singular_hi)] of (146)-(149), semi-infinite ones cut at ±K_MAX."""
        if self.U == 0.0:
            return [(-self.K, self.K, 1.0, True, True)]  # U → 0: k1 → −∞, k2,3 → ∓K, k4 → +∞
        K0, tau = self.g / self.U**2, self.tau
        r = np.sqrt(1 + 4 * tau)
        k1, k2 = -K0 / 2 * (1 + 2 * tau + r), -K0 / 2 * (1 + 2 * tau - r)  # seed 001 (149)
        out = [(-K_MAX, k1, -1.0, False, True)]
        if tau < 0.25:
            r = np.sqrt(1 - 4 * tau)
            k3, k4 = K0 / 2 * (1 - 2 * tau - r), K0 / 2 * (1 - 2 * tau + r)
            out += [(k2, k3, 1.0, True, True), (k4, K_MAX, 1.0, True, False)]
        else:  # τ > 1/4: k3, k4 complex, k2 < k < ∞ is one range
            out.append((k2, K_MAX, 1.0, True, False))
        return [s for s in out if s[1] > s[0]]

    def _integral(self, lo, hi, sing_lo, sing_hi):
        def f(k):  # (3,)
            D = np.sqrt(max(self.kappa(k) ** 2 - k**2, 0.0))
            return self.numerators(np.array([k]))[:, 0] / D

        def near(end, s):  # k = end + s t²: dk/√(κ²−k²) regular at t = 0
            def h(t):
                k = end + s * t * t
                D2 = self.kappa(k) ** 2 - k**2
                if t == 0.0 or D2 <= 0.0:  # the limit 2t/√D2 is finite; its weight at t = 0 is nil
                    return np.zeros(3)
                return 2.0 * t * self.numerators(np.array([k]))[:, 0] / np.sqrt(D2)
            return h

        span = hi - lo
        d = min(0.5 * span, 2.0) if (sing_lo or sing_hi) else 0.0
        tot = np.zeros(3)
        a, b = lo, hi
        if sing_lo:
            tot += quad_vec(near(lo, +1.0), 0.0, np.sqrt(d), epsrel=EPSREL, norm="max")[0]
            a = lo + d
        if sing_hi:
            tot += quad_vec(near(hi, -1.0), 0.0, np.sqrt(d), epsrel=EPSREL, norm="max")[0]
            b = hi - d
        if b > a:
            tot += quad_vec(f, a, b, epsrel=EPSREL, norm="max", limit=4000)[0]
        return tot

    def steady(self):
        """(R̄, Ȳ, N̄)/ζa² per ρg: R̄ positive toward −x, Ȳ toward +y, N̄ about +z (API.md)."""
        tot = np.zeros(3)
        for lo, hi, sgn, sl, sh in self.ranges():
            tot += sgn * self._integral(lo, hi, sl, sh)
        R, mY, Nint = tot
        sb, cb = np.sin(self.beta), np.cos(self.beta)
        C, S, Cp, Sp = self.kochin(np.array([self.k0 * cb]))[:, 0]
        H, Hp = C + 1j * sb * S, Cp + 1j * sb * Sp  # seed 001 (151)
        extra = self.k0 * cb * self.U**2 / self.g  # k0 cosβ / K0
        N = Nint - 0.5 * sb * np.real(Hp + (self.tau + extra) / self.k0 * H)  # seed 001 (148)
        return np.array([R, -mY, N])  # (147) gives −Ȳ

    def maruo_zero_speed(self, n=4001):
        """Maruo's zero-speed form, k = K cosθ in (146) with τ = 0: k0/(4π)∫₀^π (|C|²+|S|²)(cosθ − cosβ) dθ·K/k0."""
        th = np.linspace(0.0, np.pi, n)
        C, S = self.kochin(self.K * np.cos(th))[:2]
        Ssq = np.abs(S) ** 2 * np.sin(th) ** 2  # S = sinθ Ŝ at U = 0
        f = (np.abs(C) ** 2 + Ssq) * self.K * (self.K * np.cos(th) - self.k0 * np.cos(self.beta))
        return np.trapezoid(f, th) / (4 * np.pi * self.k0)


def wall_reflection(beta_deg, L, B, c2=0.2, n=200001):
    """Faltinsen's short-wave asymptote (Faltinsen et al. 1980, Proc. 13th ONR Symp.) at U = 0 on the
    modified-Wigley waterline y = ±(B/2)(1−ξ²)(1+c2ξ²), seed 001 (244) at ζ = 0:
    mean force = −½ρgζ² ∫_{illuminated} (d·n)² n dl, d the wave direction, n the outward normal
    ((d·n)² = sin²(θ+β) of the usual form). Returns (R̄, Ȳ, N̄)/(ρgζ²) in API.md's signs."""
    xi = np.linspace(-1.0, 1.0, n)
    x, y = 0.5 * L * xi, 0.5 * B * (1 - xi**2) * (1 + c2 * xi**2)
    d = np.array([np.cos(np.radians(beta_deg)), np.sin(np.radians(beta_deg))])
    out = np.zeros(3)
    for side in (1.0, -1.0):
        ys = side * y
        tx, ty = np.gradient(x), np.gradient(ys)
        dl = np.hypot(tx, ty)
        nx, ny = -side * ty / dl, side * tx / dl  # outward: n_y has the side's sign
        dn = d[0] * nx + d[1] * ny
        w = 0.5 * dn**2 * dl * (dn < 0)
        out += [np.sum(w * nx), -np.sum(w * ny), -np.sum(w * (x * ny - ys * nx))]
    return out


# -------------------------------------------------------------------------------------------------
# the strip run (one, shared): modified Wigley of seed 001 Fig. 5

FROUDE = [0.0, 0.002, 0.05, 0.15, 0.2]
HEADINGS = [180.0, 135.0]
LAM = [0.15, 0.2, 0.3, 0.5, 0.8, 1.2, 2.0, 3.0]
COMBOS = [("exact", "fixed"), ("exact", "free"), ("nsm", "fixed"), ("nsm", "free")]


@pytest.fixture(scope="module")
def run():
    hull = engine.example_hull("modified-wigley")
    res = engine.solve_strip(hull, engine.Conditions(froude=FROUDE, headings_deg=HEADINGS, wavelength_ratios=LAM))
    assert not res.failures
    return res


def idx(fn, beta, lam):
    """Flat condition index of KochinInputs (C order of speed, heading, wavelength)."""
    return (FROUDE.index(fn) * len(HEADINGS) + HEADINGS.index(beta)) * len(LAM) + LAM.index(lam)


def scales(res):
    rg = res.rho * res.g
    return np.array([rg * res.B**2 / res.L, rg * res.B**2 / res.L, rg * res.L * res.B])  # seed 001 (243)


def engine_nd(res, method, motion):
    """(3, n_cond) R', Y', N' of the engine, seed 001 (243)."""
    s = scales(res)
    return np.array([res.added_resistance(method, motion).ravel() / s[0], res.sway_force(method, motion).ravel() / s[1],
                     res.yaw_moment(method, motion).ravel() / s[2]])


def brute_nd(res, i, method, motion):
    bf = BruteForce(res.kochin_inputs, i, method, motion)
    return bf.steady() * res.rho * res.g / scales(res)


# -------------------------------------------------------------------------------------------------
# agreement with the engine

ZERO_SPEED = [(0.0, b, lam) for b in HEADINGS for lam in (0.5, 0.8, 1.2, 2.0)]
WITH_SPEED = [(0.2, 180.0, 0.5), (0.15, 135.0, 0.8), (0.05, 135.0, 0.5)]  # τ 1.21, 0.55, 0.20


@pytest.mark.parametrize("method,motion", COMBOS)
def test_zero_speed_agrees_with_engine(run, method, motion):
    # source: this file's brute force of seed 001 (146)-(148) at τ = 0 (only −K < k < K contributes)
    eng = engine_nd(run, method, motion)
    for cond in ZERO_SPEED:
        i = idx(*cond)
        bf = brute_nd(run, i, method, motion)
        peak = np.nanmax(np.abs(eng), axis=1)  # (3,) largest |R'|, |Y'|, |N'| of the run
        # 1 % plus 0.2 % of the run's peak: spline vs Simpson interpolation of the same 61 stations
        assert np.all(np.abs(eng[:, i] - bf) <= 0.01 * np.abs(bf) + 2e-3 * peak), (cond, eng[:, i], bf)


@pytest.mark.parametrize("method,motion", COMBOS)
def test_forward_speed_agrees_with_engine(run, method, motion):
    # source: this file's brute force of seed 001 (146)-(149), both branches: τ > 1/4 (k2 < k < ∞ one
    # range) and τ < 1/4 (k2 < k < k3 and k4 < k < ∞)
    eng = engine_nd(run, method, motion)
    for cond in WITH_SPEED:
        i = idx(*cond)
        bf = brute_nd(run, i, method, motion)
        peak = np.nanmax(np.abs(eng), axis=1)
        # 3 % (R', Y') and 6 % (N'): at U > 0 some 5-7 % of R̄ comes from |k|·a > 50, beyond the stations'
        # resolution π/h ≈ 94, where spline and Simpson interpolants of the same 61 values differ
        tol = np.array([0.03, 0.03, 0.06]) * np.abs(bf) + 5e-3 * peak
        assert np.all(np.abs(eng[:, i] - bf) <= tol), (cond, eng[:, i], bf)


SHORT_ZERO_SPEED = [(0.0, 180.0, 0.2), (0.0, 135.0, 0.2), (0.0, 135.0, 0.3)]


def test_zero_speed_short_waves_agree_with_engine(run):
    # source: this file's brute force of seed 001 (146)-(148) at τ = 0 (reported 09:10: the engine's
    # 64-point θ-rule gave 0.299 vs 0.350 head seas and 0.312 vs 0.467 at β 135°, λ/L 0.2; fixed in
    # 431de44); 2 %: the spline-vs-Simpson interpolation difference measured at λ/L ≥ 0.3 is below 1 %
    eng = engine_nd(run, "exact", "fixed")
    for cond in SHORT_ZERO_SPEED:
        i = idx(*cond)
        bf = brute_nd(run, i, "exact", "fixed")
        assert eng[0, i] == pytest.approx(bf[0], rel=0.02), (cond, eng[0, i], bf[0])


@pytest.mark.parametrize("method,motion", [("exact", "fixed"), ("nsm", "free")])
def test_forward_speed_residual_is_the_interpolation(run, method, motion):
    # source: this file's brute force with the sectional values interpolated as Simpson's rule does
    # (quadratics over station pairs): the k-integration, ranges and tails of the engine are then
    # reproduced to 0.5 %, so the 1-5 % above is how 61 stations are interpolated near the ends, not an error
    eng = engine_nd(run, method, motion)
    peak = np.nanmax(np.abs(eng), axis=1)
    for cond in [c for c in WITH_SPEED if c[0] >= 0.15] + [(0.2, 135.0, 0.5)]:  # τ > 1/4: no θ-rule
        i = idx(*cond)
        bf = BruteForce(run.kochin_inputs, i, method, motion, interp="quadratic").steady() * run.rho * run.g / scales(run)
        assert np.all(np.abs(eng[:, i] - bf) <= 0.005 * np.abs(bf) + 1e-3 * peak), (cond, eng[:, i], bf)


def test_integrator_case_reproduced(run):
    # source: docs/farfield_check.md, "The integrator's finding of 08:50": exact, head seas, λ/L 0.5: fixed K_AW 0.75 at Fn 0 and
    # 0.24 at Fn 0.2, free 1.96 at Fn 0. The brute force gives the same numbers, so they are what
    # (146) makes of the strip run's Kochin functions, not an artefact of engine.farfield.
    eng_fixed, eng_free = engine_nd(run, "exact", "fixed")[0], engine_nd(run, "exact", "free")[0]
    for fn, motion, eng in ((0.0, "fixed", eng_fixed), (0.2, "fixed", eng_fixed), (0.0, "free", eng_free)):
        i = idx(fn, 180.0, 0.5)
        assert brute_nd(run, i, "exact", motion)[0] == pytest.approx(eng[i], rel=0.02)


# -------------------------------------------------------------------------------------------------
# physics

def test_maruo_zero_speed_limit(run):
    # source: seed 001 (146) with τ = 0 (k = K cosθ: Maruo's formula); the engine's U > 0 path at
    # Fn 0.002 (τ ≤ 0.01) must join its U = 0 value continuously
    ki = run.kochin_inputs
    eng = engine_nd(run, "exact", "fixed")[0]
    s = scales(run)[0] / (run.rho * run.g)
    for lam in (0.5, 0.8, 1.2):
        i0, i1 = idx(0.0, 180.0, lam), idx(0.002, 180.0, lam)
        maruo = BruteForce(ki, i0, "exact", "fixed").maruo_zero_speed() / s
        assert eng[i0] == pytest.approx(maruo, rel=0.01)
        # O(τ) change: 3 % allows the first-order speed term at τ ≤ 0.01 with the ×(1+2ω0U/g)-type growth
        assert eng[i1] == pytest.approx(eng[i0], rel=0.03)


def test_fixed_head_seas_resistance_non_negative(run):
    # source: seed 001 (146): in head seas k − k0cosβ = k + k0 ≥ 0 on k2 < k (k2 = −k0) and ≤ 0 below k1,
    # so the energy-balance form cannot be negative for any speed
    for method in ("exact", "nsm"):
        R = run.added_resistance(method, "fixed")[:, 0, :]
        assert np.all(R >= 0.0)


def test_zero_speed_short_head_waves_approach_wall_reflection(run):
    # source: Faltinsen et al. 1980 short-wave asymptote on the waterline of seed 001 (244): R' = 0.172
    limit = wall_reflection(180.0, run.L, run.B)[0] * run.rho * run.g / scales(run)[0]
    # the same limit in closed form: head seas illuminate the forebody, (d·n)² n_x = n_x³ with
    # n_x = |y'|/√(1+y'²), dl = √(1+y'²)dx, y' = (b/a)f'(ξ), f = (1−ξ²)(1+0.2ξ²): R̄/(ρgζ²) = ∫₀¹ a|y'|³/(1+y'²) dξ
    a, b = run.L / 2, run.B / 2
    yp = lambda xi: (b / a) * (1.6 * xi + 0.8 * xi**3)  # noqa: E731  |f'(ξ)| = 1.6ξ + 0.8ξ³
    closed = quad(lambda xi: a * yp(xi) ** 3 / (1 + yp(xi) ** 2), 0.0, 1.0)[0] / (run.B**2 / run.L)
    assert limit == pytest.approx(closed, rel=1e-4)
    R = engine_nd(run, "exact", "fixed")[0]
    lams = [0.5, 0.3, 0.2, 0.15]
    vals = np.array([R[idx(0.0, 180.0, l)] for l in lams])
    gap = vals - limit
    assert np.all(gap > 0) and np.all(np.diff(gap) < 0), vals  # monotonic approach from above
    # the strip method is not the λ → 0 limit at λ/L 0.15 (its bow reflection spreads over the end stations)
    assert gap[-1] < 0.6 * limit


def test_zero_speed_oblique_short_waves_sway_force_wall_reflection(run):
    # source: Faltinsen et al. 1980 asymptote at β 135° on the waterline of seed 001 (244): Y' = 11.1
    limit = wall_reflection(135.0, run.L, run.B)[1] * run.rho * run.g / scales(run)[1]
    Y = engine_nd(run, "exact", "fixed")[1]
    for lam in (0.15, 0.2, 0.3):
        # 10 %: the reflected momentum is the whole drift force here; strip diffraction reproduces it closely
        assert Y[idx(0.0, 135.0, lam)] == pytest.approx(limit, rel=0.10)


@pytest.mark.xfail(strict=True, reason="docs/farfield.md, 'Speed dependence in head seas': fixed-body R' in short "
                   "head waves falls with speed (λ/L 0.15: 0.25 at Fn 0, 0.06 at Fn 0.2) where Faltinsen's "
                   "factor 1 + 2ω0U/g ≈ 3.6 predicts a rise; reproduced by the brute force, so it comes from "
                   "the strip Kochin functions under (146), not from engine.farfield")
def test_short_head_waves_resistance_rises_with_speed(run):
    # source: Faltinsen et al. 1980: R_AW ∝ (1 + 2ω0U/g) in short waves (reflection at the bow)
    R = engine_nd(run, "exact", "fixed")[0]
    for lam in (0.15, 0.2, 0.3):
        assert R[idx(0.15, 180.0, lam)] > R[idx(0.0, 180.0, lam)]
        assert R[idx(0.2, 180.0, lam)] > R[idx(0.15, 180.0, lam)]


def test_free_approaches_fixed_in_short_waves(run):
    # source: motions vanish as λ/L → 0 (the RAOs of this run: heave < 0.01 m/m at λ/L ≤ 0.3)
    for method in ("exact", "nsm"):
        free, fixed = engine_nd(run, method, "free")[0], engine_nd(run, method, "fixed")[0]
        for fn in (0.0, 0.15, 0.2):
            for b in HEADINGS:
                rel = [abs(free[idx(fn, b, l)] / fixed[idx(fn, b, l)] - 1) for l in (0.5, 0.15)]
                # 10 % at λ/L 0.15: roll/sway at β 135° still move a little
                assert rel[1] < 0.10 and rel[1] < rel[0], (method, fn, b, rel)


def test_free_vanishes_in_long_waves(run):
    # source: seed 001 §8.3 and THEORY.md identities: the free ship's steady forces → 0 in long waves
    # (diffraction and radiation waves cancel) while the fixed body's do not
    for method in ("exact", "nsm"):
        free, fixed = engine_nd(run, method, "free"), engine_nd(run, method, "fixed")
        for fn in (0.0, 0.15, 0.2):
            for b in HEADINGS:
                sel = [idx(fn, b, l) for l in LAM]
                i = idx(fn, b, 3.0)
                assert abs(free[0, i]) < 0.05 * np.max(free[0, sel]), (method, fn, b)
                assert fixed[0, i] > 3 * abs(free[0, i])


def test_sign_conventions_oblique_short_waves(run):
    # source: API.md signs; β 135° waves come from the port bow and travel to starboard: the reflected
    # momentum pushes the ship to starboard (Ȳ > 0) and, reflected mostly on the port forebody, turns the
    # bow to starboard (N̄ > 0: Faltinsen's asymptote gives N' = +0.16); head seas: Ȳ = N̄ = 0
    Y, N = engine_nd(run, "exact", "fixed")[1:]
    for fn in (0.0, 0.15, 0.2):
        for lam in (0.15, 0.2, 0.3):
            i = idx(fn, 135.0, lam)
            assert Y[i] > 0 and N[i] > 0, (fn, lam, Y[i], N[i])
    assert wall_reflection(135.0, run.L, run.B)[2] > 0
    # the brute force has the same signs by construction of (147)-(148), checked at one point
    bf = brute_nd(run, idx(0.0, 135.0, 0.3), "exact", "fixed")
    assert bf[1] > 0 and bf[2] > 0
    for motion in ("fixed", "free"):
        head = engine_nd(run, "exact", motion)[1:, [idx(fn, 180.0, l) for fn in FROUDE for l in LAM]]
        assert np.all(np.abs(head[0]) < 1e-9 * np.max(np.abs(Y))) and np.all(np.abs(head[1]) < 1e-9 * np.max(np.abs(N)))
