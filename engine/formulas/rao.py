"""The formula-side heave and pitch RAO: the 2-DOF motion equation about G (docs/formulas.md (M1)-(M4)).

Coupled through restoring and radiation: C35 = C53 = −ρgA_W x_f, and A35 = A53 = −x_f A33,
B35 = B53 = −x_f B33 (M4), because seed 000 (4.9) puts the heave force's centre of action at the LCF
(the same assumption its scattering and our FK forms use). ``coupled=False`` drops all coupling.
"""

from __future__ import annotations

import numpy as np

from .. import native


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
    args = (flat[0], float(mass), float(inertia55), flat[1], flat[2], flat[3], flat[4], a35, b35, float(C33),
            c35, c53, float(C55), flat[7], flat[8], x3, x5)
    so = native.lib()
    if so is not None:  # engine/_native.c: the same loop and arithmetic as _rao_numba._solve2
        bad = so.seasheet_solve2(*(native.ptr(a) if isinstance(a, np.ndarray) else a for a in args), x3.size)
        if bad >= 0:
            raise ZeroDivisionError("complex division by zero")
    else:
        from ._rao_numba import _solve2

        _solve2(*args)
    return x3.reshape(shape), x5.reshape(shape)
