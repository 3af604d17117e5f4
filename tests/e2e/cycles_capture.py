"""A capture of the cylinder setup rendered by Blender's Cycles, for the capture tests.

Run as  blender -b --factory-startup -P cycles_capture.py -- SCENE.json OUT_DIR

SCENE.json holds the setup (as photogonio's setup.toml: cylinder radius_mm; camera distance_mm,
focal_px, width_px, height_px, principal_x_px, principal_y_px, yaw_deg, pitch_deg, roll_deg; the
lights with id, theta_deg, distance_mm, elevation_deg), the sample's BSDF (diffuse colour, glossy
colour and roughness), the reference white's colour, the light's power, samples per pixel and
the cylinder's segment count. For every light it writes OUT_DIR/<id>.exr, a float RGB EXR.

The scene, in photogonio's world frame (origin on the cylinder axis at the camera's height, +Y up
the axis, +Z towards the camera; mm, scaled to metres for Blender, whose frame is (x, -z, y)):
 - a smooth-shaded cylinder of radius R (its normals interpolated across the segments), the
   sample band above y = 0 and the diffuse-white band below it, no caps;
 - a point light of radius 0 at d_L (sin t cos e, sin e, cos t cos e);
 - a pinhole camera at (0, 0, d_C) with the setup's rotation (camera x = +X, y = -Y, z = -Z, then
   roll, pitch and yaw as photogonio's camera model applies them), its focal length in pixels as
   Blender's lens over a 36 mm sensor and its principal point as lens shift;
 - direct light only (no bounces), a black world, a 1-pixel box filter.
Cycles' Glossy BSDF with GGX: D of Trowbridge-Reitz with alpha = roughness^2, a separable Smith
G1(l) G1(v), no Fresnel, times its colour; the Diffuse BSDF with roughness 0 is Lambert.
"""
import json
import math
import os
import sys

import bpy
import mathutils

MM = 0.001  # Blender units (m) per mm


def to_blender(p):
    return (p[0], -p[2], p[1])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return mathutils.Matrix(((c, 0, s), (0, 1, 0), (-s, 0, c)))


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return mathutils.Matrix(((1, 0, 0), (0, c, -s), (0, s, c)))


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return mathutils.Matrix(((c, -s, 0), (s, c, 0), (0, 0, 1)))


def camera_matrix(cam):
    base = mathutils.Matrix(((1, 0, 0), (0, -1, 0), (0, 0, -1)))
    r = (rot_y(-math.radians(cam.get("yaw_deg", 0.0))) @ rot_x(math.radians(cam.get("pitch_deg", 0.0)))
         @ rot_z(math.radians(cam.get("roll_deg", 0.0))) @ base)
    cam_x, cam_y, cam_z = r.col[0], r.col[1], r.col[2]
    # Blender's camera: local x right, y up (= -camera y), z backwards (= -camera z).
    axes = [to_blender(cam_x), to_blender(-cam_y), to_blender(-cam_z)]
    pos = to_blender((0.0, 0.0, cam["distance_mm"] * MM))
    m = mathutils.Matrix.Identity(4)
    for i in range(3):
        for j in range(3):
            m[i][j] = axes[j][i]
        m[i][3] = pos[i]
    return m


def material(name, build):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nt = m.node_tree
    for n in list(nt.nodes):
        nt.nodes.remove(n)
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    nt.links.new(build(nt), out.inputs["Surface"])
    return m


def diffuse(nt, colour):
    d = nt.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (*colour, 1.0)
    d.inputs["Roughness"].default_value = 0.0
    return d.outputs["BSDF"]


def sample_bsdf(nt, s):
    g = nt.nodes.new("ShaderNodeBsdfGlossy")
    g.distribution = "GGX"
    g.inputs["Color"].default_value = (*s["glossy_colour"], 1.0)
    g.inputs["Roughness"].default_value = s["roughness"]
    add = nt.nodes.new("ShaderNodeAddShader")
    nt.links.new(diffuse(nt, s["diffuse_colour"]), add.inputs[0])
    nt.links.new(g.outputs["BSDF"], add.inputs[1])
    return add.outputs["Shader"]


