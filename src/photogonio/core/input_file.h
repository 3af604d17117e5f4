#pragma once
// Reading a whole input file (a manifest, setup, sigmas, CSV or JSON): what is not a regular
// file (a directory, a FIFO, a device) is refused before it is opened, and a read that fails
// part-way is an error, never a shorter text.
#include <filesystem>
#include <string>

namespace photogonio {

// The file's bytes. InputError naming the path when it is missing, not a regular file
// (`what` says what was expected, e.g. "a sigmas TOML file") or cannot be read whole.
std::string read_input_file(const std::filesystem::path& path, const std::string& what);

}  // namespace photogonio
