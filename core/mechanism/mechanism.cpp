#include "mechanism/mechanism.h"

#include <algorithm>

namespace ftb::mbs {

Mechanism::Mechanism() {
  auto g = std::make_unique<Ground>();
  ground_ = g.get();
  bodies_.push_back(std::move(g));
}

RigidBody& Mechanism::addRigidBody(std::string name, double mass_kg, const Vec3& com0_W,
                                   const Mat3& inertia_W) {
  auto b = std::make_unique<RigidBody>(std::move(name), mass_kg, com0_W, inertia_W);
  RigidBody& ref = *b;
  noteExtent(com0_W);
  bodies_.push_back(std::move(b));
  return ref;
}

Body& Mechanism::addBody(std::unique_ptr<Body> body) {
  Body& ref = *body;
  noteExtent(body->position());
  bodies_.push_back(std::move(body));
  return ref;
}

Joint& Mechanism::addJoint(std::string name, JointType type, Body& body_i, Body& body_j,
                           const Vec3& at_W, const Vec3& axis_W) {
  joints_.push_back(std::make_unique<Joint>(std::move(name), type, body_i, body_j, at_W, axis_W));
  noteExtent(at_W);
  return *joints_.back();
}

ForceElement& Mechanism::addForce(std::unique_ptr<ForceElement> force) {
  forces_.push_back(std::move(force));
  return *forces_.back();
}

void Mechanism::noteExtent(const Vec3& p_W) {
  lo_ = lo_.cwiseMin(p_W);
  hi_ = hi_.cwiseMax(p_W);
}

double Mechanism::characteristicLength() const {
  if (lo_.x() > hi_.x()) return 1.0;
  return std::max(1e-3, (hi_ - lo_).maxCoeff());
}

double Mechanism::kineticEnergy() const {
  double e = 0.0;
  for (const auto& b : bodies_)
    e += b->kineticEnergy();
  return e;
}

}  // namespace ftb::mbs
