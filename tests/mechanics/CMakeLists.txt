fprm_add_test_suite(fprm_mechanics_tests
  SOURCES
    compressive_grasp_test.cpp
    continuation_test.cpp
    control_point_choice_test.cpp
    convergence_test.cpp
    default_quadrature_test.cpp
    elastic_energy_test.cpp
    elastic_limits_test.cpp
    elastic_limits_along_blend_test.cpp
    elastica_midline_test.cpp
    elastica_model_test.cpp
    equilibrium_test.cpp
    plate_test.cpp
    quadrature_test.cpp
    reference_model_test.cpp
    wrench_sampler_test.cpp
  LIBS fprm::mechanics fprm::validation)
