# Bridges to other planning libraries and languages, each its own target depending on the core,
# never the reverse: the core and the fprm command build without them.
if(FPRM_WITH_OMPL)
  find_package(ompl QUIET)
  if(ompl_FOUND OR OMPL_FOUND)
    add_subdirectory(ompl)
  else()
    message(STATUS "fprm: OMPL not found; fprm::ompl and fprm plan --planner ompl:NAME are off")
  endif()
endif()

if(FPRM_WITH_PYTHON)
  # Debian's pybind11 and numpy are built for the system interpreter, which a python3 earlier on
  # PATH (a virtualenv, pyenv) may not be; give -DPython_EXECUTABLE=... to choose another.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module QUIET)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "fprm: pybind11 or the Python headers not found; the fprm Python package is off")
  endif()
endif()
