#!/usr/bin/env python3
"""Process-level benchmark: `lampa render` against `lampa reference` (legacy GL on OSMesa), one run.

Usage: python3 tools/bench.py [--lampa build/lampa] [--runs 10] [--size 1280x720] [--json FILE]
For each case: process start to PNG written, median and min wall time over --runs runs, and peak RSS
(ru_maxrss of each child), for both renderers, and the ratio reference / lampa (> 1: lampa is faster).
Then lampa's memory over the driver's floor: the peak RSS of `vulkaninfo --summary` (the loader, lavapipe
and LLVM loaded, a device made, nothing compiled), where vulkaninfo is installed. Where f3d is installed and
DISPLAY names a server (`tools/with_xvfb.sh python3 tools/bench.py` gives one), the Duck is also rendered by
`f3d --output` at the same size, and lampa's time over f3d's is printed.
A report, not a gate: nothing here fails on a number. Per-frame ratios, measured interleaved in one process,
are `lampa bench SCENE...` (docs/performance.md); this script stays for process-level numbers.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORPUS = os.path.join(os.path.dirname(ROOT), "shared", "corpus", "valid")


def run_once(cmd):
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    err = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {err.strip()}")
    return wall, usage.ru_maxrss / 1024.0  # MiB


def measure(cmd, runs):
    walls, rss = [], []
    for _ in range(runs):
        w, r = run_once(cmd)
        walls.append(w)
        rss.append(r)
    return {"median_s": statistics.median(walls), "min_s": min(walls), "peak_rss_mib": max(rss)}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lampa", default=os.path.join(ROOT, "build", "lampa"))
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--json")
    args = ap.parse_args()

    cases = [("room (door)", os.path.join(ROOT, "scenes", "room.gltf"), ["--camera", "door"])]
    duck = os.path.join(CORPUS, "Duck", "glTF", "Duck.gltf")
    if os.path.exists(duck):
        cases.insert(0, ("Duck.gltf", duck, []))
    else:
        print("bench: skipped Duck.gltf: corpus not found", file=sys.stderr)

    results = []
    floor = None
    if shutil.which("vulkaninfo"):
        floor = measure(["vulkaninfo", "--summary"], args.runs)["peak_rss_mib"]
    else:
        print("bench: no driver floor: vulkaninfo not installed", file=sys.stderr)
    f3d = shutil.which("f3d") if os.environ.get("DISPLAY") else None
    if not f3d:
        print("bench: no f3d row: f3d not installed or no DISPLAY (tools/with_xvfb.sh gives one)", file=sys.stderr)
    width, height = args.size.split("x")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out.png")
        print(f"{'case':<14} {'renderer':<10} {'median s':>9} {'min s':>7} {'peak MiB':>9}")
        for name, scene, extra in cases:
            row = {"case": name}
            for label, sub in (("lampa", "render"), ("reference", "reference")):
                cmd = [args.lampa, sub, scene, "-o", out, "--size", args.size, *extra]
                if sub == "render":
                    cmd.append("-q")
                m = measure(cmd, args.runs)
                row[label] = m
                print(f"{name:<14} {label:<10} {m['median_s']:9.3f} {m['min_s']:7.3f} {m['peak_rss_mib']:9.1f}")
            row["time_ratio_reference_over_lampa"] = row["reference"]["median_s"] / row["lampa"]["median_s"]
            row["rss_ratio_reference_over_lampa"] = row["reference"]["peak_rss_mib"] / row["lampa"]["peak_rss_mib"]
            print(f"{name:<14} ratio reference/lampa: time {row['time_ratio_reference_over_lampa']:.2f}x, "
                  f"memory {row['rss_ratio_reference_over_lampa']:.2f}x")
            if floor is not None:
                row["lampa_over_driver_floor_mib"] = row["lampa"]["peak_rss_mib"] - floor
                print(f"{name:<14} lampa's peak RSS over the driver floor: {row['lampa_over_driver_floor_mib']:.1f} MiB")
            if f3d and name == "Duck.gltf":
                m = measure([f3d, "--output=" + os.path.join(tmp, "f3d.png"), f"--resolution={width},{height}", scene],
                            args.runs)
                row["f3d"] = m
                row["time_ratio_lampa_over_f3d"] = row["lampa"]["median_s"] / m["median_s"]
                print(f"{name:<14} {'f3d':<10} {m['median_s']:9.3f} {m['min_s']:7.3f} {m['peak_rss_mib']:9.1f}")
                print(f"{name:<14} ratio lampa/f3d: time {row['time_ratio_lampa_over_f3d']:.2f}x")
            results.append(row)
    if floor is not None:
        print(f"driver floor: vulkaninfo --summary peak RSS {floor:.1f} MiB")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"size": args.size, "runs": args.runs, "driver_floor_mib": floor, "cases": results}, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
