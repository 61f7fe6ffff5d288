// The options of a compaction, shared by `rdem compact`, `rdem sweep` (app/compaction_cli.hpp
// puts them on the command line) and rdem.compact in Python, with their defaults and their
// validation: every bad value becomes an InputError naming the option (--np on the command
// line, np in saved options and Python keywords), before any work is done.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "run/compaction_run.hpp"
#include "run/shape_options.hpp"

namespace rdem {

/// Where options come from, which says how an error names them.
enum class OptionOrigin {
  commandLine,   ///< "--np"
  savedOptions,  ///< "np", in a checkpoint's saved options
  keywords,      ///< "np", a keyword of rdem.compact(...)
};

struct CompactionOptions {
  ShapeOptions shape;
  double alpha = 1.0;
  /// Where the options come from, for messages: the command line, or the checkpoint whose
  /// saved options they are (fromJson).
  std::string source = "<command line>";
  OptionOrigin origin = OptionOrigin::commandLine;
  std::vector<double> alphas;           // sweep
  std::vector<std::uint64_t> seeds{1};  // sweep
  int np = 500;
  double mu = 0.0, en = 0.1, pressure = 1.0, stiffnessLevel = 1e3;
  /// After the criterion, the contacts this many times stiffer and the criterion again
  /// (run/compaction_run.hpp); 1: no stiffening phase.
  double stiffen = 10.0;
  std::string frictionRule = "paper";     ///< eq. 3 (physics/coulomb_friction.hpp)
  std::string contactHandover = "blend";  ///< contact/handover_blend.hpp
  std::uint64_t seed = 1;
  int threads = 1;
  long maxSteps = 3000000;
  bool quiet = false;
  bool periodic = false;  ///< a pressure-controlled periodic cell instead of the membrane
  std::string outDirectory = "compaction";
  double initialPackingFraction = 0.0, membraneMassRatio = 0.0, initialSpeed = 0.1, timeStepFraction = 0.0;
  double viscousDamping = 0.0;
  double skinRatio = 0.0;
  double membraneSpeedLimit = 0.05, kineticRatio = 1e-4, elasticTolerance = 1e-3, coreMargin = 2.0;
  long window = 2000, sampleEvery = 100;
  long checkpointEvery = 0;
  double progressInterval = 5.0;
  long vtkEvery = 0;
  int vtkResolution = kDefaultMeshResolution;

  /// The shape's label in summaries and sweep folder names ("sphere" when none is given).
  std::string shapeLabel() const;
  /// The run for one alpha and seed into `directory`, validated (throws InputError).
  CompactionRun toRun(double alphaValue, std::uint64_t seedValue, const std::string& directory) const;

  /// Every option, for a checkpoint (file paths made absolute, so that a resume from
  /// another working directory finds them).
  std::string toJson() const;
  /// Throws InputError(file, 0, key, ...) when a key is missing or of the wrong type.
  static CompactionOptions fromJson(const std::string& json, const std::string& file);
  /// Options given by name in a JSON object (Python keywords: the keys of toJson()); the
  /// others keep their defaults. Throws InputError(caller, 0, key, ...) for an unknown key or
  /// a value of the wrong type.
  static CompactionOptions fromKeywords(const std::string& json, const std::string& caller);
  /// toJson() without the options a resume may change: equal for two runs of one physics.
  std::string physicsJson() const;
};

}  // namespace rdem
