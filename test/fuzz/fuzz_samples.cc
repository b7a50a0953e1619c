// libFuzzer target: the sensor-sample front end of the predictor (SensorPredictor), which
// validates every tracker sample (NaN, infinities, time going back, non-unit quaternions,
// gaps and jumps) before a filter sees it. Whatever the samples, a prediction must be finite
// and a predicted orientation a unit quaternion.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "predictor/noise_model.h"
#include "predictor/predictors.h"
#include "test/fuzz/fuzz_input.h"

namespace pr = dsim::predictor;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  dsim::fuzz::Input in(data, size);
  const auto& models = pr::AllModels();
  const pr::Model model = models[in.Byte() % models.size()];
  pr::PredictorConfig config;
  config.noise = pr::DefaultNoiseModel();
  pr::SensorPredictor predictor(model, config);
  double t = 1.0;
  std::vector<pr::Alarm> alarms;
  while (in.remaining() >= 8) {
    const uint8_t how = in.Byte();
    // Mostly plausible samples (so the filters run), sometimes any bit pattern.
    double sample_t;
    Eigen::Vector3d p;
    if (how & 1) {
      sample_t = in.RawDouble();
      p = {in.RawDouble(), in.RawDouble(), in.RawDouble()};
    } else {
      t += in.InRange(-0.01, 0.3);
      sample_t = t;
      p = {in.InRange(-3, 3), in.InRange(-3, 3), in.InRange(-3, 3)};
    }
    Eigen::Quaterniond q;
    const bool with_q = how & 2;
    if (with_q) {
      if (how & 4) {
        q = Eigen::Quaterniond(in.RawDouble(), in.RawDouble(), in.RawDouble(), in.RawDouble());
      } else {
        q = Eigen::Quaterniond(in.InRange(-1, 1), in.InRange(-1, 1), in.InRange(-1, 1),
                               in.InRange(-1, 1));
        if (q.norm() > 1e-6) q.normalize();
      }
    }
    alarms.clear();
    predictor.Add(sample_t, p, with_q ? &q : nullptr, &alarms);
    for (const pr::Alarm& a : alarms) {
      if (!std::isfinite(a.t)) std::abort();
    }
    if (predictor.ready()) {
      for (double lead : {0.0, 1.0 / 30, 1.0 / 15}) {
        const pr::Prediction pred = predictor.Predict(lead);
        if (!pred.position.allFinite() || !pred.velocity.allFinite() ||
            !pred.position_covariance.allFinite())
          std::abort();
        if (predictor.has_orientation()) {
          const Eigen::Quaterniond po = predictor.PredictOrientation(lead);
          if (!po.coeffs().allFinite() || std::abs(po.norm() - 1.0) > 1e-6) std::abort();
        }
      }
    }
  }
  return 0;
}
