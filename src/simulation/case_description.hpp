// A complete, validated description of a simulation case, independent of the file format
// it came from (io/case_reader fills it from TOML; io/state_writer writes one back).
// Units: any consistent set (the examples use SI: m, kg, s).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <optional>

#include "boundary/pressure_sphere.hpp"
#include "boundary/wall.hpp"
#include "simulation/random_insertion.hpp"
#include "geometry/rshape_mesh.hpp"
#include "geometry/shape.hpp"
#include "physics/force_laws.hpp"

namespace rdem {

/// A grain given explicitly.
struct GrainPlacement {
  int shape = 0;
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 velocity = Vec3::Zero();
  Vec3 angularVelocity = Vec3::Zero();
};

/// `count` grains of one shape placed at random in a box or a ball without overlapping each other,
/// the explicit grains or the walls, with uniformly random orientations and velocities of
/// random direction and magnitude up to maxSpeed (angular: up to maxAngularSpeed).
struct RandomInsertion {
  int shape = 0;
  int count = 0;
  InsertionRegion region;
  double maxSpeed = 0.0;
  double maxAngularSpeed = 0.0;
  int maxAttemptsPerGrain = 10000;
};

struct OutputSettings {
  std::string directory = "out";
  long every = 100;  ///< steps between two rows of the time series
  long vtkEvery = 0;  ///< steps between two VTK frames (io/vtk_frame_writer); 0: none
  int vtkResolution = kDefaultMeshResolution;  ///< segments around a grain's spheres and cylinders
};

struct CaseDescription {
  std::string sourceFile;
  // [simulation]
  double duration = 0.0;
  double timeStep = 0.0;  ///< 0: automatic
  Vec3 gravity = Vec3::Zero();
  std::uint64_t seed = 1;
  double neighborSkin = 0.0;  ///< 0: automatic
  double maxOverlapFraction = 0.5;
  double viscousDamping = 0.0;  ///< background drag rate gamma, 1 / time (physics/viscous_damping)
  double startTime = 0.0;
  long startStep = 0;
  // [material]
  double density = 1.0;
  ForceLaw law{LinearSpringDashpot{}};
  // [[shape]]: in their principal frames, mass data set.
  std::vector<Shape> shapes;
  // [[grain]], [[insert]], [[wall]]
  std::vector<GrainPlacement> grains;
  std::vector<RandomInsertion> insertions;
  std::vector<Wall> walls;
  std::optional<PressureSphere> sphere;  ///< [sphere]: the pressure-controlled membrane
  OutputSettings output;
};

}  // namespace rdem
