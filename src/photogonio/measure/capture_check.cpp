#include "photogonio/measure/capture_check.h"

#include <fstream>
#include <regex>
#include <sstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/geometry/ruler.h"
#include "photogonio/imaging/hdr.h"

namespace photogonio::measure {
namespace fs = std::filesystem;

std::optional<std::string> point_manifest_setup(const std::string& text, const std::string& new_setup,
                                                const std::string& note) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string line;
  bool in_table = false, done = false;
  static const std::regex setup_line(R"re(^\s*setup\s*=\s*("([^"\\]|\\.)*"|'[^']*')\s*(#.*)?$)re");
  static const std::regex table_line(R"(^\s*\[)");
  while (std::getline(in, line)) {
    std::smatch mt;
    if (std::regex_search(line, table_line)) in_table = true;
    if (!done && !in_table && std::regex_match(line, mt, setup_line)) {
      out << "setup = \"" << new_setup << "\"  # " << note << "; was: setup = " << mt[1].str() << "\n";
      done = true;
      continue;
    }
    out << line << "\n";
  }
  if (!done) return std::nullopt;
  return out.str();
}

namespace {

// The angular ruler's ticks in the first light's merged ruler band (the manifest's [ruler]).
std::optional<RulerObservation> ruler_ticks(const Manifest& m, int chunk_rows) {
  if (!m.ruler || m.lights.empty()) return std::nullopt;
  const LightCapture& cap = m.lights.front();
  const std::vector<imaging::BracketFile> files = bracket_files(cap, m);
  const imaging::HdrOptions h = hdr_options(m);
  imaging::ReadOptions read;
  read.row_begin = m.ruler->rows.begin;
  read.row_end = m.ruler->rows.end;
  const imaging::HdrResult hdr = imaging::merge_linear_files(files, h, read, chunk_rows);
  const imaging::Image& im = hdr.radiance;
  Eigen::ArrayXXd grey(im.height, im.width);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      double sum = 0.0;
      for (int c = 0; c < im.channels; ++c) sum += im.at(x, y, c);
      grey(y, x) = sum / im.channels;
    }
  RulerObservation o;
  try {
    o.found = geometry::find_ticks(grey, 0, im.height);
  } catch (const InputError&) {
    return std::nullopt;  // no ticks in this light's picture: the ruler is left out
  }
  o.tick_theta_s_deg = m.ruler->spec.tick_theta_s_deg;
  o.row_px = 0.5 * (m.ruler->rows.begin + m.ruler->rows.end - 1);
  return o;
}

}  // namespace

CaptureCheckResult capture_check(const fs::path& manifest_path, const CaptureCheckOptions& o) {
  const Manifest m = load_manifest(manifest_path);
  CaptureCheckResult r;
  // Where a refined setup would go, checked before any work.
  fs::path out;
  const bool inline_setup = !fs::is_regular_file(m.setup_source);
  if (o.refine_setup) {
    const std::string stem = inline_setup ? "setup" : fs::path(m.setup_source).stem().string();
    out = m.dir / (stem + ".refined.toml");
    check_output_path(out, {o.force, m.input_files()});
  }
  const std::vector<LightStripRows> rows = read_strip_rows(m, o.chunk_rows);
  check_strips_not_swapped(m, rows);
  r.check = check_geometry(m, rows, o.geometry);
  std::ostringstream text;
  text << format_geometry_check(r.check);
  r.json = {
      {"manifest", m.path.string()}, {"setup", m.setup_source}, {"check", geometry_check_json(r.check)}};
  if (o.refine_setup) {
    const std::optional<RulerObservation> ruler = ruler_ticks(m, o.chunk_rows);
    r.refinement = refine_setup(m, rows, {}, ruler ? &*ruler : nullptr);
    Manifest refined = m;
    refined.setup = r.refinement->refined;
    refined.setup_source = out.string();
    r.refined_check = check_geometry(refined, rows, o.geometry);
    text << format_refinement(*r.refinement)
         << "with the refined setup: " << format_geometry_check(*r.refined_check);
    r.json["refinement"] = refinement_json(*r.refinement);
    r.json["refined_check"] = geometry_check_json(*r.refined_check);
    if (!r.refined_check->passed)
      throw InputError(m.path.string(), 0, "setup",
                       "the setup refined from the pictures still disagrees with them by " +
                           format_number(r.refined_check->max_abs_error_deg) + "° of θ_S (tolerance " +
                           format_number(o.geometry.tolerance_deg) + "°): nothing was written. " +
                           format_refinement(*r.refinement) +
                           "Measure the setup again, or calibrate it with `photogonio calibrate ruler`");
    write_text_atomic(
        out, refined_setup_toml(*r.refinement,
                                o.command.empty() ? "photogonio capture check --refine-setup" : o.command));
    r.refined_setup = out;
    text << "wrote " << out.string() << "\n";
    if (inline_setup) {
      text << m.path.string()
           << " holds its setup inline ([setup]): it was left as it is; point its setup at "
           << out.filename().string() << " by hand to use the refined one\n";
    } else {
      std::ifstream f(m.path, std::ios::binary);
      std::stringstream buf;
      buf << f.rdbuf();
      const auto rewritten =
          point_manifest_setup(buf.str(), out.filename().string(),
                               "refined from the pictures by photogonio capture check --refine-setup");
      if (!rewritten) {
        text << m.path.string()
             << ": no top-level `setup = \"…\"` line found: left as it is; point its setup at "
             << out.filename().string() << " by hand\n";
      } else {
        write_text_atomic(m.path, *rewritten);
        r.manifest_rewritten = true;
        text << "rewrote " << m.path.string() << ": setup = \"" << out.filename().string()
             << "\" (the previous value is kept in a comment on that line)\n";
      }
    }
    r.json["refined_setup"] = out.string();
    r.json["manifest_rewritten"] = r.manifest_rewritten;
  }
  r.text = text.str();
  return r;
}

}  // namespace photogonio::measure
