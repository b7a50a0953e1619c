#pragma once
// Conversions between the physics library's structs and the DDS types, and the validation
// of everything that comes off the wire (never trusted: NaN, infinities, unknown ids, a
// quaternion that is not unit, out-of-range counts are rejected with a reason).
#include <Command.h>
#include <ModalState.h>
#include <NodeTiming.h>
#include <ObjectSpec.h>
#include <Ownership.h>

#include <string>

#include "physics/object_model.h"
#include "physics/world.h"

namespace dsim::wire {

constexpr int kWireModes = 12;  // modal amplitudes carried by ModalState

ObjectSpec ToObjectSpec(const ObjectDescription& d);
// Returns "" when valid, else the reason.
std::string FromObjectSpec(const ObjectSpec& spec, ObjectDescription* d);

// The compact state of body `b` at `step` (positions and velocities as 32-bit floats).
ModalState ToModalState(const Body& b, uint32_t owner, uint32_t epoch, uint64_t step);
// Validates a received ModalState for an object with `mode_count` modes and fills `state`
// (modes beyond 12 stay as they were; rates are zero). Returns "" or the reason.
std::string FromModalState(const ModalState& m, int mode_count, ObjectState* state);

// Full-precision state for a hand-over or adoption.
Ownership ToOwnership(const Body& b, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch,
                      uint64_t step);
std::string FromOwnership(const Ownership& o, int mode_count, ObjectState* state);

std::string ValidateNodeTiming(const NodeTiming& t);

}  // namespace dsim::wire
