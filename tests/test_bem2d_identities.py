"""Identities, limits and contract checks of the 2D solver (THEORY.md "Identities", issue 3 Checks)."""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import constants
from seasheet.engine.bem2d import Section, solve_batch, solve_section
from seasheet.engine.bem2d.influence import rankine_segment, wave_fc_fs, wave_geometry
from seasheet.engine.bem2d.kochin import diffraction_sources, panel_exp_integrals
from seasheet.engine.geometry import PanelSet

G = constants.G


def _lewis_panels():
    return Section.lewis(0.12, -0.06, 1.0, 40).panels()


# --- energy, Haskind, STF ------------------------------------------------------------------------
def test_energy_identity_damping_from_kochin():
    # seed 000 (3.1) / THEORY.md: B_jj = ρω|Ã_j|²/K² = ρω|σ_j|² (|μ_j|²) with this solver's Kochin norm
    K = np.array([0.2, 0.8, 1.6, 3.0])
    sol = solve_batch(_lewis_panels(), K)
    om = np.sqrt(G * K)
    for j in (1, 2):  # sway, heave
        np.testing.assert_allclose(sol.damping[:, 0, j, j], om * np.abs(sol.kochin[:, 0, j]) ** 2, rtol=2e-3)
    # roll about O: a small damping, the same identity to the discretisation error of n_4
    np.testing.assert_allclose(sol.damping[:, 0, 3, 3], om * np.abs(sol.kochin[:, 0, 3]) ** 2, rtol=3e-2)


def _fk_and_scattering(pn, sol, K, beta):
    """∫ φ0 n_j ds (exact panel integrals) and ∫ φ7 n_j ds over the whole contour: heave, sway."""
    ny, nz = pn.normals_2d
    D = pn.lengths
    f, _, _ = panel_exp_integrals(pn.y[None], pn.z[None], K[:, None, None], -K[:, None, None] * np.sin(beta)[:, None, None])
    fk3 = 2 * np.sum(nz * f.real, axis=-1)[:, 0]
    fk2 = 2j * np.sum(ny * f.imag, axis=-1)[:, 0]
    sc3 = 2 * np.sum(sol.phi7c * nz * D, axis=-1)[:, 0]
    sc2 = 2 * np.sum(sol.phi7s * ny * D, axis=-1)[:, 0]
    return fk3, fk2, sc3, sc2


def test_haskind_relation_beam_seas_zero_speed():
    # U = 0, β = 90°: ∫(φ0 + φ7) n_j ds = ∫(φ0 ∂φ_j/∂n − φ_j ∂φ0/∂n) ds = σ_j − iμ_j (Haskind, (116))
    pn = _lewis_panels()
    K = np.array([0.3, 1.0, 2.0, 3.5])
    beta = np.full(K.shape, np.pi / 2)
    sol = solve_batch(pn, K, k0=K, beta=beta)
    fk3, fk2, sc3, sc2 = _fk_and_scattering(pn, sol, K, beta)
    np.testing.assert_allclose(fk3 + sc3, sol.kochin[:, 0, 2], rtol=3e-3)
    np.testing.assert_allclose(fk2 + sc2, -1j * sol.kochin[:, 0, 1], rtol=3e-3)


@pytest.mark.parametrize("beta_deg", [30.0, 120.0, 165.0])
def test_haskind_oblique_zero_speed_equals_stf(beta_deg):
    # U = 0 (K = k0): ∫ φ7 n_j ds = −∫ φ_j ∂φ0/∂n ds (seed 001 (79)-(82)), diffraction vs radiation
    pn = _lewis_panels()
    K = np.array([0.5, 1.5, 3.0])
    beta = np.full(K.shape, np.radians(beta_deg))
    sol = solve_batch(pn, K, k0=K, beta=beta)
    _, _, sc3, sc2 = _fk_and_scattering(pn, sol, K, beta)
    ny, nz = pn.normals_2d
    vC, vS = diffraction_sources(pn.y, pn.z, {"x": pn.nx, "y": ny, "z": nz}, K, beta)
    stf3 = 2 * np.sum(sol.phi[:, :, 2] * vC, axis=-1)[:, 0]
    stf2 = 2 * np.sum(sol.phi[:, :, 1] * vS, axis=-1)[:, 0]
    np.testing.assert_allclose(sc3, stf3, rtol=3e-3, atol=3e-4)
    np.testing.assert_allclose(sc2, stf2, rtol=3e-3, atol=3e-4)


