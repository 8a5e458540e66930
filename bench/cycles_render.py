"""Blender's side of bench/cycles_cornell.py: renders the scene of a JSON description with
Cycles and saves the linear colour as .npy (top row first). Run by the driver as
    blender -b --factory-startup --python bench/cycles_render.py -- SCENE.json OUT.npy SPP THREADS
SCENE.json (written by the driver): size, camera (eye, target, up, fov_y in degrees) and parts,
each with triangles (vertex lists), a Lambert albedo and an optional one-sided emission. Cycles
is set to what candela computes: Lambert surfaces (Diffuse BSDF, roughness 0), a one-sided
emitter (emission times "not backfacing"), no clamping, no denoising, no adaptive sampling, a
box pixel filter of one pixel, 64 bounces of every kind, a black world. Prints one line of JSON:
{"ms": render wall time, "spp": samples}."""
import json
import math
import sys
import time

import bpy
import numpy as np
from mathutils import Matrix, Vector


def material(name, albedo, emission):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nodes, links = m.node_tree.nodes, m.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*albedo, 1)
    diffuse.inputs["Roughness"].default_value = 0
    if not emission or max(emission) <= 0:
        links.new(diffuse.outputs["BSDF"], out.inputs["Surface"])
        return m
    strength = max(emission)
    emit = nodes.new("ShaderNodeEmission")
    emit.inputs["Color"].default_value = (*[c / strength for c in emission], 1)
    geometry = nodes.new("ShaderNodeNewGeometry")
    front = nodes.new("ShaderNodeMath")  # strength * (1 - backfacing): one-sided
    front.operation = "MULTIPLY_ADD"
    links.new(geometry.outputs["Backfacing"], front.inputs[0])
    front.inputs[1].default_value = -strength
    front.inputs[2].default_value = strength
    links.new(front.outputs["Value"], emit.inputs["Strength"])
    add = nodes.new("ShaderNodeAddShader")
    links.new(diffuse.outputs["BSDF"], add.inputs[0])
    links.new(emit.outputs["Emission"], add.inputs[1])
    links.new(add.outputs["Shader"], out.inputs["Surface"])
    return m


def main():
    argv = sys.argv[sys.argv.index("--") + 1:]
    desc_path, out_path, spp, threads = argv[0], argv[1], int(argv[2]), int(argv[3])
    desc = json.load(open(desc_path))
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.engine = "CYCLES"
    c = sc.cycles
    c.device = "CPU"
    c.samples = spp
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.seed = 0
    c.sample_clamp_direct = 0
    c.sample_clamp_indirect = 0
    c.max_bounces = c.diffuse_bounces = c.glossy_bounces = 64
    c.transmission_bounces = c.volume_bounces = c.transparent_max_bounces = 64
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    sc.render.resolution_x = sc.render.resolution_y = desc["size"]
    sc.render.resolution_percentage = 100
    sc.render.threads_mode = "FIXED"
    sc.render.threads = threads
    sc.view_settings.view_transform = "Standard"
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0
    sc.world = world

    for part in desc["parts"]:
        mesh = bpy.data.meshes.new(part["name"])
        verts = [tuple(v) for tri in part["triangles"] for v in tri]
        faces = [(3 * i, 3 * i + 1, 3 * i + 2) for i in range(len(part["triangles"]))]
        mesh.from_pydata(verts, [], faces)
        mesh.materials.append(material(part["name"], part["albedo"], part.get("emission")))
        obj = bpy.data.objects.new(part["name"], mesh)
        sc.collection.objects.link(obj)

    cam = desc["camera"]
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(cam["fov_y"])
    data.clip_start, data.clip_end = 0.001, 100
    eye, target, up = Vector(cam["eye"]), Vector(cam["target"]), Vector(cam["up"])
    f = (target - eye).normalized()
    r = f.cross(up).normalized()
    u = r.cross(f)
    camera = bpy.data.objects.new("camera", data)
    camera.matrix_world = Matrix(((r.x, u.x, -f.x, eye.x), (r.y, u.y, -f.y, eye.y),
                                  (r.z, u.z, -f.z, eye.z), (0, 0, 0, 1)))
    sc.collection.objects.link(camera)
    sc.camera = camera

    exr = out_path + ".exr"
    sc.render.image_settings.file_format = "OPEN_EXR"
    sc.render.image_settings.color_depth = "32"
    sc.render.filepath = exr
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    ms = (time.perf_counter() - start) * 1000
    img = bpy.data.images.load(exr)
    w, h = img.size
    px = np.array(img.pixels[:], dtype=np.float32).reshape(h, w, 4)[::-1, :, :3]
    np.save(out_path, np.ascontiguousarray(px))
    print(json.dumps({"ms": ms, "spp": spp}), flush=True)


main()
