#include "photogonio/measure/sample_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/provenance.h"
#include "photogonio/core/units.h"
#include "photogonio/core/version.h"
#include "photogonio/measure/content_hash.h"

namespace photogonio::measure {

namespace fs = std::filesystem;

namespace {

struct FlagName {
  std::uint32_t bit;
  const char* name;
};
constexpr FlagName kFlagNames[] = {
    {kFlagSaturated, "saturated"},
    {kFlagUnderexposed, "underexposed"},
    {kFlagOutsideUsable, "outside_usable"},
    {kFlagOutsideReference, "outside_reference"},
    {kFlagOutlier, "outlier"},
};

constexpr std::uint32_t known_flag_bits() {
  std::uint32_t bits = 0;
  for (const auto& f : kFlagNames) bits |= f.bit;
  return bits;
}

// The CSV names of the leading columns, in order (sample.h).
const std::vector<std::string> kLeadingColumns = {
#define PHOTOGONIO_SAMPLE_NAME(type, member, csv_name, unit, rule, required, fallback) csv_name,
    PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_NAME)
#undef PHOTOGONIO_SAMPLE_NAME
};

// The units of the columns (sample.h), and the sidecar's text for the directions' unit.
const std::vector<std::string> kColumnUnits = {
#define PHOTOGONIO_SAMPLE_UNIT(type, member, csv_name, unit, rule, required, fallback) unit,
    PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_UNIT)
        PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_UNIT)
#undef PHOTOGONIO_SAMPLE_UNIT
};
const char* const kDirectionsUnit = "unit vectors, local frame (z = normal, y = cylinder axis)";

}  // namespace

std::string flags_to_string(std::uint32_t flags) {
  std::string out;
  for (const auto& f : kFlagNames)
    if (flags & f.bit) out += (out.empty() ? "" : ";") + std::string(f.name);
  return out;
}

std::uint32_t flags_from_string(const std::string& s, const std::string& source, long line) {
  std::uint32_t flags = 0;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto end = std::min(s.find(';', start), s.size());
    const std::string word = s.substr(start, end - start);
    if (!word.empty()) {
      bool known = false;
      for (const auto& f : kFlagNames)
        if (word == f.name) {
          flags |= f.bit;
          known = true;
        }
      if (!known) throw InputError(source, line, "flags", "unknown flag '" + word + "'");
    }
    start = end + 1;
  }
  return flags;
}

// ---- rows -------------------------------------------------------------------------------

void SampleChannelColumns::reserve(Eigen::Index rows, Eigen::Index channels) {
  if (values_.cols() != channels) {
    values_.resize(std::max(rows, rows_), channels);  // only while empty (append checks)
    return;
  }
  if (rows > values_.rows()) values_.conservativeResize(rows, channels);
}

void SampleChannelColumns::append(const std::vector<double>& row) {
  const auto nc = static_cast<Eigen::Index>(row.size());
  if (rows_ == values_.rows() || values_.cols() != nc) reserve(std::max<Eigen::Index>(16, 2 * rows_), nc);
  for (Eigen::Index c = 0; c < nc; ++c) values_(rows_, c) = row[static_cast<std::size_t>(c)];
  ++rows_;
}

void SampleTable::reserve(std::size_t n) {
#define PHOTOGONIO_SAMPLE_RESERVE(type, member, csv_name, unit, rule, required, fallback) \
  member.values_.reserve(n);
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_RESERVE)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_RESERVE)
#undef PHOTOGONIO_SAMPLE_RESERVE
  const auto nc = static_cast<Eigen::Index>(channels.size());
  if (beta.rows() == 0 || beta.cols() == nc) {
    beta.reserve(static_cast<Eigen::Index>(n), nc);
    u_beta.reserve(static_cast<Eigen::Index>(n), nc);
  }
}

