"""``seasheet study`` (engine/study/cli.py): outputs, exit codes, and a resume after a real kill."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import openpyxl
import pytest

from seasheet import engine
from seasheet.engine import cli
from seasheet.engine.study import InProcess, run_one, run_study

BASE = {"particulars": {"L": 100.0, "B": 15.0, "d": 6.0, "Cb": 0.6, "Cw": 0.75, "KG": 6.0}, "n_sections": 16}


def write_spec(path, parameters, kind="grid"):
    spec = {"name": "cli test", "variants": {"kind": kind, "parameters": parameters}, "base": BASE,
            "conditions": {"froude": [0.15], "wavelength_ratios": [0.7, 1.0, 1.5]}, "strip_options": {"n_panels": 6},
            "outputs": {"coefficients": {"wavelength_ratios": [1.0], "names": ["A33", "B33"]}, "rao_peaks": {},
                        "seastate": {"Hs_m": [3.0], "Tp_s": [9.0]}}}
    path.write_text(json.dumps(spec))
    return path


def test_the_command_writes_netcdf_csv_and_a_workbook_with_trend_charts(tmp_path, capsys):
    spec = write_spec(tmp_path / "s.json", {"Cb": [0.55, 0.8, 0.65]})  # 0.8 > Cw: impossible
    out = tmp_path / "out"
    code = cli.main(["study", str(spec), "--out", str(out), "--in-process"])
    err = capsys.readouterr().err
    assert code == 5  # outputs written, a variant failed
    assert "variant 1 failed" in err and "Cw" in err
    ds = engine.read_netcdf(out / "study.nc")
    assert ds.sizes["variant"] == 3 and ds["status"].values.tolist() == ["ok", "failed", "ok"]
    assert (out / "study.csv").read_text().startswith("variant,status,Cb,quantity,side")
    wb = openpyxl.load_workbook(out / "study.xlsx")
    assert wb.sheetnames == ["Variants", "Trends", "Notes"]
    ws = wb["Variants"]
    head = [c.value for c in ws[3]]
    col = head.index("heave_rao_peak strip") + 1
    assert ws.cell(5, col).value == float(ds["heave_rao_peak"].values[0, 1, 0, 0])
    assert ws.cell(6, col).value is None  # the failed variant is empty, not zero
    # one chart per quantity: A33, B33 at λ/L 1, two peaks and their λ/L, one sea state
    assert len(wb["Trends"]._charts) == 2 + 4 + 1


def test_a_bad_spec_exits_2_naming_the_field(tmp_path, capsys):
    spec = tmp_path / "bad.json"
    spec.write_text(json.dumps({"variants": {"parameters": {"Cb": [0.6]}}, "base": BASE,
                                "outputs": {"seastate": {"Hs_m": [3.0], "Tp_s": [-1.0]}}}))
    assert cli.main(["study", str(spec), "--in-process", "-q"]) == 2
    assert "outputs.seastate.Tp_s" in capsys.readouterr().err


def test_a_killed_study_resumes_without_losing_or_repeating_a_variant(tmp_path, monkeypatch):
    spec_path = write_spec(tmp_path / "s.json", {"Cb": [0.55, 0.6, 0.65, 0.7], "L/B": [5.5, 6.0, 6.5, 7.0, 7.5, 8.0]})
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONWARNINGS="ignore")
    proc = subprocess.Popen([sys.executable, "-m", "seasheet.engine.cli", "study", str(spec_path), "--out", str(out),
                             "--in-process", "-q"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and proc.poll() is None:
            saved = list((out / "variants").glob("*.json")) if (out / "variants").is_dir() else []
            if len(saved) >= 3:
                break
            time.sleep(0.005)
        proc.send_signal(signal.SIGKILL)  # no handler can run: what is on disk is all that is left
    finally:
        proc.wait(30)
    saved = sorted(int(p.stem) for p in (out / "variants").glob("*.json"))
    spec = engine.load_study(spec_path)
    assert 3 <= len(saved) < spec.n_variants, "the kill came too late to test a resume"
    seen = []
    real = run_one.run_variant
    monkeypatch.setattr(run_one, "run_variant", lambda s, v: (seen.append(v.index), real(s, v))[1])
    result = run_study(spec, InProcess(), out=out)
    assert sorted(seen) == sorted(set(range(spec.n_variants)) - set(saved))  # nothing lost, nothing twice
    assert result.resumed == len(saved) and not result.failures
    fresh = run_study(spec, InProcess())
    for name in ("A33", "heave_rao_peak", "mean_added_resistance"):
        np.testing.assert_array_equal(result.values(name), fresh.values(name))


@pytest.mark.parametrize("argv", [["study", "--help"]])
def test_the_help_names_the_outputs_and_the_scheduler(argv, capsys):
    with pytest.raises(SystemExit) as ex:
        cli.main(argv)
    assert ex.value.code == 0
    text = capsys.readouterr().out
    assert "--scheduler" in text and "study.nc" in text and "resume" in text


def test_the_command_runs_on_a_dask_scheduler_given_only_its_address(tmp_path, capsys):
    distributed = pytest.importorskip("distributed")  # the test extra installs it (pyproject.toml)
    spec = write_spec(tmp_path / "s.json", {"Cb": [0.55, 0.65]})
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        code = cli.main(["study", str(spec), "--out", str(tmp_path / "d"), "--scheduler", cluster.scheduler_address,
                         "--no-xlsx"])
    assert code == 0, capsys.readouterr().err
    assert cli.main(["study", str(spec), "--out", str(tmp_path / "s"), "--in-process", "--no-xlsx", "-q"]) == 0
    on_dask, serial = engine.read_netcdf(tmp_path / "d" / "study.nc"), engine.read_netcdf(tmp_path / "s" / "study.nc")
    for name in ("A33", "B33", "heave_rao_peak", "pitch_rao_peak", "mean_added_resistance"):
        np.testing.assert_array_equal(on_dask[name].values, serial[name].values)
    assert not (tmp_path / "d" / "study.xlsx").exists()
