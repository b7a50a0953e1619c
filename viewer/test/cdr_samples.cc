// Writes one sample of each type the viewer decodes, serialized by the Fast DDS type support
// generated from idl/*.idl (the bytes a DataWriter puts on the wire and `dsim bridge`
// forwards), with the values that went in, as one JSON document on stdout:
//   {"samples": [{"type": "ModalState", "payload_hex": "0001...", "expected": {...}}, ...]}
// 64-bit integers in "expected" are decimal strings (JSON numbers would lose digits).
// viewer/test/cdr_test.mjs decodes the payloads with viewer/cdr.js and compares.
#include <array>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "ModalStatePubSubTypes.h"
#include "NodeTimingPubSubTypes.h"
#include "ObjectSpecPubSubTypes.h"
#include "OwnershipPubSubTypes.h"
#include "PredictedPosePubSubTypes.h"
#include "PredictionEventPubSubTypes.h"
#include "SoundEventPubSubTypes.h"

namespace {

using nlohmann::json;

// Distinct values for every field, so that a member read from the wrong offset shows.
// Doubles are not exact binary fractions (a shifted read cannot match by chance); floats are
// chosen exactly representable so that the float -> JSON -> JS float32 path is exact too.
double D(int i) { return (i + 1) / 3.0 - 7.0 * (i % 3); }
float F(int i) { return static_cast<float>(0.5 * i - 3.25); }

template <size_t N>
std::array<double, N> Ds(int base) {
  std::array<double, N> a{};
  for (size_t k = 0; k < N; ++k) a[k] = D(base + static_cast<int>(k));
  return a;
}
template <size_t N>
std::array<float, N> Fs(int base) {
  std::array<float, N> a{};
  for (size_t k = 0; k < N; ++k) a[k] = F(base + static_cast<int>(k));
  return a;
}

template <class PubSub>
std::string Hex(typename PubSub::type& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  if (!type.serialize(&sample, &payload)) {
    std::cerr << "cdr_samples: serialization failed\n";
    std::exit(1);
  }
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (uint32_t k = 0; k < payload.length; ++k) {
    out += digits[payload.data[k] >> 4];
    out += digits[payload.data[k] & 15];
  }
  return out;
}

json Sample(const std::string& type, const std::string& hex, json expected) {
  return {{"type", type}, {"payload_hex", hex}, {"expected", std::move(expected)}};
}

std::string S(uint64_t v) { return std::to_string(v); }
std::string S(int64_t v) { return std::to_string(v); }

}  // namespace