void SampleTable::append(const Sample& s) {
  const std::string where = "SampleTable, row " + std::to_string(size());
  const auto nc = channels.size();
  for (const auto* v : {&s.beta, &s.u_beta})
    if (v->size() != nc)
      throw InputError(where, 0, v == &s.beta ? "beta" : "u_beta",
                       "has " + std::to_string(v->size()) + " values but the table has " +
                           std::to_string(nc) + " channels");
  if (size() > 0 && static_cast<std::size_t>(beta.cols()) != nc)
    throw InputError(where, 0, "channels",
                     "the table's channels changed from " + std::to_string(beta.cols()) + " to " +
                         std::to_string(nc) + " after rows were added");
#define PHOTOGONIO_SAMPLE_APPEND(type, member, csv_name, unit, rule, required, fallback) \
  member.values_.push_back(s.member);
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_APPEND)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_APPEND)
#undef PHOTOGONIO_SAMPLE_APPEND
  beta.append(s.beta);
  u_beta.append(s.u_beta);
}

Sample SampleTable::row(std::size_t i) const {
  if (i >= size())
    throw std::out_of_range("SampleTable::row: " + std::to_string(i) + " of " + std::to_string(size()));
  Sample s;
#define PHOTOGONIO_SAMPLE_GET(type, member, csv_name, unit, rule, required, fallback) s.member = member[i];
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_GET)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_GET)
#undef PHOTOGONIO_SAMPLE_GET
  const auto r = static_cast<Eigen::Index>(i);
  s.beta.resize(static_cast<std::size_t>(beta.cols()));
  s.u_beta.resize(static_cast<std::size_t>(u_beta.cols()));
  for (Eigen::Index c = 0; c < beta.cols(); ++c) s.beta[static_cast<std::size_t>(c)] = beta(r, c);
  for (Eigen::Index c = 0; c < u_beta.cols(); ++c) s.u_beta[static_cast<std::size_t>(c)] = u_beta(r, c);
  return s;
}

void SampleTable::add_flags(std::size_t i, std::uint32_t bits) {
  if ((bits & ~known_flag_bits()) != 0) throw std::logic_error("SampleTable::add_flags: unknown flag bits");
  flags.values_.at(i) |= bits;
}

// ---- validation -------------------------------------------------------------------------

