#!/usr/bin/env python3
"""candela's GI renderers beside Blender's Cycles on the Cornell box as its authors published it
(Cornell University Program of Computer Graphics, "Cornell Box data": geometry in mm, camera at
(278, 273, -800) looking down +z, 35 mm lens on a 25 mm sensor), defined here independently of
examples/. Albedos and the light's radiance are the common ones (pbrt-v4, Mitsuba): white 0.73,
red (0.63, 0.065, 0.05), green (0.14, 0.45, 0.091), light (17, 12, 4) one-sided; the light
hangs 0.5 mm below the ceiling so that the two do not coincide. Cycles is optional (Debian's
`blender`, which `scripts/install-deps.sh cycles` installs; without it the script says so and
stops).

    PYTHONPATH=build/python python3 bench/cycles_cornell.py [--size 256] [--ref-spp 1024]
        [--threads 2] [--out /tmp/candela-cycles] [--blender blender] [--quick]

Prints two tables:
1. Region means (each wall, the light, each block face; pixels whose 3x3 neighbourhood is one
   region, from candela's object_id and normal AOVs) of path, photon and radiosity at their
   defaults (path and photon at --ref-spp) against Cycles at --ref-spp: relative difference of
   the luminance and the largest of the three channels'.
2. The path tracer's time to 10%, 5% and 2% relative RMSE (RMS error over pixels and channels
   over the mean of the reference; each renderer against its own reference at --ref-spp, so bias
   is table 1's business) beside Cycles', from renders at 1, 2, 4, ... 256 spp (interpolated
   log-log between the two that bracket the target)."""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys

import numpy as np

import candela

MM = 0.001
QUADS = {  # name: (material, quads of the published data in mm)
    "floor": ("white", [[(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)]]),
    "ceiling": ("white", [[(556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2),
                           (0, 548.8, 0)]]),
    "back wall": ("white", [[(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2),
                             (556, 548.8, 559.2)]]),
    "green wall": ("green", [[(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)]]),
    "red wall": ("red", [[(552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2),
                          (556, 548.8, 0)]]),
    "light": ("light", [[(343, 548.3, 227), (343, 548.3, 332), (213, 548.3, 332),
                         (213, 548.3, 227)]]),
    "short block": ("white", [
        [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)],
        [(290, 0, 114), (290, 165, 114), (240, 165, 272), (240, 0, 272)],
        [(130, 0, 65), (130, 165, 65), (290, 165, 114), (290, 0, 114)],
        [(82, 0, 225), (82, 165, 225), (130, 165, 65), (130, 0, 65)],
        [(240, 0, 272), (240, 165, 272), (82, 165, 225), (82, 0, 225)]]),
    "tall block": ("white", [
        [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)],
        [(423, 0, 247), (423, 330, 247), (472, 330, 406), (472, 0, 406)],
        [(472, 0, 406), (472, 330, 406), (314, 330, 456), (314, 0, 456)],
        [(314, 0, 456), (314, 330, 456), (265, 330, 296), (265, 0, 296)],
        [(265, 0, 296), (265, 330, 296), (423, 330, 247), (423, 0, 247)]]),
}
ALBEDO = {"white": (0.73, 0.73, 0.73), "red": (0.63, 0.065, 0.05), "green": (0.14, 0.45, 0.091),
          "light": (0.78, 0.78, 0.78)}
EMISSION = (17.0, 12.0, 4.0)
CAMERA = {"eye": [0.278, 0.273, -0.8], "target": [0.278, 0.273, 0.0], "up": [0, 1, 0],
          "fov_y": math.degrees(2 * math.atan(12.5 / 35))}
SERIES = [1, 2, 4, 8, 16, 32, 64, 128, 256]
TARGETS = [0.10, 0.05, 0.02]


def triangles(quads):
    out = []
    for q in quads:
        p = [tuple(c * MM for c in v) for v in q]
        out += [[p[0], p[1], p[2]], [p[0], p[2], p[3]]]
    return out


