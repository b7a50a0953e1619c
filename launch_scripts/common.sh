# Sourced by the launch scripts: paths and the build step they share.
# DSIM_BUILD_DIR: the build tree (default build/ in the repository); binaries in $DSIM_BUILD_DIR/bin.
# DSIM_SKIP_INSTALL=1: do not run install_deps.sh (packages already present).
DSIM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DSIM_BUILD_DIR=${DSIM_BUILD_DIR:-$DSIM_ROOT/build}
DSIM_BIN=$DSIM_BUILD_DIR/bin
DSIM_JOBS=${DSIM_JOBS:-$(nproc)}

dsim_install_deps() {
  if [ "${DSIM_SKIP_INSTALL:-0}" != "1" ]; then
    bash "$DSIM_ROOT/launch_scripts/install_deps.sh"
  fi
}

dsim_configure() {
  local generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  if [ ! -f "$DSIM_BUILD_DIR/CMakeCache.txt" ]; then
    cmake -S "$DSIM_ROOT" -B "$DSIM_BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@"
  fi
}

dsim_build() {
  dsim_configure "$@"
  cmake --build "$DSIM_BUILD_DIR" -j "$DSIM_JOBS"
}

# Builds only when one of the named binaries is missing.
dsim_ensure_binaries() {
  for b in "$@"; do
    if [ ! -x "$DSIM_BIN/$b" ]; then
      dsim_install_deps
      dsim_build
      return
    fi
  done
}

# The port of a `dsim bridge` started in the background (pid $1) with its stdout in file $2
# and its stderr in file $3, once it listens (at most 30 s); exits the script, showing the
# bridge's log, if it stops or does not listen.
dsim_bridge_port() {
  local pid=$1 out=$2 log=$3 port
  for _ in $(seq 1 300); do
    [ -s "$out" ] && break
    kill -0 "$pid" 2>/dev/null || { cat "$log" >&2; exit 1; }
    sleep 0.1
  done
  port=$(head -1 "$out" | jq -r .port)
  [ -n "$port" ] && [ "$port" != "null" ] || { echo "$(basename "$0"): the bridge did not listen" >&2; cat "$log" >&2; exit 1; }
  echo "$port"
}

# Stops what the script started: on exit, Ctrl-C or SIGTERM every pid in the array `pids`
# (append each background child to it) is killed and waited for, and the folders given here
# are removed. Sets pids=().
dsim_cleanup_on_exit() {
  pids=()
  dsim_cleanup_dirs=("$@")
  trap dsim_cleanup EXIT INT TERM
}
dsim_cleanup() {
  dsim_stop_children
  for d in "${dsim_cleanup_dirs[@]}"; do rm -rf "$d"; done
}
# Kills and waits for every pid in `pids`, then empties it.
dsim_stop_children() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
}
