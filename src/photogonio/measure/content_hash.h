#pragma once
// The identity of a SampleTable's content (a study records it, so that another table is another
// study).
#include <string>

#include "photogonio/measure/sample_table.h"

namespace photogonio::measure {

// A fingerprint of the table's content: "fnv1a64:" and 16 hex digits of the 64-bit FNV-1a hash
// of its quantity, channels and every row as the CSV writes it (metadata left out). Two tables
// with the same rows give the same value; a table read back from its CSV gives the value of the
// table written.
std::string content_hash(const SampleTable& table);

}  // namespace photogonio::measure
