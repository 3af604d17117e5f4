// The Mitsuba 3 scene export: the XML is well formed and uses only Mitsuba 3 plugins and
// parameter names; a Lambertian model maps exactly; for every other model the error the XML
// reports is the error that Mitsuba's BSDF (re-implemented here from the Mitsuba documentation
// and [Walter2007], in spherical angles) achieves on a fresh set of directions.
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "photogonio/brdf/registry.h"
#include "photogonio/core/error.h"
#include "photogonio/render/mitsuba_export.h"
#include "photogonio/render/test_object.h"

namespace photogonio::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// --- A tiny XML reader: elements, attributes, comments, the declaration. -----------------
struct Element {
  std::string tag;
  std::map<std::string, std::string> attr;
  std::vector<Element> children;
  const Element* child(const std::string& tag_name, const std::string& name = "") const {
    for (const auto& c : children)
      if (c.tag == tag_name && (name.empty() || (c.attr.count("name") && c.attr.at("name") == name)))
        return &c;
    return nullptr;
  }
};

class XmlReader {
 public:
  explicit XmlReader(std::string text) : s_(std::move(text)) {}
  Element document() {
    skip_misc();
    Element root = element();
    skip_misc();
    if (p_ != s_.size()) fail("text after the root element");
    return root;
  }
  std::vector<std::string> comments;

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error("XML: " + what + " at offset " + std::to_string(p_));
  }
  void skip_ws() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  bool starts(const std::string& t) const { return s_.compare(p_, t.size(), t) == 0; }
  void skip_misc() {
    for (;;) {
      skip_ws();
      if (starts("<?")) {
        const auto e = s_.find("?>", p_);
        if (e == std::string::npos) fail("unterminated declaration");
        p_ = e + 2;
      } else if (starts("<!--")) {
        const auto e = s_.find("-->", p_ + 4);
        if (e == std::string::npos) fail("unterminated comment");
        const std::string body = s_.substr(p_ + 4, e - p_ - 4);
        if (body.find("--") != std::string::npos) fail("'--' inside a comment");
        comments.push_back(body);
        p_ = e + 3;
      } else {
        return;
      }
    }
  }
  std::string name() {
    const auto b = p_;
    while (p_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '_' || s_[p_] == '-'))
      ++p_;
    if (p_ == b) fail("a name expected");
    return s_.substr(b, p_ - b);
  }
  Element element() {
    if (!starts("<")) fail("'<' expected");
    ++p_;
    Element e;
    e.tag = name();
    for (;;) {
      skip_ws();
      if (starts("/>")) {
        p_ += 2;
        return e;
      }
      if (starts(">")) {
        ++p_;
        break;
      }
      const std::string key = name();
      skip_ws();
      if (!starts("=")) fail("'=' expected");
      ++p_;
      skip_ws();
      if (!starts("\"")) fail("'\"' expected");
      const auto end = s_.find('"', p_ + 1);
      if (end == std::string::npos) fail("unterminated attribute");
      if (e.attr.count(key)) fail("duplicate attribute " + key);
      e.attr[key] = s_.substr(p_ + 1, end - p_ - 1);
      p_ = end + 1;
    }
    for (;;) {
      skip_misc();
      if (starts("</")) {
        p_ += 2;
        if (name() != e.tag) fail("mismatched closing tag of " + e.tag);
        skip_ws();
        if (!starts(">")) fail("'>' expected");
        ++p_;
        return e;
      }
      if (p_ >= s_.size()) fail("unterminated element " + e.tag);
      if (!starts("<")) fail("character data in " + e.tag);
      e.children.push_back(element());
    }
  }
  std::string s_;
  std::size_t p_ = 0;
};