def test_diffraction_kochin_matches_the_far_field_of_the_solution():
    # (119): the Kochin function is the amplitude of φ7 far away, φ7 → i(σ7 ± iμ7) e^{−Kz−iK|y|};
    # evaluate the solved potential at y = ±Y through the Green representation 2πφ = ∫(G ∂φ/∂n − φ ∂G/∂n)
    base = Section.lewis(0.1, -0.04, 1.0, 40).panels()
    nx = 0.3 * np.linspace(0.2, 1.0, 40)[None, :]  # a bow-like n_x: the ñ_z = n_z + i n_x cos β term is on
    pn = PanelSet(x=base.x, y=base.y, z=base.z, nx=nx, degenerate=base.degenerate)
    K, k0, beta = np.array([1.2]), np.array([0.8]), np.array([np.radians(140.0)])
    sol = solve_batch(pn, K, k0=k0, beta=beta)
    ny, nz = pn.normals_2d
    vC, vS = diffraction_sources(pn.y, pn.z, {"x": pn.nx, "y": ny, "z": nz}, k0, beta)
    D = pn.lengths[0]
    w = pn.y[0] + 1j * pn.z[0]
    wm = -np.conj(w)  # port nodes
    Yf, zf = 200.0, 0.3
    for side in (+1, -1):
        p = np.array([side * Yf + 1j * zf])
        tot = 0.0
        # starboard panels j → j+1; port panels from mirror(j+1) to mirror(j) (outward left normal)
        for a, b, sgn_s in ((w[:-1], w[1:], 1.0), (wm[1:], wm[:-1], -1.0)):
            I, J = rankine_segment(p, a, b)
            I2, J2 = rankine_segment(np.conj(p), a, b)
            Za, sa, la, ta = wave_geometry(p, a)
            Zb, sb, lb, tb = wave_geometry(p, b)
            FCa, FSa = wave_fc_fs(K, Za, sa)
            FCb, FSb = wave_fc_fs(K, Zb, sb)
            c, s = (b - a).real / D, (b - a).imag / D
            S = I - I2 + (2 / K[0]) * (s * (FCb[0] + lb - FCa[0] - la) - c * (FSb[0] + tb - FSa[0] - ta))
            Dm = J - J2 + 2 * (FSb[0] - FSa[0])
            dn = (vC[0, 0] + sgn_s * vS[0, 0]) / D  # φ7^C even, φ7^S odd in y
            ph = sol.phi7c[0, 0] + sgn_s * sol.phi7s[0, 0]
            tot = tot + np.sum(S[0] * dn - Dm[0] * ph)
        phi_far = tot / (2 * np.pi)
        sig, mu = sol.kochin7[0, 0]
        expect = 1j * (sig + side * 1j * mu) * np.exp(-K[0] * zf - 1j * K[0] * Yf)
        assert phi_far == pytest.approx(expect, rel=2e-3, abs=2e-4)


