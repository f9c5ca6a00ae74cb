#!/usr/bin/env python3
"""Writes fuzz/dictionaries/*.dict: the words each reader knows, so that libFuzzer's mutations
reach past "unknown key". Run from the repository root after a reader learns a key:
    python3 fuzz/make_dictionaries.py build/sentinel
Scenario keys come from the readers' check_keys() calls, result keys from the JSON schema,
command words from the tool's own help."""
import json
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
out = root / "fuzz" / "dictionaries"
out.mkdir(exist_ok=True)


def write(name, words):
    def quoted(w):  # libFuzzer's dictionary syntax: C-like escapes inside double quotes
        return '"' + w.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\x0a") + '"'
    lines = [quoted(w) for w in sorted(set(words)) if w]
    (out / f"{name}.dict").write_text(
        f"# Written by fuzz/make_dictionaries.py: the words the {name} fuzz target's reader knows.\n"
        + "\n".join(lines) + "\n")


def check_keys(paths):
    words = []
    for p in paths:
        for call in re.findall(r"check_keys\([^;]*\{([^}]*)\}", (root / p).read_text()):
            words += re.findall(r'"([^"]+)"', call)
    return words


numbers = ["0", "-0", "1", "-1", "0.5", "1e-12", "1e308", "-1e308", "5e-324", "1e-3", "1e3",
           "nan", "NaN", ".nan", "inf", ".inf", "-.inf", "Infinity", "null", "true", "false"]
yaml_syntax = [": ", "- ", "[", "]", "{", "}", ", ", "#", "&a ", "*a", "!!float ", "~", "'", "---"]
scenario_words = check_keys(["src/io/scenario_io.cpp", "src/closed_loop/closed_loop_settings_io.cpp"])
policies = ["isaacs", "straight", "noisy", "scripted", "0=", "1=", ":0.3:0.5", "scripted:1,1;2,2"]
write("scenario_reader", scenario_words + numbers + yaml_syntax + policies)

schema = json.loads((root / "docs" / "sentinel.schema.json").read_text())
keys, enums = [], []


def walk(node):
    if isinstance(node, dict):
        for k, v in node.items():
            if k in ("properties", "patternProperties") and isinstance(v, dict):
                keys.extend(v.keys())
            if k == "enum" and isinstance(v, list):
                enums.extend(str(x) for x in v)
            if k == "const":
                enums.append(str(v))
            walk(v)
    elif isinstance(node, list):
        for v in node:
            walk(v)


walk(schema)
json_syntax = ["{", "}", "[", "]", ":", ",", '"', "[0, 0]", "[[0, 0]]"]
write("result_reader", [f'"{k}":' for k in keys] + enums + numbers + json_syntax)
write("waypoint_list", numbers + ["[", "]", ",", "[0, 0]", "[5, 5]", "[2.5, 2.5]", "{", "}",
                                  '"waypoints":'])

tool = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "sentinel")
help_text = subprocess.run([tool, "--help"], capture_output=True, text=True).stdout
commands = re.findall(r"^  ([a-z]+)\s{2,}", help_text, re.M)
flags = []
for c in commands:
    sub = subprocess.run([tool, c, "--help"], capture_output=True, text=True).stdout
    flags += re.findall(r"(--[a-z][a-z-]*)", sub)
    flags += re.findall(r"^  (-[a-z]),", sub, re.M)
write("cli_args", commands + flags + numbers + ["\n", "plan.json", "scenario.yaml", "out.svg",
                                                "-", "0=straight", "1,0", "k=1.1:2", "5x3", "1/2"])
