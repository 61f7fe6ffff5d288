#include "io/rockable/rockable_conf.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <fstream>
#include <functional>
#include <istream>
#include <optional>
#include <set>

#include "io/input_error.hpp"
#include "io/text_tokens.hpp"

namespace rdem {
namespace {

// Where a keyword is expected, Rockable's kwParser skips the rest of the line after these.

// Switches that Rockable turns on with a value > 0 (or, for usePeriodicCell, with 1): off,
// they are ignored; on, they change the physics in ways rdem has no equivalent of.
struct Switch {
  const char* key;
  bool onlyOneIsOn;  ///< usePeriodicCell: Rockable tests == 1; the others test > 0
  const char* why;
};
const std::vector<Switch> kSwitches = {
    {"numericalDampingCoeff", false, "Cundall's numerical damping is not in rdem's model"},
    {"VelocityBarrier", false,
     "Rockable then scales every acceleration component by (1 - r)/(1 + r), r = |v/barrier|^p, which rdem does not"},
    {"AngularVelocityBarrier", false,
     "Rockable then scales every angular acceleration component by (1 - r)/(1 + r), which rdem does not"},
    // Rockable's script bindings spell the barriers so; accepted with the same meaning.
    {"velocityBarrier", false, "Rockable's velocity barrier is not in rdem's model"},
    {"angularVelocityBarrier", false, "Rockable's angular velocity barrier is not in rdem's model"},
    {"preventCrossingLength", false, "rdem has no anti-crossing correction"},
    {"usePeriodicCell", true, "rdem has no periodic cell"},
};

// Keys whose values do not change rdem's physics: read (so that their values are checked)
// and reported as ignored.
const std::vector<std::string> kIgnoredNumbers = {"interVerlet",
                                                  "interConf",
                                                  "DVerlet",
                                                  "dVerlet",
                                                  "dispUpdateNL",
                                                  "angleUpdateNL",
                                                  "VelocityBarrierExponent",
                                                  "AngularVelocityBarrierExponent"};
const std::vector<std::string> kIgnoredIntegers = {
    "dynamicUpdateNL", "ParamsInInterfaces", "boxForLinkCellsOpt", "iconf", "precision", "bondStiffnessPerInterface"};
// parallel_mode: how Rockable's threads sum the forces (the same forces, in another order).
const std::vector<std::string> kIgnoredWords = {"AddOrRemoveInteractions", "UpdateNL", "parallel_mode"};
// Group-pair parameters of the bonds (Interfaces, refused) and of other force laws.
const std::vector<std::string> kIgnoredPairParameters = {
    "viscTContact",  "knInnerBond",   "ktInnerBond",  "krInnerBond", "en2InnerBond", "fn0InnerBond", "ft0InnerBond",
    "mom0InnerBond", "powInnerBond",  "knOuterBond",  "ktOuterBond", "krOuterBond",  "en2OuterBond", "fn0OuterBond",
    "ft0OuterBond",  "mom0OuterBond", "powOuterBond", "gcInnerBond", "gcOuterBond"};
const std::vector<std::string> kContactParameters = {"knContact", "en2Contact", "ktContact",
                                                     "muContact", "krContact",  "murContact"};

// Keys Rockable knows that change the system in ways rdem cannot reproduce, with the
// numbers that follow them (so that reading goes on and every refusal is listed at once).
struct RefusedWithValues {
  const char* key;
  int numbers;
  const char* why;
};
const std::vector<RefusedWithValues> kRefusedWithValues = {
    {"h", 9, "rdem has no periodic cell"},
    {"vh", 9, "rdem has no periodic cell"},
    {"ah", 9, "rdem has no periodic cell"},
    {"mh", 1, "rdem has no periodic cell"},
    {"dh", 1, "rdem has no periodic cell"},
    {"cellMomentumCorrection", 1, "rdem has no periodic cell"},
    {"cellVelocityCorrection", 1, "rdem has no periodic cell"},
    {"useKineticStress", 1, "rdem has no periodic cell"},
    {"cellRelattice", 1, "rdem has no periodic cell"},
    {"cellDriveCauchy", 1, "rdem has no periodic cell"},
    {"useSoftParticles", 2, "rdem's grains are rigid"},
    {"useViscousTime", 1, "rdem's grains are rigid"},
};
// The same, followed by a count N and N particle numbers.
const std::vector<RefusedWithValues> kRefusedWithParticleList = {
    {"defineElasticParticles", 2, "rdem's grains are rigid"},
    {"defineViscousParameters", 2, "rdem's grains are rigid"},
    {"defineViscousTime", 1, "rdem's grains are rigid"},
};
// Lists `Key N` that are refused when N > 0, with the numbers of each of their N entries
// (0: one line each).
const std::vector<RefusedWithValues> kRefusedLists = {
    {"SoftParticles", 0, "rdem's grains are rigid"},
    {"Transformations", 10, "rdem's grains are rigid"},
    {"SpringJoints", 9, "rdem has no spring joints"},
};
// The rest of the line is the refused key's.
const std::vector<std::pair<std::string, std::string>> kRefused = {
    {"BodyForce", "rdem has no body force but gravity"},
    {"Tempo", "rdem's parameters do not vary in time"},
    {"initSpringJoint", "rdem has no spring joints"},
    {"separator", "rdem reads only the default separator"},
    {"stickBCM", "rdem has no bonds"},
    {"stickVerticesInClusters", "rdem has no bonds"},
    {"stickVerticesInClustersMoments", "rdem has no bonds"},
    {"stickClusters", "rdem has no bonds"},
    {"copyParamsToInterfaces", "rdem has no bonds"},
    {"setStiffnessRatioInterfaces", "rdem has no bonds"},
    {"setVariableStickParams", "rdem has no bonds"},
    {"randomlyOrientedVelocities", "this pre-processing command changes the state; run it in Rockable first"},
    {"randomlyOrientedVelocitiesClusters", "this pre-processing command changes the state; run it in Rockable first"},
    {"setAllVelocities", "this pre-processing command changes the state; run it in Rockable first"},
    {"homothetyRange", "this pre-processing command changes the state; run it in Rockable first"},
    {"particlesClonage", "this pre-processing command changes the state; run it in Rockable first"},
};

const std::vector<std::string> kParticleColumns = {
    "group", "cluster", "homothety", "pos.x", "pos.y", "pos.z",  "vel.x",  "vel.y",  "vel.z",  "acc.x",  "acc.y",
    "acc.z", "Q.w",     "Q.x",       "Q.y",   "Q.z",   "vrot.x", "vrot.y", "vrot.z", "arot.x", "arot.y", "arot.z"};
constexpr int kInteractionValues = 23;  // i j type isub jsub n(3) dn pos(3) vel(3) fn ft(3) mom(3) damp

bool contains(const std::vector<std::string>& list, const std::string& key) {
  return std::find(list.begin(), list.end(), key) != list.end();
}

class ConfParser {
 public:
  ConfParser(std::vector<TextToken> tokens, std::string file) : tokens_(std::move(tokens)) {
    conf_.file = std::move(file);
  }

