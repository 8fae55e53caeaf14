"""Fourier-series (Glauert) tails of the semi-infinite k-ranges: seed 001 (160)-(203), (234)-(242).

The analytic tail terms are checked against brute-force k-integration of the Kochin functions of smooth
distributions with Q(±1) = M(±1) = 0 (the assumption of (162)); the δ-function parts of (163), (167),
which cancel between the two semi-infinite ranges and are left out of (235)-(242), are added back from
their x-integrals.
"""

import numpy as np
import pytest
from scipy.integrate import quad

from seasheet.engine.farfield.steady import fourier_coefficients, tail_sums

GX, GW = np.polynomial.legendre.leggauss(300)  # exact to round-off for |k| ≤ 130 here


def Qf(x):
    return (1 - x**2) ** 3 * (1.0 + 0.5 * x + 0.3j * x**2)


def Mf(x):
    return (1 - x**2) ** 3 * (0.4 - 0.7j * x + 0.2 * x**3)


def d(f, x, h=1e-5):
    return (f(x + h) - f(x - h)) / (2 * h)


def xint(f):
    return np.sum(f(GX) * GW)


def brute(nu, direction):
    """k-integrals from ν to ±∞ (direction ±1) of the tail integrands, by Simpson's rule (dk = 0.02)."""
    kk = nu + direction * np.linspace(0.0, 100.0, 5001)  # C ~ k⁻⁴: the rest is < 1e-9
    E = np.exp(1j * np.outer(kk, GX)) * GW  # (n_k, n_x)
    C, S = E @ Qf(GX), E @ Mf(GX)
    Cp, Sp = E @ (1j * GX * Qf(GX)), E @ (1j * GX * Mf(GX))

    wts = np.full(kk.size, 2.0)
    wts[1::2] = 4.0
    wts[0] = wts[-1] = 1.0
    wts *= 0.02 / 3.0

    def trap(y):
        return direction * np.sum(wts * y)

    cs = np.imag(C * np.conj(S))
    nn = np.real(Cp * np.conj(S) - Sp * np.conj(C))
    return {"T": trap(np.abs(C) ** 2), "R": trap(kk * np.abs(C) ** 2), "Th": trap(np.abs(S) ** 2),
            "Rh": trap(kk * np.abs(S) ** 2), "Y0": trap(cs), "Y1": trap(kk * cs), "Y2": trap(kk**2 * cs),
            "dN0": trap(nn), "dN1": trap(kk * nn), "dN2": trap(kk**2 * nn)}


def delta_parts():
    """π∫ p q* dx of each bilinear form: k C ↔ iQ', C' ↔ ixQ, k C' ↔ −(Q + xQ') (integration by parts)."""
    pi = np.pi
    dQ, dM = (lambda x: d(Qf, x)), (lambda x: d(Mf, x))

    def dn(p1, q1, p2, q2):
        return np.real(pi * xint(lambda x: p1(x) * np.conj(q1(x)) - p2(x) * np.conj(q2(x))))

    kxQ = lambda x: -(Qf(x) + x * dQ(x))  # noqa: E731
    kxM = lambda x: -(Mf(x) + x * dM(x))  # noqa: E731
    return {
        "T": pi * xint(lambda x: np.abs(Qf(x)) ** 2),
        "Th": pi * xint(lambda x: np.abs(Mf(x)) ** 2),
        "R": np.real(pi * xint(lambda x: 1j * dQ(x) * np.conj(Qf(x)))),
        "Rh": np.real(pi * xint(lambda x: 1j * dM(x) * np.conj(Mf(x)))),
        "Y0": np.imag(pi * xint(lambda x: Qf(x) * np.conj(Mf(x)))),
        "Y1": np.imag(pi * xint(lambda x: 1j * dQ(x) * np.conj(Mf(x)))),
        "Y2": np.imag(pi * xint(lambda x: dQ(x) * np.conj(dM(x)))),
        "dN0": dn(lambda x: 1j * x * Qf(x), Mf, lambda x: 1j * x * Mf(x), Qf),
        "dN1": dn(kxQ, Mf, kxM, Qf),
        "dN2": dn(kxQ, lambda x: 1j * dM(x), kxM, lambda x: 1j * dQ(x)),
    }


def coefficients(nu, n=160, M=1024):
    xq = np.cos(np.arange(1, M) * np.pi / M)
    return fourier_coefficients(Qf(xq), xq, nu, n), fourier_coefficients(Mf(xq), xq, nu, n)


def test_fourier_coefficients_against_quadrature():
    # (234): c_n = (2/π) ∫₀^π Q(cos θ) e^{iν cos θ} sin nθ dθ  # source: scipy quad
    nu = 5.3
    c, _ = coefficients(nu, n=8)
    for n in (1, 2, 5, 8):
        f = lambda t, part: getattr(Qf(np.cos(t)) * np.exp(1j * nu * np.cos(t)) * np.sin(n * t), part)  # noqa: E731
        ref = 2 / np.pi * (quad(f, 0, np.pi, args=("real",), epsabs=1e-13)[0]
                           + 1j * quad(f, 0, np.pi, args=("imag",), epsabs=1e-13)[0])
        assert abs(c[n - 1] - ref) < 1e-12


@pytest.mark.parametrize("nu,direction", [(3.7, 1.0), (0.4, 1.0), (-6.2, -1.0), (-25.0, -1.0)])
def test_tail_terms_equal_brute_force_integrals(nu, direction):
    # direction +1: ∫_ν^∞ (ranges 4 and 2, ν = k4 or k2); −1: ∫_ν^{−∞} (range 1, ν = k1), where the
    # δ-part enters with the opposite sign
    c, s = coefficients(nu)
    t = tail_sums(c, s, nu)
    b = brute(nu, direction)
    dp = delta_parts()
    for key in b:
        got = t[key] + direction * dp[key]
        scale = max(abs(b[key]), abs(dp[key]), 1e-3)  # the δ-part and the integral nearly cancel far out
        assert abs(got - b[key]) < 2e-5 * scale, (key, got, b[key])


def test_tails_converge_in_fourier_terms():
    # smooth Q, M: the sums are converged to round-off long before 160 terms
    t1 = tail_sums(*coefficients(3.7, n=40), 3.7)
    t2 = tail_sums(*coefficients(3.7, n=160), 3.7)
    for key in t1:
        assert abs(t1[key] - t2[key]) < 1e-10 * max(1.0, abs(t2[key]))
