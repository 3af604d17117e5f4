// The reference-instrument table parser (gonio::parse_reference_csv) on arbitrary text.
#include "fuzz_support.h"
#include "photogonio/gonio/reference_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_product_errors([&] { (void)gonio::parse_reference_csv(text, "fuzz.csv", {}); });
  return 0;
}