# --- limits and symmetry ---------------------------------------------------------------------------
def _full_contour_heave(y, z, K):
    """Heave on the WHOLE contour with no symmetry assumed (port panels as ordinary panels)."""
    yy = np.concatenate([-y[::-1], y[1:]])  # port waterline → keel → starboard waterline
    zz = np.concatenate([z[::-1], z[1:]])
    w = yy + 1j * zz  # travelled this way, the left normal points into the fluid on both halves
    a, b = w[:-1], w[1:]
    p = 0.5 * (a + b)
    I, J = rankine_segment(p, a, b)
    I2, J2 = rankine_segment(np.conj(p), a, b)
    n = a.size
    J[np.arange(n), np.arange(n)] = 0.0
    Z, sg, lz, th = wave_geometry(p, w)
    FC, FS = wave_fc_fs(np.array([K]), Z, sg)
    d = b - a
    D = np.abs(d)
    c, s = d.real / D, d.imag / D
    S = I - I2 + (2 / K) * (s * np.diff(FC[0] + lz, axis=-1) - c * np.diff(FS[0] + th, axis=-1))
    A = J - J2 + 2 * np.diff(FS[0], axis=-1) + np.pi * np.eye(n)
    ny, nz = -s, c
    phi = np.linalg.solve(A, S @ nz)
    return phi, ny, nz, D


def test_no_sway_heave_coupling_and_image_method():
    # a symmetric section solved as a whole contour (no image method): ∫ φ3 n_y ds = 0 and the
    # starboard half equals the half-section solution of the image method
    pn = Section.lewis(0.1, -0.05, 1.0, 24).panels()
    K = 1.1
    phi_full, ny, nz, D = _full_contour_heave(pn.y[0], pn.z[0], K)
    n = pn.n_panels
    assert abs(np.sum(phi_full * ny * D)) < 1e-10 * np.sum(np.abs(phi_full) * D)
    sol = solve_batch(pn, np.array([K]), irregular="keep")
    np.testing.assert_allclose(phi_full[n:], sol.phi[0, 0, 2], rtol=1e-9)
    np.testing.assert_allclose(phi_full[:n][::-1], sol.phi[0, 0, 2], rtol=1e-9)
    assert np.all(sol.added_mass[0, 0, 1, 2] == 0) and np.all(sol.radiation_integral[0, 0, [0, 2]][:, [1, 3]] == 0)


@pytest.mark.parametrize("a1, a3", [(0.0, 0.0), (0.2, -0.05), (-0.15, -0.1), (0.3, 0.1)])
def test_lewis_infinite_frequency_heave(a1, a3):
    # Lewis (1929): A33(∞) = (ρπ/2) M² [(1 + a1)² + 3 a3²] for y + iz = M(ζ + a1/ζ + a3/ζ³)
    # (half the added mass of the closed double body; b = M(1 + a1 + a3), d = M(1 − a1 + a3))
    M, rho = 1.3, 1000.0
    sec = Section.lewis(a1, a3, M, 80)
    res = solve_section(sec, math.inf, rho=rho)
    exact = 0.5 * rho * np.pi * M**2 * ((1 + a1) ** 2 + 3 * a3**2)
    assert res.added_mass[1, 1] == pytest.approx(exact, rel=5e-4)  # constant panels, N = 80: ~5e-5 seen


def test_high_frequency_limit_is_approached_by_finite_K():
    pn = _lewis_panels()
    sol = solve_batch(pn, np.array([200.0, 2000.0, np.inf]))
    a_inf = sol.added_mass[2, 0, 2, 2]
    assert sol.failed.tolist() == [False, False, False]
    assert abs(sol.added_mass[1, 0, 2, 2] / a_inf - 1) < abs(sol.added_mass[0, 0, 2, 2] / a_inf - 1) < 0.02
    assert np.all(sol.damping[2] == 0) and np.all(sol.kochin[2] == 0)


# --- irregular frequencies -----------------------------------------------------------------------
def _heave_window(irregular, n_panels=30):
    sec = Section.rectangle(1.0, 1.0, n_panels)  # b = d: B/d = 2
    Kb = np.linspace(1.60, 1.85, 26)
    sol = solve_batch(sec.panels(), Kb, irregular=irregular)
    A = sol.added_mass[:, 0, 2, 2]
    B = sol.damping[:, 0, 2, 2] / np.sqrt(G * Kb)
    dev = []
    for v in (A, B):
        fit = np.polyval(np.polyfit(Kb, v, 3), Kb)
        dev.append(np.max(np.abs(v / fit - 1)))
    return dev


