// The setup TOML parser (geometry::parse_setup_text) on arbitrary text.
#include "fuzz_support.h"
#include "photogonio/geometry/setup.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_product_errors([&] { (void)geometry::parse_setup_text(text, "fuzz.toml"); });
  return 0;
}
