"""The numba version of the fused influence assembly (influence.py gives the method; engine/_native.c has
the same loop in C, which runs when it was built: engine/native.py). Both give the same bits
(tests/test_native.py).

The wave part dominates the cost of a run: one kernel value per (frequency, section, field point, node) for
the starboard and the mirrored nodes. This evaluates the kernel point by point (green_numba's scalar
routine) and differences it along the panels in the same pass, so no (n_k, n_sec, P, N+1) temporaries are
built.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from ..gc_exit import register as _register_exit_collect
from .green_numba import _point

_register_exit_collect()  # numba's long-lived objects: a cheap exit (gc_exit.py)


def _drop_stale_cache():
    """Delete this module's numba cache when green_numba.py changed since it was compiled.

    numba keys a cached function on its own source file only; the inlined kernel from green_numba.py is not
    tracked, so a changed kernel would otherwise keep running in its old compiled form here.
    """
    import hashlib
    from pathlib import Path

    here = Path(__file__).resolve().parent
    cache = here / "__pycache__"
    try:
        stamp = hashlib.sha256((here / "green_numba.py").read_bytes() + Path(__file__).read_bytes()).hexdigest()
        mark = cache / "influence_numba.kernel-stamp"
        if mark.is_file() and mark.read_text() == stamp:
            return
        for f in cache.glob("influence_numba.*.nb[ic]"):
            f.unlink(missing_ok=True)
        cache.mkdir(exist_ok=True)
        mark.write_text(stamp)
    except OSError:  # read-only install: numba then compiles in memory or uses its own cache dir
        pass


_drop_stale_cache()


@nb.njit(cache=True, inline="always")
def _fcfs(K, Z, sg, E, taylor, small, asym):
    """F_C, F_S of seed 001 (38)-(39) at one node: Z = Y + i|X|, sg = sgn X, E = e^{−KZ} (given)."""
    u = -K * Z
    W = _point(u.real, u.imag, taylor, small, asym)
    fc = complex(W.real + np.pi * E.imag, -np.pi * E.real)  # Re W − iπE
    fs = sg * complex(W.imag - np.pi * E.real, -np.pi * E.imag)  # sgn X (Im W − πE)
    return fc, fs

@nb.njit(cache=True, inline="always")
def _e_of(a, b, sg):
    """e^{−KZ} from its separable factors (see _assemble_item): a·b for X ≥ 0, its conjugate for X < 0."""
    v = a * b
    return v if sg >= 0.0 else complex(v.real, -v.imag)

@nb.njit(cache=True, inline="always")
def _assemble_item(kk, K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, nreg, rep, ptr,
                   targets, Ss, Ds, Sa, Da, taylor, small, asym):
    """One (frequency, section group) of the assembly; see _assemble_parallel for the shapes.

    e^{−KZ} = e^{−K(z + ζ)} e^{−iK|y − η|} separates into a field-point and a node factor,
    a_p = e^{−K z_p − iK y_p} and b_j = e^{−K ζ_j + iK η_j}: it is a_p b_j at a starboard node with
    y_p ≥ η_j (its conjugate when y_p < η_j) and a_p conj(b_j) at a mirrored node (−η_j), so the
    P + N + 1 exponentials of a group replace 2P(N + 1). The product differs from e^{−KZ} by
    rounding only (a few ulps; tests/test_bem2d_influence.py holds both paths to 1e-12).
    """
    nu = rep.shape[0]
    P, N1 = Zs.shape[1], Zs.shape[2]
    N = N1 - 1
    k = kk // nu
    i = rep[kk - k * nu]
    t0, t1 = ptr[kk - k * nu], ptr[kk - k * nu + 1]
    Kk = K[k]
    inv = 2.0 / Kk
    a = np.empty(P, np.complex128)
    for p in range(P):
        a[p] = np.exp(complex(-Kk * Pf[i, p].imag, -Kk * Pf[i, p].real))
    b = np.empty(N1, np.complex128)
    bc = np.empty(N1, np.complex128)
    for j in range(N1):
        b[j] = np.exp(complex(-Kk * zn[i, j], Kk * yn[i, j]))
        bc[j] = complex(b[j].real, -b[j].imag)
    for p in range(P):
        ap = a[p]
        fcs0, fss0 = _fcfs(Kk, Zs[i, p, 0], sgs[i, p, 0], _e_of(ap, b[0], sgs[i, p, 0]), taylor, small, asym)
        fcm0, fsm0 = _fcfs(Kk, Zm[i, p, 0], sgm[i, p, 0], _e_of(ap, bc[0], sgm[i, p, 0]), taylor, small, asym)
        for j in range(N):
            fcs1, fss1 = _fcfs(Kk, Zs[i, p, j + 1], sgs[i, p, j + 1], _e_of(ap, b[j + 1], sgs[i, p, j + 1]),
                               taylor, small, asym)
            fcm1, fsm1 = _fcfs(Kk, Zm[i, p, j + 1], sgm[i, p, j + 1], _e_of(ap, bc[j + 1], sgm[i, p, j + 1]),
                               taylor, small, asym)
            cj, sj = c[i, j], s[i, j]
            sws = inv * (sj * (fcs1 - fcs0) - cj * (fss1 - fss0) + L0s[i, p, j])
            swm = inv * (sj * (fcm1 - fcm0) + cj * (fsm1 - fsm0) + L0m[i, p, j])
            dws = 2.0 * (fss1 - fss0)
            dwm = -2.0 * (fsm1 - fsm0)
            vss = SRs[i, p, j] + sws + swm
            vsa = SRa[i, p, j] + sws - swm
            vds = DRs[i, p, j] + dws + dwm
            vda = DRa[i, p, j] + dws - dwm
            if p == j and p < nreg:
                vds += np.pi
                vda += np.pi
            for t in range(t0, t1):
                m = targets[t]
                Ss[k, m, p, j] = vss
                Sa[k, m, p, j] = vsa
                Ds[k, m, p, j] = vds
                Da[k, m, p, j] = vda
            fcs0, fss0, fcm0, fsm0 = fcs1, fss1, fcm1, fsm1

@nb.njit(cache=True, nogil=True, parallel=True)
def _assemble_parallel(K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, nreg, rep, ptr,
                       targets, Ss, Ds, Sa, Da, taylor, small, asym):
    # K: (nk,); Zs, sgs, Zm, sgm: (ns, P, N+1); Pf: (ns, P) complex field points y + iz; yn, zn: (ns, N+1)
    # nodes; c, s: (ns, N); L0s, L0m, SR*, DR*: (ns, P, N)
    # rep: (nu,) one section of each group of identical sections; targets[ptr[u]:ptr[u+1]]: its members
    # out Ss, Ds, Sa, Da: (nk, ns, P, N) complex (sym / anti S and D, with π on the first nreg diagonals)
    for kk in nb.prange(K.shape[0] * rep.shape[0]):
        _assemble_item(kk, K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, nreg, rep, ptr,
                       targets, Ss, Ds, Sa, Da, taylor, small, asym)

@nb.njit(cache=True, nogil=True)
def _assemble_serial(K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, nreg, rep, ptr,
                     targets, Ss, Ds, Sa, Da, taylor, small, asym):
    # the same as _assemble_parallel on the calling thread
    for kk in range(K.shape[0] * rep.shape[0]):
        _assemble_item(kk, K, Zs, sgs, Zm, sgm, Pf, yn, zn, c, s, L0s, L0m, SRs, DRs, SRa, DRa, nreg, rep, ptr,
                       targets, Ss, Ds, Sa, Da, taylor, small, asym)
