// A complete, validated description of a simulation case, independent of the file format
// it came from (io/case_reader fills it from TOML; io/state_writer writes one back).
// Units: any consistent set (the examples use SI: m, kg, s).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "boundary/boundary.hpp"
#include "contact/handover_blend.hpp"
#include "geometry/rshape_mesh.hpp"
#include "geometry/shape.hpp"
#include "physics/cohesion.hpp"
#include "physics/force_laws.hpp"
#include "physics/rolling_resistance.hpp"
#include "simulation/random_insertion.hpp"

namespace rdem {

/// A material after the first: its density and its own law (of the first's type).
struct MaterialDescription {
  double density = 1.0;
  ForceLaw law{LinearSpringDashpot{}};
};

/// The law between materials a and b (indices), given instead of the mixing rule.
struct MaterialPairDescription {
  int a = 0, b = 0;
  ForceLaw law{LinearSpringDashpot{}};
};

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
  Region region;
  double maxSpeed = 0.0;
  double maxAngularSpeed = 0.0;
  int maxAttemptsPerGrain = 10000;
  int sourceLine = 0;  ///< where the case gives its [[insert]] table (0: not from a file), for messages
};

struct OutputSettings {
  std::string directory = "out";
  long every = 100;                            ///< steps between two rows of the time series
  long vtkEvery = 0;                           ///< steps between two VTK frames (io/vtk/vtk_frame_writer); 0: none
  int vtkResolution = kDefaultMeshResolution;  ///< segments around a grain's spheres and cylinders
};

/// The most steps a run may take (or start at): a bound far beyond any run, so that step
/// counts never overflow.
inline constexpr long kMaxSteps = 1'000'000'000'000'000L;

/// A time step above this fraction of the shortest collision time resolves a collision in
/// fewer than 5 steps: velocity Verlet's energy error per collision, of order (pi dt/t_col)^2,
/// is then 40 % or more, and the integration is unstable beyond 2/pi (0.64).
inline constexpr double kLargestTimeStepFraction = 0.2;

struct CaseDescription {
  std::string sourceFile;
  // [simulation]
  double duration = 0.0;
  double timeStep = 0.0;  ///< 0: automatic
  int timeStepLine = 0;   ///< where the source file gives it (0: not given), for messages
  /// A time step above kLargestTimeStepFraction of the shortest collision time is refused
  /// unless this is set.
  bool allowLargeTimeStep = false;
  Vec3 gravity = Vec3::Zero();
  std::uint64_t seed = 1;
  double neighborSkin = 0.0;  ///< 0: automatic
  double maxOverlapFraction = 0.5;
  double viscousDamping = 0.0;  ///< background drag rate gamma, 1 / time (physics/viscous_damping)
  ContactHandover contactHandover = ContactHandover::blend;  ///< contact/handover_blend.hpp
  double startTime = 0.0;
  long startStep = 0;
  // [material], or the first [[material]]
  double density = 1.0;
  ForceLaw law{LinearSpringDashpot{}};
  // [[material]] beyond the first: several materials (README, "Materials").
  std::vector<std::string> materialNames;  ///< all of them, the first's included; empty: one
  std::vector<MaterialDescription> moreMaterials;
  std::vector<MaterialPairDescription> materialPairs;  ///< [[material_pair]]
  std::vector<int> shapeMaterial;                      ///< per shape (empty: all of the first material)
  std::vector<int> boundaryMaterial;                   ///< per boundary (empty: all of the first)
  Cohesion cohesion;                                   ///< `cohesion`, `cohesion_range` (physics/cohesion.hpp)
  RollingResistance rolling;                           ///< `rolling_*`, `twisting_*` (physics/rolling_resistance.hpp)
  // [[shape]]: in their principal frames, mass data set.
  std::vector<Shape> shapes;
  // [[grain]], [[insert]]
  std::vector<GrainPlacement> grains;
  std::vector<RandomInsertion> insertions;
  /// [[wall]], [sphere]: in the simulation's order (their ids), walls first
  std::vector<Boundary> boundaries;
  OutputSettings output;
};

}  // namespace rdem
