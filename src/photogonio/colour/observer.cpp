#include "photogonio/colour/observer.h"

#include "photogonio/colour/embedded_tables.h"
#include "photogonio/core/error.h"

namespace photogonio::colour {

namespace {

ColourMatchingFunctions load_cmf(const char* name) {
  const embedded::Table& t = embedded::table(name);
  ColourMatchingFunctions c;
  for (std::size_t r = 0; r < t.rows; ++r) {
    const double wl = t.at(r, 0);
    c.x.wavelength_nm.push_back(wl);
    c.y.wavelength_nm.push_back(wl);
    c.z.wavelength_nm.push_back(wl);
    c.x.value.push_back(t.at(r, 1));
    c.y.value.push_back(t.at(r, 2));
    c.z.value.push_back(t.at(r, 3));
  }
  return c;
}

}  // namespace

Observer parse_observer(const std::string& name) { return parse_enum<Observer>(name, "option --observer"); }

std::string observer_name(Observer observer) { return std::string(enum_name(observer)); }

const ColourMatchingFunctions& cmf(Observer observer) {
  // [CIE015:2018, Table 2] (CIE 1931 2°) and Table 3 (CIE 1964 10°), 1 nm.
  static const ColourMatchingFunctions k1931 = load_cmf("cie1931_2deg_cmf");
  static const ColourMatchingFunctions k1964 = load_cmf("cie1964_10deg_cmf");
  return observer == Observer::cie1931_2deg ? k1931 : k1964;
}

}  // namespace photogonio::colour
