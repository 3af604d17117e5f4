#include "photogonio/brdf/merl.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

#include "photogonio/brdf/description.h"
#include "photogonio/brdf/models.h"
#include "photogonio/core/error.h"
#include "photogonio/core/output.h"
#include "photogonio/core/units.h"

namespace photogonio::brdf {
namespace {


// Rodrigues rotation of v about a unit axis by angle a.
Eigen::Vector3d rotate(const Eigen::Vector3d& v, const Eigen::Vector3d& axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return v * c + axis * (axis.dot(v) * (1.0 - c)) + axis.cross(v) * s;
}

// Continuous bin coordinates (MERL BRDFRead.cpp: θ_h index = √(θ_h/(π/2))·90, θ_d index =
// θ_d/(π/2)·90, φ_d index = φ_d/π·180 with φ_d folded into [0, π) by reciprocity).
struct BinCoords {
  double h, d, p;
};
BinCoords bin_coords(const HalfDiffAngles& a) {
  double phi_d = a.phi_d;
  if (phi_d < 0.0) phi_d += kPi;
  if (phi_d >= kPi) phi_d -= kPi;
  return {a.theta_h <= 0.0 ? 0.0 : std::sqrt(a.theta_h / (0.5 * kPi)) * MerlTable::kThetaH,
          a.theta_d / (0.5 * kPi) * MerlTable::kThetaD, phi_d / kPi * MerlTable::kPhiD};
}
// Truncation as in BRDFRead.cpp, tolerant to rounding at a sample's own position.
int clamp_index(double x, int n) { return std::clamp(static_cast<int>(x + 1e-9), 0, n - 1); }

}  // namespace

HalfDiffAngles half_diff_angles(const Eigen::Vector3d& l, const Eigen::Vector3d& v) {
  const Eigen::Vector3d h = (l + v).normalized();
  HalfDiffAngles a{};
  a.theta_h = std::acos(std::clamp(h.z(), -1.0, 1.0));
  a.phi_h = std::atan2(h.y(), h.x());
  // [Rusinkiewicz1998, §3]: rotate l so that h becomes the normal.
  const Eigen::Vector3d d = rotate(rotate(l, {0, 0, 1}, -a.phi_h), {0, 1, 0}, -a.theta_h);
  a.theta_d = std::acos(std::clamp(d.z(), -1.0, 1.0));
  a.phi_d = std::atan2(d.y(), d.x());
  return a;
}

void from_half_diff(const HalfDiffAngles& a, Eigen::Vector3d& l, Eigen::Vector3d& v) {
  const Eigen::Vector3d d(std::sin(a.theta_d) * std::cos(a.phi_d), std::sin(a.theta_d) * std::sin(a.phi_d),
                          std::cos(a.theta_d));
  l = rotate(rotate(d, {0, 1, 0}, a.theta_h), {0, 0, 1}, a.phi_h);
  const Eigen::Vector3d h(std::sin(a.theta_h) * std::cos(a.phi_h), std::sin(a.theta_h) * std::sin(a.phi_h),
                          std::cos(a.theta_h));
  v = 2.0 * l.dot(h) * h - l;
}

MerlTable::MerlTable() : data_(3 * kSize, -1.0) {}

MerlTable MerlTable::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "cannot open the MERL file");
  const std::uintmax_t expected = 3 * sizeof(std::int32_t) + 3 * kSize * sizeof(double);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  std::int32_t dims[3] = {0, 0, 0};
  in.read(reinterpret_cast<char*>(dims), sizeof(dims));
  if (!in) throw InputError(path.string(), 0, "dims", "file too short for the three int32 dimensions");
  if (dims[0] != kThetaH || dims[1] != kThetaD || dims[2] != kPhiD)
    throw InputError(path.string(), 0, "dims",
                     "dimensions are " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                         std::to_string(dims[2]) + "; a MERL table has 90 x 90 x 180");
  if (ec || bytes != expected)
    throw InputError(path.string(), 0, "",
                     "size is " + std::to_string(bytes) + " bytes; a MERL table has " +
                         std::to_string(expected) + " (12-byte header + 3 x 1458000 float64)");
  MerlTable t;
  in.read(reinterpret_cast<char*>(t.data_.data()),
          static_cast<std::streamsize>(t.data_.size() * sizeof(double)));
  if (!in) throw InputError(path.string(), 0, "", "truncated: could not read 3 x 1458000 float64 values");
  for (std::size_t k = 0; k < t.data_.size(); ++k)
    if (!std::isfinite(t.data_[k]))
      throw InputError(path.string(), 0, "channel " + std::to_string(k / kSize),
                       "value " + std::to_string(k % kSize) + " is not finite");
  return t;
}

