#include "photogonio/gonio/reference_table.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"
#include "photogonio/core/units.h"

namespace photogonio::gonio {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

// "key: value" / "key = value" pairs of every comment line (several per line, split on , or ;).
std::map<std::string, std::string> comment_pairs(const CsvTable& csv) {
  std::map<std::string, std::string> out;
  for (const auto& line : csv.comments) {
    std::string part;
    std::stringstream ss(line);
    while (std::getline(ss, part, line.find(';') != std::string::npos ? ';' : ',')) {
      const auto pos = part.find_first_of(":=");
      if (pos == std::string::npos) continue;
      const std::string key = lower(trim(part.substr(0, pos)));
      const std::string value = trim(part.substr(pos + 1));
      if (!key.empty() && !out.count(key)) out[key] = value;
    }
  }
  return out;
}

// A wide-form column header naming a wavelength ("390", "390nm", "390 nm", "nm390").
std::optional<double> header_wavelength(const std::string& name) {
  std::string s = lower(trim(name));
  if (s.rfind("nm", 0) == 0) s = s.substr(2);
  if (s.size() > 2 && s.compare(s.size() - 2, 2, "nm") == 0) s = trim(s.substr(0, s.size() - 2));
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v) || v <= 0.0) return std::nullopt;
  return v;
}

void check_angle(double deg, const std::string& source, long line, const std::string& field) {
  if (!(std::abs(deg) < 90.0))
    throw InputError(source, line, field, "angle " + format_number(deg) + " deg is not inside (-90, 90)");
}

struct PointKey {
  double theta_i, theta_r;
  bool operator<(const PointKey& o) const {
    return theta_i < o.theta_i || (theta_i == o.theta_i && theta_r < o.theta_r);
  }
};

}  // namespace

std::string quantity_name(Quantity q) { return std::string(enum_name(q)); }

std::optional<Quantity> parse_quantity(const std::string& name) {
  return find_enum<Quantity>(lower(trim(name)));
}

std::string convention_name(AngleConvention c) { return std::string(enum_name(c)); }

std::optional<AngleConvention> parse_convention(const std::string& name) {
  return find_enum<AngleConvention>(lower(trim(name)));
}

