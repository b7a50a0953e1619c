#pragma once
// CLOCK_REALTIME in int64 nanoseconds, the time base of SensorSample, PredictedPose,
// PredictionEvent and SoundEvent (docs/architecture.md, "Topics": time).
#include <chrono>
#include <cstdint>

namespace dsim {

inline int64_t RealtimeNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace dsim
