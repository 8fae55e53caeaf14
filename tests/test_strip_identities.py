"""Identities of the strip synthesis with the production 2D solver (coarse hull, fast); the same
identities with the independent reference solver are in tests/test_strip_reference.py."""

from __future__ import annotations

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.bem2d import solve_batch
from seasheet.engine.strip import radiation, section_data


@pytest.fixture(scope="module")
def hull():
    return engine.example_hull("modified-wigley").with_sections(20)


OPT = engine.StripOptions(n_panels=16)


def test_timman_newman_with_production_solver(hull):
    # seed 001 (57)-(60): H(U)_jk = H(−U)_kj, exactly when the 2D coefficients are reciprocal
    panels = hull.panels(16)
    sec = section_data(panels)
    K = np.array([1.5, 4.0, 9.0])
    sol = solve_batch(panels, K)
    Q = radiation.section_coefficients(sol.phi, sec, 1000.0)
    live = sec.live
    asym = np.abs(Q[:, live] - np.swapaxes(Q[:, live], -1, -2)).max() / np.abs(Q[:, live]).max()
    assert asym < 0.02  # collocation BEM: reciprocity holds to the discretisation error
    omega = np.sqrt(engine.constants.G * K)
    U = np.full(3, 1.2)
    Hp = radiation.radiation_3d(Q, sec, omega, U)
    Hm = radiation.radiation_3d(Q, sec, omega, -U)
    scale = np.abs(Hp).max(axis=(1, 2), keepdims=True)
    assert np.all(np.abs(Hp - np.swapaxes(Hm, -1, -2)) <= 0.02 * scale)


def test_zero_speed_haskind_and_symmetric_coefficients(hull):
    res = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=[0.0, 60.0, 120.0, 180.0],
                                                     wavelength_ratios=[0.5, 1.0, 2.0]), OPT)
    ex, st = res.exciting("exact"), res.exciting("stf")
    scale = np.abs(ex).max(axis=(0, 1, 2))
    assert np.all(np.abs(ex - st) <= 2e-3 * scale)  # Haskind (Green's theorem) in strip form
    for arr in (res.added_mass, res.damping):
        np.testing.assert_allclose(arr, np.swapaxes(arr, -1, -2), atol=0.01 * np.abs(arr).max())
    # forward speed breaks the symmetry of the pitch-heave coupling, by the real U-terms of (58)
    fast = engine.solve_strip(hull, engine.Conditions(froude=0.25, headings_deg=180.0, wavelength_ratios=1.0), OPT)
    a = fast.added_mass[0, 0, 0]
    assert abs(a[2, 4] - a[4, 2]) > 0.05 * abs(a[2, 4] + a[4, 2])


@pytest.mark.parametrize("beta", [180.0, 135.0, 45.0])
def test_long_waves(hull, beta):
    # heave RAO → 1, pitch/(k0 ζa) → |cos β| (tolerance on pitch: see test_strip_reference)
    lam = np.array([40.0])
    res = engine.solve_strip(hull, engine.Conditions(froude=[0.0, 0.1], headings_deg=beta, wavelength_ratios=lam), OPT)
    k0 = 2 * np.pi / (lam * res.L)
    X = res.rao()
    assert np.all(np.abs(np.abs(X[..., 2]) - 1) < 0.005)
    assert np.all(np.abs(np.abs(X[..., 4]) / k0 - abs(np.cos(np.radians(beta)))) < 0.015)


def test_following_seas_regions_complete(hull):
    # Fn 0.3, β 0-60°: regions I, II, III and the sweep completes with finite values
    lam = np.round(np.linspace(0.2, 3.0, 15), 4)
    res = engine.solve_strip(hull, engine.Conditions(froude=0.3, headings_deg=[0.0, 30.0, 60.0], wavelength_ratios=lam), OPT)
    assert {"I", "II", "III"} <= set(np.unique(res.encounter_region))
    ok = res.encounter_region != "zero"
    assert np.all(np.isfinite(res.rao()[ok]))
    assert [f[0] for f in res.failures] == [tuple(i) for i in np.argwhere(~ok)]


def test_zero_by_symmetry_in_head_and_following_seas():
    # issue 12 item 2: S-175 head seas showed sway, roll, yaw RAOs near 1e-18 and a steady sway force and yaw
    # moment near 1e-12, 1e-9. A port-starboard symmetric hull in a symmetric wave (β = 0°, 180°) has none:
    # they are exactly 0, with a note; at β = 135° they are not
    import numpy as np

    from seasheet import engine
    from seasheet.engine import pipeline

    hull = engine.example_hull("s175").with_sections(20)
    r = engine.solve_strip(hull, engine.Conditions(froude=0.2, headings_deg=[180.0, 135.0, 0.0],
                                                   wavelength_ratios=[0.8, 1.2]), engine.StripOptions(n_panels=10))
    for m in ("exact", "nsm", "stf"):
        lateral = r.rao(m)[..., [1, 3, 5]]
        assert np.all(lateral[:, [0, 2]] == 0) and np.all(np.abs(lateral[:, 1]) > 0)
        assert np.all(r.exciting(m)[:, [0, 2]][..., [1, 3, 5]] == 0)
    for f in (r.sway_force, r.yaw_moment):
        v = f("exact", "free")
        assert np.all(v[:, [0, 2]] == 0) and np.all(np.abs(v[:, 1]) > 0)
    assert pipeline.SYMMETRY_NOTE in r.notes
    assert np.all(np.abs(r.rao()[:, [0, 2]][..., [0, 2, 4]]) > 0)  # the symmetric DOFs are untouched
