"""Stochastic linearisation of the viscous roll damping in a sea state (issue 15 item 3; docs/seaway.md,
engine/seaway/roll_stochastic.py). The S-175 (engine.example_hull) with bilge keels, Ikeda's components."""

import math

import numpy as np
import pytest
from scipy.optimize import brentq

from seasheet import engine
from seasheet.engine.roll import linearise

G = 9.80665
HEADINGS = [60.0, 90.0, 120.0]
BEAM = 1


@pytest.fixture(scope="module")
def s175():
    hull = engine.example_hull("s175").with_sections(20).with_bilge_keels(engine.BilgeKeels(length=43.75,
                                                                                             breadth=0.45))
    w = np.linspace(0.25, 1.2, 40)  # wave frequencies around the roll resonance (≈ 0.35 rad/s)
    cond = engine.Conditions([0.15], HEADINGS, 2 * math.pi * G / w**2 / float(hull.particulars.L))
    opts = engine.StripOptions(n_panels=12, roll_damping="ikeda", roll_amplitude_deg=10.0)
    return hull, cond, engine.solve_strip(hull, cond, opts)


def _viscous(model, w, phi, U):
    c = model.viscous(np.atleast_1d(w), np.atleast_1d(phi), np.atleast_1d(U))
    return float((c["friction"] + c["eddy"] + c["lift"] + (c["bilge_keel_normal"] + c["bilge_keel_hull"]))[0])


@pytest.mark.parametrize("Tp", [10.0, 11.0, 12.0])
def test_converges_for_the_s175_with_keels_and_is_self_consistent(s175, Tp):
    r = s175[2]
    s = engine.seaway(r, engine.Spectrum.jonswap(3.0, Tp), roll_linearisation="stochastic")
    info = s.roll_linearisation
    assert info.mode == "stochastic"
    assert np.all(info.converged) and np.all((info.iterations >= 2) & (info.iterations < 20))
    # the statistics' own roll velocity is the one the damping was linearised at, to the stated tolerance
    sig_v = np.sqrt(s.moment("roll", 2))
    np.testing.assert_allclose(sig_v, info.sigma_roll_velocity, rtol=2 * linearise.TOL)
    np.testing.assert_allclose(s.rms("roll"), info.sigma_roll, rtol=1e-12)
    assert "stochastic" in info.label(0, BEAM) and "it." in info.label(0, BEAM)
    assert any(n.startswith("roll linearisation: stochastic") for n in s.notes)
    # a smaller roll than the run's 10°: less damping, more roll at every heading
    run = engine.seaway(r, engine.Spectrum.jonswap(3.0, Tp))
    assert np.all(info.roll_amplitude < math.radians(10.0))
    assert np.all(s.significant("roll") > run.significant("roll"))
    assert run.roll_linearisation.mode == "run" and "10°" in run.roll_linearisation.describe()


def test_narrow_band_tends_to_the_regular_wave_equivalent_at_sqrt_9pi_over_8_sigma(s175):
    """A narrow-band sea at ω0: σ_φ̇ → ω0 σ_φ, so B_eq = B1 + √(8/π) ω0 σ_φ B2 is the regular-wave equivalent
    B1 + (8/3π) ω0 φ_a B2 at φ_a = √(9π/8) σ_φ = 1.880 σ_φ (equal mean dissipation of Rayleigh amplitudes,
    E[a³]/E[a²]). The equal-energy amplitude √2 σ_φ matches only the linear part: its quadratic part is
    8√2/(3π)/√(8/π) = 0.75 of it. Reference: σ_φ = σ_ζ |X4(ω0; B(ω0, k σ_φ))| solved as a scalar with the
    run's own roll re-solve RollLinearisation.rao_roll."""
    hull, cond, r = s175
    rl = r.roll_damping
    i0 = 4  # the run's ω nearest the roll resonance, beam seas (ω_e = ω)
    w0 = float(r.omega[i0])
    sw, Hs = 0.0003, 4.0
    wt = np.linspace(w0 - 6 * sw, w0 + 6 * sw, 241)
    St = np.exp(-0.5 * ((wt - w0) / sw) ** 2)
    St *= (Hs**2 / 16) / np.trapezoid(St, wt)
    s = engine.seaway(r, engine.Spectrum.from_table(wt, St, "narrow"), roll_linearisation="stochastic",
                      n_omega=12000)
    info = s.roll_linearisation
    sig_v, sig = float(info.sigma_roll_velocity[0, BEAM]), float(info.sigma_roll[0, BEAM])
    assert sig_v / sig == pytest.approx(w0, rel=1e-3)
    model, U = rl.model(), float(rl.components.speed[0])
    shape = rl.shape
    c = np.ravel_multi_index((0, BEAM, i0), shape)

    def regular(k):
        def g(x):
            return x - Hs / 4 * abs(rl.rao_roll(np.full(rl._omega.size, _viscous(model, w0, k * x, U))).reshape(
                -1)[c])
        return brentq(g, 1e-5, 0.5, xtol=1e-12)

    assert regular(math.sqrt(9 * math.pi / 8)) == pytest.approx(sig, rel=0.015)
    assert abs(regular(math.sqrt(2.0)) / sig - 1) > 0.05  # the equal-energy amplitude is not the relation


