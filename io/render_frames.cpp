#include "fprm/io/render_frames.hpp"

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

namespace {

struct Hsv {
  double hue, saturation, value;  // hue in degrees
};

Eigen::Vector3d rgb(const Hsv& c) {
  const double h = std::fmod(c.hue, 360.0) / 60.0;
  const double chroma = c.value * c.saturation;
  const double x = chroma * (1 - std::abs(std::fmod(h, 2.0) - 1));
  const double m = c.value - chroma;
  const int sector = static_cast<int>(h);
  const Eigen::Vector3d table[6] = {{chroma, x, 0}, {x, chroma, 0}, {0, chroma, x},
                                    {0, x, chroma}, {x, 0, chroma}, {chroma, 0, x}};
  return table[std::clamp(sector, 0, 5)] + Eigen::Vector3d::Constant(m);
}

}  // namespace

Eigen::Vector3d path_colour(double s) {
  // Blue and orange stay distinct for colour-blind readers. Between them the hue turns through
  // violet, magenta and red (a straight RGB blend would pass through muddy greys), so
  // neighbouring intermediate plates keep distinct, saturated colours.
  const Hsv start{220.0, 0.86, 0.85};
  const Hsv goal{390.0, 0.92, 0.95};  // 30 degrees, one turn on
  const double t = std::clamp(s, 0.0, 1.0);
  return rgb({(1 - t) * start.hue + t * goal.hue, (1 - t) * start.saturation + t * goal.saturation,
              (1 - t) * start.value + t * goal.value});
}

}  // namespace fprm
