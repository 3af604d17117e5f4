#include "photogonio/render/reflectance.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "photogonio/brdf/registry.h"
#include "photogonio/brdf/sampling.h"
#include "photogonio/core/error.h"

namespace photogonio::render {

bool Reflectance::sample(const Eigen::Vector3d&, double u1, double u2, Eigen::Vector3d& l,
                         double& pdf_out) const {
  l = brdf::sample_cosine_hemisphere(u1, u2);
  pdf_out = brdf::cosine_hemisphere_pdf(l);
  return pdf_out > 0.0;
}

double Reflectance::pdf(const Eigen::Vector3d& v, const Eigen::Vector3d& l) const {
  return v.z() > 0.0 ? brdf::cosine_hemisphere_pdf(l) : 0.0;
}

namespace {

struct Scratch {
  brdf::DirectionBatch batch;
  Eigen::ArrayXXd f;
};

}  // namespace

ModelReflectance::ModelReflectance(std::shared_ptr<const brdf::Model> model, std::string description)
    : model_(std::move(model)), description_(std::move(description)) {
  if (description_.empty()) description_ = model_->name();
  samples_lobe_ = model_->capabilities().samples_lobe;
}

void ModelReflectance::eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const {
  thread_local Scratch scratch;
  const auto n = static_cast<Eigen::Index>(model_->channel_count());
  if (scratch.batch.size() != 1) scratch.batch.resize(1);
  if (scratch.f.rows() != 1 || scratch.f.cols() != n) scratch.f.resize(1, n);
  scratch.batch.set(0, l, v);
  model_->eval(scratch.batch, scratch.f);
  for (Eigen::Index c = 0; c < n; ++c) f_out[c] = scratch.f(0, c);
}

bool ModelReflectance::sample(const Eigen::Vector3d& v, double u1, double u2, Eigen::Vector3d& l,
                              double& pdf_out) const {
  return model_->sample(v, u1, u2, l, pdf_out);
}

double ModelReflectance::pdf(const Eigen::Vector3d& v, const Eigen::Vector3d& l) const {
  return model_->pdf(v, l);
}

LambertReflectance::LambertReflectance(std::vector<std::string> channels, std::vector<double> albedo)
    : channels_(std::move(channels)), albedo_(std::move(albedo)) {
  if (albedo_.size() == 1 && channels_.size() > 1) albedo_.assign(channels_.size(), albedo_[0]);
  if (albedo_.size() != channels_.size())
    throw std::invalid_argument("LambertReflectance: one albedo per channel expected");
}

void LambertReflectance::eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const {
  const bool above = l.z() > 0.0 && v.z() > 0.0;
  for (std::size_t c = 0; c < albedo_.size(); ++c) f_out[c] = above ? albedo_[c] / kPi : 0.0;
}

std::string LambertReflectance::description() const {
  std::ostringstream s;
  s << "lambert albedo";
  for (double a : albedo_) s << " " << a;
  return s.str();
}

std::shared_ptr<const Reflectance> load_reflectance(const std::string& path) {
  return load_reflectance(path, "", "");
}

std::shared_ptr<const Reflectance> load_reflectance(const std::string& path, const std::string& camera,
                                                    const std::string& spd) {
  namespace fs = std::filesystem;
  if (!fs::exists(path))
    throw InputError(path, 0, "", "no such file (expected MODEL.json, a FIT JSON or a MERL .binary)");
  std::shared_ptr<const brdf::Model> model;
  if (fs::path(path).extension() == ".binary") {
    model = brdf::make_model(nlohmann::json{{"model", "merl"}, {"file", path}, {"interpolate", true}}, path);
    return std::make_shared<ModelReflectance>(model, "merl: " + fs::path(path).filename().string());
  }
  model = brdf::load_model_seen_by(path, camera, spd);
  return std::make_shared<ModelReflectance>(model, model->name() + ": " + fs::path(path).filename().string());
}

}  // namespace photogonio::render
