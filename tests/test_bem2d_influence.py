"""Analytic panel integrals of the 2D solver against numerical quadrature (scipy.integrate.quad)."""

import numpy as np
import pytest
from scipy import integrate, special

import seasheet.engine.bem2d.influence as influence
from seasheet.engine.bem2d.influence import rankine_segment, wave_fc_fs, wave_geometry
from seasheet.engine.bem2d.kochin import panel_exp_integrals, panel_normal_exp


def _fc_fs_quadrature(X, Y, K):
    """F_C, F_S of seed 001 (38)-(39) straight from their defining integrals (PV + residue −iπ·)."""
    cut = 40.0 / Y + 2 * K  # e^{−kY} < e^{−40} beyond
    pv_c = integrate.quad(lambda k: np.exp(-k * Y) * np.cos(k * X), 0, cut, weight="cauchy", wvar=K, limit=400)[0]
    pv_s = integrate.quad(lambda k: np.exp(-k * Y) * np.sin(k * X), 0, cut, weight="cauchy", wvar=K, limit=400)[0]
    res = np.exp(-K * Y)
    return pv_c - 1j * np.pi * res * np.cos(K * X), -(pv_s - 1j * np.pi * res * np.sin(K * X))


@pytest.mark.parametrize("X, Y, K", [(0.3, 0.5, 1.0), (-0.7, 0.2, 2.5), (0.0, 0.8, 1.3), (2.0, 0.4, 0.6)])
def test_fc_fs_match_their_defining_integrals(X, Y, K):
    # THEORY.md trap 5: the principal-branch E1 form must equal the PV integral plus the residue
    Z, sgn, _, _ = wave_geometry(np.array([X + 1j * Y]), np.array([0.0 + 0.0j]))
    FC, FS = wave_fc_fs(np.array([K]), Z, sgn)
    qc, qs = _fc_fs_quadrature(X, Y, K)
    assert FC.ravel()[0] == pytest.approx(qc, rel=1e-7, abs=1e-9)
    assert FS.ravel()[0] == pytest.approx(qs, rel=1e-7, abs=1e-9)


def _green(p, w, K):
    """G(P;Q) of seed 001 (30) for one field point p and one point w, F_C from scipy's exp1."""
    X, Y = p.real - w.real, p.imag + w.imag
    R, R1 = abs(p - w), abs(p - np.conj(w))
    Z = Y + 1j * abs(X)
    fc = (np.exp(-K * Z) * special.exp1(-K * Z)).real - 1j * np.pi * np.exp(-K * Z)
    return np.log(R) - np.log(R1) - 2 * fc


def _quad_complex(f, a, b):
    re = integrate.quad(lambda s: f(s).real, a, b, limit=200, epsabs=1e-12)[0]
    im = integrate.quad(lambda s: f(s).imag, a, b, limit=200, epsabs=1e-12)[0]
    return re + 1j * im


@pytest.mark.parametrize("K", [0.7, 3.0])
def test_panel_integrals_of_G_and_dG_dn(K):
    # a field point beside, below and on the free surface; panels at several slopes
    p = np.array([0.45 + 0.35j, 0.1 + 1.0j, 0.3 + 0.0j])
    a = np.array([0.2 + 0.6j, 0.5 + 0.5j, 0.9 + 0.1j])
    b = np.array([0.5 + 0.5j, 0.6 + 0.05j, 1.0 + 0.0j])
    I, J = rankine_segment(p, a, b)
    I2, J2 = rankine_segment(np.conj(p), a, b)
    Zn, sg, logZ, th = wave_geometry(p, np.concatenate([a, b]))
    FC, FS = wave_fc_fs(np.array([K]), Zn, sg)
    FC, FS, logZ, th = FC[0], FS[0], logZ, th
    n = a.size
    for j in range(n):
        d = b[j] - a[j]
        D = abs(d)
        e = d / D
        c, s = e.real, e.imag
        nrm = 1j * e  # outward normal (−sin δ, cos δ) as a complex number
        for i in range(p.size):
            S_num = _quad_complex(lambda t: _green(p[i], a[j] + e * t, K), 0, D)
            h = 1e-6
            dG = lambda t: (_green(p[i], a[j] + e * t + h * nrm, K) - _green(p[i], a[j] + e * t - h * nrm, K)) / (2 * h)
            D_num = _quad_complex(dG, 0, D)
            ja, jb = j, n + j
            Sw = (2 / K) * (s * (FC[i, jb] + logZ[i, jb] - FC[i, ja] - logZ[i, ja])
                            - c * (FS[i, jb] + th[i, jb] - FS[i, ja] - th[i, ja]))
            Dw = 2 * (FS[i, jb] - FS[i, ja])
            S_an = I[i, j] - I2[i, j] + Sw
            D_an = J[i, j] - J2[i, j] + Dw
            assert S_an == pytest.approx(S_num, rel=1e-7, abs=1e-9)
            assert D_an == pytest.approx(D_num, rel=1e-5, abs=1e-7)  # central difference of G


