"""Property tests: random and malformed tables, files and particulars never raise anything but a
named engine.InputError (issue 2 item 8). Bounded: ~100 examples each, no deadline."""

import json
import math
import re

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from seasheet import engine
from seasheet.engine import limits
from seasheet.engine.model import Particulars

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


# --- hostile file shapes (issue 13): nested JSON, huge numbers, control characters, ragged and
# semicolon CSV, XLSX with formulas and with a stale size header

SMALL = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def _box_doc():
    return engine.Project(engine.example_hull("box")).to_dict()


@SETTINGS
@given(depth=st.integers(1, 3000), opener=st.sampled_from(["[", "{\"a\":"]), where=st.sampled_from(["name", "extra"]))
def test_nested_json_projects(tmp_path, depth, opener, where):
    closer = "]" if opener == "[" else "}"
    text = json.dumps(_box_doc())
    nested = opener * depth + ("1" if opener == "[" else "1") + closer * depth
    text = text.replace('"name": "box"', f'"name": {nested}', 1) if where == "name" else \
        text[:-1] + f', "extra": {nested}' + "}"
    path = tmp_path / "n.json"
    path.write_text(text, encoding="utf-8")
    hull = _check_outcome(lambda: engine.load_hull(path))
    if depth + 1 > limits.MAX_JSON_DEPTH:
        assert hull is None  # refused by the depth limit (the project itself is 5 deep)


@SETTINGS
@given(digits=st.integers(1, 6000), kind=st.sampled_from(["int", "frac", "exp"]),
       leaf=st.sampled_from(['"L": 10.0', '"KG": 0.5', '"n_sections": 40']))
def test_huge_numbers_in_projects(tmp_path, digits, kind, leaf):
    number = {"int": "9" * digits, "frac": "0." + "3" * digits, "exp": "1e" + "9" * min(digits, 400)}[kind]
    text = json.dumps(_box_doc())
    assert leaf.split(":")[0] in text
    key = leaf.split(":")[0]
    text = re.sub(re.escape(key) + r": [-0-9.e]+", f"{key}: {number}", text, count=1)
    path = tmp_path / "h.json"
    path.write_text(text, encoding="utf-8")
    _check_outcome(lambda: engine.load_hull(path))


_control = st.text(alphabet=st.characters(min_codepoint=0, max_codepoint=0x2F), min_size=1, max_size=12)


@SMALL
@given(title=_control, name=_control, prefix=st.sampled_from(["", "=", "+", "-", "@"]))
def test_control_characters_and_formula_prefixes_in_the_workbook(tmp_path, title, name, prefix):
    import dataclasses

    import openpyxl
    from test_report_excel import fake_content

    from seasheet.engine import report

    content = dataclasses.replace(fake_content(n_wl=3)[0], title=prefix + title, hull_name=prefix + name)
    path = report.write_excel(tmp_path / "r.xlsx", content)
    wb = openpyxl.load_workbook(path)
    assert not [c for ws in wb.worksheets for row in ws.iter_rows() for c in row if c.data_type == "f"]
    assert json.loads(report.json_text(content))["title"] == prefix + title  # JSON keeps the text exactly


@SETTINGS
@given(body=st.lists(st.lists(_cell, min_size=0, max_size=9), min_size=1, max_size=8),
       sep=st.sampled_from([",", ";", "\t"]))
# found by Hypothesis: a bulb-like aft section with no waterplane made the reversal note's LCB divide 0 by 0
@example(body=[[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0]], sep=",")
def test_ragged_and_semicolon_csv(tmp_path, body, sep):
    zs = [0.0, 0.5, 1.0, 1.5]
    rows = [["x"] + zs] + body
    path = tmp_path / "r.csv"
    path.write_text("\n".join(sep.join(str(c) for c in r) for r in rows), encoding="utf-8")
    try:
        engine.load_hull(path, draft=1.0, L=10.0)
    except engine.InputError as exc:
        if sep != ",":
            assert "delimiter" in exc.problems[0].allowed  # the first thing said is the delimiter
        else:
            assert all(p.field and p.allowed for p in exc.problems)
    else:
        assert sep == ","


def _s175_xlsx(path, formula_rows=()):
    import openpyxl

    from seasheet.engine.hull.offsets import s175_path

    lines = s175_path().read_text(encoding="utf-8").splitlines()
    wb = openpyxl.Workbook()
    ws = wb.active
    for ln in lines:
        cells = ln.split(",") if not ln.startswith("#") else [ln]
        if cells[0].strip().isdigit():
            cells = [cells[0]] + [float(v) for v in cells[1:]]
            if ws.max_row + 1 in formula_rows:
                cells[2] = f"={cells[2]}+0"
        ws.append(cells)
    wb.save(path)
    return path, ws.max_row


@SMALL
@given(st.data())
def test_xlsx_with_formulas_and_a_stale_dimension(tmp_path, data):
    import io
    import zipfile

    from seasheet.engine.hull.offsets import s175_path

    n_formulas = data.draw(st.integers(0, 3))
    path, n_rows = _s175_xlsx(tmp_path / "s.xlsx")
    rows = set(data.draw(st.lists(st.integers(6, n_rows), min_size=n_formulas, max_size=n_formulas)))
    path, n_rows = _s175_xlsx(tmp_path / "s.xlsx", rows)
    last_row, last_col = data.draw(st.integers(1, n_rows)), data.draw(st.sampled_from("ABCD"))
    out = io.BytesIO()
    with zipfile.ZipFile(path) as zin, zipfile.ZipFile(out, "w") as zout:
        for name in zin.namelist():
            b = zin.read(name)
            if name == "xl/worksheets/sheet1.xml":
                b = re.sub(rb'<dimension ref="[^"]*"', f'<dimension ref="A1:{last_col}{last_row}"'.encode(), b)
            zout.writestr(name, b)
    path.write_bytes(out.getvalue())
    try:
        hull = engine.load_hull(path, draft=9.5, x_positive="aft")
    except engine.InputError as exc:
        assert rows and "formula" in exc.problems[0].allowed  # only formulas make it an error
    else:
        assert not rows  # every row read, whatever the stale header says: the CSV's volume
        want = engine.load_hull(s175_path(), draft=9.5, x_positive="aft").hydrostatics().volume
        assert hull.hydrostatics().volume == pytest.approx(want, rel=1e-12)
