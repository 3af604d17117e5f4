#include "photogonio/report/figure.h"

#include "photogonio/report/html.h"

namespace photogonio::report {

const char* const kPlotStyle =
    "set border lw 1.2\n"
    "set grid lc rgb '#d8d8d8' lw 0.8\n"
    "set key outside right top box opaque samplen 2 spacing 1.1\n"
    "set linetype 1 lc rgb '#1f77b4' lw 2\n"
    "set linetype 2 lc rgb '#d62728' lw 2\n"
    "set linetype 3 lc rgb '#2ca02c' lw 2\n"
    "set linetype 4 lc rgb '#9467bd' lw 2\n"
    "set linetype 5 lc rgb '#ff7f0e' lw 2\n"
    "set linetype 6 lc rgb '#8c564b' lw 2\n"
    "set linetype 7 lc rgb '#e377c2' lw 2\n"
    "set linetype 8 lc rgb '#17becf' lw 2\n"
    "set linetype cycle 8\n";

std::string plot_figure(const Plot& plot, const std::string& caption, PageCounters& page) {
  Plot styled = plot;
  styled.script = std::string(kPlotStyle) + plot.script;
  std::string error;
  const auto svg = render_svg(styled, &error);
  if (!svg) {
    page.notes.push_back(caption + ": " + error);
    return "<p class=\"note\">" + html_escape(caption + ": " + error) + "</p>";
  }
  ++page.plots;
  const std::string img = inline_image(*svg, "image/svg+xml", caption);
  // The SVG has a viewBox only: give the image its drawn size (CSS scales it down to the page).
  const std::string sized = "<img width=\"" + std::to_string(plot.width_px) + "\" height=\"" +
                            std::to_string(plot.height_px) + "\"" + img.substr(4);
  return "<figure class=\"plot\">" + sized + "<figcaption>" + html_escape(caption) +
         "</figcaption></figure>\n";
}

std::pair<int, int> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    return (static_cast<int>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<int>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<int>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<int>(static_cast<unsigned char>(png[at + 3]));
  };
  return {be32(16), be32(20)};
}

std::string render_figure(const std::string& png, const std::string& caption, PageCounters& page) {
  ++page.renders;
  const auto [w, h] = png_size(png);
  const std::string img = inline_image(png, "image/png", caption);
  const std::string sized =
      w > 0 ? "<img width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) + "\"" + img.substr(4)
            : img;
  return "<figure class=\"render\">" + sized + "<figcaption>" + html_escape(caption) +
         "</figcaption></figure>\n";
}

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\"><h2>" + html_escape(title) + "</h2>\n" + body + "\n</section>\n";
}

std::string unavailable(const std::string& why) {
  return "<p class=\"note\">Not available: " + html_escape(why) + "</p>";
}

std::string paragraph(const std::string& text) { return "<p>" + html_escape(text) + "</p>"; }

std::string gp_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (c == '_' || c == '^' || c == '@' || c == '&' || c == '{' || c == '}') {
      out += "\\";
      out += c;
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace photogonio::report
