"""``seasheet run`` with a mesh hull and the WAMIT / OrcaFlex exports: options reach the engine, misuse is exit 2."""

from __future__ import annotations

import numpy as np
import pytest
from test_export import read_orcaflex, read_wamit_34
from test_mesh_import import box_mesh

from seasheet import engine
from seasheet.engine import cli
from seasheet.engine.hull import mesh_import as mi

SMALL = ["--method", "strip", "--sections", "10", "--panels", "8", "--headings", "180", "90",
         "--wavelengths", "1", "2", "-q", "--no-progress"]


@pytest.fixture
def box_stl(tmp_path):
    # a 10 m × 2 m barge, 1.5 m deep, written in millimetres with its length along the mesh's y
    V, F = box_mesh(10.0, 2.0, 1.5, x0=-5.0, z0=0.0)
    V = np.stack([-V[:, 1], V[:, 0], V[:, 2]], axis=1) * 1000.0
    return mi.write_stl(tmp_path / "box.stl", V, F)


def _run(capsys, *argv):
    code = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_a_mesh_hull_run_writes_wamit_and_orcaflex(tmp_path, capsys, box_stl):
    code, out, err = _run(capsys, "run", "--hull", box_stl, "--draught", 0.5, "--forward-axis", "+y",
                          "--mesh-units", "mm", "--stations", 21, "--GM", 0.5, "--froude", 0, *SMALL,
                          "--wamit", tmp_path / "b", "--orcaflex", tmp_path / "b.yml")
    assert code == 0, err
    rows = read_wamit_34(tmp_path / "b.4")
    assert {r[1] for r in rows} == {180.0, 270.0}  # SeaSheet's 90° is WAMIT's 270°
    hull = engine.load_hull(box_stl, draft=0.5, forward_axis="+y", mesh_units="mm", stations=21, GM=0.5,
                            n_sections=10)
    assert hull.hydrostatics().volume == pytest.approx(10.0, rel=1e-3)  # the options reached the slicer
    origin, tables = read_orcaflex(tmp_path / "b.yml")
    assert sorted(tables) == [180.0, 270.0] and len(tables[180.0]) == 2
    assert (tmp_path / "b.conventions.txt").read_text().count("ULEN = 1 m") == 1


def test_misuse_is_refused_before_computing(tmp_path, capsys, box_stl, s175_path):
    code, _, err = _run(capsys, "run", "--hull", box_stl, "--draught", 0.5, "--forward-axis", "+y",
                        "--mesh-units", "mm", "--froude", 0.1, *SMALL, "--wamit", tmp_path / "w")
    assert code == cli.EXIT_INPUT and "--wamit" in err and "Froude number 0" in err
    assert not list(tmp_path.glob("w.*"))
    code, _, err = _run(capsys, "run", "--hull", box_stl, "--draught", 0.5, "--mesh-units", "mm", *SMALL)  # along y
    assert code == cli.EXIT_INPUT and "forward_axis" in err
    code, _, err = _run(capsys, "run", "--hull", box_stl, "--draught", 0.5, "--forward-axis", "+y", *SMALL)
    assert code == cli.EXIT_INPUT and "mesh_units" in err and "'mm'" in err
    code, _, err = _run(capsys, "run", "--hull", s175_path, "--x-positive", "aft", "--forward-axis", "+y", *SMALL)
    assert code == cli.EXIT_INPUT and "--forward-axis" in err and "only with a mesh" in err
    code, _, err = _run(capsys, "run", "--example", "box", "--method", "formulas", "--froude", 0,
                        "--orcaflex", tmp_path / "o.yml")
    assert code == cli.EXIT_INPUT and "--orcaflex" in err and "--method strip" in err
