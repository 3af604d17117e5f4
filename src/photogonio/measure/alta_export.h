#pragma once
// ALTA's textual data format [ALTA]: a header of "#KEY value" lines (#DIM n_in n_out,
// #PARAM_IN, #PARAM_OUT), "# " comment lines, "#ALTA END HEADER", then one row per sample of
// n_in input coordinates and n_out values. Written for a SampleTable (its rows) or a model
// tabulated on a Rusinkiewicz grid; the values are f_r in 1/sr per channel.
#include <string>

#include "photogonio/brdf/model.h"
#include "photogonio/core/enum_names.h"
#include "photogonio/measure/sample_table.h"

namespace photogonio::measure {

// RUSIN_TH_TD_PD: θ_h, θ_d, φ_d in radians [Rusinkiewicz1998] (3 inputs; the half vector's φ_h
// is taken as 0, so the parametrisation holds isotropic reflectance). CARTESIAN: l then v as
// unit vectors in the surface frame, z the normal (6 inputs).
enum class AltaParamIn { rusin_th_td_pd, cartesian };
inline constexpr EnumEntry<AltaParamIn> kAltaParamInNames[] = {{AltaParamIn::rusin_th_td_pd, "rusin"},
                                                               {AltaParamIn::cartesian, "cartesian"}};
constexpr EnumTable<AltaParamIn> enum_table(AltaParamIn) {
  return {"ALTA input parametrisation", kAltaParamInNames};
}

// The model's tabulation grid: cell centres θ_h = (i + ½)/n_θh · π/2, θ_d = (j + ½)/n_θd · π/2,
// φ_d = (k + ½)/n_φd · π (φ_d in [0, π): reciprocity gives the rest), φ_h = 0; pairs with l or v
// at or below the surface are left out.
struct AltaGrid {
  int theta_h = 32, theta_d = 32, phi_d = 64;
};

// The file's text. InputError when the channel count has no ALTA output parametrisation (1
// channel: INV_STERADIAN; 3: RGB_COLOR, or XYZ_COLOR for channels X, Y, Z). `description` names
// the source (written as a comment and used in error messages).
std::string alta_from_table(const SampleTable& table, AltaParamIn param_in, const std::string& description);
std::string alta_from_model(const brdf::Model& model, AltaParamIn param_in, const AltaGrid& grid,
                            const std::string& description);

}  // namespace photogonio::measure