  RockableConf parse() {
    if (tokens_.empty()) fail(0, "Rockable", "the file is empty (a Rockable conf starts with 'Rockable <date>')");
    const TextToken& first = tokens_[pos_++];
    if (first.text != "Rockable")
      fail(first.line, "Rockable", "a Rockable conf file starts with the word 'Rockable', not '" + first.text + "'");
    conf_.date = value(first, "the format date (e.g. 21-08-2022)").text;
    while (!atEnd()) {
      const TextToken& key = tokens_[pos_++];
      if (isRockableComment(key.text)) {
        skipRestOfLine(key.line);
        continue;
      }
      readKey(key);
      if (stopped_) break;
    }
    if (!refusals_.empty()) throwRefusals();
    return std::move(conf_);
  }

 private:
  bool atEnd() const { return pos_ >= tokens_.size(); }
  void skipRestOfLine(int line) {
    while (!atEnd() && tokens_[pos_].line == line) ++pos_;
  }
  // A malformed file stops the reading at once (with the refusals found so far); a keyword
  // that changes the physics is refused, and reading goes on, so that one run lists them all.
  [[noreturn]] void fail(int line, const std::string& key, const std::string& message) {
    refusals_.push_back({line, key, message});
    throwRefusals();
  }
  void refuse(int line, const std::string& key, const std::string& message) {
    refusals_.push_back({line, key, message});
  }
  [[noreturn]] void throwRefusals() const {
    const Refusal& first = refusals_.front();
    std::string message = first.message;
    for (size_t k = 1; k < refusals_.size(); ++k) {
      const Refusal& r = refusals_[k];
      message += std::string("\n") + InputError(conf_.file, r.line, r.key, r.message).what();
    }
    throw InputError(conf_.file, first.line, first.key, message);
  }
  /// Skips the rest of a refused key (its values or, past the syntax rdem knows, its line).
  void skipNumbers(const TextToken& key, int count) {
    for (int c = 0; c < count; ++c) number(key, "value " + std::to_string(c + 1) + " of " + std::to_string(count));
  }

