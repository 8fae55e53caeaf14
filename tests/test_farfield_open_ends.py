"""Open ends (transom, cut bulb, end walls): the default end treatment "auto" (docs/farfield.md, open ends).

Seed 001's tails (162)-(178) assume Q(±1) = M(±1) = 0; with an open end their sum grows with the number of
Fourier terms without converging, so "auto" computes such conditions with the cut-off treatment and keeps
seed 001's method for closed ends. Exact identities unless a comment says otherwise.
"""

from __future__ import annotations

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.farfield import FarFieldOptions, steady_forces_all

OPTS = engine.StripOptions(n_panels=10)
COND = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 110.0], wavelength_ratios=[0.4, 1.0])


@pytest.fixture(scope="module")
def runs():
    return {name: engine.solve_strip(engine.example_hull(name).with_sections(12), COND, OPTS)
            for name in ("s175", "box", "modified-wigley")}


def _all(r, **kw):
    out = steady_forces_all(r.kochin_inputs, r.rho, FarFieldOptions(**kw))
    return np.stack([np.stack([sf.added_resistance, sf.sway_force, sf.yaw_moment]) for sf in out.values()])


def test_default_is_auto():
    assert FarFieldOptions().end_treatment == "auto"


def test_closed_ends_keep_seed_001_method(runs):
    # issue 5: the modified Wigley (closed ends, Q = M = 0 at the end stations) keeps seed 001's tails
    r = runs["modified-wigley"]
    np.testing.assert_array_equal(_all(r), _all(r, end_treatment="none"))
    assert not any("end" in n and "treatment" in n for n in steady_forces_all(r.kochin_inputs, r.rho)[
        ("exact", "free")].notes)


@pytest.mark.parametrize("name", ["s175", "box"])
def test_open_ends_default_is_the_cutoff_and_does_not_depend_on_n_fourier(runs, name):
    r = runs[name]
    auto = _all(r)
    np.testing.assert_array_equal(auto, _all(r, end_treatment="cutoff"))
    np.testing.assert_array_equal(auto, _all(r, n_fourier=1024))  # no tails are used at all
    none64, none1024 = _all(r, end_treatment="none", n_fourier=64), _all(r, end_treatment="none", n_fourier=1024)
    moving = np.abs(none1024 - none64)[..., 1::2] / np.abs(none64[..., 1::2]).max()  # U > 0 conditions
    assert np.nanmax(moving) > 0.03  # what "auto" avoids: seed 001's tails move by > 3 % of the peak here


@pytest.mark.parametrize("name", ["s175", "box"])
def test_open_ends_at_zero_speed_are_seed_001(runs, name):
    # at U = 0 only −K < k < K contributes (no semi-infinite ranges), so every treatment but the taper agrees
    r = runs[name]
    zero = np.asarray(r.kochin_inputs.U) == 0.0
    np.testing.assert_array_equal(_all(r)[..., zero], _all(r, end_treatment="none")[..., zero])


def test_notes_say_which_treatment_and_why(runs):
    r = runs["s175"]
    sf = steady_forces_all(r.kochin_inputs, r.rho)[("exact", "free")]
    (line,) = [n for n in sf.notes if "end station" in n]
    assert "conditions [4, 5, 6, 7] at U > 0" in line and "'cutoff'" in line and "n_fourier" in line
    none = steady_forces_all(r.kochin_inputs, r.rho, FarFieldOptions(end_treatment="none"))[("exact", "free")]
    (line,) = [n for n in none.notes if "end station" in n]
    assert "depend on n_fourier" in line and "'auto'" in line
    # and through the public API: StripResult.steady returns the far field's notes beside the values
    assert any("'cutoff'" in n and "end station" in n for n in r.steady().notes)


def test_open_end_is_a_per_condition_decision(runs):
    # the box's inputs with the end stations' strengths set to zero for conditions 4, 5 (U > 0) only: those
    # two are closed-ended and keep seed 001's method, 6, 7 stay open and get the cut-off, in the same run
    import dataclasses

    r = runs["box"]
    ki = r.kochin_inputs
    arrays = {n: np.array(getattr(ki, n)) for n in ("kochin_rad", "kochin_dif_exact", "kochin_dif_nsm")}
    for v in arrays.values():
        v[4:6, [0, -1]] = 0.0
    mixed = dataclasses.replace(ki, **arrays)
    a = steady_forces_all(mixed, r.rho)
    none = steady_forces_all(mixed, r.rho, FarFieldOptions(end_treatment="none"))
    cut = steady_forces_all(mixed, r.rho, FarFieldOptions(end_treatment="cutoff"))
    for key in a:
        for f in ("added_resistance", "sway_force", "yaw_moment"):
            v, vn, vc = (getattr(x[key], f) for x in (a, none, cut))
            np.testing.assert_allclose(v[4:6], vn[4:6], rtol=1e-12, atol=1e-12 * np.abs(vn).max())
            np.testing.assert_allclose(v[6:], vc[6:], rtol=1e-12, atol=1e-12 * np.abs(vc).max())
        rn, rc = none[key].added_resistance[4:6], cut[key].added_resistance[4:6]  # (Ȳ, N̄ vanish: head seas)
        assert np.all(np.abs(rn - rc) > 1e-3 * np.abs(rn))  # the two treatments differ there (measured ≥ 2.7e-3)
    (line,) = [n for n in a[("exact", "free")].notes if "end station" in n]
    assert "conditions [6, 7]" in line


def test_long_condition_lists_in_notes_are_runs():
    from seasheet.engine.farfield.steady import _which

    ok = np.ones(40, bool)
    m = ok.copy()
    m[:8] = False
    assert _which(ok, ok) == "all 40 conditions"
    assert _which(m, ok) == "32 conditions (indices 8-39)"
    assert _which(np.isin(np.arange(40), [1, 2, 3]), ok) == "conditions [1, 2, 3]"
