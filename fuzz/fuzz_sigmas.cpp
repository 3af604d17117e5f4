// The sigmas parser (geometry::load_sigmas) on arbitrary bytes, against the default setup.
#include "fuzz_support.h"
#include "photogonio/geometry/setup.h"
#include "photogonio/geometry/uncertainty.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  static const geometry::Setup setup = geometry::default_setup({0.0, -20.0});
  const auto path = fuzz::write_input("sigmas.toml", data, size);
  fuzz::expect_only_product_errors([&] { (void)geometry::load_sigmas(path, setup); });
  return 0;
}
