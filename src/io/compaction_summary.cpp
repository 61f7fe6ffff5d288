#include "io/compaction_summary.hpp"

#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "io/atomic_file.hpp"

namespace rdem {
namespace {

const char* const kKindNames[4] = {"vertex_vertex", "vertex_edge", "vertex_face", "edge_edge"};

// One table drives the JSON writer, the reader and the CSV columns, so they cannot drift.
struct Field {
  const char* name;
  std::function<nlohmann::ordered_json(const CompactionSummary&)> get;
  std::function<void(CompactionSummary&, const nlohmann::json&)> set;
  bool optional = false;  ///< absent from summaries written before it existed: keeps its default
};

template <class T>
Field field(const char* name, T CompactionSummary::*member) {
  return {name, [member](const CompactionSummary& s) { return nlohmann::ordered_json(s.*member); },
          [member](CompactionSummary& s, const nlohmann::json& j) {
            // JSON has no infinity: the writer puts null for a number that is not finite
            // (elastic_change before a whole window, E_kin/E_el without contacts).
            if constexpr (std::is_floating_point_v<T>) {
              if (j.is_null()) {
                s.*member = std::numeric_limits<T>::infinity();
                return;
              }
            }
            // An integer field takes only an integer JSON number in its range (nlohmann casts
            // a float such as 1e10 to int without a check: undefined; found by fuzzing).
            if constexpr (std::is_same_v<T, bool>) {
              if (!j.is_boolean()) throw std::domain_error("must be true or false");
            } else if constexpr (std::is_integral_v<T>) {
              bool fits = false;
              if (j.is_number_unsigned()) {
                fits = j.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max());
              } else if (j.is_number_integer()) {
                const std::int64_t x = j.get<std::int64_t>();
                if constexpr (std::is_signed_v<T>)
                  fits = x >= std::numeric_limits<T>::min() && x <= std::numeric_limits<T>::max();
                else
                  fits = x >= 0;
              }
              if (!fits)
                throw std::domain_error("must be an integer in [" + std::to_string(std::numeric_limits<T>::min()) +
                                        ", " + std::to_string(std::numeric_limits<T>::max()) + "]");
            }
            s.*member = j.get<T>();
          }};
}

template <class T>
Field optionalField(const char* name, T CompactionSummary::*member) {
  Field f = field(name, member);
  f.optional = true;
  return f;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> f = {
      field("shape", &CompactionSummary::shape),
      field("alpha", &CompactionSummary::alpha),
      field("eta", &CompactionSummary::eta),
      field("d", &CompactionSummary::d),
      field("np", &CompactionSummary::np),
      field("mu", &CompactionSummary::mu),
      field("en", &CompactionSummary::en),
      field("pressure", &CompactionSummary::pressure),
      field("stiffness_level", &CompactionSummary::stiffnessLevel),
      optionalField("stiffen", &CompactionSummary::stiffen),
      field("seed", &CompactionSummary::seed),
      field("threads", &CompactionSummary::threads),
      field("initial_packing_fraction", &CompactionSummary::initialPackingFraction),
      field("membrane_mass_ratio", &CompactionSummary::membraneMassRatio),
      optionalField("viscous_damping", &CompactionSummary::viscousDamping),
      field("time_step", &CompactionSummary::timeStep),
      optionalField("periodic", &CompactionSummary::periodic),
      field("phi", &CompactionSummary::phi),
      field("phi_core", &CompactionSummary::phiCore),
      field("phi_core_error", &CompactionSummary::phiCoreError),
      field("core_radius", &CompactionSummary::coreRadius),
      field("sphere_radius", &CompactionSummary::sphereRadius),
      field("Z", &CompactionSummary::Z),
      field("Zc", &CompactionSummary::Zc),
      field("Z_all_grains", &CompactionSummary::ZAllGrains),
      field("Zc_all_grains", &CompactionSummary::ZcAllGrains),
      field("core_grains", &CompactionSummary::coreGrains),
      field("isostaticity", &CompactionSummary::isostaticity),
      field("n_simple", &CompactionSummary::nSimple),
      field("n_double", &CompactionSummary::nDouble),
      field("n_triple", &CompactionSummary::nTriple),
      {"contacts_by_type",
       [](const CompactionSummary& s) {
         nlohmann::ordered_json j;
         for (int k = 0; k < 4; ++k) j[kKindNames[k]] = s.contactsByKind[k];
         return j;
       },
       [](CompactionSummary& s, const nlohmann::json& j) {
         for (int k = 0; k < 4; ++k) s.contactsByKind[k] = j.at(kKindNames[k]).get<long>();
       }},
      field("boundary_contacts", &CompactionSummary::boundaryContacts),
      field("rattlers", &CompactionSummary::rattlers),
      field("kinetic_over_elastic", &CompactionSummary::kineticOverElastic),
      field("elastic_change", &CompactionSummary::elasticChange),
      field("pressure_balance", &CompactionSummary::pressureBalance),
      optionalField("grain_pressure", &CompactionSummary::grainPressure),
      optionalField("grain_deviatoric_stress", &CompactionSummary::grainDeviatoricStress),
      optionalField("fabric_anisotropy", &CompactionSummary::fabricAnisotropy),
      field("mean_overlap_over_d", &CompactionSummary::meanOverlapOverD),
      field("max_overlap_over_d", &CompactionSummary::maxOverlapOverD),
      optionalField("mean_overlap_core_over_d", &CompactionSummary::meanOverlapCoreOverD),
      optionalField("max_overlap_core_over_d", &CompactionSummary::maxOverlapCoreOverD),
      optionalField("steps_soft", &CompactionSummary::stepsSoft),
      optionalField("phi_core_soft", &CompactionSummary::phiCoreSoft),
      optionalField("Z_soft", &CompactionSummary::ZSoft),
      optionalField("Zc_soft", &CompactionSummary::ZcSoft),
      optionalField("isostaticity_soft", &CompactionSummary::isostaticitySoft),
      optionalField("mean_overlap_over_d_soft", &CompactionSummary::meanOverlapOverDSoft),
      field("stopped_by", &CompactionSummary::stoppedBy),
      field("steps", &CompactionSummary::steps),
      field("simulated_time", &CompactionSummary::simulatedTime),
      field("wall_seconds", &CompactionSummary::wallSeconds),
      field("grain_steps_per_second", &CompactionSummary::grainStepsPerSecond),
  };
  return f;
}

}  // namespace

