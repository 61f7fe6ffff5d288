// rdem.Simulation: a case (rdem's TOML or a Rockable conf) set up as `rdem run` sets it up,
// stepped from Python. The grains' state is seen as numpy arrays that view the engine's own
// arrays (no copy), read-only. A view sees every later step while the grains stay the same.
// Views are handed out by generation (StateGeneration, the views' numpy base): it keeps the
// simulation alive, so a view never outlives it; before grains come or go (add_grains,
// remove_grains, a step of a case with inlets or outlets) the arrays the live views see are
// retired into their generation, which keeps them (the state at that moment) for as long as
// a view of it lives, and the engine goes on with copies: a view never dangles.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "analysis/coordination.hpp"
#include "analysis/packing_fraction.hpp"
#include "analysis/stress_fabric.hpp"
#include "bindings.hpp"
#include "io/case_format.hpp"
#include "io/case_reader.hpp"
#include "io/checkpoint.hpp"
#include "io/input_error.hpp"
#include "io/state_writer.hpp"
#include "io/time_step_check.hpp"
#include "run/run_checkpoint.hpp"
#include "run/thread_limit.hpp"
#include "simulation/setup.hpp"

namespace py = pybind11;

namespace rdem::python {

/// One row of Simulation.contacts(): grain i touches grain j (boundary = 0) or boundary j
/// (boundary = 1) at `point`; `normal` points from j to i, `overlap` < 0 is an overlap (the
/// signed gap of the swept surfaces), `force` is the contact's force on i.
struct ContactRecord {
  std::int32_t i, j, type, boundary;
  double point[3], normal[3], overlap, force[3];
};

/// The owner of the views handed out since grains last came or went: the simulation (kept
/// alive) and, once retired, the arrays those views point into.
struct StateGeneration {
  py::object simulation;
  std::vector<std::shared_ptr<void>> retired;
};

namespace {

constexpr long kStepsBetweenSignalChecks = 100;  ///< how often a long step(n) looks for Ctrl-C

class PySimulation {
 public:
  PySimulation(const std::string& path, int threads) : threads_(checkedThreads(threads)), caseFile_(path) {
    LoadedCase loaded = readCase(path, CaseFormat::Automatic);
    setUp(std::move(loaded.description), loaded.timeStepKey);
  }

  /// A case held in a string (rdem.Case.to_toml()); `name` stands for its file in messages,
  /// relative paths are taken from the working directory.
  static std::unique_ptr<PySimulation> fromText(const std::string& text, const std::string& name, int threads) {
    auto out = std::unique_ptr<PySimulation>(new PySimulation(threads));
    out->caseFile_ = name;
    out->setUp(readCaseText(text, name), "simulation.time_step");
    return out;
  }

  /// The run saved in directory/checkpoint.bin by save_checkpoint() or `rdem run`, continued
  /// bitwise (the case is the one the checkpoint holds).
  static std::unique_ptr<PySimulation> resume(const std::string& directory, int threads) {
    auto out = std::unique_ptr<PySimulation>(new PySimulation(threads));
    const std::string file = checkpointPath(directory);
    const RunCheckpointOptions saved = restoreRunCheckpoint(file, readCheckpoint(file), out->case_, out->sim_);
    out->caseText_ = saved.caseText;
    out->caseFile_ = saved.caseFile;
    return out;
  }

  /// directory/checkpoint.bin (the directory made if missing), which resume() and
  /// `rdem run --resume directory` continue bitwise; written atomically.
  void saveCheckpoint(const std::string& directory) const {
    std::filesystem::create_directories(directory);
    RunCheckpointOptions saved;  // as `rdem run` saves them
    saved.caseFile = caseFile_;
    saved.caseText = caseText_;
    saved.threads = threads_;
    writeCheckpoint(checkpointPath(directory), Checkpoint{"run", saved.toJson(), sim_.restartState(), {}});
  }

