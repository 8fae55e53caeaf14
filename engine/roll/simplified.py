"""The simplified Ikeda method from particulars: Kawahara, Maekawa & Ikeda (STAB 2009; J. Shipping and Ocean
Eng. 2, 2012), ROLL.md (31)-(35), with the regression coefficients of their program Roll_Damping.for
(2009-07-08, "NLRD.f" in the rolldecay repository; copied digit by digit and checked against ROLL.md TC-SI-1).

    B̂44 = B̂_F + B̂_W + B̂_E + B̂_BK   (zero speed; φ_a in rad except where the regressions use degrees)

Validity ranges (the program's input checks): B/d 2.5-4.5, Cb 0.5-0.85, Cm 0.9-0.99, OG/d −1.5-0.2
(+ down), ω̂ ≤ 1; with keels l_BK/L 0.05-0.4 and b_BK/B 0.01-0.06. Outside them :func:`check_ranges`
names each quantity (an engine.RangeWarning from :func:`simplified`). The method is for conventional
cargo ships; KMI report that it fails for a high G or a long roll period (docs/roll.md).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..errors import RangeWarning

RANGES = {"B/d": (2.5, 4.5), "Cb": (0.5, 0.85), "Cm": (0.9, 0.99), "OG/d": (-1.5, 0.2), "omega_hat": (0.0, 1.0)}
KEEL_RANGES = {"l_BK/L": (0.05, 0.4), "b_BK/B": (0.01, 0.06)}


@dataclass(frozen=True, eq=False)
class SimplifiedDamping:
    """Non-dimensional components B̂ of the simplified method (arrays shaped like ω); ``notes``: ranges left."""

    friction: np.ndarray
    wave: np.ndarray
    eddy: np.ndarray
    bilge_keel: np.ndarray
    notes: tuple

    @property
    def total(self) -> np.ndarray:
        """B̂44 = B̂_F + B̂_W + B̂_E + B̂_BK, ROLL.md (35)."""
        return self.friction + self.wave + self.eddy + self.bilge_keel

    @property
    def viscous(self) -> np.ndarray:
        """B̂_F + B̂_E + B̂_BK: what the simplified method adds to a strip solution's own wave damping."""
        return self.friction + self.eddy + self.bilge_keel


def check_ranges(B, d, Cb, Cm, OG, omega_hat, l_keel=0.0, b_keel=0.0, L=1.0) -> list[str]:
    """One text per quantity outside the method's ranges (empty when all are inside)."""
    vals = {"B/d": B / d, "Cb": Cb, "Cm": Cm, "OG/d": OG / d, "omega_hat": float(np.max(omega_hat))}
    ranges = dict(RANGES)
    if l_keel > 0 and b_keel > 0:
        vals.update({"l_BK/L": l_keel / L, "b_BK/B": b_keel / B})
        ranges.update(KEEL_RANGES)
    out = []
    for k, (lo, hi) in ranges.items():
        v = vals[k]
        if not (lo <= v <= hi):
            out.append(f"simplified Ikeda method: {k} = {v:.4g} outside its range {lo:g}-{hi:g} "
                       "(Kawahara, Maekawa & Ikeda 2009); the estimate is extrapolated")
    return out


