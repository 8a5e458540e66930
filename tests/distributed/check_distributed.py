#!/usr/bin/env python3
"""Rendering across processes (docs/distributed.md) against one process, through the CLI under
mpirun --oversubscribe on this machine: every file of a distributed run is byte-identical to the
one-process run's (views: the picture files; tiles: the linear float .npy of every renderer at a
fixed spp), at 1, 2 and 3 ranks; data: the z-composited rasterizer picture equals one process's pixel
for pixel, depth ties included; bad input and a failing rank end every rank with status 1 and a
message, never a hang.

Usage: check_distributed.py CANDELA MPIRUN EXAMPLES MODE   (MODE: views, tiles, data or faults)
Exits 77 (ctest's skip) when MPIRUN is 'none' (candela built without MPI)."""
import hashlib
import json
import os
import subprocess
import sys
import tempfile

SKIP = 77
TIMEOUT = 60


def env():
    e = dict(os.environ)
    # CI runs as root; OpenMPI refuses that unless told (here only, not globally).
    e['OMPI_ALLOW_RUN_AS_ROOT'] = '1'
    e['OMPI_ALLOW_RUN_AS_ROOT_CONFIRM'] = '1'
    return e


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT, env=env())
    if expect is not None and p.returncode != expect:
        sys.exit(f'FAIL: {" ".join(cmd)} exited {p.returncode} (expected {expect})\n'
                 f'{p.stdout}\n{p.stderr}')
    return p


def hashes(folder):
    out = {}
    for name in sorted(os.listdir(folder)):
        with open(os.path.join(folder, name), 'rb') as f:
            out[name] = hashlib.sha256(f.read()).hexdigest()
    return out


class Runner:
    def __init__(self, candela, mpirun, examples, tmp):
        self.candela, self.mpirun, self.examples, self.tmp = candela, mpirun, examples, tmp

    def mpi(self, ranks, args, expect=0):
        return run([self.mpirun, '--oversubscribe', '-np', str(ranks), self.candela] + args,
                   expect)

    def folder(self, name):
        path = os.path.join(self.tmp, name)
        os.makedirs(path)
        return path


def views(r):
    scene = os.path.join(r.examples, 'cornell.json')
    views_file = os.path.join(r.tmp, 'views.json')
    cams = [{'eye': [0.278 + 0.05 * i, 0.273, -0.8], 'target': [0.278, 0.273, 0]}
            for i in range(7)]
    json.dump({'views': cams}, open(views_file, 'w'))
    common = [scene, '--views', views_file, '--width', '48', '--height', '36']
    for renderer in (['--renderer', 'raster'], ['--renderer', 'path', '--spp', '2']):
        tag = renderer[1]
        one = r.folder('one_' + tag)
        run([r.candela, 'render'] + common + renderer + ['-o', os.path.join(one, 'v.png'),
                                                          '--depth', os.path.join(one, 'd.npy')])
        reference = hashes(one)
        if len(reference) != 2 * len(cams):
            sys.exit(f'FAIL: one process wrote {sorted(reference)}')
        for ranks in (1, 2, 3):
            out = r.folder(f'{tag}_{ranks}')
            p = r.mpi(ranks, ['render'] + common + renderer +
                      ['-o', os.path.join(out, 'v.png'), '--depth', os.path.join(out, 'd.npy'),
                       '--stats'])
            got = hashes(out)
            if got != reference:
                sys.exit(f'FAIL: views {tag} at {ranks} ranks: {got} != {reference}')
            # Every view rendered exactly once: the ranks' counts add up to the views.
            counts = [int(line.split()[6]) for line in p.stderr.splitlines()
                      if line.startswith('views: rank')]
            if len(counts) != ranks or sum(counts) != len(cams):
                sys.exit(f'FAIL: views {tag} at {ranks} ranks rendered {counts}:\n{p.stderr}')
        print(f'views {tag}: 1, 2, 3 ranks wrote the {len(reference)} files of one process')


