"""The bilge keels as an input of the run record, and old projects' roll damping (engine/inputs.py).

The keels are the user's input (RunInputs.bilge_keels), so a hull rebuilt without them gets them back in
RunInputs.hull_for. A project saved before roll damping was an option opens, in the CLI as in the GUI
(tests/gui/test_roll_inputs.py), with the user-facing default, Ikeda at 10° (docs/roll.md), and says so.
"""

from __future__ import annotations

import json

import pytest

from seasheet import engine
from seasheet.engine import cli
from seasheet.engine.inputs import RunInputs, project_options

PART = {"L": 2.0, "B": 0.2, "d": 0.125, "Cb": 0.56, "Cw": 0.67}
COND = {"froude": [0.0], "headings_deg": [90.0], "wavelength_ratios": [1.0]}
KEELS = engine.BilgeKeels(0.5, 0.01, 0.1)


def _wigley():
    return engine.example_hull("modified-wigley").with_sections(20)


def test_the_records_keels_go_on_the_runs_hull():
    hull = _wigley()
    with_k = RunInputs.build(PART, COND, bilge_keels=KEELS, n_sections=20).hull_for(hull)
    assert with_k.bilge_keels == KEELS and hull.bilge_keels is None
    # None takes them off a hull that has them; 'hull' (the default) keeps the hull's own
    assert RunInputs.build(PART, COND, bilge_keels=None, n_sections=20).hull_for(with_k).bilge_keels is None
    assert RunInputs.build(PART, COND, n_sections=20).hull_for(with_k).bilge_keels == KEELS


def test_keels_that_are_not_keels_or_do_not_fit_are_refused_by_name():
    with pytest.raises(engine.InputError, match="bilge_keels"):
        RunInputs.build(PART, COND, bilge_keels=(0.5, 0.01))
    too_long = RunInputs.build(PART, COND, bilge_keels=engine.BilgeKeels(5.0, 0.01), n_sections=20)
    with pytest.raises(engine.InputError, match="bilge_keels.x_center"):  # 5 m on a 2 m hull
        too_long.hull_for(_wigley())


def _old_project(tmp_path, drop=("roll_damping", "roll_amplitude_deg", "wave_amplitude_m"), **opts):
    path = engine.save_project(engine.Project(hull=_wigley(), options=engine.StripOptions(**opts)),
                               tmp_path / "p.json")
    doc = json.loads(path.read_text(encoding="utf-8"))
    for k in drop:
        doc["options"].pop(k)
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path, doc


def test_a_project_without_roll_damping_gets_the_user_default(tmp_path):
    path, doc = _old_project(tmp_path)
    assert engine.load_project(path).options.roll_damping == "none"  # the engine's own default stays
    opts, note = project_options(doc, engine.load_project(path).options)
    assert (opts.roll_damping, opts.roll_amplitude_deg) == ("ikeda", 10.0) and "Ikeda" in note and "10°" in note
    # an old file with the linear fraction of critical keeps it, as the CLI always did
    path, doc = _old_project(tmp_path, roll_damping_ratio=0.05)
    opts, note = project_options(doc, engine.load_project(path).options)
    assert (opts.roll_damping_ratio, note) == (0.05, None)


def _cli_options(path):
    args = cli._parser().parse_args(["run", "--project", str(path)])
    _hull, _cond, opts, _src = cli._load(args)
    return cli._options(args, opts)


def test_the_cli_opens_an_old_project_as_the_gui_does_and_says_so_once(tmp_path, capsys):
    path, _doc = _old_project(tmp_path)
    opts = _cli_options(path)
    assert (opts.roll_damping, opts.roll_amplitude_deg) == ("ikeda", 10.0)
    err = capsys.readouterr().err
    assert err.count("saved before roll damping was an option") == 1
    # a project that names its damping keeps it, 'none' too (the GUI saves what the user chose)
    path, _doc = _old_project(tmp_path, drop=(), roll_damping="none")
    assert _cli_options(path).roll_damping == "none"
    assert "saved before roll damping" not in capsys.readouterr().err
