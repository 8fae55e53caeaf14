"""Offset tables: the S-175 file against its README, and tables written from known hulls read back."""

import numpy as np
import pytest
from scipy.integrate import simpson

from seasheet import engine


def _wigley_rows(n_x=41, n_z=31, T=0.125, top=0.15):
    """Grid rows (stations × waterlines, z above base) of the modified Wigley at draught T."""
    w = engine.wigley_hull(2.0, 0.3, T).shape
    xs, zs = np.linspace(-1.0, 1.0, n_x), np.linspace(0.0, top, n_z)
    zeta = np.clip((T - zs) / T, 0.0, None)
    rows = [["x_m"] + [float(z) for z in zs]]
    for x in xs:
        rows.append([float(x)] + [float(0.15 * e) for e in w.eta(x, zeta)])
    return rows


def _write_csv(path, rows, header_lines=()):
    lines = [f"# {h}" for h in header_lines] + [",".join(repr(c) if isinstance(c, float) else str(c) for c in r) for r in rows]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _write_xlsx(path, rows, header_lines=()):
    openpyxl = pytest.importorskip("openpyxl")
    wb = openpyxl.Workbook()
    ws = wb.active
    for h in header_lines:
        ws.append([f"# {h}"])
    for r in rows:
        ws.append(r)
    wb.save(path)
    return path


def test_s175_matches_its_readme(s175_path):
    h = engine.load_hull(s175_path, draft=9.5, x_positive="aft", KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0)
    hs = h.hydrostatics()
    L = 175.0
    # source: shared/data/README.md (trapezoidal integration of these offsets; ShipX input.hyd)
    assert hs.L == L and hs.d == 9.5 and hs.B == pytest.approx(25.4, rel=1e-6)
    assert hs.volume == pytest.approx(24015.0, rel=5e-3)
    assert hs.Cb == pytest.approx(0.569, rel=5e-3)
    assert hs.Cw == pytest.approx(0.709, rel=5e-3)
    assert hs.Cm == pytest.approx(0.966, rel=5e-3)
    assert hs.lcb == pytest.approx(-2.55, abs=1e-3 * L)  # 2.55 m aft of midship
    assert hs.kb == pytest.approx(5.21, rel=1e-2)
    assert hs.bm == pytest.approx(5.34, rel=1e-2)
    # source: shared/data/README.md "KG 9.55 m (GM about 0.99 m)"
    assert h.particulars.GM == pytest.approx(0.99, abs=0.01)
    assert any("transom" in n for n in h.notes)


def test_s175_example_and_panels():
    h = engine.example_hull("s175")
    P = h.particulars
    assert (P.KG, P.kxx, P.kyy, P.kzz, h.rho) == (9.55, 8.331, 42.0, 42.0, 1025.0)
    assert P.LCG == pytest.approx(h.hydrostatics().lcb)  # level trim
    assert P.xf == pytest.approx(h.hydrostatics().lcf - P.LCG)
    ps = h.panels(20, "cosine")
    assert ps.n_sections == h.n_sections + 1 and np.all(np.diff(ps.x) > 0)
    assert ps.x[0] == pytest.approx(-89.1625) and ps.x[-1] == pytest.approx(87.5)  # station 1 (transom) .. FP
    np.testing.assert_allclose(ps.z[:, -1], 0.0)
    assert np.all(np.isfinite(ps.nx)) and not ps.degenerate.any()
    # the interpolated sections integrate back to the volume (the chord error of 20 panels is < 0.3 %)
    assert simpson(ps.area, x=ps.x) == pytest.approx(h.hydrostatics().volume, rel=5e-3)
    # outward normals: aft body n_x < 0 along the waterline, fore body (excluding the bulb) n_x > 0
    wl = ps.nx[:, -1]
    assert np.all(wl[(ps.x < -50) & (ps.x > -85)] < 0) and np.all(wl[(ps.x > 30) & (ps.x < 80)] > 0)


