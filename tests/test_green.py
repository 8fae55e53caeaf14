"""The free-surface Green-function kernel e^u E1(u) (engine/bem2d/green.py), seed 001 (38)-(40).

Reference values: tests/reference/green_reference.csv (mpmath, source line in the file; regenerate
with tests/reference/make_green_reference.py), live mpmath evaluations, and quadrature of the
principal-value wave integral of THEORY.md trap 5.
"""

from __future__ import annotations

import math
import threading
from pathlib import Path

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import integrate

import seasheet.engine.bem2d.green as green
from seasheet.engine import InputError
from seasheet.engine.bem2d.green import exp_e1

REF = Path(__file__).parent / "reference" / "green_reference.csv"
RTOL = 1e-10  # the accuracy target (relative to mpmath)


def mp_f(u, dps=30):
    """e^u E1(u) by mpmath; on the cut the mean of just above and below."""
    with mpmath.workdps(dps):
        if u.imag == 0 and u.real < 0:
            return complex(-mpmath.exp(u.real) * mpmath.ei(-u.real), 0.0)  # mean, THEORY.md trap 5
        z = mpmath.mpc(u.real, u.imag)
        return complex(mpmath.exp(z) * mpmath.e1(z))


def rel_err(v, ref):
    return np.abs(v - ref) / np.abs(ref)


@pytest.fixture(scope="module")
def table():
    lines = REF.read_text().splitlines()
    assert lines[0].startswith("# source: mpmath") and "dps=30" in lines[0]
    rows = [ln.split(",") for ln in lines if not ln.startswith("#")]
    kinds = np.array([r[0] for r in rows])
    num = np.array([[float(x) for x in r[1:]] for r in rows])
    return kinds, num[:, 0] + 1j * num[:, 1], num[:, 2] + 1j * num[:, 3]


def test_reference_file_matches_kernel_layout():
    # the generator places its 'switch' and 'cell' points at the kernel's switches
    src = (REF.parent / "make_green_reference.py").read_text()
    assert f"LMIN, LMAX, Q = {green._LMIN}, {green._LMAX}, {green._Q}" in src, "regenerate the reference"
    assert green._M_SMALL == 2.0**green._LMIN and green._M_ASYM == 2.0 ** (green._LMAX + 1)


def test_against_stored_mpmath_points(table):
    kinds, u, ref = table
    assert u.size > 2000
    v = exp_e1(u)
    err = rel_err(v, ref)
    zero = kinds == "cutzero"
    worst = {k: float(err[kinds == k].max()) for k in np.unique(kinds[~zero])}
    assert np.all(err[~zero] < RTOL), worst
    # near the zero of the mean value on the cut (Ei(x) = 0 at x = 0.3725) a relative error is
    # meaningless; the absolute error is held to ~150 eps of the terms that cancel there
    # (e^{-x}|γ + log x| = 0.28 each)
    assert np.all(np.abs(v[zero] - ref[zero]) < 1e-14)
    # every category is populated, so none of the claims above is vacuous
    for k in ("quad", "lograd", "nearcut", "cut", "negim", "fsurf", "switch", "cell", "large", "small", "plane"):
        assert np.sum(kinds == k) >= 50, k


@settings(max_examples=150, deadline=None, derandomize=True)
@given(
    r=st.floats(min_value=1e-6, max_value=700.0),
    th=st.floats(min_value=-math.pi, max_value=-math.pi / 2),
)
def test_third_quadrant_against_live_mpmath(r, th):
    u = complex(r * math.cos(th), r * math.sin(th))
    ref = mp_f(u)  # source: mpmath dps=30
    assert abs(exp_e1(u) - ref) <= RTOL * abs(ref)


def test_both_sides_of_every_cell_edge_are_continuous():
    """Every switch between cells and bands: the two sides agree (f is analytic off the cut)."""
    pts = []
    rng = np.random.default_rng(7)
    for L in range(green._LMIN, green._LMAX + 2):  # bands plus the asymptotic switch at 2^(LMAX+1)
        S = 2.0**L
        d = S / green._Q
        for k in range(0, 4 * green._Q + 1):
            e = -2.0 * S + k * d  # vertical cell edges Re u = e
            for y in -rng.uniform(0, 2.0 * S, 3):
                pts.append((complex(e, y), complex(np.nextafter(e, -np.inf), y), complex(np.nextafter(e, np.inf), y)))
        for k in range(0, 2 * green._Q + 1):
            e = -2.0 * S + k * d  # horizontal cell edges Im u = e
            if e >= 0:
                continue
            for x in rng.uniform(-2.0 * S, 2.0 * S, 3):
                pts.append((complex(x, e), complex(x, np.nextafter(e, -np.inf)), complex(x, np.nextafter(e, np.inf))))
    pts = np.array(pts)  # (n, 3): on the edge, just left/below, just right/above
    v = exp_e1(pts)
    # neighbouring doubles differ by ~1e-16 relative, f' = f - 1/u is bounded by ~|f|/|u| off 0
    spread = np.max(np.abs(v - v[:, :1]), axis=1) / np.abs(v[:, 0])
    assert pts.shape[0] > 1400 and np.all(np.isfinite(v))
    assert spread.max() < 2e-11, pts[np.argmax(spread)]


