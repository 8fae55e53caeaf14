"""A hull shape scaled in L, B and d: (x, y, z) -> (s_L x, s_B y, s_d z) of any engine.hull shape.

Panels are the base shape's at the unscaled stations x/s_L, stretched. The normal of the stretched
surface is ∝ (n_x/s_L, n_y/s_B, n_z/s_d) (the inverse transpose of the stretch); the in-section part
(n_y, n_z) of the base normal is √(1 − n_x²) times the unit normal of each panel chord. The hydrostatic
integrals scale in closed form: ∇ by s_L s_B s_d, A_W by s_L s_B, I_T by s_L s_B³, I_L(O) by s_L³ s_B,
LCB and LCF by s_L, the depth of B by s_d, the midship area by s_B s_d.
"""

from __future__ import annotations

import numpy as np

from ..hull.analytic import Shape


class ScaledShape(Shape):
    """``base`` stretched by ``sL``, ``sB``, ``sd`` along x, y, z (see the module docstring)."""

    kind = "scaled"

    def __init__(self, base, sL: float, sB: float, sd: float):
        self.base, self.sL, self.sB, self.sd = base, float(sL), float(sB), float(sd)
        self.L, self.B, self.d = base.L * self.sL, base.B * self.sB, base.d * self.sd
        self.x_aft, self.x_fwd = base.x_aft * self.sL, base.x_fwd * self.sL
        self.notes = tuple(getattr(base, "notes", ())) + (
            f"scaled from {base.kind} (L {base.L:.4g} m, B {base.B:.4g} m, d {base.d:.4g} m) by "
            f"{self.sL:.4g}, {self.sB:.4g}, {self.sd:.4g} in L, B, d",)

    def sections(self, x, n_panels, spacing):
        y, z, nx, degenerate = self.base.sections(np.asarray(x, float) / self.sL, n_panels, spacing)
        dy, dz = np.diff(y, axis=-1), np.diff(z, axis=-1)  # (n_sec, N) panel chords of the base
        length = np.hypot(dy, dz)
        safe = np.where(length > 0, length, 1.0)
        my, mz = np.where(length > 0, dz / safe, 1.0), np.where(length > 0, -dy / safe, 0.0)
        s = np.sqrt(np.clip(1.0 - nx**2, 0.0, None))
        gx, gy, gz = nx / self.sL, s * my / self.sB, s * mz / self.sd
        nx_scaled = gx / np.sqrt(gx**2 + gy**2 + gz**2)
        return y * self.sB, z * self.sd, nx_scaled, degenerate

    def integrals(self):
        b = self.base.integrals()
        sL, sB, sd = self.sL, self.sB, self.sd
        return {"volume": b["volume"] * sL * sB * sd, "lcb": b["lcb"] * sL, "ob": b["ob"] * sd,
                "aw": b["aw"] * sL * sB, "lcf": b["lcf"] * sL, "it": b["it"] * sL * sB**3,
                "il_o": b["il_o"] * sL**3 * sB, "am": b["am"] * sB * sd, "bwl": b["bwl"] * sB}

    def to_dict(self):
        return {"kind": self.kind, "base": self.base.to_dict(), "scale": [self.sL, self.sB, self.sd]}
