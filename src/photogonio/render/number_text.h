#pragma once
// Numbers written into the scene files the exports produce (Blender Python, Mitsuba XML).
#include <cstdio>
#include <string>

namespace photogonio::render {

// x as text with 9 significant digits (printf's %.9g): a double's value to within 5e-10
// relative, as a script or XML attribute reads it.
inline std::string text_9g(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

}  // namespace photogonio::render
