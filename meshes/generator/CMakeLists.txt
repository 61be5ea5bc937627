# Writes the bundled obstacle assemblies and their scenes (run scripts/generate-meshes).
add_executable(fprm_generate_meshes
  main.cpp
  arc_shape.cpp
  assemblies.cpp
  mesh_builder.cpp
  primitives.cpp)
target_include_directories(fprm_generate_meshes PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fprm_generate_meshes PRIVATE fprm::mechanics nlohmann_json::nlohmann_json)
fprm_set_warnings(fprm_generate_meshes)
