#include "photogonio/render/mitsuba_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/number_text.h"
#include "photogonio/render/test_object.h"

namespace photogonio::render {
namespace {

std::string rgb_value(const std::vector<double>& v) {
  // One output channel (a grey model) is written as equal r, g, b.
  if (v.size() == 1) return text_9g(v[0]) + ", " + text_9g(v[0]) + ", " + text_9g(v[0]);
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text_9g(v[i]);
  return s;
}

std::string vec3(const Eigen::Vector3d& v) {
  return text_9g(v.x()) + ", " + text_9g(v.y()) + ", " + text_9g(v.z());
}

std::string pad(int n) { return std::string(static_cast<std::size_t>(std::max(0, n)), ' '); }

void append_u32(std::string& out, std::uint32_t x) {
  char b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<char>((x >> (8 * i)) & 0xff);
  out.append(b, 4);
}
void append_f32(std::string& out, float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  append_u32(out, x);
}

}  // namespace

std::string xml_comment_text(const std::string& s) {
  std::string out = s;
  for (auto p = out.find("--"); p != std::string::npos; p = out.find("--", p)) out.replace(p, 2, "- -");
  if (!out.empty() && out.back() == '-') out += ' ';
  return out;
}

BlendSplit blend_split(const MitsubaStandIn& s) {
  BlendSplit b;
  const double d_max = *std::max_element(s.diffuse.begin(), s.diffuse.end());
  const double s_max = *std::max_element(s.specular.begin(), s.specular.end());
  b.has_diffuse = d_max > 0.0;
  b.has_specular = s_max > 0.0;
  if (b.has_diffuse && b.has_specular) {
    // Both ≤ 1 when D_max + S_max ≤ 1; otherwise the diffuse reflectance is kept ≤ 1 and the
    // specular_reflectance (a factor on Mitsuba's Fresnel term) goes above 1.
    b.weight = d_max + s_max <= 1.0 ? s_max / (d_max + s_max) : 1.0 - d_max;
    if (!(b.weight > 0.0)) b.weight = s_max / (d_max + s_max);
    for (double d : s.diffuse) b.reflectance.push_back(d / (1.0 - b.weight));
    for (double x : s.specular) b.specular_reflectance.push_back(x / b.weight);
  } else if (b.has_specular) {
    b.weight = 1.0;
    b.specular_reflectance = s.specular;
  } else {
    b.has_diffuse = true;  // a black diffuse when there is nothing at all
    b.weight = 0.0;
    b.reflectance = s.diffuse;
  }
  return b;
}

std::string mitsuba_bsdf_xml(const MitsubaStandIn& s, const std::string& id, int indent) {
  const BlendSplit b = blend_split(s);
  std::ostringstream x;
  const std::string id_attr = id.empty() ? "" : " id=\"" + id + "\"";
  x << pad(indent) << "<!-- f = D/pi + S F D G1 G1/(4 cos cos): effective D = " << rgb_value(s.diffuse)
    << "; S = " << rgb_value(s.specular) << " -->\n";
  auto diffuse = [&](int in, const std::string& attr) {
    x << pad(in) << "<bsdf type=\"diffuse\"" << attr << ">\n"
      << pad(in + 2) << "<rgb name=\"reflectance\" value=\"" << rgb_value(b.reflectance) << "\"/>\n"
      << pad(in) << "</bsdf>\n";
  };
  auto conductor = [&](int in, const std::string& attr) {
    x << pad(in) << "<bsdf type=\"roughconductor\"" << attr << ">\n"
      << pad(in + 2) << "<string name=\"distribution\" value=\"" << distribution_name(s.distribution)
      << "\"/>\n"
      << pad(in + 2) << "<float name=\"alpha\" value=\"" << text_9g(s.alpha) << "\"/>\n";
    if (s.unit_fresnel) {
      x << pad(in + 2) << "<string name=\"material\" value=\"none\"/>\n";
    } else {
      x << pad(in + 2) << "<rgb name=\"eta\" value=\"" << rgb_value(s.eta) << "\"/>\n"
        << pad(in + 2) << "<rgb name=\"k\" value=\"" << rgb_value(s.k) << "\"/>\n";
    }
    x << pad(in + 2) << "<rgb name=\"specular_reflectance\" value=\"" << rgb_value(b.specular_reflectance)
      << "\"/>\n"
      << pad(in) << "</bsdf>\n";
  };
  if (b.has_diffuse && b.has_specular) {
    x << pad(indent) << "<bsdf type=\"blendbsdf\"" << id_attr << ">\n"
      << pad(indent + 2) << "<float name=\"weight\" value=\"" << text_9g(b.weight) << "\"/>\n";
    diffuse(indent + 2, "");    // first nested BSDF: weight 1 − w
    conductor(indent + 2, "");  // second: weight w
    x << pad(indent) << "</bsdf>\n";
  } else if (b.has_specular) {
    conductor(indent, id_attr);
  } else {
    diffuse(indent, id_attr);
  }
  return x.str();
}

std::string ply_binary(const TriangleMesh& mesh) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment photogonio test object\nelement vertex " +
                    std::to_string(mesh.positions.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float nx\nproperty float ny\nproperty float nz\nelement face " +
                    std::to_string(mesh.triangle_count()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + mesh.positions.size() * 24 + mesh.triangle_count() * 13);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) append_f32(out, static_cast<float>(mesh.positions[i][k]));
    for (int k = 0; k < 3; ++k) append_f32(out, static_cast<float>(mesh.normals[i][k]));
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    out.push_back(static_cast<char>(3));
    for (int k = 0; k < 3; ++k) append_u32(out, mesh.indices[3 * t + static_cast<std::size_t>(k)]);
  }
  return out;
}

