#pragma once
// The page's building blocks shared by the sections: a gnuplot figure with its caption (or a
// note saying why it is missing), a section, a "not available" paragraph, gnuplot quoting.
#include <cstddef>
#include <string>
#include <vector>

#include "photogonio/report/gnuplot.h"

namespace photogonio::report {

// What the sections add to while the page is written.
struct PageCounters {
  std::size_t plots = 0;
  std::size_t renders = 0;
  std::vector<std::string> notes;
};

// The common look of every plot (font, grid, colours, the key outside the data); prepended to
// each script by plot_figure.
extern const char* const kPlotStyle;

// <figure class="plot"> with the SVG inlined at the plot's width (the SVG itself carries only
// a viewBox) and a <figcaption> saying what is drawn; a note when gnuplot failed.
std::string plot_figure(const Plot& plot, const std::string& caption, PageCounters& page);
// <figure class="render"> with a PNG inlined at its natural size.
std::string render_figure(const std::string& png, const std::string& caption, PageCounters& page);

std::string section(const std::string& id, const std::string& title, const std::string& body);
std::string unavailable(const std::string& why);
std::string paragraph(const std::string& text);

// A gnuplot single-quoted string of plain text: quotes doubled, and the enhanced-text
// control characters (_ ^ @ & { }) escaped so names print as written.
std::string gp_quote(const std::string& text);

// PNG width and height from its IHDR chunk; {0, 0} when not a PNG.
std::pair<int, int> png_size(const std::string& png);

}  // namespace photogonio::report