def test_cut_value_is_the_mean_and_the_jump_is_2_pi_i_exp_u():
    x = np.concatenate([np.geomspace(1e-6, 700.0, 60), [0.125, 0.25, 1.0, 2.0, 32.0, 64.0]])
    on = exp_e1(-x)  # real input: on the cut
    assert np.all(on.imag == 0.0)
    np.testing.assert_array_equal(on, exp_e1(-x + 0j))
    np.testing.assert_array_equal(on, exp_e1(np.array([complex(-a, -0.0) for a in x])))
    tiny = 1e-300  # just off the axis: f is continuous from each side up to O(tiny)
    below = exp_e1(-x - 1j * tiny)
    above = exp_e1(-x + 1j * tiny)
    scale = np.abs(on) + np.exp(-x)
    # source: principal branch, E1(-x -/+ i0) = -Ei(x) +/- i pi (DLMF 6.2.4-6.2.5 with 6.4)
    # atol: each side carries the kernel's own error (a few 1e-12 of |f|, see the stored-points test)
    np.testing.assert_allclose((below - above) / scale, 2j * np.pi * np.exp(-x) / scale, atol=1e-11)
    np.testing.assert_allclose(0.5 * (below + above).real / scale, on.real / scale, atol=1e-11)
    for a in (1e-5, 0.3, 1.7, 5.0, 30.0, 100.0):
        ref = mp_f(complex(-a, 0.0))  # source: mpmath dps=30, -e^{-x} Ei(x)
        assert abs(exp_e1(-a) - ref) <= RTOL * abs(ref)


def test_negative_imaginary_axis_both_zero_signs():
    b = np.geomspace(1e-6, 1e3, 80)
    v = exp_e1(-1j * b)
    np.testing.assert_array_equal(v, exp_e1(np.array([complex(0.0, -t) for t in b])))
    np.testing.assert_array_equal(v, exp_e1(np.array([complex(-0.0, -t) for t in b])))
    for t in (1e-6, 0.01, 0.2, 1.0, 7.5, 40.0, 500.0):
        ref = mp_f(complex(0.0, -t))  # source: mpmath dps=30
        assert abs(exp_e1(complex(0.0, -t)) - ref) <= RTOL * abs(ref)


def test_free_surface_limit_is_continuous():
    """z + ζ -> 0 (both points at the free surface): u = -eps - ib tends to f(-ib) linearly."""
    b = np.array([1e-5, 0.05, 0.3, 1.1, 3.9, 20.0, 63.9, 64.1, 300.0])
    f0 = exp_e1(-1j * b)
    for eps_rel in (1e-1, 1e-4, 1e-8, 1e-12, 1e-15):
        u = -eps_rel * b - 1j * b
        v = exp_e1(u)
        ref = np.array([mp_f(complex(w)) for w in u])  # source: mpmath dps=30
        assert np.all(rel_err(v, ref) < RTOL)
        # |f'| = |f - 1/u| <= |f| + 1/|u|, so the step from the axis is at most (|f| + 1/b) eps b,
        # plus the kernel's own error at either point (below 1e-11 |f|)
        assert np.all(np.abs(v - f0) <= 1.01 * (np.abs(f0) + 1.0 / b) * eps_rel * b + 1e-11 * np.abs(f0))


def test_large_argument_asymptotics():
    r = np.array([64.0, 700.0, 1e4, 1e6, 1e12, 1e100, 1e300])
    for th in np.linspace(-np.pi, -np.pi / 2, 7):
        u = r * np.exp(1j * th)
        if th == -np.pi:
            u = -r + 0j
        v = exp_e1(u)
        # source: DLMF 6.12.1, e^u E1(u) = 1/u - 1/u^2 + 2/u^3 - ...; the rest is -6/u^4 (1 + 4/u + ...),
        # below 6/|u|^3 (1 + 8/|u|) relative to 1/u for |u| >= 64 (sharp on the cut)
        w = 1 / u
        series = w - w**2 + 2 * w**3
        aw = np.abs(w)
        assert np.all(rel_err(v, series) < 6 * aw**3 * (1 + 8 * aw) + 1e-15)
    for u in (-700.0 - 1e-3j, -1e4 + 0j, -30.0 - 1e4j, 1e3 * np.exp(-2.5j)):
        ref = mp_f(complex(u))  # source: mpmath dps=30
        assert abs(exp_e1(u) - ref) <= RTOL * abs(ref)


