"""WAMIT .1/.3/.4 and OrcaFlex RAO exports, read back by parsers written here from the formats' definitions.

The reference definitions (facts from the manuals, not their code):
- WAMIT User Manual ch. 3: outputs are Re{(U + iV) e^{iωt}} = W cos(ωt + δ), δ a phase lead relative to the
  incident-wave elevation Re{A e^{iωt}} at the origin; axes with z up; ch. 5 numeric files: .1 columns
  PER I J Ā B̄, .3/.4 columns PER BETA I Mod Pha Re Im; Ā = A/(ρL^k), B̄ = B/(ρL^kω) (k = 3, 4, 5),
  X̄ = X/(ρgAL^m) (m = 2, 3), ξ̄ = ξ/(A/L^n) (n = 0, 1); BETA the direction of propagation from +x toward +y.
- OrcaFlex vessel types: axes x forward, y port, z up; phases as lags after the crest at the phase origin;
  direction of travel, 0 following, 90 toward port, 180 head seas.
SeaSheet's side is API.md's: x forward, y starboard, z down, phase referred to ζ_a e^{iωt} at O, the elevation
measured downward; β toward starboard.
"""

import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.export import to_orcaflex, wamit_tables

S = np.array([1, -1, -1, 1, -1, -1])  # a half turn about x: (x, y, z) -> (x, -y, -z)


@pytest.fixture(scope="module")
def result():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions(froude=[0.0, 0.1], headings_deg=[180, 135, 90, 0], wavelength_ratios=[0.6, 1.0, 2.0, 8.0])
    return engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10))


def read_wamit_1(path):
    """{(PER, I, J): (Abar, Bbar)} from the .1 columns."""
    out = {}
    for line in path.read_text().splitlines():
        per, i, j, a, b = line.split()
        out[(float(per), int(i), int(j))] = (float(a), float(b))
    return out


def read_wamit_34(path):
    """{(PER, BETA, I): (Mod, Pha, Re, Im)} from the .3/.4 columns."""
    out = {}
    for line in path.read_text().splitlines():
        per, beta, i, mod, pha, re_, im = line.split()
        out[(float(per), float(beta), int(i))] = tuple(float(v) for v in (mod, pha, re_, im))
    return out


def close(got, want, scale):
    # printed with 7 significant figures (E14.6): half a unit in the 7th figure of the value, or of the
    # column's scale for values near zero (whose printed digits are round-off of that scale)
    return abs(got - want) <= 5e-7 * max(abs(want), 1e-3 * scale) + 1e-300


def test_wamit_files_read_back_match_the_result(tmp_path, result):
    paths = engine.write_wamit(result, tmp_path / "wig", ulen=2.0)
    assert [p.name for p in paths] == ["wig.1", "wig.3", "wig.4", "wig.conventions.txt"]
    rho, g, L = result.rho, result.g, 2.0
    i0 = list(result.froude).index(0.0)
    omega = result.omega
    per = {round(float(2 * np.pi / w), 5): k for k, w in enumerate(omega)}

    def k_of(per_printed):
        return per[round(per_printed, 5)]

    one = read_wamit_1(tmp_path / "wig.1")
    assert len(one) == 36 * omega.size
    am, dm = result.added_mass_o[i0, 0], result.damping_o[i0, 0]
    for (p, i, j), (a, b) in one.items():
        k = k_of(p)
        kk = 3 + (i > 3) + (j > 3)
        want_a = S[i - 1] * S[j - 1] * am[k, i - 1, j - 1] / (rho * L**kk)
        want_b = S[i - 1] * S[j - 1] * dm[k, i - 1, j - 1] / (rho * L**kk * omega[k])
        assert close(a, want_a, np.abs(am[k]).max() / (rho * L**5)), (p, i, j)
        assert close(b, want_b, np.abs(dm[k]).max() / (rho * L**5 * omega[k])), (p, i, j)
    beta_w = {float(b): h for h, b in enumerate((-result.headings_deg) % 360)}
    for suffix, values, power in (
            ("3", result.exciting("exact", about="O")[i0], lambda i: 1 / (rho * g * L ** (2 + (i > 3)))),
            ("4", result.rao("exact", about="O")[i0], lambda i: L ** (1 if i > 3 else 0))):
        rows = read_wamit_34(tmp_path / f"wig.{suffix}")
        assert len(rows) == 6 * omega.size * result.headings_deg.size
        for (p, beta, i), (mod, pha, re_, im) in rows.items():
            v = -S[i - 1] * values[beta_w[beta], k_of(p), i - 1] * power(i)  # per upward elevation, z-up axes
            col = np.abs(values[beta_w[beta], k_of(p)]).max() * max(power(j) for j in range(1, 7))
            assert close(re_, v.real, col) and close(im, v.imag, col), (suffix, p, beta, i)
            assert close(mod, abs(v), col)
            assert math.hypot(re_, im) == pytest.approx(mod, rel=2e-6, abs=1e-6 * col)
            if mod > 1e-4 * col:
                assert (pha - math.degrees(math.atan2(im, re_)) + 180) % 360 - 180 == pytest.approx(0, abs=1e-4)


