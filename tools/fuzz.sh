#!/usr/bin/env bash
# Fuzzes lampa's input readers with libFuzzer (clang, ASan + UBSan): the glTF loader (JSON and GLB), the
# PNG reader, the state file, the LAMPA_fixed_function reader, the apitrace reader and importer (with a
# structure-aware mutator), the views file and a shard's results.json through the merge
# (tests/fuzz/fuzz_targets.h). docs/reliability.md, "Fuzzing".
#   tools/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default: 30 s each, every target)
# Seeds: the project's scenes and seeds (tests/fuzz/seeds), the kept regressions, and ../shared/corpus
# when present; dictionaries for the JSON targets in tests/fuzz/dicts. Each target's growing corpus lives in build-fuzz/corpus/<target> (kept between runs: a
# long run continues where the last stopped). A crash, leak, timeout or out-of-memory input is copied to
# tests/fuzz/regressions/<target>/ (ctest replays it: FuzzRegressions.*) and the script exits 1.
# Prints one machine-readable line per target: "fuzz: <target> runs=N cov=C ft=F corpus=K crashes=0".
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(gltf png state extension trace views shard)
dir=build-fuzz
corpus_root=../shared/corpus

if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not found (tools/setup.sh installs clang and libclang-rt-14-dev)" >&2
  exit 2
fi
echo "fuzz: building ${targets[*]} with clang in $dir/"
source tools/ccache_env.sh  # ccache when present: a rebuild after a small change is quick
source tools/sanitized_build.sh  # the build tools/check_sanitize.sh makes whole (after it, nothing to build here)
sanitized_configure "$dir"
ninja -C "$dir" -j "${JOBS:-2}" $(printf 'fuzz_%s ' "${targets[@]}") >/dev/null

seed() {  # seed TARGET FILE...: copies files into the target's corpus under content names
  local t=$1; shift
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$dir/corpus/$t/seed-$(sha1sum "$f" | cut -c1-16)"
  done
}
# One target: seeds, the run, its report (stdout), 1 when it crashed or failed.
fuzz_one() {
  local t=$1
  mkdir -p "$dir/corpus/$t" "$dir/artifacts/$t"
  seed "$t" tests/fuzz/regressions/"$t"/* tests/fuzz/seeds/"$t"/*
  case $t in
    gltf)
      seed gltf scenes/*.gltf
      if [ -d "$corpus_root" ]; then
        mapfile -d '' files < <(find "$corpus_root" \( -name '*.gltf' -o -name '*.glb' \) -size -512k -print0)
        seed gltf "${files[@]}"
      fi ;;
    png)
      seed png docs/gallery/demo_diffuse-main-gl.png docs/gallery/room-door-lampa.png
      if [ -d "$corpus_root" ]; then
        mapfile -d '' files < <(find "$corpus_root" -name '*.png' -size -256k -print0)
        seed png "${files[@]}"
      fi ;;
    extension)
      python3 - "$dir/corpus/extension" scenes/*.gltf <<'PY'
import json, sys, hashlib, os
out = sys.argv[1]
for p in sys.argv[2:]:
    d = json.load(open(p))
    s = {}
    ext = lambda o: (o or {}).get("extensions", {}).get("LAMPA_fixed_function")
    if d.get("scenes") and ext(d["scenes"][0]) is not None: s["scene"] = ext(d["scenes"][0])
    if d.get("materials") and ext(d["materials"][0]) is not None: s["material"] = ext(d["materials"][0])
    lights = d.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
    if lights and ext(lights[0]) is not None: s["light"] = ext(lights[0])
    t = json.dumps(s).encode()
    open(os.path.join(out, "seed-" + hashlib.sha1(t).hexdigest()[:16]), "wb").write(t)
PY
      ;;
  esac
  dict=()  # keys and edge values of a JSON input (tests/fuzz/dicts/<target>.dict), when there is one
  [ -f tests/fuzz/dicts/"$t".dict ] && dict=(-dict=tests/fuzz/dicts/"$t".dict)
  log="$dir/fuzz-$t.log"
  echo "fuzz: $t for ${seconds}s ($(ls "$dir/corpus/$t" | wc -l) inputs to start)"
  set +e
  # -close_fd_mask=1: the targets' own stdout (the merge's summary line) is not the log's business.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    "$dir/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=1048576 \
    -close_fd_mask=1 "${dict[@]}" -artifact_prefix="$dir/artifacts/$t/" -print_final_stats=1 "$dir/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -o 'cov: [0-9]*' | grep -o '[0-9]*' || echo 0)
  ft=$(echo "$last" | grep -o 'ft: [0-9]*' | grep -o '[0-9]*' || echo 0)
  found=0
  for a in "$dir"/artifacts/"$t"/*; do
    [ -f "$a" ] || continue
    mkdir -p tests/fuzz/regressions/"$t"
    cp "$a" tests/fuzz/regressions/"$t"/
    rm -f "$a"
    found=$((found + 1))
  done
  echo "fuzz: $t runs=$runs cov=$cov ft=$ft corpus=$(ls "$dir/corpus/$t" | wc -l) crashes=$found"
  if [ $rc -ne 0 ] || [ $found -ne 0 ]; then
    echo "fuzz: $t FAILED (exit $rc); the input is in tests/fuzz/regressions/$t/, the log in $log:"
    grep -E 'ERROR|SUMMARY|==[0-9]+==' "$log" | head -20 || true
    return 1
  fi
}

# The targets JOBS at a time (each fuzzer is one process on one core; every run takes its `seconds`), each
# report printed whole, in order.
status=0
jobs_max=${JOBS:-2}
for ((first = 0; first < ${#targets[@]}; first += jobs_max)); do
  batch=("${targets[@]:first:jobs_max}")
  pids=()
  for t in "${batch[@]}"; do
    fuzz_one "$t" > "$dir/fuzz-$t.report" 2>&1 &
    pids+=($!)
  done
  for i in "${!batch[@]}"; do
    wait "${pids[$i]}" || status=1
    cat "$dir/fuzz-${batch[$i]}.report"
  done
done
exit $status