namespace {

constexpr double kAngleSlackDeg = 1e-9;      // rounding of rad_to_deg(±π)
constexpr double kDirectionSlack = 1e-6;     // rounding of a unit vector's components
constexpr double kUnitNormTolerance = 1e-4;  // |l|, |v| (the CSV keeps them to full precision)

std::string describe(double v) { return format_number(v); }

// What is wrong with a value of a column with the given rule; "" when nothing.
std::string problem(double v, ColumnRule rule) {
  if (!std::isfinite(v)) return "is not a finite number (" + describe(v) + ")";
  switch (rule) {
    case ColumnRule::signed_angle:
      if (std::abs(v) > 180.0 + kAngleSlackDeg) return "is " + describe(v) + " deg, outside [-180, 180]";
      break;
    case ColumnRule::polar_angle:
      if (v < -kAngleSlackDeg || v > 180.0 + kAngleSlackDeg)
        return "is " + describe(v) + " deg, outside [0, 180]";
      break;
    case ColumnRule::direction:
      if (std::abs(v) > 1.0 + kDirectionSlack)
        return "direction component " + describe(v) + " outside [-1, 1]";
      break;
    case ColumnRule::uncertainty:
      if (v < 0.0) return "is negative (" + describe(v) + ")";
      break;
    default:
      break;
  }
  return "";
}

std::string problem(int v, ColumnRule rule) {
  if (rule == ColumnRule::image_row && v < -1) return "is " + std::to_string(v) + " (an image row, or -1)";
  return "";
}

std::string problem(std::uint32_t v, ColumnRule) {
  if ((v & ~known_flag_bits()) != 0) return "has unknown flag bits";
  return "";
}

std::string problem(const std::string& v, ColumnRule) {
  if (v.empty()) return "is empty";
  if (v.find_first_of(",\r\n") != std::string::npos) return "contains a comma or a line break";
  return "";
}

// Throws InputError at `where` (a "file:line" or "table, row i") for the first bad field.
void check_sample(const Sample& s, const std::vector<std::string>& channels, const std::string& prefix,
                  const std::string& where) {
#define PHOTOGONIO_SAMPLE_CHECK(type, member, csv_name, unit, rule, required, fallback) \
  if (const std::string p = problem(s.member, rule); !p.empty()) throw InputError(where, 0, csv_name, p);
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_CHECK)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_CHECK)
#undef PHOTOGONIO_SAMPLE_CHECK
  if (std::abs(std::sqrt(s.lx * s.lx + s.ly * s.ly + s.lz * s.lz) - 1.0) > kUnitNormTolerance)
    throw InputError(where, 0, "lx,ly,lz", "is not a unit vector");
  if (std::abs(std::sqrt(s.vx * s.vx + s.vy * s.vy + s.vz * s.vz) - 1.0) > kUnitNormTolerance)
    throw InputError(where, 0, "vx,vy,vz", "is not a unit vector");
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (c >= s.beta.size() || c >= s.u_beta.size())
      throw InputError(where, 0, prefix + channels[c],
                       "has no value (the row has fewer channels than the table)");
    if (!std::isfinite(s.beta[c]))
      throw InputError(where, 0, prefix + channels[c],
                       "is not a finite number (" + describe(s.beta[c]) + ")");
    if (const std::string p = problem(s.u_beta[c], ColumnRule::uncertainty); !p.empty())
      throw InputError(where, 0, "u_" + prefix + channels[c], p);
  }
  if (s.beta.size() != channels.size() || s.u_beta.size() != channels.size())
    throw InputError(where, 0, "channels",
                     "the row has " + std::to_string(s.beta.size()) + " values but the table has " +
                         std::to_string(channels.size()) + " channels");
}

std::string value_prefix(const std::string& quantity) { return quantity == "brdf" ? "f_" : "beta_"; }

}  // namespace

void SampleTable::validate(const std::string& table_name) const {
  if (quantity != "radiance_factor" && quantity != "brdf")
    throw InputError(table_name, 0, "quantity", "is '" + quantity + "', not radiance_factor or brdf");
  std::set<std::string> seen;
  for (const auto& ch : channels) {
    if (ch.empty() || ch.find_first_of(",\r\n") != std::string::npos)
      throw InputError(table_name, 0, "channels", "channel name '" + ch + "' is empty or has a comma");
    if (!seen.insert(ch).second)
      throw InputError(table_name, 0, "channels", "channel '" + ch + "' appears twice");
  }
  const std::size_t n = size();
#define PHOTOGONIO_SAMPLE_LENGTH(type, member, csv_name, unit, rule, required, fallback) \
  if (member.size() != n)                                                                \
    throw InputError(table_name, 0, csv_name,                                            \
                     "has " + std::to_string(member.size()) + " rows, the table " + std::to_string(n));
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_LENGTH)
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_LENGTH)
#undef PHOTOGONIO_SAMPLE_LENGTH
  if (static_cast<std::size_t>(beta.rows()) != n || static_cast<std::size_t>(u_beta.rows()) != n)
    throw InputError(table_name, 0, "beta", "has a different number of rows than the table");
  const std::string prefix = value_prefix(quantity);
  for (std::size_t i = 0; i < n; ++i)
    check_sample(row(i), channels, prefix, table_name + ", row " + std::to_string(i));
}

// ---- derived views ----------------------------------------------------------------------

double SampleTable::brdf(std::size_t i, std::size_t c) const {
  const double v = beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
  return quantity == "brdf" ? v : v / kPi;  // f_r = β/π [PaperVI, Eq 3]
}

double SampleTable::u_brdf(std::size_t i, std::size_t c) const {
  const double u = u_beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c));
  return quantity == "brdf" ? u : u / kPi;
}

