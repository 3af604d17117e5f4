#pragma once
// A model as a Disney BRDF Explorer file (.brdf) [BrdfExplorer]: the line "analytic", a
// parameters block (`::begin parameters` … `::end parameters`, one `float NAME MIN MAX DEFAULT`
// line per value) and a GLSL shader block (`::begin shader` … `::end shader`) defining
// `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`, f_r in 1/sr. X is the model's x (the
// in-plane tangent), Y its y (the cylinder axis), N the normal. A per-channel parameter becomes
// one float per channel, NAME_CHANNEL; the shader evaluates every parameter as a vec3, so
// per-channel and shared values take one formula. Models of 1 channel (grey) or 3 channels only.
#include <string>
#include <vector>

#include "photogonio/brdf/model.h"

namespace photogonio::render {

// The models whose formula the shader writes (closed-form analytic models).
std::vector<std::string> brdf_explorer_models();

// The file's text, the parameters at the model's values (MIN/MAX: the parameter's search range,
// widened to hold the value). InputError (exit 2) for a model without a closed form (merl,
// thin-film, ...) or a channel count other than 1 or 3. `description` goes into a comment.
std::string brdf_explorer_file(const brdf::Model& model, const std::string& description);

}  // namespace photogonio::render
