"""Half-immersed circle in heave: the BEM against Ursell's multipole expansion (independent of the BEM).

Reference: F. Ursell (1949), "On the heaving motion of a circular cylinder on the surface of a fluid",
Q. J. Mech. Appl. Math. 2, 218-231; the form used here follows C. M. Linton & P. McIver (2001),
"Handbook of Mathematical Techniques for Wave/Structure Interactions", §4.2 (multipoles for a
half-immersed circle). The potential is a wave source at the centre plus the free-surface multipoles

    ψ_m = Re[ζ^{−2m} + K a/(2m − 1) ζ^{−(2m−1)}],  ζ = (y + i x)/a   (x across, y down),

each of which satisfies K φ + ∂φ/∂y = 0 on y = 0; the truncated series (M terms) is fitted to the body
condition ∂φ/∂r = cos θ on r = a by least squares at Gauss points. The wave source is
−[H(y − ix) + H(y + ix)] with H(ζ') = ∫₀^∞ e^{−kζ'}/(k − K + i0) dk = −e^{−Kζ'}[γ + log Kζ' + iπ +
Σ (Kζ')^n/(n·n!)], a convergent series written out below (no E1 routine of the project or of scipy is
used). The series is converged to about 1e-4 (checked below by halving M).
"""

import numpy as np
import pytest

from seasheet.engine import constants
from seasheet.engine.bem2d import Section, solve_section

EULER = 0.57721566490153286060651209  # Euler's constant (mathematics)


def _H(zp, K, nterms=90):
    """∫₀^∞ e^{−kζ'}/(k − K + i0) dk for Re ζ' > 0 by the convergent series (|Kζ'| ≤ 3 here)."""
    x = K * zp
    s = np.zeros_like(x)
    term = np.ones_like(x)
    for n in range(1, nterms + 1):
        term = term * x / n
        s = s + term / n
    return -np.exp(-x) * (EULER + np.log(x) + 1j * np.pi + s)


def ursell_heave(Ka, M=120, nq=None):
    """Heave added mass and damping of a half-immersed circle, A/(ρπa²/2) and B/(ρωπa²/2)."""
    nq = nq or 3 * M
    K = Ka  # a = 1
    t, wq = np.polynomial.legendre.leggauss(nq)
    th, wq = 0.25 * np.pi * (t + 1.0), 0.25 * np.pi * wq  # θ from the downward vertical, (0, π/2)
    x, y = np.sin(th), np.cos(th)
    z1, z2 = y - 1j * x, y + 1j * x
    H1, H2 = _H(z1, K), _H(z2, K)
    dH1, dH2 = -1.0 / z1 - K * H1, -1.0 / z2 - K * H2  # H' = −1/ζ' − K H
    src = -(H1 + H2)
    src_x, src_y = -(-1j * dH1 + 1j * dH2), -(dH1 + dH2)
    dnorm = [x * src_x + y * src_y]  # ∂/∂r = sin θ ∂x + cos θ ∂y on r = 1
    inv = 1.0 / (y + 1j * x)
    pw = np.cumprod(np.broadcast_to(inv[:, None], (nq, 2 * M + 1)), axis=1)  # pw[:, n-1] = ζ^{−n}
    m = np.arange(1, M + 1)
    f = pw[:, 2 * m - 1] + K / (2 * m - 1) * pw[:, 2 * m - 2]  # (nq, M)
    fp = -2 * m * pw[:, 2 * m] - K * pw[:, 2 * m - 1]
    V = np.concatenate([src[:, None], f.real], axis=1)
    A = np.concatenate([dnorm[0][:, None], x[:, None] * (-fp.imag) + y[:, None] * fp.real], axis=1)
    q, r = np.linalg.qr(A.astype(complex))  # least squares through QR (the columns are well conditioned on r = a)
    coef = np.linalg.solve(r, np.conj(q.T) @ np.cos(th))
    phi = V @ coef
    I = 2.0 * np.sum(wq * phi * np.cos(th))  # ∫ φ n_z ds over the whole contour
    # far field φ → 2πi α e^{−Ky−iK|x|}: the energy identity Im I = |2πα|² checks the series itself
    return -I.real / (np.pi / 2), I.imag / (np.pi / 2), 4 * np.pi**2 * abs(coef[0]) ** 2 / (np.pi / 2)


KA = np.array([0.05, 0.1, 0.2, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0])


@pytest.fixture(scope="module")
def reference():
    return np.array([ursell_heave(k)[:2] for k in KA])  # (n, 2): A', B'


