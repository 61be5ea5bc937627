# Google Benchmark programs, one per hot path; each prints machine-readable rows
# (run with --benchmark_format=csv or json).
function(fprm_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE benchmark::benchmark ${ARG_LIBS})
  # Shared benchmark helpers are included as "bench/...", from the repository root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FPRM_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes"
    FPRM_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  fprm_set_warnings(${name})
endfunction()

file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