@pytest.mark.parametrize("writer", [_write_csv, _write_xlsx])
def test_wigley_grid_table_reproduces_the_analytic_hull(tmp_path, writer):
    path = writer(tmp_path / ("w.csv" if writer is _write_csv else "w.xlsx"), _wigley_rows(), ["Lpp=2.0 T=0.125"])
    h = engine.load_hull(path, n_sections=60)
    ref = engine.wigley_hull(2.0, 0.3, 0.125)
    hs, hr = h.hydrostatics(), ref.hydrostatics()
    # 31 waterlines 5 mm apart: the chords of the tabulated contour lose ~0.1 % of the volume
    assert hs.Cb == pytest.approx(hr.Cb, rel=2e-3)
    assert hs.Cw == pytest.approx(hr.Cw, rel=1e-4)
    assert hs.ob == pytest.approx(hr.ob, rel=3e-3)
    assert hs.bm == pytest.approx(hr.bm, rel=3e-3)
    assert hs.bml == pytest.approx(hr.bml, rel=3e-3)
    # n_x from the surface fit between sections vs the analytic (246)
    P, Pa = h.panels(30), ref.panels(30)
    np.testing.assert_allclose(P.x, Pa.x)
    assert np.abs(P.nx - Pa.nx)[1:-1].max() < 0.01  # fit over 0.05 m station spacing; |n_x| reaches 0.25
    assert np.abs(P.y - Pa.y).max() < 1e-3 * 0.3


def test_x_direction_and_origin(tmp_path):
    rows = _wigley_rows()
    aft = [rows[0]] + [[-r[0]] + r[1:] for r in rows[:0:-1]]  # x positive aft, listed bow first
    ap = [rows[0]] + [[r[0] + 1.0] + r[1:] for r in rows[1:]]  # x from the AP, forward
    h0 = engine.load_hull(_write_csv(tmp_path / "a.csv", rows), draft=0.125, L=2.0)
    h1 = engine.load_hull(_write_csv(tmp_path / "b.csv", aft), draft=0.125, L=2.0, x_positive="aft")
    h2 = engine.load_hull(_write_csv(tmp_path / "c.csv", ap), draft=0.125, L=2.0, x_origin="ap")
    for h in (h1, h2):
        np.testing.assert_allclose(h.panels(10).nx, h0.panels(10).nx, atol=1e-12)
        assert h.hydrostatics().volume == pytest.approx(h0.hydrostatics().volume, rel=1e-12)


def test_box_grid_closes_the_flat_bottom(tmp_path):
    rows = [["x", 0.0, 1.0, 2.0]] + [[x, 1.0, 1.0, 1.0] for x in (-5.0, 0.0, 5.0)]
    h = engine.load_hull(_write_csv(tmp_path / "box.csv", rows), draft=1.5, L=10.0)
    hs = h.hydrostatics()
    # closed forms of a 10 × 2 × 1.5 box: KB = d/2, BM = B²/(12 d)
    assert (hs.volume, hs.Cb, hs.Cm, hs.kb, hs.bm) == pytest.approx((30.0, 1.0, 1.0, 0.75, 4 / 18))


def test_dry_end_stations_end_the_hull_at_the_keel_crossing(tmp_path):
    # a hull whose keel rises linearly at the bow: z_keel = 0 at x ≤ 0, 2 m at x = 10
    rows = [["x_m", "y_m", "z_m", "station"]]
    for st, x, keel in ((1, -10.0, 0.0), (2, 0.0, 0.0), (3, 5.0, 1.0), (4, 10.0, 2.0)):
        rows += [[x, 0.0, keel, st], [x, 2.0, keel + 0.01, st], [x, 2.0, 3.0, st]]
    h = engine.load_hull(_write_csv(tmp_path / "k.csv", rows), draft=1.5, L=20.0)
    ps = h.panels(8)
    assert ps.x[-1] == pytest.approx(7.5)  # between stations 3 (keel 1 m) and 4 (keel 2 m)
    assert ps.degenerate[-1] and not ps.degenerate[:-1].any()
    assert any("dry" in n for n in h.notes)


def test_header_metadata_and_missing_draft(tmp_path, s175_path):
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(_write_csv(tmp_path / "n.csv", _wigley_rows()))
    assert "draft" in {p.field for p in ei.value.problems}
    # the S-175 header carries Lpp and T
    h = engine.load_hull(s175_path, x_positive="aft")
    assert (h.particulars.L, h.particulars.d) == (175.0, 9.5)
    h_fwd = engine.load_hull(s175_path)  # the wrong direction is loaded but flagged
    assert any("positive aft" in n for n in h_fwd.notes)


def test_resources_tables(s175_path):
    from pathlib import Path

    res = Path(__file__).resolve().parents[1] / "resources"
    # the shipped S-175 table is the shared data file, source header included
    assert (res / "s175_offsets.csv").read_bytes() == s175_path.read_bytes()
    h = engine.load_hull(res / "wigley_grid.csv")  # Lpp and T from its header
    ref = engine.wigley_hull(2.0, 0.3, 0.125).hydrostatics()
    hs = h.hydrostatics()
    assert hs.Cw == pytest.approx(ref.Cw, rel=1e-3)
    assert hs.Cb == pytest.approx(ref.Cb, rel=1.5e-2)  # 11 waterlines 15 mm apart: chords lose ~1 %


