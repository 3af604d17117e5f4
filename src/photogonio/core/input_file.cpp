#include "photogonio/core/input_file.h"

#include <fstream>
#include <sstream>

#include "photogonio/core/error.h"

namespace photogonio {
namespace fs = std::filesystem;

std::string read_input_file(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw InputError(path.string(), 0, "", "no such file (" + what + " is expected)");
  if (fs::is_directory(st)) throw InputError(path.string(), 0, "", "is a directory, not " + what);
  if (!fs::is_regular_file(st))
    throw InputError(path.string(), 0, "", "is not a regular file (a FIFO or a device?), not " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the file (unreadable?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), 0, "", "the file could not be read to its end");
  return ss.str();
}

}  // namespace photogonio
