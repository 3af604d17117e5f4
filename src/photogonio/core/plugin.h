#pragma once
// Plugins: the parts of the implementation whose shared libraries are heavy to load (OpenCV's
// image codecs, which bring GDAL, GDCM and about 130 other libraries; pagmo2, whose static
// registries take about 70 ms of CPU to build) are shared objects loaded on first use, so a
// command that reads no image and runs no global optimiser starts without them.
//
// A plugin `NAME` is the file `libphotogonio_NAME.so`, looked up in plugin_directories().
#include <filesystem>
#include <string>
#include <vector>

namespace photogonio {

// Where plugins are looked for, in order: $PHOTOGONIO_PLUGIN_DIR when set; from the folder of
// the executable or shared object that holds the library, the installed layout's path from the
// executables to the plugins (`../lib/photogonio` on most systems) and `../lib/photogonio` (the
// build tree's); the installed plugin directory; the build tree's plugin directory.
std::vector<std::filesystem::path> plugin_directories();

// The address of `symbol` in plugin `name`, loading the plugin on the first call (thread-safe;
// a plugin is loaded once per process). Throws std::runtime_error naming the plugin, what it is
// for and every directory searched when no directory holds it, or the loader's message when it
// cannot be loaded.
void* plugin_symbol(const std::string& name, const std::string& purpose, const char* symbol);

}  // namespace photogonio
