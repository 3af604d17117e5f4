#include "photogonio/render/blender_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/core/units.h"
#include "photogonio/render/comparison.h"
#include "photogonio/render/image_output.h"
#include "photogonio/render/mitsuba_export.h"
#include "photogonio/render/number_text.h"

namespace photogonio::render {

double cycles_roughness(double alpha) { return std::sqrt(std::max(0.0, alpha)); }

StandInFit fit_blender_standin(const brdf::Model& model, const Eigen::MatrixXd& to_output, std::size_t pairs,
                               std::uint64_t seed) {
  StandInFit fit =
      fit_unit_fresnel_standin(model, to_output, pairs, seed, MicrofacetDistribution::ggx, /*alpha_max=*/1.0);
  if (!fit.exact)
    fit.mapping =
        "Cycles Diffuse BSDF (roughness 0) + Glossy BSDF (GGX, roughness = sqrt(alpha)), colours and "
        "alpha fitted by weighted least squares on the hemisphere";
  return fit;
}

namespace {

class StandInReflectance final : public Reflectance {
 public:
  StandInReflectance(MitsubaStandIn s, std::vector<std::string> channels)
      : s_(std::move(s)), channels_(std::move(channels)) {}
  const std::vector<std::string>& channels() const override { return channels_; }
  void eval(const Eigen::Vector3d& l, const Eigen::Vector3d& v, double* f_out) const override {
    for (std::size_t c = 0; c < channels_.size(); ++c) f_out[c] = s_.eval(l, v, c);
  }
  std::string description() const override { return "Blender stand-in"; }

 private:
  MitsubaStandIn s_;
  std::vector<std::string> channels_;
};

std::vector<std::string> output_channel_names(const ColourTransform& t) {
  if (t.mode == ColourMode::camera) return t.channels;
  return {"R", "G", "B"};
}

}  // namespace

std::shared_ptr<const Reflectance> standin_reflectance(const MitsubaStandIn& s,
                                                       std::vector<std::string> channel_names) {
  return std::make_shared<StandInReflectance>(s, std::move(channel_names));
}

ColourTransform output_space_transform(const ColourTransform& t) {
  if (t.mode == ColourMode::camera) return t;
  ColourTransform o = t;
  o.channels = {"R", "G", "B"};
  o.to_xyz = linear_srgb_to_xyz();
  o.to_output = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::Vector3d w = o.to_xyz * Eigen::Vector3d::Ones();
  o.white_xyz = {w.x(), w.y(), w.z()};
  return o;
}

SceneError standin_scene_error(std::shared_ptr<const brdf::Model> model, const StandInFit& fit,
                               const ColourTransform& colour,
                               const std::function<Scene(std::shared_ptr<const Reflectance>)>& make_scene_for,
                               const RenderOptions& options) {
  const std::string name = model->name();
  const Scene model_scene = make_scene_for(std::make_shared<ModelReflectance>(std::move(model), name));
  const Scene standin_scene = make_scene_for(standin_reflectance(fit.standin, output_channel_names(colour)));
  RenderImage a = render(model_scene, options);
  const RenderImage b = render(standin_scene, options);
  // The model's image in output channels.
  a.radiance = to_output_space(a, colour);
  a.channels = colour.output_channels();
  const ColourTransform out = output_space_transform(colour);
  const DeltaEImage d = delta_e_image(a, b, out, model_scene.white_radiance());
  SceneError e;
  e.delta_e00_mean = d.mean;
  e.delta_e00_p95 = d.p95;
  e.width = a.width;
  e.height = a.height;
  e.spp = options.samples_per_pixel;
  e.bounces = options.max_bounces;
  return e;
}

namespace {

Eigen::Vector3d to_blender(const Eigen::Vector3d& p) { return {p.x(), -p.z(), p.y()}; }

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Three output values (a grey one repeated).
nlohmann::json rgb(const std::vector<double>& v) {
  if (v.size() == 1) return {v[0], v[0], v[0]};
  if (v.size() != 3)
    throw InputError("--colour", 0, "", "Blender needs 1 or 3 output channels; use --colour srgb");
  return {v[0], v[1], v[2]};
}

std::vector<double> output_of(const ColourTransform& t, const std::vector<double>& model_channels) {
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(
      model_channels.data(), static_cast<Eigen::Index>(model_channels.size()));
  const Eigen::VectorXd o = t.to_output * c;
  return {o.data(), o.data() + o.size()};
}

// A 4 × 4 world matrix (rows) with the given axes and translation.
nlohmann::json matrix(const Eigen::Vector3d& x, const Eigen::Vector3d& y, const Eigen::Vector3d& z,
                      const Eigen::Vector3d& t) {
  nlohmann::json m = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) m.push_back({x[r], y[r], z[r], t[r]});
  m.push_back({0, 0, 0, 1});
  return m;
}

// Colour normalised to max 1 and the factor taken out.
std::pair<nlohmann::json, double> colour_and_scale(const std::vector<double>& v) {
  const nlohmann::json c = rgb(v);
  double mx = 0.0;
  for (const auto& x : c) mx = std::max(mx, x.get<double>());
  if (!(mx > 0.0)) return {nlohmann::json{1.0, 1.0, 1.0}, 0.0};
  return {nlohmann::json{c[0].get<double>() / mx, c[1].get<double>() / mx, c[2].get<double>() / mx}, mx};
}

const char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
std::string base64(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto b0 = static_cast<unsigned char>(bytes[i]);
    const auto b1 = i + 1 < bytes.size() ? static_cast<unsigned char>(bytes[i + 1]) : 0u;
    const auto b2 = i + 2 < bytes.size() ? static_cast<unsigned char>(bytes[i + 2]) : 0u;
    const unsigned v = (b0 << 16) | (b1 << 8) | b2;
    out += kBase64[(v >> 18) & 63];
    out += kBase64[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kBase64[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kBase64[v & 63] : '=';
  }
  return out;
}

template <class T>
void append_le(std::string& out, T value) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));  // x86-64 and every target of this build are little-endian
  out.append(b, sizeof(T));
}

