#pragma once
// What the renderer asks of a material: f_r(l, v) per channel in 1/sr, and a way to draw l
// for a given v with its density. Directions are unit vectors in the local shading frame
// (z = normal, x = tangent, y = bitangent; the frame of docs/90-design.md: on the cylinder
// x = Y × n, y = +Y).
// Implementations must be safe to call from several threads at once.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "photogonio/brdf/model.h"

namespace photogonio::render {

class Reflectance {
 public:
  virtual ~Reflectance() = default;
  virtual const std::vector<std::string>& channels() const = 0;
  std::size_t channel_count() const { return channels().size(); }
  // f_out[c] = f_r(l, v) for channel c (1/sr); 0 below the surface.
  virtual void eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const = 0;
  // Draws l for v from a density approximating f cos θ_l; false when the draw is unusable.
  // The default draws the cosine-weighted hemisphere.
  virtual bool sample(const Eigen::Vector3d& v, double u1, double u2, Eigen::Vector3d& l, double& pdf) const;
  // The density of sample() (1/sr).
  virtual double pdf(const Eigen::Vector3d& v, const Eigen::Vector3d& l) const;
  // "ward", "merl: gold.binary", "simulator: gold" — for metadata.
  virtual std::string description() const = 0;
  // Whether sample() draws from a lobe of the material's own (not only the cosine hemisphere).
  virtual bool samples_lobe() const { return false; }
  // For metadata: "lobe+cosine" or "cosine".
  virtual std::string sampling_name() const { return samples_lobe() ? "lobe+cosine" : "cosine"; }
};

// A brdf::Model as a Reflectance: eval through the model's batch eval (one pair, per-thread
// scratch), sampling through Model::sample / Model::pdf (the model's lobe sampling where it
// has one, cosine otherwise).
class ModelReflectance final : public Reflectance {
 public:
  explicit ModelReflectance(std::shared_ptr<const brdf::Model> model, std::string description = "");
  const std::vector<std::string>& channels() const override { return model_->channels(); }
  void eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const override;
  bool sample(const Eigen::Vector3d& v, double u1, double u2, Eigen::Vector3d& l, double& pdf) const override;
  double pdf(const Eigen::Vector3d& v, const Eigen::Vector3d& l) const override;
  std::string description() const override { return description_; }
  bool samples_lobe() const override { return samples_lobe_; }
  const brdf::Model& model() const { return *model_; }

 private:
  std::shared_ptr<const brdf::Model> model_;
  std::string description_;
  bool samples_lobe_;
};

// A constant Lambertian reflector (f = albedo/π) with the given channels: the scenes' white
// reference strip and grey cylinder.
class LambertReflectance final : public Reflectance {
 public:
  LambertReflectance(std::vector<std::string> channels, std::vector<double> albedo);
  const std::vector<std::string>& channels() const override { return channels_; }
  void eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const override;
  std::string description() const override;
  double albedo(std::size_t c) const { return albedo_.size() == 1 ? albedo_[0] : albedo_[c]; }

 private:
  std::vector<std::string> channels_;
  std::vector<double> albedo_;
};

// A MODEL.json, FitResult JSON or MERL .binary (through brdf's "merl" model) as a Reflectance.
std::shared_ptr<const Reflectance> load_reflectance(const std::string& path);
// The same with a model defined per wavelength (thin-film) seen through `camera` ("generic" |
// SSF CSV) under the light `spd` instead of its own (brdf::load_model_seen_by); empty: its own.
std::shared_ptr<const Reflectance> load_reflectance(const std::string& path, const std::string& camera,
                                                    const std::string& spd);

}  // namespace photogonio::render