def tiles(r):
    scene = os.path.join(r.examples, 'cornell.json')
    # An odd size, so the last tile column and row are partial.
    size = ['--width', '45', '--height', '37', '--tile-size', '16']
    renderers = {
        'raster': [],
        'whitted': ['--spp', '2'],
        'path': ['--spp', '3', '--seed', '7'],
        'photon': ['--spp', '2', '--photons', '3000', '--caustic-photons', '3000'],
        'radiosity': ['--patch-area', '0.05', '--hemicube', '32'],
    }
    for name, extra in renderers.items():
        args = ['render', scene, '--renderer', name] + size + extra
        one = r.folder('tiles_one_' + name)
        run([r.candela] + args + ['-o', os.path.join(one, 'c.npy')])
        reference = hashes(one)
        for ranks in (1, 2, 3):
            out = r.folder(f'tiles_{name}_{ranks}')
            r.mpi(ranks, args + ['--distribute', 'tiles', '-o', os.path.join(out, 'c.npy')])
            if hashes(out) != reference:
                sys.exit(f'FAIL: tiles {name} at {ranks} ranks differ from one process')
        print(f'tiles {name}: 1, 2, 3 ranks bit-identical to one process')
    # Uneven tile costs: tiles of the glass sphere and the lit box cost far more paths than the
    # tiles of the walls' edges; the dynamic hand-out still places every tile once.
    args = ['render', os.path.join(r.examples, 'cornell.json'), '--renderer', 'path',
            '--spp', '4', '--max-depth', '24', '--width', '40', '--height', '30',
            '--tile-size', '8']
    one = r.folder('uneven_one')
    run([r.candela] + args + ['-o', os.path.join(one, 'c.npy')])
    out = r.folder('uneven_3')
    r.mpi(3, args + ['--distribute', 'tiles', '-o', os.path.join(out, 'c.npy')])
    if hashes(out) != hashes(one):
        sys.exit('FAIL: uneven tiles at 3 ranks differ from one process')
    print('tiles of uneven cost: 3 ranks bit-identical to one process')


def tie_scene(path):
    # Two planes in the same place, red drawn first, then green: every covered pixel is a depth
    # tie, which the one-process depth test (less) gives to the first draw.
    plane = {'type': 'plane', 'size_x': 2, 'size_z': 2, 'divisions': 3}
    json.dump({
        'image': {'width': 32, 'height': 24, 'background': [0, 0, 0]},
        'camera': {'eye': [0.3, 3, 0.2], 'target': [0, 0, 0], 'up': [0, 0, -1]},
        'ambient': [0.2, 0.2, 0.2],
        'lights': [{'type': 'directional', 'direction': [0, -1, 0]}],
        'materials': {'red': {'color': [0.8, 0, 0]}, 'green': {'color': [0, 0.8, 0]}},
        'nodes': [{'name': 'first', 'shape': plane, 'material': 'red'},
                  {'name': 'second', 'shape': plane, 'material': 'green'}],
    }, open(path, 'w'))


def npy_pixel(path, x, y, width):
    data = open(path, 'rb').read()
    header = 10 + int.from_bytes(data[8:10], 'little')
    import struct
    return struct.unpack_from('<3f', data, header + (y * width + x) * 12)


