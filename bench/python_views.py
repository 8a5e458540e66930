#!/usr/bin/env python3
"""The Python side of `candela bench --only api-views`: the same 100 views of the bunny at
512x512 with every AOV, through `import candela`, ms per frame (median and mean). Run as
    PYTHONPATH=build/python python3 bench/python_views.py DATA_DIR [THREADS]
beside `build/bench/candela-bench --only api-views --data DATA_DIR --threads THREADS` for the
per-frame overhead of Python over C++."""
import math
import statistics
import sys
import time

import candela


def orbit_view(info, i):
    lo, hi = info.bounds_min, info.bounds_max
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    r = max((hi[k] - lo[k]) / 2 for k in range(3))
    a = i * 3.6 * 3.14159265 / 180
    eye = (c[0] + 2.5 * r * math.cos(a), c[1] + 0.4 * r, c[2] + 2.5 * r * math.sin(a))
    return candela.look_at(eye, tuple(c), (0, 1, 0), 40, 0.05 * r, 10 * r)


def main():
    data = sys.argv[1]
    threads = int(sys.argv[2]) if len(sys.argv) > 2 else 0
    scene = candela.load(data + "/meshes/stanford-bunny.obj")
    info = scene.info()
    ms, outside = [], []
    for i in range(100):
        cam = orbit_view(info, i)
        t0 = time.perf_counter()
        frame = scene.render(width=512, height=512, aov="all", camera=cam, threads=threads)
        ms.append((time.perf_counter() - t0) * 1e3)
        outside.append(ms[-1] - frame.milliseconds)  # the call's time outside candela::render
        del frame
    print(f"api-views: Python, bunny {info.triangles} triangles, 100 views 512x512, every AOV, "
          f"{threads} threads: median {statistics.median(ms):.2f} ms, "
          f"mean {statistics.fmean(ms):.2f} ms per frame; outside render() "
          f"{statistics.fmean(outside):.3f} ms")


if __name__ == "__main__":
    main()