void copySoftPhase(CompactionSummary& to, const CompactionSummary& soft) {
  to.stepsSoft = soft.steps;
  to.phiCoreSoft = soft.phiCore;
  to.ZSoft = soft.Z;
  to.ZcSoft = soft.Zc;
  to.isostaticitySoft = soft.isostaticity;
  to.meanOverlapOverDSoft = soft.meanOverlapOverD;
}

std::string toJson(const CompactionSummary& s) {
  nlohmann::ordered_json j;
  for (const Field& f : fields()) j[f.name] = f.get(s);
  return j.dump(2) + "\n";
}

void writeSummary(const std::string& path, const CompactionSummary& s) { writeFileAtomically(path, toJson(s)); }

CompactionSummary summaryFromJson(const std::string& text, const std::string& source) {
  CompactionSummary s;
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    for (const Field& f : fields()) {
      if (f.optional && !j.contains(f.name)) continue;
      try {
        f.set(s, j.at(f.name));
      } catch (const std::domain_error& e) {
        throw std::runtime_error(source + ": field '" + f.name + "': " + e.what());
      }
    }
    // A summary written before the stiffening phase existed describes one phase: its soft
    // phase is its final packing.
    if (!j.contains("Zc_soft")) copySoftPhase(s, s);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": not a complete rdem summary: " + e.what());
  }
  return s;
}

CompactionSummary readSummary(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream text;
  text << in.rdbuf();
  return summaryFromJson(text.str(), path);
}

const std::vector<std::string>& sweepColumns() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c;
    for (const Field& f : fields()) {
      if (std::string(f.name) == "contacts_by_type")
        for (const char* k : kKindNames) c.push_back(k);
      else
        c.push_back(f.name);
    }
    return c;
  }();
  return columns;
}

std::string sweepRow(const CompactionSummary& s) {
  std::ostringstream row;
  row << std::setprecision(10);
  bool first = true;
  auto put = [&](const nlohmann::ordered_json& v) {
    if (!first) row << ',';
    first = false;
    if (v.is_string())
      row << v.get<std::string>();
    else
      row << v.dump();
  };
  for (const Field& f : fields()) {
    const nlohmann::ordered_json v = f.get(s);
    if (std::string(f.name) == "contacts_by_type")
      for (const char* k : kKindNames) put(v.at(k));
    else
      put(v);
  }
  return row.str();
}

}  // namespace rdem
