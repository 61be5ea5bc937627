find_program(FPRM_ASSIMP_EXECUTABLE assimp REQUIRED)
fprm_add_test_suite(fprm_apps_tests
  SOURCES
    bundled_plans_test.cpp
    cancellation_test.cpp
    check_command_test.cpp
    mesh_command_test.cpp
    plan_command_test.cpp
    plate_model_test.cpp
    refused_path_test.cpp
    ${PROJECT_SOURCE_DIR}/apps/refused_path.cpp
    render_command_test.cpp
    solve_command_test.cpp
    sweep_command_test.cpp
  LIBS nlohmann_json::nlohmann_json fprm::io)
target_compile_definitions(fprm_apps_tests PRIVATE
  FPRM_EXECUTABLE="$<TARGET_FILE:fprm>"
  FPRM_ASSIMP="${FPRM_ASSIMP_EXECUTABLE}")
add_dependencies(fprm_apps_tests fprm)