def data(r):
    tie = os.path.join(r.tmp, 'tie.json')
    tie_scene(tie)
    scenes = {'cornell': [os.path.join(r.examples, 'cornell.json'), '--width', '61',
                          '--height', '47'],
              'shading': [os.path.join(r.examples, 'shading.json'), '--width', '50',
                          '--height', '40'],
              'tie': [tie]}
    for name, scene in scenes.items():
        one = r.folder('data_one_' + name)
        run([r.candela, 'render'] + scene + ['-o', os.path.join(one, 'c.npy')])
        reference = hashes(one)
        for ranks in (1, 2, 3):
            out = r.folder(f'data_{name}_{ranks}')
            p = r.mpi(ranks, ['render'] + scene + ['--distribute', 'data', '--stats', '-o',
                                                   os.path.join(out, 'c.npy')])
            if hashes(out) != reference:
                sys.exit(f'FAIL: data {name} at {ranks} ranks differs from one process\n'
                         f'{p.stderr}')
            shares = [line for line in p.stderr.splitlines() if line.startswith('data: rank')]
            if len(shares) != ranks:
                sys.exit(f'FAIL: data {name} at {ranks} ranks: {p.stderr}')
        print(f'data {name}: 1, 2, 3 ranks equal one process pixel for pixel')
    # The tie went to the first draw (red), also when the draws sat on different ranks.
    red = npy_pixel(os.path.join(r.tmp, 'data_tie_2', 'c.npy'), 16, 12, 32)
    if not (red[0] > 0 and red[1] == 0):
        sys.exit(f'FAIL: the depth tie should show the first (red) plane, got {red}')
    p = r.mpi(2, ['render', tie, '--distribute', 'data', '--renderer', 'path', '-o',
                  os.path.join(r.tmp, 'p.npy')], 1)
    if 'raster' not in p.stderr:
        sys.exit(f'FAIL: data with a ray tracer: {p.stderr!r}')
    p = r.mpi(2, ['render', tie, '--distribute', 'data', '--aa', 'ssaa2', '-o',
                  os.path.join(r.tmp, 'a.npy')], 1)
    if 'anti-aliasing' not in p.stderr:
        sys.exit(f'FAIL: data with anti-aliasing: {p.stderr!r}')
    print('data: the depth tie keeps the first draw; ray tracers and anti-aliasing refused')


def faults(r):
    scene = os.path.join(r.examples, 'cornell.json')
    bad_views = os.path.join(r.tmp, 'bad_views.json')
    json.dump({'views': [{'eye': [0, 0, 1]}, {'eye': [0, 0, 'x']}]}, open(bad_views, 'w'))
    out = r.folder('bad_views')
    p = r.mpi(3, ['render', scene, '--views', bad_views, '-o', os.path.join(out, 'v.png')], 1)
    if 'bad_views.json' not in p.stderr or 'views[1]' not in p.stderr or os.listdir(out):
        sys.exit(f'FAIL: a bad views entry: {p.stderr!r}, wrote {os.listdir(out)}')
    if p.stderr.count('bad_views.json') != 1:
        sys.exit(f'FAIL: the views error should be printed once:\n{p.stderr}')
    p = r.mpi(2, ['render', os.path.join(r.tmp, 'missing.json'), '-o',
                  os.path.join(r.tmp, 'm.png')], 1)
    if 'missing.json' not in p.stderr:
        sys.exit(f'FAIL: a missing scene: {p.stderr!r}')
    p = r.mpi(2, ['render', scene, '--distribute', 'sideways', '-o',
                  os.path.join(r.tmp, 's.png')], None)
    if p.returncode == 0 or 'sideways' not in p.stderr:
        sys.exit(f'FAIL: a bad --distribute: {p.returncode} {p.stderr!r}')
    # A rank that cannot write its view (a folder in the way of view 1's file) stops every rank.
    views_file = os.path.join(r.tmp, 'views.json')
    json.dump({'views': [{'eye': [0.278, 0.273, -0.8 - 0.01 * i], 'target': [0.278, 0.273, 0]}
                         for i in range(6)]}, open(views_file, 'w'))
    out = r.folder('unwritable')
    os.makedirs(os.path.join(out, 'v_001.png'))
    p = r.mpi(3, ['render', scene, '--views', views_file, '--width', '16', '--height', '12',
                  '-o', os.path.join(out, 'v.png')], None)
    if p.returncode == 0 or 'v_001.png' not in p.stderr or 'rank' not in p.stderr:
        sys.exit(f'FAIL: an unwritable view: {p.returncode} {p.stderr!r}')
    print('faults: bad views, missing scene, bad mode, unwritable output stop every rank')


def main():
    candela, mpirun, examples, mode = sys.argv[1:5]
    if mpirun in ('', 'none') or not os.path.exists(mpirun):
        print('SKIP: candela was built without MPI (CANDELA_MPI off: install libopenmpi-dev '
              'and openmpi-bin)')
        return SKIP
    with tempfile.TemporaryDirectory() as tmp:
        {'views': views, 'tiles': tiles, 'data': data, 'faults': faults}[mode](
            Runner(candela, mpirun, examples, tmp))
    return 0


if __name__ == '__main__':
    sys.exit(main())
