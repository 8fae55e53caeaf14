"""The formula-side heave and pitch RAO: the 2-DOF motion equation about G (docs/formulas.md (M1)-(M4)).

Coupled through restoring and radiation: C35 = C53 = −ρgA_W x_f, and A35 = A53 = −x_f A33,
B35 = B53 = −x_f B33 (M4), because seed 000 (4.9) puts the heave force's centre of action at the LCF
(the same assumption its scattering and our FK forms use). ``coupled=False`` drops all coupling.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..gc_exit import register as _register_exit_collect

_register_exit_collect()  # numba's long-lived objects: a cheap exit (gc_exit.py)


@njit(cache=True)
def _solve2(w, mass, inertia, A33, A55, B33, B55, A35, B35, C33, C35, C53, C55, E3, E5, x3, x5):  # pragma: no cover
    # all 1D of length n (flattened grid); one pass, no temporaries (benchmarks/formulas.md)
    for i in range(w.size):
        w2 = w[i] * w[i]
        z33 = complex(C33 - w2 * (mass + A33[i]), w[i] * B33[i])
        z55 = complex(C55 - w2 * (inertia + A55[i]), w[i] * B55[i])
        r35 = complex(-w2 * A35[i], w[i] * B35[i])  # radiation coupling, symmetric (A53 = A35, B53 = B35)
        z35 = C35 + r35
        z53 = C53 + r35
        det = z33 * z55 - z35 * z53
        x3[i] = (E3[i] * z55 - z35 * E5[i]) / det
        x5[i] = (z33 * E5[i] - z53 * E3[i]) / det


def heave_pitch_rao(omega_e, mass, inertia55, A33, A55, B33, B55, C33, C35, C53, C55, E3, E5, coupled=True,
                    A35=0.0, B35=0.0):
    """Solve [−ω_e²(M + A) + iω_e B + C] X = E for (X3, X5), per unit wave amplitude.

    Arrays broadcast: # omega_e, A33, A55, B33, B55, A35, B35, E3, E5: (n_speed, n_heading, n_wavelength);
    mass, inertia55 and the restoring C33, C35, C53, C55 are scalars (one hull). A35 = A53 and
    B35 = B53 are the radiation coupling (0 unless given; ``solve_formulas`` passes (M4)).
    Frame-free: the same in seed 000's and the engine's axes (both heave and pitch signs flip).
    """
    arrays = (omega_e, A33, A55, B33, B55, A35, B35, E3, E5)
    shape = np.broadcast_shapes(*(np.shape(a) for a in arrays))
    flat = [np.ascontiguousarray(np.broadcast_to(a, shape), dtype=t).ravel()
            for a, t in zip(arrays, (float,) * 7 + (complex,) * 2)]
    x3 = np.empty(flat[0].size, complex)
    x5 = np.empty(flat[0].size, complex)
    c35, c53 = (float(C35), float(C53)) if coupled else (0.0, 0.0)
    a35, b35 = (flat[5], flat[6]) if coupled else (np.zeros_like(flat[5]), np.zeros_like(flat[6]))
    _solve2(flat[0], float(mass), float(inertia55), flat[1], flat[2], flat[3], flat[4], a35, b35, float(C33),
            c35, c53, float(C55), flat[7], flat[8], x3, x5)
    return x3.reshape(shape), x5.reshape(shape)
