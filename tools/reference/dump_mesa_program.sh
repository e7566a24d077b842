#!/usr/bin/env bash
# Dev tool: saves the vertex program(s) Mesa generates for a scene's fixed-function state.
#
#   tools/reference/dump_mesa_program.sh SCENE.gltf [OUTDIR] [-- extra `lampa reference` options]
#
# Runs `lampa reference` with ST_DEBUG=nir (Mesa 22.3 prints every shader "NIR before handing off to driver"
# to stderr) and keeps the vertex programs named ARB<n> (the ones ffvertex_prog.c builds from the GL state;
# one per distinct state key, in the order the draws first need them). For each it writes
#   OUTDIR/vs_<n>.nir   the program as Mesa printed it
#   OUTDIR/vs_<n>.txt   a compact form: ubo loads named U<vec4 index>, constants inlined (needs python3)
# and prints a one-line operation count per program. LAMPA (default build/lampa) selects the binary.
set -euo pipefail

usage() { echo "usage: $0 SCENE.gltf [OUTDIR] [-- lampa-reference-options...]" >&2; exit 2; }
[ $# -ge 1 ] || usage
scene=$1; shift
outdir=${1:-mesa_programs/$(basename "${scene%.*}")}
[ $# -ge 1 ] && shift
[ "${1:-}" = "--" ] && shift
lampa=${LAMPA:-build/lampa}
[ -x "$lampa" ] || { echo "$0: $lampa is not built (set LAMPA=path/to/lampa)" >&2; exit 2; }

mkdir -p "$outdir"
rm -f "$outdir"/vs_*.nir "$outdir"/vs_*.txt
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# GALLIUM_DRIVER is pinned like the reference itself; a 64x64 target keeps the run short.
GALLIUM_DRIVER=${GALLIUM_DRIVER:-llvmpipe} ST_DEBUG=nir "$lampa" reference "$scene" -o "$tmp/out.png" \
    --size 64x64 "$@" >/dev/null 2>"$tmp/stderr" || { cat "$tmp/stderr" >&2; exit 1; }

# Split the log into shaders; keep MESA_SHADER_VERTEX ones named ARB*.
awk -v dir="$tmp" '
    /^NIR before handing off to driver:/ { n++; file = dir "/shader_" n; next }
    n { print > file }
' "$tmp/stderr"
count=0
for f in "$tmp"/shader_*; do
    [ -e "$f" ] || continue
    grep -q '^shader: MESA_SHADER_VERTEX' "$f" || continue
    grep -q '^name: ARB' "$f" || continue
    cp "$f" "$outdir/vs_$count.nir"
    count=$((count + 1))
done

compact() {
    python3 - "$1" <<'PY'
import re, sys
const, ubo, out = {}, {}, []
for ln in open(sys.argv[1]).read().split('\n'):
    ln = ln.strip()
    m = re.match(r'vec\d+ 32 (ssa_\d+) = load_const \((0x[0-9a-f]+) = ([-\d.e+]+)\)', ln)
    if m:
        const[m.group(1)] = (int(m.group(2), 16), m.group(3)); continue
    m = re.match(r'vec4 32 (ssa_\d+) = intrinsic load_ubo \((ssa_\d+), (ssa_\d+)\)', ln)
    if m and m.group(3) in const:
        ubo[m.group(1)] = 'U%d' % (const[m.group(3)][0] // 16); continue
    if not ln.startswith(('vec', 'intrinsic store', 'decl_var')) or 'deref_var' in ln:
        continue
    def name(mm):
        s, sw = mm.group(1), mm.group(2) or ''
        if s in ubo: return ubo[s] + sw
        if s in const: return const[s][1]
        return s + sw
    out.append(re.sub(r'^vec\d+ 32 ', '', re.sub(r'(ssa_\d+)(\.[xyzw]+)?', name, ln)))
print('\n'.join(out))
PY
}

for ((i = 0; i < count; i++)); do
    f="$outdir/vs_$i.nir"
    command -v python3 >/dev/null && compact "$f" >"$outdir/vs_$i.txt"
    ops=$(grep -oE '= (fmul|fadd|fneg|frsq|fsqrt|frcp|fpow|fmax|fmin|flt32|fge32|b32csel|b2f32|fabs)' "$f" |
          sed 's/= //' | sort | uniq -c | awk '{printf "%s %s, ", $2, $1}')
    echo "$f: ${ops%, }"
done
[ "$count" -gt 0 ] || { echo "$0: no ARB vertex program in the log (is this Mesa 22.3 with ST_DEBUG?)" >&2; exit 1; }
