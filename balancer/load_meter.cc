#include "balancer/load_meter.h"

#include <spdlog/spdlog.h>

#include <utility>

namespace dsim::balancer {

LoadMeter::LoadMeter(std::string name, LoadMeterSources sources)
    : name_(std::move(name)), sources_(std::move(sources)) {}

void LoadMeter::BeginComputation(double thread_cpu_s) {
  const Clock::time_point now = sources_.now();
  if (!quota_checked_ || now - quota_checked_at_ > kQuotaRecheck) {
    quota_share_ = QuotaShare();
    quota_checked_ = true;
    quota_checked_at_ = now;
  }
  if (quota_share_ <= 0) return;
  quota_group_cpu_s_ = GroupCpuS();
  quota_thread_cpu_s_ = thread_cpu_s;
}

void LoadMeter::EndIteration(bool first, double cpu_s) {
  double on_cpu = 0, wait = 0;
  if (const std::optional<Schedstat> s = sources_.schedstat()) {
    on_cpu = first ? cpu_s : s->on_cpu_s - sched_on_cpu_s_;
    wait = first ? 0.0 : s->runnable_wait_s - sched_wait_s_;
    sched_on_cpu_s_ = s->on_cpu_s;
    sched_wait_s_ = s->runnable_wait_s;
  } else {
    if (!schedstat_missing_logged_) {
      const std::string text = name_ + ": no /proc/thread-self/schedstat; the speed factor stays 1";
      if (sources_.warn)
        sources_.warn(text);
      else
        spdlog::warn("{}", text);
      schedstat_missing_logged_ = true;
    }
    on_cpu = cpu_s;
    wait = 0;
  }
  // The quota: what the group used besides the stepping thread during the computation
  // (BeginComputation), while the thread competed for it.
  QuotaSample quota;
  if (quota_share_ > 0) {
    const double group = GroupCpuS(), thread = sources_.thread_cpu_s();
    if (group >= 0 && quota_group_cpu_s_ >= 0) {
      quota.share = quota_share_;
      quota.others_compute_s = (group - quota_group_cpu_s_) - (thread - quota_thread_cpu_s_);
      quota.thread_compute_s = thread - quota_thread_cpu_s_;
      if (quota_loop_group_cpu_s_ >= 0) {
        quota.others_loop_s =
            (group - quota_loop_group_cpu_s_) - (thread - quota_loop_thread_cpu_s_);
        quota.loop_s = std::chrono::duration<double>(sources_.now() - quota_loop_at_).count();
      }
    }
    quota_loop_group_cpu_s_ = group;
    quota_loop_thread_cpu_s_ = thread;
    quota_loop_at_ = sources_.now();
  }
  load_.Add(cpu_s, on_cpu, wait, first || restart_smoothing_, quota);
  restart_smoothing_ = false;
}

void LoadMeter::RestartSmoothing() { restart_smoothing_ = true; }

void LoadMeter::ResizeObjects(size_t n) { object_costs_.assign(n, {}); }

void LoadMeter::AddObject() { object_costs_.emplace_back(); }

void LoadMeter::AddObjectCost(int i, double cost_s) {
  object_costs_[static_cast<size_t>(i)].Add(cost_s);
}

void LoadMeter::ClearObjectCost(int i) { object_costs_[static_cast<size_t>(i)].Clear(); }

double LoadMeter::QuotaShare() const {
  return sources_.quota_share ? sources_.quota_share() : cpu_quota_.Share();
}

double LoadMeter::GroupCpuS() const {
  return sources_.group_cpu_s ? sources_.group_cpu_s() : cpu_quota_.GroupCpuS();
}

}  // namespace dsim::balancer
