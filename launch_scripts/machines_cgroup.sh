# Emulated machines for launch scripts (sourced): each process in a CPU cgroup of its own with a
# quota of a core (v1 cpu.cfs_quota_us or v2 cpu.max) and the largest weight, so that it gets
# that much even while other processes keep the cores busy: N processes are N machines of set
# speed. Needs root (a writable cgroup tree). After sourcing:
#   dsim_cgroups_find                 finds the tree: sets dsim_cg_kind (v1|v2), dsim_cg_root and,
#                                     where v1 mounts cpuacct apart, dsim_acct_root; returns 1 if
#                                     none is writable
#   dsim_machines_init QUOTA PERIOD   the same, exiting 1 with a message where none is; N like
#                                     machines of QUOTA of a core (period PERIOD us) follow
#   dsim_make_machine NAME QUOTA      one machine: its groups in $dsim_machine_cpu and
#                                     $dsim_machine_acct ("" where cpuacct is not apart)
#   dsim_make_machines N              machines 1..N of the init's quota (dsim_machine_<pid>_<k>)
#   dsim_exec_in CPU ACCT CMD ARGS... runs CMD in the groups CPU and ACCT ("": none) in place of
#                                     the calling (sub)shell: `... &` leaves CMD's pid in $!
#   dsim_in_machine K CMD ARGS...     the same in machine K of dsim_make_machines
#   dsim_remove_machines              kills what is left in every machine made and removes them
dsim_machine_groups=()
dsim_cgroups_find() {
  dsim_cg_kind="" dsim_cg_root="" dsim_acct_root=""
  if [ -w /sys/fs/cgroup/cpu ] && [ -f /sys/fs/cgroup/cpu/cpu.cfs_quota_us ]; then
    dsim_cg_kind=v1 dsim_cg_root=/sys/fs/cgroup/cpu
    # A group's CPU usage is kept by cpuacct; where that is mounted apart from cpu, each
    # machine gets a cpuacct group beside its cpu group.
    [ -w /sys/fs/cgroup/cpuacct ] && [ -f /sys/fs/cgroup/cpuacct/cpuacct.usage ] &&
      [ ! -f "$dsim_cg_root/cpuacct.usage" ] && dsim_acct_root=/sys/fs/cgroup/cpuacct
  elif [ -f /sys/fs/cgroup/cgroup.controllers ] && grep -qw cpu /sys/fs/cgroup/cgroup.controllers &&
       [ -w /sys/fs/cgroup ]; then
    dsim_cg_kind=v2 dsim_cg_root=/sys/fs/cgroup
  fi
  [ -n "$dsim_cg_kind" ]
}

dsim_machines_init() {
  dsim_machine_quota=$1 dsim_machine_period_us=$2
  dsim_cgroups_find || {
    echo "$(basename "$0"): no writable CPU cgroup (/sys/fs/cgroup/cpu or cgroup v2 cpu.max); run as root" >&2
    exit 1
  }
}

dsim_make_machine() {
  local g=$dsim_cg_root/$1 q_us
  q_us=$(python3 -c "print(max(1000, round($2 * $dsim_machine_period_us)))")
  mkdir "$g"
  dsim_machine_groups+=("$g")
  if [ "$dsim_cg_kind" = v1 ]; then
    echo "$dsim_machine_period_us" >"$g/cpu.cfs_period_us"
    echo "$q_us" >"$g/cpu.cfs_quota_us"
    echo 262144 >"$g/cpu.shares"
  else
    grep -qw cpu "$dsim_cg_root/cgroup.subtree_control" || echo +cpu >"$dsim_cg_root/cgroup.subtree_control"
    echo "$q_us $dsim_machine_period_us" >"$g/cpu.max"
    echo 10000 >"$g/cpu.weight"
  fi
  dsim_machine_cpu=$g dsim_machine_acct=""
  if [ -n "$dsim_acct_root" ]; then
    dsim_machine_acct=$dsim_acct_root/$1
    mkdir "$dsim_machine_acct"
    dsim_machine_groups+=("$dsim_machine_acct")
  fi
}

dsim_make_machines() {
  local k
  for k in $(seq 1 "$1"); do dsim_make_machine "dsim_machine_$$_$k" "$dsim_machine_quota"; done
}

dsim_exec_in() {
  exec sh -c 'echo $$ > "$0/cgroup.procs" && { [ -z "$1" ] || echo $$ > "$1/cgroup.procs"; } && shift && exec "$@"' "$@"
}

dsim_in_machine() {
  local k=$1 acct=""
  shift
  [ -n "$dsim_acct_root" ] && acct=$dsim_acct_root/dsim_machine_$$_$k
  dsim_exec_in "$dsim_cg_root/dsim_machine_$$_$k" "$acct" "$@"
}

dsim_remove_machines() {
  local g
  for g in "${dsim_machine_groups[@]}"; do
    # A group can go once its processes are gone; any still there are killed.
    for _ in 1 2 3 4 5 6 7 8 9 10; do
      rmdir "$g" 2>/dev/null && break
      while read -r p; do kill -KILL "$p" 2>/dev/null || true; done <"$g/cgroup.procs"
      sleep 0.1
    done
    if [ -d "$g" ]; then echo "$(basename "$0"): could not remove $g" >&2; fi
  done
  dsim_machine_groups=()
}