ReferenceTable parse_reference_csv(const std::string& text, const std::string& source,
                                   const ReadOptions& options) {
  const CsvTable csv = parse_csv(text, source);
  const auto pairs = comment_pairs(csv);
  auto comment = [&](const std::string& key) {
    const auto it = pairs.find(key);
    return it == pairs.end() ? std::string() : it->second;
  };

  ReferenceTable t;
  t.source = source;
  t.instrument = comment("instrument");

  if (options.quantity) {
    t.quantity = *options.quantity;
  } else {
    const std::string q = comment("quantity");
    if (q.empty())
      throw InputError(
          source, 0, "quantity",
          "no '# quantity: radiance_factor|brdf|flux_ratio' comment line (or --quantity option)");
    const auto parsed = parse_quantity(q);
    if (!parsed)
      throw InputError(source, 0, "quantity",
                       "unknown quantity '" + q + "' (known: " + enum_names_list<Quantity>() + ")");
    t.quantity = *parsed;
  }
  if (options.detector_solid_angle_sr) {
    t.detector_solid_angle_sr = *options.detector_solid_angle_sr;
  } else if (const std::string w = comment("detector_solid_angle_sr"); !w.empty()) {
    char* end = nullptr;
    t.detector_solid_angle_sr = std::strtod(w.c_str(), &end);
    if (end != w.c_str() + w.size())
      throw InputError(source, 0, "detector_solid_angle_sr", "'" + w + "' is not a number");
  }
  if (t.quantity == Quantity::flux_ratio &&
      !(t.detector_solid_angle_sr > 0.0 && std::isfinite(t.detector_solid_angle_sr)))
    throw InputError(source, 0, "detector_solid_angle_sr",
                     "a flux_ratio table needs the detector's solid angle ω_r > 0 in sr");

  AngleConvention convention = AngleConvention::ours;
  if (options.convention) {
    convention = *options.convention;
  } else if (const std::string c = comment("angle_convention"); !c.empty()) {
    const auto parsed = parse_convention(c);
    if (!parsed)
      throw InputError(source, 0, "angle_convention",
                       "unknown convention '" + c + "' (known: " + enum_names_list<AngleConvention>() + ")");
    convention = *parsed;
  }
  double scale = 1.0;
  if (const std::string s = lower(comment("value_scale")); !s.empty()) {
    if (s == "percent" || s == "100")
      scale = 0.01;
    else if (s != "fraction" && s != "1")
      throw InputError(source, 0, "value_scale", "unknown value_scale '" + s + "' (fraction | percent)");
  }

  const std::size_t ci = csv.column_index("theta_i_deg");
  const std::size_t cr = csv.column_index("theta_r_deg");
  if (csv.row_count() == 0) throw InputError(source, 0, "", "the table has no data rows");

  // Point → band values, in order of first appearance of the bands.
  std::map<PointKey, std::map<std::string, std::pair<double, double>>> points;
  std::map<PointKey, long> point_line;
  std::vector<std::string> band_order;
  std::map<std::string, double> band_wavelength;

  auto add = [&](std::size_t r, double ti, double tr, const std::string& band, double v, double u,
                 const std::string& field) {
    const long line = csv.row_line[r];
    check_angle(ti, source, line, "theta_i_deg");
    check_angle(tr, source, line, "theta_r_deg");
    if (u < 0.0) throw InputError(source, line, "u_value", "negative uncertainty");
    const PointKey key{ti, convention == AngleConvention::ours ? tr : -tr};
    auto& bands = points[key];
    if (!point_line.count(key)) point_line[key] = line;
    if (bands.count(band))
      throw InputError(
          source, line, field,
          "duplicate value for point (" + format_number(ti) + ", " + format_number(tr) + ") band " + band);
    bands[band] = {v * scale, u * scale};
  };

  const bool long_spectral = csv.has_column("wavelength_nm");
  const bool long_channel = csv.has_column("channel");
  if (long_spectral || long_channel) {
    const std::size_t cv = csv.column_index("value");
    const bool has_u = csv.has_column("u_value");
    const std::size_t cu = has_u ? csv.column_index("u_value") : 0;
    const std::size_t cb = csv.column_index(long_spectral ? "wavelength_nm" : "channel");
    for (std::size_t r = 0; r < csv.row_count(); ++r) {
      std::string band;
      if (long_spectral) {
        const double wl = csv.number(r, cb);
        if (wl <= 0.0) throw InputError(source, csv.row_line[r], "wavelength_nm", "wavelength must be > 0");
        band = format_number(wl);
        band_wavelength[band] = wl;
      } else {
        band = trim(csv.text(r, cb));
        if (band.empty()) throw InputError(source, csv.row_line[r], "channel", "empty channel name");
      }
      if (std::find(band_order.begin(), band_order.end(), band) == band_order.end())
        band_order.push_back(band);
      add(r, csv.number(r, ci), csv.number(r, cr), band, csv.number(r, cv), has_u ? csv.number(r, cu) : 0.0,
          "value");
    }
  } else {
    std::vector<std::pair<std::size_t, double>> wl_columns;
    for (std::size_t c = 0; c < csv.header.size(); ++c) {
      if (c == ci || c == cr) continue;
      const auto wl = header_wavelength(csv.header[c]);
      if (!wl)
        throw InputError(
            source, 0, csv.header[c],
            "not a wavelength column (wide form: theta_i_deg,theta_r_deg,<nm>,<nm>,...; long form "
            "needs wavelength_nm and value)");
      wl_columns.emplace_back(c, *wl);
    }
    if (wl_columns.empty()) throw InputError(source, 0, "", "no wavelength columns");
    for (const auto& [c, wl] : wl_columns) {
      const std::string band = format_number(wl);
      if (band_wavelength.count(band))
        throw InputError(source, 0, csv.header[c], "duplicate wavelength column");
      band_wavelength[band] = wl;
      band_order.push_back(band);
    }
    for (std::size_t r = 0; r < csv.row_count(); ++r)
      for (const auto& [c, wl] : wl_columns)
        add(r, csv.number(r, ci), csv.number(r, cr), format_number(wl), csv.number(r, c), 0.0, csv.header[c]);
  }

  if (long_spectral || !long_channel) {
    std::sort(band_order.begin(), band_order.end(), [&](const std::string& a, const std::string& b) {
      return band_wavelength[a] < band_wavelength[b];
    });
    for (const auto& b : band_order) t.wavelength_nm.push_back(band_wavelength[b]);
  }
  t.bands = band_order;
  t.value.resize(static_cast<Eigen::Index>(points.size()), static_cast<Eigen::Index>(band_order.size()));
  t.u_value.resizeLike(t.value);
  Eigen::Index p = 0;
  for (const auto& [key, bands] : points) {
    for (std::size_t b = 0; b < band_order.size(); ++b) {
      const auto it = bands.find(band_order[b]);
      if (it == bands.end())
        throw InputError(source, point_line[key], "value",
                         "point (" + format_number(key.theta_i) + ", " + format_number(key.theta_r) +
                             ") has no value for " + (t.spectral() ? "wavelength " : "channel ") +
                             band_order[b]);
      t.value(p, static_cast<Eigen::Index>(b)) = it->second.first;
      t.u_value(p, static_cast<Eigen::Index>(b)) = it->second.second;
    }
    t.theta_i_deg.push_back(key.theta_i);
    t.theta_r_deg.push_back(key.theta_r);
    ++p;
  }
  return t;
}

