#!/usr/bin/env bash
# Real GL 1.x programs packaged in Debian 12, captured and compared: issue 12 item 5 (docs/trace-import.md,
# "Real programs (Debian 12)").
#
# Needs (installs nothing): apitrace apitrace-tracers xvfb xauth mesa-utils xscreensaver-gl xscreensaver-gl-extra
# jq (results.json), and build/lampa built (cmake -S . -B build -G Ninja && ninja -C build).
#
# Usage, from the repository root:
#   tools/trace_programs.sh [-o OUTDIR] [-f FRAMES] [-t SECONDS] [-n N] [PROGRAM ...]
#     -o OUTDIR   where traces and compare folders go (default trace-programs-out)
#     -f FRAMES   frames to compare, comma-separated, from 0 (default 1,2,5; frame 0's snapshot is unreliable
#                 under Xvfb)
#     -t SECONDS  how long each program runs under apitrace before SIGINT (default 3; a capture with fewer
#                 frames than the last one compared is made once more, four times as long)
#     -n N        refusal chain: after a refusal of a top-level state call (not glBegin/glEnd, a vertex
#                 attribute, a GL 2+ call or a call inside a display list), drop every call of that name (of glClear, glEnable,
#                 glDisable: with those arguments) with `apitrace trim`
#                 and compare the trimmed trace again, up to N times (default 0). The trimmed trace is
#                 snapshotted itself, so each comparison is self-consistent; it answers "what would refuse
#                 next". A draw refused for its depth function or depth mask drops glDepthFunc / glDepthMask.
#                 Its lines are named PROGRAM~K (K names dropped) and their message starts with the dropped
#                 names and how many calls of each ("dropped glClear(GL_COLOR_BUFFER_BIT)*1 glLineWidth*2; ...").
#     PROGRAM     an xscreensaver hack (/usr/libexec/xscreensaver/NAME) or a program on PATH (glxgears);
#                 default: the list below
# Output, one line per program and frame (stdout; progress and tool output go to OUTDIR/*.log):
#   program frame status differing tieRule message
# status: pass | warn (lampa exact, the gl reference of the import not) | fail | error | skip; differing: pixels where lampa differs from the program's snapshot (- when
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
chain=0
while getopts "o:f:t:n:h" opt; do
    case $opt in
        o) out=$OPTARG ;;
        f) frames=$OPTARG ;;
        t) secs=$OPTARG ;;
        n) chain=$OPTARG ;;
        *) sed -n '2,/^set -u/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 2 ;;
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
with_xvfb=$PWD/tools/with_xvfb.sh
for tool in apitrace Xvfb jq; do
    command -v "$tool" > /dev/null || { echo "trace_programs.sh: $tool not installed" >&2; exit 2; }
done
mkdir -p "$out"
IFS=, read -r -a frame_list <<< "$frames"
last_frame=0
for f in "${frame_list[@]}"; do
    [[ $f =~ ^[0-9]+$ ]] || { echo "trace_programs.sh: -f $frames: frames are numbers from 0" >&2; exit 2; }
    [ "$f" -gt "$last_frame" ] && last_frame=$f
done
# The image hacks (gleidescope, photopile, ...) fork and exec xscreensaver-getimage (in the xscreensaver
# package, which xscreensaver-gl does not need). Without it the forked child's execvp fails and the child exits
# through apitrace's flush, writing its copy of the parent's trace buffer into the same file: "unknown event
# tag 6" (measured: gleidescope, 3 captures of 3). A stand-in that grabs nothing is exec'd instead; the hack
# draws its no-image fallback.
stand_in=$(cd "$out" && pwd)/.stand-in
mkdir -p "$stand_in"
command -v xscreensaver-getimage > /dev/null || {
    printf '#!/bin/sh\n# trace_programs.sh: a grabber that grabs nothing\nexit 1\n' > "$stand_in/xscreensaver-getimage"
    chmod +x "$stand_in/xscreensaver-getimage"
}
export PATH=$stand_in:$PATH

line() { printf '%s %s %s %s %s %s\n' "$@"; }

