fprm_add_module(mechanics
  SOURCES
    elastic_energy.cpp
    grasp.cpp
    material.cpp
    plate.cpp
    control_point_choice.cpp
    reference_comparison.cpp
    reference_energy.cpp
    reference_model.cpp
    sparse_newton.cpp
  HEADERS
    elastic_energy.hpp
    grasp.hpp
    material.hpp
    plate.hpp
    control_point_choice.hpp
    reference_comparison.hpp
    reference_energy.hpp
    reference_model.hpp
    sparse_newton.hpp
  PUBLIC_DEPS fprm::geometry
  PRIVATE_DEPS SuiteSparse::CHOLMOD)