def _wave(BD, Cb, Cm, OGD, w):
    """B̂_W of ROLL.md (32), the regression of Roll_Damping.for ('Wave Component')."""
    x1, x2, x3, x4 = BD, Cb, Cm, 1.0 - OGD
    p = np.polyval
    A111 = p([-0.002222, 0.040871, -0.286866, 0.599424], x1)
    A112 = p([0.010185, -0.161176, 0.904989, -1.641389], x1)
    A113 = p([-0.015422, 0.220371, -1.084987, 1.834167], x1)
    A121 = p([-0.0628667, 0.4989259, 0.52735, -10.7918672, 16.616327], x1)
    A122 = p([0.1140667, -0.8108963, -2.2186833, 25.1269741, -37.7729778], x1)
    A123 = p([-0.0589333, 0.2639704, 3.1949667, -21.8126569, 31.4113508], x1)
    A124 = p([0.0107667, 0.0018704, -1.2494083, 6.9427931, -10.2018992], x1)
    A131 = p([0.192207, -2.787462, 12.507855, -14.764856], x1)
    A132 = p([-0.350563, 5.222348, -23.974852, 29.007851], x1)
    A133 = p([0.237096, -3.535062, 16.368376, -20.539908], x1)
    A134 = p([-0.067119, 0.966362, -4.407535, 5.894703], x1)
    A11 = p([A111, A112, A113], x2)
    A12 = p([A121, A122, A123, A124], x2)
    A13 = p([A131, A132, A133, A134], x2)
    AA111 = p([17.945, -166.294, 489.799, -493.142], x1)
    AA112 = p([-25.507, 236.275, -698.683, 701.494], x1)
    AA113 = p([9.077, -84.332, 249.983, -250.787], x1)
    AA121 = p([-16.872, 156.399, -460.689, 463.848], x1)
    AA122 = p([24.015, -222.507, 658.027, -660.665], x1)
    AA123 = p([-8.56, 79.549, -235.827, 236.579], x1)
    AA11 = p([AA111, AA112, AA113], x2)
    AA12 = p([AA121, AA122, AA123], x2)
    AA1 = (AA11 * x3 + AA12) * (1.0 - x4) + 1.0
    A1 = (A11 * x4**2 + A12 * x4 + A13) * AA1
    A2 = p([-1.402, 7.189, -10.993, 9.45], x4)
    A3k = [p(c, x2) for c in (
        [-7686.0287, 30131.5678, -49048.9664, 42480.7709, -20665.147, 5355.2035, -577.8827],
        [61639.9103, -241201.0598, 392579.5937, -340629.4699, 166348.6917, -43358.7938, 4714.7918],
        [-130677.4903, 507996.2604, -826728.7127, 722677.104, -358360.7392, 95501.4948, -10682.8619],
        [-110034.6584, 446051.22, -724186.4643, 599411.9264, -264294.7189, 58039.7328, -4774.6414],
        [709672.0656, -2803850.2395, 4553780.5017, -3888378.9905, 1839829.259, -457313.6939, 46600.823],
        [-822735.9289, 3238899.7308, -5256636.5472, 4500543.147, -2143487.3508, 538548.1194, -55751.1528],
        [299122.8727, -1175773.1606, 1907356.1357, -1634256.8172, 780020.9393, -196679.7143, 20467.0904])]
    AA311 = p([-17.102, 41.495, -33.234, 8.8007], x2) * x4 + p([36.566, -89.203, 71.8, -18.108], x2)
    AA31 = p([-0.3767, 3.39, -10.356, 11.588], x1) * AA311
    AA32 = p([-0.0727, 0.7, -1.2818], x1)
    xx4 = x4 - AA32
    AA3 = AA31 * (p([-1.05584, 12.688, -63.70534, 172.84571, -274.05701, 257.68705, -141.40915, 44.13177,
                      -7.1654, 0.0], xx4) + p([-0.0495, 0.4518, -0.61655], x1))
    A3 = p(A3k, x4) + AA3
    w = np.maximum(np.asarray(w, float), 1e-12)
    return A1 / w * np.exp(-A2 * (np.log(w) - A3) ** 2 / 1.44)


