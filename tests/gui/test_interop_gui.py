"""The window's mesh import and WAMIT / OrcaFlex export: menus, injected dialogs, the engine's files."""

import pytest
from test_export import read_orcaflex, read_wamit_34
from test_mesh_import import wigley_mesh

from seasheet import engine
from seasheet.engine.hull import mesh_import as mi


@pytest.fixture
def wigley_stl(tmp_path):
    V, F = wigley_mesh()  # seed 001 (244), L 2 m, z = 0 on the waterline
    return mi.write_stl(tmp_path / "wigley.stl", V, F)


def test_the_file_menu_offers_the_interop_actions(window):
    texts = [a.text() for a in window.menuBar().actions()[0].menu().actions()]
    for key in ("import_mesh", "wamit", "orcaflex"):
        assert window.actions[key].text() in texts


def test_import_a_mesh_through_the_dialogs(window, wigley_stl):
    window.ask_path = lambda *a: str(wigley_stl)
    asked = []
    window.ask_mesh_options = lambda path: asked.append(path) or {"draft": 0.125, "stations": 31}
    window.import_mesh_dialog()
    assert asked == [str(wigley_stl)]
    hs = window.hull.hydrostatics()
    assert hs.Cb == pytest.approx(0.56073, rel=5e-3)  # seed 001 (247), as tests/test_mesh_import.py
    assert window.hull_source["kind"] == "mesh" and window.dirty
    assert "mesh check: volume, LCB" in window.status.toolTip()
    window.ask_mesh_options = lambda path: None  # cancelled: nothing changes
    before = window.hull
    window.import_mesh_dialog()
    assert window.hull is before


def test_a_bad_mesh_is_reported_not_raised(window, tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\0" * 100)
    window.ask_path = lambda *a: str(bad)
    window.ask_mesh_options = lambda path: {"draft": 1.0}
    before = window.hull
    window.import_mesh_dialog()
    assert window.hull is before and window.status.toolTip().startswith("import mesh:")
    assert "truncated" in window.status.toolTip()


def test_export_wamit_and_orcaflex_from_the_last_run(window, tmp_path):
    window.ask_path = lambda *a: str(tmp_path / "none.yml")
    window.export_interop_dialog("orcaflex")  # no run yet: said, nothing written
    assert not (tmp_path / "none.yml").exists() and "a finished strip run" in window.status.toolTip()
    hull = engine.example_hull("modified-wigley").with_sections(10)
    window.strip = engine.solve_strip(hull, engine.Conditions(froude=0.0, headings_deg=[180, 90],
                                                              wavelength_ratios=[1.0, 2.0]),
                                      engine.StripOptions(n_panels=6))
    window.ask_path = lambda *a: str(tmp_path / "w.1")  # a chosen .1 file names the prefix
    window.export_interop_dialog("wamit")
    assert sorted(p.name for p in tmp_path.glob("w.*")) == ["w.1", "w.3", "w.4", "w.conventions.txt"]
    assert {r[1] for r in read_wamit_34(tmp_path / "w.4")} == {180.0, 270.0}
    window.ask_path = lambda *a: str(tmp_path / "w.yml")
    window.export_interop_dialog("orcaflex")
    assert sorted(read_orcaflex(tmp_path / "w.yml")[1]) == [180.0, 270.0]
