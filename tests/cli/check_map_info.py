#!/usr/bin/python3
"""Independent check of `waymark map-info --json`: reads each map's YAML and PGM with nothing but the
Python standard library, applies DESIGN.md §3 (trinary / scale / raw, negate, thresholds), and compares
the counts with what waymark prints. Usage: check_map_info.py <waymark> <maps-dir>..."""
import json
import os
import subprocess
import sys


def read_yaml(path):
    # The sample maps use flat "key: value" lines; origin is a flow list.
    fields = {}
    with open(path) as f:
        for line in f:
            line = line.split('#', 1)[0].strip()
            if ':' not in line:
                continue
            key, value = (s.strip() for s in line.split(':', 1))
            fields[key] = value
    return fields


def read_pgm(path):
    with open(path, 'rb') as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b'#':
            while data[pos:pos + 1] != b'\n':
                pos += 1
            continue
        start = pos
        while not data[pos:pos + 1].isspace():
            pos += 1
        tokens.append(data[start:pos])
    magic, width, height, maxval = tokens[0], int(tokens[1]), int(tokens[2]), int(tokens[3])
    pos += 1
    if magic == b'P5':
        size = 2 if maxval > 255 else 1
        raw = data[pos:pos + width * height * size]
        values = list(raw) if size == 1 else [raw[i] << 8 | raw[i + 1] for i in range(0, len(raw), 2)]
    else:
        values = [int(t) for t in data[pos:].split()]
    return width, height, maxval, values


def classify(values, maxval, fields):
    mode = fields.get('mode', 'trinary')
    negate = fields.get('negate', '0') in ('1', 'true', 'True')
    occ, free = float(fields['occupied_thresh']), float(fields['free_thresh'])
    counts = {'free': 0, 'occupied': 0, 'unknown': 0, 'partial': 0}
    for v in values:
        if mode == 'raw':
            cell = int(v / maxval * 255 + 0.5)
            cell = cell if 0 <= cell <= 100 else -1
        else:
            p = v / maxval if negate else (maxval - v) / maxval
            if p >= occ:
                cell = 100
            elif p <= free:
                cell = 0
            elif mode == 'trinary':
                cell = -1
            else:
                cell = int((p - free) / (occ - free) * 100 + 0.5)
        key = 'free' if cell == 0 else 'occupied' if cell == 100 else 'unknown' if cell < 0 else 'partial'
        counts[key] += 1
    return counts


def main():
    waymark, folders = sys.argv[1], sys.argv[2:]
    failures = checked = 0
    for folder in folders:
        for name in sorted(os.listdir(folder)):
            if not name.endswith('.yaml'):
                continue
            yaml_path = os.path.join(folder, name)
            fields = read_yaml(yaml_path)
            width, height, maxval, values = read_pgm(os.path.join(folder, fields['image']))
            expected = classify(values, maxval, fields)
            expected.update(width=width, height=height)
            out = subprocess.run([waymark, 'map-info', yaml_path, '--json'], capture_output=True, text=True)
            if out.returncode != 0:
                print(f'FAIL {name}: exit {out.returncode}: {out.stderr}')
                failures += 1
                continue
            got = json.loads(out.stdout)
            origin = [float(x) for x in fields['origin'].strip('[]').split(',')]
            ok = all(got[k] == expected[k] for k in expected) and got['origin'] == origin \
                and abs(got['resolution'] - float(fields['resolution'])) < 1e-12
            print(('ok  ' if ok else 'FAIL') + f' {name}: {expected} origin {origin}')
            if not ok:
                print(f'     waymark said {got}')
                failures += 1
            checked += 1
    if checked == 0:
        print('no maps found')
        return 1
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
