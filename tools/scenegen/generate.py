#!/usr/bin/env python3
"""Writes every lampa scene (scenes/*.gltf + .bin) and scenes/README.md, deterministically.

  python3 tools/scenegen/generate.py            write all scenes
  python3 tools/scenegen/generate.py --check    regenerate in memory; exit 1 naming every committed file
                                                that differs or is missing
  python3 tools/scenegen/generate.py --only room --out /tmp/x   one scene, elsewhere
"""
import argparse
import os
import sys

sys.dont_write_bytecode = True  # keep the source tree free of __pycache__
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from scenedefs import SCENES  # noqa: E402
from scenedefs.readme import readme  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(HERE))


def build_all(only=None):
    """{relative file name: bytes} of every generated file, and the per-scene summaries for the README."""
    files, summaries = {}, []
    for module in SCENES:
        if only and module.NAME not in only:
            continue
        doc = module.build()
        gltf, binary = doc.write(module.NAME + ".bin")
        files[module.NAME + ".gltf"] = gltf
        files[module.NAME + ".bin"] = binary
        summaries.append((module, doc))
    if not only:
        files["README.md"] = readme(summaries).encode("utf-8")
    return files


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true", help="compare with the committed files, write nothing")
    ap.add_argument("--out", default=os.path.join(ROOT, "scenes"), help="output folder (default: scenes/)")
    ap.add_argument("--only", nargs="+", metavar="NAME", help="only these scenes (no README)")
    ap.add_argument("--list", action="store_true", help="print the scene names and exit")
    args = ap.parse_args()
    if args.list:
        print("\n".join(m.NAME for m in SCENES))
        return 0
    files = build_all(args.only)
    if args.check:
        bad = []
        for name, data in sorted(files.items()):
            path = os.path.join(args.out, name)
            try:
                with open(path, "rb") as f:
                    same = f.read() == data
            except FileNotFoundError:
                same = False
            if not same:
                bad.append(name)
        if not args.only:
            known = set(files)
            for name in sorted(os.listdir(args.out)):
                if name.endswith((".gltf", ".bin")) and name not in known:
                    bad.append(name + " (not made by the generator)")
        for name in bad:
            print(f"scenes differ from the generator: {os.path.join(args.out, name)}", file=sys.stderr)
        if bad:
            print("run: python3 tools/scenegen/generate.py", file=sys.stderr)
            return 1
        print(f"{len(files)} files match the generator")
        return 0
    os.makedirs(args.out, exist_ok=True)
    total = 0
    for name, data in sorted(files.items()):
        with open(os.path.join(args.out, name), "wb") as f:
            f.write(data)
        total += len(data)
    print(f"wrote {len(files)} files ({total / 1e6:.2f} MB) to {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
