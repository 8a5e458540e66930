#!/usr/bin/env python3
"""Writes examples/sky.hdr: a 128x64 equirectangular Radiance RGBE map (flat scanlines, no RLE)
of a simple daylight sky: a blue gradient above the horizon, dim ground below, and a small sun
(radius 2.5 degrees, radiance 800) at elevation 35 degrees toward u = 0.62 (43 degrees right of -z).
Conventions as docs/scene-format.md: row 0 is the zenith, u = 0.5 looks toward -z, u grows to +x.
Usage: scripts/make_sky_hdr.py [output]"""
import math
import sys

W, H = 128, 64
SUN_U, SUN_ELEV, SUN_RADIUS, SUN_L = 0.62, math.radians(35), math.radians(2.5), 800.0


def direction(u, v):
    phi, theta = 2 * math.pi * (u - 0.5), math.pi * v
    return (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))


def radiance(u, v):
    d = direction(u, v)
    s = direction(SUN_U, 0.5 - SUN_ELEV / math.pi)
    if sum(a * b for a, b in zip(d, s)) > math.cos(SUN_RADIUS):
        return (SUN_L, SUN_L * 0.95, SUN_L * 0.85)
    if d[1] < 0:
        return (0.15, 0.12, 0.1)  # ground
    t = d[1]
    return (0.35 + 0.25 * (1 - t), 0.55 + 0.2 * (1 - t), 1.0)  # brighter toward the zenith in blue


def rgbe(c):
    m = max(c)
    if m < 1e-32:
        return bytes(4)
    mant, e = math.frexp(m)  # m = mant * 2^e, mant in [0.5, 1)
    scale = mant * 256.0 / m
    return bytes([min(255, int(c[0] * scale)), min(255, int(c[1] * scale)), min(255, int(c[2] * scale)), e + 128])


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "examples/sky.hdr"
    with open(out, "wb") as f:
        f.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n")
        f.write(("-Y %d +X %d\n" % (H, W)).encode())
        for j in range(H):
            # 4x4 supersampling per texel so the sun's edge is anti-aliased.
            for i in range(W):
                acc = [0.0, 0.0, 0.0]
                for sj in range(4):
                    for si in range(4):
                        c = radiance((i + (si + 0.5) / 4) / W, (j + (sj + 0.5) / 4) / H)
                        acc = [a + b / 16 for a, b in zip(acc, c)]
                f.write(rgbe(acc))


if __name__ == "__main__":
    main()
