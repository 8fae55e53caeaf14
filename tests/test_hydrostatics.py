"""Hydrostatics and mass properties, and validation of offset tables listing every problem."""

import math

import numpy as np
import pytest

from seasheet import engine


def test_mass_properties_from_any_one_vertical_position():
    base = engine.wigley_hull(2.0, 0.3, 0.125, OG=0.0404)
    hs = base.hydrostatics()
    P = base.particulars
    # GM = KB + BM − KG, GM_L = KB + BM_L − KG (z down: KB = d − OB)
    assert P.GM == pytest.approx(hs.kb + hs.bm - P.KG, rel=1e-12)
    assert P.GML == pytest.approx(hs.kb + hs.bml - P.KG, rel=1e-12)
    for kw in ({"KG": P.KG}, {"GM": P.GM}, {"OG": P.OG}):
        other = engine.wigley_hull(2.0, 0.3, 0.125, **kw).particulars
        assert (other.KG, other.OG, other.GM, other.GML) == pytest.approx((P.KG, P.OG, P.GM, P.GML), rel=1e-12)
    with pytest.raises(engine.InputError) as ei:
        engine.wigley_hull(2.0, 0.3, 0.125, OG=0.04, GM=0.1)
    (prob,) = ei.value.problems
    assert "OG" in prob.field and "GM" in prob.field
    h2 = base.with_mass(GM=0.02, kxx=0.1)
    assert h2.particulars.GM == pytest.approx(0.02) and h2.particulars.kxx == 0.1
    assert h2.particulars.kyy == P.kyy
    assert h2.hydrostatics().as_dict()["GM"] == pytest.approx(0.02)


def test_hydrostatics_record_fields():
    d = engine.example_hull("modified-wigley").hydrostatics().as_dict()
    for k in ("volume", "waterplane_area", "lcb", "lcf", "kb", "bm", "bml", "Cb", "Cw", "Cm", "Cp", "GM", "GML"):
        assert isinstance(d[k], float) and math.isfinite(d[k])
    assert d["mass"] == pytest.approx(d["rho"] * d["volume"])


def test_defaults_are_noted():
    h = engine.wigley_hull(2.0, 0.3, 0.125)
    assert any(n.startswith("GM not given") for n in h.notes)
    assert any(n.startswith("kxx not given") for n in h.notes)
    assert not any("not given" in n for n in engine.example_hull("modified-wigley").notes)


def _csv(tmp_path, text, name="t.csv"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def test_offsets_validation_lists_every_problem(tmp_path):
    text = "\n".join([
        "x_m,y_m,z_m,station",
        "0,0,0,1", "0,1,0.5,1", "0,1,2,1",        # fine
        "0,0.5,0,2", "0,1,2,2",                   # open, and at the same x as station 1
        "5,nan,0,3", "5,1,1,3",                   # NaN
        "10,0,0,4", "10,-1,1,4", "10,1,2,4",      # negative half-breadth
        "12,0,0,5", "12,1,0.5,5",                 # ends below the draught
        "14,0,0,6", "14,2,1,6", "14,0,1.5,6", "14,2,0.5,6", "14,2,3,6",  # crossing
    ])
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, text), draft=1.0, L=20.0)
    fields = [p.field for p in ei.value.problems]
    assert "station 2: keel" in fields
    assert "station 3: point 0" in fields
    assert "station 4: y" in fields
    assert "station 1, station 2: x" in fields
    assert "station 5: draft" in fields
    assert "station 6" in fields
    assert all(p.allowed for p in ei.value.problems)


def test_interior_dry_section_and_bad_keywords(tmp_path):
    rows = ["x_m,y_m,z_m,station"]
    for st, x, keel in ((1, -10, 0.0), (2, 0, 3.0), (3, 10, 0.0)):
        rows += [f"{x},0,{keel},{st}", f"{x},1,{keel + 0.5},{st}", f"{x},1,5,{st}"]
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, "\n".join(rows)), draft=2.0, L=20.0)
    assert [p.field for p in ei.value.problems] == ["station 2: draft"]
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, "\n".join(rows)), draft=2.0, L=20.0, x_positive="up", x_origin="keel")
    assert {"x_positive", "x_origin"} == {p.field for p in ei.value.problems}
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, "\n".join(rows)), draft=-1.0, L=0.0, kxx=-1.0)
    assert {"draft", "L"} <= {p.field for p in ei.value.problems}
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(tmp_path / "nope.csv")
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, "a,b\n1,2", name="t.txt"))


def test_grid_validation(tmp_path):
    text = "\n".join(["x, 0, 1, 1, 2", "0, 1, 1, 1, 1"])  # repeated waterline
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, text), draft=1.5, L=10.0)
    assert ei.value.problems[0].field == "header"
    text = "\n".join(["x, 0, 1, 2", "-5, 1, , 1", "0, 1, 1, 1", "5, 1, 1", "x5, 1, 1, 1"])
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_csv(tmp_path, text), draft=1.5, L=10.0)
    fields = [p.field for p in ei.value.problems]
    # an inner blank, the trailing blank at x = 5 is fine but ends below the draught, a bad x
    assert fields == ["row 2: z=1", "row 5: x", "station x=5: draft"]


def test_zero_breadth_end_stations_are_valid(tmp_path):
    text = "\n".join(["x, 0, 1, 2", "-5, 0, 0, 0", "0, 1, 1, 1", "5, 0, 0, 0"])
    h = engine.load_hull(_csv(tmp_path, text), draft=1.5, L=10.0, n_sections=10)
    ps = h.panels(6)
    assert ps.degenerate[0] and ps.degenerate[-1] and not ps.degenerate[1:-1].any()
    # rectangular sections scaled by the waterline breadth: ∇ = A_W·d, so Cb = Cw, and Cm = 1
    hs = h.hydrostatics()
    assert hs.Cb == pytest.approx(hs.Cw, rel=1e-9) and hs.Cm == pytest.approx(1.0)
    # PCHIP through (0, 1, 0): Hermite cubics with end slope 2 (scipy's end rule), 0 at the peak: 1/2 + 2/12
    assert hs.Cw == pytest.approx(2 / 3, rel=1e-6)
    assert np.all(np.isfinite(ps.nx))