void MerlTable::write(const std::filesystem::path& path) const {
  std::string bytes(3 * sizeof(std::int32_t) + data_.size() * sizeof(double), '\0');
  const std::int32_t dims[3] = {kThetaH, kThetaD, kPhiD};
  std::memcpy(bytes.data(), dims, sizeof(dims));
  std::memcpy(bytes.data() + sizeof(dims), data_.data(), data_.size() * sizeof(double));
  write_text_atomic(path, bytes);
}

MerlTable MerlTable::tabulate(const Model& model) {
  if (model.channel_count() != 3)
    throw InputError(
        model.name(), 0, "channels",
        "a MERL table holds 3 channels (r, g, b); this model has " + std::to_string(model.channel_count()));
  MerlTable t;
  DirectionBatch batch;
  batch.resize(static_cast<std::size_t>(kThetaD) * kPhiD);
  Eigen::ArrayXXd f(kThetaD * kPhiD, 3);
  for (int ih = 0; ih < kThetaH; ++ih) {
    const double u = static_cast<double>(ih) / kThetaH;
    const double theta_h = u * u * 0.5 * kPi;
    for (int id = 0; id < kThetaD; ++id)
      for (int ip = 0; ip < kPhiD; ++ip) {
        Eigen::Vector3d l, v;
        from_half_diff({theta_h, 0.0, id * 0.5 * kPi / kThetaD, ip * kPi / kPhiD}, l, v);
        batch.set(static_cast<std::size_t>(id * kPhiD + ip), l, v);
      }
    model.eval(batch, f);
    for (int id = 0; id < kThetaD; ++id)
      for (int ip = 0; ip < kPhiD; ++ip) {
        const Eigen::Index k = id * kPhiD + ip;
        const bool valid = batch.lz[k] > 0.0 && batch.vz[k] > 0.0;
        for (int c = 0; c < 3; ++c) t.raw(c, ih, id, ip) = valid ? f(k, c) / kScale[c] : -1.0;
      }
  }
  return t;
}

double MerlTable::nearest(const Eigen::Vector3d& l, const Eigen::Vector3d& v, int c) const {
  const auto b = bin_coords(half_diff_angles(l, v));
  const double x = raw(c, clamp_index(b.h, kThetaH), clamp_index(b.d, kThetaD), clamp_index(b.p, kPhiD));
  return x < 0.0 ? kNaN : x * kScale[c];
}

double MerlTable::interpolated(const Eigen::Vector3d& l, const Eigen::Vector3d& v, int c) const {
  // Trilinear between the samples at integer bin coordinates; φ_d wraps (φ_d ≡ φ_d + π).
  const auto b = bin_coords(half_diff_angles(l, v));
  const double h = std::clamp(b.h, 0.0, kThetaH - 1.0), d = std::clamp(b.d, 0.0, kThetaD - 1.0);
  const int h0 = std::min(static_cast<int>(h), kThetaH - 2), d0 = std::min(static_cast<int>(d), kThetaD - 2);
  const int p0 = clamp_index(b.p, kPhiD), p1 = (p0 + 1) % kPhiD;
  const double th = h - h0, td = d - d0, tp = std::clamp(b.p - p0, 0.0, 1.0);
  double sum = 0.0, weight = 0.0;
  for (int a = 0; a < 2; ++a)
    for (int e = 0; e < 2; ++e)
      for (int g = 0; g < 2; ++g) {
        const double w = (a ? th : 1 - th) * (e ? td : 1 - td) * (g ? tp : 1 - tp);
        const double x = raw(c, h0 + a, d0 + e, g ? p1 : p0);
        if (x >= 0.0 && w > 0.0) {
          sum += w * x;
          weight += w;
        }
      }
  if (weight <= 0.0) return nearest(l, v, c);
  return sum / weight * kScale[c];
}

