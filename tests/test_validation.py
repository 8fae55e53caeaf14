"""The validation gallery's data and hulls (engine/validation.py; docs/3d.md "Validation gallery")."""

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine import validation


def test_the_shipped_table_is_the_shared_validation_data(shared_dir):
    shipped = (validation.RESOURCES / validation.JOURNEE).read_bytes()
    assert shipped == (shared_dir / "data" / "validation" / validation.JOURNEE).read_bytes()


def test_journee_rows_read_by_hull_and_froude():
    rows = validation.journee()
    assert {r.hull for r in rows} == {"I", "II"}
    one = validation.journee("wigley-I")
    assert one and all(r.hull == "I" for r in one) and {r.froude for r in one} == {0.2, 0.3, 0.4}
    assert all(np.isfinite(r.heave) and r.heave >= 0 for r in one)


@pytest.mark.parametrize("name, B", [("wigley-I", 0.3), ("wigley-II", 0.6)])
def test_journee_example_hulls(name, B):
    # source: THEORY.md "Hulls used in the checks": Journée's I and II, Cb 0.5607, Cw 0.6933, k_yy 0.25 L
    h = engine.example_hull(name)
    P = h.particulars
    assert (P.L, P.B, P.d) == pytest.approx((3.0, B, 0.1875))
    assert P.Cb == pytest.approx(0.5607, abs=1e-4) and P.Cw == pytest.approx(0.6933, abs=1e-4)
    assert P.kyy == pytest.approx(0.75) and h.rho == engine.constants.RHO_FRESH
    assert any("KG is not in the validation data" in n for n in h.notes)


def test_pitch_conversion_matches_the_tables_definition():
    # the table's pitch is θ/(2πζ/L); θ/(kζ) = pitch · λ/L (the CSV header)
    L, wl = 3.0, 1.3
    k = 2 * np.pi / (wl * L)
    theta_per_zeta = 0.9  # rad/m
    p = validation.pitch_per_2pi_zeta_over_L(theta_per_zeta, L)
    assert p * wl == pytest.approx(theta_per_zeta / k)


def test_gallery_curves_and_deviations_without_the_3d():
    g = validation.gallery("wigley-II", wavelength_ratios=np.linspace(0.6, 2.2, 9), with_3d=False)
    assert g.froude == (0.2,) and ("strip", 0.2) in g.curves and ("formula", 0.2) in g.curves
    wl, dh, dp = g.deviations("strip")[0.2]
    assert wl.size == g.measured[0.2][0].size and np.all(np.isfinite(dh))
