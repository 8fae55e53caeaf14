"""The workbook opens in a real spreadsheet application: LibreOffice converts it to PDF headless.

Skips with a reason where LibreOffice is absent (Debian: ``apt-get install libreoffice-calc``).
"""

from __future__ import annotations

import shutil
import subprocess
import warnings

import pytest
from test_report_excel import fake_content

from seasheet import engine
from seasheet.engine import report

SOFFICE = shutil.which("soffice") or shutil.which("libreoffice")
pytestmark = pytest.mark.skipif(SOFFICE is None, reason="LibreOffice (soffice/libreoffice) is not installed")


def _to_pdf(xlsx, outdir, profile):
    cmd = [SOFFICE, f"-env:UserInstallation=file://{profile}", "--headless", "--norestore",
           "--convert-to", "pdf", "--outdir", str(outdir), str(xlsx)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    return proc, outdir / (xlsx.stem + ".pdf")


def _pages(pdf) -> int:
    data = pdf.read_bytes()
    return data.count(b"/Type /Page") - data.count(b"/Type /Pages") if b"/Type /Page" in data else \
        data.count(b"/Type/Page") - data.count(b"/Type/Pages")


def test_libreoffice_converts_the_report_to_pdf(tmp_path):
    c, *_ = fake_content(n_speed=1, n_heading=2, n_wl=12)
    xlsx = report.write_excel(tmp_path / "stand_in.xlsx", c)
    # and a report of the real formula engine (strip runs in test_cli.py)
    hull = engine.example_hull("modified-wigley")
    cond = engine.Conditions(froude=0.15, headings_deg=(180.0, 135.0), wavelength_ratios=[0.5, 0.7, 1.0, 1.5, 2.0])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", engine.RangeWarning)  # the model is outside STAwave-2's L range
        fr = engine.solve_formulas(hull.particulars, cond, rho=hull.rho)
    xlsx2 = report.write_excel(tmp_path / "formulas.xlsx", hull=hull, conditions=cond, formula=fr)
    for path in (xlsx, xlsx2):
        proc, pdf = _to_pdf(path, tmp_path, tmp_path / "lo_profile")
        assert proc.returncode == 0, proc.stderr
        assert "Error" not in proc.stderr, proc.stderr
        assert pdf.is_file() and pdf.read_bytes()[:5] == b"%PDF-"
        # every sheet prints: at least one page each (Summary, 6 tables/charts, Notes)
        assert _pages(pdf) >= len(report.excel.SHEETS), _pages(pdf)


@pytest.mark.slow
def test_the_done_command_report_opens_in_libreoffice(tmp_path, capsys):
    """`seasheet run --example modified-wigley --xlsx report.xlsx` (issue 7's 'done when'), real engines."""
    from seasheet.engine import cli

    xlsx = tmp_path / "report.xlsx"
    code = cli.main(["run", "--example", "modified-wigley", "--xlsx", str(xlsx)])
    err = capsys.readouterr().err
    assert code in (cli.EXIT_OK, cli.EXIT_PARTIAL), err  # 5: written, some conditions unsolved (listed)
    proc, pdf = _to_pdf(xlsx, tmp_path, tmp_path / "lo_profile")
    assert proc.returncode == 0 and "Error" not in proc.stderr, proc.stderr
    assert _pages(pdf) >= len(report.excel.SHEETS)
    if shutil.which("pdftotext"):
        page1 = subprocess.run(["pdftotext", "-f", "1", "-l", "1", str(pdf), "-"], capture_output=True, text=True,
                               timeout=60).stdout
        for needle in ("SeaSheet report: modified-wigley", "Principal particulars", "Conventions", "0.1250"):
            assert needle in page1, needle
