"""The strip synthesis checked on its own, with a small independent 2D solver written here.

``reference_solve_batch`` is a deliberately plain implementation of seed 001 (29)-(31): Green's
identity with the free-surface Green function (30), constant panels, 8-point Gauss quadrature of every
influence integral except the analytic log R self term, collocation at panel midpoints, the port half
by image. It shares no code with engine.bem2d, so these tests pin the synthesis (engine/strip,
engine/pipeline) independently of the production solver; tests/test_fig6.py repeats the Fig. 6 check
with the production solver.
"""

from __future__ import annotations

import types

import numpy as np
import pytest
from scipy import special

import seasheet.engine.pipeline as pipeline
from seasheet import engine
from seasheet.engine.strip import radiation, section_data

# --------------------------------------------------------------------------------------------------
# a plain reference 2D solver (fulfils the solve_batch contract for phi, phi7c, phi7s)


def _exp_e1(u):
    out = np.exp(u) * special.exp1(u)
    cut = (np.abs(u.imag) < 1e-14) & (u.real < 0)  # on the cut: mean of both sides (THEORY.md trap 5)
    if np.any(cut):
        x = -u.real[cut]
        out[cut] = -np.exp(-x) * special.expi(x)
    return out


def _wave(dy, a, K):
    """cos- and sin-integrals of (38)-(39) with the radiation-condition residues; dy = y−η, a = z+ζ."""
    Z = a + 1j * np.abs(dy)
    pv = _exp_e1(-K * Z) - 1j * np.pi * np.exp(-K * Z)  # PV ∫ e^{−kZ}/(k−K) dk
    ea = np.exp(-K * a)
    fc = pv.real - 1j * np.pi * ea * np.cos(K * dy)
    fs = np.sign(dy) * (-pv.imag) - 1j * np.pi * ea * np.sin(K * dy)
    return fc, fs


def _section(y, z, nx, K, k0, beta, ng=8):
    N = len(y) - 1
    ym, zm = 0.5 * (y[1:] + y[:-1]), 0.5 * (z[1:] + z[:-1])
    dy_, dz_ = np.diff(y), np.diff(z)
    D = np.hypot(dy_, dz_)
    ny, nz = -dz_ / D, dy_ / D
    t, w = np.polynomial.legendre.leggauss(ng)
    s, w = 0.5 * (t + 1), 0.5 * w
    eta, zeta, wq = y[:-1, None] + dy_[:, None] * s, z[:-1, None] + dz_[:, None] * s, D[:, None] * w
    Py, Pz = ym[:, None, None], zm[:, None, None]
    mats = {}
    for parity in (1, -1):
        S = np.zeros((N, N), complex)
        Dm = np.zeros((N, N), complex)
        for side, fac in ((1, 1.0), (-1, float(parity))):
            e, nye = side * eta[None], side * ny[None, :, None]
            dy, dzm, a = Py - e, Pz - zeta[None], Pz + zeta[None]
            R2, R12 = dy**2 + dzm**2, dy**2 + a**2
            fc, fs = _wave(dy, a, K)
            G = 0.5 * np.log(R2) - 0.5 * np.log(R12) - 2 * fc
            dGde = -dy / R2 + dy / R12 - 2 * (dy / R12 + K * fs)
            dGdz = -dzm / R2 - a / R12 - 2 * (-a / R12 - K * fc)
            dGdn = nye * dGde + nz[None, :, None] * dGdz
            Sq, Dq = (G * wq[None]).sum(-1), (dGdn * wq[None]).sum(-1)
            if side == 1:
                i = np.arange(N)
                Sq[i, i] += D * (np.log(D / 2) - 1) - (0.5 * np.log(R2[i, i]) * wq).sum(-1)
                Dq[i, i] -= ((-dy / R2 * nye[0] - dzm / R2 * nz[:, None])[i, i] * wq).sum(-1)
            S += fac * Sq
            Dm += fac * Dq
        mats[parity] = (S, Dm)

    def solve(parity, rhs):
        S, Dm = mats[parity]
        return np.linalg.solve(np.pi * np.eye(N) + Dm, S @ rhs)

    n4 = ym * nz - zm * ny
    phi = np.stack([solve(1, nx), solve(-1, ny), solve(1, nz), solve(-1, n4)])
    sb, cb = np.sin(beta), np.cos(beta)
    nzt = nz + 1j * nx * cb
    e0 = k0 * np.exp(-k0 * zm)
    rc = e0 * (ny * sb * np.sin(k0 * ym * sb) + nzt * np.cos(k0 * ym * sb))  # (24) at midpoints
    rs = 1j * e0 * (ny * sb * np.cos(k0 * ym * sb) - nzt * np.sin(k0 * ym * sb))
    return phi, solve(1, rc), solve(-1, rs)


