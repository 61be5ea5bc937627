# fprm_add_module(NAME [NOT_IN_UMBRELLA] SOURCES ... HEADERS ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Creates the library fprm_NAME with alias fprm::NAME, exported as fprm::NAME. Headers are
# included as <fprm/NAME/file.hpp>, in the tree (through the build tree's include/fprm links)
# and when installed. NOT_IN_UMBRELLA keeps the module out of fprm::fprm and <fprm/fprm.hpp>.
function(fprm_add_module name)
  cmake_parse_arguments(ARG "NOT_IN_UMBRELLA" "" "SOURCES;HEADERS;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target fprm_${name})
  add_library(${target} ${ARG_SOURCES} ${ARG_HEADERS})
  add_library(fprm::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME fprm_${name}
    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${FPRM_BUILD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  # Users of the installed targets must agree on Eigen's alignment (cmake/FprmArch.cmake).
  target_compile_definitions(${target} INTERFACE $<INSTALL_INTERFACE:${FPRM_EIGEN_ALIGNMENT}>)
  fprm_set_warnings(${target})
  install(TARGETS ${target} EXPORT fprmTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${ARG_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fprm/${name})
  if(NOT ARG_NOT_IN_UMBRELLA)
    set_property(GLOBAL APPEND PROPERTY FPRM_UMBRELLA_MODULES ${target})
    foreach(header ${ARG_HEADERS})
      set_property(GLOBAL APPEND PROPERTY FPRM_PUBLIC_HEADERS fprm/${name}/${header})
    endforeach()
  endif()
endfunction()

# Writes <fprm/fprm.hpp>, which includes every public header of the modules made so far, into
# the build tree's include directory, and installs it.
function(fprm_write_umbrella_header)
  get_property(headers GLOBAL PROPERTY FPRM_PUBLIC_HEADERS)
  set(FPRM_UMBRELLA_INCLUDES "")
  foreach(header ${headers})
    string(APPEND FPRM_UMBRELLA_INCLUDES "#include <${header}>\n")
  endforeach()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/fprm.hpp.in ${FPRM_BUILD_INCLUDE_DIR}/fprm/fprm.hpp
    @ONLY)
  install(FILES ${FPRM_BUILD_INCLUDE_DIR}/fprm/fprm.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fprm)
endfunction()

function(fprm_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra $<$<BOOL:${FPRM_WERROR}>:-Werror>)
endfunction()
