fprm_add_module(geometry
  SOURCES
    bezier_curve.cpp
    input_error.cpp
  HEADERS
    bezier_curve.hpp
    input_error.hpp
  PUBLIC_DEPS Eigen3::Eigen)
