#pragma once
// The predictor_node process as a class (configure in the constructor, Run(), Stop()), so that
// a test can run it in-process beside its own writers and readers.
//
// Subscribes to SensorSample, and for each sample of its sensor (others are ignored) that
// passes wire::ValidateSensorSample and the predictor's own input checks (finite, time after
// the previous sample) publishes the predicted pose one lead ahead for every lead
// (PredictedPose, one instance per lead: target_t = sample_t + lead), the multiple-model
// bank's short-memory estimate of the sensor now (lead 0, unless a lead of 0 is asked for),
// and the alarms of the multiple-model bank (section 3.3) that runs beside the model
// (PredictionEvent) or of the model itself. The per-sample work runs in Fast DDS's receive thread
// as each sample arrives: the latency of a prediction is what matters. A bad sample is dropped,
// counted per reason and logged once (stats()["rejected"]).
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dds/discovery_options.h"

namespace dsim {

struct PredictorNodeOptions {
  uint32_t sensor_id = 0;
  std::vector<double> leads_s = {1.0 / 30, 1.0 / 15};  // each in [0, 2] s; at least one
  std::string model = "multiple_model";                // predictor::ParseModel's names
  std::string noise_file;   // noise model YAML (dsim calibrate); "": the shipped one
  double max_gap_s = 0.25;  // a longer drop-out restarts the filters
  bool bank_alarms = true;  // alarms from a bank beside the model, else the model's own
  std::string stats_path;   // write stats() here (one JSON line) when Run ends
  int domain = 0;
  std::string qos_file;  // "": the shipped profiles
  dds::DiscoveryOptions discovery;
};

class PredictorNode {
 public:
  // Loads the noise model, builds the predictor (and the bank) and creates the DDS entities;
  // from then on samples are predicted as they come. Throws std::invalid_argument (bad
  // options: no lead, a lead out of range, an unknown model), the noise model's errors, or
  // dds::DdsError.
  explicit PredictorNode(const PredictorNodeOptions& options);
  ~PredictorNode();
  PredictorNode(const PredictorNode&) = delete;
  PredictorNode& operator=(const PredictorNode&) = delete;

  // Waits until Stop(), then deletes the DDS entities (no sample is handled after), logs and
  // writes the stats. Returns the process exit code (0).
  int Run();
  // Asks Run() to return (thread- and signal-safe).
  void Stop();

  // Samples of this sensor seen, accepted, gaps, jumps, bad quaternions, rejected (by reason),
  // poses and events published. Complete once Run() has returned.
  nlohmann::json stats() const;
  // The SensorSample writers its reader has matched (0 until Run() has created it): a reader
  // drops the samples of a writer it has not matched yet, though that writer may already see
  // the reader.
  int sensor_writers_matched() const;
  // The PredictedPose readers its pose writer has matched: a best-effort writer sends nothing
  // to a reader it has not matched yet, though that reader may already see the writer.
  int pose_readers_matched() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsim
