# fprm's C++ examples, a project of their own that uses the installed library as any outside
# project would (tests/cmake_export/run builds and runs them against a scratch install):
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(fprm_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(fprm 0.1 REQUIRED)
foreach(example solve_equilibrium plan_scene own_validity_checker)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE fprm::fprm)
endforeach()
