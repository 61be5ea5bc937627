# libFuzzer targets (scripts/fuzz): one per reader, one per mesh format and one for the
# configuration checks. Built only with FPRM_BUILD_FUZZ=ON (clang), which also instruments the
# libraries for coverage.
function(fprm_add_fuzz_target name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fprm::io -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FPRM_FUZZ_SCENE_DIR="${PROJECT_SOURCE_DIR}/tests/data/open_scene" ${ARGN})
  fprm_set_warnings(${name})
endfunction()

foreach(reader scene plate path roadmap)
  fprm_add_fuzz_target(fuzz_${reader}_json fuzz_json_reader.cpp FPRM_FUZZ_READER="${reader}")
endforeach()
foreach(format off ply obj stl)
  fprm_add_fuzz_target(fuzz_${format}_mesh fuzz_mesh_reader.cpp FPRM_FUZZ_EXTENSION=".${format}")
endforeach()
fprm_add_fuzz_target(fuzz_configuration_check fuzz_configuration_check.cpp)
