"""Batched 2D section solver: radiation and direct diffraction, seed 001 §2-§3, §6.1.

Every section of a PanelSet and every frequency of a run go through numpy at once: the K-independent
Rankine parts of the influence matrices once per section, the wave parts per frequency chunk, one
batched ``np.linalg.solve`` over (chunk, n_sec, N, N) complex systems.

Definitions (what ``solve_batch`` returns; the strip synthesis codes against these)
--------------------------------------------------------------------------------
Axes of seed 001: y starboard, z down; each section is the starboard half contour, keel (y = 0) to
waterline (z = 0), panels j = 1..N, outward normal (n_y, n_z) into the fluid (PanelSet.normals_2d).
Time factor e^{iωt}; K = ω²/g is the encounter wavenumber; free surface ∂φ/∂z + Kφ = 0 (11).

* ``phi[f, s, m, j]``: the 2D potential on panel j (constant-panel value), m = 0..3 for modes
  1..4 with ∂φ_m/∂n = n_m: [n_x (symmetric), n_y (antisymmetric), n_z (symmetric),
  n_4 = y n_z − z n_y (antisymmetric, roll about O)]. These are seed 001 (15) with m_j = 0 (17):
  the velocity potential of a unit-velocity oscillation is φ_m (the motion X_m gives iωX_m φ_m).
  Units: m for modes 1-3, m² for mode 4. The port half follows by symmetry: φ(−y) = ±φ(y).
* ``phi7c``, ``phi7s``: φ7^C and φ7^S of (23) on the starboard panels, solved directly with the body
  conditions (24) (including ñ_z = n_z + i n_x cos β); φ7 = (φ7^C + φ7^S) e^{iℓx}, ℓ = −k0 cos β.
  The port half: φ7^C(−y) = φ7^C(y), φ7^S(−y) = −φ7^S(y). The panel value solves the collocation
  equation with the panel mean of ∂φ7/∂n (exact panel integrals, (42)).
* ``radiation_integral[f, s, j, k]`` = ∫_{S_H} φ_k n_j ds over the WHOLE submerged contour (both
  halves), j, k = modes 1..4; zero between a symmetric and an antisymmetric mode.
* ``added_mass`` = −Re(radiation_integral), ``damping`` = ω Im(radiation_integral), ω = √(gK), so that
  A_jk + B_jk/(iω) = −ρ ∫ φ_k n_j ds (seed 001 (61)) with ρ = 1: per unit length, m² (·m, ·m² for
  the roll rows/columns). Multiply by ρ for N·s²/m² (added mass) and N·s/m² (damping).
* ``kochin[f, s]`` = [σ1, μ2, σ3, μ4] of (116)-(118): σ ± iμ = ∫_{S_H} (∂φ/∂n − φ ∂/∂n) e^{−Kζ ± iKη} ds
  over the whole contour; far away φ_m → i (σ_m ± iμ_m) e^{−Kz − iK|y|} as y → ±∞, hence the energy
  identity B_mm = ρω|σ_m|² (or |μ_m|²).
* ``kochin7[f, s]`` = [σ7, μ7] of (119)-(129) without e^{iℓx}; ``kochin7_nsm`` the same from (130)-(131)
  with c_β of (27) and z_s = A/B. The dipole term of the Kochin integral uses the 2D normal (n_z,
  not ñ_z, in the e_n part; the 2D Green identity needs it).
* ``failed[f]``: True where K is ≤ 0 or NaN, or a system was singular; those entries are NaN.
  K = +inf is the high-frequency limit (φ = 0 on the free surface): damping and Kochin functions 0.
* Degenerate sections (PanelSet.degenerate) give zeros everywhere.

Irregular frequencies (``irregular="remove"``): M extra collocation points on the interior free
surface z = 0, 0 < y < b (Ohmatsu's method, the "extra points" of seed 001's ref. [3]). There the
same Green identity gives 0 in place of πφ(P) (the point lies outside the fluid); the (N + M) × N
system is solved in the least-squares sense through its normal equations. The rows of a section are
weighted by a smoothstep from 0 at 0.5 to 1 at 0.75 of the lowest first irregular K its enclosing
rectangle allows (``FS_RAMP``), so they cost nothing at low K and leave no step in the curves.
``"keep"`` solves the plain N × N system (31). docs/bem2d.md says why this choice and shows the effect.

Work sharing: entries with equal K share their matrices and one factorisation (their diffraction
problems become extra right-hand sides); a K with at most two entries is solved 4 columns wide, apart from
the K a chunk's headings share at U = 0 (the same bits as at the chunk's full width); sections with
identical nodes share one wave-part assembly; the K-independent parts are cached per PanelSet.
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np

from .. import constants, native
from ..errors import Problems
from ..native import spare_core as use_parallel
from . import grid as _grid
from .influence import assemble_fused, rankine_segment, section_groups, wave_fc_fs, wave_geometry
from .kochin import diffraction_kochin, diffraction_sources, nsm_kochin, radiation_kochin

IRREGULAR_CHOICES = ("remove", "keep")
FS_RAMP = (0.5, 0.75)  # free-surface rows off below 0.5, full from 0.75 of the first-irregular-K bound
_CHUNK_ELEMENTS = 1_500_000  # complex elements per wave-term array in one frequency chunk


@dataclass(frozen=True, eq=False)
class BatchSolution:
    """Solutions of one PanelSet at n_freq entries; see the module docstring for every definition."""

    K: np.ndarray
    """(n_freq,) encounter wavenumbers ω²/g, 1/m."""
    phi: np.ndarray
    """(n_freq, n_sec, 4, N) complex radiation potentials φ_1..φ_4 on the starboard panels."""
    phi7c: np.ndarray | None
    """(n_freq, n_sec, N) complex symmetric part of φ7 (23)-(24); None when radiation only."""
    phi7s: np.ndarray | None
    """(n_freq, n_sec, N) complex antisymmetric part of φ7; None when radiation only."""
    radiation_integral: np.ndarray
    """(n_freq, n_sec, 4, 4) complex ∫ φ_k n_j ds over the whole contour."""
    added_mass: np.ndarray
    """(n_freq, n_sec, 4, 4) −Re ∫ φ_k n_j ds (ρ = 1)."""
    damping: np.ndarray
    """(n_freq, n_sec, 4, 4) ω Im ∫ φ_k n_j ds (ρ = 1), ω = √(gK)."""
    kochin: np.ndarray
    """(n_freq, n_sec, 4) complex [σ1, μ2, σ3, μ4] (116)-(118)."""
    kochin7: np.ndarray | None
    """(n_freq, n_sec, 2) complex [σ7, μ7] (119)-(129); None when radiation only."""
    kochin7_nsm: np.ndarray | None
    """(n_freq, n_sec, 2) complex [σ7, μ7] of the NSM (130)-(131); None when radiation only."""
    failed: np.ndarray
    """(n_freq,) bool, True where the entry is NaN."""
    k0: np.ndarray | None = None
    """(n_freq,) incident wavenumbers of the diffraction problem, or None."""
    beta: np.ndarray | None = None
    """(n_freq,) headings, rad, or None."""
    g: float = constants.G
    """Gravity used for ω = √(gK), m/s²."""
    irregular: str = "remove"
    """How irregular frequencies were treated."""


class _Prepared:
    """K-independent geometry and Rankine influence parts of the non-degenerate sections."""

    def __init__(self, y, z, nx, n_fs):
        # y, z: (ns, N+1); nx: (ns, N)
        N = y.shape[1] - 1
        self.N, self.M = N, n_fs
        self.y, self.z = y, z
        self.groups = section_groups(y, z)  # identical sections share one assembly
        w = y + 1j * z
        wm = -np.conj(w)  # mirrored (port) nodes
        dy, dz = np.diff(y, axis=1), np.diff(z, axis=1)
        D = np.hypot(dy, dz)
        safe = np.where(D > 0, D, 1.0)
        self.c, self.s, self.D = np.where(D > 0, dy / safe, 1.0), np.where(D > 0, dz / safe, 0.0), D
        ny, nz = -self.s, self.c  # (33)
        ym, zm = 0.5 * (y[:, 1:] + y[:, :-1]), 0.5 * (z[:, 1:] + z[:, :-1])
        self.n = {"x": nx, "y": ny, "z": nz}
        n4 = ym * nz - zm * ny
        # modes per symmetry class: sym [1, 3], anti [2, 4]; (ns, N, 2)
        self.v_sym = np.stack([nx, nz], axis=-1).astype(complex)
        self.v_anti = np.stack([ny, n4], axis=-1).astype(complex)
        self.nj_sym, self.nj_anti = self.v_sym.real, self.v_anti.real
        # collocation points: panel midpoints, then M points on the interior free surface  # P: (ns, N+M)
        b = y[:, -1]
        frac = (np.arange(n_fs) + 0.5) / max(n_fs, 1)
        P = np.concatenate([ym + 1j * zm, b[:, None] * frac[None, :] + 0j], axis=1)
        self.P = P
        self.Pf = np.ascontiguousarray(P)  # the fused assembly's separable e^{−KZ} (influence._assemble_item)
        self.yn, self.zn = np.ascontiguousarray(y, dtype=float), np.ascontiguousarray(z, dtype=float)
        a_s, b_s = w[:, :-1], w[:, 1:]
        a_m, b_m = wm[:, 1:], wm[:, :-1]  # mirrored panel, travelled so that its normal points out
        I1, J1 = rankine_segment(P, a_s, b_s)
        I2, J2 = rankine_segment(np.conj(P), a_s, b_s)
        idx = np.arange(N)
        J1[:, idx, idx] = 0.0  # self panel: the jump is the π φ(P) term of (29)
        SR_s, DR_s = I1 - I2, J1 - J2  # log R − log R1: (ns, P, N)
        I1, J1 = rankine_segment(P, a_m, b_m)
        I2, J2 = rankine_segment(np.conj(P), a_m, b_m)
        SR_m, DR_m = I1 - I2, J1 - J2
        self.SR = {"sym": SR_s + SR_m, "anti": SR_s - SR_m}
        self.DR = {"sym": DR_s + DR_m, "anti": DR_s - DR_m}
        # wave-term geometry at starboard and mirrored nodes: (ns, P, N+1)
        self.Zs, self.sgs, ls, ths = wave_geometry(P, w)
        self.Zm, self.sgm, lm, thm = wave_geometry(P, wm)
        c, s = self.c[:, None, :], self.s[:, None, :]
        self.cb, self.sb = c, s
        self.L0s = s * np.diff(ls, axis=-1) - c * np.diff(ths, axis=-1)
        self.L0m = s * np.diff(lm, axis=-1) + c * np.diff(thm, axis=-1)
        # Below the first irregular frequency of the enclosing rectangle (half-breadth b_max = max y,
        # draught d = max z) no section has one: K1 ≥ m coth(m d), m = π/(2 b_max) (docs/bem2d.md, "Irregular frequencies";
        # the Dirichlet-lid eigenvalue only grows when the interior domain shrinks). The free-surface
        # rows are weighted by w = 0 below FS_RAMP[0]·K1_bound (the plain system, which is clean there)
        # rising smoothly to 1 at FS_RAMP[1]·K1_bound, so the curves stay smooth through the switch.
        bmax, dmax = y.max(axis=1), z.max(axis=1)
        m = np.pi / (2.0 * bmax)
        self.irregular_bound = m / np.tanh(m * dmax)  # (ns,) lower bound of the first irregular K

    def fs_weight(self, K):
        """(n_k, ns) weight of the free-surface rows: 0 well below the bound, 1 from FS_RAMP[1] of it."""
        r = (K[:, None] / self.irregular_bound[None, :] - FS_RAMP[0]) / (FS_RAMP[1] - FS_RAMP[0])
        r = np.clip(r, 0.0, 1.0)
        return r * r * (3.0 - 2.0 * r)  # smoothstep

    def without_fs_rows(self):
        """The same sections with the panel rows only (no interior free-surface points), built once."""
        if self.M == 0:
            return self
        if "_regular" in self.__dict__:
            return self._regular
        other = object.__new__(_Prepared)
        other.__dict__.update(self.__dict__)
        N = self.N
        other.M = 0
        other.P = self.P[:, :N]
        for name in ("Zs", "sgs", "Zm", "sgm", "L0s", "L0m", "Pf"):
            setattr(other, name, np.ascontiguousarray(getattr(self, name)[:, :N]))
        other.SR = {k: np.ascontiguousarray(v[:, :N]) for k, v in self.SR.items()}
        other.DR = {k: np.ascontiguousarray(v[:, :N]) for k, v in self.DR.items()}
        self._regular = other
        return other

    def matrices(self, K):
        """S and A = πI + D per symmetry class for finite K > 0, (n_k, ns, P, N) complex (31)."""
        fused = assemble_fused(K, self)
        if fused is not None:
            return fused
        FCs, FSs = wave_fc_fs(K, self.Zs, self.sgs)
        dFCs, dFSs = np.diff(FCs, axis=-1), np.diff(FSs, axis=-1)
        del FCs, FSs
        FCm, FSm = wave_fc_fs(K, self.Zm, self.sgm)
        dFCm, dFSm = np.diff(FCm, axis=-1), np.diff(FSm, axis=-1)
        del FCm, FSm
        inv = (2.0 / np.asarray(K, dtype=float))[:, None, None, None]
        c, s = self.cb, self.sb
        Sws = inv * (s * dFCs - c * dFSs + self.L0s)  # (34), (37) on the starboard panel
        Swm = inv * (s * dFCm + c * dFSm + self.L0m)  # the mirrored panel (δ → −δ, ends swapped)
        Dws, Dwm = 2.0 * dFSs, -2.0 * dFSm
        out = {}
        idx = np.arange(self.N)
        for key, sign in (("sym", 1.0), ("anti", -1.0)):
            S = self.SR[key] + Sws + sign * Swm
            A = self.DR[key] + Dws + sign * Dwm
            A[..., idx, idx] += np.pi
            out[key] = (S, A)
        return out

    def rankine_only(self, n_k):
        """S and A = πI + D of the high-frequency limit φ = 0 on z = 0 (G = log R − log R1), panel rows only."""
        N = self.N
        out = {}
        for key in ("sym", "anti"):
            A = self.DR[key][:, :N, :].astype(complex)
            A[:, np.arange(N), np.arange(N)] += np.pi
            S = self.SR[key][:, :N, :].astype(complex)
            out[key] = (np.broadcast_to(S, (n_k,) + S.shape), np.broadcast_to(A, (n_k,) + A.shape))
        return out


_SPLIT_MIN = 200_000  # complex elements of S below which a chunk's solves stay on one thread


def _solve(S, A, v, least_squares):
    """Solve A φ = S v (A = πI + D, (31)); S, A: (n, …, P, N); v: (n, …, N, r). Returns (n, …, N, r).

    With P > N rows (interior free-surface points) in the least-squares sense (normal equations). On a
    machine with a core to spare (engine.native.spare_core) the second half of the n frequencies goes to a
    helper thread: every system is still solved by itself, by the same LAPACK call, so the results are the
    same bits as on one thread (tests/test_bem2d_identities.py), in about 0.55 of the time (benchmarks/profile.md).
    """
    n = S.shape[0]
    if n >= 2 and S.size >= _SPLIT_MIN and use_parallel():
        h = n // 2
        later = native.helper_thread().submit(_solve_one_thread, S[h:], A[h:], v[h:], least_squares)
        try:
            first = _solve_one_thread(S[:h], A[:h], v[:h], least_squares)
        finally:
            second = later.result()  # waits (and raises LinAlgError as the one-thread solve would)
        return np.concatenate([first, second])
    return _solve_one_thread(S, A, v, least_squares)


def _solve_one_thread(S, A, v, least_squares):
    """:func:`_solve` on the calling thread."""
    rhs = S @ v
    if least_squares:
        AH = np.conj(np.swapaxes(A, -1, -2))
        return np.linalg.solve(AH @ A, AH @ rhs)
    return np.linalg.solve(A, rhs)


def _validate(panels, K, k0, beta, irregular):
    p = Problems()
    for name in ("y", "z", "nx", "degenerate"):
        if not hasattr(panels, name):
            p.add("panels", type(panels).__name__, "an engine.geometry.PanelSet")
            p.raise_if_any()
    K = np.asarray(K, dtype=float)
    if K.ndim != 1:
        p.add("K", K.shape, "a 1D array of encounter wavenumbers (n_freq,)")
    if (k0 is None) != (beta is None):
        p.add("k0/beta", (k0 is None, beta is None), "both given (diffraction) or both None (radiation only)")
    if k0 is not None and beta is not None:
        k0 = np.asarray(k0, dtype=float)
        beta = np.asarray(beta, dtype=float)
        if k0.shape != K.shape:
            p.add("k0", k0.shape, f"the shape of K {K.shape}")
        if beta.shape != K.shape:
            p.add("beta", beta.shape, f"the shape of K {K.shape}")
    if irregular not in IRREGULAR_CHOICES:
        p.add("irregular", irregular, f"one of {IRREGULAR_CHOICES}")
    y, z = np.asarray(panels.y, dtype=float), np.asarray(panels.z, dtype=float)
    if y.ndim != 2 or y.shape != z.shape or y.shape[1] < 2:
        p.add("panels.y/z", (y.shape, z.shape), "(n_sec, N+1) node arrays of equal shape, N ≥ 1")
    p.raise_if_any()
    return K, k0, beta


_PREPARED = weakref.WeakKeyDictionary()  # PanelSet -> {M: _Prepared}: the K-independent parts, reused


def _prepared(panels, live, y, z, nx, M):
    """The K-independent parts for these panels, computed once per PanelSet (a run calls in chunks)."""
    try:
        per = _PREPARED.setdefault(panels, {})
    except TypeError:  # not weak-referenceable: no cache
        per = {}
    key = (M, live.tobytes())
    if key not in per:
        per.clear()
        per[key] = _Prepared(y[live], z[live], nx[live], M)
    return per[key]


def default_fs_points(n_panels: int) -> int:
    """Number of interior free-surface points used by ``irregular="remove"`` for N panels."""
    return max(4, n_panels // 6)


def solve_batch(panels, K, *, k0=None, beta=None, irregular="remove", g=None, n_fs_points=None, k_grid=None):
    """Solve radiation (modes 1-4) and, with k0 and beta, direct diffraction for every section and K.

    panels: engine.geometry.PanelSet; K: (n_freq,) encounter wavenumbers ω²/g (1/m), +inf for the
    high-frequency limit; k0, beta: (n_freq,) incident wavenumber (1/m) and heading (rad) per entry for
    (22)-(24), or None (radiation only); irregular: "remove" or "keep"; g: gravity for ω = √(gK) in
    ``damping`` (None: engine.constants.G); n_fs_points: interior free-surface points per half section
    for "remove" (None: ``default_fs_points(N)``); k_grid: None (the direct solution at every K) or
    ascending, log-evenly spaced wavenumbers spanning every finite K: the frequency-grid mode of
    :mod:`engine.bem2d.grid` (the solution operators at k_grid, interpolated in log K). Invalid input raises
    engine.InputError. Returns a :class:`BatchSolution` (definitions in this module's docstring).
    """
    K, k0, beta = _validate(panels, K, k0, beta, irregular)
    g = constants.G if g is None else float(g)
    diffraction = k0 is not None
    y_all = np.asarray(panels.y, dtype=float)
    z_all = np.asarray(panels.z, dtype=float)
    nx_all = np.asarray(panels.nx, dtype=float)
    ns_all, N = y_all.shape[0], y_all.shape[1] - 1
    nf = K.shape[0]
    dgn = np.asarray(panels.degenerate, dtype=bool) | ~(np.max(y_all, axis=1) > 0) | ~(np.max(z_all, axis=1) > 0)
    live = np.flatnonzero(~dgn)

    phi = np.zeros((nf, ns_all, 4, N), complex)
    R = np.zeros((nf, ns_all, 4, 4), complex)
    koch = np.zeros((nf, ns_all, 4), complex)
    phi7c = np.zeros((nf, ns_all, N), complex) if diffraction else None
    phi7s = np.zeros((nf, ns_all, N), complex) if diffraction else None
    koch7 = np.zeros((nf, ns_all, 2), complex) if diffraction else None
    failed = ~(K > 0) | np.isnan(K)
    if diffraction:
        failed |= ~np.isfinite(k0) | ~np.isfinite(beta) | (k0 < 0)

    if live.size:
        M = (default_fs_points(N) if n_fs_points is None else int(n_fs_points)) if irregular == "remove" else 0
        prep = _prepared(panels, live, y_all, z_all, nx_all, M)
        prep_reg = prep.without_fs_rows()  # cached on prep like prep itself
        ok = np.flatnonzero(~failed)
        ok = ok[np.argsort(K[ok], kind="stable")]  # equal K values land in one chunk
        per_k = live.size * (N + M) * (N + 1)
        chunk = max(1, _CHUNK_ELEMENTS // per_k)
        ops = None if k_grid is None else (_grid_operators(prep, prep_reg, np.asarray(k_grid, float)), k_grid)
        for start in range(0, ok.size, chunk):
            sel = ok[start:start + chunk]
            fin = np.isfinite(K[sel])
            need = fin & np.any(K[sel][:, None] > FS_RAMP[0] * prep.irregular_bound[None, :], axis=1)
            groups = ((sel[need], prep, True), (sel[fin & ~need], prep_reg, True), (sel[~fin], prep_reg, False))
            if ops is not None:  # grid mode: every finite K from the interpolated operators
                groups = ((sel[fin], prep_reg, True), (sel[~fin], prep_reg, False))
            for part, pp, use_fin in groups:
                if part.size == 0:
                    continue
                res = _solve_part(pp, K[part], None if k0 is None else k0[part],
                                  None if beta is None else beta[part], use_fin, pp.M > 0 and use_fin,
                                  ops if use_fin else None)
                failed[part[res["bad"]]] = True
                ix = np.ix_(part, live)
                phi[ix] = res["phi"]
                R[ix] = res["R"]
                koch[ix] = res["kochin"]
                if diffraction:
                    phi7c[ix], phi7s[ix], koch7[ix] = res["phi7c"], res["phi7s"], res["kochin7"]

    koch7_nsm = None
    if diffraction:
        koch7_nsm = nsm_kochin(koch, np.where(np.isfinite(k0), k0, 0.0), np.where(np.isfinite(beta), beta, 0.0),
                               np.asarray(panels.half_breadth, dtype=float), np.asarray(panels.area, dtype=float))
    omega = np.sqrt(g * np.where(np.isfinite(K) & (K > 0), K, 0.0))
    added = -R.real
    with np.errstate(invalid="ignore"):
        damp = np.where(np.isfinite(K)[:, None, None, None], omega[:, None, None, None] * R.imag, 0.0)
    for arr in (phi, R, koch, added, damp, phi7c, phi7s, koch7, koch7_nsm):
        if arr is not None:
            arr[failed] = np.nan
    return BatchSolution(K=K, phi=phi, phi7c=phi7c, phi7s=phi7s, radiation_integral=R, added_mass=added,
                         damping=damp, kochin=koch, kochin7=koch7, kochin7_nsm=koch7_nsm, failed=failed,
                         k0=k0, beta=beta, g=g, irregular=irregular)


def _widths(counts):
    """Blocks of the unique K (ordered so that each block is contiguous) by right-hand-side width: K with at
    most two entries (one 4-column block: 2 modes + 2 diffraction problems) apart from the wider ones, so a
    chunk's one heading-shared K (13 headings at U = 0) does not widen every other K's solve.
    Returns (perm, [(slice, ncol), …]) with ``perm`` the order of the unique K."""
    narrow = counts <= 2
    perm = np.concatenate([np.flatnonzero(narrow), np.flatnonzero(~narrow)])
    n, full = int(narrow.sum()), 2 + int(counts.max(initial=0))
    blocks = [(sl, nc) for sl, nc in ((slice(0, n), min(4, full)), (slice(n, counts.size), full)) if sl.stop > sl.start]
    return perm, blocks


def _weight_fs_rows(prep, mats, K):
    """Weight the interior free-surface rows of the matrices in place (see _Prepared.fs_weight)."""
    N = prep.N
    w = prep.fs_weight(K)[:, :, None, None]
    for S, A in mats.values():
        S[..., N:, :] *= w
        A[..., N:, :] *= w


def _grid_operators(prep, prep_reg, k_grid):
    """The solution operators T = A⁺S per symmetry class at the grid wavenumbers, {key: (n, ns, N, N)},
    each grid K with the rows the direct solver would use there; cached on ``prep`` per grid."""
    cache = prep.__dict__.setdefault("_grid_ops", {})
    tag = k_grid.tobytes()
    if tag in cache:
        return cache[tag]
    cache.clear()
    ns, N = prep.v_sym.shape[0], prep.N
    ops = {key: np.empty((k_grid.size, ns, N, N), complex) for key in ("sym", "anti")}
    need = np.any(k_grid[:, None] > FS_RAMP[0] * prep.irregular_bound[None, :], axis=1)
    for mask, pp in ((need, prep), (~need, prep_reg)):
        ii = np.flatnonzero(mask)
        chunk = max(1, _CHUNK_ELEMENTS // (ns * (N + pp.M) * (N + 1)))
        for start in range(0, ii.size, chunk):
            sel = ii[start:start + chunk]
            mats = pp.matrices(k_grid[sel])
            if pp.M > 0:
                _weight_fs_rows(pp, mats, k_grid[sel])
            for key, (S, A) in mats.items():
                if pp.M > 0:  # least squares through the normal equations, as _solve
                    AH = np.conj(np.swapaxes(A, -1, -2))
                    ops[key][sel] = np.linalg.solve(AH @ A, AH @ S)
                else:
                    ops[key][sel] = np.linalg.solve(A, S)
    cache[tag] = ops
    return ops


def _solve_part(prep, K, k0, beta, finite, least_squares, grid=None):
    """One chunk of entries (all finite K > 0, or all K = inf) for every live section.

    Entries that share K (several headings at U = 0, say) share the influence matrices and one
    factorisation: their diffraction right-hand sides become extra columns of that K's system.
    ``grid`` = (operators, k_grid): the frequency-grid mode (engine.bem2d.grid), finite K only.
    """
    nk, N = K.shape[0], prep.N
    uK, inv = np.unique(K, return_inverse=True)
    nu = uK.size
    diffraction = k0 is not None
    perm, blocks = _widths(np.bincount(inv, minlength=nu) if diffraction else np.zeros(nu, int))
    where = np.empty(nu, int)
    where[perm] = np.arange(nu)
    uK, inv = uK[perm], where[inv]  # each width block contiguous, K ascending within it
    mats = None
    if grid is None:
        mats = prep.matrices(uK) if finite else prep.rankine_only(nu)
        if least_squares:  # weight the interior free-surface rows (see _Prepared.fs_weight)
            _weight_fs_rows(prep, mats, uK)
    counts = np.bincount(inv, minlength=nu)
    order = np.argsort(inv, kind="stable")
    slot = np.empty(nk, int)
    slot[order] = np.arange(nk) - np.repeat(np.cumsum(counts) - counts, counts)  # rank within its K
    ns = prep.v_sym.shape[0]
    ncol = 2 + (int(counts.max()) if diffraction else 0)
    rhs = {}
    for key, v in (("sym", prep.v_sym), ("anti", prep.v_anti)):
        b = np.zeros((nu, ns, N, ncol), complex)  # columns: the two modes, then one per entry
        b[..., :2] = v[None]
        rhs[key] = b
    if diffraction:
        vC, vS = diffraction_sources(prep.y, prep.z, prep.n, k0, beta)  # (nk, ns, N)
        Dsafe = np.where(prep.D > 0, prep.D, 1.0)
        rhs["sym"][inv, :, :, 2 + slot] = vC / Dsafe
        rhs["anti"][inv, :, :, 2 + slot] = vS / Dsafe
    bad_u = np.zeros(nu, bool)
    sol = {}
    if grid is not None:
        T = _grid.interpolate(grid[0], grid[1], uK)
    for key in ("sym", "anti"):
        x = np.zeros((nu, ns, N, ncol), complex)
        for sl, nc in blocks:  # each block solved with its own width (columns beyond it are zero)
            b = np.ascontiguousarray(rhs[key][sl, ..., :nc])
            if grid is not None:
                x[sl, ..., :nc] = T[key][sl] @ b
                continue
            S, A = mats[key][0][sl], mats[key][1][sl]
            try:
                x[sl, ..., :nc] = _solve(S, A, b, least_squares)
            except np.linalg.LinAlgError:
                for i in range(sl.start, sl.stop):
                    try:
                        x[i, ..., :nc] = _solve(S[i - sl.start], A[i - sl.start], b[i - sl.start], least_squares)
                    except np.linalg.LinAlgError:
                        bad_u[i] = True
                        x[i] = np.nan
        sol[key] = x
    xs, xa = sol["sym"], sol["anti"]  # (nu, ns, N, ncol)
    phi_u = np.empty((nu, ns, 4, N), complex)
    phi_u[:, :, 0], phi_u[:, :, 2] = xs[..., 0], xs[..., 1]
    phi_u[:, :, 1], phi_u[:, :, 3] = xa[..., 0], xa[..., 1]

    def radiation_part():
        # ∫ φ_k n_j ds over the whole contour: twice the starboard sum within each symmetry class
        wD = 2.0 * prep.D[None, :, :, None]
        R = np.zeros((nu, ns, 4, 4), complex)
        Rs = np.einsum("snj,fsnk->fsjk", prep.nj_sym, xs[..., :2] * wD)
        Ra = np.einsum("snj,fsnk->fsjk", prep.nj_anti, xa[..., :2] * wD)
        for a, ja in enumerate((0, 2)):
            for b, jb in enumerate((0, 2)):
                R[:, :, ja, jb] = Rs[:, :, a, b]
        for a, ja in enumerate((1, 3)):
            for b, jb in enumerate((1, 3)):
                R[:, :, ja, jb] = Ra[:, :, a, b]
        koch = radiation_kochin(prep.y, prep.z, prep.n, phi_u, uK) if finite else np.zeros((nu, ns, 4), complex)
        return R, koch

    # the radiation integrals and Kochin functions on the helper thread while this one does the diffraction's
    # (the same computations wherever they run, so the same bits)
    later = native.helper_thread().submit(radiation_part) if finite and use_parallel() else None
    out = {"phi": phi_u[inv]}
    try:
        if diffraction:
            p7c, p7s = xs[inv, :, :, 2 + slot], xa[inv, :, :, 2 + slot]  # (nk, ns, N)
            out["phi7c"], out["phi7s"] = p7c, p7s
            if finite:
                out["kochin7"] = diffraction_kochin(prep.y, prep.z, prep.n, p7c, p7s, K, k0, beta)
            else:
                out["kochin7"] = np.zeros((nk, ns, 2), complex)
    finally:
        R, koch = later.result() if later is not None else radiation_part()
    out["R"], out["kochin"] = R[inv], koch[inv]
    bad = bad_u[inv] | ~np.all(np.isfinite(out["phi"]), axis=(1, 2, 3))
    if diffraction:
        bad |= ~np.all(np.isfinite(out["phi7c"]) & np.isfinite(out["phi7s"]), axis=(1, 2))
    out["bad"] = bad
    return out
