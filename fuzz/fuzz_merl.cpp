// The MERL .binary reader (brdf::MerlTable::read) on arbitrary bytes.
#include "fuzz_support.h"
#include "photogonio/brdf/merl.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const auto path = fuzz::write_input("table.binary", data, size);
  fuzz::expect_only_product_errors([&] { (void)brdf::MerlTable::read(path); });
  return 0;
}
