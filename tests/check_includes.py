#!/usr/bin/env python3
"""The layering check: every #include "lib/..." of a candela library header must name a library
that the including file's CMake target links (directly or through the libraries it links).

Usage: check_includes.py SOURCE_DIR LAYERS_FILE
LAYERS_FILE (written by CMake) has one line per target folder: "folder dep dep ...", where a dep
is a library name (src/<name>). A file belongs to the longest folder that contains it."""
import os
import re
import sys


def main():
    root, layers_file = sys.argv[1], sys.argv[2]
    deps = {}
    for line in open(layers_file):
        parts = line.split()
        if parts:
            deps[parts[0]] = parts[1:]

    def closure(names):
        seen, todo = set(), list(names)
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            todo += deps.get('src/' + n, [])
        return seen

    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    problems, checked = [], 0
    folders = sorted(deps, key=len, reverse=True)
    for top in ('src', 'apps', 'tests', 'bench'):
        if not any(f == top or f.startswith(top + '/') for f in folders):
            print(f'{top}/: not configured in this build (e.g. CANDELA_BENCH=OFF), not checked')
            continue
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if not n.endswith(('.h', '.cpp')):
                    continue
                path = os.path.join(dirpath, n)
                rel = os.path.relpath(path, root)
                owner = next((f for f in folders if rel.startswith(f + '/')), None)
                if owner is None:
                    problems.append(f'{rel}: belongs to no CMake target in {layers_file}')
                    continue
                allowed = closure(deps[owner])
                if owner.startswith('src/'):
                    allowed.add(owner[4:])
                for lineno, text in enumerate(open(path, encoding='utf-8'), 1):
                    m = include.match(text)
                    if not m:
                        continue
                    header = m.group(1)
                    lib = header.split('/')[0]
                    if '/' not in header or not os.path.exists(os.path.join(root, 'src', header)):
                        continue  # the file's own folder, or a test helper
                    checked += 1
                    if lib not in allowed:
                        problems.append(f'{rel}:{lineno}: includes "{header}" but its target '
                                        f'({owner}) does not link candela_{lib}')
    for p in problems:
        print(p)
    print(f'{checked} includes of library headers checked, {len(problems)} outside the layering')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