  const TextToken& value(const TextToken& key, const std::string& what) {
    if (atEnd()) fail(key.line, key.text, "missing value: the file ends where " + what + " was expected");
    return tokens_[pos_++];
  }
  double number(const TextToken& key, const std::string& what) {
    const TextToken& t = value(key, what);
    if (const auto x = parseFiniteNumber(t.text)) return *x;
    fail(t.line, key.text, "expected " + what + " (a finite number), got '" + t.text + "'");
  }
  long long integer(const TextToken& key, const std::string& what, long long minimum) {
    const TextToken& t = value(key, what);
    const auto x = parseInteger(t.text);
    if (!x) fail(t.line, key.text, "expected " + what + " (an integer), got '" + t.text + "'");
    if (*x < minimum) fail(t.line, key.text, "expected " + what + " >= " + std::to_string(minimum) + ", got " + t.text);
    return *x;
  }
  Vec3 vec3(const TextToken& key, const std::string& what) {
    Vec3 v;
    for (int c = 0; c < 3; ++c) v[c] = number(key, what + " (three numbers)");
    return v;
  }
  // As in Rockable, the last value given wins (a conf with keys appended at its end is
  // common); the repetition is reported.
  template <class T>
  void store(GivenValue<T>& slot, const TextToken& key, T value) {
    if (slot.given())
      conf_.warnings.push_back(conf_.file + ":" + std::to_string(key.line) + ": key '" + key.text +
                               "': given again (first on line " + std::to_string(slot.line) +
                               "); this value is used, as in Rockable");
    slot.value = std::move(value);
    slot.line = key.line;
  }
  void ignore(const TextToken& key) { conf_.ignoredKeys.emplace_back(key.text, key.line); }

  GroupPair groupPair(const TextToken& key) {
    const long long g1 = integer(key, "the first group", 0);
    const long long g2 = integer(key, "the second group", 0);
    return {std::min(g1, g2), std::max(g1, g2)};
  }

