// The radial compaction of the paper (section 3.2) as a simulation case: Np grains of one
// shape at random positions and orientations, without overlap, inside a sphere whose
// radius obeys eq. 6 under the pressure p; frictional or frictionless contacts by the linear
// spring-dashpot of eqs. 1-3; no gravity.
// Units: the grain density is 1 and lengths are those of the shape (d its sweeping
// diameter); k_n = stiffnessLevel * p * d, so stiffnessLevel = k_n / (p d) measures how
// rigid the grains are (the typical overlap is f / k_n ~ d / stiffnessLevel for forces
// f ~ p d^2).
#pragma once

#include <cstdint>

#include "simulation/case_description.hpp"
#include "simulation/simulation.hpp"

namespace rdem {

struct CompactionSettings {
  Shape shape;                                               ///< principal frame, mass data set
  int count = 500;                                           ///< Np
  double pressure = 1.0;                                     ///< p
  double stiffnessLevel = 1e3;                               ///< k_n / (p d)
  double restitution = 0.1;                                  ///< e_n
  double friction = 0.0;                                     ///< mu
  FrictionRule frictionRule = FrictionRule::paper;           ///< eq. 3
  ContactHandover contactHandover = ContactHandover::blend;  ///< contact/handover_blend.hpp
  double tangentialStiffnessRatio = 2.0 / 7.0;               ///< k_t / k_n
  double initialPackingFraction = 0.0;                       ///< 0: automatic, see initialPackingFractionFor()
  double membraneMassRatio = 0.0;  ///< M / (total grain mass); 0: automatic, see membraneMass()
  double initialSpeed = 0.1;       ///< largest initial grain speed, in units of sqrt(p / density)
  double timeStepFraction = 0.0;   ///< dt / shortest collision time; 0: automatic, see timeStepFractionFor()
  /// Membrane terminal speed v* (boundary/pressure_sphere.hpp) in units of
  /// d sqrt(k_n / m): a grain hit at v* overlaps by about v* sqrt(m / k_n) = this x d.
  /// 0: no damping, eq. 6 alone.
  double membraneSpeedLimit = 0.05;
  /// Background drag on the grains (physics/viscous_damping), gamma in units of
  /// sqrt(p / density) / d, the inverse of the time the pressure takes to move a grain by d;
  /// 0: none, the contact dashpots alone (the paper).
  double viscousDamping = 0.0;
  /// Verlet skin of both lists (grain pairs and sub-element candidates) in units of the
  /// sweeping radius R; 0: automatic, the engine's default (Simulation::initialize).
  double skinRatio = 0.0;
  std::uint64_t seed = 1;
  /// Instead of the membrane, a cubic periodic cell under the same pressure (boundary/
  /// periodic_cell.hpp), of the same fictitious mass and terminal speed, the grains inserted
  /// in the whole cell at the initial packing fraction.
  bool periodic = false;
};

/// The sweeping diameter d of a shape (2R).
double sweepingDiameter(const Shape& shape);

/// Default initial packing fraction: low enough that random sequential placement
/// succeeds quickly for long hexapods and thin plates. 0.6 of the fraction of its bounding
/// sphere the shape fills, at most 0.3 (spheres: 0.3; hexapods alpha = 9: 0.03).
double initialPackingFractionFor(const Shape& shape);

/// Default dt / shortest collision time: 0.08 (12.5 steps per collision) for shapes without
/// faces (spheres, hexapods, rods), 0.04 for shapes with faces. Hexapods pack the same at
/// 0.08 as at 0.04 in a third of the steps, while thin pentagonal plates (alpha >= 5) keep
/// E_kin/E_el at 2e-4 to 8e-4 at 0.08 and never meet the 1e-4 criterion; at 0.04 they do.
/// 0.16 never settles for either (BENCHMARKS.md, "Compaction defaults"; for plates
/// docs/history.md, "Choosing the defaults").
double timeStepFractionFor(const Shape& shape);

/// The fictitious mass M of eq. 6: membraneMassRatio x the grains' mass, or by default
/// 0.1 x the grains' mass with the membrane's damping on, and without it the larger of
/// that and the mass that keeps the membrane from crushing the first grains it meets
/// (overlap below d / 100 for a grain pushed alone).
double membraneMass(const CompactionSettings& settings, double initialRadius);

/// The case: one shape, one ball insertion of the initial sphere's size, the membrane (or a
/// box insertion filling the periodic cell, and the cell).
/// Throws std::invalid_argument on settings out of range (the CLI checks them first).
CaseDescription compactionCase(const CompactionSettings& settings);

/// The stiffening of a compaction's last phase (run/compaction_run.hpp): the contacts
/// `factor` times stiffer (k_n and k_t; e_n and mu unchanged, so the damping follows) and the
/// membrane's or cell's terminal speed v* times sqrt(factor), so that v* stays the same
/// fraction of d sqrt(k_n / m). factor >= 1.
void stiffenCompaction(CaseDescription& c, double factor);
/// The stiffened phase's simulation, set up in `into` (a fresh Simulation): the soft phase's
/// state restored into stiffCase (stiffenCompaction of the soft case by `factor`; its
/// insertions are not run), each contact's tangential spring divided by the factor so that it
/// keeps its tangential force (a stiffer spring holds it stretched less; the normal forces
/// grow by the factor, the overlaps being the grains' poses, until the packing relaxes), the
/// membrane's terminal speed times sqrt(factor), and the time step `timeStepFraction` of the
/// new shortest collision time.
void restoreStiffened(Simulation& into, RestartState soft, const CaseDescription& stiffCase, double factor,
                      double timeStepFraction);

}  // namespace rdem