def reference_solve_batch(panels, K, *, k0=None, beta=None, irregular="remove"):
    n, S, N = len(K), panels.n_sections, panels.n_panels
    phi = np.zeros((n, S, 4, N), complex)
    p7c, p7s = np.zeros((n, S, N), complex), np.zeros((n, S, N), complex)
    for c in range(n):
        for s in np.flatnonzero(~panels.degenerate):
            phi[c, s], p7c[c, s], p7s[c, s] = _section(panels.y[s], panels.z[s], panels.nx[s], K[c], k0[c], beta[c])
    z = np.zeros((n, S, 4), complex)
    return types.SimpleNamespace(phi=phi, phi7c=p7c, phi7s=p7s, kochin=z, kochin7=z[..., :2],
                                 kochin7_nsm=z[..., :2], failed=np.zeros(n, bool))


@pytest.fixture
def ref_solver(monkeypatch):
    monkeypatch.setattr(pipeline, "_solve_batch", lambda: reference_solve_batch)


# --------------------------------------------------------------------------------------------------
# the reference solver itself


def test_reference_solver_semicircle_heave():
    # source: Ursell/Frank semicircle heave, high-frequency limit A33 → ρπa²/2 (THEORY.md identities);
    # the damping from the far field must equal the BEM's: b33 = ρω|Ã|²/K² is checked in bem2d; here
    # only the limit and positivity, enough to trust the reference for the synthesis checks.
    N = 30
    th = np.linspace(0, np.pi / 2, N + 1)
    y, z = np.sin(th), np.cos(th)
    ds = np.hypot(np.diff(y), np.diff(z))
    nz = np.diff(y) / ds
    out = []
    for K in (1.0, 50.0):
        phi, _, _ = _section(y, z, np.zeros(N), K, K, np.pi)
        Q = -2 * np.sum(phi[2] * nz * ds) / (np.pi / 2)
        out.append(Q)
    assert out[1].real == pytest.approx(1.0, abs=0.015)  # 30 panels: ~1 % discretisation error
    assert -out[0].imag > 0.1  # positive damping B/(ρω) at K a = 1


# --------------------------------------------------------------------------------------------------
# Fig. 6 through the synthesis

# source: seed 001 Fig. 6 (Fn 0.15, λ/L 1.2, β 135°, modified Wigley of Fig. 5, NX 60, NB 30)
FIG6_FORCES = {  # (amplitude, phase deg), order surge, sway, heave, roll, pitch, yaw
    "exact": [(0.1041, 103.568), (0.2411, -116.480), (0.4117, 24.179), (0.3533e-2, 58.424), (0.1048, -80.142), (0.7399e-1, -22.928)],
    "nsm": [(0.1050, 101.177), (0.2433, -116.426), (0.4032, 19.996), (0.2279e-2, 25.284), (0.1051, -81.775), (0.7020e-1, -22.303)],
    "stf": [(0.1041, 103.567), (0.2411, -116.480), (0.4117, 24.179), (0.3527e-2, 58.499), (0.1048, -80.142), (0.7398e-1, -22.928)],
}
FIG6_MOTIONS = {
    "exact": [(0.2608, -107.500), (0.2007, 94.787), (0.9919, -4.712), (1.997, 87.546), (0.8722, -109.199), (0.2160, 177.197)],
    "nsm": [(0.2645, -109.897), (0.1965, 95.346), (0.9640, -8.357), (2.107, 88.485), (0.8830, -111.078), (0.2066, 177.671)],
}


