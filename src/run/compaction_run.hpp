// One radial compaction from settings to DIR/summary.json, DIR/timeseries.csv and
// DIR/state.toml: shared by `rdem compact` and `rdem sweep`. The output directory is
// checked before any work; results are written atomically at the end.
// Two phases: the soft one at k_n / (p d) = stiffnessLevel to the stop criterion, then (with
// stiffen > 1) the stiffened one, the contacts `stiffen` times stiffer (the time step / and
// the membrane's terminal speed x sqrt(stiffen)), to the criterion again: the packing the
// soft phase found, brought towards the rigid-grain limit (experiments/rigid_limit).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "geometry/rshape_mesh.hpp"
#include "io/checkpoint.hpp"
#include "io/compaction_summary.hpp"
#include "run/stepped_system.hpp"
#include "simulation/compaction_case.hpp"
#include "simulation/stop_criterion.hpp"

namespace rdem {

struct CompactionRun {
  CompactionSettings settings;
  StopSettings stop;
  std::string shapeLabel;  ///< "hexapod", "pentagon", "sphere", or the library name
  double alpha = 1.0;      ///< for the summary (eta = 1 - 1/alpha)
  std::string outDirectory = "compaction";
  long sampleEvery = 100;   ///< steps between two energy samples / time-series rows
  double coreMargin = 2.0;  ///< core ball radius = R - coreMargin * (bounding diameter of the grain)
  int threads = 1;
  bool quiet = false;
  double progressInterval = 5.0;       ///< seconds between two progress lines in a log or a pipe
  long checkpointEvery = 0;            ///< steps between two checkpoints (0: none); the end writes one too
  std::string optionsJson;             ///< the command's options, saved in each checkpoint for --resume
  const Checkpoint* resume = nullptr;  ///< continue this checkpoint's run instead of starting one
  long vtkEvery = 0;                   ///< steps between VTK frames in DIR/vtk (0: none); also step 0 and the end
  int vtkResolution = kDefaultMeshResolution;
  /// The stiffening phase's factor (>= 1; 1: none). rdem compact's default is
  /// CompactionOptions::stiffen.
  double stiffen = 1.0;
  /// What each phase's run loop steps: the phase's Simulation itself (empty), or the system it
  /// holds split over MPI ranks (app/ranks.hpp), every rank then calling runCompaction alike.
  std::function<std::unique_ptr<SteppedSystem>(Simulation&)> systemOf;
  /// Whether this process writes the output directory (over ranks: rank 0 only).
  bool writes = true;
  /// Over ranks, collective: the writing process's yes or no, on every process (the others'
  /// value is ignored): what it found in the output directory. Empty: this process's own.
  std::function<bool(bool)> fromWriter;
};

/// The writing process's answer (CompactionRun::fromWriter), or `yes` in one process.
inline bool writersAnswer(const CompactionRun& run, bool yes) {
  return run.fromWriter ? run.fromWriter(run.writes && yes) : yes;
}

/// Runs it (or, with `resume`, continues it: the results are then bitwise those of the run
/// straight through at the same thread count); returns the summary (also written). Throws SimulationError when the run
/// blows up (the partial time series is kept) and std::runtime_error on I/O failure.
CompactionSummary runCompaction(const CompactionRun& run);

}  // namespace rdem
