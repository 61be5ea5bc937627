fprm_add_module(mechanics
  SOURCES
    elastic_energy.cpp
    grasp.cpp
    material.cpp
    plate.cpp
  HEADERS
    elastic_energy.hpp
    grasp.hpp
    material.hpp
    plate.hpp
  PUBLIC_DEPS fprm::geometry
  PRIVATE_DEPS SuiteSparse::CHOLMOD)