def test_zero_quadratic_damping_gives_the_run_raos_bit_for_bit(s175, monkeypatch):
    r = s175[2]
    rl = r.roll_damping
    model = rl.model()

    class Linear:  # the run's damping at its own 10°, independent of the amplitude: B2 = 0
        def viscous(self, w, phi, U):
            return model.viscous(w, np.full(np.shape(phi), math.radians(10.0)), U)

    monkeypatch.setattr(type(rl), "model", lambda self: Linear())
    sp = engine.Spectrum.jonswap(3.0, 11.0)
    for spreading in (None, engine.seaway.Spreading.cos2s(2)):
        st = engine.seaway(r, sp, roll_linearisation="stochastic", spreading=spreading)
        run = engine.seaway(r, sp, spreading=spreading)
        assert np.array_equal(st.moments[0], run.moments[0], equal_nan=True)
        assert np.array_equal(st.moments[2], run.moments[2], equal_nan=True)
    st = engine.seaway(r, sp, roll_linearisation="stochastic")
    assert np.array_equal(st.transfers.rao_o, run.transfers.rao_o, equal_nan=True)

    class Perturbed:  # an amplitude-dependent part of 1e-9: the lateral re-solve reproduces the run's RAOs
        def viscous(self, w, phi, U):
            out = model.viscous(w, np.full(np.shape(phi), math.radians(10.0)), U)
            out["friction"] = out["friction"] * (1 + 1e-9 * np.asarray(phi))
            return out

    monkeypatch.setattr(type(rl), "model", lambda self: Perturbed())
    st = engine.seaway(r, sp, roll_linearisation="stochastic")
    assert not np.array_equal(st.transfers.rao_o, run.transfers.rao_o)
    np.testing.assert_allclose(st.transfers.rao_o, run.transfers.rao_o, rtol=0, atol=1e-9)


def test_run_without_amplitude_dependent_damping_is_unchanged_and_says_so():
    hull = engine.example_hull("modified-wigley").with_sections(20)
    cond = engine.Conditions([0.1], [90.0, 120.0], np.linspace(0.5, 2.5, 8))
    r = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=10, roll_damping=0.05))
    sp = engine.Spectrum.jonswap(0.05, 1.5)
    st = engine.seaway(r, sp, roll_linearisation="stochastic")
    run = engine.seaway(r, sp)
    assert np.array_equal(st.moments[0], run.moments[0], equal_nan=True)
    assert st.roll_linearisation.mode == "run"
    assert any("nothing to linearise" in n for n in st.notes)


def test_a_failure_is_reported_not_hidden(s175, monkeypatch):
    r = s175[2]
    monkeypatch.setattr(linearise, "MAX_ITER", 2)
    s = engine.seaway(r, engine.Spectrum.jonswap(3.0, 12.0), roll_linearisation="stochastic")
    info = s.roll_linearisation
    assert not np.all(info.converged)
    assert np.all(info.iterations <= 2)
    assert any("did not converge" in n for n in s.notes)
    j = int(np.argwhere(~info.converged)[0][1])
    assert "NOT converged" in info.label(0, j)


def test_with_spectrum_relinearises_and_bad_input_names_the_field(s175):
    r = s175[2]
    a = engine.seaway(r, engine.Spectrum.jonswap(3.0, 10.0), roll_linearisation="stochastic")
    b = a.with_spectrum(engine.Spectrum.jonswap(3.0, 12.0))
    c = engine.seaway(r, engine.Spectrum.jonswap(3.0, 12.0), roll_linearisation="stochastic")
    np.testing.assert_array_equal(b.moments[0], c.moments[0])
    np.testing.assert_array_equal(b.roll_linearisation.sigma_roll_velocity, c.roll_linearisation.sigma_roll_velocity)
    with pytest.raises(engine.InputError, match="roll_linearisation"):
        engine.seaway(r, engine.Spectrum.jonswap(3.0, 10.0), roll_linearisation="regular")
    tr = engine.seaway.from_strip(r, steady=False)
    with pytest.raises(engine.InputError, match="roll_linearisation"):
        engine.seaway(tr, engine.Spectrum.jonswap(3.0, 10.0), roll_linearisation="stochastic")


def test_cli_json_and_excel_state_the_roll_linearisation(capsys, tmp_path):
    import json

    import openpyxl

    from seasheet.engine import cli

    xlsx = tmp_path / "r.xlsx"
    argv = ["run", "--example", "s175", "--bilge-keels", "43.75,0.45", "--method", "strip", "--sections", "20",
            "--panels", "12", "--froude", "0.15", "--headings", "90", "--wl-range", "0.3", "3", "12",
            "--roll-damping", "ikeda", "--sea-state", "3", "12", "--roll-linearisation", "stochastic",
            "--seaway-json", "-", "--xlsx", str(xlsx), "-q", "--no-progress"]
    code = cli.main(argv)
    out = capsys.readouterr()
    assert code == 0, out.err
    doc = json.loads(out.out)
    amp = [v for v in doc["values"] if v["quantity"] == "roll_linearised_at_amplitude"]
    assert len(amp) == 1 and 0 < amp[0]["value"] < math.radians(10.0) and amp[0]["unit"] == "rad"
    assert any(n.startswith("roll linearisation: stochastic") for n in doc["notes"])
    wb = openpyxl.load_workbook(xlsx)
    texts = [str(c.value) for ws in wb.worksheets for row in ws.iter_rows() for c in row if c.value is not None]
    assert any(t.startswith("roll linearisation: stochastic") for t in texts)
    assert any(t.startswith("stochastic at σ_φ̇") for t in texts)  # the roll rows of the point responses