// --- Mitsuba 3's plugins and their parameters (Mitsuba 3 plugin reference). ---------------
const std::map<std::string, std::map<std::string, std::set<std::string>>>& mitsuba_plugins() {
  static const std::map<std::string, std::map<std::string, std::set<std::string>>> p{
      {"integrator", {{"path", {"max_depth", "rr_depth", "hide_emitters"}}}},
      {"sensor", {{"perspective", {"to_world", "fov", "fov_axis", "near_clip", "far_clip", "focal_length"}}}},
      {"sampler", {{"independent", {"sample_count", "seed"}}}},
      {"film",
       {{"hdrfilm",
         {"width", "height", "file_format", "pixel_format", "component_format", "crop_offset_x"}}}},
      {"rfilter", {{"box", {}}, {"gaussian", {"stddev"}}}},
      {"bsdf",
       {{"diffuse", {"reflectance"}},
        {"roughconductor",
         {"material", "eta", "k", "specular_reflectance", "distribution", "alpha", "alpha_u", "alpha_v",
          "sample_visible"}},
        {"blendbsdf", {"weight"}}}},
      {"shape",
       {{"sphere", {"center", "radius", "to_world", "flip_normals"}},
        {"ply", {"filename", "face_normals", "flip_tex_coords", "flip_normals", "to_world"}}}},
      {"emitter",
       {{"constant", {"radiance"}},
        {"envmap", {"filename", "scale", "to_world"}},
        {"point", {"position", "intensity", "to_world"}},
        {"directional", {"direction", "irradiance", "to_world"}}}},
  };
  return p;
}
const std::set<std::string> kValueTags{"float", "integer", "boolean", "string",
                                       "rgb",   "point",   "vector",  "transform"};

// Checks an element tree against the plugin list; returns the problems found.
void validate(const Element& e, std::vector<std::string>& problems) {
  const auto& plugins = mitsuba_plugins();
  for (const auto& c : e.children) {
    if (plugins.count(c.tag)) {
      const auto type = c.attr.count("type") ? c.attr.at("type") : "";
      const auto& types = plugins.at(c.tag);
      if (!types.count(type)) {
        problems.push_back(c.tag + " type '" + type + "' is not a Mitsuba 3 plugin");
        continue;
      }
      for (const auto& v : c.children) {
        if (plugins.count(v.tag)) continue;  // nested plugin
        if (v.tag == "ref") continue;
        if (!kValueTags.count(v.tag)) {
          problems.push_back("unknown element <" + v.tag + "> in " + type);
          continue;
        }
        const auto n = v.attr.count("name") ? v.attr.at("name") : "";
        if (!types.at(type).count(n)) problems.push_back(type + " has no parameter '" + n + "'");
        if (v.tag == "transform") {
          for (const auto& t : v.children)
            if (t.tag != "lookat" || !t.attr.count("origin") || !t.attr.count("target") ||
                !t.attr.count("up"))
              problems.push_back("bad transform in " + type);
        } else if (v.tag == "point" || v.tag == "vector") {
          if (!v.attr.count("x") || !v.attr.count("y") || !v.attr.count("z"))
            problems.push_back(v.tag + " without x, y, z");
        } else if (!v.attr.count("value")) {
          problems.push_back(v.tag + " '" + n + "' without a value");
        }
      }
      validate(c, problems);
    } else if (e.tag == "scene" && c.tag != "ref") {
      problems.push_back("unknown element <" + c.tag + "> in the scene");
    }
  }
}

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::size_t p = 0;
  while (p < s.size()) {
    std::size_t used = 0;
    v.push_back(std::stod(s.substr(p), &used));
    p += used;
    while (p < s.size() && (s[p] == ',' || s[p] == ' ')) ++p;
  }
  return v;
}
double float_param(const Element& bsdf, const std::string& name) {
  const auto* e = bsdf.child("float", name);
  if (!e) throw std::runtime_error("no float " + name);
  return std::stod(e->attr.at("value"));
}
std::vector<double> rgb_param(const Element& bsdf, const std::string& name) {
  const auto* e = bsdf.child("rgb", name);
  if (!e) throw std::runtime_error("no rgb " + name);
  return numbers(e->attr.at("value"));
}
std::string string_param(const Element& bsdf, const std::string& name) {
  const auto* e = bsdf.child("string", name);
  return e ? e->attr.at("value") : "";
}

