#pragma once
// A built-in simulator material as the renderer's Reflectance (shared by `render` and `demo`):
// the material as its camera sees it under the light's SPD, f = β/π per camera channel.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "photogonio/colour/spectrum.h"
#include "photogonio/core/units.h"
#include "photogonio/render/reflectance.h"
#include "photogonio/simulate/camera_view.h"
#include "photogonio/simulate/material.h"

namespace photogonio::cli {

class SimulatorReflectance final : public render::Reflectance {
 public:
  SimulatorReflectance(std::unique_ptr<simulate::Material> material, const simulate::CameraChoice& camera,
                       const colour::Spectrum& spd)
      : material_(std::move(material)), view_(*material_, camera, spd), channels_(view_.channels()) {}
  const std::vector<std::string>& channels() const override { return channels_; }
  void eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const override {
    thread_local brdf::DirectionBatch batch;
    thread_local Eigen::ArrayXXd beta;
    if (batch.size() != 1) batch.resize(1);
    batch.set(0, l, v);
    view_.radiance_factor(batch, beta);
    for (std::size_t c = 0; c < channels_.size(); ++c)
      f_out[c] = std::isfinite(beta(0, static_cast<Eigen::Index>(c)))
                     ? beta(0, static_cast<Eigen::Index>(c)) / kPi  // f_r = β/π
                     : 0.0;
  }
  std::string description() const override { return "simulator material " + material_->name(); }

 private:
  std::unique_ptr<simulate::Material> material_;
  simulate::CameraView view_;
  std::vector<std::string> channels_;
};

}  // namespace photogonio::cli
