// predictor_node --sensor-id S [--leads 0.0333,0.0667] [--model kalman|multiple_model|...]
//                [--noise FILE] [--domain N] [--qos FILE] [--stats FILE]
// Subscribes to SensorSample, predicts sensor S's pose each lead ahead of every sample and
// publishes PredictedPose (one instance per lead) and the predictor's PredictionEvents
// (predictor/dds/predictor_node.h). Bad samples from the network are dropped, counted and
// logged once per kind.
#include <CLI/CLI.hpp>
#include <string>

#include "dds/process.h"
#include "predictor/dds/predictor_node.h"

int main(int argc, char** argv) {
  dsim::dds::Process process(
      "predictor_node",
      "predictor_node: Kalman-filtered poses of a tracked sensor, predicted a lead time ahead");
  CLI::App& app = process.app();
  dsim::PredictorNodeOptions o;
  std::string alarms = "bank";
  app.add_option("--sensor-id", o.sensor_id, "the sensor to predict")->required();
  app.add_option("--leads", o.leads_s, "lead times (s), comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 2.0));
  app.add_option("--model", o.model,
                 "kalman, multiple_model, constant_velocity, smooth_velocity, desp, hold");
  app.add_option("--noise", o.noise_file,
                 "noise model (YAML from dsim calibrate); default: the shipped one")
      ->check(CLI::ExistingFile);
  app.add_option("--max-gap", o.max_gap_s, "a longer drop-out restarts the filters (s)")
      ->check(CLI::PositiveNumber);
  app.add_option("--alarms", alarms,
                 "PredictionEvents from a multiple-model bank run beside the model (bank, default) "
                 "or from the model itself")
      ->check(CLI::IsMember({"bank", "model"}));
  app.add_option("--stats", o.stats_path, "write the input and output counts (JSON) here at exit");
  if (const auto rc = process.Parse(argc, argv, "predictor_node")) return *rc;
  o.bank_alarms = alarms == "bank";
  return process.RunNode<dsim::PredictorNode>(o, dsim::dds::FailureIf<dsim::dds::DdsError>);
}