def _bem(n_panels, Ka, a=1.0):
    g = constants.G
    res = solve_section(Section.semicircle(a, n_panels), np.sqrt(Ka / a * g), rho=1.0, g=g)
    omega = np.sqrt(Ka / a * g)
    return res.added_mass[:, 1, 1] / (np.pi * a**2 / 2), res.damping[:, 1, 1] / (omega * np.pi * a**2 / 2)


def test_reference_series_is_converged():
    # doubling the number of multipoles changes the reference by far less than the 0.5 % tolerance
    for Ka in (0.05, 1.0, 3.0):
        a1, b1, e1 = ursell_heave(Ka, M=60)
        a2, b2, e2 = ursell_heave(Ka, M=120)
        assert abs(a1 / a2 - 1) < 5e-5 and abs(b1 / b2 - 1) < 5e-4
        assert abs(e2 / b2 - 1) < 1e-3  # energy identity of the series itself


def test_reference_limits():
    # high frequency: A → ρπa²/2 (the K → ∞ double body); Ursell's curve passes 0.6-0.65 near Ka = 1
    a_hi, _, _ = ursell_heave(3.0)
    assert 0.75 < a_hi < 1.0


def test_heave_against_ursell_within_half_percent(reference):
    A, B = _bem(40, KA)
    np.testing.assert_allclose(A, reference[:, 0], rtol=5e-3)
    np.testing.assert_allclose(B, reference[:, 1], rtol=5e-3)


def test_low_frequency_heave_against_ursell():
    # below the required range as well: K a = 1e-3, 1e-2, where A grows like log(1/(K a))
    Ka = np.array([1e-3, 1e-2])
    ref = np.array([ursell_heave(k)[:2] for k in Ka])
    A, B = _bem(40, Ka)
    np.testing.assert_allclose(A, ref[:, 0], rtol=1e-3)
    np.testing.assert_allclose(B, ref[:, 1], rtol=1e-3)


def test_scale_invariance():
    # coefficients depend on K a only: a = 2.5 m at the same K a gives the same nondimensional values
    A1, B1 = _bem(30, KA[[1, 4, 7]], a=1.0)
    A2, B2 = _bem(30, KA[[1, 4, 7]], a=2.5)
    np.testing.assert_allclose(A2, A1, rtol=1e-10)
    np.testing.assert_allclose(B2, B1, rtol=1e-10)


def test_convergence_with_panel_count(reference):
    # constant panels: the error falls about fourfold per doubling of N (second order)
    errs = []
    for n in (10, 20, 40):
        A, B = _bem(n, KA)
        errs.append(max(np.max(np.abs(A / reference[:, 0] - 1)), np.max(np.abs(B / reference[:, 1] - 1))))
    assert errs[0] > errs[1] > errs[2]
    assert errs[0] / errs[1] > 3.0 and errs[1] / errs[2] > 3.0


def test_high_frequency_limit():
    # seed 001 / THEORY.md identity: heave added mass → ρπb²/2 as K → ∞ (φ = 0 on the free surface)
    rho = 1025.0
    res = solve_section(Section.semicircle(1.5, 40), np.inf, rho=rho)
    assert res.added_mass[1, 1] == pytest.approx(rho * np.pi * 1.5**2 / 2, rel=1e-4)
    assert np.all(res.damping == 0)
    # and the finite-K curve approaches it: at K a = 50 within a few per cent
    r = solve_section(Section.semicircle(1.0, 80), np.sqrt(50 * constants.G), rho=1.0)
    assert r.added_mass[1, 1] / (np.pi / 2) == pytest.approx(1.0, abs=0.03)


def test_sway_high_frequency_limit():
    # φ = 0 on z = 0 makes the image half move the other way: the normal velocity on the whole circle
    # is cos ψ·sgn(sin ψ) = Σ_{n even} 4n/(π(n² − 1)) sin nψ, so A22(∞) = (ρπa²/2) Σ b_n²/n
    # = (ρπa²/2)(32/π²) Σ_m m/(4m² − 1)² = (ρπa²/2)(4/π²) = 2ρa²/π (Fourier series; Σ m/(4m²−1)² = 1/8)
    m = np.arange(1, 200001)
    assert np.sum(m / (4.0 * m**2 - 1) ** 2) == pytest.approx(1 / 8, rel=1e-9)
    res = solve_section(Section.semicircle(1.0, 80), np.inf, rho=1.0)
    assert res.added_mass[0, 0] == pytest.approx(2 / np.pi, rel=5e-4)  # N = 80: 2.6e-4 seen

