// The MusicWorld samples of the node (thesis 3.3-3.4): predicted poses and the predictors'
// alarms taken from the readers and handed to the MusicWorld agent (sim_node/music_agent.h).
#include "common/realtime.h"
#include "sim_node/dds/sim_node_impl.h"
#include "wire/predictor_wire.h"

namespace dsim {

void SimNode::Impl::ProcessPoses() {
  if (!io.pose_r) return;
  PredictedPose p;
  SampleInfo info;
  while (io.pose_r->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const std::string why = music->OnPose(p, RealtimeNowNs());
    if (!why.empty())
      Reject("PredictedPose.invalid", "sensor " + std::to_string(p.sensor_id()) + ": " + why);
  }
  if (!io.alarm_r) return;
  PredictionEvent e;
  while (io.alarm_r->take_next_sample(&e, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    const std::string why = wire::ValidatePredictionEvent(e);
    if (!why.empty()) {
      Reject("PredictionEvent.invalid", "sensor " + std::to_string(e.sensor_id()) + ": " + why);
      continue;
    }
    music->OnAlarm(e, RealtimeNowNs());
  }
  music->Release(RealtimeNowNs());
}

}  // namespace dsim
