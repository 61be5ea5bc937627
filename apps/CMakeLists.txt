add_executable(fprm
  bench_command.cpp
  benchmark_log.cpp
  cancellation.cpp
  check_command.cpp
  child_process.cpp
  flag_values.cpp
  main.cpp
  mesh_command.cpp
  plan_command.cpp
  refused_path.cpp
  render_command.cpp
  solve_command.cpp
  study_command.cpp
  sweep_command.cpp
  validate_command.cpp)
target_include_directories(fprm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fprm PRIVATE fprm::api CLI11::CLI11 TBB::tbb)
target_compile_definitions(fprm PRIVATE FPRM_VERSION="${PROJECT_VERSION}")
# --planner ompl:NAME through the optional OMPL bridge (bridges/ompl).
if(TARGET fprm_ompl)
  target_sources(fprm PRIVATE ompl_plan.cpp)
  target_link_libraries(fprm PRIVATE fprm::ompl)
else()
  target_sources(fprm PRIVATE ompl_plan_unavailable.cpp)
endif()
# fprm study runs the Python package (bridges/python) with the interpreter it was built for.
if(TARGET fprm_python)
  target_compile_definitions(fprm PRIVATE FPRM_PYTHON_EXECUTABLE="${FPRM_PYTHON_EXECUTABLE}"
    FPRM_PYTHON_BUILD_DIR="${FPRM_PYTHON_BUILD_DIR}"
    FPRM_PYTHON_INSTALL_DIR="${FPRM_PYTHON_INSTALL_DIR}")
endif()
fprm_set_warnings(fprm)
install(TARGETS fprm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