def write_scene(folder, size):
    os.makedirs(folder, exist_ok=True)
    nodes, parts = [], []
    for name, (mat, quads) in QUADS.items():
        tris = triangles(quads)
        obj = name.replace(" ", "_") + ".obj"
        with open(os.path.join(folder, obj), "w") as f:
            for t in tris:
                for v in t:
                    f.write("v %.6f %.6f %.6f\n" % v)
            for i in range(len(tris)):
                f.write("f %d %d %d\n" % (3 * i + 1, 3 * i + 2, 3 * i + 3))
        nodes.append({"name": name, "mesh": obj, "material": mat})
        parts.append({"name": name, "triangles": tris, "albedo": ALBEDO[mat],
                      "emission": EMISSION if mat == "light" else None})
    materials = {m: {"color": list(a), "bsdf": "diffuse", "two_sided": m != "light"}
                 for m, a in ALBEDO.items()}
    materials["light"]["emissive"] = list(EMISSION)
    scene = {"image": {"width": size, "height": size, "background": [0, 0, 0]},
             "camera": dict(type="perspective", near=0.01, far=10, **CAMERA),
             "ambient": [0, 0, 0], "materials": materials, "nodes": nodes}
    with open(os.path.join(folder, "cornell.json"), "w") as f:
        json.dump(scene, f, indent=1)
    with open(os.path.join(folder, "cycles.json"), "w") as f:
        json.dump({"size": size, "camera": CAMERA, "parts": parts}, f)


def cycles(blender, folder, spp, threads):
    out = os.path.join(folder, "cycles_%d.npy" % spp)
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cycles_render.py")
    run = subprocess.run([blender, "-b", "--factory-startup", "--python", script, "--",
                          os.path.join(folder, "cycles.json"), out, str(spp), str(threads)],
                         capture_output=True, text=True)
    lines = [l for l in run.stdout.splitlines() if l.startswith("{\"ms\"")]
    if run.returncode != 0 or not lines:
        sys.exit("cycles_cornell: blender failed:\n" + run.stdout[-2000:] + run.stderr[-2000:])
    return np.load(out), json.loads(lines[-1])["ms"]


def regions(scene):
    """Region label per pixel (-1: none or on a border): object and face (rounded normal)."""
    f = scene.render("raster", aov=["object_id", "normal"])
    ids, n = f["object_id"].astype(np.int64), np.round(f["normal"], 1)
    keys = {}
    label = np.full(ids.shape, -1, dtype=np.int64)
    for y in range(ids.shape[0]):
        for x in range(ids.shape[1]):
            if ids[y, x]:
                label[y, x] = keys.setdefault((int(ids[y, x]), tuple(n[y, x])), len(keys))
    inner = label.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            shifted = np.roll(np.roll(label, dy, 0), dx, 1)
            inner[shifted != label] = -1
    inner[[0, -1], :] = -1
    inner[:, [0, -1]] = -1
    return inner, keys


def region_names(scene, keys):
    names = {o.id: o.name for o in scene.info().objects}
    out = {}
    for (oid, normal), k in keys.items():
        base = names.get(oid, "object %d" % oid).replace("_", " ").split("/")[0]
        out[k] = base + (" (%+.1f %+.1f %+.1f)" % normal if "block" in base else "")
    return out


def luminance(c):
    return 0.2126 * c[..., 0] + 0.7152 * c[..., 1] + 0.0722 * c[..., 2]


def rel_rmse(img, ref):
    return float(np.sqrt(np.mean((img - ref) ** 2)) / np.mean(ref))


