// libFuzzer target: what comes off the wire. The input is one CDR payload (as a DataReader
// receives it) of a type chosen by its first byte; it is deserialized by the generated type
// support behind the project's guard, as its readers do, and then passed to the validator that
// sim_node, render_node, predictor_node or sound_node applies before using a sample. A sample the
// validator accepts must be usable: finite, in range.
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <SoundEventPubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dds/participant.h"
#include "idl/topics.h"
#include "physics/object_model.h"
#include "wire/predictor_wire.h"
#include "wire/wire.h"

namespace {

using dsim::ModalState;
using dsim::ModalStatePubSubType;
using dsim::NodeTiming;
using dsim::NodeTimingPubSubType;
using dsim::ObjectSpec;
using dsim::ObjectSpecPubSubType;
using dsim::Ownership;
using dsim::OwnershipPubSubType;
using dsim::PredictionEvent;
using dsim::PredictionEventPubSubType;
using dsim::SensorSample;
using dsim::SensorSamplePubSubType;
using dsim::SoundEvent;
using dsim::SoundEventPubSubType;

// As a DataReader of the project deserializes: through GuardedType (sim_node/dds/participant.h).
template <typename PubSubType, typename T>
bool Deserialize(const uint8_t* data, size_t size, T* out) {
  dsim::dds::GuardedType<PubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  return type.deserialize(&payload, out);
}

void CheckState(const dsim::ObjectState& s, int modes) {
  if (!s.p_WB.allFinite() || !s.v_WB.allFinite() || !s.w_WB.allFinite()) std::abort();
  if (!s.q_WB.coeffs().allFinite() || std::abs(s.q_WB.norm() - 1.0) > 1e-3) std::abort();
  if (s.modes.size() != modes || !s.modes.allFinite()) std::abort();
}

// The receiver's view of an object with `modes` modes, before a sample updates it.
dsim::ObjectState ZeroState(int modes) {
  dsim::ObjectState s;
  s.modes = Eigen::VectorXd::Zero(modes);
  s.mode_rates = Eigen::VectorXd::Zero(modes);
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const uint8_t kind = data[0] % 7;
  const int modes = data[1] % 40;  // the receiver's model: 0..39 modes
  data += 2;
  size -= 2;
  switch (kind) {
    case 0: {
      ModalState m;
      if (!Deserialize<ModalStatePubSubType>(data, size, &m)) return 0;
      dsim::ObjectState s = ZeroState(modes);
      if (dsim::wire::FromModalState(m, modes, &s).empty()) CheckState(s, modes);
      break;
    }
    case 1: {
      ObjectSpec spec;
      if (!Deserialize<ObjectSpecPubSubType>(data, size, &spec)) return 0;
      dsim::ObjectDescription d;
      if (dsim::wire::FromObjectSpec(spec, &d).empty()) {
        try {
          dsim::ValidateObjectDescription(
              d);  // what FromObjectSpec accepted is a valid description
        } catch (const std::invalid_argument&) {
          std::abort();
        }
      }
      break;
    }
    case 2: {
      Ownership o;
      if (!Deserialize<OwnershipPubSubType>(data, size, &o)) return 0;
      dsim::ObjectState s = ZeroState(modes);
      if (dsim::wire::FromOwnership(o, modes, &s).empty()) {
        CheckState(s, modes);
        if (s.mode_rates.size() != s.modes.size() || !s.mode_rates.allFinite()) std::abort();
      }
      break;
    }
    case 3: {
      NodeTiming t;
      if (!Deserialize<NodeTimingPubSubType>(data, size, &t)) return 0;
      if (dsim::wire::ValidateNodeTiming(t).empty()) {
        for (double v : {t.iter_s(), t.smoothed_iter_s(), t.wait_s(), t.cost_s()}) {
          if (!std::isfinite(v) || v < 0) std::abort();
        }
      }
      break;
    }
    case 4: {
      SensorSample s;
      if (!Deserialize<SensorSamplePubSubType>(data, size, &s)) return 0;
      if (dsim::wire::ValidateSensorSample(s).empty()) {
        for (double v : s.position()) {
          if (!std::isfinite(v)) std::abort();
        }
      }
      break;
    }
    case 5: {
      PredictionEvent e;
      if (!Deserialize<PredictionEventPubSubType>(data, size, &e)) return 0;
      if (dsim::wire::ValidatePredictionEvent(e).empty()) {
        if (e.kind() < dsim::PREDICTION_MODEL_SWITCH || e.kind() > dsim::PREDICTION_BRAKING)
          std::abort();
        if (!std::isfinite(e.nis()) || e.nis() < 0 || !std::isfinite(e.lead_s()) || e.lead_s() < 0)
          std::abort();
      }
      break;
    }
    case 6: {
      SoundEvent e;
      if (!Deserialize<SoundEventPubSubType>(data, size, &e)) return 0;
      if (dsim::wire::ValidateSoundEvent(e).empty()) {
        if (e.kind() != dsim::SOUND_SCHEDULED && e.kind() != dsim::SOUND_CANCELLED) std::abort();
        if (e.kind() == dsim::SOUND_CANCELLED &&
            (!std::isfinite(e.evidence_sigma()) || e.evidence_sigma() < 0 ||
             dsim::topics::CancelReasonName(e.cancel_reason()).rfind("unknown", 0) == 0 ||
             e.cancel_reason() == 0))
          std::abort();
      }
      break;
    }
  }
  return 0;
}
