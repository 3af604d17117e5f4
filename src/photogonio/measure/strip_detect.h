#pragma once
// Finding the sample and the reference strip in a photograph of the cylinder: the horizontal
// bands where the picture is uniform down each column, separated by edges (rows where the
// picture changes from one row to the next in most columns). The cylinder's axis is vertical,
// so within one material a column's radiance hardly changes from row to row; at a boundary
// between two materials it changes in most columns at once.
#include <vector>

#include "photogonio/imaging/image.h"
#include "photogonio/measure/manifest.h"

namespace photogonio::measure {

struct StripDetectOptions {
  // A row boundary is an edge when the median over the columns of the relative step
  // |I(r+1) − I(r)| / max(I(r), I(r+1)) exceeds max(min_edge_step, noise_factor × the median
  // step of all boundaries) — the median boundary lies inside a band and gives the noise.
  double min_edge_step = 0.05;
  double noise_factor = 6.0;
  int min_band_rows = 3;         // a shorter run of uniform rows is not a band
  double margin_fraction = 0.1;  // rows left out at each edge of a band: this fraction of it,
  int min_margin_rows = 2;       // but at least this many
  int max_margin_rows = 10;      // and at most this many (an edge's blur, not the band's size)
  int max_strip_rows = 8;        // a strip's rows: at most this many, nearest the optical centre
  // A band whose median signal is below this fraction of the brightest band's is unlit (the
  // background above or below the cylinder, a black mask) and is not a strip.
  double min_band_signal_fraction = 0.02;
};

struct DetectedBands {
  std::vector<RowBand> bands;      // every lit uniform band, top to bottom
  std::vector<double> edge_step;   // per boundary r | r+1 (height − 1 values)
  std::vector<double> row_signal;  // per row: the median signal over the columns
  double edge_threshold = 0.0;     // the edge_step above which a boundary is an edge
};

// The bands of `image` (any channel count: the channels are averaged) over the columns
// [column_begin, column_end), the ones whose ray meets the cylinder. Throws InputError naming
// the image when the column range is empty.
DetectedBands detect_bands(const imaging::Image& image, int column_begin, int column_end,
                           const StripDetectOptions& options = {});

// The two bands nearest the row `centre_row` (the optical centre's), top one first. Throws
// InputError naming `source` when fewer than two bands were found.
std::pair<RowBand, RowBand> bands_nearest(const DetectedBands& found, double centre_row,
                                          const std::string& source);

// A strip's rows inside `band`: a margin from each edge, then at most max_strip_rows rows on the
// band's side nearest `centre_row`. Throws InputError naming `source` when the band is too
// narrow to leave a row inside its margins.
RowBand strip_rows(const RowBand& band, double centre_row, const StripDetectOptions& options,
                   const std::string& source);

// Rows in both bands ([max begin, min end)); count() <= 0 when they do not overlap.
RowBand band_intersection(const RowBand& a, const RowBand& b);

}  // namespace photogonio::measure
