#include "run/compaction_options.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "run/thread_limit.hpp"
#include "simulation/setup.hpp"

namespace rdem {

std::string CompactionOptions::shapeLabel() const {
  if (!shape.shapeFile.empty()) return shape.libraryName;
  return shape.kind.empty() ? "sphere" : shape.kind;
}

CompactionRun CompactionOptions::toRun(double alphaValue, std::uint64_t seedValue, const std::string& directory) const {
  // Options read back from a checkpoint or given as Python keywords are blamed by their key.
  auto bad = [&](const std::string& option, const std::string& why) {
    if (origin == OptionOrigin::commandLine) throw InputError(source, 0, option, why);
    std::string key = option.substr(option.find_first_not_of('-'));
    std::replace(key.begin(), key.end(), '-', '_');
    throw InputError(source, 0, key,
                     origin == OptionOrigin::savedOptions ? why + " (in the options saved there)" : why);
  };
  for (const auto& [option, value] : {std::pair<const char*, double>{"--alpha", alphaValue},
                                      {"--pressure", pressure},
                                      {"--mu", mu},
                                      {"--en", en},
                                      {"--stiffness-level", stiffnessLevel},
                                      {"--stiffen", stiffen},
                                      {"--initial-packing-fraction", initialPackingFraction},
                                      {"--membrane-mass", membraneMassRatio},
                                      {"--membrane-speed-limit", membraneSpeedLimit},
                                      {"--skin", skinRatio},
                                      {"--viscous-damping", viscousDamping},
                                      {"--initial-speed", initialSpeed},
                                      {"--dt-fraction", timeStepFraction},
                                      {"--ke-ratio", kineticRatio},
                                      {"--elastic-tolerance", elasticTolerance},
                                      {"--core-margin", coreMargin},
                                      {"--progress-interval", progressInterval}})
    if (!std::isfinite(value)) bad(option, "must be a finite number");
  const bool elongatedKind = shape.shapeFile.empty() &&
                             (shape.kind == "hexapod" || shape.kind == "pentagon" || shape.kind == "spherocylinder");
  if (!elongatedKind && alphaValue != 1.0)
    bad("--alpha", "applies to hexapod, pentagon and spherocylinder only, not to " + shapeLabel());
  if (np <= 0) bad("--np", "must be > 0");
  if (const std::optional<std::string> shortfall = memoryShortfall(np)) bad("--np", *shortfall);
  if (!(pressure > 0.0)) bad("--pressure", "must be > 0");
  if (!(mu >= 0.0)) bad("--mu", "must be >= 0");
  if (!(en > 0.0 && en <= 1.0)) bad("--en", "must be in (0, 1]");
  if (frictionRule != kFrictionRuleNames[0] && frictionRule != kFrictionRuleNames[1])
    bad("--friction-rule", "is \"" + frictionRule + "\"; it must be paper or spring");
  if (contactHandover != kContactHandoverNames[0] && contactHandover != kContactHandoverNames[1])
    bad("--contact-handover", "is \"" + contactHandover + "\"; it must be blend or paper");
  if (!(stiffnessLevel > 0.0)) bad("--stiffness-level", "must be > 0");
  if (!(stiffen >= 1.0 && stiffen <= 1e4)) bad("--stiffen", "must be in [1, 1e4] (1: no stiffening phase)");
  if (threads < 1 || threads > kMaxThreads) bad("--threads", "must be in [1, " + std::to_string(kMaxThreads) + "]");
  if (maxSteps < 0) bad("--max-steps", "must be >= 0 (0: no limit)");
  if (!(initialPackingFraction >= 0.0 && initialPackingFraction < 0.5))
    bad("--initial-packing-fraction", "must be in [0, 0.5)");
  if (!(membraneMassRatio >= 0.0)) bad("--membrane-mass", "must be >= 0 (0: automatic)");
  if (!(membraneSpeedLimit >= 0.0)) bad("--membrane-speed-limit", "must be >= 0 (0: no damping)");
  if (!(skinRatio >= 0.0 && skinRatio <= 10.0)) bad("--skin", "must be 0 (automatic) or in (0, 10]");
  if (!(viscousDamping >= 0.0)) bad("--viscous-damping", "must be >= 0 (0: none)");
  if (!(initialSpeed >= 0.0)) bad("--initial-speed", "must be >= 0");
  if (!(timeStepFraction >= 0.0 && timeStepFraction <= 0.2))
    bad("--dt-fraction", "must be 0 (automatic) or in (0, 0.2]");
  if (!(kineticRatio > 0.0)) bad("--ke-ratio", "must be > 0");
  if (!(elasticTolerance > 0.0)) bad("--elastic-tolerance", "must be > 0");
  if (window < 1) bad("--window", "must be >= 1");
  if (sampleEvery < 1) bad("--sample-every", "must be >= 1");
  if (!(coreMargin >= 0.0)) bad("--core-margin", "must be >= 0");
  if (checkpointEvery < 0) bad("--checkpoint-every", "must be >= 0 (0: no checkpoints)");
  if (!(progressInterval > 0.0)) bad("--progress-interval", "must be > 0");
  if (vtkEvery < 0) bad("--vtk-every", "must be >= 0 (0: no VTK frames)");
  if (vtkResolution < kMinimumMeshResolution || vtkResolution > kMaximumMeshResolution)
    bad("--vtk-resolution",
        "must be in [" + std::to_string(kMinimumMeshResolution) + ", " + std::to_string(kMaximumMeshResolution) + "]");

  ShapeOptions s = shape;
  if (s.kind.empty() && s.shapeFile.empty()) s.kind = "sphere";
  if (s.diameter == 0.0 && s.radius == 0.0) s.diameter = 1.0;
  if (elongatedKind) s.alpha = alphaValue;
  CompactionRun run;
  try {
    run.settings.shape = s.build();
  } catch (const InputError& e) {
    if (origin == OptionOrigin::commandLine || e.file() != "<command line>") throw;
    bad(e.key(), e.message());
  }
  run.shapeLabel = shapeLabel();
  // alpha is reported for the elongated generators; other shapes are the alpha = 1 point.
  const bool elongated =
      s.shapeFile.empty() && (s.kind == "hexapod" || s.kind == "pentagon" || s.kind == "spherocylinder");
  if (elongated && s.length > 0.0) alphaValue = 1.0 + s.length / (s.diameter > 0 ? s.diameter : 2.0 * s.radius);
  run.alpha = elongated ? alphaValue : 1.0;
  run.settings.count = np;
  run.settings.pressure = pressure;
  run.settings.stiffnessLevel = stiffnessLevel;
  run.stiffen = stiffen;
  run.settings.restitution = en;
  run.settings.friction = mu;
  run.settings.contactHandover =
      contactHandover == kContactHandoverNames[0] ? ContactHandover::blend : ContactHandover::paper;
  run.settings.frictionRule = frictionRule == kFrictionRuleNames[0] ? FrictionRule::paper : FrictionRule::spring;
  run.settings.initialPackingFraction = initialPackingFraction;
  run.settings.membraneMassRatio = membraneMassRatio;
  run.settings.initialSpeed = initialSpeed;
  run.settings.membraneSpeedLimit = membraneSpeedLimit;
  run.settings.viscousDamping = viscousDamping;
  run.settings.skinRatio = skinRatio;
  run.settings.timeStepFraction = timeStepFraction;
  run.settings.seed = seedValue;
  run.settings.periodic = periodic;
  run.stop.kineticRatio = kineticRatio;
  run.stop.elasticTolerance = elasticTolerance;
  run.stop.window = window;
  run.stop.maxSteps = maxSteps;
  run.sampleEvery = sampleEvery;
  run.coreMargin = coreMargin;
  run.threads = threads;
  run.quiet = quiet;
  run.progressInterval = progressInterval;
  run.checkpointEvery = checkpointEvery;
  // Saved as the single run it is (a sweep point resumes with `rdem compact --resume`).
  CompactionOptions point = *this;
  point.alpha = alphaValue;
  point.seed = seedValue;
  point.outDirectory = directory;
  run.optionsJson = point.toJson();
  run.vtkEvery = vtkEvery;
  run.vtkResolution = vtkResolution;
  run.outDirectory = directory;
  try {
    prepareOutputDirectory(directory);
  } catch (const std::exception& e) {
    bad("--out", e.what());
  }
  return run;
}

namespace {

std::string absolute(const std::string& path) {
  return path.empty() ? path : std::filesystem::absolute(path).lexically_normal().string();
}

// One list of (key, member) for both directions, so that they cannot drift apart.
template <class Options, class Visit>
void visitOptions(Options& o, Visit visit) {
  visit("shape", o.shape.kind);
  visit("shape_alpha", o.shape.alpha);
  visit("L", o.shape.length);
  visit("d", o.shape.diameter);
  visit("radius", o.shape.radius);
  visit("edge", o.shape.edge);
  visit("size", o.shape.size);
  visit("obj", o.shape.objFile);
  visit("scale", o.shape.scale);
  visit("shape_file", o.shape.shapeFile);
  visit("name", o.shape.libraryName);
  visit("alpha", o.alpha);
  visit("seed", o.seed);
  visit("np", o.np);
  visit("mu", o.mu);
  visit("friction_rule", o.frictionRule);
  visit("contact_handover", o.contactHandover);
  visit("en", o.en);
  visit("pressure", o.pressure);
  visit("stiffness_level", o.stiffnessLevel);
  visit("stiffen", o.stiffen);
  visit("threads", o.threads);
  visit("max_steps", o.maxSteps);
  visit("quiet", o.quiet);
  visit("periodic", o.periodic);
  visit("out", o.outDirectory);
  visit("initial_packing_fraction", o.initialPackingFraction);
  visit("membrane_mass", o.membraneMassRatio);
  visit("initial_speed", o.initialSpeed);
  visit("dt_fraction", o.timeStepFraction);
  visit("membrane_speed_limit", o.membraneSpeedLimit);
  visit("viscous_damping", o.viscousDamping);
  visit("skin", o.skinRatio);
  visit("ke_ratio", o.kineticRatio);
  visit("elastic_tolerance", o.elasticTolerance);
  visit("core_margin", o.coreMargin);
  visit("window", o.window);
  visit("sample_every", o.sampleEvery);
  visit("checkpoint_every", o.checkpointEvery);
  visit("progress_interval", o.progressInterval);
  visit("vtk_every", o.vtkEvery);
  visit("vtk_resolution", o.vtkResolution);
}

}  // namespace

std::string CompactionOptions::toJson() const {
  CompactionOptions copy = *this;
  copy.shape.objFile = absolute(copy.shape.objFile);
  copy.shape.shapeFile = absolute(copy.shape.shapeFile);
  nlohmann::json j;
  visitOptions(copy, [&](const char* key, const auto& value) { j[key] = value; });
  return j.dump(1);
}

CompactionOptions CompactionOptions::fromJson(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, 0, "options", std::string("not JSON: ") + e.what());
  }
  CompactionOptions o;
  visitOptions(o, [&](const char* key, auto& value) {
    if (!j.contains(key)) {
      // A checkpoint from before the stiffening phase existed ran without one.
      if (std::string(key) == "stiffen") {
        o.stiffen = 1.0;
        return;
      }
      // Output cadences, the drag and the skin, added after a checkpoint was written, keep
      // their defaults (a checkpoint from before the drag existed ran without it).
      const std::string k = key;
      if (k == "vtk_every" || k == "vtk_resolution" || k == "progress_interval" || k == "checkpoint_every" ||
          k == "viscous_damping" || k == "skin" || k == "friction_rule" || k == "contact_handover" || k == "periodic")
        return;
      throw InputError(file, 0, key, "missing from the saved options");
    }
    try {
      j.at(key).get_to(value);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file, 0, key, std::string("wrong type in the saved options: ") + e.what());
    }
  });
  o.source = file;
  o.origin = OptionOrigin::savedOptions;
  return o;
}

CompactionOptions CompactionOptions::fromKeywords(const std::string& text, const std::string& caller) {
  const nlohmann::json j = nlohmann::json::parse(text);
  CompactionOptions o;
  std::vector<std::string> known;
  visitOptions(o, [&](const char* key, auto& value) {
    known.emplace_back(key);
    if (!j.contains(key)) return;
    try {
      j.at(key).get_to(value);
    } catch (const nlohmann::json::exception&) {
      throw InputError(caller, 0, key, "has the wrong type (" + j.at(key).dump() + ")");
    }
  });
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string names;
      for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
      throw InputError(caller, 0, key, "is not an option of a compaction; the options are " + names);
    }
  o.source = caller;
  o.origin = OptionOrigin::keywords;
  return o;
}

std::string CompactionOptions::physicsJson() const {
  nlohmann::json j = nlohmann::json::parse(toJson());
  for (const char* key : {"max_steps", "threads", "quiet", "checkpoint_every", "progress_interval", "vtk_every", "skin",
                          "vtk_resolution"})
    j.erase(key);
  return j.dump();
}

}  // namespace rdem