  /// n steps with the GIL released; Ctrl-C (or any pending Python signal) stops between two
  /// steps, leaving a consistent state, and raises KeyboardInterrupt.
  void step(long n) {
    if (n < 0) throw py::value_error("step(n): n must be >= 0, not " + std::to_string(n));
    omp_set_num_threads(threads_);
    const std::vector<Boundary>& b = sim_.boundaries();
    if (std::any_of(b.begin(), b.end(), [](const Boundary& x) { return exchangesGrains(x); })) retireViews();
    bool interrupted = false;
    {
      py::gil_scoped_release released;
      for (long k = 1; k <= n; ++k) {
        sim_.step();
        if (k % kStepsBetweenSignalChecks == 0 && k < n) {
          py::gil_scoped_acquire held;
          if (PyErr_CheckSignals() != 0) {
            interrupted = true;
            break;
          }
        }
      }
    }
    if (interrupted) throw py::error_already_set();
  }

  /// Steps until the case's end (its duration from its start, as `rdem run`) or `until`,
  /// calling callback(sim) every `every` steps and at the end; a callback that returns False
  /// stops the run. Returns the steps made.
  long run(py::object self, double until, const py::object& callback, long every) {
    if (every < 1) throw py::value_error("run(): every must be >= 1, not " + std::to_string(every));
    const long last =
        std::isnan(until)
            ? caseEndStep(case_, sim_.timeStep())
            : case_.startStep + static_cast<long>(std::ceil((until - case_.startTime) / sim_.timeStep() - 1e-9));
    const long first = sim_.stepCount();
    while (sim_.stepCount() < last) {
      step(std::min(every, last - sim_.stepCount()));
      if (!callback.is_none() && callback(self).equal(py::bool_(false))) break;
    }
    return sim_.stepCount() - first;
  }

  /// A view of one of the grains' vector arrays, shape (n, width), its base the current
  /// generation (made when there is none alive).
  template <class T>
  py::array view(py::object self, const std::vector<T>& values, int width) {
    static_assert(sizeof(T) % sizeof(double) == 0);
    py::object generation = generation_ ? py::reinterpret_borrow<py::object>(generation_()) : py::object();
    if (!generation || generation.is_none()) {
      generation = py::cast(StateGeneration{self, {}});
      generation_ = py::weakref(generation);
    }
    const py::ssize_t n = static_cast<py::ssize_t>(values.size());
    py::array_t<double> a({n, py::ssize_t{width}}, {static_cast<py::ssize_t>(sizeof(T)), py::ssize_t{sizeof(double)}},
                          reinterpret_cast<const double*>(values.data()), generation);
    a.attr("flags").attr("writeable") = false;
    return a;
  }

  /// Before the grains' arrays may move or shrink: the live views' arrays are given to their
  /// generation and the engine continues with copies (no live view: nothing to do).
  void retireViews() {
    if (!generation_) return;
    py::object generation = py::reinterpret_borrow<py::object>(generation_());
    generation_ = py::weakref();
    if (generation.is_none()) return;
    StateGeneration& owner = generation.cast<StateGeneration&>();
    GrainSet& g = sim_.grains();
    auto retire = [&](auto& field) {
      using Field = std::decay_t<decltype(field)>;
      auto kept = std::make_shared<Field>(std::move(field));
      field = *kept;
      owner.retired.push_back(kept);
    };
    retire(g.position);
    retire(g.velocity);
    retire(g.angularVelocity);
    retire(g.orientation);
    retire(g.force);
    retire(g.torque);
  }