nlohmann::json mesh_json(const TriangleMesh& mesh, int material) {
  std::string pos, nor, idx;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector3d p = to_blender(mesh.positions[i]), n = to_blender(mesh.normals[i]);
    for (int k = 0; k < 3; ++k) {
      append_le(pos, static_cast<float>(p[k]));
      append_le(nor, static_cast<float>(n[k]));
    }
  }
  for (auto i : mesh.indices) append_le(idx, static_cast<std::uint32_t>(i));
  return {{"kind", "mesh"},
          {"material", material},
          {"positions_f32", base64(pos)},
          {"normals_f32", base64(nor)},
          {"triangles_u32", base64(idx)}};
}

// The cylinder's bands as Blender cylinder segments [z_min, z_max) with one material each.
nlohmann::json cylinder_json(const Cylinder& c) {
  std::set<double> edges{-c.half_height(), c.half_height()};
  for (const auto& b : c.bands()) {
    edges.insert(std::clamp(b.y_min, -c.half_height(), c.half_height()));
    edges.insert(std::clamp(b.y_max, -c.half_height(), c.half_height()));
  }
  nlohmann::json out = nlohmann::json::array();
  const std::vector<double> e(edges.begin(), edges.end());
  for (std::size_t i = 0; i + 1 < e.size(); ++i) {
    const double mid = 0.5 * (e[i] + e[i + 1]);
    int material = c.base_material();
    for (const auto& b : c.bands())
      if (mid >= b.y_min && mid < b.y_max) material = b.material;
    out.push_back({{"kind", "cylinder"},
                   {"radius", c.radius()},
                   {"z_min", e[i]},
                   {"z_max", e[i + 1]},
                   {"material", material}});
  }
  return out;
}

