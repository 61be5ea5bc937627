# The obstacle-generation code shared by the bundled assemblies (scripts/generate-meshes) and the
# generated scene families (bench/scenes/generated).
add_library(fprm_meshgen STATIC
  arc_shape.cpp
  assemblies.cpp
  mesh_builder.cpp
  primitives.cpp
  scene_families.cpp
  scene_json.cpp
  voxel_cavity.cpp
  witness_motion.cpp)
target_include_directories(fprm_meshgen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fprm_meshgen PUBLIC fprm::planning nlohmann_json::nlohmann_json)
fprm_set_warnings(fprm_meshgen)

# Writes the bundled obstacle assemblies and their scenes (run scripts/generate-meshes).
add_executable(fprm_generate_meshes main.cpp)
target_link_libraries(fprm_generate_meshes PRIVATE fprm_meshgen)
fprm_set_warnings(fprm_generate_meshes)

# Writes one instance of a generated scene family with its witness path.
add_executable(fprm_generate_scenes generate_scenes.cpp)
target_link_libraries(fprm_generate_scenes PRIVATE fprm_meshgen fprm::io)
fprm_set_warnings(fprm_generate_scenes)

# Compares a generated file with the committed one but for the last digits of its numbers
# (the test fprm_bundled_meshes_up_to_date).
add_executable(fprm_compare_generated compare_generated.cpp)
fprm_set_warnings(fprm_compare_generated)
