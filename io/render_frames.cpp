#include "io/render_frames.hpp"

#include <algorithm>
#include <cmath>

namespace fprm {

std::vector<std::size_t> frame_indices(std::size_t count, int intermediate) {
  std::vector<std::size_t> indices;
  if (count == 0) return indices;
  const int intervals = intermediate + 1;
  for (int i = 0; i <= intervals; ++i) {
    const auto index = static_cast<std::size_t>(
        std::llround(static_cast<double>(i) * static_cast<double>(count - 1) / intervals));
    if (indices.empty() || index != indices.back()) indices.push_back(index);
  }
  return indices;
}

Eigen::Vector3d path_colour(double s) {
  // Endpoints chosen to stay distinct for colour-blind readers (blue-orange is the safe pair).
  const Eigen::Vector3d start(0.12, 0.38, 0.85);
  const Eigen::Vector3d goal(0.95, 0.50, 0.08);
  const double t = std::clamp(s, 0.0, 1.0);
  return (1 - t) * start + t * goal;
}

}  // namespace fprm