def test_one_sign_and_phase_case_by_hand(tmp_path, result):
    # Long head waves (λ/L = 8, β = 180°): the incident elevation, z up, is A cos(ωt + kx) (travelling toward
    # −x; WAMIT's BETA = 180°). The ship follows the surface: heave z(t) ≈ A cos ωt, so Mod ≈ 1, Pha ≈ 0,
    # and its bow rises with the slope ∂η/∂x = −Ak sin ωt. WAMIT's pitch is positive about +y (port) by the
    # right-hand rule: bow DOWN. So ξ5 ≈ +Ak sin ωt = Ak cos(ωt − 90°): Pha ≈ −90° (lagging), Mod ≈ k·ULEN.
    engine.write_wamit(result, tmp_path / "w", ulen=1.0)
    rows = read_wamit_34(tmp_path / "w.4")
    k = 2 * np.pi / (8.0 * result.L)
    period = 2 * np.pi / result.omega[-1]
    key = next(p for p in {r[0] for r in rows} if abs(p - period) < 1e-5 * period)
    heave, pitch = rows[(key, 180.0, 3)], rows[(key, 180.0, 5)]
    assert heave[0] == pytest.approx(1.0, abs=0.05) and abs(heave[1]) < 5.0
    assert pitch[0] / k == pytest.approx(1.0, abs=0.15)  # strip theory's long-wave pitch, not exactly k
    assert pitch[1] == pytest.approx(-90.0, abs=10.0)
    # and SeaSheet's own value, converted by hand: heave down-positive per downward elevation ≈ +1
    assert result.rao("exact", about="O")[0, 0, -1, 2].real == pytest.approx(1.0, abs=0.05)
    # the headings: SeaSheet's 90° (waves travelling toward starboard) is WAMIT's 270°
    assert {r[1] for r in rows} == {180.0, 225.0, 270.0, 0.0}


def test_wamit_tables_non_dimensional_forms(result):
    t1, t2 = wamit_tables(result, ulen=1.0), wamit_tables(result, ulen=2.0)
    # Ā scales as L^-k, X̄ as L^-m, ξ̄ as L^n (WAMIT manual ch. 3)
    k = 3 + (np.arange(6)[:, None] > 2) + (np.arange(6)[None, :] > 2)
    np.testing.assert_allclose(t2.added_mass * 2.0**k, t1.added_mass, rtol=1e-12)
    np.testing.assert_allclose(t2.exciting * 2.0 ** (2 + (np.arange(6) > 2)), t1.exciting, rtol=1e-12)
    np.testing.assert_allclose(t2.motion / 2.0 ** (np.arange(6) > 2), t1.motion, rtol=1e-12)


def test_wamit_refuses_what_it_cannot_write(tmp_path, result):
    moving = engine.solve_strip(engine.example_hull("box").with_sections(10),
                                engine.Conditions(froude=0.1, headings_deg=180, wavelength_ratios=1.0),
                                engine.StripOptions(n_panels=6))
    with pytest.raises(engine.InputError) as exc:
        engine.write_wamit(moving, tmp_path / "m")
    assert exc.value.problems[0].field == "result" and "zero speed" in exc.value.problems[0].allowed
    with pytest.raises(engine.InputError) as exc:
        engine.write_wamit(result, tmp_path / "m", ulen=0.0, method="exactly")
    assert {p.field for p in exc.value.problems} == {"ulen", "method"}
    with pytest.raises(engine.InputError):
        engine.write_wamit(result, tmp_path / "no" / "such" / "m")
    assert not list(tmp_path.glob("m.*"))  # nothing half-written


def read_orcaflex(path):
    """(RAO origin, {direction: rows}) from the YAML's DisplacementRAOs, parsed line by line here."""
    origin, tables, current = None, {}, None
    for line in path.read_text().splitlines():
        s = line.strip()
        if s.startswith("RAOOrigin:"):
            origin = [float(v) for v in s.split("[")[1].rstrip("]").split(",")]
        elif s.startswith("- RAODirection:"):
            current = float(s.split(":")[1])
            tables[current] = []
        elif s.startswith("- [") and current is not None:
            tables[current].append([float(v) for v in s[3:-1].split(",")])
    return origin, {d: np.array(r) for d, r in tables.items()}


