#include "predictor/evaluate.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace dsim::predictor {

EvalResult Evaluate(const Trace& trace, const EvalOptions& o) {
  EvalResult result;
  result.leads = o.leads;
  for (Model model : o.models) {
    SensorPredictor predictor(model, o.config);
    ModelScore score;
    score.model = model;
    std::vector<double> sum(o.leads.size(), 0.0);
    score.count.assign(o.leads.size(), 0);
    std::ofstream dump;
    if (!o.dump_dir.empty()) {
      const std::string path = o.dump_dir + "/" + ModelName(model) + ".csv";
      dump.open(path);
      if (!dump) throw std::runtime_error(path + ": cannot write");
      dump << "t,lead,x,y,z\n" << std::setprecision(10);
    }
    std::vector<Alarm> alarms;
    for (const TraceSample& s : trace.samples) {
      alarms.clear();
      if (!predictor.Add(s.t, s.position, trace.has_orientation ? &s.orientation : nullptr,
                         &alarms))
        continue;
      score.alarms += static_cast<long long>(alarms.size());
      if (!predictor.ready()) continue;
      for (size_t k = 0; k < o.leads.size(); ++k) {
        const Prediction p = predictor.Predict(o.leads[k]);
        if (dump)
          dump << s.t << ',' << o.leads[k] << ',' << p.position.x() << ',' << p.position.y() << ','
               << p.position.z() << '\n';
        Eigen::Vector3d truth;
        if (!trace.PositionAt(s.t + o.leads[k], o.max_truth_gap_s, &truth)) continue;
        sum[k] += (p.position - truth).squaredNorm();
        ++score.count[k];
      }
    }
    for (size_t k = 0; k < o.leads.size(); ++k)
      score.rms_m.push_back(score.count[k] ? std::sqrt(sum[k] / score.count[k]) : 0.0);
    score.stats = predictor.stats();
    result.models.push_back(score);
  }
  return result;
}

}  // namespace dsim::predictor
