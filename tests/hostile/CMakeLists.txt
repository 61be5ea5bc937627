fprm_add_test_suite(fprm_hostile_input_tests
  SOURCES
    hostile_input_test.cpp
    hostile_workspace.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(fprm_hostile_input_tests PRIVATE FPRM_EXECUTABLE="$<TARGET_FILE:fprm>"
  FPRM_HOSTILE_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/planned-files")
add_dependencies(fprm_hostile_input_tests fprm)
