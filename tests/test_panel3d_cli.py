"""``seasheet run --method 3d|all`` (engine/cli.py) and the report's 3D sheet (engine/report/panel3d.py)."""

import pytest

from seasheet.engine import cli, panel3d

ARGS = ["run", "--example", "modified-wigley", "--froude", "0", "--headings", "180", "--wavelengths", "0.8", "1.2",
        "--mesh-3d", "12", "4", "2", "--no-progress"]


def test_without_capytaine_the_cli_says_so_with_the_install_command(monkeypatch, capsys):
    monkeypatch.setattr(panel3d, "available", lambda: False)
    assert cli.main(ARGS + ["--method", "all"]) == cli.EXIT_INPUT
    err = capsys.readouterr().err
    assert "pip install 'seasheet[3d]'" in err and "Capytaine" in err


def test_method_all_prints_the_three_way_table_and_writes_the_3d_sheet(tmp_path, monkeypatch, capsys):
    pytest.importorskip("capytaine")
    monkeypatch.setenv("SEASHEET_CACHE", str(tmp_path / "cache"))
    assert cli.main(ARGS + ["--method", "all"]) == cli.EXIT_OK
    out = capsys.readouterr().out
    assert "3D panel (Capytaine, Fn = 0)" in out and "A33 3d" in out
    xlsx = tmp_path / "r.xlsx"
    assert cli.main(ARGS + ["--method", "3d", "--xlsx", str(xlsx)]) == cli.EXIT_OK
    from openpyxl import load_workbook

    wb = load_workbook(xlsx)
    ws = wb["3D panel"]
    heads = [c.value for c in ws[4]]
    assert "A33 3D (kg)" in heads and "A33 formula vs 3D (%)" in heads and "A33 strip vs 3D (%)" in heads
    col = heads.index("A33 3D (kg)") + 1
    assert ws.cell(5, col).value > 0 and ws.cell(6, col).value > 0  # one row per λ/L, computed
    assert ws.cell(5, heads.index("A33 strip (kg)") + 1).value is None  # --method 3d: no strip run


def test_at_forward_speed_only_the_3d_column_is_absent_with_a_note(tmp_path, monkeypatch, capsys):
    pytest.importorskip("capytaine")
    monkeypatch.setenv("SEASHEET_CACHE", str(tmp_path / "cache"))
    args = [a if a != "0" else "0.2" for a in ARGS]
    assert cli.main(args + ["--method", "3d"]) == cli.EXIT_OK
    cap = capsys.readouterr()
    assert "3D panel" not in cap.out and "the 3D column is absent" in cap.err
