"""JSON and CSV exports: versioned schema, complex values both ways, every number read back exactly."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from test_report_excel import fake_content  # the stand-in results (same folder)

from seasheet.engine import report


def _same(got, want):
    """Exact equality of a read-back number (None/empty = NaN)."""
    if want is None or (isinstance(want, float) and not math.isfinite(want)):
        return got is None
    return got == want


def test_json_schema_and_exact_round_trip(tmp_path):
    c, fr, sr, cond = fake_content(n_speed=2, n_heading=2, n_wl=5)
    doc = json.loads(report.write_json(tmp_path / "r.json", c).read_text(encoding="utf-8"))
    assert doc["schema"] == "seasheet.results" and doc["schema_version"] == report.SCHEMA_VERSION == 1
    assert doc["conditions"]["dims"] == ["speed", "heading", "wavelength"]
    assert doc["conditions"]["shape"] == list(cond.shape)
    assert doc["conditions"]["wavelength_ratios"] == list(cond.wavelength_ratios)
    assert doc["hull"]["particulars"]["L"] == {"value": 2.0, "unit": "m", "description": "Length between perpendiculars L_pp"}
    assert "Axes" in doc["conventions"] and "Phase" in doc["conventions"]
    results = {r["key"]: r for r in doc["results"]}
    assert set(results) == {s.key for s in c.series}
    # straight from the stand-in results, bit for bit (JSON floats use the shortest round-trip repr)
    e = sr.exciting("stf")[..., 2]
    amp, phase = np.abs(e), np.degrees(np.angle(e))  # amplitude and phase: numpy's array operations
    r = results["strip.exciting.stf.F3"]
    assert r["complex"] and r["unit"] == "N/m" and r["dof"] == 3
    for idx in np.ndindex(cond.shape):
        i, j, k = idx
        assert _same(r["real"][i][j][k], float(e[idx].real))
        assert _same(r["imag"][i][j][k], float(e[idx].imag))
        assert _same(r["amplitude"][i][j][k], float(amp[idx]))
        assert _same(r["phase_deg"][i][j][k], float(phase[idx]))
    a = results["formula.radiation.A55"]
    assert not a["complex"] and a["unit"] == "kg·m²"
    assert np.array_equal(np.array(a["value"], float), fr.A55)
    # every series, every value
    for s in c.series:
        r = results[s.key]
        if s.is_complex:
            got = np.array(r["real"], dtype=float) + 1j * np.array(r["imag"], dtype=float)
        else:
            got = np.array(r["value"], dtype=float)
        assert np.array_equal(got, s.values, equal_nan=True), s.key
    # a failed condition is null, and listed
    assert results["strip.radiation.A33"]["value"][0][0][1] is None
    assert doc["failures"] and "irregular" in doc["failures"][0]["reason"]
    assert doc["restoring"]["C33"] == {"value": 4080.0, "unit": "N/m"}


def test_json_is_strict_json(tmp_path):
    c, *_ = fake_content()
    text = report.json_text(c)
    json.loads(text, parse_constant=lambda name: pytest.fail(f"non-standard JSON constant {name}"))


def test_csv_long_format_round_trip(tmp_path):
    c, fr, sr, cond = fake_content(n_speed=1, n_heading=2, n_wl=4)
    path = report.write_csv(tmp_path / "r.csv", c)
    text = path.read_text(encoding="utf-8")
    assert text.startswith("# seasheet.results version 1")
    rows = report.read_csv(path)
    assert list(rows[0]) == list(report.export.CSV_COLUMNS)
    assert len(rows) == len(c.series) * int(np.prod(cond.shape))
    by_key = {}
    for row in rows:
        by_key.setdefault(row["key"], []).append(row)
    order = list(c.condition_rows())
    for s in c.series:
        got = by_key[s.key]
        amp, phase = np.abs(s.values), np.degrees(np.angle(s.values))
        assert len(got) == len(order)
        for row, idx in zip(got, order):
            assert float(row["froude"]) == cond.froude[idx[0]]
            assert float(row["heading_deg"]) == cond.headings_deg[idx[1]]
            assert float(row["wavelength_ratio"]) == cond.wavelength_ratios[idx[2]]
            assert row["unit"] == s.unit
            v = s.values[idx]
            if s.is_complex:
                assert row["value"] == ""
                if np.isfinite(v):
                    assert float(row["real"]) == v.real and float(row["imag"]) == v.imag
                    assert float(row["amplitude"]) == amp[idx]
                    assert float(row["phase_deg"]) == phase[idx]
                else:
                    assert row["real"] == row["amplitude"] == ""
            else:
                assert row["real"] == row["imag"] == ""
                assert (float(row["value"]) == v) if np.isfinite(v) else row["value"] == ""
    # one value traced to the stand-in directly: the free-body NSM sway force at heading 2, λ/L 3
    row = [r for r in by_key["strip.steady.Y.nsm.free"] if float(r["heading_deg"]) == cond.headings_deg[1]][2]
    assert float(row["value"]) == sr.sway_force("nsm", "free")[0, 1, 2]


def test_phase_convention_documented_in_both(tmp_path):
    c, *_ = fake_content()
    assert "relative to" in report.csv_text(c).splitlines()[1]
    assert "ζa·exp(iωt) at O" in report.as_dict(c)["conventions"]["Phase"]