  /// Removes the grains `removed` and appends new ones of shape indices `shapes` at
  /// `positions` (with velocities, and orientations [x, y, z, w] or identity), between steps.
  void changeGrains(const std::vector<int>& removed, const std::vector<int>& shapes,
                    const py::array_t<double, py::array::c_style | py::array::forcecast>& positions,
                    const py::object& velocities, const py::object& quaternions) {
    const py::ssize_t n = static_cast<py::ssize_t>(shapes.size());
    auto rowsOf = [&](const char* what, const py::object& given, int width) {
      using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;
      Rows a = given.is_none() ? Rows({n, py::ssize_t{width}}) : given.cast<Rows>();
      if (given.is_none()) std::fill(a.mutable_data(), a.mutable_data() + a.size(), 0.0);
      if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != width)
        throw py::value_error(std::string("add_grains: ") + what + " must have shape (" + std::to_string(n) + ", " +
                              std::to_string(width) + ")");
      for (py::ssize_t k = 0; k < a.size(); ++k)
        if (!std::isfinite(a.data()[k]))
          throw py::value_error(std::string("add_grains: ") + what + " of new grain " + std::to_string(k / width) +
                                " is not finite");
      return a;
    };
    const auto x = rowsOf("positions", positions, 3);
    const auto v = rowsOf("velocities", velocities, 3);
    const auto q = rowsOf("quaternions", quaternions, 4);
    std::vector<Simulation::NewGrain> added(n);
    for (py::ssize_t k = 0; k < n; ++k) {
      added[k].shape = shapes[k];
      added[k].position = Vec3(x.at(k, 0), x.at(k, 1), x.at(k, 2));
      added[k].velocity = Vec3(v.at(k, 0), v.at(k, 1), v.at(k, 2));
      if (!quaternions.is_none()) {
        const Quat o(q.at(k, 3), q.at(k, 0), q.at(k, 1), q.at(k, 2));
        if (!(o.norm() > 0.5))
          throw py::value_error("add_grains: the quaternion of new grain " + std::to_string(k) + " is not a rotation");
        added[k].orientation = o.normalized();
      }
    }
    retireViews();
    try {
      sim_.changeGrains(removed, added);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string(removed.empty() ? "add_grains: " : "remove_grains: ") + e.what());
    }
  }

  /// Sets the grains' positions from an (n, 3) array of finite numbers, between two steps.
  void setPositions(const py::array_t<double, py::array::c_style | py::array::forcecast>& x) {
    GrainSet& g = sim_.grains();
    checkedRows("set_positions", x, g.size());
    auto rows = x.unchecked<2>();
    for (int k = 0; k < g.size(); ++k) g.position[k] = Vec3(rows(k, 0), rows(k, 1), rows(k, 2));
    sim_.grainsMoved();
  }

  /// Every contact of the last step, grain contacts first, as a structured array (a copy).
  py::array contacts() const {
    const std::vector<Contact>& grain = sim_.grainContacts().contacts();
    const std::vector<Contact>& boundary = sim_.boundaryContacts().contacts();
    const std::vector<PairWrench>& wrenches = sim_.grainContactWrenches();
    py::array_t<ContactRecord> out(static_cast<py::ssize_t>(grain.size() + boundary.size()));
    ContactRecord* row = out.mutable_data();
    auto fill = [](ContactRecord& r, const Contact& c, bool toBoundary, const Vec3& force) {
      r.i = c.i;
      r.j = c.j;
      r.type = static_cast<std::int32_t>(c.geometry.type);
      r.boundary = toBoundary;
      for (int a = 0; a < 3; ++a) {
        r.point[a] = c.geometry.point[a];
        r.normal[a] = c.geometry.normal[a];
        r.force[a] = force[a];
      }
      r.overlap = c.geometry.overlap;
    };
    const bool haveWrenches = wrenches.size() == grain.size();
    for (size_t k = 0; k < grain.size(); ++k) {
      const Contact& c = grain[k];
      fill(*row++, c, false,
           haveWrenches ? wrenches[k].force : Vec3(c.normalForce * c.geometry.normal + c.tangentialForce));
    }
    for (const Contact& c : boundary) fill(*row++, c, true, c.normalForce * c.geometry.normal + c.tangentialForce);
    return out;
  }

  /// Sets the grains' velocities from an (n, 3) array of finite numbers (between two steps:
  /// the next step's first half kick starts from them).
  void setVelocities(const py::array_t<double, py::array::c_style | py::array::forcecast>& v) {
    GrainSet& g = sim_.grains();
    checkedRows("set_velocities", v, g.size());
    auto rows = v.unchecked<2>();
    for (int k = 0; k < g.size(); ++k) g.velocity[k] = Vec3(rows(k, 0), rows(k, 1), rows(k, 2));
  }

  const Simulation& sim() const { return sim_; }
  int threads() const { return threads_; }
  void setThreads(int t) { threads_ = checkedThreads(t); }

