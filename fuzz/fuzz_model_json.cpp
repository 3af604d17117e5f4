// A model description (JSON, read with the product's depth limit) built into a model.
#include "fuzz_support.h"
#include "photogonio/brdf/registry.h"
#include "photogonio/core/provenance.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const auto path = fuzz::write_input("model.json", data, size);
  fuzz::expect_only_product_errors([&] { (void)brdf::make_model(read_json_file(path), path.string()); });
  return 0;
}
