#pragma once
// A region of interest of a setup's sensor: a band of rows about the optical centre, each kept
// pixel with the geometry it has on the full sensor (what `photogonio simulate --rows` renders).
#include "photogonio/geometry/setup.h"

namespace photogonio::geometry {

// The setup with only `rows` sensor rows about the principal point's row kept (the principal
// point moved into the band); the setup itself when rows is 0 or not below its height.
// InputError naming `source` for a negative count.
Setup central_rows(Setup setup, int rows, const std::string& source = "rows");

}  // namespace photogonio::geometry
