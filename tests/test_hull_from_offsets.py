"""Hull.from_offsets: a hull from offsets in memory is the hull load_hull reads from the same table."""

import dataclasses
import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.hull.offsets import s175_path


def _file_points(path):
    """(station, x, y, z) rows of a points-layout CSV, read here with the csv module (not the engine)."""
    import csv

    lines = [ln for ln in path.read_text(encoding="utf-8").splitlines() if ln.strip() and not ln.startswith("#")]
    rows = list(csv.reader(lines))
    assert rows[0] == ["station", "x_m", "y_m", "z_m"]
    return [(r[0], float(r[1]), float(r[2]), float(r[3])) for r in rows[1:]]


def _sections(points):
    """Per station (label, x, [y], [z]) in the file's order of points."""
    out = []
    for st, x, y, z in points:
        if not out or out[-1][0] != st:
            out.append((st, x, [], []))
        out[-1][2].append(y)
        out[-1][3].append(z)
    return out


def _assert_same_hull(a, b):
    ha, hb = a.hydrostatics(), b.hydrostatics()
    for f in dataclasses.fields(ha):
        va, vb = getattr(ha, f.name), getattr(hb, f.name)
        assert va == vb or (isinstance(va, float) and math.isnan(va) and math.isnan(vb)), f.name  # to the last bit
    assert a.particulars == b.particulars
    pa, pb = a.panels(20), b.panels(20)
    for k in ("x", "y", "z", "nx"):
        np.testing.assert_array_equal(getattr(pa, k), getattr(pb, k))


def test_s175_sections_in_memory_equal_the_file():
    # source: resources/s175_offsets.csv (MSS ShipX S-175, x positive aft, Lpp 175 m, T 9.5 m in its header)
    mass = dict(KG=9.55, kxx=8.331, kyy=42.0, kzz=42.0, rho=1025.0)
    from_file = engine.load_hull(s175_path(), draft=9.5, x_positive="aft", **mass)
    secs = _sections(_file_points(s175_path()))
    assert len(secs) > 20
    in_memory = engine.Hull.from_offsets(secs, draft=9.5, L=175.0, x_positive="aft", name="s175_offsets", **mass)
    _assert_same_hull(in_memory, from_file)
    # unlabelled (x, y, z) sections give the same hull
    plain = engine.Hull.from_offsets([(x, y, z) for _s, x, y, z in secs], draft=9.5, L=175.0, x_positive="aft", **mass)
    _assert_same_hull(plain, from_file)


def test_grid_in_memory_equals_the_grid_file(tmp_path):
    # a stations × waterlines table with a flat bottom, a rising keel (leading zero) and a blank above the data
    x = np.array([-5.0, -2.5, 0.0, 2.5, 5.0])
    z = np.array([0.0, 0.5, 1.0, 1.5])
    y = np.array([[0.0, 0.2, 0.5, np.nan], [0.8, 0.9, 1.0, 1.0], [1.0, 1.0, 1.0, 1.0],
                  [0.8, 0.9, 1.0, 1.0], [0.0, 0.0, 0.3, 0.6]])
    path = tmp_path / "grid.csv"
    lines = ["x," + ",".join(repr(float(v)) for v in z)]
    lines += [repr(float(xi)) + "," + ",".join("" if np.isnan(v) else repr(float(v)) for v in yi) for xi, yi in zip(x, y)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    from_file = engine.load_hull(path, draft=0.9, KG=0.8, n_sections=20)
    in_memory = engine.Hull.from_offsets(grid=(x, z, y), draft=0.9, KG=0.8, n_sections=20)
    _assert_same_hull(in_memory, from_file)


def test_bad_offsets_in_memory_name_every_problem():
    with pytest.raises(engine.InputError) as exc:
        engine.Hull.from_offsets([(0.0, [0.0, 1.0], [0.0, 1.0, 2.0]), ("b", "x", [0.0], [0.0])], draft=-1.0)
    fields = {p.field for p in exc.value.problems}
    assert "sections[1]" in fields  # x not a number
    assert "draft" in fields  # and the draught, in the same error
    with pytest.raises(engine.InputError, match="either sections"):
        engine.Hull.from_offsets(draft=1.0)
