#!/usr/bin/python3
"""Reads a vCard with an independent parser (Debian's python3-vobject, as contact apps and CardDAV
servers use) and prints its properties as JSON: {"NAME": [value, ...], ...}, structured values as lists.
Usage: read_vcard.py <file>"""
import json
import sys

import vobject


def main():
    with open(sys.argv[1], 'rb') as f:
        raw = f.read()
    text = raw.decode('utf-8')  # strict: a split UTF-8 sequence fails here
    card = vobject.readOne(text)
    out = {}
    for line in card.getChildren():
        value = line.value
        if hasattr(value, 'family'):  # N
            value = [value.family, value.given, value.additional, value.prefix, value.suffix]
        elif hasattr(value, 'extended'):  # ADR
            value = [value.box, value.extended, value.street, value.city, value.region, value.code,
                     value.country]
        out.setdefault(line.name.upper(), []).append(value)
    json.dump(out, sys.stdout, ensure_ascii=False)
    return 0


if __name__ == '__main__':
    sys.exit(main())
