#pragma once
// JSON views of the DDS samples (for `dsim echo` and other tools): field names as in the
// IDL, arrays as JSON arrays, non-finite numbers as "NaN"/"Infinity" strings.
#include <Command.h>
#include <ModalState.h>
#include <ModalStateBatch.h>
#include <NodeTiming.h>
#include <ObjectSpec.h>
#include <Ownership.h>
#include <SoundEvent.h>

#include <nlohmann/json.hpp>

namespace dsim::wire {

nlohmann::json ToJson(const ObjectSpec& s);
nlohmann::json ToJson(const ModalState& s);
nlohmann::json ToJson(const ModalStateBatch& s);
nlohmann::json ToJson(const NodeTiming& s);
nlohmann::json ToJson(const Ownership& s);
nlohmann::json ToJson(const Command& s);
nlohmann::json ToJson(const SoundEvent& s);

}  // namespace dsim::wire