void MerlTable::eval(const DirectionBatch& dirs, bool interpolate, Eigen::Ref<Eigen::ArrayXXd> f) const {
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(dirs.size()); ++i) {
    const Eigen::Vector3d l(dirs.lx[i], dirs.ly[i], dirs.lz[i]), v(dirs.vx[i], dirs.vy[i], dirs.vz[i]);
    for (int c = 0; c < 3; ++c)
      f(i, c) = (l.z() > 0.0 && v.z() > 0.0) ? (interpolate ? interpolated(l, v, c) : nearest(l, v, c)) : 0.0;
  }
}

std::size_t MerlTable::no_data_count() const {
  std::size_t n = 0;
  for (double x : data_) n += x < 0.0;
  return n;
}

Eigen::ArrayXXd merl_in_plane_slice(const MerlTable& table, double theta_i_deg, double step_deg,
                                    bool interpolate) {
  const int n = static_cast<int>(std::floor(180.0 / step_deg + 1e-9)) + 1;
  Eigen::ArrayXXd out(n, 4);
  const double ti = deg_to_rad(theta_i_deg);
  const Eigen::Vector3d l(std::sin(ti), 0.0, std::cos(ti));
  for (int k = 0; k < n; ++k) {
    const double tr = -90.0 + k * step_deg;
    const Eigen::Vector3d v(std::sin(deg_to_rad(tr)), 0.0, std::cos(deg_to_rad(tr)));
    out(k, 0) = tr;
    for (int c = 0; c < 3; ++c)
      out(k, c + 1) = (v.z() > 0.0 && l.z() > 0.0)
                          ? (interpolate ? table.interpolated(l, v, c) : table.nearest(l, v, c))
                          : 0.0;
  }
  return out;
}

namespace {

class MerlModel final : public Model {
 public:
  MerlModel(std::shared_ptr<const MerlTable> table, std::string file, bool interpolate)
      : Model({"r", "g", "b"}, {}),
        table_(std::move(table)),
        file_(std::move(file)),
        interpolate_(interpolate) {}
  std::string name() const override { return "merl"; }
  std::unique_ptr<Model> clone() const override { return std::make_unique<MerlModel>(*this); }
  // Bins without data give 0 (a renderer or simulation sees no reflection there).
  void eval(const DirectionBatch& d, Eigen::Ref<Eigen::ArrayXXd> f) const override {
    table_->eval(d, interpolate_, f);
    f = f.isNaN().select(0.0, f);
  }

 protected:
  nlohmann::json options_json() const override { return {{"file", file_}, {"interpolate", interpolate_}}; }

 private:
  std::shared_ptr<const MerlTable> table_;
  std::string file_;
  bool interpolate_;
};

}  // namespace

std::unique_ptr<Model> make_merl_model(std::shared_ptr<const MerlTable> table, std::string file,
                                       bool interpolate) {
  return std::make_unique<MerlModel>(std::move(table), std::move(file), interpolate);
}

namespace detail {

ModelInfo merl_info() {
  return {
      "merl",
      "a measured MERL .binary table: {\"model\": \"merl\", \"file\": \"X.binary\", \"interpolate\": false}",
      [](const nlohmann::json& d, const std::string& src) {
        check_keys(d, {"model", "channels", "params", "file", "interpolate"}, src, "");
        if (!d.contains("file") || !d["file"].is_string())
          throw InputError(src, 0, "file", "missing: the path of the MERL .binary table");
        if (d.contains("params") && !(d["params"].is_object() && d["params"].empty()))
          throw InputError(src, 0, "params", "a MERL table has no parameters");
        const bool interpolate = read_bool_option(d, "interpolate", false, src);
        std::filesystem::path file = d["file"].get<std::string>();
        if (file.is_relative()) {
          const auto beside = std::filesystem::path(src).parent_path() / file;
          if (std::filesystem::exists(beside)) file = beside;
        }
        auto table = std::make_shared<const MerlTable>(MerlTable::read(file));
        return make_merl_model(std::move(table), d["file"].get<std::string>(), interpolate);
      }};
}

}  // namespace detail
}  // namespace photogonio::brdf
