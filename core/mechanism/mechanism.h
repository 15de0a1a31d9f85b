// Mechanism — the bodies, joints and force elements the solver integrates, and gravity.
//
// Owns everything; references handed out stay valid (elements are held by unique_ptr). The
// ground is body 0 and always present. Nothing here is engine-specific.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mechanism/body.h"
#include "mechanism/force_element.h"
#include "mechanism/joint.h"
#include "mechanism/rigid_body.h"

namespace ftb::mbs {

class Mechanism {
 public:
  Mechanism();

  Ground& ground() { return *ground_; }
  RigidBody& addRigidBody(std::string name, double mass_kg, const Vec3& com0_W,
                          const Mat3& inertia_W);
  /// Any other body type (superelements register here, like rigid bodies).
  Body& addBody(std::unique_ptr<Body> body);
  Joint& addJoint(std::string name, JointType type, Body& body_i, Body& body_j, const Vec3& at_W,
                  const Vec3& axis_W = Vec3::Zero());
  ForceElement& addForce(std::unique_ptr<ForceElement> force);

  void setGravity(const Vec3& g_W) { gravity_W_ = g_W; }
  const Vec3& gravity() const { return gravity_W_; }

  /// All bodies, ground first.
  const std::vector<std::unique_ptr<Body>>& bodies() const { return bodies_; }
  const std::vector<std::unique_ptr<Joint>>& joints() const { return joints_; }
  const std::vector<std::unique_ptr<ForceElement>>& forces() const { return forces_; }

  /// A characteristic length [m] of the mechanism (extent of its markers and bodies, at least
  /// 1 mm), used to weigh translations against rotations in norms.
  double characteristicLength() const;
  void noteExtent(const Vec3& p_W);

  /// Total kinetic energy [J].
  double kineticEnergy() const;

 private:
  std::vector<std::unique_ptr<Body>> bodies_;
  Ground* ground_;
  std::vector<std::unique_ptr<Joint>> joints_;
  std::vector<std::unique_ptr<ForceElement>> forces_;
  Vec3 gravity_W_ = Vec3::Zero();
  Vec3 lo_ = Vec3::Constant(1e300), hi_ = Vec3::Constant(-1e300);
};

}  // namespace ftb::mbs
