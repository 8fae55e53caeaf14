"""StripOptions(frequency_grid=N): its validation, its interpolation, and its error against the direct solution.

The error bound checked here is the one documented in docs/strip.md ("Frequency grid"), measured by
benchmarks/grid_error.py on the full modified-Wigley and S-175 sweeps; this test runs a coarse version of
the modified-Wigley sweep (20 sections × 12 panels) so that it stays fast.
"""

from __future__ import annotations

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.bem2d import grid


@pytest.mark.parametrize("bad", [-1, 1, 7, 2001, 2.5, True, "40", None])
def test_frequency_grid_rejects_what_is_not_0_or_8_to_2000(bad):
    with pytest.raises(engine.InputError) as exc:
        engine.StripOptions(frequency_grid=bad)
    assert "frequency_grid" in str(exc.value)


@pytest.mark.parametrize("good", [0, 8, 40, 2000, np.int64(48)])
def test_frequency_grid_accepts_0_and_8_to_2000(good):
    assert engine.StripOptions(frequency_grid=good).frequency_grid == good


def test_default_is_direct():
    # source: issue 14 "the default stays the direct solution at every frequency"
    assert engine.StripOptions().frequency_grid == 0


def test_lagrange_weights_reproduce_a_cubic_in_log_k_and_the_grid_values():
    g = np.geomspace(0.01, 5.0, 17)
    K = np.concatenate([g, np.geomspace(0.01, 5.0, 101)])
    idx, w = grid.lagrange_weights(g, K)
    np.testing.assert_allclose(w.sum(axis=1), 1.0, rtol=0, atol=1e-13)
    x = np.log(g)
    f = 0.3 - 1.2 * x + 0.7 * x**2 - 0.05 * x**3  # any cubic in log K is interpolated exactly
    got = np.sum(w * f[idx], axis=1)
    xk = np.log(K)
    np.testing.assert_allclose(got, 0.3 - 1.2 * xk + 0.7 * xk**2 - 0.05 * xk**3, rtol=0, atol=1e-11)
    np.testing.assert_array_equal(np.sum(w[:17] * f[idx[:17]], axis=1) == f, True)  # at the grid points


def test_wavenumber_grid_is_none_when_the_run_has_few_distinct_k():
    assert grid.wavenumber_grid([0.1, 0.2, 0.2, 0.3], 8) is None
    g = grid.wavenumber_grid(np.linspace(0.1, 2.0, 50), 8)
    assert g.size == 8 and g[0] == 0.1 and g[-1] == pytest.approx(2.0, rel=1e-15)
    np.testing.assert_allclose(np.diff(np.log(g)), np.log(20.0) / 7, rtol=1e-12)


@pytest.fixture(scope="module")
def runs():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0, 60.0, 0.0],
                             wavelength_ratios=np.geomspace(0.3, 3.0, 30))
    direct = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12))
    gridded = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=12, frequency_grid=48))
    return direct, gridded


def _peak_error(a, b):
    a, b = np.asarray(a), np.asarray(b)
    lead = tuple(range(a.ndim - 1))
    den = np.max(np.abs(a), axis=lead)
    ok = den > 1e-9 * den.max()
    return float(np.max(np.max(np.abs(b - a), axis=lead)[ok] / den[ok]))


def test_grid_mode_is_within_its_documented_error_of_direct(runs):
    # source: docs/strip.md "Frequency grid": N = 48 stays below 1e-3 of each quantity's peak (RAOs,
    # exciting forces, added mass and damping, added resistance) on the modified Wigley and the S-175
    direct, gridded = runs
    diag = lambda m: np.diagonal(m, axis1=-2, axis2=-1)  # noqa: E731
    errors = {
        "rao": _peak_error(direct.rao(), gridded.rao()),
        "exciting": _peak_error(direct.exciting(), gridded.exciting()),
        "added_mass": _peak_error(diag(direct.added_mass), diag(gridded.added_mass)),
        "damping": _peak_error(diag(direct.damping), diag(gridded.damping)),
        "added_resistance": _peak_error(direct.added_resistance()[..., None], gridded.added_resistance()[..., None]),
    }
    assert all(e < 1e-3 for e in errors.values()), errors
    # the grid was used (not silently the direct solution): the results differ and the run says so
    assert errors["rao"] > 0 and errors["added_mass"] > 0
    assert any("frequency_grid=48" in n for n in gridded.notes)
    assert not any("frequency_grid" in n for n in direct.notes)


def test_a_run_with_no_more_distinct_frequencies_than_the_grid_is_solved_directly():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=0.1, headings_deg=[180.0, 90.0], wavelength_ratios=[0.8, 1.0, 1.4])
    a = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))
    b = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10, frequency_grid=8))
    np.testing.assert_array_equal(a.rao(), b.rao())
    np.testing.assert_array_equal(a.added_mass, b.added_mass)
