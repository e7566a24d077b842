#!/usr/bin/env bash
# Real GL 1.x programs packaged in Debian 12, captured and compared: issue 12 item 5 (docs/trace-import.md,
# "Real programs (Debian 12)").
#
# Needs (installs nothing): apitrace apitrace-tracers xvfb xauth mesa-utils xscreensaver-gl xscreensaver-gl-extra
# jq (results.json), and build/lampa built (cmake -S . -B build -G Ninja && ninja -C build).
#
# Usage, from the repository root:
#   tools/trace_programs.sh [-o OUTDIR] [-f FRAMES] [-t SECONDS] [PROGRAM ...]
#     -o OUTDIR   where traces and compare folders go (default trace-programs-out)
#     -f FRAMES   frames to compare, comma-separated, from 0 (default 1,2,5; frame 0's snapshot is unreliable
#                 under Xvfb)
#     -t SECONDS  how long each program runs under apitrace before SIGINT (default 3)
#     PROGRAM     an xscreensaver hack (/usr/libexec/xscreensaver/NAME) or a program on PATH (glxgears);
#                 default: the list below
# Output, one line per program and frame (stdout; progress and tool output go to OUTDIR/*.log):
#   program frame status differing tieRule message
# status: pass | fail | error | skip; differing: pixels where lampa differs from the program's snapshot (- when
# not drawn); tieRule: how many of them are tie-rule pixels (-); message: lampa's message, or, for a failure,
# the gl-convention reference's differing pixels against the snapshot ("glVsSnapshot N"), then lampa's message.
# Exit 0 when it ran (whatever the cases' results); 2 for bad usage or no build/lampa.
#
# xscreensaver 6 hacks make their context through EGL (libEGL): they are traced with `apitrace trace --api egl`
# (otherwise no context call is recorded) and lampa compare snapshots them with eglretrace. The hacks are
# random (no seed option): each run draws a different scene, the refusals stay the same.
set -u

out=trace-programs-out
frames=1,2,5
secs=3
while getopts "o:f:t:h" opt; do
    case $opt in
        o) out=$OPTARG ;;
        f) frames=$OPTARG ;;
        t) secs=$OPTARG ;;
        *) sed -n '2,25p' "$0"; exit 2 ;;
    esac
done
shift $((OPTIND - 1))

programs=("$@")
if [ ${#programs[@]} -eq 0 ]; then
    programs=(glxgears gears morph3d superquadrics rubik sierpinski3d menger spheremonics cubenetic sproingies
              moebius stairs pipes boxed glknots cage lament engine atlantis glhanoi polyhedra dangerball cube21
              queens)
fi

lampa=build/lampa
[ -x "$lampa" ] || { echo "trace_programs.sh: $lampa not found (build first; run from the repository root)" >&2; exit 2; }
for tool in apitrace xvfb-run jq; do
    command -v "$tool" > /dev/null || { echo "trace_programs.sh: $tool not installed" >&2; exit 2; }
done
mkdir -p "$out"
IFS=, read -r -a frame_list <<< "$frames"

line() { printf '%s %s %s %s %s %s\n' "$@"; }

for p in "${programs[@]}"; do
    bin=/usr/libexec/xscreensaver/$p
    [ -x "$bin" ] || bin=$(command -v "$p" 2> /dev/null || true)
    if [ -z "$bin" ] || [ ! -x "$bin" ]; then
        for f in "${frame_list[@]}"; do line "$p" "$f" skip - - "not installed"; done
        continue
    fi
    api=()
    if ldd "$bin" 2> /dev/null | grep -q 'libEGL\.so'; then api=(--api egl); fi
    case $p in
        glxgears) args=(-geometry 320x240) ;;
        *) args=(-window -geometry 320x240) ;;
    esac
    trace=$out/$p.trace
    rm -f "$trace"
    xvfb-run -a -s "-screen 0 800x600x24" timeout -s INT "$secs" \
        apitrace trace "${api[@]}" -o "$trace" "$bin" "${args[@]}" > "$out/$p.capture.log" 2>&1
    if [ ! -s "$trace" ]; then
        for f in "${frame_list[@]}"; do line "$p" "$f" error - - "capture wrote no trace (see $out/$p.capture.log)"; done
        continue
    fi
    "$lampa" trace-info --frames "$trace" > "$out/$p.trace-info.txt" 2>&1
    rm -rf "${out:?}/$p"
    "$lampa" compare "$trace" --frames "$frames" --out "$out/$p" > "$out/$p.compare.log" 2>&1
    rc=$?
    results=$out/$p/results.json
    if [ ! -f "$results" ]; then
        # Refused before any case ran (a frame past the end, an unreadable trace): lampa's last line says why.
        msg=$(grep -v '^\s*$' "$out/$p.compare.log" | tail -n 1)
        for f in "${frame_list[@]}"; do line "$p" "$f" error - - "rc $rc: $msg"; done
        continue
    fi
    for f in "${frame_list[@]}"; do
        jq -r --arg p "$p" --argjson f "$f" '
            [.cases[] | select(.frame == $f)] | if length == 0 then "\($p) \($f) error - - no case in results.json"
            else .[0] | "\($p) \($f) \(.status) \(.vsSnapshot.differing // "-") \(.snapshotTieRule.tieRulePixels // "-") "
                + (if .status == "fail" and .glVsSnapshot != null then "glVsSnapshot \(.glVsSnapshot.differing); " else "" end)
                + ((.message // "") | gsub("\n"; " "))
            end' "$results"
    done
done
exit 0
