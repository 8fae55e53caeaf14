"""Pieces of the strip synthesis with synthetic inputs: quadrature, conversion to G, restoring,
encounter frequency (Note 1), and the pipeline's plumbing (progress, cancel, failures, shapes)."""

from __future__ import annotations

import math
import types

import numpy as np
import pytest

import seasheet.engine.pipeline as pipeline
from seasheet import engine
from seasheet.engine.strip import encounter as enc
from seasheet.engine.strip import restoring, section_data, simpson_weights, to_g
from seasheet.engine.strip.motions import solve_motions, system_matrix


def test_simpson_weights_exact_for_quadratics_unequal_and_cubics_equal():
    rng = np.random.default_rng(1)
    x = np.sort(np.concatenate([[-1.0, 1.0], rng.uniform(-1, 1, 9)]))  # 11 points, 10 unequal intervals
    f = lambda x: 1.0 + 2 * x - 3 * x**2  # noqa: E731  ∫_{-1}^{1} = 2 − 2 = 0
    assert np.sum(simpson_weights(x) * f(x)) == pytest.approx(0.0, abs=1e-12)
    xe = np.linspace(-1, 1, 11)
    assert np.sum(simpson_weights(xe) * (f(xe) + 0.5 * xe**3)) == pytest.approx(0.0, abs=1e-12)
    assert simpson_weights(np.linspace(0, 1, 4)).sum() == pytest.approx(1.0)  # odd intervals: trapezoid tail


def test_transfer_to_g_matches_seed_108_109():
    rng = np.random.default_rng(2)
    T = rng.normal(size=(6, 6)) + 1j * rng.normal(size=(6, 6))
    lx, lz = 0.3, 0.7
    TG = to_g.coefficients_to_g(T, to_g.transfer_matrix(lx, lz))
    # seed 001 (108)
    assert TG[0, 4] == pytest.approx(T[0, 4] + lx * T[0, 2] - lz * T[0, 0])
    assert TG[4, 2] == pytest.approx(T[4, 2] + lx * T[2, 2] - lz * T[0, 2])
    t53 = T[4, 2] + lx * T[2, 2] - lz * T[0, 2]
    t51 = T[4, 0] + lx * T[2, 0] - lz * T[0, 0]
    assert TG[4, 4] == pytest.approx(T[4, 4] + lx * T[2, 4] - lz * T[0, 4] + lx * t53 - lz * t51)
    # seed 001 (109)
    assert TG[3, 3] == pytest.approx(T[3, 3] + lz * T[1, 3] + lz * (T[3, 1] + lz * T[1, 1]))
    assert TG[5, 5] == pytest.approx(T[5, 5] - lx * T[1, 5] - lx * (T[5, 1] - lx * T[1, 1]))
    assert TG[3, 5] == pytest.approx(T[3, 5] + lz * T[1, 5] - lx * (T[3, 1] + lz * T[1, 1]))
    # (99) and (90): forces and displacements
    E = rng.normal(size=6) + 0j
    EG = to_g.forces_to_g(E, to_g.transfer_matrix(lx, lz))
    assert EG[4] == pytest.approx(E[4] + lx * E[2] - lz * E[0])
    XG = rng.normal(size=6)
    X = to_g.motions_to_o(XG, to_g.transfer_matrix(lx, lz))
    assert X[0] == pytest.approx(XG[0] - lz * XG[4])
    assert X[1] == pytest.approx(XG[1] - lx * XG[5] + lz * XG[3])
    assert X[2] == pytest.approx(XG[2] + lx * XG[4])


def test_restoring_about_o_matches_hydrostatics():
    # source: the hull's analytic hydrostatics, seed 001 (247); (88) about O from the panels
    hull = engine.example_hull("modified-wigley")
    hs = hull.hydrostatics()
    sec = section_data(hull.panels(30))
    C = restoring.restoring_about_o(sec, 1.0, 1.0)
    assert C[2, 2] == pytest.approx(hs.waterplane_area, rel=1e-4)
    assert C[4, 4] == pytest.approx(hs.volume * (hs.bml - hs.ob), rel=1e-3)
    assert C[3, 3] == pytest.approx(hs.volume * (hs.bm - hs.ob), rel=0.03)  # small difference of two terms


def test_restoring_about_g_seed_103():
    # (103) with BM_L about O equals ours with GM_L about F: ρg∇GM_L(O) = ρg∇GM_L(F) + ρg A_W x_F²
    rho, g, vol, aw, xf, lx, GM, GMLF = 1025.0, 9.81, 1000.0, 400.0, -2.0, 1.0, 1.2, 150.0
    C = restoring.restoring_about_g(rho, g, vol, aw, xf, lx, GM, GMLF)
    c33, c35 = rho * g * aw, -rho * g * aw * xf
    GML_O = GMLF + aw * xf**2 / vol
    assert C[4, 4] == pytest.approx(rho * g * vol * GML_O + lx * 2 * c35 + lx**2 * c33)
    assert C[2, 4] == pytest.approx(c35 + lx * c33)
    assert C[3, 3] == pytest.approx(rho * g * vol * GM)