def test_first_irregular_frequency_of_the_rectangle_is_removed():
    # THEORY.md trap 7: K = m coth(m d), m = π/(2b) → K b = 1.7126 for b = d
    assert (np.pi / 2) / np.tanh(np.pi / 2) == pytest.approx(1.7126, abs=1e-4)
    dev_remove = _heave_window("remove")
    dev_keep = _heave_window("keep")
    assert max(dev_remove) < 5e-3
    assert max(dev_keep) > 5e-2


def test_antisymmetric_irregular_frequency_is_removed():
    # second irregular frequency (antisymmetric, sin(π y/b)): K b = π coth(π d/b) = 3.1533 for b = d
    sec = Section.rectangle(1.0, 1.0, 30)
    Kb = np.linspace(3.0, 3.3, 31)
    dev = {}
    for irr in ("remove", "keep"):
        sol = solve_batch(sec.panels(), Kb, irregular=irr)
        v = sol.added_mass[:, 0, 1, 1]
        dev[irr] = np.max(np.abs(v / np.polyval(np.polyfit(Kb, v, 3), Kb) - 1))
    assert dev["remove"] < 5e-3 < dev["keep"]


def test_heave_stays_smooth_where_the_free_surface_rows_switch_on(monkeypatch):
    # the interior rows ramp in between 0.5 and 0.75 of the first irregular K (here K b 0.86-1.28):
    # no step in the curves; a hard switch at 0.75 leaves one of about 1e-4 in A and 7e-4 in B
    import seasheet.engine.bem2d.solver as solver

    sec = Section.rectangle(1.0, 1.0, 30)
    Kb = np.linspace(0.75, 1.4, 66)

    def devs():
        sol = solve_batch(sec.panels(), Kb)
        out = []
        for v in (sol.added_mass[:, 0, 2, 2], sol.damping[:, 0, 2, 2]):
            out.append(np.max(np.abs(v / np.polyval(np.polyfit(Kb, v, 5), Kb) - 1)))
        return out

    dA, dB = devs()
    assert dA < 5e-5 and dB < 3e-4
    monkeypatch.setattr(solver, "FS_RAMP", (0.7499, 0.75))
    hA, hB = devs()
    assert hB > 2 * dB  # the test would see a hard switch


# --- batching and the contract ----------------------------------------------------------------------
def test_batch_equals_single_sections_and_degenerate_rows():
    s1 = Section.semicircle(1.0, 12).panels()
    s2 = Section.lewis(0.2, -0.05, 0.8, 12).panels()
    y = np.vstack([s1.y, np.zeros(13), s2.y])
    z = np.vstack([s1.z, np.zeros(13), s2.z])
    nx = np.vstack([np.full(12, 0.1), np.zeros(12), np.full(12, -0.2)])
    pn = PanelSet(x=np.array([-1.0, 0.0, 1.0]), y=y, z=z, nx=nx, degenerate=np.array([False, True, False]))
    K = np.array([0.5, 2.0, 11.0])
    k0, beta = np.array([0.4, 1.5, 9.0]), np.radians([150.0, 90.0, 20.0])
    sol = solve_batch(pn, K, k0=k0, beta=beta)
    for i, _single in ((0, s1), (2, s2)):
        one = PanelSet(x=np.zeros(1), y=y[i:i + 1], z=z[i:i + 1], nx=nx[i:i + 1], degenerate=np.zeros(1, bool))
        ref = solve_batch(one, K, k0=k0, beta=beta)
        for name in ("phi", "phi7c", "phi7s", "added_mass", "damping", "kochin", "kochin7", "kochin7_nsm"):
            np.testing.assert_allclose(getattr(sol, name)[:, i], getattr(ref, name)[:, 0], rtol=1e-10, atol=1e-13)
    for name in ("phi", "phi7c", "added_mass", "damping", "kochin", "kochin7", "kochin7_nsm"):
        assert np.all(getattr(sol, name)[:, 1] == 0)
    assert sol.phi.shape == (3, 3, 4, 12) and sol.kochin.shape == (3, 3, 4) and sol.kochin7.shape == (3, 3, 2)


