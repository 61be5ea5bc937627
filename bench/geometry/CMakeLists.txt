# Geometry hot paths: plate meshing, collision, clearance, rays, assembly load and tree build,
# the certificate's margin queries in meshes/box and in a generated voxel cavity, the self-contact search,
# and the exact collision backends side by side (fprm's trees, CGAL AABB tree, FCL, Embree).
fprm_add_benchmark(fprm_geometry_bench
  SOURCES
    bench_cases.cpp
    cavity_margin_bench.cpp
    collision_backends_bench.cpp
    embree_collide_bench.cpp
    geometry_bench.cpp
    margin_bench.cpp
    self_distance_bench.cpp
  LIBS fprm::geometry fprm_meshgen CGAL::CGAL fcl embree)