def test_small_argument_log_singularity():
    u = np.array([1e-300, 1e-100, 1e-20, 1e-9]) * np.exp(-2.2j)
    v = exp_e1(u)
    # source: DLMF 6.6.2, E1(u) = -γ - log u + O(u), and e^u = 1 + O(u)
    lead = -np.euler_gamma - np.log(u)
    assert np.all(rel_err(v, lead) < 1e-8)
    tiny = exp_e1(np.array([5e-324 + 0j, -5e-324 + 0j]))  # subnormal: -γ - log(5e-324) = 743.7
    np.testing.assert_allclose(tiny.real, -np.euler_gamma + 744.4400719213812, rtol=1e-12)
    for w in (1e-6 - 1e-6j, -3e-4 - 1e-9j, -0.1249 - 0.0001j, -0.1251 - 0.0001j):
        ref = mp_f(complex(w))  # source: mpmath dps=30
        assert abs(exp_e1(w) - ref) <= RTOL * abs(ref)


def test_special_values():
    assert exp_e1(0.0) == complex(math.inf, 0.0)
    assert exp_e1(complex(-0.0, -0.0)) == complex(math.inf, 0.0)
    assert np.isnan(exp_e1(complex(math.nan, -1.0)).real) and np.isnan(exp_e1(math.nan).imag)
    assert exp_e1(complex(-math.inf, 0.0)) == 0 and exp_e1(complex(3.0, -math.inf)) == 0


def test_conjugate_symmetry_and_quadrants():
    rng = np.random.default_rng(11)
    u = 10 ** rng.uniform(-5, 3, 5000) * np.exp(1j * rng.uniform(-np.pi, 0, 5000))
    u = u[u.imag != 0]
    np.testing.assert_array_equal(exp_e1(np.conj(u)), np.conj(exp_e1(u)))  # exact by construction
    for w in (2.0 + 3.0j, -2.0 + 3.0j, -5.0 + 1e-7j, 50.0 - 0.5j, 0.3 + 0.0j, 90.0 + 0j):
        ref = mp_f(complex(w))  # source: mpmath dps=30
        assert abs(exp_e1(w) - ref) <= RTOL * abs(ref)


def test_trap5_principal_value_wave_integral_by_quadrature():
    """THEORY.md trap 5: PV ∫ e^{-kZ}/(k - K) dk = e^{-KZ}[E1(-KZ) - iπ] for Im Z > 0, and its real
    part is the (38) cos-integral also on the axis y = η (Im Z = 0), where the kernel gives the mean."""
    K = 1.0
    for a in (0.05, 0.4, 2.0):  # z + ζ
        for b in (0.0, 1e-7, 0.3, 2.5):  # |y - η|
            Z = complex(a, b)
            kmax = K + 60.0 / a  # e^{-60} tail

            def pv(part):
                g = lambda k: part(np.exp(-k * Z))  # noqa: E731
                return integrate.quad(g, 0.0, kmax, weight="cauchy", wvar=K, limit=400, epsabs=1e-13, epsrel=1e-12)[0]

            integral = complex(pv(np.real), pv(np.imag))
            f = exp_e1(-K * Z)
            expect = f - 1j * np.pi * np.exp(-K * Z) if b > 0 else f  # on the axis: real PV = Re(mean)
            assert abs(integral.real - expect.real) < 1e-9 * abs(expect), (Z, integral, expect)
            if b > 0:
                assert abs(integral.imag - expect.imag) < 1e-9 * abs(expect), (Z, integral, expect)


def test_shapes_and_scalars():
    s = exp_e1(-1.0 - 1.0j)
    assert isinstance(s, np.complexfloating) and np.ndim(s) == 0
    assert np.ndim(exp_e1(np.array(-1.0 - 1.0j))) == 0
    base = -np.geomspace(1e-3, 100, 24) * np.exp(0.3j)
    want = exp_e1(base)
    for shaped in (base.reshape(2, 3, 4), base.reshape(4, 6).T, np.asfortranarray(base.reshape(6, 4))):
        got = exp_e1(shaped)
        assert got.shape == shaped.shape
        np.testing.assert_array_equal(got, np.vectorize(lambda w: exp_e1(complex(w)))(shaped))
    np.testing.assert_array_equal(exp_e1(base[::3]), want[::3])  # non-contiguous view
    np.testing.assert_array_equal(exp_e1(list(base)), want)
    assert exp_e1(np.zeros((0, 3), complex)).shape == (0, 3)


