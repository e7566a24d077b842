# Sourced by the build scripts (tools/setup.sh, tools/check_sanitize.sh, tools/fuzz.sh), from the repository root.
# With ccache installed (tools/setup.sh installs it), every compile goes through it, and a fresh clone reuses the
# objects of an earlier build on this machine whose sources and flags were the same: paths under the repository
# are hashed relative to it (CCACHE_BASEDIR) and the build folder's own path is left out of the hash
# (CCACHE_NOHASHDIR). Sets lampa_launcher, the CMake arguments that select it (empty without ccache).
lampa_launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  lampa_launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
