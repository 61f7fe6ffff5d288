#include "app/compaction_options.hpp"

#include "app/commands.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "simulation/setup.hpp"

namespace rdem {

void CompactionOptions::addTo(CLI::App& c, bool withAlphaList) {
  shape.addTo(c, /*withAlpha=*/false);
  c.get_option("--shape")->default_str("sphere");
  if (withAlphaList) {
    c.add_option("--alpha", alphas, "aspect ratios (L+d)/d >= 1, comma-separated")->delimiter(',')->required();
    c.add_option("--seeds", seeds, "random seeds, comma-separated (one run per alpha and seed)")
        ->delimiter(',')
        ->capture_default_str();
  } else {
    c.add_option("--alpha", alpha, "aspect ratio (L+d)/d >= 1 (hexapod, pentagon, spherocylinder)")
        ->capture_default_str();
    c.add_option("--seed", seed, "random seed (placement, orientations, initial velocities)")->capture_default_str();
  }
  c.add_option("--np", np, "number of grains Np")->capture_default_str();
  c.add_option("--mu", mu, "friction coefficient (eq. 3)")->capture_default_str();
  c.add_option("--friction-rule", frictionRule,
               "f_t at the Coulomb threshold: paper (eq. 3, against the sliding velocity) or spring (along it)")
      ->capture_default_str();
  c.add_option("--contact-handover", contactHandover,
               "blend (contacts appear and vanish with zero weight) or paper (eq. 1 on every elementary contact)")
      ->capture_default_str();
  c.add_option("--en", en, "normal restitution coefficient e_n in (0, 1] (eq. 2)")->capture_default_str();
  c.add_option("--pressure", pressure, "confining pressure p (grain density is 1)")->capture_default_str();
  c.add_option("--stiffness-level", stiffnessLevel, "k_n / (p d); >= 1e3 keeps grains effectively rigid")
      ->capture_default_str();
  c.add_option("--threads", threads, "OpenMP threads for every stage of the step (the result does not depend on it)")
      ->capture_default_str();
  c.add_option("--max-steps", maxSteps, "stop after this many steps if the energy criterion has not")
      ->capture_default_str();
  c.add_flag("--quiet", quiet, "no progress line and no summary on stdout");
  c.add_flag("--periodic", periodic,
             "compact in a pressure-controlled triply periodic cell instead of the membrane (no wall: the packing's "
             "bulk everywhere)");
  c.add_option("--out", outDirectory, "output directory")->capture_default_str();
  c.add_option("--initial-packing-fraction", initialPackingFraction,
               "packing fraction of the initial random state (0: min(0.3, 0.6 x the shape's bounding-sphere filling))")
      ->capture_default_str();
  c.add_option("--membrane-mass", membraneMassRatio,
               "fictitious mass M of eq. 6 / total grain mass (0: automatic, see README)")
      ->capture_default_str();
  c.add_option("--membrane-speed-limit", membraneSpeedLimit,
               "terminal speed of the membrane's optional damping / (d sqrt(k_n/m)); 0: eq. 6 undamped")
      ->capture_default_str();
  c.add_option("--viscous-damping", viscousDamping,
               "background drag rate on the grains' motion / (sqrt(p / density) / d); 0: contact dashpots only")
      ->capture_default_str();
  c.add_option("--skin", skinRatio,
               "Verlet skin / R: the lists are rebuilt when the two largest displacements exceed it "
               "(0: automatic, see README); results do not depend on it")
      ->capture_default_str();
  c.add_option("--initial-speed", initialSpeed, "largest initial grain speed / sqrt(p / density)")
      ->capture_default_str();
  c.add_option("--dt-fraction", timeStepFraction,
               "time step / shortest collision time; 0: 0.08 for shapes without faces, 0.04 with faces")
      ->capture_default_str();
  c.add_option("--ke-ratio", kineticRatio, "stop when E_kin < this x E_el ...")->capture_default_str();
  c.add_option("--elastic-tolerance", elasticTolerance, "... and E_el varied less than this (relative) ...")
      ->capture_default_str();
  c.add_option("--window", window, "... over this many steps")->capture_default_str();
  c.add_option("--sample-every", sampleEvery, "steps between energy samples and time-series rows")
      ->capture_default_str();
  c.add_option("--checkpoint-every", checkpointEvery,
               "steps between two checkpoints in DIR/checkpoint.bin (0: none); one is also written at the end")
      ->capture_default_str();
  c.add_option("--progress-interval", progressInterval, "seconds between two progress lines in a log or a pipe")
      ->capture_default_str();
  c.add_option("--vtk-every", vtkEvery, "steps between VTK frames in DIR/vtk, also at step 0 and the end (0: none)")
      ->capture_default_str();
  c.add_option("--vtk-resolution", vtkResolution, "segments around a grain's spheres and cylinders in VTK frames")
      ->capture_default_str();
  c.add_option("--core-margin", coreMargin,
               "phi_core, Z, Zc are measured in the ball of radius R - margin x (grain bounding diameter)")
      ->capture_default_str();
}

std::string CompactionOptions::shapeLabel() const {
  if (!shape.shapeFile.empty()) return shape.libraryName;
  return shape.kind.empty() ? "sphere" : shape.kind;
}

CompactionRun CompactionOptions::toRun(double alphaValue, std::uint64_t seedValue, const std::string& directory) const {
  // Options read back from a checkpoint are blamed on it, by their saved key.
  auto bad = [&](const std::string& option, const std::string& why) {
    if (source == "<command line>") throw InputError(source, 0, option, why);
    std::string key = option.substr(2);
    std::replace(key.begin(), key.end(), '-', '_');
    throw InputError(source, 0, key, why + " (in the options saved there)");
  };
  for (const auto& [option, value] : {std::pair<const char*, double>{"--alpha", alphaValue},
                                      {"--pressure", pressure},
                                      {"--mu", mu},
                                      {"--en", en},
                                      {"--stiffness-level", stiffnessLevel},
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
  run.settings.shape = s.build();
  run.shapeLabel = shapeLabel();
  // alpha is reported for the elongated generators; other shapes are the alpha = 1 point.
  const bool elongated =
      s.shapeFile.empty() && (s.kind == "hexapod" || s.kind == "pentagon" || s.kind == "spherocylinder");
  if (elongated && s.length > 0.0) alphaValue = 1.0 + s.length / (s.diameter > 0 ? s.diameter : 2.0 * s.radius);
  run.alpha = elongated ? alphaValue : 1.0;
  run.settings.count = np;
  run.settings.pressure = pressure;
  run.settings.stiffnessLevel = stiffnessLevel;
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