// --- Mitsuba's BSDFs from its documentation, written in spherical angles. -----------------
// Fresnel reflectance of a conductor, real-arithmetic form of [Moller1988], as
// documented for Mitsuba's fresnel_conductor.
double fresnel_moeller(double cos_i, double eta, double k) {
  const double c2 = cos_i * cos_i, s2 = 1.0 - c2, s4 = s2 * s2;
  const double t1 = eta * eta - k * k - s2;
  const double a2pb2 = std::sqrt(t1 * t1 + 4.0 * eta * eta * k * k);
  const double a = std::sqrt(std::max(0.0, 0.5 * (a2pb2 + t1)));
  const double term1 = a2pb2 + c2, term2 = 2.0 * cos_i * a;
  const double rs = (term1 - term2) / (term1 + term2);
  const double term3 = a2pb2 * c2 + s4, term4 = term2 * s2;
  const double rp = rs * (term3 - term4) / (term3 + term4);
  return 0.5 * (rs + rp);
}

struct Mitsuba {  // what the XML says
  std::vector<double> reflectance{0, 0, 0}, specular{0, 0, 0};
  double weight = 0.0;  // of the roughconductor
  bool has_conductor = false;
  std::string distribution;
  double alpha = 0.0;
  bool unit_fresnel = true;
  std::vector<double> eta, k;
};

Mitsuba read_material(const Element& scene) {
  const Element* bsdf = nullptr;
  for (const auto& c : scene.children)
    if (c.tag == "bsdf" && c.attr.count("id") && c.attr.at("id") == "material") bsdf = &c;
  if (!bsdf) throw std::runtime_error("no bsdf with id material");
  Mitsuba m;
  auto conductor = [&](const Element& e) {
    m.has_conductor = true;
    m.distribution = string_param(e, "distribution");
    m.alpha = float_param(e, "alpha");
    m.unit_fresnel = string_param(e, "material") == "none";
    if (!m.unit_fresnel) {
      m.eta = rgb_param(e, "eta");
      m.k = rgb_param(e, "k");
    }
    m.specular = rgb_param(e, "specular_reflectance");
  };
  if (bsdf->attr.at("type") == "diffuse") {
    m.reflectance = rgb_param(*bsdf, "reflectance");
  } else if (bsdf->attr.at("type") == "roughconductor") {
    m.weight = 1.0;
    conductor(*bsdf);
  } else {
    m.weight = float_param(*bsdf, "weight");
    std::vector<const Element*> nested;
    for (const auto& c : bsdf->children)
      if (c.tag == "bsdf") nested.push_back(&c);
    if (nested.size() != 2) throw std::runtime_error("blendbsdf needs two nested BSDFs");
    EXPECT_EQ(nested[0]->attr.at("type"), "diffuse");
    EXPECT_EQ(nested[1]->attr.at("type"), "roughconductor");
    m.reflectance = rgb_param(*nested[0], "reflectance");
    conductor(*nested[1]);
  }
  return m;
}

