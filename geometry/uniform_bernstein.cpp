#include "fprm/geometry/uniform_bernstein.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace fprm {

const Eigen::MatrixXd& uniform_bernstein_values(int degree, int samples) {
  if (degree < 0 || samples < 0)
    throw std::invalid_argument("uniform_bernstein_values: negative degree or sample count");
  struct Entry {
    int degree = -1, samples = -1;
    std::uint64_t last_use = 0;
    Eigen::MatrixXd values;
  };
  // A few tables per thread, the least recently used replaced: the elastic limits sample two
  // hodographs of one degree at a fixed count on every equilibrium and stay cached, while the
  // self-contact search, whose count varies, only ever replaces its own old tables.
  constexpr std::size_t kEntries = 6;
  thread_local std::array<Entry, kEntries> cache;
  thread_local std::uint64_t clock = 0;
  ++clock;
  Entry* oldest = &cache.front();
  for (Entry& entry : cache) {
    if (entry.degree == degree && entry.samples == samples) {
      entry.last_use = clock;
      return entry.values;
    }
    if (entry.last_use < oldest->last_use) oldest = &entry;
  }
  Entry& entry = *oldest;
  entry.degree = degree;
  entry.samples = samples;
  entry.last_use = clock;
  Eigen::ArrayXd u = Eigen::ArrayXd::Zero(samples);
  for (int j = 1; j < samples; ++j) u[j] = static_cast<double>(j) / (samples - 1);
  const Eigen::ArrayXd v = 1.0 - u;
  // Column i holds B_degree^i at every sample, the same recurrence as bernstein_values.
  auto b = entry.values.setZero(samples, degree + 1).array();
  b.col(0).setOnes();
  for (int d = 1; d <= degree; ++d) {
    for (int i = d; i >= 1; --i) b.col(i) = v * b.col(i) + u * b.col(i - 1);
    b.col(0) *= v;
  }
  return entry.values;
}

}  // namespace fprm
