#pragma once
// What every fuzz target shares: the fuzzer's bytes as a file in a private temporary folder
// (the parsers under test read files), and the rule that a parser may refuse its input only
// with the product's own errors. Anything else (a crash, a sanitizer report, another
// exception) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include <nlohmann/json.hpp>

#include "photogonio/core/error.h"

namespace photogonio::fuzz {

// A folder of this process (several fuzzers may run side by side).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("photogonio-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data,
                                         std::size_t size) {
  const auto p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// Runs `parse`; the product's refusals (bad input, cannot compute, a JSON of the wrong form, a
// size from the input that cannot be allocated) are expected outcomes.
template <class F>
void expect_only_product_errors(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const ComputeError&) {
  } catch (const nlohmann::json::exception&) {
  } catch (const std::bad_alloc&) {
  }
}

}  // namespace photogonio::fuzz
