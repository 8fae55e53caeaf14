"""The four stages of the strip run (engine/pipeline.py): prepare -> solve_sections -> synthesise -> assemble,
and drive, the one loop that runs a generator of progress.

Each stage is checked against its definition: the flattened conditions against seed 001 (3) and the
C order of Conditions.shape, the section solutions against a direct call of the 2D solver, the motions
against the motion equations (111) they solve, and the composition against ``iter_strip``.
"""

import dataclasses
import inspect
import math
import threading
import warnings

import numpy as np
import pytest

import seasheet.engine.pipeline as pipeline
from seasheet import engine
from seasheet.engine.bem2d import solve_batch
from seasheet.engine.strip import radiation

OPTS = engine.StripOptions(n_panels=8)


@pytest.fixture(scope="module")
def small_hull():
    return engine.example_hull("modified-wigley").with_sections(10)


def _drain(gen):
    """All yields of a generator and its return value."""
    seen = []
    while True:
        try:
            seen.append(next(gen))
        except StopIteration as stop:
            return seen, stop.value


# --------------------------------------------------------------------------------------------------
# prepare


def test_prepare_flattens_conditions_in_c_order_and_flags_zero_encounter(small_hull):
    Fn = [0.0, 0.2]
    heads = [0.0, 90.0, 180.0]
    lam = [2 * np.pi * 0.2**2, 1.0]  # λ/L = 2π Fn²: U cos β = c at Fn = 0.2, β = 0 (seed 001 (N.4))
    cond = engine.Conditions(froude=Fn, headings_deg=heads, wavelength_ratios=lam)
    plan = pipeline.prepare(small_hull, cond, OPTS)
    g, L = plan.g, plan.L
    assert plan.shape == (2, 3, 2) and plan.U.shape == (12,)
    for i, j, k in np.ndindex(plan.shape):
        c = np.ravel_multi_index((i, j, k), plan.shape)  # C order, as Conditions.shape and StripResult read it
        k0 = 2 * np.pi / (lam[k] * L)
        U = Fn[i] * math.sqrt(g * L)
        assert plan.U[c] == pytest.approx(U) and plan.beta[c] == pytest.approx(np.radians(heads[j]))
        assert plan.k0[c] == pytest.approx(k0)
        # seed 001 (3): ω = ω0 − k0 U cos β, signed
        assert plan.omega[c] == pytest.approx(math.sqrt(g * k0) - k0 * U * math.cos(np.radians(heads[j])), abs=1e-9)
    zero = (1, 0, 0)
    assert [f[0] for f in plan.failures] == [zero] and "ω = 0" in plan.failures[0][1]
    assert np.flatnonzero(plan.failed).tolist() == [np.ravel_multi_index(zero, plan.shape)]
    # the chunks hold every solvable condition once, in order, and nothing else
    np.testing.assert_array_equal(np.concatenate(plan.chunks), np.flatnonzero(~plan.failed))
    assert plan.steps == len(plan.chunks) + 1
    with pytest.raises(dataclasses.FrozenInstanceError):
        plan.omega = None


def test_prepare_checks_inputs_before_anything(small_hull):
    with pytest.raises(engine.InputError) as exc:
        pipeline.prepare(small_hull, "not conditions", options=3)
    assert {p.field for p in exc.value.problems} == {"conditions", "options"}


def test_prepare_decides_the_end_terms():
    # S-175 has an immersed transom at station 1 (its notes say so): end terms at the aft end only
    s175 = engine.example_hull("s175")
    plan = pipeline.prepare(s175, engine.Conditions(), engine.StripOptions(n_panels=8))
    assert plan.walls.x.size > 0 and plan.include and plan.closed
    idx, sign = plan.ends
    assert np.all(sign < 0) and np.all(plan.walls.x[np.isin(plan.walls.index, idx)] < 0)
    assert any("end terms included" in n for n in plan.notes)
    seed = pipeline.prepare(s175, engine.Conditions(), engine.StripOptions(n_panels=8, end_terms="seed"))
    assert not seed.include and seed.ends is None and not seed.closed
    assert any("end_terms='seed'" in n for n in seed.notes)


# --------------------------------------------------------------------------------------------------
# solve_sections


