fprm_add_module(geometry
  SOURCES
    bezier_curve.cpp
    collision_world.cpp
    input_error.cpp
    mesh_reader.cpp
    obstacle_assembly.cpp
    plate_surface.cpp
    rigid_transform.cpp
    swept_volume.cpp
    triangle_distance.cpp
    triangle_mesh.cpp
    triangle_tree.cpp
  HEADERS
    bezier_curve.hpp
    collision_world.hpp
    input_error.hpp
    mesh_reader.hpp
    obstacle_assembly.hpp
    plate_surface.hpp
    rigid_transform.hpp
    swept_volume.hpp
    triangle_distance.hpp
    triangle_mesh.hpp
    triangle_tree.hpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS CGAL::CGAL embree)
