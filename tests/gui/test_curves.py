"""The GUI's pure helpers (no window): curve read-outs, deviations, frequencies, parsing."""

import math

import numpy as np
import pytest

from seasheet.gui import curves
from seasheet.gui.models import format_list, parse_float, parse_list, tsv_block
from seasheet.gui.offsets_models import _grid_to_points


def test_at_points_hits_interpolates_and_refuses_to_extrapolate():
    x = np.array([0.3, 0.5, 0.9, 1.2])
    y = np.array([1.0, 2.0, 4.0, np.nan])
    got = curves.at_points(x, y, (0.5, 0.7, 1.0, 1.5))
    assert got[0] == 2.0
    assert got[1] == pytest.approx(3.0)  # halfway between 0.5 and 0.9
    assert math.isnan(got[2]) and math.isnan(got[3])  # beyond the last finite point


def test_deviation_is_relative_to_strip():
    d = curves.deviation(np.array([1.1, 0.5, 1.0]), np.array([1.0, -1.0, 0.0]))
    assert d[0] == pytest.approx(0.1) and d[1] == pytest.approx(1.5) and math.isnan(d[2])


def test_encounter_frequency_head_and_following_seas():
    # seed 001 (5): ω = ω0 − k0 U cos β; head seas (β = 180°) add k0 U, following seas subtract it
    g, L, Fn = 9.80665, 2.0, 0.2
    k0 = 2 * np.pi / (1.0 * L)
    w0, U = math.sqrt(g * k0), Fn * math.sqrt(g * L)
    head = curves.Context(L=L, B=0.3, rho=1000.0, g=g, froude=Fn, heading_deg=180.0)
    foll = curves.Context(L=L, B=0.3, rho=1000.0, g=g, froude=Fn, heading_deg=0.0)
    assert curves.omegas(head, [1.0])[1][0] == pytest.approx(w0 + k0 * U, rel=1e-14)
    assert curves.omegas(foll, [1.0])[1][0] == pytest.approx(abs(w0 - k0 * U), rel=1e-14)
    assert curves.x_values("omega", head, [1.0])[0] == pytest.approx(w0, rel=1e-14)


def test_complex_parts():
    v = np.array([1 + 1j, -2.0 + 0j])
    np.testing.assert_allclose(curves.complex_part(v, "abs"), [math.sqrt(2), 2.0])
    np.testing.assert_allclose(curves.complex_part(v, "phase"), [45.0, 180.0])
    np.testing.assert_allclose(curves.complex_part(v, "imag"), [1.0, 0.0])


def test_parsing_lists_ranges_and_decimal_commas():
    assert parse_list("0.3:3:28")[0] == 0.3 and len(parse_list("0.3:3:28")) == 28
    assert parse_list("0, 0.15; 0.25") == (0.0, 0.15, 0.25)
    assert format_list(parse_list("0.3:3:28")) == "0.3:3:28"
    assert parse_float("0,125") == 0.125 and math.isnan(parse_float(""))
    with pytest.raises(ValueError):
        parse_list("0.3:3")
    with pytest.raises(ValueError):
        parse_float("abc")


def test_grid_block_to_points_and_tsv():
    block = tsv_block("x\t1\t2\r\n-5\t0.5\t\r\n0\t1\t1.2\r\n")
    assert block[1] == ["-5", "0.5", ""]
    rows = _grid_to_points(block)
    # closed at the keel (y = 0 at the lowest waterline), as the engine's grid reader closes a flat bottom
    assert rows == [[1.0, -5.0, 0.0, 1.0], [1.0, -5.0, 0.5, 1.0],
                    [2.0, 0.0, 0.0, 1.0], [2.0, 0.0, 1.0, 1.0], [2.0, 0.0, 1.2, 2.0]]
    rising = _grid_to_points(tsv_block("x\t0\t1\t2\t3\n4\t0\t0\t0.5\t0.9\n5\t0\t0\t0\t0.2\n"))
    assert rising == [[1.0, 4.0, 0.0, 1.0], [1.0, 4.0, 0.5, 2.0], [1.0, 4.0, 0.9, 3.0],
                      [2.0, 5.0, 0.0, 2.0], [2.0, 5.0, 0.2, 3.0]]
    assert _grid_to_points(tsv_block("station\tx\ty\tz\n1\t0\t0\t0\n")) is None  # a points block, not a grid
