// The capture manifest parser (measure::parse_manifest) on arbitrary text.
#include "fuzz_support.h"
#include "photogonio/measure/manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  static const auto dir = [] {
    // A setup and a few files the manifest may name, so that parsing goes past "no such file".
    const auto d = fuzz::scratch() / "capture";
    std::filesystem::create_directories(d);
    std::ofstream(d / "setup.toml") << geometry::to_toml(geometry::default_setup({0.0, -20.0}));
    for (const char* f : {"a.tif", "b.tif", "dark.tif"}) std::ofstream(d / f) << "x";
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_product_errors([&] { (void)measure::parse_manifest(text, dir / "manifest.toml"); });
  return 0;
}
