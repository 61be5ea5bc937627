include(GoogleTest)

# Planning budgets of the tests are multiplied by FPRM_TEST_TIME_SCALE
# (tests/support/sanitizer_scale.hpp, docs/testing.md): code built with FPRM_SANITIZE runs several
# times slower than the Release build, and the box scene's plan, 19 s in Release, then passed
# its scene's 60 s budget. -DFPRM_TEST_TIME_SCALE=N overrides it. Results do not depend on it.
if(NOT DEFINED FPRM_TEST_TIME_SCALE)
  if(FPRM_SANITIZE)
    set(FPRM_TEST_TIME_SCALE 10)
  else()
    set(FPRM_TEST_TIME_SCALE 1)
  endif()
endif()

# Shared helpers (approximate Eigen comparison, data paths, time scale) for every suite.
add_library(fprm_test_support INTERFACE)
target_include_directories(fprm_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(fprm_test_support INTERFACE GTest::gtest GTest::gtest_main Eigen3::Eigen)
target_compile_definitions(fprm_test_support INTERFACE
  FPRM_MESHES_DIR="${PROJECT_SOURCE_DIR}/meshes"
  FPRM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FPRM_TEST_TIME_SCALE=${FPRM_TEST_TIME_SCALE}
  FPRM_TEST_SANITIZED=$<BOOL:${FPRM_SANITIZE}>)

# fprm_add_test_suite(NAME SOURCES ... LIBS ...): one executable per module, each test
# registered with CTest individually and labelled NAME (ctest -L NAME runs one suite).
function(fprm_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fprm_test_support ${ARG_LIBS})
  fprm_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

add_subdirectory(geometry)
add_subdirectory(mechanics)
foreach(module planning io apps ompl hostile generated)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The Python package's pytest files (bridges/python/tests), one CTest test each, when the
# package is built.
if(TARGET fprm_python)
  foreach(suite mechanics scene_and_paths study)
    add_test(NAME python.${suite}
      COMMAND ${FPRM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${PROJECT_SOURCE_DIR}/bridges/python/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${FPRM_PYTHON_BUILD_DIR};FPRM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
