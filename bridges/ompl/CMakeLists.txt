# fprm::ompl: fprm scenes as OMPL problems (docs/ompl.md). OMPL 1.5 from Debian (libompl-dev)
# ships no imported target. Only its own include directory is added (as a system directory, so
# that its headers' warnings are not ours), not the /usr/include it also lists, and only libompl
# itself is linked: its OMPL_LIBRARIES also name Boost libraries (filesystem, system) that
# Debian's libompl-dev does not install and that the shared libompl already depends on.
find_library(FPRM_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
set(headers
  equilibrium_state_sampler.hpp
  local_planner_motion_validator.hpp
  ompl_planner.hpp
  planner_names.hpp
  planner_registry.hpp
  plate_problem.hpp
  plate_state_space.hpp
  plate_validity_checker.hpp
  solution_path.hpp)
add_library(fprm_ompl
  equilibrium_state_sampler.cpp
  local_planner_motion_validator.cpp
  ompl_planner.cpp
  planner_registry.cpp
  plate_problem.cpp
  plate_state_space.cpp
  plate_validity_checker.cpp
  solution_path.cpp
  ${headers})
add_library(fprm::ompl ALIAS fprm_ompl)
set_target_properties(fprm_ompl PROPERTIES EXPORT_NAME ompl OUTPUT_NAME fprm_ompl
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(fprm_ompl PUBLIC
  $<BUILD_INTERFACE:${FPRM_BUILD_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(fprm_ompl SYSTEM PUBLIC ${OMPL_INCLUDE_DIR})
target_link_libraries(fprm_ompl PUBLIC fprm::planning ${FPRM_OMPL_LIBRARY})
fprm_set_warnings(fprm_ompl)

# Installed as its own export set: fprmConfig.cmake loads it only when it is there, so the core
# package works without OMPL.
install(TARGETS fprm_ompl EXPORT fprmOmplTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fprm/bridges/ompl)
install(EXPORT fprmOmplTargets NAMESPACE fprm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fprm)
