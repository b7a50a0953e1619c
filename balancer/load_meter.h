#pragma once
// A node's load measurement: what it feeds its LoadEstimator each iteration and the measured
// cost of each of its objects (ObjectCostWindow), from the stepping thread's scheduler
// statistics, its CPU clock and the CPU cgroup's quota and usage.
//
// Each iteration of the step loop:
//
//   meter.BeginComputation(ThreadCpuS());   // before the step's computation
//   ... compute (cpu_s of the thread's CPU time) ...
//   meter.EndIteration(first, cpu_s);       // after it: T = meter.load().iteration_s()
//   meter.AddObjectCost(i, cost_s);         // for each owned object
//
// Both are called on the stepping thread: its schedstat and CPU clock are the calling
// thread's. The sources are injected (LoadMeterSources) so that a test can drive them.
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "balancer/load_estimator.h"
#include "balancer/object_cost.h"
#include "common/cpu_clock.h"
#include "common/cpu_quota.h"

namespace dsim::balancer {

// What a LoadMeter reads. Each one left as it is is the real source.
struct LoadMeterSources {
  using Clock = std::chrono::steady_clock;
  // The calling thread's time on a CPU and waiting runnable since it started; none where the
  // kernel does not keep them.
  std::function<std::optional<Schedstat>()> schedstat = ThreadSchedstat;
  // The calling thread's CPU time (s).
  std::function<double()> thread_cpu_s = ThreadCpuS;
  // The cores the CPU cgroup's quota gives the group (0: none), and the group's CPU time (s;
  // < 0 where it is no longer readable). Empty: the meter's own CpuQuota.
  std::function<double()> quota_share;
  std::function<double()> group_cpu_s;
  std::function<Clock::time_point()> now = [] { return Clock::now(); };
  // The one warning (no schedstat). Empty: spdlog's warning.
  std::function<void(const std::string&)> warn;
};

class LoadMeter {
 public:
  using Clock = LoadMeterSources::Clock;
  // The quota's files are read again this often (a quota changed while the node runs), not
  // every iteration: two reads of a few us each would be a few % of a small scene's step.
  static constexpr std::chrono::milliseconds kQuotaRecheck{100};

  // name: what the warning starts with ("sim_node 3").
  explicit LoadMeter(std::string name, LoadMeterSources sources = {});
  LoadMeter(const LoadMeter&) = delete;
  LoadMeter& operator=(const LoadMeter&) = delete;

  // Before the iteration's computation: reads the quota's share (at most every kQuotaRecheck)
  // and, where there is a quota, the group's CPU time. EndIteration counts what the rest of the
  // group used while the stepping thread computed, the share a co-tenant takes while the node
  // competes with it (over the whole loop, a busy co-tenant also takes the quota the node
  // leaves while it waits at the gate, and the node looked up to 2x slower).
  // thread_cpu_s: the stepping thread's CPU time now (ThreadCpuS).
  void BeginComputation(double thread_cpu_s);
  // After the iteration's computation of cpu_s CPU seconds (the work): its speed from the
  // thread's schedstat since the last call (the whole loop: waits at the gate are blocked
  // time, in neither part) and the quota since BeginComputation, into load(). first: the
  // node's first iteration (its computation's CPU time stands for the time on a CPU, with no
  // wait; the work times start). Without schedstat: the computation's CPU time and no wait,
  // speed factor 1, T the CPU time (and one warning).
  void EndIteration(bool first, double cpu_s);
  // The owned set changed: the next EndIteration restarts the work times (the speed stays).
  void RestartSmoothing();

  // The objects' cost windows, by body index. ResizeObjects: n windows, none with a sample
  // (the samples held are forgotten). AddObject: one more (an object joined the world).
  void ResizeObjects(size_t n);
  void AddObject();
  // Object i's measured cost of this step (s; ObjectCostWindow::Add).
  void AddObjectCost(int i, double cost_s);
  // Forgets object i's samples (it changed hands).
  void ClearObjectCost(int i);
  size_t object_count() const { return object_costs_.size(); }
  const ObjectCostWindow& cost(int i) const { return object_costs_[static_cast<size_t>(i)]; }

  // The balancer's T = work_s x speed_factor.
  const LoadEstimator& load() const { return load_; }
  // The quota's share read now (cores; 0: none).
  double QuotaShare() const;
  // This process's CPU cgroup (its description for the log).
  const CpuQuota& quota() const { return cpu_quota_; }

 private:
  double GroupCpuS() const;

  std::string name_;
  LoadMeterSources sources_;
  CpuQuota cpu_quota_;
  std::vector<ObjectCostWindow> object_costs_;  // per body index: its measured cost
  bool restart_smoothing_ = false;
  LoadEstimator load_;
  double sched_on_cpu_s_ = 0, sched_wait_s_ = 0;  // the stepping thread's schedstat, last read
  // At the start of the iteration's computation: the quota's share (read when last checked),
  // the group's CPU time and the stepping thread's.
  double quota_share_ = 0, quota_group_cpu_s_ = -1, quota_thread_cpu_s_ = 0;
  bool quota_checked_ = false;
  Clock::time_point quota_checked_at_;
  // ... and at the end of the last iteration.
  double quota_loop_group_cpu_s_ = -1, quota_loop_thread_cpu_s_ = 0;
  Clock::time_point quota_loop_at_;
  bool schedstat_missing_logged_ = false;
};

}  // namespace dsim::balancer
