"""Simpson's rule extended to e^{ikx}: seed 001 (141)-(145), Appendix A (A.1)-(A.16)."""

import mpmath as mp
import numpy as np
import pytest

from seasheet.engine import InputError
from seasheet.engine.farfield.simpson import SMALL_KH, Panels, simpson_exp, simpson_exp_weights

mp.mp.dps = 30


def exact(poly, k, lo=-1.0, hi=1.0):
    """∫ poly(x) e^{ikx} dx on [lo, hi]  # source: mpmath quad, dps=30"""
    f = lambda t: sum(c * t**j for j, c in enumerate(poly)) * mp.exp(1j * k * t)  # noqa: E731
    return complex(mp.quad(f, [lo, 0.5 * (lo + hi), hi]))


def uneven(n, seed=3):
    rng = np.random.default_rng(seed)
    x = np.sort(np.concatenate([[-1.0, 1.0], rng.uniform(-0.98, 0.98, n - 1)]))
    return x


QUAD = (0.7, -1.3, 2.1)  # y = 0.7 − 1.3 x + 2.1 x²


@pytest.mark.parametrize("spacing", ["equal", "unequal"])
@pytest.mark.parametrize("n", [2, 3, 20, 21])
@pytest.mark.parametrize("k", [0.0, 1e-7, 0.2, 7.0, 45.0, -12.5])
def test_quadratic_times_exponential_is_exact(spacing, n, k):
    # the rule interpolates y by quadratics, so a quadratic y is integrated exactly at every k
    x = np.linspace(-1, 1, n + 1) if spacing == "equal" else uneven(n)
    y = np.polyval(QUAD[::-1], x)
    got = simpson_exp(x, y, [k])[0]
    w = simpson_exp_weights(x, np.array(k)) @ y
    ref = exact(QUAD, k)
    assert abs(got - ref) < 1e-13 * max(1.0, abs(ref))
    assert abs(w - ref) < 1e-13 * max(1.0, abs(ref))


def test_small_k_branch_agrees_with_closed_form_on_both_sides():
    # (A.12)-(A.16) series below |kH| = SMALL_KH, closed form (A.11) above: both must match mpmath
    x = np.linspace(-1, 1, 11)
    H = x[2] - x[0]
    for kh in (SMALL_KH * (1 - 1e-9), SMALL_KH * (1 + 1e-9), 1e-4, 1e-12):
        k = kh / H
        got = simpson_exp(x, np.polyval(QUAD[::-1], x), [k])[0]
        assert abs(got - exact(QUAD, k)) < 2e-15 * 10


def test_zero_k_is_simpsons_rule():
    # seed 001 (145): h/3 (1, 4, 2, 4, …, 4, 1); (A.5) for unequal spacing
    x = np.linspace(-1, 1, 9)
    h = x[1] - x[0]
    ref = h / 3 * np.array([1, 4, 2, 4, 2, 4, 2, 4, 1])
    assert np.allclose(simpson_exp_weights(x, np.array(0.0)).real, ref, rtol=0, atol=1e-15)
    xu = np.array([-1.0, -0.2, 0.1, 0.7, 1.0])
    w = simpson_exp_weights(xu, np.array(0.0)).real
    ref_u = np.zeros(5)
    for j in (0, 2):  # (A.5) per pair
        h1, h2 = xu[j + 1] - xu[j], xu[j + 2] - xu[j + 1]
        c = (h1 + h2) / (6 * h1 * h2)
        ref_u[j:j + 3] += c * np.array([h2 * (2 * h1 - h2), (h1 + h2) ** 2, h1 * (2 * h2 - h1)])
    assert np.allclose(w, ref_u, rtol=0, atol=1e-15)


def seed_144(x, k):
    """The weights of seed 001 (144) written out literally (equal spacing)."""
    h = x[1] - x[0]
    w = np.zeros(x.size, complex)
    q = 1.0 / (1j * k * h)
    for j in range(0, x.size - 2, 2):
        e0, e2 = np.exp(1j * k * x[j]), np.exp(1j * k * x[j + 2])
        w[j] += (-q * (0.5 - q) * e2 - (1 + q * (1.5 + q)) * e0) / (1j * k)
        w[j + 1] += 2 * (q * (1 - q) * e2 + q * (1 + q) * e0) / (1j * k)
        w[j + 2] += ((1 - q * (1.5 - q)) * e2 - q * (0.5 + q) * e0) / (1j * k)
    return w


def seed_a11(x, k):
    """The weights of seed 001 (A.11) written out literally (unequal spacing)."""
    w = np.zeros(x.size, complex)
    ik = 1j * k
    for j in range(0, x.size - 2, 2):
        h1, h2 = x[j + 1] - x[j], x[j + 2] - x[j + 1]
        H = h1 + h2
        e0, e2 = np.exp(ik * x[j]), np.exp(ik * x[j + 2])
        r = 2.0 / (ik * H)
        w[j] += (-(1 / (ik * h1)) * (h2 / H - r) * e2 - (1 + (1 / (ik * h1)) * ((2 * h1 + h2) / H + r)) * e0) / ik
        w[j + 1] += (H / h2) * (1 / (ik * h1)) * ((1 - r) * e2 + (1 + r) * e0) / ik
        w[j + 2] += ((1 - (1 / (ik * h2)) * ((2 * h2 + h1) / H - r)) * e2 - (1 / (ik * h2)) * (h1 / H + r) * e0) / ik
    return w


@pytest.mark.parametrize("k", [3.0, 17.0, -40.0])
def test_weights_equal_the_seed_formulas(k):
    x = np.linspace(-1, 1, 13)
    assert np.allclose(simpson_exp_weights(x, np.array(k)), seed_144(x, k), rtol=0, atol=1e-13)
    xu = uneven(12)
    assert np.allclose(simpson_exp_weights(xu, np.array(k)), seed_a11(xu, k), rtol=0, atol=1e-12)


def test_smooth_function_converges_at_fourth_order_even_for_large_k():
    # e^{ikx} is exact, so the error is that of interpolating y = cos(2x): O(h^4) once kh is moderate,
    # and at k = 60 already accurate to 1e-8 with 160 intervals (kh = 0.75), where plain Simpson on
    # cos(2x)e^{ikx} would need many more points
    for k, ns in ((8.0, (40, 80, 160)), (60.0, (80, 160, 320))):
        ref = complex(mp.quad(lambda t: mp.cos(2 * t) * mp.exp(1j * k * t), [-1, 1]))  # source: mpmath dps=30
        errs = []
        for n in ns:
            x = np.linspace(-1, 1, n + 1)
            errs.append(abs(simpson_exp(x, np.cos(2 * x), [k])[0] - ref))
        assert errs[0] / errs[1] > 14 and errs[1] / errs[2] > 14  # ≈ 16 for fourth order
    assert errs[1] < 1e-8


def test_vectorised_shapes():
    x = np.linspace(-1, 1, 7)
    k = np.linspace(0, 5, 11)
    y = np.random.default_rng(0).normal(size=(3, 4, 7))
    out = simpson_exp(x, y, k)
    assert out.shape == (3, 4, 11)
    W = simpson_exp_weights(x, k)
    assert W.shape == (11, 7)
    assert np.allclose(out, y @ W.T, atol=1e-14)


def test_bad_stations_raise_input_error():
    with pytest.raises(InputError) as e:
        Panels([0.0, 1.0])
    assert e.value.problems[0].field == "x"
    with pytest.raises(InputError):
        Panels([0.0, 0.5, 0.4, 1.0])