brdf::DirectionBatch SampleTable::directions() const {
  brdf::DirectionBatch d;
  const auto n = static_cast<Eigen::Index>(size());
  d.lx = Eigen::Map<const Eigen::ArrayXd>(lx.data(), n);
  d.ly = Eigen::Map<const Eigen::ArrayXd>(ly.data(), n);
  d.lz = Eigen::Map<const Eigen::ArrayXd>(lz.data(), n);
  d.vx = Eigen::Map<const Eigen::ArrayXd>(vx.data(), n);
  d.vy = Eigen::Map<const Eigen::ArrayXd>(vy.data(), n);
  d.vz = Eigen::Map<const Eigen::ArrayXd>(vz.data(), n);
  return d;
}

std::vector<std::string> SampleTable::light_ids() const {
  std::vector<std::string> ids;
  for (const auto& id : light_id)
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  return ids;
}

SampleTable SampleTable::select(const std::vector<std::size_t>& rows) const {
  SampleTable out;
  out.channels = channels;
  out.quantity = quantity;
  out.metadata = metadata;
  out.reserve(rows.size());
  for (const std::size_t i : rows) out.append(row(i));
  return out;
}

// ---- CSV --------------------------------------------------------------------------------

namespace {

std::string format_field(const std::string& v) { return v; }
std::string format_field(double v) { return format_number(v); }
std::string format_field(int v) { return std::to_string(v); }
std::string format_field(std::uint32_t v) { return flags_to_string(v); }

void parse_field(const CsvTable& csv, std::size_t r, std::size_t col, std::string& out) {
  out = csv.text(r, col);
}
void parse_field(const CsvTable& csv, std::size_t r, std::size_t col, double& out) {
  out = csv.number(r, col);
}
void parse_field(const CsvTable& csv, std::size_t r, std::size_t col, int& out) {
  const double v = csv.number(r, col);
  if (v != std::floor(v) || std::abs(v) > 2e9)
    throw InputError(csv.source, csv.row_line[r], csv.header[col], "is not an integer");
  out = static_cast<int>(v);
}
void parse_field(const CsvTable& csv, std::size_t r, std::size_t col, std::uint32_t& out) {
  out = flags_from_string(csv.text(r, col), csv.source, csv.row_line[r]);
}

}  // namespace

