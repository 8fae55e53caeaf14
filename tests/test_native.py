"""The kernels compiled at install (engine/_native.c through engine/native.py, issue 14) against numba's
(green_numba.py, influence_numba.py, farfield/_matmul.py, bem2d/grid.py, formulas/_rao_numba.py): the same
operations, so the same bits, kernel by kernel and for a whole run with its steady forces.

The reference is numba's kernels, which every earlier test and result of the project was made with; each
comparison is array_equal (NaN equal to NaN), not a tolerance."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from seasheet.engine import native

pytestmark = pytest.mark.skipif(os.environ.get("SEASHEET_KERNELS", "").lower() == "numba",
                                reason="SEASHEET_KERNELS=numba: the compiled kernels are switched off")


def same(a, b):
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


def test_the_extension_is_built_and_used():
    # setup.py builds it as an optional extension: a machine with a C compiler (CI) must have it
    assert native.available(), "seasheet.engine._native was not built (setup.py; a C compiler with OpenMP)"
    assert native.lib().seasheet_has_openmp() == 1


def test_exp_e1_kernel_is_numbas_to_the_bit():
    from seasheet.engine.bem2d import green, green_numba

    rng = np.random.default_rng(7)
    n = 60_000
    u = 10 ** rng.uniform(-8, 3, n) * np.exp(1j * rng.uniform(-np.pi, np.pi, n))  # every branch, both half planes
    u = np.concatenate([u, [-2.0 + 0j, -2.0 - 0j, -0.01 + 0j, 0j, complex(np.nan, 1.0), complex(-np.inf, 0.0),
                            64.0 - 0.0j, -0.125 + 0.0j, 1e300 + 1e300j]])
    want = np.empty_like(u)
    green_numba._kernel_serial(u, want, green._TAYLOR, green._SMALL, green._ASYM)
    assert same(green.exp_e1(u, parallel=False), want)
    assert same(green.exp_e1(u, parallel=True), want)


def test_influence_assembly_is_numbas_to_the_bit(monkeypatch):
    from seasheet.engine.bem2d import Section, influence, influence_numba
    from seasheet.engine.bem2d.green import _ASYM, _SMALL, _TAYLOR
    from seasheet.engine.bem2d.solver import _Prepared

    a, b = Section.lewis(0.15, -0.05, 1.0, 16), Section.semicircle(0.7, 16)
    y, z = np.vstack([a.y, b.y, a.y, b.y]), np.vstack([a.z, b.z, a.z, b.z])
    prep = _Prepared(y, z, np.zeros((4, 16)), 4)  # with interior free-surface rows
    K = np.array([1e-3, 0.4, 2.0, 9.0, 80.0, 2000.0])
    for threaded in (False, True):
        monkeypatch.setattr(influence, "use_parallel", lambda t=threaded: t)
        got = influence.assemble_fused(K, prep)
        ns, P, N = prep.SR["sym"].shape
        out = [np.empty((K.size, ns, P, N), complex) for _ in range(4)]
        rep, ptr, targets = prep.groups
        influence_numba._assemble_serial(K, prep.Zs, prep.sgs, prep.Zm, prep.sgm, prep.Pf, prep.yn, prep.zn, prep.c,
                                         prep.s, prep.L0s, prep.L0m, prep.SR["sym"], prep.DR["sym"], prep.SR["anti"],
                                         prep.DR["anti"], N, rep, ptr, targets, *out, _TAYLOR, _SMALL, _ASYM)
        for g, w in zip(got["sym"] + got["anti"], (out[0], out[1], out[2], out[3])):
            assert same(g, w)


def test_stacked_matmul_and_grid_interpolation_are_numbas_to_the_bit():
    from seasheet.engine.bem2d import grid
    from seasheet.engine.farfield import _matmul, kochin3d

    rng = np.random.default_rng(11)
    a = rng.normal(size=(5, 7, 9)) + 1j * rng.normal(size=(5, 7, 9))
    b = rng.normal(size=(5, 9, 4)) + 1j * rng.normal(size=(5, 9, 4))
    assert same(kochin3d._stacked_matmul(a, b), _matmul.stacked_matmul(a, b, np.empty((5, 7, 4), complex)))
    T = rng.normal(size=(12, 3, 5, 5)) + 1j * rng.normal(size=(12, 3, 5, 5))
    kg = np.geomspace(0.1, 10.0, 12)
    K = np.concatenate([rng.uniform(0.1, 10.0, 9), kg[[0, 5, 11]]])
    idx, w = grid.lagrange_weights(kg, K)
    want = np.empty((K.size, 3, 5, 5), complex)
    grid._kernel()(T, np.ascontiguousarray(idx, dtype=np.int64), np.ascontiguousarray(w), want)
    assert same(grid.interpolate({"sym": T}, kg, K)["sym"], want)


def test_formula_solve_is_numbas_to_the_bit():
    from seasheet.engine.formulas import _rao_numba, rao

    rng = np.random.default_rng(5)
    n = 500
    w = rng.uniform(0.1, 3.0, n)
    A33, A55, B33, B55, A35, B35 = (rng.uniform(0.0, 1e3, n) for _ in range(6))
    E3, E5 = (rng.normal(size=n) + 1j * rng.normal(size=n) for _ in range(2))
    x3, x5 = rao.heave_pitch_rao(w, 900.0, 4e4, A33, A55, B33, B55, 5e3, -300.0, -300.0, 2e6, E3, E5, A35=A35, B35=B35)
    y3, y5 = np.empty(n, complex), np.empty(n, complex)
    _rao_numba._solve2(w, 900.0, 4e4, A33, A55, B33, B55, A35, B35, 5e3, -300.0, -300.0, 2e6, E3, E5, y3, y5)
    assert same(x3, y3) and same(x5, y5)
    # a singular system raises as numba's does
    with pytest.raises(ZeroDivisionError):
        rao.heave_pitch_rao(np.zeros(1), 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1j, 1j)


_RUN = """
import json, sys
import numpy as np
from seasheet import engine
h = engine.example_hull("s175").with_sections(16)
c = engine.Conditions(froude=[0.0, 0.2], headings_deg=[180.0, 120.0, 60.0], wavelength_ratios=[0.5, 1.0, 1.6])
r = engine.solve_strip(h, c, engine.StripOptions(n_panels=10, roll_damping="ikeda"))
out = {"rao": r.rao("exact"), "A": r.added_mass, "E": r.exciting("nsm"), "R": r.added_resistance("exact", "free"),
       "Y": r.steady("exact", "fixed").sway_force}