  void readKey(const TextToken& key) {
    const std::string& k = key.text;
    if (k == "t") return store(conf_.t, key, number(key, "the time"));
    if (k == "tmax") return store(conf_.tmax, key, number(key, "the end time"));
    if (k == "dt") {
      const double dt = number(key, "the time step");
      if (!(dt > 0.0)) fail(key.line, k, "the time step must be > 0, got " + shortestNumber(dt));
      return store(conf_.dt, key, dt);
    }
    if (k == "gravity") return store(conf_.gravity, key, vec3(key, "the gravity vector"));
    if (k == "density") return readDensity(key);
    if (k == "forceLaw") {
      const std::string law = value(key, "the force law's name").text;
      if (law != "Default")
        refuse(key.line, k,
               "force law '" + law +
                   "': rdem reproduces only Rockable's Default law (linear spring-dashpot "
                   "with Coulomb friction)");
      return store(conf_.forceLaw, key, law);
    }
    if (k == "Integrator") {
      const std::string name = value(key, "the integrator's name").text;
      if (name != "velocityVerlet")
        refuse(key.line, k, "integrator '" + name + "': rdem integrates with velocity Verlet only (velocityVerlet)");
      return store(conf_.integrator, key, name);
    }
    if (k == "ContactPartnership") {
      const std::string name = value(key, "the partnership model").text;
      if (name != "None")
        refuse(key.line, k,
               "model '" + name + "': rdem does not weight the contacts of a pair (only None is accepted)");
      return ignore(key);
    }
    if (k == "glue_with_walls") {
      const std::string yes = value(key, "yes or no").text;
      if (yes == "yes" || yes == "YES" || yes == "y" || yes == "Y" || yes == "1")
        refuse(key.line, k, "rdem has no glued walls");
      return ignore(key);
    }
    if (contains(kContactParameters, k)) {
      const GroupPair groups = groupPair(key);
      return storeContactParameter(key, k, groups, number(key, "the value"));
    }
    if (k == "en2ContactFromViscRate") {
      const GroupPair groups = groupPair(key);
      const double rate = number(key, "the viscous damping rate");
      if (!(rate >= 0.0 && rate < 1.0))
        fail(key.line, k, "the damping rate must be in [0, 1), got " + shortestNumber(rate));
      // As Rockable: en2 = exp(-rate pi / sqrt(1 - rate^2)).
      return storeContactParameter(key, "en2Contact", groups, std::exp(-rate * kPi / std::sqrt(1.0 - rate * rate)));
    }
    if (k == "nDriven") return store(conf_.nDriven, key, integer(key, "the number of driven bodies", 0));
    if (k == "shapeFile") return store(conf_.shapeFile, key, value(key, "the shape library's file name").text);
    if (k == "Particles") return readParticles(key);
    if (k == "Interactions") return readInteractions(key);
    if (k == "Interfaces") {
      const long long n = integer(key, "the number of interfaces", 0);
      if (n > 0) {
        refuse(key.line, k, std::to_string(n) + " breakable interfaces (bonds): rdem has no bonds");
        stopped_ = true;  // their lines' layout depends on the Rockable version
      }
      return;
    }
    if (k == "DataExtractor") {  // output only; its arguments depend on the extractor
      skipRestOfLine(key.line);
      return ignore(key);
    }
    for (const Switch& sw : kSwitches)
      if (k == sw.key) {
        const double x = number(key, "the value");
        if (sw.onlyOneIsOn ? x == 1.0 : x > 0.0)
          return refuse(key.line, k,
                        shortestNumber(x) + (sw.onlyOneIsOn ? " turns it on" : " > 0 turns it on (0 or less is off)") +
                            ": " + sw.why);
        return ignore(key);
      }
    for (const RefusedWithValues& r : kRefusedWithValues)
      if (k == r.key) {
        skipNumbers(key, r.numbers);
        return refuse(key.line, k, std::string("not supported: ") + r.why);
      }
    for (const RefusedWithValues& r : kRefusedWithParticleList)
      if (k == r.key) {
        skipNumbers(key, r.numbers);
        const long long n = integer(key, "the number of particles", 0);
        skipNumbers(key, static_cast<int>(std::min<long long>(n, INT_MAX)));
        return refuse(key.line, k, std::string("not supported: ") + r.why);
      }
    for (const RefusedWithValues& r : kRefusedLists)
      if (k == r.key) return readRefusedList(key, r);
    if (contains(kIgnoredNumbers, k)) {
      number(key, "the value");
      return ignore(key);
    }
    if (contains(kIgnoredIntegers, k)) {
      integer(key, "the value", LLONG_MIN);
      return ignore(key);
    }
    if (k == "cellMinSizes") {
      vec3(key, "the cell sizes");
      return ignore(key);
    }
    if (contains(kIgnoredWords, k)) {
      value(key, "the option's name");
      return ignore(key);
    }
    if (contains(kIgnoredPairParameters, k)) {
      groupPair(key);
      number(key, "the value");
      return ignore(key);
    }
    for (const auto& [refused, why] : kRefused)
      if (k == refused) {
        skipRestOfLine(key.line);
        return refuse(key.line, k, "not supported: " + why);
      }
    // Rockable warns and reads on; rdem cannot tell what the word meant, so refuses it (and
    // the rest of its line, as its values).
    skipRestOfLine(key.line);
    refuse(key.line, k, "unknown keyword (rdem knows: " + keyList() + ")");
  }

