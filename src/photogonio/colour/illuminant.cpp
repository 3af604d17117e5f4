#include "photogonio/colour/illuminant.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "photogonio/colour/embedded_tables.h"
#include "photogonio/core/csv.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

namespace {

Spectrum from_table(const char* name) {
  const embedded::Table& t = embedded::table(name);
  Spectrum s;
  for (std::size_t r = 0; r < t.rows; ++r) {
    s.wavelength_nm.push_back(t.at(r, 0));
    s.value.push_back(t.at(r, 1));
  }
  return s;
}

// CIE illuminant A from its definition [CIE015:2018, Eq 3.1]: a Planckian radiator of
// 2848 K with c2 = 1.435e7 nm·K, S(560) = 100; at 1 nm on 300–830 nm. The embedded 5 nm table
// (data/illuminant_A.csv) agrees with it to the table's rounding (tested).
Spectrum illuminant_a() {
  constexpr double c2_nm_k = 1.435e7;
  constexpr double t_k = 2848.0;
  Spectrum s;
  for (int wl = 300; wl <= 830; ++wl) {
    const double l = wl;
    const double v = 100.0 * std::pow(560.0 / l, 5) * std::expm1(c2_nm_k / (t_k * 560.0)) /
                     std::expm1(c2_nm_k / (t_k * l));
    s.wavelength_nm.push_back(l);
    s.value.push_back(v);
  }
  return s;
}

// CIE illuminant E: equal energy, S = 100, on 300–830 nm (5 nm samples; linear interpolation is exact).
Spectrum illuminant_e() {
  Spectrum s;
  for (int wl = 300; wl <= 830; wl += 5) {
    s.wavelength_nm.push_back(wl);
    s.value.push_back(100.0);
  }
  return s;
}

}  // namespace

const Spectrum& standard_illuminant(StandardIlluminant which) {
  static const Spectrum a = illuminant_a();
  static const Spectrum d50 = from_table("illuminant_D50");  // [CIE015:2018, Table 1] (via S0,S1,S2)
  static const Spectrum d65 = from_table("illuminant_D65");  // [CIE015:2018, Table 1]
  static const Spectrum e = illuminant_e();
  switch (which) {
    case StandardIlluminant::A:
      return a;
    case StandardIlluminant::D50:
      return d50;
    case StandardIlluminant::D65:
      return d65;
    case StandardIlluminant::E:
      break;
  }
  return e;
}

std::optional<StandardIlluminant> parse_standard_illuminant(const std::string& name) {
  std::string u = name;
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return find_enum<StandardIlluminant>(u);
}

std::string illuminant_name(StandardIlluminant which) { return std::string(enum_name(which)); }

Spectrum read_spectrum_csv(const std::filesystem::path& path, const std::string& column) {
  const CsvTable t = read_csv(path);
  const std::size_t wl_col = t.column_index("wavelength_nm");
  std::size_t v_col = 0;
  if (!column.empty()) {
    v_col = t.column_index(column);
  } else {
    if (t.header.size() != 2)
      throw InputError(t.source, 0, "",
                       "expected two columns (wavelength_nm and one value column), found " +
                           std::to_string(t.header.size()));
    v_col = wl_col == 0 ? 1 : 0;
  }
  Spectrum s;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    const double wl = t.number(r, wl_col);
    if (!s.wavelength_nm.empty() && !(wl > s.wavelength_nm.back()))
      throw InputError(t.source, t.row_line[r], "wavelength_nm", "wavelengths must increase strictly");
    s.wavelength_nm.push_back(wl);
    s.value.push_back(t.number(r, v_col));
  }
  if (s.size() < 2) throw InputError(t.source, 0, "", "a spectrum needs at least two rows");
  validate(s, t.source);
  return s;
}

Spectrum illuminant_from_spec(const std::string& name_or_path) {
  if (const auto std_ill = parse_standard_illuminant(name_or_path)) return standard_illuminant(*std_ill);
  Spectrum s = read_spectrum_csv(name_or_path);
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.value[i] < 0.0)
      throw InputError(name_or_path, 0, "",
                       "illuminant power is negative at " + format_number(s.wavelength_nm[i]) + " nm");
  if (!(peak_value(s) > 0.0))
    throw InputError(name_or_path, 0, "", "the illuminant's power is zero at every wavelength");
  return s;
}

}  // namespace photogonio::colour
