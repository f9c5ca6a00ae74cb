#!/usr/bin/env python3
"""Validates Sentinel JSON files against docs/sentinel.schema.json.

Usage: validate.py SCHEMA FILE...  Exit status 0 when every file is valid, 1 when any is not
(each error printed with the path of the offending member), 2 when the schema itself is
broken. An independent check of what the tool writes: Python's jsonschema, not our code.
"""
import json
import sys

import jsonschema


def main(argv):
    with open(argv[1], encoding="utf-8") as f:
        schema = json.load(f)
    try:
        jsonschema.Draft202012Validator.check_schema(schema)
    except jsonschema.SchemaError as e:
        print(f"{argv[1]}: not a valid JSON Schema: {e.message}")
        return 2
    validator = jsonschema.Draft202012Validator(schema)
    failed = False
    for name in argv[2:]:
        with open(name, encoding="utf-8") as f:
            document = json.load(f)
        errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
        for e in errors[:10]:
            where = "/".join(str(p) for p in e.absolute_path) or "(top level)"
            print(f"{name}: {where}: {e.message}")
        failed = failed or bool(errors)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
