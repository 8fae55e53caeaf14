"""Design-space studies (engine/study, docs/study.md): equality with direct runs, executors, failures,
resume, and spec validation. The studies are tiny (few variants, few wavelengths, coarse panels): the
equality checks need agreement, not accuracy."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from seasheet import engine
from seasheet.engine.study import InProcess, build_hull, executors, local_pool, make_variants, run_one, run_study
from seasheet.engine.study.outputs import all_variables

BASE = {"particulars": {"L": 100.0, "B": 15.0, "d": 6.0, "Cb": 0.6, "Cw": 0.75, "KG": 6.0}, "n_sections": 20}
CONDITIONS = {"froude": [0.1, 0.2], "headings_deg": [180.0], "wavelength_ratios": [0.6, 1.0, 1.4, 2.0]}
OPTIONS = {"n_panels": 8}
OUTPUTS = {"coefficients": {"wavelength_ratios": [1.0], "names": ["A33", "B33", "A55", "B55", "E3", "X5"]},
           "rao_peaks": {"dofs": ["heave", "pitch"]}, "seastate": {"Hs_m": [2.0, 4.0], "Tp_s": [8.0, 11.0]},
           "operability": {"scatter": "example"}}


def spec_of(parameters, kind="table", **kw):
    return engine.StudySpec(variants={"kind": kind, "parameters": parameters, **kw}, base=BASE,
                            conditions=CONDITIONS, strip_options=OPTIONS, outputs=OUTPUTS)


# Cb = 0.8 > Cw = 0.75: a waterplane less full than the block, which the particulars reject
MIXED = spec_of({"Cb": [0.55, 0.8, 0.65], "L/B": [6.0, 7.0, 6.5]})


def same(a, b) -> bool:
    """Bit for bit, NaN equal to NaN."""
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


def assert_same_outputs(r1, r2):
    for name in all_variables(r1.spec):
        assert same(r1.values(name), r2.values(name)), name
    assert r1.status == r2.status
    assert [f[1] for f in r1.failures] == [f[1] for f in r2.failures]


@pytest.fixture(scope="module")
def serial():
    return run_study(MIXED, InProcess())


def test_one_variant_equals_a_direct_run_bit_for_bit():
    spec = spec_of({"Cb": [0.62], "L/B": [6.5]})
    r = run_study(spec, InProcess())
    assert r.status == ["ok"] and not r.failures
    # the direct run of the same hull: B = L/(L/B), the other particulars the base's
    P = engine.Particulars(L=100.0, B=100.0 / 6.5, d=6.0, Cb=0.62, Cw=0.75, KG=6.0)
    hull = engine.hull_from_particulars(P, n_sections=20)
    cond = engine.Conditions(**CONDITIONS)
    strip = engine.solve_strip(hull, cond, engine.StripOptions(**OPTIONS))
    with pytest.warns(engine.RangeWarning):
        formula = engine.solve_formulas(hull.particulars, cond, rho=hull.rho)
    k = list(cond.wavelength_ratios).index(1.0)
    A, Bd = strip.added_mass, strip.damping
    assert same(r.values("A33")[0, 1, ..., 0], A[..., k, 2, 2])
    assert same(r.values("A55")[0, 1, ..., 0], A[..., k, 4, 4])
    assert same(r.values("B33")[0, 1, ..., 0], Bd[..., k, 2, 2])
    assert same(r.values("E3")[0, 1, ..., 0], np.abs(strip.exciting("exact")[..., k, 2]))
    assert same(r.values("X5")[0, 1, ..., 0], np.abs(strip.rao("exact")[..., k, 4]))
    assert same(r.values("A33")[0, 0, ..., 0], np.broadcast_to(formula.A33, formula.shape)[..., k])
    assert same(r.values("B55")[0, 0, ..., 0], np.broadcast_to(formula.B55, formula.shape)[..., k])
    heave = np.abs(strip.rao("exact")[..., 2])
    assert same(r.values("heave_rao_peak")[0, 1], heave.max(axis=-1))
    wl = np.asarray(cond.wavelength_ratios)
    assert same(r.values("heave_rao_peak_wavelength_ratio")[0, 1], wl[heave.argmax(axis=-1)])
    pitch_f = np.abs(np.broadcast_to(formula.rao_pitch, formula.shape))
    assert same(r.values("pitch_rao_peak")[0, 0], pitch_f.max(axis=-1))
    # the sea states and the operability through engine.seaway, as a user would call it directly
    for side, run in ((0, formula), (1, strip)):
        for s, (Hs, Tp) in enumerate(((2.0, 8.0), (4.0, 11.0))):
            sea = engine.seaway(run, engine.Spectrum.ittc(Hs, Tp=Tp), ar_method="stawave2")
            assert same(r.values("mean_added_resistance")[0, side, ..., s], sea.mean_added_resistance)
        op = engine.operability(run, engine.ScatterDiagram.example(),
                                engine.nordforsk_merchant(hull.particulars.L, hull.particulars.B, hull.particulars.d))
        assert same(r.values("operability")[0, side], op.percent)
    assert np.isfinite(r.values("operability")).all() and (r.values("operability") > 0).all()
    assert r.hull_value("Cb")[0] == hull.particulars.Cb


def test_an_impossible_variant_is_recorded_with_its_reason_and_the_others_finish(serial):
    assert serial.status == ["ok", "failed", "ok"]
    (index, reason), = serial.failures
    assert index == 1 and "Cw" in reason and "Cb" in reason
    assert np.isnan(serial.values("A33")[1]).all()
    assert np.isfinite(serial.values("A33")[[0, 2]]).all()
    ds = serial.to_xarray()
    assert ds["status"].values.tolist() == ["ok", "failed", "ok"] and "Cw" in str(ds["reason"].values[1])


def test_the_process_pool_equals_serial(serial):
    pool = local_pool(2)
    try:
        r = run_study(MIXED, pool)
    finally:
        pool.shutdown()
    assert_same_outputs(r, serial)
    assert len({res.worker for res in r.results}) >= 1 and all(":" in res.worker for res in r.results)


def test_a_dask_local_cluster_equals_serial(serial):
    distributed = pytest.importorskip("distributed")  # the test extra installs it (pyproject.toml)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            r = run_study(MIXED, executors.dask_executor(client))
    assert_same_outputs(r, serial)


def test_resume_after_a_stop_loses_and_repeats_no_variant(tmp_path, monkeypatch, serial):
    out = tmp_path / "study"
    seen = []

    def stop_after_two(done, total, stage):
        return done < 2

    with pytest.raises(engine.Cancelled):
        run_study(MIXED, InProcess(), out=out, progress=stop_after_two)
    saved = sorted(p.name for p in (out / "variants").iterdir())
    assert saved == ["000000.json", "000001.json"]
    (out / "variants" / ".000002.json.abc.tmp").write_text("{ half a file")  # what a kill mid-write leaves

    real = run_one.run_variant

    def counting(spec, variant):
        seen.append(variant.index)
        return real(spec, variant)

    monkeypatch.setattr(run_one, "run_variant", counting)
    r = run_study(MIXED, InProcess(), out=out)
    assert seen == [2]  # only the variant not saved
    assert (r.resumed, r.computed) == (2, 1)
    assert_same_outputs(r, serial)  # the saved ones read back exactly
    seen.clear()
    again = run_study(MIXED, InProcess(), out=out)
    assert seen == [] and again.resumed == 3


def test_a_folder_of_another_study_is_refused_naming_out(tmp_path):
    out = tmp_path / "s"
    run_study(spec_of({"Cb": [0.6]}), InProcess(), out=out)
    with pytest.raises(engine.InputError) as err:
        run_study(spec_of({"Cb": [0.61]}), InProcess(), out=out)
    assert [p.field for p in err.value.problems] == ["out"]


def test_the_spec_names_every_field_that_is_wrong():
    bad = {"variants": {"kind": "lhs", "n": 0, "seed": -1, "parameters": {"Cb": [0.7, 0.6], "Cx": [1, 2]}},
           "base": {"particulars": {"L": -1, "B": 15, "d": 6, "Cb": 0.6, "Cw": 0.75}},
           "conditions": {"froude": [2.0]}, "methods": ["strip", "cfd"],
           "outputs": {"seastate": {"Hs_m": [-3], "Tp_s": [9]}, "operability": {"criteria": "ittc", "rule": "edge"}}}
    with pytest.raises(engine.InputError) as err:
        engine.StudySpec.from_dict(bad)
    fields = {p.field for p in err.value.problems}  # all of them in one error, none twice
    assert fields == {"conditions.froude", "outputs.seastate.Hs_m", "outputs.operability.criteria",
                      "outputs.operability.rule", "variants.n", "variants.seed", "variants.parameters.Cb",
                      "variants.parameters.Cx", "base.particulars.L", "methods"}
    bad.pop("conditions")
    bad["outputs"] = {"seastate": {"Hs_m": [-3], "Tp_s": [9]}}
    with pytest.raises(engine.InputError) as err:
        engine.StudySpec.from_dict(bad)
    fields = {p.field for p in err.value.problems}
    assert "outputs.seastate.Hs_m" in fields and "conditions" not in fields
    with pytest.raises(engine.InputError) as err:
        engine.StudySpec.from_dict({"variant": {}})
    assert [p.field for p in err.value.problems] == ["variant"]
    with pytest.raises(engine.InputError) as err:  # a loaded hull is scaled, not re-shaped
        engine.StudySpec(variants={"parameters": {"Cb": [0.6], "B": [1.0], "L/B": [6.0]}},
                         base={"kind": "example", "example": "box"})
    assert {p.field for p in err.value.problems} == {"variants.parameters.Cb", "variants.parameters"}


def test_the_spec_round_trips_through_json(tmp_path):
    spec = spec_of({"Cb": [0.55, 0.7], "L/B": [5.0, 8.0]}, kind="lhs", n=5, seed=3)
    path = tmp_path / "spec.json"
    path.write_text(spec.to_json())
    back = engine.load_study(path)
    assert back.to_dict() == spec.to_dict() and back.fingerprint() == spec.fingerprint()
    assert make_variants(back) == make_variants(spec)  # the seed fixes the hypercube


def test_a_latin_hypercube_puts_one_point_in_each_stratum():
    n = 7
    vs = make_variants(spec_of({"Cb": [0.55, 0.7], "L/B": [5.0, 8.0]}, kind="lhs", n=n, seed=11))
    for name, (lo, hi) in (("Cb", (0.55, 0.7)), ("L/B", (5.0, 8.0))):
        x = np.array([v.get(name) for v in vs])
        strata = np.floor((x - lo) / (hi - lo) * n).astype(int)
        assert sorted(strata) == list(range(n)), name  # McKay et al. (1979): one sample per interval
    other = make_variants(spec_of({"Cb": [0.55, 0.7], "L/B": [5.0, 8.0]}, kind="lhs", n=n, seed=12))
    assert other != vs


def test_a_grid_is_every_combination_first_parameter_slowest():
    vs = make_variants(spec_of({"Cb": [0.55, 0.6], "L/B": [6.0, 7.0, 8.0]}, kind="grid"))
    assert [dict(v.parameters) for v in vs][:4] == [{"Cb": 0.55, "L/B": 6.0}, {"Cb": 0.55, "L/B": 7.0},
                                                    {"Cb": 0.55, "L/B": 8.0}, {"Cb": 0.6, "L/B": 6.0}]
    rows = engine.StudySpec(variants={"kind": "table", "rows": [{"Cb": 0.6, "B/d": 2.5}, {"Cb": 0.7, "B/d": 3.0}]},
                            base=BASE)
    assert [dict(v.parameters) for v in make_variants(rows)] == [{"Cb": 0.6, "B/d": 2.5}, {"Cb": 0.7, "B/d": 3.0}]


def test_mass_properties_scale_with_the_variant():
    spec = engine.StudySpec(variants={"kind": "table", "parameters": {"L": [200.0], "B/d": [3.0]}},
                            base={"particulars": {"L": 100.0, "B": 15.0, "d": 6.0, "Cb": 0.6, "Cw": 0.75, "KG": 6.0,
                                                  "kyy": 25.0, "kxx": 5.0}, "n_sections": 20})
    h = build_hull(spec, make_variants(spec)[0])
    P = h.particulars
    assert (P.L, P.B, P.d) == (200.0, 15.0, 5.0)
    assert P.KG == pytest.approx(6.0 * 5.0 / 6.0) and P.kyy == pytest.approx(50.0) and P.kxx == pytest.approx(5.0)


def test_a_scaled_hull_is_the_hull_of_the_scaled_dimensions():
    # the modified Wigley of seed 001 scaled by (2, 1.5, 1.2) against the same family built at those dimensions
    base = engine.example_hull("modified-wigley")
    spec = engine.StudySpec(variants={"kind": "table", "parameters": {"L": [2.0 * base.particulars.L],
                                                                      "B": [1.5 * base.particulars.B],
                                                                      "d": [1.2 * base.particulars.d]}},
                            base={"kind": "example", "example": "modified-wigley", "n_sections": 20})
    scaled = build_hull(spec, make_variants(spec)[0])
    P0 = base.particulars
    direct = engine.wigley_hull(2.0 * P0.L, 1.5 * P0.B, 1.2 * P0.d, n_sections=20, KG=1.2 * P0.KG,
                                kxx=1.5 * P0.kxx, kyy=2.0 * P0.kyy, kzz=2.0 * P0.kzz, rho=base.rho)
    hs, hd = scaled.hydrostatics().as_dict(), direct.hydrostatics().as_dict()
    for k in ("volume", "waterplane_area", "kb", "bm", "bml", "Cb", "Cw", "Cm"):
        assert hs[k] == pytest.approx(hd[k], rel=1e-9, abs=1e-12), k  # closed-form scaling of the integrals
    cond = engine.Conditions(froude=0.2, headings_deg=180, wavelength_ratios=[0.8, 1.2])
    opt = engine.StripOptions(n_panels=10)
    rs, rd = engine.solve_strip(scaled, cond, opt), engine.solve_strip(direct, cond, opt)
    # the panels differ a little (placed by arc length on the base contour, then stretched): 1 % is the
    # size of that discretisation difference at 10 panels
    np.testing.assert_allclose(np.abs(rs.rao()[..., 2]), np.abs(rd.rao()[..., 2]), rtol=1e-2)
    np.testing.assert_allclose(rs.added_mass[..., 2, 2], rd.added_mass[..., 2, 2], rtol=1e-2)


def test_results_write_netcdf_and_a_tidy_table(tmp_path, serial):
    ds = serial.to_xarray()
    for name, v in ds.variables.items():
        assert v.attrs.get("long_name") and "units" in v.attrs, name
    serial.to_netcdf(tmp_path / "s.nc")
    back = engine.read_netcdf(tmp_path / "s.nc")
    for name in all_variables(serial.spec):
        assert same(back[name].values, ds[name].values), name
    assert back["reason"].values.tolist() == ds["reason"].values.tolist()
    serial.to_csv(tmp_path / "s.csv")
    lines = (tmp_path / "s.csv").read_text().splitlines()
    per_variant = sum(math.prod(v[1]) for v in all_variables(serial.spec).values())
    assert len(lines) == 1 + len(serial) * per_variant
    head = lines[0].split(",")
    row = dict(zip(head, lines[1].split(",")))
    assert row["quantity"] == "A33" and row["side"] == "formula" and row["units"] == "kg"
    assert float(row["value"]) == ds["A33"].values[0, 0, 0, 0, 0]
    assert json.loads(serial.to_json_table())[1]["status"] == "failed"


def test_the_documented_example_spec_loads():
    from pathlib import Path

    spec = engine.load_study(Path(__file__).resolve().parents[1] / "docs" / "study_example.json")
    assert spec.n_variants == 15 and spec.methods == ("formulas", "strip")  # docs/study.md cites it


def test_lcb_over_l_sets_lcb_and_a_level_trim():
    spec = engine.StudySpec(variants={"kind": "table", "parameters": {"LCB/L": [-0.015, 0.01]}}, base=BASE)
    for v in make_variants(spec):
        h = build_hull(spec, v)
        lcb = h.hydrostatics().lcb
        assert lcb / h.particulars.L == pytest.approx(v.get("LCB/L"), rel=1e-6)  # the synthesis puts LCB at the LCF
        assert h.particulars.LCG == pytest.approx(lcb, rel=1e-6)


def test_a_study_uses_the_frequency_grid_where_its_grid_is_dense():
    # issue 14 item 4: studies solve the 2D sections at STUDY_FREQUENCY_GRID wavenumbers unless told otherwise;
    # a run with at most that many distinct encounter frequencies is solved directly (engine/bem2d/grid.py)
    import dataclasses

    from seasheet.engine.study.spec import STUDY_FREQUENCY_GRID

    default = {f.name: f for f in dataclasses.fields(engine.StudySpec)}["strip_options"].default_factory()
    assert default.frequency_grid == STUDY_FREQUENCY_GRID == 48
    assert spec_of({"Cb": [0.62]}).strip_options.frequency_grid == STUDY_FREQUENCY_GRID  # a dict's missing field
    direct_spec = engine.StudySpec(variants={"kind": "table", "parameters": {"Cb": [0.62]}}, base=BASE,
                                   conditions=CONDITIONS, strip_options={"n_panels": 8, "frequency_grid": 0},
                                   outputs=OUTPUTS)
    assert direct_spec.strip_options.frequency_grid == 0
    # dense: 2 speeds × 2 headings × 30 wavelengths = 120 distinct encounter frequencies > 48
    dense = {"froude": [0.1, 0.2], "headings_deg": [180.0, 120.0],
             "wavelength_ratios": list(np.round(np.geomspace(0.4, 2.5, 30), 4))}
    outs = {"coefficients": {"wavelength_ratios": [1.0], "names": ["B33", "X5"]}}
    spec = engine.StudySpec(variants={"kind": "table", "parameters": {"Cb": [0.62]}}, base=BASE, conditions=dense,
                            strip_options=OPTIONS, outputs=outs)
    r = run_study(spec, InProcess())
    assert r.status == ["ok"]
    P = engine.Particulars(L=100.0, B=15.0, d=6.0, Cb=0.62, Cw=0.75, KG=6.0)
    hull = engine.hull_from_particulars(P, n_sections=20)
    cond = engine.Conditions(**{**dense, "wavelength_ratios": spec.wavelength_ratios})
    k = list(cond.wavelength_ratios).index(1.0)
    grid = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=8, frequency_grid=48))
    direct = engine.solve_strip(hull, cond, engine.StripOptions(n_panels=8))
    assert any("frequency_grid=48" in n for n in grid.notes)
    assert same(r.values("B33")[0, 1, ..., 0], grid.damping[..., k, 2, 2])
    assert same(r.values("X5")[0, 1, ..., 0], np.abs(grid.rao("exact")[..., k, 4]))
    # and it is the grid, not the direct solution: close to it (docs/strip.md's table), not equal
    b_dir = direct.damping[..., k, 2, 2]
    assert not same(r.values("B33")[0, 1, ..., 0], b_dir)
    assert np.max(np.abs(r.values("B33")[0, 1, ..., 0] - b_dir)) < 1e-3 * np.max(np.abs(direct.damping[..., 2, 2]))
