#!/usr/bin/env bash
# Every script the README, .ci/run and the tests start is run by bash (its shebang says so) and parses under it:
# the build scripts source tools/ccache_env.sh, which uses bash arrays, and a /bin/sh (dash) script dies there
# with "source: not found" (stop 36's CI). tools/ccache_env.sh and tools/sanitized_build.sh are sourced only: no
# shebang, parsed all the same.
set -u
cd "$(dirname "$0")/../.."
failed=0
for script in .ci/run tools/*.sh tools/scenegen/*.sh; do
  case $script in
    tools/ccache_env.sh | tools/sanitized_build.sh)
      bash -n "$script" || { echo "$script: bash cannot parse it"; failed=1; }
      continue ;;
  esac
  first=$(head -n1 "$script")
  if [ "$first" != "#!/usr/bin/env bash" ] && [ "$first" != "#!/bin/bash" ]; then
    echo "$script: its first line is '$first', not a bash shebang"; failed=1
  fi
  if [ ! -x "$script" ]; then echo "$script: not executable"; failed=1; fi
  bash -n "$script" || { echo "$script: bash cannot parse it"; failed=1; }
done
[ "$failed" = 0 ] && echo "check_shells: every script runs under bash"
exit "$failed"