def test_rankine_self_and_collinear_panels():
    # self panel: ∫ log|w − p| over a panel of length D through its midpoint = D (log(D/2) − 1)
    a, b = np.array([0.0 + 1.0j]), np.array([1.0 + 1.0j])
    I, J = rankine_segment(np.array([0.5 + 1.0j]), a, b)
    assert I[0, 0] == pytest.approx(np.log(0.5) - 1.0, rel=1e-13)
    # collinear neighbour: no subtended angle, whatever the rounding of h
    I, J = rankine_segment(np.array([-0.5 + 1.0j, 1.7 + 1.0j]), a, b)
    assert np.all(np.abs(J) < 1e-14)
    exact = [1.5 * np.log(1.5) - 0.5 * np.log(0.5) - 1.0, 1.7 * np.log(1.7) - 0.7 * np.log(0.7) - 1.0]
    np.testing.assert_allclose(I[:, 0], exact, rtol=1e-13)


def test_exp_panel_integrals_f_g_h_e():
    # seed 001 (41)-(44) against quadrature, including w = 0 (horizontal panel, b = 0)
    y = np.array([[0.0, 0.4, 0.8, 0.8]])
    z = np.array([[1.0, 1.0, 0.6, 0.0]])
    for a_, b_ in ((1.3, 0.0), (1.3, 2.1), (0.4, -3.0)):
        f, g, h = panel_exp_integrals(y, z, a_, b_)
        for j in range(3):
            y0, z0, y1, z1 = y[0, j], z[0, j], y[0, j + 1], z[0, j + 1]
            D = np.hypot(y1 - y0, z1 - z0)
            pt = lambda s: (y0 + (y1 - y0) * s / D, z0 + (z1 - z0) * s / D)
            ex = lambda s: np.exp(-a_ * pt(s)[1] + 1j * b_ * pt(s)[0])
            assert f[0, j] == pytest.approx(_quad_complex(ex, 0, D), rel=1e-12, abs=1e-14)
            assert g[0, j] == pytest.approx(_quad_complex(lambda s: pt(s)[0] * ex(s), 0, D), rel=1e-12, abs=1e-14)
            assert h[0, j] == pytest.approx(_quad_complex(lambda s: pt(s)[1] * ex(s), 0, D), rel=1e-12, abs=1e-14)
    K = 1.7
    e = panel_normal_exp(y, z, K)
    for j in range(3):
        y0, z0, y1, z1 = y[0, j], z[0, j], y[0, j + 1], z[0, j + 1]
        D = np.hypot(y1 - y0, z1 - z0)
        ny, nz = -(z1 - z0) / D, (y1 - y0) / D
        dn = lambda s: K * (1j * ny - nz) * np.exp(-K * (z0 + (z1 - z0) * s / D) + 1j * K * (y0 + (y1 - y0) * s / D))
        assert e[0, j] == pytest.approx(_quad_complex(dn, 0, D), rel=1e-12)


def test_fused_and_numpy_assembly_agree(monkeypatch):
    from seasheet.engine.bem2d import Section
    from seasheet.engine.bem2d.solver import _Prepared

    a = Section.lewis(0.15, -0.05, 1.0, 16)
    b = Section.semicircle(0.7, 16)
    y = np.vstack([a.y, b.y, a.y, a.y, b.y])  # repeated sections share one assembly in the fused path
    z = np.vstack([a.z, b.z, a.z, a.z, b.z])
    prep = _Prepared(y, z, np.zeros((5, 16)), 4)
    assert prep.groups[0].size == 2
    K = np.array([0.4, 2.0, 9.0])
    monkeypatch.setattr(influence, "use_parallel", lambda: True)
    threaded = prep.matrices(K)
    monkeypatch.setattr(influence, "use_parallel", lambda: False)
    serial = prep.matrices(K)
    monkeypatch.setattr(influence, "_HAVE_FUSED", False)
    plain = prep.matrices(K)
    for key in ("sym", "anti"):
        for x, y, z in zip(threaded[key], serial[key], plain[key]):
            np.testing.assert_array_equal(x, y)
            np.testing.assert_allclose(x, z, rtol=1e-12, atol=1e-13)