def test_encounter_regions_and_inversion():
    g = 9.81
    k0 = np.array([0.05, 0.05, 0.05, 0.05, 0.05])
    c = math.sqrt(g / 0.05)
    Ucb = np.array([-3.0, 0.0, 0.3 * c, 0.7 * c, 1.5 * c])
    beta = np.where(Ucb < 0, np.pi, 0.0)
    omega0, omega, region = enc.encounter_frequency(k0, np.abs(Ucb), beta, g)
    assert region.tolist() == ["head", "beam", "I", "II", "III"]
    assert omega[-1] < 0 and np.all(omega[:-1] > 0)
    for i, r in enumerate(region):  # (N.3), (N.6), (N.7) return ω0 from |ω|
        back = enc.omega0_from_omega(abs(omega[i]), abs(Ucb[i]), beta[i], g, r)
        assert back == pytest.approx(omega0[i], rel=1e-12)
    # ω = 0 exactly: U cos β = c (N.4)
    assert enc.encounter_frequency(0.05, c, 0.0, g)[2] == "zero"
    with pytest.raises(engine.InputError):
        enc.omega0_from_omega(1.0, 1.0, 0.0, g, "IV")


def test_solve_motions_singular_becomes_nan():
    n = 2
    a = np.zeros((n, 6, 6))
    b = np.zeros((n, 6, 6))
    C = np.diag([0, 0, 1.0, 1.0, 1.0, 0])
    M = np.eye(6)
    omega = np.array([2.0, 0.5])  # not at the resonance ω² = c/m = 1
    A = system_matrix(a, b, C, M, omega)
    A[1, 2, 2] = 0.0  # make the first set of condition 1 singular
    A[1, 0, 0] = 0.0
    X = solve_motions(A, np.ones((n, 6), complex))
    assert np.all(np.isfinite(X[0]))
    assert np.isnan(X[1, 0]) and np.all(np.isfinite(X[1, [1, 3, 5]]))


# --------------------------------------------------------------------------------------------------
# pipeline plumbing with a stand-in solver (random but well-shaped)


class _Recorder:
    def __init__(self):
        self.calls = []

    def __call__(self, panels, K, *, k0=None, beta=None, irregular="remove"):
        self.calls.append((np.array(K), np.array(k0), np.array(beta), irregular))
        n, S, N = len(K), panels.n_sections, panels.n_panels
        rng = np.random.default_rng(len(self.calls))
        c = lambda *s: rng.normal(size=s) + 1j * rng.normal(size=s)  # noqa: E731
        return types.SimpleNamespace(phi=c(n, S, 4, N), phi7c=c(n, S, N), phi7s=c(n, S, N), kochin=c(n, S, 4),
                                     kochin7=c(n, S, 2), kochin7_nsm=c(n, S, 2), failed=np.zeros(n, bool))


@pytest.fixture
def recorder(monkeypatch):
    rec = _Recorder()
    monkeypatch.setattr(pipeline, "_solve_batch", lambda: rec)
    return rec


@pytest.fixture(scope="module")
def small_hull():
    return engine.example_hull("modified-wigley").with_sections(10)


def test_shapes_progress_and_far_field_inputs(small_hull, recorder):
    cond = engine.Conditions(froude=[0.0, 0.2], headings_deg=[0, 90, 180], wavelength_ratios=[0.5, 1.0, 2.0, 3.0])
    gen = engine.iter_strip(small_hull, cond, engine.StripOptions(n_panels=8))
    seen = []
    while True:
        try:
            seen.append(next(gen))
        except StopIteration as stop:
            res = stop.value
            break
    assert all(isinstance(p, engine.Progress) for p in seen) and seen[-1].done == seen[-1].total
    assert res.rao().shape == (2, 3, 4, 6) and res.exciting("stf").shape == (2, 3, 4, 6)
    assert res.added_mass.shape == (2, 3, 4, 6, 6) and res.restoring.shape == (6, 6)
    assert res.omega.shape == (4,) and res.omega_e.shape == (2, 3, 4)
    assert res.froude_krylov.shape == (2, 3, 4, 6)
    ki = res.kochin_inputs
    assert ki.kochin_rad.shape == (24, small_hull.n_sections + 1, 4) and ki.motions_exact.shape == (24, 6)
    np.testing.assert_allclose(ki.motions_exact.reshape(2, 3, 4, 6), res.rao("exact", about="O"))
    assert sum(len(c[0]) for c in recorder.calls) == 24  # every condition solved once, batched
    assert res.labels["rao"][1] == "DOF:motion" and res.unit("rao", 4) == "rad/m" and res.unit("rao", 2) == "m/m"
    assert res.unit("added_mass", (2, 4)) == "kg·m" and res.unit("omega") == "rad/s"
    with pytest.raises(engine.InputError):
        res.exciting("fk")
    with pytest.raises(engine.InputError):
        res.added_resistance(motion="tethered")