// The environment resampled to Cycles' equirectangular layout: column u ↔ atan2(d_y, d_x) =
// π(1 − 2u), row r (from the top) ↔ θ = acos(d_z) = π (r + ½)/h, in Blender's frame.
std::string environment_exr(const Environment& env, const ColourTransform& t, std::string& ext) {
  const int w = env.width(), h = env.height();
  std::vector<float> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  std::vector<double> rad(static_cast<std::size_t>(env.channels()));
  for (int r = 0; r < h; ++r) {
    const double theta = kPi * (r + 0.5) / h;
    for (int c = 0; c < w; ++c) {
      const double phi = kPi * (1.0 - 2.0 * (c + 0.5) / w);
      const Eigen::Vector3d b(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      const Eigen::Vector3d d(b.x(), b.z(), -b.y());  // Blender → photogonio
      env.radiance(d, rad.data());
      const auto o = output_of(t, rad);
      for (int k = 0; k < 3; ++k)
        px[(static_cast<std::size_t>(r) * static_cast<std::size_t>(w) + static_cast<std::size_t>(c)) * 3 +
           static_cast<std::size_t>(k)] = static_cast<float>(o[std::min<std::size_t>(k, o.size() - 1)]);
    }
  }
  return encode_linear(w, h, 3, px, ext);
}

nlohmann::json material_json(const Reflectance& m, const std::string& role, const ColourTransform& t) {
  const auto* lambert = dynamic_cast<const LambertReflectance*>(&m);
  if (!lambert)
    throw InputError("--scene", 0, "", "Blender export: the scene's '" + role + "' is not Lambertian");
  std::vector<double> albedo(m.channel_count());
  for (std::size_t c = 0; c < albedo.size(); ++c) albedo[c] = lambert->albedo(c);
  return {{"name", role}, {"diffuse", rgb(output_of(t, albedo))}, {"glossy", {0, 0, 0}}, {"roughness", 0.0}};
}

// The part of the script that does the work (the data above it are generated).
constexpr const char* kScriptBody = R"PY(

def _args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="blender -b -P " + os.path.basename(__file__) + " --",
                                description="Builds the photogonio scene; optionally renders or saves it.")
    p.add_argument("--render", metavar="OUT.png|OUT.exr", help="render with Cycles and write the image")
    p.add_argument("--samples", type=int, help="samples per pixel (default: the export's)")
    p.add_argument("--threads", type=int, default=0, help="CPU threads (0: all)")
    p.add_argument("--save", metavar="SCENE.blend", help="save the scene as a .blend file")
    return p.parse_args(argv)


def _colour(c):
    return (float(c[0]), float(c[1]), float(c[2]), 1.0)


def _material(spec):
    m = bpy.data.materials.new(spec["name"])
    m.use_nodes = True
    nt = m.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    shaders = []
    if any(x > 0 for x in spec["diffuse"]) or not any(x > 0 for x in spec["glossy"]):
        d = nt.nodes.new("ShaderNodeBsdfDiffuse")
        d.inputs["Color"].default_value = _colour(spec["diffuse"])
        d.inputs["Roughness"].default_value = 0.0  # Lambert (not Oren-Nayar)
        shaders.append(d)
    if any(x > 0 for x in spec["glossy"]):
        g = nt.nodes.new("ShaderNodeBsdfGlossy")
        g.distribution = "GGX"  # single-scattering GGX: alpha = roughness^2, separable Smith G
        g.inputs["Color"].default_value = _colour(spec["glossy"])
        g.inputs["Roughness"].default_value = spec["roughness"]
        shaders.append(g)
    if len(shaders) == 2:
        add = nt.nodes.new("ShaderNodeAddShader")
        nt.links.new(shaders[0].outputs[0], add.inputs[0])
        nt.links.new(shaders[1].outputs[0], add.inputs[1])
        nt.links.new(add.outputs[0], out.inputs["Surface"])
    else:
        nt.links.new(shaders[0].outputs[0], out.inputs["Surface"])
    return m


def _link(obj):
    bpy.context.scene.collection.objects.link(obj)
    return obj


