# The Python package `fprm` (docs/python.md): the pybind11 module fprm._fprm over the library
# facade, and the pure-Python modules beside it (fprm.study). The build tree's python/ directory
# is importable as it is: PYTHONPATH=BUILD/python python3 -c "import fprm".
set(FPRM_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
set(FPRM_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")
set(FPRM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where cmake --install puts the fprm package, relative to the prefix")

pybind11_add_module(fprm_python MODULE
  src/bind_mechanics.cpp
  src/bind_outputs.cpp
  src/bind_paths.cpp
  src/bind_scene.cpp
  src/conversions.cpp
  src/module.cpp)
set_target_properties(fprm_python PROPERTIES OUTPUT_NAME _fprm
  LIBRARY_OUTPUT_DIRECTORY ${FPRM_PYTHON_BUILD_DIR}/fprm)
target_link_libraries(fprm_python PRIVATE fprm::api)
target_compile_definitions(fprm_python PRIVATE FPRM_VERSION="${PROJECT_VERSION}")
fprm_set_warnings(fprm_python)

set(FPRM_PYTHON_SOURCES fprm/__init__.py fprm/__main__.py fprm/study.py)
foreach(file ${FPRM_PYTHON_SOURCES})
  configure_file(${file} ${FPRM_PYTHON_BUILD_DIR}/${file} COPYONLY)
  get_filename_component(directory ${file} DIRECTORY)
  install(FILES ${file} DESTINATION ${FPRM_PYTHON_INSTALL_DIR}/${directory})
endforeach()
install(TARGETS fprm_python LIBRARY DESTINATION ${FPRM_PYTHON_INSTALL_DIR}/fprm)
