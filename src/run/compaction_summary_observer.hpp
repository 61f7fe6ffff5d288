// The end of a radial compaction as an observer: when the run completes, the packing
// analysis of the paper's section 4 (Phi, Phi_core, Z, Zc with eq. 8, rattlers) on the final
// state, written as DIR/summary.json, and the state as DIR/state.toml (a case that `rdem
// run` continues). Nothing is written when the run is interrupted or fails, nor at the end of
// a soft phase that a stiffening phase follows (its analysis is kept for the final summary).
#pragma once

#include <functional>
#include <optional>

#include "io/compaction_summary.hpp"
#include "run/compaction_run.hpp"
#include "run/observer.hpp"
#include "simulation/case_description.hpp"

namespace rdem {

/// The analysis of a compaction's state (the summary's fields, but the soft phase's):
/// legSteps and legSeconds give the grain-steps per second of the leg.
CompactionSummary summarizeCompaction(const Simulation& sim, const CompactionRun& run, const CaseDescription& c,
                                      const StopCriterion& stop, double wallSeconds, long legSteps, double legSeconds);

class CompactionSummaryObserver final : public Observer {
 public:
  /// wallSeconds(): the wall time of the whole run so far, all legs. softPhase: the analysis
  /// at the end of the soft phase when this leg is the stiffened one, else null.
  CompactionSummaryObserver(const CompactionRun& run, const CaseDescription& c, const StopCriterion& stop,
                            std::function<double()> wallSeconds, const CompactionSummary* softPhase)
      : run_(run), case_(c), stop_(stop), wallSeconds_(std::move(wallSeconds)), softPhase_(softPhase) {}

  void observe(const Simulation&, RunControl&) override {}
  void end(const Simulation& sim, RunEnd how, RunControl& run) override;
  /// The analysis at the end of a completed leg.
  const std::optional<CompactionSummary>& summary() const { return summary_; }
  /// Whether it was the run's last leg (its summary and state were written).
  bool written() const { return written_; }

 private:
  const CompactionRun& run_;
  const CaseDescription& case_;
  const StopCriterion& stop_;
  std::function<double()> wallSeconds_;
  const CompactionSummary* softPhase_;
  std::optional<CompactionSummary> summary_;
  bool written_ = false;
};

}  // namespace rdem
