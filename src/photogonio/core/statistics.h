#pragma once
// Order statistics of a sample of values, by value (the vector is reordered in the copy).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace photogonio {

// The median: the middle value, or the mean of the two middle values of an even count; NaN for
// an empty sample.
inline double median(std::vector<double> v) {
  const std::size_t n = v.size();
  if (n == 0) return std::nan("");
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double upper = *mid;
  if (n % 2) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), mid));
}

// The upper median: the value of rank ⌊n/2⌋ (0-based) in ascending order, the median for an odd
// count; one value of the sample, never an average. NaN for an empty sample.
inline double upper_median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace photogonio
