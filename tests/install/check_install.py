#!/usr/bin/env python3
"""The installed package, as a user meets it: `cmake --install` into a temporary prefix, then
  1. a CMake project outside the tree finds it (find_package(candela)), builds and renders;
  2. the same program built with pkg-config flags only renders;
  3. the installed candela program renders and tells its version;
  4. the installed Python module imports from the prefix and renders (when it was built);
  5. no installed file holds the source or build tree's path.
Usage: check_install.py SOURCE_DIR BUILD_DIR PYTHON"""
import os
import subprocess
import sys
import tempfile


def run(cmd, **kw):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)
    if r.returncode != 0:
        print(' '.join(cmd))
        print(r.stdout)
        sys.exit(f'failed: {cmd[0]} exited {r.returncode}')
    return r.stdout


def main():
    source, build, python = sys.argv[1], sys.argv[2], sys.argv[3]
    with tempfile.TemporaryDirectory(prefix='candela_install_') as tmp:
        prefix = os.path.join(tmp, 'prefix')
        run(['cmake', '--install', build, '--prefix', prefix])
        consumer = os.path.join(source, 'tests', 'install', 'consumer')
        cbuild = os.path.join(tmp, 'consumer')
        run(['cmake', '-S', consumer, '-B', cbuild, '-G', 'Ninja', '-DCMAKE_PREFIX_PATH=' + prefix])
        run(['cmake', '--build', cbuild])
        out_png = os.path.join(tmp, 'out.png')
        print(run([os.path.join(cbuild, 'consumer'), out_png]).strip())
        assert os.path.getsize(out_png) > 0

        pc_dirs = [os.path.join(root) for root, _, files in os.walk(prefix) if 'candela.pc' in files]
        assert pc_dirs, 'no candela.pc installed'
        env = dict(os.environ, PKG_CONFIG_PATH=pc_dirs[0])
        flags = run(['pkg-config', '--cflags', '--libs', 'candela'], env=env).split()
        exe = os.path.join(tmp, 'consumer_pc')
        run(['c++', os.path.join(consumer, 'main.cpp'), '-o', exe] + flags)
        libdir = next(f[2:] for f in flags if f.startswith('-L'))
        print(run([exe], env=dict(os.environ, LD_LIBRARY_PATH=libdir)).strip(), '(pkg-config)')

        cli = os.path.join(prefix, 'bin', 'candela')
        print(run([cli, '--version']).strip())
        run([cli, 'render', '-o', os.path.join(tmp, 'demo.png'), '--width', '32', '--height', '18'])

        site = [root for root, dirs, _ in os.walk(prefix) if 'candela' in dirs and
                os.path.exists(os.path.join(root, 'candela', '__init__.py'))]
        if os.path.exists(os.path.join(build, 'python', 'candela', '__init__.py')):
            assert site, 'the Python module was built but not installed'
            code = ('import candela, numpy as np; s = candela.Scene(); '
                    'print("python", candela.__version__, '
                    's.render(width=8, height=8)["color"].shape)')
            print(run([python, '-c', code], env=dict(os.environ, PYTHONPATH=site[0]),
                      cwd=tmp).strip())

        needles = [os.path.realpath(source).encode(), os.path.realpath(build).encode()]
        bad = []
        for root, _, files in os.walk(prefix):
            for f in files:
                path = os.path.join(root, f)
                if os.path.islink(path):
                    continue
                data = open(path, 'rb').read()
                bad += [f'{os.path.relpath(path, prefix)} holds {n.decode()}' for n in needles
                        if n in data]
        for b in bad:
            print(b)
        if bad:
            sys.exit('installed files hold build-machine paths')
        print('installed files hold no source or build tree path')


if __name__ == '__main__':
    main()