def test_zero_encounter_frequency_is_a_recorded_failure(small_hull, recorder):
    # U cos β = c exactly (seed 001 (N.4)): β = 0, λ/L = 2π Fn²
    Fn = 0.2
    cond = engine.Conditions(froude=[Fn], headings_deg=[0.0, 180.0], wavelength_ratios=[2 * np.pi * Fn**2, 1.0])
    res = engine.solve_strip(small_hull, cond, engine.StripOptions(n_panels=8))
    assert [f[0] for f in res.failures] == [(0, 0, 0)]
    assert "ω = 0" in res.failures[0][1]
    assert np.all(np.isnan(res.rao()[0, 0, 0])) and np.all(np.isfinite(res.rao()[0, 1]))
    assert res.encounter_region[0, 0, 0] == "zero"


def test_overtaking_waves_solve_the_conjugate_problem(small_hull, recorder):
    # region III (ω < 0): the solver sees |ω| and the conjugate incident wave β + π (encounter.py)
    Fn = 0.4
    cond = engine.Conditions(froude=[Fn], headings_deg=[0.0], wavelength_ratios=[0.3])
    res = engine.solve_strip(small_hull, cond, engine.StripOptions(n_panels=8))
    assert res.encounter_region[0, 0, 0] == "III" and res.omega_e[0, 0, 0] < 0
    K, k0, beta, _ = recorder.calls[0]
    assert K[0] == pytest.approx(res.omega_e[0, 0, 0] ** 2 / res.g) and beta[0] == pytest.approx(np.pi)


def test_cancel_raises(small_hull, recorder):
    cond = engine.Conditions(froude=[0.1], headings_deg=[180.0], wavelength_ratios=[1.0])
    with pytest.raises(engine.Cancelled):
        engine.solve_strip(small_hull, cond, engine.StripOptions(n_panels=8), progress=lambda d, t, s: False)
    calls = []
    engine.solve_strip(small_hull, cond, engine.StripOptions(n_panels=8), progress=lambda *a: calls.append(a))
    assert calls and calls[-1][0] == calls[-1][1]


def test_bad_inputs_name_the_field(small_hull):
    with pytest.raises(engine.InputError) as exc:
        engine.solve_strip(object(), "not conditions", options=3)
    fields = {p.field for p in exc.value.problems}
    assert fields == {"hull", "conditions", "options"}


def test_a_failing_batch_costs_only_its_bad_conditions(small_hull, monkeypatch):
    rec = _Recorder()

    def flaky(panels, K, **kw):
        if np.any(np.isclose(K, K.max())) and K.size > 1:
            raise np.linalg.LinAlgError("singular matrix")
        if K.size == 1 and np.isclose(K[0], flaky.kmax):
            raise np.linalg.LinAlgError("singular matrix")
        return rec(panels, K, **kw)

    cond = engine.Conditions(froude=[0.1], headings_deg=[180.0], wavelength_ratios=[0.5, 1.0, 2.0])
    g, L = engine.constants.G, small_hull.particulars.L
    k0 = 2 * np.pi / (np.array(cond.wavelength_ratios) * L)
    w = np.sqrt(g * k0) + k0 * 0.1 * np.sqrt(g * L)
    flaky.kmax = (w**2 / g).max()
    monkeypatch.setattr(pipeline, "_solve_batch", lambda: flaky)
    res = engine.solve_strip(small_hull, cond, engine.StripOptions(n_panels=8))
    assert [f[0] for f in res.failures] == [(0, 0, 0)]  # the shortest wave has the largest K
    assert "singular matrix" in res.failures[0][1]
    assert np.all(np.isfinite(res.rao()[0, 0, 1:]))


def test_missing_mass_properties_are_named(small_hull, monkeypatch):
    import dataclasses

    part = dataclasses.replace(small_hull.particulars, kxx=float("nan"), GM=float("inf"))
    fake = types.SimpleNamespace(particulars=part, panels=small_hull.panels, hydrostatics=small_hull.hydrostatics,
                                 rho=small_hull.rho)
    with pytest.raises(engine.InputError) as exc:
        engine.solve_strip(fake, engine.Conditions())
    assert {p.field for p in exc.value.problems} == {"hull.kxx", "hull.GM"}
