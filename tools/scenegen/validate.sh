#!/usr/bin/env bash
# Runs the Khronos glTF-Validator over every scenes/*.gltf (one line per file) and exits 1 on any error.
# The validator (npm package gltf-validator, pinned) is installed once into build/node-validator/,
# which ignores itself in git. Usage: tools/scenegen/validate.sh [FILE.gltf...]
# Exit codes: 0 no errors, 1 a file has errors, 77 validator unavailable (no node/npm, or the install failed:
# ctest reports the test as skipped), 2 usage.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
VERSION="2.0.0-dev.3.10"
# In CI (CI=true) an unavailable validator is a failure, not a skip: CI must prove the scenes validate.
UNAVAILABLE=77
if [[ "${CI:-}" == "true" ]]; then UNAVAILABLE=1; fi
PREFIX="${LAMPA_VALIDATOR_DIR:-$ROOT/build/node-validator}"

command -v node >/dev/null || { echo "validate.sh: node not found" >&2; exit "$UNAVAILABLE"; }

installed="$(node -e "try{console.log(require('$PREFIX/node_modules/gltf-validator/package.json').version)}catch(e){}" 2>/dev/null || true)"
if [[ "$installed" != "$VERSION" ]]; then
  command -v npm >/dev/null || { echo "validate.sh: npm not found" >&2; exit "$UNAVAILABLE"; }
  mkdir -p "$PREFIX"
  printf '*\n' > "$PREFIX/.gitignore"
  echo "validate.sh: installing gltf-validator@$VERSION into $PREFIX" >&2
  npm install --prefix "$PREFIX" --no-save --no-audit --no-fund --loglevel=error "gltf-validator@$VERSION" >&2 ||
    { echo "validate.sh: could not install gltf-validator@$VERSION (offline?)" >&2; exit "$UNAVAILABLE"; }
fi

if [[ $# -gt 0 ]]; then
  files=("$@")
else
  shopt -s nullglob
  files=("$ROOT"/scenes/*.gltf)
fi
if [[ ${#files[@]} -eq 0 ]]; then
  echo "validate.sh: no scenes/*.gltf found" >&2
  exit 1
fi

NODE_PATH="$PREFIX/node_modules" exec node "$ROOT/tools/scenegen/validate.mjs" "$PREFIX/node_modules/gltf-validator" "${files[@]}"
