cmake_minimum_required(VERSION 3.25)
project(fprm VERSION 0.1.0 DESCRIPTION "Path planning for elastic plates" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FPRM_WERROR "Treat compiler warnings as errors" OFF)
option(FPRM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FPRM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FPRM_WITH_OMPL "Build the OMPL bridge fprm::ompl when OMPL is found" ON)
option(FPRM_WITH_PYTHON "Build the Python package fprm when pybind11 is found" ON)
option(FPRM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FPRM_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)

# scripts/test --sanitize: every error is fatal, so that a test run with one fails. -O1 and line
# tables only (enough for symbolized stack traces) instead of the build type's -O3 and no debug
# information keep the instrumented build affordable on 2 cores (docs/testing.md).
if(FPRM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
# Coverage feedback for libFuzzer in every library the targets reach.
if(FPRM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FPRM_BUILD_FUZZ needs clang (scripts/fuzz configures clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# A sanitized or fuzzing Python module would need the sanitizer runtime preloaded into python3.
if(FPRM_SANITIZE OR FPRM_BUILD_FUZZ)
  set(FPRM_WITH_PYTHON OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/FprmArch.cmake)
include(cmake/FprmDependencies.cmake)
include(cmake/FprmModule.cmake)

# Modules in dependency order: each may use only those before it.
set(FPRM_MODULES geometry mechanics validation planning io api)
# Library headers are included as <fprm/MODULE/file.hpp>, in the tree as when installed, so their
# names cannot collide with another library's. The build tree's include/fprm links each module's
# directory; the installed tree copies the headers there.
set(FPRM_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${FPRM_BUILD_INCLUDE_DIR}/fprm)
foreach(module ${FPRM_MODULES} bridges)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${module} ${FPRM_BUILD_INCLUDE_DIR}/fprm/${module} SYMBOLIC)
endforeach()
# Optional bridges to other libraries (bridges/*), each its own target; the core never needs them.
foreach(module ${FPRM_MODULES} bridges apps)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

fprm_write_umbrella_header()

# The generator of the bundled obstacle assemblies (scripts/generate-meshes).
add_subdirectory(meshes/generator)

# Umbrella target: every module but fprm::validation (which links CHOLMOD; link it by name).
add_library(fprm_fprm INTERFACE)
set_target_properties(fprm_fprm PROPERTIES EXPORT_NAME fprm)
get_property(umbrella_modules GLOBAL PROPERTY FPRM_UMBRELLA_MODULES)
target_link_libraries(fprm_fprm INTERFACE ${umbrella_modules})
add_library(fprm::fprm ALIAS fprm_fprm)
install(TARGETS fprm_fprm EXPORT fprmTargets)

if(FPRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FPRM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FPRM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

install(EXPORT fprmTargets NAMESPACE fprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fprm)
configure_package_config_file(cmake/fprmConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fprmConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fprm)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fprmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/fprmConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/fprmConfigVersion.cmake
  cmake/FindCHOLMOD.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fprm)