def test_frequency_chunks_stitch_and_groups_mix(monkeypatch):
    # entries below, inside and above the free-surface-row ramp and K = inf, solved in chunks of one
    import seasheet.engine.bem2d.solver as solver

    pn = Section.lewis(0.1, -0.05, 1.0, 16).panels()
    K = np.array([0.3, 1.2, 2.5, np.inf, 0.9, 6.0])
    k0, beta = K.copy(), np.radians([90.0, 120.0, 150.0, 180.0, 60.0, 30.0])
    k0[3] = 5.0
    whole = solve_batch(pn, K, k0=k0, beta=beta)
    monkeypatch.setattr(solver, "_CHUNK_ELEMENTS", 1)
    solver._PREPARED.clear()
    parts = solve_batch(pn, K, k0=k0, beta=beta)
    for name in ("phi", "phi7c", "added_mass", "damping", "kochin", "kochin7"):
        np.testing.assert_allclose(getattr(parts, name), getattr(whole, name), rtol=1e-10, atol=1e-13)
    for i in range(K.size):
        one = solve_batch(pn, K[i:i + 1], k0=k0[i:i + 1], beta=beta[i:i + 1])
        np.testing.assert_allclose(one.added_mass[0], whole.added_mass[i], rtol=1e-10, atol=1e-13)


def test_entries_sharing_K_share_one_solve():
    # U = 0, several headings: one factorisation per K, diffraction columns side by side; the same
    # numbers as solving each heading alone
    pn = Section.lewis(0.1, -0.05, 1.0, 16).panels()
    k = np.array([0.4, 1.1, 2.6])
    betas = np.radians([0.0, 45.0, 90.0, 135.0, 180.0])
    K, beta = np.tile(k, betas.size), np.repeat(betas, k.size)
    sol = solve_batch(pn, K, k0=K, beta=beta)
    for i, b in enumerate(betas):
        one = solve_batch(pn, k, k0=k, beta=np.full(k.size, b))
        sl = slice(i * k.size, (i + 1) * k.size)
        for name in ("phi", "phi7c", "phi7s", "added_mass", "kochin", "kochin7", "kochin7_nsm"):
            np.testing.assert_allclose(getattr(sol, name)[sl], getattr(one, name), rtol=1e-10, atol=1e-13)


def test_a_heading_shared_K_does_not_widen_the_other_solves(monkeypatch):
    # issue 14: K with at most two entries are solved 4 columns wide apart from a K shared by many headings;
    # the answers are the bits of every K at the chunk's full width (OpenBLAS gives a column the same bits in
    # any full 4-column block; the solve is column by column), and each K's solve really is narrower
    import seasheet.engine.bem2d.solver as solver

    pn = Section.lewis(0.1, -0.05, 1.0, 16).panels()
    shared = np.full(7, 1.1)  # seven headings at U = 0
    K = np.concatenate([[0.4, 2.6, 0.7, 0.7], shared])
    k0 = np.concatenate([[0.45, 2.2, 0.8, 0.6], shared])
    beta = np.radians(np.concatenate([[150.0, 30.0, 120.0, 60.0], np.linspace(0.0, 180.0, 7)]))
    widths = []
    real = solver._solve
    monkeypatch.setattr(solver, "_solve", lambda S, A, v, ls: widths.append(v.shape[-1]) or real(S, A, v, ls))
    got = solve_batch(pn, K, k0=k0, beta=beta)
    # sym and anti: the narrow K at 4 columns (K = 2.6 in a chunk part of its own: free-surface rows), the shared
    # K alone at 2 + 7
    assert sorted(set(widths)) == [4, 9] and widths.count(9) == 2
    monkeypatch.setattr(solver, "_widths", lambda counts: (np.arange(counts.size), [(slice(0, counts.size),
                                                                                    2 + int(counts.max()))]))
    solver._PREPARED.clear()
    ref = solve_batch(pn, K, k0=k0, beta=beta)
    for name in ("phi", "phi7c", "phi7s", "added_mass", "damping", "kochin", "kochin7", "kochin7_nsm"):
        assert np.array_equal(getattr(got, name), getattr(ref, name)), name


