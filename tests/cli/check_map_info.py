#!/usr/bin/python3
"""Independent check of `waymark map-info --json`: reads each map's YAML and PGM with nothing but the
Python standard library, classifies every pixel by nav2's rule transcribed from nav2_map_server's
map_io.cpp (loadMapFromFile: GraphicsMagick quanta, strict thresholds), and compares the counts with what
waymark prints -- for the map's own YAML and for variants of it (other thresholds, negate, modes).
Usage: check_map_info.py <waymark> <maps-dir>..."""
import json
import os
import subprocess
import sys
import tempfile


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


MAX_RGB = 65535.0  # GraphicsMagick built with 16-bit quanta, as nav2 uses it


def quantum(v, maxval):
    # How GraphicsMagick holds a PGM sample: 8-bit v as 257 v, 16-bit as itself.
    return v * 257 if maxval == 255 else v if maxval == 65535 else int(MAX_RGB * v / maxval + 0.5)


def nav2_cell(v, maxval, mode, negate, occupied_thresh, free_thresh):
    # loadMapFromFile for a grey pixel: red = green = blue, no alpha channel in a PGM.
    channels = [quantum(v, maxval)] * 3
    shade = (sum(channels) / len(channels)) / MAX_RGB
    occ = shade if negate else 1.0 - shade
    if mode == 'raw':
        occ_percent = round(shade * 255)  # shade * 255 is within an ulp of a whole number: no ties
        return int(occ_percent) if 0 <= occ_percent <= 100 else -1
    if occupied_thresh < occ:
        return 100
    if occ < free_thresh:
        return 0
    if mode == 'trinary':
        return -1
    x = (occ - free_thresh) / (occupied_thresh - free_thresh) * 100.0
    return int(round(x))  # std::rint: to nearest, ties to even, as Python's round


def classify(values, maxval, fields):
    mode = fields.get('mode', 'trinary')
    negate = fields.get('negate', '0') in ('1', 'true', 'True')
    occ, free = float(fields['occupied_thresh']), float(fields['free_thresh'])
    counts = {'free': 0, 'occupied': 0, 'unknown': 0, 'partial': 0}
    cache = {}
    for v in values:
        if v not in cache:
            cache[v] = nav2_cell(v, maxval, mode, negate, occ, free)
        cell = cache[v]
        key = 'free' if cell == 0 else 'occupied' if cell == 100 else 'unknown' if cell < 0 else 'partial'
        counts[key] += 1
    return counts


# Each map is also checked under these (the map's own image, resolution and origin kept).
VARIANTS = [
    {'occupied_thresh': '1.0', 'free_thresh': '0.0'},  # nothing strictly beyond: all unknown in nav2
    {'occupied_thresh': '0.6', 'free_thresh': '0.2'},  # thresholds exactly on grey levels 102 and 204
    {'negate': '1'},
    {'mode': 'scale', 'occupied_thresh': '0.8', 'free_thresh': '0.2'},
    {'mode': 'raw'},
]


def write_yaml(path, fields):
    with open(path, 'w') as f:
        for key, value in fields.items():
            f.write(f'{key}: {value}\n')


def check(waymark, name, yaml_path, fields, image):
    width, height, maxval, values = read_pgm(image)
    expected = classify(values, maxval, fields)
    expected.update(width=width, height=height)
    if fields.get('mode', 'trinary') == 'trinary' and float(fields['occupied_thresh']) == 1.0 \
            and float(fields['free_thresh']) == 0.0 and expected['unknown'] != width * height:
        print(f'FAIL {name}: the oracle itself should find every cell unknown')
        return False
    out = subprocess.run([waymark, 'map-info', yaml_path, '--json'], capture_output=True, text=True)
    if out.returncode != 0:
        print(f'FAIL {name}: exit {out.returncode}: {out.stderr}')
        return False
    got = json.loads(out.stdout)
    origin = [float(x) for x in fields['origin'].strip('[]').split(',')]
    ok = all(got[k] == expected[k] for k in expected) and got['origin'] == origin \
        and abs(got['resolution'] - float(fields['resolution'])) < 1e-12
    print(('ok  ' if ok else 'FAIL') + f' {name}: {expected} origin {origin}')
    if not ok:
        print(f'     waymark said {got}')
    return ok


def main():
    waymark, folders = sys.argv[1], sys.argv[2:]
    failures = checked = 0
    with tempfile.TemporaryDirectory() as scratch:
        for folder in folders:
            for name in sorted(os.listdir(folder)):
                if not name.endswith('.yaml'):
                    continue
                yaml_path = os.path.join(folder, name)
                fields = read_yaml(yaml_path)
                image = os.path.abspath(os.path.join(folder, fields['image']))
                runs = [(name, yaml_path, fields)]
                for i, change in enumerate(VARIANTS):
                    variant = dict(fields, image=image, **change)
                    variant_path = os.path.join(scratch, f'{i}-{name}')
                    write_yaml(variant_path, variant)
                    runs.append((f'{name} with {change}', variant_path, variant))
                for label, path, run_fields in runs:
                    failures += not check(waymark, label, path, run_fields, image)
                    checked += 1
    if checked == 0:
        print('no maps found')
        return 1
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
