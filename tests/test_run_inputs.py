"""engine.RunInputs: the window's inputs as one record whose rules the engine owns."""

import math

import pytest

from seasheet import engine

WIGLEY = dict(L=2.0, B=0.3, d=0.125, Cb=0.56073, Cw=0.69333)  # source: seed 001 Fig. 5 and (247)
COND = dict(froude=(0.0, 0.15), headings_deg=(180.0,), wavelength_ratios=(0.5, 1.0))


def _problems(**kw):
    args = dict(particulars=WIGLEY, conditions=COND, options={}, rho=1000.0, n_sections=60)
    args.update(kw)
    with pytest.raises(engine.InputError) as exc:
        engine.RunInputs.build(**args)
    return {p.field: p for p in exc.value.problems}, exc.value.problems


def test_valid_values_build_the_records():
    ri = engine.RunInputs.build(WIGLEY, COND, {"n_panels": 20}, rho=1000.0, n_sections=40, extrapolation="hold")
    assert ri.particulars == engine.Particulars(**WIGLEY)
    assert ri.conditions == engine.Conditions(**COND) and ri.options == engine.StripOptions(n_panels=20)
    assert (ri.rho, ri.n_sections, ri.extrapolation) == (1000.0, 40, "hold")
    # the field docs the window shows as tooltips come from the record
    info = engine.field_info(engine.RunInputs)
    assert info["rho"][0] == "kg/m³" and "Simpson" in info["n_sections"][1]


def test_every_problem_is_collected_once_at_its_cause():
    by_field, probs = _problems(particulars={**WIGLEY, "L": -2.0, "xf": 0.5, "LCG": 0.9, "Cb": 1.5},
                                conditions={**COND, "froude": (0.1, 1.5)}, options={"n_panels": 2},
                                rho=1.025, n_sections=61, extrapolation="clamp")
    assert set(by_field) == {"L", "Cb", "froude", "n_panels", "rho", "n_sections", "extrapolation"}
    assert len(probs) == len(by_field)  # one error per cause
    # an invalid L raises no knock-on on xf or LCG (both are within ±L/2 of a valid L); an invalid Cb none on Cw
    assert "xf" not in by_field and "LCG" not in by_field and "Cw" not in by_field
    assert "[500, 1100]" in by_field["rho"].allowed
    assert "Simpson" in by_field["n_sections"].allowed and "60 or 62" in by_field["n_sections"].allowed


def test_rules_across_fields_apply_to_valid_fields():
    by_field, _ = _problems(particulars={**WIGLEY, "LCG": 1.5, "xf": -1.2})
    assert "±1 m" in by_field["LCG"].allowed and "xf" in by_field
    by_field, _ = _problems(particulars={k: v for k, v in WIGLEY.items() if k != "B"})
    assert by_field["B"].allowed == "a value (required)" and len(by_field) == 1


@pytest.mark.parametrize("n, near", [(1, "2"), (3, "2 or 4"), (2001, "2000"), (40.5, "40 or 42")])
def test_n_sections_names_the_nearest_even_counts(n, near):
    by_field, _ = _problems(n_sections=n)
    assert by_field["n_sections"].allowed.endswith(f"nearest {near}")
    with pytest.raises(engine.InputError, match=f"nearest {near}"):  # the hull says the same
        engine.example_hull("box").with_sections(n)


def test_one_mass_set_for_formulas_and_strip():
    hull = engine.example_hull("modified-wigley")
    p = hull.particulars
    for name, value in (("KG", 0.09), ("OG", 0.03), ("GM", 0.02), ("GML", 2.5)):
        vals = {**WIGLEY, "LCG": 0.0, "kxx": p.kxx, "kyy": p.kyy, "kzz": p.kzz, name: value}
        ri = engine.RunInputs.build(vals, COND, rho=1000.0, n_sections=60)
        formula_side = ri.on_hull(hull).particulars
        strip_side = ri.hull_for(hull).particulars
        for k in ("KG", "OG", "GM", "GML", "LCG", "kxx", "kyy", "kzz"):
            assert getattr(formula_side, k) == getattr(strip_side, k), (name, k)
        assert getattr(formula_side, name) == pytest.approx(value, rel=1e-12)
        # and follow_mass gives the window's cells the same numbers
        follow = engine.follow_mass(name, value, hull=hull)
        assert all(follow[k] == getattr(strip_side, k) for k in ("KG", "OG", "GM", "GML"))
    # without a hull only OG = d − KG follows
    assert engine.follow_mass("KG", 0.1, d=0.125) == {"KG": 0.1, "OG": 0.125 - 0.1}
    assert engine.follow_mass("GM", 0.1, d=0.125) == {} and engine.follow_mass("KG", math.nan, hull=hull) == {}


def test_hull_for_applies_rho_and_sections():
    hull = engine.example_hull("modified-wigley")
    ri = engine.RunInputs.build({**WIGLEY, "KG": 0.09}, COND, {"section_spacing": "cosine"}, rho=1025.0, n_sections=40)
    run = ri.hull_for(hull)
    assert run.rho == 1025.0 and run.n_sections == 40 and run.section_spacing == "cosine"
    assert run.mass_properties()["KG"] == 0.09
