#pragma once
// The contact law of a run: one of the stateless kernels of physics/, chosen once.
#include <variant>

#include "physics/hertz_mindlin.h"
#include "physics/linear_spring_dashpot.h"

namespace gouge {

struct HertzMindlinLaw {
  physics::HertzMindlinParams params;
  template <class Real, class Vec>
  GOUGE_LANE_INLINE physics::BasicContactForce<Vec> operator()(const physics::BasicContactState<Real, Vec>& s, Vec& spring) const {
    return physics::hertz_mindlin_force(params, s, spring);
  }
};

struct LinearSpringDashpotLaw {
  physics::LinearSpringDashpotParams params;
  template <class Real, class Vec>
  GOUGE_LANE_INLINE physics::BasicContactForce<Vec> operator()(const physics::BasicContactState<Real, Vec>& s, Vec& spring) const {
    return physics::linear_spring_dashpot_force(params, s, spring);
  }
};

using ContactLaw = std::variant<HertzMindlinLaw, LinearSpringDashpotLaw>;

}  // namespace gouge