# compare_trace LABEL DIRNAME TRACE PREFIX: lampa compare into $out/DIRNAME, one line per frame.
compare_trace() {
    local label=$1 dir=$out/$2 trace=$3 prefix=$4 rc msg f
    rm -rf "$dir"
    "$lampa" compare "$trace" --frames "$frames" --out "$dir" > "$dir.compare.log" 2>&1
    rc=$?
    if [ ! -f "$dir/results.json" ]; then
        # Refused before any case ran (a frame past the end, an unreadable trace): lampa's last line says why.
        msg=$(grep -v '^\s*$' "$dir.compare.log" | tail -n 1)
        for f in "${frame_list[@]}"; do line "$label" "$f" error - - "${prefix}rc $rc: $msg"; done
        return
    fi
    for f in "${frame_list[@]}"; do
        jq -r --arg p "$label" --argjson f "$f" --arg pre "$prefix" '
            [.cases[] | select(.frame == $f)] | if length == 0 then "\($p) \($f) error - - \($pre)no case in results.json"
            else .[0] | "\($p) \($f) \(.status) \(.vsSnapshot.differing // "-") \(.snapshotTieRule.tieRulePixels // "-") " + $pre
                + (if (.status == "fail" or .status == "warn") and .glVsSnapshot != null then "glVsSnapshot \(.glVsSnapshot.differing); " else "" end)
                + ((.message // "") | gsub("\n"; " "))
            end' "$dir/results.json"
    done
}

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
    # Run in OUTDIR: a hack's forked child (gflux's, gleidescope's screen grabber) writes a trace of its own
    # into the working directory. A capture that lampa cannot read (apitrace itself then says "unknown event":
    # the program was stopped while a forked child wrote to the same file) is made again, three tries in all.
    # A readable capture with too few frames (a hack slow to draw its first: squirtorus drew none in 3 s) is
    # made once more, four times as long.
    readable=no cap=$secs
    for attempt in 1 2 3 4; do
        rm -f "$trace"
        (cd "$out" && "$with_xvfb" -s 800x600x24 -t $((cap + 60)) timeout -s INT "$cap" \
            apitrace trace "${api[@]}" -o "$p.trace" "$bin" "${args[@]}" > "$p.capture.log" 2>&1)
        # A hack that outlives its capture (an image grabber's forked child, a hack ignoring SIGINT) would run on
        # for the rest of the table and slow every later capture: stopped here.
        pkill -KILL -f "^$bin( |$)" 2>/dev/null || true
        [ -s "$trace" ] || continue
        if "$lampa" trace-info --frames "$trace" > "$out/$p.trace-info.txt" 2>&1; then
            readable=yes
            got=$(sed -n 's/^frames: \([0-9]*\).*/\1/p' "$out/$p.trace-info.txt" | head -n 1)
            if [ "$cap" = "$secs" ] && [ "${got:-0}" -le "$last_frame" ]; then
                echo "trace_programs.sh: $p: $got frames in $cap s; capturing again for $((cap * 4)) s" >&2
                cap=$((cap * 4))
                continue
            fi
            break
        fi
        echo "trace_programs.sh: $p: capture $attempt unreadable ($(tail -n 1 "$out/$p.trace-info.txt")); capturing again" >&2
    done
    if [ ! -s "$trace" ]; then
        for f in "${frame_list[@]}"; do line "$p" "$f" error - - "capture wrote no trace (see $out/$p.capture.log)"; done
        continue
    fi
    [ $readable = yes ] || echo "trace_programs.sh: $p: every capture unreadable; comparing the last" >&2
    compare_trace "$p" "$p" "$trace" ""
    dropped="" last=$out/$p
    for ((k = 1; k <= chain; k++)); do
        # The first error case's refusal: "TRACE: call N NAME: ..." (not one inside a list or a draw).
        msg=$(jq -r '[.cases[] | select(.status == "error") | .message // ""][0] // ""' "$last/results.json" 2> /dev/null)
        [[ $msg =~ :\ call\ ([0-9]+)\ (gl[A-Za-z0-9]+): ]] || break
        no=${BASH_REMATCH[1]} name=${BASH_REMATCH[2]}
        # A draw refused for a state the draw has: drop the call that set it.
        case $msg in
            *": a depth function other than GL_LESS"*) name=glDepthFunc ;;
            *": drawing with glDepthMask(GL_FALSE)"*) name=glDepthMask ;;
            *"(in list "*) break ;;
            *" glClear: "*) [[ $msg == *"clearing colour without depth or depth without colour"* ]] || break ;;
        esac
        [[ $name =~ ^gl(Begin|End|Vertex|Normal|Color[34]|TexCoord|Material|CallList|EvalCoord|ArrayElement|Draw) ]] && break
        # GL 2+ (a program that takes its shader path): not a GL 1.x program's refusal to follow.
        [[ $name =~ (Shader|Program|Uniform|AttribLocation|GenBuffers|BindBuffer|BufferData) ]] && break
        next=$out/$p~$k.trace
        rm -f "$next"
        # Every call of that name, or for glClear/glEnable/glDisable every call with the same arguments
        # ("N name(args)" starts a dump line).
        key="$name("
        if [[ $name =~ ^gl(Clear|Enable|Disable)$ ]]; then
            key=$(apitrace dump --calls="$no" "$trace" 2> /dev/null | awk -v n="$no" '$1 == n { sub(/^[0-9]+ /, ""); print; exit }')
        fi
        [ -n "$key" ] || break
        label=$(sed -E 's/\(([a-z]+ = )?/(/; s/, [a-z]+ = /, /g' <<< "$key")
        calls=$(apitrace dump "$trace" 2> /dev/null | awk -v k="$key" '{ t = $0; sub(/^[0-9]+ /, "", t) } index(t, k) == 1 { print $1 }')
        [ -n "$calls" ] || break
        set=$(awk 'BEGIN { s = 0 } { if ($1 > s) out = out (out ? "," : "") s "-" ($1 - 1); s = $1 + 1 }
                   END { print out (out ? "," : "") s "-4294967294" }' <<< "$calls")
        apitrace trim --calls="$set" -o "$next" "$trace" > "$out/$p~$k.trim.log" 2>&1 || break
        [ -s "$next" ] || break
        dropped="$dropped${label%(}*$(wc -l <<< "$calls") "
        trace=$next last=$out/$p~$k
        compare_trace "$p~$k" "$p~$k" "$trace" "dropped ${dropped% }; "
    done
done
exit 0
