fprm_add_module(io
  SOURCES
    atomic_file.cpp
    equilibrium_json.cpp
    json_reader.cpp
    mesh_file.cpp
    path_file.cpp
    planner_settings.cpp
    plate_file.cpp
    scene_file.cpp
  HEADERS
    atomic_file.hpp
    equilibrium_json.hpp
    json_reader.hpp
    mesh_file.hpp
    path_file.hpp
    planner_settings.hpp
    plate_file.hpp
    scene_file.hpp
  PUBLIC_DEPS fprm::planning nlohmann_json::nlohmann_json
  PRIVATE_DEPS CGAL::CGAL)
