"""A condition's steady forces do not depend on the other conditions of the run (docs/farfield.md, "Batch independence").

On open-ended hulls (S-175 transom and cut bulb, the box's end walls) the Fourier tails (234)-(242) do not
converge in the number of terms, so any batch-wide setting (terms, θ grid, panel count) shows up in the
values; each condition must get its own numerical treatment. Tolerances are round-off: the batch only
changes summation order (measured ≤ 3e-13 relative).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.farfield import FarFieldOptions, KochinInputs, steady_forces_all
from seasheet.engine.farfield.steady import tail_grid, tail_terms

OPTS = engine.StripOptions(n_panels=10)
SWEEP = engine.Conditions(froude=[0.0, 0.15, 0.3], headings_deg=[180.0, 110.0, 30.0],
                          wavelength_ratios=[0.4, 0.9, 1.7, 3.0])
TREATMENTS = {"default": FarFieldOptions(), "none": FarFieldOptions(end_treatment="none"),
              "cutoff": FarFieldOptions(end_treatment="cutoff"), "taper": FarFieldOptions(end_treatment="taper")}


@pytest.fixture(scope="module", params=["s175", "box", "modified-wigley"])
def sweep(request):
    hull = engine.example_hull(request.param).with_sections(12)
    r = engine.solve_strip(hull, SWEEP, OPTS)
    return request.param, r


def _subset(ki: KochinInputs, rows) -> KochinInputs:
    """The same conditions as ``ki`` restricted to ``rows`` (what a run of only those conditions hands over)."""
    per = {f.name for f in dataclasses.fields(KochinInputs)} - {"x", "L", "B", "g"}
    return dataclasses.replace(ki, **{n: np.asarray(getattr(ki, n))[rows] for n in per})


def _values(ki, rho, opts):
    out = steady_forces_all(ki, rho, opts)
    return np.stack([np.stack([sf.added_resistance, sf.sway_force, sf.yaw_moment]) for sf in out.values()])


@pytest.mark.parametrize("treatment", list(TREATMENTS))
def test_every_condition_alone_equals_its_value_in_the_sweep(sweep, treatment):
    name, r = sweep
    ki, opts = r.kochin_inputs, TREATMENTS[treatment]
    full = _values(ki, r.rho, opts)  # (4 combos, 3 forces, 36)
    n = full.shape[-1]
    rng = np.random.default_rng(5)
    picks = [[i] for i in range(0, n, 5)] + [sorted(rng.choice(n, 7, replace=False).tolist())]
    for rows in picks:
        part = _values(_subset(ki, rows), r.rho, opts)
        ref = full[..., rows]
        scale = np.nanmax(np.abs(full), axis=-1, keepdims=True)  # N′ passes through zero: scale by the curve
        np.testing.assert_allclose(part, ref, rtol=1e-10, atol=1e-10 * scale.max(), equal_nan=True,
                                   err_msg=f"{name} {treatment} rows {rows}")


def test_open_end_tails_do_depend_on_the_number_of_terms():
    # the power of the check above: with seed 001's tails on the S-175 (open ends), a change of n_fourier by
    # 20 % moves the values by far more than round-off, so a batch-wide number of terms would be seen
    hull = engine.example_hull("s175").with_sections(12)
    r = engine.solve_strip(hull, engine.Conditions(froude=0.3, headings_deg=110.0, wavelength_ratios=0.4), OPTS)
    a = _values(r.kochin_inputs, r.rho, FarFieldOptions(end_treatment="none"))
    b = _values(r.kochin_inputs, r.rho, FarFieldOptions(end_treatment="none", n_fourier=300))
    assert np.max(np.abs(a - b) / np.abs(a)) > 1e-3


def test_strip_result_single_condition_equals_the_sweep():
    # through the public API, the case of the finding: S-175 Fn 0.3, β 110°, λ/L 0.4 alone and in the sweep
    hull = engine.example_hull("s175").with_sections(12)
    one = engine.solve_strip(hull, engine.Conditions(froude=0.3, headings_deg=110.0, wavelength_ratios=0.4), OPTS)
    many = engine.solve_strip(hull, SWEEP, OPTS)
    for f in ("added_resistance", "sway_force", "yaw_moment"):
        for m in ("exact", "nsm"):
            for mo in ("free", "fixed"):
                assert getattr(many, f)(m, mo)[2, 1, 0] == pytest.approx(getattr(one, f)(m, mo)[0, 0, 0], rel=1e-10)


def test_tail_terms_and_grid_are_per_condition_functions():
    nu = np.array([0.0, 3.2, -100.5, 4096.0, np.nan])
    t = tail_terms(256, nu)
    np.testing.assert_array_equal(t, [256, 260, 357, 4352, 0])
    n = np.arange(4, 20000)
    M = tail_grid(n)
    assert np.all(M >= 2 * n + 1) and np.all(M <= 1.25 * (2 * n + 1) + 8)  # enough points, little waste
    assert np.all(np.diff(M) >= 0) and np.unique(M).size < 50  # few distinct grids: a batch groups cheaply


def test_batches_on_a_helper_thread_give_the_same_bits(sweep, monkeypatch):
    # issue 14: with a core to spare every other batch of conditions runs on a helper thread; each batch is the
    # same computation wherever it runs, so the forces and the notes are bit for bit the one-thread ones
    from seasheet.engine.farfield import steady

    _, r = sweep
    ki = r.kochin_inputs
    assert np.asarray(ki.omega).size > steady._CHUNK  # more than one batch
    from seasheet.engine import native

    submitted = []

    class Counting:  # the helper thread, counting what it is given
        def submit(self, fn, *a):
            submitted.append(a)
            return native.helper_thread().submit(fn, *a)

    monkeypatch.setattr(steady, "helper_thread", Counting)
    got = {}
    for threaded in (False, True):
        monkeypatch.setattr(steady, "use_parallel", lambda t=threaded: t)
        steady._CACHE.clear()  # computed afresh, not the cached forces of the other mode
        got[threaded] = steady_forces_all(ki, r.rho)
    assert submitted  # the threaded run did hand batches to the helper
    for combo in got[False]:
        one, two = got[False][combo], got[True][combo]
        for name in ("added_resistance", "sway_force", "yaw_moment"):
            assert np.array_equal(getattr(one, name), getattr(two, name), equal_nan=True), (combo, name)
        assert one.notes == two.notes


def test_a_combination_alone_agrees_with_the_four_together(sweep, monkeypatch):
    # issue 14: steady_forces evaluates only the (method, motion) asked for (the node layout and the tails'
    # grid are shared); each combination alone is its value among all four to round-off, and what is
    # evaluated first stays (the cache never changes a value already handed out)
    from seasheet.engine.farfield import steady

    name, r = sweep
    ki = r.kochin_inputs
    steady._CACHE.clear()
    together = steady_forces_all(ki, r.rho)
    asked = []
    real = steady._evaluate
    monkeypatch.setattr(steady, "_evaluate", lambda plan, combos: asked.append(combos) or real(plan, combos))
    for combo in steady.COMBOS:
        steady._CACHE.clear()
        alone = steady.steady_forces(ki, *combo, rho=r.rho)
        for f in ("added_resistance", "sway_force", "yaw_moment"):
            a, b = getattr(alone, f), getattr(together[combo], f)
            scale = np.nanmax(np.abs(b))
            np.testing.assert_allclose(a, b, rtol=0, atol=1e-13 * scale, equal_nan=True, err_msg=f"{name} {combo} {f}")
        assert alone.notes == together[combo].notes
        again = steady_forces_all(ki, r.rho)[combo]  # the other three are added; this one is kept as it was
        assert np.array_equal(again.added_resistance, alone.added_resistance, equal_nan=True)
    # each time: the one asked for alone, then the other three together
    assert asked == [x for c in steady.COMBOS for x in ((c,), tuple(o for o in steady.COMBOS if o != c))]
