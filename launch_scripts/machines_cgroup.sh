# Emulated machines for launch scripts (sourced): each process in a CPU cgroup of its own with a
# quota of a core (v1 cpu.cfs_quota_us or v2 cpu.max), so that N processes are N machines of one
# set speed. Needs root (a writable cgroup). After sourcing:
#   dsim_machines_init QUOTA PERIOD_US   finds the cgroup tree (exits 1 where none is writable)
#   dsim_make_machines N                 makes machines 1..N (their groups go in $dsim_machine_groups)
#   dsim_in_machine K CMD ARGS...        runs CMD in machine K (exec: its pid is the caller's $!)
#   dsim_remove_machines                 kills what is left in them and removes them
dsim_machines_init() {
  dsim_machine_period_us=$2
  dsim_machine_quota_us=$(python3 -c "print(max(1000, round($1 * $2)))")
  if [ -w /sys/fs/cgroup/cpu ] && [ -f /sys/fs/cgroup/cpu/cpu.cfs_quota_us ]; then
    dsim_cg_kind=v1 dsim_cg_root=/sys/fs/cgroup/cpu
  elif [ -f /sys/fs/cgroup/cgroup.controllers ] && grep -qw cpu /sys/fs/cgroup/cgroup.controllers && [ -w /sys/fs/cgroup ]; then
    dsim_cg_kind=v2 dsim_cg_root=/sys/fs/cgroup
  else
    echo "$(basename "$0"): no writable CPU cgroup (/sys/fs/cgroup/cpu or cgroup v2 cpu.max); run as root" >&2
    exit 1
  fi
  # cgroup v1 may mount cpuacct apart from cpu: the process goes in both.
  dsim_acct_root=""
  [ "$dsim_cg_kind" = v1 ] && [ -w /sys/fs/cgroup/cpuacct ] &&
    [ "$(stat -c %i /sys/fs/cgroup/cpuacct)" != "$(stat -c %i /sys/fs/cgroup/cpu)" ] &&
    dsim_acct_root=/sys/fs/cgroup/cpuacct
  dsim_machine_groups=()
}

dsim_make_machines() {
  local n=$1 k g
  for k in $(seq 1 "$n"); do
    g=$dsim_cg_root/dsim_machine_$$_$k
    mkdir "$g"
    dsim_machine_groups+=("$g")
    if [ "$dsim_cg_kind" = v1 ]; then
      echo "$dsim_machine_period_us" >"$g/cpu.cfs_period_us"
      echo "$dsim_machine_quota_us" >"$g/cpu.cfs_quota_us"
      echo 262144 >"$g/cpu.shares"
    else
      grep -qw cpu "$dsim_cg_root/cgroup.subtree_control" || echo +cpu >"$dsim_cg_root/cgroup.subtree_control"
      echo "$dsim_machine_quota_us $dsim_machine_period_us" >"$g/cpu.max"
      echo 10000 >"$g/cpu.weight"
    fi
    if [ -n "$dsim_acct_root" ]; then
      mkdir "$dsim_acct_root/dsim_machine_$$_$k"
      dsim_machine_groups+=("$dsim_acct_root/dsim_machine_$$_$k")
    fi
  done
}

dsim_in_machine() {
  local k=$1 acct=""
  shift
  [ -n "$dsim_acct_root" ] && acct=$dsim_acct_root/dsim_machine_$$_$k
  exec sh -c 'echo $$ > "$0/cgroup.procs" && { [ -z "$1" ] || echo $$ > "$1/cgroup.procs"; } && shift && exec "$@"' \
    "$dsim_cg_root/dsim_machine_$$_$k" "$acct" "$@"
}

dsim_remove_machines() {
  local g
  for g in "${dsim_machine_groups[@]}"; do
    for _ in 1 2 3 4 5 6 7 8 9 10; do
      rmdir "$g" 2>/dev/null && break
      while read -r p; do kill -KILL "$p" 2>/dev/null || true; done <"$g/cgroup.procs"
      sleep 0.1
    done
  done
  dsim_machine_groups=()
}