// f_r of Mitsuba's material for channel c at (θ_i, φ_i, θ_o, φ_o).
double mitsuba_f(const Mitsuba& m, double ti, double pi, double to, double po, std::size_t c) {
  const double ci = std::cos(ti), co = std::cos(to);
  if (!(ci > 0.0 && co > 0.0)) return 0.0;
  double f = (1.0 - m.weight) * m.reflectance[c] / kPi;  // diffuse: reflectance/π
  if (!m.has_conductor) return f;
  // Half vector in angles.
  const double hx = std::sin(ti) * std::cos(pi) + std::sin(to) * std::cos(po);
  const double hy = std::sin(ti) * std::sin(pi) + std::sin(to) * std::sin(po);
  const double hz = ci + co;
  const double len = std::sqrt(hx * hx + hy * hy + hz * hz);
  const double cos_h = hz / len, tan2_h = (hx * hx + hy * hy) / (hz * hz);
  // cos θ_d = i·h = √((1 + i·o)/2), i·o from the angles (spherical law of cosines).
  const double i_dot_o = std::sin(ti) * std::sin(to) * std::cos(pi - po) + ci * co;
  const double cd = std::sqrt(std::max(0.0, 0.5 * (1.0 + i_dot_o)));
  const double a = m.alpha, a2 = a * a;
  double d = 0.0, g1i = 1.0, g1o = 1.0;
  auto tan2 = [](double t) { return std::tan(t) * std::tan(t); };
  if (m.distribution == "beckmann") {
    d = std::exp(-tan2_h / a2) / (kPi * a2 * std::pow(cos_h, 4));  // [Walter2007, Eq 25]
    auto g1 = [&](double t) {                                      // [Walter2007, Eq 27]
      if (t == 0.0) return 1.0;
      const double x = 1.0 / (a * std::tan(t));
      return x >= 1.6 ? 1.0 : (3.535 * x + 2.181 * x * x) / (1.0 + 2.276 * x + 2.577 * x * x);
    };
    g1i = g1(ti);
    g1o = g1(to);
  } else {
    d = a2 / (kPi * std::pow(cos_h, 4) * std::pow(a2 + tan2_h, 2));  // [Walter2007, Eq 33], GGX D
    auto g1 = [&](double t) { return 2.0 / (1.0 + std::sqrt(1.0 + a2 * tan2(t))); };  // Eq 34
    g1i = g1(ti);
    g1o = g1(to);
  }
  const double fr = m.unit_fresnel ? 1.0 : fresnel_moeller(cd, m.eta[c], m.k[c]);
  return f + m.weight * m.specular[c] * fr * d * g1i * g1o / (4.0 * ci * co);
}

struct Exported {
  Element scene;
  std::vector<std::string> comments;
  double reported_error = -1.0;
};

Exported export_model(const nlohmann::json& description, const std::string& scene = "sphere",
                      const std::string& light = "studio") {
  const auto model = brdf::make_model(description, "test");
  const auto fit = fit_mitsuba_standin(*model, Eigen::MatrixXd::Identity(3, 3), 8192, 7);
  MitsubaSceneOptions o;
  o.scene = scene;
  o.lighting.kind = light;
  o.width_px = 64;
  o.height_px = 48;
  o.file_stem = "x";
  o.colour_space = "camera channels";
  o.provenance = {
      {"software", "photogonio"}, {"version", "test"}, {"command", "photogonio export mitsuba --out a--b"}};
  const auto ms = mitsuba_scene(fit, o);
  XmlReader r(ms.xml);
  Exported e;
  e.scene = r.document();
  e.comments = r.comments;
  for (const auto& c : e.comments) {
    const std::string key = "|(f_mitsuba - f_model) cos cos| / |f_model cos cos| = ";
    const auto p = c.find(key);
    if (p != std::string::npos) e.reported_error = std::stod(c.substr(p + key.size()));
  }
  return e;
}

// The error Mitsuba's material (as read from the XML) has against the model on fresh pairs.
double fresh_error(const Mitsuba& m, const brdf::Model& model, std::uint64_t seed) {
  const auto pairs = comparison_pairs(60000, seed);
  Eigen::ArrayXXd f(static_cast<Eigen::Index>(pairs.dirs.size()), 3);
  model.eval(pairs.dirs, f);
  double num = 0.0, den = 0.0;
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    const double w = pairs.weight[i];
    if (w == 0.0) continue;
    const double ti = std::acos(pairs.dirs.lz[i]), pi = std::atan2(pairs.dirs.ly[i], pairs.dirs.lx[i]);
    const double to = std::acos(pairs.dirs.vz[i]), po = std::atan2(pairs.dirs.vy[i], pairs.dirs.vx[i]);
    for (std::size_t c = 0; c < 3; ++c) {
      const double d = mitsuba_f(m, ti, pi, to, po, c) - f(i, static_cast<Eigen::Index>(c));
      num += w * d * d;
      den += w * f(i, static_cast<Eigen::Index>(c)) * f(i, static_cast<Eigen::Index>(c));
    }
  }
  return std::sqrt(num / den);
}

