#!/usr/bin/env bash
# How much of each import-trace budget captured traces use (docs/reliability.md, "Limits": the defaults of
# engine/gl_import/import_limits.h come from these numbers times a margin).
#
# Usage, from the repository root with build/lampa built:
#   tools/trace_budgets.sh TRACE...
# e.g. after `tools/trace_programs.sh -o tp` (which leaves tp/PROGRAM.trace): tools/trace_budgets.sh tp/*.trace
#
# Each trace is imported at its last complete frame (so every frame before it runs too) with every budget
# raised to its ceiling and --skip-unsupported (so that a call lampa does not reproduce does not end the count
# early); a trace refused as malformed prints its message instead. Output, one line per trace, then the most of
# each column:
#   trace frame calls/frame lists/frame listExpansion listedCalls draws vertices texelBytes seconds maxRssKiB
# Exit 0 when it ran; 2 for bad usage or no build/lampa.
set -u

lampa=build/lampa
[ -x "$lampa" ] || { echo "trace_budgets.sh: $lampa not found (build first; run from the repository root)" >&2; exit 2; }
[ $# -gt 0 ] || { sed -n '2,/^set -u/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 2; }
command -v /usr/bin/time > /dev/null || { echo "trace_budgets.sh: /usr/bin/time not installed (Debian: time)" >&2; exit 2; }

# Every budget at its ceiling (the rows of importLimitTable(), engine/gl_import/import_limits.cpp).
export LAMPA_MAX_TRACE_FRAME_CALLS=$((1 << 40)) LAMPA_MAX_TRACE_FRAME_LIST_CALLS=$((1 << 40)) \
    LAMPA_MAX_TRACE_LIST_EXPANSION=$((1 << 48)) LAMPA_MAX_TRACE_LISTED_CALLS=$((1 << 32)) \
    LAMPA_MAX_TRACE_FRAME_DRAWS=$((1 << 32)) LAMPA_MAX_TRACE_FRAME_VERTICES=$((1 << 32)) \
    LAMPA_MAX_TRACE_TEXEL_BYTES=$((1 << 40))

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
max=(0 0 0 0 0 0 0)
printf '%s\n' "trace frame calls/frame lists/frame listExpansion listedCalls draws vertices texelBytes seconds maxRssKiB"
for trace in "$@"; do
    name=$(basename "$trace" .trace)
    frames=$("$lampa" trace-info "$trace" 2> /dev/null | sed -n 's/^frames: \([0-9]*\).*/\1/p')
    frame=$(( ${frames:-0} > 1 ? frames - 2 : 0 ))  # the last swap may be cut: the frame before it
    /usr/bin/time -o "$work/time" -f '%e %M' "$lampa" import-trace "$trace" -o "$work/frame.gltf" --frame "$frame" \
        --skip-unsupported > "$work/out" 2> "$work/err"
    used=$(sed -n 's/^lampa: budgets used: \([0-9]*\) calls and \([0-9]*\) list calls in one frame at most, \([0-9]*\) calls run from display lists, \([0-9]*\) calls held in lists, \([0-9]*\) draws, \([0-9]*\) vertices, \([0-9]*\) texel bytes$/\1 \2 \3 \4 \5 \6 \7/p' "$work/out")
    if [ -z "$used" ]; then
        echo "$name $frame refused: $(grep -v '^skipped' "$work/err" | tail -n 1)"
        continue
    fi
    echo "$name $frame $used $(tail -n 1 "$work/time")"  # the export may still refuse the frame
    read -r -a u <<< "$used"
    for i in "${!u[@]}"; do (( u[i] > max[i] )) && max[i]=${u[i]}; done
done
echo "most - ${max[*]}"
