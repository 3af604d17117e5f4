#include "photogonio/core/provenance.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"
#include "photogonio/core/output.h"
#include "photogonio/core/version.h"

namespace photogonio {

namespace fs = std::filesystem;

nlohmann::json provenance_json(const Provenance& p) {
  nlohmann::json j;
  j["software"] = "photogonio";
  j["version"] = kVersion;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["created_utc"] = stamp;
  j["command"] = p.command;
  j["inputs"] = nlohmann::json::array();
  for (const auto& in : p.inputs) {
    std::error_code ec;
    nlohmann::json e{{"path", in.string()}};
    const auto bytes = fs::file_size(in, ec);
    if (!ec) e["bytes"] = bytes;
    j["inputs"].push_back(e);
  }
  j["options"] = p.options;
  j["seed"] = p.seed ? nlohmann::json(*p.seed) : nlohmann::json(nullptr);
  return j;
}

std::string command_line(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) out += (i ? " " : "") + std::string(argv[i]);
  return out;
}

nlohmann::json read_json_file(const fs::path& path) {
  const std::string text = read_input_file(path, "a JSON file");
  // Nesting deeper than any description or sidecar of the product needs is refused while
  // parsing, before anything recursive (printing, destruction, a model reader) meets it.
  constexpr int kMaxDepth = 128;
  const nlohmann::json::parser_callback_t limit_depth = [&](int depth, nlohmann::json::parse_event_t,
                                                            nlohmann::json&) {
    if (depth > kMaxDepth)
      throw InputError(path.string(), 0, "",
                       "JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit_depth);
  } catch (const nlohmann::json::parse_error& e) {
    // The line of the error, from its byte offset (1-based).
    const std::size_t upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(),
                                                     text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
    throw InputError(path.string(), line, "", std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::exception& e) {  // a number beyond a double, ...
    throw InputError(path.string(), 0, "", std::string("not valid JSON: ") + e.what());
  }
}

void write_json_atomic(const fs::path& path, const nlohmann::json& j) {
  write_text_atomic(path, j.dump(2) + "\n");
}

}  // namespace photogonio