  void readRefusedList(const TextToken& key, const RefusedWithValues& r) {
    const long long n = integer(key, "the number of entries", 0);
    if (n == 0) return ignore(key);
    refuse(key.line, key.text, std::to_string(n) + " entries: not supported: " + r.why);
    for (long long e = 0; e < n && !atEnd(); ++e) {
      while (!atEnd() && isRockableComment(tokens_[pos_].text)) skipRestOfLine(tokens_[pos_].line);
      if (atEnd()) break;
      if (r.numbers == 0)
        skipRestOfLine(tokens_[pos_].line);
      else
        skipNumbers(key, r.numbers);
    }
  }

  static std::string keyList() {
    std::string s;
    for (const std::string& k : rockableConfKeys()) s += (s.empty() ? "" : ", ") + k;
    return s;
  }

  void readDensity(const TextToken& key) {
    const long long group = integer(key, "the group", 0);
    const double density = number(key, "the density");
    if (conf_.particlesLine > 0)
      fail(key.line, "density",
           "given after Particles (line " + std::to_string(conf_.particlesLine) +
               "): Rockable computes the masses when it reads the particles, so this value would not apply to them");
    if (!(density > 0.0)) fail(key.line, "density", "the density must be > 0, got " + shortestNumber(density));
    store(conf_.density[group], key, density);
  }

  void storeContactParameter(const TextToken& key, const std::string& name, const GroupPair& groups, double x) {
    store(conf_.contactParameters[name][groups], key, x);
  }

  // Rockable's Particles reader (initParser): N particles of 23 tokens; '#' starts a comment
  // line and '!' a disabled particle, which counts in N.
  void readParticles(const TextToken& key) {
    const long long announced = integer(key, "the number of particles", 0);
    if (!conf_.shapeFile.given())
      fail(key.line, "shapeFile", "no shapeFile before Particles (Rockable needs the shapes to read the particles)");
    conf_.particlesLine = key.line;
    conf_.particles.clear();  // as Rockable, a second Particles replaces the first
    long long expected = announced;
    while (static_cast<long long>(conf_.particles.size()) < expected) {
      const std::string progress = "Particles announces " + std::to_string(announced) + " particles but ";
      const std::string given = std::to_string(conf_.particles.size()) + " are given";
      if (atEnd()) fail(key.line, "Particles", progress + "the file ends after " + given);
      const TextToken& name = tokens_[pos_++];
      if (name.text[0] == '#' || name.text[0] == '!') {
        if (name.text[0] == '!') --expected;
        skipRestOfLine(name.line);
        continue;
      }
      if (isRockableConfKeyword(name.text))
        fail(key.line, "Particles",
             progress + "keyword '" + name.text + "' on line " + std::to_string(name.line) + " comes after " + given);
      conf_.particles.push_back(readParticle(name));
    }
  }

  RockableParticle readParticle(const TextToken& name) {
    double values[22];
    for (int c = 0; c < 22; ++c) {
      const std::string what = kParticleColumns[c] + " of the particle on line " + std::to_string(name.line);
      if (atEnd())
        fail(name.line, "Particles",
             "the file ends after " + std::to_string(c) + " of the 22 values after the shape name");
      const TextToken& t = tokens_[pos_];
      const bool integral = c < 2;  // group and cluster
      std::optional<double> x;
      if (!integral) {
        x = parseFiniteNumber(t.text);
      } else if (const auto i = parseInteger(t.text)) {
        x = static_cast<double>(*i);
      }
      if (!x) {
        if (t.line != name.line)
          fail(name.line, "Particles",
               "the particle on this line has " + std::to_string(c) + " of the 22 values after its name (expected " +
                   kParticleColumns[c] + ", found '" + t.text + "' on line " + std::to_string(t.line) + ")");
        fail(t.line, "Particles",
             "expected " + what + (integral ? " (an integer)" : " (a finite number)") + ", got '" + t.text + "'");
      }
      if (integral && *x < 0) fail(t.line, "Particles", "expected " + what + " >= 0, got " + t.text);
      values[c] = *x;
      ++pos_;
    }
    RockableParticle p;
    p.line = name.line;
    p.shapeName = name.text;
    p.group = static_cast<long long>(values[0]);
    p.cluster = static_cast<long long>(values[1]);
    p.homothety = values[2];
    p.position = Vec3(values[3], values[4], values[5]);
    p.velocity = Vec3(values[6], values[7], values[8]);
    p.acceleration = Vec3(values[9], values[10], values[11]);
    p.orientation = Quat(values[12], values[13], values[14], values[15]);  // w x y z
    p.angularVelocity = Vec3(values[16], values[17], values[18]);
    p.angularAcceleration = Vec3(values[19], values[20], values[21]);
    return p;
  }

