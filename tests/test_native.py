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


def test_the_library_has_no_fused_multiply_add():
    # -ffp-contract=off keeps numba's bits; GCC 12 still emits vfmaddsub for complex products it vectorises in
    # an x86-64-v3 clone (engine/_native.c, HOT), so the clones are built without the vectoriser: none may remain
    import shutil

    objdump = shutil.which("objdump")
    if objdump is None or sys.platform != "linux":
        pytest.skip("objdump (binutils) is not installed")
    from seasheet.engine import _native

    text = subprocess.run([objdump, "-d", _native.__file__], capture_output=True, text=True, check=True).stdout
    fused = [line for line in text.splitlines() if "\tvfm" in line or "\tvfnm" in line]
    assert "seasheet_assemble" in text and not fused, fused[:5]


# numba's references are computed in a child process with SEASHEET_KERNELS=numba (numba's kernels there, as
# on a machine without the extension), so a failure in either implementation shows as a failed test
_REFERENCES = """
import sys
import numpy as np
sys.path.insert(0, sys.argv[2])
import native_cases as cases
from seasheet.engine.bem2d import green, green_numba, influence_numba
from seasheet.engine.bem2d.green import _ASYM, _SMALL, _TAYLOR
from seasheet.engine.farfield import _matmul
from seasheet.engine.bem2d import grid
from seasheet.engine.formulas import _rao_numba
out = {}
u = cases.kernel_points()
out["e1"] = np.empty_like(u)
green_numba._kernel_serial(u, out["e1"], _TAYLOR, _SMALL, _ASYM)
prep, K = cases.assembly_case()
ns, P, N = prep.SR["sym"].shape
mats = [np.empty((K.size, ns, P, N), complex) for _ in range(4)]
rep, ptr, targets = prep.groups
influence_numba._assemble_serial(K, prep.Zs, prep.sgs, prep.Zm, prep.sgm, prep.Pf, prep.yn, prep.zn, prep.c, prep.s,
                                 prep.L0s, prep.L0m, prep.SR["sym"], prep.DR["sym"], prep.SR["anti"], prep.DR["anti"],
                                 N, rep, ptr, targets, *mats, _TAYLOR, _SMALL, _ASYM)
out.update(Ss=mats[0], Ds=mats[1], Sa=mats[2], Da=mats[3])
a, b = cases.matmul_case()
out["mm"] = _matmul.stacked_matmul(a, b, np.empty((a.shape[0], a.shape[1], b.shape[2]), complex))
for tag, (Dt, kk, bb, uniform) in cases.kochin_ends_cases().items():
    out["ke_" + tag] = _matmul.kochin_ends(Dt, kk, bb, np.empty((Dt.shape[0], Dt.shape[1] // 3, kk.shape[1]), complex),
                                           uniform, float(bb[1] - bb[0]))
T, kg, Kq = cases.grid_case()
idx, w = grid.lagrange_weights(kg, Kq)
out["ws"] = np.empty((Kq.size,) + T.shape[1:], complex)
grid._kernel()(T, np.ascontiguousarray(idx, dtype=np.int64), np.ascontiguousarray(w), out["ws"])
args = cases.solve2_case()
out["x3"], out["x5"] = np.empty(args[0].size, complex), np.empty(args[0].size, complex)
_rao_numba._solve2(*args, out["x3"], out["x5"])
np.savez(sys.argv[1], **out)
print("numba" in sys.modules)
"""


@pytest.fixture(scope="module")
def numba_refs(tmp_path_factory):
    folder = tmp_path_factory.mktemp("numba_refs")
    (folder / "native_cases.py").write_text(_CASES)
    path = folder / "refs.npz"
    env = dict(os.environ, SEASHEET_KERNELS="numba")
    p = subprocess.run([sys.executable, "-c", _REFERENCES, str(path), str(folder)], env=env, capture_output=True,
                       text=True, timeout=900)
    assert p.returncode == 0, p.stderr[-3000:]
    assert p.stdout.strip().splitlines()[-1] == "True"  # numba's kernels made them
    sys.path.insert(0, str(folder))
    try:
        import native_cases
    finally:
        sys.path.remove(str(folder))
    return dict(np.load(path)), native_cases


