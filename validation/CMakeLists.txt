# What validates the Bézier model rather than plans with it: the high-resolution reference model
# (a sparse Newton solve on CHOLMOD) and the convergence study against it and the exact elastica
# (docs/mechanics.md).
# Its own target, so that a user of the planner does not link CHOLMOD; not part of fprm::fprm.
fprm_add_module(validation
  NOT_IN_UMBRELLA
  SOURCES
    bezier_measures.cpp
    convergence_study.cpp
    midline_gap.cpp
    reference_energy.cpp
    reference_model.cpp
    sparse_newton.cpp
  HEADERS
    bezier_measures.hpp
    convergence_study.hpp
    midline_gap.hpp
    reference_energy.hpp
    reference_model.hpp
    sparse_newton.hpp
  PUBLIC_DEPS fprm::mechanics
  PRIVATE_DEPS SuiteSparse::CHOLMOD)
