// A gas-force-like ScalarSource for the kernel tests: F(θ, θ̇) = F₀ (1 + cos θ)/2 + c (θ̇ − θ̇₀),
// a piston force peaking at TDC (θ = 0) with a speed term, read from one joint's current
// coordinate and rate, with its partials ∂F/∂θ = −F₀ sin θ / 2 and ∂F/∂θ̇ = c declared. As in a
// fired engine (examples/slider_crank/fired.yaml), a point-to-point actuator driven by it couples
// the piston and the crank in the Newton matrix.
#pragma once

#include <cmath>

#include "mechanism/joint.h"
#include "mechanism/scalar_source.h"

namespace ftb::test {

class CrankAngleForce final : public mbs::ScalarSource {
 public:
  CrankAngleForce(const mbs::Joint& crank_joint, double peak_N, double c_Ns_rad, double rate0)
      : joint_(&crank_joint), peak_(peak_N), c_(c_Ns_rad), rate0_(rate0) {}
  /// The joint is updated before force elements in every evaluation, so its state is current.
  double value() const override {
    return 0.5 * peak_ * (1.0 + std::cos(joint_->coordinate())) + c_ * (joint_->rate() - rate0_);
  }
  const mbs::Joint* sensitivityJoint() const override { return joint_; }
  double dValueDCoordinate() const override {
    return -0.5 * peak_ * std::sin(joint_->coordinate());
  }
  double dValueDRate() const override { return c_; }

 private:
  const mbs::Joint* joint_;
  double peak_, c_, rate0_;
};

}  // namespace ftb::test
