"""Strip synthesis of seed 001 §4-§5: radiation with forward speed, exciting forces (FK, EXACT, NSM,
STF), restoring, conversion to G and the 6-DOF motion equations. The run over conditions is
:mod:`engine.pipeline`; the labelled result :mod:`engine.results`.
"""

from .encounter import encounter_frequency
from .exciting import (
                       METHODS,
                       froude_krylov,
                       froude_krylov_end_walls,
                       froude_krylov_n1_closed,
                       froude_krylov_n1_sections,
                       scattering_exact,
                       scattering_nsm,
                       scattering_stf,
)
from .motions import mass_matrix, solve_motions, system_matrix
from .radiation import end_terms, radiation_3d, section_coefficients, split
from .restoring import restoring_about_g, restoring_about_o, waterplane_of_sections
from .sections import SectionData, area_quadrature, end_walls, section_data, simpson_weights
from .to_g import coefficients_to_g, forces_to_g, motions_to_o, transfer_matrix

__all__ = [
    "METHODS", "SectionData", "area_quadrature", "coefficients_to_g", "encounter_frequency", "end_terms",
    "end_walls", "forces_to_g", "froude_krylov", "froude_krylov_end_walls", "froude_krylov_n1_closed",
    "froude_krylov_n1_sections", "mass_matrix", "motions_to_o", "radiation_3d", "restoring_about_g",
    "restoring_about_o", "scattering_exact", "scattering_nsm", "scattering_stf", "section_coefficients",
    "section_data", "simpson_weights", "solve_motions", "split", "system_matrix", "transfer_matrix",
    "waterplane_of_sections",
]