_CASES = """
import numpy as np


def kernel_points():
    rng = np.random.default_rng(7)
    n = 60_000
    u = 10 ** rng.uniform(-8, 3, n) * np.exp(1j * rng.uniform(-np.pi, np.pi, n))  # every branch, both half planes
    return np.concatenate([u, [-2.0 + 0j, -2.0 - 0j, -0.01 + 0j, 0j, complex(np.nan, 1.0), complex(-np.inf, 0.0),
                               64.0 - 0.0j, -0.125 + 0.0j, 1e300 + 1e300j]])


def assembly_case():
    from seasheet.engine.bem2d import Section
    from seasheet.engine.bem2d.solver import _Prepared

    a, b = Section.lewis(0.15, -0.05, 1.0, 16), Section.semicircle(0.7, 16)
    y, z = np.vstack([a.y, b.y, a.y, b.y]), np.vstack([a.z, b.z, a.z, b.z])
    return _Prepared(y, z, np.zeros((4, 16)), 4), np.array([1e-3, 0.4, 2.0, 9.0, 80.0, 2000.0])


def matmul_case():
    rng = np.random.default_rng(11)
    return (rng.normal(size=(5, 7, 9)) + 1j * rng.normal(size=(5, 7, 9)),
            rng.normal(size=(5, 9, 4)) + 1j * rng.normal(size=(5, 9, 4)))


def kochin_ends_cases():
    # the far field's panel-end sums: equally spaced panel ends (the running product) and unequal ones
    rng = np.random.default_rng(17)
    Dt = rng.normal(size=(3, 12, 7)) + 1j * rng.normal(size=(3, 12, 7))
    kk = rng.uniform(-60.0, 60.0, size=(3, 42))  # four-node blocks and a remainder of two
    return {"uniform": (Dt, kk, np.linspace(-1.0, 1.0, 7), True),
            "unequal": (Dt, kk, np.sort(rng.uniform(-1.0, 1.0, 7)), False)}


def grid_case():
    rng = np.random.default_rng(13)
    T = rng.normal(size=(12, 3, 5, 5)) + 1j * rng.normal(size=(12, 3, 5, 5))
    kg = np.geomspace(0.1, 10.0, 12)
    return T, kg, np.concatenate([rng.uniform(0.1, 10.0, 9), kg[[0, 5, 11]]])


def solve2_case():
    rng = np.random.default_rng(5)
    n = 500
    w = rng.uniform(0.1, 3.0, n)
    A33, A55, B33, B55, A35, B35 = (rng.uniform(0.0, 1e3, n) for _ in range(6))
    E3, E5 = (rng.normal(size=n) + 1j * rng.normal(size=n) for _ in range(2))
    return (w, 900.0, 4e4, A33, A55, B33, B55, A35, B35, 5e3, -300.0, -300.0, 2e6, E3, E5)
"""


def test_exp_e1_kernel_is_numbas_to_the_bit(numba_refs):
    from seasheet.engine.bem2d import green

    refs, cases = numba_refs
    u = cases.kernel_points()
    assert same(green.exp_e1(u, parallel=False), refs["e1"])
    assert same(green.exp_e1(u, parallel=True), refs["e1"])


def test_influence_assembly_is_numbas_to_the_bit(numba_refs, monkeypatch):
    from seasheet.engine.bem2d import influence

    refs, cases = numba_refs
    prep, K = cases.assembly_case()
    for threaded in (False, True):
        monkeypatch.setattr(influence, "use_parallel", lambda t=threaded: t)
        got = influence.assemble_fused(K, prep)
        for g, name in zip(got["sym"] + got["anti"], ("Ss", "Ds", "Sa", "Da")):
            assert same(g, refs[name]), (threaded, name)


def test_stacked_matmul_and_grid_interpolation_are_numbas_to_the_bit(numba_refs):
    from seasheet.engine.bem2d import grid
    from seasheet.engine.farfield import kochin3d

    refs, cases = numba_refs
    assert same(kochin3d._stacked_matmul(*cases.matmul_case()), refs["mm"])
    T, kg, K = cases.grid_case()
    assert same(grid.interpolate({"sym": T}, kg, K)["sym"], refs["ws"])


def test_far_field_panel_end_sums_are_numbas_to_the_bit(numba_refs):
    from seasheet.engine.farfield import kochin3d

    refs, cases = numba_refs
    for tag, (Dt, kk, bb, uniform) in cases.kochin_ends_cases().items():
        d = np.diff(bb)
        assert uniform == bool(np.allclose(d, d[0], rtol=1e-12, atol=0.0))  # the path the evaluator takes
        got = kochin3d._panel_end_sums(Dt, kk, bb)
        assert same(got, refs["ke_" + tag]), tag
        # and the sums they stand for, to round-off: numpy's exponentials and products
        F = Dt.shape[1] // 3
        G = np.einsum("nrb,nbk->nrk", Dt, np.exp(1j * kk[:, None, :] * bb[None, :, None]))
        r = (1.0 / (1j * kk))[:, None, :]
        np.testing.assert_allclose(got, ((G[:, 2 * F:] * r - G[:, F:2 * F]) * r + G[:, :F]) * r, rtol=1e-12, atol=1e-12)


def test_formula_solve_is_numbas_to_the_bit(numba_refs):
    from seasheet.engine.formulas import rao

    refs, cases = numba_refs
    w, m, i55, A33, A55, B33, B55, A35, B35, C33, C35, C53, C55, E3, E5 = cases.solve2_case()
    x3, x5 = rao.heave_pitch_rao(w, m, i55, A33, A55, B33, B55, C33, C35, C53, C55, E3, E5, A35=A35, B35=B35)
    assert same(x3, refs["x3"]) and same(x5, refs["x5"])
    # a singular system raises as numba's does (ZeroDivisionError)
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
