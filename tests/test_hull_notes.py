"""Notes a designer must see on a Hull (issue 2 item 4): instability, trim, overridden file values.

GM and LCB below are the engine's own hydrostatics; the checks are about which note appears, so the
only thresholds are the documented ones (GM < 0, |LCG − LCB| > 0.1 % of L).
"""

from __future__ import annotations

import pytest

from seasheet import engine
from seasheet.engine.hull.hull import LCG_LCB_TOL


def _has(hull, text):
    return any(text in n for n in hull.notes)


def test_negative_gm_is_noted_from_every_builder(tmp_path):
    # modified Wigley (seed 001 Fig. 5 dimensions): KB + BM ≈ 0.118 m, so KG 0.2 m gives GM < 0
    w = engine.wigley_hull(2.0, 0.3, 0.125, KG=0.2)
    assert w.particulars.GM < 0 and _has(w, "unstable in roll")
    assert not _has(engine.wigley_hull(2.0, 0.3, 0.125, KG=0.05), "unstable in roll")
    assert not any(_has(engine.example_hull(n), "unstable") for n in engine.example_hulls())
    # offsets table: the S-175 file (KB + BM ≈ 10.6 m, source: shared/data/README.md) with KG 12 m
    s = engine.load_hull(engine.hull.offsets.s175_path(), x_positive="aft", draft=9.5, KG=12.0)
    assert s.particulars.GM < 0 and _has(s, "unstable in roll")
    # particulars-only synthesis
    p = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.75, KG=12.0, kxx=5.25, kyy=25.0, kzz=25.0)
    h = engine.hull_from_particulars(p, n_sections=12)
    assert h.particulars.GM < 0 and _has(h, "unstable in roll")
    # a project file holding an unstable hull
    path = tmp_path / "unstable.json"
    engine.save_project(engine.Project(hull=w, conditions=engine.Conditions()), path)
    assert _has(engine.load_hull(path), "unstable in roll")
    # and with_mass recomputes the note rather than carrying it
    assert not _has(w.with_mass(KG=0.05), "unstable in roll")


def test_lcg_off_lcb_is_noted_with_level_trim_assumed():
    L = 2.0
    on = engine.wigley_hull(L, 0.3, 0.125, LCG=0.5 * LCG_LCB_TOL * L)  # within tolerance: LCB = 0 by symmetry
    assert not _has(on, "trim equilibrium")
    off = engine.wigley_hull(L, 0.3, 0.125, LCG=0.05)
    assert _has(off, "not in trim equilibrium") and _has(off, "level trim")
    assert not _has(off.with_mass(LCG=0.0), "trim equilibrium")
    # S-175: LCB ≈ −2.58 m (source: shared/data/README.md, 2.55 m aft); LCG at midship is 1.5 % of L off
    s = engine.load_hull(engine.hull.offsets.s175_path(), x_positive="aft", draft=9.5, KG=9.55, LCG=0.0)
    assert _has(s, "not in trim equilibrium")
    assert not _has(engine.example_hull("s175"), "trim equilibrium")  # LCG = LCB there
    # particulars: LCF = xf + LCG and the synthesis puts LCB = LCF, so xf ≠ 0 is out of trim, xf = 0 is not
    base = dict(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.75, KG=6.0, kxx=5.25, kyy=25.0, kzz=25.0)
    assert _has(engine.hull_from_particulars(engine.Particulars(**base, xf=2.0), n_sections=12), "trim equilibrium")
    assert not _has(engine.hull_from_particulars(engine.Particulars(**base, xf=0.0, LCG=-2.0), n_sections=12),
                    "trim equilibrium")


def test_load_hull_keyword_overriding_the_project_file_is_noted(tmp_path):
    path = engine.hull.offsets.RESOURCES / "modified-wigley.json"
    stored = engine.load_hull(path)
    assert not _has(stored, "overrides")
    h = engine.load_hull(path, GM=0.1)
    assert h.particulars.GM == pytest.approx(0.1, rel=1e-12)
    note = [n for n in h.notes if "overrides" in n]
    assert len(note) == 1 and "GM" in note[0] and "modified-wigley.json" in note[0]
    h = engine.load_hull(path, LCG=0.0, kxx=stored.particulars.kxx)  # the same values: nothing replaced
    assert not _has(h, "overrides")
    h = engine.load_hull(path, rho=1025.0, kyy=0.5)
    assert sum("overrides" in n for n in h.notes) == 2
    # offsets: a draft that differs from the file's header T= is an override too
    csv = engine.hull.offsets.s175_path()
    assert _has(engine.load_hull(csv, x_positive="aft", draft=9.0, KG=9.0), "overrides the file's T=")
    assert not _has(engine.load_hull(csv, x_positive="aft", draft=9.5, KG=9.0), "overrides")


def test_with_mass_keeps_the_notes_of_defaults_it_does_not_replace():
    # a default carried over unchanged (kxx = 0.35 B, GM = 0.05 B, API.md) is still an assumption
    h = engine.wigley_hull(2.0, 0.3, 0.125)
    assert _has(h, "kxx not given") and _has(h, "GM not given")
    moved = h.with_mass(LCG=0.0)
    assert _has(moved, "kxx not given") and _has(moved, "GM not given") and _has(moved, "kzz not given")
    given = h.with_mass(kxx=0.1, GM=0.02)
    assert not _has(given, "kxx not given") and not _has(given, "GM not given") and _has(given, "kyy not given")
