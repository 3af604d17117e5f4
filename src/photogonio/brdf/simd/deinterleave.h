#pragma once
// Direction pairs given as interleaved rows (x, y, z per pair, as an (n, 3) C-ordered array holds
// them) into the six arrays of a DirectionBatch, with vector loads that split the rows
// (Highway's LoadInterleaved3), dispatched to the CPU's instruction set.
#include <cstddef>

#include "photogonio/brdf/model.h"

namespace photogonio::brdf::simd {

// dirs.resize(n), then l_xyz[3i..3i+2] → (lx, ly, lz)[i] and v_xyz likewise.
void assign_interleaved(const double* l_xyz, const double* v_xyz, std::size_t n, DirectionBatch& dirs);

}  // namespace photogonio::brdf::simd
