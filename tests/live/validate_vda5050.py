#!/usr/bin/python3
"""Validates VDA 5050 messages against the official schemas with an independent validator (Debian's
python3-jsonschema). Usage: validate_vda5050.py <schema> <file>...: a .json file holds one message, any
other file one message per line. Exits 1 on the first failure."""
import json
import sys

import jsonschema


def main():
    schema = json.load(open(sys.argv[1]))
    validator = jsonschema.Draft202012Validator(schema)
    for path in sys.argv[2:]:
        with open(path) as f:
            lines = [f.read()] if path.endswith('.json') else f.readlines()
            for number, line in enumerate(lines, 1):
                if not line.strip():
                    continue
                message = json.loads(line)
                errors = sorted(validator.iter_errors(message), key=lambda e: e.path)
                if errors:
                    print(f'{path}:{number}: {errors[0].message} at {list(errors[0].path)}')
                    return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
