fprm_add_module(mechanics
  SOURCES
    grasp.cpp
    material.cpp
    plate.cpp
  HEADERS
    grasp.hpp
    material.hpp
    plate.hpp
  PUBLIC_DEPS fprm::geometry
  PRIVATE_DEPS SuiteSparse::CHOLMOD)
