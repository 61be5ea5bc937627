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
  // B_degree^i(u) = C(degree, i) u^i (1 - u)^(degree - i) from running powers: a product of
  // positive factors, accurate to a few units in the last place with no cancellation, exact at
  // both ends, and about degree / 4 times cheaper than the triangular recurrence. Tables are
  // rebuilt whenever the self-contact search asks for a new count, thousands of times in a planning
  // run.
  Eigen::VectorXd binomial(degree + 1);
  binomial[0] = 1.0;
  for (int i = 1; i <= degree; ++i) binomial[i] = binomial[i - 1] * (degree - i + 1) / i;
  entry.values.resize(samples, degree + 1);
  Eigen::VectorXd rising(degree + 1), falling(degree + 1);
  for (int j = 0; j < samples; ++j) {
    const double u = samples > 1 ? static_cast<double>(j) / (samples - 1) : 0.0;
    const double v = 1.0 - u;
    rising[0] = falling[0] = 1.0;
    for (int i = 1; i <= degree; ++i) {
      rising[i] = rising[i - 1] * u;
      falling[i] = falling[i - 1] * v;
    }
    for (int i = 0; i <= degree; ++i)
      entry.values(j, i) = binomial[i] * rising[i] * falling[degree - i];
  }
  return entry.values;
}

}  // namespace fprm