TEST(MitsubaExport, XmlIsWellFormedAndUsesOnlyMitsubaPluginsAndParameters) {
  for (const auto& [scene, light] : std::vector<std::pair<std::string, std::string>>{
           {"sphere", "studio"}, {"object", "uniform"}, {"sphere", "point"}, {"sphere", "directional"}}) {
    const auto e = export_model(
        {{"model", "ggx"}, {"params", {{"kd", {0.1, 0.2, 0.3}}, {"f0", {0.04, 0.05, 0.06}}, {"alpha", 0.2}}}},
        scene, light);
    EXPECT_EQ(e.scene.tag, "scene");
    EXPECT_EQ(e.scene.attr.at("version"), "3.0.0");
    std::vector<std::string> problems;
    validate(e.scene, problems);
    EXPECT_TRUE(problems.empty()) << scene << "/" << light << ": " << problems.front();
    for (const char* tag : {"integrator", "sensor", "bsdf", "shape", "emitter"})
      EXPECT_NE(e.scene.child(tag), nullptr) << tag;
    const auto* sensor = e.scene.child("sensor");
    ASSERT_NE(sensor, nullptr);
    ASSERT_NE(sensor->child("film"), nullptr);
    EXPECT_EQ(sensor->child("film")->child("integer", "width")->attr.at("value"), "64");
    EXPECT_EQ(e.scene.child("shape")->attr.at("type"), scene == "sphere" ? "sphere" : "ply");
    const auto* ref = e.scene.child("shape")->child("ref");
    ASSERT_NE(ref, nullptr);
    EXPECT_EQ(ref->attr.at("id"), e.scene.child("bsdf")->attr.at("id"));  // the shape uses the material
    const std::map<std::string, std::string> emitter{
        {"studio", "envmap"}, {"uniform", "constant"}, {"point", "point"}, {"directional", "directional"}};
    EXPECT_EQ(e.scene.child("emitter")->attr.at("type"), emitter.at(light));
    // The provenance is in a comment, its double hyphens broken up.
    bool provenance = false;
    for (const auto& c : e.comments)
      provenance = provenance || c.find("export mitsuba - -out a- -b") != std::string::npos;
    EXPECT_TRUE(provenance);
  }
}

TEST(MitsubaExport, LambertMapsExactlyOntoDiffuse) {
  const nlohmann::json d{{"model", "lambert"}, {"params", {{"kd", {0.2, 0.5, 0.7}}}}};
  const auto e = export_model(d);
  const auto* bsdf = e.scene.child("bsdf");
  ASSERT_NE(bsdf, nullptr);
  EXPECT_EQ(bsdf->attr.at("type"), "diffuse");
  const auto refl = rgb_param(*bsdf, "reflectance");
  ASSERT_EQ(refl.size(), 3u);
  EXPECT_DOUBLE_EQ(e.reported_error, 0.0);
  const auto model = brdf::make_model(d, "test");
  const Mitsuba m = read_material(e.scene);
  for (const auto& [ti, pi, to, po] : std::vector<std::array<double, 4>>{
           {0.1, 0.0, 0.2, 3.0}, {1.2, 1.0, 0.3, -2.0}, {0.7, 2.0, 1.5, 0.5}}) {
    const Eigen::Vector3d l(std::sin(ti) * std::cos(pi), std::sin(ti) * std::sin(pi), std::cos(ti));
    const Eigen::Vector3d v(std::sin(to) * std::cos(po), std::sin(to) * std::sin(po), std::cos(to));
    const auto f = model->eval_one(l, v);
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_NEAR(kPi * f[static_cast<Eigen::Index>(c)], refl[c], 1e-12);  // Mitsuba diffuse: f = ρ/π
      EXPECT_NEAR(mitsuba_f(m, ti, pi, to, po, c), f[static_cast<Eigen::Index>(c)], 1e-12);
    }
  }
}