f = engine.solve_formulas(h.particulars, c)
out["X5"] = f.rao_pitch
print(json.dumps({k: [np.asarray(v).real.ravel().tolist(), np.asarray(v).imag.ravel().tolist()]
                  for k, v in out.items()}))
print("numba" in sys.modules, file=sys.stderr)
"""


def test_a_whole_run_is_numbas_to_the_bit():
    # the S-175 (transom, cut bulb, forward speed, viscous roll, far field, formulas) in two fresh processes
    runs = {}
    for kernels in ("numba", ""):
        env = dict(os.environ, SEASHEET_KERNELS=kernels, PYTHONWARNINGS="ignore")
        p = subprocess.run([sys.executable, "-c", _RUN], env=env, capture_output=True, text=True, check=True,
                           timeout=900)
        runs[kernels] = (json.loads(p.stdout.strip().splitlines()[-1]), p.stderr.strip().splitlines()[-1])
    (nb, nb_mods), (c, c_mods) = runs["numba"], runs[""]
    assert nb_mods == "True" and c_mods == "False"  # numba's kernels ran in one, the compiled C in the other
    assert nb.keys() == c.keys()
    for k in nb:
        x, y = np.array(nb[k], dtype=float), np.array(c[k], dtype=float)
        assert np.isfinite(x).any(), k
        assert same(x, y), k
