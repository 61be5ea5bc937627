fprm_add_test_suite(fprm_io_tests
  SOURCES
    atomic_file_test.cpp
    bundled_scenes_test.cpp
    elastica_path_file_test.cpp
    json_reader_test.cpp
    planner_settings_test.cpp
    plate_file_test.cpp
    png_file_test.cpp
    roadmap_file_test.cpp
    scene_file_test.cpp
    scene_renderer_test.cpp
  LIBS fprm::io TBB::tbb)

# The committed meshes/{pipes,box,slot} are what meshes/generator writes (to the last digits).
add_test(NAME fprm_bundled_meshes_up_to_date
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:fprm_generate_meshes>
          -DCOMPARER=$<TARGET_FILE:fprm_compare_generated>
          -DCOMMITTED=${PROJECT_SOURCE_DIR}/meshes -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated_meshes
          -P ${PROJECT_SOURCE_DIR}/meshes/generator/compare_generated.cmake)
