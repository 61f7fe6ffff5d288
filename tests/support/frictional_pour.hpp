// A shared test case: 40 frictional pentagonal plates (alpha = 3) dropped with random
// velocities and spins onto a floor under gravity: grain-grain and wall contacts, with
// tangential springs, within a few thousand steps.
#pragma once

#include <cstdint>

#include "io/shape_input.hpp"
#include "simulation/case_description.hpp"

namespace rdem::support {

inline CaseDescription frictionalPentagonPour(std::uint64_t seed) {
  CaseDescription c;
  ShapeSpec spec;
  spec.kind = "pentagon";
  spec.alpha = 3.0;
  spec.diameter = 0.2;
  c.shapes.push_back(makePreparedShape(spec));
  LinearSpringDashpot law;
  law.normalStiffness = 1e4;
  law.restitution = 0.4;
  law.tangentialStiffness = 2e3;
  law.friction = 0.5;
  c.law = law;
  c.gravity = Vec3(0, 0, -9.81);
  c.seed = seed;
  RandomInsertion in;
  in.shape = 0;
  in.count = 40;
  in.region.boxMin = Vec3(-1.5, -1.5, 0.0);
  in.region.boxMax = Vec3(1.5, 1.5, 2.0);
  in.maxSpeed = 0.5;
  in.maxAngularSpeed = 3.0;
  c.insertions.push_back(in);
  c.boundaries.push_back(Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero()});
  return c;
}

}  // namespace rdem::support
