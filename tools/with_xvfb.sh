#!/usr/bin/env bash
# tools/with_xvfb.sh [-s WxHxDEPTH] [-t SECONDS] COMMAND [ARG...]
# Runs COMMAND with DISPLAY naming a private Xvfb server (screen WxHxDEPTH, default 1280x1024x24), stops the
# server afterwards and exits with COMMAND's status; 3 when Xvfb cannot start; 124 when -t SECONDS ran out
# (COMMAND is sent SIGTERM, then SIGKILL 10 s later).
#
# Why not `xvfb-run -a` (what the docs give users, and fine there): under a loaded machine its display-number
# search races with other servers starting at the same moment ("Xvfb failed to start"), and Debian 12's
# xvfb-run can wait forever when Xvfb's ready signal (SIGUSR1) arrives before the script reaches its `wait`
# (/usr/bin/xvfb-run lines 164-168) -- one such hang held a CI run until its 90 minutes ran out. Here Xvfb
# picks a free display itself and writes its number when it accepts connections (-displayfd), so there is
# nothing to race and nothing to wait for without a bound.
set -u
screen=1280x1024x24
limit=
while [ $# -gt 0 ]; do
    case "$1" in
        -s) screen=$2; shift 2 ;;
        -t) limit=$2; shift 2 ;;
        *) break ;;
    esac
done
if [ $# -eq 0 ]; then
    echo "usage: tools/with_xvfb.sh [-s WxHxDEPTH] [-t SECONDS] COMMAND [ARG...]" >&2
    exit 2
fi
command -v Xvfb >/dev/null || { echo "with_xvfb: Xvfb not installed (Debian: apt-get install xvfb)" >&2; exit 3; }
dir=$(mktemp -d "${TMPDIR:-/tmp}/lampa-xvfb.XXXXXX") || exit 3
Xvfb -displayfd 3 -screen 0 "$screen" -nolisten tcp 3>"$dir/display" >"$dir/log" 2>&1 &
xvfb=$!
stop() {
    kill "$xvfb" 2>/dev/null
    wait "$xvfb" 2>/dev/null
    rm -rf "$dir"
}
trap stop EXIT
display=
for _ in $(seq 3000); do  # 60 s at most, polled every 20 ms (Xvfb is ready after 20-60 ms here)
    display=$(grep -m1 -x '[0-9][0-9]*' "$dir/display" 2>/dev/null)
    [ -n "$display" ] && break
    if ! kill -0 "$xvfb" 2>/dev/null; then
        echo "with_xvfb: Xvfb failed to start: $(tail -n 3 "$dir/log")" >&2
        exit 3
    fi
    sleep 0.02
done
if [ -z "$display" ]; then
    echo "with_xvfb: Xvfb gave no display within 60 s: $(tail -n 3 "$dir/log")" >&2
    exit 3
fi
if [ -n "$limit" ]; then
    DISPLAY=":$display" timeout -k 10 "$limit" "$@"
else
    DISPLAY=":$display" "$@"
fi
