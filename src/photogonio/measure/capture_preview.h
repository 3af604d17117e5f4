#pragma once
// The contact sheet of `photogonio capture init --preview`: one panel per light, its
// best-exposed image, cropped to the cylinder's columns, tone-mapped (scaled by its 99.5th
// percentile, gamma 1/2.2) and scaled to one width (a picture of few rows stretched vertically
// so that it reads), with the detected strips, the column range, the
// measured lit silhouette and terminator (solid) and the setup's predicted ones (dashed) drawn on
// it, a title per panel and a legend.
#include "photogonio/imaging/image.h"
#include "photogonio/measure/capture_init.h"

namespace photogonio::measure {

struct PreviewOptions {
  int panel_width_px = 1000;  // each panel's width: the cylinder's columns scaled to it
  int min_panel_height_px = 140;
};

// An 8-bit RGB image (values 0–255) for imaging::write_image8.
imaging::Image capture_preview(const CaptureInitResult& result, const PreviewOptions& options = {});

}  // namespace photogonio::measure
