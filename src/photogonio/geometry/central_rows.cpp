#include "photogonio/geometry/central_rows.h"

#include <cmath>

#include "photogonio/core/error.h"

namespace photogonio::geometry {

Setup central_rows(Setup setup, int rows, const std::string& source) {
  if (rows < 0) throw InputError(source, 0, "", "must be 0 (full sensor) or a positive number of rows");
  if (rows > 0 && rows < setup.camera.height_px) {
    const int first = static_cast<int>(std::floor(setup.camera.principal_y_px + 0.5)) - rows / 2;
    setup.camera.height_px = rows;
    setup.camera.principal_y_px -= first;
  }
  return setup;
}

}  // namespace photogonio::geometry