def test_dtypes():
    x = np.array([-3, -1, 1, 2])
    ref = exp_e1(x.astype(np.complex128))
    for dt in (np.int32, np.int64, np.float32, np.float64, np.complex64, np.complex128, np.longdouble):
        got = exp_e1(x.astype(dt))
        assert got.dtype == np.complex128
        np.testing.assert_array_equal(got, ref)
    c64 = (np.array([-0.5 - 2j, -40 - 1j])).astype(np.complex64)
    np.testing.assert_array_equal(exp_e1(c64), exp_e1(c64.astype(np.complex128)))
    assert exp_e1(True) == exp_e1(1.0)
    with pytest.raises(InputError) as exc:
        exp_e1(np.array(["a"]))
    assert exc.value.problems[0].field == "u"
    with pytest.raises(InputError):
        exp_e1(None)


def test_parallel_and_serial_agree_and_threads_are_safe():
    rng = np.random.default_rng(5)
    u = -60 * rng.uniform(0, 1, 120_000) - 60j * rng.uniform(0, 1, 120_000)
    ser = exp_e1(u, parallel=False)
    np.testing.assert_array_equal(exp_e1(u, parallel=True), ser)
    np.testing.assert_array_equal(exp_e1(u), ser)
    results = [None] * 3

    def work(i):
        results[i] = exp_e1(u)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, ser)


def test_scalar_routine_for_compiled_callers_matches():
    """The numba fused assembly calls green_numba._point inside its own numba code: same values."""
    import numba

    from seasheet.engine.bem2d import green_numba

    @numba.njit
    def loop(u, out, taylor, small, asym):
        for i in range(u.size):
            out[i] = green_numba._point(u[i].real, u[i].imag, taylor, small, asym)

    rng = np.random.default_rng(3)
    u = 10 ** rng.uniform(-7, 3, 4000) * np.exp(1j * rng.uniform(-np.pi, np.pi, 4000))
    u = np.concatenate([u, [-2.0 + 0j, -0.01 + 0j, -100.0 + 0j, 0j, complex(np.nan, 1.0), 3.0 - 0.0j]])
    out = np.empty_like(u)
    loop(u, out, green._TAYLOR, green._SMALL, green._ASYM)
    want = exp_e1(u)
    # the caller's code is compiled without FMA contraction: equal up to rounding
    np.testing.assert_allclose(out, want, rtol=1e-14, atol=0)
    assert np.isnan(out[-2]) and out[-3] == complex(math.inf, 0.0)


def test_table_is_the_band_by_band_table():
    # issue 14: the Taylor table is built for every band's centres at once; each band alone gives the same
    # bits (the reference values and the recurrence are elementwise), so a kernel value does not depend on it
    from seasheet.engine.bem2d import green as gm

    table = gm._TAYLOR.reshape(gm._NLEV, 2 * gm._Q, 4 * gm._Q, gm._DEG + 1)
    for li, L in enumerate(range(gm._LMIN, gm._LMAX + 1)):
        S = 2.0**L
        d = S / gm._Q
        u0 = (-2.0 * S + (np.arange(4 * gm._Q) + 0.5) * d)[None, :] + 1j * (-2.0 * S + (np.arange(2 * gm._Q) + 0.5) * d)[:, None]
        used = np.maximum(np.abs(u0.real), np.abs(u0.imag)) > S
        uu = u0[used]
        e = gm._reference_values(uu)
        assert np.array_equal(table[li][used][:, 0], e), L
        wn = np.ones_like(uu)
        for n in range(1, gm._DEG + 1):
            e = (1.0 - uu * e) / n
            wn = wn * (-1.0 / uu)
            assert np.array_equal(table[li][used][:, n], e * wn), (L, n)
        assert np.all(np.isnan(table[li][~used]))


def test_the_cached_table_is_the_built_table(tmp_path, monkeypatch):
    # issue 14: the Taylor table is kept in the package's __pycache__ between processes; what is loaded is the
    # table built here, bit for bit, and a corrupt file is built anew (and replaced)
    from seasheet.engine.bem2d import green as gm

    built = gm._build_taylor_table()
    assert np.array_equal(gm._TAYLOR, built.reshape(-1, gm._DEG + 1), equal_nan=True)
    assert np.array_equal(gm._cached_taylor_table(), built, equal_nan=True)  # from the file now
    files = list((Path(gm.__file__).parent / "__pycache__").glob("green-taylor-*.npy"))
    assert files
    monkeypatch.setattr(np, "load", lambda *a, **k: np.zeros(3))  # a file of the wrong shape
    assert np.array_equal(gm._cached_taylor_table(), built, equal_nan=True)