def test_surge_potential_and_nx_term():
    # φ1 (∂φ1/∂n = n_x) is symmetric and scales with n_x; the ñ_z = n_z + i n_x cos β term enters φ7^C
    base = Section.semicircle(1.0, 16).panels()
    pn = PanelSet(x=base.x, y=base.y, z=base.z, nx=np.full((1, 16), 0.2), degenerate=base.degenerate)
    K = np.array([1.0])
    a = solve_batch(pn, K, k0=K, beta=np.array([np.pi]))
    b = solve_batch(PanelSet(x=base.x, y=base.y, z=base.z, nx=np.full((1, 16), 0.4), degenerate=base.degenerate),
                    K, k0=K, beta=np.array([np.pi]))
    np.testing.assert_allclose(b.phi[:, :, 0], 2 * a.phi[:, :, 0], rtol=1e-12)
    # head seas, cos β = −1: φ7^C = k0 (−i φ1 + …) part linear in n_x
    c = solve_batch(base, K, k0=K, beta=np.array([np.pi]))
    np.testing.assert_allclose(b.phi7c - c.phi7c, 2 * (a.phi7c - c.phi7c), rtol=1e-9, atol=1e-12)
    assert np.max(np.abs(a.phi7c - c.phi7c)) > 1e-3


def test_nsm_kochin_formula_and_long_wave_agreement():
    # (130)-(131) recomputed from the radiation Kochin functions, c_β of (27), z_s = A/B
    pn = Section.lewis(0.1, -0.05, 1.0, 30).panels()
    K = np.array([0.05, 0.05, 1.0])
    k0 = np.array([0.05, 0.05, 0.7])
    beta = np.radians([90.0, 150.0, 120.0])
    sol = solve_batch(pn, K, k0=k0, beta=beta)
    b, A = pn.half_breadth[0], pn.area[0]
    cb = np.sin(k0 * b * np.sin(beta)) / (k0 * b * np.sin(beta))
    fac = k0 * cb * np.exp(-k0 * A / (2 * b))
    sig = fac * (1j * np.cos(beta) * sol.kochin[:, 0, 0] + sol.kochin[:, 0, 2])
    mu = fac * 1j * np.sin(beta) * sol.kochin[:, 0, 1]
    np.testing.assert_allclose(sol.kochin7_nsm[:, 0, 0], sig, rtol=1e-12)
    np.testing.assert_allclose(sol.kochin7_nsm[:, 0, 1], mu, rtol=1e-12)
    # long waves: the direct solution and the NSM agree (the body condition is nearly uniform)
    np.testing.assert_allclose(sol.kochin7[:2, 0], sol.kochin7_nsm[:2, 0], rtol=0.05, atol=1e-4)


def test_failed_entries_are_nan_and_flagged():
    pn = Section.semicircle(1.0, 10).panels()
    sol = solve_batch(pn, np.array([1.0, 0.0, -2.0, np.nan, np.inf]))
    assert sol.failed.tolist() == [False, True, True, True, False]
    assert np.all(np.isnan(sol.added_mass[1:4])) and np.all(np.isfinite(sol.added_mass[[0, 4]]))


def test_bad_input_raises_input_error_naming_fields():
    pn = Section.semicircle(1.0, 10).panels()
    with pytest.raises(engine.InputError) as e:
        solve_batch(pn, np.ones((2, 2)), k0=np.ones(3), beta=None, irregular="maybe")
    fields = {p.field for p in e.value.problems}
    assert {"K", "k0/beta", "irregular"} <= fields
    with pytest.raises(engine.InputError) as e:
        Section.from_points([0.1, 1.0], [1.0, 0.2])
    assert {"y[0]", "z[-1]"} <= {p.field for p in e.value.problems}
    with pytest.raises(engine.InputError):
        solve_section(Section.semicircle(1.0, 8), [1.0, -1.0])
    with pytest.raises(engine.InputError):
        Section.semicircle(-1.0, 8)


