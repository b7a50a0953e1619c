#pragma once
// RemoteWorld: the world as a subscriber of ObjectSpec and ModalState sees it (render_node,
// dsim bridge): every object's model and its latest state, validated, ordered and bounded.
//
// Models: an ObjectSpec is validated (object id >= 1, FromObjectSpec) and its model built once
// per distinct description (equal descriptions, the id aside, share one; a model no object and
// no caller holds any more is forgotten). A new model for an object drops the object's state:
// a state for another model's mode count is not this one's.
//
// States: a ModalState is validated against its object's model (FromModalState with the
// model's mode count) and held as the object's latest state when its claim (epoch, owner)
// supersedes the one held (common/claim_order.h: a newer epoch; under one epoch the lower
// owner, as every node and dsim check settle two claims of one epoch), or, under the claim
// held, when it is of a later step. A state of an object without a model is not held (its
// ObjectSpec, transient-local, may still be on its way; states come every step).
//
// Bounded: at most kMaxObjects objects, so that a foreign participant cannot grow it without
// end. No DDS entities: the generated types and the physics only. Not thread-safe.
#include <ModalState.h>
#include <ObjectSpec.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "physics/object_model.h"
#include "physics/world.h"

namespace dsim::wire {

// What became of a ModalState given to RemoteWorld::OnState.
struct Admission {
  enum Kind {
    kAccepted,  // held as its object's latest state
    kOlder,     // valid, but superseded by the claim or the step held: not held
    kNoSpec,    // its object has no model (yet): not held
    kInvalid,   // refused: why
  };
  Kind kind = kAccepted;
  std::string why;
};

class RemoteWorld {
 public:
  static constexpr size_t kMaxObjects = 4096;

  struct Object {
    std::shared_ptr<const ObjectModel> model;  // never null
    bool has_state = false;                    // the fields below are those of a state held
    ObjectState state;                         // modes: the model's mode count (rates zero)
    uint32_t owner = 0, epoch = 0;
    uint64_t step = 0;
    int64_t source_ns = 0;  // the sample's source timestamp, as given to OnState
  };

  // The model of spec.object_id(). Returns "" or why the spec was refused (invalid, builds no
  // model, or a new object past kMaxObjects); a refused spec changes nothing.
  std::string OnSpec(const ObjectSpec& spec);

  // Validates and orders the state `m` (published at `source_ns`). `decoded`, if given, gets
  // the sample's state when it is valid (kAccepted and kOlder).
  Admission OnState(const ModalState& m, int64_t source_ns, ObjectState* decoded = nullptr);

  // The objects that have a model, by id; nullptr for one without.
  const std::map<uint32_t, Object>& objects() const { return objects_; }
  const Object* Find(uint32_t id) const;
  size_t object_count() const { return objects_.size(); }
  // The distinct models in use.
  int model_count() const;

  // States given to OnState, by what became of them (invalid ones are the caller's to count).
  int64_t states_accepted() const { return accepted_; }
  int64_t states_older() const { return older_; }
  int64_t states_before_spec() const { return before_spec_; }

 private:
  // The model of `d`, built or shared; nullptr with *why set when it builds none.
  std::shared_ptr<const ObjectModel> ModelFor(const ObjectDescription& d, std::string* why);

  std::map<uint32_t, Object> objects_;
  std::map<std::string, std::weak_ptr<const ObjectModel>> models_;  // by ModelKey
  int64_t accepted_ = 0, older_ = 0, before_spec_ = 0;
};

}  // namespace dsim::wire