SampleTable read_sample_table(const fs::path& csv_path) {
  // The writer ends every line with a newline: a table whose last line has none was cut short
  // (possibly inside its last number). (What is not a regular file, read_csv refuses.)
  if (std::error_code ec; fs::is_regular_file(csv_path, ec)) {
    std::ifstream in(csv_path, std::ios::binary | std::ios::ate);
    const auto size = static_cast<std::streamoff>(in.tellg());
    char last = '\n';
    if (size > 0) {
      in.seekg(size - 1);
      in.get(last);
    }
    if (last != '\n')
      throw InputError(csv_path.string(), 0, "",
                       "the last line has no line end: the table was cut short (truncated)");
  }
  CsvTable csv = read_csv(csv_path);
  const std::string src = csv_path.string();
  csv.source = src;
  for (std::size_t i = 0; i < kLeadingColumns.size(); ++i)
    if (csv.header.size() <= i || csv.header[i] != kLeadingColumns[i])
      throw InputError(src, 0, kLeadingColumns[i],
                       "expected as column " + std::to_string(i + 1) + " of a SampleTable header");
  SampleTable t;
  const fs::path sidecar = csv_path.string() + ".json";
  if (fs::exists(sidecar)) {
    t.metadata = read_json_file(sidecar);
    if (t.metadata.contains("quantity")) {
      if (!t.metadata["quantity"].is_string())
        throw InputError(sidecar.string(), 0, "quantity", "must be \"radiance_factor\" or \"brdf\"");
      t.quantity = t.metadata["quantity"].get<std::string>();
    }
  }
  // Channels: beta_<ch> (or f_<ch>) / u_beta_<ch> pairs after the leading columns, up to flags.
  std::size_t c = kLeadingColumns.size();
  std::string prefix = "beta_";
  if (c < csv.header.size() && csv.header[c].rfind("f_", 0) == 0) {
    prefix = "f_";
    t.quantity = "brdf";
  }
  while (c + 1 < csv.header.size() && csv.header[c] != "flags") {
    const std::string& h = csv.header[c];
    if (h.rfind(prefix, 0) != 0) throw InputError(src, 0, h, "expected a " + prefix + "<channel> column");
    const std::string ch = h.substr(prefix.size());
    if (csv.header[c + 1] != "u_" + prefix + ch)
      throw InputError(src, 0, csv.header[c + 1], "expected u_" + prefix + ch + " after " + h);
    t.channels.push_back(ch);
    c += 2;
  }
  if (t.channels.empty()) throw InputError(src, 0, "beta_<channel>", "the table has no channel columns");
  if (c >= csv.header.size() || csv.header[c] != "flags")
    throw InputError(src, 0, "flags", "expected a flags column after the channel columns");
  const std::size_t channel_col = kLeadingColumns.size();
  const std::size_t nc = t.channels.size();
  if (t.quantity != "radiance_factor" && t.quantity != "brdf")
    throw InputError(sidecar.string(), 0, "quantity", "is '" + t.quantity + "', not radiance_factor or brdf");

  // Where each column is: the leading ones at their positions, the trailing ones by name (the
  // required flags right after the channels), -1 for an optional column the file leaves out.
  long index = 0;
#define PHOTOGONIO_SAMPLE_LEADING_INDEX(type, member, csv_name, unit, rule, required, fallback) \
  const long col_##member = index++;
  PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_LEADING_INDEX)
#undef PHOTOGONIO_SAMPLE_LEADING_INDEX
  auto trailing_index = [&](const std::string& name, bool required) -> long {
    if (name == "flags") return static_cast<long>(c);
    if (csv.has_column(name)) return static_cast<long>(csv.column_index(name));
    if (required) throw InputError(src, 0, name, "the column is missing");
    return -1;
  };
#define PHOTOGONIO_SAMPLE_TRAILING_INDEX(type, member, csv_name, unit, rule, required, fallback) \
  const long col_##member = trailing_index(csv_name, required);
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_TRAILING_INDEX)
#undef PHOTOGONIO_SAMPLE_TRAILING_INDEX

  const std::size_t n = csv.row_count();
  if (t.metadata.is_object() && t.metadata.contains("rows") && t.metadata["rows"].is_number_unsigned() &&
      t.metadata["rows"].get<std::size_t>() != n)
    throw InputError(src, 0, "",
                     "has " + std::to_string(n) + " rows but its sidecar " + sidecar.string() + " says " +
                         std::to_string(t.metadata["rows"].get<std::size_t>()) +
                         ": the table was cut short or the two files are from different runs");
  t.reserve(n);
  Sample s;
  s.beta.resize(nc);
  s.u_beta.resize(nc);
  for (std::size_t r = 0; r < n; ++r) {
#define PHOTOGONIO_SAMPLE_PARSE(type, member, csv_name, unit, rule, required, fallback) \
  if (col_##member >= 0)                                                                \
    parse_field(csv, r, static_cast<std::size_t>(col_##member), s.member);              \
  else                                                                                  \
    s.member = fallback;
    PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_PARSE)
    PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_PARSE)
#undef PHOTOGONIO_SAMPLE_PARSE
    for (std::size_t ch = 0; ch < nc; ++ch) {
      s.beta[ch] = csv.number(r, channel_col + 2 * ch);
      s.u_beta[ch] = csv.number(r, channel_col + 2 * ch + 1);
    }
    check_sample(s, t.channels, prefix, src + ":" + std::to_string(csv.row_line[r]));
    t.append(s);
  }
  return t;
}