def test_damaged_workbook_is_a_named_error(tmp_path):
    import zipfile

    good = _write_xlsx(tmp_path / "a.xlsx", _wigley_rows(n_x=5, n_z=5))
    bad = tmp_path / "b.xlsx"
    with zipfile.ZipFile(good) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            zout.writestr(item, data[: len(data) // 2] if item.filename.endswith("sheet1.xml") else data)
    with pytest.raises(engine.InputError) as ei:
        engine.load_hull(bad, draft=0.125, L=2.0)
    assert ei.value.problems[0].field == "file"


def test_rising_keel_bottom_normal(tmp_path):
    # a flat bottom whose depth falls by 0.2 m per m toward the bow: outward normal ∝ (0.2, 0, 1)
    rows = [["x_m", "y_m", "z_m", "station"]]
    for st, x, keel in ((1, -10.0, 0.0), (2, -5.0, 0.0), (3, 0.0, 0.0), (4, 2.5, 0.5), (5, 5.0, 1.0),
                        (6, 7.5, 1.5), (7, 10.0, 2.0)):
        rows += [[x, 0.0, keel, st], [x, 2.0, keel, st], [x, 2.0, 3.0, st]]
    h = engine.load_hull(_write_csv(tmp_path / "k.csv", rows), draft=2.5, L=20.0, n_sections=20)
    ps = h.panels(10)
    i = int(np.argmin(np.abs(ps.x - 4.0)))
    bottom = np.isclose(ps.z[i, 1:], ps.z[i, 0], rtol=0, atol=1e-12)  # panels with both nodes on the bottom
    assert bottom.sum() >= 3
    np.testing.assert_allclose(ps.nx[i][bottom], 0.2 / np.sqrt(1.04), rtol=1e-9)
    np.testing.assert_allclose(ps.nx[i][-4:], 0.0, atol=1e-12)  # wall sides parallel to x
    j = int(np.argmin(np.abs(ps.x + 5.0)))
    np.testing.assert_allclose(ps.nx[j], 0.0, atol=1e-12)  # parallel middle body


def test_s175_points_layout_from_xlsx(tmp_path, s175_path):
    import csv

    lines = s175_path.read_text(encoding="utf-8").splitlines()
    header = [ln[1:].strip() for ln in lines if ln.startswith("#")]
    rows = [[float(c) if i else int(c) for i, c in enumerate(r)] if k else r
            for k, r in enumerate(csv.reader(ln for ln in lines if not ln.startswith("#")))]
    path = _write_xlsx(tmp_path / "s175.xlsx", rows, header)
    a = engine.load_hull(path, x_positive="aft").hydrostatics()
    b = engine.load_hull(s175_path, x_positive="aft").hydrostatics()
    assert a.as_dict() == pytest.approx(b.as_dict(), rel=1e-6)  # the CSV stores 8-9 significant figures


def test_a_reversed_s175_is_flagged_and_the_right_way_round_is_not():
    # issue 12 item 9: resources/s175_offsets.csv is positive aft (its header; shared/data/README.md: station 24
    # the FP with the bulbous bow, station 1 aft of the AP). Read forward, the bulb lands at the stern.
    from pathlib import Path

    from seasheet.engine.hull.offsets import REVERSED_NOTE_START, reversed_note

    path = Path(__file__).resolve().parents[1] / "resources" / "s175_offsets.csv"
    wrong = engine.load_hull(path)  # x_positive='forward'
    note = reversed_note(wrong)
    assert note is not None and note.startswith(REVERSED_NOTE_START) and wrong.notes[0] == note  # first
    assert "bulb-shaped section at the aft end (station 24" in note
    assert "transom-like section at the forward end (station 1" in note
    assert "x_positive='aft'" in note and "--x-positive aft" in note
    # the LCB of the README (2.55 m aft of midship) lands forward when read backwards
    assert f"the LCB is {abs(wrong.hydrostatics().lcb):.3g} m forward of midship" in note
    right = engine.load_hull(path, x_positive="aft")
    assert reversed_note(right) is None
    # the example hulls and the Wigley grid table (closed ends) are not flagged
    for hull in [engine.example_hull(n) for n in engine.example_hulls()] + [
            engine.load_hull(path.parent / "wigley_grid.csv")]:
        assert reversed_note(hull) is None, hull.name
