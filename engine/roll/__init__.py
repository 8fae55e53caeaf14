"""Viscous roll damping (issue 15; docs/roll.md): Ikeda's component method, the simplified Ikeda method,
equivalent linearisation and roll decay.

One module per component, each citing its equations in ``../shared/ROLL.md`` numbering (docs/roll.md):
friction.py (Kato), eddy.py, lift.py, bilge_keel.py, wave.py; simplified.py (Kawahara, Maekawa & Ikeda);
components.py joins them for a hull; linearise.py (regular waves, fixed amplitude, stochastic);
decay.py (a simulated roll-decay curve); strip.py is the strip run's hook.
"""

from .components import COMPONENTS, RollDamping, roll_damping
from .simplified import simplified

__all__ = ["COMPONENTS", "RollDamping", "roll_damping", "simplified"]