def fig6_numbers(res):
    """Fig. 6's normalisation (THEORY.md trap 3): forces about O / (ρ g ζa A_W ε_j), ε = (1,1,1,B/2,L,L);
    motions about G, rotations / k0. Returns {method: (6,) complex} for forces and motions."""
    L, B = res.L, res.B
    eps = np.array([1, 1, 1, B / 2, L, L])
    k0 = 2 * np.pi / (res.wavelength_ratios[0] * L)
    scale = np.array([1, 1, 1, k0, k0, k0])
    forces = {m: res.exciting(m, about="O")[0, 0, 0] / (res.rho * res.g * res.waterplane_area * eps) for m in FIG6_FORCES}
    motions = {m: res.rao(m)[0, 0, 0] / scale for m in FIG6_MOTIONS}
    return forces, motions


def fig6_tolerances(kind, method, j):
    """Issue 4's tolerances: 1 % / 1°; roll motion 3 %/3°; roll moment 5 %/3° (EXACT, STF), 10 %/4° (NSM)."""
    if kind == "force" and j == 3:
        return (0.10, 4.0) if method == "nsm" else (0.05, 3.0)
    if kind == "motion" and j == 3:
        return 0.03, 3.0
    return 0.01, 1.0


def assert_fig6(res):
    forces, motions = fig6_numbers(res)
    bad = []
    for kind, ours, seed in (("force", forces, FIG6_FORCES), ("motion", motions, FIG6_MOTIONS)):
        for m in seed:
            for j, (amp, ph) in enumerate(seed[m]):
                rt, pt = fig6_tolerances(kind, m, j)
                v = ours[m][j]
                dph = (np.degrees(np.angle(v)) - ph + 180) % 360 - 180
                if abs(abs(v) / amp - 1) > rt or abs(dph) > pt:
                    bad.append(f"{kind} {m} {engine.results.DOF[j]}: {abs(v):.4g} {np.degrees(np.angle(v)):.3f}° vs {amp} {ph}°")
    assert not bad, "\n".join(bad)


@pytest.fixture(scope="module")
def fig6_reference():
    mp = pytest.MonkeyPatch()
    mp.setattr(pipeline, "_solve_batch", lambda: reference_solve_batch)
    try:
        hull = engine.example_hull("modified-wigley")
        cond = engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=1.2)
        yield engine.solve_strip(hull, cond)
    finally:
        mp.undo()


def test_fig6_with_reference_solver(fig6_reference):
    assert_fig6(fig6_reference)


def test_exact_and_stf_agree(fig6_reference):
    # source: seed 001 Fig. 6 and §8.3: EXACT and STF agree to ~0.1 % (roll ~0.2 %, 0.1°)
    forces, _ = fig6_numbers(fig6_reference)
    for j in range(6):
        tol = 3e-3 if j == 3 else 1e-3
        assert abs(forces["stf"][j] / forces["exact"][j] - 1) < tol, j


# --------------------------------------------------------------------------------------------------
# identities with a coarser hull (fast)


@pytest.fixture(scope="module")
def coarse_hull():
    return engine.example_hull("modified-wigley").with_sections(20)


def _run(hull, **cond):
    return engine.solve_strip(hull, engine.Conditions(**cond), engine.StripOptions(n_panels=12))


