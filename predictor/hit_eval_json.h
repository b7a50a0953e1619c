#pragma once
// JSON of hit_eval's cancellation figures, for `dsim musicworld-eval` and musicworld_bench.
// Header-only: it needs nlohmann_json, which the predictor library itself does not.
#include <nlohmann/json.hpp>

#include "musicworld/strike_policy.h"
#include "predictor/hit_eval.h"

namespace dsim::predictor {

// The cancellations by reason, each with the distribution of its evidence's sigma
// (musicworld::CancelEvidence: standard deviations for an alarm, tolerances for a late
// arrival).
inline nlohmann::json CancellationsJson(const HitScore& r) {
  nlohmann::json out = nlohmann::json::object();
  for (auto reason : {musicworld::CancelReason::kBraking, musicworld::CancelReason::kNotReaching,
                      musicworld::CancelReason::kLateArrival}) {
    const CancelSummary c = SummariseCancellations(r.cancel_sigmas[static_cast<size_t>(reason)]);
    out[musicworld::CancelReasonName(reason)] = {{"count", c.count},
                                                 {"sigma_min", c.sigma_min},
                                                 {"sigma_median", c.sigma_median},
                                                 {"sigma_p90", c.sigma_p90},
                                                 {"sigma_max", c.sigma_max}};
  }
  return out;
}

}  // namespace dsim::predictor
