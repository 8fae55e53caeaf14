"""Simpson's rule extended to ∫ y(x) e^{ikx} dx: seed 001 (141)-(145) and Appendix A (A.1)-(A.16).

On each panel the non-oscillating factor y(x) is the quadratic through three stations (Fig. 4, Fig. 10)
and the product with e^{ikx} is integrated analytically. Stations may be unequally spaced (A.1)-(A.11);
equal spacing is the special case (144). For |k H| < ``SMALL_KH`` (H the panel length) the closed form
loses digits (A.12); there the moments are summed from their Taylor series in ikH, of which (A.16) is
the first-order truncation (here carried to order ``N_SERIES`` so that both branches agree to round-off).
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import Problems

SMALL_KH = 0.5
"""|k H| below which the moments come from their Taylor series (A.12)-(A.16)."""
N_SERIES = 18
"""Terms of that series: (0.5)^18/18! ≈ 6e-22, far below round-off."""

_SERIES_COEF = np.array([[1.0 / (math.factorial(m) * (j + m + 1)) for m in range(N_SERIES)] for j in range(3)])


class Panels:
    """The panel layout of a station set: which three stations interpolate, over which interval.

    ``n`` intervals: pairs (x0,x1,x2), (x2,x3,x4), …; an odd count ends with the quadratic through the
    last three stations integrated over the last interval only.
    """

    def __init__(self, x):
        x = np.asarray(x, dtype=float)
        p = Problems()
        if x.ndim != 1 or x.size < 3:
            p.add("x", x.shape, "a 1-D array of at least 3 stations")
        elif not np.all(np.isfinite(x)) or np.any(np.diff(x) <= 0):
            p.add("x", "not strictly ascending", "finite stations in strictly ascending order")
        p.raise_if_any()
        n = x.size - 1
        nodes = [(i, i + 1, i + 2) for i in range(0, n - 1, 2)]
        ranges = [(i, i + 2) for i in range(0, n - 1, 2)]
        if n % 2:
            nodes.append((n - 2, n - 1, n))
            ranges.append((n - 1, n))
        self.x = x
        self.nodes = np.array(nodes)  # (P, 3) station indices
        self.lo = x[[r[0] for r in ranges]]  # (P,)
        self.hi = x[[r[1] for r in ranges]]  # (P,)
        self.H = self.hi - self.lo  # (P,)
        s = (x[self.nodes] - self.lo[:, None]) / self.H[:, None]  # (P, 3) nodes in σ = (x − lo)/H
        vander = s[:, :, None] ** np.arange(3)[None, None, :]  # (P, 3 nodes, 3 powers)
        self.vinv = np.linalg.inv(vander)  # (P, 3 powers, 3 nodes): y(σ) = Σ_j σ^j Σ_i vinv[j, i] y_i (A.1)-(A.2)
        # (n_b,) panel ends; return_index keeps numpy.ma (which the plain unique imports) out of a run
        self.boundaries = np.unique(np.concatenate([self.lo, self.hi]), return_index=True)[0]
        self.lo_idx = np.searchsorted(self.boundaries, self.lo)
        self.hi_idx = np.searchsorted(self.boundaries, self.hi)

    def coefficients(self, y):
        """Quadratic coefficients per panel in σ = (x − lo)/H: (…, P, 3) from station values (…, n_x)."""
        y = np.asarray(y)
        return np.einsum("pji,...pi->...pj", self.vinv, y[..., self.nodes])

    def jumps(self, coef):
        """D (…, n_b, 3): jumps of y, y', y'' of the piecewise quadratic at the panel ends (y = 0 outside).

        Integrating each panel by parts, ∫ y e^{ikx} dx = Σ_b e^{ikb} Σ_j (−1)^j D_j(b)/(ik)^{j+1}: the
        closed form (144), (A.11) summed over the panels, with one exponential per panel end.
        """
        c0, c1, c2 = coef[..., 0], coef[..., 1], coef[..., 2]
        H = self.H
        hi = np.stack([c0 + c1 + c2, (c1 + 2 * c2) / H, 2 * c2 / H**2], axis=-1)  # (…, P, 3) at σ = 1
        lo = np.stack([c0, c1 / H, 2 * c2 / H**2], axis=-1)  # at σ = 0
        D = np.zeros(coef.shape[:-2] + (self.boundaries.size, 3), dtype=np.result_type(coef, float))
        D[..., self.hi_idx, :] += hi  # within lo_idx and within hi_idx the ends are distinct
        D[..., self.lo_idx, :] -= lo
        return D

    def moments(self, k):
        """H e^{ik lo} ∫₀¹ σ^j e^{ikHσ} dσ, j = 0, 1, 2: (…, P, 3) for k of shape (…)."""
        k = np.asarray(k, dtype=float)
        z = 1j * k[..., None] * self.H  # (…, P)
        m = np.empty(z.shape + (3,), dtype=complex)
        small = np.abs(z) < SMALL_KH
        zs = z[small]
        if zs.size:  # (A.12)-(A.16) carried to N_SERIES terms, by Horner's rule in z
            ser = np.empty(zs.shape + (3,), dtype=complex)
            for j in range(3):
                acc = np.full(zs.shape, _SERIES_COEF[j, -1], dtype=complex)
                for c in _SERIES_COEF[j, -2::-1]:
                    acc *= zs
                    acc += c
                ser[:, j] = acc
            m[small] = ser
        zl = z[~small]
        if zl.size:  # (143)-(144), (A.7)-(A.11): the analytic moments
            ez = np.exp(zl)
            d = ez - 1.0
            m0 = d / zl
            m1 = ez / zl - d / zl**2
            m2 = ez / zl - 2.0 * ez / zl**2 + 2.0 * d / zl**3
            m[~small] = np.stack([m0, m1, m2], axis=-1)
        phase = self.H * np.exp(1j * k[..., None] * self.lo)  # (…, P)
        return m * phase[..., None]

    def weights(self, k):
        """W (…, n_x) with ∫ y e^{ikx} dx ≈ W @ y for k of shape (…)."""
        mom = self.moments(k)  # (…, P, 3)
        wp = np.einsum("...pj,pji->...pi", mom, self.vinv)  # (…, P, 3 nodes)
        w = np.zeros(wp.shape[:-2] + (self.x.size,), dtype=complex)
        for c in range(3):  # within one column of ``nodes`` the stations are distinct
            w[..., self.nodes[:, c]] += wp[..., c]
        return w


def simpson_exp_weights(x, k):
    """Weights W (…, n_x) of the Simpson rule extended to e^{ikx}: ∫ y(x) e^{ikx} dx ≈ W @ y.

    Seed 001 (141)-(145) for equal spacing, (A.1)-(A.11) for unequal spacing, the small-k form
    (A.12)-(A.16) where |k H| < ``SMALL_KH``. At k = 0 it is Simpson's rule (145), (A.5).
    """
    return Panels(x).weights(k)


def simpson_exp(x, y, k):
    """∫ y(x) e^{ikx} dx for station values y (…, n_x) and wave numbers k (n_k,): (…, n_k)."""
    pan = Panels(x)
    coef = pan.coefficients(y)  # (…, P, 3)
    mom = pan.moments(np.asarray(k, dtype=float))  # (n_k, P, 3)
    return np.einsum("...pj,kpj->...k", coef, mom)