def test_solve_sections_yields_progress_and_matches_the_2d_solver(small_hull, monkeypatch):
    # two conditions, head seas (ω > 0) and overtaken following waves (ω < 0, region III), in two chunks
    cond = engine.Conditions(froude=[0.4], headings_deg=[0.0, 180.0], wavelength_ratios=[0.3])
    n_sec, N = small_hull.n_sections + 1, OPTS.n_panels
    monkeypatch.setattr(pipeline, "_CHUNK_ELEMENTS", n_sec * N * N)  # one condition per chunk
    plan = pipeline.prepare(small_hull, cond, OPTS)
    assert plan.region.tolist() == ["III", "head"] and len(plan.chunks) == 2
    seen, sections = _drain(pipeline.solve_sections(plan))
    assert seen == [engine.Progress(i, plan.steps, "2D sections") for i in range(3)]
    # direct solves: ω < 0 is |ω| with the conjugate wave β + π, conjugated (seed 001 Note 1, encounter.py)
    neg = plan.omega < 0
    beta = np.where(neg, plan.beta + np.pi, plan.beta)
    for c in range(2):
        sol = solve_batch(plan.panels, plan.omega[c:c + 1] ** 2 / plan.g, k0=plan.k0[c:c + 1], beta=beta[c:c + 1],
                          irregular=OPTS.irregular_frequencies)
        phi = np.conj(sol.phi) if neg[c] else sol.phi
        Q = radiation.section_coefficients(phi, plan.sec, plan.rho)
        np.testing.assert_array_equal(sections.Q[c:c + 1], Q)
        koch = np.conj(sol.kochin) if neg[c] else sol.kochin
        np.testing.assert_array_equal(sections.kochin[c:c + 1], koch)
    assert not np.any(sections.failed) and sections.failures == ()
    assert set(sections.scattering) == {"exact", "nsm", "stf"}
    assert np.all(np.isfinite(sections.fk))


def test_solve_sections_leaves_up_front_failures_unsolved(small_hull, monkeypatch):
    calls = []
    real = pipeline._solve_batch()

    def spy(panels, K, **kw):
        calls.append(K.size)
        return real(panels, K, **kw)

    monkeypatch.setattr(pipeline, "_solve_batch", lambda: spy)
    cond = engine.Conditions(froude=[0.2], headings_deg=[0.0], wavelength_ratios=[2 * np.pi * 0.2**2, 1.0])
    plan = pipeline.prepare(small_hull, cond, OPTS)
    _, sections = _drain(pipeline.solve_sections(plan))
    assert calls == [1]  # the ω = 0 condition never reaches the solver
    assert sections.failed.tolist() == [True, False] and sections.failures == plan.failures
    assert np.all(np.isnan(sections.Q[0])) and np.all(np.isfinite(sections.Q[1]))


# --------------------------------------------------------------------------------------------------
# synthesise


def test_synthesised_motions_satisfy_the_motion_equations(small_hull):
    # seed 001 (111): [−ω²(M + a) + iω b + C] X = E about G, for each exciting-force method
    cond = engine.Conditions(froude=[0.2], headings_deg=[180.0, 135.0], wavelength_ratios=[0.6, 1.2, 2.0])
    plan = pipeline.prepare(small_hull, cond, engine.StripOptions(n_panels=8, roll_damping_ratio=0.05))
    _, sections = _drain(pipeline.solve_sections(plan))
    syn = pipeline.synthesise(plan, sections)
    assert not np.any(syn.failed)
    w = plan.omega[:, None, None]
    A = -(w**2) * (syn.mass_matrix + syn.added_mass) + 1j * w * syn.damping + syn.restoring
    np.testing.assert_array_equal(A, syn.system)
    for m in ("exact", "nsm", "stf"):
        X, E = syn.rao_g[m], syn.exciting_g[m]
        AX = np.einsum("cij,cj->ci", A, X)
        scale = np.einsum("cij,cj->ci", np.abs(A), np.abs(X))  # the size of the terms that cancel
        assert np.all(np.abs(AX - E) <= 1e-9 * scale + 1e-300), m
        # displacements of O from those of G, seed 001 (90): O sits l_z = OG above G, so surge at O is
        # surge at G − l_z · pitch (rotation about y with z down)
        lz = float(plan.particulars.OG)
        assert lz > 0
        np.testing.assert_allclose(syn.rao_o[m][:, 0], X[:, 0] - lz * X[:, 4], rtol=1e-12, atol=1e-12 * np.abs(X).max())


def test_synthesise_does_not_change_the_section_record(small_hull):
    cond = engine.Conditions(froude=[0.2], headings_deg=[0.0], wavelength_ratios=[2 * np.pi * 0.2**2, 1.0])
    plan = pipeline.prepare(small_hull, cond, OPTS)
    _, sections = _drain(pipeline.solve_sections(plan))
    fk = sections.fk.copy()
    syn = pipeline.synthesise(plan, sections)
    np.testing.assert_array_equal(sections.fk, fk)  # the NaN masking works on copies
    assert syn.failed.tolist() == [True, False] and syn.failures == plan.failures
    assert np.all(np.isnan(syn.rao_g["exact"][0])) and np.all(np.isfinite(syn.rao_g["exact"][1]))


# --------------------------------------------------------------------------------------------------
# assemble, and the composition