def band(name, radius, y0, y1, segments, mat):
    bpy.ops.mesh.primitive_cylinder_add(vertices=segments, radius=radius, depth=(y1 - y0),
                                        end_fill_type="NOTHING", location=(0.0, 0.0, 0.5 * (y0 + y1)))
    o = bpy.context.active_object
    o.name = name
    bpy.ops.object.shade_smooth()
    o.data.materials.append(mat)
    return o


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    scene_path, out_dir = argv[0], argv[1]
    with open(scene_path) as f:
        spec = json.load(f)
    setup = spec["setup"]
    cam = setup["camera"]
    w, h = cam["width_px"], cam["height_px"]

    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    cy = sc.cycles
    cy.device = "CPU"
    cy.samples = spec["spp"]
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.max_bounces = 0  # direct light only
    cy.diffuse_bounces = cy.glossy_bounces = cy.transmission_bounces = cy.volume_bounces = 0
    cy.transparent_max_bounces = 0
    cy.caustics_reflective = cy.caustics_refractive = False
    cy.blur_glossy = 0.0
    cy.sample_clamp_direct = cy.sample_clamp_indirect = 0.0
    cy.light_sampling_threshold = 0.0
    cy.pixel_filter_type = "BOX"
    cy.filter_width = 1.0
    cy.seed = spec.get("seed", 1)
    sc.render.threads_mode = "FIXED"
    sc.render.threads = spec.get("threads", 2)
    sc.render.resolution_x, sc.render.resolution_y = w, h
    sc.render.resolution_percentage = 100
    sc.render.film_transparent = False
    sc.view_settings.view_transform = "Standard"
    sc.view_settings.look = "None"
    sc.view_settings.exposure = 0.0
    sc.view_settings.gamma = 1.0

    world = bpy.data.worlds.new("world")
    world.use_nodes = True
    bg = world.node_tree.nodes["Background"]
    bg.inputs["Color"].default_value = (0, 0, 0, 1)
    bg.inputs["Strength"].default_value = 0.0
    sc.world = world

    radius = setup["cylinder"]["radius_mm"] * MM
    half = spec["half_height_mm"] * MM
    segments = spec["segments"]
    band("sample", radius, 0.0, half, segments, material("sample", lambda nt: sample_bsdf(nt, spec["sample"])))
    band("white", radius, -half, 0.0, segments,
         material("white", lambda nt: diffuse(nt, spec["white_colour"])))

    cd = bpy.data.cameras.new("camera")
    cd.type = "PERSP"
    long_side = max(w, h)
    cd.sensor_fit = "HORIZONTAL" if w >= h else "VERTICAL"
    cd.sensor_width = cd.sensor_height = 36.0
    cd.lens = cam["focal_px"] * 36.0 / long_side
    # Blender's shift is in units of the longer side; its pixel centres sit at (c + 1/2).
    cd.shift_x = (0.5 * (w - 1) - cam["principal_x_px"]) / long_side
    cd.shift_y = (cam["principal_y_px"] - 0.5 * (h - 1)) / long_side
    cd.clip_start = 1e-3
    cd.clip_end = 1e3
    co = bpy.data.objects.new("camera", cd)
    sc.collection.objects.link(co)
    co.matrix_world = camera_matrix(cam)
    sc.camera = co

    ld = bpy.data.lights.new("lamp", "POINT")
    ld.shadow_soft_size = 0.0  # a true point light
    ld.energy = spec["light_power_w"]
    lo = bpy.data.objects.new("lamp", ld)
    sc.collection.objects.link(lo)

    s = sc.render.image_settings
    s.file_format = "OPEN_EXR"
    s.color_depth = "32"
    s.exr_codec = "ZIP"
    s.color_mode = "RGB"
    for light in setup["lights"]:
        t, e = math.radians(light["theta_deg"]), math.radians(light.get("elevation_deg", 0.0))
        d = light["distance_mm"] * MM
        lo.location = to_blender((d * math.sin(t) * math.cos(e), d * math.sin(e), d * math.cos(t) * math.cos(e)))
        sc.render.filepath = os.path.abspath(os.path.join(out_dir, light["id"] + ".exr"))
        bpy.ops.render.render(write_still=True)


main()
