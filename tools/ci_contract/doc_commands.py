#!/usr/bin/env python3
"""doc_commands.py docs/ci.md: parses every ```yaml block of the file (exit 1 naming the block when one is
not valid YAML) and prints each `lampa compare` command found in its run: steps and container args, one per
line, as written. tests/test_compare_ci.cpp runs them (docs/ci.md, "A CI job")."""
import re
import sys

import yaml

text = open(sys.argv[1]).read()
blocks = re.findall(r"```yaml\n(.*?)```", text, re.S)
if not blocks:
    sys.exit("no yaml blocks")


def walk(node):
    if isinstance(node, dict):
        for k, v in node.items():
            if k in ("run", "args") and isinstance(v, str) and "lampa compare" in v:
                yield v.strip()
            elif k == "args" and isinstance(v, list):
                for a in v:
                    if isinstance(a, str) and "lampa compare" in a:
                        yield a.strip()
            else:
                yield from walk(v)
    elif isinstance(node, list):
        for v in node:
            yield from walk(v)


for i, b in enumerate(blocks):
    try:
        doc = yaml.safe_load(b)
    except yaml.YAMLError as e:
        sys.exit(f"yaml block {i + 1}: {e}")
    for cmd in walk(doc):
        print(f"{i + 1}\t{cmd}")
