fprm_add_test_suite(fprm_geometry_tests
  SOURCES
    bezier_curve_test.cpp
    collision_world_test.cpp
    midline_self_contact_test.cpp
    obstacle_assembly_test.cpp
    oriented_box_test.cpp
    off_reader_test.cpp
    plate_surface_test.cpp
    ply_reader_test.cpp
    rigid_transform_test.cpp
    swept_volume_test.cpp
    triangle_distance_test.cpp
  LIBS fprm::geometry CGAL::CGAL fcl)
