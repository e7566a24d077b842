#!/usr/bin/env python3
"""Builds docs/gallery.md: every scene in scenes/ rendered by lampa next to the GL reference.

Usage: python3 tools/gallery.py [--lampa build/lampa] [--size 320x180]
Runs `lampa compare scenes/*.gltf --out build/gallery-run`, copies each case's lampa image and reference
(gl convention) image into docs/gallery/, and writes docs/gallery.md with the measured differences.
"""
import argparse
import glob
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lampa", default=os.path.join(ROOT, "build", "lampa"))
    ap.add_argument("--size", default="320x180")
    args = ap.parse_args()

    scenes = sorted(glob.glob(os.path.join(ROOT, "scenes", "*.gltf")))
    run_dir = os.path.join(ROOT, "build", "gallery-run")
    rc = subprocess.call([args.lampa, "compare", *scenes, "--size", args.size, "--out", run_dir])
    if rc not in (0, 1):
        print(f"gallery: lampa compare failed with exit code {rc}", file=sys.stderr)
        return rc
    with open(os.path.join(run_dir, "results.json")) as f:
        results = json.load(f)

    out_dir = os.path.join(ROOT, "docs", "gallery")
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    lines = [
        "# Gallery: lampa next to the GL reference",
        "",
        "Every scene in `scenes/` at " + args.size + ", each named camera: lampa (Vulkan on lavapipe) on the left,",
        "the reference (legacy GL on OSMesa, plain GL convention) on the right. Regenerate with",
        "`python3 tools/gallery.py` after building (`./tools/setup.sh`). Differences are counted against the",
        "vulkan-convention reference (tie-rule pixels are only counted against the gl convention, see",
        "docs/exactness.md).",
        "",
        "| scene | camera | what it shows | lampa | reference (GL) | differing pixels |",
        "|---|---|---|---|---|---|",
    ]
    for case in results["cases"]:
        scene = os.path.relpath(case["scene"], ROOT) if os.path.isabs(case["scene"]) else case["scene"]
        stem = os.path.splitext(os.path.basename(scene))[0]
        cam = case.get("camera") or "auto"
        desc = ""
        try:
            with open(os.path.join(ROOT, scene)) as f:
                desc = json.load(f).get("asset", {}).get("extras", {}).get("description", "")
        except (OSError, ValueError):
            pass
        images = case.get("images", {})
        cells = []
        for key, suffix in (("lampa", "lampa"), ("referenceGl", "gl")):
            src = images.get(key)
            if not src:
                cells.append("(none)")
                continue
            name = f"{stem}-{cam}-{suffix}.png"
            shutil.copyfile(os.path.join(run_dir, src), os.path.join(out_dir, name))
            cells.append(f"![{stem} {cam} {suffix}](gallery/{name})")
        diff = case.get("message", "") if case.get("status") == "error" else str(
            case.get("vsVulkan", {}).get("differing", "?"))
        lines.append(f"| `{stem}` | {cam} | {desc} | {cells[0]} | {cells[1]} | {diff} |")
    with open(os.path.join(ROOT, "docs", "gallery.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"gallery: wrote docs/gallery.md ({len(results['cases'])} cases)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
