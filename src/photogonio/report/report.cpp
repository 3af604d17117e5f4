#include "photogonio/report/report.h"

#include "photogonio/core/output.h"
#include "photogonio/core/version.h"
#include "photogonio/report/brdf_views.h"
#include "photogonio/report/html.h"
#include "photogonio/report/run_data.h"
#include "photogonio/report/sections.h"

namespace photogonio::report {

namespace fs = std::filesystem;

const std::vector<std::string>& report_sections() {
  static const std::vector<std::string> ids{"setup", "colour",     "coverage",  "curves",     "chromaticity",
                                            "study", "comparison", "residuals", "parameters", "renders"};
  return ids;
}

namespace {

const std::vector<std::string>& section_titles() {
  static const std::vector<std::string> titles{"Setup and capture",
                                               "Colour calibration",
                                               "Coverage (θ_i, θ_r)",
                                               "Measured and fitted f_r",
                                               "Chromaticity u'v'",
                                               "Lighting-subset study",
                                               "Comparison with a gonio-spectrophotometer",
                                               "Residuals",
                                               "Parameters and fit quality",
                                               "Renders"};
  return titles;
}

// Screen: figures at their drawn size, scaled down to the column; print: A4 portrait, no
// navigation, figures kept whole and scaled to the page width.
constexpr const char* kStyle =
    R"(body{font-family:"DejaVu Sans",sans-serif;max-width:1240px;margin:1.5em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.6em;margin-bottom:.2em}h2{border-bottom:2px solid #ccc;padding-bottom:.2em;margin-top:2em}h3{margin-top:1.4em}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #ddd;padding:.2em .6em;text-align:left;font-size:.9em}
th{background:#f3f3f3}
figure{margin:1em 0}figure.plot img{display:block;max-width:100%;height:auto}
figure.render{display:inline-block;margin:.5em 1em .5em 0;vertical-align:top}figure.render img{display:block;image-rendering:auto}
figcaption{font-size:.9em;color:#444;margin-top:.3em;max-width:1150px}
.note{color:#8a5a00}.verdict{background:#fff4e0;border-left:4px solid #d98c00;padding:.4em .8em}
pre{background:#f7f7f7;padding:.6em;overflow:auto;max-height:32em;font-size:.82em;border:1px solid #e4e4e4}
details{margin:.6em 0}details summary{cursor:pointer;color:#333}details summary code{font-size:.9em}
nav{display:flex;flex-wrap:wrap;gap:.2em 1.2em;margin:.8em 0 1.2em}nav a{white-space:nowrap}footer{margin-top:3em;font-size:.8em;color:#666}
@page{size:A4 portrait;margin:14mm}
@media print{body{max-width:none;margin:0;padding:0;font-size:10pt}pre{max-height:none}nav{display:none}
h2{break-after:avoid;page-break-after:avoid}figure,table,pre{break-inside:avoid;page-break-inside:avoid}
figure.plot img,figure.render img{max-width:100%;height:auto}details>*{display:block}a{color:inherit;text-decoration:none}})";

}  // namespace

ReportSummary write_report(const fs::path& dir, const fs::path& out_html, const ReportOptions& options) {
  const RunData run = load_run(dir);
  check_output_path(out_html, {options.force, run.inputs});
  ReportSummary summary;
  summary.html = out_html;
  summary.samples = run.samples ? run.samples->size() : 0;
  summary.fits = run.fits.size();
  summary.study = run.study.has_value();
  PageCounters page;
  page.notes = run.notes;
  const auto fits = evaluate_fits(run);
  const std::string title =
      options.title.empty() ? "photogonio report — " + fs::absolute(dir).filename().string() : options.title;
  const auto& ids = report_sections();
  const auto& titles = section_titles();
  std::string nav = "<nav>";
  for (std::size_t k = 0; k < titles.size(); ++k)
    nav += "<a href=\"#" + ids[k] + "\">" + html_escape(titles[k]) + "</a>";
  nav += "</nav>";
  std::string body;
  body += section(ids[0], titles[0], setup_section(run, options));
  body += section(ids[1], titles[1], colour_section(run, page));
  body += section(ids[2], titles[2], coverage_section(run, page));
  body += section(ids[3], titles[3], curves_section(run, fits, page) + brdf_views(run, page));
  body +=
      section(ids[4], titles[4], chromaticity_section(run, fits, page) + hue_shift_figure(run, fits, page));
  body += section(ids[5], titles[5], study_section(run, page));
  body += section(ids[6], titles[6], comparison_section(run, page));
  body += section(ids[7], titles[7], residuals_section(run, fits, page));
  body += section(ids[8], titles[8], parameters_section(run, fits));
  body += section(ids[9], titles[9], renders_section(run, options, page));
  summary.sections = ids;
  summary.notes = page.notes;
  summary.plots = page.plots;
  summary.renders = page.renders;
  std::string notes_html;
  if (!page.notes.empty()) {
    notes_html = "<h3>Notes</h3><ul>";
    for (const auto& n : page.notes) notes_html += "<li>" + html_escape(n) + "</li>";
    notes_html += "</ul>";
  }
  const std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" "
      "content=\"width=device-width, initial-scale=1\"><title>" +
      html_escape(title) + "</title><style>" + kStyle + "</style></head><body>\n<h1>" + html_escape(title) +
      "</h1>" + nav + "\n" + body + notes_html + "<footer>Written by photogonio " + html_escape(kVersion) +
      ". Self-contained: every figure is inlined (plots by gnuplot, renders PNG); no scripts, no "
      "network.</footer>\n"
      "</body></html>\n";
  write_text_atomic(out_html, html);
  return summary;
}

}  // namespace photogonio::report