def test_timman_newman_relation(coarse_hull, ref_solver):
    # seed 001 (57)-(60): T⁺_jk = T⁻_kj, i.e. H(U)_jk = H(−U)_kj, given the 2D reciprocity Q_jk = Q_kj
    panels = coarse_hull.panels(12)
    sec = section_data(panels)
    g = engine.constants.G
    K = np.array([2.0, 5.0])
    sol = reference_solve_batch(panels, K, k0=K, beta=np.array([np.pi, np.pi]))
    Q = radiation.section_coefficients(sol.phi, sec, 1000.0)
    # the 2D solutions are reciprocal to the discretisation error
    live = sec.live
    asym = np.abs(Q[:, live] - np.swapaxes(Q[:, live], -1, -2)).max() / np.abs(Q[:, live]).max()
    assert asym < 0.02
    Qs = 0.5 * (Q + np.swapaxes(Q, -1, -2))
    omega, U = np.sqrt(g * K), np.array([1.0, 1.0])
    Hp = radiation.radiation_3d(Qs, sec, omega, U)
    Hm = radiation.radiation_3d(Qs, sec, omega, -U)
    np.testing.assert_allclose(Hp, np.swapaxes(Hm, -1, -2), rtol=1e-12, atol=1e-12 * np.abs(Hp).max())
    # and with speed the coefficients themselves are not symmetric (the U-terms of (58) are real)
    assert abs(Hp[0, 2, 4] - Hp[0, 4, 2]) > 1e-3 * abs(Hp[0, 2, 4])


def test_zero_speed_haskind_and_symmetry(coarse_hull, ref_solver):
    # U = 0: Green's theorem (the Haskind relation in strip form) makes EXACT = STF; a, b symmetric
    res = _run(coarse_hull, froude=0.0, headings_deg=[120.0, 150.0, 180.0], wavelength_ratios=[0.7, 1.5])
    ex, st = res.exciting("exact"), res.exciting("stf")
    scale = np.abs(ex).max(axis=(0, 1, 2))
    assert np.all(np.abs(ex - st) <= 5e-3 * scale)  # 12 panels: collocation vs panel-mean BC
    for arr in (res.added_mass, res.damping):
        np.testing.assert_allclose(arr, np.swapaxes(arr, -1, -2), atol=0.02 * np.abs(arr).max())


def test_longitudinal_and_lateral_uncoupled(coarse_hull, ref_solver):
    res = _run(coarse_hull, froude=0.2, headings_deg=[150.0], wavelength_ratios=[1.0])
    lon, lat = [0, 2, 4], [1, 3, 5]
    for arr in (res.added_mass, res.damping):
        assert np.all(arr[..., lon, :][..., lat] == 0) and np.all(arr[..., lat, :][..., lon] == 0)
    # head seas: the lateral forces and motions vanish
    res = _run(coarse_hull, froude=0.2, headings_deg=[180.0], wavelength_ratios=[1.0])
    assert np.all(np.abs(res.rao()[..., lat]) < 1e-9)


@pytest.mark.parametrize("beta", [180.0, 150.0, 120.0])
def test_long_wave_limits(coarse_hull, ref_solver, beta):
    # source: seed 001 §4.4 (long waves balance restoring and FK): heave RAO → 1, pitch/(k0 ζa) → |cos β|
    lam = np.array([20.0, 40.0])
    res = _run(coarse_hull, froude=[0.0, 0.15], headings_deg=[beta], wavelength_ratios=lam)
    k0 = 2 * np.pi / (lam * res.L)
    X = res.rao()
    heave, pitch = np.abs(X[..., 2]), np.abs(X[..., 4]) / k0
    # λ/L = 40: heave within 0.3 %. Pitch within 1.5 %: the seed's measure n_x ds dx (which Fig. 6
    # reproduces to 4 digits) gives ∬ x n_x dS ≈ 0.95 ∇ instead of ∇, so the z·n1 part of the FK pitch
    # moment (68) falls slightly short of the ∇(OG − OB) in ρ g ∇ GM_L (87); 20 sections add 0.5 %.
    assert np.all(np.abs(heave[..., 1] - 1) < 0.003), heave
    assert np.all(np.abs(pitch[..., 1] - abs(np.cos(np.radians(beta)))) < 0.015), pitch
    # and it converges: the longer wave is closer
    assert np.all(np.abs(heave[..., 1] - 1) <= np.abs(heave[..., 0] - 1) + 1e-6)
