#!/usr/bin/env bash
# Network partitions of a shared world: 4 sim_nodes on scenes/bench_25.yaml, each in a network
# namespace of its own on one bridge, watched by `dsim check --history` from a fifth namespace
# that reaches them all; cuts made and healed with blackhole routes, the history checked by
# tools/partition_check.py (two owners at once, writes without a majority, objects lost after
# the heal, adoption time, nodes back after the heal). Scenarios (test/partition/partition_test.py
# --help describes them): two_two three_one one_one_two one_way flapping during_migration
# heal_after_adoption; `all` runs each in turn.
# Prints one JSON line per run on stdout (the driver's report: events, properties, dsim check's
# report, per node its exit and its log lines on offers, adoptions, yields and rejoins), and a
# summary line per run on stderr; every run's logs, metrics and history stay in
# DIR/<scenario>/<run>/.
# Exit status: 0 when every run passed, 1 when one failed, 2 on bad arguments, 77 when no run
# could start here (needs root and ip netns).
# Usage: launch_scripts/partition.sh [--scenario NAME|all (default all)] [--runs N (default 1)]
#        [--out DIR (default partition_out)] [--rate HZ (default 100)] [--mode async|sync]
set -euo pipefail
source "$(dirname "$0")/common.sh"
scenario=all runs=1 out=$DSIM_ROOT/partition_out rate=100 mode=async
all_scenarios="two_two three_one one_one_two one_way flapping during_migration heal_after_adoption"
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "partition.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$runs" in ''|*[!0-9]*|0) echo "partition.sh: --runs must be a positive integer, got '$runs'" >&2; exit 2 ;; esac
case "$mode" in async|sync) ;; *) echo "partition.sh: --mode must be async or sync, got '$mode'" >&2; exit 2 ;; esac
case "$rate" in ''|*[!0-9.]*) echo "partition.sh: --rate must be a positive number, got '$rate'" >&2; exit 2 ;; esac
if [ "$scenario" = all ]; then
  scenarios=$all_scenarios
else
  case " $all_scenarios " in
    *" $scenario "*) scenarios=$scenario ;;
    *) echo "partition.sh: unknown scenario '$scenario'; the scenarios are all $all_scenarios" >&2; exit 2 ;;
  esac
fi
[ "$(id -u)" = 0 ] || { echo "partition.sh: needs root for network namespaces (ip netns)" >&2; exit 77; }
command -v python3 >/dev/null || { echo "partition.sh: needs python3 (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
dsim_ensure_binaries sim_node dsim
mkdir -p "$out"

status=0 ran=0
for s in $scenarios; do
  for r in $(seq 1 "$runs"); do
    rc=0
    mkdir -p "$out/$s"
    python3 "$DSIM_ROOT/test/partition/partition_test.py" --bin "$DSIM_BIN" --scenario "$s" \
      --work "$out/$s/$r" --rate "$rate" --mode "$mode" --json 2>"$out/$s/$r.log" || rc=$?
    case $rc in
      0) ran=$(( ran + 1 )); echo "partition.sh: $s run $r: pass" >&2 ;;
      77) echo "partition.sh: $s run $r: skipped: $(tail -1 "$out/$s/$r.log")" >&2 ;;
      *) ran=$(( ran + 1 )); status=1
         echo "partition.sh: $s run $r: FAIL ($(grep -h 'FAIL\|partition_test:' "$out/$s/$r.log" | tail -1))" >&2 ;;
    esac
  done
done
[ "$ran" -gt 0 ] || exit 77
exit "$status"