def test_the_stages_compose_to_iter_strip(small_hull):
    cond = engine.Conditions(froude=[0.0, 0.3], headings_deg=[0.0, 150.0], wavelength_ratios=[0.5, 1.5])
    plan = pipeline.prepare(small_hull, cond, OPTS)
    seen, sections = _drain(pipeline.solve_sections(plan))
    syn = pipeline.synthesise(plan, sections)
    res = pipeline.assemble(plan, sections, syn)
    ref_seen, ref = _drain(engine.iter_strip(small_hull, cond, OPTS))
    assert ref_seen == seen + [engine.Progress(plan.steps, plan.steps, "done")]
    for m in ("exact", "nsm", "stf"):
        np.testing.assert_array_equal(res.rao(m), ref.rao(m))
        np.testing.assert_array_equal(res.exciting(m), ref.exciting(m))
        raw = syn.rao_g[m].reshape(plan.shape + (6,))
        # β = 150°: assemble passes the motions through; β = 0°: sway, roll, yaw are 0 by symmetry, the
        # solver's values there are round-off (below 1e-12 of the largest motion)
        np.testing.assert_array_equal(res.rao(m)[:, 1], raw[:, 1])
        np.testing.assert_array_equal(res.rao(m)[:, 0][..., [0, 2, 4]], raw[:, 0][..., [0, 2, 4]])
        assert np.all(res.rao(m)[:, 0][..., [1, 3, 5]] == 0)
        assert np.all(np.abs(raw[:, 0][..., [1, 3, 5]]) <= 1e-12 * np.abs(raw).max())
    for name in ("added_mass", "damping", "omega_e", "froude_krylov", "restoring"):
        np.testing.assert_array_equal(getattr(res, name), getattr(ref, name))
    np.testing.assert_array_equal(res.kochin_inputs.kochin_rad, ref.kochin_inputs.kochin_rad)
    assert res.failures == ref.failures and res.notes == ref.notes == list(plan.notes) + [pipeline.SYMMETRY_NOTE]


# --------------------------------------------------------------------------------------------------
# drive: the one loop that runs a generator of progress (solve_strip, the CLI and the GUI worker use it)


def _toy(log, n=3, warn=False, fail=False):
    """A generator of n Progress steps returning "value"; records whether it was closed early."""
    try:
        for i in range(n):
            if warn:
                warnings.warn(f"step {i}", engine.RangeWarning, stacklevel=1)
            if fail and i == 1:
                raise FloatingPointError("boom")
            log.append(i)
            yield engine.Progress(i, n, "toy")
        return "value"
    except GeneratorExit:
        log.append("closed")
        raise


def test_drive_relays_progress_and_returns_the_value():
    log, seen = [], []
    value, caught = pipeline.drive(_toy(log), seen.append)
    assert value == "value" and caught == []
    assert seen == [engine.Progress(i, 3, "toy") for i in range(3)] and log == [0, 1, 2]


def test_drive_cancels_by_the_progress_callback_and_closes_the_generator():
    log = []
    gen = _toy(log)
    with pytest.raises(engine.Cancelled, match="strip run cancelled by the progress callback"):
        pipeline.drive(gen, lambda p: p.done < 1 or False, what="strip run")  # False at the second yield
    assert log == [0, 1, "closed"] and inspect.getgeneratorstate(gen) == inspect.GEN_CLOSED


def test_drive_cancels_by_the_flag_between_yields():
    log = []
    stop = threading.Event()
    gen = _toy(log)
    with pytest.raises(engine.Cancelled):
        pipeline.drive(gen, lambda p: stop.set() if p.done == 0 else None, stop.is_set)
    assert log == [0, "closed"] and inspect.getgeneratorstate(gen) == inspect.GEN_CLOSED
    # a flag already set: the generator never runs a step
    log2 = []
    with pytest.raises(engine.Cancelled):
        pipeline.drive(_toy(log2), None, lambda: True)
    assert log2 == []


def test_drive_collects_warnings_only_when_asked():
    value, caught = pipeline.drive(_toy([], warn=True), record_warnings=True)
    assert value == "value" and [str(w.message) for w in caught] == ["step 0", "step 1", "step 2"]
    assert all(issubclass(w.category, engine.RangeWarning) for w in caught)
    with pytest.warns(engine.RangeWarning):  # not recording: they reach the caller as usual
        assert pipeline.drive(_toy([], warn=True)) == ("value", [])


def test_drive_closes_the_generator_on_an_error():
    log = []
    gen = _toy(log, fail=True)
    with pytest.raises(FloatingPointError):
        pipeline.drive(gen, lambda p: None)
    assert inspect.getgeneratorstate(gen) == inspect.GEN_CLOSED and log == [0]
    # an error in the progress callback closes the generator too
    log2 = []
    gen2 = _toy(log2)
    with pytest.raises(KeyError):
        pipeline.drive(gen2, lambda p: {}["x"])
    assert log2 == [0, "closed"]


def test_solve_strip_is_drive_over_iter_strip(small_hull):
    cond = engine.Conditions(froude=[0.1], headings_deg=[180.0], wavelength_ratios=[1.0])
    calls = []
    res = engine.solve_strip(small_hull, cond, OPTS, progress=lambda *a: calls.append(a))
    seen, ref = _drain(engine.iter_strip(small_hull, cond, OPTS))
    assert calls == [tuple(p) for p in seen]  # progress(done, total, stage), every yield
    np.testing.assert_array_equal(res.rao(), ref.rao())
