// Swept volumes, pictures, and their files.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "conversions.hpp"
#include "fprm/api/render_scene.hpp"
#include "fprm/api/sweep_path.hpp"
#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/mesh_file.hpp"
#include "fprm/io/png_file.hpp"

namespace fprm::python {

namespace {

using Vertices = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Faces = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

py::array_t<std::uint8_t> image_array(const RgbImage& image) {
  py::array_t<std::uint8_t> array({image.height, image.width, 3});
  std::copy(image.pixels.begin(), image.pixels.end(), array.mutable_data());
  return array;
}

RgbImage image_value(
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& array) {
  if (array.ndim() != 3 || array.shape(2) != 3 || array.shape(0) < 1 || array.shape(1) < 1)
    throw InputError("", "image", "", "must be a (height, width, 3) array of 8-bit RGB");
  RgbImage image(static_cast<int>(array.shape(1)), static_cast<int>(array.shape(0)));
  std::copy(array.data(), array.data() + image.pixels.size(), image.pixels.begin());
  return image;
}

}  // namespace

void bind_outputs(py::module_& m) {
  py::class_<PathSweep>(m, "Sweep", "The swept volume of a path (docs/sweep.md).")
      .def_property_readonly(
          "vertices", [](const PathSweep& s) { return s.swept.mesh.vertices; }, "V (n, 3), m")
      .def_property_readonly(
          "faces", [](const PathSweep& s) { return s.swept.mesh.faces; },
          "F (m, 3): closed, 2-manifold, outward")
      .def_property_readonly(
          "margin", [](const PathSweep& s) { return s.swept.margin; },
          "m: every point this close to the sampled plates is inside")
      .def_readonly("required_margin", &PathSweep::required_margin)
      .def_readonly("volume", &PathSweep::volume, "m^3")
      .def_readonly("resolution", &PathSweep::resolution)
      .def_readonly("seconds", &PathSweep::seconds)
      .def_property_readonly("alpha", [](const PathSweep& s) { return s.swept.alpha; })
      .def_property_readonly("attempts", [](const PathSweep& s) { return s.swept.attempts; });
  m.def(
      "sweep",
      [](const Scene& scene, const PathFile& path, double offset, double alpha) {
        py::gil_scoped_release release;
        return sweep_path(scene, path, SweepRequest{offset, alpha}, "path");
      },
      py::arg("scene"), py::arg("path"), py::kw_only(), py::arg("offset") = 0.0,
      py::arg("alpha") = 0.0,
      "One closed mesh containing the plate's solid along the path's whole motion, grown by "
      "offset (m), as fprm sweep. Releases the GIL; not interruptible.");
  m.def(
      "plate_frames",
      [](const PathFile& path, int count) {
        require_count("count", count, 2, static_cast<long long>(1000));
        py::list frames;
        for (const TriangleMesh& mesh : plate_frames(path, count))
          frames.append(py::make_tuple(mesh.vertices, mesh.faces));
        return frames;
      },
      py::arg("path"), py::arg("count") = 10,
      "The plate's solid at `count` waypoints evenly spaced along the path, as (V, F) tuples.");
  m.def(
      "write_mesh",
      [](const std::string& file, const Vertices& vertices, const Faces& faces) {
        if (!vertices.allFinite()) throw InputError("", "vertices", "", "must be finite");
        if (faces.size() > 0 && (faces.minCoeff() < 0 || faces.maxCoeff() >= vertices.rows()))
          throw InputError("", "faces", "", "must index the vertices");
        write_mesh(file, TriangleMesh{vertices, faces});
      },
      py::arg("file"), py::arg("vertices"), py::arg("faces"),
      "Writes (V, F) as .off or .ply (by the file's extension), atomically.");
  m.def(
      "render",
      [](const Scene& scene, const std::optional<PathFile>& path, int width, int height,
         int frames) {
        RenderRequest request;
        request.width = width;
        request.height = height;
        request.frames = frames;
        py::gil_scoped_release release;
        const Rendering rendering = render_scene(scene, path ? &*path : nullptr, request);
        py::gil_scoped_acquire gil;
        return image_array(rendering.picture);
      },
      py::arg("scene"), py::arg("path") = py::none(), py::kw_only(), py::arg("width") = 1280,
      py::arg("height") = 960, py::arg("frames") = 3,
      "A ray-traced picture of the obstacles and the plate at the start, `frames` intermediate "
      "waypoints and the goal (the scene's start and goal without a path), as fprm render: a "
      "(height, width, 3) uint8 array. Releases the GIL.");
  m.def(
      "write_png",
      [](const std::string& file,
         const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& image) {
        write_png(file, image_value(image));
      },
      py::arg("file"), py::arg("image"),
      "Writes a (height, width, 3) uint8 array as a PNG, atomically.");
}

}  // namespace fprm::python
