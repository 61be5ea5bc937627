fprm_add_test_suite(fprm_planning_tests
  SOURCES
    configuration_metric_test.cpp
    configuration_test.cpp
    flexible_prm_test.cpp
    local_planner_test.cpp
    nearest_neighbors_test.cpp
    roadmap_test.cpp
  LIBS fprm::planning TBB::tbb)