TEST(MitsubaExport, ReportedErrorIsWhatMitsubasBsdfAchievesOnFreshDirections) {
  struct Case {
    nlohmann::json model;
    std::string bsdf_type, distribution;
    bool unit_fresnel;
    double max_error;
  };
  const std::vector<Case> cases{
      {{{"model", "ggx"}, {"params", {{"kd", {0, 0, 0}}, {"f0", {0.9, 0.7, 0.4}}, {"alpha", 0.25}}}},
       "roughconductor",
       "ggx",
       false,
       0.08},
      {{{"model", "ggx"}, {"params", {{"kd", {0.1, 0.2, 0.3}}, {"f0", {0.04, 0.04, 0.04}}, {"alpha", 0.15}}}},
       "blendbsdf",
       "ggx",
       false,
       0.08},
      {{{"model", "cook-torrance"},
        {"params", {{"kd", {0.2, 0.1, 0.05}}, {"ks", {0.3, 0.3, 0.3}}, {"m", 0.2}, {"eta", 1.6}}}},
       "blendbsdf",
       "beckmann",
       false,
       0.25},
      {{{"model", "ward"},
        {"params", {{"kd", {0.1, 0.3, 0.2}}, {"ks", {0.08, 0.08, 0.08}}, {"alpha", 0.12}}}},
       "blendbsdf",
       "beckmann",
       true,
       0.3},
      {{{"model", "blinn-phong"}, {"params", {{"kd", {0.3, 0.2, 0.1}}, {"ks", {0.2, 0.2, 0.2}}, {"n", 80}}}},
       "blendbsdf",
       "",
       true,
       0.5},
  };
  for (const auto& k : cases) {
    SCOPED_TRACE(k.model.dump());
    const auto e = export_model(k.model);
    std::vector<std::string> problems;
    validate(e.scene, problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    const auto* bsdf = e.scene.child("bsdf");
    ASSERT_NE(bsdf, nullptr);
    EXPECT_EQ(bsdf->attr.at("type"), k.bsdf_type);
    const Mitsuba m = read_material(e.scene);
    if (!k.distribution.empty()) {
      EXPECT_EQ(m.distribution, k.distribution);
    }
    EXPECT_EQ(m.unit_fresnel, k.unit_fresnel);
    if (m.weight > 0.0 && m.weight < 1.0) {
      double d_max = 0.0, s_max = 0.0;
      for (double x : m.reflectance) d_max = std::max(d_max, (1.0 - m.weight) * x);
      for (double x : m.specular) s_max = std::max(s_max, m.weight * x);
      for (double x : m.reflectance) EXPECT_LE(x, 1.0 + 1e-9);
      if (d_max + s_max <= 1.0) {
        for (double x : m.specular) EXPECT_LE(x, 1.0 + 1e-9);
      }
    }
    ASSERT_GE(e.reported_error, 0.0);
    EXPECT_LT(e.reported_error, k.max_error);
    const auto model = brdf::make_model(k.model, "test");
    const double fresh = fresh_error(m, *model, 12345);
    // Monte Carlo estimates on independent direction sets; the XML carries 9 digits.
    EXPECT_NEAR(fresh, e.reported_error, 0.1 * e.reported_error + 0.002);
  }
}

TEST(MitsubaExport, GgxModelAndMitsubaGgxConductorDifferOnlyInMaskingAndFresnel) {
  // The direct mapping (α of the model, specular_reflectance 1, η from f0, k = 0) before any
  // fitting: Mitsuba's roughconductor / the model's GGX = [G₁(l) G₁(v) F_exact] / [G₂ F_Schlick]
  // with the height-correlated G₂ = 1/(1 + Λ(l) + Λ(v)) [Heitz2014, Eq 99], Λ(θ) = (−1 +
  // √(1 + α² tan²θ))/2 [Heitz2014, Eq 86] and G₁ = 1/(1 + Λ); equal at normal incidence.
  const double alpha = 0.3, f0 = 0.5;
  const auto model =
      brdf::make_model({{"model", "ggx"}, {"params", {{"kd", 0.0}, {"f0", f0}, {"alpha", alpha}}}}, "test");
  Mitsuba m;
  m.weight = 1.0;
  m.has_conductor = true;
  m.distribution = "ggx";
  m.alpha = alpha;
  m.unit_fresnel = false;
  m.specular = {1, 1, 1};
  const double eta = (1.0 + std::sqrt(f0)) / (1.0 - std::sqrt(f0));
  m.eta = {eta, eta, eta};
  m.k = {0, 0, 0};
  auto lambda = [&](double t) {
    return 0.5 * (-1.0 + std::sqrt(1.0 + alpha * alpha * std::tan(t) * std::tan(t)));
  };
  for (const auto& [ti, pi, to, po] : std::vector<std::array<double, 4>>{
           {0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 1.0, kPi}, {0.4, 0.3, 1.2, 2.5}, {1.3, 1.0, 0.2, -1.5}}) {
    const Eigen::Vector3d l(std::sin(ti) * std::cos(pi), std::sin(ti) * std::sin(pi), std::cos(ti));
    const Eigen::Vector3d v(std::sin(to) * std::cos(po), std::sin(to) * std::sin(po), std::cos(to));
    const double f_model = model->eval_one(l, v)[0];
    const double c = v.dot((l + v).normalized());
    const double schlick = f0 + (1.0 - f0) * std::pow(1.0 - c, 5);
    const double li = lambda(ti), lo = lambda(to);
    const double ratio = (1.0 / ((1.0 + li) * (1.0 + lo))) * fresnel_moeller(c, eta, 0.0) /
                         ((1.0 / (1.0 + li + lo)) * schlick);
    EXPECT_NEAR(mitsuba_f(m, ti, pi, to, po, 0), ratio * f_model, 1e-12 * f_model) << ti << " " << to;
    if (ti == 0.0 && to == 0.0) {
      EXPECT_NEAR(mitsuba_f(m, ti, pi, to, po, 0), f_model, 1e-12 * f_model);
    }
  }
}

TEST(MitsubaExport, GgxConductorFresnelMatchesF0AtNormalIncidence) {
  const auto e = export_model(
      {{"model", "ggx"}, {"params", {{"kd", {0, 0, 0}}, {"f0", {0.9, 0.5, 0.04}}, {"alpha", 0.3}}}});
  const Mitsuba m = read_material(e.scene);
  ASSERT_FALSE(m.unit_fresnel);
  const std::vector<double> f0{0.9, 0.5, 0.04};
  for (std::size_t c = 0; c < 3; ++c) {
    // Physical: n, k >= 0 and F0 = ((n-1)² + k²)/((n+1)² + k²) <= 1 as the model's.
    EXPECT_NEAR(fresnel_moeller(1.0, m.eta[c], m.k[c]), f0[c], 1e-7);
    EXPECT_GE(m.eta[c], 0.0);
    EXPECT_GE(m.k[c], 0.0);
  }
  // A dielectric with F0 = 0.9 would need n = 38: the stand-in absorbs (k > 0) instead.
  EXPECT_GT(m.k[0], 0.5);
  EXPECT_LT(m.eta[0], (1.0 + std::sqrt(0.9)) / (1.0 - std::sqrt(0.9)) / 10.0);
}

TEST(MitsubaExport, ConductorNearestSchlickIsNearerSchlicksCurveThanTheDielectricOfTheSameF0) {
  for (double f0 : {0.04, 0.3, 0.6, 0.9, 0.97}) {
    const ConductorIndex c = conductor_nearest_schlick(f0);
    EXPECT_NEAR(fresnel_moeller(1.0, c.eta, c.k), f0, 1e-9) << f0;
    EXPECT_GE(c.eta, 0.0);
    EXPECT_GE(c.k, 0.0);
    const double dielectric = (1.0 + std::sqrt(f0)) / (1.0 - std::sqrt(f0));
    double d_conductor = 0.0, d_dielectric = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const double cos_t = (i + 0.5) / 1000.0;
      const double schlick = f0 + (1.0 - f0) * std::pow(1.0 - cos_t, 5);
      d_conductor += cos_t * std::pow(fresnel_moeller(cos_t, c.eta, c.k) - schlick, 2);
      d_dielectric += cos_t * std::pow(fresnel_moeller(cos_t, dielectric, 0.0) - schlick, 2);
    }
    EXPECT_LE(d_conductor, d_dielectric * (1.0 + 1e-6)) << f0;
  }
}

