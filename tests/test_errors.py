"""InputError.problems behave as (field, value, allowed) triples, as API.md promises."""

import pytest

from seasheet import engine


def test_problems_unpack_as_triples_and_keep_attributes():
    with pytest.raises(engine.InputError) as info:
        engine.Conditions(froude=-1, headings_deg=float("nan"), wavelength_ratios=0)
    fields = []
    for field, _value, allowed in info.value.problems:
        fields.append(field)
        assert isinstance(allowed, str) and allowed
    assert fields == ["froude", "headings_deg", "wavelength_ratios"]
    p = info.value.problems[0]
    assert (p.field, p.value) == tuple(p)[:2] == (p[0], p[1])
    assert "froude" in str(info.value)


def test_range_warning_is_a_user_warning():
    assert issubclass(engine.RangeWarning, UserWarning)
