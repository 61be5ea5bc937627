fprm_add_test_suite(fprm_mechanics_tests
  SOURCES
    elastic_energy_test.cpp
    elastic_limits_test.cpp
    equilibrium_test.cpp
    plate_test.cpp
    reference_model_test.cpp
  LIBS fprm::mechanics)
