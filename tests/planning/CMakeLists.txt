fprm_add_test_suite(fprm_planning_tests
  SOURCES
    collision_validator_test.cpp
    configuration_metric_test.cpp
    configuration_motion_test.cpp
    configuration_test.cpp
    equilibrium_shape_solver_test.cpp
    flexible_prm_test.cpp
    local_planner_test.cpp
    motion_certificate_test.cpp
    path_validator_test.cpp
    nearest_neighbors_test.cpp
    path_smoother_test.cpp
    plate_moves_test.cpp
    roadmap_test.cpp
  LIBS fprm::planning TBB::tbb)
