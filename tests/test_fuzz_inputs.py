"""Property tests: random and malformed tables, files and particulars never raise anything but a
named engine.InputError (issue 2 item 8). Bounded: ~100 examples each, no deadline."""

import json
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from seasheet.engine.model import Particulars

from seasheet import engine

SETTINGS = settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])

_cell = st.one_of(
    st.floats(min_value=-5, max_value=20, allow_nan=False),
    st.sampled_from(["", "nan", "inf", "-1", "abc", "1e400", " 2.5 "]),
    st.integers(min_value=-3, max_value=12),
)


def _check_outcome(call):
    try:
        hull = call()
    except engine.InputError as exc:
        assert exc.problems, "an InputError must list its problems"
        for p in exc.problems:
            assert isinstance(p.field, str) and p.field
            assert isinstance(p.allowed, str) and p.allowed
        return None
    hs = hull.hydrostatics()
    assert math.isfinite(hs.volume) and hs.volume > 0
    ps = hull.panels(8)
    assert np.all(np.isfinite(ps.y)) and np.all(np.isfinite(ps.z)) and np.all(np.isfinite(ps.nx))
    assert np.all(np.abs(ps.nx) <= 1.0 + 1e-12)
    return hull


def _write(tmp_path, name, rows):
    text = "\n".join(",".join(str(c) for c in r) for r in rows)
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


@SETTINGS
@given(header=st.lists(_cell, min_size=1, max_size=6), body=st.lists(st.lists(_cell, max_size=7), max_size=8),
       draft=st.one_of(st.none(), st.just(math.nan), st.floats(min_value=-1, max_value=15)))
def test_random_grid_tables(tmp_path, header, body, draft):
    path = _write(tmp_path, "g.csv", [["x"] + header] + body)
    _check_outcome(lambda: engine.load_hull(path, draft=draft, L=10.0))


@SETTINGS
@given(points=st.lists(st.tuples(st.sampled_from([1, 2, 3, 4]), st.sampled_from([-4.0, 0.0, 3.0, 3.0, float("nan")]),
                                 _cell, _cell), max_size=24),
       draft=st.floats(min_value=0.1, max_value=8))
def test_random_points_tables(tmp_path, points, draft):
    rows = [["station", "x_m", "y_m", "z_m"]] + [list(p) for p in points]
    path = _write(tmp_path, "p.csv", rows)
    _check_outcome(lambda: engine.load_hull(path, draft=draft, x_positive="aft"))


@SETTINGS
@given(st.data())
def test_mutated_project_files(tmp_path, data):
    base = engine.example_hull(data.draw(st.sampled_from(["modified-wigley", "box"])))
    doc = engine.Project(base).to_dict()
    # replace one leaf anywhere in the document by a random value, or cut the text
    leaves = []

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, path + [k])
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, path + [i])
        leaves.append(path)

    walk(doc, [])
    where = data.draw(st.sampled_from(leaves))
    value = data.draw(st.one_of(st.none(), st.booleans(), st.integers(-5, 5), st.floats(allow_nan=False, allow_infinity=False),
                                st.text(max_size=5), st.lists(st.integers(), max_size=3), st.just({})))
    if where:
        node = doc
        for k in where[:-1]:
            node = node[k]
        node[where[-1]] = value
    text = json.dumps(doc)
    if data.draw(st.booleans()):
        text = text[: data.draw(st.integers(0, len(text)))]
    path = tmp_path / "m.json"
    path.write_text(text, encoding="utf-8")
    _check_outcome(lambda: engine.load_hull(path))


@SETTINGS
@given(st.binary(max_size=200))
def test_random_bytes_as_files(tmp_path, blob):
    for suffix in (".json", ".csv", ".xlsx"):
        path = tmp_path / f"b{suffix}"
        path.write_bytes(blob)
        _check_outcome(lambda: engine.load_hull(path, draft=1.0))


_num = st.one_of(st.floats(min_value=-10, max_value=300), st.sampled_from([0.0, math.nan, math.inf, -math.inf]))


@SETTINGS
@given(L=_num, B=_num, d=_num, Cb=st.floats(-0.2, 1.3), Cw=st.floats(-0.2, 1.3), xf=st.floats(-30, 30),
       KG=st.one_of(st.just(math.nan), st.floats(-5, 20)))
def test_random_particulars(L, B, d, Cb, Cw, xf, KG):
    _check_outcome(lambda: engine.hull_from_particulars(Particulars(L=L, B=B, d=d, Cb=Cb, Cw=Cw, xf=xf, KG=KG)))


@SETTINGS
@given(L=_num, B=_num, d=_num, c2=st.floats(-1, 3), alpha=st.floats(-1, 3), n=st.integers(-2, 80))
def test_random_wigley_arguments(L, B, d, c2, alpha, n):
    _check_outcome(lambda: engine.wigley_hull(L, B, d, c2=c2, alpha=alpha, n_sections=n))


def test_fuzz_helpers_see_a_valid_hull(tmp_path):
    # the harness itself accepts a good table (so the properties above can fail)
    rows = [["x", 0.0, 1.0, 2.0]] + [[x, 1.0, 1.0, 1.0] for x in (-5.0, 0.0, 5.0)]
    assert _check_outcome(lambda: engine.load_hull(_write(tmp_path, "ok.csv", rows), draft=1.5, L=10.0)) is not None
    with pytest.raises(AssertionError):
        _check_outcome(lambda: (_ for _ in ()).throw(engine.InputError([])))


@SETTINGS
@given(st.data())
def test_perturbed_valid_tables(tmp_path, data):
    # a valid Wigley-like grid with a few cells replaced: outcomes are a mix of hulls and named errors
    zs = [0.0, 0.25, 0.5, 0.75, 1.0, 1.25]
    rows = [["x_m"] + zs]
    for x in np.linspace(-5.0, 5.0, 9):
        rows.append([float(x)] + [round(1.0 * (1 - (x / 5) ** 2) * (1 - max(0.0, 1.0 - z) ** 2), 6) for z in zs])
    for _ in range(data.draw(st.integers(0, 3))):
        r = data.draw(st.integers(0, len(rows) - 1))
        c = data.draw(st.integers(0, len(rows[r]) - 1))
        rows[r][c] = data.draw(_cell)
    if data.draw(st.booleans()):
        rows.insert(data.draw(st.integers(1, len(rows))), list(data.draw(st.sampled_from(rows[1:]))))
    path = _write(tmp_path, "v.csv", rows)
    _check_outcome(lambda: engine.load_hull(path, draft=data.draw(st.sampled_from([0.5, 1.0, 1.25, 2.0])), L=10.0))