  // Contact histories: checked (so that a truncated file is noticed), not kept.
  void readInteractions(const TextToken& key) {
    const long long n = integer(key, "the number of interactions", 0);
    store(conf_.interactions, key, n);
    for (long long k = 0; k < n; ++k) {
      const std::string which = "interaction " + std::to_string(k + 1) + " of " + std::to_string(n);
      if (atEnd()) fail(key.line, "Interactions", "the file ends before " + which);
      const int firstLine = tokens_[pos_].line;
      for (int c = 0; c < kInteractionValues; ++c) {
        if (atEnd())
          fail(firstLine, "Interactions",
               which + " has " + std::to_string(c) + " of its " + std::to_string(kInteractionValues) +
                   " values when the file ends");
        const TextToken& t = tokens_[pos_];
        const bool ok = c < 5 ? parseInteger(t.text).has_value() : parseFiniteNumber(t.text).has_value();
        if (!ok) {
          if (t.line != firstLine)
            fail(firstLine, "Interactions",
                 which + " (on this line) has " + std::to_string(c) + " of its " + std::to_string(kInteractionValues) +
                     " values (found '" + t.text + "' on line " + std::to_string(t.line) + ")");
          fail(t.line, "Interactions",
               "expected value " + std::to_string(c + 1) + " of " + which + (c < 5 ? " (an integer)" : " (a number)") +
                   ", got '" + t.text + "'");
        }
        ++pos_;
      }
    }
  }

  struct Refusal {
    int line;
    std::string key, message;
  };
  std::vector<TextToken> tokens_;
  size_t pos_ = 0;
  RockableConf conf_;
  std::vector<Refusal> refusals_;
  bool stopped_ = false;  ///< a refused list whose entries rdem cannot skip: reading ends there
};

}  // namespace

const std::vector<std::string>& rockableConfKeys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k = {"t",
                                  "tmax",
                                  "dt",
                                  "gravity",
                                  "density",
                                  "forceLaw",
                                  "Integrator",
                                  "ContactPartnership",
                                  "glue_with_walls",
                                  "en2ContactFromViscRate",
                                  "nDriven",
                                  "shapeFile",
                                  "Particles",
                                  "Interactions",
                                  "Interfaces",
                                  "DataExtractor",
                                  "cellMinSizes"};
    for (const auto& n : kSwitches) k.push_back(n.key);
    for (const auto* list :
         {&kContactParameters, &kIgnoredNumbers, &kIgnoredIntegers, &kIgnoredWords, &kIgnoredPairParameters})
      k.insert(k.end(), list->begin(), list->end());
    return k;
  }();
  return keys;
}

bool isRockableConfKeyword(const std::string& word) {
  auto named = [&](const std::vector<RefusedWithValues>& list) {
    return std::any_of(list.begin(), list.end(), [&](const RefusedWithValues& r) { return word == r.key; });
  };
  return contains(rockableConfKeys(), word) || named(kRefusedWithValues) || named(kRefusedWithParticleList) ||
         named(kRefusedLists) ||
         std::any_of(kRefused.begin(), kRefused.end(), [&](const auto& r) { return r.first == word; });
}

RockableConf parseRockableConf(std::istream& in, const std::string& fileName) {
  return ConfParser(tokenizeLines(in), fileName).parse();
}

bool startsLikeRockableConf(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  return static_cast<bool>(in >> first) && first == "Rockable";
}

}  // namespace rdem
