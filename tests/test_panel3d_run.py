"""The 3D run as a long job (engine/panel3d/run.py, cache.py, worker.py): the result's labelled form, the
cache (a hit is bit-equal, a changed hull or mesh misses), cancel (no entry left), zero speed only."""

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.panel3d import MeshSpec

pytest.importorskip("capytaine")

SMALL = MeshSpec(12, 4, 2)  # 48 + 24 panels per half: a solve takes well under a second
COND = engine.Conditions(froude=0.0, headings_deg=[180.0, 135.0], wavelength_ratios=[0.8, 1.2])


def files(folder):
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


def test_cache_hit_is_bit_equal_and_a_changed_hull_or_mesh_misses(tmp_path):
    hull = engine.example_hull("modified-wigley")
    first = engine.solve_3d(hull, COND, panels=SMALL, cache_dir=tmp_path, process=False)
    assert len(files(tmp_path)) == 1 and not first.info["cached"]
    again = engine.solve_3d(hull, COND, panels=SMALL, cache_dir=tmp_path, process=False)
    assert again.info["cached"]
    for name in ("added_mass", "damping", "froude_krylov"):
        assert np.array_equal(getattr(again, name), getattr(first, name)), name
    assert np.array_equal(again.exciting(), first.exciting()) and np.array_equal(again.rao(), first.rao())
    # another mesh, another hull (its G moves the rotation centre), each a miss and a new entry
    engine.solve_3d(hull, COND, panels=MeshSpec(12, 6, 2), cache_dir=tmp_path, process=False)
    assert len(files(tmp_path)) == 2
    other = engine.wigley_hull(2.0, 0.3, 0.125, OG=0.03)
    r = engine.solve_3d(other, COND, panels=SMALL, cache_dir=tmp_path, process=False)
    assert not r.info["cached"] and len(files(tmp_path)) == 3


def test_a_separate_process_gives_the_in_process_numbers_and_reports_each_frequency(tmp_path):
    hull = engine.example_hull("modified-wigley")
    seen = []
    child = engine.solve_3d(hull, COND, panels=SMALL, cache=False, progress=seen.append)
    local = engine.solve_3d(hull, COND, panels=SMALL, cache=False, process=False)
    np.testing.assert_allclose(child.added_mass, local.added_mass, rtol=1e-12)
    np.testing.assert_allclose(child.exciting(), local.exciting(), rtol=1e-12)
    solved = [p.done for p in seen if p.stage.endswith("solved")]
    assert solved == [1, 2] and seen[-1].done == seen[-1].total == 2


def test_cancel_mid_run_leaves_no_cache_entry(tmp_path):
    hull = engine.example_hull("modified-wigley")
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=[0.6, 0.8, 1.0, 1.2, 1.6, 2.0])
    calls = []

    def progress(p):
        calls.append(p)
        return not p.stage.endswith("solved")  # cancel right after the first frequency comes back

    with pytest.raises(engine.Cancelled):
        engine.solve_3d(hull, cond, panels=SMALL, cache_dir=tmp_path, progress=progress)
    assert calls[-1].done == 1
    assert files(tmp_path) == []  # not even a temporary file


def test_the_result_has_the_strip_results_labelled_form_and_same_mass_and_restoring(tmp_path):
    hull = engine.example_hull("modified-wigley")
    r = engine.solve_3d(hull, COND, panels=SMALL, cache_dir=tmp_path, process=False)
    s = engine.solve_strip(hull, COND)
    assert r.shape == s.shape and r.added_mass.shape == s.added_mass.shape and r.rao().shape == s.rao().shape
    np.testing.assert_array_equal(r.restoring, s.restoring)  # the strip side's own
    ds, dss = r.to_xarray(), s.to_xarray(steady=False)
    for name in ("added_mass", "damping", "froude_krylov", "exciting", "rao"):
        assert ds[name].dims == dss[name].dims and ds[name].attrs == dss[name].attrs, name
    assert list(ds["exciting_method"].values) == ["exact"]
    # the strip's rule: sway, roll and yaw are 0 by symmetry in head seas
    assert np.all(r.rao()[0, 0][:, [1, 3, 5]] == 0)
    with pytest.raises(engine.InputError):
        r.exciting("nsm")


def test_forward_speed_is_refused_naming_the_field(tmp_path):
    with pytest.raises(engine.InputError) as e:
        engine.solve_3d(engine.example_hull("box"), engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=1),
                        panels=SMALL, cache_dir=tmp_path)
    assert e.value.problems[0].field == "froude"


def test_roll_damping_ratio_adds_to_b44_as_on_the_strip_side(tmp_path):
    hull = engine.example_hull("modified-wigley")
    cond = engine.Conditions(froude=0.0, headings_deg=90.0, wavelength_ratios=[1.0])
    plain = engine.solve_3d(hull, cond, panels=SMALL, cache_dir=tmp_path, process=False)
    damped = engine.solve_3d(hull, cond, panels=SMALL, cache_dir=tmp_path, process=False,
                             options=engine.StripOptions(roll_damping_ratio=0.1))
    assert damped.info["cached"]  # the motions are re-solved from the cached coefficients
    a44, M44, c44 = plain.added_mass[0, 0, 0, 3, 3], plain.mass_matrix[3, 3], plain.restoring[3, 3]
    extra = 2 * 0.1 * np.sqrt(c44 * (M44 + a44))  # engine/strip/motions.py roll_damping
    assert damped.damping[0, 0, 0, 3, 3] == pytest.approx(plain.damping[0, 0, 0, 3, 3] + extra, rel=1e-12)


def test_zero_speed_added_resistance_from_the_far_field_is_positive_and_vanishes_in_long_waves(tmp_path):
    # THEORY.md identities: the free ship's added resistance → 0 in long waves; head seas push it aft
    # (positive, opposing forward motion); the strip's far field at U = 0 has the same order (same peak λ/L)
    hull = engine.example_hull("modified-wigley")
    wl = [0.5, 0.8, 1.0, 1.2, 3.0]
    cond = engine.Conditions(froude=0.0, headings_deg=180.0, wavelength_ratios=wl)
    r = engine.solve_3d(hull, cond, panels=MeshSpec(20, 6, 2), cache_dir=tmp_path, process=False).added_resistance()[0, 0]
    s = engine.solve_strip(hull, cond).added_resistance()[0, 0]
    assert np.all(r[:4] > 0)
    assert abs(r[-1]) < 0.02 * r.max()
    assert np.argmax(r) == np.argmax(s)
    assert 0.3 < r.max() / s.max() < 3  # same order; the two far fields differ (docs/3d.md)
