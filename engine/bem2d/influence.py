"""Constant-panel influence coefficients of the 2D free-surface Green function, seed 001 (30)-(40).

Notation (seed 001 Fig. 3, (33)): a field point P = (y, z) is the complex number p = y + iz; a panel
Γ runs straight from node a to node b (complex w = η + iζ), length D, direction e^{iδ} = (b − a)/D,
outward normal n = (−sin δ, cos δ) (the left of the direction of travel; into the fluid). z is down.

    G(P; Q) = log R − log R1 − 2 F_C(y − η, z + ζ)                               seed 001 (30)
    S = ∫_Γ G ds,   D = ∫_Γ ∂G/∂n_Q ds                                           seed 001 (32)

Rankine part (K-independent, computed once per section): log R1 = log|w − p̄|, so both logs are the
same segment integral seen from p and from its mirror p̄ in the free surface. With τ = (w − p)e^{−iδ}
= t + ih (h constant along the panel):

    ∫ log|w − p| ds = [t log|τ| − t − h atan2(h, t)]_a^b,   ∫ ∂ log|w − p|/∂n ds = −[arg τ]_a^b

(the same closed forms as seed 001 (35)-(36), up to constants that cancel between log R and log R1).
The self-panel's −[arg τ] is the jump that the π φ(P) term of (29) already carries: it is set to 0.

Wave part: with X = y − η, Y = z + ζ, Z = Y + i|X| (40), W = e^{−KZ} E1(−KZ) and E = e^{−KZ},

    F_C = Re W − iπE,   F_S = sgn(X) (Im W − πE)                                 seed 001 (38), (39)

and the analytic panel integrals (seed 001 (34), (37); derived here from F_C ∓ iF_S = H(Y ∓ iX),
H' = −1/ζ' − KH):

    ∫ −2F_C ds = (2/K) [sin δ (F_C + log|Z|) − cos δ (F_S + atan2(X, Y))]_a^b
    ∫ ∂(−2F_C)/∂n ds = 2 [F_S]_a^b

atan2(X, Y) (Y > 0 on every panel) is continuous along a panel, so no branch bookkeeping is needed.
On the cut X = 0 the kernel's mean value (docs/bem2d.md, "Method") makes F_C right and F_S = 0.
"""

from __future__ import annotations

import numpy as np

from .. import native
from .green import _ASYM, _SMALL, _TAYLOR, exp_e1


def rankine_segment(p, a, b):
    """Integrals of log|w − p| and of its normal derivative over the segments a → b.

    p: (..., P) complex field points; a, b: (..., N) complex segment ends.
    Returns (I, J): (..., P, N) real, I = ∫ log|w − p| ds, J = ∫ ∂/∂n_Q log|w − p| ds.
    """
    p = p[..., :, None]
    a = a[..., None, :]
    b = b[..., None, :]
    d = b - a
    length = np.abs(d)
    ec = np.conj(d) / np.where(length > 0, length, 1.0)  # e^{−iδ}: (..., 1, N)
    ra, rb = (a - p) * ec, (b - p) * ec
    h = ra.imag  # one h per (P, panel): both ends see the same distance from the line
    ta, tb = ra.real, rb.real

    def prim(t):
        rho2 = t * t + h * h
        with np.errstate(divide="ignore", invalid="ignore"):
            tl = np.where(rho2 > 0, 0.5 * t * np.log(np.where(rho2 > 0, rho2, 1.0)), 0.0)
        return tl - t - h * np.arctan2(h, t)

    I = prim(tb) - prim(ta)
    J = -np.arctan2(h * (ta - tb), ta * tb + h * h)  # −(angle subtended by the panel at p)
    return I, J


def wave_geometry(p, q):
    """K-independent parts of the wave term between field points and panel nodes.

    p: (..., P) complex field points; q: (..., N+1) complex nodes.
    Returns Z (..., P, N+1) complex = (z + ζ) + i|y − η| (40), sgn(y − η), log|Z| and atan2(y − η, z + ζ).
    """
    X = p.real[..., :, None] - q.real[..., None, :]
    Y = p.imag[..., :, None] + q.imag[..., None, :]
    Z = Y + 1j * np.abs(X)
    absZ = np.abs(Z)
    with np.errstate(divide="ignore"):
        logZ = np.log(np.where(absZ > 0, absZ, 1.0))
    return Z, np.sign(X), logZ, np.arctan2(X, Y)


def wave_fc_fs(K, Z, sgn):
    """F_C and F_S of seed 001 (38)-(39) at wavenumbers K.

    K: (n_k,) finite > 0; Z, sgn: (..., P, N+1). Returns FC, FS: (n_k, ..., P, N+1) complex.
    """
    Kb = np.asarray(K, dtype=float).reshape((-1,) + (1,) * Z.ndim)
    u = -Kb * Z  # Re u ≤ 0, Im u ≤ 0
    W = exp_e1(u)
    E = np.exp(u)
    FC = W.real - 1j * np.pi * E
    FS = sgn * (W.imag - np.pi * E)
    return FC, FS


