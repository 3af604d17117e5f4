#include "photogonio/imaging/strip.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "photogonio/core/error.h"
#include "photogonio/core/statistics.h"
#include "photogonio/imaging/hdr.h"
#include "photogonio/core/units.h"

namespace photogonio::imaging {

namespace {


struct Moments {
  double mean = kNaN, sd = kNaN;
  int n = 0;
};

Moments moments(const std::vector<double>& v, const std::vector<char>& keep) {
  Moments m;
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep[i]) {
      sum += v[i];
      ++m.n;
    }
  if (m.n == 0) return m;
  m.mean = sum / m.n;
  double ss = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (keep[i]) ss += (v[i] - m.mean) * (v[i] - m.mean);
  m.sd = m.n > 1 ? std::sqrt(ss / (m.n - 1)) : kNaN;
  return m;
}

// Which rows to keep under the chosen rejection rule.
std::vector<char> select_rows(const std::vector<double>& v, const StripOptions& o) {
  std::vector<char> keep(v.size(), 1);
  if (v.size() < 3 || o.method == RowAverage::kMean) return keep;
  if (o.method == RowAverage::kMedianMad) {
    const double med = median(v);
    std::vector<double> dev(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) dev[i] = std::abs(v[i] - med);
    // 1.4826·MAD estimates σ for normal data ([Rousseeuw1993, Eq 1] with b = 1.4826).
    const double sigma = 1.4826 * median(dev);
    if (sigma > 0)
      for (std::size_t i = 0; i < v.size(); ++i) keep[i] = dev[i] <= o.clip_sigma * sigma;
    return keep;
  }
  for (int it = 0; it < o.max_iterations; ++it) {
    const Moments m = moments(v, keep);
    if (m.n < 3 || !(m.sd > 0)) break;
    bool changed = false;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const char k = std::abs(v[i] - m.mean) <= o.clip_sigma * m.sd;
      if (k != keep[i]) changed = true;
      keep[i] = k;
    }
    if (!changed) break;
  }
  return keep;
}

}  // namespace

RowAverage row_average_from_string(const std::string& s, const std::string& source) {
  return parse_enum<RowAverage>(s, source, "row_average");
}

std::string to_string(RowAverage a) { return std::string(enum_name(a)); }

StripProfile extract_strip(const Image& image, const StripOptions& o, const Image* variance,
                           const std::vector<std::uint8_t>* flags) {
  const std::string& src = image.meta.source;
  const int first_row = image.meta.row_offset, last_row = image.meta.row_offset + image.height;
  if (o.row_begin >= o.row_end || o.row_begin < first_row || o.row_end > last_row)
    throw InputError(src, 0, "rows",
                     "strip rows [" + std::to_string(o.row_begin) + ", " + std::to_string(o.row_end) +
                         ") are outside the image rows [" + std::to_string(first_row) + ", " +
                         std::to_string(last_row) + ")");
  const int col_end = o.column_end < 0 ? image.width : o.column_end;
  if (o.column_begin < 0 || col_end > image.width || o.column_begin >= col_end)
    throw InputError(src, 0, "columns",
                     "columns [" + std::to_string(o.column_begin) + ", " + std::to_string(col_end) +
                         ") are outside the image's " + std::to_string(image.width) + " columns");
  if (o.column_stride < 1) throw InputError(src, 0, "stride", "the column stride must be at least 1");
  if (variance && (!variance->same_shape(image) || variance->meta.row_offset != image.meta.row_offset))
    throw InputError(src, 0, "variance", "the variance image's shape differs from the image's");
  if (flags && flags->size() != image.data.size())
    throw InputError(src, 0, "flags", "the flag array's size differs from the image's");

  StripProfile p;
  const int ch = image.channels;
  p.channels = ch;
  p.channel_names = image.meta.channel_names;
  for (int x = o.column_begin; x < col_end; x += o.column_stride) p.column.push_back(x);
  const std::size_t n = p.column.size() * ch;
  p.value.assign(n, kNaN);
  p.std_error.assign(n, kNaN);
  p.std_error_noise.assign(n, kNaN);
  p.rows_used.assign(n, 0);
  p.flags.assign(n, 0);
  const int r0 = o.row_begin - first_row, r1 = o.row_end - first_row;

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, p.column.size(), 64), [&](const auto& range) {
    std::vector<double> v, var;
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const int x = p.column[i];
      for (int c = 0; c < ch; ++c) {
        v.clear();
        var.clear();
        std::uint8_t flag = 0;
        for (int y = r0; y < r1; ++y) {
          const std::size_t idx = image.index(x, y, c);
          const std::uint8_t f = flags ? (*flags)[idx] : 0;
          if (f & kHdrSaturated) {
            flag |= kStripSaturated;
            continue;
          }
          if (f & kHdrUnderexposed) flag |= kStripUnderexposed;
          const double value = image.data[idx];
          if (!std::isfinite(value)) continue;
          v.push_back(value);
          if (variance) var.push_back(variance->data[idx]);
        }
        const std::size_t out = i * ch + c;
        if (v.empty()) {
          p.flags[out] = flag | kStripNoData;
          continue;
        }
        const std::vector<char> keep = select_rows(v, o);
        const Moments m = moments(v, keep);
        p.value[out] = m.mean;
        p.std_error[out] = m.sd / std::sqrt(double(m.n));
        if (variance) {
          double sum_var = 0;
          for (std::size_t j = 0; j < v.size(); ++j)
            if (keep[j]) sum_var += var[j];
          p.std_error_noise[out] = std::sqrt(sum_var) / m.n;
        }
        p.rows_used[out] = m.n;
        p.flags[out] = flag;
      }
    }
  });
  return p;
}

}  // namespace photogonio::imaging
