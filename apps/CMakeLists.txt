add_executable(fprm
  check_command.cpp
  flag_values.cpp
  main.cpp
  mesh_command.cpp
  plan_command.cpp
  render_command.cpp
  scene_setup.cpp
  solve_command.cpp
  sweep_command.cpp
  validate_command.cpp)
target_include_directories(fprm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fprm PRIVATE fprm::io CLI11::CLI11 TBB::tbb)
fprm_set_warnings(fprm)
install(TARGETS fprm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