 private:
  explicit PySimulation(int threads) : threads_(checkedThreads(threads)) {}
  void setUp(CaseDescription description, const std::string& timeStepKey) {
    case_ = std::move(description);
    setUpSimulation(case_, sim_);
    checkTimeStep(case_, sim_, timeStepKey, false);
    sim_.initialize();
    caseText_ = formatState(sim_, case_);
  }
  /// An (n, 3) array of finite numbers, or a ValueError naming `what` and the grain.
  static void checkedRows(const char* what, const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                          int n) {
    if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != 3)
      throw py::value_error(std::string(what) + ": an array of shape (" + std::to_string(n) + ", 3) is needed");
    auto rows = a.unchecked<2>();
    for (int k = 0; k < n; ++k)
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(rows(k, c)))
          throw py::value_error(std::string(what) + ": the value of grain " + std::to_string(k) + " is not finite");
  }
  static int checkedThreads(int t) {
    if (t < 1 || t > kMaxThreads)
      throw py::value_error("threads must be in [1, " + std::to_string(kMaxThreads) + "], not " + std::to_string(t));
    return t;
  }
  CaseDescription case_;
  Simulation sim_;
  int threads_ = 1;
  std::string caseFile_;
  std::string caseText_;    ///< the case at its start, written whole, for checkpoints
  py::weakref generation_;  ///< the StateGeneration of the live views, if any
};

py::array_t<double> matrix(const Mat3& m) {
  py::array_t<double> out({py::ssize_t{3}, py::ssize_t{3}});
  auto rows = out.mutable_unchecked<2>();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) rows(a, b) = m(a, b);
  return out;
}

/// analysis/coordination.hpp as a dict: over the grains centred in the ball (centre,
/// core_radius), all grains when core_radius <= 0.
py::dict coordination(const Simulation& sim, const std::array<double, 3>& centre, double coreRadius,
                      double forceThreshold) {
  if (!(forceThreshold >= 0.0)) throw py::value_error("coordination: force_threshold must be >= 0");
  const Coordination c =
      measureCoordination(sim, Vec3(centre[0], centre[1], centre[2]), coreRadius, {}, forceThreshold);
  py::dict d;
  d["Z"] = c.Z;
  d["Zc"] = c.Zc;
  d["core_grains"] = c.coreGrains;
  d["Z_all_grains"] = c.ZAllGrains;
  d["Zc_all_grains"] = c.ZcAllGrains;
  d["simple"] = c.simple;
  d["double"] = c.doubles;
  d["triple"] = c.triples;
  d["constraints_per_degree_of_freedom"] = c.constraintsPerDegreeOfFreedom;
  d["rattlers"] = c.rattlers;
  d["rattler_fraction"] = c.rattlerFraction;
  d["boundary_contacts"] = c.boundaryContacts;
  d["mean_overlap"] = c.meanOverlap;
  d["max_overlap"] = c.maxOverlap;
  return d;
}

/// analysis/packing_fraction.hpp as a dict: in the pressure sphere, Phi over its ball and
/// Phi_core over the concentric ball of radius core_radius (sampled); in a periodic cell or a
/// box of walls, the grains' volume over the cell's or the box's (core = global).
py::dict packingFractionOf(const Simulation& sim, double coreRadius, int pointsAcrossCore) {
  PackingFraction phi;
  if (sim.hasPressureSphere()) {
    if (!(coreRadius >= 0.0)) throw py::value_error("packing_fraction: core_radius must be >= 0");
    if (pointsAcrossCore < 2) throw py::value_error("packing_fraction: points_across_core must be >= 2");
    phi = measurePackingFraction(sim, coreRadius, pointsAcrossCore);
  } else {
    const double volume = averagingVolume(sim);
    if (!(volume > 0.0))
      throw py::value_error(
          "packing_fraction: the case has no volume to measure it in (a pressure sphere, a "
          "periodic cell or a box of walls)");
    phi.global = phi.core = totalGrainVolume(sim) / volume;
  }
  py::dict d;
  d["phi"] = phi.global;
  d["phi_core"] = phi.core;
  d["core_radius"] = phi.coreRadius;
  d["core_points"] = phi.corePoints;
  d["phi_core_error"] = phi.coreError;
  return d;
}

