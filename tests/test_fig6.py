"""Seed 001 Fig. 6 and the λ/L sweep of §8.3 with the production 2D solver (engine.bem2d).

Modified Wigley of Fig. 5 (60 sections, 30 panels per half section), Fn 0.15, β 135°.
The table, its normalisation (THEORY.md trap 3) and the tolerances of issue 4 live in
tests/test_strip_reference.py, which checks the same numbers with an independent reference solver.
"""

from __future__ import annotations

import numpy as np
import pytest
from test_strip_reference import FIG6_FORCES, assert_fig6, fig6_numbers

from seasheet import engine


@pytest.fixture(scope="module")
def hull():
    return engine.example_hull("modified-wigley")


@pytest.fixture(scope="module")
def fig6(hull):
    cond = engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=1.2)
    return engine.solve_strip(hull, cond)


def test_fig6_table(fig6):
    # source: seed 001 Fig. 6 (every printed amplitude and phase; tolerances of issue 4)
    assert fig6.failures == []
    assert_fig6(fig6)


def test_fig6_encounter_numbers(fig6):
    # source: seed 001 Fig. 6 header: K L/2 = 4.043, τ = Uω/g = 0.4265, U/(ω a) = 0.1055
    a = fig6.L / 2
    w = fig6.omega_e[0, 0, 0]
    U = fig6.speed[0]
    assert w**2 / fig6.g * a == pytest.approx(4.043, abs=5e-4)
    assert U * w / fig6.g == pytest.approx(0.4265, abs=5e-5)
    assert U / (w * a) == pytest.approx(0.1055, abs=5e-5)


def test_fig6_froude_krylov_heave(fig6):
    # THEORY.md trap 3: the FK heave force alone is about 0.51 in Fig. 6's normalisation
    fk = fig6.froude_krylov_about("O")[0, 0, 0, 2] / (fig6.rho * fig6.g * fig6.waterplane_area)
    assert abs(fk) == pytest.approx(0.51, abs=0.01)


def test_fig6_exact_stf_agreement(fig6):
    # source: seed 001 Fig. 6: EXACT and STF agree to ~0.1 % (roll ~0.2 %, 0.1°)
    forces, _ = fig6_numbers(fig6)
    for j in range(6):
        assert abs(forces["stf"][j] / forces["exact"][j] - 1) < (3e-3 if j == 3 else 1e-3)
    # the seed's own EXACT−STF roll difference (0.3533 vs 0.3527, 58.424° vs 58.499°) is reproduced in sign
    seed_d = FIG6_FORCES["stf"][3][1] - FIG6_FORCES["exact"][3][1]
    ours_d = np.degrees(np.angle(forces["stf"][3] / forces["exact"][3]))
    assert np.sign(ours_d) == np.sign(seed_d) and abs(ours_d - seed_d) < 0.05


@pytest.fixture(scope="module")
def sweep(hull):
    # λ/L 0.3-3.0 on a 0.05 step, plus the half-step points used as neighbours in the smoothness check
    lam = np.round(np.arange(0.3, 3.0 + 1e-9, 0.025), 4)
    cond = engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=lam)
    return lam, engine.solve_strip(hull, cond)


def test_sweep_exact_and_stf_agree(sweep):
    # source: seed 001 §8.3 / Fig. 7: EXACT and STF coincide on the graph; issue 4: within 0.5 % of peak
    lam, res = sweep
    ex, st = res.exciting("exact"), res.exciting("stf")
    peak = np.abs(ex).max(axis=-2)
    assert np.all(np.abs(ex - st).max(axis=-2) <= 5e-3 * peak)


def test_sweep_peaks(sweep):
    # source: seed 001 §8.3 / Fig. 8: heave and pitch peak below λ/L = 1; roll near λ/L 1.5 (248)-(249)
    lam, res = sweep
    k0 = 2 * np.pi / (lam * res.L)
    X = res.rao("exact")[0, 0]
    assert lam[np.argmax(np.abs(X[:, 2]))] < 1.0
    assert lam[np.argmax(np.abs(X[:, 4]) / k0)] < 1.0
    assert 1.3 <= lam[np.argmax(np.abs(X[:, 3]) / k0)] <= 1.7


def test_sweep_smooth_no_irregular_frequency_spike(sweep):
    # issue 4: on the 0.05 step no surge, heave or pitch point (force or motion) lies more than 2 % of
    # its curve's peak off a smooth fit through its neighbours. The neighbours are the points at ±0.025
    # and ±0.05: short-wave forces genuinely oscillate with a period of ~0.15 in λ/L, which a cubic
    # through points 0.05 apart cannot follow to 2 %, while an irregular-frequency spike is far
    # narrower than 0.025 and still shows. Roll is excluded (its undamped resonance is sharp).
    lam, res = sweep
    curves = {}
    for m in ("exact", "nsm", "stf"):
        E = np.abs(res.exciting(m, about="O")[0, 0])
        for j in (0, 2, 4):
            curves[f"E {m} {j}"] = E[:, j]
    for m in ("exact", "nsm"):
        X = np.abs(res.rao(m)[0, 0])
        for j in (0, 2, 4):
            curves[f"X {m} {j}"] = X[:, j]
    bad = []
    for name, f in curves.items():
        peak = np.nanmax(f)
        for i in range(2, lam.size - 2, 2):  # the 0.05-step points away from the ends
            nb = [i - 2, i - 1, i + 1, i + 2]
            fit = np.polyval(np.polyfit(lam[nb], f[nb], 3), lam[i])
            if abs(fit - f[i]) > 0.02 * peak:
                bad.append(f"{name} at λ/L {lam[i]}: {f[i]:.4g} vs fit {fit:.4g}")
    assert not bad, "\n".join(bad)


def test_irregular_frequency_removed_at_speed_in_short_oblique_waves(hull):
    # THEORY.md trap 7: at Fn 0.15, β 135° the encounter frequency crosses an irregular frequency of
    # the midship sections near λ/L 0.388 (found by a 0.002 scan). Kept, the heave force dips there by
    # ~4 % of its peak over one sample; removed, the curve is smooth to its second difference.
    lam = np.round(np.arange(0.380, 0.3961, 0.002), 4)
    cond = engine.Conditions(froude=0.15, headings_deg=135.0, wavelength_ratios=lam)
    heave = {}
    for opt in ("remove", "keep"):
        res = engine.solve_strip(hull, cond, engine.StripOptions(irregular_frequencies=opt))
        heave[opt] = np.abs(res.exciting("exact", about="O")[0, 0, :, 2])
    scale = heave["remove"].max()
    d2 = {k: np.abs(np.diff(v, 2)).max() / scale for k, v in heave.items()}
    assert d2["remove"] < 0.005
    assert d2["keep"] > 0.02  # the spike the removal takes out