def _mesh_object(name, verts, normals, tris, material):
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(verts) // 3)
    me.vertices.foreach_set("co", verts)
    n_tri = len(tris) // 3
    me.loops.add(len(tris))
    me.loops.foreach_set("vertex_index", tris)
    me.polygons.add(n_tri)
    me.polygons.foreach_set("loop_start", range(0, 3 * n_tri, 3))
    me.polygons.foreach_set("loop_total", [3] * n_tri)
    me.polygons.foreach_set("use_smooth", [True] * n_tri)
    me.update()
    me.validate()
    if normals is not None:
        me.use_auto_smooth = True
        me.normals_split_custom_set_from_vertices(
            [tuple(normals[3 * i:3 * i + 3]) for i in range(len(normals) // 3)])
    me.materials.append(material)
    return _link(bpy.data.objects.new(name, me))


def _shape(spec, materials, i):
    mat = materials[spec["material"]]
    if spec["kind"] == "mesh":
        def arr(code, key):
            a = array.array(code)
            a.frombytes(base64.b64decode(spec[key]))
            return a
        return _mesh_object("shape%d" % i, arr("f", "positions_f32"), arr("f", "normals_f32"),
                            arr("I", "triangles_u32"), mat)
    if spec["kind"] == "sphere":
        bpy.ops.mesh.primitive_uv_sphere_add(segments=256, ring_count=128, radius=spec["radius"],
                                             location=spec["centre"])
    else:  # an open cylinder segment around Blender's Z axis
        depth = spec["z_max"] - spec["z_min"]
        bpy.ops.mesh.primitive_cylinder_add(vertices=512, radius=spec["radius"], depth=depth,
                                            end_fill_type="NOTHING",
                                            location=(0.0, 0.0, 0.5 * (spec["z_min"] + spec["z_max"])))
    obj = bpy.context.active_object
    obj.name = "shape%d" % i
    bpy.ops.object.shade_smooth()
    obj.data.materials.append(mat)
    return obj


def _world(spec):
    world = bpy.data.worlds.new("photogonio world")
    bpy.context.scene.world = world
    world.use_nodes = True
    nt = world.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputWorld")
    bg = nt.nodes.new("ShaderNodeBackground")
    nt.links.new(bg.outputs[0], out.inputs["Surface"])
    if spec["kind"] == "map":
        path = os.path.join(tempfile.mkdtemp(prefix="photogonio_"), "environment" + spec["extension"])
        with open(path, "wb") as f:
            f.write(base64.b64decode(spec["image"]))
        img = bpy.data.images.load(path)
        img.pack()
        for name in ("Linear", "Linear Rec.709", "Non-Color"):
            try:
                img.colorspace_settings.name = name
                break
            except TypeError:
                pass
        tex = nt.nodes.new("ShaderNodeTexEnvironment")
        tex.image = img
        tex.projection = "EQUIRECTANGULAR"
        tex.interpolation = "Closest"  # the map's own pixels, as photogonio looks them up
        nt.links.new(tex.outputs["Color"], bg.inputs["Color"])
        bg.inputs["Strength"].default_value = 1.0
    else:
        bg.inputs["Color"].default_value = _colour(spec["colour"])
        bg.inputs["Strength"].default_value = 1.0 if spec["kind"] == "uniform" else 0.0


def build():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    cy = sc.cycles
    cy.device = "CPU"
    cy.samples = SCENE["spp"]
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    b = SCENE["max_bounces"]
    cy.max_bounces = b
    cy.diffuse_bounces = b
    cy.glossy_bounces = b
    cy.transmission_bounces = 0
    cy.volume_bounces = 0
    cy.caustics_reflective = True
    cy.blur_glossy = 0.0
    cy.sample_clamp_direct = 0.0
    cy.sample_clamp_indirect = 0.0
    cy.light_sampling_threshold = 0.0
    cy.seed = SCENE["seed"]
    cy.pixel_filter_type = "BOX"  # photogonio's box filter over the pixel
    cy.filter_width = 1.0
    sc.render.film_transparent = not SCENE["background"]
    sc.render.resolution_x = SCENE["width"]
    sc.render.resolution_y = SCENE["height"]
    sc.render.resolution_percentage = 100
    sc.display_settings.display_device = "sRGB"
    sc.view_settings.view_transform = "Standard"  # the sRGB transfer function, no tone curve
    sc.view_settings.look = "None"
    sc.view_settings.exposure = SCENE["exposure_stops"]
    sc.view_settings.gamma = 1.0

    cam = SCENE["camera"]
    cd = bpy.data.cameras.new("camera")
    cd.type = "PERSP"
    cd.sensor_fit = cam["sensor_fit"]
    cd.sensor_width = cam["sensor_mm"]
    cd.sensor_height = cam["sensor_mm"]
    cd.lens = cam["lens_mm"]
    cd.shift_x = cam["shift_x"]
    cd.shift_y = cam["shift_y"]
    cd.clip_start = cam["clip_start"]
    cd.clip_end = cam["clip_end"]
    co = _link(bpy.data.objects.new("camera", cd))
    co.matrix_world = mathutils.Matrix(cam["matrix"])
    sc.camera = co

    _world(SCENE["world"])
    for i, l in enumerate(SCENE["point_lights"]):
        ld = bpy.data.lights.new("point%d" % i, "POINT")
        ld.energy = l["power_w"]  # Cycles: intensity = power / (4 pi)
        ld.color = l["colour"]
        ld.shadow_soft_size = 0.0  # a true point light
        _link(bpy.data.objects.new("point%d" % i, ld)).location = l["position"]
    for i, l in enumerate(SCENE["suns"]):
        ld = bpy.data.lights.new("sun%d" % i, "SUN")
        ld.energy = l["strength"]  # irradiance on a surface facing the sun
        ld.color = l["colour"]
        ld.angle = 0.0
        _link(bpy.data.objects.new("sun%d" % i, ld)).matrix_world = mathutils.Matrix(l["matrix"])

    materials = [_material(m) for m in SCENE["materials"]]
    for i, s in enumerate(SCENE["shapes"]):
        _shape(s, materials, i)
    print("photogonio: stand-in %s; relative error %.4g %%; scene mean dE00 %.4g"
          % (STANDIN["mapping"], 100.0 * ERROR["relative_l2"], ERROR["scene_delta_e00_mean"]))


def render(path, samples, threads):
    sc = bpy.context.scene
    if samples:
        sc.cycles.samples = samples
    if threads:
        sc.render.threads_mode = "FIXED"
        sc.render.threads = threads
    s = sc.render.image_settings
    if path.lower().endswith(".exr"):
        s.file_format = "OPEN_EXR"
        s.color_depth = "32"
        s.exr_codec = "ZIP"
        s.color_mode = "RGBA"
    else:
        s.file_format = "PNG"
        s.color_depth = "8"
        s.color_mode = "RGB" if SCENE["background"] else "RGBA"
    sc.render.filepath = os.path.abspath(path)
    bpy.ops.render.render(write_still=True)


if __name__ == "__main__":
    args = _args()
    build()
    if args.save:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.save))
    if args.render:
        render(args.render, args.samples, args.threads)
)PY";

}  // namespace