/// analysis/stress_fabric.hpp as a dict, over the volume the grains fill (the membrane's
/// ball, a box of walls or the periodic cell; 0 and no stress when there is none).
py::dict stressAndFabricOf(const Simulation& sim) {
  const StressAndFabric sf = stressAndFabric(sim, averagingVolume(sim));
  py::dict d;
  d["volume"] = sf.volume;
  d["stress"] = matrix(sf.stress());
  d["contact_stress"] = matrix(sf.contactStress);
  d["kinetic_stress"] = matrix(sf.kineticStress);
  d["pressure"] = sf.pressure();
  d["deviatoric_stress"] = sf.deviatoricStress();
  d["fabric"] = matrix(sf.fabric);
  d["fabric_contacts"] = sf.fabricContacts;
  d["fabric_anisotropy"] = sf.fabricAnisotropy();
  return d;
}

/// The getter of a view of the grains' array `field` (width doubles per grain).
template <class T>
auto viewOf(std::vector<T> GrainSet::*field, int width) {
  return [field, width](py::object self) {
    PySimulation& s = self.cast<PySimulation&>();
    return s.view(self, s.sim().grains().*field, width);
  };
}

}  // namespace

void bindSimulation(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(ContactRecord, i, j, type, boundary, point, normal, overlap, force);
  m.attr("CONTACT_TYPES") = py::make_tuple("vertex_vertex", "vertex_edge", "edge_vertex", "vertex_face", "face_vertex",
                                           "edge_edge", "vertex_boundary");
  py::class_<StateGeneration>(m, "StateGeneration",
                              "the numpy base of the views handed out since grains last came or went; it keeps "
                              "the simulation alive and, once grains came or went, the arrays of that moment");
  using S = PySimulation;
  py::class_<S>(m, "Simulation",
                "A case set up as `rdem run` sets it up: Simulation(path, threads=1), then step(n) or run()")
      .def(py::init<const std::string&, int>(), py::arg("path"), py::arg("threads") = 1)
      .def_static("from_text", &S::fromText, py::arg("text"), py::arg("name") = "<rdem.Case>", py::arg("threads") = 1,
                  "a case held in a string (rdem.Case.to_toml()); `name` stands for its file in error messages")
      .def_static("resume", &S::resume, py::arg("directory"), py::arg("threads") = 1,
                  "the run saved in directory/checkpoint.bin (save_checkpoint or `rdem run`), continued bitwise")
      .def("save_checkpoint", &S::saveCheckpoint, py::arg("directory"),
           "write directory/checkpoint.bin, which Simulation.resume and `rdem run --resume` continue bitwise")
      .def("step", &S::step, py::arg("n") = 1, "advance n time steps (releases the GIL; Ctrl-C stops it)")
      .def(
          "run",
          [](py::object self, double until, const py::object& callback, long every) {
            return self.cast<S&>().run(self, until, callback, every);
          },
          py::arg("until") = std::nan(""), py::arg("callback") = py::none(), py::arg("every") = 1000,
          "step to `until` (default: the case's end), calling callback(sim) every `every` steps; "
          "a callback returning False stops; returns the steps made")
      .def_property("threads", &S::threads, &S::setThreads, "OpenMP threads of its steps (results do not depend on it)")
      .def_property_readonly("time", [](const S& s) { return s.sim().time(); })
      .def_property_readonly("step_count", [](const S& s) { return s.sim().stepCount(); })
      .def_property_readonly("time_step", [](const S& s) { return s.sim().timeStep(); })
      .def_property_readonly("grain_count", [](const S& s) { return s.sim().grains().size(); })
      .def("__len__", [](const S& s) { return s.sim().grains().size(); })
      .def("contacts", &S::contacts,
           "the contacts of the last step as a structured array (a copy): i, j, type (an index of "
           "rdem.CONTACT_TYPES), boundary (1: j is a boundary), point, normal (from j to i), overlap (< 0: "
           "overlapping), force (on i)")
      .def(
          "coordination",
          [](const S& s, const std::array<double, 3>& centre, double coreRadius, double forceThreshold) {
            return coordination(s.sim(), centre, coreRadius, forceThreshold);
          },
          py::arg("centre") = std::array<double, 3>{0.0, 0.0, 0.0}, py::arg("core_radius") = 0.0,
          py::arg("force_threshold") = 0.0,
          "Z, Zc (eq. 8), rattlers, N_s/N_d/N_t... of the grains centred within core_radius of centre "
          "(all grains when core_radius <= 0), as `rdem compact` reports them; contacts whose normal force is at "
          "most force_threshold are left out")
      .def(
          "packing_fraction",
          [](const S& s, double coreRadius, int points) { return packingFractionOf(s.sim(), coreRadius, points); },
          py::arg("core_radius") = 0.0, py::arg("points_across_core") = 100,
          "phi (grain volume / the pressure sphere's, the periodic cell's or the box's) and, in the pressure "
          "sphere, phi_core sampled in the concentric ball of radius core_radius (paper, section 4.1)")
      .def(
          "stress_and_fabric", [](const S& s) { return stressAndFabricOf(s.sim()); },
          "the grains' average stress (3x3, compression positive; contact and kinetic parts) over the volume "
          "they fill, and the fabric tensor <n n> of the loaded grain contacts")
      .def("set_velocities", &S::setVelocities, py::arg("velocities"),
           "set every grain's velocity from an (n, 3) array of finite numbers, between two steps")
      .def("set_positions", &S::setPositions, py::arg("positions"),
           "set every grain's centre from an (n, 3) array of finite numbers, between two steps (the next step "
           "rebuilds the neighbour lists)")
      .def(
          "add_grains",
          [](S& s, const std::vector<int>& shapes,
             const py::array_t<double, py::array::c_style | py::array::forcecast>& x, const py::object& v,
             const py::object& q) { s.changeGrains({}, shapes, x, v, q); },
          py::arg("shapes"), py::arg("positions"), py::arg("velocities") = py::none(),
          py::arg("quaternions") = py::none(),
          "append grains (shape indices into `shapes`, (k, 3) positions, optional (k, 3) velocities and (k, 4) "
          "quaternions [x, y, z, w]); they are in the next step's contacts and forces")
      .def(
          "remove_grains",
          [](S& s, const std::vector<int>& grains) {
            s.changeGrains(grains, {}, py::array_t<double>(std::vector<py::ssize_t>{0, 3}), py::none(), py::none());
          },
          py::arg("grains"),
          "remove the grains of these indices (the others keep their order, contacts and friction histories)")
      .def_property_readonly(
          "shape_indices",
          [](const S& s) {
            const std::vector<int>& shape = s.sim().grains().shape;
            return py::array_t<int>(static_cast<py::ssize_t>(shape.size()), shape.data());
          },
          "each grain's index in `shapes` (n,), a copy")
      .def_property_readonly(
          "shapes", [](const S& s) { return s.sim().shapes(); }, "the case's shapes, in their order (copies)")
      .def_property_readonly(
          "masses",
          [](const S& s) {
            const std::vector<double>& m = s.sim().grains().mass;
            return py::array_t<double>(static_cast<py::ssize_t>(m.size()), m.data());
          },
          "each grain's mass (n,), a copy")
      .def("kinetic_energy", [](const S& s) { return s.sim().kineticEnergy(); })
      .def("elastic_energy", [](const S& s) { return s.sim().elasticEnergy(); })
      .def_property_readonly("positions", viewOf(&GrainSet::position, 3), "centres of mass (n, 3), a read-only view")
      .def_property_readonly("velocities", viewOf(&GrainSet::velocity, 3), "(n, 3), a read-only view")
      .def_property_readonly("angular_velocities", viewOf(&GrainSet::angularVelocity, 3),
                             "world frame (n, 3), a read-only view")
      .def_property_readonly(
          "quaternions", viewOf(&GrainSet::orientation, 4),
          "orientations (n, 4) as [x, y, z, w] (Eigen's storage; case files write [w, x, y, z]), a read-only view")
      .def_property_readonly("forces", viewOf(&GrainSet::force, 3),
                             "net force on each grain at the last step (n, 3), a read-only view")
      .def_property_readonly("torques", viewOf(&GrainSet::torque, 3),
                             "net torque on each grain at the last step (n, 3), a read-only view");
}

}  // namespace rdem::python
