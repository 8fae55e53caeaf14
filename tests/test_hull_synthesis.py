"""The particulars-only synthesis: Cb, Cw within 0.5 %, LCF within 0.1 % of L (issue 2 item 4)."""

import numpy as np
import pytest
from scipy.integrate import simpson

from seasheet import engine
from seasheet.engine.model import Particulars

CASES = [(cb, cw, lcf) for cb in (0.5, 0.6, 0.7, 0.85) for cw in (cb + 0.01, 0.5 * (cb + 0.95), 0.95)
         for lcf in (-0.02, 0.0, 0.015)]


@pytest.mark.parametrize("Cb,Cw,lcf_L", CASES)
def test_synthesis_reproduces_cb_cw_lcf(Cb, Cw, lcf_L):
    L, B, d = 150.0, 22.0, 8.0
    P = Particulars(L=L, B=B, d=d, Cb=Cb, Cw=Cw, xf=lcf_L * L - 1.0, LCG=1.0, KG=8.5)
    h = engine.hull_from_particulars(P, n_sections=80)
    hs = h.hydrostatics()
    assert (hs.L, hs.B, hs.d) == pytest.approx((L, B, d))
    # independent of the closed forms: Simpson over 81 panel sections of the discretised hull
    ps = h.panels(60, "cosine")
    cb_panels = simpson(ps.area, x=ps.x) / (L * B * d)
    cw_panels = 2 * simpson(ps.half_breadth, x=ps.x) / (L * B)
    lcf_panels = simpson(ps.x * ps.half_breadth, x=ps.x) / simpson(ps.half_breadth, x=ps.x)
    assert cb_panels == pytest.approx(Cb, rel=5e-3)
    assert cw_panels == pytest.approx(Cw, rel=5e-3)
    assert lcf_panels == pytest.approx(lcf_L * L, abs=1e-3 * L)
    # the record itself (closed forms)
    assert hs.Cb == pytest.approx(Cb, rel=1e-6) and hs.Cw == pytest.approx(Cw, rel=1e-9)
    assert hs.lcf == pytest.approx(lcf_L * L, abs=1e-9 * L)
    assert h.particulars.KG == 8.5 and h.particulars.xf == pytest.approx(lcf_L * L - 1.0)
    assert np.all(np.isfinite(ps.nx))


def test_synthesis_normals_and_ends():
    h = engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=0.65, Cw=0.78), n_sections=40)
    ps = h.panels(30)
    assert ps.degenerate[0] and ps.degenerate[-1]
    fwd, aft = ps.x > 10, ps.x < -10
    assert np.all(ps.nx[fwd][:, 1:] >= 0) and np.all(ps.nx[aft][:, 1:] <= 0)
    # the closed-form BM against the panel waterline: I_T = (2/3)∫b³dx
    it = (2 / 3) * simpson(ps.half_breadth**3, x=ps.x)
    assert it / h.hydrostatics().volume == pytest.approx(h.hydrostatics().bm, rel=1e-3)
    assert any("synthesised" in n for n in h.notes)


def test_synthesis_rejects_impossible_particulars():
    with pytest.raises(engine.InputError) as ei:
        engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=1.2, Cw=0.7))
    # one cause, one error: Cb outside (0, 1] is named; Cw ≥ Cb is checked only against a valid Cb
    assert [p.field for p in ei.value.problems] == ["Cb"]
    with pytest.raises(engine.InputError) as ei:
        engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=0.8, Cw=0.7))
    assert [p.field for p in ei.value.problems] == ["Cw"]  # Cw < Cb, both valid coefficients
    with pytest.raises(engine.InputError) as ei:
        engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.7, xf=20.0))
    assert [p.field for p in ei.value.problems] == ["xf"]
    # a waterplane 95 % full cannot have its centre 3 % of L off midship (geometric bound ≈ 2.5 %)
    with pytest.raises(engine.InputError) as ei:
        engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.95, xf=-3.0))
    assert [p.field for p in ei.value.problems] == ["xf"]


def test_particulars_of_a_hull_round_trip_through_the_synthesis():
    ref = engine.example_hull("modified-wigley")
    h = engine.hull_from_particulars(ref.particulars, rho=1000.0)
    assert h.particulars.Cb == pytest.approx(ref.particulars.Cb, rel=1e-6)
    assert h.particulars.Cw == pytest.approx(ref.particulars.Cw, rel=1e-9)
    assert h.particulars.KG == pytest.approx(ref.particulars.KG)


def test_synthesis_normals_against_a_finite_difference_gradient():
    h = engine.hull_from_particulars(Particulars(L=100.0, B=15.0, d=6.0, Cb=0.6, Cw=0.8, xf=-2.0), n_sections=20)
    shape, ps = h.shape, h.panels(16)
    a, b, d = 50.0, 7.5, 6.0
    xi = (ps.x / a)[1:-1, None]
    zeta = ps.midpoints[1][1:-1] / d
    X = np.broadcast_to(xi, zeta.shape)
    e = 1e-7
    fx = -(shape.eta(X + e, zeta) - shape.eta(X - e, zeta)) / (2 * e) / a  # ∂F/∂x, F = y/b − η
    fz = -(shape.eta(X, zeta + e) - shape.eta(X, zeta - e)) / (2 * e) / d
    nx_ref = fx / np.sqrt(fx**2 + (1 / b) ** 2 + fz**2)
    np.testing.assert_allclose(ps.nx[1:-1], nx_ref, atol=1e-6)
