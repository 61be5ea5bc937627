# A tiny consumer of the installed fprm package: find_package(fprm), link fprm::fprm, solve one
# equilibrium. scripts/test builds and runs it against a scratch install (tests/cmake_export/run).
cmake_minimum_required(VERSION 3.25)
project(fprm_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fprm 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE fprm::fprm)
# The OMPL bridge, when the installed fprm has it.
if(TARGET fprm::ompl)
  add_executable(ompl_consumer ompl_consumer.cpp)
  target_link_libraries(ompl_consumer PRIVATE fprm::ompl)
endif()
