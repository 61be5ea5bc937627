# Bridges to other planning libraries, each its own target depending on the core, never the
# reverse: the core and the fprm command build without them.
if(FPRM_WITH_OMPL)
  find_package(ompl QUIET)
  if(ompl_FOUND OR OMPL_FOUND)
    add_subdirectory(ompl)
  else()
    message(STATUS "fprm: OMPL not found; fprm::ompl and fprm plan --planner ompl:NAME are off")
  endif()
endif()