# --- fused compiled assembly ------------------------------------------------------------------
# The wave part dominates the cost of a run: one kernel value per (frequency, section, field point, node)
# for the starboard and the mirrored nodes. The compiled assembly (engine/_native.c when built, else
# influence_numba.py: the same loop) evaluates the kernel point by point and differences it along the
# panels in the same pass, so no (n_k, n_sec, P, N+1) temporaries are built. Without either, the numpy
# path (wave_fc_fs + differences) gives the same numbers.
def _fused_available() -> bool:
    """True when a compiled assembly exists: the C kernels, or numba's."""
    if native.available():
        return True
    try:
        import numba  # noqa: F401
    except ImportError:  # pragma: no cover - neither: numpy path
        return False
    return True


_HAVE_FUSED = _fused_available()


def use_parallel():
    """Threaded assembly: engine.native.spare_core (at least two kernel threads and a machine not already busy).
    A name of its own here so that the assembly's choice can be set apart from the others' in tests."""
    return native.spare_core()


def solver_cache_cold() -> bool:
    """True when the assembly kernel this machine would use has no numba cache yet (its first call compiles
    it and the kernels it inlines: about 20 s); checked cheaply by whether numba's cache index file exists.

    False when the kernel is already compiled in this process, when its index file exists, and when it
    cannot be told (no numba, or a numba that does not expose its cache).
    """
    import os

    if not _HAVE_FUSED or native.available():
        return False
    from . import influence_numba as nbk

    kernel = nbk._assemble_parallel if use_parallel() else nbk._assemble_serial
    if kernel.signatures:
        return False
    try:
        index = kernel._cache._cache_file._index_path
    except AttributeError:  # pragma: no cover - another numba's cache layout
        return False
    return not os.path.isfile(index)


def section_groups(y, z):
    """Groups of sections with identical nodes: (rep (nu,), ptr (nu+1,), targets (ns,)) int64 arrays."""
    ns = y.shape[0]
    rows = np.ascontiguousarray(np.concatenate([y, z], axis=1))
    _, first, inv = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    inv = np.asarray(inv).ravel()
    counts = np.bincount(inv, minlength=first.size)
    targets = np.argsort(inv, kind="stable").astype(np.int64)
    ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    assert targets.size == ns
    return first.astype(np.int64), ptr, targets


def assemble_fused(K, prep):
    """S and D (sym, anti) with π on the diagonal, (n_k, ns, P, N) complex, or None without the fused path.

    Sections with identical nodes (a fore-and-aft symmetric hull, a parallel middle body, a box) are
    computed once and written to every member of their group.
    """
    if not _HAVE_FUSED:
        return None
    nk = K.shape[0]
    ns, P, N = prep.SR["sym"].shape
    out = [np.empty((nk, ns, P, N), complex) for _ in range(4)]
    rep, ptr, targets = prep.groups
    so = native.lib()
    if so is not None:
        K = np.ascontiguousarray(K, dtype=float)
        args = (K, prep.Zs, prep.sgs, prep.Zm, prep.sgm, prep.Pf, prep.yn, prep.zn, prep.c, prep.s, prep.L0s,
                prep.L0m, prep.SR["sym"], prep.DR["sym"], prep.SR["anti"], prep.DR["anti"], rep, ptr, targets, *out,
                _TAYLOR, _SMALL, _ASYM)
        assert all(a.flags.c_contiguous for a in args)
        if so.seasheet_assemble(*(native.ptr(a) for a in args), nk, rep.shape[0], ns, P, N, N,
                                native.max_threads() if use_parallel() else 1):
            raise MemoryError("the influence assembly could not allocate its work buffers")
        Ss, Ds, Sa, Da = out
        return {"sym": (Ss, Ds), "anti": (Sa, Da)}
    from . import influence_numba as nbk

    kernel = nbk._assemble_parallel if use_parallel() else nbk._assemble_serial
    kernel(np.ascontiguousarray(K, dtype=float), prep.Zs, prep.sgs, prep.Zm, prep.sgm, prep.Pf, prep.yn, prep.zn,
           prep.c, prep.s, prep.L0s, prep.L0m, prep.SR["sym"], prep.DR["sym"], prep.SR["anti"], prep.DR["anti"], N,
           rep, ptr, targets, *out, _TAYLOR, _SMALL, _ASYM)
    Ss, Ds, Sa, Da = out
    return {"sym": (Ss, Ds), "anti": (Sa, Da)}
