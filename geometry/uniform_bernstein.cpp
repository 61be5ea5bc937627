#include "fprm/geometry/uniform_bernstein.hpp"

#include <array>
#include <cstddef>
#include <stdexcept>

namespace fprm {

const Eigen::MatrixXd& uniform_bernstein_values(int degree, int samples) {
  if (degree < 0 || samples < 0)
    throw std::invalid_argument("uniform_bernstein_values: negative degree or sample count");
  struct Entry {
    int degree = -1, samples = -1;
    Eigen::MatrixXd values;
  };
  // A few recent tables per thread: the elastic limits sample two hodographs of one degree at a
  // fixed count on every equilibrium; the self-contact search varies its count and just misses.
  constexpr std::size_t kEntries = 6;
  thread_local std::array<Entry, kEntries> cache;
  thread_local std::size_t next = 0;
  for (const Entry& entry : cache)
    if (entry.degree == degree && entry.samples == samples) return entry.values;
  Entry& entry = cache[next];
  next = (next + 1) % kEntries;
  Eigen::ArrayXd u = Eigen::ArrayXd::Zero(samples);
  for (int j = 1; j < samples; ++j) u[j] = static_cast<double>(j) / (samples - 1);
  const Eigen::ArrayXd v = 1.0 - u;
  // Column i holds B_degree^i at every sample, the same recurrence as bernstein_values.
  Eigen::ArrayXXd b = Eigen::ArrayXXd::Zero(samples, degree + 1);
  b.col(0).setOnes();
  for (int d = 1; d <= degree; ++d) {
    for (int i = d; i >= 1; --i) b.col(i) = v * b.col(i) + u * b.col(i - 1);
    b.col(0) *= v;
  }
  entry = {degree, samples, b.matrix()};
  return entry.values;
}

}  // namespace fprm
