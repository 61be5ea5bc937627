# The library facade: what the fprm commands do (solve, check, plan, validate, sweep, render) as
# calls on scenes and paths, for C++ programs and the Python bindings; the commands are thin
# callers of it.
fprm_add_module(api
  SOURCES
    check_configuration.cpp
    plan_scene.cpp
    plate_mesh.cpp
    render_scene.cpp
    scene_setup.cpp
    solve_plate.cpp
    sweep_path.cpp
    thread_limit.cpp
    thread_limit.hpp
    validate_scene_path.cpp
    value_checks.cpp
  HEADERS
    check_configuration.hpp
    plan_scene.hpp
    plate_mesh.hpp
    render_scene.hpp
    scene_setup.hpp
    solve_plate.hpp
    sweep_path.hpp
    validate_scene_path.hpp
    value_checks.hpp
  PUBLIC_DEPS fprm::io
  PRIVATE_DEPS TBB::tbb)
