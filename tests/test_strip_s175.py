"""The S-175 offsets (../shared/data, x positive aft) through the whole strip run: every sea, every
speed of issue 4, no NaN outside the documented singular point ω = 0 (seed 001 (N.4))."""

from __future__ import annotations

import numpy as np
import pytest

from seasheet import engine


@pytest.fixture(scope="module")
def s175_run(s175_path):
    hull = engine.load_hull(s175_path, x_positive="aft", KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0, rho=1025.0)
    cond = engine.Conditions(froude=[0.0, 0.1, 0.2, 0.3], headings_deg=np.arange(0.0, 181.0, 15.0),
                             wavelength_ratios=[0.3, 0.6, 1.0, 1.5, 2.2, 3.0])
    return engine.solve_strip(hull, cond)


def test_s175_all_conditions_finite(s175_run):
    res = s175_run
    assert res.failures == []
    for m in ("exact", "nsm", "stf"):
        assert np.all(np.isfinite(res.rao(m))) and np.all(np.isfinite(res.exciting(m)))
    assert np.all(np.isfinite(res.added_mass)) and np.all(np.isfinite(res.damping))
    # following seas at speed visit Note 1's regions I, II and III (ω < 0 in III)
    regions = set(np.unique(res.encounter_region))
    assert {"head", "beam", "I", "II", "III"} <= regions
    assert np.all(res.omega_e[res.encounter_region == "III"] < 0)


def test_s175_transom_is_noted(s175_run):
    # THEORY.md trap 9: the immersed transom breaks the closed-end assumption of seed 001 (50)
    assert any("closed-end" in n for n in s175_run.notes)


def test_s175_symmetry_and_damping_sign(s175_run):
    res = s175_run
    # head (180°) and following (0°) seas: the lateral motions vanish on a symmetric hull
    lat = [1, 3, 5]
    for ib in (0, len(res.headings_deg) - 1):
        assert np.all(np.abs(res.rao()[:, ib][..., lat]) < 1e-9)
    # wave damping of every mode is positive in every sea, region III (ω < 0) included (b = −ω Im H)
    diag = np.diagonal(res.damping, axis1=-2, axis2=-1)
    assert np.all(diag[..., 1:] > 0) and np.all(diag[..., 0] >= -1e-9 * diag[..., 2])
    # zero speed: added mass symmetric
    a = res.added_mass[0]
    np.testing.assert_allclose(a[..., 2, 4], a[..., 4, 2], rtol=0.02, atol=1e-3 * np.abs(a[..., 2, 2]).max())


def test_s175_end_wall_froude_krylov(s175_run):
    # the flat walls at station 1 (transom, 0.41 m²) and the FP cut (bulb, 13.8 m²): in long beam waves
    # their surge FK tends to ρ g (A_bow − A_aft) (the pressure ρ g ζ on both walls); closed hulls give 0
    res = s175_run
    ends = res.froude_krylov_ends
    assert np.all(np.isfinite(ends))
    ib, iw = list(res.headings_deg).index(90.0), -1  # β 90°, λ/L 3.0
    surge = ends[0, ib, iw, 0].real / (res.rho * res.g)
    # below A_bow − A_aft = 13.44 m² (e^{−k0 z} < 1 over the walls at k0 L = 2.1), and well above 0
    assert 11.0 < surge < 13.44
    assert ends[0, ib, iw, 2] == 0 and ends[0, ib, iw, 3] == 0  # no heave or roll on a wall with n = (±1, 0, 0)


def test_closed_hull_has_no_end_walls():
    hull = engine.example_hull("modified-wigley").with_sections(10)
    res = engine.solve_strip(hull, engine.Conditions(froude=0.1, headings_deg=120.0, wavelength_ratios=1.0),
                             engine.StripOptions(n_panels=8))
    assert np.all(res.froude_krylov_ends == 0)
    assert not any("end station" in n for n in res.notes)
