#!/usr/bin/env python3
"""validate_json.py SCHEMA FILE...: exit 0 when every FILE is valid, else 1 naming each error (python3-jsonschema)."""
import json
import sys

import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
bad = 0
for path in sys.argv[2:]:
    for e in validator.iter_errors(json.load(open(path))):
        bad += 1
        print(f"{path}: {'/'.join(str(p) for p in e.absolute_path)}: {e.message}")
sys.exit(1 if bad else 0)
