"""Atomic writes and bad paths: a clear message naming the path, and no partial file left behind."""

from __future__ import annotations

import os

import pytest
from test_report_excel import fake_content

from seasheet import engine
from seasheet.engine import report
from seasheet.engine.report import atomic


def _listing(folder):
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture(scope="module")
def content():
    return fake_content(n_wl=4)[0]


@pytest.mark.parametrize("writer", ["write_excel", "write_json", "write_csv"])
def test_missing_folder(tmp_path, content, writer):
    target = tmp_path / "no_such_folder" / "out.dat"
    with pytest.raises(engine.InputError) as err:
        getattr(report, writer)(target, content)
    (prob,) = err.value.problems
    assert prob.value == str(target) and "does not exist" in prob.allowed
    assert _listing(tmp_path) == []


@pytest.mark.parametrize("writer", ["write_excel", "write_json", "write_csv"])
def test_path_names_a_directory(tmp_path, content, writer):
    (tmp_path / "adir").mkdir()
    with pytest.raises(engine.InputError) as err:
        getattr(report, writer)(tmp_path / "adir", content)
    assert "not an existing folder" in err.value.problems[0].allowed
    assert _listing(tmp_path / "adir") == [] and _listing(tmp_path) == ["adir"]


@pytest.mark.parametrize("writer", ["write_excel", "write_json", "write_csv"])
def test_target_inside_a_file(tmp_path, content, writer):
    (tmp_path / "afile").write_text("keep me")
    for target in (tmp_path / "afile" / "out.xlsx", tmp_path / "afile" / "deeper" / "out.xlsx"):
        with pytest.raises(engine.InputError) as err:
            getattr(report, writer)(target, content)
        assert "is a file, not a folder" in err.value.problems[0].allowed
        assert str(tmp_path / "afile") in err.value.problems[0].allowed
    assert (tmp_path / "afile").read_text() == "keep me" and _listing(tmp_path) == ["afile"]


def test_empty_name_is_refused():
    with pytest.raises(engine.InputError) as err:
        atomic.check_target("", "xlsx")
    assert err.value.problems[0].field == "xlsx"


def test_failure_mid_write_keeps_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "report.json"
    target.write_text("previous version")

    class Boom(RuntimeError):
        pass

    with pytest.raises(Boom):
        with atomic.atomic_open(target, "w") as fh:
            fh.write("half of the new")
            raise Boom()
    assert target.read_text() == "previous version"
    assert _listing(tmp_path) == ["report.json"]


def test_writer_failure_leaves_nothing(tmp_path, content, monkeypatch):
    """A failure while the workbook is built (before any byte is written) leaves no file."""
    def broken(c):
        raise RuntimeError("simulated failure while building the workbook")

    monkeypatch.setattr(report.excel, "workbook", broken)
    with pytest.raises(RuntimeError):
        report.write_excel(tmp_path / "r.xlsx", content)
    assert _listing(tmp_path) == []


def test_os_error_names_the_target(tmp_path, monkeypatch):
    target = tmp_path / "r.csv"

    def full(*a, **k):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic.os, "replace", full)
    with pytest.raises(OSError) as err:
        atomic.atomic_write_text(target, "x")
    assert str(target) in str(err.value) and "No space left" in str(err.value)
    assert _listing(tmp_path) == []


def test_replaces_atomically_and_keeps_mode(tmp_path):
    target = tmp_path / "r.csv"
    target.write_text("old")
    os.chmod(target, 0o640)
    atomic.atomic_write_text(target, "new")
    assert target.read_text() == "new" and (target.stat().st_mode & 0o777) == 0o640
    fresh = atomic.atomic_write_bytes(tmp_path / "fresh.bin", b"\x00\x01")
    assert fresh.read_bytes() == b"\x00\x01"
    umask = os.umask(0)
    os.umask(umask)
    assert (fresh.stat().st_mode & 0o777) == (0o666 & ~umask)  # not mkstemp's private 0600
