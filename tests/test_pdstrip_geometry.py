"""PDStrip's geometry file read as offsets: its Wigley example, a one-half (sym) file, malformed files."""

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.hull.pdstrip_geometry import read_pdstrip_geometry


@pytest.fixture(scope="module")
def geomet(shared_dir):
    path = shared_dir / "peers" / "pdstrip" / "wigley" / "geomet.out"
    if not path.is_file():
        pytest.skip("the PDStrip peer's example is not in shared/")
    return path


def test_the_peer_s_wigley_example(geomet):
    # source: the PDStrip peer's SOURCE notes (shared/peers/pdstrip): classic Wigley L 100 m, B 10 m, d 6.25 m, 21 sections at
    # x = −47.5 … 47.5 m, 21 points round each section (both halves: sym = f)
    secs, sym, tg = read_pdstrip_geometry(geomet)
    assert (len(secs), sym, tg) == (21, False, 6.25)
    hull = engine.load_hull(geomet, L=100.0, KG=4.0)
    hs = hull.hydrostatics()
    assert (hs.L, hs.B, hs.d) == pytest.approx((100.0, 10.0, 6.25), rel=1e-4)
    # each section's area: the shoelace of the file's polygon, closed along the waterline (computed here)
    areas = []
    for _, _, y, z in secs:
        areas.append(0.5 * abs(np.sum(y * np.roll(z, -1) - np.roll(y, -1) * z)))
    np.testing.assert_allclose(hull.shape.station_properties()["area"], areas, rtol=1e-9)
    # the polygon is the trapezoid rule on the parabola 1 − ζ² with h = 1/10: Cm = 2/3 − (h²/12)·2 = 0.665;
    # between the end stations ξ = ±0.95 the volume is (L/2)·B·d·0.665·∫(1 − ξ²)dξ (PCHIP on a parabola
    # between stations 0.05 L apart: within 1e-4)
    assert hs.Cm == pytest.approx(0.665, rel=1e-9)
    expect = 50.0 * 10.0 * 6.25 * 0.665 * (1.9 - 2 * 0.95**3 / 3)
    assert hs.volume == pytest.approx(expect, rel=1e-4)
    assert any(n.startswith("PDStrip geometry") for n in hull.notes)


def test_a_one_half_file_reads_as_the_same_hull(tmp_path, geomet):
    secs, _, tg = read_pdstrip_geometry(geomet)
    lines = [f"{len(secs)} t {tg}"]
    for _, x, y, z in secs:
        k = int(np.argmin(z))
        yh, zh = np.abs(y[k:]), z[k:]  # keel (y = 0) to the waterline
        lines.append(f"{x} {yh.size} 0")
        lines.append(" ".join(f"{v:.5f}" for v in yh))
        lines.append(" ".join(f"{v:.5f}" for v in zh))
    half = tmp_path / "half.out"
    half.write_text("\n".join(lines) + "\n")
    a = engine.load_pdstrip_hull(geomet, L=100.0, KG=4.0).hydrostatics()
    b = engine.load_pdstrip_hull(half, L=100.0, KG=4.0).hydrostatics()
    assert (b.volume, b.bm, b.bml, b.kb) == pytest.approx((a.volume, a.bm, a.bml, a.kb), rel=1e-9)


@pytest.mark.parametrize("text, words", [
    ("21 f\n", "first line"),
    ("2 maybe 6.25\n", "sym t or f"),
    ("2 t 6.25\n0.0 3 0\n0 1 2\n0 1 2\n", "section 2"),
    ("2 t 6.25\n0.0 3 1 2\n0 1 2 0 1 2\n", "gaps"),
])
def test_malformed_files_name_the_fault(tmp_path, text, words):
    path = tmp_path / "geomet.out"
    path.write_text(text)
    with pytest.raises(engine.InputError) as exc:
        engine.load_hull(path)
    assert any(words in f"{p.field} {p.allowed}" for p in exc.value.problems), exc.value


def test_a_flat_bottom_full_section_finds_its_keel_on_the_centre_plane(tmp_path):
    # a 10 m × 2 m box, 1 m draught, each section given round from the port waterline (sym = f): the
    # lowest points are the bilge corners, the keel is where the bottom crosses y = 0 (inserted)
    rows = ["2 f 1.0"]
    for x in (-5.0, 5.0):
        rows += [f"{x} 4 0", "-1 -1 1 1", "1 0 0 1"]
    path = tmp_path / "box.out"
    path.write_text("\n".join(rows) + "\n")
    hs = engine.load_pdstrip_hull(path, GM=0.5).hydrostatics()
    assert (hs.volume, hs.waterplane_area, hs.kb) == pytest.approx((20.0, 20.0, 0.5), rel=1e-9)