def test_section_from_points_reverses_and_snaps():
    t = np.linspace(0, np.pi / 2, 9)
    ref = Section.semicircle(1.0, 8)
    rev = Section.from_points(np.cos(t), np.sin(t))  # waterline → keel, y[-1] = cos(π/2) ≈ 6e-17
    np.testing.assert_allclose(rev.y, ref.y, atol=1e-15)
    np.testing.assert_allclose(rev.z, ref.z, atol=1e-15)
    assert rev.y[0] == 0.0 and rev.z[-1] == 0.0


def test_solve_section_api_shapes_and_units():
    sec = engine.Section.lewis(0.15, -0.05, 2.0, 24)
    r = engine.solve_section(sec, [0.5, 1.0, 2.0], rho=1025.0)
    assert r.added_mass.shape == (3, 3, 3) and r.damping.shape == (3, 3, 3)
    r1 = engine.solve_section(sec, 1.0, rho=1025.0)
    assert r1.added_mass.shape == (3, 3)
    np.testing.assert_allclose(r1.added_mass, r.added_mass[1], rtol=1e-12)
    r2 = engine.solve_section(sec, 1.0, rho=1000.0)
    np.testing.assert_allclose(r2.damping * 1.025, r1.damping, rtol=1e-12)
    # symmetric section: sway/heave and heave/roll coupling vanish, sway/roll does not
    assert r1.added_mass[0, 1] == 0 and r1.added_mass[1, 2] == 0 and r1.added_mass[0, 2] != 0
    # a circle centred at O: n_4 = 0, so roll about O radiates nothing
    rc = engine.solve_section(engine.Section.semicircle(2.0, 24), 1.0)
    assert np.all(np.abs(rc.added_mass[2]) < 1e-12 * np.abs(rc.added_mass[1, 1]))


def test_solves_on_a_helper_thread_give_the_same_bits(monkeypatch):
    # issue 14: with a core to spare, _solve hands half the frequencies to a helper thread; every system is
    # solved alone by the same LAPACK call, so the result is bit for bit the one-thread result
    from seasheet.engine.bem2d import Section, solver

    pn = Section.lewis(0.1, -0.05, 1.0, 16).panels()
    K = np.geomspace(0.2, 20.0, 9)  # the high K use the interior free-surface rows (least squares)
    beta = np.radians(np.linspace(0.0, 180.0, 9))
    calls = []
    real = solver._solve_one_thread
    monkeypatch.setattr(solver, "_solve_one_thread", lambda *a: calls.append(a[0].shape[0]) or real(*a))
    monkeypatch.setattr(solver, "_SPLIT_MIN", 0)
    import threading

    where = []  # and the radiation Kochin functions go to the helper while this thread does the diffraction's
    real_koch = solver.radiation_kochin
    monkeypatch.setattr(solver, "radiation_kochin",
                        lambda *a: where.append(threading.current_thread().name) or real_koch(*a))
    runs = {}
    for threaded in (False, True):
        monkeypatch.setattr(solver, "use_parallel", lambda t=threaded: t)
        solver._PREPARED.clear()
        calls.clear()
        runs[threaded] = solve_batch(pn, K, k0=K, beta=beta)
        runs[(threaded, "calls")] = len(calls)
    assert runs[(True, "calls")] > runs[(False, "calls")]  # the threaded run did split its stacks
    main = threading.main_thread().name
    assert main in where and any(w.startswith("seasheet-helper") for w in where)
    for name in ("phi", "phi7c", "phi7s", "added_mass", "damping", "kochin", "kochin7"):
        assert np.array_equal(getattr(runs[True], name), getattr(runs[False], name)), name