TEST(MitsubaExport, ConductorFresnelAgreesWithMoellersForm) {
  for (const auto& [eta, k] :
       std::vector<std::pair<double, double>>{{1.5, 0.0}, {0.2, 3.9}, {1.1, 2.3}, {2.9, 0.5}})
    for (double c : {1.0, 0.9, 0.5, 0.2, 0.01})
      EXPECT_NEAR(fresnel_conductor(c, eta, k), fresnel_moeller(c, eta, k), 1e-12)
          << eta << " " << k << " " << c;
  // Mitsuba's material "none" (η = 0, k = 1) reflects everything.
  for (double c : {1.0, 0.5, 0.05}) EXPECT_NEAR(fresnel_conductor(c, 0.0, 1.0), 1.0, 1e-12);
}

TEST(MitsubaExport, BeckmannMaskingApproximationIsWithinWaltersBound) {
  // [Walter2007, Eq 27] vs the exact Smith G₁ = 2 / (1 + erf(a) + exp(−a²)/(a√π))
  // [Walter2007, Eq 26].
  for (double a = 0.05; a < 1.6; a += 0.01) {
    const double exact = 2.0 / (1.0 + std::erf(a) + std::exp(-a * a) / (a * std::sqrt(kPi)));
    const double alpha = 0.3, tan_t = 1.0 / (a * alpha), t = std::atan(tan_t);
    const Eigen::Vector3d w(std::sin(t), 0, std::cos(t));
    EXPECT_NEAR(microfacet_g1(MicrofacetDistribution::beckmann, alpha, w, Eigen::Vector3d::UnitZ()), exact,
                0.0035 * exact + 1e-4)
        << a;
  }
}

