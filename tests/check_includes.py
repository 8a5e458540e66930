#!/usr/bin/env python3
"""The layering check: every #include "lib/..." of a candela library header must name a library
that the including file's CMake target links (directly or through the libraries it links), and
the public API's clients include nothing of the internals.

Usage: check_includes.py SOURCE_DIR LAYERS_FILE
LAYERS_FILE (written by CMake) has one line per target folder: "folder dep dep ...", where a dep
is a library name (src/<name>), or "folder @public" for a folder that may include only the public
headers <candela/...> (include/candela itself, apps/candela, python): there every include is a
public header that exists in include/candela, a header of the folder itself ("x.h" beside the
file), or a system or third-party header (<vector>, <CLI/CLI.hpp>, <pybind11/...>), never a
header of src/. A file belongs to the longest folder that contains it."""
import os
import re
import sys

PUBLIC = '@public'


def main():
    root, layers_file = sys.argv[1], sys.argv[2]
    deps = {}
    for line in open(layers_file):
        parts = line.split()
        if parts:
            deps[parts[0]] = parts[1:]
    libraries = {d[4:] for d in deps if d.startswith('src/')}

    def closure(names):
        seen, todo = set(), list(names)
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            todo += deps.get('src/' + n, [])
        return seen

    include = re.compile(r'^\s*#\s*include\s+([<"])([^">]+)[">]')
    problems, checked = [], 0
    folders = sorted(deps, key=len, reverse=True)
    public_headers = set(os.listdir(os.path.join(root, 'include', 'candela')))
    public_headers |= {n[:-3] for n in public_headers if n.endswith('.h.in')}  # configured ones
    for top in ('src', 'apps', 'tests', 'bench', 'include', 'python'):
        if not any(f == top or f.startswith(top + '/') for f in folders) and top != 'include':
            print(f'{top}/: not configured in this build (e.g. CANDELA_BENCH=OFF), not checked')
            continue
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for n in names:
                if not n.endswith(('.h', '.cpp', '.h.in')):
                    continue
                path = os.path.join(dirpath, n)
                rel = os.path.relpath(path, root)
                owner = next((f for f in folders if rel.startswith(f + '/')), None)
                if owner is None:
                    problems.append(f'{rel}: belongs to no CMake target in {layers_file}')
                    continue
                public_client = deps[owner] == [PUBLIC]
                allowed = set() if public_client else closure(deps[owner])
                if owner.startswith('src/'):
                    allowed.add(owner[4:])
                for lineno, text in enumerate(open(path, encoding='utf-8'), 1):
                    m = include.match(text)
                    if not m:
                        continue
                    quote, header = m.group(1), m.group(2)
                    lib = header.split('/')[0]
                    internal = '/' in header and lib in libraries and \
                        os.path.exists(os.path.join(root, 'src', header))
                    if public_client:
                        checked += 1
                        if lib == 'candela' and '/' in header:
                            if quote != '<' or header.split('/', 1)[1] not in public_headers:
                                problems.append(f'{rel}:{lineno}: "{header}" is not a public '
                                                f'header <candela/...> of include/candela')
                        elif internal:
                            problems.append(f'{rel}:{lineno}: includes "{header}" of src/; '
                                            f'{owner} may include only <candela/...> headers')
                        elif quote == '"' and not os.path.exists(os.path.join(dirpath, header)):
                            problems.append(f'{rel}:{lineno}: "{header}" is neither beside the '
                                            f'file nor a public <candela/...> header')
                        continue
                    if quote != '"' or not internal:
                        continue  # the file's own folder, a test helper, a system header
                    checked += 1
                    if lib not in allowed:
                        problems.append(f'{rel}:{lineno}: includes "{header}" but its target '
                                        f'({owner}) does not link candela_{lib}')
    for p in problems:
        print(p)
    print(f'{checked} includes checked, {len(problems)} outside the layering')
    return 1 if problems else 0


if __name__ == '__main__':
    sys.exit(main())
