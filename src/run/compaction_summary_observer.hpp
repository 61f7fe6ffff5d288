// The end of a radial compaction as an observer: when the run completes, the packing
// analysis of the paper's section 4 (Phi, Phi_core, Z, Zc with eq. 8, rattlers) on the final
// state, written as DIR/summary.json, and the state as DIR/state.toml (a case that `rdem
// run` continues). Nothing is written when the run is interrupted or fails.
#pragma once

#include <functional>
#include <optional>

#include "io/compaction_summary.hpp"
#include "run/compaction_run.hpp"
#include "run/observer.hpp"
#include "simulation/case_description.hpp"

namespace rdem {

class CompactionSummaryObserver final : public Observer {
 public:
  /// wallSeconds(): the wall time of the whole run so far, all legs.
  CompactionSummaryObserver(const CompactionRun& run, const CaseDescription& c, const StopCriterion& stop,
                            std::function<double()> wallSeconds)
      : run_(run), case_(c), stop_(stop), wallSeconds_(std::move(wallSeconds)) {}

  void observe(const Simulation&, RunControl&) override {}
  void end(const Simulation& sim, RunEnd how, RunControl& run) override;
  /// The summary written at the end of a completed run.
  const std::optional<CompactionSummary>& summary() const { return summary_; }

 private:
  const CompactionRun& run_;
  const CaseDescription& case_;
  const StopCriterion& stop_;
  std::function<double()> wallSeconds_;
  std::optional<CompactionSummary> summary_;
};

}  // namespace rdem