TEST(MitsubaExport, PlyHoldsTheTestObject) {
  const auto mesh = make_test_object();
  const auto ply = ply_binary(mesh);
  const auto end = ply.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  const std::string header = ply.substr(0, end);
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_NE(header.find("element vertex " + std::to_string(mesh.positions.size())), std::string::npos);
  EXPECT_NE(header.find("element face " + std::to_string(mesh.triangle_count())), std::string::npos);
  EXPECT_EQ(ply.size(), end + 11 + mesh.positions.size() * 24 + mesh.triangle_count() * 13);
  float x0;
  std::memcpy(&x0, ply.data() + end + 11, 4);
  EXPECT_FLOAT_EQ(x0, static_cast<float>(mesh.positions[0].x()));
  const std::size_t last_face = ply.size() - 13;
  EXPECT_EQ(ply[last_face], 3);
  std::uint32_t i2;
  std::memcpy(&i2, ply.data() + last_face + 9, 4);
  EXPECT_EQ(i2, mesh.indices.back());
}

TEST(MitsubaExport, RefusesWhatItCannotExport) {
  const auto model = brdf::make_model({{"model", "lambert"}, {"params", {{"kd", 0.5}}}}, "test");
  const auto fit = fit_mitsuba_standin(*model, Eigen::MatrixXd::Identity(3, 3), 512, 1);
  MitsubaSceneOptions o;
  o.scene = "cylinder";
  EXPECT_THROW(mitsuba_scene(fit, o), InputError);
  o.scene = "sphere";
  o.lighting.kind = "setup";
  EXPECT_THROW(mitsuba_scene(fit, o), InputError);
  EXPECT_EQ(xml_comment_text("a--b---c-"), "a- -b- - -c- ");
}

}  // namespace
}  // namespace photogonio::render
