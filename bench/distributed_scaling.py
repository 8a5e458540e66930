#!/usr/bin/env python3
"""Speed-up of `mpirun candela render` over one process (docs/distributed.md, "Measured"): the
wall time of views and tiles runs at 1..N ranks of one thread each (--bind-to none), beside one
process with 1 and with all threads, each the median of REPEAT runs, interleaved so that the
machine's load moves every configuration alike. Not a test: numbers for the docs and reports.

Usage: distributed_scaling.py CANDELA EXAMPLES [MAX_RANKS [REPEAT]]"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def main():
    candela, examples = sys.argv[1], sys.argv[2]
    max_ranks = int(sys.argv[3]) if len(sys.argv) > 3 else 4
    repeat = int(sys.argv[4]) if len(sys.argv) > 4 else 3
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT='1', OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    scene = os.path.join(examples, 'cornell.json')
    tmp = tempfile.mkdtemp()
    views = os.path.join(tmp, 'views.json')
    json.dump({'views': [{'eye': [0.278 + 0.02 * i, 0.273, -0.8], 'target': [0.278, 0.273, 0]}
                         for i in range(8)]}, open(views, 'w'))
    work = {
        'views (8 x path 128x96 16 spp)': ['render', scene, '--views', views, '--renderer', 'path',
                                           '--spp', '16', '--width', '128', '--height', '96',
                                           '-o', os.path.join(tmp, 'v.png')],
        'tiles (path 256x256 32 spp)': ['render', scene, '--renderer', 'path', '--spp', '32',
                                        '--width', '256', '--height', '256', '-o',
                                        os.path.join(tmp, 't.npy')],
    }
    configs = [('1 process, 1 thread', [], 1), ('1 process, 2 threads', [], 2)]
    configs += [(f'mpirun -np {n}, 1 thread each', ['mpirun', '--oversubscribe', '--bind-to',
                                                     'none', '-np', str(n)], 1)
                for n in range(1, max_ranks + 1)]
    for name, args in work.items():
        times = {c[0]: [] for c in configs}
        for _ in range(repeat):
            for label, launcher, threads in configs:
                extra = ['--distribute', 'tiles'] if launcher and 'tiles' in name else []
                t = time.monotonic()
                subprocess.run(launcher + [candela] + args + extra + ['--threads', str(threads)],
                               env=env, check=True, capture_output=True)
                times[label].append(time.monotonic() - t)
        base = statistics.median(times[configs[0][0]])
        print(f'{name}: median of {repeat} (load {os.getloadavg()[0]:.1f})')
        for label, _, _ in configs:
            m = statistics.median(times[label])
            print(f'  {label:32s} {m:7.2f} s   x{base / m:.2f}')


if __name__ == '__main__':
    main()
