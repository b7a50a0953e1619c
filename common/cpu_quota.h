#pragma once
// The CPU quota of this process's cgroup and the CPU time its group uses, for the balancer's
// speed factor (balancer::QuotaSample). cgroup v2 (cpu.max, cpu.stat's usage_usec in the
// process's group) or v1 (cpu.cfs_quota_us / cpu.cfs_period_us of the `cpu` hierarchy's group,
// cpuacct.usage of the `cpuacct` hierarchy's group where the process is in one below the root).
// Where the group's usage cannot be read, the process's own CPU time stands for it (its other
// threads are then all the "others" the estimator sees). Files are opened once and re-read
// (a read renews them): the quota may be changed while the node runs.
#include <string>

namespace dsim {

class CpuQuota {
 public:
  // Finds the process's groups from `self_cgroup` (/proc/self/cgroup) under `root`
  // (/sys/fs/cgroup).
  explicit CpuQuota(const std::string& root = "/sys/fs/cgroup",
                    const std::string& self_cgroup = "/proc/self/cgroup");
  ~CpuQuota();
  CpuQuota(const CpuQuota&) = delete;
  CpuQuota& operator=(const CpuQuota&) = delete;

  // Cores the quota gives the group now (quota / period); 0 without a quota (none set, no
  // cgroup file system, an unreadable file).
  double Share() const;
  // The group's CPU time so far (s), or the process's where the group's is not readable; -1
  // when the group's file was readable and no longer is.
  double GroupCpuS() const;
  // What was found, for the log: "cgroup v1 /sys/fs/cgroup/cpu/x (usage: cpuacct)" and the like.
  const std::string& description() const { return description_; }

 private:
  int quota_fd_ = -1, period_fd_ = -1;  // v1: cfs_quota_us, cfs_period_us; v2: cpu.max in quota_fd_
  int usage_fd_ = -1;                   // v1: cpuacct.usage (ns); v2: cpu.stat (usage_usec)
  bool v2_ = false;
  std::string description_;
};

}  // namespace dsim
