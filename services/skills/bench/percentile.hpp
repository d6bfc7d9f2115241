// The benches' percentiles: the value below which a share q of the samples lie (q = 1: the largest).
#pragma once

#include <algorithm>
#include <vector>

namespace tiki::skills::bench {

inline double pct(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

}  // namespace tiki::skills::bench