int main() {
  json samples = json::array();
  {
    dsim::ModalState m;
    m.object_id(4000000001u);
    m.owner_node(3);
    m.step(0x0123456789abcdefull);
    m.epoch(77);
    m.p_WB(Fs<3>(0));
    m.q_WB(Fs<4>(3));
    m.v_WB(Fs<3>(7));
    m.w_WB(Fs<3>(10));
    m.modes(Fs<12>(13));
    samples.push_back(Sample("ModalState", Hex<dsim::ModalStatePubSubType>(m),
                             {{"object_id", m.object_id()},
                              {"owner_node", m.owner_node()},
                              {"step", S(m.step())},
                              {"epoch", m.epoch()},
                              {"p_WB", m.p_WB()},
                              {"q_WB", m.q_WB()},
                              {"v_WB", m.v_WB()},
                              {"w_WB", m.w_WB()},
                              {"modes", m.modes()}}));
  }
  {
    dsim::ObjectSpec s;
    s.object_id(25);
    s.size(Ds<3>(0));
    s.exponents(Ds<2>(3));
    s.density(D(5));
    s.youngs_modulus(D(6));
    s.poisson_ratio(D(7));
    s.rayleigh_damping(Ds<2>(8));
    s.mode_count(12);
    s.mesh_vertices(182);
    s.spike_count(9);
    s.spike_height(D(10));
    s.is_fixed(true);
    s.mode_scale(Fs<12>(20));
    samples.push_back(Sample("ObjectSpec", Hex<dsim::ObjectSpecPubSubType>(s),
                             {{"object_id", s.object_id()},
                              {"size", s.size()},
                              {"exponents", s.exponents()},
                              {"density", s.density()},
                              {"youngs_modulus", s.youngs_modulus()},
                              {"poisson_ratio", s.poisson_ratio()},
                              {"rayleigh_damping", s.rayleigh_damping()},
                              {"mode_count", s.mode_count()},
                              {"mesh_vertices", s.mesh_vertices()},
                              {"spike_count", s.spike_count()},
                              {"spike_height", s.spike_height()},
                              {"is_fixed", s.is_fixed()},
                              {"mode_scale", s.mode_scale()}}));
  }
  for (bool leaving : {false, true}) {
    dsim::NodeTiming t;
    t.node_id(2);
    t.step(123456789012ull);
    t.iter_s(D(1));
    t.smoothed_iter_s(D(2));
    t.wait_s(D(3));
    t.objects(9);
    t.cost_s(D(4));
    t.leaving(leaving);
    t.yielded(leaving);
    t.hears(leaving ? std::vector<uint32_t>{} : std::vector<uint32_t>{1, 3, 200});
    t.members({1, 2, 3});
    samples.push_back(Sample("NodeTiming", Hex<dsim::NodeTimingPubSubType>(t),
                             {{"node_id", t.node_id()},
                              {"step", S(t.step())},
                              {"iter_s", t.iter_s()},
                              {"smoothed_iter_s", t.smoothed_iter_s()},
                              {"wait_s", t.wait_s()},
                              {"objects", t.objects()},
                              {"cost_s", t.cost_s()},
                              {"leaving", t.leaving()},
                              {"yielded", t.yielded()},
                              {"hears", t.hears()},
                              {"members", t.members()}}));
  }
  {
    dsim::Ownership o;
    o.object_id(17);
    o.kind(5);
    o.from_node(1);
    o.to_node(3);
    o.epoch(4);
    o.step(98765);
    o.p_WB(Ds<3>(0));
    o.q_WB(Ds<4>(3));
    o.v_WB(Ds<3>(7));
    o.w_WB(Ds<3>(10));
    o.modes(Ds<75>(13));
    o.mode_rates(Ds<75>(88));
    o.mode_count(12);
    o.cost_s(D(200));
    samples.push_back(Sample("Ownership", Hex<dsim::OwnershipPubSubType>(o),
                             {{"object_id", o.object_id()},
                              {"kind", o.kind()},
                              {"from_node", o.from_node()},
                              {"to_node", o.to_node()},
                              {"epoch", o.epoch()},
                              {"step", S(o.step())},
                              {"p_WB", o.p_WB()},
                              {"q_WB", o.q_WB()},
                              {"v_WB", o.v_WB()},
                              {"w_WB", o.w_WB()},
                              {"modes", o.modes()},
                              {"mode_rates", o.mode_rates()},
                              {"mode_count", o.mode_count()},
                              {"cost_s", o.cost_s()}}));
  }
  {
    dsim::PredictedPose p;
    p.sensor_id(1);
    p.lead_us(33333);
    p.sample_t_ns(1766000000123456789ll);
    p.target_t_ns(-1766000000123456789ll);
    p.sample_number(0xfedcba9876543210ull);
    p.position(Ds<3>(0));
    p.velocity(Ds<3>(3));
    p.position_covariance(Ds<9>(6));
    p.has_orientation(true);
    p.orientation(Ds<4>(15));
    p.model(13);
    samples.push_back(Sample("PredictedPose", Hex<dsim::PredictedPosePubSubType>(p),
                             {{"sensor_id", p.sensor_id()},
                              {"lead_us", p.lead_us()},
                              {"sample_t_ns", S(p.sample_t_ns())},
                              {"target_t_ns", S(p.target_t_ns())},
                              {"sample_number", S(p.sample_number())},
                              {"position", p.position()},
                              {"velocity", p.velocity()},
                              {"position_covariance", p.position_covariance()},
                              {"has_orientation", p.has_orientation()},
                              {"orientation", p.orientation()},
                              {"model", p.model()}}));
  }
  {
    dsim::SoundEvent e;
    e.event_id((uint64_t{3} << 40) | 4242);
    e.kind(2);
    e.node_id(3);
    e.sensor_id(2);
    e.object_id(101);
    e.instrument(4);
    e.scheduled_t_ns(1766000000987654321ll);
    e.strike_velocity(D(5));
    e.cancel_reason(dsim::CANCEL_BRAKING);
    e.evidence_model(14);
    e.evidence_alarm(4);
    e.evidence_sigma(D(9));
    samples.push_back(Sample("SoundEvent", Hex<dsim::SoundEventPubSubType>(e),
                             {{"event_id", S(e.event_id())},
                              {"kind", e.kind()},
                              {"node_id", e.node_id()},
                              {"sensor_id", e.sensor_id()},
                              {"object_id", e.object_id()},
                              {"instrument", e.instrument()},
                              {"scheduled_t_ns", S(e.scheduled_t_ns())},
                              {"strike_velocity", e.strike_velocity()},
                              {"cancel_reason", e.cancel_reason()},
                              {"evidence_model", e.evidence_model()},
                              {"evidence_alarm", e.evidence_alarm()},
                              {"evidence_sigma", e.evidence_sigma()}}));
  }
  {
    dsim::PredictionEvent e;
    e.sensor_id(9);
    e.event_id(0x0123456789abcdefull);
    e.t_ns(1766000000555555555ll);
    e.kind(dsim::PREDICTION_INNOVATION_OUTLIER);
    e.from_model(12);
    e.to_model(11);
    e.nis(D(12));
    e.lead_s(D(15));
    samples.push_back(Sample("PredictionEvent", Hex<dsim::PredictionEventPubSubType>(e),
                             {{"sensor_id", e.sensor_id()},
                              {"event_id", S(e.event_id())},
                              {"t_ns", S(e.t_ns())},
                              {"kind", e.kind()},
                              {"from_model", e.from_model()},
                              {"to_model", e.to_model()},
                              {"nis", e.nis()},
                              {"lead_s", e.lead_s()}}));
  }
  std::cout << json{{"samples", samples}}.dump() << "\n";
  return 0;
}
