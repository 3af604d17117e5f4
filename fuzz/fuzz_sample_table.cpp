// The SampleTable reader (measure::read_sample_table) on arbitrary bytes: the input is the CSV,
// or the CSV and its sidecar JSON separated by a line "@@sidecar@@".
#include "fuzz_support.h"
#include "photogonio/measure/sample_table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace photogonio;
  const std::string all(reinterpret_cast<const char*>(data), size);
  const std::string mark = "\n@@sidecar@@\n";
  const auto at = all.find(mark);
  const std::string csv = at == std::string::npos ? all : all.substr(0, at + 1);
  const auto path = fuzz::write_input("t.csv", reinterpret_cast<const std::uint8_t*>(csv.data()), csv.size());
  const auto sidecar = std::filesystem::path(path.string() + ".json");
  if (at == std::string::npos) {
    std::filesystem::remove(sidecar);
  } else {
    const std::string json = all.substr(at + mark.size());
    std::ofstream(sidecar, std::ios::binary | std::ios::trunc) << json;
  }
  fuzz::expect_only_product_errors([&] { (void)measure::read_sample_table(path); });
  return 0;
}
