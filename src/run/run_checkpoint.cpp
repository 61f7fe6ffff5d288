#include "run/run_checkpoint.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/case_reader.hpp"
#include "io/input_error.hpp"
#include "simulation/setup.hpp"

namespace rdem {

std::string RunCheckpointOptions::toJson() const {
  nlohmann::json j;
  j["case_file"] = caseFile;
  j["case"] = caseText;
  j["max_steps"] = maxSteps;
  j["checkpoint_every"] = checkpointEvery;
  j["progress_interval"] = progressInterval;
  j["threads"] = threads;
  j["rockable"] = rockable;
  return j.dump(1);
}

RunCheckpointOptions RunCheckpointOptions::fromJson(const std::string& json, const std::string& file) {
  RunCheckpointOptions o;
  try {
    const nlohmann::json j = nlohmann::json::parse(json);
    o.caseFile = j.at("case_file").get<std::string>();
    o.caseText = j.at("case").get<std::string>();
    o.maxSteps = j.at("max_steps").get<long>();
    o.checkpointEvery = j.at("checkpoint_every").get<long>();
    o.progressInterval = j.at("progress_interval").get<double>();
    o.threads = j.at("threads").get<int>();
    o.rockable = j.at("rockable").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, "options", std::string("the saved options cannot be read: ") + e.what());
  }
  return o;
}

RunCheckpointOptions restoreRunCheckpoint(const std::string& file, const Checkpoint& checkpoint,
                                          CaseDescription& description, Simulation& sim) {
  if (checkpoint.command != "run")
    throw InputError(file, 0, "command",
                     "this checkpoint belongs to `rdem " + checkpoint.command + "`; resume it with that command");
  RunCheckpointOptions o = RunCheckpointOptions::fromJson(checkpoint.options, file);
  description = readCaseText(o.caseText, file + " (its case)");
  description.grains.clear();
  description.insertions.clear();
  setUpSimulation(description, sim);
  sim.restore(checkpoint.simulation);
  return o;
}

long caseEndStep(const CaseDescription& description, double timeStep) {
  return description.startStep + static_cast<long>(std::ceil(description.duration / timeStep - 1e-9));
}

}  // namespace rdem
