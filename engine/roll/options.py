"""The roll-damping fields of :class:`engine.StripOptions`: their check and what a run says about them.

``roll_damping`` is ``'none'`` (the engine's default: existing results and seed 001 Fig. 6 unchanged),
``'ikeda'``, ``'simplified'`` or a fraction of critical damping. A number (or numeric text, as the GUI's
table gives it) is stored as a float and also sets ``roll_damping_ratio``, the older linear option,
which keeps its meaning; a ratio given with ``'ikeda'``/``'simplified'`` is added on top.
"""

from __future__ import annotations

import math
import numbers

import numpy as np

METHODS = ("none", "ikeda", "simplified")
USER_DEFAULT = "ikeda"  # what the GUI, the CLI and the report use unless told otherwise (docs/roll.md)
USER_DEFAULT_AMPLITUDE_DEG = 10.0


def _real(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def check_options(o, p) -> None:
    """Normalise and check ``o.roll_damping``, ``o.roll_amplitude_deg``, ``o.wave_amplitude_m`` (problems to ``p``)."""
    v = o.roll_damping
    if isinstance(v, str) and v.strip().lower() not in METHODS:
        try:
            v = float(v)
        except ValueError:
            pass
    if isinstance(v, str) and v.strip().lower() in METHODS:
        object.__setattr__(o, "roll_damping", v.strip().lower())
    elif _real(v) and math.isfinite(v) and 0.0 <= v < 1.0:
        v = float(v)
        object.__setattr__(o, "roll_damping", v)
        r = o.roll_damping_ratio
        if v > 0 and _real(r) and r > 0 and r != v:
            p.add("roll_damping", v, f"the same fraction as roll_damping_ratio (= {r}) when both are given")
        elif v > 0:
            object.__setattr__(o, "roll_damping_ratio", v)
    else:
        p.add("roll_damping", v, "'none', 'ikeda', 'simplified' or a fraction of critical damping in [0, 1)")
    a = o.roll_amplitude_deg
    if not (_real(a) and math.isfinite(a) and 0.0 < a < 90.0):
        p.add("roll_amplitude_deg", a, "a roll amplitude in (0, 90) deg")
    w = o.wave_amplitude_m
    if not (_real(w) and math.isfinite(w) and w >= 0.0):
        p.add("wave_amplitude_m", w, "a wave amplitude ≥ 0 m (0: linearise at roll_amplitude_deg)")


def viscous_method(options) -> str | None:
    """'ikeda' or 'simplified' when the run adds a component model, else None."""
    m = getattr(options, "roll_damping", "none")
    return m if m in ("ikeda", "simplified") else None
