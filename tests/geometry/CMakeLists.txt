fprm_add_test_suite(fprm_geometry_tests
  SOURCES
    bezier_curve_test.cpp
  LIBS fprm::geometry)