def time_to(errors, times, target):
    pts = list(zip(errors, times))
    for (e0, t0), (e1, t1) in zip(pts, pts[1:]):
        if e0 > target >= e1 and e0 > e1:
            a = (math.log(e0) - math.log(target)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(t0) + a * (math.log(t1) - math.log(t0)))
    return pts[0][1] if pts and pts[0][0] <= target else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--ref-spp", type=int, default=1024)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default="/tmp/candela-cycles")
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--quick", action="store_true", help="64x64, 64 spp: checks the harness")
    a = ap.parse_args()
    if a.quick:
        a.size, a.ref_spp = 64, 64
    if not shutil.which(a.blender):
        sys.exit("cycles_cornell: no %s (Debian's blender is the reference; apt-get install "
                 "blender)" % a.blender)
    write_scene(a.out, a.size)
    scene = candela.load(os.path.join(a.out, "cornell.json"))
    label, keys = regions(scene)
    names = region_names(scene, keys)
    load = os.getloadavg()
    print("Cornell box %dx%d, %d threads, load %.1f %.1f %.1f, %d cores" %
          (a.size, a.size, a.threads, *load, os.cpu_count()))

    ref_cycles, ms_cycles = cycles(a.blender, a.out, a.ref_spp, a.threads)
    ours = {}
    for r in ("path", "photon", "radiosity"):
        spp = a.ref_spp if r != "radiosity" else 0
        f = scene.render(r, spp=spp, threads=a.threads)
        ours[r] = (f["color"], f.milliseconds)
    print("\n1. Region means against Cycles at %d spp (%.0f ms): relative difference, "
          "luminance / largest channel" % (a.ref_spp, ms_cycles))
    print("%-34s %8s  %15s %15s %15s" % ("region", "pixels", "path", "photon", "radiosity"))
    for k in sorted(names, key=names.get):
        m = label == k
        if m.sum() < 16:
            continue
        ref = ref_cycles[m].mean(axis=0)
        row = []
        for r in ("path", "photon", "radiosity"):
            v = ours[r][0][m].mean(axis=0)
            dl = (luminance(v) - luminance(ref)) / luminance(ref)
            dc = max(abs(v[c] - ref[c]) / ref[c] for c in range(3) if ref[c] > 0)
            row.append("%+6.2f%% %5.2f%%" % (100 * dl, 100 * dc))
        print("%-34s %8d  %15s %15s %15s" % (names[k][:34], m.sum(), *row))
    print("ms: path %.0f, photon %.0f, radiosity %.0f (candela), Cycles %.0f" %
          (ours["path"][1], ours["photon"][1], ours["radiosity"][1], ms_cycles))

    series = [s for s in SERIES if s < a.ref_spp]
    err = {"candela": [], "cycles": []}
    ms = {"candela": [], "cycles": []}
    ref_ours = ours["path"][0]
    for spp in series:  # alternated, so that load changes hit both alike
        f = scene.render("path", spp=spp, threads=a.threads)
        err["candela"].append(rel_rmse(f["color"], ref_ours))
        ms["candela"].append(f.milliseconds)
        img, t = cycles(a.blender, a.out, spp, a.threads)
        err["cycles"].append(rel_rmse(img, ref_cycles))
        ms["cycles"].append(t)
    print("\n2. Path tracing: relative RMSE and ms per spp")
    print("%6s  %10s %10s  %10s %10s" % ("spp", "candela", "ms", "Cycles", "ms"))
    for i, spp in enumerate(series):
        print("%6d  %9.2f%% %10.0f  %9.2f%% %10.0f" % (spp, 100 * err["candela"][i],
                                                      ms["candela"][i], 100 * err["cycles"][i],
                                                      ms["cycles"][i]))
    print("time to error (ms): target, candela, Cycles, candela/Cycles")
    for target in TARGETS:
        tc = time_to(err["candela"], ms["candela"], target)
        ty = time_to(err["cycles"], ms["cycles"], target)
        print("%5.0f%%  %10.0f %10.0f %8.2f" % (100 * target, tc, ty, tc / ty))


if __name__ == "__main__":
    main()
