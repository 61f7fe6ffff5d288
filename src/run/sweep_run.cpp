#include "run/sweep_run.hpp"

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/directory_lock.hpp"
#include "io/input_error.hpp"
#include "run/compaction_run.hpp"

namespace rdem {

namespace fs = std::filesystem;

namespace {

void logWaiting(const std::string& directory) {
  std::cerr << "rdem: another rdem process is working in " << directory << "; waiting for it\n";
}

/// A point's summary made with other physics than the sweep asks for (the folder's name holds
/// only the shape, alpha and seed) is refused rather than reused. Throws InputError.
void refuseOtherPhysics(const std::string& file, const CompactionSummary& done, const CompactionRun& run) {
  const CompactionSettings& asked = run.settings;
  const auto differ = [&](const char* key, double made, double wanted) {
    if (made == wanted) return;
    std::ostringstream why;
    why.precision(17);
    why << "the point was made with " << key << " = " << made << ", this sweep asks for " << wanted
        << "; remove its folder or run the sweep with the same options";
    throw InputError(file, 0, key, why.str());
  };
  differ("np", done.np, asked.count);
  differ("seed", static_cast<double>(done.seed), static_cast<double>(asked.seed));
  differ("mu", done.mu, asked.friction);
  differ("en", done.en, asked.restitution);
  differ("pressure", done.pressure, asked.pressure);
  differ("stiffness_level", done.stiffnessLevel, asked.stiffnessLevel);
  differ("stiffen", done.stiffen, run.stiffen);
  differ("viscous_damping", done.viscousDamping, asked.viscousDamping);
  differ("periodic", done.periodic, asked.periodic);
}

}  // namespace

std::string sweepPointName(const std::string& shape, double alpha, std::uint64_t seed) {
  std::ostringstream name;
  name << shape << "_a" << alpha << "_s" << seed;
  return name.str();
}

std::vector<CompactionRun> sweepPoints(const CompactionOptions& options) {
  std::vector<CompactionRun> runs;
  for (double alpha : options.alphas)
    for (std::uint64_t seed : options.seeds)
      runs.push_back(options.toRun(
          alpha, seed, (fs::path(options.outDirectory) / sweepPointName(options.shapeLabel(), alpha, seed)).string()));
  return runs;
}

CompactionSummary runSweepPoint(const CompactionRun& run, void (*log)(const std::string&)) {
  // Held from the look at the folder to the end of the run: a second process given the same
  // point waits, then finds it done. Over ranks the writing rank alone holds it, and looks.
  std::optional<DirectoryLock> lock;
  if (run.writes) lock.emplace(run.outDirectory, run.quiet ? nullptr : logWaiting);
  const std::string summary = (fs::path(run.outDirectory) / "summary.json").string();
  if (writersAnswer(run, fs::exists(summary))) {
    CompactionSummary done = readSummary(summary);
    refuseOtherPhysics(summary, done, run);
    if (log) log(run.outDirectory + " already done, skipped");
    return done;
  }
  return runOrResumeCompaction(run, log);
}

CompactionSummary runOrResumeCompaction(const CompactionRun& run, void (*log)(const std::string&)) {
  const std::string checkpointFile = checkpointPath(run.outDirectory);
  Checkpoint checkpoint;
  CompactionRun point = run;
  if (writersAnswer(run, fs::exists(checkpointFile))) {
    checkpoint = readCheckpoint(checkpointFile);
    if (CompactionOptions::fromJson(checkpoint.options, checkpointFile).physicsJson() !=
        CompactionOptions::fromJson(run.optionsJson, checkpointFile).physicsJson())
      throw InputError(checkpointFile, 0, "options",
                       "saved by a sweep with other options; remove it or run the sweep with the same options");
    point.resume = &checkpoint;
  }
  if (log) log((point.resume ? "resuming " : "running ") + run.outDirectory);
  return runCompaction(point);
}

std::vector<CompactionSummary> collectSweepPoints(const std::vector<CompactionRun>& runs) {
  std::string missing;
  size_t count = 0;
  for (const CompactionRun& run : runs)
    if (!fs::exists(fs::path(run.outDirectory) / "summary.json")) {
      missing += (count++ ? ", " : "") + run.outDirectory;
    }
  if (count > 0)
    throw InputError("<command line>", 0, "--collect",
                     std::to_string(count) + " of " + std::to_string(runs.size()) +
                         " points have no summary.json yet (run their lines of the plan): " + missing);
  std::vector<CompactionSummary> rows;
  for (const CompactionRun& run : runs) {
    const std::string summary = (fs::path(run.outDirectory) / "summary.json").string();
    rows.push_back(readSummary(summary));
    refuseOtherPhysics(summary, rows.back(), run);
  }
  return rows;
}

std::string writeSweepTable(const std::string& directory, const std::vector<CompactionSummary>& rows) {
  std::ostringstream csv;
  for (size_t k = 0; k < sweepColumns().size(); ++k) csv << (k ? "," : "") << sweepColumns()[k];
  csv << "\n";
  for (const CompactionSummary& s : rows) csv << sweepRow(s) << "\n";
  const std::string path = (fs::path(directory) / "sweep.csv").string();
  writeFileAtomically(path, csv.str());
  return path;
}

}  // namespace rdem