MitsubaScene mitsuba_scene(const StandInFit& fit, const MitsubaSceneOptions& o) {
  if (o.scene != "sphere" && o.scene != "object")
    throw InputError(
        "--scene", 0, "",
        "Mitsuba export supports the scenes sphere and object (test-object), not '" + o.scene + "'");
  if (o.lighting.kind == "setup")
    throw InputError("--light", 0, "",
                     "the setup's light belongs to the cylinder scene, which is not exported");
  if (o.width_px < 1 || o.height_px < 1 || o.spp < 1 || o.bounces < 1)
    throw InputError("--width/--height/--spp/--bounces", 0, "", "must be positive");
  // The renderer's own scene (with a grey stand-in material) gives the camera and the lights.
  SceneOptions so;
  so.width_px = o.width_px;
  so.height_px = o.height_px;
  so.lighting = o.lighting;
  auto grey =
      std::make_shared<LambertReflectance>(std::vector<std::string>{"r", "g", "b"}, std::vector<double>{0.5});
  const Scene scene = make_scene(o.scene, grey, so);

  MitsubaScene out;
  std::ostringstream x;
  const double fov_y_deg =
      2.0 * std::atan(0.5 * scene.camera.height_px / scene.camera.focal_px) * 180.0 / kPi;
  const auto prov_field = [&](const char* key) {
    return o.provenance.is_object() && o.provenance.contains(key) && o.provenance[key].is_string()
               ? o.provenance[key].get<std::string>()
               : std::string();
  };
  x << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<!-- Written by photogonio " << xml_comment_text(prov_field("version")) << " for Mitsuba 3.\n"
    << "     Material: " << xml_comment_text(o.material_description) << "\n"
    << "     Stand-in: " << xml_comment_text(fit.mapping) << "\n"
    << "     Stand-in error: relative L2 error over all pairs of directions of f cos(theta_i) cos(theta_r),\n"
    << "     |(f_mitsuba - f_model) cos cos| / |f_model cos cos| = " << text_9g(fit.relative_error) << " ("
    << text_9g(100.0 * fit.relative_error) << " %)" << (fit.exact ? "; exact mapping" : "") << ".\n"
    << "     Colour: the rgb values are " << xml_comment_text(o.colour_space)
    << "; use an RGB variant (scalar_rgb, llvm_rgb) to render them as given.\n"
    << "     Geometry: world +Y up, camera on +Z as `photogonio render`; f_mitsuba is Mitsuba's\n"
    << "     blendbsdf = (1 - weight) diffuse + weight roughconductor.\n"
    << "     Provenance (JSON; every double hyphen written as '- -'): "
    << xml_comment_text(o.provenance.dump()) << "\n-->\n";
  x << "<scene version=\"3.0.0\">\n"
    << "  <integrator type=\"path\">\n"
    << "    <integer name=\"max_depth\" value=\"" << o.bounces + 1 << "\"/>\n"
    << "    <boolean name=\"hide_emitters\" value=\"" << (o.background ? "false" : "true") << "\"/>\n"
    << "  </integrator>\n";
  const Eigen::Vector3d target = scene.camera.position + scene.camera.forward;
  x << "  <sensor type=\"perspective\">\n"
    << "    <float name=\"fov\" value=\"" << text_9g(fov_y_deg) << "\"/>\n"
    << "    <string name=\"fov_axis\" value=\"y\"/>\n"
    << "    <transform name=\"to_world\">\n"
    << "      <lookat origin=\"" << vec3(scene.camera.position) << "\" target=\"" << vec3(target)
    << "\" up=\"" << vec3(scene.camera.up) << "\"/>\n"
    << "    </transform>\n"
    << "    <sampler type=\"independent\">\n"
    << "      <integer name=\"sample_count\" value=\"" << o.spp << "\"/>\n"
    << "      <integer name=\"seed\" value=\"" << (o.seed % 2147483648ULL) << "\"/>\n"
    << "    </sampler>\n"
    << "    <film type=\"hdrfilm\">\n"
    << "      <integer name=\"width\" value=\"" << o.width_px << "\"/>\n"
    << "      <integer name=\"height\" value=\"" << o.height_px << "\"/>\n"
    << "      <string name=\"pixel_format\" value=\"rgb\"/>\n"
    << "      <rfilter type=\"box\"/>\n"
    << "    </film>\n"
    << "  </sensor>\n";
  x << mitsuba_bsdf_xml(fit.standin, "material", 2);
  if (o.scene == "sphere") {
    x << "  <shape type=\"sphere\">\n"
      << "    <point name=\"center\" x=\"0\" y=\"0\" z=\"0\"/>\n"
      << "    <float name=\"radius\" value=\"1\"/>\n"
      << "    <ref id=\"material\"/>\n"
      << "  </shape>\n";
  } else {
    const std::string ply = o.file_stem + "_object.ply";
    out.files.push_back({ply, ply_binary(make_test_object())});
    x << "  <shape type=\"ply\">\n"
      << "    <string name=\"filename\" value=\"" << ply << "\"/>\n"
      << "    <ref id=\"material\"/>\n"
      << "  </shape>\n";
  }
  if (o.lighting.kind == "uniform") {
    x << "  <emitter type=\"constant\">\n"
      << "    <rgb name=\"radiance\" value=\"" << rgb_value({o.lighting.strength}) << "\"/>\n"
      << "  </emitter>\n";
  } else if (scene.environment) {
    // Resample the map to Mitsuba's envmap convention: column u ∈ [0, 1) ↔ φ = 2πu with
    // φ = atan2(d_x, −d_z), row v ↔ θ = πv, θ = acos(d_y) (Mitsuba 3 envmap.cpp, eval()).
    const Environment& env = *scene.environment;
    const int w = env.width(), h = env.height();
    std::vector<float> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
    std::vector<double> rad(static_cast<std::size_t>(env.channels()));
    for (int r = 0; r < h; ++r) {
      const double theta = kPi * (r + 0.5) / h;
      for (int c = 0; c < w; ++c) {
        const double phi = 2.0 * kPi * (c + 0.5) / w;
        const Eigen::Vector3d d(std::sin(theta) * std::sin(phi), std::cos(theta),
                                -std::sin(theta) * std::cos(phi));
        env.radiance(d, rad.data());
        for (int k = 0; k < 3; ++k)
          px[(static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)) * 3 +
             static_cast<std::size_t>(k)] =
              static_cast<float>(rad[static_cast<std::size_t>(std::min(k, env.channels() - 1))]);
      }
    }
    std::string ext;
    std::string bytes = encode_linear(w, h, 3, px, ext);
    const std::string map = o.file_stem + "_envmap" + ext;
    out.files.push_back({map, std::move(bytes)});
    x << "  <!-- " << xml_comment_text(env.description()) << ", resampled to Mitsuba's lat-long layout -->\n"
      << "  <emitter type=\"envmap\">\n"
      << "    <string name=\"filename\" value=\"" << map << "\"/>\n"
      << "    <float name=\"scale\" value=\"1\"/>\n"
      << "  </emitter>\n";
  }
  for (const auto& l : scene.point_lights) {
    x << "  <emitter type=\"point\">\n"
      << "    <point name=\"position\" x=\"" << text_9g(l.position.x()) << "\" y=\""
      << text_9g(l.position.y()) << "\" z=\"" << text_9g(l.position.z()) << "\"/>\n"
      << "    <rgb name=\"intensity\" value=\"" << rgb_value(l.intensity) << "\"/>\n"
      << "  </emitter>\n";
  }
  for (const auto& l : scene.directional_lights) {
    const Eigen::Vector3d travel = -l.direction;  // Mitsuba: the direction the light travels in
    x << "  <emitter type=\"directional\">\n"
      << "    <vector name=\"direction\" x=\"" << text_9g(travel.x()) << "\" y=\"" << text_9g(travel.y())
      << "\" z=\"" << text_9g(travel.z()) << "\"/>\n"
      << "    <rgb name=\"irradiance\" value=\"" << rgb_value(l.irradiance) << "\"/>\n"
      << "  </emitter>\n";
  }
  x << "</scene>\n";
  out.xml = x.str();
  return out;
}

}  // namespace photogonio::render
