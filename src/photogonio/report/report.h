#pragma once
// The HTML report of a run directory: one self-contained page that opens offline —
// every image inlined (gnuplot SVG and PNG renders as base64 data URIs), no scripts, no
// external links. Sections (with these element ids): setup, colour, coverage, curves,
// chromaticity, study, comparison, residuals, parameters, renders.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace photogonio::report {

struct ReportOptions {
  std::string title;   // default: "photogonio report — <dir name>"
  bool render = true;  // render a sphere of every fitted model (and of MERL/ground truth files)
  int render_size_px = 160;
  int render_spp = 16;
  std::uint64_t seed = 1;            // of the renders
  std::vector<std::string> command;  // recorded in the page's provenance
  std::string run_label;             // how the page names the run directory (default: its path)
  bool force = false;                // replace an existing out_html
};

struct ReportSummary {
  std::filesystem::path html;
  std::size_t samples = 0;
  std::size_t fits = 0;
  std::size_t plots = 0;
  std::size_t renders = 0;
  bool study = false;
  std::vector<std::string> sections;  // the section ids written
  std::vector<std::string> notes;     // what was not available and why
};

// The section ids, in page order.
const std::vector<std::string>& report_sections();

// Reads DIR (samples.csv + sidecar, the FitResult JSONs, summary.csv, camera_to_xyz.json,
// colour/ (sensitivities, ColorChecker), study/results.csv, comparison/, PNG renders
// under DIR/renders) and writes out_html atomically. InputError when DIR does not exist or
// holds neither samples nor fits; out_html obeys check_output_path (no silent overwrite).
ReportSummary write_report(const std::filesystem::path& dir, const std::filesystem::path& out_html,
                           const ReportOptions& options = {});

}  // namespace photogonio::report
