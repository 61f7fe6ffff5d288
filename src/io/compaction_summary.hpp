// DIR/summary.json of a compaction: what was run and what the final packing is. Every
// field is documented in the README ("summary.json"). Written atomically; read back by
// `rdem sweep` to skip finished points and to assemble sweep.csv.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rdem {

struct CompactionSummary {
  // What was run.
  std::string shape;
  double alpha = 1.0, eta = 0.0, d = 1.0;
  int np = 0;
  double mu = 0.0, en = 0.0, pressure = 0.0, stiffnessLevel = 0.0;
  /// The stiffening factor asked (run/compaction_run.hpp): once the criterion holds, k_n and
  /// k_t were multiplied by it and the run went on to the criterion again; 1: one phase.
  double stiffen = 1.0;
  std::uint64_t seed = 0;
  int threads = 1;
  double initialPackingFraction = 0.0, membraneMassRatio = 0.0, timeStep = 0.0;
  double viscousDamping = 0.0;  ///< the --viscous-damping option (gamma d sqrt(density / p))
  // The final packing.
  /// In a periodic cell (--periodic): phi_core = phi, the core is the whole cell (core_radius
  /// 0) and sphere_radius is the cell's side; the membrane's fields are the cell's.
  bool periodic = false;
  double phi = 0.0, phiCore = 0.0, phiCoreError = 0.0, coreRadius = 0.0, sphereRadius = 0.0;
  double Z = 0.0, Zc = 0.0, ZAllGrains = 0.0, ZcAllGrains = 0.0;
  long coreGrains = 0;
  double isostaticity = 0.0;  ///< constraints per degree of freedom (analysis/coordination.hpp)
  long nSimple = 0, nDouble = 0, nTriple = 0;
  std::array<long, 4> contactsByKind{};  ///< vertex-vertex, vertex-edge, vertex-face, edge-edge
  long boundaryContacts = 0;
  double rattlers = 0.0;
  double kineticOverElastic = 0.0, elasticChange = 0.0, pressureBalance = 0.0;
  /// p and q of the grains' average stress over the membrane's ball, and the fabric's
  /// anisotropy (analysis/stress_fabric.hpp); absent from summaries written before them.
  double grainPressure = 0.0, grainDeviatoricStress = 0.0, fabricAnisotropy = 0.0;
  double meanOverlapOverD = 0.0, maxOverlapOverD = 0.0;
  double meanOverlapCoreOverD = 0.0, maxOverlapCoreOverD = 0.0;  ///< contacts of two core grains
  /// The packing at the end of the soft phase (k_n / (p d) = stiffness_level), before the
  /// stiffening; the final packing's values when there was no stiffening.
  long stepsSoft = 0;
  double phiCoreSoft = 0.0, ZSoft = 0.0, ZcSoft = 0.0, isostaticitySoft = 0.0, meanOverlapOverDSoft = 0.0;
  // The run.
  std::string stoppedBy;
  long steps = 0;
  double simulatedTime = 0.0, wallSeconds = 0.0, grainStepsPerSecond = 0.0;
};

/// Sets to's soft-phase fields to soft's final packing (soft = to: a compaction of one phase).
void copySoftPhase(CompactionSummary& to, const CompactionSummary& soft);

std::string toJson(const CompactionSummary& s);
void writeSummary(const std::string& path, const CompactionSummary& s);
/// Throws std::runtime_error naming the file when it cannot be read or lacks a field.
CompactionSummary readSummary(const std::string& path);
/// The same from the JSON text itself (a checkpoint keeps its soft phase's summary so);
/// `source` names it in errors.
CompactionSummary summaryFromJson(const std::string& text, const std::string& source);

/// The columns of sweep.csv, in order, and one summary as a row.
const std::vector<std::string>& sweepColumns();
std::string sweepRow(const CompactionSummary& s);

}  // namespace rdem
