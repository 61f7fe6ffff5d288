// Two elastic spheres meet head on through the installed library: with e_n = 1 they leave
// with the speed they came in, up to the velocity-Verlet error of a contact resolved in 25
// steps, of order (omega dt)^2 = (pi / 25)^2 = 1.6 % (a check that the library works, not a
// physics test: tests/physics/test_binary_collision.cpp is that).
#include <cmath>
#include <cstdio>

#include "geometry/shape_generators.hpp"
#include "io/shape_input.hpp"
#include "simulation/simulation.hpp"

int main() {
  rdem::ShapeSpec spec;
  spec.kind = "sphere";
  spec.diameter = 1.0;
  rdem::Simulation sim;
  rdem::LinearSpringDashpot law;
  law.restitution = 1.0;
  sim.setForceLaw(law);
  const int shape = sim.addShape(rdem::makePreparedShape(spec));
  sim.addGrain(shape, rdem::Vec3(-0.6, 0, 0), rdem::Quat::Identity(), rdem::Vec3(1, 0, 0));
  sim.addGrain(shape, rdem::Vec3(0.6, 0, 0), rdem::Quat::Identity(), rdem::Vec3(-1, 0, 0));
  sim.initialize();
  while (sim.time() < 1.0) sim.step();
  const double speed = sim.grains().velocity[0].x();
  std::printf("rebound speed %.6f\n", -speed);
  return std::abs(speed + 1.0) < 0.02 ? 0 : 1;
}
