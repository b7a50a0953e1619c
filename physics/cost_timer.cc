#include "physics/cost_timer.h"

#include <algorithm>
#include <numeric>
#include <utility>

#include "common/cpu_clock.h"

namespace dsim {

void OffCpuFrom(std::vector<double>* dt, double off_cpu_s) {
  std::vector<size_t> order(dt->size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(),
            [&](size_t x, size_t y) { return (*dt)[x] != (*dt)[y] ? (*dt)[x] > (*dt)[y] : x < y; });
  for (size_t k : order) {
    if (!(off_cpu_s > 0)) break;
    const double take = std::min(off_cpu_s, std::max(0.0, (*dt)[k]));
    (*dt)[k] -= take;
    off_cpu_s -= take;
  }
}

void CostTimer::Reset(size_t bodies) { costs_.assign(bodies, 0.0); }

void CostTimer::Start() {
  entries_.clear();
  dt_.clear();
  group_cpu0_ = ThreadCpuS();
  group_wall0_ = last_ = Clock::now();
}

double CostTimer::Item(int a, double share_a, int b, double share_b) {
  const Clock::time_point now = Clock::now();
  entries_.push_back({a, b, share_a, share_b});
  const double dt = std::chrono::duration<double>(now - last_).count();
  dt_.push_back(dt);
  last_ = now;
  if (std::chrono::duration<double>(now - group_wall0_).count() >= kGroupS) CloseGroup(now);
  return dt;
}

void CostTimer::Finish() {
  if (!entries_.empty()) CloseGroup(Clock::now());
}

void CostTimer::CloseGroup(Clock::time_point now) {
  const double cpu = ThreadCpuS();
  const double wall = std::chrono::duration<double>(now - group_wall0_).count();
  const double off_cpu = wall - (cpu - group_cpu0_);
  if (off_cpu > kMinOffCpuS) OffCpuFrom(&dt_, off_cpu);
  for (size_t k = 0; k < entries_.size(); ++k) {
    const Entry& e = entries_[k];
    for (const auto& [body, share] : {std::pair{e.a, e.share_a}, std::pair{e.b, e.share_b}}) {
      if (body < 0) continue;
      if (static_cast<size_t>(body) >= costs_.size()) costs_.resize(static_cast<size_t>(body) + 1);
      costs_[static_cast<size_t>(body)] += share * dt_[k];
    }
  }
  entries_.clear();
  dt_.clear();
  // The next group starts where this one ended. Its CPU time misses the reading's own (a
  // microsecond or two, in its wall time), far below kMinOffCpuS.
  group_cpu0_ = cpu;
  group_wall0_ = now;
}

}  // namespace dsim