def simplified(L, B, d, Cb, Cm, OG, omega, phi_a, l_keel=0.0, b_keel=0.0, nu=None, g=None, warn=True):
    """Non-dimensional roll damping B̂ of the simplified Ikeda method, ROLL.md (31)-(35), zero speed.

    Parameters
    ----------
    L, B, d : float
        Length, breadth, draught, m.
    Cb, Cm : float
        Block and midship-section coefficients.
    OG : float
        Depth of G below the waterline, m (+ down; usually negative: G above the waterline).
    omega, phi_a : float or array
        Roll frequency (rad/s) and roll amplitude (rad); they broadcast.
    l_keel, b_keel : float, default 0
        Length of one bilge keel and its breadth, m (0: no keels, B̂_BK = 0).
    nu, g : float, optional
        Kinematic viscosity (m²/s) and gravity (m/s²); None: ``engine.constants``.
    warn : bool, default True
        Warn (engine.RangeWarning) for each quantity outside the method's ranges; the texts are in
        ``.notes`` either way.

    Returns
    -------
    SimplifiedDamping
        B̂_F, B̂_W, B̂_E, B̂_BK (``.total``, ``.viscous``), shaped like ω and φ_a broadcast.
    """
    from .. import constants

    nu = constants.NU if nu is None else nu
    g = constants.G if g is None else g
    omega = np.abs(np.asarray(omega, float))
    phi_a = np.abs(np.asarray(phi_a, float))
    omega, phi_a = np.broadcast_arrays(omega, phi_a)
    BD, OGD = B / d, OG / d
    what = np.sqrt(B / (2.0 * g)) * omega
    phi_deg = np.rad2deg(phi_a)
    notes = tuple(check_ranges(B, d, Cb, Cm, OG, what, l_keel, b_keel, L))
    if warn:
        for n in notes:
            warnings.warn(n, RangeWarning, stacklevel=2)
    # (31) friction, laminar Kato in the ship-ratio form (ρ cancels)
    rf = d * ((0.887 + 0.145 * Cb) * (1.7 + Cb * BD) - 2.0 * OGD) / math.pi
    Sf = L * (1.75 * d + Cb * B)
    T = 2.0 * math.pi / np.maximum(omega, 1e-300)
    phs = np.maximum(phi_a, 1e-12)
    Cf = 1.328 * (3.22 * rf**2 * phs**2 / (T * nu)) ** -0.5
    BF = 4.0 / (3.0 * math.pi) * Sf * rf**3 * phs * omega * Cf
    bF = BF / (L * B**3 * d * Cb) * np.sqrt(B / (2.0 * g))
    # (32) wave
    bW = _wave(BD, Cb, Cm, OGD, what)
    # (33) eddy
    AE = (-0.0182 * Cb + 0.0155) * (BD - 1.8) ** 3 + np.polyval([-79.414, 215.695, -215.883, 93.894, -14.848], Cb)
    BE1 = (3.98 * Cb - 5.1525) * (-0.2 * BD + 1.6) * OGD * ((0.9717 * Cb**2 - 1.55 * Cb + 0.723) * OGD + 0.04567 * Cb + 0.9408)
    BE2 = (0.25 * OGD + 0.95) * OGD - 219.2 * Cb**3 + 443.7 * Cb**2 - 283.3 * Cb + 59.6
    BE3 = -15.0 * Cb * BD + 46.5 * Cb + 11.2 * BD - 28.6
    CR = AE * math.exp(BE1 + BE2 * Cm**BE3)
    bE = 4.0 * what * phi_a * CR / (3.0 * math.pi * Cb * BD**3)
    # (34) bilge keels (φ in degrees in F_BK2 and B_BK1)
    if l_keel > 0 and b_keel > 0:
        LBKL, BBKB = l_keel / L, b_keel / B
        FBK1 = (-0.3651 * Cb + 0.3907) * (BD - 2.83) ** 2 - 2.21 * Cb + 2.632
        FBK2 = 0.00255 * phi_deg**2 + 0.122 * phi_deg + 0.4794
        FBK3 = (-0.8913 * BBKB**2 - 0.0733 * BBKB) * LBKL**2 + (5.2857 * BBKB**2 - 0.01185 * BBKB + 0.00189) * LBKL
        BBK1 = (5.0 * BBKB + 0.3 * BD - 0.2 * LBKL + 0.00125 * phi_deg**2 - 0.0425 * phi_deg - 1.86) * OGD
        BBK2 = -15.0 * BBKB + 1.2 * Cb - 0.1 * BD - 0.0657 * OGD**2 + 0.0586 * OGD + 1.6164
        BBK3 = 2.5 * OGD + 15.75
        bBK = FBK1 * FBK2 * FBK3 * np.exp(BBK1 + BBK2 * Cm**BBK3) * what
    else:
        bBK = np.zeros_like(what)
    return SimplifiedDamping(friction=bF, wave=bW, eddy=bE, bilge_keel=bBK, notes=notes)