def test_orcaflex_raos_convert_back_to_the_source(tmp_path, result):
    path = engine.write_orcaflex(result, tmp_path / "wig.yml")
    origin, tables = read_orcaflex(path)
    part = result.particulars
    assert origin == pytest.approx([part.LCG, 0.0, -part.OG])  # G in vessel axes (z up)
    assert sorted(tables) == [0.0, 180.0, 225.0, 270.0]
    i0 = list(result.froude).index(0.0)
    rao = result.rao("exact")[i0]
    for h, beta in enumerate(result.headings_deg):
        rows = tables[(-beta) % 360]
        order = np.argsort(2 * np.pi / result.omega)
        np.testing.assert_allclose(rows[:, 0], (2 * np.pi / result.omega)[order], rtol=1e-9)
        amp, lag = rows[:, 1::2].copy(), rows[:, 2::2]
        amp[:, 3:] = np.radians(amp[:, 3:])  # deg/m back to rad/m
        z_up = amp * np.exp(-1j * np.radians(lag))  # a lag φ: R cos(ωt − φ) = Re{R e^{−iφ} e^{iωt}}
        back = -S * z_up  # to SeaSheet's axes and its downward-elevation reference
        scale = np.abs(rao[h]).max()
        np.testing.assert_allclose(back, rao[h][order], rtol=1e-8, atol=1e-9 * scale)
    yaml = pytest.importorskip("yaml")
    doc = yaml.safe_load(path.read_text())  # and it is YAML
    raos = doc["VesselTypes"][0]["Draughts"][0]["DisplacementRAOs"]["RAOs"]
    assert [r["RAODirection"] for r in raos] == [0, 180, 225, 270]


def test_orcaflex_worked_heading_and_phase_example():
    # Long head waves, β = 180°: SeaSheet's heave RAO is +1 (down with the downward elevation) and its pitch
    # (bow up positive) follows the slope: bow-up angle = ∂η_up/∂x with η_up = −ζ_a e^{i(ωt + kx)}, i.e.
    # X5 = −ik per ζ_a. In OrcaFlex (y port, z up) heave is up, pitch bow-down positive; the crest at midship
    # at t = 0: heave = a cos ωt (lag 0), pitch = a k sin ωt = a k cos(ωt − 90°) (lag 90°, k in rad/m).
    k = 0.05
    x = np.array([0, 0, 1.0, 0, -1j * k, 0])
    direction, amp, lag = to_orcaflex(x, 180.0)
    assert direction == 180.0
    assert (amp[2], lag[2]) == pytest.approx((1.0, 0.0))
    assert (amp[4], lag[4]) == pytest.approx((math.degrees(k), 90.0))
    # directions: SeaSheet's β toward starboard, OrcaFlex's toward port
    assert [float(to_orcaflex(x, b)[0]) for b in (0.0, 90.0, 135.0, 180.0, 270.0)] == [0.0, 270.0, 225.0, 180.0, 90.0]
    # A beam sea from port (β = 90°, travelling toward starboard), long waves: the ship sways with the water
    # particles, whose displacement along the travel is a sin ωt for the elevation a cos ωt (deep water, at the
    # surface): toward starboard, a quarter period after the crest. SeaSheet (ζ_a = −a for the downward
    # elevation): Re{X2 (−a) e^{iωt}} = a sin ωt gives X2 = +i. OrcaFlex's sway is toward port: −a sin ωt =
    # a cos(ωt − 270°), a lag of 270°; and Z = −(−1)(+i) = +i = e^{−i·270°} says the same.
    d, amp, lag = to_orcaflex(np.array([0, 1j, 0, 0, 0, 0]), 90.0)
    assert d == 270.0 and (amp[1], lag[1]) == pytest.approx((1.0, 270.0))


def test_netcdf_is_readable_by_xarray_alone(tmp_path, result):
    xr = pytest.importorskip("xarray")
    path = tmp_path / "r.nc"
    result.to_netcdf(path, steady=False)
    with xr.open_dataset(path) as ds:  # plain xarray, no SeaSheet reader
        v = ds["rao"]
        assert v.attrs["units"] and v.attrs["long_name"]
        z = v.sel(complex="re") + 1j * v.sel(complex="im")
        got = z.sel(froude=0.0, heading_deg=180.0, exciting_method="exact").transpose("wavelength_ratio", "dof").values
    np.testing.assert_allclose(got, result.rao("exact")[0, 0], rtol=1e-12)
