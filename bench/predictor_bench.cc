// Predictor cost (not a test): one sample through each model plus three predictions (the
// leads 1/30, 1/15, 1/10 s), Google Benchmark. JSON: predictor_bench --benchmark_format=json.
#include <benchmark/benchmark.h>

#include "predictor/predictors.h"
#include "predictor/synthetic.h"

namespace {

void UpdateAndThreePredictions(benchmark::State& state) {
  namespace pr = dsim::predictor;
  const pr::Model model = pr::AllModels()[static_cast<size_t>(state.range(0))];
  pr::SyntheticOptions o;
  o.name = "circle";
  o.duration_s = 20;
  const pr::Trace trace = pr::MakeSynthetic(o).trace;
  pr::PredictorConfig config;
  pr::SensorPredictor predictor(model, config);
  std::vector<pr::Alarm> alarms;
  size_t k = 0;
  double t_offset = 0;
  for (auto _ : state) {
    if (k == trace.samples.size()) {
      k = 0;
      t_offset += trace.duration() + 0.01;
    }
    const pr::TraceSample& s = trace.samples[k++];
    alarms.clear();
    predictor.Add(s.t + t_offset, s.position, &s.orientation, &alarms);
    for (double lead : {1.0 / 30, 1.0 / 15, 1.0 / 10}) {
      benchmark::DoNotOptimize(predictor.Predict(lead));
      benchmark::DoNotOptimize(predictor.PredictOrientation(lead));
    }
  }
  state.SetLabel(pr::ModelName(model));
}
BENCHMARK(UpdateAndThreePredictions)->DenseRange(0, 5);

}  // namespace

BENCHMARK_MAIN();
