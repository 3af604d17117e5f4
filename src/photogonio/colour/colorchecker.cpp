#include "photogonio/colour/colorchecker.h"

#include "photogonio/colour/embedded_tables.h"

namespace photogonio::colour {

namespace {

std::vector<NamedSpectrum> load_patches() {
  // BabelColor average of 30 ColorChecker Classic charts [Pascale2006].
  const embedded::Table& t = embedded::table("colorchecker_babelcolor_average");
  std::vector<NamedSpectrum> patches;
  for (std::size_t c = 1; c < t.columns; ++c) {
    NamedSpectrum p;
    p.name = t.column_names[c];
    for (std::size_t r = 0; r < t.rows; ++r) {
      p.spectrum.wavelength_nm.push_back(t.at(r, 0));
      p.spectrum.value.push_back(t.at(r, c));
    }
    patches.push_back(std::move(p));
  }
  return patches;
}

}  // namespace

const std::vector<NamedSpectrum>& colorchecker_patches() {
  static const std::vector<NamedSpectrum> patches = load_patches();
  return patches;
}

}  // namespace photogonio::colour