std::string content_hash(const SampleTable& t) {
  // FNV-1a, 64 bit (offset basis 14695981039346656037, prime 1099511628211).
  std::uint64_t h = 14695981039346656037ull;
  const auto add = [&](const std::string& field) {
    for (const char ch : field) {
      h ^= static_cast<unsigned char>(ch);
      h *= 1099511628211ull;
    }
    h ^= 0x1fu;  // a separator no field holds, so ("ab","c") and ("a","bc") differ
    h *= 1099511628211ull;
  };
  add(t.quantity);
  for (const auto& ch : t.channels) add(ch);
  for (std::size_t i = 0; i < t.size(); ++i) {
#define PHOTOGONIO_SAMPLE_HASH(type, member, csv_name, unit, rule, required, fallback) \
  add(format_field(t.member[i]));
    PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_HASH)
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
      add(format_number(t.beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c))));
      add(format_number(t.u_beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c))));
    }
    PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_HASH)
#undef PHOTOGONIO_SAMPLE_HASH
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + hex;
}

void write_sample_table(const SampleTable& t, const fs::path& csv_path) {
  t.validate(csv_path.string());
  std::vector<std::string> header = kLeadingColumns;
  const std::string prefix = value_prefix(t.quantity);
  for (const auto& ch : t.channels) {
    header.push_back(prefix + ch);
    header.push_back("u_" + prefix + ch);
  }
#define PHOTOGONIO_SAMPLE_HEADER(type, member, csv_name, unit, rule, required, fallback) \
  header.push_back(csv_name);
  PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_HEADER)
#undef PHOTOGONIO_SAMPLE_HEADER
  CsvWriter w(header);
  w.comment("photogonio " + std::string(kVersion) + " SampleTable; quantity: " + t.quantity +
            "; angles in degrees, directions as unit vectors in the local surface frame; metadata in " +
            csv_path.filename().string() + ".json");
  std::vector<std::string> f;
  for (std::size_t i = 0; i < t.size(); ++i) {
    f.clear();
#define PHOTOGONIO_SAMPLE_FORMAT(type, member, csv_name, unit, rule, required, fallback) \
  f.push_back(format_field(t.member[i]));
    PHOTOGONIO_SAMPLE_LEADING_COLUMNS(PHOTOGONIO_SAMPLE_FORMAT)
    for (std::size_t c = 0; c < t.channels.size(); ++c) {
      f.push_back(format_number(t.beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c))));
      f.push_back(format_number(t.u_beta(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c))));
    }
    PHOTOGONIO_SAMPLE_TRAILING_COLUMNS(PHOTOGONIO_SAMPLE_FORMAT)
#undef PHOTOGONIO_SAMPLE_FORMAT
    w.row(f);
  }
  nlohmann::json meta = t.metadata;
  meta["quantity"] = t.quantity;
  meta["channels"] = t.channels;
  meta["rows"] = t.size();
  // The units of the angle and direction columns (sample.h), then of the channel values.
  nlohmann::json units = nlohmann::json::object();
  for (const std::string& unit : kColumnUnits) {
    if (unit == "deg") units["angles"] = "deg";
    if (unit == "unit vector") units["directions"] = kDirectionsUnit;
  }
  units["values"] = t.quantity == "brdf" ? "1/sr" : "1 (radiance factor)";
  meta["units"] = units;
  if (!meta.contains("software")) meta["software"] = {{"name", "photogonio"}, {"version", kVersion}};
  // Both files staged; the CSV is committed last so a reader never sees a CSV without its sidecar.
  StagedFile csv_file(csv_path);
  StagedFile json_file(csv_path.string() + ".json");
  write_bytes_checked(csv_file.path(), w.str(), csv_file.target());
  write_bytes_checked(json_file.path(), meta.dump(2) + "\n", json_file.target());
  json_file.commit();
  csv_file.commit();
}

}  // namespace photogonio::measure
