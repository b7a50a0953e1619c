// Ballistic motion of a rigid state: how a node moves a remote object's latest state on to the
// current step, an adopter a dead owner's last state, and the renderer a state to the time of
// its frame (thesis 2.0.1: other nodes' objects are obstacles at their extrapolated state).
#pragma once

#include <Eigen/Geometry>

#include "physics/world.h"

namespace dsim {

// Moves `s` on by dt_s seconds at its linear and angular velocity: p += v dt, q turned by
// w dt about w (in W) and renormalised. Modes, velocities and rates are held; dt_s <= 0 leaves
// `s` as it is. No gravity, no contacts: callers bound dt_s (a long straight line ends up
// inside other objects).
inline void MoveBallistically(ObjectState* s, double dt_s) {
  if (dt_s <= 0) return;
  s->p_WB += s->v_WB * dt_s;
  const double angle = s->w_WB.norm() * dt_s;
  if (angle > 0) {
    s->q_WB =
        (Eigen::Quaterniond(Eigen::AngleAxisd(angle, s->w_WB.normalized())) * s->q_WB).normalized();
  }
}

}  // namespace dsim
