"""Project files: round trips, atomic save, corrupt / truncated / future-version files."""

import json
import os

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.model import Particulars


def _same_hull(a, b):
    assert a.particulars == b.particulars
    assert (a.rho, a.n_sections, a.section_spacing, a.name) == (b.rho, b.n_sections, b.section_spacing, b.name)
    pa, pb = a.panels(12), b.panels(12)
    np.testing.assert_array_equal(pa.y, pb.y)
    np.testing.assert_array_equal(pa.nx, pb.nx)


@pytest.mark.parametrize("make", [
    lambda: engine.example_hull("modified-wigley"),
    lambda: engine.example_hull("box").with_sections(20, "cosine"),
    lambda: engine.example_hull("s175").with_mass(GM=1.2, kxx=9.0),
    lambda: engine.hull_from_particulars(Particulars(L=120.0, B=18.0, d=7.0, Cb=0.62, Cw=0.74, xf=-1.5, KG=7.5)),
    lambda: engine.wigley_hull(3.0, 0.3, 0.1875, c2=0.2, alpha=0.0, KG=0.15, rho=1000.0),
])
def test_round_trip(tmp_path, make):
    hull = make()
    project = engine.Project(hull=hull, conditions=engine.Conditions(froude=[0.0, 0.15], headings_deg=[180, 135],
                                                                     wavelength_ratios=np.linspace(0.5, 2.0, 4)),
                             options=engine.StripOptions(n_panels=24, panel_spacing="cosine"), name="case", notes="ä ü")
    path = engine.save_project(project, tmp_path / "p.json")
    back = engine.load_project(path)
    _same_hull(back.hull, hull)
    assert back.conditions == project.conditions and back.options == project.options
    assert (back.name, back.notes) == ("case", "ä ü")
    _same_hull(engine.load_hull(path), hull)  # load_hull reads projects too
    assert sorted(os.listdir(tmp_path)) == ["p.json"]  # no temporary file left behind


def test_bare_hull_and_keyword_overrides(tmp_path):
    path = engine.save_project(engine.example_hull("modified-wigley"), tmp_path / "h.json")
    doc = json.loads(path.read_text(encoding="utf-8"))
    assert doc["format"] == "seasheet-project" and doc["schema_version"] == 1
    h = engine.load_hull(path, KG=0.09, n_sections=30)
    assert h.particulars.KG == 0.09 and h.n_sections == 30
    assert engine.load_project(path).conditions == engine.Conditions()


def _saved(tmp_path):
    return engine.save_project(engine.example_hull("modified-wigley"), tmp_path / "p.json")


def test_truncated_and_corrupt_files(tmp_path):
    good = _saved(tmp_path).read_text(encoding="utf-8")
    for name, text in [("trunc.json", good[: len(good) // 2]), ("empty.json", ""), ("junk.json", "{not json"),
                       ("list.json", "[1, 2]")]:
        p = tmp_path / name
        p.write_text(text, encoding="utf-8")
        with pytest.raises(engine.InputError) as ei:
            engine.load_project(p)
        assert ei.value.problems[0].field == "file"
        assert p.read_text(encoding="utf-8") == text  # loading changes nothing
    (tmp_path / "bin.json").write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(engine.InputError):
        engine.load_project(tmp_path / "bin.json")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(tmp_path / "missing.json")
    assert ei.value.problems[0].field == "file"


def test_future_version_and_wrong_fields(tmp_path):
    doc = json.loads(_saved(tmp_path).read_text(encoding="utf-8"))
    cases = {
        "schema_version": dict(doc, schema_version=99),
        "format": dict(doc, format="something-else"),
        "hull.shape.L": dict(doc, hull=dict(doc["hull"], shape=dict(doc["hull"]["shape"], L="two"))),
        "hull.mass": {k: v for k, v in doc.items()} | {"hull": {k: v for k, v in doc["hull"].items() if k != "mass"}},
        "hull.shape.kind": dict(doc, hull=dict(doc["hull"], shape={"kind": "blimp"})),
    }
    for field, bad in cases.items():
        p = tmp_path / "bad.json"
        p.write_text(json.dumps(bad), encoding="utf-8")
        with pytest.raises(engine.InputError) as ei:
            engine.load_project(p)
        assert ei.value.problems[0].field == field
    # several problems in one file are reported together
    bad = dict(doc, conditions={"froude": [-1.0]}, options={"n_panels": 2},
               hull=dict(doc["hull"], rho=-5.0))
    p = tmp_path / "multi.json"
    p.write_text(json.dumps(bad), encoding="utf-8")
    with pytest.raises(engine.InputError) as ei:
        engine.load_project(p)
    assert {"froude", "n_panels", "rho"} <= {q.field for q in ei.value.problems}


def test_save_is_atomic(tmp_path, monkeypatch):
    path = _saved(tmp_path)
    before = path.read_bytes()

    def boom(*a, **k):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(OSError):
        engine.save_project(engine.example_hull("box"), path)
    monkeypatch.undo()
    assert path.read_bytes() == before  # the old file is intact
    assert sorted(os.listdir(tmp_path)) == ["p.json"]  # and the temporary file is gone
    with pytest.raises(engine.InputError):
        engine.save_project("not a hull", tmp_path / "x.json")


RESOURCES = __import__("pathlib").Path(__file__).resolve().parents[1] / "resources"


@pytest.mark.parametrize("name,example", [("modified-wigley.json", "modified-wigley"), ("s175.json", "s175")])
def test_example_projects_in_resources(name, example):
    project = engine.load_project(RESOURCES / name)
    ref = engine.example_hull(example)
    assert project.hull.particulars == ref.particulars and project.hull.rho == ref.rho
    assert project.conditions.shape[2] > 1 and project.name