std::string blender_script(const StandInFit& fit, const Scene& scene, const ColourTransform& colour,
                           const BlenderSceneOptions& o) {
  const auto& cam = scene.camera;
  const int w = cam.width_px, h = cam.height_px;
  const double long_side = std::max(w, h);
  const Eigen::Vector3d right = cam.forward.cross(cam.up);
  nlohmann::json camera{{"matrix", matrix(to_blender(right), to_blender(cam.up), to_blender(-cam.forward),
                                          to_blender(cam.position))},
                        {"sensor_fit", w >= h ? "HORIZONTAL" : "VERTICAL"},
                        {"sensor_mm", 36.0},
                        {"lens_mm", cam.focal_px * 36.0 / long_side},
                        // Blender's shift is in units of the longer side; its pixel centres sit at (c + ½).
                        {"shift_x", (0.5 * (w - 1) - cam.principal_x_px) / long_side},
                        {"shift_y", (cam.principal_y_px - 0.5 * (h - 1)) / long_side},
                        {"clip_start", 1e-3 * scene.scale},
                        {"clip_end", 1e4 * scene.scale}};

  nlohmann::json lights = nlohmann::json::array(), suns = nlohmann::json::array();
  for (const auto& l : scene.point_lights) {
    const auto [c, i] = colour_and_scale(output_of(colour, l.intensity));
    lights.push_back({{"position", vec(to_blender(l.position))}, {"colour", c}, {"power_w", 4.0 * kPi * i}});
  }
  for (const auto& l : scene.directional_lights) {
    const auto [c, e] = colour_and_scale(output_of(colour, l.irradiance));
    const Eigen::Vector3d z = to_blender(l.direction).normalized();
    Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
    if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();
    x.normalize();
    const Eigen::Vector3d y = z.cross(x);
    suns.push_back({{"matrix", matrix(x, y, z, Eigen::Vector3d::Zero())}, {"colour", c}, {"strength", e}});
  }
  nlohmann::json world{{"kind", "none"}, {"colour", {0, 0, 0}}};
  if (scene.environment) {
    if (o.uniform_world) {
      std::vector<double> rad(static_cast<std::size_t>(scene.environment->channels()));
      scene.environment->radiance(Eigen::Vector3d::UnitY(), rad.data());
      world = {{"kind", "uniform"}, {"colour", rgb(output_of(colour, rad))}};
    } else {
      std::string ext;
      const std::string bytes = environment_exr(*scene.environment, colour, ext);
      world = {{"kind", "map"}, {"extension", ext}, {"image", base64(bytes)}};
    }
  }

  nlohmann::json materials = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    if (i == 0) {
      materials.push_back({{"name", "photogonio stand-in"},
                           {"diffuse", rgb(fit.standin.diffuse)},
                           {"glossy", rgb(fit.standin.specular)},
                           {"roughness", cycles_roughness(fit.standin.alpha)}});
    } else {
      materials.push_back(material_json(*scene.materials[i], scene.material_roles[i], colour));
    }
  }
  nlohmann::json shapes = nlohmann::json::array();
  for (const auto& s : scene.shapes) {
    if (const auto* sp = dynamic_cast<const Sphere*>(s.get())) {
      shapes.push_back({{"kind", "sphere"},
                        {"centre", vec(to_blender(sp->centre()))},
                        {"radius", sp->radius()},
                        {"material", sp->material()}});
    } else if (const auto* cy = dynamic_cast<const Cylinder*>(s.get())) {
      for (auto& seg : cylinder_json(*cy)) shapes.push_back(seg);
    } else if (const auto* me = dynamic_cast<const Mesh*>(s.get())) {
      shapes.push_back(mesh_json(me->mesh(), me->material()));
    } else {
      throw InputError("--scene", 0, "",
                       "Blender export: a shape of scene '" + scene.name + "' is not supported");
    }
  }

  const nlohmann::json data{{"name", scene.name},
                            {"width", w},
                            {"height", h},
                            {"spp", o.spp},
                            {"max_bounces", std::max(0, o.bounces - 1)},
                            {"seed", static_cast<int>(o.seed % 2147483648ULL)},
                            {"background", o.background},
                            {"exposure_stops", std::log2(o.exposure)},
                            {"camera", camera},
                            {"point_lights", lights},
                            {"suns", suns},
                            {"world", world},
                            {"materials", materials},
                            {"shapes", shapes}};
  const nlohmann::json standin{
      {"mapping", fit.mapping},         {"exact", fit.exact},
      {"diffuse", fit.standin.diffuse}, {"glossy", fit.standin.specular},
      {"alpha", fit.standin.alpha},     {"roughness", cycles_roughness(fit.standin.alpha)}};
  const auto& se = o.scene_error;
  const nlohmann::json error{
      {"relative_l2", fit.relative_error},
      {"scene_delta_e00_mean", se.delta_e00_mean},
      {"scene_delta_e00_p95", se.delta_e00_p95},
      {"scene_render",
       {{"width", se.width}, {"height", se.height}, {"spp", se.spp}, {"bounces", se.bounces}}}};

  std::ostringstream s;
  s << "# A Blender (3.4, Cycles) scene written by photogonio `export blender`.\n"
    << "#   blender -b -P THIS.py -- --render out.png   (or out.exr: linear, RGBA)\n"
    << "#   options after `--`: --samples N, --threads N, --save scene.blend\n"
    << "# Material: " << o.material_description << "\n"
    << "# Stand-in: " << fit.mapping << "\n"
    << "# Stand-in error: relative L2 error over all pairs of directions of f cos(theta_i) cos(theta_r) = "
    << text_9g(fit.relative_error) << " (" << text_9g(100.0 * fit.relative_error) << " %)"
    << (fit.exact ? "; exact mapping" : "") << ";\n"
    << "#   in this scene (photogonio's renders of the model and of the stand-in, " << se.width << " x "
    << se.height << " px, " << se.spp << " spp): mean CIEDE2000 " << text_9g(se.delta_e00_mean)
    << ", 95th percentile " << text_9g(se.delta_e00_p95) << ".\n"
    << "# Colour: the colours are " << o.colour_space << " (Blender's scene-linear Rec.709 primaries);\n"
    << "#   view transform Standard (the sRGB transfer), exposure log2(1 / the scene's white).\n"
    << "# Geometry: photogonio's (x, y, z) is Blender's (x, -z, y) (+Y up becomes +Z up).\n"
    << "# Provenance: " << o.provenance.dump() << "\n"
    << "import argparse\nimport array\nimport base64\nimport json\nimport os\nimport sys\nimport tempfile\n\n"
    << "import bpy\nimport mathutils\n\n"
    << "STANDIN = json.loads(r'''" << standin.dump() << "''')\n"
    << "ERROR = json.loads(r'''" << error.dump() << "''')\n"
    << "SCENE = json.loads(r'''" << data.dump() << "''')\n"
    << kScriptBody;
  return s.str();
}

}  // namespace photogonio::render
