"""StripOptions through the run (roll damping, spacings, irregular-frequency switch) and the
steady-force wiring to engine.farfield, with the production 2D solver on a coarse hull (fast)."""

from __future__ import annotations

import numpy as np
import pytest

import seasheet.engine.farfield as farfield
from seasheet import engine


@pytest.fixture(scope="module")
def hull():
    return engine.example_hull("modified-wigley").with_sections(20)


COND = engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=[1.3, 1.5, 1.7])


def _run(hull, **opt):
    return engine.solve_strip(hull, COND, engine.StripOptions(n_panels=12, **opt))


def test_roll_damping_ratio(hull):
    base = _run(hull)
    damped = _run(hull, roll_damping_ratio=0.05)
    k0 = 2 * np.pi / (np.asarray(COND.wavelength_ratios) * base.L)
    r0, r1 = np.abs(base.rao()[0, 0, :, 3]) / k0, np.abs(damped.rao()[0, 0, :, 3]) / k0
    assert r1.max() < 0.7 * r0.max()  # the undamped resonance (Fig. 8: ~20 at λ/L 1.5) is cut
    # only b44 changes, by 2ζ√(c44 (M44 + a44))
    db = damped.damping - base.damping
    M44 = base.mass * base.particulars.kxx**2
    expect = 2 * 0.05 * np.sqrt(base.restoring[3, 3] * (M44 + base.added_mass[..., 3, 3]))
    np.testing.assert_allclose(db[..., 3, 3], expect, rtol=1e-12)
    db[..., 3, 3] = 0
    assert np.all(db == 0)
    # heave and pitch do not see roll damping (uncoupled sets)
    np.testing.assert_allclose(damped.rao()[..., [0, 2, 4]], base.rao()[..., [0, 2, 4]], rtol=1e-12)


def test_spacing_options_converge_to_the_same_answer(hull):
    # cosine panel and section spacing are other discretisations of the same hull: heave/pitch agree
    a = _run(hull)
    b = _run(hull, panel_spacing="cosine", section_spacing="cosine")
    for j in (2, 4):
        np.testing.assert_allclose(np.abs(b.rao()[..., j]), np.abs(a.rao()[..., j]), rtol=0.03)


def test_irregular_switch_reaches_the_solver(hull, monkeypatch):
    import seasheet.engine.pipeline as pipeline

    seen = []
    inner = pipeline._solve_batch()

    def spy(*a, **k):
        seen.append(k["irregular"])
        return inner(*a, **k)

    monkeypatch.setattr(pipeline, "_solve_batch", lambda: spy)
    _run(hull, irregular_frequencies="keep")
    assert seen and set(seen) == {"keep"}


def test_steady_forces_delegate_to_the_far_field(hull, monkeypatch):
    res = _run(hull)
    calls = []

    def fake(inputs, method, motion, rho, options=None):  # options: FarFieldOptions (since 1b4a498)
        calls.append((method, motion, rho))
        n = inputs.omega.size
        base = {"fixed": 1.0, "free": 2.0}[motion] * (1 + (method == "nsm"))
        return farfield.SteadyForces(added_resistance=np.full(n, base), sway_force=np.full(n, -base),
                                     yaw_moment=np.arange(n, dtype=float), method=method, motion=motion,
                                     rho=rho, g=res.g, L=res.L, B=res.B)

    monkeypatch.setattr(farfield, "steady_forces", fake)
    assert np.all(res.added_resistance() == 2.0) and res.added_resistance().shape == res.shape
    assert np.all(res.sway_force("nsm", "fixed") == -2.0)
    np.testing.assert_array_equal(res.yaw_moment().ravel(), np.arange(3.0))
    assert calls[0] == ("exact", "free", res.rho) and ("nsm", "fixed", res.rho) in calls
    with pytest.raises(engine.InputError):
        res.added_resistance(method="stf")  # STF has no scattered-wave Kochin function (seed 001 §1)


def test_singular_motion_equations_become_a_listed_failure(hull, monkeypatch):
    # a condition whose motion solve comes back non-finite is NaN everywhere with its reason (STYLE habit 6)
    import seasheet.engine.pipeline as pipeline

    real = pipeline.solve_motions

    def one_singular(A, E):
        X = real(A, E)
        X[1] = np.nan
        return X

    monkeypatch.setattr(pipeline, "solve_motions", one_singular)
    r = _run(hull)
    assert r.failures == [((0, 0, 1), "motion equations singular or not finite")]
    assert np.all(np.isnan(r.rao()[0, 0, 1])) and np.all(np.isnan(r.added_mass[0, 0, 1]))
    assert np.all(np.isfinite(r.rao()[0, 0, [0, 2]])) and np.all(np.isfinite(r.exciting()[0, 0, [0, 2]]))


def test_zero_roll_damping_carries_a_visible_warning(hull):
    # issue 12 item 12: until viscous roll damping is modelled, a roll RAO from zero viscous damping says so
    # on the result, in its labelled dataset and in the report's notes; damped or head-sea-only runs do not
    from seasheet.engine import report
    from seasheet.engine.strip.motions import ROLL_UNDAMPED_NOTE

    base = _run(hull)  # β 135°: roll is excited
    assert ROLL_UNDAMPED_NOTE in base.notes
    assert "roll_damping_ratio = 0" in ROLL_UNDAMPED_NOTE and "too large" in ROLL_UNDAMPED_NOTE
    assert ROLL_UNDAMPED_NOTE in base.to_xarray(steady=False).attrs["notes"]
    content = report.build_content(hull, COND, strip=base)
    assert any(n.endswith(ROLL_UNDAMPED_NOTE) for n in content.notes)
    assert ROLL_UNDAMPED_NOTE not in _run(hull, roll_damping_ratio=0.05).notes
    head = engine.solve_strip(hull, engine.Conditions(0.15, [180.0, 0.0], 1.0), engine.StripOptions(n_panels=12))
    assert ROLL_UNDAMPED_NOTE not in head.notes  # on the centre line roll is zero by symmetry: nothing to warn
    plan = engine.pipeline.prepare(hull, COND, engine.StripOptions(n_panels=12))
    assert ROLL_UNDAMPED_NOTE in plan.notes  # decided at build, before any solve