ReferenceTable read_reference_csv(const std::filesystem::path& path, const ReadOptions& options) {
  return parse_reference_csv(read_input_file(path, "a reference table CSV"), path.string(), options);
}

ReferenceTable to_radiance_factor(const ReferenceTable& table) {
  ReferenceTable t = table;
  if (table.quantity == Quantity::radiance_factor) return t;
  for (std::size_t p = 0; p < t.point_count(); ++p) {
    double factor = kPi;  // f_r → β = π f_r
    if (table.quantity == Quantity::flux_ratio) {
      // [PaperIII, Eq 2]: β = Φ_r/Φ_i · π / (ω_r cos θ_r).
      factor = kPi / (table.detector_solid_angle_sr * std::cos(deg_to_rad(t.theta_r_deg[p])));
    }
    t.value.row(static_cast<Eigen::Index>(p)) *= factor;
    t.u_value.row(static_cast<Eigen::Index>(p)) *= factor;
  }
  t.quantity = Quantity::radiance_factor;
  t.detector_solid_angle_sr = 0.0;
  return t;
}

std::string reference_csv(const ReferenceTable& table, AngleConvention convention,
                          const std::vector<std::string>& extra_comments) {
  const bool has_u = (table.u_value.size() > 0) && (table.u_value > 0.0).any();
  std::vector<std::string> header{"theta_i_deg", "theta_r_deg",
                                  table.spectral() ? "wavelength_nm" : "channel", "value"};
  if (has_u) header.push_back("u_value");
  CsvWriter w(header);
  w.comment("quantity: " + quantity_name(table.quantity));
  if (table.quantity == Quantity::flux_ratio)
    w.comment("detector_solid_angle_sr: " + format_number(table.detector_solid_angle_sr));
  w.comment("angle_convention: " + convention_name(convention));
  if (!table.instrument.empty()) w.comment("instrument: " + table.instrument);
  for (const auto& c : extra_comments) w.comment(c);
  for (std::size_t p = 0; p < table.point_count(); ++p) {
    const double tr = convention == AngleConvention::ours ? table.theta_r_deg[p] : -table.theta_r_deg[p];
    for (std::size_t b = 0; b < table.band_count(); ++b) {
      const auto pi = static_cast<Eigen::Index>(p), bi = static_cast<Eigen::Index>(b);
      std::vector<std::string> row{format_number(table.theta_i_deg[p]), format_number(tr),
                                   table.spectral() ? format_number(table.wavelength_nm[b]) : table.bands[b],
                                   format_number(table.value(pi, bi))};
      if (has_u) row.push_back(format_number(table.u_value(pi, bi)));
      w.row(row);
    }
  }
  return w.str();
}

}  // namespace photogonio::gonio
