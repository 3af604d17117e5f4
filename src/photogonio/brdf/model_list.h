#pragma once
// The registered models with their parameter specs, as `photogonio brdf list --json` prints them
// and the Python module's photogonio.models() returns them.
#include <nlohmann/json.hpp>

namespace photogonio::brdf {

// One entry per registered model: {"name", "summary", "params": [{"name", "meaning", "unit",
// "lower", "upper", "default", "scale", "per_channel_by_default"}], "reciprocal_by_construction"},
// from a default instance of each (merl needs a file: named and summarised, without parameters).
nlohmann::json model_list_json();

}  // namespace photogonio::brdf
