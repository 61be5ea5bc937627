fprm_add_test_suite(fprm_mechanics_tests
  SOURCES
    plate_test.cpp
  LIBS fprm::mechanics)
